/* Lighting features, each alone and a few combined (GL 1.x §2.14.1).
 * Geometry: an octahedron sphere (normal = position) or a tessellated plane.
 * Avoided on purpose (spec-and-hard-cases.md §5 item 3): h = 0 (light opposite
 * the viewer), a light exactly at a vertex, spot cutoff 90 with exponent 0,
 * exact .5 colour ties. */
#include "common.h"

/* sphere at the centre of a 30-degree perspective view, lit in eye space */
static void sphere_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(30.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static void sphere_draw(int level)
{
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    conf_sphere(level);
    glPopMatrix();
}

/* ---- single terms ------------------------------------------------------------ */

static void draw_ambient(int frame, int w, int h)
{
    (void)frame;
    sphere_view(w, h);
    conf_light_rgb(GL_LIGHT0, GL_AMBIENT, 0.6f, 0.5f, 0.4f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_lmodel_ambient(0.1f, 0.15f, 0.2f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.8f, 0.6f, 0.9f, 1.0f);
    sphere_draw(3);
}

static void draw_diffuse(int frame, int w, int h)
{
    (void)frame;
    sphere_view(w, h);
    conf_lmodel_ambient(0.0f, 0.0f, 0.0f, 1.0f);
    conf_light_pos(GL_LIGHT0, 1.0f, 1.0f, 2.0f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.2f, 1.0f);
    sphere_draw(4);
}

static void draw_specular(int frame, int w, int h)
{
    (void)frame;
    sphere_view(w, h);
    conf_lmodel_ambient(0.0f, 0.0f, 0.0f, 1.0f);
    conf_light_pos(GL_LIGHT0, -1.0f, 1.0f, 1.5f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    sphere_draw(4);
}

static void draw_directional(int frame, int w, int h)
{
    (void)frame;
    sphere_view(w, h);
    conf_light_pos(GL_LIGHT0, 1.0f, 1.0f, 1.0f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.3f, 0.2f, 0.2f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.2f, 0.5f, 0.8f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    sphere_draw(4);
}

static void draw_positional(int frame, int w, int h)
{
    (void)frame;
    sphere_view(w, h);
    conf_light_pos(GL_LIGHT0, 1.2f, 1.0f, -2.5f, 1.0f); /* eye space, 2.5 from the centre */
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.3f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    sphere_draw(4);
}

/* ---- spot lights and attenuation on a tilted plane ------------------------------ */

static void plane_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(40.0, (double)w / (double)h, 1.0, 20.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_lmodel_ambient(0.05f, 0.05f, 0.05f, 1.0f);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glScalef(2.0f, 2.0f, 1.0f); /* z unscaled: the plane normal (0,0,1) stays unit length */
}

static void draw_spot(int frame, int w, int h)
{
    (void)frame;
    plane_view(w, h);
    conf_light_pos(GL_LIGHT0, 0.1f, 0.05f, 2.0f, 1.0f);
    {
        const float d[3] = { 0.15f, 0.1f, -1.0f };
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.7f, 1.0f);
    conf_grid(40, 40);
}

static void draw_spot_cutoff(int frame, int w, int h)
{
    static const float cutoff[4] = { 10.0f, 25.0f, 45.0f, 80.0f };
    plane_view(w, h);
    conf_light_pos(GL_LIGHT0, -0.05f, 0.1f, 1.6f, 1.0f);
    {
        const float d[3] = { 0.05f, -0.1f, -1.0f };
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff[frame]);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.3f, 0.8f, 0.9f, 1.0f);
    conf_grid(48, 48);
}

static void draw_spot_exponent(int frame, int w, int h)
{
    static const float exponent[4] = { 1.0f, 4.0f, 16.0f, 64.0f };
    plane_view(w, h);
    conf_light_pos(GL_LIGHT0, 0.0f, 0.0f, 2.4f, 1.0f);
    {
        const float d[3] = { 0.0f, 0.0f, -1.0f }; /* object space: straight down onto the plane */
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent[frame]);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.9f, 0.6f, 0.8f, 1.0f);
    conf_grid(32, 32);
}

static void draw_attenuation(int frame, int w, int h)
{
    static const float k[4][3] = { { 1.0f, 0.0f, 0.0f },   /* default: Mesa skips the code */
                                   { 0.5f, 0.5f, 0.0f },
                                   { 0.2f, 0.0f, 0.3f },
                                   { 1.0f, 0.2f, 0.1f } };
    plane_view(w, h);
    conf_light_pos(GL_LIGHT0, 0.3f, -0.2f, 1.2f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k[frame][0]);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k[frame][1]);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k[frame][2]);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    conf_grid(32, 32);
}

