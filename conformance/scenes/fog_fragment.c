/* Fog, logic op and polygon stipple.
 *
 * Fog: rows of spheres at increasing depth under linear, exp and exp2 fog with
 * several densities and start/end distances, fog colour equal to or different
 * from the clear colour, lit and unlit, smooth and flat, with the depth test;
 * fogged lines and points (wide too); a triangle and a floor reaching behind
 * the near plane (clipped, the fog distance interpolated from the new
 * vertices); two-sided lighting with separate specular; GL_FOG_HINT; the fog
 * coordinate source (GL_FOG_COORDINATE with the default coordinate 0); the NV
 * fog distance modes; fog state compiled into display lists and saved and
 * restored by glPushAttrib(GL_FOG_BIT).
 * Logic op: the 16 operations over a coloured background, XOR rubber bands
 * drawn twice (erased) and once, with blending also enabled (the logic op
 * wins), under colour masks, on lines and points.
 * Polygon stipple: a 32x32 beetle pattern of this file's own on polygons,
 * quads, triangle strips and fans; unfilled polygons (not stippled); two-sided
 * lighting; a 100x75 drawable and an offset viewport (the pattern is anchored
 * at the window's bottom-left); a pattern compiled into a display list;
 * glPushAttrib(GL_POLYGON_STIPPLE_BIT).
 *
 * Note (fog_distance_nv): a frame that draws under a rotated modelview (glRotatef, then
 * glPushMatrix/glTranslatef/glScalef per lit sphere) changes what the reference draws in
 * later frames of the same context by 1 step at a pixel of a lit, fogged sphere; fixedgl
 * shows the same history. The scene tilts its wall in vertex coordinates instead, so each
 * frame is repeatable.
 *
 * conf_begin() does not know these state groups: ff_begin() resets them, so
 * each frame sets everything it relies on. Every frame deletes the lists it
 * creates and leaves the attribute stack empty. */
#include "common.h"

#include <math.h>
#include <stddef.h>

#ifndef GL_FOG_COORD_SRC
#define GL_FOG_COORD_SRC 0x8450
#endif
#ifndef GL_FOG_COORD
#define GL_FOG_COORD 0x8451
#endif
#ifndef GL_FRAGMENT_DEPTH
#define GL_FRAGMENT_DEPTH 0x8452
#endif
#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#endif
#ifndef GL_SEPARATE_SPECULAR_COLOR
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif
#ifndef GL_SINGLE_COLOR
#define GL_SINGLE_COLOR 0x81F9
#endif
#define FF_FOG_DISTANCE_MODE_NV 0x855A
#define FF_EYE_RADIAL_NV 0x855B
#define FF_EYE_PLANE_ABSOLUTE_NV 0x855C

/* ---- shared helpers ------------------------------------------------------------------ */

static GLubyte ff_beetle[128];
static GLubyte ff_checker[128];
static GLubyte ff_stripes[128];

/* The beetle: left halves of the rows, top row first, mirrored for the right half.
 * A string shorter than 16 is padded with '\0' (clear bits). */
static const char ff_beetle_half[32][17] = {
    "................", "......#.........", ".......#........", "........#.......",
    ".........#######", "........########", "..#.....##.#####", "...#....########",
    "....#..#########", ".....###########", "......##########", "..######.#######",
    ".#.....#########", "#......#########", ".......#########", "......##########",
    ".....###.#######", "...####.########", "..#....#########", ".#.....#########",
    ".......#########", "........########", ".....#...#######", "....#.....######",
    "...#.......#####", "..#.........####", ".#...........###", "..............##",
    "...............#", "................", "#..............#", "##............##",
};

static void ff_make_patterns(void)
{
    for (int r = 0; r < 32; ++r) {
        /* GL's first row is the bottom one: picture row 31 - r */
        const char *half = ff_beetle_half[31 - r];
        for (int b = 0; b < 4; ++b) {
            GLubyte v = 0;
            for (int k = 0; k < 8; ++k) {
                int col = b * 8 + k;
                int c = col < 16 ? col : 31 - col;
                if (half[c] == '#') v = (GLubyte)(v | (0x80u >> k));
            }
            ff_beetle[r * 4 + b] = v;
            ff_checker[r * 4 + b] = (GLubyte)(((r >> 2) & 1) ? 0xF0 : 0x0F);
            ff_stripes[r * 4 + b] = (GLubyte)(r % 3 == 0 ? 0xFF : (0x11u << (r % 4)) & 0xFF);
        }
    }
}

/* conf_begin() plus fog, logic op, polygon stipple and the state only this file touches. */
static void ff_begin(int w, int h)
{
    static const float black[4] = { 0, 0, 0, 0 };
    conf_begin(w, h);
    glDisable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 1.0f);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glFogfv(GL_FOG_COLOR, black);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogi(FF_FOG_DISTANCE_MODE_NV, FF_EYE_PLANE_ABSOLUTE_NV);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glDisable(GL_POLYGON_STIPPLE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    ff_make_patterns();
    {
        GLubyte ones[128];
        for (int i = 0; i < 128; ++i) ones[i] = 0xFF;
        glPolygonStipple(ones);
    }
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

static void ff_fog_color8(int r, int g, int b)
{
    const float c[4] = { (float)r / 255.0f, (float)g / 255.0f, (float)b / 255.0f, 1.0f };
    glFogfv(GL_FOG_COLOR, c);
}

static void ff_linear(float start, float end)
{
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, start);
    glFogf(GL_FOG_END, end);
}

static void ff_density(GLenum mode, float d)
{
    glFogi(GL_FOG_MODE, (GLint)mode);
    glFogf(GL_FOG_DENSITY, d);
}

static void ff_light_scene(void)
{
    static const float amb[4] = { 0.15f, 0.1f, 0.1f, 1 }, dif[4] = { 0.85f, 0.35f, 0.2f, 1 };
    static const float spec[4] = { 0.6f, 0.6f, 0.6f, 1 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.4f, 0.7f, 1.0f, 0.0f);
    conf_material(GL_FRONT_AND_BACK, amb, dif, spec, 24.0f);
}

