// conf_report — gathers <work>/<scene>/result.txt of every scene in scenes.list into
// <out>/index.html and <out>/REPORT.md (+ img/ and summary.txt), prints the summary line.
//
// usage: conf_report --list scenes.list --work DIR --out DIR [--side fixedgl|selftest|none]
//                    [--fail-exit]   (exit 1 when a scene failed; default: exit 0 once written)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "kv.hpp"

namespace fs = std::filesystem;
using conf::KV;

namespace {

struct Scene {
    std::string name, group;
    int w = 0, h = 0, frames = 1;
    KV r;
    std::string status;  // bit-exact | within | FAIL | ERROR | SKIP | not run
    bool stale = false;  // result.txt predates this run: shown, counted as "not run"
};

std::string esc(const std::string &s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        default: o += c;
        }
    }
    return o;
}

std::string md(const std::string &s) {  // Markdown table cell
    std::string o;
    for (char c : s) {
        if (c == '|') o += "\\|";
        else o += c;
    }
    return o;
}

std::string fmtd(const char *f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string ms(const KV &r, const std::string &k) {
    if (!r.has(k) || r.get(k).empty()) return "–";
    return fmtd("%.3f", r.num(k));
}

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string mesa_version(const std::string &gl_version) {
    size_t p = gl_version.find("Mesa ");
    return p == std::string::npos ? gl_version : gl_version.substr(p + 5);
}

const char *status_class(const std::string &s) {
    if (s == "bit-exact") return "exact";
    if (s == "within") return "within";
    if (s == "FAIL" || s == "ERROR") return "fail";
    return "skip";
}

struct Row {
    std::string label, prefix;
};

bool read_raw(const std::string &path, std::vector<unsigned char> &out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

// Reads <dir>/f<N>.png with OpenImageIO (unassociated alpha) and checks it against the raw
// bytes the runner wrote beside it. Returns "" or an error.
std::string oiio_load(const std::string &dir, int f, OIIO::ImageBuf &buf) {
    const std::string base = dir + "/f" + std::to_string(f);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    buf = OIIO::ImageBuf(base + ".png", 0, 0, nullptr, &config);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) return "cannot read " + base + ".png: " + buf.geterror();
    const OIIO::ImageSpec &sp = buf.spec();
    if (sp.nchannels != 4) return base + ".png: expected 4 channels";
    std::vector<unsigned char> px((size_t)sp.width * sp.height * 4), raw;
    buf.get_pixels(OIIO::ROI(0, sp.width, 0, sp.height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8, px.data());
    if (!read_raw(base + ".rgba", raw) || raw != px)
        return base + ".png does not round-trip through OIIO (premultiplied alpha?) against " + base + ".rgba";
    return "";
}

// The OpenImageIO half of the comparison, for one scene of this run: every frame's PNGs are read
// back with OIIO, and OIIO::ImageBufAlgo::compare (threshold = the scene's tolerance + 0.5 step)
// must agree with conf_check's own counts (max channel delta, pixels over the tolerance), for
// fixedgl vs llvmpipe and softpipe vs llvmpipe. Results go into r under "oiio.".
// Returns "" when everything agrees.
std::string oiio_crosscheck(const std::string &work, const std::string &name, int frames, KV &r) {
    const fs::path sd = fs::path(work) / name;
    const int tol = (int)r.integer("tol_delta");
    const float thr = ((float)tol + 0.5f) / 255.0f;
    std::string err;
    double worst = 0, psnr = INFINITY;
    long long nfail = 0;
    int compared = 0;
    for (int f = 0; f < frames && err.empty(); ++f) {
        OIIO::ImageBuf ref, cand, sp;
        const std::string fs_ = "f" + std::to_string(f);
        err = oiio_load((sd / "osmesa").string(), f, ref);
        if (!err.empty()) break;
        struct Side { const char *dir, *prefix; OIIO::ImageBuf *buf; };
        for (Side side : {Side{"fixedgl", ".cmp.", &cand}, Side{"softpipe", ".sp_vs_ref.", &sp}}) {
            if (!r.has(fs_ + side.prefix + "max_delta")) continue;  // not compared (no fixedgl / no softpipe)
            err = oiio_load((sd / side.dir).string(), f, *side.buf);
            if (!err.empty()) break;
            OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(*side.buf, ref, thr, thr);
            // (cr.error is not a harness error: OIIO 2.4 sets it whenever some value failed.)
            const long long own_max = r.integer(fs_ + side.prefix + "max_delta");
            const long long own_over = r.integer(fs_ + side.prefix + "over_pixels");
            const long long omax = std::lround(cr.maxerror * 255.0);
            r.set(fs_ + side.prefix + "oiio_maxerror", fmtd("%.3f", cr.maxerror * 255.0));
            r.set(fs_ + side.prefix + "oiio_nfail", (long long)cr.nfail);
            r.set(fs_ + side.prefix + "oiio_psnr", std::isinf(cr.PSNR) ? std::string("inf") : fmtd("%.2f", cr.PSNR));
            if (omax != own_max || (long long)cr.nfail != own_over) {
                char b[256];
                std::snprintf(b, sizeof b, "OIIO compare disagrees with conf_check in frame %d (%s): OIIO max %lld fails %lld, "
                              "conf_check max %lld over %lld", f, side.dir, omax, (long long)cr.nfail, own_max, own_over);
                err = b;
                break;
            }
            if (side.buf == &cand) {
                worst = std::max(worst, cr.maxerror * 255.0);
                nfail += (long long)cr.nfail;
                psnr = std::min(psnr, (double)cr.PSNR);
            }
            ++compared;
        }
    }
    r.set("oiio.status", err.empty() ? "agrees" : "DISAGREES");
    r.set("oiio.compared", compared);
    r.set("oiio.maxerror", fmtd("%.3f", worst));
    r.set("oiio.nfail", nfail);
    r.set("oiio.psnr", std::isinf(psnr) ? std::string("inf") : fmtd("%.2f", psnr));
    r.set("oiio.error", err);
    KV o;
    for (auto &[k, v] : r.m)
        if (k.rfind("oiio.", 0) == 0 || k.find(".oiio_") != std::string::npos) o.m[k] = v;
    o.save((sd / "oiio.txt").string());
    return err;
}

}  // namespace

int main(int argc, char **argv) {
    std::string list, work, out, side = "fixedgl";
    bool fail_exit = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
        if (a == "--list") list = next();
        else if (a == "--work") work = next();
        else if (a == "--out") out = next();
        else if (a == "--side") side = next();
        else if (a == "--fail-exit") fail_exit = true;
        else {
            std::fprintf(stderr, "usage: conf_report --list FILE --work DIR --out DIR [--side S] [--fail-exit]\n");
            return 2;
        }
    }
    if (list.empty() || work.empty() || out.empty()) {
        std::fprintf(stderr, "conf_report: --list, --work and --out are required\n");
        return 2;
    }
    std::ifstream lf(list);
    if (!lf) {
        std::fprintf(stderr, "conf_report: cannot read %s (build the project first)\n", list.c_str());
        return 2;
    }
    std::vector<Scene> scenes;
    for (std::string line; std::getline(lf, line);) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
        if (f.size() < 4) continue;
        Scene s;
        s.name = f[0];
        s.w = std::atoi(f[1].c_str());
        s.h = std::atoi(f[2].c_str());
        s.frames = std::max(1, std::atoi(f[3].c_str()));
        s.group = f.size() > 8 ? f[8] : "";
        const fs::path rp = fs::path(work) / s.name / "result.txt";
        s.r = KV::load(rp.string());
        s.status = s.r.loaded ? s.r.get("status", "ERROR") : "not run";
        std::error_code e1, e2;
        const fs::path stamp = fs::path(work) / ".run_start";
        if (s.r.loaded && fs::exists(stamp, e1) && fs::last_write_time(rp, e1) < fs::last_write_time(stamp, e2)) {
            s.stale = true;  // left over from an earlier run (e.g. ctest -R ran a subset)
            s.status = "not run";
        }
        scenes.push_back(std::move(s));
    }

    // ---- the OpenImageIO cross-check (PNG read-back + ImageBufAlgo::compare) ------------
    int n_oiio = 0, n_oiio_bad = 0;
    for (Scene &s : scenes) {
        if (s.stale || !s.r.loaded || (s.status != "bit-exact" && s.status != "within" && s.status != "FAIL")) continue;
        if (!s.r.has("f0.cmp.max_delta")) continue;  // the fixedgl side did not produce images
        ++n_oiio;
        const std::string err = oiio_crosscheck(work, s.name, s.frames, s.r);
        if (!err.empty()) {
            ++n_oiio_bad;
            s.status = "FAIL";
            s.r.set("reason", (s.r.get("reason").empty() ? "" : s.r.get("reason") + "; ") + err);
            std::fprintf(stderr, "conf_report: %s: %s\n", s.name.c_str(), err.c_str());
        }
    }

    // ---- copy images -------------------------------------------------------------------
    std::error_code ec;
    fs::create_directories(out, ec);
    fs::remove_all(fs::path(out) / "img", ec);
    auto copy_img = [&](const Scene &s, const std::string &src_rel, const std::string &dst_name) -> std::string {
        fs::path src = fs::path(work) / s.name / src_rel;
        if (!fs::exists(src)) return "";
        fs::path dst_dir = fs::path(out) / "img" / s.name;
        fs::create_directories(dst_dir, ec);
        fs::copy_file(src, dst_dir / dst_name, fs::copy_options::overwrite_existing, ec);
        return ec ? "" : "img/" + s.name + "/" + dst_name;
    };

    // ---- summary ---------------------------------------------------------------------
    int n_exact = 0, n_within = 0, n_fail = 0, n_skip = 0, n_notrun = 0;
    std::vector<double> ratios, ratios_min;
    for (const Scene &s : scenes) {
        if (s.status == "bit-exact") ++n_exact;
        else if (s.status == "within") ++n_within;
        else if (s.status == "FAIL" || s.status == "ERROR") ++n_fail;
        else if (s.status == "SKIP") ++n_skip;
        else ++n_notrun;
        double r = s.r.num("time_ratio", 0.0);
        if (r > 0 && !s.stale && (s.status == "bit-exact" || s.status == "within" || s.status == "FAIL"))
            ratios.push_back(r);
        double rm = s.r.num("time_ratio_min", 0.0);
        if (rm > 0 && !s.stale && (s.status == "bit-exact" || s.status == "within" || s.status == "FAIL"))
            ratios_min.push_back(rm);
    }
    const double med_ratio = median(ratios);
    const std::string ratio_s = std::isnan(med_ratio) ? "n/a" : fmtd("%.2fx", med_ratio);
    const double med_ratio_min = median(ratios_min);
    const std::string ratio_min_s = std::isnan(med_ratio_min) ? "n/a" : fmtd("%.2fx", med_ratio_min);
    // "Mesa deviates" checks (fixedgl's spec mode against the spec equations)
    int n_dev = 0, n_dev_pass = 0;
    long long n_probes = 0, n_probes_ok = 0, n_probes_dev = 0;
    for (const Scene &s : scenes) {
        if (s.stale || !s.r.has("spec.status") || s.r.get("spec.status") == "n/a") continue;
        ++n_dev;
        if (s.r.get("spec.status") == "pass") ++n_dev_pass;
        n_probes += s.r.integer("spec.probes");
        n_probes_ok += s.r.integer("spec.spec_ok");
        n_probes_dev += s.r.integer("spec.deviation_seen");
    }
    int n_dev_na = 0;
    for (const Scene &s : scenes)
        if (!s.stale && s.r.get("spec.status") == "n/a") ++n_dev_na;
    std::string dev_summary = "Mesa deviates: " + std::to_string(n_dev) + " scenes checked in fixedgl's spec mode against "
                              "the spec equations: " + std::to_string(n_dev_pass) + " pass, " +
                              std::to_string(n_dev - n_dev_pass) + " fail (" + std::to_string(n_probes_ok) + "/" +
                              std::to_string(n_probes) + " probes equal the equations; Mesa deviates at " +
                              std::to_string(n_probes_dev) + ")";
    if (n_dev == 0 && n_dev_na > 0)
        dev_summary = "Mesa deviates: " + std::to_string(n_dev_na) + " scenes, spec-mode check n/a (the self-test side has no spec mode)";
    const Scene *env = nullptr;
    for (const Scene &s : scenes)
        if (s.r.has("ref.gl_renderer")) {
            env = &s;
            break;
        }
    const Scene *fenv = nullptr;
    for (const Scene &s : scenes)
        if (s.r.has("fgl.gl_renderer")) {
            fenv = &s;
            break;
        }
    const Scene *senv = nullptr;
    for (const Scene &s : scenes)
        if (s.r.has("sp.gl_renderer")) {
            senv = &s;
            break;
        }
    std::string label = "fixedgl";
    for (const Scene &s : scenes)
        if (s.r.has("fgl_label")) {
            label = s.r.get("fgl_label");
            break;
        }

    std::string summary = std::to_string(scenes.size()) + " scenes: " + std::to_string(n_exact) + " bit-exact, " +
                          std::to_string(n_within) + " within tolerance, " + std::to_string(n_fail) + " failing";
    if (n_skip || n_notrun)
        summary += " (" + std::to_string(n_skip) + " skipped, " + std::to_string(n_notrun) + " not run)";
    summary += "; median time " + label + "/OSMesa " + ratio_s;

    char when[64];
    std::time_t now = std::time(nullptr);
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));

    std::string banner;
    if (side == "none")
        banner = "The fixedgl side is not built (CMake target <code>fixedgl_osmesa</code> is missing): only the "
                 "reference (llvmpipe) and softpipe were rendered; every scene is SKIP.";
    else if (side == "selftest" || label == "selftest")
        banner = "SELF-TEST: the &ldquo;fixedgl&rdquo; side of this report is the system OSMesa again "
                 "(conf_runner_selftest), which proves the harness end to end; it says nothing about fixedgl.";

    // ---- rows of numbers -------------------------------------------------------------
    const std::vector<Row> rows = {{label + " vs OSMesa llvmpipe (gating)", "cmp."},
                                   {"softpipe vs llvmpipe (reference floor)", "sp_vs_ref."},
                                   {label + " vs softpipe", "fgl_vs_sp."}};
    auto cells = [](const KV &r, const std::string &p) -> std::vector<std::string> {
        if (!r.has(p + "max_delta")) return {};
        return {r.get(p + "max_delta"), r.get(p + "diff_pixels"), r.get(p + "over_pixels"), r.get(p + "cov_mismatch"),
                r.get(p + "psnr"), r.get(p + "depth_max_delta"), r.get(p + "depth_diff_pixels")};
    };
    const std::vector<std::string> heads = {"max &Delta;", "px differing", "px over tol", "coverage mismatch",
                                            "PSNR dB", "depth max &Delta;", "depth px differing"};
    const std::vector<std::string> heads_md = {"max Δ", "px differing", "px over tol", "coverage mismatch",
                                               "PSNR dB", "depth max Δ", "depth px differing"};

    // ---- HTML ------------------------------------------------------------------------
    std::ostringstream h;
    h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>fixedgl conformance report</title><style>\n"
         "body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#222;background:#fafafa}\n"
         "h1{margin:0 0 4px}h2{margin:28px 0 8px;border-bottom:1px solid #ccc}h3{margin:0 0 6px}\n"
         "table{border-collapse:collapse;margin:6px 0}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
         "table.list td,table.list th{font-size:12.5px;white-space:nowrap;padding:1px 5px}"
         "th{background:#eee}td.l,th.l{text-align:left}\n"
         ".exact{background:#cfeecf}.within{background:#fff1b8}.fail{background:#f8c4c4}.skip{background:#e4e4e4}\n"
         ".badge{display:inline-block;padding:1px 8px;border-radius:8px;font-weight:600}\n"
         ".cards{display:flex;gap:12px;margin:12px 0}.card{padding:10px 16px;border-radius:8px;min-width:110px}"
         ".card b{display:block;font-size:26px}\n"
         ".scene{background:#fff;border:1px solid #ddd;border-radius:8px;padding:12px;margin:14px 0}\n"
         ".frames{display:flex;flex-wrap:wrap;gap:6px 28px}.imgs{display:flex;gap:8px;flex-wrap:wrap;align-items:flex-start;margin:4px 0}"
         ".imgs figure{margin:0}.imgs figcaption{font-size:12px;color:#555}\n"
         "img.px{image-rendering:pixelated;border:1px solid #bbb;background:"
         "repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/12px 12px}\n"
         ".banner{background:#ffe9a8;border:1px solid #e0b000;padding:8px 12px;border-radius:6px}\n"
         "details.group{margin:10px 0}details.group>summary{font-size:17px;font-weight:600;cursor:pointer;padding:6px 8px;"
         "background:#eef;border:1px solid #ccd;border-radius:6px}\n"
         "tr.grp td{background:#e8e8f4;font-weight:600;text-align:left}\n"
         "table.probes td,table.probes th{font-size:12.5px;padding:1px 5px}\n"
         ".note{color:#555}.legend span{display:inline-block;width:12px;height:12px;margin:0 4px 0 12px;"
         "vertical-align:middle;border:1px solid #999}\n"
         "</style></head><body>\n";
    h << "<h1>fixedgl conformance report</h1><div class=\"note\">generated " << esc(when) << " from "
      << esc(fs::absolute(work).string()) << "</div>\n";
    if (!banner.empty()) h << "<p class=\"banner\">" << banner << "</p>\n";
    h << "<div class=\"cards\">"
      << "<div class=\"card skip\">scenes<b>" << scenes.size() << "</b></div>"
      << "<div class=\"card exact\">bit-exact<b>" << n_exact << "</b></div>"
      << "<div class=\"card within\">within tolerance<b>" << n_within << "</b></div>"
      << "<div class=\"card fail\">failing<b>" << n_fail << "</b></div>"
      << "<div class=\"card skip\">skipped / not run<b>" << n_skip << " / " << n_notrun << "</b></div>"
      << "<div class=\"card skip\">median time " << esc(label) << "/OSMesa<b>" << esc(ratio_s) << "</b></div>"
      << "<div class=\"card " << (n_dev == n_dev_pass ? "exact" : "fail") << "\">Mesa-deviates checks<b>" << n_dev_pass
      << " / " << n_dev << "</b></div>"
      << "</div>\n<p><b>" << esc(summary) << "</b><br><span class=\"note\">median time ratio is the median over "
         "scenes of (median ms " << esc(label) << ") / (median ms llvmpipe); the same over per-scene minima: "
      << esc(ratio_min_s) << "</span><br>OpenImageIO cross-check: " << n_oiio << " scenes read back from PNG (unassociated "
         "alpha) and compared with OIIO::ImageBufAlgo::compare; "
      << (n_oiio_bad ? "<b>" + std::to_string(n_oiio_bad) + " disagree with the harness's own counts</b>"
                     : std::string("all agree with the harness's own counts"))
      << ".<br><b>" << esc(dev_summary) << "</b><br><span class=\"note\">For the scenes "
         "marked &ldquo;Mesa deviates&rdquo; fixedgl is also run with FIXEDGL_MODE=spec (gating) and FIXEDGL_MODE=exact "
         "(shown), and the probe pixels are compared with the spec's lighting equations evaluated in double "
         "(conformance/scenes/spec_eq.c) and rounded to nearest to 8 bits.</span></p>\n";

    // the scenes that need attention, first
    {
        bool any = false;
        for (const Scene &s : scenes) {
            if (s.status == "bit-exact" || s.status == "SKIP" || s.status == "not run") continue;
            if (!any) h << "<h2>Needs attention</h2><table class=\"list\"><tr><th class=\"l\">scene</th><th class=\"l\">status</th>"
                           "<th class=\"l\">frames differing (max &Delta; / px)</th><th class=\"l\">reason</th></tr>\n";
            any = true;
            std::string fr;
            for (int f = 0; f < s.frames; ++f) {
                const std::string k = "f" + std::to_string(f) + ".cmp.";
                if (s.r.integer(k + "diff_pixels") || s.r.integer(k + "depth_diff_pixels"))
                    fr += (fr.empty() ? "" : ", ") + std::to_string(f) + " (" + s.r.get(k + "max_delta") + " / " +
                          s.r.get(k + "diff_pixels") + ")";
            }
            std::string why = s.r.get("reason");
            if (why.size() > 220) why = why.substr(0, 217) + "...";
            h << "<tr><td class=\"l\"><a href=\"#" << esc(s.name) << "\">" << esc(s.name) << "</a></td><td class=\"l "
              << status_class(s.status) << "\">" << esc(s.status) << "</td><td class=\"l\">" << esc(fr.empty() ? "-" : fr)
              << "</td><td class=\"l\" style=\"white-space:normal\">" << esc(why) << "</td></tr>\n";
        }
        if (any) h << "</table>\n";
    }

    auto env_row = [&](std::ostringstream &o, const char *name, const Scene *s, const std::string &p) {
        o << "<tr><td class=\"l\">" << name << "</td>";
        if (!s) {
            o << "<td class=\"l\" colspan=\"5\">not run</td></tr>\n";
            return;
        }
        o << "<td class=\"l\">" << esc(s->r.get(p + "gl_renderer")) << "</td><td class=\"l\">"
          << esc(s->r.get(p + "gl_version")) << "</td><td>" << esc(s->r.get(p + "subpixel_bits")) << "</td><td class=\"l\">"
          << esc(s->r.get(p + "library")) << "</td><td>" << esc(s->r.get(p + "lp_num_threads")) << "</td></tr>\n";
    };
    h << "<h2>Environment</h2><table><tr><th class=\"l\">side</th><th class=\"l\">GL_RENDERER</th>"
         "<th class=\"l\">GL_VERSION</th><th>GL_SUBPIXEL_BITS</th><th class=\"l\">library</th><th>LP_NUM_THREADS</th></tr>\n";
    env_row(h, "OSMesa llvmpipe (reference)", env, "ref.");
    env_row(h, "OSMesa softpipe (second opinion, never gates)", senv, "sp.");
    env_row(h, label.c_str(), fenv, "fgl.");
    h << "</table>\n";
    if (env) h << "<p>Mesa version: <b>" << esc(mesa_version(env->r.get("ref.gl_version"))) << "</b>. ";
    h << "Times are ms per frame (draw + glFinish, read-back excluded), the median of " << esc(env ? env->r.get("ref.reps_min", "5") : "5")
      << " or more repetitions (short frames are repeated for at least 40 ms; softpipe, which never gates, is timed once); images are shown without alpha (the "
         "comparison covers RGBA; the RGBA PNGs are in img/). The machine is shared and ctest runs scenes in parallel, so "
         "read small time ratios with care. Status: bit-exact = no pixel and no "
         "depth value differs; within = differences inside the scene's declared tolerance (reason given).</p>\n";

    // ---- the hard-case table: one row per frame of every hard_* / dev_* scene with probes ----
    // (conf_check's hard.f<N>.* keys: the frame's first probe is the representative one; the
    // verdicts cover all of the frame's probes; default = bit-exact with llvmpipe)
    struct HardRow {
        std::string scene, frame, what, kind, mesa, spec_says, dflt, spec, exact, v_mesa, v_dflt, v_spec, v_exact;
    };
    std::vector<HardRow> hard_rows;
    int n_hard_fail = 0;
    for (const Scene &s : scenes) {
        if (s.stale || !(s.name.rfind("hard_", 0) == 0 || s.name.rfind("dev_", 0) == 0)) continue;
        for (int f = 0; f < s.frames; ++f) {
            const std::string pre = "hard.f" + std::to_string(f) + ".";
            if (!s.r.has(pre + "probe")) continue;
            const std::string pp = "probe." + s.r.get(pre + "probe") + ".";
            HardRow h;
            h.scene = s.name;
            h.frame = std::to_string(f);
            h.what = s.r.get(pp + "what");
            h.kind = s.r.get(pp + "kind");
            h.mesa = s.r.get(pp + "mesa");
            h.spec_says = s.r.get(pp + "equations");
            if (h.kind == "spec" && s.r.integer(pp + "mesa_agrees") == 0) h.mesa += " (deviates)";
            h.dflt = s.r.get(pp + "fixedgl");
            h.spec = s.r.get(pp + "spec");
            h.exact = s.r.get(pp + "exact");
            h.v_mesa = s.r.get(pre + "mesa");
            h.v_dflt = s.r.get(pre + "default");
            h.v_spec = s.r.get(pre + "spec");
            h.v_exact = s.r.get(pre + "exact");
            if (h.v_dflt == "FAIL" || h.v_spec == "FAIL" || h.v_exact == "FAIL" || h.v_mesa == "FAIL") ++n_hard_fail;
            hard_rows.push_back(h);
        }
    }
    const std::string hard_summary = "hard cases: " + std::to_string(hard_rows.size()) + " frames with probes, " +
                                     std::to_string(hard_rows.size() - (size_t)n_hard_fail) + " pass in every mode, " +
                                     std::to_string(n_hard_fail) + " fail";
    if (!hard_rows.empty()) {
        auto vcell = [&](const std::string &v) {
            const char *c = v == "FAIL" ? "fail" : v.rfind("ok (", 0) == 0 ? "within" : "exact";
            return std::string("<td class=\"l ") + c + "\">" + esc(v) + "</td>";
        };
        h << "<h2 id=\"hard-cases\">Hard cases</h2><p class=\"note\">" << esc(hard_summary)
          << ". One row per frame of the hard-case and Mesa-deviates scenes; the values are those of the frame's first "
             "probe (all of the frame's probes are in the scene's section). <b>default</b> gates on bit-exactness with "
             "llvmpipe (and, at undefined / count / depth probes, the same rule as the others); <b>spec</b> gates on the "
             "spec's value where it is defined (RNE to 8 bits, exact); <b>exact</b> gates within "
          << "1 step of it; where the spec leaves the result undefined every side gates "
             "only on no crash, the reference's GL errors, determinism and the stated envelope (&ldquo;ok "
             "(undefined)&rdquo;).</p>\n<table class=\"list\"><tr><th class=\"l\">case</th><th class=\"l\">scene / frame</th>"
             "<th class=\"l\">OSMesa llvmpipe</th><th class=\"l\">spec says</th><th class=\"l\">fixedgl default</th>"
             "<th class=\"l\">fixedgl spec</th><th class=\"l\">fixedgl exact</th><th>OSMesa</th><th>default</th><th>spec</th>"
             "<th>exact</th></tr>\n";
        for (const HardRow &r : hard_rows)
            h << "<tr><td class=\"l\">" << esc(r.what) << "</td><td class=\"l\"><a href=\"#" << esc(r.scene) << "\">"
              << esc(r.scene) << "</a> f" << r.frame << "</td><td class=\"l\">" << esc(r.mesa) << "</td><td class=\"l\">"
              << esc(r.spec_says) << "</td><td class=\"l\">" << esc(r.dflt) << "</td><td class=\"l\">" << esc(r.spec)
              << "</td><td class=\"l\">" << esc(r.exact) << "</td>" << vcell(r.v_mesa) << vcell(r.v_dflt) << vcell(r.v_spec)
              << vcell(r.v_exact) << "</tr>\n";
        h << "</table>\n";
    }

    // per-group counts (scenes.list keeps each group's scenes together)
    struct GroupInfo {
        int n = 0, exact = 0, within = 0, fail = 0, other = 0;
    };
    std::map<std::string, GroupInfo> groups;
    for (const Scene &s : scenes) {
        GroupInfo &g = groups[s.group];
        ++g.n;
        if (s.status == "bit-exact") ++g.exact;
        else if (s.status == "within") ++g.within;
        else if (s.status == "FAIL" || s.status == "ERROR") ++g.fail;
        else ++g.other;
    }
    auto group_line = [&](const std::string &name) {
        const GroupInfo &g = groups[name];
        std::string t = (name.empty() ? std::string("(no group)") : name) + " — " + std::to_string(g.n) + " scenes: " +
                        std::to_string(g.exact) + " bit-exact";
        if (g.within) t += ", " + std::to_string(g.within) + " within tolerance";
        if (g.fail) t += ", " + std::to_string(g.fail) + " failing";
        if (g.other) t += ", " + std::to_string(g.other) + " skipped / not run";
        return t;
    };
    auto spec_cell = [](const KV &r) -> std::string {
        if (!r.has("spec.status")) return "<td></td>";
        const std::string st = r.get("spec.status");
        if (st == "n/a") return "<td class=\"l skip\">n/a</td>";
        return std::string("<td class=\"l ") + (st == "pass" ? "exact" : "fail") + "\">" + (st == "pass" ? "pass " : "FAIL ") +
               esc(r.get("spec.spec_ok")) + "/" + esc(r.get("spec.probes")) + "</td>";
    };

    h << "<h2>Scenes</h2><p class=\"note\">Grouped by scene file; the per-scene sections below are folded by group "
         "(a group with a failing scene starts open). The last column but one is the &ldquo;Mesa deviates&rdquo; "
         "check: probes where fixedgl's spec mode equals the spec equations.</p>"
         "<table class=\"list\"><tr><th class=\"l\">scene</th><th class=\"l\">status</th>"
         "<th>size&times;frames</th><th>tol</th><th>max &Delta;</th><th>px diff</th><th>px over</th><th>cov</th>"
         "<th>PSNR</th><th>depth &Delta;</th><th>ms " << esc(label) << "</th><th>ms llvmpipe</th><th>ratio</th>"
         "<th>ms softpipe</th><th>softpipe vs llvmpipe<br>max &Delta; / px</th><th class=\"l\">Mesa deviates:<br>spec mode</th></tr>\n";
    std::string cur_group = "\x01";
    for (const Scene &s : scenes) {
        const KV &r = s.r;
        if (s.group != cur_group) {
            cur_group = s.group;
            h << "<tr class=\"grp\"><td colspan=\"16\"><a href=\"#group-" << esc(s.group) << "\">" << esc(group_line(s.group))
              << "</a></td></tr>\n";
        }
        h << "<tr><td class=\"l\"><a href=\"#" << esc(s.name) << "\">" << esc(s.name) << "</a></td><td class=\"l "
          << status_class(s.status) << "\">" << esc(s.stale ? "stale: " + s.r.get("status") : s.status) << "</td><td>"
          << s.w << "&times;" << s.h
          << (s.frames > 1 ? "&times;" + std::to_string(s.frames) : "") << "</td><td>" << esc(r.get("tol_delta", "0")) << "/" << esc(r.get("tol_pixels", "0")) << "</td>";
        auto c = cells(r, "cmp.");
        if (c.empty()) {
            std::string why = r.get("reason");
            if (why.size() > 60) why = why.substr(0, 57) + "...";
            h << "<td colspan=\"6\" class=\"l\">" << esc(why) << "</td>";
        }
        else
            h << "<td>" << c[0] << "</td><td>" << c[1] << "</td><td>" << c[2] << "</td><td>" << c[3] << "</td><td>" << c[4]
              << "</td><td>" << c[5] << "</td>";
        h << "<td>" << ms(r, "fgl.ms_median") << "</td><td>" << ms(r, "ref.ms_median") << "</td><td>"
          << (r.has("time_ratio") ? fmtd("%.2f", r.num("time_ratio")) : "–") << "</td><td>" << ms(r, "sp.ms_median")
          << "</td><td>";
        if (r.has("sp_vs_ref.max_delta"))
            h << esc(r.get("sp_vs_ref.max_delta")) << " / " << esc(r.get("sp_vs_ref.diff_pixels"));
        else
            h << "–";
        h << "</td>" << spec_cell(r) << "</tr>\n";
    }
    h << "</table>\n";
    h << "<p class=\"legend\">Heat map: grey = equal (dimmed reference)<span style=\"background:#286eff\"></span>1 step"
         "<span style=\"background:#00c83c\"></span>2&ndash;3<span style=\"background:#ffdc00\"></span>4&ndash;15"
         "<span style=\"background:#ff1e00\"></span>16+<span style=\"background:#ff00ff\"></span>drawn by OSMesa only"
         "<span style=\"background:#00e6ff\"></span>drawn by " << esc(label) << " only. Depth heat map (only when depth "
         "differs): blue 1 LSB, green &le;16, yellow &le;4096, red more (24-bit units).</p>\n";

    // per-scene sections, folded by group
    cur_group = "\x01";
    for (const Scene &s : scenes) {
        const KV &r = s.r;
        if (s.group != cur_group) {
            if (cur_group != "\x01") h << "</details>\n";
            cur_group = s.group;
            const GroupInfo &g = groups[s.group];
            h << "<details class=\"group\" id=\"group-" << esc(s.group) << "\"" << (g.fail ? " open" : "") << "><summary>"
              << esc(group_line(s.group)) << "</summary>\n";
        }
        h << "<div class=\"scene\" id=\"" << esc(s.name) << "\"><h3>" << esc(s.name) << " <span class=\"badge "
          << status_class(s.status) << "\">" << esc(s.stale ? "stale: " + s.r.get("status") + " (earlier run)" : s.status)
          << "</span> <span class=\"note\">" << esc(s.group) << ", "
          << s.w << "x" << s.h << (s.frames > 1 ? ", " + std::to_string(s.frames) + " frames" : "") << "</span></h3>\n";
        if (!r.get("desc").empty()) h << "<div>" << esc(r.get("desc")) << "</div>\n";
        h << "<div class=\"note\">tolerance " << esc(r.get("tol_delta", "0")) << "/" << esc(r.get("tol_pixels", "0"))
          << (r.get("tol_reason").empty() ? "" : " &mdash; " + esc(r.get("tol_reason"))) << "; depth "
          << esc(r.get("depth_tol_delta", "0")) << "/" << esc(r.get("depth_tol_pixels", "0"))
          << (r.get("depth_tol_reason").empty() ? "" : " &mdash; " + esc(r.get("depth_tol_reason"))) << "</div>\n";
        if (!r.get("mesa_note").empty())
            h << "<div><b>Mesa deviates:</b> " << esc(r.get("mesa_note")) << "</div>\n";
        if (r.has("spec.status")) {
            const std::string st = r.get("spec.status");
            h << "<div>Spec-mode check: <span class=\"badge " << (st == "pass" ? "exact" : st == "n/a" ? "skip" : "fail") << "\">"
              << esc(st) << "</span> " << esc(r.get("spec.spec_ok", "0")) << "/" << esc(r.get("spec.probes", "0"))
              << " probes: fixedgl spec mode = spec equations; Mesa deviates at " << esc(r.get("spec.deviation_seen", "0")) << "/"
              << esc(r.get("spec.deviating", "0")) << " deviating probes; exact mode " << esc(r.get("spec.exact_ok", "0")) << "/"
              << esc(r.get("spec.probes", "0"));
            if (r.integer("spec.perturb")) h << " <b>(expected values perturbed by " << esc(r.get("spec.perturb")) << ")</b>";
            if (st == "n/a") h << " &mdash; " << esc(r.get("spec.reason"));
            h << "</div>\n<table class=\"probes\"><tr><th class=\"l\">probe</th><th>frame</th><th>x,y</th><th>Mesa llvmpipe</th>"
                 "<th>fixedgl default</th><th>fixedgl spec</th><th>fixedgl exact</th><th>spec equations</th>"
                 "<th>equations (float)</th><th class=\"l\">verdict</th></tr>\n";
            for (int i = 0; r.has("probe." + std::to_string(i) + ".what"); ++i) {
                const std::string pre = "probe." + std::to_string(i) + ".";
                const std::string v = r.get(pre + "verdict");
                auto cell = [&](const std::string &k, bool bold) {
                    const std::string x = r.get(pre + k);
                    return std::string("<td") + (bold ? " style=\"font-weight:600\"" : "") + ">" + esc(x) + "</td>";
                };
                const bool dev = r.integer(pre + "deviates") != 0;
                h << "<tr><td class=\"l\">" << esc(r.get(pre + "what")) << (dev ? "" : "") << "</td><td>" << esc(r.get(pre + "frame"))
                  << "</td><td>" << esc(r.get(pre + "xy")) << "</td>" << cell("mesa", dev) << cell("fixedgl", false)
                  << cell("spec", false) << cell("exact", false) << cell("equations", false) << cell("equations_float", false)
                  << "<td class=\"l " << (v.rfind("FAIL", 0) == 0 ? "fail" : "exact") << "\">" << esc(v) << "</td></tr>\n";
            }
            h << "</table>\n";
        }
        if (!r.get("reason").empty()) h << "<div><b>" << esc(r.get("reason")) << "</b></div>\n";
        h << "<table><tr><th class=\"l\">comparison</th>";
        for (auto &x : heads) h << "<th>" << x << "</th>";
        h << "</tr>\n";
        for (const Row &row : rows) {
            auto c = cells(r, row.prefix);
            if (c.empty()) continue;
            h << "<tr><td class=\"l\">" << esc(row.label) << "</td>";
            for (auto &x : c) h << "<td>" << esc(x) << "</td>";
            h << "</tr>\n";
        }
        h << "</table>\n";
        if (r.has("cmp.worst_pixel"))
            h << "<div class=\"note\">worst pixel (x,y from the top left): " << esc(r.get("cmp.worst_pixel")) << "</div>\n";
        if (r.has("oiio.status"))
            h << "<div class=\"note\">OIIO::ImageBufAlgo::compare (" << esc(label) << " vs llvmpipe, all frames): max error "
              << esc(r.get("oiio.maxerror")) << ", fails " << esc(r.get("oiio.nfail")) << ", PSNR " << esc(r.get("oiio.psnr"))
              << " &mdash; " << esc(r.get("oiio.status")) << " with the harness's counts (" << esc(r.get("oiio.compared"))
              << " comparisons incl. softpipe)</div>\n";
        h << "<div>ms per frame, median (min): " << esc(label) << " <b>" << ms(r, "fgl.ms_median") << "</b> ("
          << ms(r, "fgl.ms_min") << "), OSMesa llvmpipe <b>" << ms(r, "ref.ms_median") << "</b> (" << ms(r, "ref.ms_min")
          << "), softpipe " << ms(r, "sp.ms_median") << " (" << ms(r, "sp.ms_min") << ")";
        if (r.has("time_ratio")) h << " &mdash; ratio " << esc(label) << "/llvmpipe " << fmtd("%.2f", r.num("time_ratio"));
        h << "</div>\n";
        // integer zoom (pixelated): about 256 px for one frame, about 128 px per frame otherwise
        const int target = s.frames > 1 ? 128 : 256;
        int scale = std::max(1, target / std::max(1, std::max(s.w, s.h)));
        int dw = s.w * scale, dh = s.h * scale;
        if (s.frames > 1 && std::max(s.w, s.h) > 160) {  // shrink big multi-frame scenes
            dw = s.w * 160 / std::max(s.w, s.h);
            dh = s.h * 160 / std::max(s.w, s.h);
        }
        h << "<div class=\"frames\">";
        for (int f = 0; f < s.frames; ++f) {
            const std::string fs_ = "f" + std::to_string(f);
            std::string fimg = copy_img(s, "fixedgl/view_" + fs_ + ".png", "fixedgl_" + fs_ + ".png");
            std::string oimg = copy_img(s, "osmesa/view_" + fs_ + ".png", "osmesa_" + fs_ + ".png");
            copy_img(s, "fixedgl/" + fs_ + ".png", "fixedgl_rgba_" + fs_ + ".png");
            copy_img(s, "osmesa/" + fs_ + ".png", "osmesa_rgba_" + fs_ + ".png");
            std::string himg = copy_img(s, "heat_" + fs_ + ".png", "heat_" + fs_ + ".png");
            std::string zimg = copy_img(s, "zheat_" + fs_ + ".png", "zheat_" + fs_ + ".png");
            std::string spimg = copy_img(s, "softpipe/view_" + fs_ + ".png", "softpipe_" + fs_ + ".png");
            std::string sphimg = copy_img(s, "spheat_" + fs_ + ".png", "spheat_" + fs_ + ".png");
            h << "<div>";
            if (s.frames > 1) {
                h << "<div class=\"note\">frame " << f;
                if (r.has(fs_ + ".cmp.max_delta"))
                    h << ": max " << esc(r.get(fs_ + ".cmp.max_delta")) << ", differing " << esc(r.get(fs_ + ".cmp.diff_pixels"))
                      << ", over " << esc(r.get(fs_ + ".cmp.over_pixels")) << ", coverage " << esc(r.get(fs_ + ".cmp.cov_mismatch"))
                      << ", depth max " << esc(r.get(fs_ + ".cmp.depth_max_delta"));
                h << "</div>\n";
            }
            h << "<div class=\"imgs\">";
            auto fig = [&](const std::string &src, const std::string &cap) {
                h << "<figure>";
                if (src.empty())
                    h << "<div style=\"width:" << dw << "px;height:" << dh
                      << "px;border:1px dashed #bbb;display:flex;align-items:center;justify-content:center;color:#999\">"
                         "not available</div>";
                else
                    h << "<a href=\"" << esc(src) << "\"><img loading=\"lazy\" class=\"px\" src=\"" << esc(src) << "\" width=\"" << dw
                      << "\" height=\"" << dh << "\" alt=\"" << esc(cap) << "\"></a>";
                h << "<figcaption>" << esc(cap) << "</figcaption></figure>";
            };
            fig(fimg, label);
            fig(oimg, "OSMesa llvmpipe");
            fig(himg, "difference");
            std::string specimg = copy_img(s, "fixedgl_spec/view_" + fs_ + ".png", "fixedgl_spec_" + fs_ + ".png");
            if (!specimg.empty()) fig(specimg, label + " spec mode");
            if (!zimg.empty()) fig(zimg, "depth difference");
            h << "<figure style=\"max-width:110px\"><figcaption>softpipe: ";
            if (!spimg.empty()) h << "<a href=\"" << esc(spimg) << "\">image</a>";
            if (!sphimg.empty()) h << ", <a href=\"" << esc(sphimg) << "\">diff vs llvmpipe</a>";
            if (r.has(fs_ + ".sp_vs_ref.max_delta"))
                h << "<br>max " << esc(r.get(fs_ + ".sp_vs_ref.max_delta")) << ", " << esc(r.get(fs_ + ".sp_vs_ref.diff_pixels"))
                  << " px, coverage " << esc(r.get(fs_ + ".sp_vs_ref.cov_mismatch"));
            h << "</figcaption></figure>";
            h << "</div></div>\n";
        }
        h << "</div></div>\n";
    }
    if (cur_group != "\x01") h << "</details>\n";
    // following a link to a scene (or group) opens the folded group around it
    h << "<script>function openTarget(){var id=decodeURIComponent(location.hash.slice(1));if(!id)return;"
         "var e=document.getElementById(id);if(!e)return;for(var p=e;p;p=p.parentElement)"
         "if(p.tagName==='DETAILS')p.open=true;e.scrollIntoView();}"
         "window.addEventListener('hashchange',openTarget);window.addEventListener('load',openTarget);</script>\n";
    h << "</body></html>\n";

    // ---- Markdown ---------------------------------------------------------------------
    std::ostringstream m;
    m << "# fixedgl conformance report\n\nGenerated " << when << ".\n\n";
    if (!banner.empty()) {
        std::string b = banner;
        for (const char *t : {"<code>", "</code>"}) {
            for (size_t p; (p = b.find(t)) != std::string::npos;) b.replace(p, std::string(t).size(), "`");
        }
        for (size_t p; (p = b.find("&ldquo;")) != std::string::npos;) b.replace(p, 7, "\"");
        for (size_t p; (p = b.find("&rdquo;")) != std::string::npos;) b.replace(p, 7, "\"");
        m << "> **" << b << "**\n\n";
    }
    m << "| scenes | bit-exact | within tolerance | failing | skipped | not run | median time " << label << "/OSMesa |\n"
      << "|---|---|---|---|---|---|---|\n| " << scenes.size() << " | " << n_exact << " | " << n_within << " | " << n_fail
      << " | " << n_skip << " | " << n_notrun << " | " << ratio_s << " |\n\n**" << summary << "**\n\n**" << dev_summary << "**\n\n";
    m << "## Environment\n\n| side | GL_RENDERER | GL_VERSION | GL_SUBPIXEL_BITS | library |\n|---|---|---|---|---|\n";
    auto menv = [&](const char *name, const Scene *s, const std::string &p) {
        if (!s) {
            m << "| " << name << " | not run | | | |\n";
            return;
        }
        m << "| " << name << " | " << md(s->r.get(p + "gl_renderer")) << " | " << md(s->r.get(p + "gl_version")) << " | "
          << s->r.get(p + "subpixel_bits") << " | " << md(s->r.get(p + "library")) << " |\n";
    };
    menv("OSMesa llvmpipe (reference)", env, "ref.");
    menv("OSMesa softpipe (second opinion)", senv, "sp.");
    menv(label.c_str(), fenv, "fgl.");
    if (env) m << "\nMesa version: **" << mesa_version(env->r.get("ref.gl_version")) << "**.\n";
    if (!hard_rows.empty()) {
        m << "\n## Hard cases\n\n" << hard_summary << ". One row per frame of the hard-case and Mesa-deviates scenes, at "
             "the frame's first probe. default gates on bit-exactness with llvmpipe; spec on the spec's value where defined "
             "(exact); exact within 1 step; undefined results gate only on no crash, the reference's GL errors, "
             "determinism and the stated envelope.\n\n| case | scene / frame | OSMesa llvmpipe | spec says | fixedgl default | "
             "fixedgl spec | fixedgl exact | OSMesa | default | spec | exact |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const HardRow &r : hard_rows)
            m << "| " << md(r.what) << " | [" << r.scene << "](#" << r.scene << ") f" << r.frame << " | " << md(r.mesa) << " | "
              << md(r.spec_says) << " | " << md(r.dflt) << " | " << md(r.spec) << " | " << md(r.exact) << " | " << r.v_mesa
              << " | " << r.v_dflt << " | " << r.v_spec << " | " << r.v_exact << " |\n";
    }
    m << "\n## Scenes\n\n| scene | status | size | tol | max Δ | px differing | px over | coverage | PSNR | depth max Δ | ms "
      << label << " | ms llvmpipe | ratio | ms softpipe | softpipe vs llvmpipe |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Scene &s : scenes) {
        const KV &r = s.r;
        auto c = cells(r, "cmp.");
        m << "| [" << s.name << "](#" << s.name << ") | " << (s.stale ? "stale: " + s.r.get("status") : s.status) << " | " << s.w << "x" << s.h << (s.frames > 1 ? "x" + std::to_string(s.frames) : "")
          << " | " << r.get("tol_delta", "0") << "/" << r.get("tol_pixels", "0") << " | ";
        if (c.empty()) m << md(r.get("reason")) << " | | | | | | ";
        else m << c[0] << " | " << c[1] << " | " << c[2] << " | " << c[3] << " | " << c[4] << " | " << c[5] << " | ";
        m << ms(r, "fgl.ms_median") << " | " << ms(r, "ref.ms_median") << " | "
          << (r.has("time_ratio") ? fmtd("%.2f", r.num("time_ratio")) : "–") << " | " << ms(r, "sp.ms_median") << " | "
          << (r.has("sp_vs_ref.max_delta") ? r.get("sp_vs_ref.max_delta") + " / " + r.get("sp_vs_ref.diff_pixels") + " px"
                                           : "–")
          << " |\n";
    }
    for (const Scene &s : scenes) {
        const KV &r = s.r;
        m << "\n### " << s.name << "\n\n**" << (s.stale ? "stale: " + s.r.get("status") + " (earlier run)" : s.status) << "** — " << md(r.get("desc")) << "  \ntolerance "
          << r.get("tol_delta", "0") << "/" << r.get("tol_pixels", "0")
          << (r.get("tol_reason").empty() ? "" : " — " + r.get("tol_reason")) << "; depth " << r.get("depth_tol_delta", "0")
          << "/" << r.get("depth_tol_pixels", "0") << "\n\n";
        if (!r.get("mesa_note").empty()) m << "Mesa deviates: " << r.get("mesa_note") << "\n\n";
        if (r.has("spec.status")) {
            m << "Spec-mode check: **" << r.get("spec.status") << "**, " << r.get("spec.spec_ok", "0") << "/" << r.get("spec.probes", "0")
              << " probes equal the spec equations; Mesa deviates at " << r.get("spec.deviation_seen", "0") << "/"
              << r.get("spec.deviating", "0") << "\n\n| probe | frame | x,y | Mesa | fixedgl default | fixedgl spec | fixedgl exact | "
                 "spec equations | equations (float) | verdict |\n|---|---|---|---|---|---|---|---|---|---|\n";
            for (int i = 0; r.has("probe." + std::to_string(i) + ".what"); ++i) {
                const std::string pre = "probe." + std::to_string(i) + ".";
                m << "| " << md(r.get(pre + "what")) << " | " << r.get(pre + "frame") << " | " << r.get(pre + "xy") << " | "
                  << r.get(pre + "mesa") << " | " << r.get(pre + "fixedgl") << " | " << r.get(pre + "spec") << " | "
                  << r.get(pre + "exact") << " | " << r.get(pre + "equations") << " | " << r.get(pre + "equations_float") << " | "
                  << md(r.get(pre + "verdict")) << " |\n";
            }
            m << "\n";
        }
        if (!r.get("reason").empty()) m << "**" << r.get("reason") << "**\n\n";
        bool any = false;
        for (const Row &row : rows) {
            auto c = cells(r, row.prefix);
            if (c.empty()) continue;
            if (!any) {
                m << "| comparison |";
                for (auto &x : heads_md) m << " " << x << " |";
                m << "\n|---|---|---|---|---|---|---|---|\n";
                any = true;
            }
            m << "| " << row.label << " |";
            for (auto &x : c) m << " " << x << " |";
            m << "\n";
        }
        if (r.has("cmp.worst_pixel")) m << "\nworst pixel (x,y from the top left): " << r.get("cmp.worst_pixel") << "\n";
        m << "\nms per frame, median (min): " << label << " " << ms(r, "fgl.ms_median") << " (" << ms(r, "fgl.ms_min")
          << "), llvmpipe " << ms(r, "ref.ms_median") << " (" << ms(r, "ref.ms_min") << "), softpipe "
          << ms(r, "sp.ms_median") << " (" << ms(r, "sp.ms_min") << ")\n\n";
        for (int f = 0; f < s.frames; ++f) {
            const std::string fs_ = "f" + std::to_string(f);
            std::string pre = "img/" + s.name + "/";
            if (s.frames > 1) m << "frame " << f << ": ";
            bool have = fs::exists(fs::path(out) / "img" / s.name / ("osmesa_" + fs_ + ".png"));
            if (!have) {
                m << "(no images)\n\n";
                continue;
            }
            if (fs::exists(fs::path(out) / "img" / s.name / ("fixedgl_" + fs_ + ".png")))
                m << "![" << label << "](" << pre << "fixedgl_" << fs_ << ".png) ";
            m << "![OSMesa](" << pre << "osmesa_" << fs_ << ".png) ";
            if (fs::exists(fs::path(out) / "img" / s.name / ("heat_" + fs_ + ".png")))
                m << "![heat map](" << pre << "heat_" << fs_ << ".png)";
            m << "\n\n";
        }
    }

    bool ok = true;
    {
        std::ofstream o(fs::path(out) / "index.html");
        o << h.str();
        ok = ok && o.good();
    }
    {
        std::ofstream o(fs::path(out) / "REPORT.md");
        o << m.str();
        ok = ok && o.good();
    }
    {
        KV s;
        s.set("scenes", (long long)scenes.size());
        s.set("bit_exact", n_exact);
        s.set("within", n_within);
        s.set("failing", n_fail);
        s.set("skipped", n_skip);
        s.set("not_run", n_notrun);
        s.set("median_time_ratio", ratio_s);
        s.set("median_time_ratio_of_minima", ratio_min_s);
        s.set("side", side);
        s.set("summary", summary);
        s.set("deviation_summary", dev_summary);
        s.set("hard_summary", hard_summary);
        s.set("oiio_scenes", n_oiio);
        s.set("oiio_disagree", n_oiio_bad);
        s.set("deviation_scenes", n_dev);
        s.set("deviation_pass", n_dev_pass);
        ok = ok && s.save((fs::path(out) / "summary.txt").string());
    }
    if (!ok) {
        std::fprintf(stderr, "conf_report: cannot write into %s\n", out.c_str());
        return 2;
    }
    std::string where = fs::absolute(fs::path(out) / "index.html").lexically_normal().string();
    if (side == "none")
        std::printf("conformance: fixedgl side NOT BUILT (no CMake target fixedgl_osmesa); reference rendered only\n");
    std::printf("conformance: %s\nconformance: %s\nconformance: %s\nconformance: report %s\n", summary.c_str(), dev_summary.c_str(),
                hard_summary.c_str(), where.c_str());
    if (n_oiio_bad) {
        std::printf("conformance: OIIO cross-check FAILED for %d of %d scenes (see above)\n", n_oiio_bad, n_oiio);
        return 1;
    }
    return (fail_exit && n_fail) ? 1 : 0;
}
