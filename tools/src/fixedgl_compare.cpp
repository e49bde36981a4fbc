// fixedgl-compare: runs a GLUT program headless on fixedgl and on real Mesa
// (the same GLUT code on both sides: lib/ vs lib/mesa) and compares every frame.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common.hpp"
#include "frame_compare.hpp"

namespace fs = std::filesystem;

namespace {

using namespace fgltools;

constexpr const char* kTool = "fixedgl-compare";
// Marks a folder this tool made, so a rerun may clear its sub-folders and never anything else.
constexpr const char* kMarker = ".fixedgl-compare";

void printHelp() {
  std::printf(
      "usage: fixedgl-compare [options] [--] PROGRAM [ARGS...]\n"
      "\n"
      "Runs a GLUT program headless on fixedgl and on the real Mesa (llvmpipe, same GLUT)\n"
      "and compares every frame, printing per frame:\n"
      "  frame N: max delta D, pixels differing P, over tolerance O, coverage mismatches C\n"
      "D is the largest channel difference (0..255), P the pixels differing at all, O the\n"
      "pixels with a channel difference above the tolerance, C the pixels that are\n"
      "background on exactly one side (background: the most frequent colour of the Mesa frame).\n"
      "\n"
      "options:\n"
      "  --frames N         run N frames (GLUT default: 1)\n"
      "  --size WxH         size of every top-level window, overriding the program's\n"
      "  --frame-ms MS      virtual milliseconds per frame (GLUT default: 16)\n"
      "  --events FILE      event script, the same on both sides (shim/glut/README.md)\n"
      "  --mode M           fixedgl's accuracy mode: default, spec, exact (Mesa is unaffected)\n"
      "  --tolerance D[/P]  a frame passes with at most P pixels whose channel difference\n"
      "                     exceeds D (default 0/0: identical)\n"
      "  --output DIR       where to write fixedgl/, mesa/ (the frames) and diff/ (heat maps:\n"
      "                     black = equal; blue 1, cyan 4, green 16, yellow 64, red 255);\n"
      "                     default: a new folder fixedgl-compare-PROGRAM-XXXXXX here\n"
      "  --verbose          print the environment of each run\n"
      "  --help             this text\n"
      "\n"
      "exit status: 0 every frame within tolerance, 1 otherwise, 2 usage or run error\n"
      "(a side crashing or failing, or the sides writing different frames).\n");
}

Tolerance parseTolerance(const std::string& v) {
  Tolerance t;
  const size_t slash = v.find('/');
  try {
    t.delta = parseCount("--tolerance", v.substr(0, slash), 0, 255);
    if (slash != std::string::npos) t.pixels = parseCount("--tolerance", v.substr(slash + 1), 0, 2147483647);
  } catch (const UsageError&) {
    throw UsageError("--tolerance '" + v + "': expected D or D/P (D: channel delta 0..255, P: pixel count)");
  }
  return t;
}

// Makes (or reuses) the output folder; returns its path.
fs::path prepareOutput(const std::string& requested, const std::string& program) {
  std::error_code ec;
  fs::path out;
  if (requested.empty()) {
    std::string pattern = "fixedgl-compare-" + fs::path(program).filename().string() + "-XXXXXX";
    if (!mkdtemp(pattern.data())) throw RunError("cannot create a folder here (" + pattern + ")");
    out = fs::absolute(pattern, ec);
  } else {
    out = fs::absolute(requested, ec);
    if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw RunError(out.string() + ": exists and is not a folder");
    if (fs::is_directory(out, ec) && !fs::is_empty(out, ec)) {
      if (!fs::exists(out / kMarker, ec))
        throw RunError(out.string() + ": folder is not empty and was not made by fixedgl-compare; give a new one");
      for (const char* sub : {"fixedgl", "mesa", "diff"}) fs::remove_all(out / sub, ec);
    }
    fs::create_directories(out, ec);
    if (ec) throw RunError(out.string() + ": cannot create the folder: " + ec.message());
  }
  std::ofstream(out / kMarker) << "made by fixedgl-compare; its sub-folders are replaced on the next run\n";
  fs::create_directories(out / "diff", ec);
  if (ec) throw RunError((out / "diff").string() + ": cannot create the folder: " + ec.message());
  return out;
}

void runSide(const char* side, const std::string& program, const std::vector<std::string>& command,
             const EnvList& env, bool verbose) {
  if (verbose) {
    for (const auto& [name, value] : env)
      std::fprintf(stderr, "%s: [%s] %s=%s\n", kTool, side, name.c_str(), shellQuote(value).c_str());
  }
  const ExitStatus st = runProgram(program, command, env);
  if (st.signaled)
    throw RunError(command[0] + (isCrashSignal(st.code) ? " crashed" : " was killed") + " on " + side + ": " +
                   describeSignal(st.code));
  if (st.code != 0) throw RunError(command[0] + " exited with status " + std::to_string(st.code) + " on " + side);
}

std::vector<std::string> framesIn(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("frame_", 0) == 0 && e.path().extension() == ".png") names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// "frame_0003.png" -> "frame 3", "frame_0003_w2.png" -> "frame 3 (window 2)".
std::string frameLabel(const std::string& name) {
  const std::string stem = fs::path(name).stem().string().substr(6);
  const size_t w = stem.find("_w");
  std::string label = "frame " + std::to_string(std::atoi(stem.substr(0, w).c_str()));
  if (w != std::string::npos) label += " (window " + stem.substr(w + 2) + ")";
  return label;
}

int run(int argc, char** argv) {
  ArgReader args(argc, argv);
  GlutSettings glut;
  Tolerance tolerance;
  std::string output, v;
  bool verbose = false;
  while (args.nextOption()) {
    if (args.flag("--help") || args.flag("-h")) {
      printHelp();
      return 0;
    }
    if (glut.parse(args)) continue;
    if (args.value("--tolerance", &v)) {
      tolerance = parseTolerance(v);
    } else if (args.value("--output", &output)) {
      if (output.empty()) throw UsageError("--output needs a folder name");
    } else if (args.flag("--verbose") || args.flag("-v")) {
      verbose = true;
    } else {
      throw UsageError("unknown option '" + args.option() + "'");
    }
  }
  const std::vector<std::string> command = args.rest();
  if (command.empty()) throw UsageError("no program given");
  const std::string program = resolveProgram(command[0]);
  const LibDirs dirs = findLibDirs();
  requireMesaDir(dirs);
  const fs::path out = prepareOutput(output, program);
  std::printf("%s: output folder %s\n", kTool, out.c_str());

  EnvList common;
  common.emplace_back("FIXEDGL_GLUT_BACKEND", "headless");
  common.emplace_back("FIXEDGL_GLUT_QUIET", "1");
  appendGlutEnv(glut, &common);
  EnvList fixedglEnv = common, mesaEnv = common;
  fixedglEnv.emplace_back("LD_LIBRARY_PATH", prependPath(dirs.fixedgl, "LD_LIBRARY_PATH"));
  fixedglEnv.emplace_back("FIXEDGL_GLUT_OUTPUT", (out / "fixedgl").string());
  mesaEnv.emplace_back("LD_LIBRARY_PATH", prependPath(dirs.mesa, "LD_LIBRARY_PATH"));
  mesaEnv.emplace_back("GALLIUM_DRIVER", "llvmpipe");  // the reference fixedgl matches
  mesaEnv.emplace_back("FIXEDGL_GLUT_OUTPUT", (out / "mesa").string());
  runSide("fixedgl", program, command, fixedglEnv, verbose);
  runSide("Mesa", program, command, mesaEnv, verbose);

  const std::vector<std::string> a = framesIn(out / "fixedgl"), b = framesIn(out / "mesa");
  if (a.empty() && b.empty())
    throw RunError(command[0] + " wrote no frames (fixedgl-compare needs a GLUT program that displays something)");
  if (a != b) {
    std::string which;
    for (const std::string& n : a)
      if (!std::binary_search(b.begin(), b.end(), n)) which += " " + n + " only on fixedgl;";
    for (const std::string& n : b)
      if (!std::binary_search(a.begin(), a.end(), n)) which += " " + n + " only on Mesa;";
    which.pop_back();
    throw RunError("the sides wrote different frames (" + std::to_string(a.size()) + " on fixedgl, " +
                   std::to_string(b.size()) + " on Mesa):" + which);
  }

  int within = 0, identical = 0, worst = 0;
  bool broken = false;
  for (const std::string& name : a) {
    const FrameResult r = compareFrame((out / "fixedgl" / name).string(), (out / "mesa" / name).string(),
                                       (out / "diff" / name).string(), tolerance);
    const std::string label = frameLabel(name);
    if (!r.ok) {
      std::printf("%s: %s\n", label.c_str(), r.error.c_str());
      broken = true;
      continue;
    }
    std::printf("%s: max delta %d, pixels differing %lld, over tolerance %lld, coverage mismatches %lld%s\n",
                label.c_str(), r.maxDelta, static_cast<long long>(r.differing),
                static_cast<long long>(r.overTolerance), static_cast<long long>(r.coverageMismatches),
                r.withinTolerance ? "" : "  <- over tolerance");
    within += r.withinTolerance;
    identical += r.differing == 0;
    worst = std::max(worst, r.maxDelta);
  }
  const bool pass = !broken && within == int(a.size());
  std::printf("%s: %s: %d of %zu frames within tolerance %d/%lld (%d identical, worst max delta %d); "
              "images and heat maps in %s\n",
              kTool, pass ? "PASS" : "FAIL", within, a.size(), tolerance.delta,
              static_cast<long long>(tolerance.pixels), identical, worst, out.c_str());
  return pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\nTry '%s --help' for the options.\n", kTool, e.what(), kTool);
  } catch (const RunError& e) {
    std::fprintf(stderr, "%s: %s\n", kTool, e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", kTool, e.what());
  }
  return 2;
}
