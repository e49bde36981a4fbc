// conf_runner — renders one registered conformance scene through the OSMesa API.
//
// The same source is built twice (see ../CMakeLists.txt):
//   conf_runner_osmesa   linked against the system libOSMesa (Mesa 22.3.6), modes
//                        "reference" (must be llvmpipe) and "softpipe" (second opinion)
//   conf_runner_fixedgl  linked against fixedgl's libOSMesa.so.8 (target fixedgl_osmesa),
//                        mode "fixedgl"
// This process never loads OpenImageIO (which drags libGLX/libGLdispatch in through
// OpenCV): images are written by a tiny PNG writer, and compared by conf_check.
//
// Output in --out DIR:
//   f<N>.png   RGBA8, top row first, straight (unassociated) alpha
//   f<N>.rgba  the same pixels raw (w*h*4 bytes, top row first) for a PNG round-trip check
//   f<N>.z24   "CONFZ24" '\0', uint32 LE width, uint32 LE height, then w*h uint32 LE depth
//              values (24-bit: glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) >> 8),
//              top row first
//   meta.txt   key=value lines (renderer, version, subpixel bits, timings, ...)
//
// Exit codes: 0 ok; 2 usage / harness error; 3 refused (wrong renderer or wrong library);
//             4 OSMesa/GL failure.

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "conf_scene.h"
#include "png_write.h"

#ifndef CONF_SIDE_FIXEDGL
#define CONF_SIDE_FIXEDGL 0
#endif
#ifndef CONF_SELFTEST
#define CONF_SELFTEST 0
#endif
#ifndef CONF_EXPECTED_LIB
#define CONF_EXPECTED_LIB ""
#endif

