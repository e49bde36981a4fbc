// The window back end over GLFW (X11), see glut_window_backend.hpp.
//
// Why no GL context: the process already has fixedgl's libGL.so.1 (or the
// Mesa stub) loaded under that name, so a GLX context created by GLFW would
// dlopen "libGL.so.1", get that library and route GLX through it. Windows are
// therefore created with GLFW_NO_API and frames are put with plain Xlib
// (XPutImage), converting the GLUT's RGBA buffer (bottom row first) to the
// window visual's pixel layout, top row first.
#include "glut_window_backend.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xutil.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

namespace fglut::wsys {

namespace {

struct PressedKey {
  bool special = false;
  int code = 0;
};

struct Native {
  GLFWwindow* win = nullptr;
  ::Window xwin = 0;
  GC gc = nullptr;
  Visual* visual = nullptr;
  int depth = 24;
  // The last frame in the server's layout, repainted on expose.
  std::vector<uint32_t> pixels;
  int pw = 0, ph = 0, bytesPerLine = 0;
  int byteOrder = LSBFirst;  // of the pixels: the host's (32 bpp) or the display's (XPutPixel)
  double cx = 0, cy = 0;                 // last pointer position (window coordinates, y down)
  std::map<int, PressedKey> keys;        // by scancode: what the press delivered, for the release
  int pendingScancode = -1;              // a printable key whose character the char callback brings
  bool pendingRepeat = false;
  GLFWcursor* cursor = nullptr;
};

bool g_active = false;
std::string g_lastError;
std::chrono::steady_clock::time_point g_start;
// Never destroyed, like the GLUT's state: programs leave through exit() from
// callbacks, and the windows stay reachable (the server frees them at disconnect).
std::map<int, Native>& g_natives = *new std::map<int, Native>;  // by GLUT window id
std::vector<Event>& g_events = *new std::vector<Event>;

int idOf(GLFWwindow* win) { return static_cast<int>(reinterpret_cast<intptr_t>(glfwGetWindowUserPointer(win))); }

Native* nativeOf(GLFWwindow* win) {
  auto it = g_natives.find(idOf(win));
  return it == g_natives.end() ? nullptr : &it->second;
}

int glutMods(int mods) {
  int m = 0;
  if (mods & GLFW_MOD_SHIFT) m |= GLUT_ACTIVE_SHIFT;
  if (mods & GLFW_MOD_CONTROL) m |= GLUT_ACTIVE_CTRL;
  if (mods & GLFW_MOD_ALT) m |= GLUT_ACTIVE_ALT;
  return m;
}

// Modifiers for events GLFW reports without them (scroll).
int currentMods(GLFWwindow* win) {
  auto down = [&](int a, int b) { return glfwGetKey(win, a) == GLFW_PRESS || glfwGetKey(win, b) == GLFW_PRESS; };
  int m = 0;
  if (down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT)) m |= GLUT_ACTIVE_SHIFT;
  if (down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL)) m |= GLUT_ACTIVE_CTRL;
  if (down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT)) m |= GLUT_ACTIVE_ALT;
  return m;
}

int specialKey(int key) {
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return GLUT_KEY_F1 + (key - GLFW_KEY_F1);
  switch (key) {
    case GLFW_KEY_LEFT: return GLUT_KEY_LEFT;
    case GLFW_KEY_UP: return GLUT_KEY_UP;
    case GLFW_KEY_RIGHT: return GLUT_KEY_RIGHT;
    case GLFW_KEY_DOWN: return GLUT_KEY_DOWN;
    case GLFW_KEY_PAGE_UP: return GLUT_KEY_PAGE_UP;
    case GLFW_KEY_PAGE_DOWN: return GLUT_KEY_PAGE_DOWN;
    case GLFW_KEY_HOME: return GLUT_KEY_HOME;
    case GLFW_KEY_END: return GLUT_KEY_END;
    case GLFW_KEY_INSERT: return GLUT_KEY_INSERT;
    case GLFW_KEY_NUM_LOCK: return GLUT_KEY_NUM_LOCK;
    case GLFW_KEY_LEFT_SHIFT: return GLUT_KEY_SHIFT_L;
    case GLFW_KEY_RIGHT_SHIFT: return GLUT_KEY_SHIFT_R;
    case GLFW_KEY_LEFT_CONTROL: return GLUT_KEY_CTRL_L;
    case GLFW_KEY_RIGHT_CONTROL: return GLUT_KEY_CTRL_R;
    case GLFW_KEY_LEFT_ALT: return GLUT_KEY_ALT_L;
    case GLFW_KEY_RIGHT_ALT: return GLUT_KEY_ALT_R;
    case GLFW_KEY_LEFT_SUPER: return GLUT_KEY_SUPER_L;
    case GLFW_KEY_RIGHT_SUPER: return GLUT_KEY_SUPER_R;
    default: return -1;
  }
}

