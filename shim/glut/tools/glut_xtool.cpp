// fixedgl_glut_xtool: drives and photographs windows on an X server ($DISPLAY),
// for the window back end's tests. Windows are found by title (WM_NAME).
//
//   fixedgl_glut_xtool wait TITLE [MS]             until a viewable window TITLE exists
//   fixedgl_glut_xtool wait-file PATH [MS]         until PATH exists
//   fixedgl_glut_xtool wait-frame DIR W H [MS]     until DIR holds a frame_*.png of W x H
//   fixedgl_glut_xtool wait-frames DIR N [MS]      until N more frames than now are in DIR
//   fixedgl_glut_xtool shot TITLE OUT.png          the window's pixels (XGetImage) as an RGB PNG
//   fixedgl_glut_xtool size TITLE                  prints "W H"
//   fixedgl_glut_xtool resize TITLE W H            XResizeWindow, as a user or window manager would
//   fixedgl_glut_xtool motion TITLE X Y            pointer motion (synthetic MotionNotify)
//   fixedgl_glut_xtool click TITLE BUTTON X Y      motion, press and release of X button 1..9
//   fixedgl_glut_xtool key TITLE [MOD+]...KEYSYM   press and release (XSendEvent); MOD shift|ctrl|alt,
//                                                  KEYSYM an X keysym name (a, B, Escape, F1, Up, ...)
//   fixedgl_glut_xtool close TITLE                 WM_DELETE_WINDOW, as a window manager's close button
//   fixedgl_glut_xtool compare A.png B.png         RGB pixel by pixel (8-bit RGB/RGBA PNGs); exit 0 if identical
//
// Exit 0 on success, 1 on a timeout or a missing window, 2 on bad usage.
// PNGs are written, read and compared here with zlib alone: the tool runs many
// times per test, and OpenImageIO's ~250 shared libraries take most of a second
// to load (several under the sanitizers).
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

Display* g_dpy = nullptr;
Time g_time = 1000;  // increasing event times: GLFW tells key repeats by time

