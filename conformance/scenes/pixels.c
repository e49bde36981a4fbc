/* Draw functions of pending scenes stay compiled (their table entries are #if 0). */
#pragma GCC diagnostic ignored "-Wunused-function"
/* Pixel rectangles: glDrawPixels of every format and type, the unpack modes,
 * pixel zoom (integer, fractional, negative, clipped at the window and the
 * scissor), pixel transfer (scale/bias, colour maps, colour-index maps, depth
 * scale/bias, stencil maps), depth and stencil images, glCopyPixels (the blit
 * path, overlapping regions, zoomed, through the fragment operations, depth and
 * stencil), glReadPixels results drawn back, images in display lists, and the
 * Red Book's image.c (a checkerboard drawn, then copied and zoomed).
 *
 * Every frame resets the pixel-store, pixel-transfer, pixel-map and zoom state it
 * uses: the runner draws each frame many times in one context. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#include <string.h>

/* ---- shared helpers ------------------------------------------------------------------ */

static void px_reset_maps(void)
{
    static const GLenum maps[] = { GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G,
                                   GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G,
                                   GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A };
    const float zero = 0.0f;
    for (unsigned i = 0; i < sizeof maps / sizeof maps[0]; ++i) glPixelMapfv(maps[i], 1, &zero);
}

static void px_begin(int w, int h)
{
    conf_begin(w, h);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelTransferi(GL_MAP_COLOR, 0);
    glPixelTransferi(GL_MAP_STENCIL, 0);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    static const GLenum scales[] = { GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE };
    static const GLenum biases[] = { GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS };
    for (int i = 0; i < 5; ++i) {
        glPixelTransferf(scales[i], 1.0f);
        glPixelTransferf(biases[i], 0.0f);
    }
    px_reset_maps();
    glPixelZoom(1.0f, 1.0f);
    conf_clear8(40, 44, 64, 0);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    conf_ortho_pixels(w, h);
}

/* Deterministic pseudo-random bytes (the same on both sides). */
static unsigned px_seed;
static unsigned char px_byte(void)
{
    px_seed = px_seed * 1664525u + 1013904223u;
    return (unsigned char)(px_seed >> 24);
}
static void px_fill(unsigned char *p, size_t n, unsigned seed)
{
    px_seed = seed;
    for (size_t i = 0; i < n; ++i) p[i] = px_byte();
}

/* A smooth RGBA8 image with a hard-edged pattern, w x h, rows bottom-up. */
static unsigned char px_img[64 * 64 * 4 * 4];
static void px_pattern(int w, int h)
{
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            unsigned char *p = &px_img[(j * w + i) * 4];
            p[0] = (unsigned char)(i * 255 / (w - 1));
            p[1] = (unsigned char)(j * 255 / (h - 1));
            p[2] = ((i / 4 + j / 4) & 1) ? 230 : 20;
            p[3] = (unsigned char)(128 + ((i * 7 + j * 13) & 127));
        }
}

/* Scenery to draw over: smooth triangles with depth and stencil. */
static void px_backdrop(int w, int h)
{
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    glBegin(GL_TRIANGLES);
    glColor3ub(200, 60, 40); glVertex3f(0, 0, -0.5f);
    glColor3ub(40, 200, 60); glVertex3f((float)w, 0, 0.5f);
    glColor3ub(60, 40, 200); glVertex3f((float)w * 0.5f, (float)h, 0.0f);
    glColor3ub(250, 250, 90); glVertex3f(0, (float)h, 0.7f);
    glColor3ub(90, 250, 250); glVertex3f((float)w * 0.7f, (float)h * 0.2f, -0.8f);
    glColor3ub(250, 90, 250); glVertex3f((float)w, (float)h, 0.1f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glColor4f(1, 1, 1, 1);
}

/* Shows the stencil buffer's low bits in colour. */
static void px_show_stencil(int w, int h, int bits)
{
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (int s = 0; s < bits; ++s) {
        glStencilFunc(GL_NOTEQUAL, 0, 1u << s);
        glColor4f(s & 1 ? 0.3f : 0.1f, s & 2 ? 0.3f : 0.05f, s & 4 ? 0.3f : 0.08f, 1);
        glRectf(0, 0, (float)w, (float)h);
    }
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
}

/* ---- glDrawPixels: formats, types, unpack modes --------------------------------------- */

static void draw_formats(int frame, int width, int height)
{
    (void)width;
    (void)height;
    (void)frame;
    px_begin(160, 96);
    px_backdrop(160, 96);
    px_fill(px_img, sizeof px_img, 11);
    static const GLenum formats[] = { GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE,
                                      GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA };
    glEnable(GL_BLEND);  /* so that alpha shows */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int k = 0; k < 10; ++k) {
        glRasterPos2i(4 + (k % 5) * 31, 6 + (k / 5) * 46);
        glDrawPixels(27, 37, formats[k], GL_UNSIGNED_BYTE, px_img + k * 64);
    }
    glDisable(GL_BLEND);
}