// Keys whose character is a control code: GLFW's char callback never reports
// those, GLUT delivers them to the keyboard callback as X11's XLookupString does.
int controlKey(int key) {
  switch (key) {
    case GLFW_KEY_ESCAPE: return 27;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER: return 13;
    case GLFW_KEY_TAB: return 9;
    case GLFW_KEY_BACKSPACE: return 8;
    case GLFW_KEY_DELETE: return 127;
    default: return -1;
  }
}

bool skipRepeat() {
  const State& s = state();
  return s.ignoreKeyRepeat || s.keyRepeat == GLUT_KEY_REPEAT_OFF;
}

ScriptEvent* pushInput(GLFWwindow* win, ScriptEvent::Kind kind, int code, int st, int mods) {
  Native* n = nativeOf(win);
  if (!n) return nullptr;
  Event e;
  e.window = idOf(win);
  e.input.kind = kind;
  e.input.code = code;
  e.input.state = st;
  e.input.modifiers = mods;
  e.input.x = static_cast<int>(std::floor(n->cx));
  e.input.y = static_cast<int>(std::floor(n->cy));
  g_events.push_back(e);
  return &g_events.back().input;
}

void onKey(GLFWwindow* win, int key, int scancode, int action, int mods) {
  Native* n = nativeOf(win);
  if (!n) return;
  const int m = glutMods(mods);
  if (action == GLFW_RELEASE) {
    auto it = n->keys.find(scancode);
    if (it == n->keys.end()) return;
    const PressedKey k = it->second;
    n->keys.erase(it);
    pushInput(win, k.special ? ScriptEvent::SpecialUp : ScriptEvent::KeyUp, k.code, 0, m);
    return;
  }
  const bool repeat = action == GLFW_REPEAT;
  n->pendingScancode = -1;
  int code = specialKey(key);
  bool special = code >= 0;
  if (!special) code = controlKey(key);
  if (code < 0 && (mods & GLFW_MOD_CONTROL)) {
    // X11 turns Ctrl+letter into the control code; other keys keep their character.
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
      code = (key - GLFW_KEY_A) + 1;
    } else if (const char* name = glfwGetKeyName(key, scancode); name && name[0] && !name[1]) {
      code = static_cast<unsigned char>(name[0]);
    }
  }
  if (code < 0) {
    // A printable key: the character (with shift and layout applied) follows in onChar.
    n->pendingScancode = scancode;
    n->pendingRepeat = repeat;
    return;
  }
  n->keys[scancode] = PressedKey{special, code};
  if (repeat && skipRepeat()) return;
  pushInput(win, special ? ScriptEvent::Special : ScriptEvent::Key, code, 0, m);
}

void onChar(GLFWwindow* win, unsigned int codepoint, int mods) {
  Native* n = nativeOf(win);
  if (!n) return;
  if (mods & GLFW_MOD_CONTROL) return;  // onKey delivered it
  const int scancode = n->pendingScancode;
  const bool repeat = n->pendingRepeat;
  n->pendingScancode = -1;
  if (codepoint > 255) return;  // GLUT's keyboard callback takes Latin-1 only
  if (scancode >= 0) n->keys[scancode] = PressedKey{false, static_cast<int>(codepoint)};
  if (repeat && skipRepeat()) return;
  pushInput(win, ScriptEvent::Key, static_cast<int>(codepoint), 0, glutMods(mods));
}