namespace {

const char *const kSide = CONF_SIDE_FIXEDGL ? "fixedgl" : "osmesa";

struct Frame {
    std::vector<unsigned char> rgba;  // top row first
    std::vector<uint32_t> depth;      // 24-bit values, top row first
    unsigned clear8[4] = {0, 0, 0, 0};
    float clearf[4] = {0, 0, 0, 0};
    GLenum first_error = GL_NO_ERROR;
    int error_count = 0;
    int readpixels_rgba_match = -1;   // -1 unknown
    int osmesa_depth_match = -1;      // -1 unavailable
    std::vector<double> ms;
};

int fail(int code, const char *fmt, const char *a = "", const char *b = "") {
    std::fprintf(stderr, "conf_runner(%s): ", kSide);
    std::fprintf(stderr, fmt, a, b);
    std::fputc('\n', stderr);
    return code;
}

std::vector<const conf_scene *> all_scenes() {
    std::vector<const conf_scene *> v;
    for (const conf_group *g = conf_groups; g->name; ++g)
        for (const conf_scene *s = g->scenes; s->name; ++s) v.push_back(s);
    return v;
}

const char *group_of(const conf_scene *sc) {
    for (const conf_group *g = conf_groups; g->name; ++g)
        for (const conf_scene *s = g->scenes; s->name; ++s)
            if (s == sc) return g->name;
    return "";
}

int frames_of(const conf_scene *s) { return s->frames > 0 ? s->frames : 1; }

// One line, no tabs/newlines (for TSV and key=value files).
std::string clean(const char *s) {
    std::string r = s ? s : "";
    for (char &c : r)
        if (c == '\t' || c == '\n' || c == '\r') c = ' ';
    return r;
}

// Registry rules: unique names of [a-z0-9_], sizes 1..1024, draw set, a reason for
// every tolerance wider than 0/0.
int check_registry() {
    int bad = 0;
    auto v = all_scenes();
    for (size_t i = 0; i < v.size(); ++i) {
        const conf_scene *s = v[i];
        std::string n = s->name;
        bool name_ok = !n.empty() && n.size() < 64;
        for (char c : n)
            if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) name_ok = false;
        if (!name_ok) { std::fprintf(stderr, "scene '%s': name must be [a-z0-9_]+\n", s->name); ++bad; }
        for (size_t j = 0; j < i; ++j)
            if (n == v[j]->name) { std::fprintf(stderr, "scene '%s': duplicate name\n", s->name); ++bad; }
        if (s->width < 1 || s->width > 1024 || s->height < 1 || s->height > 1024) {
            std::fprintf(stderr, "scene '%s': size %dx%d out of 1..1024\n", s->name, s->width, s->height); ++bad;
        }
        if (s->frames < 0 || s->frames > 64) { std::fprintf(stderr, "scene '%s': frames %d out of 0..64\n", s->name, s->frames); ++bad; }
        if (!s->draw) { std::fprintf(stderr, "scene '%s': no draw function\n", s->name); ++bad; }
        if (s->tol.delta < 0 || s->tol.pixels < 0 || s->depth_tol.delta < 0 || s->depth_tol.pixels < 0) {
            std::fprintf(stderr, "scene '%s': negative tolerance\n", s->name); ++bad;
        }
        if ((s->tol.delta || s->tol.pixels) && !(s->tol_reason && *s->tol_reason)) {
            std::fprintf(stderr, "scene '%s': tolerance %d/%d without .tol_reason\n", s->name, s->tol.delta, s->tol.pixels); ++bad;
        }
        if (s->spec_probes) {
            std::vector<conf_probe> p(256);
            int n = s->spec_probes(s->width, s->height, p.data(), (int)p.size());
            if (n <= 0 || n > (int)p.size()) { std::fprintf(stderr, "scene '%s': spec_probes returned %d\n", s->name, n); ++bad; }
            bool deviating = false;  // a probe where Mesa is said to deviate needs the scene's .mesa_note
            for (int i = 0; i < n && i < (int)p.size(); ++i) {
                const conf_probe &q = p[(size_t)i];
                if (q.kind == CONF_PROBE_SPEC && q.deviates) deviating = true;
                if (q.kind < CONF_PROBE_SPEC || q.kind > CONF_PROBE_DEPTH ||
                    (q.kind == CONF_PROBE_COUNT && (q.x1 <= q.x || q.y1 <= q.y || q.x1 > s->width || q.y1 > s->height))) {
                    std::fprintf(stderr, "scene '%s': probe %d: bad kind or count rectangle\n", s->name, i); ++bad;
                }
            }
            if (deviating && !(s->mesa_note && *s->mesa_note)) {
                std::fprintf(stderr, "scene '%s': deviating spec probes without .mesa_note\n", s->name); ++bad;
            }
            for (int i = 0; i < n && i < (int)p.size(); ++i)
                if (p[(size_t)i].frame < 0 || p[(size_t)i].frame >= frames_of(s) || p[(size_t)i].x < 0 || p[(size_t)i].x >= s->width ||
                    p[(size_t)i].y < 0 || p[(size_t)i].y >= s->height) {
                    std::fprintf(stderr, "scene '%s': probe %d outside the frames/buffer\n", s->name, i); ++bad;
                }
            // The spec leaves the direction of exact .5 ties open, and the reference's float
            // products land on either side of them: a probe must stay clear of ties.
            for (int i = 0; i < n && i < (int)p.size(); ++i)
                for (int c = 0; c < 4 && p[(size_t)i].kind == CONF_PROBE_SPEC; ++c) {
                    double v = std::min(1.0, std::max(0.0, p[(size_t)i].rgba[c])) * 255.0;
                    double fr = v - std::floor(v);
                    if (std::fabs(fr - 0.5) < 0.02) {
                        std::fprintf(stderr, "scene '%s': probe %d ('%s') channel %d = %.5f/255 is within 0.02 of a rounding tie\n",
                                     s->name, i, p[(size_t)i].what ? p[(size_t)i].what : "", c, v);
                        ++bad;
                    }
                }
        }
        if ((s->depth_tol.delta || s->depth_tol.pixels) && !(s->depth_tol_reason && *s->depth_tol_reason)) {
            std::fprintf(stderr, "scene '%s': depth tolerance %d/%d without .depth_tol_reason\n", s->name,
                         s->depth_tol.delta, s->depth_tol.pixels); ++bad;
        }
    }
    if (v.empty()) { std::fprintf(stderr, "registry is empty\n"); ++bad; }
    return bad;
}

std::string real(const std::string &p) {
    char buf[PATH_MAX];
    if (p.empty() || !realpath(p.c_str(), buf)) return p;
    return buf;
}

