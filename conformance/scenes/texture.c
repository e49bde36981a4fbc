/* Texturing: the sampler (NEAREST / LINEAR magnification and minification, the
 * four mipmap filters, per-quad LOD on a floor receding to the horizon, wrap
 * modes with border colour and a 1-texel border image, 1D textures, NPOT
 * sizes, LOD clamps) and everything around it (the environment modes per base
 * format, texture objects switched between draws, texgen, the texture matrix,
 * projective coordinates, sub-image updates, copies from the framebuffer,
 * lighting with separate specular, fog, display lists, incomplete textures).
 * Images follow the Red Book programs checker.c, mipmap.c, texbind.c and
 * texgen.c where a scene names them.
 *
 * conf_begin() does not reset texture state: tex_begin() does, and every frame
 * deletes the textures it creates. */
#include "common.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#ifndef GL_CLAMP_TO_BORDER
#define GL_CLAMP_TO_BORDER 0x812D
#endif
#ifndef GL_MIRRORED_REPEAT
#define GL_MIRRORED_REPEAT 0x8370
#endif
#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#endif
#ifndef GL_SEPARATE_SPECULAR_COLOR
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif

/* ---- helpers ------------------------------------------------------------------------ */

static void tex_reset_state(void)
{
    static const float zero4[4] = { 0, 0, 0, 0 };
    static const float splane[4] = { 1, 0, 0, 0 }, tplane[4] = { 0, 1, 0, 0 };
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, splane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, tplane);
    glTexGenfv(GL_S, GL_EYE_PLANE, splane);
    glTexGenfv(GL_T, GL_EYE_PLANE, tplane);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, zero4);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glBindTexture(GL_TEXTURE_1D, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_FOG);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexCoord4f(0, 0, 0, 1);
}

static void tex_begin(int w, int h)
{
    conf_begin(w, h);
    tex_reset_state();
    conf_clear8(40, 44, 64, 255);
}

static void tex_filters(GLenum target, GLenum min, GLenum mag, GLenum wrap_s, GLenum wrap_t)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)mag);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)wrap_s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)wrap_t);
}

/* A new 2D texture object, bound. */
static GLuint tex_new2d(void)
{
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    return t;
}

static void tex_done(GLuint *names, int n)
{
    tex_reset_state();
    glDeleteTextures(n, names);
}

/* Red Book checker.c: 8-texel squares, black and white (here two colours). */
static void make_checker(GLubyte *img, int size, int square, const GLubyte a[4], const GLubyte b[4])
{
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const GLubyte *c = (((x / square) ^ (y / square)) & 1) ? a : b;
            memcpy(img + 4 * (y * size + x), c, 4);
        }
}

/* A texture with detail at every scale: a colour gradient, a grid and a diagonal. */
static void make_detail(GLubyte *img, int w, int h)
{
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            GLubyte *p = img + 4 * (y * w + x);
            p[0] = (GLubyte)(40 + 200 * x / (w - 1));
            p[1] = (GLubyte)(40 + 200 * y / (h - 1));
            p[2] = (GLubyte)(((x ^ y) & 4) ? 230 : 30);
            p[3] = (GLubyte)(255 - 3 * ((x + y) & 31));
            if (x % 8 == 0 || y % 8 == 0) p[0] = p[1] = p[2] = 250;
            if (x == y) { p[0] = 255; p[1] = 20; p[2] = 20; }
        }
}

