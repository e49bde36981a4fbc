/* Lines and points: widths 1..5 and fractional, stipple patterns and factors on
 * strips, loops, separate segments, wide lines and polygon outlines, the
 * diamond-exit rule at endpoints (both directions, on pixel centres, on diamond
 * edges, on the y = integer boundary, short segments, strip joints under
 * additive blending), horizontal/vertical lines at sub-pixel offsets, a star of
 * lines, lines against depth, and point sizes 1..6 (and fractional) at
 * sub-pixel positions. */
#include "common.h"

#include <math.h>

static const double two_pi = 6.28318530717958647692;

static void pixel_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    conf_ortho_pixels(w, h);
}

static void line_defaults(void)
{
    glLineWidth(1.0f);
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xFFFF);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glPointSize(1.0f);
}

/* ---- widths --------------------------------------------------------------------------------- */

static void star(float cx, float cy, float r0, float r1, int n, float phase)
{
    glBegin(GL_LINES);
    for (int i = 0; i < n; ++i) {
        double a = two_pi * (double)i / (double)n + phase;
        glColor3f(0.5f + 0.45f * (float)cos(a), 0.5f + 0.45f * (float)sin(a), 0.35f);
        glVertex2f(cx + (float)(r0 * cos(a)), cy + (float)(r0 * sin(a)));
        glColor3f(0.85f, 0.85f, 0.85f);
        glVertex2f(cx + (float)(r1 * cos(a)), cy + (float)(r1 * sin(a)));
    }
    glEnd();
}

static void draw_widths(int frame, int w, int h)
{
    pixel_view(w, h);
    glLineWidth((float)(frame + 1));
    star(64.3f, 63.7f, 8.0f, 58.0f, 24, 0.05f);
    line_defaults();
}

static void draw_widths_frac(int frame, int w, int h)
{
    static const float wd[6] = { 0.5f, 1.5f, 2.5f, 3.49f, 6.0f, 10.0f };
    pixel_view(w, h);
    glLineWidth(wd[frame]);
    star(48.3f, 47.6f, 6.0f, 44.0f, 16, 0.11f);
    line_defaults();
}

/* ---- stipple -------------------------------------------------------------------------------- */

static const GLushort patterns[6] = { 0x00FF, 0xAAAA, 0x0F0F, 0x3F07, 0xFFFE, 0x0001 };

static void draw_stipple(int frame, int w, int h)
{
    static const GLint factor[4] = { 1, 2, 3, 7 };
    pixel_view(w, h);
    glEnable(GL_LINE_STIPPLE);
    for (int p = 0; p < 6; ++p) {
        glLineStipple(factor[frame], patterns[p]);
        float y = 6.5f + 20.0f * (float)p;
        /* a zigzag strip: the stipple counter runs on across the joints */
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i < 9; ++i) {
            glColor3f(0.35f + 0.07f * (float)i, 0.85f - 0.06f * (float)p, 0.4f);
            glVertex2f(3.5f + 15.1f * (float)i, y + ((i & 1) ? 11.3f : 0.0f));
        }
        glEnd();
    }
    line_defaults();
}

static void draw_stipple_kinds(int frame, int w, int h)
{
    /* frame 0: GL_LINES (counter reset at each segment) vs GL_LINE_STRIP vs GL_LINE_LOOP;
     * frame 1: wide (3 px) stippled lines; frame 2: GL_LINE polygon outlines (reset at the first
     * edge only), factor 2 */
    pixel_view(w, h);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(frame == 2 ? 2 : 1, 0x1C47);
    if (frame == 1) glLineWidth(3.0f);
    if (frame < 2) {
        glColor3f(0.85f, 0.6f, 0.2f);
        glBegin(GL_LINES);
        for (int i = 0; i < 6; ++i) { glVertex2f(4.5f + 20.0f * (float)i, 8.5f); glVertex2f(22.5f + 20.0f * (float)i, 20.5f); }
        glEnd();
        glColor3f(0.3f, 0.8f, 0.85f);
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i < 7; ++i) glVertex2f(4.5f + 20.0f * (float)i, (i & 1) ? 48.5f : 30.5f);
        glEnd();
        glColor3f(0.85f, 0.35f, 0.8f);
        glBegin(GL_LINE_LOOP);
        for (int i = 0; i < 7; ++i) {
            double a = two_pi * (double)i / 7.0;
            glVertex2f(64.2f + (float)(58.0 * cos(a)), 92.7f + (float)(30.0 * sin(a)));
        }
        glEnd();
    } else {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        for (int k = 0; k < 3; ++k) {
            glColor3f(0.4f + 0.2f * (float)k, 0.8f, 0.35f);
            glBegin(GL_POLYGON);
            for (int i = 0; i < 5 + k; ++i) {
                double a = two_pi * (double)i / (double)(5 + k) + 0.3;
                glVertex2f(22.3f + 41.0f * (float)k + (float)(18.0 * cos(a)), 64.4f + (float)(50.0 * sin(a)));
            }
            glEnd();
        }
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    line_defaults();
}