void onButton(GLFWwindow* win, int button, int action, int mods) {
  // GLFW: 0 left, 1 right, 2 middle, 3.. the X buttons from 8 on (4-7 are the
  // wheels); GLUT numbers X button k as k - 1.
  int b = button == GLFW_MOUSE_BUTTON_LEFT ? GLUT_LEFT_BUTTON
          : button == GLFW_MOUSE_BUTTON_RIGHT ? GLUT_RIGHT_BUTTON
          : button == GLFW_MOUSE_BUTTON_MIDDLE ? GLUT_MIDDLE_BUTTON
                                               : button + 4;
  pushInput(win, ScriptEvent::Mouse, b, action == GLFW_PRESS ? GLUT_DOWN : GLUT_UP, glutMods(mods));
}

void onCursor(GLFWwindow* win, double x, double y) {
  Native* n = nativeOf(win);
  if (!n) return;
  n->cx = x;
  n->cy = y;
  pushInput(win, ScriptEvent::Motion, 0, 0, -1);
}

void onEnter(GLFWwindow* win, int entered) {
  pushInput(win, ScriptEvent::Entry, entered ? GLUT_ENTERED : GLUT_LEFT, 0, -1);
}

void onScroll(GLFWwindow* win, double dx, double dy) {
  // X11 reports one step per event; wheel 0 is vertical, wheel 1 horizontal (freeglut's numbering).
  const int mods = currentMods(win);
  auto steps = [&](double d, int wheel) {
    if (!(std::fabs(d) > 0)) return;  // also NaN
    const int n = std::max(1, static_cast<int>(std::lround(std::min(std::fabs(d), 64.0))));
    for (int k = 0; k < n; ++k)
      if (ScriptEvent* e = pushInput(win, ScriptEvent::Wheel, d > 0 ? 1 : -1, 0, mods)) e->wheel = wheel;
  };
  steps(dy, 0);
  steps(dx, 1);
}

void onSize(GLFWwindow* win, int width, int height) {
  if (width < 1 || height < 1) return;  // iconified
  Event e;
  e.window = idOf(win);
  e.kind = Event::Resize;
  e.a = width;
  e.b = height;
  g_events.push_back(e);
}

void onMove(GLFWwindow* win, int x, int y) {
  Event e;
  e.window = idOf(win);
  e.kind = Event::Move;
  e.a = x;
  e.b = y;
  g_events.push_back(e);
}

void onClose(GLFWwindow* win) {
  glfwSetWindowShouldClose(win, GLFW_FALSE);  // the GLUT decides (GLUT_ACTION_ON_WINDOW_CLOSE)
  pushInput(win, ScriptEvent::Close, 0, 0, -1);
}

void putImage(Native& n) {
  if (n.pixels.empty() || !n.gc) return;
  Display* dpy = glfwGetX11Display();
  XImage* img = XCreateImage(dpy, n.visual, static_cast<unsigned>(n.depth), ZPixmap, 0, nullptr,
                             static_cast<unsigned>(n.pw), static_cast<unsigned>(n.ph), 32, n.bytesPerLine);
  if (!img) return;
  img->data = reinterpret_cast<char*>(n.pixels.data());
  img->byte_order = n.byteOrder;  // Xlib swaps if the server's order differs
  XPutImage(dpy, n.xwin, n.gc, img, 0, 0, 0, 0, static_cast<unsigned>(n.pw), static_cast<unsigned>(n.ph));
  img->data = nullptr;  // ours, not Xlib's to free
  XDestroyImage(img);
  // Synchronous, so that when a frame's PNG exists the server shows that frame.
  XSync(dpy, False);
}

void onRefresh(GLFWwindow* win) {
  if (Native* n = nativeOf(win)) putImage(*n);
}

void onError(int, const char* message) { g_lastError = message ? message : "unknown GLFW error"; }

struct Channel {
  int shift = 0;
  uint32_t max = 0;
};