static void ff_rect8(float x0, float y0, float x1, float y1, int r, int g, int b, int a)
{
    glColor4ub((GLubyte)r, (GLubyte)g, (GLubyte)b, (GLubyte)a);
    glRectf(x0, y0, x1, y1);
}

/* ---- fog: rows of spheres ------------------------------------------------------------- */

/* Five spheres from 4 to 16 units away (and a second, smaller row higher up),
 * lit or colour-per-vertex, smooth or flat. */
static void ff_sphere_row(int lit, int flat, int level)
{
    glEnable(GL_DEPTH_TEST);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    if (lit) ff_light_scene();
    for (int i = 0; i < 5; ++i) {
        glPushMatrix();
        glTranslatef(-2.6f + 1.45f * (float)i, -0.5f + 0.12f * (float)i, -4.0f - 3.0f * (float)i);
        glRotatef(25.0f * (float)i + 10.0f, 0.3f, 1.0f, 0.2f);
        glScalef(0.8f, 0.8f, 0.8f);
        if (lit) conf_sphere(level);
        else conf_sphere_colored(level);
        glPopMatrix();
    }
    /* a far wall behind, crossing the row: the fog saturates on it */
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3ub(220, 210, 90);
    glVertex3f(-9.0f, 1.0f, -24.0f);
    glColor3ub(90, 200, 220);
    glVertex3f(9.0f, 1.3f, -9.0f);
    glColor3ub(200, 80, 160);
    glVertex3f(0.5f, 6.0f, -16.0f);
    glEnd();
}

typedef struct ff_row_frame {
    GLenum mode;
    float a, b;     /* start/end (linear) or density (a) */
    int clear_fog;  /* fog colour = clear colour */
    int lit, flat;
} ff_row_frame;

static void ff_draw_row(const ff_row_frame *f, int w, int h)
{
    ff_begin(w, h);
    conf_clear8(51, 51, 77, 0);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 40.0);
    glEnable(GL_FOG);
    if (f->mode == GL_LINEAR) ff_linear(f->a, f->b);
    else ff_density(f->mode, f->a);
    if (f->clear_fog) ff_fog_color8(51, 51, 77);
    else ff_fog_color8(196, 188, 170);
    ff_sphere_row(f->lit, f->flat, 3);
}

static const ff_row_frame ff_linear_frames[] = {
    { GL_LINEAR, 4.0f, 18.0f, 1, 1, 0 },
    { GL_LINEAR, 0.0f, 12.0f, 0, 0, 0 },
    { GL_LINEAR, 7.0f, 11.0f, 0, 1, 1 },
    { GL_LINEAR, -3.0f, 30.0f, 1, 0, 1 },
};
static const ff_row_frame ff_exp_frames[] = {
    { GL_EXP, 0.05f, 0, 1, 1, 0 },
    { GL_EXP, 0.12f, 0, 0, 0, 0 },
    { GL_EXP, 0.3f, 0, 0, 1, 1 },
    { GL_EXP, 0.75f, 0, 1, 0, 1 },
};
static const ff_row_frame ff_exp2_frames[] = {
    { GL_EXP2, 0.04f, 0, 1, 1, 0 },
    { GL_EXP2, 0.09f, 0, 0, 0, 0 },
    { GL_EXP2, 0.17f, 0, 0, 1, 1 },
    { GL_EXP2, 0.33f, 0, 1, 0, 1 },
};

static void draw_fog_linear_row(int frame, int w, int h) { ff_draw_row(&ff_linear_frames[frame], w, h); }
static void draw_fog_exp_row(int frame, int w, int h) { ff_draw_row(&ff_exp_frames[frame], w, h); }
static void draw_fog_exp2_row(int frame, int w, int h) { ff_draw_row(&ff_exp2_frames[frame], w, h); }

/* ---- fog: lines and points ------------------------------------------------------------- */

static void draw_fog_lines_points(int frame, int w, int h)
{
    static const GLenum modes[3] = { GL_LINEAR, GL_EXP, GL_EXP2 };
    ff_begin(w, h);
    conf_clear8(20, 24, 40, 0);
    conf_perspective(50.0, (double)w / (double)h, 1.0, 40.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    ff_fog_color8(170, 180, 200);
    if (modes[frame] == GL_LINEAR) ff_linear(2.0f, 20.0f);
    else ff_density(modes[frame], modes[frame] == GL_EXP ? 0.14f : 0.09f);
    if (frame == 1) glShadeModel(GL_FLAT);

    /* lines running from near to far, widths 1, 2, 3, 5 */
    for (int k = 0; k < 4; ++k) {
        static const float widths[4] = { 1.0f, 2.0f, 3.0f, 5.0f };
        glLineWidth(widths[k]);
        glBegin(GL_LINES);
        for (int i = 0; i < 3; ++i) {
            float x = -2.3f + 0.37f * (float)(k * 3 + i) + 0.013f;
            glColor3ub((GLubyte)(240 - 40 * i), (GLubyte)(60 + 50 * k), 40);
            glVertex3f(x, -1.7f, -2.1f);
            glColor3ub(40, (GLubyte)(200 - 30 * k), (GLubyte)(230 - 20 * i));
            glVertex3f(x + 0.9f, 0.4f + 0.1f * (float)i, -26.0f);
        }
        glEnd();
    }
    /* a line strip zig-zagging in depth */
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 12; ++i) {
        glColor3ub((GLubyte)(250 - 15 * i), 250, (GLubyte)(30 + 15 * i));
        glVertex3f(-3.0f + 0.55f * (float)i + 0.017f, 1.2f + ((i & 1) ? 0.4f : -0.1f), -3.0f - 1.9f * (float)i);
    }
    glEnd();

    /* points at increasing depth: sizes 1, 3, 6 */
    for (int k = 0; k < 3; ++k) {
        static const float sizes[3] = { 1.0f, 3.0f, 6.0f };
        glPointSize(sizes[k]);
        glBegin(GL_POINTS);
        for (int i = 0; i < 10; ++i) {
            glColor3ub(255, (GLubyte)(90 + 16 * i), (GLubyte)(60 * k + 40));
            glVertex3f(-2.8f + 0.62f * (float)i + 0.031f, 1.9f + 0.55f * (float)k, -2.5f - 2.3f * (float)i);
        }
        glEnd();
    }
}

