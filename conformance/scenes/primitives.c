/* Primitives: flat provoking vertex for every primitive type (lit and unlit),
 * GL_POLYGON's first-vertex rule, the same mesh through immediate mode,
 * glDrawArrays, glDrawElements and glArrayElement, every glInterleavedArrays
 * format, vertex-array and immediate-mode data types, glRect, degenerate
 * primitives, edge flags, and many small glBegin/glEnd batches with state
 * changes between them. */
#include "common.h"

#include <math.h>
#include <string.h>

static const double two_pi = 6.28318530717958647692;

static void pixel_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_ortho_pixels(w, h);
}

static const float palette[8][3] = {
    { 0.95f, 0.20f, 0.15f }, { 0.15f, 0.85f, 0.25f }, { 0.20f, 0.30f, 0.95f }, { 0.95f, 0.90f, 0.10f },
    { 0.85f, 0.15f, 0.85f }, { 0.10f, 0.85f, 0.90f }, { 0.98f, 0.55f, 0.05f }, { 0.55f, 0.55f, 0.55f },
};

static void pal(int i) { glColor3fv(palette[i & 7]); }

static void disable_arrays(void)
{
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glDisableClientState(GL_INDEX_ARRAY);
}

/* ---- lines: flat (second vertex provokes) and smooth ----------------------------------- */

static const GLenum line_modes[3] = { GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP };

static void line_set(int frame)
{
    glBegin(line_modes[frame]);
    for (int i = 0; i < 12; ++i) {
        double a = two_pi * (double)i / 12.0 + 0.17;
        double r = (i & 1) ? 55.0 : 30.0;
        pal(i);
        glVertex2f(64.3f + (float)(r * cos(a)), 63.6f + (float)(r * sin(a)));
    }
    glEnd();
}

static void draw_flat_lines(int frame, int w, int h)
{
    pixel_view(w, h);
    glShadeModel(GL_FLAT);
    line_set(frame);
}

static void draw_smooth_lines(int frame, int w, int h)
{
    pixel_view(w, h);
    line_set(frame);
}

/* ---- every primitive type, lit, flat -------------------------------------------------- */

static const GLenum all_types[10] = { GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                                      GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON };

/* a normal that differs per vertex, so every vertex has its own lit colour */
static void vnormal(int i)
{
    double a = 0.55 * (double)i, b = 0.9 + 0.35 * sin(1.7 * (double)i);
    glNormal3f((float)(sin(b) * cos(a)), (float)(sin(b) * sin(a)), (float)cos(b));
}