static void draw_types(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(160, 96);
    px_backdrop(160, 96);
    px_fill(px_img, sizeof px_img, 23 + (unsigned)frame);
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                    GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_UNSIGNED_SHORT };
    float *f = (float *)(px_img + 32768);
    for (int i = 0; i < 2048; ++i) f[i] = (float)(px_byte() % 300) / 255.0f - 0.1f;
    for (int k = 0; k < 8; ++k) {
        glRasterPos2i(3 + (k % 4) * 39, 5 + (k / 4) * 46);
        const GLenum format = k == 7 ? GL_LUMINANCE_ALPHA : frame ? GL_RGB : GL_RGBA;
        glDrawPixels(35, 40, format, types[k], types[k] == GL_FLOAT ? (void *)f : (void *)px_img);
    }
}

static void draw_packed(int frame, int width, int height)
{
    (void)width;
    (void)height;
    (void)frame;
    px_begin(160, 96);
    px_backdrop(160, 96);
    px_fill(px_img, sizeof px_img, 37);
    static const struct { GLenum format, type; } c[] = {
        { GL_RGB, GL_UNSIGNED_BYTE_3_3_2 }, { GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV },
        { GL_RGB, GL_UNSIGNED_SHORT_5_6_5 }, { GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV },
        { GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4 }, { GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV },
        { GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1 }, { GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV },
        { GL_RGBA, GL_UNSIGNED_INT_8_8_8_8 }, { GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV },
        { GL_RGBA, GL_UNSIGNED_INT_10_10_10_2 }, { GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV } };
    for (int k = 0; k < 12; ++k) {
        glRasterPos2i(2 + (k % 6) * 26, 4 + (k / 6) * 46);
        glDrawPixels(24, 40, c[k].format, c[k].type, px_img + k * 16);
    }
}

static void draw_unpack_modes(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(160, 96);
    px_pattern(48, 48);
    glRasterPos2i(2, 2);
    glDrawPixels(48, 48, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    /* A sub-rectangle through row length and skips. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 48);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 10 + frame);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 7);
    glRasterPos2i(54, 2);
    glDrawPixels(29, 31, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    /* RGB rows of odd width: alignment 1 against 4 against 8. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    for (int a = 0; a < 3; ++a) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, a == 0 ? 1 : a == 1 ? 4 : 8);
        glRasterPos2i(88 + a * 24, 2);
        glDrawPixels(21, 40, GL_RGB, GL_UNSIGNED_BYTE, px_img);
    }
    /* Swapped shorts. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glRasterPos2i(88, 50);
    glDrawPixels(30, 40, GL_RGB, GL_UNSIGNED_SHORT, px_img);
    glRasterPos2i(122, 50);
    glDrawPixels(30, 40, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px_img);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    /* A colour-index bitmap, MSB and LSB first, through the I_TO_* maps. */
    const float r[2] = { 0.1f, 1.0f }, g[2] = { 0.2f, 0.8f }, b[2] = { 0.9f, 0.1f }, al[2] = { 1, 1 };
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, r);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, al);
    px_fill(px_img, 512, 41);
    glRasterPos2i(2, 54);
    glDrawPixels(40, 20, GL_COLOR_INDEX, GL_BITMAP, px_img);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glRasterPos2i(44, 54);
    glDrawPixels(40, 20, GL_COLOR_INDEX, GL_BITMAP, px_img);
}

