#include "common.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

extern char** environ;

namespace fs = std::filesystem;

#ifndef FIXEDGL_TOOLS_INSTALL_LIBDIR
#define FIXEDGL_TOOLS_INSTALL_LIBDIR "../lib/fixedgl"
#endif

namespace fgltools {

bool ArgReader::nextOption() {
  inlineValue_.reset();
  if (next_ >= argc_) return false;
  const std::string a = argv_[next_];
  if (a == "--") {
    ++next_;
    return false;
  }
  // "-" alone or anything not starting with '-' is the program.
  if (a.size() < 2 || a[0] != '-') return false;
  current_ = next_++;
  const size_t eq = a.find('=');
  if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
    name_ = a.substr(0, eq);
    inlineValue_ = a.substr(eq + 1);
  } else {
    name_ = a;
  }
  return true;
}

bool ArgReader::flag(const char* name) {
  if (name_ != name) return false;
  if (inlineValue_) throw UsageError("option " + name_ + " takes no value");
  return true;
}

bool ArgReader::value(const char* name, std::string* out) {
  if (name_ != name) return false;
  if (inlineValue_) {
    *out = *inlineValue_;
  } else {
    if (next_ >= argc_) throw UsageError("option " + name_ + " needs a value");
    *out = argv_[next_++];
  }
  return true;
}

std::vector<std::string> ArgReader::rest() const {
  std::vector<std::string> r;
  for (int i = next_; i < argc_; ++i) r.emplace_back(argv_[i]);
  return r;
}

int parseCount(const std::string& option, const std::string& v, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long n = v.empty() ? 0 : std::strtol(v.c_str(), &end, 10);
  if (v.empty() || errno || *end || n < lo || n > hi || v[0] == '+' || std::isspace(static_cast<unsigned char>(v[0])))
    throw UsageError(option + " '" + v + "': expected a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi));
  return static_cast<int>(n);
}

std::string parseSize(const std::string& option, const std::string& v) {
  const size_t x = v.find_first_of("xX");
  const std::string why = option + " '" + v + "': expected WIDTHxHEIGHT, e.g. 640x480 (each 1..16384)";
  if (x == std::string::npos) throw UsageError(why);
  try {
    const int w = parseCount(option, v.substr(0, x), 1, 16384);
    const int h = parseCount(option, v.substr(x + 1), 1, 16384);
    return std::to_string(w) + "x" + std::to_string(h);
  } catch (const UsageError&) {
    throw UsageError(why);
  }
}

std::string parseMode(const std::string& option, const std::string& v) {
  if (v == "default" || v == "spec" || v == "exact") return v;
  throw UsageError(option + " '" + v + "': expected default, spec or exact");
}

std::string parseReadableFile(const std::string& option, const std::string& v) {
  std::error_code ec;
  if (!fs::is_regular_file(v, ec) || access(v.c_str(), R_OK) != 0)
    throw UsageError(option + " '" + v + "': not a readable file");
  // Absolute, so the program may change its working folder.
  return fs::absolute(v, ec).string();
}

bool GlutSettings::parse(ArgReader& args) {
  std::string v;
  if (args.value("--frames", &v)) {
    frames = parseCount("--frames", v, 1, 10000000);
  } else if (args.value("--frame-ms", &v)) {
    frameMs = parseCount("--frame-ms", v, 0, 3600000);
  } else if (args.value("--size", &v)) {
    size = parseSize("--size", v);
  } else if (args.value("--events", &v)) {
    events = parseReadableFile("--events", v);
  } else if (args.value("--mode", &v)) {
    mode = parseMode("--mode", v);
  } else {
    return false;
  }
  return true;
}

void appendGlutEnv(const GlutSettings& s, EnvList* env) {
  if (s.frames) env->emplace_back("FIXEDGL_GLUT_FRAMES", std::to_string(*s.frames));
  if (s.frameMs) env->emplace_back("FIXEDGL_GLUT_FRAME_MS", std::to_string(*s.frameMs));
  if (s.size) env->emplace_back("FIXEDGL_GLUT_SIZE", *s.size);
  if (s.events) env->emplace_back("FIXEDGL_GLUT_EVENTS", *s.events);
  if (s.mode) env->emplace_back("FIXEDGL_MODE", *s.mode);
}

namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

}  // namespace