// Which shared object provides a symbol the way this executable binds it.
std::string provider(const char *sym) {
    void *p = dlsym(RTLD_DEFAULT, sym);
    Dl_info info;
    if (!p || !dladdr(p, &info) || !info.dli_fname) return "";
    return real(info.dli_fname);
}

bool mkdirs(const std::string &dir) {
    std::string cur;
    for (size_t i = 0; i <= dir.size(); ++i) {
        if (i == dir.size() || dir[i] == '/') {
            if (!cur.empty()) {
                struct stat st;
                if (stat(cur.c_str(), &st) != 0 && mkdir(cur.c_str(), 0777) != 0) return false;
            }
        }
        if (i < dir.size()) cur += dir[i];
    }
    return true;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

unsigned to8(float c) {  // the reference's conversion: RNE(min(1,max(0,c)) * 255) in float
    if (!(c > 0.0f)) c = 0.0f;
    if (c > 1.0f) c = 1.0f;
    return (unsigned)std::nearbyint(c * 255.0f);
}

// Read back the frame just drawn (after glFinish).
void capture(Frame &f, const unsigned char *buf, int w, int h, bool y_up, OSMesaContext ctx) {
    const size_t row = (size_t)w * 4;
    f.rgba.assign(row * (size_t)h, 0);
    for (int y = 0; y < h; ++y) {
        int src = y_up ? (h - 1 - y) : y;
        std::memcpy(&f.rgba[(size_t)y * row], buf + (size_t)src * row, row);
    }
    // Depth via glReadPixels (bottom row first), 32-bit scaled -> top 24 bits.
    std::vector<GLuint> z((size_t)w * (size_t)h, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.data());
    f.depth.assign(z.size(), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            f.depth[(size_t)y * w + x] = z[(size_t)(h - 1 - y) * w + x] >> 8;
    // Cross-checks (information only, never gating).
    std::vector<unsigned char> rp(row * (size_t)h, 0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rp.data());
    bool same = true;
    for (int y = 0; y < h && same; ++y)
        same = std::memcmp(&rp[(size_t)y * row], &f.rgba[(size_t)(h - 1 - y) * row], row) == 0;
    f.readpixels_rgba_match = same ? 1 : 0;
    using GetDepthFn = GLboolean (*)(OSMesaContext, GLint *, GLint *, GLint *, void **);
    if (auto gd = reinterpret_cast<GetDepthFn>(dlsym(RTLD_DEFAULT, "OSMesaGetDepthBuffer"))) {
        GLint dw = 0, dh = 0, bpv = 0;
        void *dp = nullptr;
        if (gd(ctx, &dw, &dh, &bpv, &dp) && dp && dw == w && dh == h && bpv == 4) {
            const uint32_t *d = static_cast<const uint32_t *>(dp);
            bool ok = true;
            for (size_t i = 0; i < z.size() && ok; ++i) ok = (d[i] & 0xffffffu) == (z[i] >> 8);
            f.osmesa_depth_match = ok ? 1 : 0;
        }
    }
}

#if CONF_SELFTEST
// Negative-control hook, compiled only into the self-test "fixedgl" runner (which is
// really the system OSMesa): CONF_PERTURB="px:X:Y:D,cov:X:Y,z:X:Y:D" alters the captured
// images (top-down x,y) before they are written, so the harness must see a difference.
void perturb(std::vector<Frame> &frames, int w, int h) {
    const char *spec = std::getenv("CONF_PERTURB");
    if (!spec || !*spec) return;
    std::string s = spec;
    size_t pos = 0;
    while (pos < s.size()) {
        size_t end = s.find(',', pos);
        if (end == std::string::npos) end = s.size();
        std::string item = s.substr(pos, end - pos);
        pos = end + 1;
        int x = 0, y = 0, d = 0;
        for (Frame &f : frames) {
            if (std::sscanf(item.c_str(), "px:%d:%d:%d", &x, &y, &d) == 3 && x >= 0 && x < w && y >= 0 && y < h) {
                unsigned char &c = f.rgba[((size_t)y * w + x) * 4];
                c = (unsigned char)std::clamp((int)c + d, 0, 255);
            } else if (std::sscanf(item.c_str(), "cov:%d:%d", &x, &y) == 2 && x >= 0 && x < w && y >= 0 && y < h) {
                unsigned char *p = &f.rgba[((size_t)y * w + x) * 4];
                bool is_clear = true;
                for (int k = 0; k < 4; ++k) is_clear = is_clear && p[k] == f.clear8[k];
                for (int k = 0; k < 4; ++k) p[k] = is_clear ? 255 : (unsigned char)f.clear8[k];
            } else if (std::sscanf(item.c_str(), "z:%d:%d:%d", &x, &y, &d) == 3 && x >= 0 && x < w && y >= 0 && y < h) {
                uint32_t &z = f.depth[(size_t)y * w + x];
                z = (uint32_t)std::clamp((long long)z + d, 0LL, 0xffffffLL);
            }
        }
    }
    std::fprintf(stderr, "conf_runner(selftest): CONF_PERTURB=%s applied\n", spec);
}
#endif

bool write_frame(const std::string &dir, int idx, const Frame &f, int w, int h) {
    std::string base = dir + "/f" + std::to_string(idx);
    if (conf_png_write((base + ".png").c_str(), w, h, 4, f.rgba.data(), (size_t)w * 4) != 0) return false;
    FILE *r = std::fopen((base + ".rgba").c_str(), "wb");
    if (!r) return false;
    bool ok = std::fwrite(f.rgba.data(), 1, f.rgba.size(), r) == f.rgba.size();
    ok = (std::fclose(r) == 0) && ok;
    FILE *z = std::fopen((base + ".z24").c_str(), "wb");
    if (!z) return false;
    unsigned char hdr[16] = {'C', 'O', 'N', 'F', 'Z', '2', '4', 0};
    for (int k = 0; k < 4; ++k) {
        hdr[8 + k] = (unsigned char)((unsigned)w >> (8 * k));
        hdr[12 + k] = (unsigned char)((unsigned)h >> (8 * k));
    }
    ok = std::fwrite(hdr, 1, 16, z) == 16 && ok;
    std::vector<unsigned char> le(f.depth.size() * 4);
    for (size_t i = 0; i < f.depth.size(); ++i)
        for (int k = 0; k < 4; ++k) le[i * 4 + k] = (unsigned char)(f.depth[i] >> (8 * k));
    ok = std::fwrite(le.data(), 1, le.size(), z) == le.size() && ok;
    ok = (std::fclose(z) == 0) && ok;
    return ok;
}

const char *glstr(GLenum e) {
    const GLubyte *s = glGetString(e);
    return s ? reinterpret_cast<const char *>(s) : "";
}

int run_scene(const conf_scene *sc, const std::string &mode, const std::string &out, int reps) {
    // --- which library are we really talking to? -----------------------------------
    const std::string lib_osmesa = provider("OSMesaCreateContextExt");
    const std::string lib_gl = provider("glBegin");
    const std::string expected = real(CONF_EXPECTED_LIB);
    if (!expected.empty() && (lib_osmesa != expected || lib_gl != expected)) {
        std::fprintf(stderr,
                     "conf_runner(%s): refusing: OSMesa/GL entry points come from\n  %s\n  %s\n"
                     "but this runner was built for\n  %s\n(check LD_LIBRARY_PATH / RUNPATH)\n",
                     kSide, lib_osmesa.c_str(), lib_gl.c_str(), expected.c_str());
        return 3;
    }
    const char *gd_env = std::getenv("GALLIUM_DRIVER");
    const std::string gallium = gd_env ? gd_env : "";
    if (CONF_SIDE_FIXEDGL) {
        if (mode != "fixedgl") return fail(2, "this runner only has mode 'fixedgl' (got '%s')", mode.c_str());
    } else {
        if (mode != "reference" && mode != "softpipe")
            return fail(2, "mode must be 'reference' or 'softpipe' (got '%s')", mode.c_str());
        // The renderer string is checked once the context exists (GALLIUM_DRIVER selects it).
    }

    const int w = sc->width, h = sc->height, nframes = frames_of(sc);
    std::vector<unsigned char> buf((size_t)w * (size_t)h * 4, 0);
    // An accumulation buffer only for the scenes that ask for one (conf_scene.accum_bits).
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, sc->accum_bits, nullptr);
    if (!ctx) return fail(4, "OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, %s) failed", std::to_string(sc->accum_bits).c_str());
    if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h)) {
        OSMesaDestroyContext(ctx);
        return fail(4, "OSMesaMakeCurrent failed");
    }
    const std::string renderer = glstr(GL_RENDERER), version = glstr(GL_VERSION), vendor = glstr(GL_VENDOR);
    GLint subpixel = -1, depth_bits = -1, stencil_bits = -1;
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixel);
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
    glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
    while (glGetError() != GL_NO_ERROR) {
    }
    if (!CONF_SIDE_FIXEDGL) {
        const char *want = mode == "reference" ? "llvmpipe" : "softpipe";
        if (renderer.rfind(want, 0) != 0) {
            OSMesaDestroyContext(ctx);
            return fail(3, "refusing: GL_RENDERER is '%s', mode needs '%s...'", renderer.c_str(), want);
        }
    }
    GLint y_up = 1;
    using GetIntFn = void (*)(GLint, GLint *);
    if (auto gi = reinterpret_cast<GetIntFn>(dlsym(RTLD_DEFAULT, "OSMesaGetIntegerv"))) gi(OSMESA_Y_UP, &y_up);

    // --- capture pass (also warms up shader compilation / caches) ---------------------
    std::vector<Frame> frames((size_t)nframes);
    using clock = std::chrono::steady_clock;
    std::vector<double> first_ms((size_t)nframes, 0.0);
    for (int f = 0; f < nframes; ++f) {
        auto t0 = clock::now();
        sc->draw(f, w, h);
        glFinish();
        first_ms[(size_t)f] = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
        Frame &fr = frames[(size_t)f];
        for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
            if (fr.error_count == 0) fr.first_error = e;
            if (++fr.error_count > 100) break;
        }
        glGetFloatv(GL_COLOR_CLEAR_VALUE, fr.clearf);
        for (int k = 0; k < 4; ++k) fr.clear8[k] = to8(fr.clearf[k]);
        capture(fr, buf.data(), w, h, y_up != 0, ctx);
        while (glGetError() != GL_NO_ERROR) {
        }
    }
    // --- timed repetitions: draw + glFinish per frame; read-back is not timed ---------
    // At least `reps` repetitions, more (up to 10x) while the total is under min_ms, so
    // sub-millisecond scenes still get a stable median.
    double min_ms = 40.0;
    if (const char *e = std::getenv("CONF_MIN_TIME_MS")) min_ms = std::atof(e);
    double total = 0.0;
    int done = 0;
    while (done < reps || (total < min_ms && done < reps * 10)) {
        for (int f = 0; f < nframes; ++f) {
            auto t0 = clock::now();
            sc->draw(f, w, h);
            glFinish();
            double t = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
            frames[(size_t)f].ms.push_back(t);
            total += t;
        }
        ++done;
    }
    // --- determinism: one more (untimed) pass must reproduce the captured images ------
    int repeat_mismatch_frame = -1;
    for (int f = 0; f < nframes; ++f) {
        sc->draw(f, w, h);
        glFinish();
        Frame again;
        capture(again, buf.data(), w, h, y_up != 0, ctx);
        if (repeat_mismatch_frame < 0 &&
            (again.rgba != frames[(size_t)f].rgba || again.depth != frames[(size_t)f].depth))
            repeat_mismatch_frame = f;
    }
    while (glGetError() != GL_NO_ERROR) {
    }
    OSMesaDestroyContext(ctx);