/* mipmap.c: every level of a 32x32 pyramid a flat colour of its own. */
static void upload_mipmap_colours(void)
{
    static const GLubyte colours[6][4] = {
        { 255, 255, 0, 255 }, { 255, 0, 255, 255 }, { 255, 0, 0, 255 },
        { 0, 255, 0, 255 },   { 0, 0, 255, 255 },   { 255, 255, 255, 255 },
    };
    static GLubyte img[32 * 32 * 4];
    for (int level = 0, size = 32; size >= 1; ++level, size /= 2) {
        for (int i = 0; i < size * size; ++i) memcpy(img + 4 * i, colours[level], 4);
        /* a dark cross so the texel grid of each level shows too */
        for (int i = 0; i < size; ++i) {
            img[4 * (i * size + size / 2) + 1] /= 2;
            img[4 * ((size / 2) * size + i) + 1] /= 2;
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
}

/* Box-filtered mipmaps of a square RGBA8 image (as gluBuild2DMipmaps would, without GLU). */
static void upload_with_mipmaps(GLubyte *img, int size)
{
    static GLubyte next[128 * 128 * 4];
    int level = 0;
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    while (size > 1) {
        const int half = size / 2;
        for (int y = 0; y < half; ++y)
            for (int x = 0; x < half; ++x)
                for (int c = 0; c < 4; ++c) {
                    const int sum = img[4 * ((2 * y) * size + 2 * x) + c] + img[4 * ((2 * y) * size + 2 * x + 1) + c] +
                                    img[4 * ((2 * y + 1) * size + 2 * x) + c] +
                                    img[4 * ((2 * y + 1) * size + 2 * x + 1) + c];
                    next[4 * (y * half + x) + c] = (GLubyte)((sum + 2) / 4);
                }
        memcpy(img, next, (size_t)(half * half * 4));
        size = half;
        glTexImage2D(GL_TEXTURE_2D, ++level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
}

static void quad_st(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0); glVertex2f(x0, y0);
    glTexCoord2f(s1, t0); glVertex2f(x1, y0);
    glTexCoord2f(s1, t1); glVertex2f(x1, y1);
    glTexCoord2f(s0, t1); glVertex2f(x0, y1);
    glEnd();
}

/* A floor from z = -1 to z = -60 under a 60-degree frustum: the LOD grows to the horizon. */
static void draw_floor(float reps)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);
    glTexCoord2f(0, 0); glVertex3f(-4, -1, -1);
    glTexCoord2f(reps, 0); glVertex3f(4, -1, -1);
    glTexCoord2f(reps, reps * 8); glVertex3f(4, -1, -60);
    glTexCoord2f(0, reps * 8); glVertex3f(-4, -1, -60);
    glEnd();
}

/* A latitude/longitude sphere with normals and (s, t) = (longitude, latitude). */
static void tex_sphere(int slices, int stacks)
{
    const double pi = 3.14159265358979323846;
    for (int j = 0; j < stacks; ++j) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= slices; ++i) {
            for (int k = 1; k >= 0; --k) {
                const double lat = pi * ((double)(j + k) / stacks - 0.5), lon = 2 * pi * i / slices;
                const float x = (float)(cos(lat) * cos(lon)), y = (float)sin(lat), z = (float)(cos(lat) * sin(lon));
                glNormal3f(x, y, z);
                glTexCoord2f((float)i / (float)slices, (float)(j + k) / (float)stacks);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

static GLubyte tex_img[128 * 128 * 4];
static const GLubyte k_white[4] = { 255, 255, 255, 255 }, k_black[4] = { 0, 0, 0, 255 };
static const GLubyte k_orange[4] = { 250, 140, 20, 255 }, k_teal[4] = { 20, 120, 140, 255 };

/* ---- checker.c and magnification / minification -------------------------------------- */

static void draw_checker(GLenum filter)
{
    GLuint t = tex_new2d();
    make_checker(tex_img, 64, 8, k_white, k_black);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, filter, filter, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    conf_perspective(60.0, 4.0 / 3.0, 1.0, 30.0);
    glTranslatef(0, 0, -3.6f);
    glBegin(GL_QUADS); /* checker.c's two quads: one facing the eye, one at an angle */
    glTexCoord2f(0, 0); glVertex3f(-2.0f, -1.0f, 0.0f);
    glTexCoord2f(0, 1); glVertex3f(-2.0f, 1.0f, 0.0f);
    glTexCoord2f(1, 1); glVertex3f(0.0f, 1.0f, 0.0f);
    glTexCoord2f(1, 0); glVertex3f(0.0f, -1.0f, 0.0f);
    glTexCoord2f(0, 0); glVertex3f(1.0f, -1.0f, 0.0f);
    glTexCoord2f(0, 1); glVertex3f(1.0f, 1.0f, 0.0f);
    glTexCoord2f(1, 1); glVertex3f(2.41421f, 1.0f, -1.41421f);
    glTexCoord2f(1, 0); glVertex3f(2.41421f, -1.0f, -1.41421f);
    glEnd();
    tex_done(&t, 1);
}

static void draw_checker_nearest(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_checker(GL_NEAREST);
}

static void draw_checker_linear(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_checker(GL_LINEAR);
}

/* A 4x4 texture blown up over most of the window, and a rotated copy. */
static void draw_magnify(GLenum filter, int w, int h)
{
    static const GLubyte tiny[4 * 4 * 4] = {
        255, 0,   0,   255, 0,   255, 0,   255, 0,   0,   255, 255, 255, 255, 255, 255,
        255, 255, 0,   255, 0,   0,   0,   255, 255, 0,   255, 255, 0,   255, 255, 255,
        128, 64,  0,   255, 64,  128, 255, 255, 255, 128, 64,  255, 30,  30,  30,  255,
        200, 200, 200, 255, 90,  0,   160, 255, 0,   90,  40,  255, 250, 180, 200, 255,
    };
    GLuint t = tex_new2d();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tiny);
    tex_filters(GL_TEXTURE_2D, filter, filter, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    quad_st(4, 4, 60, 60, 0, 0, 1, 1);
    glTranslatef(94, 32, 0);
    glRotatef(30, 0, 0, 1);
    quad_st(-26, -26, 26, 26, -0.25f, -0.25f, 1.25f, 1.25f);
    tex_done(&t, 1);
}

static void draw_mag_nearest(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_magnify(GL_NEAREST, w, h);
}

static void draw_mag_linear(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_magnify(GL_LINEAR, w, h);
}

/* A detailed 64x64 texture without mipmaps squeezed onto smaller and smaller quads. */
static void draw_minify(GLenum filter, int w, int h)
{
    GLuint t = tex_new2d();
    make_detail(tex_img, 64, 64);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, filter, filter, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    float x = 2;
    for (int size = 48; size >= 6; size = size * 2 / 3) {
        quad_st(x, 4, x + (float)size, 4 + (float)size, 0, 0, 1, 1);
        quad_st(x, 60, x + (float)size, 60 + (float)size * 0.5f, 0, 0, 2, 1); /* anisotropic */
        x += (float)size + 2;
    }
    tex_done(&t, 1);
}

static void draw_min_nearest(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_minify(GL_NEAREST, w, h);
}

static void draw_min_linear(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_minify(GL_LINEAR, w, h);
}

/* ---- mipmap.c: every filter on a receding floor with a colour per level --------------- */

static void draw_mipmap_filter(GLenum min, GLenum mag, int w, int h)
{
    GLuint t = tex_new2d();
    upload_mipmap_colours();
    tex_filters(GL_TEXTURE_2D, min, mag, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
    conf_perspective(60.0, (double)w / (double)h, 0.5, 80.0);
    draw_floor(3.0f);
    /* and mipmap.c's quad, tilted so its LOD varies across it */
    glTranslatef(0, 0.6f, -4.0f);
    glRotatef(-60, 0, 1, 0);
    quad_st(-1.2f, -0.3f, 1.2f, 0.9f, 0, 0, 4, 2);
    tex_done(&t, 1);
}

static void draw_mip_nearest(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_mipmap_filter(GL_NEAREST, GL_NEAREST, w, h);
}

static void draw_mip_linear(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_mipmap_filter(GL_LINEAR, GL_LINEAR, w, h);
}

static void draw_mip_nn(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_mipmap_filter(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, w, h);
}

static void draw_mip_ln(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_mipmap_filter(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, w, h);
}

static void draw_mip_nl(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_mipmap_filter(GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, w, h);
}

static void draw_mip_ll(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_mipmap_filter(GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, w, h);
}

/* A checker floor with box-filtered mipmaps receding to the horizon (trilinear). */
static void draw_floor_perspective(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = tex_new2d();
    make_checker(tex_img, 64, 8, k_orange, k_teal);
    upload_with_mipmaps(tex_img, 64);
    tex_filters(GL_TEXTURE_2D, frame == 0 ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT,
                GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    conf_perspective(60.0, (double)w / (double)h, 0.5, 80.0);
    glRotatef(8, 0, 1, 0);
    draw_floor(4.0f);
    tex_done(&t, 1);
}

/* Minimum / maximum LOD, base and maximum level on the mipmap.c pyramid. */
static void draw_lod_clamps(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = tex_new2d();
    upload_mipmap_colours();
    tex_filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    if (frame == 0) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.5f);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.25f);
    } else {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_perspective(60.0, (double)w / (double)h, 0.5, 80.0);
    draw_floor(3.0f);
    tex_done(&t, 1);
}

/* ---- wrap modes, border colour, border texels ---------------------------------------- */

static void draw_wrap(GLenum wrap_s, GLenum wrap_t, GLenum filter, int w, int h)
{
    static const float border[4] = { 0.9f, 0.2f, 0.6f, 1.0f };
    GLuint t = tex_new2d();
    make_checker(tex_img, 8, 2, k_orange, k_teal);
    for (int i = 0; i < 8; ++i) tex_img[4 * (i * 8 + i) + 1] = 255; /* a diagonal shows the orientation */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, filter, filter, wrap_s, wrap_t);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    quad_st(4, 4, 60, 60, -1.0f, -1.0f, 2.0f, 2.0f);           /* linear filter: the edges show */
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST, wrap_s, wrap_t);
    quad_st(68, 4, 124, 60, -0.75f, -0.5f, 1.75f, 1.5f);       /* nearest */
    tex_done(&t, 1);
}

static void draw_wrap_repeat(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_wrap(GL_REPEAT, GL_REPEAT, GL_LINEAR, w, h);
}

static void draw_wrap_clamp(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_wrap(GL_CLAMP, GL_CLAMP, GL_LINEAR, w, h);
}

static void draw_wrap_clamp_edge(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_wrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, GL_LINEAR, w, h);
}

