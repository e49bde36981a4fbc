/* The hard-case suite (issue 6): numerically hard input, each case rendered by llvmpipe and by
 * fixedgl in its default, spec and exact modes. Default mode is compared with llvmpipe bit for
 * bit like every scene; the probes (conf_probe, spec_eq.h) check all three modes, and llvmpipe,
 * against what the GL spec says at chosen pixels:
 *  - CONF_PROBE_SPEC  the spec defines the value: the equations of spec_eq.c (lighting, in
 *                     double) or the colour of a primitive that the spec says covers / does not
 *                     cover the pixel (coverage decided here in double, away from every edge);
 *  - CONF_PROBE_RANGE the spec leaves it undefined (NaN/Inf input, a singular normal matrix,
 *                     h = 0, coordinates beyond the spec's 2^32 range): an envelope (all values
 *                     the equations give for any value of the undefined term) or "anything";
 *  - CONF_PROBE_COUNT coverage counted by additive blending: every pixel hit at most once, the
 *                     inside of the mesh exactly once (the 100 000-triangle fan, a random mesh);
 *  - CONF_PROBE_DEPTH window depth inside the spec's value widened by its precision.
 * Probes that are lit points (GL_POINTS, size 5) carry one vertex colour unchanged; the
 * modelview is the identity and glOrtho maps eye (x, y) to window (x, y), so a point at
 * (x + 0.5, y + 0.5) lands on pixel (x, y). The scene's GL state and the equations' inputs come
 * from the same conf_sl struct. */
#include "common.h"
#include "spec_eq.h"

#include <math.h>
#include <string.h>

#define NPROBE 256

static void set4(float d[4], float a, float b, float c, float e) { d[0] = a; d[1] = b; d[2] = c; d[3] = e; }

/* pixel-mapped ortho over the buffer, depth -100..100, modelview identity */
static void pixel_ortho(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void begin_points(int w, int h)
{
    conf_begin(w, h);
    conf_clear8(20, 20, 30, 0);
    pixel_ortho(w, h);
    glPointSize(5.0f);
}

/* one lit point at pixel (x, y) */
static void lit_point(int x, int y, const float n[3])
{
    glBegin(GL_POINTS);
    glNormal3fv(n);
    glVertex3f((float)x + 0.5f, (float)y + 0.5f, 0.0f);
    glEnd();
}

/* the spec colour of a point at pixel (x, y) with normal n (taken as given, double) */
static void spec_point(const conf_sl *s, int x, int y, const double n[3], double out[4])
{
    const double v[3] = { (double)x + 0.5, (double)y + 0.5, 0.0 };
    conf_sl_color(s, v, n, 0, out);
}

static void fnormal(const float n[3], double d[3]) { d[0] = n[0]; d[1] = n[1]; d[2] = n[2]; }

static void unit_d(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0.0) { v[0] /= l; v[1] /= l; v[2] /= l; }
}

/* Mesa normalises with RSQ(dot(n, n)) in float, with denormals flushed to zero: when the squared
 * length leaves float's normal range (|n| below ~1e-19 or above ~1.8e19) the "unit" normal is
 * NaN or 0, and the light adds no diffuse or specular. The spec's unit normal exists: Mesa
 * deviates wherever that normal faces the light (elsewhere both give no diffuse). */
static int mesa_normalize_fails(const double n[3], const conf_sl *s)
{
    const double len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (len2 >= 1.17549435e-38 && len2 <= 3.40282347e38) return 0;
    const float *p = s->light[0].position;
    return n[0] * p[0] + n[1] * p[1] + n[2] * p[2] > 0.0;
}

/* the envelope of a lit point whose normal (or half vector) the spec leaves undefined: from no
 * diffuse/specular at all to full diffuse and specular (n.l = n.h = 1) from every light, ambient
 * and emission as given; then the per-vertex clamp */
static void envelope(const conf_sl *s, double lo[4], double hi[4])
{
    const conf_sl_material *m = &s->front;
    for (int c = 0; c < 3; ++c) {
        double a = (double)m->emission[c] + (double)m->ambient[c] * (double)s->model_ambient[c], l = a, u = a;
        for (int i = 0; i < 8; ++i) {
            const conf_sl_light *L = &s->light[i];
            if (!L->enabled) continue;
            double amb = (double)m->ambient[c] * (double)L->ambient[c];
            double ds = (double)m->diffuse[c] * (double)L->diffuse[c] + (double)m->specular[c] * (double)L->specular[c];
            l += amb + (ds < 0.0 ? ds : 0.0);
            u += amb + (ds > 0.0 ? ds : 0.0);
        }
        lo[c] = l < 0.0 ? 0.0 : (l > 1.0 ? 1.0 : l);
        hi[c] = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    }
    lo[3] = hi[3] = m->diffuse[3];
}

/* ==== NaN and +-Inf in every float argument class ============================================== */
/* Frames (2k: NaN, 2k+1: +Inf): 0/1 vertex, 2/3 normal, 4/5 colour (lighting off), 6/7 matrix,
 * 8/9 light, 10/11 material. The bad argument goes to the left point (pixel 16,16: undefined,
 * any value; no crash, deterministic, the reference's GL errors); a valid point in the same
 * batch, or after the state is repaired, sits at (48,16) and must be exactly what the spec says:
 * the bad value must not leak into other vertices or stick in derived state. */

static void nan_state(conf_sl *s)
{
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    set4(l->position, 0.3f, 0.4f, 0.866f, 0.0f);
    set4(l->diffuse, 0.8f, 0.7f, 0.6f, 1);
    set4(l->specular, 0.5f, 0.5f, 0.5f, 1);
    set4(l->ambient, 0.1f, 0.1f, 0.1f, 1);
    conf_sl_light *l1 = &s->light[1];
    l1->enabled = 1;
    set4(l1->position, 40.0f, 20.0f, 30.0f, 1.0f);
    set4(l1->diffuse, 0.3f, 0.2f, 0.4f, 1);
    set4(s->front.ambient, 0.3f, 0.3f, 0.3f, 1);
    set4(s->front.diffuse, 0.6f, 0.5f, 0.4f, 1);
    set4(s->front.specular, 0.3f, 0.3f, 0.3f, 1);
    s->front.shininess = 10.0f;
    set4(s->model_ambient, 0.2f, 0.2f, 0.2f, 1);
}

static const float nan_n[3] = { 0.0f, 0.6f, 0.8f };
static const float nan_ctrl_color[4] = { 0.4f, 0.6f, 0.2f, 1.0f }; /* 102, 153, 51: no ties */