#if CONF_SELFTEST
    perturb(frames, w, h);
#endif

    // --- write ------------------------------------------------------------------------
    if (!mkdirs(out)) return fail(2, "cannot create %s", out.c_str());
    for (int f = 0; f < nframes; ++f)
        if (!write_frame(out, f, frames[(size_t)f], w, h)) return fail(2, "cannot write frame files in %s", out.c_str());
    int nprobes = 0;
    if (sc->spec_probes) {  // the spec equations' values at the probe pixels (see conf_scene.h)
        std::vector<conf_probe> p(256);
        nprobes = std::clamp(sc->spec_probes(w, h, p.data(), (int)p.size()), 0, (int)p.size());
        std::string pp = out + "/probes.txt";
        FILE *pf = std::fopen(pp.c_str(), "w");
        if (!pf) return fail(2, "cannot write %s", pp.c_str());
        std::fprintf(pf, "# frame\tx\ty (GL window coordinates)\tr\tg\tb\ta (spec equations, unclamped)\tdeviates\twhat"
                         "\tkind\thi r\thi g\thi b\thi a\tx1\ty1 (see conf_probe in conf_scene.h)\n");
        for (int i = 0; i < nprobes; ++i) {
            const conf_probe &q = p[(size_t)i];
            std::fprintf(pf, "%d\t%d\t%d\t%.17g\t%.17g\t%.17g\t%.17g\t%d\t%s\t%d\t%.17g\t%.17g\t%.17g\t%.17g\t%d\t%d\n", q.frame,
                         q.x, q.y, q.rgba[0], q.rgba[1], q.rgba[2], q.rgba[3], q.deviates ? 1 : 0, clean(q.what).c_str(), q.kind,
                         q.hi[0], q.hi[1], q.hi[2], q.hi[3], q.x1, q.y1);
        }
        if (std::fclose(pf) != 0) return fail(2, "cannot write %s", pp.c_str());
    }
    std::vector<double> per_frame;
    for (const Frame &fr : frames) per_frame.push_back(median(fr.ms));
    std::string mp = out + "/meta.txt";
    FILE *m = std::fopen(mp.c_str(), "w");
    if (!m) return fail(2, "cannot write %s", mp.c_str());
    std::fprintf(m, "scene=%s\ngroup=%s\nside=%s\nmode=%s\nselftest=%d\n", sc->name, group_of(sc), kSide,
                 mode.c_str(), CONF_SELFTEST);
    std::fprintf(m, "desc=%s\n", clean(sc->desc).c_str());
    std::fprintf(m, "width=%d\nheight=%d\nframes=%d\n", w, h, nframes);
    std::fprintf(m, "tol_delta=%d\ntol_pixels=%d\ntol_reason=%s\n", sc->tol.delta, sc->tol.pixels,
                 clean(sc->tol_reason).c_str());
    std::fprintf(m, "depth_tol_delta=%d\ndepth_tol_pixels=%d\ndepth_tol_reason=%s\n", sc->depth_tol.delta,
                 sc->depth_tol.pixels, clean(sc->depth_tol_reason).c_str());
    std::fprintf(m, "mesa_note=%s\nspec_probes=%d\n", clean(sc->mesa_note).c_str(), nprobes);
    const char *fmode = std::getenv("FIXEDGL_MODE");
    std::fprintf(m, "fixedgl_mode=%s\n", fmode ? clean(fmode).c_str() : "");
    std::fprintf(m, "gl_renderer=%s\ngl_version=%s\ngl_vendor=%s\n", clean(renderer.c_str()).c_str(),
                 clean(version.c_str()).c_str(), clean(vendor.c_str()).c_str());
    std::fprintf(m, "subpixel_bits=%d\ndepth_bits=%d\nstencil_bits=%d\ny_up=%d\n", subpixel, depth_bits,
                 stencil_bits, y_up);
    std::fprintf(m, "gallium_driver=%s\n", clean(gallium.c_str()).c_str());
    const char *lpt = std::getenv("LP_NUM_THREADS");
    std::fprintf(m, "lp_num_threads=%s\n", lpt ? clean(lpt).c_str() : "default");
    std::fprintf(m, "library=%s\ngl_library=%s\n", lib_osmesa.c_str(), lib_gl.c_str());
    std::vector<double> per_frame_min;
    for (const Frame &fr : frames) per_frame_min.push_back(*std::min_element(fr.ms.begin(), fr.ms.end()));
    std::fprintf(m, "reps=%d\nreps_min=%d\nms_median=%.4f\nms_min=%.4f\n", done, reps, median(per_frame),
                 median(per_frame_min));
    std::fprintf(m, "repeat_identical=%d\nrepeat_mismatch_frame=%d\n", repeat_mismatch_frame < 0 ? 1 : 0,
                 repeat_mismatch_frame);
    for (int f = 0; f < nframes; ++f) {
        const Frame &fr = frames[(size_t)f];
        std::fprintf(m, "f%d.ms=%.4f\nf%d.ms_first=%.4f\n", f, per_frame[(size_t)f], f, first_ms[(size_t)f]);
        std::fprintf(m, "f%d.ms_all=", f);
        for (size_t i = 0; i < fr.ms.size(); ++i) std::fprintf(m, "%s%.4f", i ? "," : "", fr.ms[i]);
        std::fprintf(m, "\nf%d.clear_rgba8=%u,%u,%u,%u\n", f, fr.clear8[0], fr.clear8[1], fr.clear8[2], fr.clear8[3]);
        std::fprintf(m, "f%d.clear_float=%.9g,%.9g,%.9g,%.9g\n", f, fr.clearf[0], fr.clearf[1], fr.clearf[2], fr.clearf[3]);
        std::fprintf(m, "f%d.gl_error=0x%04x\nf%d.gl_error_count=%d\n", f, fr.first_error, f, fr.error_count);
        std::fprintf(m, "f%d.readpixels_rgba_match=%d\nf%d.osmesa_depth_match=%d\n", f, fr.readpixels_rgba_match, f,
                     fr.osmesa_depth_match);
    }
    bool ok = std::fclose(m) == 0;
    return ok ? 0 : fail(2, "cannot write %s", mp.c_str());
}