long long nowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool parseInt(const char* s, int lo, int hi, int* out) {
  char* end = nullptr;
  long v = std::strtol(s, &end, 10);
  if (!*s || *end || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

::Window findIn(::Window w, const std::string& title, int depth) {
  char* name = nullptr;
  if (XFetchName(g_dpy, w, &name) && name) {
    const bool match = title == name;
    XFree(name);
    if (match) {
      XWindowAttributes a;
      if (XGetWindowAttributes(g_dpy, w, &a) && a.map_state == IsViewable) return w;
    }
  }
  if (depth > 8) return 0;
  ::Window root = 0, parent = 0, *kids = nullptr;
  unsigned n = 0;
  if (!XQueryTree(g_dpy, w, &root, &parent, &kids, &n)) return 0;
  ::Window found = 0;
  for (unsigned i = 0; i < n && !found; ++i) found = findIn(kids[i], title, depth + 1);
  if (kids) XFree(kids);
  return found;
}

::Window findWindow(const std::string& title, int timeoutMs) {
  const long long end = nowMs() + timeoutMs;
  for (;;) {
    if (::Window w = findIn(DefaultRootWindow(g_dpy), title, 0)) return w;
    if (nowMs() >= end) return 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

::Window requireWindow(const char* title) {
  ::Window w = findWindow(title, 20000);
  if (!w) {
    std::fprintf(stderr, "xtool: no viewable window titled '%s'\n", title);
    std::exit(1);
  }
  return w;
}

int shiftOf(unsigned long mask) {
  int s = 0;
  while (mask && !(mask & 1)) {
    mask >>= 1;
    ++s;
  }
  return s;
}

void be32(std::vector<unsigned char>& v, uint32_t x) {
  for (int k = 24; k >= 0; k -= 8) v.push_back(static_cast<unsigned char>(x >> k));
}

void pngChunk(std::vector<unsigned char>& file, const char* type, const std::vector<unsigned char>& body) {
  be32(file, static_cast<uint32_t>(body.size()));
  const size_t at = file.size();
  file.insert(file.end(), type, type + 4);
  file.insert(file.end(), body.begin(), body.end());
  be32(file, static_cast<uint32_t>(crc32(crc32(0, nullptr, 0), file.data() + at, static_cast<uInt>(file.size() - at))));
}

// 8-bit RGB, top row first, no filtering.
bool writeRgbPng(const char* path, int w, int h, const std::vector<unsigned char>& rgb) {
  std::vector<unsigned char> raw;
  raw.reserve((size_t(w) * 3 + 1) * size_t(h));
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);
    const auto row = rgb.begin() + std::ptrdiff_t(size_t(y) * size_t(w) * 3);
    raw.insert(raw.end(), row, row + std::ptrdiff_t(size_t(w) * 3));
  }
  uLongf zn = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> z(zn);
  if (compress(z.data(), &zn, raw.data(), static_cast<uLong>(raw.size())) != Z_OK) return false;
  z.resize(zn);
  std::vector<unsigned char> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  be32(ihdr, static_cast<uint32_t>(w));
  be32(ihdr, static_cast<uint32_t>(h));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, no filter, no interlace
  pngChunk(file, "IHDR", ihdr);
  pngChunk(file, "IDAT", z);
  pngChunk(file, "IEND", {});
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(file.data()), std::streamsize(file.size()));
  return bool(f.flush());
}

int shot(const char* title, const char* out) {
  ::Window w = requireWindow(title);
  XWindowAttributes a;
  XGetWindowAttributes(g_dpy, w, &a);
  XImage* img = XGetImage(g_dpy, w, 0, 0, static_cast<unsigned>(a.width), static_cast<unsigned>(a.height), AllPlanes, ZPixmap);
  if (!img) {
    std::fprintf(stderr, "xtool: XGetImage failed\n");
    return 1;
  }
  const unsigned long masks[3] = {a.visual->red_mask, a.visual->green_mask, a.visual->blue_mask};
  std::vector<unsigned char> rgb(size_t(a.width) * size_t(a.height) * 3);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const unsigned long p = XGetPixel(img, x, y);
      for (int c = 0; c < 3; ++c) {
        const unsigned long max = masks[c] >> shiftOf(masks[c]);
        const unsigned long v = (p & masks[c]) >> shiftOf(masks[c]);
        rgb[(size_t(y) * size_t(a.width) + size_t(x)) * 3 + size_t(c)] = static_cast<unsigned char>(max ? v * 255 / max : 0);
      }
    }
  XDestroyImage(img);
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(out).parent_path(), ec);
  if (!writeRgbPng(out, a.width, a.height, rgb)) {
    std::fprintf(stderr, "xtool: cannot write %s\n", out);
    return 1;
  }
  std::printf("%s: %dx%d\n", out, a.width, a.height);
  return 0;
}

// The size in a PNG's IHDR (a complete file: the GLUT writes each in one go,
// but the reader may see it while it is being written, so the end is checked).
bool pngSize(const std::filesystem::path& p, int* w, int* h) {
  std::ifstream f(p, std::ios::binary);
  std::vector<unsigned char> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  static const unsigned char iend[] = {'I', 'E', 'N', 'D'};
  if (b.size() < 45 || std::memcmp(&b[12], "IHDR", 4) != 0 || std::memcmp(&b[b.size() - 8], iend, 4) != 0) return false;
  auto rd = [&](size_t at) { return int(uint32_t(b[at]) << 24 | uint32_t(b[at + 1]) << 16 | uint32_t(b[at + 2]) << 8 | b[at + 3]); };
  *w = rd(16);
  *h = rd(20);
  return true;
}

int waitFrame(const char* dir, int w, int h, int timeoutMs) {
  const long long end = nowMs() + timeoutMs;
  do {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      int fw = 0, fh = 0;
      if (n.rfind("frame_", 0) == 0 && n.size() == 14 && pngSize(e.path(), &fw, &fh) && fw == w && fh == h) return 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (nowMs() < end);
  std::fprintf(stderr, "xtool: no %dx%d frame in %s\n", w, h, dir);
  return 1;
}

// The highest K with DIR/frame_K.png complete, or -1.
int lastFrame(const char* dir) {
  int best = -1;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    int k = 0, w = 0, h = 0;
    if (n.size() == 14 && n.rfind("frame_", 0) == 0 && parseInt(n.substr(6, 4).c_str(), 0, 9999, &k) && k > best &&
        pngSize(e.path(), &w, &h))
      best = k;
  }
  return best;
}