/* ---- fog: clipped at the near plane ---------------------------------------------------- */

static void draw_fog_clipped_near(int frame, int w, int h)
{
    ff_begin(w, h);
    conf_clear8(90, 110, 140, 0);
    conf_perspective(60.0, (double)w / (double)h, 1.0, 60.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    ff_fog_color8(90, 110, 140);
    if (frame == 0) ff_linear(1.0f, 30.0f);
    else if (frame == 1) ff_density(GL_EXP, 0.09f);
    else ff_density(GL_EXP2, 0.07f);
    if (frame == 2) glShadeModel(GL_FLAT);

    /* a lit floor from behind the eye to far away */
    ff_light_scene();
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int j = 0; j < 8; ++j) {
        float z0 = 6.0f - 7.0f * (float)j, z1 = z0 - 7.0f;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= 6; ++i) {
            float x = -15.0f + 5.0f * (float)i;
            glVertex3f(x, -1.5f, z0);
            glVertex3f(x, -1.5f, z1);
        }
        glEnd();
    }
    glDisable(GL_LIGHTING);
    /* an unlit triangle with one vertex behind the eye */
    glBegin(GL_TRIANGLES);
    glColor3ub(250, 60, 40);
    glVertex3f(-2.0f, -1.0f, 3.0f);
    glColor3ub(40, 250, 60);
    glVertex3f(3.0f, -0.5f, -25.0f);
    glColor3ub(60, 40, 250);
    glVertex3f(-1.0f, 2.5f, -9.0f);
    glEnd();
    /* and one crossing the near plane only */
    glBegin(GL_TRIANGLES);
    glColor3ub(250, 230, 40);
    glVertex3f(1.2f, 0.3f, -0.4f);
    glColor3ub(250, 250, 250);
    glVertex3f(2.6f, 1.6f, -14.0f);
    glColor3ub(40, 220, 230);
    glVertex3f(0.1f, 1.9f, -3.5f);
    glEnd();
}

/* ---- fog: two-sided lighting, separate specular ---------------------------------------- */

static void draw_fog_twoside_sepspec(int frame, int w, int h)
{
    static const float famb[4] = { 0.1f, 0.15f, 0.1f, 1 }, fdif[4] = { 0.3f, 0.8f, 0.35f, 1 };
    static const float bamb[4] = { 0.2f, 0.05f, 0.1f, 1 }, bdif[4] = { 0.8f, 0.25f, 0.6f, 1 };
    static const float spec[4] = { 0.9f, 0.9f, 0.8f, 1 };
    ff_begin(w, h);
    conf_clear8(30, 30, 48, 0);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 30.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, -0.3f, 0.5f, 1.0f, 0.0f);
    glEnable(GL_LIGHT1);
    conf_light_rgb(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.5f, 0.7f, 1);
    conf_light_rgb(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.6f, 0.9f, 1);
    conf_light_pos(GL_LIGHT1, 2.0f, 1.0f, -3.0f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    conf_material(GL_FRONT, famb, fdif, spec, 30.0f);
    conf_material(GL_BACK, bamb, bdif, spec, 12.0f);
    if (frame & 1) glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_FOG);
    if (frame < 2) {
        ff_density(GL_EXP, 0.11f);
        ff_fog_color8(30, 30, 48);
    } else {
        ff_linear(3.0f, 14.0f);
        ff_fog_color8(200, 190, 150);
    }
    for (int i = 0; i < 3; ++i) {
        glPushMatrix();
        glTranslatef(-1.8f + 1.9f * (float)i, 0.1f * (float)i - 0.3f, -4.5f - 3.5f * (float)i);
        glRotatef(-35.0f + 10.0f * (float)i, 1.0f, 0.2f, 0.0f);
        glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
        conf_sphere_open(3, 0.35f); /* the open cap shows the back faces inside */
        glPopMatrix();
    }
}

/* ---- fog: hints ------------------------------------------------------------------------ */

static void draw_fog_hint(int frame, int w, int h)
{
    static const GLenum hints[3] = { GL_NICEST, GL_FASTEST, GL_DONT_CARE };
    static const ff_row_frame f = { GL_EXP2, 0.12f, 0, 0, 1, 0 };
    ff_draw_row(&f, w, h);
    /* the hint set after the fog state, before drawing (the row again, unlit, lower) */
    glHint(GL_FOG_HINT, hints[frame]);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    ff_linear(2.0f, 16.0f);
    glPushMatrix();
    glTranslatef(0.0f, -1.8f, 0.0f);
    for (int i = 0; i < 4; ++i) {
        glPushMatrix();
        glTranslatef(-2.0f + 1.5f * (float)i, 0.0f, -3.5f - 3.5f * (float)i);
        glScalef(0.6f, 0.6f, 0.6f);
        conf_sphere_colored(2);
        glPopMatrix();
    }
    glPopMatrix();
}

/* ---- fog: coordinate source ------------------------------------------------------------ */

/* GL_FOG_COORD_SRC = GL_FOG_COORDINATE with the current fog coordinate left at
 * its default 0: f is the same constant everywhere (linear: end / (end - start),
 * clamped; exp/exp2: 1). Left half: fog coordinate, right half: fragment depth. */
