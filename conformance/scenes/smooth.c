/* Antialiased lines and points, polygon smoothing and the smooth hints.
 *
 * Smooth lines: a star of lines at many angles in widths 1, 1.5, 2, 3.5 and 5 with
 * blending (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, as the Red Book's aaline.c) and
 * without (the coverage lands in the alpha channel), strips and loops, segments
 * shorter than a pixel and of zero length, lines leaving the viewport (clipped)
 * and the scissor box, lines in perspective against a depth-tested floor, flat and
 * smooth shading, lit lines with two-sided lighting, alpha test and fog, line
 * stipple with smooth lines, polygon outlines (glPolygonMode GL_LINE) drawn smooth.
 * Smooth points: sizes 1..10 and fractional, with and without blending, in
 * perspective, writing the stencil buffer (fragments outside the disc are
 * discarded), polygon vertices (GL_POINT mode) drawn smooth.
 * Polygon smoothing: GL_POLYGON_SMOOTH with blending (llvmpipe ignores it).
 * Hints: GL_FASTEST, GL_NICEST and GL_DONT_CARE for every smooth hint.
 *
 * conf_begin() does not reset the smooth enables, the hints or fog: every frame
 * resets them itself (smooth_reset) at its start and end. */
#include "common.h"

#include <math.h>

static const double two_pi = 6.28318530717958647692;

static void smooth_reset(void)
{
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_POINT_SMOOTH);
    glDisable(GL_POLYGON_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
    glHint(GL_POINT_SMOOTH_HINT, GL_DONT_CARE);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_DONT_CARE);
    glDisable(GL_FOG);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xFFFF);
    glLineWidth(1.0f);
    glPointSize(1.0f);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
}

static void pixel_view(int w, int h)
{
    conf_begin(w, h);
    smooth_reset();
    conf_clear8(0, 0, 0, 0);
    conf_ortho_pixels(w, h);
}

static void aa_blend(void)
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

/* n lines from radius r0 to r1 around (cx, cy), colours varying along and around. */
static void star(float cx, float cy, float r0, float r1, int n, float phase, GLenum mode)
{
    glBegin(mode);
    for (int i = 0; i < n; ++i) {
        double a = two_pi * (double)i / (double)n + phase;
        glColor4f(0.5f + 0.45f * (float)cos(a), 0.5f + 0.45f * (float)sin(a), 0.35f, 1.0f);
        glVertex2f(cx + (float)(r0 * cos(a)), cy + (float)(r0 * sin(a)));
        glColor4f(0.9f, 0.85f, 0.2f + 0.7f * (float)i / (float)n, 0.8f);
        glVertex2f(cx + (float)(r1 * cos(a)), cy + (float)(r1 * sin(a)));
    }
    glEnd();
}

/* ---- smooth lines ---------------------------------------------------------------------------- */

static const float line_widths[5] = { 1.0f, 1.5f, 2.0f, 3.5f, 5.0f };

static void draw_lines_widths(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(20, 24, 40, 255);
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glLineWidth(line_widths[frame]);
    star(64.3f, 63.7f, 7.0f, 60.0f, 28, 0.05f, GL_LINES);
    smooth_reset();
}

static void draw_lines_noblend(int frame, int w, int h)
{
    pixel_view(w, h);
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(frame == 0 ? 1.0f : 2.5f);
    star(48.6f, 47.2f, 5.0f, 45.0f, 20, 0.13f, GL_LINES);
    smooth_reset();
}

static void draw_strips(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(240, 240, 235, 255);
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    glLineWidth(frame == 0 ? 1.0f : 2.25f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 24; ++i) {
        float t = (float)i / 24.0f;
        glColor3f(t, 0.2f, 1.0f - t);
        glVertex2f(6.0f + 116.0f * t, 40.0f + 28.0f * (float)sin(t * 9.0));
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 9; ++i) {
        double a = two_pi * (double)i / 9.0;
        double r = (i & 1) ? 16.0 : 34.0;
        glColor3f(0.1f, 0.5f + 0.05f * (float)i, 0.2f);
        glVertex2f(64.25f + (float)(r * cos(a)), 92.6f + (float)(r * sin(a)));
    }
    glEnd();
    smooth_reset();
}