Channel channelOf(unsigned long mask) {
  Channel c;
  if (!mask) return c;
  while (!(mask & 1)) {
    mask >>= 1;
    ++c.shift;
  }
  c.max = static_cast<uint32_t>(mask);
  return c;
}

}  // namespace

bool active() { return g_active; }

long long elapsedMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - g_start).count();
}

void init() {
  if (g_active) return;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    configError("FIXEDGL_GLUT_BACKEND=window: DISPLAY is not set (no X server to open windows on)");
  glfwSetErrorCallback(onError);
  if (!glfwInit())
    configError("FIXEDGL_GLUT_BACKEND=window: cannot open the X display '%s' (%s)", display, g_lastError.c_str());
  g_start = std::chrono::steady_clock::now();
  g_active = true;
  State& s = state();
  if (!s.headless.screenSet) {
    if (GLFWmonitor* mon = glfwGetPrimaryMonitor())
      if (const GLFWvidmode* mode = glfwGetVideoMode(mon)) {
        s.headless.screenW = mode->width;
        s.headless.screenH = mode->height;
      }
  }
}

void createWindow(Window* w) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);  // positioned first, then shown
  GLFWwindow* win = glfwCreateWindow(w->width, w->height, w->title.c_str(), nullptr, nullptr);
  if (!win) error("cannot create a window (%dx%d): %s", w->width, w->height, g_lastError.c_str());
  Native& n = g_natives[w->id];
  n = Native{};
  n.win = win;
  n.xwin = glfwGetX11Window(win);
  Display* dpy = glfwGetX11Display();
  XWindowAttributes attr;
  if (!XGetWindowAttributes(dpy, n.xwin, &attr)) error("cannot read the attributes of window %d", w->id);
  n.visual = attr.visual;
  n.depth = attr.depth;
  n.gc = XCreateGC(dpy, n.xwin, 0, nullptr);
  glfwSetWindowUserPointer(win, reinterpret_cast<void*>(static_cast<intptr_t>(w->id)));
  glfwSetKeyCallback(win, onKey);
  glfwSetCharModsCallback(win, onChar);
  glfwSetMouseButtonCallback(win, onButton);
  glfwSetCursorPosCallback(win, onCursor);
  glfwSetCursorEnterCallback(win, onEnter);
  glfwSetScrollCallback(win, onScroll);
  glfwSetWindowSizeCallback(win, onSize);
  glfwSetWindowPosCallback(win, onMove);
  glfwSetWindowCloseCallback(win, onClose);
  glfwSetWindowRefreshCallback(win, onRefresh);
  if (state().initX >= 0 && state().initY >= 0) glfwSetWindowPos(win, w->x, w->y);
  if (w->visible) glfwShowWindow(win);
}

void destroyWindow(Window* w) {
  auto it = g_natives.find(w->id);
  if (it == g_natives.end()) return;
  Native& n = it->second;
  if (n.gc) XFreeGC(glfwGetX11Display(), n.gc);
  if (n.cursor) glfwDestroyCursor(n.cursor);
  glfwDestroyWindow(n.win);
  g_natives.erase(it);
  // Events already queued for it are dropped by the main loop (unknown id).
}

void setTitle(Window* w) {
  if (auto it = g_natives.find(w->id); it != g_natives.end()) glfwSetWindowTitle(it->second.win, w->title.c_str());
}

void setSize(Window* w, int width, int height) {
  if (auto it = g_natives.find(w->id); it != g_natives.end()) glfwSetWindowSize(it->second.win, width, height);
}

void setPosition(Window* w, int x, int y) {
  if (auto it = g_natives.find(w->id); it != g_natives.end()) glfwSetWindowPos(it->second.win, x, y);
}

void setVisible(Window* w, bool visible, bool iconify) {
  auto it = g_natives.find(w->id);
  if (it == g_natives.end()) return;
  if (iconify)
    glfwIconifyWindow(it->second.win);
  else if (visible)
    glfwShowWindow(it->second.win);
  else
    glfwHideWindow(it->second.win);
}