static void draw_wrap_clamp_border(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_wrap(GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER, GL_LINEAR, w, h);
}

static void draw_wrap_mixed(int frame, int w, int h)
{
    tex_begin(w, h);
    if (frame == 0)
        draw_wrap(GL_REPEAT, GL_CLAMP, GL_LINEAR, w, h);
    else
        draw_wrap(GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_LINEAR, w, h);
}

/* A 10x10 image with a 1-texel border (8x8 inside): the reference strips the border. */
static void draw_border_texels(int frame, int w, int h)
{
    static const float border[4] = { 0.2f, 0.9f, 0.3f, 1.0f };
    tex_begin(w, h);
    GLuint t = tex_new2d();
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) {
            GLubyte *p = tex_img + 4 * (y * 10 + x);
            const int edge = x == 0 || y == 0 || x == 9 || y == 9;
            p[0] = edge ? 255 : (GLubyte)(30 * x);
            p[1] = edge ? 0 : (GLubyte)(30 * y);
            p[2] = edge ? 0 : 160;
            p[3] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, frame == 0 ? GL_CLAMP : GL_CLAMP_TO_EDGE,
                frame == 0 ? GL_CLAMP : GL_CLAMP_TO_EDGE);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    quad_st(8, 8, 88, 88, -0.25f, -0.25f, 1.25f, 1.25f);
    tex_done(&t, 1);
}

/* Non-power-of-two sizes (the reference accepts them): repeat and GL_CLAMP, linear. */
static void draw_npot(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    GLuint t = tex_new2d();
    make_detail(tex_img, 12, 10);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 12, 10, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    quad_st(4, 4, 60, 60, -0.5f, -0.5f, 1.5f, 1.5f);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    quad_st(68, 4, 124, 30, -0.3f, 0.0f, 2.2f, 1.0f);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_CLAMP, GL_CLAMP);
    quad_st(68, 34, 124, 60, -0.2f, -0.2f, 1.2f, 1.2f);
    tex_done(&t, 1);
}