static void draw_fog_coord_src(int frame, int w, int h)
{
    ff_begin(w, h);
    conf_clear8(60, 50, 40, 0);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 40.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    ff_fog_color8(230, 140, 60);
    if (frame == 0) ff_linear(-3.0f, 4.0f);   /* f = 4/7 */
    else if (frame == 1) ff_density(GL_EXP, 2.5f);
    else if (frame == 2) ff_linear(2.0f, 5.0f); /* f = 5/3, clamped to 1 */
    else ff_density(GL_EXP2, 0.9f);
    if (frame == 3) ff_light_scene();
    for (int half = 0; half < 2; ++half) {
        glFogi(GL_FOG_COORD_SRC, half ? GL_FRAGMENT_DEPTH : GL_FOG_COORD);
        for (int i = 0; i < 3; ++i) {
            glPushMatrix();
            glTranslatef(half ? 1.4f : -1.4f, -1.2f + 1.2f * (float)i, -4.0f - 2.5f * (float)i);
            glScalef(0.55f, 0.55f, 0.55f);
            if (frame == 3) conf_sphere(2);
            else conf_sphere_colored(2);
            glPopMatrix();
        }
    }
}

/* ---- fog: NV distance modes ------------------------------------------------------------ */

static void draw_fog_distance_nv(int frame, int w, int h)
{
    static const GLint dist[4] = { FF_EYE_RADIAL_NV, GL_EYE_PLANE, FF_EYE_PLANE_ABSOLUTE_NV, FF_EYE_RADIAL_NV };
    ff_begin(w, h);
    conf_clear8(40, 40, 60, 0);
    conf_perspective(100.0, (double)w / (double)h, 0.5, 30.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    ff_fog_color8(210, 210, 225);
    if (frame == 3) ff_density(GL_EXP2, 0.35f);
    else ff_linear(1.0f, 6.0f);
    /* Frame 1: the wall is drawn in EYE_PLANE_ABSOLUTE_NV and only the spheres in GL_EYE_PLANE. The
     * reference keeps the radial distance when GL_EYE_PLANE follows a draw in EYE_RADIAL_NV (the
     * previous frame on repetition), so GL_EYE_PLANE must follow an absolute-plane draw here. */
    glFogi(FF_FOG_DISTANCE_MODE_NV, frame == 1 ? FF_EYE_PLANE_ABSOLUTE_NV : dist[frame]);
    /* frame 3: the wall is tilted (in its coordinates, not by a rotated modelview: a rotation in
     * this frame changes the reference's later frames by 1 step at a pixel, see the note above) */
    const float tilt = frame == 3 ? 0.36f : 0.0f;
    /* a wall facing the eye at distance 3, wider than the view */
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 8; ++i) {
            float x0 = -8.0f + 2.0f * (float)i, y0 = -6.0f + 2.0f * (float)j;
            int c = (i + j) & 1;
            glColor3ub(c ? 240 : 60, 120, c ? 60 : 240);
            glVertex3f(x0, y0, -3.0f - tilt * x0);
            glVertex3f(x0 + 2.0f, y0, -3.0f - tilt * (x0 + 2.0f));
            glVertex3f(x0 + 2.0f, y0 + 2.0f, -3.0f - tilt * (x0 + 2.0f));
            glColor3ub(c ? 200 : 90, 230, 90);
            glVertex3f(x0, y0, -3.0f - tilt * x0);
            glVertex3f(x0 + 2.0f, y0 + 2.0f, -3.0f - tilt * (x0 + 2.0f));
            glVertex3f(x0, y0 + 2.0f, -3.0f - tilt * x0);
        }
    glEnd();
    /* lit spheres in front of the wall, off axis */
    glFogi(FF_FOG_DISTANCE_MODE_NV, dist[frame]);
    ff_light_scene();
    for (int i = 0; i < 3; ++i) {
        glPushMatrix();
        glTranslatef(-1.9f + 1.9f * (float)i, 0.6f * (float)(i - 1), -1.6f - 0.3f * (float)i);
        glScalef(0.4f, 0.4f, 0.4f);
        conf_sphere(2);
        glPopMatrix();
    }
}

/* ---- fog: display lists and the attribute stack ---------------------------------------- */

static void ff_small_row(float y, int lit)
{
    for (int i = 0; i < 4; ++i) {
        glPushMatrix();
        glTranslatef(-2.1f + 1.4f * (float)i, y, -4.0f - 3.0f * (float)i);
        glScalef(0.5f, 0.5f, 0.5f);
        if (lit) conf_sphere(2);
        else conf_sphere_colored(2);
        glPopMatrix();
    }
}

static void draw_fog_list_attrib(int frame, int w, int h)
{
    GLuint base;
    ff_begin(w, h);
    conf_clear8(51, 51, 77, 0);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 40.0);
    glEnable(GL_DEPTH_TEST);

    base = glGenLists(3);
    /* list 0: the whole fog setup */
    glNewList(base, GL_COMPILE);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 15.0f);
    {
        const float c[4] = { 150.0f / 255.0f, 160.0f / 255.0f, 190.0f / 255.0f, 1.0f };
        glFogfv(GL_FOG_COLOR, c);
    }
    glEndList();
    /* list 1: other fog parameters, and (frame 1) the push compiled in */
    glNewList(base + 1, GL_COMPILE);
    if (frame == 1) glPushAttrib(GL_FOG_BIT);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.2f);
    {
        const GLint c[4] = { 0x7FFFFFFF, 0x20000000, 0x10000000, 0x7FFFFFFF };
        glFogiv(GL_FOG_COLOR, c);
    }
    glEndList();
    glNewList(base + 2, GL_COMPILE);
    if (frame == 1) glPopAttrib();
    glEndList();

    if (frame == 0) glCallList(base);
    else {
        glNewList(base + 2, GL_COMPILE_AND_EXECUTE); /* replaced, executed as compiled */
        glCallList(base);
        glEndList();
    }
    ff_small_row(1.3f, 0); /* linear, list fog */

    if (frame == 0) glPushAttrib(GL_FOG_BIT);
    glCallList(base + 1);
    if (frame == 1) glDisable(GL_FOG); /* pushed too: GL_FOG is in GL_FOG_BIT */
    ff_small_row(-0.1f, 1); /* exp2, reddish (frame 0); no fog (frame 1) */
    if (frame == 0) glPopAttrib();
    else glPopAttrib(); /* the push compiled into list 1 */
    glDisable(GL_LIGHTING);
    ff_small_row(-1.5f, 0); /* the list-0 fog again */
    glDeleteLists(base, 3);
}