/* ---- light model ------------------------------------------------------------------ */

static void draw_local_viewer(int frame, int w, int h)
{
    sphere_view(w, h);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, frame == 1);
    conf_light_pos(GL_LIGHT0, -2.0f, 1.5f, -1.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.6f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    sphere_draw(4);
}

static void draw_two_side(int frame, int w, int h)
{
    sphere_view(w, h);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, frame == 0);
    conf_light_pos(GL_LIGHT0, 0.5f, 1.0f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.1f, 0.2f, 0.1f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    conf_material_rgb(GL_BACK, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1.0f);
    conf_material_rgb(GL_BACK, GL_DIFFUSE, 0.9f, 0.2f, 0.3f, 1.0f);
    conf_material_rgb(GL_BACK, GL_SPECULAR, 0.2f, 0.2f, 0.8f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 8.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    conf_sphere_open(4, 0.45f); /* cap removed: the inside (back faces) shows */
    glPopMatrix();
}

static void draw_separate_specular(int frame, int w, int h)
{
    sphere_view(w, h);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, frame == 1 ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    conf_light_pos(GL_LIGHT0, 1.0f, 0.8f, 1.2f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.9f, 0.3f, 0.1f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 6.0f);
    sphere_draw(4);
}

static void draw_color_material(int frame, int w, int h)
{
    static const GLenum mode[5] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE };
    sphere_view(w, h);
    conf_light_pos(GL_LIGHT0, 1.0f, 1.0f, 1.5f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_AMBIENT, 0.4f, 0.4f, 0.4f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glColorMaterial(GL_FRONT, mode[frame]);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(25.0f, 1.0f, 1.0f, 0.0f);
    conf_sphere_colored(4);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
}

static void draw_emission(int frame, int w, int h)
{
    (void)frame;
    sphere_view(w, h);
    conf_light_pos(GL_LIGHT0, -1.0f, 0.5f, 1.0f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_EMISSION, 0.3f, 0.15f, 0.05f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.3f, 0.4f, 0.9f, 1.0f);
    sphere_draw(4);
}

/* ---- normals under scaling --------------------------------------------------------- */

static void draw_normalize(int frame, int w, int h)
{
    sphere_view(w, h);
    if (frame == 0) glEnable(GL_NORMALIZE);
    conf_light_pos(GL_LIGHT0, 0.6f, 1.0f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.7f, 0.7f, 0.4f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 15.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.5f, 0.65f, 0.9f);
    conf_sphere(4);
    glPopMatrix();
}

static void draw_rescale_normal(int frame, int w, int h)
{
    sphere_view(w, h);
    glEnable(GL_RESCALE_NORMAL);
    conf_light_pos(GL_LIGHT0, 0.6f, 1.0f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.4f, 0.7f, 0.7f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 15.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -4.5f);
    if (frame == 0) glScalef(0.7f, 0.7f, 0.7f);       /* uniform: rescale gives unit normals */
    else glScalef(1.4f, 0.8f, 1.0f);                  /* non-uniform: the spec's factor, not unit */
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    conf_sphere(4);
    glPopMatrix();
}

/* ---- many lights ------------------------------------------------------------------- */

static void draw_eight_lights(int frame, int w, int h)
{
    (void)frame;
    sphere_view(w, h);
    for (int i = 0; i < 8; ++i) glEnable((GLenum)(GL_LIGHT0 + i));
    conf_lmodel_ambient(0.05f, 0.05f, 0.05f, 1.0f);
    /* 0..2 directional, coloured */
    conf_light_pos(GL_LIGHT0, 1.0f, 0.0f, 0.5f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.1f, 0.1f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    conf_light_pos(GL_LIGHT1, -1.0f, 0.2f, 0.5f, 0.0f);
    conf_light_rgb(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.6f, 0.1f, 1.0f);
    conf_light_pos(GL_LIGHT2, 0.0f, -1.0f, 0.4f, 0.0f);
    conf_light_rgb(GL_LIGHT2, GL_DIFFUSE, 0.1f, 0.1f, 0.6f, 1.0f);
    conf_light_rgb(GL_LIGHT2, GL_SPECULAR, 0.2f, 0.2f, 0.5f, 1.0f);
    /* 3..5 positional, attenuated */
    conf_light_pos(GL_LIGHT3, 0.0f, 1.8f, -3.0f, 1.0f);
    conf_light_rgb(GL_LIGHT3, GL_DIFFUSE, 0.5f, 0.5f, 0.2f, 1.0f);
    glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 0.3f);
    conf_light_pos(GL_LIGHT4, 1.5f, -1.2f, -3.2f, 1.0f);
    conf_light_rgb(GL_LIGHT4, GL_DIFFUSE, 0.3f, 0.2f, 0.5f, 1.0f);
    conf_light_rgb(GL_LIGHT4, GL_AMBIENT, 0.05f, 0.0f, 0.05f, 1.0f);
    glLightf(GL_LIGHT4, GL_QUADRATIC_ATTENUATION, 0.2f);
    conf_light_pos(GL_LIGHT5, -1.4f, -0.8f, -2.6f, 1.0f);
    conf_light_rgb(GL_LIGHT5, GL_DIFFUSE, 0.2f, 0.4f, 0.4f, 1.0f);
    conf_light_rgb(GL_LIGHT5, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glLightf(GL_LIGHT5, GL_CONSTANT_ATTENUATION, 0.8f);
    glLightf(GL_LIGHT5, GL_LINEAR_ATTENUATION, 0.1f);
    /* 6..7 spot */
    conf_light_pos(GL_LIGHT6, 0.0f, 0.0f, -1.5f, 1.0f);
    {
        const float d[3] = { 0.1f, 0.1f, -1.0f };
        glLightfv(GL_LIGHT6, GL_SPOT_DIRECTION, d);
    }
    conf_light_rgb(GL_LIGHT6, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    conf_light_rgb(GL_LIGHT6, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 20.0f);
    glLightf(GL_LIGHT6, GL_SPOT_EXPONENT, 10.0f);
    conf_light_pos(GL_LIGHT7, 2.0f, 2.0f, -2.5f, 1.0f);
    {
        const float d[3] = { -1.0f, -1.0f, -1.0f };
        glLightfv(GL_LIGHT7, GL_SPOT_DIRECTION, d);
    }
    conf_light_rgb(GL_LIGHT7, GL_DIFFUSE, 0.6f, 0.4f, 0.1f, 1.0f);
    glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 35.0f);
    glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 2.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    sphere_draw(4);
}

/* ---- lecture figures: grids and sweeps of material parameters ----------------------- */

/* spheres in a row/column grid under glOrtho, directional light from the upper left */
static void grid_view(int w, int h, int cols, int rows)
{
    conf_begin(w, h);
    conf_clear_default();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)cols, 0.0, (double)rows, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, -1.0f, 1.0f, 1.2f, 0.0f);
}

