/* Per-fragment operations: every GL 1.1 blend factor pair (9 source x 8 destination
 * factors, against a destination with varying alpha), common blending setups,
 * the alpha test functions and reference values, scissor boxes (also for
 * glClear), colour masks (RGBA, also for glClear), stencil functions and
 * operations, and dithering on/off. The comparison covers the alpha channel. */
#include "common.h"

#include <math.h>

static void pixel_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear8(40, 40, 60, 96);
    conf_ortho_pixels(w, h);
}

static void frag_defaults(void)
{
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xff);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DITHER);
}

static void quad4(float x0, float y0, float x1, float y1, const float c[4][4])
{
    glBegin(GL_QUADS);
    glColor4fv(c[0]); glVertex2f(x0, y0);
    glColor4fv(c[1]); glVertex2f(x1, y0);
    glColor4fv(c[2]); glVertex2f(x1, y1);
    glColor4fv(c[3]); glVertex2f(x0, y1);
    glEnd();
}

/* ---- every factor pair ------------------------------------------------------------------------- */

static const GLenum src_f[9] = { GL_ZERO, GL_ONE, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA,
                                 GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE };
static const GLenum dst_f[8] = { GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                                 GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA };

static void draw_blend_grid(int frame, int w, int h)
{
    /* cell (i, j): destination = a gradient quad written without blending (alpha .15 .. .95);
     * source = a gradient quad over its upper right part, blended with src_f[i], dst_f[j].
     * frame 1 uses brighter, more saturated colours (sums above 1 saturate) */
    const float k = frame ? 1.0f : 0.0f;
    pixel_view(w, h);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 9; ++i) {
            float x0 = 1.0f + 14.0f * (float)i, y0 = 1.0f + 14.0f * (float)j;
            const float d[4][4] = { { 0.2f, 0.35f + 0.3f * k, 0.8f, 0.15f }, { 0.8f, 0.3f, 0.25f + 0.5f * k, 0.45f },
                                    { 0.65f + 0.3f * k, 0.8f, 0.2f, 0.95f }, { 0.35f, 0.6f, 0.6f, 0.65f } };
            const float s[4][4] = { { 0.85f, 0.2f + 0.6f * k, 0.4f, 0.8f }, { 0.3f, 0.85f, 0.6f + 0.35f * k, 0.25f },
                                    { 0.6f, 0.45f, 0.85f, 0.55f }, { 0.95f, 0.75f, 0.1f + 0.8f * k, 0.05f } };
            glDisable(GL_BLEND);
            quad4(x0, y0, x0 + 13.0f, y0 + 13.0f, d);
            glEnable(GL_BLEND);
            glBlendFunc(src_f[i], dst_f[j]);
            quad4(x0 + 3.0f, y0 + 3.0f, x0 + 13.0f, y0 + 13.0f, s);
        }
    frag_defaults();
}

static void draw_blend_common(int frame, int w, int h)
{
    /* 0: SRC_ALPHA / ONE_MINUS_SRC_ALPHA over a lit sphere; 1: ONE / ONE (saturating);
     * 2: DST_COLOR / ZERO (modulate); 3: ONE_MINUS_DST_ALPHA / DST_ALPHA (front to back);
     * 4: SRC_ALPHA_SATURATE / ONE (polygon antialiasing style) */
    static const GLenum f[5][2] = { { GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA }, { GL_ONE, GL_ONE }, { GL_DST_COLOR, GL_ZERO },
                                    { GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA }, { GL_SRC_ALPHA_SATURATE, GL_ONE } };
    conf_begin(w, h);
    conf_clear8(30, 30, 50, frame == 3 ? 0 : 128);
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.4f, 0.7f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.85f, 0.5f, 0.3f, 0.6f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glPushMatrix();
    glTranslatef(-0.3f, 0.0f, -0.5f);
    conf_sphere(3);
    glPopMatrix();
    glEnable(GL_BLEND);
    glBlendFunc(f[frame][0], f[frame][1]);
    glDepthMask(GL_FALSE);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.3f, 0.6f, 0.85f, 0.45f);
    glPushMatrix();
    glTranslatef(0.35f, 0.15f, 0.3f);
    conf_sphere(3);
    glPopMatrix();
    glDepthMask(GL_TRUE);
    frag_defaults();
}

/* ---- alpha test -------------------------------------------------------------------------------- */

static void alpha_gradient(int w, int h)
{
    const float c[4][4] = { { 0.85f, 0.3f, 0.2f, 0.0f }, { 0.3f, 0.85f, 0.2f, 1.0f },
                            { 0.2f, 0.3f, 0.85f, 0.6f }, { 0.85f, 0.85f, 0.2f, 0.2f } };
    quad4(2.0f, 2.0f, (float)w - 2.0f, (float)h - 2.0f, c);
}