/* A 1D rainbow on a fan (linear) and on strips (nearest, then mipmapped). */
static void draw_tex1d(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_1D, t);
    GLubyte line[32 * 4];
    for (int level = 0, n = 32; n >= 1; ++level, n /= 2) {
        for (int i = 0; i < n; ++i) {
            const double a = 6.2831853 * i / n;
            line[4 * i + 0] = (GLubyte)(128 + 120 * cos(a));
            line[4 * i + 1] = (GLubyte)(128 + 120 * cos(a + 2.094));
            line[4 * i + 2] = (GLubyte)(128 + 120 * cos(a + 4.189));
            line[4 * i + 3] = 255;
        }
        if (level > 0)
            for (int i = 0; i < n; ++i) line[4 * i + 1] = (GLubyte)(40 * level); /* levels look different */
        glTexImage1D(GL_TEXTURE_1D, level, GL_RGBA, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
        if (frame == 0) break;
    }
    tex_filters(GL_TEXTURE_1D, frame == 0 ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_1D);
    conf_ortho_pixels(w, h);
    glBegin(GL_TRIANGLE_FAN);
    glTexCoord1f(0.5f); glVertex2f(32, 32);
    for (int i = 0; i <= 16; ++i) {
        const double a = 6.2831853 * i / 16;
        glTexCoord1f((float)i / 16.0f);
        glVertex2f((float)(32 + 28 * cos(a)), (float)(32 + 28 * sin(a)));
    }
    glEnd();
    tex_filters(GL_TEXTURE_1D, frame == 0 ? GL_NEAREST : GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    for (int r = 0; r < 4; ++r) {
        glBegin(GL_QUAD_STRIP);
        glTexCoord1f(0); glVertex2f(68, 4 + 14.0f * r);
        glTexCoord1f(0); glVertex2f(68, 16 + 14.0f * r);
        glTexCoord1f((float)(1 << (2 * r))); glVertex2f(124, 4 + 14.0f * r);
        glTexCoord1f((float)(1 << (2 * r))); glVertex2f(124, 16 + 14.0f * r);
        glEnd();
    }
    glDisable(GL_TEXTURE_1D);
    glDeleteTextures(1, &t);
    tex_reset_state();
}

/* ---- the texture environment: one mode, six base formats, smooth fragment colours ----- */

static void draw_env(GLenum mode, int w, int h)
{
    static const GLenum formats[6] = { GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_ALPHA };
    static const float env_colour[4] = { 0.2f, 0.7f, 1.0f, 0.4f };
    GLuint t[6];
    glGenTextures(6, t);
    GLubyte src[16 * 16 * 4];
    make_detail(tex_img, 16, 16);
    conf_ortho_pixels(w, h);
    glEnable(GL_BLEND); /* the alpha the environment leaves shows against the background */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
    for (int f = 0; f < 6; ++f) {
        const GLenum fmt = formats[f];
        const int n = fmt == GL_RGBA ? 4 : fmt == GL_RGB ? 3 : fmt == GL_LUMINANCE_ALPHA ? 2 : 1;
        for (int i = 0; i < 256; ++i)
            for (int c = 0; c < n; ++c)
                src[i * n + c] = (n == 2 && c == 1) || (fmt == GL_ALPHA) ? tex_img[4 * i + 3] : tex_img[4 * i + c];
        glBindTexture(GL_TEXTURE_2D, t[f]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)fmt, 16, 16, 0, fmt == GL_INTENSITY ? GL_LUMINANCE : fmt,
                     GL_UNSIGNED_BYTE, src);
        tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
        glEnable(GL_TEXTURE_2D);
        const float x = 4.0f + 41.0f * (float)(f % 3), y = 4.0f + 41.0f * (float)(f / 3);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.3f, 0.2f, 1.0f); glTexCoord2f(0, 0); glVertex2f(x, y);
        glColor4f(0.2f, 1.0f, 0.3f, 0.8f); glTexCoord2f(1, 0); glVertex2f(x + 38, y);
        glColor4f(0.3f, 0.2f, 1.0f, 0.5f); glTexCoord2f(1, 1); glVertex2f(x + 38, y + 38);
        glColor4f(0.9f, 0.9f, 0.9f, 0.3f); glTexCoord2f(0, 1); glVertex2f(x, y + 38);
        glEnd();
    }
    glDisable(GL_BLEND);
    tex_done(t, 6);
}

static void draw_env_modulate(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_env(GL_MODULATE, w, h);
}

static void draw_env_decal(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_env(GL_DECAL, w, h);
}

static void draw_env_blend(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_env(GL_BLEND, w, h);
}

static void draw_env_replace(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_env(GL_REPLACE, w, h);
}

static void draw_env_add(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    draw_env(GL_ADD, w, h);
}

/* GL_TEXTURE_ENV_COLOR changed between draws (BLEND with a luminance texture). */
static void draw_env_colour(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    GLuint t = tex_new2d();
    GLubyte lum[16 * 16];
    for (int i = 0; i < 256; ++i) lum[i] = (GLubyte)(((i % 16) * 17) ^ ((i / 16) * 8));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    glColor4f(0.1f, 0.1f, 0.3f, 1.0f);
    for (int k = 0; k < 8; ++k) {
        const float c[4] = { (float)(k & 1), (float)((k >> 1) & 1), (float)((k >> 2) & 1) * 0.8f + 0.1f, 1.0f };
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
        quad_st(4.0f + 30.0f * (float)(k % 4), 4.0f + 30.0f * (float)(k / 4), 32.0f + 30.0f * (float)(k % 4),
                32.0f + 30.0f * (float)(k / 4), 0, 0, 1, 1);
    }
    tex_done(&t, 1);
}

/* ---- texture objects (texbind.c) ------------------------------------------------------ */

static void draw_bind_switch(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t[3];
    glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    make_checker(tex_img, 32, 4, k_white, k_black);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST, GL_CLAMP, GL_CLAMP);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    make_checker(tex_img, 32, 8, k_orange, k_teal);
    for (int i = 0; i < 32; ++i) memcpy(tex_img + 4 * (i * 32 + i), k_white, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    make_detail(tex_img, 32, 32);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    if (frame == 1) glDeleteTextures(1, &t[1]); /* binding a deleted name makes a new, empty object */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    conf_perspective(60.0, (double)w / (double)h, 1.0, 30.0);
    glTranslatef(0, 0, -3.6f);
    for (int k = 0; k < 6; ++k) {
        glBindTexture(GL_TEXTURE_2D, t[k % 3]);
        glColor3f(1.0f, 1.0f - 0.1f * (float)k, 0.7f + 0.05f * (float)k);
        glPushMatrix();
        glTranslatef(-2.0f + 1.3f * (float)(k % 3), k < 3 ? 0.55f : -0.95f, 0.0f);
        glRotatef(20.0f * (float)k, 0.3f, 1.0f, 0.0f);
        quad_st(0, 0, 1.1f, 1.1f, 0, 0, 1.5f, 1.5f);
        glPopMatrix();
    }
    tex_done(t, 3);
}

/* ---- texgen.c: object linear and eye linear stripes, sphere map ----------------------- */