void usage() {
    std::fprintf(stderr,
                 "usage: conf_runner --list | --write-list FILE   scenes as TSV: name w h frames tol_d tol_p dtol_d dtol_p group\n"
                 "       conf_runner --check-registry            validate the scene table\n"
                 "       conf_runner --info                      side and library\n"
                 "       conf_runner --scene NAME --mode MODE --out DIR [--reps N]\n"
                 "MODE: reference (llvmpipe) | softpipe   [system OSMesa runner]\n"
                 "      fixedgl                           [fixedgl runner]\n");
}

}  // namespace

int main(int argc, char **argv) {
    std::string scene, mode, out;
    int reps = 5;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
        if (a == "--list" || a == "--write-list") {
            if (int bad = check_registry()) return fail(2, "registry has %s error(s)", std::to_string(bad).c_str());
            FILE *o = stdout;
            std::string path = a == "--write-list" ? next() : std::string();
            if (!path.empty() && !(o = std::fopen(path.c_str(), "w"))) return fail(2, "cannot write %s", path.c_str());
            for (const conf_scene *s : all_scenes())
                std::fprintf(o, "%s\t%d\t%d\t%d\t%d\t%d\t%d\t%d\t%s\n", s->name, s->width, s->height, frames_of(s),
                             s->tol.delta, s->tol.pixels, s->depth_tol.delta, s->depth_tol.pixels, group_of(s));
            if (o != stdout && std::fclose(o) != 0) return fail(2, "cannot write %s", path.c_str());
            return 0;
        } else if (a == "--check-registry") {
            int bad = check_registry();
            std::printf("%zu scenes, %d error(s)\n", all_scenes().size(), bad);
            return bad ? 2 : 0;
        } else if (a == "--info") {
            std::printf("side=%s\nselftest=%d\nexpected_library=%s\nlibrary=%s\ngl_library=%s\n", kSide, CONF_SELFTEST,
                        real(CONF_EXPECTED_LIB).c_str(), provider("OSMesaCreateContextExt").c_str(),
                        provider("glBegin").c_str());
            return 0;
        } else if (a == "--scene") {
            scene = next();
        } else if (a == "--mode") {
            mode = next();
        } else if (a == "--out") {
            out = next();
        } else if (a == "--reps") {
            reps = std::atoi(next().c_str());
        } else {
            usage();
            return 2;
        }
    }
    if (scene.empty() || out.empty()) {
        usage();
        return 2;
    }
    if (mode.empty()) mode = CONF_SIDE_FIXEDGL ? "fixedgl" : "reference";
    if (reps < 1) reps = 1;
    if (reps > 100) reps = 100;
    for (const conf_scene *s : all_scenes())
        if (scene == s->name) return run_scene(s, mode, out, reps);
    return fail(2, "no scene named '%s' (see --list)", scene.c_str());
}