/* ---- logic op -------------------------------------------------------------------------- */

/* A coloured background without the logic op: smooth bands, and a clear alpha
 * that is not 0 or 255, so the ops show in every channel. */
static void ff_logic_background(int w, int h)
{
    glClearColor(90.0f / 255.0f, 30.0f / 255.0f, 170.0f / 255.0f, 100.0f / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    conf_ortho_pixels(w, h);
    glBegin(GL_TRIANGLES);
    glColor4ub(250, 20, 20, 200);
    glVertex2f(0.0f, 0.0f);
    glColor4ub(20, 250, 20, 60);
    glVertex2f((float)w, 0.0f);
    glColor4ub(20, 20, 250, 130);
    glVertex2f((float)w, (float)h * 0.6f);
    glColor4ub(255, 255, 0, 255);
    glVertex2f(0.0f, (float)h);
    glColor4ub(0, 255, 255, 10);
    glVertex2f((float)w * 0.7f, (float)h);
    glColor4ub(255, 0, 255, 170);
    glVertex2f((float)w, (float)h * 0.3f);
    glEnd();
}

/* A smooth triangle and a flat square in a 32x32 cell at (x, y), and a rect
 * crossing two cells. */
static void ff_logic_cell(float x, float y, int i)
{
    glBegin(GL_TRIANGLES);
    glColor4ub((GLubyte)(16 * i), 200, 60, 240);
    glVertex2f(x + 2.3f, y + 2.2f);
    glColor4ub(240, (GLubyte)(255 - 16 * i), 120, 30);
    glVertex2f(x + 29.6f, y + 5.4f);
    glColor4ub(30, 90, (GLubyte)(15 * i + 10), 140);
    glVertex2f(x + 12.1f, y + 29.7f);
    glEnd();
    ff_rect8(x + 18.0f, y + 18.0f, x + 30.0f, y + 30.0f, 0xA5, 0x3C, 0x0F, 0xC3);
}

static void draw_logic_op_grid(int frame, int w, int h)
{
    ff_begin(w, h);
    ff_logic_background(w, h);
    glEnable(GL_COLOR_LOGIC_OP);
    for (int i = 0; i < 16; ++i) {
        glLogicOp((GLenum)(GL_CLEAR + i));
        ff_logic_cell((float)(32 * (i % 4)), (float)(32 * (i / 4)), i);
    }
    if (frame == 1) {
        /* XOR rubber bands: the first drawn twice (erased), the second once */
        glLogicOp(GL_XOR);
        for (int pass = 0; pass < 3; ++pass) {
            float x0 = pass < 2 ? 10.3f : 40.4f, y0 = pass < 2 ? 20.6f : 50.3f;
            float x1 = pass < 2 ? 90.2f : 117.6f, y1 = pass < 2 ? 70.7f : 110.4f;
            glColor4ub(255, 255, 255, 255);
            ff_rect8(x0, y0, x1, y0 + 1.0f, 255, 255, 255, 255);
            ff_rect8(x0, y1 - 1.0f, x1, y1, 255, 255, 255, 255);
            ff_rect8(x0, y0 + 1.0f, x0 + 1.0f, y1 - 1.0f, 255, 255, 255, 255);
            ff_rect8(x1 - 1.0f, y0 + 1.0f, x1, y1 - 1.0f, 255, 255, 255, 255);
            /* and a XOR line through it */
            glLineWidth(pass == 2 ? 3.0f : 1.0f);
            glBegin(GL_LINES);
            glVertex2f(x0 + 0.2f, y0 + 0.3f);
            glVertex2f(x1 - 0.3f, y1 - 0.2f);
            glEnd();
        }
    }
}

static void draw_logic_op_blend_mask(int frame, int w, int h)
{
    static const GLboolean masks[4][4] = {
        { 1, 0, 1, 1 }, { 0, 1, 1, 0 }, { 1, 1, 0, 0 }, { 0, 0, 1, 1 },
    };
    ff_begin(w, h);
    ff_logic_background(w, h);
    glEnable(GL_COLOR_LOGIC_OP);
    if (frame == 0 || frame == 2) {
        /* blending on too: the logic op replaces it */
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    for (int i = 0; i < 16; ++i) {
        if (frame >= 1) {
            const GLboolean *m = masks[i % 4];
            glColorMask(m[0], m[1], m[2], m[3]);
        }
        glLogicOp((GLenum)(GL_CLEAR + i));
        ff_logic_cell((float)(32 * (i % 4)), (float)(32 * (i / 4)), i);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* logic op off again: the blend applies */
    glDisable(GL_COLOR_LOGIC_OP);
    ff_rect8(100.2f, 2.3f, 125.7f, 12.6f, 255, 255, 255, 128);
}

static void draw_logic_op_lines_points(int frame, int w, int h)
{
    static const GLenum ops[4] = { GL_XOR, GL_EQUIV, GL_OR_REVERSE, GL_NAND };
    ff_begin(w, h);
    ff_logic_background(w, h);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(ops[frame]);
    for (int k = 0; k < 4; ++k) {
        glLineWidth((float)(1 + 2 * k));
        glBegin(GL_LINES);
        for (int i = 0; i < 4; ++i) {
            glColor4ub((GLubyte)(60 * i + 30), (GLubyte)(200 - 40 * k), 90, 255);
            glVertex2f(4.3f + 30.0f * (float)k, 6.2f + 14.0f * (float)i);
            glColor4ub(200, (GLubyte)(50 * k), (GLubyte)(60 * i), 20);
            glVertex2f(27.6f + 30.0f * (float)k, 12.7f + 14.0f * (float)i + 3.0f * (float)k);
        }
        glEnd();
    }
    for (int k = 0; k < 3; ++k) {
        glPointSize((float)(1 + 3 * k));
        glBegin(GL_POINTS);
        for (int i = 0; i < 8; ++i) {
            glColor4ub((GLubyte)(30 * i), 255, (GLubyte)(80 * k), 170);
            glVertex2f(8.4f + 15.0f * (float)i, 75.3f + 15.0f * (float)k);
        }
        glEnd();
    }
    /* the same line drawn twice with XOR vanishes (frame 0 only leaves the background) */
    glLogicOp(GL_XOR);
    glLineWidth(2.0f);
    for (int pass = 0; pass < 2; ++pass) {
        glBegin(GL_LINES);
        glColor4ub(255, 255, 255, 255);
        glVertex2f(3.3f, 122.4f);
        glVertex2f(124.6f, 118.2f);
        glEnd();
    }
}

/* ---- polygon stipple ------------------------------------------------------------------- */

static void ff_stipple_shapes(void)
{
    /* a convex polygon (6 vertices) */
    glBegin(GL_POLYGON);
    glColor3ub(250, 80, 60);
    glVertex2f(8.3f, 70.2f);
    glColor3ub(240, 220, 50);
    glVertex2f(40.6f, 66.4f);
    glColor3ub(80, 240, 90);
    glVertex2f(58.2f, 90.3f);
    glColor3ub(60, 200, 240);
    glVertex2f(50.4f, 118.7f);
    glColor3ub(120, 80, 250);
    glVertex2f(20.1f, 121.5f);
    glColor3ub(230, 60, 200);
    glVertex2f(4.7f, 98.6f);
    glEnd();
    /* quads with affine colours */
    glBegin(GL_QUADS);
    glColor3ub(255, 128, 0);
    glVertex2f(66.2f, 66.3f);
    glColor3ub(255, 200, 60);
    glVertex2f(122.7f, 66.3f);
    glColor3ub(255, 255, 120);
    glVertex2f(122.7f, 94.4f);
    glColor3ub(255, 183, 60);
    glVertex2f(66.2f, 94.4f);
    glColor3ub(40, 90, 200);
    glVertex2f(70.4f, 98.2f);
    glColor3ub(40, 160, 200);
    glVertex2f(118.3f, 98.2f);
    glColor3ub(40, 160, 250);
    glVertex2f(118.3f, 124.6f);
    glColor3ub(40, 90, 250);
    glVertex2f(70.4f, 124.6f);
    glEnd();
    /* a triangle strip, a wave */
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 10; ++i) {
        float x = 4.2f + 11.9f * (float)i;
        float dy = (i & 1) ? 6.0f : 0.0f;
        glColor3ub((GLubyte)(25 * i), 230, (GLubyte)(250 - 25 * i));
        glVertex2f(x, 34.1f + dy);
        glColor3ub(230, (GLubyte)(25 * i), 120);
        glVertex2f(x, 58.3f + dy);
    }
    glEnd();
    /* a fan */
    glBegin(GL_TRIANGLE_FAN);
    glColor3ub(255, 255, 255);
    glVertex2f(64.3f, 16.2f);
    for (int i = 0; i <= 8; ++i) {
        float a = 0.39269908f * (float)i;
        float c = cosf(a), s = sinf(a); /* the same object file on both sides: the same values */
        glColor3ub((GLubyte)(30 * i), 60, (GLubyte)(240 - 25 * i));
        glVertex2f(64.3f + 58.0f * c, 16.2f + 14.0f * s);
    }
    glEnd();
}

static void draw_stipple_beetle(int frame, int w, int h)
{
    ff_begin(w, h);
    conf_clear8(30, 40, 30, 255);
    conf_ortho_pixels(w, h);
    glPolygonStipple(ff_beetle);
    glEnable(GL_POLYGON_STIPPLE);
    if (frame == 1) {
        glShadeModel(GL_FLAT);
        glEnable(GL_DEPTH_TEST);
        glTranslatef(0.0f, 0.0f, 0.3f);
        /* an unstippled slanted quad first: the stippled shapes depth-test against it */
        glDisable(GL_POLYGON_STIPPLE);
        glBegin(GL_TRIANGLES);
        glColor3ub(70, 70, 90);
        glVertex3f(0.0f, 0.0f, -0.9f);
        glVertex3f(128.0f, 0.0f, 0.9f);
        glVertex3f(128.0f, 128.0f, -0.9f);
        glEnd();
        glEnable(GL_POLYGON_STIPPLE);
    }
    ff_stipple_shapes();
    if (frame == 1) {
        /* an inverted pattern over the same polygon: the two together fill it */
        GLubyte inv[128];
        for (int i = 0; i < 128; ++i) inv[i] = (GLubyte)~ff_beetle[i];
        glPolygonStipple(inv);
        glDepthFunc(GL_LEQUAL);
        ff_rect8(6.2f, 2.1f, 30.4f, 30.3f, 255, 255, 255, 255);
        glPolygonStipple(ff_beetle);
        ff_rect8(6.2f, 2.1f, 30.4f, 30.3f, 250, 60, 60, 255);
    }
}

static void draw_stipple_unfilled(int frame, int w, int h)
{
    ff_begin(w, h);
    conf_clear8(30, 40, 30, 0);
    conf_ortho_pixels(w, h);
    glPolygonStipple(ff_checker);
    glEnable(GL_POLYGON_STIPPLE);
    if (frame == 0) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    } else if (frame == 1) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glPointSize(2.0f);
    } else {
        /* front filled (stippled), back as lines (not stippled): the strip and fan
         * have both facings once the quads are drawn clockwise */
        glPolygonMode(GL_FRONT, GL_FILL);
        glPolygonMode(GL_BACK, GL_LINE);
        glFrontFace(GL_CW);
    }
    ff_stipple_shapes();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glFrontFace(GL_CCW);
    ff_rect8(96.3f, 4.2f, 124.6f, 30.5f, 200, 200, 255, 255); /* stippled, for comparison */
}

