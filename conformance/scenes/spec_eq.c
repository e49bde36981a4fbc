#include "spec_eq.h"

#include <GL/gl.h>
#include <math.h>
#include <string.h>

static void set4(float d[4], float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}

void conf_sl_defaults(conf_sl *s)
{
    memset(s, 0, sizeof *s);
    for (int i = 0; i < 8; ++i) {
        conf_sl_light *l = &s->light[i];
        set4(l->ambient, 0, 0, 0, 1);
        if (i == 0) {
            set4(l->diffuse, 1, 1, 1, 1);
            set4(l->specular, 1, 1, 1, 1);
        } else {
            set4(l->diffuse, 0, 0, 0, 1);
            set4(l->specular, 0, 0, 0, 1);
        }
        set4(l->position, 0, 0, 1, 0);
        l->spot_dir[0] = 0; l->spot_dir[1] = 0; l->spot_dir[2] = -1;
        l->spot_exponent = 0;
        l->spot_cutoff = 180;
        l->k0 = 1; l->k1 = 0; l->k2 = 0;
    }
    conf_sl_material *m[2] = { &s->front, &s->back };
    for (int f = 0; f < 2; ++f) {
        set4(m[f]->ambient, 0.2f, 0.2f, 0.2f, 1);
        set4(m[f]->diffuse, 0.8f, 0.8f, 0.8f, 1);
        set4(m[f]->specular, 0, 0, 0, 1);
        set4(m[f]->emission, 0, 0, 0, 1);
        m[f]->shininess = 0;
    }
    set4(s->model_ambient, 0.2f, 0.2f, 0.2f, 1);
}

void conf_sl_blank(conf_sl *s)
{
    conf_sl_defaults(s);
    set4(s->light[0].diffuse, 0, 0, 0, 1);
    set4(s->light[0].specular, 0, 0, 0, 1);
    conf_sl_material *m[2] = { &s->front, &s->back };
    for (int f = 0; f < 2; ++f) {
        set4(m[f]->ambient, 0, 0, 0, 1);
        set4(m[f]->diffuse, 0, 0, 0, 1);
    }
    set4(s->model_ambient, 0, 0, 0, 1);
}

void conf_sl_apply(const conf_sl *s)
{
    glEnable(GL_LIGHTING);
    for (int i = 0; i < 8; ++i) {
        const conf_sl_light *l = &s->light[i];
        GLenum L = (GLenum)(GL_LIGHT0 + i);
        if (l->enabled) glEnable(L); else glDisable(L);
        glLightfv(L, GL_AMBIENT, l->ambient);
        glLightfv(L, GL_DIFFUSE, l->diffuse);
        glLightfv(L, GL_SPECULAR, l->specular);
        glLightfv(L, GL_POSITION, l->position);
        glLightfv(L, GL_SPOT_DIRECTION, l->spot_dir);
        glLightf(L, GL_SPOT_EXPONENT, l->spot_exponent);
        glLightf(L, GL_SPOT_CUTOFF, l->spot_cutoff);
        glLightf(L, GL_CONSTANT_ATTENUATION, l->k0);
        glLightf(L, GL_LINEAR_ATTENUATION, l->k1);
        glLightf(L, GL_QUADRATIC_ATTENUATION, l->k2);
    }
    const conf_sl_material *m[2] = { &s->front, &s->back };
    const GLenum face[2] = { GL_FRONT, GL_BACK };
    for (int f = 0; f < 2; ++f) {
        glMaterialfv(face[f], GL_AMBIENT, m[f]->ambient);
        glMaterialfv(face[f], GL_DIFFUSE, m[f]->diffuse);
        glMaterialfv(face[f], GL_SPECULAR, m[f]->specular);
        glMaterialfv(face[f], GL_EMISSION, m[f]->emission);
        glMaterialf(face[f], GL_SHININESS, m[f]->shininess);
    }
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->local_viewer ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->two_side ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, s->separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
}

/* ---- the equations, in double ------------------------------------------------------ */

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* a ⊙ b = max(a·b, 0) */
static double odot(const double a[3], const double b[3])
{
    double d = dot3(a, b);
    return d > 0.0 ? d : 0.0;
}

/* unit vector; the zero vector stays zero (the spec leaves it undefined, see the header) */
static void unit3(double v[3])
{
    double l = sqrt(dot3(v, v));
    if (l > 0.0) { v[0] /= l; v[1] /= l; v[2] /= l; }
}

/* x^y with 0^0 = 1 (§2.1.1); C's pow already does that */
static double spec_pow(double x, double y) { return pow(x, y); }

/* cos of the cutoff in degrees, exact at the angles where the float/double value of
 * pi/2 etc. would otherwise move the boundary (cos 90 = 0, cos 60 = 1/2, cos 0 = 1) */
static double cos_deg(double a)
{
    if (a == 90.0) return 0.0;
    if (a == 60.0) return 0.5;
    if (a == 0.0) return 1.0;
    return cos(a * 3.14159265358979323846 / 180.0);
}

static double clamp01(double c) { return c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c); }