static void draw_short(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    conf_clear8(10, 10, 10, 255);
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    glBegin(GL_LINES);
    for (int i = 0; i < 48; ++i) {
        float len = 0.05f * (float)(i % 16); /* 0 .. 0.75 px, zero-length included */
        double a = 0.37 * i;
        float x = 6.3f + 10.0f * (float)(i % 8), y = 8.7f + 10.0f * (float)(i / 8);
        glColor3f(1.0f, 0.9f, 0.3f);
        glVertex2f(x, y);
        glVertex2f(x + len * (float)cos(a), y + len * (float)sin(a));
    }
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glColor3f(0.3f, 0.9f, 1.0f);
    glVertex2f(20.5f, 72.5f);
    glVertex2f(21.2f, 72.9f);
    glVertex2f(40.0f, 72.0f);
    glVertex2f(40.0f, 72.0f);
    glVertex2f(55.5f, 70.0f);
    glVertex2f(56.4f, 70.0f);
    glEnd();
    smooth_reset();
}

static void draw_clipped(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(30, 30, 60, 255);
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    if (frame == 1) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(20, 14, 70, 80);
    }
    glLineWidth(2.5f);
    star(10.0f, 90.0f, 0.0f, 140.0f, 16, 0.02f, GL_LINES);
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.4f, 0.4f);
    glVertex2f(-30.0f, 3.0f);
    glVertex2f(160.0f, 0.4f);
    glVertex2f(127.6f, -20.0f);
    glVertex2f(127.2f, 140.0f);
    glEnd();
    smooth_reset();
}

static void draw_depth(int frame, int w, int h)
{
    conf_begin(w, h);
    smooth_reset();
    conf_clear8(40, 40, 50, 255);
    conf_perspective(50.0, (double)w / (double)h, 1.0, 30.0);
    glTranslatef(0.0f, -0.6f, -5.0f);
    glRotatef(-62.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    /* floor */
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.5f, 0.3f);
    glVertex3f(-3.0f, -3.0f, 0.0f);
    glVertex3f(3.0f, -3.0f, 0.0f);
    glColor3f(0.2f, 0.3f, 0.6f);
    glVertex3f(3.0f, 3.0f, 0.0f);
    glVertex3f(-3.0f, 3.0f, 0.0f);
    glEnd();
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    if (frame == 1) glDepthMask(GL_FALSE);
    glLineWidth(frame == 0 ? 1.5f : 3.0f);
    /* lines piercing the floor and lying above it, receding in depth */
    glBegin(GL_LINES);
    for (int i = 0; i < 12; ++i) {
        float x = -2.5f + 0.45f * (float)i;
        glColor4f(1.0f, 0.3f + 0.05f * (float)i, 0.2f, 1.0f);
        glVertex3f(x, -2.8f, -0.4f);
        glColor4f(0.9f, 0.9f, 1.0f, 0.7f);
        glVertex3f(x + 0.3f, 2.8f, 0.5f);
    }
    glEnd();
    glDepthMask(GL_TRUE);
    smooth_reset();
}

static void draw_flat_twoside(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(0, 0, 0, 255);
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    glLineWidth(2.0f);
    if (frame == 0) {
        glShadeModel(GL_FLAT);
        star(64.0f, 64.0f, 10.0f, 58.0f, 18, 0.2f, GL_LINE_STRIP);
    } else {
        /* lit lines, two-sided lighting: lines always take the front colour */
        static const float amb[4] = { 0.2f, 0.2f, 0.2f, 1.0f };
        static const float dif[4] = { 0.8f, 0.5f, 0.3f, 0.75f };
        static const float spec[4] = { 0.6f, 0.6f, 0.6f, 1.0f };
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        conf_light_pos(GL_LIGHT0, 0.3f, 0.5f, 1.0f, 0.0f);
        conf_material(GL_FRONT, amb, dif, spec, 20.0f);
        conf_material_rgb(GL_BACK, GL_DIFFUSE, 0.2f, 0.4f, 1.0f, 0.5f);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glBegin(GL_LINES);
        for (int i = 0; i < 16; ++i) {
            double a = two_pi * (double)i / 16.0;
            glNormal3f((float)cos(a), (float)sin(a), (i & 1) ? 0.6f : -0.6f);
            glVertex2f(64.0f + 8.0f * (float)cos(a), 64.0f + 8.0f * (float)sin(a));
            glNormal3f(0.0f, 0.2f, 1.0f);
            glVertex2f(64.0f + 58.0f * (float)cos(a), 64.0f + 58.0f * (float)sin(a));
        }
        glEnd();
    }
    smooth_reset();
}

