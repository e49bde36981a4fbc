// conf_check — one conformance scene, end to end (this is what each CTest test runs).
//
//  1. runs the reference runner (system OSMesa, GALLIUM_DRIVER=llvmpipe, mode reference),
//     the fixedgl runner (if there is one) and, as a non-gating second opinion, the
//     reference runner again with GALLIUM_DRIVER=softpipe; each in its own process, so
//     no GL library is ever loaded into this process (it links OpenImageIO only);
//  2. reads the raw frames the runners wrote (f<N>.rgba, f<N>.z24; the PNGs beside them are
//     read back with OpenImageIO by conf_report, see below);
//  3. compares fixedgl against OSMesa per frame: max channel delta, pixels differing at
//     all, pixels over the scene's tolerance, coverage mismatches, PSNR, and the same for
//     the 24-bit depth values; writes amplified difference heat maps;
//  4. writes <work>/<scene>/result.txt and prints one progress line.
//
// OpenImageIO is not loaded here: linking it pulls in ~260 shared libraries, whose dynamic
// linking alone costs ~0.35 s of CPU per process, i.e. about a third of the whole suite.
// conf_report (one process per run) reads every PNG back with OIIO (oiio:UnassociatedAlpha=1),
// checks it against the raw bytes and runs OIIO::ImageBufAlgo::compare on every frame; a
// disagreement with the counts written here turns the scene into a FAIL there.
//
// Exit: 0 bit-exact or within tolerance; 1 FAIL; 77 SKIP (no fixedgl runner); 2 ERROR
// (harness/reference problem: the reference refused, crashed, or disagrees with itself).


#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "conf_scene.h"
#include "kv.hpp"
#include "png_write.h"

extern char **environ;

namespace fs = std::filesystem;
using conf::KV;

namespace {

struct Options {
    std::string scene, work, ref, fgl;
    bool softpipe = true;
    int reps = 5, sp_reps = 1;
    int timeout_s = 120;
    bool tol_override = false, dtol_override = false;
    int tol_d = 0, tol_p = 0, dtol_d = 0, dtol_p = 0;
    std::string perturb;
    int spec_perturb = 0;  // harness self-test: added to the expected red of every spec probe
    std::vector<std::string> fgl_env;  // KEY=VALUE for the fixedgl runner only
    std::string fgl_label = "fixedgl";
};

struct RunResult {
    bool ran = false;
    int exit_code = -1;
    int signal = 0;
    bool timed_out = false;
    std::string log;  // path of stdout+stderr
    std::string dir;
    KV meta;
    bool ok() const { return ran && exit_code == 0 && meta.loaded; }
    std::string describe() const {
        if (!ran) return "could not start";
        if (timed_out) return "timed out";
        if (signal) return std::string("crashed (") + strsignal(signal) + ")";
        if (exit_code == 3) return "refused (wrong renderer/library, see log)";
        if (exit_code != 0) return "exit code " + std::to_string(exit_code);
        if (!meta.loaded) return "no meta.txt";
        return "ok";
    }
};

std::string last_lines(const std::string &path, int n) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
    std::string r;
    for (size_t i = lines.size() > (size_t)n ? lines.size() - n : 0; i < lines.size(); ++i) r += lines[i] + " | ";
    if (r.size() > 3) r.resize(r.size() - 3);
    return r;
}