/* ---- diamond exit ---------------------------------------------------------------------------- */

static void seg(float x0, float y0, float x1, float y1, int rev)
{
    if (rev) { float t = x0; x0 = x1; x1 = t; t = y0; y0 = y1; y1 = t; }
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
}

static void draw_diamond(int frame, int w, int h)
{
    /* frame 0: every segment rightward / upward; frame 1: the same segments reversed */
    const int rev = frame;
    pixel_view(w, h);
    glBegin(GL_LINES);
    glColor3f(0.85f, 0.85f, 0.85f);
    /* endpoints on pixel centres: horizontal, vertical, the four diagonals, steep and shallow */
    seg(2.5f, 2.5f, 12.5f, 2.5f, rev);
    seg(2.5f, 5.5f, 2.5f, 15.5f, rev);
    seg(5.5f, 5.5f, 15.5f, 15.5f, rev);
    seg(18.5f, 5.5f, 8.5f, 15.5f, rev);
    seg(20.5f, 2.5f, 24.5f, 14.5f, rev);
    seg(26.5f, 2.5f, 38.5f, 6.5f, rev);
    glColor3f(0.85f, 0.6f, 0.2f);
    /* endpoints on pixel corners (on four diamonds' tips) and on diamond edges */
    seg(2.0f, 20.0f, 12.0f, 20.0f, rev);
    seg(2.0f, 23.0f, 2.0f, 33.0f, rev);
    seg(5.0f, 23.0f, 15.0f, 33.0f, rev);
    seg(18.0f, 23.5f, 28.0f, 23.5f, rev);
    seg(18.25f, 26.75f, 28.75f, 26.25f, rev); /* |dx|+|dy| = 0.5 from centres: on the diamond edge */
    seg(31.0f, 22.5f, 31.0f, 32.5f, rev);
    seg(34.5f, 22.0f, 34.5f, 32.0f, rev);
    glColor3f(0.3f, 0.8f, 0.85f);
    /* y (or x) exactly on the boundary between two rows (columns) */
    seg(2.3f, 40.0f, 14.7f, 40.0f, rev);
    seg(18.0f, 36.4f, 18.0f, 46.6f, rev);
    seg(22.0f, 38.0f, 36.0f, 45.0f, rev);
    glColor3f(0.85f, 0.35f, 0.8f);
    /* short segments */
    static const float len[8] = { 0.2f, 0.5f, 0.7f, 1.0f, 1.3f, 1.5f, 2.0f, 2.5f };
    for (int i = 0; i < 8; ++i) {
        float x = 3.5f + 5.0f * (float)i, y = 52.5f;
        seg(x, y, x + len[i], y, rev);
        seg(x + 0.25f, y + 4.25f, x + 0.25f + len[i] * 0.6f, y + 4.25f + len[i] * 0.8f, rev);
        seg(x - 0.5f, y + 9.0f, x - 0.5f, y + 9.0f + len[i], rev);
    }
    glEnd();
    /* strips through pixel centres and off them: joints must not double or drop pixels (additive) */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.4f, 0.4f, 0.4f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 6; ++i) {
        float x = 42.5f + 4.0f * (float)i, y = (i & 1) ? 10.5f : 2.5f;
        if (rev) x = 42.5f + 4.0f * (float)(5 - i), y = ((5 - i) & 1) ? 10.5f : 2.5f;
        glVertex2f(x, y);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 5; ++i) {
        double a = two_pi * (double)(rev ? 4 - i : i) / 5.0;
        glVertex2f(50.37f + (float)(10.0 * cos(a)), 30.61f + (float)(10.0 * sin(a)));
    }
    glEnd();
    line_defaults();
}

