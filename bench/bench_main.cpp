// fixedgl speed, side by side with OSMesa (llvmpipe and softpipe) in one run.
//
// All three implementations live in this one process: each libOSMesa.so.8 is
// dlopen'ed RTLD_LOCAL (tests/differential/gl_api.*). Mesa's OSMesa picks its
// gallium driver once per loaded library, from GALLIUM_DRIVER at the first
// context creation, so softpipe gets its own copy of the system library (a
// different file, so the dynamic loader maps a second, independent instance).
//
// Before any timing, every scene is rendered once on each implementation and the
// colour and depth buffers are compared with llvmpipe's. Then Google Benchmark
// times one frame per iteration (scene + glFinish, real time), with repetitions
// randomly interleaved across all scenes and implementations, and the program
// prints (and with --fgl_out=FILE writes) a Markdown table of medians, ratios
// and pixel differences.
//
// Own flags (everything else goes to Google Benchmark, after these defaults:
// --benchmark_repetitions=15 --benchmark_min_time=0.05
// --benchmark_enable_random_interleaving=true):
//   --fgl_out=FILE      write the Markdown report to FILE
//   --fgl_no_softpipe   leave softpipe out
//   --fgl_check_only    only the pixel comparison, no timing
//   --fgl_source=TEXT   what was measured (run.sh passes `git describe --dirty`)
#include <benchmark/benchmark.h>
#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "gl_api.hpp"
#include "scenes.hpp"

