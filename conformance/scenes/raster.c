/* Rasterisation rules: vertices on the pixel-centre lattice and on pixel corners,
 * the 8-triangle fill-convention probe, a sliver fan around a non-integer point,
 * meshes with shared edges, tiny triangles and large coordinates (additive
 * blending, so a pixel drawn twice or missed shows), polygon modes with culling
 * and edge flags, polygon offset for fill / line / point, face culling, and
 * sub-pixel rectangle placement. */
#include "common.h"

#include <math.h>

static const double two_pi = 6.28318530717958647692;

static void pixel_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    conf_ortho_pixels(w, h);
}

/* additive blending: every fragment adds (r, g, b); a double hit shows as a brighter pixel */
static void additive(void)
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
}

static void blend_off(void)
{
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
}

/* deterministic pseudo-random numbers (no libc rand: the same on every side) */
static unsigned rng_state;
static void rng_seed(unsigned s) { rng_state = s * 2654435761u + 12345u; }
static float rng(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return (float)(rng_state >> 8) / 16777216.0f;
}

/* ---- lattice ------------------------------------------------------------------------------ */

static void draw_lattice(int frame, int w, int h)
{
    /* frame 0: vertices on pixel centres (k + 0.5); frame 1: on pixel corners (integers);
     * frame 2: on the half lattice in both (k/2). Triangles share edges in every direction. */
    const float off = frame == 0 ? 0.5f : 0.0f, step = frame == 2 ? 0.5f : 1.0f;
    pixel_view(w, h);
    additive();
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) {
            float x0 = 2.0f + 10.0f * (float)i + off, y0 = 2.0f + 10.0f * (float)j + off;
            float s = (float)(3 + (i + j) % 5) * step + 4.0f;
            glColor3f(0.25f + 0.1f * (float)(i % 3), 0.25f + 0.1f * (float)(j % 3), 0.4f);
            glBegin(GL_TRIANGLES);
            /* a square split along one diagonal, then a fan of 4 around its centre */
            if ((i + j) & 1) {
                glVertex2f(x0, y0); glVertex2f(x0 + s, y0); glVertex2f(x0 + s, y0 + s);
                glVertex2f(x0, y0); glVertex2f(x0 + s, y0 + s); glVertex2f(x0, y0 + s);
            } else {
                float cx = x0 + floorf(s * 0.5f / step) * step, cy = y0 + floorf(s * 0.5f / step) * step;
                glVertex2f(x0, y0); glVertex2f(x0 + s, y0); glVertex2f(cx, cy);
                glVertex2f(x0 + s, y0); glVertex2f(x0 + s, y0 + s); glVertex2f(cx, cy);
                glVertex2f(x0 + s, y0 + s); glVertex2f(x0, y0 + s); glVertex2f(cx, cy);
                glVertex2f(x0, y0 + s); glVertex2f(x0, y0); glVertex2f(cx, cy);
            }
            glEnd();
        }
    blend_off();
}

/* ---- the 8 triangles around a pixel centre (piglit triangle-rasterization's convention probe) ---- */

static void draw_eight_tris(int frame, int w, int h)
{
    /* 8 triangles meeting at a point; in frame 0 the point is a pixel centre, in the others it
     * moves by 1/256, 1/512 (below the subpixel grid) and 1/3 of a pixel */
    static const float d[4] = { 0.0f, 1.0f / 256.0f, 1.0f / 512.0f, 1.0f / 3.0f };
    pixel_view(w, h);
    additive();
    for (int k = 0; k < 16; ++k) {
        float cx = 4.5f + 8.0f * (float)(k % 4) + d[frame], cy = 4.5f + 8.0f * (float)(k / 4) + d[frame] * 0.75f;
        float r = 3.0f + (float)(k % 3);
        glBegin(GL_TRIANGLES);
        for (int t = 0; t < 8; ++t) {
            double a0 = two_pi * t / 8.0, a1 = two_pi * (t + 1) / 8.0;
            glColor3f(0.15f + 0.1f * (float)(t & 3), 0.3f, 0.15f + 0.1f * (float)(t >> 1));
            glVertex2f(cx, cy);
            glVertex2f(cx + (float)(r * cos(a0)), cy + (float)(r * sin(a0)));
            glVertex2f(cx + (float)(r * cos(a1)), cy + (float)(r * sin(a1)));
        }
        glEnd();
    }
    blend_off();
}