int waitFrames(const char* dir, int n, int timeoutMs) {
  const int target = lastFrame(dir) + n;
  const long long end = nowMs() + timeoutMs;
  while (lastFrame(dir) < target) {
    if (nowMs() >= end) {
      std::fprintf(stderr, "xtool: frame %d did not appear in %s\n", target, dir);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return 0;
}

bool fail(std::string* err, const char* why) {
  *err = why;
  return false;
}

// 8-bit RGB or RGBA, non-interlaced (what the GLUT and shot() write, or any
// other encoder with any filter) into RGB. Bad files fail, they never crash.
bool readPng(const char* path, int* w, int* h, std::vector<unsigned char>* rgb, std::string* err) {
  std::ifstream f(path, std::ios::binary);
  std::vector<unsigned char> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 || std::memcmp(b.data(), sig, 8) != 0) return fail(err, "not a PNG file");
  auto rd = [&](size_t at) { return uint32_t(b[at]) << 24 | uint32_t(b[at + 1]) << 16 | uint32_t(b[at + 2]) << 8 | b[at + 3]; };
  std::vector<unsigned char> z;
  int channels = 0;
  *w = *h = 0;
  for (size_t at = 8; at + 12 <= b.size();) {
    const uint32_t len = rd(at);
    if (len > b.size() - at - 12) return fail(err, "truncated chunk");
    const unsigned char* type = &b[at + 4];
    const unsigned char* body = &b[at + 8];
    if (!std::memcmp(type, "IHDR", 4)) {
      if (len != 13) return fail(err, "bad IHDR");
      const uint32_t pw = rd(at + 8), ph = rd(at + 12);
      if (pw < 1 || ph < 1 || pw > 16384 || ph > 16384) return fail(err, "unsupported size");
      if (body[8] != 8 || (body[9] != 2 && body[9] != 6) || body[12] != 0)
        return fail(err, "only 8-bit RGB/RGBA non-interlaced PNGs are read");
      *w = int(pw);
      *h = int(ph);
      channels = body[9] == 6 ? 4 : 3;
    } else if (!std::memcmp(type, "IDAT", 4)) {
      z.insert(z.end(), body, body + len);
    } else if (!std::memcmp(type, "IEND", 4)) {
      break;
    }
    at += 12 + len;
  }
  if (!channels) return fail(err, "no IHDR");
  const size_t stride = size_t(*w) * size_t(channels);
  std::vector<unsigned char> raw((stride + 1) * size_t(*h));
  uLongf n = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &n, z.data(), static_cast<uLong>(z.size())) != Z_OK || n != raw.size())
    return fail(err, "bad image data");
  std::vector<unsigned char> img(stride * size_t(*h)), zero(stride, 0);
  for (int y = 0; y < *h; ++y) {
    const unsigned char* in = &raw[size_t(y) * (stride + 1)];
    unsigned char* row = &img[size_t(y) * stride];
    const unsigned char* up = y ? row - stride : zero.data();
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= size_t(channels) ? row[i - size_t(channels)] : 0, u = up[i];
      const int c = i >= size_t(channels) ? up[i - size_t(channels)] : 0;
      int pred = 0;
      switch (in[0]) {
        case 0: break;
        case 1: pred = a; break;
        case 2: pred = u; break;
        case 3: pred = (a + u) / 2; break;
        case 4: {
          const int p = a + u - c, pa = std::abs(p - a), pb = std::abs(p - u), pc = std::abs(p - c);
          pred = pa <= pb && pa <= pc ? a : pb <= pc ? u : c;
          break;
        }
        default: return fail(err, "bad filter type");
      }
      row[i] = static_cast<unsigned char>(in[1 + i] + pred);
    }
  }
  rgb->resize(size_t(*w) * size_t(*h) * 3);
  for (size_t p = 0; p < size_t(*w) * size_t(*h); ++p)
    for (int k = 0; k < 3; ++k) (*rgb)[p * 3 + size_t(k)] = img[p * size_t(channels) + size_t(k)];
  return true;
}