static void upload_stripes_1d(void)
{
    GLubyte stripe[32 * 4];
    for (int i = 0; i < 32; ++i) {
        stripe[4 * i + 0] = (GLubyte)(i <= 4 ? 255 : 0);
        stripe[4 * i + 1] = (GLubyte)(i > 4 ? 255 : 0);
        stripe[4 * i + 2] = 0;
        stripe[4 * i + 3] = 255;
    }
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
    tex_filters(GL_TEXTURE_1D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
}

static void draw_texgen_linear(GLenum mode, int frame, int w, int h)
{
    static const float plane_a[4] = { 1.5f, 0.0f, 0.0f, 0.0f }, plane_b[4] = { 1.0f, 1.0f, 1.0f, 0.25f };
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_1D, t);
    upload_stripes_1d();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_GEN_S);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    conf_perspective(50.0, (double)w / (double)h, 1.0, 30.0);
    /* the eye plane is transformed by the modelview current at glTexGen */
    glTranslatef(0, 0, -5);
    glRotatef(frame == 0 ? 0.0f : 35.0f, 0, 0, 1);
    glTexGenfv(GL_S, mode == GL_EYE_LINEAR ? GL_EYE_PLANE : GL_OBJECT_PLANE, frame == 0 ? plane_a : plane_b);
    for (int k = 0; k < 2; ++k) {
        glPushMatrix();
        glTranslatef(k == 0 ? -1.1f : 1.1f, 0, 0);
        glRotatef(k == 0 ? 30.0f : -50.0f, 1, 1, 0);
        tex_sphere(20, 12);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_NORMALIZE);
    glDisable(GL_TEXTURE_1D);
    glDeleteTextures(1, &t);
    tex_reset_state();
}

static void draw_texgen_object(int frame, int w, int h)
{
    tex_begin(w, h);
    draw_texgen_linear(GL_OBJECT_LINEAR, frame, w, h);
}

static void draw_texgen_eye(int frame, int w, int h)
{
    tex_begin(w, h);
    draw_texgen_linear(GL_EYE_LINEAR, frame, w, h);
}

static void draw_texgen_sphere(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = tex_new2d();
    for (int y = 0; y < 32; ++y) /* an environment: sky gradient, horizon, ground checks */
        for (int x = 0; x < 32; ++x) {
            GLubyte *p = tex_img + 4 * (y * 32 + x);
            const int sky = y >= 16;
            p[0] = sky ? (GLubyte)(60 + 4 * y) : ((((x / 4) ^ (y / 4)) & 1) ? 180 : 90);
            p[1] = sky ? (GLubyte)(100 + 4 * y) : ((((x / 4) ^ (y / 4)) & 1) ? 140 : 60);
            p[2] = sky ? 250 : 40;
            p[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    conf_perspective(50.0, (double)w / (double)h, 1.0, 30.0);
    glTranslatef(frame == 0 ? 0.0f : 0.8f, 0, -4);
    glRotatef(25, 1, 0, 0);
    tex_sphere(24, 16);
    glTranslatef(-1.9f, -0.4f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    conf_cube_triangles();
    tex_done(&t, 1);
}

/* ---- the texture matrix and projective coordinates ------------------------------------- */

static void draw_tex_matrix(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = tex_new2d();
    make_detail(tex_img, 32, 32);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    glMatrixMode(GL_TEXTURE);
    if (frame == 0) { /* scroll and scale */
        glTranslatef(0.3125f, -0.15f, 0);
        glScalef(1.5f, 0.75f, 1);
    } else { /* rotation about the texture's centre */
        glTranslatef(0.5f, 0.5f, 0);
        glRotatef(33, 0, 0, 1);
        glTranslatef(-0.5f, -0.5f, 0);
    }
    glMatrixMode(GL_MODELVIEW);
    quad_st(4, 4, 60, 60, 0, 0, 1, 1);
    glMatrixMode(GL_TEXTURE); /* glLoadIdentity: the matrix is skipped again */
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    quad_st(68, 4, 124, 60, 0, 0, 1, 1);
    tex_done(&t, 1);
}

/* q != 1 given per vertex, and a projector-like texture matrix with perspective. */
static void draw_projective(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = tex_new2d();
    make_checker(tex_img, 32, 4, k_orange, k_teal);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    if (frame == 0) {
        /* a trapezoid whose q makes the texture look perspective-correct */
        glBegin(GL_QUADS);
        glTexCoord4f(0, 0, 0, 1); glVertex2f(4, 4);
        glTexCoord4f(1, 0, 0, 1); glVertex2f(124, 4);
        glTexCoord4f(0.25f, 0.25f, 0, 0.25f); glVertex2f(79, 60);
        glTexCoord4f(0, 0.25f, 0, 0.25f); glVertex2f(49, 60);
        glEnd();
    } else {
        glMatrixMode(GL_TEXTURE);
        glTranslatef(0.5f, 0.5f, 0);
        glFrustum(-0.3, 0.3, -0.3, 0.3, 0.5, 10.0);
        glTranslatef(0, 0, -1.5f);
        glRotatef(25, 0, 1, 0);
        glMatrixMode(GL_MODELVIEW);
        glBegin(GL_QUADS); /* the object coordinates feed the texture matrix as (s,t,r,q) */
        glTexCoord4f(-1, -1, 0.3f, 1); glVertex2f(4, 4);
        glTexCoord4f(1, -1, -0.2f, 1); glVertex2f(124, 4);
        glTexCoord4f(1, 1, 0.4f, 1); glVertex2f(124, 60);
        glTexCoord4f(-1, 1, 0.0f, 1); glVertex2f(4, 60);
        glEnd();
    }
    tex_done(&t, 1);
}

/* ---- image updates: glTexSubImage2D, glCopyTexImage2D ---------------------------------- */

static void draw_subimage(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = tex_new2d();
    make_checker(tex_img, 32, 8, k_white, k_black);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    quad_st(4, 4, 60, 60, 0, 0, 1, 1); /* before the update */
    GLubyte patch[12 * 6 * 4];
    for (int i = 0; i < 12 * 6; ++i) {
        patch[4 * i + 0] = (GLubyte)(20 * (i % 12));
        patch[4 * i + 1] = 220;
        patch[4 * i + 2] = (GLubyte)(40 * (i / 12));
        patch[4 * i + 3] = 255;
    }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 9, 12, 6, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    if (frame == 1) { /* a row-length subset of the same client data */
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 12);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 6);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 20, 22, 6, 6, GL_RGBA, GL_UNSIGNED_BYTE, patch);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    }
    quad_st(68, 4, 124, 60, 0, 0, 1, 1); /* after */
    tex_done(&t, 1);
}

