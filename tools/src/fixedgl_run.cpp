// fixedgl-run: runs an already-built GL/GLUT/OSMesa program on fixedgl (or, with
// --mesa, on real Mesa through the same GLUT) by pointing the dynamic loader at
// fixedgl's library folder and translating the options to FIXEDGL_GLUT_*.
#include <cstdio>
#include <string>
#include <vector>

#include "common.hpp"

namespace {

using namespace fgltools;

constexpr const char* kTool = "fixedgl-run";

void printHelp() {
  std::printf(
      "usage: fixedgl-run [options] [--] PROGRAM [ARGS...]\n"
      "\n"
      "Runs an already-built program (linked with -lGL -lGLU -lglut or -lOSMesa against the\n"
      "system libraries) on fixedgl: the loader gets fixedgl's libGL.so.1, libOSMesa.so.8 and\n"
      "libglut.so.3 first (LD_LIBRARY_PATH), so the binary needs no rebuild.\n"
      "\n"
      "options:\n"
      "  --headless       render off-screen with the virtual clock (the default)\n"
      "  --window         show the frames in a window (FIXEDGL_GLUT_BACKEND=window)\n"
      "  --frames N       run N frames, then exit 0 (GLUT default: 1)\n"
      "  --output DIR     write every frame as DIR/frame_NNNN.png (folder created)\n"
      "  --size WxH       size of every top-level window, overriding the program's\n"
      "  --frame-ms MS    virtual milliseconds per frame (GLUT default: 16)\n"
      "  --events FILE    event script: keys, mouse, reshape per frame (shim/glut/README.md)\n"
      "  --mode M         fixedgl accuracy mode: default (bit-exact with llvmpipe), spec, exact\n"
      "  --mesa           run on the real Mesa (llvmpipe) instead, with the same GLUT\n"
      "  --verbose        print the environment set and the command run\n"
      "  --help           this text\n"
      "\n"
      "exit status: the program's own; 128+N when signal N killed it; 2 for a usage error,\n"
      "a missing or non-ELF program, or missing libraries.\n");
}

int run(int argc, char** argv) {
  ArgReader args(argc, argv);
  GlutSettings glut;
  std::string backend = "headless", output;
  bool mesa = false, verbose = false;
  while (args.nextOption()) {
    if (args.flag("--help") || args.flag("-h")) {
      printHelp();
      return 0;
    }
    if (glut.parse(args)) continue;
    if (args.flag("--headless")) {
      backend = "headless";
    } else if (args.flag("--window")) {
      backend = "window";
    } else if (args.value("--output", &output)) {
      if (output.empty()) throw UsageError("--output needs a folder name");
    } else if (args.flag("--mesa")) {
      mesa = true;
    } else if (args.flag("--verbose") || args.flag("-v")) {
      verbose = true;
    } else {
      throw UsageError("unknown option '" + args.option() + "'");
    }
  }
  const std::vector<std::string> command = args.rest();
  if (command.empty()) throw UsageError("no program given");
  if (mesa && glut.mode)
    throw UsageError("--mode selects fixedgl's accuracy mode; it has no effect with --mesa");

  const std::string program = resolveProgram(command[0]);
  const LibDirs dirs = findLibDirs();
  if (mesa) requireMesaDir(dirs);

  EnvList env;
  env.emplace_back("LD_LIBRARY_PATH", prependPath(mesa ? dirs.mesa : dirs.fixedgl, "LD_LIBRARY_PATH"));
  // The Mesa side is the comparison reference: llvmpipe, whatever the shell says.
  if (mesa) env.emplace_back("GALLIUM_DRIVER", "llvmpipe");
  // Always set, so a FIXEDGL_GLUT_BACKEND left in the shell cannot override the option.
  env.emplace_back("FIXEDGL_GLUT_BACKEND", backend);
  if (!output.empty()) env.emplace_back("FIXEDGL_GLUT_OUTPUT", output);
  appendGlutEnv(glut, &env);

  if (verbose) {
    for (const auto& [name, value] : env) std::fprintf(stderr, "%s: %s=%s\n", kTool, name.c_str(), shellQuote(value).c_str());
    std::string line;
    for (const std::string& a : command) line += (line.empty() ? "" : " ") + shellQuote(a);
    std::fprintf(stderr, "%s: running %s (%s)\n", kTool, line.c_str(), program.c_str());
  }
  const ExitStatus st = runProgram(program, command, env);
  if (st.signaled) {
    std::fprintf(stderr, "%s: %s %s: %s\n", kTool, command[0].c_str(), isCrashSignal(st.code) ? "crashed" : "was killed",
                 describeSignal(st.code).c_str());
    return 128 + st.code;
  }
  return st.code;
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
