/* "Mesa deviates" scenes (spec-and-hard-cases.md §4, mesa-reference.md §3.3): the
 * cases where the reference departs from the GL spec's equations. Each scene is
 * compared with llvmpipe like every other (fixedgl's default mode must reproduce
 * the deviation bit for bit) and, through .spec_probes, fixedgl's spec mode is
 * checked against the spec equations evaluated in double (spec_eq.c) at probe
 * pixels.
 *
 * The probes are big GL_POINTS (size 7): a point's pixels carry its vertex colour
 * unchanged, so the probe reads the lighting result of one vertex. The modelview
 * is the identity, so the light positions and spot directions given here are eye
 * coordinates; glOrtho maps eye (x, y) to window (x, y). Control probes (where
 * Mesa agrees with the spec) check the equations themselves against the reference. */
#include "common.h"
#include "spec_eq.h"

#include <math.h>

typedef struct pt {
    float x, y, z;     /* eye = window coordinates; the point lands on pixel (floor x, floor y) */
    float n[3];        /* eye-space normal (unit) */
    int deviates;      /* Mesa differs from the spec here */
    const char *what;
} pt;

#define MAXPT 16
typedef struct case_set {
    conf_sl sl;
    pt p[MAXPT];
    int n;
    int line_mode_tris; /* hard_two_side_zero_area: triangles instead of points */
} case_set;

static void add_pt(case_set *c, float x, float y, float z, float nx, float ny, float nz, int dev, const char *what)
{
    if (c->n >= MAXPT) return;
    pt *p = &c->p[c->n++];
    p->x = x; p->y = y; p->z = z;
    p->n[0] = nx; p->n[1] = ny; p->n[2] = nz;
    p->deviates = dev;
    p->what = what;
}

static void set4(float d[4], float a, float b, float c, float e) { d[0] = a; d[1] = b; d[2] = c; d[3] = e; }

/* normal pointing from (x,y,z) to the light position (unit, float) */
static void toward(const float lp[4], float x, float y, float z, float n[3])
{
    double d[3] = { lp[0] - x, lp[1] - y, lp[2] - z };
    double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    n[0] = (float)(d[0] / l); n[1] = (float)(d[1] / l); n[2] = (float)(d[2] / l);
}