static void draw_stipple_twoside(int frame, int w, int h)
{
    static const float famb[4] = { 0.1f, 0.1f, 0.15f, 1 }, fdif[4] = { 0.3f, 0.5f, 0.9f, 1 };
    static const float bamb[4] = { 0.2f, 0.1f, 0.0f, 1 }, bdif[4] = { 0.9f, 0.6f, 0.1f, 1 };
    static const float spec[4] = { 0.7f, 0.7f, 0.7f, 1 };
    ff_begin(w, h);
    conf_clear8(20, 20, 30, 0);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 20.0);
    glPolygonStipple(frame == 1 ? ff_stripes : ff_beetle);
    glEnable(GL_POLYGON_STIPPLE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.2f, 0.6f, 1.0f, 0.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    conf_material(GL_FRONT, famb, fdif, spec, 20.0f);
    conf_material(GL_BACK, bamb, bdif, spec, 8.0f);
    if (frame == 1) glShadeModel(GL_FLAT);
    glTranslatef(-0.9f, 0.0f, -4.5f);
    glRotatef(-40.0f, 1.0f, 0.3f, 0.0f);
    conf_sphere_open(3, 0.3f);
    glLoadIdentity();
    glTranslatef(1.1f, 0.2f, -5.0f);
    glRotatef(70.0f, 0.0f, 1.0f, 0.1f); /* a strip seen from both sides as it turns */
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 8; ++i) {
        float x = -1.0f + 0.25f * (float)i;
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(x, -1.2f, (i & 1) ? 0.2f : -0.2f);
        glVertex3f(x, 1.2f, (i & 1) ? -0.3f : 0.3f);
    }
    glEnd();
}

