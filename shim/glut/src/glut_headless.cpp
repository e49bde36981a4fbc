// GLUT configuration (environment), the event script parser and the PNG writer.
//
//   FIXEDGL_GLUT_BACKEND   headless (default) | window (real X11 windows through GLFW, real clock)
//   FIXEDGL_GLUT_FRAMES    frames to run, then exit(0) (default 1; window mode: no limit)
//   FIXEDGL_GLUT_OUTPUT    folder for frame_NNNN.png (created; unset: frames are not written)
//   FIXEDGL_GLUT_SIZE      WxH: the size of every top-level window (overrides the program)
//   FIXEDGL_GLUT_SCREEN    WxH: the screen (glutGet(GLUT_SCREEN_*), glutFullScreen); default
//                          1920x1080, window mode: the X screen's
//   FIXEDGL_GLUT_FRAME_MS  milliseconds per frame (default 16): virtual time headless; in window
//                          mode the real length of a frame when FRAMES or OUTPUT is set
//   FIXEDGL_GLUT_PNG       rgb (default) | rgba
//   FIXEDGL_GLUT_EVENTS    event script file (see README.md)
//   FIXEDGL_GLUT_QUIET     set: no note on stderr when FIXEDGL_GLUT_OUTPUT is unset
//
// The window back end itself is glut_window_backend_glfw.cpp; its main loop is in glut_loop.cpp.
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "glut_internal.hpp"
#include "glut_window_backend.hpp"