static void draw_nan_inf(int frame, int w, int h)
{
    const float bad = (frame & 1) ? (float)INFINITY : (float)NAN;
    const int cls = frame / 2;
    conf_sl s;
    nan_state(&s);
    begin_points(w, h);
    conf_sl_apply(&s);
    switch (cls) {
    case 0: /* vertex: a triangle with one bad vertex in the same batch as the control point */
        glNormal3fv(nan_n);
        glBegin(GL_TRIANGLES);
        glVertex3f(4.5f, 4.5f, 0.0f); glVertex3f(28.5f, 4.5f, 0.0f); glVertex3f(16.5f, bad, 0.0f);
        glEnd();
        glBegin(GL_POINTS);
        glVertex3f(bad, 16.5f, 0.0f);
        glVertex3f(48.5f, 16.5f, 0.0f);
        glEnd();
        break;
    case 1: { /* normal */
        const float bn[3] = { bad, 0.6f, 0.8f };
        glBegin(GL_POINTS);
        glNormal3fv(bn); glVertex3f(16.5f, 16.5f, 0.0f);
        glNormal3fv(nan_n); glVertex3f(48.5f, 16.5f, 0.0f);
        glEnd();
        break;
    }
    case 2: /* colour, lighting off */
        glDisable(GL_LIGHTING);
        glBegin(GL_POINTS);
        glColor4f(bad, 0.5f, (frame & 1) ? -bad : 0.25f, 1.0f); glVertex3f(16.5f, 16.5f, 0.0f);
        glColor4fv(nan_ctrl_color); glVertex3f(48.5f, 16.5f, 0.0f);
        glEnd();
        break;
    case 3: { /* matrix: a bad modelview element, then the identity again */
        float m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
        if (frame & 1) m[0] = bad; else m[12] = bad;
        glLoadMatrixf(m);
        lit_point(16, 16, nan_n);
        glLoadIdentity();
        lit_point(48, 16, nan_n);
        break;
    }
    case 4: { /* light: a bad position (NaN) / diffuse colour (+Inf) on light 1, then repaired */
        float p[4] = { bad, 20.0f, 30.0f, 1.0f }, d[4] = { bad, 0.2f, 0.4f, 1.0f };
        if (frame & 1) glLightfv(GL_LIGHT1, GL_DIFFUSE, d); else glLightfv(GL_LIGHT1, GL_POSITION, p);
        lit_point(16, 16, nan_n);
        glLightfv(GL_LIGHT1, GL_POSITION, s.light[1].position);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, s.light[1].diffuse);
        lit_point(48, 16, nan_n);
        break;
    }
    default: { /* material: NaN diffuse and shininess / +Inf specular, then repaired */
        float c[4] = { bad, 0.5f, 0.4f, 1.0f };
        if (frame & 1) glMaterialfv(GL_FRONT, GL_SPECULAR, c);
        else { glMaterialfv(GL_FRONT, GL_DIFFUSE, c); glMaterialf(GL_FRONT, GL_SHININESS, bad); }
        lit_point(16, 16, nan_n);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, s.front.diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, s.front.specular);
        glMaterialf(GL_FRONT, GL_SHININESS, s.front.shininess);
        lit_point(48, 16, nan_n);
        break;
    }
    }
    glPointSize(1.0f);
}

static int probes_nan_inf(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    static const char *const bad_what[12] = {
        "NaN vertex (undefined)", "+Inf vertex (undefined)", "NaN normal (undefined)", "+Inf normal (undefined)",
        "NaN colour (undefined)", "+Inf / -Inf colour (undefined)", "NaN modelview element (undefined)",
        "+Inf modelview element (undefined)", "NaN light position (undefined)", "+Inf light diffuse (undefined)",
        "NaN material diffuse + shininess (undefined)", "+Inf material specular (undefined)" };
    static const char *const ctrl_what[6] = {
        "valid point in the NaN/Inf vertex's batch", "valid normal after the bad one",
        "valid colour after the bad one", "identity modelview after the bad matrix", "light repaired after the bad value",
        "material repaired after the bad value" };
    int n = 0;
    conf_sl s;
    nan_state(&s);
    for (int f = 0; f < 12; ++f) {
        double c[4], nn[3];
        conf_probe_any(out, &n, max, f, 16, 16, bad_what[f]);
        if (f / 2 == 2) {
            for (int k = 0; k < 4; ++k) c[k] = nan_ctrl_color[k];
        } else {
            fnormal(nan_n, nn);
            spec_point(&s, 48, 16, nn, c);
        }
        conf_probe_add(out, &n, max, f, 48, 16, c, 0, ctrl_what[f / 2]);
    }
    return n;
}

/* ==== zero, denormal and huge normals =========================================================== */
/* Frame 0 without GL_NORMALIZE: the spec uses the normal as given (zero and denormal: no diffuse
 * or specular; huge: the terms saturate, or vanish facing away). Frame 1 with GL_NORMALIZE: the
 * unit normal, defined for denormal and huge normals; the zero normal has no direction
 * (undefined: the envelope). */

static void normals_state(conf_sl *s)
{
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    set4(l->position, 0.48f, 0.0f, 0.8775f, 0.0f);
    set4(l->diffuse, 0.7f, 0.6f, 0.5f, 1);
    set4(l->specular, 0.4f, 0.4f, 0.4f, 1);
    set4(s->front.ambient, 0.3f, 0.3f, 0.3f, 1);
    set4(s->front.diffuse, 0.7f, 0.6f, 0.5f, 1);
    set4(s->front.specular, 0.5f, 0.5f, 0.5f, 1);
    s->front.shininess = 8.0f;
    set4(s->model_ambient, 0.2f, 0.25f, 0.3f, 1);
}

#define NNORM 8
static const float normal_scale[NNORM] = { 0.0f, 1e-40f, 1e-30f, 1e-20f, 1.0f, 1e20f, 1e30f, 1e38f };
static const char *const normal_what[2][NNORM] = {
    { "zero normal", "denormal normal 1e-40", "normal 1e-30", "normal 1e-20", "unit normal (control)", "normal 1e20",
      "normal 1e30", "normal 1e38" },
    { "zero normal, GL_NORMALIZE (undefined)", "denormal 1e-40, GL_NORMALIZE", "1e-30, GL_NORMALIZE", "1e-20, GL_NORMALIZE",
      "unit, GL_NORMALIZE (control)", "1e20, GL_NORMALIZE", "1e30, GL_NORMALIZE", "1e38, GL_NORMALIZE" } };

static void scaled_normal(int i, int away, float n[3])
{
    /* direction (0.28, 0, 0.96) (or facing away from the light in row 1) times the scale */
    const float s = normal_scale[i];
    n[0] = (away ? -0.6f : 0.28f) * s;
    n[1] = 0.0f;
    n[2] = (away ? -0.8f : 0.96f) * s;
}