static void draw_stipple_odd_size(int frame, int w, int h)
{
    ff_begin(w, h);
    conf_clear8(10, 10, 10, 0);
    glPolygonStipple(ff_beetle);
    glEnable(GL_POLYGON_STIPPLE);
    if (frame == 1) glViewport(13, 7, w - 20, h - 17); /* the pattern stays on the window */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor3ub(240, 200, 40);
    glVertex2f(-2.3f, -2.1f);
    glColor3ub(40, 200, 240);
    glVertex2f((float)w + 2.4f, -2.2f);
    glColor3ub(240, 40, 200);
    glVertex2f((float)w + 2.1f, (float)h + 2.7f);
    glColor3ub(240, 200, 40);
    glVertex2f(-2.3f, -2.1f);
    glColor3ub(240, 40, 200);
    glVertex2f((float)w + 2.1f, (float)h + 2.7f);
    glColor3ub(200, 240, 200);
    glVertex2f(-2.6f, (float)h + 2.3f);
    glEnd();
    glPolygonStipple(ff_checker);
    ff_rect8(30.3f, 20.2f, 70.6f, 50.4f, 255, 255, 255, 255);
}

static void draw_stipple_list_attrib(int frame, int w, int h)
{
    GLuint base;
    GLubyte pattern[128];
    ff_begin(w, h);
    conf_clear8(30, 30, 50, 0);
    conf_ortho_pixels(w, h);
    for (int i = 0; i < 128; ++i) pattern[i] = ff_beetle[i];
    base = glGenLists(2);
    glNewList(base, GL_COMPILE);
    if (frame == 1) glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE); /* not compiled: acts now */
    glPolygonStipple(pattern);  /* the list holds a copy, unpacked at compile time */
    glEnable(GL_POLYGON_STIPPLE);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    for (int i = 0; i < 128; ++i) pattern[i] = 0;
    glNewList(base + 1, GL_COMPILE);
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPolygonStipple(ff_checker);
    glEndList();

    glPolygonStipple(ff_stripes); /* replaced by the list */
    glCallList(base);
    ff_rect8(4.2f, 4.3f, 60.6f, 60.1f, 250, 90, 70, 255);     /* beetle */

    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPolygonStipple(ff_stripes);
    ff_rect8(66.2f, 4.3f, 124.6f, 60.1f, 90, 250, 70, 255);   /* stripes */
    glPopAttrib();
    ff_rect8(4.2f, 66.3f, 60.6f, 124.1f, 70, 90, 250, 255);   /* beetle again */

    glCallList(base + 1);                                     /* push + checker */
    ff_rect8(66.2f, 66.3f, 124.6f, 94.1f, 250, 250, 70, 255); /* checker */
    if (frame == 1) glPushAttrib(GL_ENABLE_BIT);
    glPopAttrib();                                            /* frame 1: pops the enable */
    if (frame == 1) {
        ff_rect8(66.2f, 98.3f, 124.6f, 124.1f, 250, 70, 250, 255); /* checker, still enabled */
        glPopAttrib();                                             /* the stipple push */
        glDisable(GL_POLYGON_STIPPLE);
        ff_rect8(28.2f, 56.3f, 36.6f, 70.1f, 255, 255, 255, 255);   /* not stippled */
        glEnable(GL_POLYGON_STIPPLE);
    }
    ff_rect8(90.2f, 40.3f, 100.6f, 80.1f, 200, 200, 200, 255); /* beetle */
    glDeleteLists(base, 2);
}

/* ---- fog + stipple + logic op together ------------------------------------------------- */

static void draw_fog_stipple_logic(int frame, int w, int h)
{
    ff_begin(w, h);
    conf_clear8(51, 51, 77, 0);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 40.0);
    glEnable(GL_FOG);
    ff_fog_color8(51, 51, 77);
    ff_density(GL_EXP, 0.1f);
    ff_sphere_row(1, 0, 2);
    glPolygonStipple(ff_beetle);
    glEnable(GL_POLYGON_STIPPLE);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(frame == 0 ? GL_XOR : GL_AND_INVERTED);
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3ub(250, 250, 60);
    glVertex3f(-3.0f, -2.0f, -3.5f);
    glColor3ub(60, 250, 250);
    glVertex3f(3.5f, -1.5f, -18.0f);
    glColor3ub(250, 60, 250);
    glVertex3f(0.0f, 2.5f, -8.0f);
    glEnd();
}