static void draw_hv(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; ++i) {
        float o = 0.125f * (float)i;
        glColor3f(0.3f + 0.08f * (float)i, 0.8f, 0.35f);
        glVertex2f(2.0f + o, 2.0f + 3.0f * (float)i + o);
        glVertex2f(28.0f + o * 0.5f, 2.0f + 3.0f * (float)i + o);
        glColor3f(0.85f, 0.3f + 0.08f * (float)i, 0.35f);
        glVertex2f(34.0f + 3.0f * (float)i + o, 2.0f + o);
        glVertex2f(34.0f + 3.0f * (float)i + o, 28.0f + o * 0.5f);
    }
    glEnd();
    line_defaults();
}

static void draw_line_star(int frame, int w, int h)
{
    /* 72 lines from a non-integer centre (frame 0) and from a pixel centre (frame 1) */
    pixel_view(w, h);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    const float cx = frame ? 32.5f : 31.73f, cy = frame ? 32.5f : 32.29f;
    glBegin(GL_LINES);
    for (int i = 0; i < 72; ++i) {
        double a = two_pi * (double)i / 72.0;
        glColor3f(0.2f, 0.25f, 0.3f);
        glVertex2f(cx, cy);
        glVertex2f(cx + (float)(30.0 * cos(a)), cy + (float)(30.0 * sin(a)));
    }
    glEnd();
    line_defaults();
}

static void draw_line_depth(int frame, int w, int h)
{
    /* lit-free lines crossing a sloped plane in depth; lines drawn over the plane's own edges
     * with GL_LEQUAL (frame 1) */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(45.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.35f, 0.4f, 0.6f);
    conf_grid(6, 6);
    if (frame == 1) glDepthFunc(GL_LEQUAL);
    glLineWidth(frame == 1 ? 1.0f : 2.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 9; ++i) {
        float x = -1.0f + 0.25f * (float)i;
        glColor3f(0.85f, 0.6f, 0.2f);
        if (frame == 0) {
            glVertex3f(x, -1.2f, -0.4f + 0.1f * (float)i);
            glVertex3f(x * 0.5f, 1.2f, 0.5f - 0.1f * (float)i);
        } else {
            glVertex3f(x, -1.0f, 0.0f);
            glVertex3f(x, 1.0f, 0.0f);
            glVertex3f(-1.0f, x, 0.0f);
            glVertex3f(1.0f, x, 0.0f);
        }
    }
    glEnd();
    glDepthFunc(GL_LESS);
    line_defaults();
}

/* ---- points ----------------------------------------------------------------------------------- */

static void draw_point_sizes(int frame, int w, int h)
{
    /* sizes 1..6 (rows) at x/y sub-pixel offsets 0, .25, .5, .75 and .9 (columns); frame 1 adds
     * a half pixel to every position */
    pixel_view(w, h);
    const float base = frame ? 0.5f : 0.0f;
    for (int s = 1; s <= 6; ++s) {
        glPointSize((float)s);
        glBegin(GL_POINTS);
        for (int i = 0; i < 10; ++i) {
            float o = (i < 5) ? 0.25f * (float)i : 0.25f * (float)(i - 5);
            if (i == 4 || i == 9) o = 0.9f;
            float ox = i < 5 ? o : 0.0f, oy = i < 5 ? 0.0f : o;
            glColor3f(0.3f + 0.1f * (float)s, 0.85f - 0.05f * (float)i, 0.4f);
            glVertex2f(5.0f + 12.0f * (float)i + ox + base, 5.0f + 10.0f * (float)(s - 1) + oy + base);
        }
        glEnd();
    }
    line_defaults();
}