namespace fgl::bench {
namespace {

using diff::GlApi;
using diff::Surface;

// ---------------------------------------------------------------- implementations

struct Impl {
  std::string name;
  bool mesa = false;
  GlApi api;
  std::string renderer;
};

std::vector<std::unique_ptr<Impl>> gImpls;

// Creates (and destroys) a first context so the library instance binds its
// driver now, while GALLIUM_DRIVER has the value we want; returns GL_RENDERER.
std::string probeRenderer(GlApi& api) {
  std::string r = "(no context)";
  {
    Surface s(api, 8, 8);
    if (s.ok()) {
      const GLubyte* str = api.glGetString(GL_RENDERER);
      r = str ? reinterpret_cast<const char*>(str) : "(null)";
    }
  }
  return r;
}

void unbind(Impl& impl) {
  // Mesa's contexts of both library instances share one libglapi (one
  // "current context" slot): release ours before another instance runs.
  if (impl.mesa) impl.api.OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

bool loadImpls(bool withSoftpipe, std::string& err) {
  const char* oldDriver = std::getenv("GALLIUM_DRIVER");
  const std::string savedDriver = oldDriver ? oldDriver : "";

  auto fixed = std::make_unique<Impl>();
  fixed->name = "fixedgl";
  if (!fixed->api.load(diff::fixedglOsmesaPath())) {
    err = fixed->api.error;
    return false;
  }
  fixed->renderer = probeRenderer(fixed->api);

  auto llvm = std::make_unique<Impl>();
  llvm->name = "llvmpipe";
  llvm->mesa = true;
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  if (!llvm->api.load(diff::mesaOsmesaPath())) {
    err = llvm->api.error;
    return false;
  }
  llvm->renderer = probeRenderer(llvm->api);
  unbind(*llvm);
  if (llvm->renderer.find("llvmpipe") == std::string::npos) {
    err = "the system OSMesa reports GL_RENDERER '" + llvm->renderer + "', not llvmpipe";
    return false;
  }
  gImpls.push_back(std::move(fixed));
  gImpls.push_back(std::move(llvm));

  if (withSoftpipe) {
    // A second instance of the same library: copy it to a private file.
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path real = fs::canonical(diff::mesaOsmesaPath(), ec);
    std::string dirTemplate = (fs::temp_directory_path(ec) / "fixedgl-bench-XXXXXX").string();
    char* dir = ec ? nullptr : mkdtemp(dirTemplate.data());
    if (!dir) {
      std::fprintf(stderr, "bench: cannot make a temporary directory; softpipe left out\n");
    } else {
      const fs::path copy = fs::path(dir) / "libOSMesa-softpipe.so.8";
      fs::copy_file(real, copy, ec);
      auto soft = std::make_unique<Impl>();
      soft->name = "softpipe";
      soft->mesa = true;
      setenv("GALLIUM_DRIVER", "softpipe", 1);
      if (ec || !soft->api.load(copy.string())) {
        std::fprintf(stderr, "bench: cannot load a copy of %s (%s); softpipe left out\n", real.c_str(),
                     ec ? ec.message().c_str() : soft->api.error.c_str());
      } else {
        soft->renderer = probeRenderer(soft->api);
        unbind(*soft);
        if (soft->renderer.find("softpipe") == std::string::npos)
          std::fprintf(stderr, "bench: the OSMesa copy reports '%s', not softpipe; left out\n", soft->renderer.c_str());
        else
          gImpls.push_back(std::move(soft));
      }
      fs::remove(copy, ec);  // the mapping stays valid
      fs::remove(dir, ec);
    }
  }
  if (oldDriver) setenv("GALLIUM_DRIVER", savedDriver.c_str(), 1);
  else unsetenv("GALLIUM_DRIVER");
  return true;
}

// ---------------------------------------------------------------- surfaces

constexpr int kWarmupFrames = 2;

// One context per (scene, implementation), created and warmed up (shader
// compilation, kernel selection, first-touch of the buffers) before timing.
std::map<std::pair<size_t, size_t>, std::unique_ptr<Surface>> gSurfaces;

void frame(const Scene& scene, GlApi& gl) {
  scene.draw(gl);
  gl.glFinish();
}

Surface& surfaceFor(size_t sceneIndex, size_t implIndex) {
  auto& slot = gSurfaces[{sceneIndex, implIndex}];
  if (!slot) {
    Impl& impl = *gImpls[implIndex];
    slot = std::make_unique<Surface>(impl.api, kWidth, kHeight);
    if (!slot->ok()) {
      std::fprintf(stderr, "bench: %s: cannot create a %dx%d context\n", impl.name.c_str(), kWidth, kHeight);
      std::exit(2);
    }
    for (int i = 0; i < kWarmupFrames; ++i) frame(scenes()[sceneIndex], impl.api);
    unbind(impl);
  }
  return *slot;
}

// ---------------------------------------------------------------- pixel check

struct Diff {
  size_t colorPixels = 0, depthPixels = 0, coverage = 0;
  int maxDelta = 0;        // over every pixel
  int maxDeltaInside = 0;  // over the pixels both sides drew
  bool compared = false;
};

struct Check {
  bool done = false;
  std::vector<Diff> vsLlvmpipe;     // per implementation
  std::vector<GLenum> glError;      // per implementation, after the frame
  size_t covered = 0;               // llvmpipe pixels that are not background
};

std::vector<Check> gChecks;  // per scene

struct Frame {
  std::basic_string<unsigned char> color;
  std::basic_string<GLuint> depth;
  GLenum error = GL_NO_ERROR;
};

Frame renderOnce(size_t sceneIndex, size_t implIndex) {
  Impl& impl = *gImpls[implIndex];
  const auto t0 = std::chrono::steady_clock::now();
  Surface& s = surfaceFor(sceneIndex, implIndex);
  if (std::getenv("FGL_BENCH_VERBOSE"))
    std::fprintf(stderr, "  %s/%s: context + %d warm-up frames %.1f ms\n", scenes()[sceneIndex].name,
                 impl.name.c_str(), kWarmupFrames,
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  s.makeCurrent();
  while (impl.api.glGetError() != GL_NO_ERROR) {
  }
  Frame f;
  frame(scenes()[sceneIndex], impl.api);
  f.error = impl.api.glGetError();
  f.color = s.readColor();
  f.depth = s.readDepth();
  unbind(impl);
  return f;
}

bool isBackground(const unsigned char* p) { return p[0] == 51 && p[1] == 51 && p[2] == 77 && p[3] == 0; }

Diff compare(const Frame& ref, const Frame& f) {
  Diff d;
  d.compared = true;
  const size_t n = size_t(kWidth) * size_t(kHeight);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char* a = &ref.color[4 * i];
    const unsigned char* b = &f.color[4 * i];
    int delta = 0;
    for (int c = 0; c < 4; ++c) delta = std::max(delta, std::abs(int(a[c]) - int(b[c])));
    if (delta) {
      ++d.colorPixels;
      d.maxDelta = std::max(d.maxDelta, delta);
      if (isBackground(a) != isBackground(b)) ++d.coverage;
      else d.maxDeltaInside = std::max(d.maxDeltaInside, delta);
    }
    if (ref.depth[i] != f.depth[i]) ++d.depthPixels;
  }
  return d;
}

// Whether --benchmark_filter (Google Benchmark's regex, '-' prefix negates) selects
// any benchmark of this scene.
bool sceneSelected(const std::string& filter, size_t sceneIndex) {
  if (filter.empty() || filter == "all" || filter == ".") return true;
  const bool negate = filter[0] == '-';
  try {
    const std::regex re(negate ? filter.substr(1) : filter, std::regex::extended);
    for (const auto& impl : gImpls)
      if (std::regex_search(std::string(scenes()[sceneIndex].name) + "/" + impl->name, re) != negate) return true;
  } catch (const std::regex_error&) {
    return true;
  }
  return false;
}

void runChecks(const std::string& filter) {
  const size_t llvm = 1;
  gChecks.resize(scenes().size());
  for (size_t s = 0; s < scenes().size(); ++s) {
    if (!sceneSelected(filter, s)) continue;
    Check c;
    c.done = true;
    c.vsLlvmpipe.resize(gImpls.size());
    c.glError.resize(gImpls.size());
    const Frame ref = renderOnce(s, llvm);
    c.glError[llvm] = ref.error;
    for (size_t i = 0; i < size_t(kWidth) * size_t(kHeight); ++i)
      if (!isBackground(&ref.color[4 * i])) ++c.covered;
    for (size_t i = 0; i < gImpls.size(); ++i) {
      if (i == llvm) continue;
      const Frame f = renderOnce(s, i);
      c.glError[i] = f.error;
      c.vsLlvmpipe[i] = compare(ref, f);
    }
    gChecks[s] = c;
    const Diff& d = c.vsLlvmpipe[0];
    std::fprintf(stderr, "check %-16s fixedgl vs llvmpipe: %s\n", scenes()[s].name,
                 d.colorPixels == 0 && d.depthPixels == 0
                     ? "identical (colour and depth)"
                     : ("colour " + std::to_string(d.colorPixels) + " px (max delta " + std::to_string(d.maxDelta) +
                        "), depth " + std::to_string(d.depthPixels) + " px")
                           .c_str());
  }
}

// ---------------------------------------------------------------- timing

void runScene(benchmark::State& state, size_t sceneIndex, size_t implIndex) {
  Impl& impl = *gImpls[implIndex];
  Surface& s = surfaceFor(sceneIndex, implIndex);
  const Scene& scene = scenes()[sceneIndex];
  s.makeCurrent();
  for (auto _ : state) frame(scene, impl.api);
  unbind(impl);
}

struct Sample {
  std::vector<double> ms;     // one per repetition: real ms per frame
  std::vector<double> cpuMs;  // the same, CPU time of the calling thread only
  int64_t iterations = 0;
};

class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, Sample> samples;
  std::string machine;

  Collector() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}