static void draw_flat_lit_types(int frame, int w, int h)
{
    GLenum t = all_types[frame];
    pixel_view(w, h);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    conf_light_pos(GL_LIGHT0, 0.3f, 0.4f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.85f, 0.6f, 0.3f, 1.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    glPointSize(5.0f);
    glBegin(t);
    if (t == GL_TRIANGLE_FAN || t == GL_POLYGON) {
        int n = t == GL_POLYGON ? 9 : 11;
        if (t == GL_TRIANGLE_FAN) { vnormal(0); glVertex2f(48.3f, 47.6f); }
        for (int i = 0; i < n; ++i) {
            double a = two_pi * (double)i / (t == GL_POLYGON ? 9.0 : 10.0) + 0.2;
            vnormal(i + 1);
            glVertex2f(48.3f + (float)(42.0 * cos(a)), 47.6f + (float)(41.0 * sin(a)));
        }
    } else if (t == GL_TRIANGLES || t == GL_QUADS) {
        int per = t == GL_TRIANGLES ? 3 : 4, k = 0;
        for (int cy = 0; cy < 3; ++cy)
            for (int cx = 0; cx < 3; ++cx) {
                float x0 = 4.4f + 30.5f * (float)cx, y0 = 3.7f + 30.2f * (float)cy;
                static const float tri[3][2] = { { 1.1f, 2.3f }, { 26.8f, 4.9f }, { 12.4f, 27.1f } };
                static const float quad[4][2] = { { 1.3f, 1.6f }, { 27.2f, 3.9f }, { 25.1f, 27.4f }, { 2.8f, 24.9f } };
                for (int v = 0; v < per; ++v, ++k) {
                    vnormal(k);
                    if (per == 3) glVertex2f(x0 + tri[v][0], y0 + tri[v][1]);
                    else glVertex2f(x0 + quad[v][0], y0 + quad[v][1]);
                }
            }
    } else { /* points, lines, strips: a zigzag */
        for (int i = 0; i < 12; ++i) {
            vnormal(i);
            glVertex2f(5.3f + 7.7f * (float)i, (i & 1) ? 14.2f + 2.1f * (float)(i % 3) : 82.7f - 3.3f * (float)(i % 4));
        }
    }
    glEnd();
    glPointSize(1.0f);
}

/* ---- GL_POLYGON: the first vertex provokes ------------------------------------------- */

static void polygon7(float cx, float cy, float r, int lit)
{
    glBegin(GL_POLYGON);
    for (int i = 0; i < 7; ++i) {
        double a = two_pi * (double)i / 7.0 + 0.4;
        if (lit) vnormal(i + 3);
        else pal(i + 1);
        glVertex2f(cx + (float)(r * cos(a)), cy + (float)(0.95 * r * sin(a)));
    }
    glEnd();
}

static void draw_polygon_first(int frame, int w, int h)
{
    pixel_view(w, h);
    glShadeModel(GL_FLAT);
    if (frame == 1 || frame == 3) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        conf_light_pos(GL_LIGHT0, -0.3f, 0.5f, 1.0f, 0.0f);
        conf_material_rgb(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.4f, 0.75f, 0.85f, 1.0f);
    }
    if (frame == 3) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    if (frame == 2) {
        polygon7(12.6f, 50.3f, 40.0f, 0);  /* crosses the left edge */
        polygon7(80.4f, 100.7f, 35.0f, 0); /* crosses the top edge */
    } else {
        polygon7(32.4f, 33.1f, 28.0f, frame != 0);
        polygon7(92.7f, 90.2f, 31.0f, frame != 0);
        polygon7(95.1f, 30.6f, 24.0f, frame != 0);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* ---- the same mesh through four paths ------------------------------------------------------- */

#define MESH_N 7 /* cells per side */
#define MESH_V ((MESH_N + 1) * (MESH_N + 1))
static float mesh_pos[MESH_V][3], mesh_nrm[MESH_V][3], mesh_col[MESH_V][4];
static GLushort mesh_tri_idx[MESH_N * MESH_N * 6];
static GLuint mesh_quad_idx[MESH_N * MESH_N * 4];
static int mesh_ready;

static void mesh_init(void)
{
    if (mesh_ready) return;
    for (int j = 0; j <= MESH_N; ++j)
        for (int i = 0; i <= MESH_N; ++i) {
            int k = j * (MESH_N + 1) + i;
            float u = -1.0f + 2.0f * (float)i / MESH_N, v = -1.0f + 2.0f * (float)j / MESH_N;
            float z = 0.25f * sinf(2.1f * u + 0.4f) * cosf(1.7f * v);
            mesh_pos[k][0] = u; mesh_pos[k][1] = v; mesh_pos[k][2] = z;
            float dzdu = 0.25f * 2.1f * cosf(2.1f * u + 0.4f) * cosf(1.7f * v);
            float dzdv = -0.25f * 1.7f * sinf(2.1f * u + 0.4f) * sinf(1.7f * v);
            float l = sqrtf(dzdu * dzdu + dzdv * dzdv + 1.0f);
            mesh_nrm[k][0] = -dzdu / l; mesh_nrm[k][1] = -dzdv / l; mesh_nrm[k][2] = 1.0f / l;
            /* affine in (u, v): both quad diagonals interpolate the same */
            mesh_col[k][0] = 0.5f + 0.4f * u; mesh_col[k][1] = 0.5f + 0.35f * v; mesh_col[k][2] = 0.6f - 0.2f * u - 0.15f * v;
            mesh_col[k][3] = 1.0f;
        }
    int t = 0, q = 0;
    for (int j = 0; j < MESH_N; ++j)
        for (int i = 0; i < MESH_N; ++i) {
            GLushort a = (GLushort)(j * (MESH_N + 1) + i), b = (GLushort)(a + 1), c = (GLushort)(a + MESH_N + 2), d = (GLushort)(a + MESH_N + 1);
            if ((i + j) & 1) {
                GLushort s[6] = { a, b, c, a, c, d };
                memcpy(&mesh_tri_idx[t], s, sizeof s);
            } else {
                GLushort s[6] = { a, b, d, b, c, d };
                memcpy(&mesh_tri_idx[t], s, sizeof s);
            }
            t += 6;
            mesh_quad_idx[q++] = a; mesh_quad_idx[q++] = b; mesh_quad_idx[q++] = c; mesh_quad_idx[q++] = d;
        }
    mesh_ready = 1;
}

static void mesh_view(int w, int h, int lit)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(40.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    if (lit) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        conf_light_pos(GL_LIGHT0, 0.4f, 0.8f, 1.0f, 0.0f);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
        conf_material_rgb(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
    }
    glTranslatef(0.0f, 0.0f, -3.6f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(12.0f, 0.0f, 0.0f, 1.0f);
}

static void mesh_vertex(int k)
{
    glColor4fv(mesh_col[k]);
    glNormal3fv(mesh_nrm[k]);
    glVertex3fv(mesh_pos[k]);
}

static void mesh_arrays_on(void)
{
    glVertexPointer(3, GL_FLOAT, 0, mesh_pos);
    glNormalPointer(GL_FLOAT, 0, mesh_nrm);
    glColorPointer(4, GL_FLOAT, 0, mesh_col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

/* path: 0 immediate, 1 glDrawArrays (of an expanded copy), 2 glDrawElements, 3 glArrayElement */
static void mesh_draw(int path, GLenum mode, const void *idx, GLenum idx_type, int count)
{
    static float ex_pos[MESH_N * MESH_N * 6][3], ex_nrm[MESH_N * MESH_N * 6][3], ex_col[MESH_N * MESH_N * 6][4];
    int at = 0;
    for (int i = 0; i < count; ++i) {
        int k = idx_type == GL_UNSIGNED_SHORT ? ((const GLushort *)idx)[i] : (int)((const GLuint *)idx)[i];
        if (path == 1) {
            memcpy(ex_pos[at], mesh_pos[k], sizeof ex_pos[0]);
            memcpy(ex_nrm[at], mesh_nrm[k], sizeof ex_nrm[0]);
            memcpy(ex_col[at], mesh_col[k], sizeof ex_col[0]);
            ++at;
        }
    }
    if (path == 0) {
        glBegin(mode);
        for (int i = 0; i < count; ++i)
            mesh_vertex(idx_type == GL_UNSIGNED_SHORT ? ((const GLushort *)idx)[i] : (int)((const GLuint *)idx)[i]);
        glEnd();
    } else if (path == 1) {
        glVertexPointer(3, GL_FLOAT, 0, ex_pos);
        glNormalPointer(GL_FLOAT, 0, ex_nrm);
        glColorPointer(4, GL_FLOAT, 0, ex_col);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(mode, 0, count);
    } else if (path == 2) {
        mesh_arrays_on();
        glDrawElements(mode, count, idx_type, idx);
    } else {
        mesh_arrays_on();
        glBegin(mode);
        for (int i = 0; i < count; ++i)
            glArrayElement(idx_type == GL_UNSIGNED_SHORT ? ((const GLushort *)idx)[i] : (int)((const GLuint *)idx)[i]);
        glEnd();
    }
    disable_arrays();
}

static void draw_paths_tris(int frame, int w, int h)
{
    mesh_init();
    mesh_view(w, h, 1);
    mesh_draw(frame, GL_TRIANGLES, mesh_tri_idx, GL_UNSIGNED_SHORT, MESH_N * MESH_N * 6);
}

static void draw_paths_flat(int frame, int w, int h)
{
    mesh_init();
    mesh_view(w, h, 1);
    glShadeModel(GL_FLAT);
    mesh_draw(frame, GL_TRIANGLES, mesh_tri_idx, GL_UNSIGNED_SHORT, MESH_N * MESH_N * 6);
}

static void draw_paths_quads(int frame, int w, int h)
{
    /* unlit, colours affine in position: the quad diagonal does not matter (beyond rounding) */
    mesh_init();
    mesh_view(w, h, 0);
    mesh_draw(frame, GL_QUADS, mesh_quad_idx, GL_UNSIGNED_INT, MESH_N * MESH_N * 4);
}

static void draw_paths_strips(int frame, int w, int h)
{
    static GLuint strip[MESH_N][2 * (MESH_N + 1)];
    static GLuint fan[MESH_N + 3];
    mesh_init();
    mesh_view(w, h, 1);
    for (int j = 0; j < MESH_N; j += 2) { /* every other row as a strip */
        for (int i = 0; i <= MESH_N; ++i) {
            strip[j][2 * i] = (GLuint)((j + 1) * (MESH_N + 1) + i);
            strip[j][2 * i + 1] = (GLuint)(j * (MESH_N + 1) + i);
        }
        mesh_draw(frame, GL_TRIANGLE_STRIP, strip[j], GL_UNSIGNED_INT, 2 * (MESH_N + 1));
    }
    /* a fan around an inner vertex of an odd row */
    int c = 3 * (MESH_N + 1) + 3;
    int ring[8] = { c - 1, c - 1 - (MESH_N + 1), c - (MESH_N + 1), c + 1 - (MESH_N + 1), c + 1, c + 1 + (MESH_N + 1),
                    c + (MESH_N + 1), c - 1 + (MESH_N + 1) };
    fan[0] = (GLuint)c;
    for (int i = 0; i < 8; ++i) fan[1 + i] = (GLuint)ring[i];
    fan[9] = (GLuint)ring[0];
    mesh_draw(frame, GL_TRIANGLE_FAN, fan, GL_UNSIGNED_INT, 10);
}

/* ---- glInterleavedArrays: every format --------------------------------------------------- */

typedef struct ia_fmt {
    GLenum fmt;
    int tc;    /* texcoord floats: 0, 2, 4 */
    int col;   /* 0, 3 (3 floats), 4 (4 floats), 5 (4 unsigned bytes) */
    int nrm;   /* 0 or 1 */
    int vtx;   /* 2, 3, 4 */
} ia_fmt;

static const ia_fmt ia_unlit[9] = {
    { GL_V2F, 0, 0, 0, 2 }, { GL_V3F, 0, 0, 0, 3 }, { GL_C4UB_V2F, 0, 5, 0, 2 }, { GL_C4UB_V3F, 0, 5, 0, 3 },
    { GL_C3F_V3F, 0, 3, 0, 3 }, { GL_T2F_V3F, 2, 0, 0, 3 }, { GL_T4F_V4F, 4, 0, 0, 4 },
    { GL_T2F_C4UB_V3F, 2, 5, 0, 3 }, { GL_T2F_C3F_V3F, 2, 3, 0, 3 },
};
static const ia_fmt ia_lit[5] = {
    { GL_N3F_V3F, 0, 0, 1, 3 }, { GL_C4F_N3F_V3F, 0, 4, 1, 3 }, { GL_T2F_N3F_V3F, 2, 0, 1, 3 },
    { GL_T2F_C4F_N3F_V3F, 2, 4, 1, 3 }, { GL_T4F_C4F_N3F_V4F, 4, 4, 1, 4 },
};

static size_t put_f(unsigned char *p, float f) { memcpy(p, &f, 4); return 4; }

/* packs the mesh's triangle list (expanded) into fmt's layout; returns the byte size */
static size_t ia_pack(const ia_fmt *f, unsigned char *buf)
{
    size_t o = 0;
    const int count = MESH_N * MESH_N * 6;
    for (int i = 0; i < count; ++i) {
        int k = mesh_tri_idx[i];
        const float *p = mesh_pos[k], *n = mesh_nrm[k], *c = mesh_col[k];
        /* homogeneous w that varies over the mesh (positions scaled to match) */
        float wv = f->vtx == 4 ? 1.0f + 0.5f * (p[0] + 1.0f) : 1.0f;
        for (int t = 0; t < f->tc; ++t) o += put_f(buf + o, 0.25f * (float)t + p[t & 1]);
        if (f->col == 5) {
            for (int ch = 0; ch < 4; ++ch) buf[o++] = (unsigned char)(c[ch] * 255.0f + 0.25f);
        } else {
            for (int ch = 0; ch < f->col; ++ch) o += put_f(buf + o, c[ch]);
        }
        if (f->nrm) for (int ch = 0; ch < 3; ++ch) o += put_f(buf + o, n[ch]);
        for (int ch = 0; ch < f->vtx; ++ch) {
            float v = ch < 3 ? p[ch] : 1.0f;
            if (f->vtx == 2 && ch == 1) v = p[1] + 0.6f * p[2]; /* 2D: fold z into y */
            o += put_f(buf + o, f->vtx == 4 ? (ch < 3 ? v * wv : wv) : v);
        }
    }
    return o;
}

static void draw_interleaved(const ia_fmt *f, int w, int h, int lit)
{
    static unsigned char buf[MESH_N * MESH_N * 6 * 64];
    mesh_init();
    mesh_view(w, h, lit);
    glColor4f(0.8f, 0.6f, 0.35f, 1.0f); /* used by the formats without colour */
    ia_pack(f, buf);
    glInterleavedArrays(f->fmt, 0, buf);
    glDrawArrays(GL_TRIANGLES, 0, MESH_N * MESH_N * 6);
    disable_arrays();
}

static void draw_ia_unlit(int frame, int w, int h) { draw_interleaved(&ia_unlit[frame], w, h, 0); }
static void draw_ia_lit(int frame, int w, int h) { draw_interleaved(&ia_lit[frame], w, h, 1); }

static void draw_ia_stride(int frame, int w, int h)
{
    /* GL_C3F_V3F / GL_N3F_V3F with a padded stride, drawn with glDrawElements and glArrayElement */
    typedef struct { float c[3]; float v[3]; float pad[2]; } cv;
    typedef struct { float n[3]; float v[3]; float pad; } nv;
    static cv a[MESH_V];
    static nv b[MESH_V];
    mesh_init();
    for (int k = 0; k < MESH_V; ++k) {
        memcpy(a[k].c, mesh_col[k], 12);
        memcpy(a[k].v, mesh_pos[k], 12);
        a[k].pad[0] = a[k].pad[1] = -99.0f;
        memcpy(b[k].n, mesh_nrm[k], 12);
        memcpy(b[k].v, mesh_pos[k], 12);
        b[k].pad = -99.0f;
    }
    mesh_view(w, h, frame >= 2);
    if (frame >= 2) glColor3f(0.35f, 0.6f, 0.85f);
    if (frame < 2) glInterleavedArrays(GL_C3F_V3F, (GLsizei)sizeof(cv), a);
    else glInterleavedArrays(GL_N3F_V3F, (GLsizei)sizeof(nv), b);
    if (frame & 1) {
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < MESH_N * MESH_N * 6; ++i) glArrayElement(mesh_tri_idx[i]);
        glEnd();
    } else {
        glDrawElements(GL_TRIANGLES, MESH_N * MESH_N * 6, GL_UNSIGNED_SHORT, mesh_tri_idx);
    }
    disable_arrays();
}

/* ---- vertex-array data types -------------------------------------------------------------- */

static void draw_array_types(int frame, int w, int h)
{
    /* a fan of 10 triangles in pixel space, each frame with other array types */
    enum { N = 12 };
    static GLshort vs[N][2];
    static GLint vi[N][3];
    static GLdouble vd[N][4];
    static GLfloat vf[N][3];
    static GLubyte cub[N][4];
    static GLfloat cf[N][3];
    static GLdouble cd[N][4];
    static GLushort cus[N][4];
    static GLbyte cb[N][3];
    static GLbyte nb[N][3];
    static GLshort ns[N][3];
    static GLdouble nd[N][3];
    for (int i = 0; i < N; ++i) {
        double a = i == 0 ? 0.0 : two_pi * (double)(i - 1) / 10.0 + 0.3;
        double r = i == 0 ? 0.0 : 50.0;
        double x = 64.0 + r * cos(a), y = 62.0 + r * sin(a);
        vs[i][0] = (GLshort)x; vs[i][1] = (GLshort)y;
        vi[i][0] = (GLint)x; vi[i][1] = (GLint)y; vi[i][2] = 0;
        vd[i][0] = 2.0 * (x + 0.3); vd[i][1] = 2.0 * (y - 0.2); vd[i][2] = 0.0; vd[i][3] = 2.0;
        vf[i][0] = (float)x + 0.37f; vf[i][1] = (float)y + 0.61f; vf[i][2] = 0.0f;
        cub[i][0] = (GLubyte)(40 + 17 * i); cub[i][1] = (GLubyte)(230 - 13 * i); cub[i][2] = (GLubyte)(90 + 11 * i); cub[i][3] = 255;
        cf[i][0] = (float)palette[i & 7][0]; cf[i][1] = palette[i & 7][1]; cf[i][2] = palette[i & 7][2];
        cd[i][0] = 0.1 + 0.07 * i; cd[i][1] = 0.9 - 0.05 * i; cd[i][2] = 0.5; cd[i][3] = 1.0;
        cus[i][0] = (GLushort)(65535 - 4000 * i); cus[i][1] = (GLushort)(3000 * i); cus[i][2] = 40000; cus[i][3] = 65535;
        cb[i][0] = (GLbyte)(127 - 9 * i); cb[i][1] = (GLbyte)(10 * i - 20); cb[i][2] = (GLbyte)(60); /* negative: clamped to 0 */
        double nx = 0.6 * cos(a + 1.0) * (i != 0), ny = 0.6 * sin(a + 1.0) * (i != 0), nz = sqrt(1.0 - nx * nx - ny * ny);
        nb[i][0] = (GLbyte)(nx * 127.0); nb[i][1] = (GLbyte)(ny * 127.0); nb[i][2] = (GLbyte)(nz * 127.0);
        ns[i][0] = (GLshort)(nx * 32767.0); ns[i][1] = (GLshort)(ny * 32767.0); ns[i][2] = (GLshort)(nz * 32767.0);
        nd[i][0] = nx; nd[i][1] = ny; nd[i][2] = nz;
    }
    pixel_view(w, h);
    switch (frame) {
    case 0: glVertexPointer(2, GL_SHORT, 0, vs); glColorPointer(4, GL_UNSIGNED_BYTE, 0, cub); break;
    case 1: glVertexPointer(3, GL_INT, 0, vi); glColorPointer(3, GL_FLOAT, 0, cf); break;
    case 2: glVertexPointer(4, GL_DOUBLE, 0, vd); glColorPointer(4, GL_DOUBLE, 0, cd); break;
    case 3: glVertexPointer(3, GL_FLOAT, 0, vf); glColorPointer(4, GL_UNSIGNED_SHORT, 0, cus); break;
    case 4: glVertexPointer(3, GL_FLOAT, 0, vf); glColorPointer(3, GL_BYTE, 0, cb); break;
    default: break;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    if (frame <= 4) {
        glEnableClientState(GL_COLOR_ARRAY);
    } else { /* lit: normals as bytes / shorts / doubles */
        glVertexPointer(3, GL_FLOAT, 0, vf);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        conf_light_pos(GL_LIGHT0, 0.2f, 0.3f, 1.0f, 0.0f);
        conf_material_rgb(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.55f, 0.35f, 1.0f);
        conf_material_rgb(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
        if (frame == 5) glNormalPointer(GL_BYTE, 0, nb);
        else if (frame == 6) glNormalPointer(GL_SHORT, 0, ns);
        else glNormalPointer(GL_DOUBLE, 0, nd);
        glEnableClientState(GL_NORMAL_ARRAY);
    }
    glDrawArrays(GL_TRIANGLE_FAN, 0, N);
    disable_arrays();
}

/* ---- immediate-mode data types --------------------------------------------------------------- */

static void draw_immediate_types(int frame, int w, int h)
{
    pixel_view(w, h);
    if (frame == 0) { /* vertex types; colour types */
        glBegin(GL_TRIANGLES);
        glColor3ub(250, 30, 20); glVertex2s(4, 6);
        glColor3us(2000, 60000, 9000); glVertex2i(60, 10);
        glColor3b(20, 40, 127); glVertex2d(30.25, 58.75);
        glColor4ub(200, 200, 20, 255); glVertex3s(66, 8, 0);
        glColor4us(65535, 0, 65535, 65535); glVertex3i(122, 14, 0);
        glColor4b(0, 127, 127, 127); glVertex3d(90.4, 60.6, 0.0);
        glColor3ui(0xffffffffu, 0x80000000u, 0x10000000u); glVertex4f(20.0f, 140.0f, 0.0f, 2.0f);  /* (10, 70) */
        glColor3i(0x10000000, 0x7fffffff, 0x40000000); glVertex4d(118.0, 136.0, 0.0, 2.0);        /* (59, 68) */
        glColor3s(32767, 8000, -4000); glVertex4i(120, 372, 0, 3);                                  /* (40, 124) */
        glColor3d(0.2, 0.4, 0.85); glVertex4s(140, 150, 0, 2);                                      /* (70, 75) */
        glColor4d(0.85, 0.85, 0.2, 1.0); glVertex2f(124.3f, 80.2f);
        glColor4i(0x7fffffff, 0, 0x3fffffff, 0x7fffffff); glVertex3f(104.6f, 122.4f, 0.0f);
        glEnd();
    } else { /* vector forms, normal types, lit */
        static const GLbyte nb[3] = { 30, 40, 110 };
        static const GLshort ns[3] = { -8000, 9000, 30000 };
        static const GLint ni[3] = { 0x20000000, -0x10000000, 0x70000000 };
        static const GLdouble nd[3] = { 0.3, 0.2, 0.93 };
        static const GLfloat v0[2] = { 6.5f, 8.5f }, v1[3] = { 120.25f, 12.75f, 0.0f };
        static const GLdouble v2[3] = { 64.125, 120.875, 0.0 };
        static const GLshort v3[2] = { 10, 120 };
        static const GLint v4[3] = { 118, 118, 0 };
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        conf_light_pos(GL_LIGHT0, 0.2f, 0.3f, 1.0f, 0.0f);
        conf_material_rgb(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.35f, 0.6f, 0.85f, 1.0f);
        conf_material_rgb(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
        glBegin(GL_TRIANGLE_FAN);
        glNormal3d(0.0, 0.0, 1.0); glVertex2d(64.2, 63.7);
        glNormal3bv(nb); glVertex2fv(v0);
        glNormal3sv(ns); glVertex3fv(v1);
        glNormal3iv(ni); glVertex3iv(v4);
        glNormal3dv(nd); glVertex3dv(v2);
        glNormal3b(-60, 20, 100); glVertex2sv(v3);
        glNormal3s(4000, -12000, 25000); glVertex2fv(v0);
        glEnd();
    }
}

/* ---- glRect -------------------------------------------------------------------------------- */

static void draw_rect(int frame, int w, int h)
{
    (void)frame;
    static const GLfloat fv0[2] = { 70.25f, 6.75f }, fv1[2] = { 122.5f, 30.5f };
    static const GLdouble dv0[2] = { 118.0, 60.0 }, dv1[2] = { 72.6, 36.4 }; /* reversed corners */
    static const GLint iv0[2] = { 6, 40 }, iv1[2] = { 40, 64 };
    static const GLshort sv0[2] = { 44, 40 }, sv1[2] = { 66, 70 };
    pixel_view(w, h);
    glColor3f(0.85f, 0.25f, 0.2f); glRectf(4.5f, 4.5f, 30.5f, 30.5f);    /* on pixel centres */
    glColor3f(0.2f, 0.8f, 0.3f); glRecti(34, 4, 64, 34);                  /* on pixel corners */
    glColor3f(0.25f, 0.35f, 0.85f); glRectfv(fv0, fv1);
    glColor3f(0.85f, 0.8f, 0.2f); glRectdv(dv0, dv1);
    glColor3f(0.8f, 0.3f, 0.8f); glRectiv(iv0, iv1);
    glColor3f(0.2f, 0.8f, 0.85f); glRectsv(sv0, sv1);
    glColor3f(0.95f, 0.6f, 0.1f); glRects(70, 66, 90, 68);                /* 2 px high */
    glColor3f(0.6f, 0.6f, 0.6f); glRectd(94.3, 66.2, 94.9, 122.8);        /* under a pixel wide */
    /* rectangles under a rotation and with depth, lit by nothing: plain colour */
    glPushMatrix();
    glTranslatef(40.0f, 98.0f, 0.0f);
    glRotatef(27.0f, 0.0f, 0.0f, 1.0f);
    glColor3f(0.85f, 0.55f, 0.35f); glRectf(-22.0f, -14.0f, 22.0f, 14.0f);
    glPopMatrix();
    glShadeModel(GL_FLAT);
    glColor3f(0.35f, 0.85f, 0.6f); glRectf(100.0f, 70.0f, 124.0f, 124.0f);
}

/* ---- degenerate primitives ----------------------------------------------------------------- */

static void draw_degenerate(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    glPointSize(3.0f);
    /* too few vertices: the incomplete tail is dropped */
    glColor3f(0.9f, 0.2f, 0.2f);
    glBegin(GL_TRIANGLES); glVertex2f(5.5f, 5.5f); glVertex2f(40.5f, 8.5f); glEnd();
    glBegin(GL_TRIANGLES); /* 1 triangle + 2 extra */
    glVertex2f(5.5f, 15.5f); glVertex2f(40.5f, 15.5f); glVertex2f(20.5f, 40.5f); glVertex2f(60.5f, 20.5f); glVertex2f(60.5f, 40.5f);
    glEnd();
    glColor3f(0.2f, 0.85f, 0.3f);
    glBegin(GL_QUADS); glVertex2f(70.5f, 5.5f); glVertex2f(120.5f, 5.5f); glVertex2f(120.5f, 30.5f); glEnd();
    glBegin(GL_QUADS); /* 1 quad + 3 extra */
    glVertex2f(70.5f, 35.5f); glVertex2f(100.5f, 35.5f); glVertex2f(100.5f, 55.5f); glVertex2f(70.5f, 55.5f);
    glVertex2f(105.5f, 35.5f); glVertex2f(122.5f, 35.5f); glVertex2f(122.5f, 55.5f);
    glEnd();
    glColor3f(0.25f, 0.35f, 0.9f);
    glBegin(GL_LINES); glVertex2f(5.5f, 60.5f); glVertex2f(60.5f, 64.5f); glVertex2f(5.5f, 70.5f); glEnd();
    glBegin(GL_LINE_STRIP); glVertex2f(5.5f, 80.5f); glEnd();
    glBegin(GL_LINE_LOOP); glVertex2f(30.5f, 80.5f); glEnd();
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(70.5f, 70.5f); glVertex2f(90.5f, 70.5f); glEnd();
    glBegin(GL_TRIANGLE_FAN); glVertex2f(100.5f, 70.5f); glVertex2f(120.5f, 70.5f); glEnd();
    glBegin(GL_QUAD_STRIP); glVertex2f(70.5f, 80.5f); glVertex2f(70.5f, 100.5f); glVertex2f(90.5f, 80.5f); glEnd();
    glBegin(GL_POLYGON); glVertex2f(100.5f, 80.5f); glVertex2f(120.5f, 100.5f); glEnd();
    glBegin(GL_POINTS); glEnd(); /* empty */
    /* repeated vertices: zero-area triangles cover nothing, zero-length lines nothing */
    glColor3f(0.9f, 0.9f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex2f(10.5f, 100.5f); glVertex2f(10.5f, 100.5f); glVertex2f(50.5f, 120.5f);
    glVertex2f(10.5f, 90.5f); glVertex2f(30.5f, 95.5f); glVertex2f(50.5f, 100.5f); /* collinear */
    glEnd();
    glBegin(GL_LINES); glVertex2f(60.5f, 110.5f); glVertex2f(60.5f, 110.5f); glEnd();
    glBegin(GL_POINTS); glVertex2f(64.5f, 120.5f); glVertex2f(64.5f, 120.5f); glEnd();
    glPointSize(1.0f);
}

/* ---- edge flags ------------------------------------------------------------------------------ */

static void draw_edge_flags(int frame, int w, int h)
{
    pixel_view(w, h);
    glPolygonMode(GL_FRONT_AND_BACK, frame == 1 ? GL_POINT : GL_LINE);
    glPointSize(3.0f);
    if (frame < 2) {
        /* a polygon with every other boundary edge hidden */
        glBegin(GL_POLYGON);
        for (int i = 0; i < 8; ++i) {
            double a = two_pi * (double)i / 8.0 + 0.2;
            glEdgeFlag((GLboolean)(i & 1 ? GL_FALSE : GL_TRUE));
            pal(i);
            glVertex2f(36.4f + (float)(30.0 * cos(a)), 36.2f + (float)(30.0 * sin(a)));
        }
        glEnd();
        /* triangles sharing hidden inner edges (a quad split in two, inner edge hidden) */
        glBegin(GL_TRIANGLES);
        glEdgeFlag(GL_TRUE); pal(1); glVertex2f(70.5f, 8.5f);
        glEdgeFlag(GL_TRUE); pal(2); glVertex2f(122.5f, 10.5f);
        glEdgeFlag(GL_FALSE); pal(3); glVertex2f(118.5f, 60.5f);
        glEdgeFlag(GL_TRUE); pal(4); glVertex2f(70.5f, 8.5f);
        glEdgeFlag(GL_TRUE); pal(5); glVertex2f(118.5f, 60.5f);
        glEdgeFlag(GL_FALSE); pal(6); glVertex2f(74.5f, 58.5f);
        glEnd();
        /* quads with the edge flag off on one vertex */
        glBegin(GL_QUADS);
        for (int q = 0; q < 3; ++q) {
            float x0 = 8.5f + 40.0f * (float)q;
            for (int k = 0; k < 4; ++k) {
                glEdgeFlag((GLboolean)(k == q ? GL_FALSE : GL_TRUE));
                pal(q + k);
                glVertex2f(x0 + (k == 1 || k == 2 ? 30.0f : 0.0f), 75.5f + (k >= 2 ? 40.0f : 0.0f));
            }
        }
        glEnd();
        glEdgeFlag(GL_TRUE);
    } else { /* edge flags from an array */
        static GLfloat v[10][2];
        static GLboolean e[10];
        for (int i = 0; i < 10; ++i) {
            double a = two_pi * (double)i / 10.0;
            v[i][0] = 64.0f + (float)(55.0 * cos(a)) + 0.3f;
            v[i][1] = 64.0f + (float)(50.0 * sin(a)) + 0.6f;
            e[i] = (GLboolean)((i % 3) != 0);
        }
        glColor3f(0.9f, 0.8f, 0.3f);
        glVertexPointer(2, GL_FLOAT, 0, v);
        glEdgeFlagPointer(0, e);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
        glDrawArrays(GL_POLYGON, 0, 10);
        disable_arrays();
        glEdgeFlag(GL_TRUE);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

/* ---- many small batches with state changes between and inside them -------------------------- */

static void draw_batches(int frame, int w, int h)
{
    (void)frame;
    conf_begin(w, h);
    conf_clear_default();
    conf_ortho_pixels(w, h);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.3f, 0.5f, 1.0f, 0.0f);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
            int k = j * 8 + i;
            float x = 3.3f + 15.6f * (float)i, y = 2.7f + 15.8f * (float)j;
            if (k % 5 == 0) glShadeModel((k / 5) & 1 ? GL_FLAT : GL_SMOOTH);
            if (k % 7 == 0) {
                float d[4] = { palette[k & 7][0], palette[k & 7][1], palette[k & 7][2], 1.0f };
                glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
            }
            if (k % 3 == 0) glNormal3f(0.0f, 0.0f, 1.0f);
            GLenum t = (k & 1) ? GL_TRIANGLES : GL_QUADS;
            glBegin(t);
            glNormal3f(0.3f, 0.1f, 0.95f);
            glVertex2f(x, y);
            if (k % 4 == 1) { /* material change inside begin/end */
                float d[4] = { 0.2f, 0.4f, 0.85f, 1.0f };
                glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
            }
            glNormal3f(-0.2f, 0.35f, 0.9f);
            glVertex2f(x + 13.1f, y + 0.4f);
            glNormal3f(0.1f, -0.4f, 0.9f);
            glVertex2f(x + 12.6f, y + 13.2f);
            if (t == GL_QUADS) glVertex2f(x + 0.7f, y + 12.9f);
            glEnd();
            if (k % 6 == 0) glDisable(GL_LIGHTING);
            if (k % 6 == 3) glEnable(GL_LIGHTING);
            glColor3f(palette[(k + 3) & 7][0], palette[(k + 3) & 7][1], palette[(k + 3) & 7][2]);
        }
}

const conf_scene conf_scenes_primitives[] = {
    { .name = "prim_flat_lines", .width = 128, .height = 128, .frames = 3, .draw = draw_flat_lines,
      .desc = "GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP flat: each segment takes its second vertex's colour" },
    { .name = "prim_smooth_lines", .width = 128, .height = 128, .frames = 3, .draw = draw_smooth_lines,
      .desc = "GL_LINES / GL_LINE_STRIP / GL_LINE_LOOP with smooth colour interpolation" },
    { .name = "prim_flat_lit_types", .width = 96, .height = 96, .frames = 10, .draw = draw_flat_lit_types,
      .desc = "lit GL_FLAT, a different normal per vertex, for POINTS, LINES, LINE_STRIP, LINE_LOOP, TRIANGLES, "
              "TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON" },
    { .name = "prim_polygon_first", .width = 128, .height = 128, .frames = 4, .draw = draw_polygon_first,
      .desc = "GL_POLYGON flat, first vertex provokes: unlit / lit / clipped by the window edges / GL_LINE mode" },
    { .name = "prim_paths_tris", .width = 128, .height = 128, .frames = 4, .draw = draw_paths_tris,
      .desc = "lit smooth GL_TRIANGLES mesh: immediate / glDrawArrays / glDrawElements / glArrayElement" },
    { .name = "prim_paths_flat", .width = 128, .height = 128, .frames = 4, .draw = draw_paths_flat,
      .desc = "the same mesh, GL_FLAT: immediate / glDrawArrays / glDrawElements / glArrayElement" },
    { .name = "prim_paths_quads", .width = 128, .height = 128, .frames = 4, .draw = draw_paths_quads,
      .desc = "GL_QUADS mesh, affine colours: immediate / glDrawArrays / glDrawElements / glArrayElement" },
    { .name = "prim_paths_strips", .width = 128, .height = 128, .frames = 4, .draw = draw_paths_strips,
      .desc = "GL_TRIANGLE_STRIP rows and a GL_TRIANGLE_FAN: immediate / glDrawArrays / glDrawElements / glArrayElement" },
    { .name = "prim_interleaved_unlit", .width = 96, .height = 96, .frames = 9, .draw = draw_ia_unlit,
      .desc = "glInterleavedArrays V2F, V3F, C4UB_V2F, C4UB_V3F, C3F_V3F, T2F_V3F, T4F_V4F (w from 1 to 2), "
              "T2F_C4UB_V3F, T2F_C3F_V3F" },
    { .name = "prim_interleaved_lit", .width = 96, .height = 96, .frames = 5, .draw = draw_ia_lit,
      .desc = "glInterleavedArrays N3F_V3F, C4F_N3F_V3F, T2F_N3F_V3F, T2F_C4F_N3F_V3F, T4F_C4F_N3F_V4F, lit, colour material" },
    { .name = "prim_interleaved_stride", .width = 96, .height = 96, .frames = 4, .draw = draw_ia_stride,
      .desc = "glInterleavedArrays with a padded stride: C3F_V3F / N3F_V3F through glDrawElements and glArrayElement" },
    { .name = "prim_array_types", .width = 128, .height = 128, .frames = 8, .draw = draw_array_types,
      .desc = "vertex arrays: short2+ubyte4, int3+float3, double4 (w=2)+double4, float3+ushort4, float3+byte3 colours; "
              "byte / short / double normals (lit)" },
    { .name = "prim_immediate_types", .width = 128, .height = 128, .frames = 2, .draw = draw_immediate_types,
      .desc = "glVertex2/3/4 s/i/f/d (w != 1), glColor3/4 b/ub/s/us/i/ui/d; vector forms and glNormal3 b/s/i/d, lit" },
    { .name = "prim_rect", .width = 128, .height = 128, .draw = draw_rect,
      .desc = "glRect f/d/i/s and the v forms, reversed corners, thin rectangles, a rotated rectangle, flat" },
    { .name = "prim_degenerate", .width = 128, .height = 128, .draw = draw_degenerate,
      .desc = "too few vertices for every primitive type, an empty glBegin/glEnd, repeated and collinear vertices" },
    { .name = "prim_edge_flags", .width = 128, .height = 128, .frames = 3, .draw = draw_edge_flags,
      .desc = "glEdgeFlag on a polygon, triangles and quads in GL_LINE (frame 0) and GL_POINT (1); glEdgeFlagPointer (2)" },
    { .name = "prim_batches", .width = 128, .height = 128, .draw = draw_batches,
      .desc = "64 small glBegin/glEnd blocks with shade model, material (also inside glBegin), lighting and colour changes" },
    CONF_END
};