RunResult spawn(const std::string &exe, const std::vector<std::string> &args, const std::vector<std::string> &env_set,
                const std::vector<std::string> &env_unset, const std::string &dir, int timeout_s) {
    RunResult r;
    r.dir = dir;
    r.log = dir + ".log";
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(fs::path(dir).parent_path(), ec);

    std::vector<std::string> envs;
    for (char **e = environ; *e; ++e) {
        std::string s = *e;
        std::string key = s.substr(0, s.find('='));
        bool drop = std::find(env_unset.begin(), env_unset.end(), key) != env_unset.end();
        for (const std::string &kv : env_set)
            if (kv.substr(0, kv.find('=')) == key) drop = true;
        if (!drop) envs.push_back(s);
    }
    for (const std::string &kv : env_set) envs.push_back(kv);
    std::vector<char *> envp, argv;
    for (std::string &s : envs) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> a = args;
    a.insert(a.begin(), exe);
    for (std::string &s : a) argv.push_back(s.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, r.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = 0;
    int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return r;
    r.ran = true;
    auto t0 = std::chrono::steady_clock::now();
    int status = 0;
    for (;;) {
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid) break;
        if (w < 0) return r;
        if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(timeout_s)) {
            kill(pid, SIGKILL);  // our own child, by pid
            waitpid(pid, &status, 0);
            r.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    r.meta = KV::load(dir + "/meta.txt");
    return r;
}

struct Image {
    int w = 0, h = 0;
    std::vector<unsigned char> rgba;  // top row first
    std::vector<uint32_t> depth;      // top row first
    std::string error;
};

bool read_file(const std::string &path, std::vector<unsigned char> &out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

Image load_frame(const std::string &dir, int f) {
    Image im;
    std::string base = dir + "/f" + std::to_string(f);
    std::vector<unsigned char> z;
    if (!read_file(base + ".z24", z) || z.size() < 16 || std::memcmp(z.data(), "CONFZ24", 8) != 0) {
        im.error = "cannot read " + base + ".z24";
        return im;
    }
    auto u32 = [&](size_t o) {
        return (uint32_t)z[o] | (uint32_t)z[o + 1] << 8 | (uint32_t)z[o + 2] << 16 | (uint32_t)z[o + 3] << 24;
    };
    im.w = (int)u32(8);
    im.h = (int)u32(12);
    if (im.w <= 0 || im.h <= 0 || z.size() != 16 + (size_t)im.w * im.h * 4) {
        im.error = base + ".z24: size mismatch";
        return im;
    }
    if (!read_file(base + ".rgba", im.rgba) || im.rgba.size() != (size_t)im.w * im.h * 4) {
        im.error = "cannot read " + base + ".rgba (or its size is not " + std::to_string(im.w) + "x" + std::to_string(im.h) + "x4)";
        return im;
    }
    if (!fs::exists(base + ".png")) {
        im.error = base + ".png is missing";
        return im;
    }
    im.depth.resize((size_t)im.w * im.h);
    for (size_t i = 0; i < im.depth.size(); ++i) im.depth[i] = u32(16 + i * 4);
    return im;
}

struct Stats {
    int max_delta = 0;
    long long diff = 0, over = 0, cov = 0, cov_a_only = 0, cov_b_only = 0;
    double mse = 0.0, psnr = INFINITY;
    long long dmax = 0, ddiff = 0, dover = 0;
    double dpsnr = INFINITY;
    bool size_ok = true;
    int worst_x = -1, worst_y = -1;        // first pixel with the max delta (top row = 0)
    unsigned worst_a[4] = {0, 0, 0, 0}, worst_b[4] = {0, 0, 0, 0};
};

// a = candidate (fixedgl / softpipe), b = reference; clear = reference clear colour
Stats compare(const Image &a, const Image &b, const unsigned clear[4], int tol, int dtol,
              std::vector<unsigned char> *heat, std::vector<unsigned char> *zheat) {
    Stats s;
    if (a.w != b.w || a.h != b.h) {
        s.size_ok = false;
        return s;
    }
    const size_t n = (size_t)a.w * a.h;
    double sq = 0;
    if (heat) heat->assign(n * 3, 0);
    if (zheat) zheat->assign(n * 3, 0);
    for (size_t i = 0; i < n; ++i) {
        const unsigned char *pa = &a.rgba[i * 4], *pb = &b.rgba[i * 4];
        int d = 0;
        for (int c = 0; c < 4; ++c) {
            int dc = std::abs((int)pa[c] - (int)pb[c]);
            d = std::max(d, dc);
            sq += (double)dc * dc;
        }
        bool ca = true, cb = true;
        for (int c = 0; c < 4; ++c) {
            ca = ca && pa[c] == clear[c];
            cb = cb && pb[c] == clear[c];
        }
        bool cov = ca != cb;
        if (d) ++s.diff;
        if (d > tol) ++s.over;
        if (cov) {
            ++s.cov;
            if (cb) ++s.cov_a_only; else ++s.cov_b_only;
        }
        if (d > s.max_delta) {
            s.max_delta = d;
            s.worst_x = (int)(i % (size_t)a.w);
            s.worst_y = (int)(i / (size_t)a.w);
            for (int c = 0; c < 4; ++c) {
                s.worst_a[c] = pa[c];
                s.worst_b[c] = pb[c];
            }
        }
        if (heat) {
            unsigned char *o = &(*heat)[i * 3];
            if (cov && cb) { o[0] = 0; o[1] = 230; o[2] = 255; }          // drawn only by candidate: cyan
            else if (cov) { o[0] = 255; o[1] = 0; o[2] = 255; }           // drawn only by reference: magenta
            else if (d == 0) {                                           // equal: dim grey context
                int l = (pb[0] * 3 + pb[1] * 6 + pb[2]) / 10;
                unsigned char g = (unsigned char)(24 + l / 4);
                o[0] = o[1] = o[2] = g;
            } else if (d == 1) { o[0] = 40; o[1] = 110; o[2] = 255; }     // 1 step: blue
            else if (d <= 3) { o[0] = 0; o[1] = 200; o[2] = 60; }         // 2..3: green
            else if (d <= 15) { o[0] = 255; o[1] = 220; o[2] = 0; }       // 4..15: yellow
            else { o[0] = 255; o[1] = 30; o[2] = 0; }                     // 16+: red
        }
        long long dz = std::llabs((long long)a.depth[i] - (long long)b.depth[i]);
        if (dz) ++s.ddiff;
        if (dz > dtol) ++s.dover;
        s.dmax = std::max(s.dmax, dz);
        if (zheat) {
            unsigned char *o = &(*zheat)[i * 3];
            if (dz == 0) {
                unsigned char g = (unsigned char)(20 + (b.depth[i] >> 19));
                o[0] = o[1] = o[2] = g;
            } else if (dz == 1) { o[0] = 40; o[1] = 110; o[2] = 255; }
            else if (dz <= 16) { o[0] = 0; o[1] = 200; o[2] = 60; }
            else if (dz <= 4096) { o[0] = 255; o[1] = 220; o[2] = 0; }
            else { o[0] = 255; o[1] = 30; o[2] = 0; }
        }
    }
    s.mse = sq / (double)(n * 4);
    s.psnr = s.mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / s.mse) : INFINITY;
    double dsq = 0;
    for (size_t i = 0; i < n; ++i) {
        double dz = ((double)a.depth[i] - (double)b.depth[i]) / 16777215.0;
        dsq += dz * dz;
    }
    dsq /= (double)n;
    s.dpsnr = dsq > 0 ? 10.0 * std::log10(1.0 / dsq) : INFINITY;

    return s;
}

bool write_rgb_png(const std::string &path, int w, int h, const std::vector<unsigned char> &rgb) {
    return conf_png_write(path.c_str(), w, h, 3, rgb.data(), (size_t)w * 3) == 0;
}

// The report shows images without alpha (what a window would show); the comparison
// itself always covers all four channels.
void write_view(const Image &im, const std::string &path) {
    std::vector<unsigned char> rgb((size_t)im.w * im.h * 3);
    for (size_t i = 0; i < (size_t)im.w * im.h; ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = im.rgba[i * 4 + c];
    write_rgb_png(path, im.w, im.h, rgb);
}

std::string fmt_psnr(double p) {
    if (std::isinf(p)) return "inf";
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", p);
    return b;
}

void put_stats(KV &kv, const std::string &pre, const Stats &s) {
    kv.set(pre + "max_delta", s.max_delta);
    kv.set(pre + "diff_pixels", s.diff);
    kv.set(pre + "over_pixels", s.over);
    kv.set(pre + "cov_mismatch", s.cov);
    kv.set(pre + "cov_candidate_only", s.cov_a_only);
    kv.set(pre + "cov_reference_only", s.cov_b_only);
    kv.set(pre + "psnr", fmt_psnr(s.psnr));
    kv.set(pre + "depth_max_delta", s.dmax);
    kv.set(pre + "depth_diff_pixels", s.ddiff);
    kv.set(pre + "depth_over_pixels", s.dover);
    kv.set(pre + "depth_psnr", fmt_psnr(s.dpsnr));
    if (s.worst_x >= 0) {
        char b[128];
        std::snprintf(b, sizeof b, "(%d,%d) candidate %u,%u,%u,%u reference %u,%u,%u,%u", s.worst_x, s.worst_y, s.worst_a[0],
                      s.worst_a[1], s.worst_a[2], s.worst_a[3], s.worst_b[0], s.worst_b[1], s.worst_b[2], s.worst_b[3]);
        kv.set(pre + "worst_pixel", b);
    }
}

struct Accum {
    Stats total;
    bool any = false;
    void add(const Stats &s) {
        Stats &t = total;
        if (s.max_delta > t.max_delta) {
            t.worst_x = s.worst_x;
            t.worst_y = s.worst_y;
            std::copy(s.worst_a, s.worst_a + 4, t.worst_a);
            std::copy(s.worst_b, s.worst_b + 4, t.worst_b);
        }
        t.max_delta = std::max(t.max_delta, s.max_delta);
        t.diff += s.diff; t.over += s.over; t.cov += s.cov;
        t.cov_a_only += s.cov_a_only; t.cov_b_only += s.cov_b_only;
        t.psnr = any ? std::min(t.psnr, s.psnr) : s.psnr;
        t.dmax = std::max(t.dmax, s.dmax);
        t.ddiff += s.ddiff; t.dover += s.dover;
        t.dpsnr = any ? std::min(t.dpsnr, s.dpsnr) : s.dpsnr;
        any = true;
    }
};

bool parse_pair(const std::string &s, int &a, int &b) { return std::sscanf(s.c_str(), "%d/%d", &a, &b) == 2; }

int usage() {
    std::fprintf(stderr,
                 "usage: conf_check --scene NAME --work DIR --ref RUNNER [--fgl RUNNER] [--softpipe 0|1]\n"
                 "                  [--reps N] [--sp-reps N] [--timeout S]\n"
                 "  harness self-tests only: [--tol D/P] [--depth-tol D/P] [--perturb SPEC] [--spec-perturb D]\n"
                 "                           [--fgl-env KEY=VALUE]... [--fgl-label TEXT]\n");
    return 2;
}

}  // namespace

int main(int argc, char **argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
        if (a == "--scene") o.scene = next();
        else if (a == "--work") o.work = next();
        else if (a == "--ref") o.ref = next();
        else if (a == "--fgl") o.fgl = next();
        else if (a == "--softpipe") o.softpipe = next() != "0";
        else if (a == "--reps") o.reps = std::atoi(next().c_str());
        else if (a == "--sp-reps") o.sp_reps = std::atoi(next().c_str());
        else if (a == "--timeout") o.timeout_s = std::atoi(next().c_str());
        else if (a == "--tol") o.tol_override = parse_pair(next(), o.tol_d, o.tol_p);
        else if (a == "--depth-tol") o.dtol_override = parse_pair(next(), o.dtol_d, o.dtol_p);
        else if (a == "--perturb") o.perturb = next();
        else if (a == "--spec-perturb") o.spec_perturb = std::atoi(next().c_str());
        else if (a == "--fgl-env") o.fgl_env.push_back(next());
        else if (a == "--fgl-label") o.fgl_label = next();
        else return usage();
    }
    if (o.scene.empty() || o.work.empty() || o.ref.empty()) return usage();
    if (const char *e = std::getenv("CONF_SOFTPIPE")) o.softpipe = std::string(e) != "0";
    if (const char *e = std::getenv("CONF_REPS")) o.reps = std::max(1, std::atoi(e));
    if (o.fgl == "none" || o.fgl == "-") o.fgl.clear();

    const std::string sdir = o.work + "/" + o.scene;
    std::error_code ec;
    fs::create_directories(sdir, ec);
    for (auto &e : fs::directory_iterator(sdir, ec)) {
        std::string n = e.path().filename().string();
        if (n == "probes.txt" || n.rfind("heat_", 0) == 0 || n.rfind("zheat_", 0) == 0 || n.rfind("spheat_", 0) == 0 || n == "result.txt")
            fs::remove(e.path(), ec);
    }

    KV res;
    res.set("scene", o.scene);
    res.set("status", "ERROR");
    res.set("reason", "conf_check did not finish");
    res.save(sdir + "/result.txt");

    auto finish = [&](const std::string &status, const std::string &reason, int code, const std::string &line) {
        res.set("status", status);
        res.set("reason", reason);
        res.save(sdir + "/result.txt");
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
        return code;
    };
    char namebuf[64];
    std::snprintf(namebuf, sizeof namebuf, "%-28s", o.scene.c_str());
    // negative controls (perturbed images, tolerances or expected values) are tagged apart, so
    // run.sh's progress lines (which show "[conf] ..." only) do not mix them with the scenes
    const bool negative_control = !o.perturb.empty() || o.spec_perturb != 0 || o.tol_override || o.dtol_override;
    const std::string tag = std::string(negative_control ? "[conf-selftest] " : "[conf] ") + namebuf;

    // ---- 1. run the sides -------------------------------------------------------------
    RunResult ref = spawn(o.ref, {"--scene", o.scene, "--mode", "reference", "--out", sdir + "/osmesa", "--reps",
                                  std::to_string(o.reps)},
                          {"GALLIUM_DRIVER=llvmpipe"}, {"CONF_PERTURB"}, sdir + "/osmesa", o.timeout_s);
    if (!ref.ok()) {
        std::string why = "reference runner " + ref.describe() + ": " + last_lines(ref.log, 3);
        return finish("ERROR", why, 2, tag + " ERROR  " + why);
    }
    for (auto &[k, v] : ref.meta.m) res.set("ref." + k, v);

    RunResult fgl;
    bool have_fgl = !o.fgl.empty();
    if (have_fgl) {
        std::vector<std::string> env = o.fgl_env;
        std::vector<std::string> unset;
        // Negative control: --perturb (or CONF_PERTURB in this environment) reaches the fixedgl
        // runner only; only the self-test runner (system OSMesa stand-in) acts on it.
        if (!o.perturb.empty()) env.push_back("CONF_PERTURB=" + o.perturb);
        fgl = spawn(o.fgl, {"--scene", o.scene, "--mode", "fixedgl", "--out", sdir + "/fixedgl", "--reps",
                            std::to_string(o.reps)},
                    env, unset, sdir + "/fixedgl", o.timeout_s);
        for (auto &[k, v] : fgl.meta.m) res.set("fgl." + k, v);
    }
    RunResult sp;
    if (o.softpipe) {
        sp = spawn(o.ref, {"--scene", o.scene, "--mode", "softpipe", "--out", sdir + "/softpipe", "--reps",
                           std::to_string(std::max(1, o.sp_reps))},
                   // the second opinion is timed once (no 40 ms minimum): it never gates, and softpipe is slow
                   {"GALLIUM_DRIVER=softpipe", "CONF_MIN_TIME_MS=0"}, {"CONF_PERTURB"}, sdir + "/softpipe", o.timeout_s);
        for (auto &[k, v] : sp.meta.m) res.set("sp." + k, v);
        res.set("sp.run", sp.ok() ? "ok" : sp.describe());
    }
    res.set("fgl_label", o.fgl_label);
    for (const char *k : {"group", "desc", "width", "height", "frames", "tol_reason", "depth_tol_reason", "mesa_note"})
        res.set(k, ref.meta.get(k));

    int tol_d = (int)ref.meta.integer("tol_delta"), tol_p = (int)ref.meta.integer("tol_pixels");
    int dtol_d = (int)ref.meta.integer("depth_tol_delta"), dtol_p = (int)ref.meta.integer("depth_tol_pixels");
    if (o.tol_override) { tol_d = o.tol_d; tol_p = o.tol_p; res.set("tol_reason", "override (harness self-test)"); }
    if (o.dtol_override) { dtol_d = o.dtol_d; dtol_p = o.dtol_p; res.set("depth_tol_reason", "override (harness self-test)"); }
    res.set("tol_delta", tol_d); res.set("tol_pixels", tol_p);
    res.set("depth_tol_delta", dtol_d); res.set("depth_tol_pixels", dtol_p);
    const int nframes = (int)ref.meta.integer("frames", 1);
    const double ref_ms = ref.meta.num("ms_median");

    // ---- 2. load images ----------------------------------------------------------------
    std::vector<Image> ref_img, fgl_img, sp_img;
    std::vector<std::array<unsigned, 4>> clear;
    for (int f = 0; f < nframes; ++f) {
        ref_img.push_back(load_frame(ref.dir, f));
        if (!ref_img.back().error.empty())
            return finish("ERROR", ref_img.back().error, 2, tag + " ERROR  " + ref_img.back().error);
        write_view(ref_img.back(), ref.dir + "/view_f" + std::to_string(f) + ".png");
        std::array<unsigned, 4> c{0, 0, 0, 0};
        std::sscanf(ref.meta.get("f" + std::to_string(f) + ".clear_rgba8").c_str(), "%u,%u,%u,%u", &c[0], &c[1], &c[2], &c[3]);
        clear.push_back(c);
    }
    if (ref.meta.integer("repeat_identical", 1) != 1) {
        std::string why = "reference is not repeatable (frame " + ref.meta.get("repeat_mismatch_frame") +
                          " differs on repetition): the scene leaks state between frames";
        return finish("ERROR", why, 2, tag + " ERROR  " + why);
    }
    for (int f = 0; f < nframes; ++f) {
        std::string fe = ref.meta.get("f" + std::to_string(f) + ".gl_error", "0x0000");
        if (fe != "0x0000") {
            std::string why = "reference raised GL error " + fe + " in frame " + std::to_string(f) + " (scene bug)";
            return finish("ERROR", why, 2, tag + " ERROR  " + why);
        }
    }

    // softpipe second opinion (never gates)
    std::string sp_line;
    if (o.softpipe && sp.ok()) {
        Accum acc;
        for (int f = 0; f < nframes; ++f) {
            sp_img.push_back(load_frame(sp.dir, f));
            if (!sp_img.back().error.empty()) { sp_line = "softpipe: " + sp_img.back().error; break; }
            write_view(sp_img.back(), sp.dir + "/view_f" + std::to_string(f) + ".png");
            std::vector<unsigned char> heat;
            Stats s = compare(sp_img[f], ref_img[f], clear[f].data(), tol_d, dtol_d, &heat, nullptr);
            acc.add(s);
            put_stats(res, "f" + std::to_string(f) + ".sp_vs_ref.", s);
            write_rgb_png(sdir + "/spheat_f" + std::to_string(f) + ".png", ref_img[f].w, ref_img[f].h, heat);
        }
        if (sp_line.empty()) {
            put_stats(res, "sp_vs_ref.", acc.total);
            sp_line = "softpipe: max " + std::to_string(acc.total.max_delta) + " diff " + std::to_string(acc.total.diff) +
                      " cov " + std::to_string(acc.total.cov);
        }
    } else if (o.softpipe) {
        sp_line = "softpipe: " + sp.describe();
    }

    if (!have_fgl) {
        char b[128];
        std::snprintf(b, sizeof b, "osmesa %.3f ms", ref_ms);
        return finish("SKIP", "no fixedgl runner (target fixedgl_osmesa not built)", 77,
                      tag + " SKIP (no fixedgl side)   " + b + "   " + sp_line);
    }
    if (!fgl.ok()) {
        std::string why = o.fgl_label + " runner " + fgl.describe() + ": " + last_lines(fgl.log, 3);
        return finish("FAIL", why, 1, tag + " FAIL  " + why);
    }

    // ---- 3. fixedgl vs OSMesa ------------------------------------------------------------
    Accum acc, acc_sp;
    std::vector<std::string> problems;
    bool frames_pass = true;
    for (int f = 0; f < nframes; ++f) {
        const std::string fs_ = "f" + std::to_string(f);
        fgl_img.push_back(load_frame(fgl.dir, f));
        if (!fgl_img.back().error.empty()) {
            std::string why = fgl_img.back().error;
            return finish("FAIL", why, 1, tag + " FAIL  " + why);
        }
        write_view(fgl_img.back(), fgl.dir + "/view_" + fs_ + ".png");
        std::vector<unsigned char> heat, zheat;
        Stats s = compare(fgl_img[f], ref_img[f], clear[f].data(), tol_d, dtol_d, &heat, &zheat);
        if (!s.size_ok) {
            std::string why = "image size differs";
            return finish("FAIL", why, 1, tag + " FAIL  " + why);
        }
        put_stats(res, fs_ + ".cmp.", s);
        acc.add(s);
        write_rgb_png(sdir + "/heat_" + fs_ + ".png", fgl_img[f].w, fgl_img[f].h, heat);
        if (s.ddiff) write_rgb_png(sdir + "/zheat_" + fs_ + ".png", fgl_img[f].w, fgl_img[f].h, zheat);
        res.set(fs_ + ".cmp.pass", (s.over <= tol_p && s.dover <= dtol_p) ? 1 : 0);
        if (s.over > tol_p || s.dover > dtol_p) frames_pass = false;
        std::string fe = fgl.meta.get(fs_ + ".gl_error", "0x0000");
        if (fe != ref.meta.get(fs_ + ".gl_error", "0x0000"))
            problems.push_back(o.fgl_label + " raised GL error " + fe + " in frame " + std::to_string(f));
        if (!sp_img.empty() && (int)sp_img.size() > f && sp_img[f].error.empty()) {
            Stats t = compare(fgl_img[f], sp_img[f], clear[f].data(), tol_d, dtol_d, nullptr, nullptr);
            put_stats(res, fs_ + ".fgl_vs_sp.", t);
            acc_sp.add(t);
        }
    }
    if (fgl.meta.integer("repeat_identical", 1) != 1)
        problems.push_back(o.fgl_label + " is not repeatable (frame " + fgl.meta.get("repeat_mismatch_frame") +
                           " differs on repetition)");
    put_stats(res, "cmp.", acc.total);
    if (acc_sp.any) put_stats(res, "fgl_vs_sp.", acc_sp.total);
    const double fgl_ms = fgl.meta.num("ms_median");
    const double ratio = ref_ms > 0 ? fgl_ms / ref_ms : 0.0;
    res.setf("time_ratio", ratio, "%.4f");
    const double ref_min = ref.meta.num("ms_min"), fgl_min = fgl.meta.num("ms_min");
    if (ref_min > 0) res.setf("time_ratio_min", fgl_min / ref_min, "%.4f");


    // ---- 4. probes: "Mesa deviates" checks and the hard-case suite, in all three modes ------
    // Scenes with probes (conf_scene.spec_probes): the reference runner wrote the probes
    // (probes.txt: the spec equations' colours, envelopes for undefined results, coverage-count
    // rectangles). fixedgl is run again with FIXEDGL_MODE=spec and FIXEDGL_MODE=exact, and every
    // probe is judged on every side:
    //   CONF_PROBE_SPEC   spec mode = RNE(equations x 255) exactly; exact mode within
    //                     kExactTol of it; Mesa = the equations at control probes and differs at
    //                     deviating ones; default mode is gated by bit-exactness with Mesa (step 3)
    //   CONF_PROBE_RANGE  the spec leaves the value undefined: every side within the envelope
    //   CONF_PROBE_COUNT  every side: no pixel of the frame hit twice, the rectangle hit once
    // and the spec/exact runs must not crash, must raise the reference's GL errors and must
    // reproduce their own images (determinism).
    // kExactTol: exact mode evaluates transform and lighting in double, but its inputs are the
    // floats GL received and its colour reaches 8 bits through the same float conversion as the
    // other modes; the probes keep 0.02 LSB away from rounding ties, so 1 LSB covers only the
    // spec's own accuracy allowance (OpenGL 2.1 §2.1.1, about 1 part in 1e5) and never a wrong term.
    constexpr int kExactTol = 1;
    std::string spec_line;
    const int nprobes = (int)ref.meta.integer("spec_probes", 0);
    if (nprobes > 0 && o.fgl_label == "selftest") {
        res.set("spec.status", "n/a");
        res.set("spec.reason", "the self-test 'fixedgl' side is the system OSMesa, which has no spec mode");
    } else if (nprobes > 0) {
        struct Probe {
            int frame = 0, x = 0, y = 0, deviates = 0, kind = 0, x1 = 0, y1 = 0;
            double f[4] = {0, 0, 0, 0}, hi[4] = {0, 0, 0, 0};
            std::string what;
        };
        std::vector<Probe> probes;
        {
            std::ifstream pin(ref.dir + "/probes.txt");
            for (std::string l; std::getline(pin, l);) {
                if (l.empty() || l[0] == '#') continue;
                Probe q;
                std::vector<std::string> f;
                std::stringstream ss(l);
                for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
                if (f.size() < 9) continue;
                q.frame = std::atoi(f[0].c_str()); q.x = std::atoi(f[1].c_str()); q.y = std::atoi(f[2].c_str());
                for (int c = 0; c < 4; ++c) q.f[c] = std::strtod(f[3 + c].c_str(), nullptr);
                q.deviates = std::atoi(f[7].c_str());
                q.what = f[8];
                if (f.size() >= 16) {
                    q.kind = std::atoi(f[9].c_str());
                    for (int c = 0; c < 4; ++c) q.hi[c] = std::strtod(f[10 + c].c_str(), nullptr);
                    q.x1 = std::atoi(f[14].c_str()); q.y1 = std::atoi(f[15].c_str());
                }
                probes.push_back(q);
            }
        }
        auto run_mode = [&](const std::string &mode) {
            std::vector<std::string> env = o.fgl_env;
            env.push_back("FIXEDGL_MODE=" + mode);
            env.push_back("CONF_MIN_TIME_MS=0");
            return spawn(o.fgl, {"--scene", o.scene, "--mode", "fixedgl", "--out", sdir + "/fixedgl_" + mode, "--reps", "1"},
                         env, {}, sdir + "/fixedgl_" + mode, o.timeout_s);
        };
        RunResult rs = run_mode("spec"), rx = run_mode("exact");
        std::vector<Image> spec_img, exact_img;
        // a mode's run: crash, wrong mode, unreadable frames, GL errors the reference did not raise,
        // or images that its own repetition does not reproduce
        auto load_mode = [&](const RunResult &r, const std::string &mode, std::vector<Image> &imgs) -> std::string {
            if (!r.ok()) return mode + "-mode runner " + r.describe() + ": " + last_lines(r.log, 3);
            if (r.meta.get("fixedgl_mode") != mode) return mode + "-mode runner did not see FIXEDGL_MODE=" + mode;
            if (r.meta.integer("repeat_identical", 1) != 1)
                return mode + " mode is not repeatable (frame " + r.meta.get("repeat_mismatch_frame") + ")";
            for (int f = 0; f < nframes; ++f) {
                const std::string fs_ = "f" + std::to_string(f);
                imgs.push_back(load_frame(r.dir, f));
                if (!imgs.back().error.empty()) return imgs.back().error;
                write_view(imgs.back(), r.dir + "/view_" + fs_ + ".png");
                const std::string fe = r.meta.get(fs_ + ".gl_error", "0x0000");
                if (fe != ref.meta.get(fs_ + ".gl_error", "0x0000"))
                    return mode + " mode raised GL error " + fe + " in frame " + std::to_string(f);
            }
            return "";
        };
        const std::string spec_err = load_mode(rs, "spec", spec_img);
        const std::string exact_err = load_mode(rx, "exact", exact_img);
        if (!spec_err.empty()) spec_img.clear();
        if (!exact_err.empty()) exact_img.clear();
        res.set("spec.run", spec_err.empty() ? "ok" : spec_err);
        res.set("exact.run", exact_err.empty() ? "ok" : exact_err);
        auto px = [](const std::vector<Image> &v, int frame, int x, int y) -> std::array<int, 4> {
            std::array<int, 4> r{-1, -1, -1, -1};
            if (frame >= (int)v.size()) return r;
            const Image &im = v[(size_t)frame];
            if (x < 0 || y < 0 || x >= im.w || y >= im.h) return r;
            const size_t i = ((size_t)(im.h - 1 - y) * im.w + x) * 4;  // images are stored top row first
            for (int c = 0; c < 4; ++c) r[c] = im.rgba[i + c];
            return r;
        };
        auto str4 = [](const std::array<int, 4> &a) {
            if (a[0] < 0) return std::string("-");
            return std::to_string(a[0]) + "," + std::to_string(a[1]) + "," + std::to_string(a[2]) + "," + std::to_string(a[3]);
        };
        auto to8 = [](double v) { return (int)std::nearbyint(std::min(1.0, std::max(0.0, v)) * 255.0); };  // RNE, double
        // One probe on one side: {-1 n/a, 0 fail, 1 pass} and the value shown.
        struct Judged {
            int ok = -1;
            std::string value = "-";
        };
        auto judge_count = [&](const Probe &q, const std::vector<Image> &v) {
            Judged j;
            if (q.frame >= (int)v.size()) return j;
            const Image &im = v[(size_t)q.frame];
            const int step = to8(q.f[0]), base = (int)clear[(size_t)q.frame][0];
            long long twice = 0, inside = 0, inside_once = 0;
            for (int y = 0; y < im.h; ++y)
                for (int x = 0; x < im.w; ++x) {
                    const int d = (int)im.rgba[((size_t)(im.h - 1 - y) * im.w + x) * 4] - base;
                    const int hits = d == 0 ? 0 : d == step ? 1 : 2;  // anything else: hit more than once, or garbage
                    if (hits > 1) ++twice;
                    if (x >= q.x && x < q.x1 && y >= q.y && y < q.y1) {
                        ++inside;
                        if (hits == 1) ++inside_once;
                    }
                }
            j.ok = (twice == 0 && inside_once == inside) ? 1 : 0;
            j.value = std::to_string(inside_once) + "/" + std::to_string(inside) + " once, " + std::to_string(twice) + " px >1";
            return j;
        };
        auto judge = [&](const Probe &q, const std::vector<Image> &v, const std::string &side,
                         const std::array<int, 4> &want) {
            if (q.kind == CONF_PROBE_COUNT) return judge_count(q, v);
            Judged j;
            if (q.kind == CONF_PROBE_DEPTH) {
                if (q.frame >= (int)v.size()) return j;
                const Image &im = v[(size_t)q.frame];
                if (q.x < 0 || q.y < 0 || q.x >= im.w || q.y >= im.h) return j;
                const double z = (double)im.depth[(size_t)(im.h - 1 - q.y) * im.w + q.x] / 16777215.0;
                char b[48];
                std::snprintf(b, sizeof b, "z %.7f", z);
                j.value = b;
                j.ok = (z >= q.f[0] && z <= q.hi[0]) ? 1 : 0;
                return j;
            }
            const std::array<int, 4> p = px(v, q.frame, q.x, q.y);
            j.value = str4(p);
            if (p[0] < 0) return j;
            if (q.kind == CONF_PROBE_RANGE) {
                j.ok = 1;
                for (int c = 0; c < 4; ++c) {
                    const int lo = (int)std::floor(std::clamp(q.f[c], 0.0, 1.0) * 255.0);
                    const int hi = (int)std::ceil(std::clamp(q.hi[c], 0.0, 1.0) * 255.0);
                    if (p[c] < lo || p[c] > hi) j.ok = 0;
                }
                return j;
            }
            int dmax = 0;
            for (int c = 0; c < 4; ++c) dmax = std::max(dmax, std::abs(p[c] - want[c]));
            if (side == "mesa") j.ok = (q.deviates ? dmax != 0 : dmax == 0) ? 1 : 0;
            else if (side == "spec") j.ok = dmax == 0 ? 1 : 0;
            else if (side == "exact") j.ok = dmax <= kExactTol ? 1 : 0;
            return j;  // default: gated by bit-exactness with Mesa, shown here
        };
        int n_spec_ok = 0, n_dev = 0, n_dev_seen = 0, n_ctrl_bad = 0, n_exact_ok = 0, n_range = 0, n_count = 0;
        std::vector<std::string> spec_problems;
        // per frame: the verdict of each mode over the frame's probes (the hard-case table)
        struct FrameVerdict {
            int first = -1, n = 0, n_spec = 0;
            bool mesa = true, dflt = true, spec = true, exact = true;
        };
        std::vector<FrameVerdict> fv((size_t)nframes);
        for (size_t i = 0; i < probes.size(); ++i) {
            const Probe &q = probes[i];
            std::array<int, 4> want{};
            for (int c = 0; c < 4; ++c) want[c] = to8(q.f[c]);
            want[0] = std::clamp(want[0] + o.spec_perturb, 0, 255);
            const Judged jm = judge(q, ref_img, "mesa", want), jd = judge(q, fgl_img, "default", want);
            const Judged js = spec_err.empty() ? judge(q, spec_img, "spec", want) : Judged{0, "-"};
            const Judged jx = exact_err.empty() ? judge(q, exact_img, "exact", want) : Judged{0, "-"};
            std::string verdict, expect;
            if (q.kind == CONF_PROBE_SPEC) {
                expect = str4(want);
                if (js.ok == 1) ++n_spec_ok;
                if (jx.ok == 1) ++n_exact_ok;
                if (q.deviates) {
                    ++n_dev;
                    if (jm.ok == 1) ++n_dev_seen;
                } else if (jm.ok != 1) {
                    ++n_ctrl_bad;
                }
                if (js.ok != 1) verdict = "FAIL: spec mode differs from the spec equations";
                else if (jx.ok != 1) verdict = "FAIL: exact mode is more than " + std::to_string(kExactTol) + " step from the spec equations";
                else if (jm.ok != 1 && q.deviates) verdict = "FAIL: Mesa was expected to deviate here but equals the spec";
                else if (jm.ok != 1) verdict = "FAIL: control probe, Mesa should equal the spec equations";
                else verdict = q.deviates ? "pass (Mesa deviates)" : "pass (control: Mesa agrees)";
            } else {
                if (q.kind == CONF_PROBE_RANGE) {
                    ++n_range;
                    std::array<int, 4> lo{}, hi{};
                    for (int c = 0; c < 4; ++c) {
                        lo[c] = (int)std::floor(std::clamp(q.f[c], 0.0, 1.0) * 255.0);
                        hi[c] = (int)std::ceil(std::clamp(q.hi[c], 0.0, 1.0) * 255.0);
                    }
                    expect = "undefined: " + str4(lo) + " .. " + str4(hi);
                } else if (q.kind == CONF_PROBE_DEPTH) {
                    ++n_range;
                    char b[96];
                    std::snprintf(b, sizeof b, "depth %.7f .. %.7f", q.f[0], q.hi[0]);
                    expect = b;
                } else {
                    ++n_count;
                    expect = "count 1 in [" + std::to_string(q.x) + "," + std::to_string(q.x1) + ")x[" + std::to_string(q.y) +
                             "," + std::to_string(q.y1) + "), <= 1 elsewhere";
                }
                const char *what_fails = q.kind == CONF_PROBE_RANGE   ? "outside the envelope"
                                         : q.kind == CONF_PROBE_DEPTH ? "depth outside the spec's range"
                                                                      : "coverage count is not 1";
                std::string bad;
                for (auto [name, j] : {std::pair<const char *, const Judged *>{"Mesa", &jm}, {"default", &jd}, {"spec", &js},
                                       {"exact", &jx}})
                    if (j->ok != 1) bad += std::string(bad.empty() ? "" : ", ") + name;
                if (!bad.empty()) verdict = "FAIL: " + std::string(what_fails) + " (" + bad + ")";
                else verdict = q.kind == CONF_PROBE_RANGE   ? "pass (undefined: every side inside the envelope)"
                               : q.kind == CONF_PROBE_DEPTH ? "pass (every side's depth in the spec's range)"
                                                            : "pass (every side covers exactly once)";
                if (js.ok == 1) ++n_spec_ok;
                if (jx.ok == 1) ++n_exact_ok;
            }
            if (verdict.rfind("FAIL", 0) == 0)
                spec_problems.push_back(q.what + " @(" + std::to_string(q.x) + "," + std::to_string(q.y) + ") f" +
                                        std::to_string(q.frame) + ": " + verdict.substr(6) + " [mesa " + jm.value +
                                        ", default " + jd.value + ", spec mode " + js.value + ", exact " + jx.value +
                                        ", expected " + expect + "]");
            if (q.frame >= 0 && q.frame < nframes) {
                FrameVerdict &v = fv[(size_t)q.frame];
                if (v.first < 0) v.first = (int)i;
                ++v.n;
                if (q.kind == CONF_PROBE_SPEC) ++v.n_spec;
                // Mesa at a spec probe is information (it may deviate); at range/count probes it gates
                v.mesa = v.mesa && (q.kind == CONF_PROBE_SPEC || jm.ok == 1);
                v.dflt = v.dflt && (q.kind == CONF_PROBE_SPEC || jd.ok == 1);
                v.spec = v.spec && js.ok == 1;
                v.exact = v.exact && jx.ok == 1;
            }
            const std::string pre = "probe." + std::to_string(i) + ".";
            char fb[160];
            std::snprintf(fb, sizeof fb, "%.6f,%.6f,%.6f,%.6f", q.f[0], q.f[1], q.f[2], q.f[3]);
            res.set(pre + "what", q.what);
            res.set(pre + "frame", q.frame);
            res.set(pre + "xy", std::to_string(q.x) + "," + std::to_string(q.y));
            res.set(pre + "deviates", q.deviates);
            res.set(pre + "kind", q.kind == CONF_PROBE_SPEC    ? "spec"
                                  : q.kind == CONF_PROBE_RANGE ? "undefined"
                                  : q.kind == CONF_PROBE_DEPTH ? "depth"
                                                               : "count");
            res.set(pre + "equations", expect);
            res.set(pre + "equations_float", q.kind == CONF_PROBE_SPEC ? std::string(fb) : std::string("-"));
            res.set(pre + "mesa", jm.value);
            res.set(pre + "fixedgl", jd.value);
            res.set(pre + "spec", js.value);
            res.set(pre + "exact", jx.value);
            res.set(pre + "mesa_agrees", q.kind == CONF_PROBE_SPEC ? (str4(px(ref_img, q.frame, q.x, q.y)) == expect ? 1 : 0) : -1);
            res.set(pre + "verdict", verdict);
        }
        // the hard-case table's rows: one per frame with probes
        for (int f = 0; f < nframes; ++f) {
            const FrameVerdict &v = fv[(size_t)f];
            if (v.first < 0) continue;
            const std::string pre = "hard.f" + std::to_string(f) + ".";
            const bool undefined = v.n_spec == 0 && probes[(size_t)v.first].kind == CONF_PROBE_RANGE;
            const bool bit_exact = res.integer("f" + std::to_string(f) + ".cmp.pass") == 1 &&
                                   res.integer("f" + std::to_string(f) + ".cmp.diff_pixels") == 0 &&
                                   res.integer("f" + std::to_string(f) + ".cmp.depth_diff_pixels") == 0;
            auto word = [&](bool ok) { return std::string(ok ? (undefined ? "ok (undefined)" : "pass") : "FAIL"); };
            res.set(pre + "probe", v.first);
            res.set(pre + "probes", v.n);
            res.set(pre + "mesa", v.mesa ? "ok" : "FAIL");
            res.set(pre + "default", bit_exact && v.dflt ? "pass" : "FAIL");
            res.set(pre + "spec", word(v.spec));
            res.set(pre + "exact", word(v.exact));
        }
        res.set("spec.probes", (long long)probes.size());
        res.set("spec.spec_ok", n_spec_ok);
        res.set("spec.exact_ok", n_exact_ok);
        res.set("spec.exact_tol", kExactTol);
        res.set("spec.deviating", n_dev);
        res.set("spec.deviation_seen", n_dev_seen);
        res.set("spec.control_bad", n_ctrl_bad);
        res.set("spec.range_probes", n_range);
        res.set("spec.count_probes", n_count);
        res.set("spec.perturb", o.spec_perturb);
        std::string spec_reason;
        if (probes.empty()) spec_reason = "no probes in " + ref.dir + "/probes.txt";
        for (const std::string *e : {&spec_err, &exact_err})
            if (!e->empty()) spec_reason += (spec_reason.empty() ? "" : "; ") + *e;
        for (const std::string &p : spec_problems) spec_reason += (spec_reason.empty() ? "" : "; ") + p;
        const bool spec_pass = spec_reason.empty();
        res.set("spec.status", spec_pass ? "pass" : "FAIL");
        res.set("spec.reason", spec_reason);
        spec_line = "spec mode: " + std::to_string(n_spec_ok) + "/" + std::to_string(probes.size()) +
                    " probes = spec equations (Mesa deviates at " + std::to_string(n_dev_seen) + "/" +
                    std::to_string(n_dev) + "), exact " + std::to_string(n_exact_ok) + "/" + std::to_string(probes.size());
        if (n_range || n_count)
            spec_line += " (" + std::to_string(n_range) + " undefined, " + std::to_string(n_count) + " coverage counts)";
        if (!spec_pass) {
            std::string short_reason = spec_reason.size() > 600 ? spec_reason.substr(0, 597) + "..." : spec_reason;
            problems.push_back("probe check: " + short_reason);
        }
    }
    const Stats &t = acc.total;
    std::string status;
    if (!problems.empty() || !frames_pass) status = "FAIL";
    else if (t.diff == 0 && t.ddiff == 0) status = "bit-exact";
    else status = "within";
    std::string reason;
    for (const std::string &p : problems) reason += (reason.empty() ? "" : "; ") + p;
    if (!frames_pass) {
        char b[200];
        if (t.over > 0) {
            std::snprintf(b, sizeof b, "colour: %lld px over delta %d (allowed %d px per frame)", t.over, tol_d, tol_p);
            reason += (reason.empty() ? "" : "; ") + std::string(b);
        }
        if (t.dover > 0) {
            std::snprintf(b, sizeof b, "depth: %lld px over delta %d (allowed %d px per frame)", t.dover, dtol_d, dtol_p);
            reason += (reason.empty() ? "" : "; ") + std::string(b);
        }
    }
    char line[768];
    std::snprintf(line, sizeof line,
                  "%-9s  max %3d  diff %6lld  over %5lld (tol %d/%d)  cov %4lld  psnr %6s  depth max %lld diff %lld"
                  "   %s %.3f ms  osmesa %.3f ms  x%.2f",
                  status.c_str(), t.max_delta, t.diff, t.over, tol_d, tol_p, t.cov, fmt_psnr(t.psnr).c_str(), t.dmax,
                  t.ddiff, o.fgl_label.c_str(), fgl_ms, ref_ms, ratio);
    std::string full = tag + " " + line + "   " + sp_line;
    if (!spec_line.empty()) full += "   " + spec_line;
    if (!reason.empty()) full += "   [" + reason + "]";
    return finish(status, reason, status == "FAIL" ? 1 : 0, full);
}