  bool ReportContext(const Context& context) override {
    std::ostringstream o;
    o << context.cpu_info.num_cpus << " CPUs reported by Google Benchmark at "
      << context.cpu_info.cycles_per_second / 1e6 << " MHz, CPU scaling "
      << (context.cpu_info.scaling == benchmark::CPUInfo::ENABLED    ? "enabled"
          : context.cpu_info.scaling == benchmark::CPUInfo::DISABLED ? "disabled"
                                                                     : "unknown");
    machine = o.str();
    return ConsoleReporter::ReportContext(context);
  }

  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> shown;
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration) {
        if (r.error_occurred) continue;
        Sample& s = samples[r.run_name.function_name];
        s.ms.push_back(r.GetAdjustedRealTime());
        s.cpuMs.push_back(r.GetAdjustedCPUTime());
        s.iterations = r.iterations;
        if (r.repetitions <= 1) shown.push_back(r);
      } else if (r.aggregate_name == "median" || r.aggregate_name == "cv") {
        shown.push_back(r);  // the console shows the median and cv only; the report has the rest
      }
    }
    if (!shown.empty()) ConsoleReporter::ReportRuns(shown);
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? NAN : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---------------------------------------------------------------- report

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string ms(double v) { return std::isnan(v) ? "-" : v < 1 ? fmt("%.3f", v) : v < 100 ? fmt("%.2f", v) : fmt("%.1f", v); }