static void draw_copyteximage(int frame, int w, int h)
{
    tex_begin(w, h);
    conf_ortho_pixels(w, h);
    /* something to copy: smooth triangles in the bottom-left 32x32 */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(0, 0);
    glColor3f(0, 1, 0); glVertex2f(32, 0);
    glColor3f(0, 0, 1); glVertex2f(16, 32);
    glColor3f(1, 1, 0); glVertex2f(0, 32);
    glColor3f(1, 0, 1); glVertex2f(6, 14);
    glColor3f(0, 1, 1); glVertex2f(12, 32);
    glEnd();
    GLuint t = tex_new2d();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, frame == 0 ? GL_RGBA : GL_RGB, 0, 0, 32, 32, 0);
    if (frame == 1) glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 20, 2, 12, 12); /* a piece of the background */
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glTranslatef(80, 32, 0);
    glRotatef(20, 0, 0, 1);
    quad_st(-28, -28, 28, 28, 0, 0, 2, 2);
    tex_done(&t, 1);
}

/* ---- lighting, fog, lists, incomplete textures ---------------------------------------- */

static void upload_earthish(void)
{
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            GLubyte *p = tex_img + 4 * (y * 64 + x);
            const int land = ((x * 7 + y * 3) % 23 < 9) ^ ((x / 8 + y / 8) & 1);
            p[0] = land ? 70 : 20;
            p[1] = land ? (GLubyte)(120 + y) : 60;
            p[2] = land ? 40 : 200;
            p[3] = 255;
            if (y % 16 == 0 || x % 16 == 0) p[0] = p[1] = p[2] = 230;
        }
    upload_with_mipmaps(tex_img, 64);
}

static void draw_lit_sphere(int frame, int w, int h)
{
    static const float spec[4] = { 1, 1, 1, 1 }, dif[4] = { 0.9f, 0.9f, 0.9f, 1 }, amb[4] = { 0.3f, 0.3f, 0.3f, 1 };
    tex_begin(w, h);
    GLuint t = tex_new2d();
    upload_earthish();
    tex_filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 2, 2, 3, 0);
    conf_material(GL_FRONT, amb, dif, spec, 40.0f);
    if (frame == 0) glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 20.0);
    glTranslatef(0, 0, -3.2f);
    glRotatef(20, 1, 0, 0);
    glRotatef(-60, 0, 1, 0);
    tex_sphere(32, 20);
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    tex_done(&t, 1);
}

static void draw_fog_texture(int frame, int w, int h)
{
    static const float fog_colour[4] = { 0.6f, 0.65f, 0.7f, 1.0f };
    tex_begin(w, h);
    GLuint t = tex_new2d();
    make_checker(tex_img, 64, 8, k_orange, k_teal);
    upload_with_mipmaps(tex_img, 64);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, frame == 0 ? GL_MODULATE : GL_DECAL);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, frame == 0 ? GL_EXP2 : GL_LINEAR);
    glFogf(GL_FOG_DENSITY, 0.08f);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 30.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glClearColor(0.6f, 0.65f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    conf_perspective(60.0, (double)w / (double)h, 0.5, 80.0);
    glColor3f(0.9f, 0.95f, 1.0f);
    draw_floor(4.0f);
    glTranslatef(0.8f, 0.0f, -6.0f);
    tex_sphere(16, 10);
    tex_done(&t, 1);
}

/* The image comes from a stack array that no longer exists when the list is called. */
static GLuint compile_texture_list(void)
{
    GLubyte local[8 * 8 * 4];
    make_checker(local, 8, 2, k_orange, k_white);
    local[4 * 9 + 2] = 255;
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, local);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEndList();
    memset(local, 0, sizeof local);
    return list;
}

static void draw_list_teximage(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint list = compile_texture_list();
    GLubyte scratch[8 * 8 * 4]; /* reuses the stack where the image was */
    memset(scratch, 0x5a, sizeof scratch);
    (void)scratch[3];
    GLuint t = tex_new2d();
    if (frame == 1) { /* a texture image given first, then replaced by the list's */
        make_checker(tex_img, 8, 4, k_black, k_teal);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    }
    glCallList(list);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    quad_st(4, 4, 60, 60, 0, 0, 2, 2);
    glDeleteLists(list, 1);
    tex_done(&t, 1);
}

/* A mipmap filter with only level 0 (incomplete: the unit is off, the colour shows),
 * a pyramid missing a level, then a complete texture for comparison. */
static void draw_incomplete(int frame, int w, int h)
{
    (void)frame;
    tex_begin(w, h);
    GLuint t[3];
    glGenTextures(3, t);
    make_detail(tex_img, 16, 16);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img); /* level 2 missing */
    tex_filters(GL_TEXTURE_2D, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    conf_ortho_pixels(w, h);
    for (int k = 0; k < 3; ++k) {
        glBindTexture(GL_TEXTURE_2D, t[k]);
        glBegin(GL_QUADS);
        glColor3f(1, 0.2f, 0.2f); glTexCoord2f(0, 0); glVertex2f(4.0f + 41.0f * (float)k, 12);
        glColor3f(0.2f, 1, 0.2f); glTexCoord2f(1, 0); glVertex2f(42.0f + 41.0f * (float)k, 12);
        glColor3f(0.2f, 0.2f, 1); glTexCoord2f(1, 1); glVertex2f(42.0f + 41.0f * (float)k, 50);
        glColor3f(1, 1, 1); glTexCoord2f(0, 1); glVertex2f(4.0f + 41.0f * (float)k, 50);
        glEnd();
    }
    tex_done(t, 3);
}