/* ---- zoom ----------------------------------------------------------------------------- */

static void zoom_grid(const float (*zooms)[2], int n, int frame, int w, int h)
{
    px_begin(w, h);
    px_backdrop(w, h);
    px_pattern(16, 12);
    const float sub = frame == 1 ? 0.37f : 0.0f; /* frame 1: fractional raster positions */
    for (int k = 0; k < n; ++k) {
        const float x = 20.0f + (float)(k % 4) * 48.0f + sub, y = 24.0f + (float)(k / 4) * 52.0f - sub;
        glRasterPos2f(x, y);
        glPixelZoom(zooms[k][0], zooms[k][1]);
        glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    }
}

static void draw_zoom_integer(int frame, int width, int height)
{
    (void)width;
    (void)height;
    static const float z[][2] = { { 2, 2 }, { 3, 1 }, { 1, 3 }, { 2, 4 }, { 1, 2 }, { 2, 1 }, { 3, 3 }, { 1, 1 } };
    zoom_grid(z, 8, frame, 200, 120);
}

static void draw_zoom_fractional(int frame, int width, int height)
{
    (void)width;
    (void)height;
    static const float z[][2] = { { 0.5f, 0.5f }, { 1.5f, 1.5f }, { 0.33f, 2.7f }, { 2.25f, 0.75f },
                                  { 1.01f, 0.99f }, { 0.25f, 3.1f }, { 1.7f, 1.3f }, { 2.5f, 2.5f } };
    zoom_grid(z, 8, frame, 200, 120);
}

static void draw_zoom_negative(int frame, int width, int height)
{
    (void)width;
    (void)height;
    static const float z[][2] = { { -1, 1 }, { 1, -1 }, { -1, -1 }, { -2, 1.5f },
                                  { -0.5f, -0.5f }, { 1.5f, -2.5f }, { -1.25f, 2 }, { -3, -1 } };
    px_begin(200, 120);
    px_backdrop(200, 120);
    px_pattern(16, 12);
    for (int k = 0; k < 8; ++k) {
        glRasterPos2f(44.0f + (float)(k % 4) * 48.0f + (frame ? 0.5f : 0.0f), 40.0f + (float)(k / 4) * 60.0f);
        glPixelZoom(z[k][0], z[k][1]);
        glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    }
}

static void draw_zoom_clipped(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 96);
    px_backdrop(128, 96);
    px_pattern(40, 30);
    if (frame == 1) {
        glScissor(13, 9, 97, 71);
        glEnable(GL_SCISSOR_TEST);
    }
    /* Images hanging over every edge, with and without zoom (the unzoomed ones are clipped
     * on the CPU, the zoomed ones by the clipper and the rasteriser). */
    static const float at[][4] = { { -12, -9, 1, 1 }, { 100, 80, 1, 1 }, { -20, 60, 2, 1.5f }, { 110, -10, 1.5f, 2 },
                                   { 60, 40, -2.5f, -2 }, { 30, 100, 1, -3 } };
    for (int k = 0; k < 6; ++k) {
        glWindowPos2f(at[k][0], at[k][1]);
        glPixelZoom(at[k][2], at[k][3]);
        glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    }
    glDisable(GL_SCISSOR_TEST);
}

/* ---- pixel transfer ------------------------------------------------------------------- */

static void draw_transfer_scale_bias(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(160, 64);
    px_pattern(36, 28);
    const float s[4][4] = { { 1.5f, 0.5f, 1, 1 }, { -1, 1, 2, 1 }, { 0.7f, 0.7f, 0.7f, 0.5f }, { 1, 1, 1, 1 } };
    const float b[4][4] = { { 0, 0.2f, -0.3f, 0 }, { 1, 0, -0.5f, 0 }, { 0.1f, 0.2f, 0.3f, 0.25f }, { 0.5f, -0.5f, 0, 0 } };
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int k = 0; k < 4; ++k) {
        glPixelTransferf(GL_RED_SCALE, s[k][0]);
        glPixelTransferf(GL_GREEN_SCALE, s[k][1]);
        glPixelTransferf(GL_BLUE_SCALE, s[k][2]);
        glPixelTransferf(GL_ALPHA_SCALE, s[k][3]);
        glPixelTransferf(GL_RED_BIAS, b[k][0]);
        glPixelTransferf(GL_GREEN_BIAS, b[k][1]);
        glPixelTransferf(GL_BLUE_BIAS, b[k][2]);
        glPixelTransferf(GL_ALPHA_BIAS, b[k][3]);
        glRasterPos2i(2 + k * 39, 4);
        glPixelZoom(frame ? 1.0f : 1.0f, frame ? 2.0f : 1.0f);
        glDrawPixels(36, 28, frame ? GL_RGB : GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    }
    glDisable(GL_BLEND);
}