/* ---- sliver fan ---------------------------------------------------------------------------- */

static void draw_sliver_fan(int frame, int w, int h)
{
    /* 997 slivers around (31.37, 29.81) (frame 0) and around a pixel centre (frame 1) */
    const float cx = frame == 0 ? 31.37f : 32.5f, cy = frame == 0 ? 29.81f : 32.5f;
    pixel_view(w, h);
    additive();
    glColor3f(0.35f, 0.35f, 0.35f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    for (int i = 0; i <= 997; ++i) {
        double a = two_pi * (double)(i % 997) / 997.0;
        double r = 29.0 + 2.5 * sin(7.0 * a);
        glVertex2f(cx + (float)(r * cos(a)), cy + (float)(r * sin(a)));
    }
    glEnd();
    /* and as independent triangles with varying colour (vertex order reversed every other one) */
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 200; ++i) {
        double a0 = two_pi * (double)i / 200.0, a1 = two_pi * (double)(i + 1) / 200.0;
        glColor3f(0.3f, 0.0f, 0.3f);
        float x0 = 96.3f, y0 = 31.7f;
        float x1 = x0 + (float)(28.0 * cos(a0)), y1 = y0 + (float)(28.0 * sin(a0));
        float x2 = x0 + (float)(28.0 * cos(a1)), y2 = y0 + (float)(28.0 * sin(a1));
        glVertex2f(x0, y0);
        if (i & 1) { glVertex2f(x2, y2); glVertex2f(x1, y1); }
        else { glVertex2f(x1, y1); glVertex2f(x2, y2); }
    }
    glEnd();
    blend_off();
}

/* ---- shared edges: a perturbed grid ----------------------------------------------------------- */

static void draw_shared_edges(int frame, int w, int h)
{
    enum { N = 12 };
    float gx[N + 1][N + 1], gy[N + 1][N + 1];
    rng_seed(7u + (unsigned)frame);
    for (int j = 0; j <= N; ++j)
        for (int i = 0; i <= N; ++i) {
            float jx = (i == 0 || i == N) ? 0.0f : (rng() - 0.5f) * 6.0f;
            float jy = (j == 0 || j == N) ? 0.0f : (rng() - 0.5f) * 6.0f;
            if (frame == 1) { jx = roundf(jx * 2.0f) * 0.5f; jy = roundf(jy * 2.0f) * 0.5f; } /* half-pixel lattice */
            gx[j][i] = 3.3f + 10.0f * (float)i + jx;
            gy[j][i] = 2.9f + 10.0f * (float)j + jy;
        }
    pixel_view(w, h);
    additive();
    glColor3f(0.3f, 0.3f, 0.3f);
    for (int j = 0; j < N; ++j) {
        if (frame == 2) { /* strips */
            glBegin(GL_TRIANGLE_STRIP);
            for (int i = 0; i <= N; ++i) {
                glVertex2f(gx[j + 1][i], gy[j + 1][i]);
                glVertex2f(gx[j][i], gy[j][i]);
            }
            glEnd();
            continue;
        }
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < N; ++i) {
            int flip = (i * 7 + j * 3) % 2;
            if (flip) {
                glVertex2f(gx[j][i], gy[j][i]); glVertex2f(gx[j][i + 1], gy[j][i + 1]); glVertex2f(gx[j + 1][i + 1], gy[j + 1][i + 1]);
                glVertex2f(gx[j][i], gy[j][i]); glVertex2f(gx[j + 1][i + 1], gy[j + 1][i + 1]); glVertex2f(gx[j + 1][i], gy[j + 1][i]);
            } else {
                glVertex2f(gx[j][i], gy[j][i]); glVertex2f(gx[j][i + 1], gy[j][i + 1]); glVertex2f(gx[j + 1][i], gy[j + 1][i]);
                glVertex2f(gx[j][i + 1], gy[j][i + 1]); glVertex2f(gx[j + 1][i + 1], gy[j + 1][i + 1]); glVertex2f(gx[j + 1][i], gy[j + 1][i]);
            }
        }
        glEnd();
    }
    blend_off();
}