const conf_scene conf_scenes_fog_fragment[] = {
    { .name = "fog_linear_row", .width = 160, .height = 96, .frames = 4, .draw = draw_fog_linear_row,
      .desc = "five spheres 4..16 away and a far triangle, linear fog start/end 4/18, 0/12, 7/11, -3/30; fog colour = "
              "clear colour (frames 0, 3) or not; lit / unlit, smooth / flat, depth test" },
    { .name = "fog_exp_row", .width = 160, .height = 96, .frames = 4, .draw = draw_fog_exp_row,
      .desc = "the sphere row under GL_EXP fog, densities 0.05, 0.12, 0.3, 0.75, lit / unlit, smooth / flat" },
    { .name = "fog_exp2_row", .width = 160, .height = 96, .frames = 4, .draw = draw_fog_exp2_row,
      .desc = "the sphere row under GL_EXP2 fog, densities 0.04, 0.09, 0.17, 0.33, lit / unlit, smooth / flat" },
    { .name = "fog_lines_points", .width = 128, .height = 112, .frames = 3, .draw = draw_fog_lines_points,
      .desc = "lines 1..5 px wide and a line strip running into the distance, points of size 1, 3, 6 at increasing "
              "depth; linear / exp (flat) / exp2 fog" },
    { .name = "fog_clipped_near", .width = 128, .height = 96, .frames = 3, .draw = draw_fog_clipped_near,
      .desc = "a lit floor from behind the eye to 50 away, a triangle with a vertex behind the eye and one crossing "
              "only the near plane: fog from the clipped vertices; linear / exp / exp2 (flat)" },
    { .name = "fog_twoside_sepspec", .width = 144, .height = 96, .frames = 4, .draw = draw_fog_twoside_sepspec,
      .desc = "open spheres (insides: back material) with two-sided lighting, a directional and a positional light; "
              "single / separate specular; exp fog = clear colour, then linear fog in another colour" },
    { .name = "fog_hint", .width = 160, .height = 96, .frames = 3, .draw = draw_fog_hint,
      .desc = "GL_FOG_HINT NICEST / FASTEST / DONT_CARE over exp2 and linear fog: the reference ignores the hint, "
              "so the three frames are equal" },
    { .name = "fog_coord_src", .width = 128, .height = 96, .frames = 4, .draw = draw_fog_coord_src,
      .desc = "GL_FOG_COORD_SRC = GL_FOG_COORDINATE with the default coordinate 0 (left: constant f = 4/7, 1, 1 "
              "clamped, 1) beside GL_FRAGMENT_DEPTH (right); linear / exp / linear / exp2 lit" },
    { .name = "fog_distance_nv", .width = 128, .height = 96, .frames = 4, .draw = draw_fog_distance_nv,
      .desc = "glFogi(GL_FOG_DISTANCE_MODE_NV): EYE_RADIAL_NV (rings on a wall facing the eye under a 100-degree "
              "view), EYE_PLANE, EYE_PLANE_ABSOLUTE_NV; radial exp2 on a tilted wall" },
    { .name = "fog_list_attrib", .width = 128, .height = 112, .frames = 2, .draw = draw_fog_list_attrib,
      .desc = "fog enable/mode/start/end/colour compiled into a list, glFogiv colour in a list, glPushAttrib(GL_FOG_BIT) "
              "around a change and a disable (frame 1: push and pop compiled into lists, a list compiled and executed)" },
    { .name = "fog_stipple_logic", .width = 128, .height = 96, .frames = 2, .draw = draw_fog_stipple_logic,
      .desc = "exp-fogged lit sphere row, then a fogged beetle-stippled triangle drawn with GL_XOR / GL_AND_INVERTED" },
    { .name = "logic_op_grid", .width = 128, .height = 128, .frames = 2, .draw = draw_logic_op_grid,
      .desc = "the 16 logic ops (GL_CLEAR bottom-left .. GL_SET top-right), a smooth triangle and a flat square per "
              "cell over a smooth background, clear alpha 100; frame 1: XOR rubber band drawn twice (erased) and once" },
    { .name = "logic_op_blend_mask", .width = 128, .height = 128, .frames = 3, .draw = draw_logic_op_blend_mask,
      .desc = "the 16 ops with GL_BLEND also on (the logic op wins, frames 0 and 2), under four colour masks "
              "(frames 1, 2); a blended rect after the logic op is disabled" },
    { .name = "logic_op_lines_points", .width = 128, .height = 128, .frames = 4, .draw = draw_logic_op_lines_points,
      .desc = "lines 1..7 px and points 1..7 px under XOR / EQUIV / OR_REVERSE / NAND, and a XOR line drawn twice" },
    { .name = "stipple_beetle", .width = 128, .height = 128, .frames = 2, .draw = draw_stipple_beetle,
      .desc = "a 32x32 beetle stipple on a polygon, quads, a triangle strip and a fan, smooth; frame 1 flat over a "
              "depth-tested slanted triangle, the inverted pattern and the pattern together filling a rect" },
    { .name = "stipple_unfilled", .width = 128, .height = 128, .frames = 3, .draw = draw_stipple_unfilled,
      .desc = "stipple enabled with GL_LINE / GL_POINT polygon modes (not stippled), front fill + back line (frame 2)" },
    { .name = "stipple_twoside", .width = 128, .height = 96, .frames = 2, .draw = draw_stipple_twoside,
      .desc = "an open sphere and a twisted strip, two-sided lighting (back material inside), stippled; "
              "frame 1 flat with a stripe pattern" },
    { .name = "stipple_odd_size", .width = 100, .height = 75, .frames = 2, .draw = draw_stipple_odd_size,
      .desc = "100x75 drawable (not a multiple of 32) filled through the beetle and a checker pattern; frame 1 an "
              "offset viewport: the pattern stays anchored to the window" },
    { .name = "stipple_list_attrib", .width = 128, .height = 128, .frames = 2, .draw = draw_stipple_list_attrib,
      .desc = "pattern and enable compiled into a list (the array overwritten after), glPushAttrib("
              "GL_POLYGON_STIPPLE_BIT) immediate and compiled; frame 1 LSB_FIRST at compile time, nested ENABLE push" },
    CONF_END
};
