/* Display lists, attribute stacks, raster positions and bitmaps.
 *
 * Lists: lit objects called under many transforms and materials, nested lists
 * (resolved when called, so a replaced leaf shows everywhere), glCallLists with
 * every name type and glListBase, GL_COMPILE_AND_EXECUTE, lists that change
 * state (which then leaks into what follows), every primitive type compiled
 * (the reference turns them into indexed draws: the quad diagonal, merged line
 * strips with the stipple), vertex arrays copied at compile time, lists
 * replaced and deleted.
 * Attribute stacks: glPushAttrib/glPopAttrib of each group around drawing,
 * nested and compiled into lists, and glPushClientAttrib around array and
 * pixel-store state.
 * Raster position and bitmaps: lit raster positions, glWindowPos, every unpack
 * mode, fractional origins and moves, depth test, blending, alpha test,
 * clipping at the window edges, invalid raster positions, bitmap fonts as
 * display lists, GLUT-style bitmap text.
 *
 * Every frame creates its lists and deletes them again, resets the pixel-store
 * and list-base state, and leaves both attribute stacks empty: the runner draws
 * each frame many times in one context and requires identical images. */
/* glWindowPos is GL 1.4: its prototypes are in glext.h, included by gl.h on request */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#include <stddef.h>
#include <string.h>

/* ---- shared helpers ------------------------------------------------------------------ */

/* conf_begin() plus the state groups only this file touches. */
static void lp_begin(int w, int h)
{
    conf_begin(w, h);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glListBase(0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

static void lp_pixel_view(int w, int h)
{
    lp_begin(w, h);
    conf_clear8(40, 44, 64, 0);
    conf_ortho_pixels(w, h);
}

/* Deterministic pseudo-random numbers (the same on both sides: both runners
 * link this object file). */
static unsigned lp_seed;
static float lp_uni(float a, float b)
{
    lp_seed = lp_seed * 1664525u + 1013904223u;
    return a + (b - a) * (float)(lp_seed >> 8) / 16777216.0f;
}

static void lp_rect(float x0, float y0, float x1, float y1, int r, int g, int b)
{
    glColor3ub((GLubyte)r, (GLubyte)g, (GLubyte)b);
    glRectf(x0, y0, x1, y1);
}

/* Bitmap images are described by a function of (column i, row j from the
 * bottom) and packed into memory for a given set of unpack modes, so each mode
 * must be decoded right for the intended picture to appear. Bits outside the
 * image (skipped rows and pixels, row padding) are set: reading them by mistake
 * shows as solid blocks. */
typedef int (*lp_bitfn)(const void *ctx, int i, int j);

typedef struct lp_unpack {
    int row_length, skip_pixels, skip_rows, alignment, lsb_first;
} lp_unpack;

static const lp_unpack lp_unpack_default = { 0, 0, 0, 4, 0 };

static size_t lp_pack(GLubyte *out, size_t cap, int w, int h, lp_bitfn f, const void *ctx, const lp_unpack *u)
{
    int rowpx = u->row_length > 0 ? u->row_length : w;
    int rowbytes = (rowpx + 7) / 8;
    int stride = (rowbytes + u->alignment - 1) / u->alignment * u->alignment;
    size_t size = (size_t)stride * (size_t)(u->skip_rows + h);
    if (size > cap) return 0;
    memset(out, 0xFF, size);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            int p = u->skip_pixels + i;
            GLubyte *byte = out + (size_t)stride * (size_t)(u->skip_rows + j) + (size_t)(p >> 3);
            GLubyte mask = (GLubyte)(u->lsb_first ? 1u << (p & 7) : 0x80u >> (p & 7));
            if (f(ctx, i, j)) *byte = (GLubyte)(*byte | mask);
            else *byte = (GLubyte)(*byte & (GLubyte)~mask);
        }
    return size;
}

static void lp_set_unpack(const lp_unpack *u)
{
    glPixelStorei(GL_UNPACK_ROW_LENGTH, u->row_length);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, u->skip_pixels);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, u->skip_rows);
    glPixelStorei(GL_UNPACK_ALIGNMENT, u->alignment);
    glPixelStorei(GL_UNPACK_LSB_FIRST, u->lsb_first);
}

/* A 5x7 font for the characters the scenes print; any other character is a box. */
static const char lp_font_chars[] = " ABCDEFGHILMNOPRSTUXY0123";
static const unsigned char lp_font_rows[][7] = { /* top row first, bit 4 = column 0 */
    { 0, 0, 0, 0, 0, 0, 0 },                   /* space */
    { 14, 17, 17, 31, 17, 17, 17 },            /* A */
    { 30, 17, 17, 30, 17, 17, 30 },            /* B */
    { 14, 17, 16, 16, 16, 17, 14 },            /* C */
    { 28, 18, 17, 17, 17, 18, 28 },            /* D */
    { 31, 16, 16, 30, 16, 16, 31 },            /* E */
    { 31, 16, 16, 30, 16, 16, 16 },            /* F */
    { 14, 17, 16, 23, 17, 17, 15 },            /* G */
    { 17, 17, 17, 31, 17, 17, 17 },            /* H */
    { 14, 4, 4, 4, 4, 4, 14 },                 /* I */
    { 16, 16, 16, 16, 16, 16, 31 },            /* L */
    { 17, 27, 21, 21, 17, 17, 17 },            /* M */
    { 17, 17, 25, 21, 19, 17, 17 },            /* N */
    { 14, 17, 17, 17, 17, 17, 14 },            /* O */
    { 30, 17, 17, 30, 16, 16, 16 },            /* P */
    { 30, 17, 17, 30, 20, 18, 17 },            /* R */
    { 15, 16, 16, 14, 1, 1, 30 },              /* S */
    { 31, 4, 4, 4, 4, 4, 4 },                  /* T */
    { 17, 17, 17, 17, 17, 17, 14 },            /* U */
    { 17, 17, 10, 4, 10, 17, 17 },             /* X */
    { 17, 17, 10, 4, 4, 4, 4 },                /* Y */
    { 14, 17, 19, 21, 25, 17, 14 },            /* 0 */
    { 4, 12, 4, 4, 4, 4, 14 },                 /* 1 */
    { 14, 17, 1, 2, 4, 8, 31 },                /* 2 */
    { 31, 2, 4, 2, 1, 17, 14 },                /* 3 */
};

static int lp_glyph_index(char c)
{
    const char *p = c ? strchr(lp_font_chars, c) : NULL;
    return p ? (int)(p - lp_font_chars) : -1;
}

typedef struct lp_glyph {
    int index; /* into lp_font_rows, -1: a box */
    int scale; /* each font bit becomes scale x scale image bits */
} lp_glyph;

static int lp_glyph_bit(const void *ctx, int i, int j)
{
    const lp_glyph *g = (const lp_glyph *)ctx;
    int x = i / g->scale, y = j / g->scale;
    if (x > 4 || y > 6) return 0;
    if (g->index < 0) return x == 0 || x == 4 || y == 0 || y == 6;
    return (lp_font_rows[g->index][6 - y] >> (4 - x)) & 1;
}

/* A filled disc of the given diameter (in bits), for bitmap "sprites". */
static int lp_disc_bit(const void *ctx, int i, int j)
{
    int d = *(const int *)ctx;
    int x2 = 2 * i + 1 - d, y2 = 2 * j + 1 - d;
    return x2 * x2 + y2 * y2 <= d * d;
}

/* A ring with a cross: asymmetric enough that a mirrored or shifted read shows. */
static int lp_mark_bit(const void *ctx, int i, int j)
{
    int d = *(const int *)ctx;
    int x2 = 2 * i + 1 - d, y2 = 2 * j + 1 - d, r2 = x2 * x2 + y2 * y2;
    return (r2 <= d * d && r2 >= (d - 4) * (d - 4)) || i == j / 2 || j == 1;
}

/* ---- display lists: lit objects under several transforms and materials ------------- */