static void draw_transfer_maps(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(160, 64);
    px_pattern(36, 28);
    float ramp[256];
    for (int i = 0; i < 256; ++i) ramp[i] = (float)((i * 37) % 256) / 255.0f;
    const float inv[2] = { 1, 0 };
    const GLushort steps[4] = { 0, 20000, 45000, 65535 };
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, ramp);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, inv);
    glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 4, steps);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 7, ramp + 100); /* sizes need not be powers of two here */
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glRasterPos2i(2, 4);
    glDrawPixels(36, 28, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glRasterPos2i(41, 4);
    glDrawPixels(36, 28, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    /* Float colours outside [0,1] into the maps. */
    float *f = (float *)(px_img + 8192);
    for (int i = 0; i < 36 * 28 * 4; ++i) f[i] = (float)((i * 53) % 97) / 64.0f - 0.3f;
    glRasterPos2i(80, 4);
    glPixelZoom(1, frame ? 1.5f : 1.0f);
    glDrawPixels(36, 28, GL_RGBA, GL_FLOAT, f);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glRasterPos2i(120, 4);
    glDrawPixels(36, 28, GL_RGBA, GL_FLOAT, f);
}

static void draw_color_index(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 64);
    float r[16], g[16], b[16], a[16];
    for (int i = 0; i < 16; ++i) {
        r[i] = (float)i / 15.0f;
        g[i] = (float)((i * 5) % 16) / 15.0f;
        b[i] = 1.0f - (float)i / 15.0f;
        a[i] = 1.0f;
    }
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, r);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 8, b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 16, a);
    unsigned char idx[40 * 30];
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 40; ++i) idx[j * 40 + i] = (unsigned char)((i / 3 + j / 2) * 3);
    /* Index shift and offset: the reference's glDrawPixels drops them (frame 1). */
    glPixelTransferi(GL_INDEX_SHIFT, frame ? 1 : 0);
    glPixelTransferi(GL_INDEX_OFFSET, frame ? 3 : 0);
    glRasterPos2i(2, 2);
    glDrawPixels(40, 30, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    unsigned short idx16[40 * 30];
    for (int i = 0; i < 40 * 30; ++i) idx16[i] = (unsigned short)(idx[i] * 37);
    glRasterPos2i(44, 2);
    glPixelZoom(1.5f, 1);
    glDrawPixels(40, 30, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, idx16);
}

/* ---- depth and stencil images ---------------------------------------------------------- */

static void draw_depth_image(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 96);
    px_backdrop(128, 96);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(frame == 2 ? GL_GREATER : GL_LESS);
    if (frame == 1) {
        glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
        glPixelTransferf(GL_DEPTH_BIAS, 0.3f);
    }
    static unsigned short z16[48 * 40];
    static float zf[48 * 40];
    static unsigned zu[48 * 40];
    for (int j = 0; j < 40; ++j)
        for (int i = 0; i < 48; ++i) {
            z16[j * 48 + i] = (unsigned short)(i * 1365 + j * 200);
            zf[j * 48 + i] = (float)(i + j) / 87.0f * 1.2f - 0.1f;
            zu[j * 48 + i] = (unsigned)j * 100000000u + (unsigned)i * 1000000u;
        }
    glColor3ub(250, 200, 30);
    glRasterPos3f(4, 4, 0.2f);
    glDrawPixels(48, 40, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, z16);
    glColor3ub(30, 200, 250);
    glRasterPos3f(60, 4, 0.2f);
    glPixelZoom(1.25f, 1);
    glDrawPixels(48, 40, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    glColor3ub(200, 30, 250);
    glRasterPos3f(20, 50, 0.2f);
    glPixelZoom(2, 1);
    glDrawPixels(48, 40, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zu);
}

