/* Draw functions of pending scenes stay compiled (their table entries are #if 0). */
#pragma GCC diagnostic ignored "-Wunused-function"
/* The accumulation buffer and glDrawBuffer / glReadBuffer.
 *
 * Accumulation (contexts created with an accumulation buffer, .accum_bits):
 * scene antialiasing by 8 jittered passes, first by moving the objects a
 * fraction of a pixel (the Red Book's accanti.c) and then by jittering the
 * perspective projection (accpersp.c); depth of field by jittering the eye
 * around a focal plane (dof.c); a motion-blur trail that decays by GL_MULT;
 * every operation with factors below 0, above 1 and without a short binary
 * expansion, shown through GL_RETURN with several factors into the quadrants;
 * GL_RETURN under colour masks and scissor boxes; scissored accumulation
 * clears; values past ±1 (Mesa's 16-bit buffer wraps around); glAccum and
 * glClearAccum compiled into a display list; glPushAttrib(GL_ACCUM_BUFFER_BIT
 * | GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT).
 * Buffers: glDrawBuffer(GL_NONE) (a depth-only pass, then GL_EQUAL shading),
 * GL_BACK / GL_FRONT_AND_BACK / GL_LEFT on the single-buffered drawable,
 * glReadBuffer(GL_NONE) (GL_LOAD reads nothing). (Names of buffers the drawable
 * lacks are errors: tests/differential/accum_test.cpp checks them; scenes must not raise errors.)
 *
 * conf_begin() does not know these state groups: acc_begin() resets them, so
 * each frame sets everything it relies on, and clears the accumulation buffer
 * before it uses it. */
#include "common.h"

#include <math.h>
#include <stddef.h>

/* Eight sub-pixel sample offsets spread over the pixel (the Red Book's jitter
 * table for 8 samples). */
static const float acc_jitter8[8][2] = {
    { -0.334818f, 0.435331f }, { 0.286438f, -0.393495f }, { 0.459462f, 0.141540f }, { -0.414498f, -0.192829f },
    { -0.183790f, 0.082102f }, { -0.079263f, -0.317383f }, { 0.102254f, 0.299133f }, { 0.164216f, -0.054399f },
};

static void acc_begin(int w, int h)
{
    conf_begin(w, h);
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    glClearAccum(0, 0, 0, 0);
}

static void acc_light(void)
{
    static const float amb[4] = { 0.1f, 0.1f, 0.1f, 1 }, dif[4] = { 0.9f, 0.9f, 0.85f, 1 };
    static const float spe[4] = { 1, 1, 1, 1 }, pos[4] = { 0.3f, 0.6f, 1.0f, 0 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spe);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

static void acc_mat(float r, float g, float b)
{
    const float amb[4] = { r * 0.3f, g * 0.3f, b * 0.3f, 1 }, dif[4] = { r, g, b, 1 }, spe[4] = { 0.6f, 0.6f, 0.6f, 1 };
    conf_material(GL_FRONT_AND_BACK, amb, dif, spe, 40.0f);
}

/* A torus, a sphere and a cube, in a row (modelview current). */
static void acc_objects(void)
{
    glPushMatrix();
    glTranslatef(-0.8f, -0.35f, 0.0f);
    glRotatef(70.0f, 1, 0, 0);
    acc_mat(0.9f, 0.4f, 0.2f);
    conf_torus(0.45f, 0.16f, 24, 12);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.55f, 0.45f, -0.4f);
    glScalef(0.5f, 0.5f, 0.5f);
    acc_mat(0.3f, 0.8f, 0.4f);
    conf_sphere(3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.6f, -0.55f, 0.3f);
    glRotatef(35.0f, 1, 1, 0);
    glScalef(0.6f, 0.6f, 0.6f);
    acc_mat(0.3f, 0.4f, 0.95f);
    conf_cube_triangles();
    glPopMatrix();
}

/* A frustum moved by (pixdx, pixdy) pixels and its eye by (eyedx, eyedy) in the
 * plane at distance `focus` (which stays fixed), as the Red Book's accFrustum. */