static void draw_alpha_fog(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(60, 60, 80, 255);
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(3.0f);
    if (frame == 0) {
        /* the alpha test sees the coverage-scaled alpha */
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.5f);
    } else {
        static const float fog_color[4] = { 0.6f, 0.6f, 0.7f, 1.0f };
        aa_blend();
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0f);
        glFogf(GL_FOG_END, 1.0f);
        glFogfv(GL_FOG_COLOR, fog_color);
    }
    glBegin(GL_LINES);
    for (int i = 0; i < 14; ++i) {
        float y = 6.5f + 8.6f * (float)i;
        glColor4f(1.0f, 0.8f, 0.1f, 1.0f);
        glVertex3f(4.0f, y, 0.9f);
        glColor4f(0.1f, 0.8f, 1.0f, 0.6f);
        glVertex3f(124.0f, y + 3.0f * (float)i / 7.0f, -0.9f);
    }
    glEnd();
    smooth_reset();
}

static void draw_stipple(int frame, int w, int h)
{
    static const GLushort patterns[3] = { 0x0F0F, 0xAAAA, 0x3F07 };
    pixel_view(w, h);
    conf_clear8(0, 0, 30, 255);
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(frame + 1, patterns[frame]);
    glLineWidth(frame == 2 ? 2.5f : 1.0f);
    star(64.2f, 64.6f, 6.0f, 60.0f, 14, 0.07f, GL_LINES);
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(10.5f, 10.25f);
    glVertex2f(117.3f, 14.0f);
    glVertex2f(112.0f, 118.6f);
    glVertex2f(15.0f, 110.0f);
    glEnd();
    smooth_reset();
}

static void draw_unfilled(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(250, 250, 250, 255);
    aa_blend();
    if (frame == 0) {
        glEnable(GL_LINE_SMOOTH);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glLineWidth(1.5f);
    } else {
        glEnable(GL_POINT_SMOOTH);
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glPointSize(5.0f);
    }
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
        float x = 8.0f + 20.0f * (float)i, y = 20.0f + 9.0f * (float)i;
        glColor3f(0.8f, 0.1f, 0.2f);
        glVertex2f(x, y);
        glColor3f(0.1f, 0.2f, 0.8f);
        glVertex2f(x + 16.3f, y + 5.1f);
        glColor3f(0.1f, 0.6f, 0.1f);
        glVertex2f(x + 4.7f, y + 30.4f);
    }
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.2f, 0.2f);
    glVertex2f(20.0f, 100.0f);
    glVertex2f(100.0f, 96.0f);
    glVertex2f(104.0f, 120.0f);
    glVertex2f(24.0f, 123.0f);
    glEnd();
    smooth_reset();
}

/* ---- smooth points -------------------------------------------------------------------------- */

static void draw_points_sizes(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(20, 20, 20, 255);
    glEnable(GL_POINT_SMOOTH);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    if (frame == 0) aa_blend();
    for (int s = 1; s <= 10; ++s) {
        glPointSize((float)s);
        glBegin(GL_POINTS);
        for (int j = 0; j < 4; ++j) {
            float x = 8.0f + 16.0f * (float)(j + 4 * ((s - 1) / 5)) + 0.25f * (float)j;
            float y = 10.0f + 22.0f * (float)((s - 1) % 5) + 0.3f * (float)j;
            glColor4f(0.3f + 0.07f * (float)s, 0.9f, 0.4f, 1.0f - 0.15f * (float)j);
            glVertex2f(x, y);
        }
        glEnd();
    }
    smooth_reset();
}