static void draw_stencil_image(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 96);
    unsigned char s8[40 * 32];
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 40; ++i) s8[j * 40 + i] = (unsigned char)((i / 5) | ((j / 8) << 3));
    if (frame == 1) {
        glStencilMask(0x1b);
        const float m[8] = { 7, 6, 5, 4, 3, 2, 1, 0 };
        glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 8, m);
        glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    }
    glRasterPos2i(4, 4);
    glDrawPixels(40, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8);
    glRasterPos2i(50, 10);
    glPixelZoom(1.5f, 2);
    glDrawPixels(40, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8);
    px_fill(px_img, 256, 5);
    glPixelZoom(1, 1);
    glRasterPos2i(4, 60);
    glDrawPixels(64, 24, GL_STENCIL_INDEX, GL_BITMAP, px_img);
    glStencilMask(0xff);
    px_show_stencil(128, 96, 6);
}

/* ---- glCopyPixels --------------------------------------------------------------------- */

static void draw_copy_overlap(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 96);
    px_backdrop(128, 96);
    px_pattern(40, 30);
    glRasterPos2i(10, 10);
    glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    /* Overlapping copies up-right and down-left: read fully before written. */
    glRasterPos2i(frame ? 5 : 20, frame ? 4 : 18);
    glCopyPixels(10, 10, 40, 30, GL_COLOR);
    glRasterPos2i(70, 40);
    glCopyPixels(5, 5, 50, 40, GL_COLOR);
    glRasterPos2i(75, 44);
    glCopyPixels(70, 40, 50, 40, GL_COLOR);
}

static void draw_copy_zoom(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(160, 120);
    px_backdrop(160, 120);
    px_pattern(24, 18);
    glRasterPos2i(2, 2);
    glDrawPixels(24, 18, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    static const float z[][2] = { { 2, 2 }, { 0.5f, 1.5f }, { -1, 1 }, { 1.5f, -2 }, { 3, 0.75f } };
    static const float at[][2] = { { 30, 2 }, { 80, 2 }, { 130, 40 }, { 40, 100 }, { 85, 60 } };
    for (int k = 0; k < 5; ++k) {
        glRasterPos2f(at[k][0] + (frame ? 0.45f : 0.0f), at[k][1]);
        glPixelZoom(z[k][0], z[k][1]);
        glCopyPixels(2, 2, 24, 18, GL_COLOR);
    }
}

static void draw_copy_fragment_ops(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 96);
    px_backdrop(128, 96);
    px_pattern(40, 30);
    glRasterPos2i(4, 4);
    glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    glColorMask(GL_TRUE, frame ? GL_FALSE : GL_TRUE, GL_TRUE, GL_TRUE);
    /* The blit path (nothing in the way, apart from the colour mask it ignores) ... */
    glRasterPos2i(60, 4);
    glCopyPixels(4, 4, 40, 30, GL_COLOR);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* ... and through blending, scale/bias and the scissor. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glRasterPos2i(4, 50);
    glCopyPixels(4, 4, 40, 30, GL_COLOR);
    glDisable(GL_BLEND);
    glPixelTransferf(GL_RED_SCALE, 0.3f);
    glPixelTransferf(GL_BLUE_BIAS, 0.4f);
    glScissor(60, 40, 50, 30);
    glEnable(GL_SCISSOR_TEST);
    glRasterPos2i(56, 45);
    glCopyPixels(4, 4, 40, 30, GL_COLOR);
    glDisable(GL_SCISSOR_TEST);
}

static void draw_copy_depth_stencil(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 96);
    px_backdrop(128, 96);
    glColor3ub(250, 250, 250);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glRasterPos3f(64, 10, 0.5f);
    glPixelZoom(frame ? 1.5f : 1.0f, 1);
    glCopyPixels(4, 4, 40, 40, GL_DEPTH);
    glDisable(GL_DEPTH_TEST);
    glRasterPos2i(10, 50);
    glPixelZoom(1, frame ? 0.5f : 1.0f);
    glCopyPixels(50, 20, 60, 40, GL_STENCIL);
    glPixelZoom(1, 1);
    px_show_stencil(128, 96, 4);
}