static void acc_frustum(double l, double r, double b, double t, double n, double f, double pixdx, double pixdy,
                        double eyedx, double eyedy, double focus, int w, int h)
{
    const double dx = -(pixdx * (r - l) / w + eyedx * n / focus);
    const double dy = -(pixdy * (t - b) / h + eyedy * n / focus);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(l + dx, r + dx, b + dy, t + dy, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef((float)-eyedx, (float)-eyedy, 0.0f);
}

static void acc_perspective(double fovy, double aspect, double n, double f, double pixdx, double pixdy,
                            double eyedx, double eyedy, double focus, int w, int h)
{
    const double top = n * tan(fovy * 3.14159265358979323846 / 360.0), right = top * aspect;
    acc_frustum(-right, right, -top, top, n, f, pixdx, pixdy, eyedx, eyedy, focus, w, h);
}

/* accanti.c: the objects under an ortho projection, moved by each jitter
 * offset (scaled from pixels to object units), each pass added with 1/8. */
static void draw_antialias_jitter(int frame, int w, int h)
{
    acc_begin(w, h);
    acc_light();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.6, 1.6, -1.2, 1.2, -3, 3);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_ACCUM_BUFFER_BIT);
    const int passes = frame == 0 ? 8 : 4;
    for (int j = 0; j < passes; ++j) {
        conf_clear8(26, 26, 51, 255);
        glLoadIdentity();
        glTranslatef(acc_jitter8[j][0] * 3.2f / (float)w, acc_jitter8[j][1] * 2.4f / (float)h, 0.0f);
        glRotatef(20.0f, 0, 1, 0);
        acc_objects();
        glAccum(GL_ACCUM, 1.0f / (float)passes);
    }
    glAccum(GL_RETURN, 1.0f);
}

/* accpersp.c: the projection itself jittered by sub-pixel offsets. */
static void draw_antialias_persp(int frame, int w, int h)
{
    acc_begin(w, h);
    acc_light();
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int j = 0; j < 8; ++j) {
        conf_clear8(20, 30, 40, 255);
        acc_perspective(45.0, (double)w / h, 1.0, 15.0, acc_jitter8[j][0], acc_jitter8[j][1], 0.0, 0.0, 1.0, w, h);
        glTranslatef(0.0f, 0.0f, -4.2f);
        glRotatef(frame ? -25.0f : 15.0f, 0, 1, 0);
        acc_objects();
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
}

/* dof.c: the eye jittered around the focal plane at z = -5; objects in front of
 * and behind it blur, the one on it stays sharp. */