std::string diffCell(const Diff& d, bool colour) {
  if (!d.compared) return "-";
  if (colour) {
    if (d.colorPixels == 0) return "identical";
    std::string s = std::to_string(d.colorPixels) + " px";
    if (d.colorPixels > d.coverage) s += ", max Δ " + std::to_string(d.maxDeltaInside);
    if (d.coverage) s += ", " + std::to_string(d.coverage) + " coverage";
    return s;
  }
  return d.depthPixels == 0 ? "identical" : std::to_string(d.depthPixels) + " px";
}

std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return f ? a + " " + b + " " + c : "unknown";
}

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string report(const Collector* c, const std::vector<std::string>& args, double wallSeconds, bool timed,
                   const std::string& loadBefore, const std::string& source) {
  std::ostringstream o;
  const size_t nImpl = gImpls.size();
  auto stat = [&](size_t s, size_t i) -> const Sample* {
    if (!c) return nullptr;
    auto it = c->samples.find(std::string(scenes()[s].name) + "/" + gImpls[i]->name);
    return it == c->samples.end() ? nullptr : &it->second;
  };
  auto med = [&](size_t s, size_t i) {
    const Sample* x = stat(s, i);
    return x ? median(x->ms) : NAN;
  };
  auto best = [&](size_t s, size_t i) {
    const Sample* x = stat(s, i);
    return x && !x->ms.empty() ? *std::min_element(x->ms.begin(), x->ms.end()) : NAN;
  };
  const bool soft = nImpl > 2;

  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  o << "# fixedgl speed against OSMesa\n\n"
    << "Generated by `bench/run.sh` (`fixedgl_bench`) on " << date << ". Do not edit; rerun.\n\n"
    << "- machine: " << cpuModel() << ", " << sysconf(_SC_NPROCESSORS_ONLN) << " online CPUs";
  if (c && !c->machine.empty()) o << "; " << c->machine;
  o << "\n";
  for (const auto& impl : gImpls) o << "- " << impl->name << ": `" << impl->renderer << "`\n";
  if (!source.empty()) o << "- fixedgl source: `" << source << "`, library " << diff::fixedglOsmesaPath() << "\n";
  const char* lp = std::getenv("LP_NUM_THREADS");
  o << "- LP_NUM_THREADS: " << (lp ? lp : "unset (llvmpipe default: one thread per CPU)") << "\n";
  o << "- arguments:";
  for (const auto& a : args) o << " `" << a << "`";
  o << "\n- total run time " << fmt("%.1f", wallSeconds) << " s; load average (1/5/15 min) " << loadBefore
    << " at the start, " << loadAverage() << " at the end\n\n";

  o << "Each frame is the whole scene (clear, all state, all geometry) plus `glFinish`, at " << kWidth << "x"
    << kHeight << ", timed in real time; "
    << "fixedgl renders straight into the caller's buffer, OSMesa's time includes its copy into it "
    << "(see `clear_only`). Every (scene, implementation) pair has its own context, warmed up with " << kWarmupFrames
    << " untimed frames. ms = median over the repetitions (each repetition the mean of its iterations); "
    << "repetitions are randomly interleaved across all pairs. Ratios > 1 mean fixedgl is slower. "
    << "Pixel columns compare one frame with llvmpipe's, rendered before the timing: RGBA pixels "
    << "that differ at all, the largest channel difference among the pixels both sides drew (max Δ), and how "
    << "many differing pixels one side drew and the other left as background (coverage); depth compares "
    << "glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT). softpipe against llvmpipe is the reference floor: "
    << "two Mesa drivers that share the fixed-function translation but not the rasteriser.\n\n";

  if (timed) {
    o << "| scene | fixedgl ms | llvmpipe ms | softpipe ms | ratio fixedgl/llvmpipe | same, best reps | "
         "softpipe/llvmpipe | fixedgl vs llvmpipe colour | depth | softpipe vs llvmpipe colour |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---|---|---|\n";
  } else {
    o << "| scene | fixedgl vs llvmpipe colour | depth | softpipe vs llvmpipe colour |\n|---|---|---|---|\n";
  }
  for (size_t s = 0; s < scenes().size(); ++s) {
    const Check& ch = gChecks[s];
    if (!ch.done) continue;
    o << "| " << scenes()[s].name;
    if (timed) {
      const double f = med(s, 0), l = med(s, 1), sp = soft ? med(s, 2) : NAN;
      o << " | " << ms(f) << " | " << ms(l) << " | " << ms(sp) << " | "
        << (std::isnan(f / l) ? "-" : "**" + fmt("%.2f", f / l) + "**") << " | "
        << (std::isnan(best(s, 0) / best(s, 1)) ? "-" : fmt("%.2f", best(s, 0) / best(s, 1))) << " | "
        << (std::isnan(sp / l) ? "-" : fmt("%.2f", sp / l));
    }
    o << " | " << diffCell(ch.vsLlvmpipe[0], true) << " | " << diffCell(ch.vsLlvmpipe[0], false) << " | "
      << (soft ? diffCell(ch.vsLlvmpipe[2], true) : "-") << " |\n";
  }

  if (timed && c) {
    o << "\n## Spread\n\nPer pair: repetitions x iterations per repetition, then the median, best and worst "
         "repetition (real ms per frame), the coefficient of variation over the repetitions, and the median CPU "
         "time of the calling thread. fixedgl renders on the calling thread, so for it CPU well below real time "
         "means the process was waiting for a CPU (a loaded machine); llvmpipe rasterises on its own threads, so "
         "its CPU column is only the submitting thread's share.\n\n"
      << "| scene | implementation | reps x iters | median | min | max | cv | CPU ms (calling thread) |\n"
      << "|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (size_t s = 0; s < scenes().size(); ++s)
      for (size_t i = 0; i < nImpl; ++i) {
        const Sample* x = stat(s, i);
        if (!x || x->ms.empty()) continue;
        double mean = 0, var = 0;
        for (double v : x->ms) mean += v;
        mean /= double(x->ms.size());
        for (double v : x->ms) var += (v - mean) * (v - mean);
        const double cv = x->ms.size() > 1 ? std::sqrt(var / double(x->ms.size() - 1)) / mean : 0;
        o << "| " << scenes()[s].name << " | " << gImpls[i]->name << " | " << x->ms.size() << " x " << x->iterations
          << " | " << ms(median(x->ms)) << " | " << ms(*std::min_element(x->ms.begin(), x->ms.end())) << " | "
          << ms(*std::max_element(x->ms.begin(), x->ms.end())) << " | " << fmt("%.1f%%", 100 * cv) << " | "
          << ms(median(x->cpuMs)) << " |\n";
      }
  }

  o << "\n## Scenes\n\n| scene | vertices | triangles | llvmpipe px covered | GL errors | what |\n"
    << "|---|---:|---:|---:|---|---|\n";
  for (size_t s = 0; s < scenes().size(); ++s) {
    if (!gChecks[s].done) continue;
    std::string errors;
    for (size_t i = 0; i < nImpl; ++i)
      if (gChecks[s].glError[i] != GL_NO_ERROR) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s0x%04x %s", errors.empty() ? "" : ", ", gChecks[s].glError[i],
                      gImpls[i]->name.c_str());
        errors += buf;
      }
    o << "| " << scenes()[s].name << " | " << scenes()[s].vertices << " | " << scenes()[s].triangles << " | "
      << gChecks[s].covered << " | " << (errors.empty() ? "none" : errors) << " | " << scenes()[s].description
      << " |\n";
  }
  return o.str();
}

}  // namespace
}  // namespace fgl::bench