static void draw_normals(int frame, int w, int h)
{
    conf_sl s;
    normals_state(&s);
    begin_points(w, h);
    conf_sl_apply(&s);
    if (frame == 1) glEnable(GL_NORMALIZE);
    glBegin(GL_POINTS);
    for (int row = 0; row < 2; ++row)
        for (int i = 0; i < NNORM; ++i) {
            float n[3];
            scaled_normal(i, row, n);
            glNormal3fv(n);
            glVertex3f(6.5f + 12.0f * (float)i, 8.5f + 16.0f * (float)row, 0.0f);
        }
    glEnd();
    glPointSize(1.0f);
}

static int probes_normals(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    conf_sl s;
    normals_state(&s);
    for (int f = 0; f < 2; ++f)
        for (int row = 0; row < 2; ++row)
            for (int i = 0; i < NNORM; ++i) {
                float fn[3];
                double d[3], c[4];
                scaled_normal(i, row, fn);
                fnormal(fn, d);
                if (f == 1 && i == 0) {
                    double lo[4], hi[4];
                    envelope(&s, lo, hi);
                    conf_probe_range(out, &n, max, f, 6 + 12 * i, 8 + 16 * row, lo, hi, normal_what[f][i]);
                    continue;
                }
                const int dev = f == 1 && mesa_normalize_fails(d, &s);
                if (f == 1) unit_d(d);
                spec_point(&s, 6 + 12 * i, 8 + 16 * row, d, c);
                conf_probe_add(out, &n, max, f, 6 + 12 * i, 8 + 16 * row, c, dev, normal_what[f][i]);
            }
    return n;
}

/* ==== singular and near-singular modelview ======================================================= */
/* glScalef(1,1,0) is singular: its inverse transpose (the normal matrix) does not exist, so the
 * lit colour is undefined: the envelope (frames 0, 1: without / with GL_NORMALIZE). The nearly
 * singular glScalef(1,1,1e-20) has an inverse: the normal (x,y,z) becomes (x,y,1e20 z), so with
 * GL_NORMALIZE (frame 2) the spec's normal is its unit vector, and without (frame 3) the terms
 * saturate or vanish. The positions keep x and y, so the points stay on their pixels. */

static void singular_state(conf_sl *s)
{
    normals_state(s);
    set4(s->light[0].position, 0.3f, 0.2f, 0.9327379f, 0.0f);
}

static const float sing_n[4][3] = { { 0.0f, 0.0f, 1.0f }, { 0.6f, 0.0f, 0.8f }, { 0.0f, -0.6f, 0.8f }, { 0.3f, 0.3f, -0.906f } };

static void draw_singular(int frame, int w, int h)
{
    conf_sl s;
    singular_state(&s);
    begin_points(w, h);
    conf_sl_apply(&s); /* light positions and spot directions under the identity */
    if (frame == 1 || frame == 2) glEnable(GL_NORMALIZE);
    glScalef(1.0f, 1.0f, frame < 2 ? 0.0f : 1e-20f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 4; ++i) {
        glNormal3fv(sing_n[i]);
        glVertex3f(8.5f + 16.0f * (float)i, 16.5f, 0.0f);
    }
    glEnd();
    glPointSize(1.0f);
}

static int probes_singular(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    static const char *const what[4] = { "glScalef(1,1,0): singular normal matrix (undefined)",
                                         "glScalef(1,1,0) + GL_NORMALIZE (undefined)",
                                         "glScalef(1,1,1e-20) + GL_NORMALIZE: unit inverse-transpose normal",
                                         "glScalef(1,1,1e-20): normal z scaled by 1e20" };
    int n = 0;
    conf_sl s;
    singular_state(&s);
    for (int f = 0; f < 4; ++f)
        for (int i = 0; i < 4; ++i) {
            if (f < 2) {
                /* the upper bound of the envelope; no lower bound: the normal matrix does not exist,
                 * so the whole lighting sum is undefined, not just its diffuse and specular terms
                 * (an implementation computing the inverse gets NaN, and NaN + ambient is NaN:
                 * fixedgl's exact mode turns that into 0) */
                double lo[4], hi[4];
                envelope(&s, lo, hi);
                for (int c = 0; c < 3; ++c) lo[c] = 0.0;
                conf_probe_range(out, &n, max, f, 8 + 16 * i, 16, lo, hi, what[f]);
                continue;
            }
            /* the inverse transpose of diag(1,1,s) is diag(1,1,1/s); 1/s with s the float 1e-20 */
            double d[3] = { sing_n[i][0], sing_n[i][1], (double)sing_n[i][2] / (double)1e-20f }, c[4];
            const int dev = f == 2 && mesa_normalize_fails(d, &s);
            if (f == 2) unit_d(d);
            spec_point(&s, 8 + 16 * i, 16, d, c);
            conf_probe_add(out, &n, max, f, 8 + 16 * i, 16, c, dev, what[f]);
        }
    return n;
}

/* ==== w ~ 0 and w < 0 ============================================================================ */
/* Identity modelview and projection: clip = object coordinates. The spec's clipped triangle is
 * the set of points sum b_i v_i (b_i >= 0) inside the clip volume, so window pixel (X, Y) (NDC
 * x, y) is covered iff M b = (x, y, 1) has a solution with every b_i > 0, where M's columns are
 * the vertices' (x, y, w). Probes are taken on a coarse grid wherever the barycentric margin is
 * large (away from every edge): the flat colour inside, the clear colour outside.
 * Frames: 0 all w = -1 (the whole triangle is outside: nothing drawn), beside its w = +1 twin;
 * 1 one vertex with w < 0 (an "external" triangle: two wedges cross the window); 2 one vertex
 * with w = 1e-7; 3 one vertex with w = 0 (a point at infinity); 4 w = 1e-30. */

static const float wtri[5][3][4] = {
    { { -0.9f, -0.7f, 0.0f, 1.0f }, { -0.1f, -0.8f, 0.0f, 1.0f }, { -0.5f, 0.8f, 0.0f, 1.0f } },
    { { -0.6f, -0.6f, 0.0f, 1.0f }, { 0.7f, -0.5f, 0.0f, 1.0f }, { 0.2f, 0.5f, 0.0f, -0.8f } },
    { { -0.7f, -0.6f, 0.0f, 1.0f }, { 0.6f, -0.7f, 0.0f, 1.0f }, { 0.3e-7f, 0.2e-7f, 0.0f, 1e-7f } },
    { { -0.7f, -0.6f, 0.0f, 1.0f }, { 0.6f, -0.7f, 0.0f, 1.0f }, { -0.2f, 0.7f, 0.0f, 0.0f } },
    { { -0.7f, -0.6f, 0.0f, 1.0f }, { 0.6f, -0.7f, 0.0f, 1.0f }, { 0.1e-30f, 0.3e-30f, 0.0f, 1e-30f } },
};

static void w_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear8(20, 20, 30, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(0.8f, 0.6f, 0.2f); /* 204, 153, 51 */
}