void setCursor(Window* w, int cursor) {
  auto it = g_natives.find(w->id);
  if (it == g_natives.end()) return;
  Native& n = it->second;
  if (cursor == GLUT_CURSOR_NONE) {
    glfwSetInputMode(n.win, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
    return;
  }
  glfwSetInputMode(n.win, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
  int shape = 0;
  switch (cursor) {
    case GLUT_CURSOR_TEXT: shape = GLFW_IBEAM_CURSOR; break;
    case GLUT_CURSOR_CROSSHAIR:
    case GLUT_CURSOR_FULL_CROSSHAIR: shape = GLFW_CROSSHAIR_CURSOR; break;
    case GLUT_CURSOR_LEFT_RIGHT: shape = GLFW_HRESIZE_CURSOR; break;
    case GLUT_CURSOR_UP_DOWN: shape = GLFW_VRESIZE_CURSOR; break;
    default: break;  // the others have no GLFW standard shape: the default arrow
  }
  GLFWcursor* c = shape ? glfwCreateStandardCursor(shape) : nullptr;
  glfwSetCursor(n.win, c);
  if (n.cursor) glfwDestroyCursor(n.cursor);
  n.cursor = c;
}

void warpPointer(Window* w, int x, int y) {
  auto it = g_natives.find(w->id);
  if (it == g_natives.end()) return;
  glfwSetCursorPos(it->second.win, x, y);
  it->second.cx = x;
  it->second.cy = y;
}

void present(Window* w, const std::vector<uint8_t>& rgba) {
  auto it = g_natives.find(w->id);
  if (it == g_natives.end()) return;
  Native& n = it->second;
  const int width = w->width, height = w->height;
  if (rgba.size() < size_t(width) * size_t(height) * 4) return;
  Display* dpy = glfwGetX11Display();
  // Let Xlib choose the row size and pixel size for this depth.
  XImage* probe = XCreateImage(dpy, n.visual, static_cast<unsigned>(n.depth), ZPixmap, 0, nullptr,
                               static_cast<unsigned>(width), static_cast<unsigned>(height), 32, 0);
  if (!probe) return;
  const int bpl = probe->bytes_per_line;
  const int bpp = probe->bits_per_pixel;
  n.pw = width;
  n.ph = height;
  n.bytesPerLine = bpl;
  n.pixels.assign((size_t(bpl) * size_t(height) + 3) / 4, 0);
  const Channel r = channelOf(n.visual->red_mask), g = channelOf(n.visual->green_mask), b = channelOf(n.visual->blue_mask);
  auto scale = [](uint8_t v, const Channel& c) { return ((uint32_t(v) * c.max + 127) / 255) << c.shift; };
  char* base = reinterpret_cast<char*>(n.pixels.data());
  for (int row = 0; row < height; ++row) {
    const uint8_t* src = &rgba[size_t(height - 1 - row) * size_t(width) * 4];  // GL: bottom row first
    if (bpp == 32) {
      uint32_t* dst = reinterpret_cast<uint32_t*>(base + size_t(row) * size_t(bpl));
      for (int x = 0; x < width; ++x, src += 4) dst[x] = scale(src[0], r) | scale(src[1], g) | scale(src[2], b);
    } else {
      probe->data = base;
      for (int x = 0; x < width; ++x, src += 4)
        XPutPixel(probe, x, row, scale(src[0], r) | scale(src[1], g) | scale(src[2], b));
    }
  }
  probe->data = nullptr;
  XDestroyImage(probe);
  if (bpp == 32) {
    // Written as host integers.
    const uint32_t one = 1;
    n.byteOrder = *reinterpret_cast<const uint8_t*>(&one) ? LSBFirst : MSBFirst;
  } else {
    n.byteOrder = ImageByteOrder(dpy);  // XPutPixel writes the image's (the display's) order
  }
  putImage(n);
}

void pump(double timeoutMs) {
  if (!g_active) return;
  if (timeoutMs == 0)
    glfwPollEvents();
  else if (timeoutMs < 0)
    glfwWaitEvents();
  else
    glfwWaitEventsTimeout(timeoutMs / 1000.0);
}

std::vector<Event> takeEvents() {
  std::vector<Event> out;
  out.swap(g_events);
  return out;
}

}  // namespace fglut::wsys