/* Alpha-textured sprites blended and alpha-tested over a background (tree-style cut-outs). */
static void draw_alpha_sprites(int frame, int w, int h)
{
    tex_begin(w, h);
    GLuint t = tex_new2d();
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            GLubyte *p = tex_img + 4 * (y * 32 + x);
            const int dx = x - 16, dy = y - 12;
            const int inside = dx * dx + dy * dy < 120 || (x > 13 && x < 19 && y > 18);
            p[0] = inside ? (GLubyte)(40 + 3 * y) : 0;
            p[1] = inside ? (GLubyte)(140 + 2 * x) : 0;
            p[2] = 30;
            p[3] = inside ? (GLubyte)(255 - 2 * (dx * dx + dy * dy < 120 ? dx * dx + dy * dy : 0)) : 0;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex_img);
    tex_filters(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    if (frame == 0) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.5f);
    }
    conf_ortho_pixels(w, h);
    for (int k = 0; k < 5; ++k) {
        glColor4f(1.0f, 1.0f - 0.12f * (float)k, 1.0f, 1.0f);
        const float x = 4.0f + 22.0f * (float)k, y = 4.0f + 6.0f * (float)(k % 3), s = 30.0f + 4.0f * (float)k;
        quad_st(x, y, x + s, y + s, 0, 0, 1, 1);
    }
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    tex_done(&t, 1);
}

/* ---- registry -------------------------------------------------------------------------- */