static void grid_sphere(int col, int row)
{
    glPushMatrix();
    glTranslatef((float)col + 0.5f, (float)row + 0.5f, 0.0f);
    glScalef(0.42f, 0.42f, 0.42f);
    glEnable(GL_NORMALIZE);
    conf_sphere(3);
    glDisable(GL_NORMALIZE);
    glPopMatrix();
}

static void draw_material_grid(int frame, int w, int h)
{
    /* Red Book teapots.c materials: ambient, diffuse, specular (rgb), shininess * 128 */
    static const float m[12][10] = {
        { 0.0215f, 0.1745f, 0.0215f, 0.07568f, 0.61424f, 0.07568f, 0.633f, 0.727811f, 0.633f, 0.6f },      /* emerald */
        { 0.135f, 0.2225f, 0.1575f, 0.54f, 0.89f, 0.63f, 0.316228f, 0.316228f, 0.316228f, 0.1f },          /* jade */
        { 0.25f, 0.20725f, 0.20725f, 1.0f, 0.829f, 0.829f, 0.296648f, 0.296648f, 0.296648f, 0.088f },      /* pearl */
        { 0.1745f, 0.01175f, 0.01175f, 0.61424f, 0.04136f, 0.04136f, 0.727811f, 0.626959f, 0.626959f, 0.6f }, /* ruby */
        { 0.329412f, 0.223529f, 0.027451f, 0.780392f, 0.568627f, 0.113725f, 0.992157f, 0.941176f, 0.807843f, 0.21794872f }, /* brass */
        { 0.2125f, 0.1275f, 0.054f, 0.714f, 0.4284f, 0.18144f, 0.393548f, 0.271906f, 0.166721f, 0.2f },    /* bronze */
        { 0.25f, 0.25f, 0.25f, 0.4f, 0.4f, 0.4f, 0.774597f, 0.774597f, 0.774597f, 0.6f },                  /* chrome */
        { 0.24725f, 0.1995f, 0.0745f, 0.75164f, 0.60648f, 0.22648f, 0.628281f, 0.555802f, 0.366065f, 0.4f }, /* gold */
        { 0.19225f, 0.19225f, 0.19225f, 0.50754f, 0.50754f, 0.50754f, 0.508273f, 0.508273f, 0.508273f, 0.4f }, /* silver */
        { 0.0f, 0.1f, 0.06f, 0.0f, 0.50980392f, 0.50980392f, 0.50196078f, 0.50196078f, 0.50196078f, 0.25f }, /* cyan plastic */
        { 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.7f, 0.6f, 0.6f, 0.25f },                                    /* red plastic */
        { 0.05f, 0.05f, 0.0f, 0.5f, 0.5f, 0.4f, 0.7f, 0.7f, 0.04f, 0.078125f },                            /* yellow rubber */
    };
    (void)frame;
    grid_view(w, h, 4, 3);
    conf_lmodel_ambient(0.2f, 0.2f, 0.2f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    for (int i = 0; i < 12; ++i) {
        const float amb[4] = { m[i][0], m[i][1], m[i][2], 1.0f };
        const float dif[4] = { m[i][3], m[i][4], m[i][5], 1.0f };
        const float spe[4] = { m[i][6], m[i][7], m[i][8], 1.0f };
        conf_material(GL_FRONT, amb, dif, spe, m[i][9] * 128.0f);
        grid_sphere(i % 4, 2 - i / 4);
    }
}

static void draw_shininess_grid(int frame, int w, int h)
{
    /* exponent 3, 6, 9, 25 and 128 (the lecture's 200 exceeds GL's maximum of 128)
     * against specular coefficient 0.25, 0.5, 0.75 */
    static const float expo[5] = { 3.0f, 6.0f, 9.0f, 25.0f, 128.0f };
    static const float ks[3] = { 0.25f, 0.5f, 0.75f };
    (void)frame;
    grid_view(w, h, 5, 3);
    conf_lmodel_ambient(0.1f, 0.1f, 0.1f, 1.0f);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 5; ++c) {
            conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.6f, 0.15f, 0.15f, 1.0f);
            conf_material_rgb(GL_FRONT, GL_SPECULAR, ks[r], ks[r], ks[r], 1.0f);
            glMaterialf(GL_FRONT, GL_SHININESS, expo[c]);
            grid_sphere(c, r);
        }
}