static void draw_points_frac(int frame, int w, int h)
{
    static const float sizes[8] = { 0.5f, 1.5f, 2.0f, 2.5f, 3.3f, 4.75f, 7.7f, 12.0f };
    if (frame == 0) {
        pixel_view(w, h);
    } else {
        conf_begin(w, h);
        smooth_reset();
        conf_clear8(0, 0, 0, 0);
        conf_perspective(45.0, 1.0, 1.0, 20.0);
        glTranslatef(0.0f, 0.0f, -6.0f);
        glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
        glEnable(GL_DEPTH_TEST);
    }
    glEnable(GL_POINT_SMOOTH);
    aa_blend();
    for (int s = 0; s < 8; ++s) {
        glPointSize(sizes[s]);
        glBegin(GL_POINTS);
        for (int j = 0; j < 6; ++j) {
            glColor4f(1.0f, 0.2f + 0.1f * (float)j, 0.1f * (float)s, 0.9f);
            if (frame == 0)
                glVertex2f(10.3f + 20.0f * (float)j + 0.1f * (float)s, 8.6f + 15.0f * (float)s);
            else
                glVertex3f(-2.0f + 0.8f * (float)j, -2.0f + 0.55f * (float)s, 0.1f * (float)j);
        }
        glEnd();
    }
    smooth_reset();
}

static void draw_points_stencil(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_POINT_SMOOTH);
    glBegin(GL_POINTS);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
    glEnd();
    for (int s = 3; s <= 9; s += 2) {
        glPointSize((float)s * 1.5f);
        glBegin(GL_POINTS);
        glVertex2f(16.0f * (float)(s - 2) + 0.4f, 60.3f);
        glEnd();
    }
    glDisable(GL_POINT_SMOOTH);
    /* show where the stencil was written: fragments outside the disc were discarded */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.2f, 0.8f, 0.3f);
    glBegin(GL_QUADS);
    glVertex2f(0.0f, 30.0f);
    glVertex2f(128.0f, 30.0f);
    glVertex2f(128.0f, 90.0f);
    glVertex2f(0.0f, 90.0f);
    glEnd();
    glDisable(GL_STENCIL_TEST);
    smooth_reset();
}

/* ---- polygon smoothing and hints ------------------------------------------------------------ */

static void draw_polygon_smooth(int frame, int w, int h)
{
    pixel_view(w, h);
    conf_clear8(0, 0, 0, 0);
    if (frame == 0) {
        glEnable(GL_POLYGON_SMOOTH);
        glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    } else {
        glEnable(GL_POLYGON_SMOOTH);
        aa_blend();
    }
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 5; ++i) {
        double a = two_pi * (double)i / 5.0 + 0.1;
        glColor4f(0.9f, 0.3f + 0.1f * (float)i, 0.2f, 0.8f);
        glVertex2f(64.0f, 64.0f);
        glVertex2f(64.0f + 60.0f * (float)cos(a), 64.0f + 60.0f * (float)sin(a));
        glColor4f(0.2f, 0.4f, 0.9f, 0.6f);
        glVertex2f(64.0f + 60.0f * (float)cos(a + 0.9), 64.0f + 60.0f * (float)sin(a + 0.9));
    }
    glEnd();
    glBegin(GL_POLYGON);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
    glVertex2f(10.3f, 10.2f);
    glVertex2f(40.1f, 12.7f);
    glVertex2f(30.6f, 38.4f);
    glVertex2f(12.2f, 30.0f);
    glEnd();
    smooth_reset();
}

static void draw_hints(int frame, int w, int h)
{
    static const GLenum hints[3] = { GL_FASTEST, GL_NICEST, GL_DONT_CARE };
    pixel_view(w, h);
    conf_clear8(20, 20, 40, 255);
    glHint(GL_LINE_SMOOTH_HINT, hints[frame]);
    glHint(GL_POINT_SMOOTH_HINT, hints[frame]);
    glHint(GL_POLYGON_SMOOTH_HINT, hints[frame]);
    aa_blend();
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(1.5f);
    star(44.0f, 44.0f, 5.0f, 40.0f, 12, 0.3f, GL_LINES);
    glEnable(GL_POINT_SMOOTH);
    glPointSize(6.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 5; ++i) {
        glColor3f(1.0f, 1.0f, 0.2f * (float)i);
        glVertex2f(8.5f + 15.2f * (float)i, 86.3f);
    }
    glEnd();
    smooth_reset();
}