static void draw_lit_objects(int frame, int w, int h)
{
    static const float dif[6][3] = { { 0.85f, 0.30f, 0.20f }, { 0.25f, 0.75f, 0.35f }, { 0.30f, 0.40f, 0.90f },
                                     { 0.90f, 0.80f, 0.25f }, { 0.75f, 0.30f, 0.80f }, { 0.30f, 0.80f, 0.85f } };
    lp_begin(w, h);
    conf_clear8(30, 32, 48, 0);
    conf_perspective(35.0, (double)w / (double)h, 1.0, 20.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE); /* the cube list scales */

    GLuint base = glGenLists(3);
    /* the lights: positions are transformed by the modelview of the call */
    glNewList(base + 2, GL_COMPILE);
    conf_light_pos(GL_LIGHT0, 1.0f, 1.0f, 2.0f, 0.0f);
    if (frame >= 1) {
        conf_light_pos(GL_LIGHT1, -3.0f, 2.0f, 3.0f, 1.0f);
        conf_light_pos(GL_LIGHT2, 0.5f, 4.0f, 2.0f, 1.0f);
        const float spot_dir[3] = { 0.0f, -1.0f, -0.4f };
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, spot_dir);
    }
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glPushMatrix();
    glScalef(1.1f, 1.1f, 1.1f);
    conf_cube_triangles();
    glPopMatrix();
    glEndList();

    if (frame >= 1) {
        conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
        glEnable(GL_LIGHT1);
        conf_light_rgb(GL_LIGHT1, GL_DIFFUSE, 0.9f, 0.35f, 0.2f, 1.0f);
        conf_light_rgb(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.5f, 0.4f, 1.0f);
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.12f);
        glEnable(GL_LIGHT2);
        conf_light_rgb(GL_LIGHT2, GL_DIFFUSE, 0.2f, 0.9f, 0.4f, 1.0f);
        glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 35.0f);
        glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 6.0f);
    }
    glTranslatef(0.0f, 0.0f, -7.0f);
    glCallList(base + 2);

    if (frame == 2) {
        glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
        glColor3f(0.9f, 0.85f, 0.8f); /* before any draw: the tracked material is this colour */
        conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
        /* compiled and drawn at once, at the centre, behind the others */
        glPushMatrix();
        glTranslatef(0.0f, 0.0f, -3.0f);
        glScalef(1.4f, 1.4f, 1.4f);
        glNewList(base, GL_COMPILE_AND_EXECUTE);
        conf_sphere(3);
        glEndList();
        glPopMatrix();
    } else {
        glNewList(base, GL_COMPILE);
        conf_sphere(3);
        glEndList();
    }

    for (int i = 0; i < 6; ++i) {
        glPushMatrix();
        glTranslatef(-2.3f + 2.3f * (float)(i % 3), i < 3 ? 0.95f : -0.95f, 0.0f);
        glRotatef(20.0f + 25.0f * (float)i, 1.0f, 0.8f, 0.1f * (float)i);
        if (frame == 2) {
            glColor3f(dif[i][0], dif[i][1], dif[i][2]);
        } else {
            conf_material_rgb(GL_FRONT, GL_DIFFUSE, dif[i][0], dif[i][1], dif[i][2], 1.0f);
            conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
            glMaterialf(GL_FRONT, GL_SHININESS, 8.0f + 12.0f * (float)i);
        }
        if (i % 2 == 0) {
            glScalef(0.8f, 0.8f, 0.8f);
            glCallList(base);
        } else {
            glCallList(base + 1);
        }
        glPopMatrix();
    }
    glDeleteLists(base, 3);
}

/* ---- nested lists, resolved when called ----------------------------------------------- */

static void leaf_flower(void)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor3ub(250, 240, 200);
    glVertex2f(0.2f, 0.1f);
    for (int k = 0; k <= 6; ++k) {
        static const float c[7][2] = { { 8.1f, 0.3f }, { 4.2f, 7.1f }, { -3.9f, 6.8f }, { -8.2f, 0.2f },
                                       { -4.1f, -7.2f }, { 4.0f, -6.9f }, { 8.1f, 0.3f } };
        glColor3ub((GLubyte)(60 + 30 * k), (GLubyte)(200 - 25 * k), (GLubyte)(90 + 20 * k));
        glVertex2f(c[k][0], c[k][1]);
    }
    glEnd();
}

static void draw_nested(int frame, int w, int h)
{
    lp_pixel_view(w, h);
    GLuint b = glGenLists(4);
    GLuint leaf = b, row = b + 1, grid = b + 2, top = b + 3;
    glNewList(leaf, GL_COMPILE);
    leaf_flower();
    glEndList();
    glNewList(row, GL_COMPILE); /* 5 leaves, the translation undone at the end */
    for (int k = 0; k < 5; ++k) {
        glCallList(leaf);
        glTranslatef(21.3f, 0.0f, 0.0f);
    }
    glTranslatef(-5.0f * 21.3f, 0.0f, 0.0f);
    glEndList();
    glNewList(grid, GL_COMPILE); /* 3 rows, push/pop compiled */
    glPushMatrix();
    for (int r = 0; r < 3; ++r) {
        glCallList(row);
        glTranslatef(10.4f, 19.7f, 0.0f);
    }
    glPopMatrix();
    glEndList();
    glNewList(top, GL_COMPILE);
    glTranslatef(12.2f, 10.6f, 0.0f);
    glCallList(grid);
    glTranslatef(18.5f, 66.1f, 0.0f);
    glRotatef(-8.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.6f, 0.7f, 1.0f);
    glCallList(grid);
    glEndList();
    if (frame == 1) {
        /* replace the leaf after its callers were compiled: they call it by name */
        glNewList(leaf, GL_COMPILE);
        glBegin(GL_QUADS); /* affine colours: no diagonal dependence */
        glColor3ub(230, 90, 60); glVertex2f(-6.2f, -5.3f);
        glColor3ub(230, 190, 60); glVertex2f(6.1f, -5.3f);
        glColor3ub(130, 190, 160); glVertex2f(6.1f, 5.6f);
        glColor3ub(130, 90, 160); glVertex2f(-6.2f, 5.6f);
        glEnd();
        glEndList();
    }
    glCallList(top);
    glDeleteLists(b, 4);
}

/* ---- glCallLists with every name type and glListBase: seven-segment "text" ----------- */

#define LP_DIGIT_LIST 300u

static void seg_digit_list(int d)
{
    static const unsigned char segs[10] = { 0x3F, 0x06, 0x5B, 0x4F, 0x66, 0x6D, 0x7D, 0x07, 0x7F, 0x6F };
    static const float box[7][4] = { { 1.2f, 9.6f, 5.8f, 11.0f }, { 5.8f, 5.8f, 7.0f, 9.6f },
                                     { 5.8f, 1.4f, 7.0f, 5.2f },  { 1.2f, 0.0f, 5.8f, 1.4f },
                                     { 0.0f, 1.4f, 1.2f, 5.2f },  { 0.0f, 5.8f, 1.2f, 9.6f },
                                     { 1.2f, 4.8f, 5.8f, 6.2f } };
    glNewList(LP_DIGIT_LIST + (GLuint)d, GL_COMPILE);
    for (int s = 0; s < 7; ++s)
        if (segs[d] & (1u << s)) glRectf(box[s][0] + 0.3f, box[s][1] + 0.2f, box[s][2] + 0.3f, box[s][3] + 0.2f);
    glTranslatef(9.0f, 0.0f, 0.0f); /* the advance: lists called by glCallLists chain */
    glEndList();
}

static void text_row(int row, int r, int g, int b)
{
    glLoadIdentity();
    glTranslatef(4.0f, 4.0f + 12.3f * (float)row, 0.0f);
    glColor3ub((GLubyte)r, (GLubyte)g, (GLubyte)b);
}

static void draw_calllists_types(int frame, int w, int h)
{
    (void)frame;
    lp_pixel_view(w, h);
    for (int d = 0; d < 10; ++d) seg_digit_list(d);

    /* GL_UNSIGNED_BYTE text; ':' maps to list 310, which does not exist: skipped, no advance */
    text_row(0, 255, 220, 120);
    glListBase(LP_DIGIT_LIST - '0');
    glCallLists(11, GL_UNSIGNED_BYTE, "20:19876543");
    /* GL_BYTE, negative names under a larger base */
    const GLbyte sb[6] = { -10, -9, -1, -2, -5, -7 };
    text_row(1, 120, 230, 255);
    glListBase(LP_DIGIT_LIST + 10u);
    glCallLists(6, GL_BYTE, sb);
    const GLushort us[5] = { 309, 308, 300, 301, 302 };
    text_row(2, 255, 130, 200);
    glListBase(0);
    glCallLists(5, GL_UNSIGNED_SHORT, us);
    const GLshort ss[7] = { -5, -4, -3, -2, 4, 3, 2 };
    text_row(3, 160, 255, 140);
    glListBase(LP_DIGIT_LIST + 5u);
    glCallLists(7, GL_SHORT, ss);
    const GLuint ui[4] = { 7, 7, 3, 1 };
    text_row(4, 250, 250, 250);
    glListBase(LP_DIGIT_LIST);
    glCallLists(4, GL_UNSIGNED_INT, ui);
    const GLint si[5] = { -300, -299, -298, -295, -296 };
    text_row(5, 255, 170, 60);
    glListBase(2u * LP_DIGIT_LIST);
    glCallLists(5, GL_INT, si);
    const GLfloat fl[4] = { 4.0f, 0.0f, 9.0f, 6.0f };
    text_row(6, 200, 140, 255);
    glListBase(LP_DIGIT_LIST);
    glCallLists(4, GL_FLOAT, fl);
    /* multi-byte names, most significant byte first: 300 = 1 * 256 + 44 */
    const GLubyte b2[8] = { 1, 44 + 8, 1, 44 + 6, 1, 44 + 4, 1, 44 + 2 };
    text_row(7, 90, 255, 220);
    glListBase(0);
    glCallLists(4, GL_2_BYTES, b2);
    const GLubyte b3[9] = { 0, 1, 44 + 1, 0, 1, 44 + 3, 0, 1, 44 + 5 };
    text_row(8, 255, 110, 110);
    glCallLists(3, GL_3_BYTES, b3);
    const GLubyte b4[12] = { 0, 0, 1, 44 + 0, 0, 0, 1, 44 + 7, 0, 0, 1, 44 + 1 };
    text_row(9, 180, 200, 90);
    glCallLists(3, GL_4_BYTES, b4);
    glListBase(0);
    glLoadIdentity();
    glDeleteLists(LP_DIGIT_LIST, 10);
}