int main(int argc, char** argv) {
  using namespace fgl::bench;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string loadBefore = loadAverage();
  std::string outPath, source;
  bool withSoftpipe = true, checkOnly = false;
  std::vector<std::string> args = {"--benchmark_repetitions=15", "--benchmark_min_time=0.05",
                                   "--benchmark_enable_random_interleaving=true"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--fgl_out=", 0) == 0) outPath = a.substr(10);
    else if (a.rfind("--fgl_source=", 0) == 0) source = a.substr(13);
    else if (a == "--fgl_no_softpipe") withSoftpipe = false;
    else if (a == "--fgl_check_only") checkOnly = true;
    else args.push_back(a);  // later flags override the defaults above
  }
  std::vector<char*> bargv = {argv[0]};
  for (auto& a : args) bargv.push_back(a.data());
  int bargc = int(bargv.size());
  benchmark::Initialize(&bargc, bargv.data());
  if (benchmark::ReportUnrecognizedArguments(bargc, bargv.data())) return 1;

  std::string err;
  if (!loadImpls(withSoftpipe, err)) {
    std::fprintf(stderr, "bench: %s\n", err.c_str());
    return 2;
  }
  for (const auto& impl : gImpls) std::fprintf(stderr, "bench: %-8s = %s\n", impl->name.c_str(), impl->renderer.c_str());

  std::string filter;
  for (const auto& a : args)
    if (a.rfind("--benchmark_filter=", 0) == 0) filter = a.substr(19);
  runChecks(filter);

  Collector collector;
  if (!checkOnly) {
    const auto& all = scenes();
    const size_t nImpl = gImpls.size();
    for (size_t s = 0; s < all.size(); ++s)
      for (size_t k = 0; k < nImpl; ++k) {
        const size_t i = (s + k) % nImpl;  // alternate the registration order too
        const std::string name = std::string(all[s].name) + "/" + gImpls[i]->name;
        benchmark::RegisterBenchmark(name.c_str(), [s, i](benchmark::State& st) { runScene(st, s, i); })
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    benchmark::RunSpecifiedBenchmarks(&collector);
  }

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::string> shownArgs(args.begin(), args.end());
  if (!withSoftpipe) shownArgs.push_back("--fgl_no_softpipe");
  const std::string md = report(checkOnly ? nullptr : &collector, shownArgs, wall, !checkOnly, loadBefore, source);
  std::printf("\n%s", md.c_str());
  if (!outPath.empty()) {
    std::ofstream f(outPath);
    f << md;
    if (!f) {
      std::fprintf(stderr, "bench: cannot write %s\n", outPath.c_str());
      return 1;
    }
    std::fprintf(stderr, "bench: wrote %s\n", outPath.c_str());
  }

  // Destroy every context while all libraries are still loaded.
  // Mesa binds a context to destroy it and then rebinds the previous one, so
  // make each one current first: it ends unbound, never pointing at another instance.
  for (auto& [key, surface] : gSurfaces) {
    surface->makeCurrent();
    surface.reset();
    unbind(*gImpls[key.second]);
  }
  gSurfaces.clear();
  benchmark::Shutdown();
  return 0;
}