static void draw_depth_of_field(int frame, int w, int h)
{
    acc_begin(w, h);
    acc_light();
    glClear(GL_ACCUM_BUFFER_BIT);
    const double focus = frame == 0 ? 5.0 : 7.0;
    for (int j = 0; j < 8; ++j) {
        conf_clear8(0, 0, 0, 255);
        acc_perspective(45.0, (double)w / h, 1.0, 15.0, 0.0, 0.0, 0.33 * acc_jitter8[j][0], 0.33 * acc_jitter8[j][1],
                        focus, w, h);
        for (int k = 0; k < 5; ++k) {
            glPushMatrix();
            glTranslatef(-1.8f + 0.9f * (float)k, -0.3f + 0.15f * (float)k, -3.0f - 1.6f * (float)k);
            glScalef(0.45f, 0.45f, 0.45f);
            acc_mat(0.2f + 0.18f * (float)k, 0.9f - 0.15f * (float)k, 0.5f);
            conf_sphere(3);
            glPopMatrix();
        }
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
}

/* A motion-blur trail: each step decays what was accumulated (GL_MULT) and adds
 * the object at its new position. */
static void draw_motion_decay(int frame, int w, int h)
{
    acc_begin(w, h);
    acc_light();
    conf_perspective(40.0, (double)w / h, 1.0, 12.0);
    glClear(GL_ACCUM_BUFFER_BIT);
    const float decay = frame == 0 ? 0.7f : 0.55f;
    for (int k = 0; k < 10; ++k) {
        conf_clear8(0, 0, 0, 0);
        glLoadIdentity();
        glTranslatef(-1.8f + 0.38f * (float)k, 0.7f * sinf(0.6f * (float)k), -5.0f);
        glRotatef(25.0f * (float)k, 0.3f, 1, 0);
        acc_mat(0.95f, 0.75f - 0.05f * (float)k, 0.2f + 0.07f * (float)k);
        glScalef(0.5f, 0.5f, 0.5f);
        conf_cube_triangles();
        glAccum(GL_MULT, decay);
        glAccum(GL_ACCUM, 1.0f - decay);
    }
    glAccum(GL_RETURN, 1.0f + (float)frame * 0.4f);
}

/* Colour bands (red, green, blue, alpha ramps) to load into the accumulation buffer. */
static void acc_ramps(int w, int h)
{
    conf_ortho_pixels(w, h);
    glBegin(GL_QUADS);
    glColor4f(0, 0, 0, 0);
    glVertex2f(0, 0);
    glColor4f(1, 0.2f, 0.9f, 1);
    glVertex2f((float)w, 0);
    glColor4f(0.1f, 1, 0.6f, 0.5f);
    glVertex2f((float)w, (float)h);
    glColor4f(0.7f, 0.3f, 1, 0.25f);
    glVertex2f(0, (float)h);
    glEnd();
}

/* GL_RETURN with four factors into the four quadrants. */
static void acc_reveal(int w, int h, float f0, float f1, float f2, float f3)
{
    const float f[4] = { f0, f1, f2, f3 };
    glEnable(GL_SCISSOR_TEST);
    for (int q = 0; q < 4; ++q) {
        glScissor((q & 1) * w / 2, (q >> 1) * h / 2, w / 2, h / 2);
        glAccum(GL_RETURN, f[q]);
    }
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, w, h);
}

/* Every operation with odd, negative and large factors (frame per sequence). */
static void draw_operations(int frame, int w, int h)
{
    acc_begin(w, h);
    conf_clear8(40, 40, 40, 255);
    glClear(GL_ACCUM_BUFFER_BIT);
    acc_ramps(w, h);
    switch (frame) {
    case 0: /* LOAD 1/3, ACCUM 0.45, MULT 1.7 */
        glAccum(GL_LOAD, 1.0f / 3.0f);
        glAccum(GL_ACCUM, 0.45f);
        glAccum(GL_MULT, 1.7f);
        acc_reveal(w, h, 1.0f, 0.6f, 1.9f, 0.333f);
        break;
    case 1: /* negative LOAD, ADD a bias: RETURN with negative factors shows it */
        glAccum(GL_LOAD, -0.8f);
        glAccum(GL_ADD, 0.3f);
        acc_reveal(w, h, -1.0f, -0.5f, 1.0f, -3.0f);
        break;
    case 2: /* LOAD 0.1 then MULT by 9.99, ADD -0.05 */
        glAccum(GL_LOAD, 0.1f);
        glAccum(GL_MULT, 9.99f);
        glAccum(GL_ADD, -0.05f);
        acc_reveal(w, h, 1.0f, 0.75f, 0.5f, 1.2f);
        break;
    default: /* tiny factors: truncation toward zero */
        glAccum(GL_LOAD, 0.01f);
        glAccum(GL_ACCUM, 0.013f);
        acc_reveal(w, h, 50.0f, 37.0f, 99.0f, 12.5f);
        break;
    }
}

/* Values past +1 wrap around in Mesa's 16-bit buffer (the GL leaves overflow undefined). */
static void draw_wraparound(int frame, int w, int h)
{
    acc_begin(w, h);
    conf_clear8(0, 0, 0, 255);
    glClear(GL_ACCUM_BUFFER_BIT);
    acc_ramps(w, h);
    glAccum(GL_LOAD, 0.7f);
    glAccum(GL_ACCUM, frame == 0 ? 0.8f : 1.0f);
    glAccum(GL_ADD, 0.25f);
    acc_reveal(w, h, 1.0f, 0.5f, -1.0f, 0.25f);
}

