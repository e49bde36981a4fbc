/* The GL spec's lighting equations (OpenGL 2.1 §2.14.1, restated in
 * ../shared/research/spec-and-hard-cases.md §3.3), evaluated in double precision
 * for the "Mesa deviates" checks (conf_scene.spec_probes).
 *
 * A conf_sl holds one complete lighting state in the floats GL receives.
 * conf_sl_apply() sends it to GL (with the modelview at identity, so positions
 * and spot directions are eye coordinates); conf_sl_color() computes what the
 * spec says a vertex lit by it looks like. Both read the same struct, so the
 * scene and its expected values cannot drift apart.
 *
 * This file is written from the spec text only: it shares no code with fixedgl
 * and does not model any of Mesa's operation orders. */
#ifndef CONF_SPEC_EQ_H
#define CONF_SPEC_EQ_H

#include "conf_scene.h"

typedef struct conf_sl_light {
    int enabled;
    float ambient[4], diffuse[4], specular[4];
    float position[4];   /* eye coordinates */
    float spot_dir[3];   /* eye coordinates */
    float spot_exponent, spot_cutoff;
    float k0, k1, k2;    /* constant, linear, quadratic attenuation */
} conf_sl_light;

typedef struct conf_sl_material {
    float ambient[4], diffuse[4], specular[4], emission[4];
    float shininess;
} conf_sl_material;

typedef struct conf_sl {
    conf_sl_light light[8];
    conf_sl_material front, back;
    float model_ambient[4];
    int local_viewer, two_side, separate_specular;
} conf_sl;

/* GL's initial lighting state (Table 2.10): light 0 white diffuse/specular,
 * lights 1..7 black, all disabled. */
void conf_sl_defaults(conf_sl *s);
/* Convenience: every light disabled and black, scene ambient 0, material black
 * (alpha 1), shininess 0: a blank slate for a probe scene. */
void conf_sl_blank(conf_sl *s);

/* Enables GL_LIGHTING and sends the whole state. Call with the modelview at identity. */
void conf_sl_apply(const conf_sl *s);

/* The spec's colour of a vertex at eye position v (w = 1) with eye-space normal n
 * (used as given: the caller passes the transformed, normalised normal), for the
 * front face (back = 0) or the back face (back = 1: -n and the back material).
 * out = the colour that reaches the fragment: primary and secondary clamped to
 * [0,1] per vertex (§2.14.6), then the colour sum (§3.9) and its clamp.
 * Where the spec leaves a term undefined (a light exactly at the vertex makes
 * VP undefined; h = 0) that term is taken as 0: probes must not depend on it
 * (give such a light black diffuse and specular colours). */
void conf_sl_color(const conf_sl *s, const double v[3], const double n[3], int back, double out[4]);

/* RNE(clamp(c) * 255): the spec's conversion to 8 bits (§2.14.9), in double. */
int conf_sl_unorm8(double c);

/* Appends a probe to out[*count] if there is room. */
void conf_probe_add(conf_probe *out, int *count, int max, int frame, int x, int y, const double rgba[4],
                    int deviates, const char *what);

/* The hard-case suite's probes (conf_probe.kind, see conf_scene.h):
 * conf_probe_range: the spec leaves the value undefined; every side must stay within [lo, hi].
 * conf_probe_any: the same with [0,1]: only "no crash, deterministic, same GL errors" is asked.
 * conf_probe_count: additive coverage count, `step_red` added to red per hit: no pixel of the
 *   frame hit twice, every pixel of [x0,x1) x [y0,y1) (window coordinates) hit exactly once. */
void conf_probe_range(conf_probe *out, int *count, int max, int frame, int x, int y, const double lo[4],
                      const double hi[4], const char *what);
void conf_probe_any(conf_probe *out, int *count, int max, int frame, int x, int y, const char *what);
void conf_probe_count(conf_probe *out, int *count, int max, int frame, double step_red, int x0, int y0, int x1, int y1,
                      const char *what);
/* conf_probe_depth: the window depth at (x, y) must lie in [zlo, zhi] on every side. */
void conf_probe_depth(conf_probe *out, int *count, int max, int frame, int x, int y, double zlo, double zhi, const char *what);

#endif