static void draw_w(int frame, int w, int h)
{
    w_view(w, h);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; ++k) {
        const float *v = wtri[frame][k];
        if (frame == 0) glVertex4f(-v[0], -v[1], -v[2], -v[3]); /* the same points, all w = -1 */
        else glVertex4f(v[0], v[1], v[2], v[3]);
    }
    if (frame == 0) /* the w = +1 twin, shifted right */
        for (int k = 0; k < 3; ++k) glVertex4f(wtri[0][k][0] + 1.0f, wtri[0][k][1], wtri[0][k][2], wtri[0][k][3]);
    glEnd();
}

/* 1: covered, 0: not covered, -1: too close to an edge to probe. (x, y) are NDC; tri[k] = x, y, w. */
static int w_covered(const double tri[3][3], double x, double y)
{
    /* solve sum b_k (tri[k]) = (x, y, 1) by Cramer's rule */
    double m[3][3], r[3] = { x, y, 1.0 }, b[3];
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) m[i][k] = tri[k][i];
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (fabs(det) < 1e-300) return -1;
    for (int k = 0; k < 3; ++k) {
        double t[3][3];
        memcpy(t, m, sizeof t);
        for (int i = 0; i < 3; ++i) t[i][k] = r[i];
        b[k] = (t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) - t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
                t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0])) / det;
    }
    /* margin: the same verdict at the 8 points of a square of half-side 0.1 NDC (3.2 px at 64 px)
     * around the pixel: the square contains the disc of that radius, so no (straight) edge of the
     * clipped triangle passes within 3.2 px of a probe */
    int all_pos = b[0] > 0 && b[1] > 0 && b[2] > 0;
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
            if (!dx && !dy) continue;
            double r2[3] = { x + 0.1 * dx, y + 0.1 * dy, 1.0 }, b2[3];
            for (int k = 0; k < 3; ++k) {
                double t[3][3];
                memcpy(t, m, sizeof t);
                for (int i = 0; i < 3; ++i) t[i][k] = r2[i];
                b2[k] = (t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) -
                         t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
                         t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0])) / det;
            }
            if ((b2[0] > 0 && b2[1] > 0 && b2[2] > 0) != all_pos) return -1;
        }
    return all_pos;
}

/* probes over a grid of pixels: flat colour where covered, clear colour where not */
static void coverage_probes(conf_probe *out, int *n, int max, int frame, int w, int h, const double tri[][3][3], int ntri,
                            const double col[4], const char *in_what, const char *out_what)
{
    const double clear[4] = { 20.0 / 255.0, 20.0 / 255.0, 30.0 / 255.0, 0.0 };
    for (int py = 4; py < h; py += 8)
        for (int px = 4; px < w; px += 8) {
            double x = ((double)px + 0.5) / (double)w * 2.0 - 1.0, y = ((double)py + 0.5) / (double)h * 2.0 - 1.0;
            int cov = 0, unsure = 0;
            for (int t = 0; t < ntri; ++t) {
                int c = w_covered(tri[t], x, y);
                if (c < 0) unsure = 1;
                else cov += c;
            }
            if (unsure || cov > 1) continue;
            conf_probe_add(out, n, max, frame, px, py, cov ? col : clear, 0, cov ? in_what : out_what);
        }
}

static int probes_w(int w, int h, conf_probe *out, int max)
{
    static const char *const in_what[5] = { "", "w < 0 vertex: inside the external triangle's wedge",
                                            "w = 1e-7 vertex: inside", "w = 0 vertex: inside", "w = 1e-30 vertex: inside" };
    static const char *const out_what[5] = { "all w = -1: outside the clip volume, not drawn",
                                             "w < 0 vertex: outside", "w = 1e-7 vertex: outside", "w = 0 vertex: outside",
                                             "w = 1e-30 vertex: outside" };
    const double col[4] = { 0.8, 0.6, 0.2, 1.0 };
    int n = 0;
    for (int f = 0; f < 5; ++f) {
        double tri[2][3][3];
        int nt = 1;
        for (int k = 0; k < 3; ++k) {
            const float *v = wtri[f][k];
            /* frame 0: the w = -1 triangle covers nothing; only its (float-shifted) twin is listed */
            tri[0][k][0] = f == 0 ? (double)(v[0] + 1.0f) : (double)v[0];
            tri[0][k][1] = v[1];
            tri[0][k][2] = v[3];
        }
        coverage_probes(out, &n, max, f, w, h, (const double(*)[3][3])tri, nt, col, f == 0 ? "w = +1 twin: drawn" : in_what[f],
                        out_what[f]);
    }
    return n;
}

/* ==== coordinates from 1e-30 to 1e30 ============================================================= */
/* 0: vertices at 1e30 under glScalef(1e-30): the products are ordinary window coordinates;
 * 1: vertices at 1e-30 under glOrtho(0, 64e-30, ...); 2: vertices at 1e30 under glOrtho(0, 64e30, ...)
 * (all three: spec-defined coverage, probed away from the edges);
 * 3: a triangle with vertices at +-1e30 window units: beyond the 2^32 magnitude the spec
 * promises (§2.1.1), so undefined; recorded. */

static const float ctri[3][2] = { { 6.3f, 5.2f }, { 58.1f, 12.7f }, { 25.4f, 57.9f } };