int compareFiles(const char* a, const char* b) {
  int wa = 0, ha = 0, wb = 0, hb = 0;
  std::vector<unsigned char> pa, pb;
  std::string err;
  for (const char* path : {a, b})
    if (!readPng(path, path == a ? &wa : &wb, path == a ? &ha : &hb, path == a ? &pa : &pb, &err)) {
      std::printf("compare: cannot read %s: %s\n", path, err.c_str());
      return 1;
    }
  if (wa != wb || ha != hb) {
    std::printf("compare: %s is %dx%d, %s is %dx%d\n", a, wa, ha, b, wb, hb);
    return 1;
  }
  size_t differ = 0;
  int maxDelta = 0;
  for (size_t p = 0; p < pa.size(); p += 3) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(pa[p + size_t(k)]) - int(pb[p + size_t(k)])));
    if (d) ++differ;
    maxDelta = std::max(maxDelta, d);
  }
  if (!differ) {
    std::printf("%s = %s: identical (%dx%d)\n", a, b, wa, ha);
    return 0;
  }
  std::printf("%s vs %s: %zu of %zu pixels differ, max channel delta %d\n", a, b, differ, pa.size() / 3, maxDelta);
  return 1;
}

void fillCommon(XEvent& e, ::Window w, int type) {
  std::memset(&e, 0, sizeof e);
  e.type = type;
  e.xany.display = g_dpy;
  e.xany.window = w;
}

void send(::Window w, long mask, XEvent& e) {
  XSendEvent(g_dpy, w, True, mask, &e);
  XSync(g_dpy, False);
}

void motion(::Window w, int x, int y, unsigned state) {
  XEvent e;
  fillCommon(e, w, MotionNotify);
  e.xmotion.root = DefaultRootWindow(g_dpy);
  e.xmotion.time = g_time += 50;
  e.xmotion.x = x;
  e.xmotion.y = y;
  e.xmotion.state = state;
  e.xmotion.same_screen = True;
  send(w, PointerMotionMask, e);
}

void button(::Window w, int type, unsigned b, int x, int y, unsigned state) {
  XEvent e;
  fillCommon(e, w, type);
  e.xbutton.root = DefaultRootWindow(g_dpy);
  e.xbutton.time = g_time += 50;
  e.xbutton.x = x;
  e.xbutton.y = y;
  e.xbutton.state = state;
  e.xbutton.button = b;
  e.xbutton.same_screen = True;
  send(w, type == ButtonPress ? ButtonPressMask : ButtonReleaseMask, e);
}

int key(::Window w, std::string spec) {
  unsigned state = 0;
  for (size_t p; (p = spec.find('+')) != std::string::npos && p > 0 && p + 1 < spec.size();) {
    const std::string m = spec.substr(0, p);
    if (m == "shift")
      state |= ShiftMask;
    else if (m == "ctrl")
      state |= ControlMask;
    else if (m == "alt")
      state |= Mod1Mask;
    else
      break;
    spec = spec.substr(p + 1);
  }
  const KeySym sym = XStringToKeysym(spec.c_str());
  const KeyCode code = sym == NoSymbol ? 0 : XKeysymToKeycode(g_dpy, sym);
  if (!code) {
    std::fprintf(stderr, "xtool: unknown key '%s'\n", spec.c_str());
    return 2;
  }
  for (int type : {KeyPress, KeyRelease}) {
    XEvent e;
    fillCommon(e, w, type);
    e.xkey.root = DefaultRootWindow(g_dpy);
    e.xkey.time = g_time += 50;
    e.xkey.x = e.xkey.y = 1;
    e.xkey.state = state;
    e.xkey.keycode = code;
    e.xkey.same_screen = True;
    send(w, type == KeyPress ? KeyPressMask : KeyReleaseMask, e);
  }
  return 0;
}