void conf_sl_color(const conf_sl *s, const double v[3], const double n_in[3], int back, double out[4])
{
    const conf_sl_material *m = back ? &s->back : &s->front;
    const double sign = back ? -1.0 : 1.0;
    const double n[3] = { sign * n_in[0], sign * n_in[1], sign * n_in[2] };
    double pri[3], sec[3] = { 0, 0, 0 };
    /* e_cm + a_cm * a_cs */
    for (int c = 0; c < 3; ++c) pri[c] = (double)m->emission[c] + (double)m->ambient[c] * (double)s->model_ambient[c];
    for (int i = 0; i < 8; ++i) {
        const conf_sl_light *l = &s->light[i];
        if (!l->enabled) continue;
        const double pw = l->position[3];
        double vp[3], pv[3], dist = 0.0;
        if (pw != 0.0) {
            for (int c = 0; c < 3; ++c) vp[c] = (double)l->position[c] / pw - v[c];
            dist = sqrt(dot3(vp, vp));
            unit3(vp);
            for (int c = 0; c < 3; ++c) pv[c] = -vp[c];
        } else {
            /* P at infinity: VP is P's direction, P V is minus it */
            for (int c = 0; c < 3; ++c) vp[c] = l->position[c];
            unit3(vp);
            for (int c = 0; c < 3; ++c) pv[c] = -vp[c];
        }
        /* att_i (eq. 2.4) */
        double att = 1.0;
        if (pw != 0.0) att = 1.0 / ((double)l->k0 + (double)l->k1 * dist + (double)l->k2 * dist * dist);
        /* spot_i (eq. 2.5) */
        double spot = 1.0;
        if (l->spot_cutoff != 180.0f) {
            double sd[3] = { l->spot_dir[0], l->spot_dir[1], l->spot_dir[2] };
            unit3(sd);
            double t = odot(pv, sd);
            spot = (t >= cos_deg(l->spot_cutoff)) ? spec_pow(t, l->spot_exponent) : 0.0;
        }
        /* h_i (eq. 2.3) */
        double h[3];
        if (s->local_viewer) {
            double ve[3] = { -v[0], -v[1], -v[2] };
            unit3(ve);
            for (int c = 0; c < 3; ++c) h[c] = vp[c] + ve[c];
        } else {
            h[0] = vp[0]; h[1] = vp[1]; h[2] = vp[2] + 1.0;
        }
        unit3(h);
        const double nl = odot(n, vp);
        const double f = dot3(n, vp) > 0.0 ? 1.0 : 0.0; /* eq. 2.2 */
        const double sp = f * spec_pow(odot(n, h), m->shininess);
        for (int c = 0; c < 3; ++c) {
            double a = (double)m->ambient[c] * (double)l->ambient[c];
            double d = nl * (double)m->diffuse[c] * (double)l->diffuse[c];
            double z = sp * (double)m->specular[c] * (double)l->specular[c];
            if (s->separate_specular) {
                pri[c] += att * spot * (a + d);
                sec[c] += att * spot * z;
            } else {
                pri[c] += att * spot * (a + d + z);
            }
        }
    }
    for (int c = 0; c < 3; ++c) out[c] = clamp01(clamp01(pri[c]) + clamp01(sec[c]));
    out[3] = clamp01((double)m->diffuse[3]);
}

int conf_sl_unorm8(double c) { return (int)nearbyint(clamp01(c) * 255.0); }

void conf_probe_add(conf_probe *out, int *count, int max, int frame, int x, int y, const double rgba[4],
                    int deviates, const char *what)
{
    if (*count >= max) return;
    conf_probe *p = &out[(*count)++];
    memset(p, 0, sizeof *p); /* kind CONF_PROBE_SPEC, no envelope, no count rectangle */
    p->frame = frame;
    p->x = x;
    p->y = y;
    for (int c = 0; c < 4; ++c) p->rgba[c] = rgba[c];
    p->deviates = deviates;
    p->what = what;
}

void conf_probe_range(conf_probe *out, int *count, int max, int frame, int x, int y, const double lo[4],
                      const double hi[4], const char *what)
{
    if (*count >= max) return;
    conf_probe *p = &out[(*count)++];
    memset(p, 0, sizeof *p);
    p->kind = CONF_PROBE_RANGE;
    p->frame = frame;
    p->x = x;
    p->y = y;
    for (int c = 0; c < 4; ++c) {
        p->rgba[c] = lo[c];
        p->hi[c] = hi[c];
    }
    p->what = what;
}

void conf_probe_any(conf_probe *out, int *count, int max, int frame, int x, int y, const char *what)
{
    static const double lo[4] = { 0, 0, 0, 0 }, hi[4] = { 1, 1, 1, 1 };
    conf_probe_range(out, count, max, frame, x, y, lo, hi, what);
}

void conf_probe_count(conf_probe *out, int *count, int max, int frame, double step_red, int x0, int y0, int x1, int y1,
                      const char *what)
{
    if (*count >= max) return;
    conf_probe *p = &out[(*count)++];
    memset(p, 0, sizeof *p);
    p->kind = CONF_PROBE_COUNT;
    p->frame = frame;
    p->x = x0;
    p->y = y0;
    p->x1 = x1;
    p->y1 = y1;
    p->rgba[0] = step_red;
    p->what = what;
}

void conf_probe_depth(conf_probe *out, int *count, int max, int frame, int x, int y, double zlo, double zhi, const char *what)
{
    if (*count >= max) return;
    conf_probe *p = &out[(*count)++];
    memset(p, 0, sizeof *p);
    p->kind = CONF_PROBE_DEPTH;
    p->frame = frame;
    p->x = x;
    p->y = y;
    p->rgba[0] = zlo;
    p->hi[0] = zhi;
    p->what = what;
}