/* ---- GL_COMPILE_AND_EXECUTE: the list runs as it is compiled -------------------------- */

static void draw_compile_execute(int frame, int w, int h)
{
    lp_pixel_view(w, h);
    GLuint b = glGenLists(2);
    glNewList(b + 1, GL_COMPILE); /* called from inside the other list */
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 255, 255); glVertex2f(2.3f, 30.2f);
    glColor3ub(90, 90, 255); glVertex2f(14.6f, 30.8f);
    glColor3ub(90, 255, 90); glVertex2f(8.1f, 41.7f);
    glEnd();
    glEndList();
    glTranslatef(4.0f, 8.0f, 0.0f);
    glNewList(b, frame == 0 ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k < 6; ++k) {
        glColor3ub((GLubyte)(240 - 30 * k), (GLubyte)(40 + 35 * k), (GLubyte)(60 + 10 * k));
        glVertex2f(2.4f * (float)k + 0.3f, (k & 1) ? 22.6f : 1.2f);
    }
    glEnd();
    glCallList(b + 1);
    glColor3ub(255, 200, 40); /* the current colour after the list */
    glTranslatef(24.1f, 3.2f, 0.0f);
    glEndList();
    glCallList(b);
    glCallList(b);
    /* drawn with the colour the list left current */
    glBegin(GL_TRIANGLES);
    glVertex2f(2.2f, 2.3f); glVertex2f(18.7f, 4.1f); glVertex2f(9.4f, 24.9f);
    glEnd();
    glDeleteLists(b, 2);
}

/* ---- lists that change state: the changes leak into what follows ------------------- */

static void draw_state_leak(int frame, int w, int h)
{
    lp_begin(w, h);
    conf_clear8(30, 32, 48, 0);
    conf_perspective(35.0, (double)w / (double)h, 1.0, 20.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, -1.0f, 1.0f, 2.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    GLuint b = glGenLists(3);
    GLuint sphere = b, warm = b + 1, cool = b + 2;
    const int wrap = frame == 1; /* frame 1: the state lists save and restore what they change */
    glNewList(sphere, GL_COMPILE);
    conf_sphere(2);
    glEndList();
    glNewList(warm, GL_COMPILE);
    if (wrap) {
        glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
        glPushMatrix();
    }
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.9f, 0.35f, 0.15f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHT1);
    conf_light_pos(GL_LIGHT1, 2.0f, -1.0f, 1.0f, 0.0f);
    conf_light_rgb(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.9f, 1.0f);
    glShadeModel(GL_FLAT);
    glTranslatef(1.7f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glCallList(sphere);
    if (wrap) {
        glPopMatrix();
        glPopAttrib();
    }
    glEndList();
    glNewList(cool, GL_COMPILE);
    if (wrap) glPushAttrib(GL_ALL_ATTRIB_BITS);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1.0f);
    glDisable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT, GL_LINE);
    glCallList(sphere);
    if (wrap) glPopAttrib();
    glEndList();

    glTranslatef(-2.6f, 0.8f, -8.0f);
    glCallList(sphere);
    glCallList(warm); /* one sphere to the right, flat, warm, two lights */
    glTranslatef(0.0f, -1.7f, 0.0f);
    glCallList(sphere); /* inherits warm's state (frame 0) */
    glCallList(cool);
    glTranslatef(1.9f, 0.0f, 0.0f);
    glCallList(sphere); /* inherits cool's state (frame 0) */
    glTranslatef(0.0f, 1.7f, 0.0f);
    conf_sphere(2); /* immediate mode, same state */
    glDeleteLists(b, 3);
}

/* ---- every primitive type compiled: merged, converted, indexed ---------------------- */

static void draw_list_prims(int frame, int w, int h)
{
    static const GLenum modes[] = { GL_LINE_STRIP, GL_LINE_STRIP, GL_LINES,     GL_LINE_LOOP, GL_TRIANGLE_STRIP,
                                    GL_TRIANGLE_STRIP, GL_TRIANGLES, GL_TRIANGLES, GL_TRIANGLE_FAN, GL_POLYGON,
                                    GL_QUAD_STRIP, GL_QUADS,     GL_QUADS,     GL_POINTS,    GL_LINE_LOOP,
                                    GL_LINE_STRIP };
    static const int counts[] = { 5, 2, 4, 6, 5, 3, 3, 6, 4, 5, 6, 4, 8, 3, 4, 3 };
    lp_pixel_view(w, h);
    if (frame == 1 || frame == 2) {
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(2, 0x33F1);
    }
    if (frame == 1) glShadeModel(GL_FLAT);
    if (frame == 2) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    if (frame == 3) {
        glPolygonMode(GL_FRONT, GL_POINT);
        glPointSize(3.0f);
        glLineWidth(2.0f);
    }
    GLuint l = glGenLists(1);
    lp_seed = 17u;
    glNewList(l, GL_COMPILE);
    for (size_t p = 0; p < sizeof modes / sizeof modes[0]; ++p) {
        glBegin(modes[p]);
        for (int v = 0; v < counts[p]; ++v) {
            glColor3f(lp_uni(0.1f, 1.0f), lp_uni(0.1f, 1.0f), lp_uni(0.1f, 1.0f));
            glVertex2f(lp_uni(4.0f, (float)w - 4.0f), lp_uni(4.0f, (float)h - 4.0f));
        }
        glEnd();
    }
    glEndList();
    glCallList(l);
    glDeleteLists(l, 1);
}

/* ---- vertex arrays compiled into a list: read at compile time ---------------------- */

static void draw_list_arrays(int frame, int w, int h)
{
    GLfloat xy[24];
    GLubyte rgba[48], rgba2[48];
    for (int i = 0; i < 12; ++i) {
        xy[2 * i] = 6.3f + 9.1f * (float)i;
        xy[2 * i + 1] = (i & 1) ? 30.6f : 6.2f;
        rgba[4 * i] = (GLubyte)(20 * i + 15);
        rgba[4 * i + 1] = (GLubyte)(240 - 17 * i);
        rgba[4 * i + 2] = (GLubyte)(i & 1 ? 230 : 70);
        rgba[4 * i + 3] = 255;
        rgba2[4 * i] = 250; rgba2[4 * i + 1] = 250; rgba2[4 * i + 2] = 40; rgba2[4 * i + 3] = 255;
    }
    lp_pixel_view(w, h);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, xy);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba);
    GLuint l = glGenLists(1);
    glNewList(l, frame == 1 ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 12);
    glTranslatef(0.0f, 34.0f, 0.0f);
    static const GLubyte idx[9] = { 0, 2, 1, 4, 6, 5, 8, 10, 11 };
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_BYTE, idx);
    if (frame == 1) {
        static const GLushort qidx[8] = { 1, 3, 2, 0, 5, 7, 6, 4 };
        glTranslatef(0.0f, 30.0f, 0.0f);
        glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, qidx);
        glBegin(GL_TRIANGLES);
        glArrayElement(8); glArrayElement(11); glArrayElement(9);
        glEnd();
    }
    glEndList();
    /* none of this may change what the list draws */
    for (int i = 0; i < 12; ++i) xy[2 * i + 1] = 37.0f - xy[2 * i + 1]; /* the zigzag flipped */
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba2);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3ub(255, 255, 255);
    glLoadIdentity();
    glTranslatef(0.0f, 2.0f, 0.0f);
    glCallList(l);
    /* the changed arrays drawn directly, for contrast, at the right */
    glLoadIdentity();
    glEnableClientState(GL_COLOR_ARRAY); /* now rgba2: yellow */
    glTranslatef(112.0f, 0.0f, 0.0f);
    glScalef(0.4f, 1.0f, 1.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 12);
    glLoadIdentity();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDeleteLists(l, 1);
}

/* ---- lists replaced and deleted; glIsList made visible ----------------------------- */

static void is_list_marker(int slot, GLuint name)
{
    /* green: a list, dark red: not a list */
    float x = 4.3f + 12.0f * (float)slot;
    if (glIsList(name)) lp_rect(x, 84.2f, x + 9.0f, 92.6f, 60, 230, 90);
    else lp_rect(x, 84.2f, x + 9.0f, 92.6f, 150, 30, 30);
}