static void draw_case(const case_set *c, int w, int h)
{
    conf_begin(w, h);
    conf_clear8(20, 20, 30, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    conf_sl_apply(&c->sl);
    glPointSize(7.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < c->n; ++i) {
        glNormal3fv(c->p[i].n);
        glVertex3f(c->p[i].x, c->p[i].y, c->p[i].z);
    }
    glEnd();
    glPointSize(1.0f);
}

static int probe_case(const case_set *c, int frame, conf_probe *out, int *count, int max)
{
    for (int i = 0; i < c->n; ++i) {
        const pt *p = &c->p[i];
        const double v[3] = { p->x, p->y, p->z }, n[3] = { p->n[0], p->n[1], p->n[2] };
        double rgba[4];
        conf_sl_color(&c->sl, v, n, 0, rgba); /* points always take the front colour */
        conf_probe_add(out, count, max, frame, (int)p->x, (int)p->y, rgba, p->deviates, p->what);
    }
    return *count;
}

/* ---- shininess 0 with an attenuated / spot light ---------------------------------------- */
/* Mesa: specular weight nl^nl * att (the LIT exponent register holds nl); spec: 1 * att. */

static void case_shin0(int frame, case_set *c)
{
    c->n = 0;
    conf_sl *s = &c->sl;
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    set4(l->specular, 1.0f, 0.85f, 0.65f, 1);
    set4(s->front.specular, 1, 1, 1, 1);
    s->front.shininess = 0.0f;
    if (frame == 0) { /* positional light, constant attenuation 2.5 (att = 0.4 at any distance) */
        set4(l->position, 64.5f, 40.5f, 60.0f, 1.0f);
        l->k0 = 2.5f;
    } else if (frame == 1) { /* spot light, no distance attenuation */
        set4(l->position, 64.0f, 32.0f, 60.0f, 1.0f);
        l->spot_cutoff = 45.0f;
        l->spot_exponent = 1.0f;
    } else { /* directional light with a spot cone (Mesa's key counts it as attenuated) */
        set4(l->position, 0.0f, 0.8660254f, 0.5f, 0.0f);
        l->spot_dir[0] = 0.0f; l->spot_dir[1] = -0.8660254f; l->spot_dir[2] = -0.5f;
        l->spot_cutoff = 89.0f;
    }
    static const float ang[5] = { 20.0f, 40.0f, 60.0f, 75.0f, 120.0f };
    for (int i = 0; i < 5; ++i) {
        float x = 16.0f + 24.0f * (float)i + 0.5f, y = 16.5f;
        float a = ang[i] * 3.14159265f / 180.0f;
        /* tilt the normal away from the light direction by ang about the y axis */
        float n[3];
        if (frame == 2) { n[0] = sinf(a); n[1] = 0; n[2] = cosf(a); }
        else {
            toward(l->position, x, y, 0.0f, n);
            float nx = n[0] * cosf(a) + n[2] * sinf(a), nz = -n[0] * sinf(a) + n[2] * cosf(a);
            n[0] = nx; n[2] = nz;
        }
        add_pt(c, x, y, 0.0f, n[0], n[1], n[2], i < 4, i < 4 ? "shininess 0, 0 < n.l < 1" : "n.l < 0 (control)");
    }
    /* n.l = 1 exactly: 1^1 = 1, Mesa agrees */
    if (frame == 0) add_pt(c, 64.5f, 40.5f, 0.0f, 0, 0, 1, 0, "n.l = 1 under the light: 1^1 = 1 (control)");
}

static void draw_shin0(int frame, int w, int h)
{
    case_set c;
    case_shin0(frame, &c);
    draw_case(&c, w, h);
}

static int probes_shin0(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    case_set c;
    for (int f = 0; f < 3; ++f) {
        case_shin0(f, &c);
        probe_case(&c, f, out, &n, max);
    }
    return n;
}

/* ---- pow(0,0) in the specular term ----------------------------------------------------- */
/* Front shininess 0 but back shininess 10 (two-sided): the full LIT runs with exponent 0,
 * and llvmpipe's pow(0, 0) is 0. With a local viewer and n.l > 0, n.h < 0 the spec's
 * (n ⊙ h)^0 = 0^0 = 1. */

static void case_pow00(case_set *c)
{
    c->n = 0;
    conf_sl *s = &c->sl;
    conf_sl_blank(s);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    set4(l->position, 0.1f, 0.0f, 0.995f, 0.0f);
    set4(l->specular, 0.85f, 0.8f, 1.0f, 1);
    set4(s->front.specular, 1, 1, 1, 1);
    set4(s->back.specular, 1, 1, 1, 1);
    s->front.shininess = 0.0f;
    s->back.shininess = 10.0f;
    s->two_side = 1;
    s->local_viewer = 1;
    for (int i = 0; i < 4; ++i) /* normal +x: the eye (at the origin) is on the -x side */
        add_pt(c, 24.5f + 24.0f * (float)i, 40.5f, 0.0f, 1, 0, 0, 1, "n.l > 0, n.h < 0: 0^0");
    add_pt(c, 24.5f, 16.5f, 0.0f, 0, 0, 1, 0, "n.h > 0: x^0 = 1 (control)");
    add_pt(c, 48.5f, 16.5f, 0.0f, 0.6f, 0, 0.8f, 0, "n.h > 0: x^0 = 1 (control)");
    add_pt(c, 72.5f, 16.5f, 0.0f, -1, 0, 0, 0, "n.l < 0 (control)");
}

static void draw_pow00(int frame, int w, int h)
{
    (void)frame;
    case_set c;
    case_pow00(&c);
    draw_case(&c, w, h);
}

static int probes_pow00(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    case_set c;
    case_pow00(&c);
    return probe_case(&c, 0, out, &n, max);
}

/* ---- spot cone boundary ------------------------------------------------------------------ */
/* Mesa's cone test is strict (cos_cutoff < dot); the spec's includes the boundary.
 * Frame 0: cutoff 90, exponent 0, vertices exactly level with the light (dot = 0).
 * Frame 1: cutoff 0, each of four lights exactly above one vertex (dot = 1). */

static void case_spot_boundary(int frame, case_set *c)
{
    c->n = 0;
    conf_sl *s = &c->sl;
    conf_sl_blank(s);
    set4(s->front.diffuse, 1, 1, 1, 1);
    if (frame == 0) {
        conf_sl_light *l = &s->light[0];
        l->enabled = 1;
        set4(l->position, 64.0f, 32.0f, 10.0f, 1.0f);
        set4(l->diffuse, 0.85f, 0.65f, 0.35f, 1);
        l->spot_cutoff = 90.0f;
        l->spot_exponent = 0.0f;
        static const float xs[4] = { 16.5f, 40.5f, 88.5f, 112.5f };
        for (int i = 0; i < 4; ++i) {
            float n[3];
            toward(l->position, xs[i], 32.5f, 10.0f, n);
            add_pt(c, xs[i], 32.5f, 10.0f, n[0], n[1], n[2], 1, "cutoff 90: vertex level with the light");
        }
        for (int i = 0; i < 2; ++i) {
            float n[3], x = i ? 76.5f : 52.5f;
            toward(l->position, x, 14.5f, 0.0f, n);
            add_pt(c, x, 14.5f, 0.0f, n[0], n[1], n[2], 0, "cutoff 90: inside the cone (control)");
        }
    } else {
        static const float col[4][3] = { { 0.85f, 0.2f, 0.2f }, { 0.2f, 0.85f, 0.35f }, { 0.35f, 0.4f, 0.85f }, { 0.8f, 0.8f, 0.6f } };
        for (int i = 0; i < 4; ++i) {
            conf_sl_light *l = &s->light[i];
            float x = 16.5f + 32.0f * (float)i;
            l->enabled = 1;
            set4(l->position, x, 40.5f, 4.0f, 1.0f); /* exactly 4 above the vertex: VP = (0,0,1) exactly */
            set4(l->diffuse, col[i][0], col[i][1], col[i][2], 1);
            l->spot_cutoff = 0.0f;
            l->spot_exponent = 0.0f;
            add_pt(c, x, 40.5f, 0.0f, 0, 0, 1, 1, "cutoff 0: vertex exactly on the axis");
            add_pt(c, x + 6.0f, 16.5f, 0.0f, 0, 0, 1, 0, "cutoff 0: off the axis (control)");
        }
    }
}

static void draw_spot_boundary(int frame, int w, int h)
{
    case_set c;
    case_spot_boundary(frame, &c);
    draw_case(&c, w, h);
}

static int probes_spot_boundary(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    case_set c;
    for (int f = 0; f < 2; ++f) {
        case_spot_boundary(f, &c);
        probe_case(&c, f, out, &n, max);
    }
    return n;
}

/* ---- spot cutoff 90, exponent 0, vertices behind the light -------------------------------- */
/* Read literally, eq. 2.5 clamps the dot product (⊙) before the cone test, so with
 * cutoff 90 a vertex behind the light has 0 >= cos 90 and spot = 0^0 = 1. Mesa: 0. */

static void case_spot_behind(case_set *c)
{
    c->n = 0;
    conf_sl *s = &c->sl;
    conf_sl_blank(s);
    set4(s->front.diffuse, 1, 1, 1, 1);
    conf_sl_light *l = &s->light[0];
    l->enabled = 1;
    set4(l->position, 64.0f, 32.0f, 10.0f, 1.0f);
    set4(l->diffuse, 0.35f, 0.8f, 0.85f, 1);
    l->spot_cutoff = 90.0f;
    l->spot_exponent = 0.0f;
    static const float xs[4] = { 16.5f, 48.5f, 80.5f, 112.5f };
    for (int i = 0; i < 4; ++i) {
        float n[3];
        toward(l->position, xs[i], 44.5f, 30.0f, n);
        add_pt(c, xs[i], 44.5f, 30.0f, n[0], n[1], n[2], 1, "cutoff 90: vertex behind the light");
    }
    for (int i = 0; i < 2; ++i) {
        float n[3], x = i ? 80.5f : 48.5f;
        toward(l->position, x, 14.5f, 0.0f, n);
        add_pt(c, x, 14.5f, 0.0f, n[0], n[1], n[2], 0, "cutoff 90: in front of the light (control)");
    }
}

static void draw_spot_behind(int frame, int w, int h)
{
    (void)frame;
    case_set c;
    case_spot_behind(&c);
    draw_case(&c, w, h);
}

static int probes_spot_behind(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    case_set c;
    case_spot_behind(&c);
    return probe_case(&c, 0, out, &n, max);
}

/* ---- attenuated light exactly at the vertex ------------------------------------------------ */
/* Mesa: d = 0 gives rsq(0) * sqrt(0) = inf * 0 = NaN in the attenuation, and the clamped NaN
 * is 255. The spec: att = 1/k0 at d = 0. Only the ambient term is lit (VP is undefined at d = 0). */

static void case_at_vertex(int frame, case_set *c)
{
    c->n = 0;
    conf_sl *s = &c->sl;
    conf_sl_blank(s);
    set4(s->front.ambient, 1, 1, 1, 1);
    conf_sl_light *l0 = &s->light[0], *l1 = &s->light[1];
    l0->enabled = l1->enabled = 1;
    set4(l0->position, 24.5f, 40.5f, 0.0f, 1.0f);
    set4(l1->position, 72.5f, 40.5f, 0.0f, 1.0f);
    if (frame == 0) { /* constant attenuation only: att = 0.4 everywhere */
        set4(l0->ambient, 0.8f, 0.6f, 0.4f, 1);
        set4(l1->ambient, 0.2f, 0.3f, 0.1f, 1);
        l0->k0 = l1->k0 = 2.5f;
    } else { /* linear attenuation: att = 1 at the light */
        set4(l0->ambient, 0.55f, 0.3f, 0.2f, 1);
        set4(l1->ambient, 0.1f, 0.25f, 0.35f, 1);
        l0->k1 = l1->k1 = 0.05f;
    }
    add_pt(c, 24.5f, 40.5f, 0.0f, 0, 0, 1, 1, "light 0 exactly at the vertex");
    add_pt(c, 72.5f, 40.5f, 0.0f, 0, 0, 1, 1, "light 1 exactly at the vertex");
    add_pt(c, 24.5f, 14.5f, 0.0f, 0, 0, 1, 0, "both lights at a distance (control)");
    add_pt(c, 104.5f, 24.5f, 0.0f, 0, 0, 1, 0, "both lights at a distance (control)");
}

static void draw_at_vertex(int frame, int w, int h)
{
    case_set c;
    case_at_vertex(frame, &c);
    draw_case(&c, w, h);
}

static int probes_at_vertex(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    case_set c;
    for (int f = 0; f < 2; ++f) {
        case_at_vertex(f, &c);
        probe_case(&c, f, out, &n, max);
    }
    return n;
}

/* ---- two-sided lighting on zero-area triangles ---------------------------------------------- */
/* Eq. 2.6: a <= 0 selects the back colour (CCW front faces), so a collinear triangle is
 * back-facing. Mesa culls it as a back face but colours it with the front colour. Drawn in
 * GL_LINE mode (a filled zero-area triangle covers nothing); light 0 lights the front
 * (normal +z), light 1 the back, so the two colours are distinct. */

static void zero_area_state(conf_sl *s)
{
    conf_sl_blank(s);
    s->two_side = 1;
    set4(s->front.diffuse, 0.15f, 0.8f, 0.2f, 1);
    set4(s->back.diffuse, 0.85f, 0.35f, 0.15f, 1);
    conf_sl_light *l0 = &s->light[0], *l1 = &s->light[1];
    l0->enabled = l1->enabled = 1;
    set4(l0->position, 0, 0, 1, 0);
    set4(l1->position, 0, 0, -1, 0);
    set4(l0->diffuse, 1, 1, 1, 1);
    set4(l1->diffuse, 1, 1, 1, 1);
}

/* triangle vertices (x, y) per row; rows 0: zero area, 1: CCW (front), 2: CW (back) */
static const float za_tri[3][3][2] = {
    { { 8.5f, 40.5f }, { 60.5f, 40.5f }, { 120.5f, 40.5f } },
    { { 8.5f, 8.5f }, { 50.5f, 8.5f }, { 29.5f, 28.5f } },
    { { 70.5f, 8.5f }, { 91.5f, 28.5f }, { 112.5f, 8.5f } },
};

static void draw_zero_area(int frame, int w, int h)
{
    (void)frame;
    conf_sl s;
    zero_area_state(&s);
    conf_begin(w, h);
    conf_clear8(20, 20, 30, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    conf_sl_apply(&s);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 3; ++t)
        for (int k = 0; k < 3; ++k) glVertex2f(za_tri[t][k][0], za_tri[t][k][1]);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static int probes_zero_area(int w, int h, conf_probe *out, int max)
{
    (void)w; (void)h;
    int n = 0;
    conf_sl s;
    zero_area_state(&s);
    const double v[3] = { 30, 40, 0 }, nz[3] = { 0, 0, 1 };
    double back[4], front[4];
    conf_sl_color(&s, v, nz, 1, back);
    conf_sl_color(&s, v, nz, 0, front);
    conf_probe_add(out, &n, max, 0, 30, 40, back, 1, "zero-area triangle: back colour (a = 0)");
    conf_probe_add(out, &n, max, 0, 90, 40, back, 1, "zero-area triangle: back colour (a = 0)");
    conf_probe_add(out, &n, max, 0, 30, 8, front, 0, "CCW triangle edge: front (control)");
    conf_probe_add(out, &n, max, 0, 91, 8, back, 0, "CW triangle edge: back (control)");
    return n;
}

const conf_scene conf_scenes_deviations[] = {
    { .name = "dev_shininess0_att", .width = 128, .height = 48, .frames = 3, .draw = draw_shin0,
      .desc = "shininess 0 with a positional light kc = 2.5 / a spot light / a directional spot light; specular only",
      .mesa_note = "shininess 0 with an attenuated or spot light: Mesa's specular weight is (n.l)^(n.l) * att, "
                   "the spec's (n.h)^0 = 1 times att",
      .spec_probes = probes_shin0 },
    { .name = "dev_pow00", .width = 128, .height = 56, .draw = draw_pow00,
      .desc = "two-sided, local viewer, front shininess 0 and back 10: specular where n.l > 0 and n.h < 0",
      .mesa_note = "pow(0,0): the full LIT runs with exponent 0 and llvmpipe's pow(0,0) is 0; the spec's 0^0 is 1",
      .spec_probes = probes_pow00 },
    { .name = "dev_spot_boundary", .width = 128, .height = 56, .frames = 2, .draw = draw_spot_boundary,
      .desc = "spot cone boundary: cutoff 90 with vertices level with the light (dot 0), cutoff 0 on the axis (dot 1)",
      .mesa_note = "Mesa's cone test is strict (cos cutoff < dot): a vertex exactly on the cone boundary is dark; "
                   "the spec's test is >=",
      .spec_probes = probes_spot_boundary },
    { .name = "dev_spot90_behind", .width = 128, .height = 56, .draw = draw_spot_behind,
      .desc = "spot cutoff 90, exponent 0: vertices behind the light (dot < 0) and in front of it",
      .mesa_note = "eq. 2.5 read literally clamps the dot product before the cone test, so with cutoff 90 a vertex "
                   "behind the light is inside with spot = 0^0 = 1; Mesa gives 0",
      .spec_probes = probes_spot_behind },
    { .name = "dev_light_at_vertex", .width = 128, .height = 56, .frames = 2, .draw = draw_at_vertex,
      .desc = "ambient-only positional lights exactly at a vertex, constant (2.5) / linear (0.05) attenuation",
      .mesa_note = "attenuated light at d = 0: Mesa's attenuation is 1/(kc*rsq(0)*sqrt(0)+...) = NaN, clamped to 255; "
                   "the spec's is 1/kc",
      .spec_probes = probes_at_vertex },
    { .name = "dev_two_side_zero_area", .width = 128, .height = 48, .draw = draw_zero_area,
      .desc = "two-sided lighting, GL_LINE mode: a zero-area triangle, a CCW and a CW triangle",
      .mesa_note = "a zero-area polygon has a = 0 <= 0, so the spec selects the back colour; Mesa uses the front colour "
                   "(and culls it as a back face)",
      .spec_probes = probes_zero_area },
    CONF_END
};