const conf_scene conf_scenes_texture[] = {
    { .name = "tex_checker_nearest", .width = 128, .height = 96, .draw = draw_checker_nearest,
      .desc = "checker.c: a 64x64 checkerboard (DECAL, NEAREST) on a quad facing the eye and one at an angle" },
    { .name = "tex_checker_linear", .width = 128, .height = 96, .draw = draw_checker_linear,
      .desc = "checker.c with LINEAR filters: per-quad LOD chooses min/mag across the angled quad" },
    { .name = "tex_mag_nearest", .width = 128, .height = 64, .draw = draw_mag_nearest,
      .desc = "a 4x4 texture magnified (NEAREST) on a square and on a rotated square with REPEAT" },
    { .name = "tex_mag_linear", .width = 128, .height = 64, .draw = draw_mag_linear,
      .desc = "a 4x4 texture magnified with LINEAR (8-bit fixed-point weights) and REPEAT at the edges" },
    { .name = "tex_min_nearest", .width = 128, .height = 96, .draw = draw_min_nearest,
      .desc = "a detailed 64x64 texture without mipmaps minified (NEAREST) on shrinking quads, square and 2:1" },
    { .name = "tex_min_linear", .width = 128, .height = 96, .draw = draw_min_linear,
      .desc = "the same minified with LINEAR" },
    { .name = "tex_mip_nearest", .width = 128, .height = 96, .draw = draw_mip_nearest,
      .desc = "mipmap.c levels (a colour per level) on a receding floor and a tilted quad, NEAREST: level 0 only" },
    { .name = "tex_mip_linear", .width = 128, .height = 96, .draw = draw_mip_linear,
      .desc = "the same with LINEAR (no mipmapping): level 0 only" },
    { .name = "tex_mip_nearest_mipmap_nearest", .width = 128, .height = 96, .draw = draw_mip_nn,
      .desc = "NEAREST_MIPMAP_NEAREST / NEAREST: coloured bands where the per-quad LOD picks each level" },
    { .name = "tex_mip_linear_mipmap_nearest", .width = 128, .height = 96, .draw = draw_mip_ln,
      .desc = "LINEAR_MIPMAP_NEAREST / LINEAR (min != mag: the LOD also switches the filter)" },
    { .name = "tex_mip_nearest_mipmap_linear", .width = 128, .height = 96, .draw = draw_mip_nl,
      .desc = "NEAREST_MIPMAP_LINEAR / LINEAR: levels blended by the fractional LOD" },
    { .name = "tex_mip_linear_mipmap_linear", .width = 128, .height = 96, .draw = draw_mip_ll,
      .desc = "LINEAR_MIPMAP_LINEAR (trilinear) / NEAREST magnification" },
    { .name = "tex_floor_perspective", .width = 128, .height = 96, .frames = 2, .draw = draw_floor_perspective,
      .desc = "a box-filtered checker floor receding to the horizon: trilinear (frame 0), NEAREST_MIPMAP_NEAREST (1)" },
    { .name = "tex_lod_clamps", .width = 128, .height = 96, .frames = 2, .draw = draw_lod_clamps,
      .desc = "mipmap.c levels with MIN_LOD 1.5 / MAX_LOD 3.25 (frame 0) and BASE_LEVEL 1 / MAX_LEVEL 3 (frame 1)" },
    { .name = "tex_wrap_repeat", .width = 128, .height = 64, .draw = draw_wrap_repeat,
      .desc = "an 8x8 checker with a diagonal over s,t in [-1,2]: REPEAT, LINEAR (left) and NEAREST (right)" },
    { .name = "tex_wrap_clamp", .width = 128, .height = 64, .draw = draw_wrap_clamp,
      .desc = "GL_CLAMP with a magenta border colour: LINEAR blends the border in at the edges, NEAREST does not" },
    { .name = "tex_wrap_clamp_to_edge", .width = 128, .height = 64, .draw = draw_wrap_clamp_edge,
      .desc = "GL_CLAMP_TO_EDGE: the edge texels stretch, the border colour never shows" },
    { .name = "tex_wrap_clamp_to_border", .width = 128, .height = 64, .draw = draw_wrap_clamp_border,
      .desc = "GL_CLAMP_TO_BORDER: outside [0,1] is the border colour for both filters" },
    { .name = "tex_wrap_mixed", .width = 128, .height = 64, .frames = 2, .draw = draw_wrap_mixed,
      .desc = "REPEAT s with GL_CLAMP t (frame 0), MIRRORED_REPEAT s with CLAMP_TO_EDGE t (frame 1)" },
    { .name = "tex_border_texels", .width = 96, .height = 96, .frames = 2, .draw = draw_border_texels,
      .desc = "a 10x10 image given with border 1 (red frame) under GL_CLAMP (0) and CLAMP_TO_EDGE (1)",
      .mesa_note = "the reference strips texture borders (teximage.c strip_texture_border): the red border texels "
                   "never show; GL_CLAMP blends with the border colour instead" },
    { .name = "tex_npot", .width = 128, .height = 64, .draw = draw_npot,
      .desc = "a 12x10 texture: LINEAR REPEAT, NEAREST REPEAT and LINEAR GL_CLAMP" },
    { .name = "tex_1d", .width = 128, .height = 64, .frames = 2, .draw = draw_tex1d,
      .desc = "a 1D rainbow on a fan (LINEAR) and strips repeating 1..64 times (NEAREST); frame 1 mipmapped" },
    { .name = "tex_env_modulate", .width = 128, .height = 88, .draw = draw_env_modulate,
      .desc = "MODULATE with RGBA, RGB, L (top) and LA, I, A (bottom) textures over smooth colours, blended" },
    { .name = "tex_env_decal", .width = 128, .height = 88, .draw = draw_env_decal,
      .desc = "DECAL per base format (RGBA blends by texture alpha, RGB replaces, others keep the colour)" },
    { .name = "tex_env_blend", .width = 128, .height = 88, .draw = draw_env_blend,
      .desc = "BLEND per base format with GL_TEXTURE_ENV_COLOR (0.2, 0.7, 1, 0.4)" },
    { .name = "tex_env_replace", .width = 128, .height = 88, .draw = draw_env_replace,
      .desc = "REPLACE per base format (A keeps the fragment colour, L/RGB keep its alpha)" },
    { .name = "tex_env_add", .width = 128, .height = 88, .draw = draw_env_add,
      .desc = "ADD per base format (colour saturates; I adds alpha too)" },
    { .name = "tex_env_color", .width = 128, .height = 64, .draw = draw_env_colour,
      .desc = "BLEND with a luminance texture and eight environment colours set between draws" },
    { .name = "tex_bind_switch", .width = 128, .height = 96, .frames = 2, .draw = draw_bind_switch,
      .desc = "texbind.c: three texture objects with their own filters and wraps switched between six quads; "
              "frame 1 deletes one (its quads draw untextured: the new name is an incomplete object)" },
    { .name = "tex_texgen_object", .width = 128, .height = 96, .frames = 2, .draw = draw_texgen_object,
      .desc = "texgen.c: OBJECT_LINEAR stripes (1D) on two lit spheres; frame 1 another plane" },
    { .name = "tex_texgen_eye", .width = 128, .height = 96, .frames = 2, .draw = draw_texgen_eye,
      .desc = "EYE_LINEAR stripes, the plane given under a translated (0) and rotated (1) modelview" },
    { .name = "tex_texgen_sphere", .width = 128, .height = 96, .frames = 2, .draw = draw_texgen_sphere,
      .desc = "SPHERE_MAP environment on a sphere and a cube; frame 1 moved off-axis" },
    { .name = "tex_matrix", .width = 128, .height = 64, .frames = 2, .draw = draw_tex_matrix,
      .desc = "the texture matrix scrolling and scaling (0), rotating (1) the left quad; identity on the right" },
    { .name = "tex_projective", .width = 128, .height = 64, .frames = 2, .draw = draw_projective,
      .desc = "projective coordinates: per-vertex q on a trapezoid (0), a frustum in the texture matrix (1)" },
    { .name = "tex_subimage", .width = 128, .height = 64, .frames = 2, .draw = draw_subimage,
      .desc = "glTexSubImage2D between two draws (left: before, right: after); frame 1 with ROW_LENGTH/SKIP" },
    { .name = "tex_copyteximage", .width = 128, .height = 64, .frames = 2, .draw = draw_copyteximage,
      .desc = "glCopyTexImage2D of drawn triangles (RGBA / RGB), glCopyTexSubImage2D (1), textured back on a quad" },
    { .name = "tex_lit_sphere", .width = 96, .height = 96, .frames = 2, .draw = draw_lit_sphere,
      .desc = "a lit mipmapped sphere, MODULATE, separate specular (0: the highlight stays white) or not (1)" },
    { .name = "tex_fog", .width = 128, .height = 96, .frames = 2, .draw = draw_fog_texture,
      .desc = "EXP2 fog over a MODULATE-textured floor and sphere (0), LINEAR fog with DECAL (1)" },
    { .name = "tex_list_teximage", .width = 64, .height = 64, .frames = 2, .draw = draw_list_teximage,
      .desc = "glTexImage2D compiled into a list from a stack array gone when the list is called" },
    { .name = "tex_incomplete", .width = 128, .height = 64, .draw = draw_incomplete,
      .desc = "a mipmap filter on one level and a pyramid missing level 2 (incomplete: untextured colour), then "
              "a complete texture" },
    { .name = "tex_alpha_sprites", .width = 128, .height = 64, .frames = 2, .draw = draw_alpha_sprites,
      .desc = "alpha-cut sprites (CLAMP_TO_EDGE, LINEAR): blended (0) and alpha-tested (1)" },
    CONF_END
};