static void draw_replace_delete(int frame, int w, int h)
{
    lp_pixel_view(w, h);
    GLuint b = glGenLists(5);
    GLuint a = b, del = b + 1, fwd = b + 2, later = b + 3, empty = b + 4;
    glNewList(a, GL_COMPILE);
    lp_rect(6.2f, 8.3f, 36.4f, 38.1f, 230, 40, 40);
    glEndList();
    glNewList(a, GL_COMPILE); /* replaces the square */
    glBegin(GL_TRIANGLES);
    glColor3ub(40, 230, 60); glVertex2f(6.2f, 8.3f);
    glColor3ub(40, 120, 230); glVertex2f(36.4f, 8.3f);
    glColor3ub(230, 230, 40); glVertex2f(21.1f, 38.1f);
    glEnd();
    glEndList();
    glNewList(del, GL_COMPILE);
    lp_rect(44.2f, 8.3f, 74.4f, 38.1f, 60, 60, 230);
    glEndList();
    glNewList(fwd, GL_COMPILE); /* calls a list that does not exist yet */
    glCallList(later);
    glTranslatef(0.0f, 36.0f, 0.0f);
    glCallList(later);
    glTranslatef(0.0f, -36.0f, 0.0f);
    glEndList();
    glNewList(later, GL_COMPILE);
    lp_rect(84.2f, 8.3f, 114.4f, 38.1f, 230, 140, 30);
    glEndList();
    glNewList(empty, GL_COMPILE);
    lp_rect(4.0f, 4.0f, (float)w - 4.0f, (float)h - 4.0f, 255, 255, 255);
    glEndList();
    glNewList(empty, GL_COMPILE); /* replaced by an empty list */
    glEndList();

    glDeleteLists(del, 1);
    if (frame == 1) glDeleteLists(later, 1); /* the caller stays, its callee goes */
    for (int s = 0; s < 5; ++s) is_list_marker(s, b + (GLuint)s);
    is_list_marker(5, b + 100u); /* never created */
    glCallList(a);
    glCallList(del);
    glCallList(fwd);
    glCallList(empty);
    if (frame == 1) {
        /* a range with holes, then names handed out again */
        glDeleteLists(b, 50);
        GLuint n = glGenLists(2);
        glNewList(n + 1, GL_COMPILE);
        lp_rect(50.3f, 50.2f, 70.1f, 70.4f, 200, 60, 220);
        glEndList();
        glCallList(n);     /* empty name: nothing */
        glCallList(n + 1); /* drawn */
        is_list_marker(6, n);
        is_list_marker(7, n + 1);
        glDeleteLists(n, 2);
    } else {
        glDeleteLists(b, 5);
    }
}

/* ---- attribute stacks: enable and lighting groups ----------------------------------- */

static void attrib_sphere(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, -8.0f);
    glRotatef(25.0f, 1.0f, 1.0f, 0.0f);
    conf_sphere(2);
    glPopMatrix();
}

static void draw_attrib_lighting(int frame, int w, int h)
{
    lp_begin(w, h);
    conf_clear8(30, 32, 48, 0);
    conf_perspective(35.0, (double)w / (double)h, 1.0, 20.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 1.0f, 1.0f, 2.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.8f, 0.6f, 0.3f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    attrib_sphere(-2.6f, 1.0f);
    if (frame == 0) {
        glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
        glDisable(GL_LIGHT0);
        glEnable(GL_LIGHT1);
        glPushMatrix();
        glTranslatef(3.0f, 0.0f, 0.0f); /* the light is stored in eye space: the pop keeps that */
        conf_light_pos(GL_LIGHT1, -1.0f, 2.0f, -5.0f, 1.0f);
        glPopMatrix();
        conf_light_rgb(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.9f, 0.5f, 1.0f);
        conf_light_rgb(GL_LIGHT1, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
        conf_lmodel_ambient(0.05f, 0.05f, 0.25f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.4f, 0.7f, 0.9f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
        glShadeModel(GL_FLAT);
        attrib_sphere(0.0f, 1.0f);
        glPopAttrib();
        attrib_sphere(2.6f, 1.0f); /* as the first */
        /* the light moved outside a push stays moved */
        conf_light_pos(GL_LIGHT0, -1.0f, 0.5f, 1.0f, 0.0f);
        glPushAttrib(GL_LIGHTING_BIT);
        conf_light_pos(GL_LIGHT0, 0.0f, -1.0f, 0.3f, 0.0f);
        attrib_sphere(-1.3f, -1.0f);
        glPopAttrib();
        attrib_sphere(1.3f, -1.0f);
    } else {
        /* nested: enable inside lighting inside enable */
        glPushAttrib(GL_ENABLE_BIT);
        glEnable(GL_LIGHT2);
        conf_light_rgb(GL_LIGHT2, GL_DIFFUSE, 0.9f, 0.2f, 0.2f, 1.0f);
        conf_light_pos(GL_LIGHT2, -2.0f, -1.0f, 1.0f, 0.0f);
        attrib_sphere(0.0f, 1.0f);
        glPushAttrib(GL_LIGHTING_BIT);
        conf_light_rgb(GL_LIGHT2, GL_DIFFUSE, 0.2f, 0.2f, 0.9f, 1.0f);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
        glPushAttrib(GL_ENABLE_BIT);
        glDisable(GL_LIGHT0);
        attrib_sphere(2.6f, 1.0f);
        glPopAttrib(); /* light 0 back */
        attrib_sphere(-2.6f, -1.0f);
        glPopAttrib(); /* light 2 red again, infinite viewer */
        attrib_sphere(0.0f, -1.0f);
        glPopAttrib(); /* light 2 off */
        glDisable(GL_LIGHTING);
        glPushAttrib(GL_ENABLE_BIT);
        glEnable(GL_LIGHTING);
        glPopAttrib();
        glColor3ub(200, 200, 120);
        attrib_sphere(2.6f, -1.0f); /* unlit */
    }
}

/* ---- attribute stacks: current, polygon, line and point groups -------------------- */

static void draw_attrib_current_poly_line(int frame, int w, int h)
{
    (void)frame;
    static const GLubyte dot[8] = { 0x3C, 0x7E, 0xFF, 0xE7, 0xE7, 0xFF, 0x7E, 0x3C };
    lp_pixel_view(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* CURRENT: colour, and the raster position */
    glColor3ub(240, 120, 40);
    glWindowPos2i(6, 6);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3ub(60, 200, 240);
    glWindowPos2i(40, 6);
    glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, dot);
    glBegin(GL_TRIANGLES);
    glVertex2f(4.3f, 18.2f); glVertex2f(28.6f, 19.1f); glVertex2f(14.2f, 40.8f);
    glEnd();
    glPopAttrib();
    glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, dot); /* orange, at (6, 6) */
    glBegin(GL_TRIANGLES);
    glVertex2f(32.3f, 18.2f); glVertex2f(56.6f, 19.1f); glVertex2f(42.2f, 40.8f);
    glEnd();

    /* POLYGON: mode, culling, front face, offset */
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glFrontFace(GL_CW);
    glEnable(GL_CULL_FACE);
    glColor3ub(250, 250, 120);
    glBegin(GL_TRIANGLES); /* clockwise: front with GL_CW, outlined */
    glVertex2f(68.3f, 6.2f); glVertex2f(80.7f, 40.4f); glVertex2f(92.6f, 6.9f);
    glVertex2f(96.3f, 6.2f); glVertex2f(108.2f, 40.4f); glVertex2f(121.6f, 6.9f);
    glEnd();
    glPopAttrib();
    glColor3ub(120, 250, 160);
    glBegin(GL_TRIANGLES); /* filled; the first would be culled if culling stayed on */
    glVertex2f(68.3f, 44.2f); glVertex2f(80.7f, 60.4f); glVertex2f(92.6f, 44.9f);
    glVertex2f(96.3f, 44.2f); glVertex2f(121.6f, 44.9f); glVertex2f(108.2f, 60.4f);
    glEnd();

    /* LINE: width and stipple */
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(3.0f);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0xF0F3);
    glColor3ub(255, 140, 200);
    glBegin(GL_LINE_STRIP);
    glVertex2f(4.3f, 70.2f); glVertex2f(60.7f, 76.6f); glVertex2f(8.2f, 90.3f);
    glEnd();
    glPopAttrib();
    glBegin(GL_LINE_STRIP);
    glVertex2f(4.3f, 100.2f); glVertex2f(60.7f, 106.6f); glVertex2f(8.2f, 120.3f);
    glEnd();

    /* POINT: size */
    glPushAttrib(GL_POINT_BIT);
    glPointSize(6.0f);
    glColor3ub(180, 180, 255);
    glBegin(GL_POINTS);
    glVertex2f(72.3f, 80.4f); glVertex2f(90.6f, 86.2f);
    glEnd();
    glPopAttrib();
    glBegin(GL_POINTS);
    glVertex2f(72.3f, 100.4f); glVertex2f(90.6f, 106.2f);
    glEnd();
    /* one push of two groups: the pop undoes both (colour and point size) */
    glPushAttrib(GL_CURRENT_BIT | GL_POINT_BIT);
    glColor3ub(10, 250, 10);
    glPointSize(4.0f);
    glPopAttrib();
    glBegin(GL_POINTS);
    glVertex2f(110.4f, 110.3f);
    glEnd();
}

/* ---- attribute stacks: colour buffer and scissor ---------------------------------- */

static void draw_attrib_colorbuf(int frame, int w, int h)
{
    (void)frame;
    lp_pixel_view(w, h);
    /* a clear inside a pushed scissor, with a pushed clear colour */
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_SCISSOR_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(8, 70, 50, 50);
    glClearColor(200.0f / 255.0f, 60.0f / 255.0f, 90.0f / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor4ub(60, 250, 250, 153);
    glRectf(2.3f, 60.2f, 70.6f, 100.4f); /* scissored, blended, no green */
    glPopAttrib();
    glColor4ub(60, 250, 250, 153);
    glRectf(2.3f, 104.2f, 70.6f, 124.4f); /* opaque, all channels, not scissored */

    /* alpha test and dither in the colour-buffer group */
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.4f);
    glDisable(GL_DITHER);
    glBegin(GL_TRIANGLE_STRIP); /* alpha ramps across: the left part is discarded */
    glColor4ub(250, 200, 60, 0); glVertex2f(76.2f, 8.3f);
    glColor4ub(250, 200, 60, 0); glVertex2f(76.2f, 40.6f);
    glColor4ub(60, 200, 250, 255); glVertex2f(124.4f, 8.3f);
    glColor4ub(60, 200, 250, 255); glVertex2f(124.4f, 40.6f);
    glEnd();
    glPopAttrib();
    glBegin(GL_TRIANGLE_STRIP); /* no alpha test now */
    glColor4ub(250, 200, 60, 0); glVertex2f(76.2f, 48.3f);
    glColor4ub(250, 200, 60, 0); glVertex2f(76.2f, 80.6f);
    glColor4ub(60, 200, 250, 255); glVertex2f(124.4f, 48.3f);
    glColor4ub(60, 200, 250, 255); glVertex2f(124.4f, 80.6f);
    glEnd();

    /* the scissor rectangle alone, nested in the enable */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, w, 56);
    glPushAttrib(GL_SCISSOR_BIT);
    glScissor(10, 10, 30, 30);
    lp_rect(2.4f, 2.2f, 60.3f, 54.1f, 90, 220, 120);
    glPopAttrib();
    lp_rect(44.4f, 20.2f, 66.3f, 62.1f, 230, 230, 230); /* clipped at y = 56 */
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_SCISSOR_TEST);
    glPopAttrib();
    lp_rect(68.4f, 84.2f, 124.3f, 124.1f, 90, 90, 240); /* still scissored away */
    glDisable(GL_SCISSOR_TEST);
    /* a clear with the restored clear colour */
    glEnable(GL_SCISSOR_TEST);
    glScissor(100, 24, 12, 12); /* a hole in the alpha-tested strip */
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