static void draw_point_sizes_frac(int frame, int w, int h)
{
    static const float sz[4][4] = { { 0.5f, 1.5f, 2.5f, 3.5f }, { 1.25f, 2.75f, 4.5f, 5.5f },
                                    { 7.0f, 8.0f, 9.5f, 12.0f }, { 15.0f, 16.0f, 20.0f, 0.1f } };
    pixel_view(w, h);
    for (int k = 0; k < 4; ++k) {
        glPointSize(sz[frame][k]);
        glBegin(GL_POINTS);
        for (int i = 0; i < 3; ++i) {
            glColor3f(0.35f + 0.15f * (float)k, 0.4f + 0.2f * (float)i, 0.85f);
            glVertex2f(12.3f + 24.0f * (float)k + 0.21f * (float)i, 12.6f + 20.0f * (float)i + 0.33f * (float)k);
        }
        glEnd();
    }
    line_defaults();
}

static void draw_points_lit(int frame, int w, int h)
{
    /* lit points with depth: each point its own colour, smooth or flat makes no difference */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    if (frame) glShadeModel(GL_FLAT);
    conf_light_pos(GL_LIGHT0, 0.5f, 0.7f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.85f, 0.6f, 0.35f, 1.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glPointSize(3.0f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 400; ++i) {
        double t = (double)i / 400.0, a = 37.0 * t * two_pi, b = acos(1.0 - 2.0 * t);
        float x = (float)(sin(b) * cos(a)), y = (float)(sin(b) * sin(a)), z = (float)cos(b);
        glNormal3f(x, y, z);
        glVertex3f(x, y, z);
    }
    glEnd();
    line_defaults();
}

const conf_scene conf_scenes_lines[] = {
    { .name = "line_widths", .width = 128, .height = 128, .frames = 5, .draw = draw_widths,
      .desc = "24 smooth lines at all angles, glLineWidth 1 / 2 / 3 / 4 / 5" },
    { .name = "line_widths_frac", .width = 96, .height = 96, .frames = 6, .draw = draw_widths_frac,
      .desc = "glLineWidth 0.5 / 1.5 / 2.5 / 3.49 / 6 / 10" },
    { .name = "line_stipple", .width = 128, .height = 128, .frames = 4, .draw = draw_stipple,
      .desc = "stippled line strips, patterns 00FF AAAA 0F0F 3F07 FFFE 0001, factor 1 / 2 / 3 / 7" },
    { .name = "line_stipple_kinds", .width = 128, .height = 128, .frames = 3, .draw = draw_stipple_kinds,
      .desc = "stipple 1C47 on GL_LINES (reset per segment), strips and loops / 3 px wide / GL_LINE polygon outlines, factor 2" },
    { .name = "line_diamond", .width = 64, .height = 64, .frames = 2, .draw = draw_diamond,
      .desc = "diamond exit: endpoints on pixel centres, corners and diamond edges, y on a row boundary, short "
              "segments, strip/loop joints (additive); frame 1 reverses every segment" },
    { .name = "line_hv", .width = 64, .height = 32, .draw = draw_hv,
      .desc = "horizontal and vertical lines at sub-pixel offsets 0 .. 7/8" },
    { .name = "line_star", .width = 64, .height = 64, .frames = 2, .draw = draw_line_star,
      .desc = "72 lines from a non-integer centre / a pixel centre, additive (the shared start pixel)" },
    { .name = "line_depth", .width = 96, .height = 96, .frames = 2, .draw = draw_line_depth,
      .desc = "lines piercing a sloped plane (width 2) / lines on the plane with GL_LEQUAL" },
    { .name = "point_sizes", .width = 128, .height = 64, .frames = 2, .draw = draw_point_sizes,
      .desc = "glPointSize 1..6 at x and y offsets 0, .25, .5, .75, .9 from integers (frame 0) / half integers (frame 1)" },
    { .name = "point_sizes_frac", .width = 104, .height = 64, .frames = 4, .draw = draw_point_sizes_frac,
      .desc = "glPointSize 0.5 .. 20 including fractional sizes" },
    { .name = "point_lit", .width = 96, .height = 96, .frames = 2, .draw = draw_points_lit,
      .desc = "400 lit 3-px points on a sphere with depth, smooth / flat" },
    CONF_END
};
