/* conf_scene.h — the conformance suite's scene registration format (C11).
 *
 * A scene is a plain C function of legacy GL 1.x calls (no fixedgl API). The
 * same object files are linked into the reference runner (system OSMesa,
 * llvmpipe) and into the fixedgl runner (fixedgl's libOSMesa), so both sides
 * send bit-identical arguments to GL.
 *
 * Registration: every file scenes/<group>.c defines
 *
 *     const conf_scene conf_scenes_<group>[] = {
 *         { .name = "light_ambient", .width = 128, .height = 128,
 *           .draw = draw_ambient, .desc = "ambient only: ..." },
 *         { .name = "sphere_flat", .width = 256, .height = 256, .frames = 2,
 *           .draw = draw_sphere_flat, .desc = "...",
 *           .tol = { 1, 20 }, .tol_reason = "one line: why 1 step on 20 px" },
 *         CONF_END
 *     };
 *
 * and CMake generates the list that joins all groups (registry.c.in).
 *
 *  - width/height: the OSMesa buffer size (1..1024).
 *  - frames: number of frames (0 means 1). draw() is called with frame =
 *    0..frames-1 in order, once for the captured images and again for each
 *    timing repetition, so draw() must set all the state it relies on
 *    (start with conf_clear()), i.e. a frame must not depend on the previous one.
 *  - tol: { max channel delta, max pixels over that delta }; {0,0} (bit-exact)
 *    by default. Any wider tolerance needs .tol_reason (the runner rejects
 *    the registry otherwise). depth_tol / depth_tol_reason: the same for the
 *    24-bit depth values.
 *  - The clear colour used for "coverage mismatch" counting (a pixel equal to
 *    the clear colour on exactly one side) is recorded by the runner from
 *    GL_COLOR_CLEAR_VALUE after the frame, so scenes just call glClearColor.
 *  - accum_bits: optional; the accumBits passed to OSMesaCreateContextExt on both
 *    sides (default 0: no accumulation buffer, as for every scene without it).
 *  - mesa_note: optional; where Mesa is known to deviate from the GL spec on
 *    this scene, say how (shown in the report as "Mesa deviates").
 *  - spec_probes: optional ("Mesa deviates" check). Fills `out` with up to `max`
 *    probe pixels and returns how many: for each, the colour the GL spec's
 *    equations give (computed in double, see spec_eq.h), and whether Mesa is
 *    expected to deviate there (deviates = 1) or to agree (a control probe, which
 *    also checks the equations against the reference). conf_check then renders the
 *    scene a second time with FIXEDGL_MODE=spec (and, for information, =exact) and
 *    requires fixedgl's spec mode to equal the spec equations at every probe,
 *    Mesa to equal them at every control probe and to differ at every deviating
 *    one. A scene with a deviating probe needs a mesa_note. The hard-case suite
 *    adds two more kinds of probe (conf_probe.kind below).
 */
#ifndef CONF_SCENE_H
#define CONF_SCENE_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct conf_tolerance {
    int delta;  /* max per-channel |difference| that is accepted */
    int pixels; /* max number of pixels whose difference exceeds delta */
} conf_tolerance;

/* One probe pixel of a "Mesa deviates" check. */
typedef struct conf_probe {
    int frame;
    int x, y;          /* window coordinates, origin at the bottom left (GL convention) */
    double rgba[4];    /* the spec equations' colour, before clamping to [0,1] */
    int deviates;      /* 1: Mesa is known to give something else here; 0: control probe */
    const char *what;  /* short label for the report (a string literal) */
    /* The hard-case suite's probe kinds (a zero-initialised probe is CONF_PROBE_SPEC, as above):
     *  CONF_PROBE_RANGE: the spec leaves the result undefined (NaN input, singular matrix, h = 0);
     *    every side and mode must give a colour within [rgba, hi] per channel (floor/ceil to
     *    8 bits): the envelope of what the equations give for any value of the undefined term,
     *    or [0,1] when nothing is promised beyond "no crash, deterministic".
     *  CONF_PROBE_COUNT: the frame encodes a coverage count by additive blending of rgba per
     *    hit over the clear colour: every pixel of the frame must be hit at most once, and
     *    every pixel of the rectangle [x, x1) x [y, y1) exactly once (on every side and mode).
 *  CONF_PROBE_DEPTH: the pixel's window depth (24-bit value / (2^24 - 1)) must lie within
 *    [rgba[0], hi[0]] on every side and mode (the spec's depth, widened by its precision). */
    int kind;
    double hi[4];
    int x1, y1;
} conf_probe;

enum { CONF_PROBE_SPEC = 0, CONF_PROBE_RANGE = 1, CONF_PROBE_COUNT = 2, CONF_PROBE_DEPTH = 3 };

typedef int (*conf_spec_fn)(int width, int height, conf_probe *out, int max);

typedef struct conf_scene {
    const char *name;
    int width, height;
    int frames; /* 0 -> 1 */
    void (*draw)(int frame, int width, int height);
    const char *desc;
    conf_tolerance tol;
    const char *tol_reason;
    conf_tolerance depth_tol;
    const char *depth_tol_reason;
    const char *mesa_note;
    conf_spec_fn spec_probes;
    int accum_bits; /* > 0: the context has an accumulation buffer (OSMesa's accumBits); 0: none */
} conf_scene;

#define CONF_END { 0 }

/* The joined registry (generated registry.c): NULL-terminated list of groups. */
typedef struct conf_group {
    const char *name;
    const conf_scene *scenes; /* terminated by an entry with name == NULL */
} conf_group;

extern const conf_group conf_groups[];

#ifdef __cplusplus
}
#endif

#endif