static void draw_diffuse_sweep(int frame, int w, int h)
{
    /* k_d = 0.0 .. 1.0, light 1.0, ambient term 0.4 */
    (void)frame;
    grid_view(w, h, 6, 1);
    conf_lmodel_ambient(0.4f, 0.4f, 0.4f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
    for (int i = 0; i < 6; ++i) {
        float k = 0.2f * (float)i;
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, k, k, k, 1.0f);
        grid_sphere(i, 0);
    }
}

static void draw_ambient_sweep(int frame, int w, int h)
{
    /* k_a = 0.0, 0.1, 0.3, 0.5, 0.7 under an ambient light of 0.9, diffuse 0.5 */
    static const float ka[5] = { 0.0f, 0.1f, 0.3f, 0.5f, 0.7f };
    (void)frame;
    grid_view(w, h, 5, 1);
    conf_lmodel_ambient(0.0f, 0.0f, 0.0f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_AMBIENT, 0.9f, 0.9f, 0.9f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    for (int i = 0; i < 5; ++i) {
        conf_material_rgb(GL_FRONT, GL_AMBIENT, ka[i], ka[i], ka[i], 1.0f);
        grid_sphere(i, 0);
    }
}

const conf_scene conf_scenes_lighting[] = {
    { .name = "light_ambient", .width = 96, .height = 96, .draw = draw_ambient,
      .desc = "ambient only: light ambient x material ambient + scene ambient (flat disc)" },
    { .name = "light_diffuse", .width = 128, .height = 128, .draw = draw_diffuse,
      .desc = "diffuse only, directional light, no ambient" },
    { .name = "light_specular", .width = 128, .height = 128, .draw = draw_specular,
      .desc = "specular only (shininess 30), directional light, infinite viewer" },
    { .name = "light_directional", .width = 128, .height = 128, .draw = draw_directional,
      .desc = "ambient + diffuse + specular, one directional light" },
    { .name = "light_positional", .width = 128, .height = 128, .draw = draw_positional,
      .desc = "positional light 2.5 units from the sphere centre, no attenuation" },
    { .name = "light_spot", .width = 160, .height = 128, .draw = draw_spot,
      .desc = "spot light cutoff 30, exponent 8, on a tilted 40x40 plane" },
    { .name = "light_spot_cutoff", .width = 128, .height = 96, .frames = 4, .draw = draw_spot_cutoff,
      .desc = "spot cutoff sweep 10 / 25 / 45 / 80 degrees, exponent 0 (hard cone edge, per vertex)" },
    { .name = "light_spot_exponent", .width = 128, .height = 96, .frames = 4, .draw = draw_spot_exponent,
      .desc = "spot exponent sweep 1 / 4 / 16 / 64, cutoff 60" },
    { .name = "light_attenuation", .width = 128, .height = 96, .frames = 4, .draw = draw_attenuation,
      .desc = "distance attenuation (kc,kl,kq) = (1,0,0) default / (.5,.5,0) / (.2,0,.3) / (1,.2,.1)" },
    { .name = "light_local_viewer", .width = 128, .height = 128, .frames = 2, .draw = draw_local_viewer,
      .desc = "specular highlight with LOCAL_VIEWER off (frame 0) and on (frame 1)" },
    { .name = "light_two_side", .width = 128, .height = 128, .frames = 2, .draw = draw_two_side,
      .desc = "open sphere, distinct GL_BACK material; TWO_SIDE on (frame 0) and off (frame 1)" },
    { .name = "light_separate_specular", .width = 128, .height = 128, .frames = 2, .draw = draw_separate_specular,
      .desc = "SINGLE_COLOR (frame 0) vs SEPARATE_SPECULAR_COLOR (frame 1): clamping of the colour sum" },
    { .name = "light_color_material", .width = 96, .height = 96, .frames = 5, .draw = draw_color_material,
      .desc = "glColorMaterial AMBIENT / DIFFUSE / SPECULAR / EMISSION / AMBIENT_AND_DIFFUSE, per-vertex colour" },
    { .name = "light_emission", .width = 96, .height = 96, .draw = draw_emission,
      .desc = "material emission plus a dim diffuse light" },
    { .name = "light_normalize", .width = 128, .height = 128, .frames = 2, .draw = draw_normalize,
      .desc = "non-uniform glScalef(1.5,.65,.9): GL_NORMALIZE on (frame 0) and off (frame 1)" },
    { .name = "light_rescale_normal", .width = 128, .height = 128, .frames = 2, .draw = draw_rescale_normal,
      .desc = "GL_RESCALE_NORMAL under uniform scale 0.7 (frame 0) and non-uniform (1.4,.8,1) (frame 1)" },
    { .name = "light_eight", .width = 160, .height = 160, .draw = draw_eight_lights,
      .desc = "all 8 lights: 3 directional, 3 attenuated point, 2 spot" },
    { .name = "light_material_grid", .width = 256, .height = 192, .draw = draw_material_grid,
      .desc = "12 spheres that differ only in material (Red Book teapots.c materials)" },
    { .name = "light_shininess_grid", .width = 250, .height = 150, .draw = draw_shininess_grid,
      .desc = "specular exponent 3/6/9/25/128 (columns) x specular coefficient .25/.5/.75 (rows)" },
    { .name = "light_diffuse_sweep", .width = 240, .height = 40, .draw = draw_diffuse_sweep,
      .desc = "diffuse coefficient 0.0 .. 1.0 in steps of 0.2, light 1.0, ambient 0.4" },
    { .name = "light_ambient_sweep", .width = 240, .height = 48, .draw = draw_ambient_sweep,
      .desc = "ambient coefficient 0.0 / 0.1 / 0.3 / 0.5 / 0.7 under ambient light 0.9" },
    CONF_END
};