/* The Red Book's aaline.c: two crossing diagonals, width 1.5, GL_DONT_CARE hint. */
static void draw_aaline(int frame, int w, int h)
{
    conf_begin(w, h);
    smooth_reset();
    conf_clear8(0, 0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LINE_SMOOTH);
    aa_blend();
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
    glLineWidth(1.5f);
    glRotatef(-30.0f * (float)frame, 0.0f, 0.0f, 0.1f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_LINES);
    glVertex2f(-0.5f, 0.5f);
    glVertex2f(0.5f, -0.5f);
    glEnd();
    glColor3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(0.5f, 0.5f);
    glVertex2f(-0.5f, -0.5f);
    glEnd();
    smooth_reset();
}

const conf_scene conf_scenes_smooth[] = {
    { .name = "smooth_lines_widths", .width = 128, .height = 128, .frames = 5, .draw = draw_lines_widths,
      .desc = "GL_LINE_SMOOTH star, 28 angles, widths 1, 1.5, 2, 3.5, 5, SRC_ALPHA blending, NICEST hint" },
    { .name = "smooth_lines_noblend", .width = 96, .height = 96, .frames = 2, .draw = draw_lines_noblend,
      .desc = "smooth lines without blending (coverage in the alpha channel), widths 1 and 2.5" },
    { .name = "smooth_strips", .width = 128, .height = 128, .frames = 2, .draw = draw_strips,
      .desc = "smooth line strip and loop over a light background, widths 1 and 2.25" },
    { .name = "smooth_short", .width = 96, .height = 96, .draw = draw_short,
      .desc = "smooth segments shorter than a pixel and of zero length, width 1 and 3" },
    { .name = "smooth_clipped", .width = 128, .height = 128, .frames = 2, .draw = draw_clipped,
      .desc = "smooth lines leaving the viewport (clipped), then inside a scissor box" },
    { .name = "smooth_depth", .width = 128, .height = 128, .frames = 2, .draw = draw_depth,
      .desc = "smooth lines in perspective against a depth-tested floor, depth writes on/off, widths 1.5 and 3" },
    { .name = "smooth_flat_twoside", .width = 128, .height = 128, .frames = 2, .draw = draw_flat_twoside,
      .desc = "flat-shaded smooth line strip; lit smooth lines, two-sided lighting, separate specular" },
    { .name = "smooth_alpha_fog", .width = 128, .height = 128, .frames = 2, .draw = draw_alpha_fog,
      .desc = "smooth lines under the alpha test (coverage-scaled alpha), then with linear fog and blending" },
    { .name = "smooth_stipple", .width = 128, .height = 128, .frames = 3, .draw = draw_stipple,
      .desc = "line stipple with smooth lines (Euclidean stipple length), factors 1-3, a loop, width 2.5" },
    { .name = "smooth_unfilled", .width = 128, .height = 128, .frames = 2, .draw = draw_unfilled,
      .desc = "polygon outlines (GL_LINE) drawn smooth; polygon vertices (GL_POINT) drawn as smooth points" },
    { .name = "smooth_points_sizes", .width = 128, .height = 128, .frames = 2, .draw = draw_points_sizes,
      .desc = "GL_POINT_SMOOTH sizes 1..10 at sub-pixel positions, with and without blending" },
    { .name = "smooth_points_frac", .width = 128, .height = 128, .frames = 2, .draw = draw_points_frac,
      .desc = "smooth points of sizes 0.5 .. 12 (fractional), in pixel space and in perspective with depth" },
    { .name = "smooth_points_stencil", .width = 128, .height = 128, .draw = draw_points_stencil,
      .desc = "smooth points writing the stencil buffer: fragments outside the disc are discarded" },
    { .name = "smooth_polygon", .width = 128, .height = 128, .frames = 2, .draw = draw_polygon_smooth,
      .desc = "GL_POLYGON_SMOOTH with SRC_ALPHA_SATURATE/ONE and SRC_ALPHA blending (llvmpipe ignores it)" },
    { .name = "smooth_hints", .width = 96, .height = 96, .frames = 3, .draw = draw_hints,
      .desc = "smooth lines and points under GL_FASTEST, GL_NICEST and GL_DONT_CARE hints" },
    { .name = "smooth_aaline", .width = 128, .height = 128, .frames = 3, .draw = draw_aaline,
      .desc = "the Red Book's aaline.c: two crossing smooth diagonals, width 1.5, rotated" },
    CONF_END
};