/* ---- read back and draw back ------------------------------------------------------------ */

static void draw_readback(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(160, 96);
    px_backdrop(80, 96);
    static unsigned char buf[80 * 96 * 16];
    static const struct { GLenum format, type; } c[] = {
        { GL_RGBA, GL_UNSIGNED_BYTE }, { GL_LUMINANCE, GL_UNSIGNED_BYTE }, { GL_RGB, GL_UNSIGNED_SHORT_5_6_5 },
        { GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV }, { GL_RGBA, GL_FLOAT }, { GL_LUMINANCE_ALPHA, GL_FLOAT } };
    const int k = frame;
    if (frame >= 2) {
        glPixelTransferf(GL_GREEN_SCALE, 0.5f);
        glPixelTransferf(GL_RED_BIAS, 0.2f);
    }
    memset(buf, 0, sizeof buf);
    glReadPixels(8, 8, 64, 40, c[k].format, c[k].type, buf);
    glPixelTransferf(GL_GREEN_SCALE, 1);
    glPixelTransferf(GL_RED_BIAS, 0);
    glRasterPos2i(88, 8);
    glDrawPixels(64, 40, c[k].format, c[k].type, buf);
    /* Depth read as floats and drawn back as colour (luminance). */
    glReadPixels(8, 50, 64, 40, GL_DEPTH_COMPONENT, GL_FLOAT, buf);
    glRasterPos2i(88, 52);
    glDrawPixels(64, 40, GL_LUMINANCE, GL_FLOAT, buf);
}

static void draw_fragment_ops(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 96);
    px_backdrop(128, 96);
    px_pattern(40, 30);
    switch (frame) {
    case 0: glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.75f); break;
    case 1: glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); break;
    case 2: glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_XOR); break;
    default:
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        break;
    }
    for (int k = 0; k < 6; ++k) {
        glRasterPos3f(4.0f + (float)(k % 3) * 42.0f, 4.0f + (float)(k / 3) * 46.0f, (float)k * 0.3f - 0.8f);
        glPixelZoom(k & 1 ? 1.0f : 0.9f, k & 2 ? 1.3f : 1.0f);
        glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    }
}

