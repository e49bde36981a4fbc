/* More figures of the classic shading lecture: the 540-cube scene as a wire frame
 * (GL_LINE polygon mode, and as GL_LINES edges), the subdivided sphere at levels
 * 0..4, a diffuse sweep 0.0 .. 1.0 in steps of 0.1 (light 1.0, ambient 0.4), a
 * spotlight cone on a floor with exponent fall-off, and distance attenuation along
 * a row of spheres. (The hidden-surface cube scene, the flat/smooth sphere, the
 * specular grid, the ambient sweep and the material grid are in spheres.c and
 * lighting.c.) */
#include "common.h"

#include <math.h>

static void cube_field_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.55, 0.55, -0.4125, 0.4125, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -16.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
}

/* the 12 x 9 x 5 field, each cube rotated; edges drawn by draw_one() */
static void cube_field(void (*draw_one)(void))
{
    int n = 0;
    for (int z = 0; z < 5; ++z)
        for (int y = 0; y < 9; ++y)
            for (int x = 0; x < 12; ++x, ++n) {
                glColor3f(0.35f + 0.6f * (float)x / 11.0f, 0.35f + 0.6f * (float)y / 8.0f, 0.95f - 0.15f * (float)z);
                glPushMatrix();
                glTranslatef(1.1f * ((float)x - 5.5f), 1.1f * ((float)y - 4.0f), 1.1f * ((float)z - 2.0f));
                glRotatef((float)((n * 37) % 360), 0.3f, 1.0f, 0.2f);
                glScalef(0.6f, 0.6f, 0.6f);
                draw_one();
                glPopMatrix();
            }
}

static void cube_edges(void)
{
    static const float c[8][3] = { { -.5f, -.5f, -.5f }, { .5f, -.5f, -.5f }, { .5f, .5f, -.5f }, { -.5f, .5f, -.5f },
                                   { -.5f, -.5f, .5f }, { .5f, -.5f, .5f }, { .5f, .5f, .5f }, { -.5f, .5f, .5f } };
    static const int e[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 },
                                  { 6, 7 }, { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
    glBegin(GL_LINES);
    for (int i = 0; i < 12; ++i) {
        glVertex3fv(c[e[i][0]]);
        glVertex3fv(c[e[i][1]]);
    }
    glEnd();
}

static void draw_wire_mode(int frame, int w, int h)
{
    (void)frame;
    cube_field_view(w, h);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    cube_field(conf_cube_triangles); /* GL_LINE shows the face diagonals too: each face is two triangles */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void draw_wire_lines(int frame, int w, int h)
{
    (void)frame;
    cube_field_view(w, h);
    cube_field(cube_edges);
}

/* ---- spheres in a row under glOrtho ------------------------------------------------------------ */

static void row_view(int w, int h, int cols)
{
    conf_begin(w, h);
    conf_clear_default();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)cols, 0.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, -1.0f, 1.0f, 1.2f, 0.0f);
}

static void row_sphere(int col, int level)
{
    glPushMatrix();
    glTranslatef((float)col + 0.5f, 0.5f, 0.0f);
    glScalef(0.42f, 0.42f, 0.42f);
    glEnable(GL_NORMALIZE);
    conf_sphere(level);
    glDisable(GL_NORMALIZE);
    glPopMatrix();
}

static void draw_subdiv(int frame, int w, int h)
{
    /* octahedron subdivided 0..4 times, flat (frame 0) and smooth (frame 1) */
    row_view(w, h, 5);
    glShadeModel(frame ? GL_SMOOTH : GL_FLAT);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.85f, 0.45f, 0.25f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    for (int i = 0; i < 5; ++i) row_sphere(i, i);
}

static void draw_diffuse11(int frame, int w, int h)
{
    /* k_d = 0.0, 0.1, ..., 1.0 with light intensity 1.0 and ambient 0.4 (I = 0.4 k_a + k_d (n.l)),
     * k_a = 1 */
    (void)frame;
    row_view(w, h, 11);
    conf_lmodel_ambient(0.4f, 0.4f, 0.4f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
    for (int i = 0; i <= 10; ++i) {
        float k = 0.1f * (float)i;
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, k, k, k, 1.0f);
        row_sphere(i, 3);
    }
}

static void draw_spot_floor(int frame, int w, int h)
{
    /* a spotlight (cutoff 35) shining obliquely on a finely tessellated floor, exponent 0 / 2 / 10 / 50 */
    static const float expo[4] = { 0.0f, 2.0f, 10.0f, 50.0f };
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(45.0, (double)w / (double)h, 1.0, 20.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_lmodel_ambient(0.08f, 0.08f, 0.08f, 1.0f);
    glTranslatef(0.0f, -0.6f, -4.5f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f); /* the floor plane z = 0 */
    conf_light_pos(GL_LIGHT0, -1.2f, -0.6f, 2.2f, 1.0f);
    {
        const float d[3] = { 0.55f, 0.35f, -1.0f };
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, expo[frame]);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.85f, 0.85f, 0.75f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glPushMatrix();
    glScalef(2.5f, 2.5f, 1.0f);
    conf_grid(48, 48);
    glPopMatrix();
}

static void draw_attenuation_row(int frame, int w, int h)
{
    /* five spheres at increasing distance from a point light at the left:
     * (k0, k1, k2) = (1, 0, 0) / (1, 0.5, 0) / (0.5, 0, 0.25) */
    static const float k[3][3] = { { 1.0f, 0.0f, 0.0f }, { 1.0f, 0.5f, 0.0f }, { 0.5f, 0.0f, 0.25f } };
    row_view(w, h, 5);
    conf_lmodel_ambient(0.05f, 0.05f, 0.05f, 1.0f);
    conf_light_pos(GL_LIGHT0, -0.4f, 0.5f, 0.6f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k[frame][0]);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k[frame][1]);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k[frame][2]);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.85f, 0.8f, 0.65f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    for (int i = 0; i < 5; ++i) row_sphere(i, 3);
}

const conf_scene conf_scenes_lecture[] = {
    { .name = "lect_wire_cubes_mode", .width = 256, .height = 192, .draw = draw_wire_mode,
      .desc = "wire frame of the 540 rotated cubes: glPolygonMode(GL_LINE) on the triangle cubes (face diagonals show)" },
    { .name = "lect_wire_cubes_lines", .width = 256, .height = 192, .draw = draw_wire_lines,
      .desc = "wire frame of the 540 rotated cubes: 12 GL_LINES edges per cube, no hidden-line removal" },
    { .name = "lect_subdivided_sphere", .width = 250, .height = 50, .frames = 2, .draw = draw_subdiv,
      .desc = "octahedron subdivided 0, 1, 2, 3, 4 times: flat / smooth" },
    { .name = "lect_diffuse_sweep", .width = 242, .height = 22, .draw = draw_diffuse11,
      .desc = "diffuse coefficient 0.0 .. 1.0 in steps of 0.1, light 1.0, ambient 0.4" },
    { .name = "lect_spot_floor", .width = 128, .height = 96, .frames = 4, .draw = draw_spot_floor,
      .desc = "spotlight cone (cutoff 35) on a 48x48 floor, exponent 0 / 2 / 10 / 50" },
    { .name = "lect_attenuation_row", .width = 200, .height = 40, .frames = 3, .draw = draw_attenuation_row,
      .desc = "spheres at increasing distance from a point light, attenuation (1,0,0) / (1,.5,0) / (.5,0,.25)" },
    CONF_END
};