int closeWindow(::Window w) {
  XEvent e;
  fillCommon(e, w, ClientMessage);
  e.xclient.message_type = XInternAtom(g_dpy, "WM_PROTOCOLS", False);
  e.xclient.format = 32;
  e.xclient.data.l[0] = static_cast<long>(XInternAtom(g_dpy, "WM_DELETE_WINDOW", False));
  e.xclient.data.l[1] = CurrentTime;
  send(w, NoEventMask, e);
  return 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: fixedgl_glut_xtool wait TITLE [MS] | wait-file PATH [MS] | wait-frame DIR W H [MS] |\n"
               "       wait-frames DIR N [MS] |\n"
               "       shot TITLE OUT.png | size TITLE | resize TITLE W H | motion TITLE X Y |\n"
               "       click TITLE BUTTON X Y | key TITLE [MOD+]KEYSYM | close TITLE | compare A.png B.png\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1];
  int timeout = 20000;
  if (cmd == "wait-file") {
    if (argc > 4 || (argc == 4 && !parseInt(argv[3], 0, 600000, &timeout))) return usage();
    const long long end = nowMs() + timeout;
    while (!std::filesystem::exists(argv[2])) {
      if (nowMs() >= end) {
        std::fprintf(stderr, "xtool: %s did not appear\n", argv[2]);
        return 1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return 0;
  }
  if (cmd == "wait-frames") {
    int n = 0;
    if (argc < 4 || argc > 5 || !parseInt(argv[3], 1, 9999, &n) || (argc == 5 && !parseInt(argv[4], 0, 600000, &timeout)))
      return usage();
    return waitFrames(argv[2], n, timeout);
  }
  if (cmd == "wait-frame") {
    int w = 0, h = 0;
    if (argc < 5 || argc > 6 || !parseInt(argv[3], 1, 16384, &w) || !parseInt(argv[4], 1, 16384, &h) ||
        (argc == 6 && !parseInt(argv[5], 0, 600000, &timeout)))
      return usage();
    return waitFrame(argv[2], w, h, timeout);
  }
  if (cmd == "compare") return argc == 4 ? compareFiles(argv[2], argv[3]) : usage();
  g_dpy = XOpenDisplay(nullptr);
  if (!g_dpy) {
    std::fprintf(stderr, "xtool: cannot open display '%s'\n", std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "");
    return 1;
  }
  const char* title = argv[2];
  int a = 0, b = 0, c = 0;
  if (cmd == "wait") {
    if (argc > 4 || (argc == 4 && !parseInt(argv[3], 0, 600000, &timeout))) return usage();
    if (!findWindow(title, timeout)) {
      std::fprintf(stderr, "xtool: no viewable window titled '%s' after %d ms\n", title, timeout);
      return 1;
    }
    return 0;
  }
  if (cmd == "shot" && argc == 4) return shot(title, argv[3]);
  if (cmd == "size" && argc == 3) {
    XWindowAttributes attr;
    XGetWindowAttributes(g_dpy, requireWindow(title), &attr);
    std::printf("%d %d\n", attr.width, attr.height);
    return 0;
  }
  if (cmd == "resize" && argc == 5 && parseInt(argv[3], 1, 16384, &a) && parseInt(argv[4], 1, 16384, &b)) {
    XResizeWindow(g_dpy, requireWindow(title), static_cast<unsigned>(a), static_cast<unsigned>(b));
    XSync(g_dpy, False);
    return 0;
  }
  if (cmd == "motion" && argc == 5 && parseInt(argv[3], -16384, 16384, &a) && parseInt(argv[4], -16384, 16384, &b)) {
    motion(requireWindow(title), a, b, 0);
    return 0;
  }
  if (cmd == "click" && argc == 6 && parseInt(argv[3], 1, 9, &c) && parseInt(argv[4], -16384, 16384, &a) &&
      parseInt(argv[5], -16384, 16384, &b)) {
    ::Window w = requireWindow(title);
    const unsigned held = c <= 5 ? (Button1Mask << (c - 1)) : 0;
    motion(w, a, b, 0);
    button(w, ButtonPress, static_cast<unsigned>(c), a, b, 0);
    button(w, ButtonRelease, static_cast<unsigned>(c), a, b, held);
    return 0;
  }
  if (cmd == "key" && argc == 4) return key(requireWindow(title), argv[3]);
  if (cmd == "close" && argc == 3) return closeWindow(requireWindow(title));
  return usage();
}