/* ---- attribute stacks: depth buffer and viewport ---------------------------------- */

static void depth_quad(float x0, float y0, float x1, float y1, float z0, float z1, int r, int g, int b)
{
    glColor3ub((GLubyte)r, (GLubyte)g, (GLubyte)b);
    glBegin(GL_TRIANGLE_STRIP); /* depth ramps from left to right */
    glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1);
    glEnd();
}

static void draw_attrib_depth_viewport(int frame, int w, int h)
{
    (void)frame;
    lp_pixel_view(w, h);
    glEnable(GL_DEPTH_TEST);
    depth_quad(4.2f, 4.3f, 124.4f, 60.1f, -0.6f, 0.6f, 90, 120, 200);
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glClearDepth(0.25);
    depth_quad(4.2f, 14.3f, 124.4f, 50.1f, 0.5f, -0.5f, 240, 160, 60); /* where it is farther */
    glPopAttrib();
    depth_quad(4.2f, 24.3f, 124.4f, 40.1f, 0.4f, -0.4f, 90, 240, 120); /* LESS, writes depth */
    /* a depth clear with the restored clear depth (1.0) in a scissored band */
    glEnable(GL_SCISSOR_TEST);
    glScissor(60, 0, 20, 128);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    depth_quad(50.2f, 8.3f, 90.4f, 56.1f, -0.9f, -0.9f, 240, 240, 240); /* far: only in the cleared band */

    /* VIEWPORT: viewport and depth range */
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(8, 70, 50, 50);
    glDepthRange(0.0, 0.3);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glBegin(GL_TRIANGLES); /* fills the small viewport's lower half, near */
    glColor3ub(250, 90, 90); glVertex3f(-1.0f, -1.0f, 0.2f);
    glColor3ub(90, 250, 90); glVertex3f(1.0f, -1.0f, 0.2f);
    glColor3ub(90, 90, 250); glVertex3f(-1.0f, 1.0f, -0.6f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopAttrib();
    /* full viewport again, depth range 0..1: this one lies behind the triangle */
    depth_quad(20.3f, 80.2f, 110.1f, 110.4f, -0.5f, -0.5f, 200, 200, 90);
}

/* ---- attribute stacks: transform, all, nested and compiled into a list ------------- */

static void draw_attrib_transform_all(int frame, int w, int h)
{
    lp_begin(w, h);
    conf_clear8(30, 32, 48, 0);
    conf_perspective(35.0, (double)w / (double)h, 1.0, 20.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 1.0f, 1.0f, 2.0f, 0.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.7f, 0.4f, 1.0f);
    GLuint l = glGenLists(1);
    glNewList(l, frame == 1 ? GL_COMPILE : GL_COMPILE_AND_EXECUTE);
    /* TRANSFORM: the matrix mode, a clip plane and its equation, normalize */
    glPushAttrib(GL_TRANSFORM_BIT);
    const GLdouble eq[4] = { 1.0, 1.0, 0.0, 2.2 };
    glClipPlane(GL_CLIP_PLANE0, eq); /* in the current eye space */
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(-2.0f, 1.0f, -8.0f);
    glScalef(1.3f, 1.3f, 1.3f);
    conf_sphere(2); /* cut by the plane */
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopAttrib(); /* modelview is current again, plane 0 off, normalize off */
    glPushMatrix();
    glTranslatef(-2.0f, -1.2f, -8.0f);
    conf_sphere(2); /* whole */
    glPopMatrix();

    /* ALL: everything changes, then comes back */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(2.0f);
    glDepthFunc(GL_ALWAYS);
    glColor3ub(100, 60, 200);
    glViewport(w / 2, 0, w / 2, h / 2);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -6.0f);
    conf_sphere(1);
    glPopMatrix();
    /* nested inside ALL */
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_LIGHTING);
    glPushAttrib(GL_POLYGON_BIT | GL_VIEWPORT_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glViewport(w / 2, h / 2, w / 2, h / 2);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -6.0f);
    conf_sphere(1); /* lit, filled, blended additively, top right */
    glPopMatrix();
    glPopAttrib();
    glPopAttrib();
    glPopAttrib();
    glPushMatrix();
    glTranslatef(1.6f, 0.0f, -8.0f);
    conf_sphere(2); /* the initial state */
    glPopMatrix();
    glEndList();
    if (frame == 1) glCallList(l);
    glDeleteLists(l, 1);
}

/* ---- client attribute stack: arrays and pixel store ------------------------------- */

