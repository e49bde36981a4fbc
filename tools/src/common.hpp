// Shared by fixedgl-run and fixedgl-compare: command-line parsing helpers,
// locating fixedgl's libraries relative to the tool, checking the program and
// running it with a modified environment.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fgltools {

// A bad option or value: the tool prints the message, a hint to --help, exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Any other reason not to (or failing to) run: one line, exit 2.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Walks argv. Options come first; "--" or the first argument that is not an
// option starts the program's command line.
class ArgReader {
 public:
  ArgReader(int argc, char** argv) : argc_(argc), argv_(argv) {}
  // Advances to the next option; false at "--" (skipped) or at the program.
  bool nextOption();
  const std::string& option() const { return name_; }
  // True when the current option is `name` and takes no value.
  bool flag(const char* name);
  // True when the current option is `name` ("--name VALUE" or "--name=VALUE").
  bool value(const char* name, std::string* out);
  // The program and its arguments (everything after the options).
  std::vector<std::string> rest() const;

 private:
  int argc_;
  char** argv_;
  int next_ = 1;
  int current_ = 0;
  std::string name_;
  std::optional<std::string> inlineValue_;
};

// Validators: throw UsageError naming the option on a bad value.
int parseCount(const std::string& option, const std::string& v, long lo, long hi);
std::string parseSize(const std::string& option, const std::string& v);  // WxH, 1..16384 each
std::string parseMode(const std::string& option, const std::string& v);  // default|spec|exact
std::string parseReadableFile(const std::string& option, const std::string& v);  // absolute path

// The settings both tools translate to FIXEDGL_GLUT_* variables.
struct GlutSettings {
  std::optional<int> frames, frameMs;
  std::optional<std::string> size, events, mode;
  // Handles the shared options (--frames --size --frame-ms --events --mode); false if not one of them.
  bool parse(ArgReader& args);
};

using EnvList = std::vector<std::pair<std::string, std::string>>;
// NAME=VALUE pairs for the settings (FIXEDGL_MODE included when given).
void appendGlutEnv(const GlutSettings& s, EnvList* env);

// fixedgl's library folder for this tool: <bin>/<relative install libdir>
// (an install) or <bin>/../lib (the build tree); `mesa` is its mesa/ folder.
struct LibDirs {
  std::string fixedgl, mesa;
};
LibDirs findLibDirs();                     // throws RunError
void requireMesaDir(const LibDirs& dirs);  // throws RunError when the Mesa-side GLUT is absent

// Resolves PROGRAM as execvp does (PATH lookup for a bare name) and checks it
// is an executable ELF file; throws RunError with a one-line reason.
std::string resolveProgram(const std::string& name);

// "value" prepended to the current value of a colon-separated variable.
std::string prependPath(const std::string& value, const char* variable);

struct ExitStatus {
  bool signaled = false;
  int code = 0;  // exit status, or the signal number when signaled
};

// Runs the program with the current environment plus `env` (replacing
// variables of the same name) and waits for it. SIGINT/SIGQUIT are ignored
// by the tool meanwhile (the terminal delivers them to the program too).
ExitStatus runProgram(const std::string& path, const std::vector<std::string>& argv, const EnvList& env);

// "SIGSEGV (signal 11)"; and whether the signal means a crash rather than a kill.
std::string describeSignal(int sig);
bool isCrashSignal(int sig);

// Quotes an argument for display when it contains shell metacharacters.
std::string shellQuote(const std::string& s);

}  // namespace fgltools