/* ---- tiny triangles -------------------------------------------------------------------------- */

static void draw_tiny(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    additive();
    rng_seed(99u);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 600; ++i) {
        float x = 2.0f + 60.0f * rng(), y = 2.0f + 60.0f * rng();
        float s = 0.2f + 1.6f * rng();
        glColor3f(0.2f + 0.3f * rng(), 0.2f + 0.3f * rng(), 0.3f);
        glVertex2f(x, y);
        glVertex2f(x + s * (rng() - 0.2f), y + s * (rng() - 0.5f));
        glVertex2f(x + s * (rng() - 0.5f), y + s * (rng() + 0.1f));
    }
    glEnd();
    blend_off();
}

/* ---- large coordinates (kept at or below 1e6, spec-and-hard-cases.md §4.1 item 5) -------------- */

static void draw_large(int frame, int w, int h)
{
    static const float ext[3] = { 1.0e4f, 1.0e5f, 1.0e6f };
    const float E = ext[frame];
    pixel_view(w, h);
    additive();
    /* two huge triangles sharing an edge that crosses the window: no gap, no double hit */
    glBegin(GL_TRIANGLES);
    glColor3f(0.4f, 0.1f, 0.1f);
    glVertex2f(-E, -E * 0.7f); glVertex2f(E, E * 0.9f + 20.0f); glVertex2f(-E * 0.8f, E);
    glColor3f(0.1f, 0.1f, 0.4f);
    glVertex2f(-E, -E * 0.7f); glVertex2f(E * 0.9f, -E); glVertex2f(E, E * 0.9f + 20.0f);
    glEnd();
    /* a smooth wedge with one far vertex */
    glBegin(GL_TRIANGLES);
    glColor3f(0.5f, 0.5f, 0.0f); glVertex2f(8.5f, 40.25f);
    glColor3f(0.0f, 0.5f, 0.5f); glVertex2f(E, 44.0f);
    glColor3f(0.5f, 0.0f, 0.5f); glVertex2f(8.5f, 52.75f);
    glEnd();
    blend_off();
}

/* ---- polygon modes --------------------------------------------------------------------------- */

static void ring_of_quads(float cx, float cy)
{
    /* 8 quads around a centre; every other one wound clockwise, so front and back alternate */
    for (int i = 0; i < 8; ++i) {
        double a0 = two_pi * i / 8.0 + 0.1, a1 = two_pi * (i + 1) / 8.0 + 0.1;
        float p[4][2] = {
            { cx + (float)(10.0 * cos(a0)), cy + (float)(10.0 * sin(a0)) },
            { cx + (float)(28.0 * cos(a0)), cy + (float)(28.0 * sin(a0)) },
            { cx + (float)(28.0 * cos(a1)), cy + (float)(28.0 * sin(a1)) },
            { cx + (float)(10.0 * cos(a1)), cy + (float)(10.0 * sin(a1)) },
        };
        glBegin(GL_QUADS);
        for (int k = 0; k < 4; ++k) {
            int v = (i & 1) ? k : 3 - k;
            /* colour affine in position: both quad diagonals interpolate alike (the diagonal rule is
             * pinned down by the hard_quad_* scenes) */
            glColor3f(0.3f + 0.08f * (float)i, 0.85f - 0.08f * (float)i, 0.4f + 0.006f * (p[v][0] - cx) + 0.004f * (p[v][1] - cy));
            glVertex2f(p[v][0], p[v][1]);
        }
        glEnd();
    }
}