namespace fglut {

namespace {

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

bool parseInt(const std::string& s, long lo, long hi, int* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(s.c_str(), &end, 10);
  if (errno || *end || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

bool parseSize(const std::string& s, int* w, int* h) {
  size_t x = s.find_first_of("xX");
  if (x == std::string::npos) return false;
  return parseInt(s.substr(0, x), 1, 16384, w) && parseInt(s.substr(x + 1), 1, 16384, h);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Named {
  const char* name;
  int value;
};

const Named kSpecialKeys[] = {
    {"f1", GLUT_KEY_F1}, {"f2", GLUT_KEY_F2}, {"f3", GLUT_KEY_F3}, {"f4", GLUT_KEY_F4},
    {"f5", GLUT_KEY_F5}, {"f6", GLUT_KEY_F6}, {"f7", GLUT_KEY_F7}, {"f8", GLUT_KEY_F8},
    {"f9", GLUT_KEY_F9}, {"f10", GLUT_KEY_F10}, {"f11", GLUT_KEY_F11}, {"f12", GLUT_KEY_F12},
    {"left", GLUT_KEY_LEFT}, {"up", GLUT_KEY_UP}, {"right", GLUT_KEY_RIGHT}, {"down", GLUT_KEY_DOWN},
    {"page_up", GLUT_KEY_PAGE_UP}, {"pageup", GLUT_KEY_PAGE_UP}, {"page_down", GLUT_KEY_PAGE_DOWN},
    {"pagedown", GLUT_KEY_PAGE_DOWN}, {"home", GLUT_KEY_HOME}, {"end", GLUT_KEY_END},
    {"insert", GLUT_KEY_INSERT}, {"num_lock", GLUT_KEY_NUM_LOCK}, {"begin", GLUT_KEY_BEGIN},
    {"delete", GLUT_KEY_DELETE}, {"shift_l", GLUT_KEY_SHIFT_L}, {"shift_r", GLUT_KEY_SHIFT_R},
    {"ctrl_l", GLUT_KEY_CTRL_L}, {"ctrl_r", GLUT_KEY_CTRL_R}, {"alt_l", GLUT_KEY_ALT_L},
    {"alt_r", GLUT_KEY_ALT_R}, {"super_l", GLUT_KEY_SUPER_L}, {"super_r", GLUT_KEY_SUPER_R},
};

const Named kAsciiKeys[] = {
    {"space", ' '}, {"enter", 13}, {"return", 13}, {"tab", 9}, {"esc", 27}, {"escape", 27},
    {"backspace", 8}, {"delete", 127}, {"del", 127}, {"plus", '+'}, {"minus", '-'}, {"hash", '#'},
};

// "shift+ctrl+x" -> modifiers, "x"
int splitModifiers(std::string& tok) {
  int mods = 0;
  for (;;) {
    size_t p = tok.find('+');
    if (p == std::string::npos || p == 0 || p + 1 == tok.size()) return mods;
    std::string m = lower(tok.substr(0, p));
    if (m == "shift")
      mods |= GLUT_ACTIVE_SHIFT;
    else if (m == "ctrl" || m == "control")
      mods |= GLUT_ACTIVE_CTRL;
    else if (m == "alt")
      mods |= GLUT_ACTIVE_ALT;
    else
      return mods;
    tok = tok.substr(p + 1);
  }
}

struct ScriptError {
  std::string message;
};

int parseAsciiKey(std::string tok, int* mods) {
  *mods = splitModifiers(tok);
  int code = -1;
  if (tok.size() == 1) {
    code = static_cast<unsigned char>(tok[0]);
  } else if (tok.size() > 1 && tok[0] == '#') {
    if (!parseInt(tok.substr(1), 0, 255, &code)) throw ScriptError{"bad key code '" + tok + "'"};
  } else {
    for (const Named& n : kAsciiKeys)
      if (lower(tok) == n.name) code = n.value;
  }
  if (code < 0) throw ScriptError{"unknown key '" + tok + "' (a single character, #CODE, or space/enter/tab/esc/backspace/delete)"};
  if (code >= 'A' && code <= 'Z') *mods |= GLUT_ACTIVE_SHIFT;
  if ((*mods & GLUT_ACTIVE_CTRL) && std::isalpha(code)) code &= 0x1f;  // as X11 reports Ctrl+letter
  return code;
}

int parseSpecialKey(std::string tok, int* mods) {
  *mods = splitModifiers(tok);
  std::string t = lower(tok);
  if (t.rfind("glut_key_", 0) == 0) t = t.substr(9);
  for (const Named& n : kSpecialKeys)
    if (t == n.name) return n.value;
  throw ScriptError{"unknown special key '" + tok + "' (F1..F12, LEFT, UP, RIGHT, DOWN, PAGE_UP, PAGE_DOWN, HOME, END, INSERT, ...)"};
}

int parseButton(std::string tok, int* mods) {
  *mods = splitModifiers(tok);
  std::string t = lower(tok);
  if (t == "left") return GLUT_LEFT_BUTTON;
  if (t == "middle") return GLUT_MIDDLE_BUTTON;
  if (t == "right") return GLUT_RIGHT_BUTTON;
  int b = 0;
  if (parseInt(t, 0, 15, &b)) return b;
  throw ScriptError{"unknown mouse button '" + tok + "' (left, middle, right or a number)"};
}

int toInt(const std::string& tok, long lo, long hi, const char* what) {
  int v = 0;
  if (!parseInt(tok, lo, hi, &v)) throw ScriptError{std::string("bad ") + what + " '" + tok + "'"};
  return v;
}

void parseScript(const std::string& path, std::vector<ScriptEvent>& out) {
  std::ifstream in(path);
  if (!in) configError("FIXEDGL_GLUT_EVENTS: cannot open '%s': %s", path.c_str(), std::strerror(errno));
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::vector<std::string> t;
    {
      std::istringstream ss(line);
      std::string w;
      while (ss >> w) t.push_back(w);
    }
    if (t.empty() || t[0][0] == '#') continue;
    // A token starting with '#' begins a comment, except the key of "key #CODE" / "key #".
    for (size_t k = 1; k < t.size(); ++k) {
      const bool keyArg = k == 3 && (lower(t[2]) == "key" || lower(t[2]) == "keyup");
      if (t[k][0] == '#' && !keyArg) {
        t.resize(k);
        break;
      }
    }
    try {
      if (lower(t[0]) != "frame" || t.size() < 3) throw ScriptError{"expected 'frame N EVENT ...'"};
      int first = 0, last = 0;
      if (size_t dash = t[1].find('-'); dash != std::string::npos && dash > 0) {
        first = toInt(t[1].substr(0, dash), 0, INT_MAX, "frame");
        last = toInt(t[1].substr(dash + 1), first, INT_MAX, "frame range end");
      } else {
        first = last = toInt(t[1], 0, INT_MAX, "frame");
      }
      ScriptEvent e;
      e.line = lineNo;
      const std::string kind = lower(t[2]);
      auto need = [&](size_t n, const char* usage) {
        if (t.size() != n) throw ScriptError{std::string("usage: frame N ") + usage};
      };
      auto optXY = [&](size_t at, const char* usage) {
        if (t.size() == at) return;
        if (t.size() != at + 2) throw ScriptError{std::string("usage: frame N ") + usage};
        e.x = toInt(t[at], -100000, 100000, "x");
        e.y = toInt(t[at + 1], -100000, 100000, "y");
      };
      if (kind == "key" || kind == "keyup") {
        e.kind = kind == "key" ? ScriptEvent::Key : ScriptEvent::KeyUp;
        if (t.size() < 4) throw ScriptError{"usage: frame N key KEY [X Y]"};
        e.code = parseAsciiKey(t[3], &e.modifiers);
        optXY(4, "key KEY [X Y]");
      } else if (kind == "special" || kind == "specialup") {
        e.kind = kind == "special" ? ScriptEvent::Special : ScriptEvent::SpecialUp;
        if (t.size() < 4) throw ScriptError{"usage: frame N special NAME [X Y]"};
        e.code = parseSpecialKey(t[3], &e.modifiers);
        optXY(4, "special NAME [X Y]");
      } else if (kind == "mouse") {
        if (t.size() < 5) throw ScriptError{"usage: frame N mouse BUTTON down|up [X Y]"};
        e.kind = ScriptEvent::Mouse;
        e.code = parseButton(t[3], &e.modifiers);
        const std::string st = lower(t[4]);
        if (st == "down")
          e.state = GLUT_DOWN;
        else if (st == "up")
          e.state = GLUT_UP;
        else
          throw ScriptError{"mouse state must be 'down' or 'up'"};
        optXY(5, "mouse BUTTON down|up [X Y]");
      } else if (kind == "click") {
        // click BUTTON X Y: a press and a release at the same place.
        if (t.size() < 4) throw ScriptError{"usage: frame N click BUTTON [X Y]"};
        e.kind = ScriptEvent::Mouse;
        e.code = parseButton(t[3], &e.modifiers);
        optXY(4, "click BUTTON [X Y]");
        e.state = GLUT_DOWN;
        for (int f = first; f <= last; ++f) {
          e.frame = f;
          out.push_back(e);
          ScriptEvent up = e;
          up.state = GLUT_UP;
          out.push_back(up);
        }
        continue;
      } else if (kind == "wheel") {
        need(4, "wheel up|down");
        e.kind = ScriptEvent::Wheel;
        const std::string d = lower(t[3]);
        if (d == "up")
          e.code = 1;
        else if (d == "down")
          e.code = -1;
        else
          throw ScriptError{"wheel direction must be 'up' or 'down'"};
      } else if (kind == "motion" || kind == "passive") {
        need(5, "motion|passive X Y");
        e.kind = kind == "motion" ? ScriptEvent::Motion : ScriptEvent::Passive;
        e.x = toInt(t[3], -100000, 100000, "x");
        e.y = toInt(t[4], -100000, 100000, "y");
      } else if (kind == "reshape") {
        need(5, "reshape W H");
        e.kind = ScriptEvent::Reshape;
        e.code = toInt(t[3], 1, 16384, "width");
        e.state = toInt(t[4], 1, 16384, "height");
      } else if (kind == "entry") {
        need(4, "entry enter|leave");
        e.kind = ScriptEvent::Entry;
        const std::string d = lower(t[3]);
        if (d == "enter" || d == "entered")
          e.code = GLUT_ENTERED;
        else if (d == "leave" || d == "left")
          e.code = GLUT_LEFT;
        else
          throw ScriptError{"entry must be 'enter' or 'leave'"};
      } else if (kind == "menu") {
        need(5, "menu BUTTON ENTRY[.SUBENTRY...]  (1-based entry numbers)");
        e.kind = ScriptEvent::Menu;
        e.code = parseButton(t[3], &e.modifiers);
        std::string p = t[4];
        size_t pos = 0;
        while (pos <= p.size()) {
          size_t dot = p.find('.', pos);
          if (dot == std::string::npos) dot = p.size();
          e.path.push_back(toInt(p.substr(pos, dot - pos), 1, 1000, "menu entry"));
          pos = dot + 1;
        }
      } else if (kind == "close") {
        need(3, "close");
        e.kind = ScriptEvent::Close;
      } else {
        throw ScriptError{"unknown event '" + t[2] +
                          "' (key, keyup, special, specialup, mouse, click, wheel, motion, passive, reshape, entry, menu, close)"};
      }
      for (int f = first; f <= last; ++f) {
        e.frame = f;
        out.push_back(e);
      }
    } catch (const ScriptError& err) {
      configError("%s:%d: %s", path.c_str(), lineNo, err.message.c_str());
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
}

}  // namespace

void loadHeadlessConfig() {
  HeadlessConfig& c = state().headless;
  if (const char* b = env("FIXEDGL_GLUT_BACKEND")) {
    std::string v = lower(b);
    if (v == "window")
      c.window = true;
    else if (v != "headless")
      configError("FIXEDGL_GLUT_BACKEND='%s': expected 'headless' or 'window'", b);
  }
  if (const char* v = env("FIXEDGL_GLUT_FRAMES")) {
    if (!parseInt(v, 1, 10000000, &c.frames))
      configError("FIXEDGL_GLUT_FRAMES='%s': expected a whole number of frames >= 1", v);
    c.framesSet = true;
  }
  if (const char* v = env("FIXEDGL_GLUT_FRAME_MS"))
    if (!parseInt(v, 0, 3600000, &c.frameMs))
      configError("FIXEDGL_GLUT_FRAME_MS='%s': expected a whole number of milliseconds >= 0", v);
  if (const char* v = env("FIXEDGL_GLUT_SIZE"))
    if (!parseSize(v, &c.sizeW, &c.sizeH)) configError("FIXEDGL_GLUT_SIZE='%s': expected WIDTHxHEIGHT, e.g. 640x480", v);
  if (const char* v = env("FIXEDGL_GLUT_SCREEN")) {
    if (!parseSize(v, &c.screenW, &c.screenH))
      configError("FIXEDGL_GLUT_SCREEN='%s': expected WIDTHxHEIGHT, e.g. 1920x1080", v);
    c.screenSet = true;
  }
  if (const char* v = env("FIXEDGL_GLUT_PNG")) {
    std::string p = lower(v);
    if (p == "rgba")
      c.rgba = true;
    else if (p == "rgb")
      c.rgba = false;
    else
      configError("FIXEDGL_GLUT_PNG='%s': expected 'rgb' or 'rgba'", v);
  }
  if (const char* v = env("FIXEDGL_GLUT_OUTPUT")) {
    c.output = v;
    std::error_code ec;
    std::filesystem::create_directories(c.output, ec);
    if (ec || !std::filesystem::is_directory(c.output))
      configError("FIXEDGL_GLUT_OUTPUT='%s': cannot create the folder: %s", v, ec ? ec.message().c_str() : "not a folder");
    const std::string probe = c.output + "/.fixedgl-glut-write-test";
    FILE* f = std::fopen(probe.c_str(), "wb");
    if (!f) configError("FIXEDGL_GLUT_OUTPUT='%s': the folder is not writable: %s", v, std::strerror(errno));
    std::fclose(f);
    std::remove(probe.c_str());
  }
  if (c.output.empty() && !c.window && !env("FIXEDGL_GLUT_QUIET"))
    std::fprintf(stderr, "fixedgl glut: headless run of %d frame(s); set FIXEDGL_GLUT_OUTPUT=DIR to save them as PNG\n",
                 c.frames);
  if (const char* v = env("FIXEDGL_GLUT_EVENTS")) {
    parseScript(v, c.events);
    for (const ScriptEvent& e : c.events)
      if ((!c.window || c.framesSet) && e.frame >= c.frames) {
        std::fprintf(stderr, "fixedgl glut: note: %s:%d: frame %d is past the last frame (%d); not delivered\n", v, e.line,
                     e.frame, c.frames - 1);
        break;
      }
  }
  // Last, so that a bad setting is reported before a missing display.
  if (c.window) wsys::init();
}

// ---------------------------------------------------------------- PNG writer
namespace {

void put32(std::vector<uint8_t>& v, uint32_t x) {
  v.push_back(uint8_t(x >> 24));
  v.push_back(uint8_t(x >> 16));
  v.push_back(uint8_t(x >> 8));
  v.push_back(uint8_t(x));
}

void chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, out.data() + start, static_cast<uInt>(out.size() - start));
  put32(out, static_cast<uint32_t>(crc));
}

}  // namespace

bool writePng(const std::string& path, int width, int height, const uint8_t* rgba, bool alpha, std::string* err) {
  const int channels = alpha ? 4 : 3;
  const size_t rowBytes = size_t(width) * size_t(channels) + 1;
  std::vector<uint8_t> raw(rowBytes * size_t(height));
  for (int y = 0; y < height; ++y) {
    uint8_t* dst = &raw[size_t(y) * rowBytes];
    *dst++ = 0;  // filter: none
    const uint8_t* src = rgba + size_t(y) * size_t(width) * 4;
    for (int x = 0; x < width; ++x, src += 4)
      for (int k = 0; k < channels; ++k) *dst++ = src[k];
  }
  uLongf zlen = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> z(zlen);
  if (compress2(z.data(), &zlen, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK) {
    *err = "zlib compression failed";
    return false;
  }
  z.resize(zlen);
  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  put32(ihdr, static_cast<uint32_t>(width));
  put32(ihdr, static_cast<uint32_t>(height));
  ihdr.push_back(8);                   // bit depth
  ihdr.push_back(alpha ? 6 : 2);       // colour type: RGBA / RGB
  ihdr.push_back(0);                   // compression
  ihdr.push_back(0);                   // filter
  ihdr.push_back(0);                   // interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", {});
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    *err = std::strerror(errno);
    return false;
  }
  bool ok = std::fwrite(out.data(), 1, out.size(), f) == out.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) *err = std::strerror(errno);
  return ok;
}

}  // namespace fglut