static void draw_client_attrib(int frame, int w, int h)
{
    static const GLfloat xy_a[8] = { 6.2f, 6.3f, 40.4f, 6.3f, 6.2f, 40.6f, 40.4f, 40.6f };
    static const GLubyte c_a[16] = { 250, 60, 60, 255, 60, 250, 60, 255, 60, 60, 250, 255, 250, 250, 60, 255 };
    static const GLfloat xy_b[6] = { 50.2f, 6.3f, 86.4f, 8.3f, 66.2f, 40.6f };
    static const GLubyte c_b[12] = { 200, 200, 200, 255, 90, 200, 250, 255, 250, 90, 200, 255 };
    lp_pixel_view(w, h);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, xy_a);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c_a);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_FLOAT, 0, xy_b);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c_b);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3ub(120, 120, 120);
    glPushMatrix();
    glTranslatef(40.0f, 0.0f, 0.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3); /* grey */
    glPopMatrix();
    glPopClientAttrib(); /* arrays a, colour array enabled */
    glPushMatrix();
    glTranslatef(0.0f, 2.0f, 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glPopMatrix();

    /* pixel store: the same bytes read under two sets of modes */
    static const lp_unpack odd = { 19, 3, 2, 8, 1 };
    int d = 14;
    GLubyte bits[512];
    lp_pack(bits, sizeof bits, d, d, lp_mark_bit, &d, &odd);
    glColor3ub(250, 230, 120);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    lp_set_unpack(&odd);
    glWindowPos2i(8, 56);
    glBitmap(d, d, 0.0f, 0.0f, 20.0f, 0.0f, bits); /* the mark */
    glPopClientAttrib();
    glBitmap(d, d, 0.0f, 0.0f, 20.0f, 0.0f, bits); /* the same bytes, default modes */
    if (frame == 1) {
        /* glPushClientAttrib and glPixelStorei are not compiled: they act at once,
         * while the list is built, and the bitmap is unpacked under them then */
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
        lp_set_unpack(&odd);
        glBitmap(d, d, 0.0f, 0.0f, 20.0f, 0.0f, bits);
        glPopClientAttrib();
        glBitmap(d, d, 0.0f, 0.0f, 20.0f, 0.0f, bits);
        glEndList();
        glColor3ub(120, 230, 250);
        glWindowPos2i(8, 80);
        glCallList(l);
        glCallList(l);
        glDeleteLists(l, 1);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

/* ---- bitmaps at lit raster positions ------------------------------------------------ */

static void draw_bitmap_lit(int frame, int w, int h)
{
    lp_begin(w, h);
    conf_clear8(30, 32, 48, 0);
    conf_perspective(40.0, (double)w / (double)h, 1.0, 20.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    conf_light_pos(GL_LIGHT0, 0.5f, 1.0f, 1.0f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    conf_light_pos(GL_LIGHT1, -2.0f, 0.0f, -4.0f, 1.0f);
    conf_light_rgb(GL_LIGHT1, GL_DIFFUSE, 0.9f, 0.3f, 0.1f, 1.0f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.2f);
    conf_light_pos(GL_LIGHT2, 1.5f, 2.0f, -3.0f, 1.0f);
    const float sd[3] = { 0.0f, -1.0f, -0.6f };
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, sd);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 4.0f);
    conf_light_rgb(GL_LIGHT2, GL_DIFFUSE, 0.2f, 0.8f, 0.9f, 1.0f);
    conf_light_rgb(GL_LIGHT2, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    if (frame == 1) {
        glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
        glColor3f(0.9f, 0.9f, 0.9f);
    } else {
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.7f, 1.0f);
    }
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    int d = 9;
    GLubyte bits[64];
    lp_pack(bits, sizeof bits, d, d, lp_disc_bit, &d, &lp_unpack_default);
    /* a tilted grid of raster positions, each with its own normal */
    glTranslatef(0.0f, -0.3f, -5.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 9; ++i) {
            float x = -2.4f + 0.6f * (float)i, y = -2.0f + 0.8f * (float)j;
            glNormal3f(0.3f * (float)(i - 4) / 4.0f, 0.25f * (float)(j - 3) / 3.0f, 1.0f);
            if (frame == 1) glColor3f(0.4f + 0.07f * (float)i, 0.9f - 0.1f * (float)j, 0.6f);
            glRasterPos3f(x, y, 0.0f);
            glBitmap(d, d, 4.0f, 4.0f, 0.0f, 0.0f, bits);
        }
}

/* ---- glWindowPos: every form; the current colour, unlit; z tested -------------------- */

static void draw_windowpos(int frame, int w, int h)
{
    int d = 10;
    GLubyte bits[64];
    lp_begin(w, h);
    conf_clear8(40, 44, 64, 0);
    lp_pack(bits, sizeof bits, d, d, lp_mark_bit, &d, &lp_unpack_default);
    /* glWindowPos ignores the matrices and the viewport */
    conf_perspective(50.0, 1.0, 1.0, 10.0);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glViewport(10, 10, 30, 30);
    if (frame == 1) {
        /* lighting is on, but glWindowPos takes the current colour as it is */
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_DEPTH_TEST);
        glViewport(0, 0, w, h);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glDisable(GL_LIGHTING);
        depth_quad(2.3f, 2.2f, (float)w - 2.2f, 40.3f, -0.9f, 0.9f, 80, 100, 160); /* z 0.05 .. 0.95 */
        glEnable(GL_LIGHTING);
        glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    }
    glColor3ub(250, 100, 80);
    glWindowPos2i(4, 4);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glColor3ub(250, 200, 80);
    glWindowPos2f(18.6f, 4.3f);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glColor3ub(150, 250, 80);
    glWindowPos2d(32.2, 4.8);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glColor3ub(80, 250, 200);
    glWindowPos2s(46, 4);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    const GLint iv[2] = { 60, 4 };
    glColor3ub(80, 150, 250);
    glWindowPos2iv(iv);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    const GLfloat fv[2] = { 74.5f, 4.5f };
    glColor3ub(200, 80, 250);
    glWindowPos2fv(fv);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    /* z: against the depth ramp in frame 1 (the quad's z runs 0.05 .. 0.95 across) */
    for (int k = 0; k < 8; ++k) {
        glColor3ub((GLubyte)(250 - 20 * k), 250, (GLubyte)(60 + 24 * k));
        float z = 0.5f;
        glWindowPos3f(6.3f + 15.0f * (float)k, 24.2f, z);
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    }
    glColor3ub(250, 250, 250);
    glWindowPos3i(30, 50, 0);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    const GLdouble dv[3] = { 50.4, 50.6, 0.25 };
    glWindowPos3dv(dv);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glWindowPos3s(70, 50, 1);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    const GLfloat fv3[3] = { 90.2f, 50.1f, 2.0f }; /* z clamps to 1 */
    glWindowPos3fv(fv3);
    glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
}

/* ---- every unpack mode -------------------------------------------------------------- */

static void draw_bitmap_unpack(int frame, int w, int h)
{
    static const lp_unpack modes[16] = {
        { 0, 0, 0, 1, 0 },  { 0, 0, 0, 2, 0 },   { 0, 0, 0, 4, 0 },   { 0, 0, 0, 8, 0 },
        { 0, 0, 0, 1, 1 },  { 0, 0, 0, 8, 1 },   { 23, 0, 0, 4, 0 },  { 41, 0, 0, 1, 1 },
        { 20, 5, 0, 1, 0 }, { 20, 9, 0, 2, 1 },  { 0, 0, 3, 4, 0 },   { 0, 0, 7, 8, 1 },
        { 33, 7, 2, 2, 0 }, { 33, 13, 5, 8, 1 }, { 17, 1, 1, 4, 1 },  { 64, 31, 4, 8, 0 },
    };
    static const char text[] = "BITMAPSGL0123TEX";
    GLubyte bits[1024];
    lp_pixel_view(w, h);
    glColor3ub(240, 230, 140);
    for (int k = 0; k < 16; ++k) {
        /* glyphs at scale 2, widths 10..13 (the extra columns are blank) */
        lp_glyph g = { lp_glyph_index(text[k]), 2 };
        int gw = 10 + (k % 4), gh = 14;
        const lp_unpack *packed = &modes[k], *read = packed;
        if (frame == 1) read = &modes[(k + 5) % 16]; /* read under the wrong modes: garbage, but defined */
        memset(bits, 0x5A, sizeof bits); /* what a wrong read finds beyond the image: defined */
        lp_pack(bits, sizeof bits, gw, gh, lp_glyph_bit, &g, packed);
        lp_set_unpack(read);
        glWindowPos2i(6 + 19 * (k % 8), 60 - 28 * (k / 8));
        glBitmap(gw, gh, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    }
    lp_set_unpack(&lp_unpack_default);
    /* a wide bitmap (several bytes a row) with swap bytes set: it does not apply to bitmaps */
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    int dd = 21;
    lp_pack(bits, sizeof bits, dd, dd, lp_mark_bit, &dd, &lp_unpack_default);
    glColor3ub(120, 220, 250);
    glWindowPos2i(w - 26, h - 24);
    glBitmap(dd, dd, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
}

/* ---- fractional origins and moves --------------------------------------------------- */

static void draw_bitmap_orig_move(int frame, int w, int h)
{
    int d = 5;
    GLubyte bits[64];
    lp_pixel_view(w, h);
    lp_pack(bits, sizeof bits, d, d, lp_disc_bit, &d, &lp_unpack_default);
    if (frame == 0) {
        /* a staircase: moves of fractional pixels accumulate in float */
        glColor3ub(250, 210, 90);
        glWindowPos2f(3.3f, 4.7f);
        for (int k = 0; k < 40; ++k) glBitmap(d, d, 0.4f, -0.6f, 2.9f, 0.35f, bits);
        glColor3ub(120, 220, 250);
        glRasterPos2f(3.5f, 30.5f); /* exactly on pixel centres, origin 0.5: integer corners */
        for (int k = 0; k < 25; ++k) glBitmap(d, d, 0.5f, 0.5f, 4.5f, 0.25f, bits);
        glColor3ub(250, 120, 200);
        glRasterPos2f(120.7f, 60.2f); /* leftward and down, with origins beyond the image */
        for (int k = 0; k < 20; ++k) glBitmap(d, d, 6.3f, -2.2f, -5.7f, -0.85f, bits);
    } else if (frame == 1) {
        /* zero-size bitmaps only move the raster position (GLUT's newline trick) */
        glColor3ub(160, 250, 140);
        glRasterPos2f(10.2f, 80.4f);
        for (int k = 0; k < 12; ++k) {
            glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
            glBitmap(0, 0, 0.0f, 0.0f, 6.6f, -5.3f, NULL);
            glBitmap(0, 0, 0.0f, 0.0f, 1.15f, 0.0f, bits);
        }
        /* the origin shifts the image, not the raster position */
        glColor3ub(250, 160, 80);
        glWindowPos2i(60, 70);
        for (int k = 0; k < 10; ++k) glBitmap(d, d, 0.1f * (float)k, 0.23f * (float)k, 0.0f, -6.0f, bits);
    } else {
        /* the raster position under a scaled, rotated modelview: only its window
         * position matters, the moves are in window pixels */
        glTranslatef(64.3f, 48.1f, 0.0f);
        glRotatef(33.0f, 0.0f, 0.0f, 1.0f);
        glScalef(1.7f, 0.6f, 1.0f);
        for (int k = 0; k < 8; ++k) {
            glColor3ub((GLubyte)(100 + 20 * k), (GLubyte)(250 - 20 * k), 200);
            glRasterPos2f(-30.0f + 8.1f * (float)k, 10.0f);
            glBitmap(d, d, 0.0f, 0.0f, 0.0f, -8.3f, bits);
            glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        }
    }
}

/* ---- bitmaps with depth test, blending, alpha test --------------------------------- */

static void draw_bitmap_depth_blend(int frame, int w, int h)
{
    int d = 12;
    GLubyte bits[64];
    lp_begin(w, h);
    conf_clear8(30, 32, 48, 0);
    conf_perspective(40.0, (double)w / (double)h, 1.0, 12.0);
    lp_pack(bits, sizeof bits, d, d, lp_disc_bit, &d, &lp_unpack_default);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glEnable(GL_DEPTH_TEST);
    /* a tilted wall: near at the left, far at the right */
    glBegin(GL_TRIANGLE_STRIP);
    glColor3ub(70, 90, 170); glVertex3f(-2.0f, -1.2f, -3.0f);
    glColor3ub(70, 90, 170); glVertex3f(-2.0f, 1.2f, -3.0f);
    glColor3ub(150, 90, 70); glVertex3f(2.5f, -1.2f, -7.0f);
    glColor3ub(150, 90, 70); glVertex3f(2.5f, 1.2f, -7.0f);
    glEnd();
    if (frame == 1) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    if (frame == 2) {
        glDepthMask(GL_FALSE);
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GEQUAL, 0.5f);
    }
    /* a row of bitmaps at one depth (-5) crossing the wall, another in front */
    for (int k = 0; k < 9; ++k) {
        glColor4ub((GLubyte)(250 - 15 * k), (GLubyte)(120 + 15 * k), 80, (GLubyte)(k & 1 ? 100 : 200));
        glRasterPos3f(-1.6f + 0.45f * (float)k, 0.3f, -5.0f);
        glBitmap(d, d, 6.0f, 6.0f, 0.0f, 0.0f, bits);
    }
    /* same colour, overlapping, one after the other: one group in the reference */
    glColor4ub(240, 240, 240, 128);
    glRasterPos3f(-1.3f, -0.5f, -3.5f);
    for (int k = 0; k < 6; ++k) glBitmap(d, d, 6.0f, 6.0f, 5.0f, 1.0f, bits);
    /* The reference draws the last group of bitmaps later (at the next draw, clear or flush)
     * with the state of the last glBitmap call; fixedgl (for now) with the state at that
     * later moment. Flush before the state changes below, so the scene does not depend on it. */
    glFlush();
    glDepthMask(GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    /* a draw after the bitmaps, in front of some */
    glBegin(GL_TRIANGLES);
    glColor3ub(90, 200, 120);
    glVertex3f(0.3f, -1.0f, -3.2f); glVertex3f(1.4f, -1.0f, -3.2f); glVertex3f(0.9f, 0.1f, -3.2f);
    glEnd();
}

/* ---- partly off-screen bitmaps, invalid raster positions --------------------------- */

static void draw_bitmap_clip(int frame, int w, int h)
{
    int d = 16;
    GLubyte bits[128];
    lp_begin(w, h);
    conf_clear8(40, 44, 64, 0);
    lp_pack(bits, sizeof bits, d, d, lp_mark_bit, &d, &lp_unpack_default);
    if (frame == 0) {
        conf_ortho_pixels(w, h);
        glColor3ub(250, 220, 100);
        glWindowPos2i(-6, 20); /* left edge; window positions outside the window are valid */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glWindowPos2i(30, -9); /* bottom */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glWindowPos2i(w - 7, 40); /* right */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glWindowPos2i(60, h - 5); /* top */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glWindowPos2i(-10, -10); /* corner */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glColor3ub(120, 230, 250);
        glRasterPos2f(2.5f, 60.5f); /* valid, but the origin puts the image off the left */
        glBitmap(d, d, 11.0f, 0.0f, 0.0f, 0.0f, bits);
        glRasterPos2f(w - 3.5f, h - 3.5f); /* moved off the window: still valid */
        glBitmap(d, d, 0.0f, 0.0f, 8.0f, 8.0f, bits);
        glBitmap(d, d, 0.0f, 0.0f, -12.0f, -30.0f, bits);
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits); /* back in, partly */
    } else {
        conf_perspective(40.0, (double)w / (double)h, 1.0, 10.0);
        glColor3ub(250, 120, 100);
        glRasterPos3f(0.0f, 0.0f, 1.0f); /* behind the eye: invalid */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glRasterPos3f(-1.6f, 0.0f, -3.0f); /* just left of the frustum: invalid, though */
        glBitmap(d, d, 0.0f, 0.0f, 40.0f, 0.0f, bits); /* ...the image would overlap the window */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits); /* the move did not happen either */
        glRasterPos3f(0.0f, 0.0f, -20.0f); /* beyond the far plane */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        /* a user clip plane makes the position invalid */
        const GLdouble eq[4] = { -1.0, 0.0, 0.0, 0.0 }; /* keeps x <= 0 */
        glClipPlane(GL_CLIP_PLANE0, eq);
        glEnable(GL_CLIP_PLANE0);
        glColor3ub(120, 250, 120);
        glRasterPos3f(0.5f, 0.2f, -3.0f); /* clipped */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glRasterPos3f(-0.5f, 0.2f, -3.0f); /* kept */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glDisable(GL_CLIP_PLANE0);
        glColor3ub(250, 250, 120);
        glRasterPos3f(0.3f, -0.4f, -3.0f);
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        /* invalid again, then made valid by glWindowPos */
        glRasterPos4f(0.0f, 0.0f, -3.0f, 0.0f); /* w = 0: at infinity, beyond the far plane */
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
        glColor3ub(200, 140, 250);
        glWindowPos2i(100, 10);
        glBitmap(d, d, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    }
}

/* ---- a bitmap font as display lists ------------------------------------------------- */

static void draw_bitmap_font(int frame, int w, int h)
{
    static const lp_unpack font_modes = { 0, 0, 0, 1, 1 };
    GLubyte bits[64];
    lp_pixel_view(w, h);
    /* one list per character code 32..95, named base + code: unknown ones get the box glyph */
    GLuint base = glGenLists(96);
    const lp_unpack *u = frame == 1 ? &font_modes : &lp_unpack_default;
    lp_set_unpack(u);
    for (int c = 32; c < 96; ++c) {
        lp_glyph g = { lp_glyph_index((char)c), 2 };
        lp_pack(bits, sizeof bits, 10, 14, lp_glyph_bit, &g, u);
        glNewList(base + (GLuint)c, GL_COMPILE);
        glBitmap(10, 14, 0.0f, 2.0f, 12.0f, 0.0f, bits);
        glEndList();
    }
    memset(bits, 0, sizeof bits); /* the lists hold copies */
    lp_set_unpack(&lp_unpack_default);
    glListBase(base);
    static const char *const lines[4] = { "HELLO GL", "BITMAP FONT", "DISPLAY LISTS", "0123 TEXT" };
    for (int k = 0; k < 4; ++k) {
        glColor3ub((GLubyte)(250 - 40 * k), (GLubyte)(180 + 20 * k), (GLubyte)(90 + 50 * k));
        glRasterPos2f(4.3f + 3.1f * (float)k, (float)h - 20.0f - 19.5f * (float)k);
        glCallLists((GLsizei)strlen(lines[k]), GL_UNSIGNED_BYTE, lines[k]);
    }
    if (frame == 1) {
        /* a "label" list: raster position, list base and text inside a list */
        GLuint label = glGenLists(1);
        glNewList(label, GL_COMPILE);
        glColor3ub(255, 255, 255);
        glRasterPos2f(100.2f, 6.6f);
        glListBase(base);
        glCallLists(3, GL_UNSIGNED_BYTE, "GL2");
        glEndList();
        glListBase(0);
        glCallList(label);
        glDeleteLists(label, 1);
    }
    glListBase(0);
    glDeleteLists(base, 96);
}

/* ---- GLUT-style bitmap text: proportional glyphs, fractional advances, newlines ----- */

static int glyph_width(int index)
{
    if (index < 0) return 5;
    unsigned char m = 0;
    for (int r = 0; r < 7; ++r) m = (unsigned char)(m | lp_font_rows[index][r]);
    if (!m) return 3; /* space */
    int first = 0, last = 4;
    while (!(m & (16 >> first))) ++first;
    while (!(m & (16 >> last))) --last;
    return last - first + 1;
}

typedef struct lp_prop_glyph {
    int index, first;
} lp_prop_glyph;

static int lp_prop_bit(const void *ctx, int i, int j)
{
    const lp_prop_glyph *g = (const lp_prop_glyph *)ctx;
    lp_glyph full = { g->index, 1 };
    return lp_glyph_bit(&full, i + g->first, j);
}

/* What glutBitmapCharacter does: save the pixel store, unpack byte-aligned, one glBitmap. */
static void glut_like_char(char c)
{
    GLubyte bits[16];
    int index = lp_glyph_index(c);
    int gw = glyph_width(index);
    lp_prop_glyph g = { index, 0 };
    if (index >= 0) {
        unsigned char m = 0;
        for (int r = 0; r < 7; ++r) m = (unsigned char)(m | lp_font_rows[index][r]);
        while (m && !(m & (16 >> g.first))) ++g.first;
    }
    static const lp_unpack glut_modes = { 0, 0, 0, 1, 0 };
    lp_pack(bits, sizeof bits, gw, 7, lp_prop_bit, &g, &glut_modes);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(gw, 7, 0.0f, 1.0f, (float)gw + 1.5f, 0.0f, bits);
    glPopClientAttrib();
}

static void glut_like_string(const char *s)
{
    float x = 0.0f;
    for (; *s; ++s) {
        if (*s == '\n') { /* back to the line start, one line down */
            glBitmap(0, 0, 0.0f, 0.0f, -x, -11.0f, NULL);
            x = 0.0f;
            continue;
        }
        glut_like_char(*s);
        x += (float)glyph_width(lp_glyph_index(*s)) + 1.5f;
    }
}

static void draw_glut_text(int frame, int w, int h)
{
    lp_pixel_view(w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8); /* the program's own modes: the characters must not care */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    static const char *const text = "HELLO GLUT TEXT\nPROPORTIONAL\nSPACING 0123";
    if (frame == 0) {
        glColor3ub(250, 250, 200);
        glRasterPos2f(4.6f, (float)h - 12.3f);
        glut_like_string(text);
    } else {
        /* centred lines (width measured as glutBitmapLength would), blended, over a bar */
        lp_rect(0.0f, 18.2f, (float)w, 40.6f, 60, 120, 90);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        static const char *const lines[3] = { "CENTRED", "GLUT TEXT", "0123" };
        for (int k = 0; k < 3; ++k) {
            float len = 0.0f;
            for (const char *s = lines[k]; *s; ++s) len += (float)glyph_width(lp_glyph_index(*s)) + 1.5f;
            glColor4ub(250, (GLubyte)(200 - 50 * k), 120, 178);
            glRasterPos2f(((float)w - len) * 0.5f, 44.3f - 13.0f * (float)k);
            glut_like_string(lines[k]);
        }
        /* the last bitmaps are drawn later, at the next flush or draw, and the reference and
         * fixedgl disagree on whose state applies then (see lists_bitmap_depth_blend): flush
         * while blending is still on */
        glFlush();
        glDisable(GL_BLEND);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

/* ---- registry ---------------------------------------------------------------------- */

const conf_scene conf_scenes_lists_pixels[] = {
    { .name = "lists_lit_objects", .width = 160, .height = 120, .frames = 3, .draw = draw_lit_objects,
      .desc = "a sphere list and a cube list (scale inside) called under 6 transforms and materials, lights from a "
              "list: 1 directional light / + attenuated point and spot / colour material, sphere GL_COMPILE_AND_EXECUTE" },
    { .name = "lists_nested", .width = 128, .height = 128, .frames = 2, .draw = draw_nested,
      .desc = "4 levels of nested lists with compiled translate/rotate/scale and push/pop; frame 1 replaces the "
              "leaf list after its callers were compiled" },
    { .name = "lists_calllists_types", .width = 128, .height = 128, .draw = draw_calllists_types,
      .desc = "seven-segment digit lists chained by glCallLists with every name type (byte/ubyte/short/ushort/int/"
              "uint/float/2/3/4 bytes), glListBase, negative names, a missing list in the string" },
    { .name = "lists_compile_execute", .width = 128, .height = 64, .frames = 2, .draw = draw_compile_execute,
      .desc = "GL_COMPILE_AND_EXECUTE (frame 0) vs GL_COMPILE (1): a list with a nested call, a colour and a "
              "translation left current after it" },
    { .name = "lists_state_leak", .width = 160, .height = 120, .frames = 2, .draw = draw_state_leak,
      .desc = "lists setting material, lights, shade model, culling, polygon mode, matrices: the state leaks into "
              "later calls (frame 0) or is saved/restored by glPushAttrib compiled into the lists (frame 1)" },
    { .name = "lists_prims", .width = 128, .height = 128, .frames = 4, .draw = draw_list_prims,
      .desc = "every primitive type compiled (merged strips, quads with non-affine colours: the indexed diagonal): "
              "smooth / flat + stipple / GL_LINE + stipple / GL_POINT size 3, wide lines" },
    { .name = "lists_arrays", .width = 160, .height = 112, .frames = 2, .draw = draw_list_arrays,
      .desc = "glDrawArrays/glDrawElements (and GL_QUADS elements, glArrayElement in frame 1, COMPILE_AND_EXECUTE) in "
              "a list, then the arrays changed and disabled: the list keeps the compile-time data" },
    { .name = "lists_replace_delete", .width = 128, .height = 96, .frames = 2, .draw = draw_replace_delete,
      .desc = "a list replaced by a second glNewList, an empty replacement, glDeleteLists then glCallList, a forward "
              "reference, glIsList shown as markers; frame 1: callee deleted, range delete, names reused" },
    { .name = "lists_attrib_lighting", .width = 160, .height = 96, .frames = 2, .draw = draw_attrib_lighting,
      .desc = "glPushAttrib(ENABLE | LIGHTING) around light/material/shade-model changes, eye-space light positions "
              "restored; frame 1: nested ENABLE/LIGHTING/ENABLE pushes with a draw at each level",
      .mesa_note = "glPopAttrib(GL_ENABLE_BIT) does not restore the GL_LIGHTi enables (only GL_LIGHTING_BIT does): in "
                   "frame 1 light 0 stays off after the inner ENABLE pop (bottom-left sphere)" },
    { .name = "lists_attrib_current_poly_line", .width = 128, .height = 128, .draw = draw_attrib_current_poly_line,
      .desc = "CURRENT (colour, raster position), POLYGON (mode, cull, front face), LINE (width, stipple), POINT "
              "(size) pushed and popped around drawing" },
    { .name = "lists_attrib_colorbuf", .width = 128, .height = 128, .draw = draw_attrib_colorbuf,
      .desc = "COLOR_BUFFER (clear colour, blend, colour mask, alpha test, dither) and SCISSOR pushed around clears "
              "and drawing, nested with ENABLE" },
    { .name = "lists_attrib_depth_viewport", .width = 128, .height = 128, .draw = draw_attrib_depth_viewport,
      .desc = "DEPTH_BUFFER (func, mask, clear depth) and VIEWPORT (viewport, depth range) pushed around drawing" },
    { .name = "lists_attrib_transform_all", .width = 128, .height = 96, .frames = 2, .draw = draw_attrib_transform_all,
      .desc = "TRANSFORM (matrix mode, clip plane, normalize), ALL_ATTRIB_BITS and nested pushes inside it; "
              "frame 0 compiled and executed, frame 1 compiled then called" },
    { .name = "lists_client_attrib", .width = 128, .height = 112, .frames = 2, .draw = draw_client_attrib,
      .desc = "glPushClientAttrib around vertex-array pointers and enables and around unpack modes; frame 1: client "
              "push and pixel store act immediately while a bitmap list is compiled" },
    { .name = "lists_bitmap_lit", .width = 160, .height = 120, .frames = 2, .draw = draw_bitmap_lit,
      .desc = "54 bitmaps at lit raster positions on a tilted grid (directional, attenuated point, spot light; "
              "a normal each); frame 1 colour material" },
    { .name = "lists_windowpos", .width = 128, .height = 72, .frames = 2, .draw = draw_windowpos,
      .desc = "every glWindowPos form (matrices and viewport ignored, current colour unlit); frame 1 lighting on and "
              "window z against a depth ramp, z clamped" },
    { .name = "lists_bitmap_unpack", .width = 160, .height = 96, .frames = 2, .draw = draw_bitmap_unpack,
      .desc = "glyphs packed for 16 combinations of LSB_FIRST, ROW_LENGTH, SKIP_PIXELS/ROWS, ALIGNMENT 1/2/4/8 "
              "(frame 1: read under other modes), SWAP_BYTES ignored" },
    { .name = "lists_bitmap_orig_move", .width = 128, .height = 96, .frames = 3, .draw = draw_bitmap_orig_move,
      .desc = "fractional xorig/yorig/xmove/ymove accumulating, leftward moves, zero-size bitmaps as moves, "
              "raster positions under a rotated scaled modelview" },
    { .name = "lists_bitmap_depth_blend", .width = 128, .height = 96, .frames = 3, .draw = draw_bitmap_depth_blend,
      .desc = "bitmaps depth-tested against a tilted wall (and writing depth), blended (frame 1), alpha-tested "
              "with the depth mask off (frame 2); overlapping same-colour bitmaps drawn as one group" },
    { .name = "lists_bitmap_clip", .width = 128, .height = 96, .frames = 2, .draw = draw_bitmap_clip,
      .desc = "bitmaps partly off every window edge (window positions outside the window); frame 1 invalid raster "
              "positions (behind the eye, outside the frustum, user clip plane, w = 0): nothing drawn, no move" },
    { .name = "lists_bitmap_font", .width = 160, .height = 96, .frames = 2, .draw = draw_bitmap_font,
      .desc = "a bitmap font as 64 display lists of glBitmap, text by glCallLists + glListBase; frame 1 compiled "
              "under LSB_FIRST/ALIGNMENT 1, a label list with raster position and glCallLists inside" },
    { .name = "lists_glut_text", .width = 128, .height = 64, .frames = 2, .draw = draw_glut_text,
      .desc = "GLUT-style glutBitmapCharacter (client push, byte-aligned unpack) with proportional glyphs, "
              "fractional advances, newlines as zero-size moves; frame 1 centred blended lines" },
    CONF_END
};