/* GL_RETURN under each colour mask into scissored bands; scissored accumulation clears. */
static void draw_mask_scissor(int frame, int w, int h)
{
    (void)frame;
    acc_begin(w, h);
    conf_clear8(20, 20, 20, 255);
    glClearAccum(0.9f, -0.2f, 0.4f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    acc_ramps(w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(w / 8, h / 8, w / 2, h / 2);
    glAccum(GL_LOAD, 0.95f); /* only inside the box: the clear value stays outside */
    glClearAccum(0.2f, 0.7f, -1.0f, 0.5f);
    glScissor(w / 2, h / 3, w / 3, h / 2);
    glClear(GL_ACCUM_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.35f, 0.35f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (int m = 0; m < 16; ++m) {
        glScissor((m % 4) * w / 4, (m / 4) * h / 4, w / 4 - 1, h / 4 - 1);
        glColorMask((GLboolean)(m & 1), (GLboolean)((m >> 1) & 1), (GLboolean)((m >> 2) & 1), (GLboolean)((m >> 3) & 1));
        glAccum(GL_RETURN, 1.0f);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
}

/* glAccum and glClearAccum compiled into a list; glPushAttrib of the accumulation
 * clear value, the draw buffer and the read buffer. */
static void draw_lists_attrib(int frame, int w, int h)
{
    acc_begin(w, h);
    conf_clear8(30, 10, 10, 255);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glClearAccum(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_ACCUM, 0.6f);
    glAccum(GL_MULT, frame == 0 ? 1.3f : 0.8f);
    glEndList();
    acc_ramps(w, h);
    glCallList(list);
    glPushAttrib(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT);
    glClearAccum(1, 0, 0, 1);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    glAccum(GL_RETURN, 1.0f); /* no colour buffer: nothing happens */
    glPopAttrib();            /* clear value (0.1, 0.2, 0.3, 1), GL_FRONT, GL_FRONT */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, w, h / 2);
    glClear(GL_ACCUM_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1.0f);
    glDeleteLists(list, 1);
}

/* glDrawBuffer(GL_NONE): a depth-only pass, then the colour pass with GL_EQUAL;
 * GL_BACK, GL_FRONT_AND_BACK and GL_LEFT all draw into the one (front) buffer. */
static void draw_draw_buffers(int frame, int w, int h)
{
    acc_begin(w, h);
    acc_light();
    conf_clear8(10, 40, 60, 255);
    conf_perspective(45.0, (double)w / h, 1.0, 12.0);
    glTranslatef(0, 0, -4.0f);
    glRotatef(30.0f, 1, 1, 0);
    glDrawBuffer(GL_NONE);
    acc_objects(); /* depth only */
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT); /* no colour buffer: nothing cleared */
    static const GLenum names[4] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT };
    glDrawBuffer(names[frame]);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    acc_objects();
    glDepthMask(GL_TRUE);
}

/* glReadBuffer: GL_NONE makes GL_LOAD / GL_ACCUM read nothing; GL_BACK and
 * GL_FRONT_AND_BACK read the front buffer. */
static void draw_read_buffers(int frame, int w, int h)
{
    acc_begin(w, h);
    conf_clear8(60, 20, 80, 255);
    glClearAccum(0.25f, 0.5f, 0.75f, 1);
    glClear(GL_ACCUM_BUFFER_BIT);
    acc_ramps(w, h);
    static const GLenum names[3] = { GL_NONE, GL_BACK, GL_FRONT_AND_BACK };
    glReadBuffer(names[frame]);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, w / 2, h);
    glAccum(GL_LOAD, 0.8f);
    glScissor(w / 2, 0, w - w / 2, h);
    glAccum(GL_ACCUM, -0.4f);
    glDisable(GL_SCISSOR_TEST);
    conf_clear8(0, 0, 0, 255);
    glAccum(GL_RETURN, 1.0f);
}