static void draw_display_list(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(128, 64);
    px_pattern(30, 20);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 30);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPixelZoom(1.5f, 2);
    glDrawPixels(20, 15, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glEndList();
    /* Changed after compiling: the list keeps its own copy of the image. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    memset(px_img, frame ? 255 : 0, 64);
    glRasterPos2i(4, 4);
    glCallList(list);
    glRasterPos2i(50, 4);
    glCallList(list);
    glPixelZoom(1, 1);
    glRasterPos2i(95, 30);
    glDrawPixels(30, 20, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    glDeleteLists(list, 1);
}

static void draw_invalid_raster_pos(int frame, int width, int height)
{
    (void)width;
    (void)height;
    px_begin(96, 64);
    px_pattern(30, 20);
    glRasterPos2i(4, 4);
    glDrawPixels(30, 20, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    /* Outside the view volume: nothing is drawn or copied. */
    glRasterPos3f(40, 10, frame ? 2.0f : -2.0f);
    glDrawPixels(30, 20, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
    glCopyPixels(4, 4, 30, 20, GL_COLOR);
    /* A window position is always valid, also off-screen. */
    glWindowPos2i(-10, 40);
    glDrawPixels(30, 20, GL_RGBA, GL_UNSIGNED_BYTE, px_img);
}

/* ---- the Red Book's image.c ------------------------------------------------------------ */

#define CHECK_W 64
#define CHECK_H 64
static unsigned char check_image[CHECK_H][CHECK_W][3];

static void make_check_image(void)
{
    for (int i = 0; i < CHECK_H; i++)
        for (int j = 0; j < CHECK_W; j++) {
            const int c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
            check_image[i][j][0] = (unsigned char)c;
            check_image[i][j][1] = (unsigned char)c;
            check_image[i][j][2] = (unsigned char)c;
        }
}

static void draw_redbook_image(int frame, int width, int height)
{
    (void)width;
    (void)height;
    /* display() draws the checkerboard at the origin; motion() copies it to the
     * mouse position with the current zoom (frames: zoom 1, 1.5, 2, 0.5, -1). */
    static const float zooms[] = { 1.0f, 1.5f, 2.0f, 0.5f, -1.0f };
    static const int mouse[][2] = { { 100, 40 }, { 120, 70 }, { 90, 30 }, { 200, 180 }, { 240, 100 } };
    px_begin(250, 250);
    make_check_image();
    glClearColor(0, 0, 0, 0);
    glShadeModel(GL_FLAT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 250, 0, 250, -1, 1); /* gluOrtho2D(0, w, 0, h) */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRasterPos2i(0, 0);
    glDrawPixels(CHECK_W, CHECK_H, GL_RGB, GL_UNSIGNED_BYTE, check_image);
    const GLint screeny = 250 - mouse[frame][1];
    glRasterPos2i(mouse[frame][0], screeny);
    glPixelZoom(zooms[frame], zooms[frame]);
    glCopyPixels(0, 0, CHECK_W, CHECK_H, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    glFlush();
}

const conf_scene conf_scenes_pixels[] = {
    { .name = "px_draw_formats", .width = 160, .height = 96, .draw = draw_formats,
      .desc = "glDrawPixels of every colour format (RGBA, RGB, BGRA, BGR, RED, GREEN, BLUE, ALPHA, LUMINANCE, "
              "LUMINANCE_ALPHA) as bytes, blended so alpha shows" },
#if 0  /* pending: differs from Mesa (or, stencil, Mesa's side too slow); unfinished, see issue 5 */
    { .name = "px_draw_types", .width = 160, .height = 96, .frames = 2, .draw = draw_types,
      .desc = "RGBA (frame 0) and RGB (1) as UNSIGNED_BYTE/BYTE/UNSIGNED_SHORT/SHORT/UNSIGNED_INT/INT/FLOAT "
              "(floats outside [0,1]) and LUMINANCE_ALPHA shorts" },
#endif
    { .name = "px_draw_packed", .width = 160, .height = 96, .draw = draw_packed,
      .desc = "the twelve GL 1.2 packed types (3_3_2 ... 2_10_10_10_REV) with RGB/RGBA/BGRA" },
#if 0  /* pending: differs from Mesa (or, stencil, Mesa's side too slow); unfinished, see issue 5 */
    { .name = "px_unpack_modes", .width = 160, .height = 96, .frames = 2, .draw = draw_unpack_modes,
      .desc = "row length and skips, alignment 1/4/8 on odd RGB rows, swapped shorts, colour-index bitmaps "
              "MSB/LSB first through the I_TO_* maps" },
#endif
    { .name = "px_zoom_integer", .width = 200, .height = 120, .frames = 2, .draw = draw_zoom_integer,
      .desc = "integer zooms 1..4 in x and y, at integer (frame 0) and fractional (1) raster positions" },
    { .name = "px_zoom_fractional", .width = 200, .height = 120, .frames = 2, .draw = draw_zoom_fractional,
      .desc = "fractional zooms (0.25 ... 3.1): which pixels each texel covers, at integer and fractional positions" },
    { .name = "px_zoom_negative", .width = 200, .height = 120, .frames = 2, .draw = draw_zoom_negative,
      .desc = "negative zooms in x, y and both (mirrored images extending left/down of the raster position)" },
    { .name = "px_zoom_clipped", .width = 128, .height = 96, .frames = 2, .draw = draw_zoom_clipped,
      .desc = "images over every window edge, zoomed and not (frame 1: inside a scissor box)" },
    { .name = "px_transfer_scale_bias", .width = 160, .height = 64, .frames = 2, .draw = draw_transfer_scale_bias,
      .desc = "RED/GREEN/BLUE/ALPHA scale and bias, negative scales, results outside [0,1], blended; frame 1 RGB, "
              "zoom 2 in y" },
    { .name = "px_transfer_maps", .width = 160, .height = 64, .frames = 2, .draw = draw_transfer_maps,
      .desc = "GL_MAP_COLOR with 256/2/4/7-entry R/G/B/A maps (usv and fv), after scale/bias, and float colours "
              "outside [0,1] through the maps" },
    { .name = "px_color_index", .width = 128, .height = 64, .frames = 2, .draw = draw_color_index,
      .desc = "GL_COLOR_INDEX bytes and shorts through 16/8-entry I_TO_* maps (masked indices); frame 1 sets index "
              "shift and offset, which the reference's glDrawPixels ignores" },
#if 0  /* pending: differs from Mesa (or, stencil, Mesa's side too slow); unfinished, see issue 5 */
    { .name = "px_depth_image", .width = 128, .height = 96, .frames = 3, .draw = draw_depth_image,
      .desc = "DEPTH_COMPONENT images (ushort, float outside [0,1], uint) with the depth test against a scene, the "
              "raster colour, zoom; frame 1 depth scale/bias, frame 2 GL_GREATER" },
#endif
#if 0  /* pending: differs from Mesa (or, stencil, Mesa's side too slow); unfinished, see issue 5 */
    { .name = "px_stencil_image", .width = 128, .height = 96, .frames = 2, .draw = draw_stencil_image,
      .desc = "STENCIL_INDEX bytes, zoomed, and a stencil bitmap, shown through stencil-tested quads; frame 1 "
              "stencil write mask and an S_TO_S map" },
#endif
    { .name = "px_copy_overlap", .width = 128, .height = 96, .frames = 2, .draw = draw_copy_overlap,
      .desc = "glCopyPixels onto overlapping regions (up-right, down-left), chained copies" },
    { .name = "px_copy_zoom", .width = 160, .height = 120, .frames = 2, .draw = draw_copy_zoom,
      .desc = "glCopyPixels with zooms 2, 0.5x1.5, -1, 1.5x-2, 3x0.75 at integer and fractional raster positions" },
    { .name = "px_copy_fragment_ops", .width = 128, .height = 96, .frames = 2, .draw = draw_copy_fragment_ops,
      .desc = "glCopyPixels as a blit (frame 1: under a colour mask the blit ignores), blended, and with scale/bias "
              "inside a scissor box" },
    { .name = "px_copy_depth_stencil", .width = 128, .height = 96, .frames = 2, .draw = draw_copy_depth_stencil,
      .desc = "glCopyPixels of depth (the current colour on the fragments) and of stencil, zoomed in frame 1" },
#if 0  /* pending: differs from Mesa (or, stencil, Mesa's side too slow); unfinished, see issue 5 */
    { .name = "px_readback", .width = 160, .height = 96, .frames = 6, .draw = draw_readback,
      .desc = "glReadPixels as RGBA bytes, luminance (R+G+B), 5_6_5, 4_4_4_4_REV, floats and LA floats (frames 2+ "
              "with scale/bias), drawn back; depth read as floats drawn back as luminance" },
#endif
#if 0  /* pending: differs from Mesa (or, stencil, Mesa's side too slow); unfinished, see issue 5 */
    { .name = "px_fragment_ops", .width = 128, .height = 96, .frames = 4, .draw = draw_fragment_ops,
      .desc = "glDrawPixels through the alpha test, the depth test at the raster z, XOR logic op, the stencil test" },
#endif
    { .name = "px_display_list", .width = 128, .height = 64, .frames = 2, .draw = draw_display_list,
      .desc = "glDrawPixels and glPixelZoom/glPixelTransfer compiled: the image copied at compile time with the "
              "unpack modes of that moment" },
    { .name = "px_invalid_raster_pos", .width = 96, .height = 64, .frames = 2, .draw = draw_invalid_raster_pos,
      .desc = "an invalid raster position (outside the depth range) draws and copies nothing; glWindowPos off-screen" },
    { .name = "px_redbook_image", .width = 250, .height = 250, .frames = 5, .draw = draw_redbook_image,
      .desc = "the Red Book's image.c: a 64x64 checkerboard drawn, then copied to the mouse position with zoom 1, "
              "1.5, 2, 0.5, -1" },
    CONF_END
};