static void draw_polygon_mode(int frame, int w, int h)
{
    static const GLenum modes[6][2] = {
        { GL_LINE, GL_FILL }, { GL_FILL, GL_LINE }, { GL_POINT, GL_LINE },
        { GL_LINE, GL_POINT }, { GL_LINE, GL_LINE }, { GL_POINT, GL_POINT },
    };
    pixel_view(w, h);
    glPointSize(frame == 5 ? 3.0f : 2.0f);
    glPolygonMode(GL_FRONT, modes[frame][0]);
    glPolygonMode(GL_BACK, modes[frame][1]);
    ring_of_quads(32.3f, 32.6f);
    /* the same with culling: back faces culled (left), front faces culled (right) */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    ring_of_quads(96.4f, 32.2f);
    glCullFace(GL_FRONT);
    ring_of_quads(64.2f, 92.7f);
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

static void draw_polygon_mode_lit(int frame, int w, int h)
{
    /* a lit two-sided open sphere in GL_LINE (frame 0) / GL_POINT (frame 1), flat shading */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    conf_light_pos(GL_LIGHT0, 0.4f, 0.6f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.3f, 0.7f, 0.85f, 1.0f);
    conf_material_rgb(GL_BACK, GL_DIFFUSE, 0.85f, 0.55f, 0.25f, 1.0f);
    glPolygonMode(GL_FRONT, frame == 0 ? GL_LINE : GL_POINT);
    glPolygonMode(GL_BACK, frame == 0 ? GL_POINT : GL_LINE);
    glPointSize(2.0f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    conf_sphere_open(2, 0.5f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

/* ---- polygon offset -------------------------------------------------------------------------- */

static void offset_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(40.0, (double)w / (double)h, 1.0, 12.0);
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
}

static void quad_plane(float s, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(-s, -s, z); glVertex3f(s, -s, z); glVertex3f(s, s, z); glVertex3f(-s, s, z);
    glEnd();
}

static void draw_offset_fill(int frame, int w, int h)
{
    /* a decal coplanar with a base plane: without offset it z-fights, with offset it wins/loses */
    static const float fu[5][2] = { { 0.0f, 0.0f }, { -1.0f, -1.0f }, { 0.0f, -4.0f }, { -2.0f, 0.0f }, { 1.0f, 1.0f } };
    offset_view(w, h);
    glColor3f(0.35f, 0.4f, 0.85f);
    quad_plane(1.6f, 0.0f);
    glColor3f(0.85f, 0.6f, 0.2f); /* no exact .5 tie (those are pinned down by hard_ties) */
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(fu[frame][0], fu[frame][1]);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1.2f, -1.0f, 0.0f); glVertex3f(1.3f, -0.7f, 0.0f); glVertex3f(0.1f, 1.35f, 0.0f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, 0.0f);
}

static void draw_offset_line(int frame, int w, int h)
{
    /* hidden-line style: a filled lit sphere pushed back with offset fill, its wire frame on top,
     * or the wire frame pulled forward with offset line */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.3f, 0.5f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.6f, 0.6f, 0.65f, 1.0f);
    if (frame == 0) { glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(1.0f, 1.0f); }
    conf_sphere(2);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glColor3f(0.12f, 0.15f, 0.12f); /* no exact .5 tie */
    glPolygonMode(GL_FRONT_AND_BACK, frame == 2 ? GL_POINT : GL_LINE);
    glPointSize(2.0f);
    if (frame == 1) { glEnable(GL_POLYGON_OFFSET_LINE); glPolygonOffset(-1.0f, -1.0f); }
    if (frame == 2) { glEnable(GL_POLYGON_OFFSET_POINT); glPolygonOffset(-1.0f, -2.0f); }
    conf_sphere(2);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(0.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

/* ---- culling ------------------------------------------------------------------------------------ */

static void draw_cull(int frame, int w, int h)
{
    static const GLenum cull[3] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };
    pixel_view(w, h);
    glEnable(GL_CULL_FACE);
    glCullFace(cull[frame % 3]);
    glFrontFace(frame < 3 ? GL_CCW : GL_CW);
    /* CCW and CW triangles, a strip (alternating internal order), a fan and a polygon */
    glBegin(GL_TRIANGLES);
    glColor3f(0.85f, 0.3f, 0.25f); glVertex2f(4.5f, 4.5f); glVertex2f(40.5f, 6.5f); glVertex2f(20.5f, 40.5f);  /* CCW */
    glColor3f(0.25f, 0.85f, 0.3f); glVertex2f(46.5f, 4.5f); glVertex2f(64.5f, 40.5f); glVertex2f(86.5f, 6.5f); /* CW */
    glEnd();
    glColor3f(0.3f, 0.4f, 0.9f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; ++i) glVertex2f(4.5f + 11.0f * (float)i, (i & 1) ? 48.5f : 70.5f);
    glEnd();
    glColor3f(0.85f, 0.8f, 0.3f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(104.5f, 24.5f);
    for (int i = 0; i <= 6; ++i) {
        double a = two_pi * (double)i / 6.0 * ((i & 1) ? 1.0 : 1.0);
        glVertex2f(104.5f + (float)(20.0 * cos(a)), 24.5f + (float)(20.0 * sin(a)));
    }
    glEnd();
    glColor3f(0.8f, 0.35f, 0.8f);
    glBegin(GL_POLYGON); /* clockwise */
    for (int i = 0; i < 6; ++i) {
        double a = -two_pi * (double)i / 6.0;
        glVertex2f(40.5f + (float)(22.0 * cos(a)), 100.5f + (float)(22.0 * sin(a)));
    }
    glEnd();
    glColor3f(0.3f, 0.8f, 0.85f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 4; ++i) { glVertex2f(76.5f + 14.0f * (float)i, 80.5f); glVertex2f(76.5f + 14.0f * (float)i, 120.5f); }
    glEnd();
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
}

static void draw_cull_lit(int frame, int w, int h)
{
    /* a lit open sphere, two-sided, with glFrontFace(GL_CW): culling and back colours follow the
     * winding rule together */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    conf_light_pos(GL_LIGHT0, 0.4f, 0.6f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.3f, 0.7f, 0.85f, 1.0f);
    conf_material_rgb(GL_BACK, GL_DIFFUSE, 0.85f, 0.55f, 0.25f, 1.0f);
    glFrontFace(GL_CW);
    if (frame >= 1) {
        glEnable(GL_CULL_FACE);
        glCullFace(frame == 1 ? GL_BACK : GL_FRONT);
    }
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    conf_sphere_open(3, 0.4f);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
}

/* ---- sub-pixel placement (piglit fragment-center style) -------------------------------------- */

static void draw_fragment_center(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) {
            float ox = 0.2f * (float)i, oy = 0.2f * (float)j;
            float x = 2.0f + 10.0f * (float)i + ox, y = 2.0f + 10.0f * (float)j + oy;
            glColor3f(0.3f + 0.1f * (float)i, 0.3f + 0.1f * (float)j, 0.6f);
            glBegin(GL_QUADS);
            glVertex2f(x, y); glVertex2f(x + 7.0f, y); glVertex2f(x + 7.0f, y + 7.0f); glVertex2f(x, y + 7.0f);
            glEnd();
        }
}

/* ---- integer translation invariance ----------------------------------------------------------- */

static void draw_translate(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    for (int k = 0; k < 9; ++k) {
        float tx = (float)(k % 3) * 41.0f + (float)(k / 3) * 1.0f, ty = (float)(k / 3) * 42.0f;
        glPushMatrix();
        glTranslatef(tx, ty, 0.0f);
        glBegin(GL_TRIANGLES);
        glColor3f(0.85f, 0.25f, 0.2f); glVertex2f(2.37f, 3.11f);
        glColor3f(0.2f, 0.85f, 0.3f); glVertex2f(37.81f, 9.46f);
        glColor3f(0.2f, 0.3f, 0.85f); glVertex2f(14.02f, 38.93f);
        glEnd();
        glPopMatrix();
    }
}

const conf_scene conf_scenes_raster[] = {
    { .name = "rast_lattice", .width = 64, .height = 64, .frames = 3, .draw = draw_lattice,
      .desc = "triangles with every vertex on pixel centres / pixel corners / the half-pixel lattice; additive blend" },
    { .name = "rast_eight_tris", .width = 36, .height = 36, .frames = 4, .draw = draw_eight_tris,
      .desc = "8 triangles meeting at a pixel centre, moved by 0 / 1/256 / 1/512 / 1/3 px (fill convention); additive" },
    { .name = "rast_sliver_fan", .width = 128, .height = 64, .frames = 2, .draw = draw_sliver_fan,
      .desc = "fan of 997 slivers around (31.37, 29.81) / a pixel centre, and 200 independent slivers; additive" },
    { .name = "rast_shared_edges", .width = 128, .height = 128, .frames = 3, .draw = draw_shared_edges,
      .desc = "perturbed 12x12 grid mesh: random / half-pixel vertices / strips; additive (double hits show)" },
    { .name = "rast_tiny", .width = 64, .height = 64, .draw = draw_tiny,
      .desc = "600 sub-pixel triangles, additive" },
    { .name = "rast_large_coords", .width = 64, .height = 64, .frames = 3, .draw = draw_large,
      .desc = "two triangles sharing an edge, extents 1e4 / 1e5 / 1e6 window units, and a wedge to x = 1e4..1e6; additive" },
    { .name = "rast_polygon_mode", .width = 128, .height = 128, .frames = 6, .draw = draw_polygon_mode,
      .desc = "front/back polygon mode LINE/FILL, FILL/LINE, POINT/LINE, LINE/POINT, LINE/LINE, POINT/POINT; no cull, cull back, cull front" },
    { .name = "rast_polygon_mode_lit", .width = 128, .height = 128, .frames = 2, .draw = draw_polygon_mode_lit,
      .desc = "lit two-sided open sphere, flat: front LINE back POINT / front POINT back LINE" },
    { .name = "rast_offset_fill", .width = 96, .height = 96, .frames = 5, .draw = draw_offset_fill,
      .desc = "coplanar decal: polygon offset fill (0,0) / (-1,-1) / (0,-4) / (-2,0) / (1,1)" },
    { .name = "rast_offset_line", .width = 128, .height = 128, .frames = 3, .draw = draw_offset_line,
      .desc = "hidden-line sphere: offset fill (1,1) under the wire frame / offset line (-1,-1) / offset point (-1,-2)" },
    { .name = "rast_cull", .width = 128, .height = 128, .frames = 6, .draw = draw_cull,
      .desc = "glCullFace FRONT / BACK / FRONT_AND_BACK with glFrontFace CCW (frames 0-2) and CW (3-5)" },
    { .name = "rast_cull_lit", .width = 96, .height = 96, .frames = 3, .draw = draw_cull_lit,
      .desc = "two-sided lit open sphere with glFrontFace(GL_CW): no culling / cull back / cull front" },
    { .name = "rast_fragment_center", .width = 64, .height = 64, .draw = draw_fragment_center,
      .desc = "36 7x7 squares moved by 0..1 px in steps of 0.2 (sampling at pixel centres)" },
    { .name = "rast_translate", .width = 128, .height = 128, .draw = draw_translate,
      .desc = "one smooth triangle translated by integers: identical fragments and colours" },
    CONF_END
};