static void draw_coords(int frame, int w, int h)
{
    static const double scale[3] = { 1.0, 1e-30, 1e30 };
    conf_begin(w, h);
    conf_clear8(20, 20, 30, 0);
    glColor3f(0.8f, 0.6f, 0.2f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (frame == 1 || frame == 2) glOrtho(0.0, (double)w * scale[frame], 0.0, (double)h * scale[frame], -1.0, 1.0);
    else glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (frame == 0) glScalef(1e-30f, 1e-30f, 1.0f);
    glBegin(GL_TRIANGLES);
    if (frame == 3) {
        glVertex2f(-1e30f, -1e30f); glVertex2f(1e30f, -1e30f); glVertex2f(0.0f, 1e30f);
    } else {
        const float s = frame == 0 ? 1e30f : frame == 1 ? 1e-30f : frame == 2 ? 1e30f : 1.0f;
        for (int k = 0; k < 3; ++k) glVertex2f(ctri[k][0] * s, ctri[k][1] * s);
    }
    glEnd();
}

static int probes_coords(int w, int h, conf_probe *out, int max)
{
    static const char *const in_what[3] = { "1e30 vertices x glScalef(1e-30): inside", "1e-30 coordinates, glOrtho 64e-30: inside",
                                            "1e30 coordinates, glOrtho 64e30: inside" };
    static const char *const out_what[3] = { "1e30 x 1e-30: outside", "1e-30 coordinates: outside", "1e30 coordinates: outside" };
    const double col[4] = { 0.8, 0.6, 0.2, 1.0 };
    int n = 0;
    for (int f = 0; f < 3; ++f) {
        double tri[1][3][3];
        for (int k = 0; k < 3; ++k) {
            tri[0][k][0] = (double)ctri[k][0] / (double)w * 2.0 - 1.0; /* the window triangle in NDC */
            tri[0][k][1] = (double)ctri[k][1] / (double)h * 2.0 - 1.0;
            tri[0][k][2] = 1.0;
        }
        coverage_probes(out, &n, max, f, w, h, (const double(*)[3][3])tri, 1, col, in_what[f], out_what[f]);
    }
    conf_probe_any(out, &n, max, 3, 32, 32, "vertices at +-1e30 window units (beyond 2^32: undefined)");
    conf_probe_any(out, &n, max, 3, 4, 60, "vertices at +-1e30 window units, corner (undefined)");
    return n;
}

/* ==== a fan of 100 000 triangles around one point: every pixel exactly once ======================== */
/* Additive blending (GL_ONE, GL_ONE) of red 64/255 per fragment over black: a pixel hit twice
 * shows 128. Frame 0: centre (40.3, 39.7); frame 1: the centre exactly on a pixel centre (every
 * triangle's apex is on it: the fill rule must give it to exactly one). The rim vertices are
 * computed once in double, so neighbouring triangles share their edges exactly. The count
 * rectangle is the square inscribed in the rim circle, less a pixel. */

#define FAN_N 100000
#define FAN_R 34.0

static void fan_center(int frame, double *cx, double *cy)
{
    *cx = frame == 0 ? 40.3 : 40.5;
    *cy = frame == 0 ? 39.7 : 40.5;
}

static void draw_fan(int frame, int w, int h)
{
    double cx, cy;
    fan_center(frame, &cx, &cy);
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    conf_ortho_pixels(w, h);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(64.0f / 255.0f, 0.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f((float)cx, (float)cy);
    for (int i = 0; i <= FAN_N; ++i) {
        int k = i == FAN_N ? 0 : i; /* the closing vertex is the first one, bit for bit */
        double a = 6.28318530717958647692 * (double)k / (double)FAN_N;
        glVertex2f((float)(cx + FAN_R * cos(a)), (float)(cy + FAN_R * sin(a)));
    }
    glEnd();
    glDisable(GL_BLEND);
}

static int probes_fan(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    for (int f = 0; f < 2; ++f) {
        double cx, cy;
        fan_center(f, &cx, &cy);
        int half = (int)(FAN_R / sqrt(2.0)) - 1;
        conf_probe_count(out, &n, max, f, 64.0 / 255.0, (int)cx - half, (int)cy - half, (int)cx + half, (int)cy + half,
                         f == 0 ? "fan of 100000 triangles: every pixel once" : "fan of 100000, apex on a pixel centre: once");
    }
    return n;
}

/* ==== a random mesh with shared edges: every pixel exactly once ================================== */
/* A 12 x 12 grid over [8, 120)^2 whose interior vertices are jittered at random (a fixed LCG),
 * each cell split along a random diagonal, triangles sent in a shuffled order with random winding.
 * Frame 0: arbitrary float positions; frame 1: interior vertices snapped to pixel centres (edges
 * through pixel centres everywhere: the fill rule decides); frame 2: snapped to a 1/256 subpixel
 * lattice plus 1/512 (between two of llvmpipe's subpixel steps). Same blending as the fan. */

#define MESH_N 12

static unsigned mesh_rand(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static void mesh_vertex(int frame, int i, int j, float v[2])
{
    const double step = 112.0 / MESH_N;
    double x = 8.0 + step * i, y = 8.0 + step * j;
    if (i > 0 && i < MESH_N && j > 0 && j < MESH_N) {
        unsigned s = (unsigned)(i * 131 + j * 7919 + 17);
        mesh_rand(&s);
        x += (double)(mesh_rand(&s) % 1000) / 1000.0 * step * 0.7 - step * 0.35;
        y += (double)(mesh_rand(&s) % 1000) / 1000.0 * step * 0.7 - step * 0.35;
        if (frame == 1) { x = floor(x) + 0.5; y = floor(y) + 0.5; }
        if (frame == 2) { x = floor(x * 256.0) / 256.0 + 1.0 / 512.0; y = floor(y * 256.0) / 256.0 + 1.0 / 512.0; }
    }
    v[0] = (float)x;
    v[1] = (float)y;
}

static void draw_mesh(int frame, int w, int h)
{
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    conf_ortho_pixels(w, h);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(64.0f / 255.0f, 0.0f, 0.0f, 0.0f);
    /* the triangles, then a shuffle (Fisher-Yates with the LCG) */
    static int order[MESH_N * MESH_N * 2];
    int nt = MESH_N * MESH_N * 2;
    for (int t = 0; t < nt; ++t) order[t] = t;
    unsigned s = 12345u + (unsigned)frame;
    for (int t = nt - 1; t > 0; --t) {
        int k = (int)(mesh_rand(&s) % (unsigned)(t + 1));
        int tmp = order[t]; order[t] = order[k]; order[k] = tmp;
    }
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < nt; ++t) {
        int cell = order[t] / 2, half = order[t] % 2, i = cell % MESH_N, j = cell / MESH_N;
        unsigned cs = (unsigned)cell * 2654435761u;
        int diag = (int)((mesh_rand(&cs) >> 4) & 1);
        float a[2], b[2], c[2], d[2];
        mesh_vertex(frame, i, j, a); mesh_vertex(frame, i + 1, j, b);
        mesh_vertex(frame, i + 1, j + 1, c); mesh_vertex(frame, i, j + 1, d);
        const float *tri[3];
        if (diag == 0) { if (half == 0) { tri[0] = a; tri[1] = b; tri[2] = c; } else { tri[0] = a; tri[1] = c; tri[2] = d; } }
        else { if (half == 0) { tri[0] = a; tri[1] = b; tri[2] = d; } else { tri[0] = b; tri[1] = c; tri[2] = d; } }
        int flip = (int)((mesh_rand(&s) >> 5) & 1); /* random winding: edges are shared in both directions */
        for (int k = 0; k < 3; ++k) glVertex2fv(tri[flip ? 2 - k : k]);
    }
    glEnd();
    glDisable(GL_BLEND);
}

static int probes_mesh(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    static const char *const what[3] = { "random mesh, shared edges: every pixel once",
                                         "random mesh, vertices on pixel centres: once",
                                         "random mesh, vertices between subpixel steps: once" };
    int n = 0;
    for (int f = 0; f < 3; ++f) conf_probe_count(out, &n, max, f, 64.0 / 255.0, 8, 8, 120, 120, what[f]);
    return n;
}

/* ==== depth ranges near 1e-4 ... 1e6 and extreme near/far ratios =================================== */
/* glDepthRange clamps its arguments to [0, 1]: 0: (1e-4, 1e6) -> [1e-4, 1]; 1: (-5, 1e6) -> [0, 1];
 * 2: (0.75, 1e-4), reversed. Three triangles at NDC z = -0.9, 0, 0.9 under identity matrices,
 * window z = n + (f - n)(z + 1)/2. 3: glFrustum near 1e-4, far 1e6 (ratio 1e10) with the
 * triangles at eye z = -1, -1e3, -1e5; 4: near 1e-4, far 2e-4 at eye z = -1.2e-4, -1.5e-4, -1.9e-4.
 * Depth probes allow 16 steps of 2^-24 plus 1e-6 relative (ortho), 1e-5 (frustum: the spec's
 * accuracy); a colour probe per triangle checks it was drawn. */

static const double dr_n[3] = { 1e-4, -5.0, 0.75 }, dr_f[3] = { 1e6, 1e6, 1e-4 };
static const double dz_ndc[3] = { -0.9, 0.0, 0.9 };
static const double fr_n[2] = { 1e-4, 1e-4 }, fr_f[2] = { 1e6, 2e-4 };
static const double fr_z[2][3] = { { -1.0, -1e3, -1e5 }, { -1.2e-4, -1.5e-4, -1.9e-4 } };
static const float dcol[3][3] = { { 0.8f, 0.2f, 0.2f }, { 0.2f, 0.8f, 0.2f }, { 0.2f, 0.2f, 0.8f } };

static void draw_depth(int frame, int w, int h)
{
    conf_begin(w, h);
    conf_clear8(20, 20, 30, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (frame >= 3) {
        double n = fr_n[frame - 3], f = fr_f[frame - 3];
        glFrustum(-n, n, -n, n, n, f);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (frame < 3) glDepthRange(dr_n[frame], dr_f[frame]);
    for (int t = 0; t < 3; ++t) {
        /* triangle t covers NDC x in [-1 + 2t/3, -1 + 2(t+1)/3) roughly, y in [-0.8, 0.8] */
        double x0 = -0.95 + 0.65 * t, x1 = x0 + 0.55;
        glColor3fv(dcol[t]);
        glBegin(GL_TRIANGLES);
        if (frame < 3) {
            glVertex3d(x0, -0.8, dz_ndc[t]); glVertex3d(x1, -0.8, dz_ndc[t]); glVertex3d(0.5 * (x0 + x1), 0.8, dz_ndc[t]);
        } else {
            double ze = fr_z[frame - 3][t], s = -ze; /* NDC x, y = eye x, y / -z */
            glVertex3d(x0 * s, -0.8 * s, ze); glVertex3d(x1 * s, -0.8 * s, ze); glVertex3d(0.5 * (x0 + x1) * s, 0.8 * s, ze);
        }
        glEnd();
    }
    glDepthRange(0.0, 1.0);
}

static int probes_depth(int w, int h, conf_probe *out, int max)
{
    static const char *const what[5][3] = {
        { "glDepthRange(1e-4, 1e6) clamped, NDC z -0.9", "glDepthRange(1e-4, 1e6), NDC z 0", "glDepthRange(1e-4, 1e6), NDC z 0.9" },
        { "glDepthRange(-5, 1e6) -> [0,1], NDC z -0.9", "glDepthRange(-5, 1e6), NDC z 0", "glDepthRange(-5, 1e6), NDC z 0.9" },
        { "glDepthRange(0.75, 1e-4) reversed, z -0.9", "glDepthRange(0.75, 1e-4), z 0", "glDepthRange(0.75, 1e-4), z 0.9" },
        { "frustum 1e-4..1e6 (ratio 1e10), eye z -1", "frustum 1e-4..1e6, eye z -1e3", "frustum 1e-4..1e6, eye z -1e5" },
        { "frustum 1e-4..2e-4 (ratio 2), eye z -1.2e-4", "frustum 1e-4..2e-4, eye z -1.5e-4", "frustum 1e-4..2e-4, eye z -1.9e-4" } };
    int n = 0;
    for (int f = 0; f < 5; ++f)
        for (int t = 0; t < 3; ++t) {
            double z, tol;
            if (f < 3) {
                double nn = dr_n[f] < 0 ? 0 : dr_n[f] > 1 ? 1 : dr_n[f], ff = dr_f[f] < 0 ? 0 : dr_f[f] > 1 ? 1 : dr_f[f];
                z = nn + (ff - nn) * (dz_ndc[t] + 1.0) / 2.0;
                tol = 16.0 / 16777216.0 + 1e-6 * z;
            } else {
                double nn = fr_n[f - 3], ff = fr_f[f - 3], ze = fr_z[f - 3][t];
                double zc = -(ff + nn) / (ff - nn) * ze - 2.0 * ff * nn / (ff - nn), wc = -ze;
                z = (zc / wc + 1.0) / 2.0;
                tol = 1e-5;
            }
            /* the probe: the triangle's centroid column, NDC y = -0.25 */
            double x0 = -0.95 + 0.65 * t, xc = x0 + 0.275;
            int px = (int)((xc + 1.0) / 2.0 * (double)w), py = (int)((-0.25 + 1.0) / 2.0 * (double)h);
            double zlo = z - tol < 0 ? 0 : z - tol, zhi = z + tol > 1 ? 1 : z + tol;
            conf_probe_depth(out, &n, max, f, px, py, zlo, zhi, what[f][t]);
            double c[4] = { dcol[t][0], dcol[t][1], dcol[t][2], 1.0 };
            conf_probe_add(out, &n, max, f, px, py, c, 0, "the triangle is drawn (colour)");
        }
    return n;
}

/* ==== spot exponent 128, shininess 128 =========================================================== */
/* 0: a spot light (cutoff 30, exponent 128) 60 units above the row, ambient light only, so the
 * colour is spot^128 x ambient; the points sit at angles whose cosine runs from 0.9998 to 0.99.
 * 1: shininess 128 under a directional light, normals tilted so n.h runs from 1 to 0.98. */

static void s128_state(int frame, conf_sl *s)
{
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    if (frame == 0) {
        set4(l->position, 8.5f, 16.5f, 60.0f, 1.0f);
        l->spot_dir[0] = 0.0f; l->spot_dir[1] = 0.0f; l->spot_dir[2] = -1.0f;
        l->spot_cutoff = 30.0f;
        l->spot_exponent = 128.0f;
        set4(l->ambient, 0.95f, 0.85f, 0.75f, 1);
        set4(s->front.ambient, 1, 1, 1, 1);
    } else {
        set4(l->position, 0.0f, 0.0f, 1.0f, 0.0f);
        set4(l->specular, 0.95f, 0.85f, 0.75f, 1);
        set4(s->front.specular, 1, 1, 1, 1);
        s->front.shininess = 128.0f;
    }
}

static void s128_normal(int i, float n[3])
{
    /* n.h = cos(a): h = (0,0,1) for the directional light (0,0,1) and the infinite viewer */
    double a = 0.025 * (double)i;
    n[0] = (float)sin(a); n[1] = 0.0f; n[2] = (float)cos(a);
}

static void draw_s128(int frame, int w, int h)
{
    conf_sl s;
    s128_state(frame, &s);
    begin_points(w, h);
    conf_sl_apply(&s);
    for (int i = 0; i < 8; ++i) {
        float n[3] = { 0.0f, 0.0f, 1.0f };
        if (frame == 1) s128_normal(i, n);
        lit_point(8 + 10 * i, 16, n);
    }
    glPointSize(1.0f);
}

static int probes_s128(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    for (int f = 0; f < 2; ++f) {
        conf_sl s;
        s128_state(f, &s);
        for (int i = 0; i < 8; ++i) {
            float fn[3] = { 0.0f, 0.0f, 1.0f };
            if (f == 1) s128_normal(i, fn);
            double d[3], c[4];
            fnormal(fn, d);
            spec_point(&s, 8 + 10 * i, 16, d, c);
            conf_probe_add(out, &n, max, f, 8 + 10 * i, 16, c, 0, f == 0 ? "spot exponent 128" : "shininess 128");
        }
    }
    return n;
}

/* ==== attenuation as the light approaches the vertex ================================================ */
/* One point per distance d = 1, 0.3, 0.1, 1e-2, 1e-3, 1e-5, 1e-7 straight above it, k = (1.5,
 * 0.5, 2): att = 1 / (1.5 + 0.5 d + 2 d^2) -> 1/1.5 as d -> 0. Frame 0: the light's ambient only;
 * frame 1: diffuse with the normal towards the light (n.l = 1). (d = 0 exactly is
 * dev_light_at_vertex: Mesa gives NaN -> 255 there.) */

#define NATT 7
static const float att_d[NATT] = { 1.0f, 0.3f, 0.1f, 1e-2f, 1e-3f, 1e-5f, 1e-7f };

static void att_state(int frame, int i, conf_sl *s)
{
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    set4(l->position, 6.5f + 12.0f * (float)i, 16.5f, att_d[i], 1.0f);
    l->k0 = 1.5f; l->k1 = 0.5f; l->k2 = 2.0f;
    if (frame == 0) { set4(l->ambient, 0.9f, 0.8f, 0.7f, 1); set4(s->front.ambient, 1, 1, 1, 1); }
    else { set4(l->diffuse, 0.9f, 0.8f, 0.7f, 1); set4(s->front.diffuse, 1, 1, 1, 1); }
}

static void draw_att(int frame, int w, int h)
{
    begin_points(w, h);
    static const float n[3] = { 0.0f, 0.0f, 1.0f };
    for (int i = 0; i < NATT; ++i) {
        conf_sl s;
        att_state(frame, i, &s);
        conf_sl_apply(&s);
        lit_point(6 + 12 * i, 16, n);
    }
    glPointSize(1.0f);
}

static int probes_att(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    for (int f = 0; f < 2; ++f)
        for (int i = 0; i < NATT; ++i) {
            conf_sl s;
            att_state(f, i, &s);
            const double d[3] = { 0, 0, 1 };
            double c[4];
            spec_point(&s, 6 + 12 * i, 16, d, c);
            conf_probe_add(out, &n, max, f, 6 + 12 * i, 16, c, 0,
                           f == 0 ? "attenuated ambient, light approaching the vertex" : "attenuated diffuse, light approaching");
        }
    return n;
}

/* ==== the light direction opposite the viewer ======================================================= */
/* A directional light from behind (0,0,-1) (frame 0) or a positional light straight behind each
 * point (frame 1), infinite viewer: h = VP + (0,0,1) = 0, so the specular term is undefined
 * where n.l > 0: the envelope from "no specular" to "full specular" (the diffuse part is defined).
 * Points facing the viewer (n.l < 0) get no diffuse or specular at all (defined: f = 0).
 * Frame 2: the same with a local viewer: h is defined. */

static void opp_state(int frame, conf_sl *s)
{
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    if (frame == 1) set4(l->position, 0.0f, 0.0f, -50.0f, 1.0f); /* moved per point, see below */
    else set4(l->position, 0.0f, 0.0f, -1.0f, 0.0f);
    set4(l->diffuse, 0.5f, 0.4f, 0.3f, 1);
    set4(l->specular, 0.4f, 0.4f, 0.4f, 1);
    set4(s->front.diffuse, 0.9f, 0.9f, 0.9f, 1);
    set4(s->front.specular, 1, 1, 1, 1);
    set4(s->front.ambient, 0.2f, 0.2f, 0.2f, 1);
    set4(s->model_ambient, 0.1f, 0.1f, 0.1f, 1);
    s->front.shininess = 20.0f;
    s->local_viewer = frame == 2;
}

static const float opp_n[4][3] = { { 0.0f, 0.0f, -1.0f }, { 0.6f, 0.0f, -0.8f }, { 0.0f, 0.0f, 1.0f }, { 0.0f, 0.6f, 0.8f } };

static void draw_opp(int frame, int w, int h)
{
    begin_points(w, h);
    for (int i = 0; i < 4; ++i) {
        conf_sl s;
        opp_state(frame, &s);
        if (frame == 1) { s.light[0].position[0] = 8.5f + 16.0f * (float)i; s.light[0].position[1] = 16.5f; }
        conf_sl_apply(&s);
        lit_point(8 + 16 * i, 16, opp_n[i]);
    }
    glPointSize(1.0f);
}

static int probes_opp(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    for (int f = 0; f < 3; ++f)
        for (int i = 0; i < 4; ++i) {
            conf_sl s;
            opp_state(f, &s);
            if (f == 1) { s.light[0].position[0] = 8.5f + 16.0f * (float)i; s.light[0].position[1] = 16.5f; }
            double d[3], c[4];
            fnormal(opp_n[i], d);
            if (f < 2 && i < 2) {
                /* n.l > 0 with h = 0: the diffuse part as the spec gives it, the specular anywhere in [0, full] */
                double lo[4], hi[4];
                spec_point(&s, 8 + 16 * i, 16, d, lo); /* spec_eq takes the undefined h term as 0 */
                conf_sl t = s;
                for (int k = 0; k < 3; ++k) t.front.emission[k] += s.front.specular[k] * s.light[0].specular[k];
                spec_point(&t, 8 + 16 * i, 16, d, hi);
                conf_probe_range(out, &n, max, f, 8 + 16 * i, 16, lo, hi, "light opposite the viewer: h = 0, specular undefined");
                continue;
            }
            spec_point(&s, 8 + 16 * i, 16, d, c);
            conf_probe_add(out, &n, max, f, 8 + 16 * i, 16, c, 0,
                           f == 2 ? "light opposite, local viewer: h defined" : "light opposite, point facing the viewer: n.l < 0");
        }
    return n;
}

/* ==== colour sums far above 1 and negative lights ================================================== */
/* 0: emission 3 and a light of 10: everything saturates; 1: a negative light (-3) against emission
 * 0.9 and a positive light (the sum is clamped once, at the end: -inf..0 -> 0, in between kept);
 * 2: separate specular: primary and secondary each above 1, each clamped, then the sum clamped;
 * 3: negative material ambient times a negative light ambient (a positive product). */

static void sums_state(int frame, conf_sl *s)
{
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0], *l1 = &s->light[1];
    l->enabled = 1;
    set4(l->position, 0.0f, 0.6f, 0.8f, 0.0f);
    set4(s->front.diffuse, 0.6f, 0.5f, 0.4f, 1);
    switch (frame) {
    case 0:
        set4(s->front.emission, 3.0f, 0.2f, 2.0f, 1);
        set4(l->diffuse, 10.0f, 10.0f, 0.1f, 1);
        break;
    case 1:
        set4(s->front.emission, 0.9f, 0.6f, 0.3f, 1);
        set4(l->diffuse, 0.3f, 0.2f, 0.1f, 1);
        l1->enabled = 1;
        set4(l1->position, 0.6f, 0.0f, 0.8f, 0.0f);
        set4(l1->diffuse, -3.0f, -0.6f, 0.35f, 1);
        break;
    case 2:
        s->separate_specular = 1;
        set4(l->diffuse, 2.0f, 0.5f, 0.3f, 1);
        set4(l->specular, 3.0f, 0.3f, 2.0f, 1);
        set4(s->front.specular, 1, 1, 1, 1);
        s->front.shininess = 4.0f;
        break;
    default:
        set4(s->front.ambient, -0.5f, -0.8f, 0.4f, 1);
        set4(l->ambient, -0.6f, 0.3f, -0.7f, 1);
        set4(s->model_ambient, 0.1f, 0.1f, 0.1f, 1);
        break;
    }
}

static const float sums_n[4][3] = { { 0.0f, 0.0f, 1.0f }, { 0.0f, 0.6f, 0.8f }, { 0.6f, 0.0f, 0.8f }, { -0.48f, 0.6f, 0.64f } };

static void draw_sums(int frame, int w, int h)
{
    conf_sl s;
    sums_state(frame, &s);
    begin_points(w, h);
    conf_sl_apply(&s);
    for (int i = 0; i < 4; ++i) lit_point(8 + 16 * i, 16, sums_n[i]);
    glPointSize(1.0f);
}

static int probes_sums(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    static const char *const what[4] = { "emission 3 + light 10: saturates", "negative light -3 against emission 0.9",
                                          "separate specular, both > 1", "negative ambient x negative light" };
    int n = 0;
    for (int f = 0; f < 4; ++f) {
        conf_sl s;
        sums_state(f, &s);
        for (int i = 0; i < 4; ++i) {
            double d[3], c[4];
            fnormal(sums_n[i], d);
            spec_point(&s, 8 + 16 * i, 16, d, c);
            conf_probe_add(out, &n, max, f, 8 + 16 * i, 16, c, 0, what[f]);
        }
    }
    return n;
}

const conf_scene conf_scenes_hard2[] = {
    { .name = "hard_nan_inf_args", .width = 64, .height = 32, .frames = 12, .draw = draw_nan_inf, .spec_probes = probes_nan_inf,
      .desc = "NaN / +Inf in a vertex, normal, colour, modelview element, light, material; a valid point after each" },
    { .name = "hard_normal_magnitudes", .width = 96, .height = 32, .frames = 2, .draw = draw_normals, .spec_probes = probes_normals,
      .desc = "zero, denormal (1e-40), tiny, unit, huge (1e20..1e38) normals, facing the light and away; without / with GL_NORMALIZE",
      .mesa_note = "GL_NORMALIZE of a normal whose squared length leaves float range (|n| < ~1e-19 or > ~1.8e19): "
                   "RSQ in float with denormals flushed gives no diffuse/specular; the spec normalises it" },
    { .name = "hard_singular_points", .width = 64, .height = 32, .frames = 4, .draw = draw_singular, .spec_probes = probes_singular,
      .desc = "lit points under glScalef(1,1,0) (singular) without / with GL_NORMALIZE, glScalef(1,1,1e-20) with / without",
      .mesa_note = "glScalef(1,1,1e-20) + GL_NORMALIZE: the inverse-transpose normal (x, y, 1e20 z) overflows RSQ's float "
                   "squared length: no diffuse/specular where the spec's unit normal faces the light" },
    { .name = "hard_w_sign", .width = 64, .height = 64, .frames = 5, .draw = draw_w, .spec_probes = probes_w,
      .desc = "triangles with all w = -1 / one w < 0 / w = 1e-7 / w = 0 / w = 1e-30, identity matrices, spec coverage probes" },
    { .name = "hard_coord_range", .width = 64, .height = 64, .frames = 4, .draw = draw_coords, .spec_probes = probes_coords,
      .desc = "1e30 x glScalef(1e-30) / 1e-30 and 1e30 coordinates under matching glOrtho / vertices at +-1e30 window units" },
    { .name = "hard_fan_100k", .width = 80, .height = 80, .frames = 2, .draw = draw_fan, .spec_probes = probes_fan,
      .desc = "GL_TRIANGLE_FAN of 100000 slivers around one point (off / on a pixel centre), additive: every pixel once" },
    { .name = "hard_mesh_once", .width = 128, .height = 128, .frames = 3, .draw = draw_mesh, .spec_probes = probes_mesh,
      .desc = "random 12x12 mesh, shuffled, random winding, additive: every pixel once (free / on pixel centres / between subpixels)" },
    { .name = "hard_depth_extremes", .width = 64, .height = 32, .frames = 5, .draw = draw_depth, .spec_probes = probes_depth,
      .desc = "glDepthRange(1e-4,1e6) / (-5,1e6) / (0.75,1e-4) clamped; frustum near/far 1e-4..1e6 and 1e-4..2e-4; depth probes" },
    { .name = "hard_exponent_128", .width = 96, .height = 32, .frames = 2, .draw = draw_s128, .spec_probes = probes_s128,
      .desc = "spot exponent 128 (cos 0.9998..0.99) and shininess 128 (n.h 1..0.98)" },
    { .name = "hard_att_approach", .width = 96, .height = 32, .frames = 2, .draw = draw_att, .spec_probes = probes_att,
      .desc = "attenuated light 1 .. 1e-7 above each vertex: ambient / diffuse, att -> 1/k0" },
    { .name = "hard_light_opposite", .width = 64, .height = 32, .frames = 3, .draw = draw_opp, .spec_probes = probes_opp,
      .desc = "light from straight behind (directional / positional), infinite viewer: h = 0; local viewer" },
    { .name = "hard_color_sums_points", .width = 64, .height = 32, .frames = 4, .draw = draw_sums, .spec_probes = probes_sums,
      .desc = "colour sums far above 1, negative lights, separate specular over 1, negative ambient x negative light" },
    CONF_END
};