static void draw_alpha_test(int frame, int w, int h)
{
    static const GLenum fn[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    pixel_view(w, h);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(fn[frame], 0.4f);
    alpha_gradient(w, h);
    /* EQUAL needs exact alpha: a constant-alpha strip at 0.4 exactly and one at 102/255 */
    glColor4f(0.6f, 0.6f, 0.6f, 0.4f);
    glRectf(8.0f, 8.0f, 20.0f, (float)h - 8.0f);
    glColor4ub(200, 200, 200, 102);
    glRectf(24.0f, 8.0f, 36.0f, (float)h - 8.0f);
    frag_defaults();
}

static void draw_alpha_ref(int frame, int w, int h)
{
    /* GL_GREATER / GL_LEQUAL against references 0, 1, 0.25, 0.75 and -1 / 2 (clamped) */
    static const float ref[6] = { 0.0f, 1.0f, 0.25f, 0.75f, -1.0f, 2.0f };
    pixel_view(w, h);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(frame & 1 ? GL_LEQUAL : GL_GREATER, ref[frame]);
    alpha_gradient(w, h);
    frag_defaults();
}

/* ---- scissor ---------------------------------------------------------------------------------- */

static void draw_scissor(int frame, int w, int h)
{
    /* 0: box inside; 1: box partly outside the buffer; 2: zero-size box; 3: glClear under a box,
     * then drawing under another */
    pixel_view(w, h);
    glEnable(GL_SCISSOR_TEST);
    if (frame == 0) glScissor(10, 14, 40, 30);
    else if (frame == 1) glScissor(-10, 40, 50, 100);
    else if (frame == 2) glScissor(30, 30, 0, 20);
    else {
        glScissor(5, 5, 30, 50);
        conf_clear8(200, 60, 40, 255);
        glScissor(20, 30, 40, 30);
    }
    alpha_gradient(w, h);
    frag_defaults();
}

/* ---- colour mask -------------------------------------------------------------------------------- */

static void draw_color_mask(int frame, int w, int h)
{
    /* 0: red+alpha only; 1: green+blue only; 2: alpha only; 3: glClear under a mask, then draw
     * with another mask, blending on */
    static const GLboolean m[4][4] = { { 1, 0, 0, 1 }, { 0, 1, 1, 0 }, { 0, 0, 0, 1 }, { 1, 1, 0, 0 } };
    pixel_view(w, h);
    if (frame == 3) {
        glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
        conf_clear8(250, 200, 20, 180);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    glColorMask(m[frame][0], m[frame][1], m[frame][2], m[frame][3]);
    alpha_gradient(w, h);
    frag_defaults();
}

/* ---- stencil -------------------------------------------------------------------------------------- */

static void draw_stencil(int frame, int w, int h)
{
    /* frame 0: write a ring mask (REPLACE), draw only inside (EQUAL) and outside (NOTEQUAL);
     * frame 1: INCR / DECR overlaps counted, then LESS/GREATER tests; frame 2: INVERT with a write
     * mask and a func mask; frame 3: depth-fail / depth-pass ops */
    pixel_view(w, h);
    glClearStencil(frame == 1 ? 2 : 0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    const float full[4][4] = { { 0.85f, 0.3f, 0.2f, 1 }, { 0.3f, 0.85f, 0.2f, 1 }, { 0.2f, 0.3f, 0.85f, 1 }, { 0.85f, 0.85f, 0.2f, 1 } };
    if (frame == 0) {
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= 24; ++i) {
            double a = 6.28318530717958647692 * (double)i / 24.0;
            glVertex2f(32.3f + (float)(12.0 * cos(a)), 32.1f + (float)(12.0 * sin(a)));
            glVertex2f(32.3f + (float)(26.0 * cos(a)), 32.1f + (float)(26.0 * sin(a)));
        }
        glEnd();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilFunc(GL_EQUAL, 1, 0xff);
        quad4(2.0f, 2.0f, 62.0f, 62.0f, full);
        glStencilFunc(GL_NOTEQUAL, 1, 0xff);
        glColor3f(0.2f, 0.2f, 0.25f);
        glRectf(0.0f, 20.0f, 64.0f, 44.0f);
    } else if (frame == 1) {
        glStencilFunc(GL_ALWAYS, 0, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        glColor3f(0.1f, 0.1f, 0.1f);
        glRectf(4.0f, 4.0f, 40.0f, 40.0f);
        glRectf(20.0f, 20.0f, 60.0f, 60.0f);
        glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
        glRectf(10.0f, 30.0f, 50.0f, 50.0f);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilFunc(GL_LESS, 2, 0xff); /* 2 < stencil */
        glColor3f(0.85f, 0.6f, 0.2f);
        glRectf(0.0f, 0.0f, 64.0f, 32.0f);
        glStencilFunc(GL_GREATER, 2, 0xff); /* 2 > stencil */
        glColor3f(0.2f, 0.6f, 0.85f);
        glRectf(0.0f, 32.0f, 64.0f, 64.0f);
    } else if (frame == 2) {
        glStencilMask(0x0f);
        glStencilFunc(GL_ALWAYS, 0, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
        glColor3f(0.1f, 0.1f, 0.1f);
        glRectf(6.0f, 6.0f, 44.0f, 44.0f);
        glRectf(22.0f, 22.0f, 58.0f, 58.0f);
        glStencilMask(0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilFunc(GL_EQUAL, 0x0f, 0x0f);
        quad4(2.0f, 2.0f, 62.0f, 62.0f, full);
    } else {
        glEnable(GL_DEPTH_TEST);
        glStencilFunc(GL_ALWAYS, 5, 0xff);
        glStencilOp(GL_KEEP, GL_ZERO, GL_REPLACE);
        glColor3f(0.6f, 0.6f, 0.6f);
        glBegin(GL_TRIANGLES);
        glVertex3f(4.0f, 4.0f, 0.2f); glVertex3f(60.0f, 10.0f, 0.2f); glVertex3f(30.0f, 60.0f, 0.2f);
        glEnd();
        glStencilOp(GL_INCR, GL_DECR, GL_INVERT); /* sfail, dpfail, dppass */
        glStencilFunc(GL_GEQUAL, 5, 0xff);
        glBegin(GL_TRIANGLES);
        glColor3f(0.85f, 0.3f, 0.6f);
        glVertex3f(2.0f, 40.0f, 0.5f); glVertex3f(62.0f, 30.0f, -0.5f); glVertex3f(40.0f, 62.0f, 0.0f);
        glEnd();
        glDisable(GL_DEPTH_TEST);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilFunc(GL_EQUAL, 0, 0xff);
        glColor3f(0.2f, 0.85f, 0.4f);
        glRectf(0.0f, 0.0f, 64.0f, 20.0f);
    }
    frag_defaults();
}

/* ---- dither --------------------------------------------------------------------------------------- */

static void draw_dither(int frame, int w, int h)
{
    pixel_view(w, h);
    if (frame) glDisable(GL_DITHER);
    else glEnable(GL_DITHER);
    alpha_gradient(w, h);
    frag_defaults();
}

const conf_scene conf_scenes_fragment[] = {
    { .name = "frag_blend_grid", .width = 128, .height = 114, .frames = 2, .draw = draw_blend_grid,
      .desc = "every GL 1.1 blend factor pair: 9 source (columns) x 8 destination factors (rows) over gradients with "
              "varying source and destination alpha; frame 1 saturates" },
    { .name = "frag_blend_common", .width = 96, .height = 96, .frames = 5, .draw = draw_blend_common,
      .desc = "lit translucent spheres: SRC_ALPHA/1-SRC_ALPHA, ONE/ONE, DST_COLOR/ZERO, 1-DST_ALPHA/DST_ALPHA, SRC_ALPHA_SATURATE/ONE" },
    { .name = "frag_alpha_test", .width = 64, .height = 64, .frames = 8, .draw = draw_alpha_test,
      .desc = "glAlphaFunc NEVER / LESS / EQUAL / LEQUAL / GREATER / NOTEQUAL / GEQUAL / ALWAYS, reference 0.4" },
    { .name = "frag_alpha_ref", .width = 64, .height = 64, .frames = 6, .draw = draw_alpha_ref,
      .desc = "GREATER / LEQUAL against references 0, 1, .25, .75, -1 and 2 (clamped)" },
    { .name = "frag_scissor", .width = 64, .height = 64, .frames = 4, .draw = draw_scissor,
      .desc = "scissor box inside / partly outside / zero width / glClear under one box and drawing under another" },
    { .name = "frag_color_mask", .width = 64, .height = 64, .frames = 4, .draw = draw_color_mask,
      .desc = "glColorMask R+A / G+B / A only / glClear under G+B+A, then R+G with blending" },
    { .name = "frag_stencil", .width = 64, .height = 64, .frames = 4, .draw = draw_stencil,
      .desc = "stencil REPLACE + EQUAL/NOTEQUAL / INCR DECR + LESS/GREATER / INVERT with masks / depth-fail and depth-pass ops" },
    { .name = "frag_dither", .width = 64, .height = 64, .frames = 2, .draw = draw_dither,
      .desc = "GL_DITHER enabled / disabled on a gradient (no effect on an 8-bit buffer)" },
    CONF_END
};