const conf_scene conf_scenes_accum_buffers[] = {
    { .name = "accum_antialias_jitter", .width = 160, .height = 120, .frames = 2, .accum_bits = 16,
      .draw = draw_antialias_jitter,
      .desc = "accanti.c: a lit torus, sphere and cube under glOrtho, moved by 8 sub-pixel jitter offsets, each pass "
              "GL_ACCUM 1/8, then GL_RETURN 1 (frame 1: 4 passes of 1/4)" },
    { .name = "accum_antialias_persp", .width = 160, .height = 120, .frames = 2, .accum_bits = 16,
      .draw = draw_antialias_persp,
      .desc = "accpersp.c: the perspective frustum jittered by 8 sub-pixel offsets, GL_ACCUM 0.125 per pass" },
    { .name = "accum_depth_of_field", .width = 160, .height = 120, .frames = 2, .accum_bits = 16,
      .draw = draw_depth_of_field,
      .desc = "dof.c: 5 spheres at increasing depth, the eye jittered around the focal plane at 5 (frame 1: 7) "
              "over 8 passes: near and far spheres blur" },
    { .name = "accum_motion_decay", .width = 160, .height = 120, .frames = 2, .accum_bits = 16,
      .draw = draw_motion_decay,
      .desc = "a motion-blur trail: 10 steps of GL_MULT 0.7 (frame 1: 0.55) then GL_ACCUM 0.3 of the moved cube, "
              "GL_RETURN 1 (frame 1: 1.4)" },
    { .name = "accum_operations", .width = 96, .height = 96, .frames = 4, .accum_bits = 16, .draw = draw_operations,
      .desc = "colour ramps through LOAD/ACCUM/MULT/ADD with factors 1/3, 0.45, 1.7, -0.8, 0.3, 9.99, -0.05, 0.01, "
              "0.013, shown by GL_RETURN with four factors (negative, > 1) into the quadrants" },
    { .name = "accum_wraparound", .width = 96, .height = 96, .frames = 2, .accum_bits = 16, .draw = draw_wraparound,
      .desc = "LOAD 0.7 + ACCUM 0.8 (frame 1: 1.0) + ADD 0.25 of colour ramps: sums past 1 in the 16-bit buffer",
      .mesa_note = "the GL leaves accumulation overflow undefined; Mesa's RGBA16 buffer is not saturated, so sums "
                   "past 1 wrap around to negative values (the dark bands)" },
    { .name = "accum_return_mask_scissor", .width = 128, .height = 96, .accum_bits = 16, .draw = draw_mask_scissor,
      .desc = "GL_LOAD inside a scissor box over a cleared buffer, a second scissored accumulation clear, then "
              "GL_RETURN under each of the 16 colour masks into a 4x4 grid of scissor boxes" },
#if 0  /* pending: Mesa's own frame is not repeatable; see issue 5 */
    { .name = "accum_lists_attrib", .width = 96, .height = 96, .frames = 2, .accum_bits = 16,
      .draw = draw_lists_attrib,
      .desc = "glClearAccum/glClear/glAccum compiled into a list (MULT 1.3, frame 1: 0.8), then glPushAttrib("
              "ACCUM | COLOR_BUFFER | PIXEL_MODE) around glClearAccum, glDrawBuffer(GL_NONE), glReadBuffer(GL_NONE)" },
#endif
    { .name = "buffers_draw_buffer", .width = 128, .height = 96, .frames = 4, .draw = draw_draw_buffers,
      .desc = "glDrawBuffer(GL_NONE) depth-only pre-pass (and a clear that clears nothing), then GL_EQUAL shading "
              "with GL_FRONT / GL_BACK / GL_FRONT_AND_BACK / GL_LEFT (all the one front buffer)" },
    { .name = "buffers_read_buffer", .width = 96, .height = 64, .frames = 3, .accum_bits = 16,
      .draw = draw_read_buffers,
      .desc = "glReadBuffer GL_NONE (GL_LOAD and GL_ACCUM read nothing) / GL_BACK / GL_FRONT_AND_BACK (the front "
              "buffer)" },
    CONF_END
};