LibDirs findLibDirs() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw RunError("cannot find this tool's own location (/proc/self/exe): " + ec.message());
  const fs::path bin = exe.parent_path();
  // libfixedgl.so.0 is checked besides libGL.so.1 so a foreign libGL is never taken for ours.
  for (const fs::path& dir : {bin / FIXEDGL_TOOLS_INSTALL_LIBDIR, bin / ".." / "lib"}) {
    if (isFile(dir / "libGL.so.1") && isFile(dir / "libfixedgl.so.0")) {
      const fs::path d = fs::weakly_canonical(dir, ec);
      LibDirs r;
      r.fixedgl = (ec ? dir : d).string();
      r.mesa = (fs::path(r.fixedgl) / "mesa").string();
      return r;
    }
  }
  throw RunError("cannot find fixedgl's libraries (libGL.so.1, libfixedgl.so.0) in " +
                 (bin / FIXEDGL_TOOLS_INSTALL_LIBDIR).lexically_normal().string() + " or " +
                 (bin / ".." / "lib").lexically_normal().string());
}

void requireMesaDir(const LibDirs& dirs) {
  const fs::path m = dirs.mesa;
  if (!isFile(m / "libglut.so.3") || !isFile(m / "libGL.so.1"))
    throw RunError("no Mesa-side GLUT in " + dirs.mesa +
                   " (fixedgl was built without the system libOSMesa: install libosmesa6-dev and rebuild)");
}

std::string resolveProgram(const std::string& name) {
  if (name.empty()) throw RunError("empty program name");
  std::string path = name;
  if (name.find('/') == std::string::npos) {
    // As execvp: search PATH; an empty entry means the current folder.
    const char* p = std::getenv("PATH");
    const std::string dirs = p ? p : "/usr/local/bin:/usr/bin:/bin";
    path.clear();
    size_t start = 0;
    while (start <= dirs.size()) {
      const size_t end = std::min(dirs.find(':', start), dirs.size());
      const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
      const std::string candidate = dir + "/" + name;
      struct stat st {};
      if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0) {
        path = candidate;
        break;
      }
      start = end + 1;
    }
    if (path.empty()) throw RunError(name + ": program not found in PATH (give a path, e.g. ./" + name + ")");
  }
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw RunError(path + ": " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw RunError(path + ": is a folder, not a program");
  if (!S_ISREG(st.st_mode)) throw RunError(path + ": not a regular file");
  if (access(path.c_str(), X_OK) != 0) throw RunError(path + ": not executable (" + std::strerror(errno) + ")");
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw RunError(path + ": cannot read: " + std::strerror(errno));
  unsigned char magic[4] = {};
  const ssize_t n = read(fd, magic, sizeof magic);
  close(fd);
  if (n != 4 || std::memcmp(magic, "\x7f" "ELF", 4) != 0)
    throw RunError(path + ": not an ELF executable (a script? run the compiled program itself)");
  return path;
}

std::string prependPath(const std::string& value, const char* variable) {
  const char* old = std::getenv(variable);
  return old && *old ? value + ":" + old : value;
}

ExitStatus runProgram(const std::string& path, const std::vector<std::string>& argv, const EnvList& env) {
  std::set<std::string> replaced;
  for (const auto& [name, value] : env) replaced.insert(name);
  std::vector<std::string> envStrings;
  for (char** e = environ; *e; ++e) {
    const char* eq = std::strchr(*e, '=');
    const std::string name = eq ? std::string(*e, size_t(eq - *e)) : std::string(*e);
    if (!replaced.count(name)) envStrings.emplace_back(*e);
  }
  for (const auto& [name, value] : env) envStrings.push_back(name + "=" + value);
  std::vector<char*> envp, args;
  for (std::string& s : envStrings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argCopy = argv;
  for (std::string& s : argCopy) args.push_back(s.data());
  args.push_back(nullptr);

  // The program gets default SIGINT/SIGQUIT handling while the tool ignores
  // them, as system() does: Ctrl-C stops the program, and the tool reports it.
  struct sigaction ignore {}, oldInt {}, oldQuit {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGINT, &ignore, &oldInt);
  sigaction(SIGQUIT, &ignore, &oldQuit);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGQUIT);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);

  std::fflush(nullptr);  // our buffered output must precede the program's
  pid_t pid = 0;
  const int err = posix_spawn(&pid, path.c_str(), nullptr, &attr, args.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  ExitStatus r;
  int status = 0;
  if (err == 0) {
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  sigaction(SIGINT, &oldInt, nullptr);
  sigaction(SIGQUIT, &oldQuit, nullptr);
  if (err != 0) throw RunError(path + ": cannot start: " + std::strerror(err));
  if (WIFSIGNALED(status)) {
    r.signaled = true;
    r.code = WTERMSIG(status);
  } else {
    r.code = WEXITSTATUS(status);
  }
  return r;
}

std::string describeSignal(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return std::string(abbrev ? "SIG" + std::string(abbrev) : "unknown signal") + " (signal " + std::to_string(sig) + ")";
}

bool isCrashSignal(int sig) {
  switch (sig) {
    case SIGSEGV: case SIGBUS: case SIGFPE: case SIGILL: case SIGABRT: case SIGTRAP: case SIGSYS:
      return true;
    default:
      return false;
  }
}

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./:,@%") ==
                        std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace fgltools
