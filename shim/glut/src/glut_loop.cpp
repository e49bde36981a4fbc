// The main loop of the headless back end. Time is virtual: frame k runs at
// GLUT_ELAPSED_TIME = k * FIXEDGL_GLUT_FRAME_MS, so runs are reproducible.
//
// One frame (tick) does, in freeglut's order:
//   1. window-system work: resize requests, visibility notifications, the
//      scripted input events for this frame;
//   2. timers that are due;
//   3. per window: reshape (if the size changed; always before the first
//      display), then display if a redisplay is pending;
//   4. the idle callback (glutMainLoop only; glutMainLoopEvent does 1-3 and 5);
//   5. capture: every visible top-level window's image (double-buffered: the
//      last swapped image; single-buffered: the buffer itself after glFinish,
//      since a glFlush inside libGL cannot be intercepted), with sub-windows
//      composited, written as FIXEDGL_GLUT_OUTPUT/frame_NNNN.png.
// After FIXEDGL_GLUT_FRAMES frames the process exits with status 0.
//
// Window mode (FIXEDGL_GLUT_BACKEND=window) runs the same steps per iteration
// with the real clock: step 1 also delivers what the window system queued
// (glut_window_backend_glfw.cpp), step 5 also shows single-buffered windows
// (double-buffered ones are shown at glutSwapBuffers). Between iterations the
// loop sleeps in the window system until an event, the next timer, or, when
// FIXEDGL_GLUT_FRAMES, _OUTPUT or _EVENTS is set ("paced"), the end of the
// FIXEDGL_GLUT_FRAME_MS frame; without those it runs as freeglut does (no
// frame limit, no sleep while an idle callback or a redisplay is pending).
#include <GL/gl.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "glut_internal.hpp"
#include "glut_window_backend.hpp"

namespace fglut {

namespace {

std::vector<int> windowOrder() {
  // Top-level windows by id, each followed depth-first by its sub-windows.
  std::vector<int> out;
  State& s = state();
  std::vector<int> stack;
  for (auto it = s.windows.rbegin(); it != s.windows.rend(); ++it)
    if (!it->second->parent) stack.push_back(it->first);
  while (!stack.empty()) {
    int id = stack.back();
    stack.pop_back();
    Window* w = windowById(id);
    if (!w) continue;
    out.push_back(id);
    for (auto it = w->children.rbegin(); it != w->children.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

Window* eventWindow() {
  State& s = state();
  for (auto& [id, w] : s.windows)
    if (!w->parent) return w.get();
  return nullptr;
}

// Calls a window callback with the window current and the input modifiers set.
template <typename F>
void deliver(Window* w, int modifiers, F&& f) {
  State& s = state();
  setCurrentWindow(w);
  s.modifiers = modifiers;
  f();
  s.modifiers = -1;
}

void applyWindowWork() {
  State& s = state();
  for (int id : windowOrder()) {
    Window* w = windowById(id);
    if (!w) continue;
    if (w->requestW > 0) {
      if (w->requestW != w->width || w->requestH != w->height) {
        resizeBuffers(w, w->requestW, w->requestH);
        w->needReshape = true;
      }
      w->requestW = w->requestH = -1;
    }
    if (!w->notifiedVisible) {
      w->notifiedVisible = true;
      if (w->cb.windowStatus) deliver(w, -1, [&] { w->cb.windowStatus(w->visible ? GLUT_FULLY_RETAINED : GLUT_HIDDEN); });
      w = windowById(id);
      if (w && w->cb.visibility) deliver(w, -1, [&] { w->cb.visibility(w->visible ? GLUT_VISIBLE : GLUT_NOT_VISIBLE); });
    }
  }
  (void)s;
}

void closeWindowByScript(Window* w) {  // also the window manager's close in window mode
  State& s = state();
  if (w->cb.wmClose) deliver(w, -1, [&] { w->cb.wmClose(); });
  if (s.actionOnWindowClose == GLUT_ACTION_EXIT) finishRun();
  if (Window* again = windowById(w->id)) destroyWindow(again);
  if (s.actionOnWindowClose == GLUT_ACTION_GLUTMAINLOOP_RETURNS) s.leaveMainLoop = true;
}

bool selectMenu(Window* w, const ScriptEvent& e) {
  State& s = state();
  int b = e.code == GLUT_LEFT_BUTTON ? 0 : e.code == GLUT_MIDDLE_BUTTON ? 1 : e.code == GLUT_RIGHT_BUTTON ? 2 : -1;
  if (b < 0 || !w->menuForButton[b]) return false;
  auto it = s.menus.find(w->menuForButton[b]);
  if (it == s.menus.end()) return false;
  Menu* m = it->second.get();
  const MenuEntry* chosen = nullptr;
  for (size_t k = 0; k < e.path.size(); ++k) {
    int idx = e.path[k];
    if (idx < 1 || idx > int(m->entries.size())) return false;
    const MenuEntry& entry = m->entries[size_t(idx - 1)];
    if (entry.isSubMenu) {
      auto sub = s.menus.find(entry.value);
      if (sub == s.menus.end() || k + 1 == e.path.size()) return false;
      m = sub->second.get();
    } else {
      if (k + 1 != e.path.size()) return false;
      chosen = &entry;
    }
  }
  if (!chosen) return false;
  const int value = chosen->value;
  const int x = s.pointerX, y = s.pointerY;
  setCurrentWindow(w);
  if (s.menuState) s.menuState(GLUT_MENU_IN_USE);
  if (s.menuStatus) s.menuStatus(GLUT_MENU_IN_USE, x, y);
  Menu* prevMenu = s.currentMenu;
  s.currentMenu = m;
  if (m->select) m->select(value);
  if (s.menus.count(m->id) && s.currentMenu == m) s.currentMenu = prevMenu;
  if (s.menuStatus) s.menuStatus(GLUT_MENU_NOT_IN_USE, x, y);
  if (s.menuState) s.menuState(GLUT_MENU_NOT_IN_USE);
  return true;
}

// One input event to window w, at the pointer position already in state().
void deliverInput(Window* w, const ScriptEvent& e) {
  State& s = state();
  const int x = s.pointerX, y = s.pointerY;
  const int mods = e.modifiers;
  auto& cb = w->cb;
  switch (e.kind) {
    case ScriptEvent::Key:
      if (cb.keyboard) deliver(w, mods, [&] { cb.keyboard(static_cast<unsigned char>(e.code), x, y); });
      break;
    case ScriptEvent::KeyUp:
      if (cb.keyboardUp) deliver(w, mods, [&] { cb.keyboardUp(static_cast<unsigned char>(e.code), x, y); });
      break;
    case ScriptEvent::Special:
      if (cb.special) deliver(w, mods, [&] { cb.special(e.code, x, y); });
      break;
    case ScriptEvent::SpecialUp:
      if (cb.specialUp) deliver(w, mods, [&] { cb.specialUp(e.code, x, y); });
      break;
    case ScriptEvent::Mouse: {
      const int bit = 1 << (e.code & 15);
      if (e.state == GLUT_DOWN)
        w->buttonsDown |= bit;
      else
        w->buttonsDown &= ~bit;
      // A button with a menu attached opens the menu instead (never shown headless).
      int b = e.code == GLUT_LEFT_BUTTON ? 0 : e.code == GLUT_MIDDLE_BUTTON ? 1 : e.code == GLUT_RIGHT_BUTTON ? 2 : -1;
      if (b >= 0 && w->menuForButton[b]) break;
      if (cb.mouse) deliver(w, mods, [&] { cb.mouse(e.code, e.state, x, y); });
      break;
    }
    case ScriptEvent::Wheel:
      if (cb.mouseWheel) {
        deliver(w, mods, [&] { cb.mouseWheel(e.wheel, e.code, x, y); });
      } else if (cb.mouse) {
        const int button = 3 + 2 * e.wheel + (e.code > 0 ? 0 : 1);  // X11's buttons 4/5 (6/7), as freeglut
        deliver(w, mods, [&] { cb.mouse(button, GLUT_DOWN, x, y); });
        if (Window* again = windowById(w->id); again && again->cb.mouse)
          deliver(again, mods, [&] { again->cb.mouse(button, GLUT_UP, x, y); });
      }
      break;
    case ScriptEvent::Motion:
      if (w->buttonsDown) {
        if (cb.motion) deliver(w, -1, [&] { cb.motion(x, y); });
      } else if (cb.passiveMotion) {
        deliver(w, -1, [&] { cb.passiveMotion(x, y); });
      }
      break;
    case ScriptEvent::Passive:
      if (cb.passiveMotion) deliver(w, -1, [&] { cb.passiveMotion(x, y); });
      break;
    case ScriptEvent::Reshape:
      if (e.code != w->width || e.state != w->height) {
        resizeBuffers(w, e.code, e.state);
        w->needReshape = true;
      }
      w->fullscreen = false;
      if (wsys::active()) wsys::setSize(w, e.code, e.state);  // the real window follows
      break;
    case ScriptEvent::Entry:
      if (cb.entry) deliver(w, -1, [&] { cb.entry(e.code); });
      break;
    case ScriptEvent::Menu:
      if (!selectMenu(w, e))
        warning("event script line %d: no menu entry for that button and path in window %d", e.line, w->id);
      break;
    case ScriptEvent::Close:
      closeWindowByScript(w);
      break;
  }
}

void deliverScriptEvent(const ScriptEvent& e) {
  State& s = state();
  Window* w = eventWindow();
  if (!w) return;
  if (e.x >= 0) s.pointerX = e.x;
  if (e.y >= 0) s.pointerY = e.y;
  deliverInput(w, e);
}

void fireTimers() {
  State& s = state();
  std::vector<Timer> due;
  auto it = std::stable_partition(s.timers.begin(), s.timers.end(), [&](const Timer& t) { return t.due > s.nowMs; });
  due.assign(it, s.timers.end());
  s.timers.erase(it, s.timers.end());
  std::sort(due.begin(), due.end(), [](const Timer& a, const Timer& b) { return a.due != b.due ? a.due < b.due : a.seq < b.seq; });
  for (const Timer& t : due) t.cb(t.value);
}

void displayWindows() {
  State& s = state();
  for (int id : windowOrder()) {
    Window* w = windowById(id);
    if (!w) continue;
    if (w->needReshape) {
      w->needReshape = false;
      w->needRedisplay = true;
      Window* prev = s.current;
      setCurrentWindow(w);
      if (w->cb.reshape)
        w->cb.reshape(w->width, w->height);
      else
        glViewport(0, 0, w->width, w->height);
      if (prev && windowById(prev->id) == prev) setCurrentWindow(prev);
    }
    w = windowById(id);
    if (!w || !w->needRedisplay || !w->visible) continue;
    w->needRedisplay = false;
    if (!w->cb.display) error("No display callback registered for window %d", w->id);
    Window* prev = s.current;
    setCurrentWindow(w);
    w->displayDepth++;
    w->swapsInDisplay = 0;
    w->cb.display();
    if (Window* again = windowById(id)) again->displayDepth--;
    if (prev && windowById(prev->id) == prev) setCurrentWindow(prev);
  }
}

// The image a window shows, GL row order, with its sub-windows composited.
void composeImage(Window* w, std::vector<uint8_t>& out) {
  if (w->mode & GLUT_DOUBLE) {
    out = w->hasFront ? w->front : std::vector<uint8_t>(w->color.size(), 0);
  } else {
    bindWindow(w);
    glFinish();
    out = w->color;
  }
  for (int id : w->children) {
    Window* c = windowById(id);
    if (!c || !c->visible) continue;
    std::vector<uint8_t> sub;
    composeImage(c, sub);
    for (int r = 0; r < c->height; ++r) {
      const int py = w->height - c->y - c->height + r;  // parent row, GL order
      if (py < 0 || py >= w->height) continue;
      for (int col = 0; col < c->width; ++col) {
        const int px = c->x + col;
        if (px < 0 || px >= w->width) continue;
        std::memcpy(&out[(size_t(py) * size_t(w->width) + size_t(px)) * 4], &sub[(size_t(r) * size_t(c->width) + size_t(col)) * 4], 4);
      }
    }
  }
}

bool hasSingleBuffered(Window* w) {
  if (!(w->mode & GLUT_DOUBLE)) return true;
  for (int id : w->children)
    if (Window* c = windowById(id); c && c->visible && hasSingleBuffered(c)) return true;
  return false;
}

void captureFrame() {
  State& s = state();
  const HeadlessConfig& cfg = s.headless;
  Window* prevBound = s.current;
  for (auto& [id, wp] : s.windows) {
    Window* w = wp.get();
    if (w->parent || !w->visible) continue;
    std::vector<uint8_t> img;
    composeImage(w, img);
    // Single-buffered drawing is shown here, at the end of the frame that drew it
    // (a glFlush inside libGL cannot be seen); double-buffered at glutSwapBuffers.
    if (wsys::active() && hasSingleBuffered(w)) wsys::present(w, img);
    if (cfg.output.empty()) continue;
    // Flip to top-down for the PNG.
    std::vector<uint8_t> top(img.size());
    const size_t row = size_t(w->width) * 4;
    for (int r = 0; r < w->height; ++r)
      std::memcpy(&top[size_t(r) * row], &img[size_t(w->height - 1 - r) * row], row);
    char name[64];
    if (id == 1)
      std::snprintf(name, sizeof name, "frame_%04d.png", s.frame);
    else
      std::snprintf(name, sizeof name, "frame_%04d_w%d.png", s.frame, id);
    std::string path = cfg.output + "/" + name, err;
    if (!writePng(path, w->width, w->height, top.data(), cfg.rgba, &err)) {
      std::fprintf(stderr, "fixedgl glut: cannot write %s: %s\n", path.c_str(), err.c_str());
      std::exit(3);
    }
  }
  if (prevBound && windowById(prevBound->id) == prevBound) bindWindow(prevBound);
}

bool frameLimited() {
  const HeadlessConfig& c = state().headless;
  return !c.window || c.framesSet;
}

// Window mode with a frame budget, an output folder or a script: frames are
// FIXEDGL_GLUT_FRAME_MS of real time each, so runs end and scripts line up.
bool paced() {
  const HeadlessConfig& c = state().headless;
  return c.window && (c.framesSet || !c.output.empty() || !c.events.empty());
}

void endFrame() {
  State& s = state();
  captureFrame();
  if (frameLimited() && s.frame + 1 >= s.headless.frames) finishRun();
  if (s.frame < INT_MAX - 1) s.frame++;  // window mode without a budget may run for ever
  s.nowMs = s.headless.window ? wsys::elapsedMs() : static_cast<long long>(s.frame) * s.headless.frameMs;
}

// ------------------------------------------------------------ window mode input
long long g_frameStart = 0;  // real ms at the start of the current frame (window mode)
int g_grabWindow = 0;        // the window a held button was pressed in (X11's implicit grab)

void absoluteOrigin(Window* w, int* x, int* y) {
  *x = *y = 0;
  for (Window* p = w; p && p->parent; p = p->parent) {
    *x += p->x;
    *y += p->y;
  }
}

// The deepest visible sub-window of top under (x, y); x, y become its coordinates.
Window* windowAt(Window* top, int* x, int* y) {
  Window* w = top;
  for (;;) {
    Window* hit = nullptr;
    for (auto it = w->children.rbegin(); it != w->children.rend() && !hit; ++it) {
      Window* c = windowById(*it);
      if (c && c->visible && *x >= c->x && *x < c->x + c->width && *y >= c->y && *y < c->y + c->height) hit = c;
    }
    if (!hit) return w;
    *x -= hit->x;
    *y -= hit->y;
    w = hit;
  }
}

void routeInput(Window* top, const ScriptEvent& in) {
  State& s = state();
  if (in.kind == ScriptEvent::Close || in.kind == ScriptEvent::Entry) {
    deliverInput(top, in);
    return;
  }
  int x = in.x, y = in.y;
  Window* target = nullptr;
  Window* grab = g_grabWindow ? windowById(g_grabWindow) : nullptr;
  const bool pointerEvent = in.kind == ScriptEvent::Mouse || in.kind == ScriptEvent::Motion;
  if (pointerEvent && grab && grab->buttonsDown) {
    int ox = 0, oy = 0;
    absoluteOrigin(grab, &ox, &oy);
    x -= ox;
    y -= oy;
    target = grab;
  } else {
    target = windowAt(top, &x, &y);
  }
  s.pointerX = x;
  s.pointerY = y;
  ScriptEvent e = in;
  e.x = e.y = -1;
  const int id = target->id;
  deliverInput(target, e);
  if (in.kind == ScriptEvent::Mouse) {
    Window* again = windowById(id);
    g_grabWindow = again && again->buttonsDown ? id : 0;
  }
}

void deliverWindowSystemEvents() {
  for (const wsys::Event& ev : wsys::takeEvents()) {
    Window* top = windowById(ev.window);
    if (!top || top->parent) continue;  // destroyed meanwhile
    switch (ev.kind) {
      case wsys::Event::Resize:
        if (ev.a != top->width || ev.b != top->height) {
          resizeBuffers(top, ev.a, ev.b);
          top->needReshape = true;
        }
        break;
      case wsys::Event::Move:
        top->x = ev.a;
        top->y = ev.b;
        if (top->cb.position) deliver(top, -1, [&] { top->cb.position(ev.a, ev.b); });
        break;
      case wsys::Event::Input:
        routeInput(top, ev.input);
        break;
    }
  }
}

bool workPending() {
  State& s = state();
  for (auto& [id, w] : s.windows)
    if (w->needReshape || w->requestW > 0 || !w->notifiedVisible || (w->needRedisplay && w->visible)) return true;
  return false;
}

// Sleeps in the window system until the next iteration is due: paced, the end
// of the frame (events arriving meanwhile wait for the next one); otherwise, if
// the loop may block (no idle callback, nothing to redraw), until an event or
// the next timer.
void waitForNextFrame(bool mayBlock) {
  State& s = state();
  if (paced()) {
    const long long end = g_frameStart + s.headless.frameMs;
    for (long long now = wsys::elapsedMs(); now < end; now = wsys::elapsedMs()) wsys::pump(double(end - now));
    return;
  }
  if (!mayBlock || workPending()) return;
  if (s.timers.empty()) {
    wsys::pump(-1);
    return;
  }
  long long next = s.timers.front().due;
  for (const Timer& t : s.timers) next = std::min(next, t.due);
  if (const long long now = wsys::elapsedMs(); next > now) wsys::pump(double(next - now));
}

// glutMainLoopEvent's work: window work and events, timers, reshape/display.
void processEvents() {
  State& s = state();
  if (s.headless.window) {
    g_frameStart = wsys::elapsedMs();
    wsys::pump(0);
    s.nowMs = g_frameStart;
  } else {
    s.nowMs = static_cast<long long>(s.frame) * s.headless.frameMs;
  }
  applyWindowWork();
  if (s.headless.window) deliverWindowSystemEvents();
  auto& evs = s.headless.events;
  while (s.nextEvent < evs.size() && evs[s.nextEvent].frame <= s.frame) {
    const ScriptEvent e = evs[s.nextEvent++];
    if (e.frame == s.frame) deliverScriptEvent(e);
  }
  if (s.headless.window) s.nowMs = wsys::elapsedMs();
  fireTimers();
  displayWindows();
}

// A display callback that never returns keeps the window alive: the window
// system is still read, but only a close is acted on (nothing else can be
// delivered without re-entering the program's callback).
void serviceWindowsInsideDisplay() {
  waitForNextFrame(false);
  g_frameStart = wsys::elapsedMs();
  wsys::pump(0);
  for (const wsys::Event& ev : wsys::takeEvents())
    if (ev.kind == wsys::Event::Input && ev.input.kind == ScriptEvent::Close)
      if (Window* top = windowById(ev.window)) {
        deliverInput(top, ev.input);
        return;
      }
}

}  // namespace

void runFrame(bool withIdle) {
  State& s = state();
  processEvents();
  // As in freeglut, the idle callback belongs to glutMainLoop (not to
  // glutMainLoopEvent) and still runs in the iteration that left the loop.
  if (withIdle && s.idle && !s.windows.empty()) s.idle();
  endFrame();
  // glutMainLoopEvent never blocks (as freeglut's); glutMainLoop does when idle.
  if (s.headless.window && !s.leaveMainLoop && !s.windows.empty()) waitForNextFrame(withIdle && !s.idle);
}

void present(Window* w) {
  State& s = state();
  bindWindow(w);
  glFinish();
  // A display callback that loops on its own (draw, swap, draw, swap, ...)
  // never returns to the main loop: each further swap ends a frame.
  if (w->displayDepth > 0 && ++w->swapsInDisplay > 1 && !w->parent) {
    endFrame();
    if (s.headless.window) serviceWindowsInsideDisplay();
  }
  if (w->mode & GLUT_DOUBLE) {
    w->front = w->color;
    w->hasFront = true;
    if (wsys::active()) {
      Window* top = w;
      while (top->parent) top = top->parent;
      if (top->visible) {
        std::vector<uint8_t> img;
        composeImage(top, img);
        wsys::present(top, img);
        bindWindow(w);
      }
    }
  }
}

long long elapsedMs() { return state().headless.window ? wsys::elapsedMs() : state().nowMs; }

void finishRun() {
  std::fflush(stdout);
  std::exit(0);
}

}  // namespace fglut

using namespace fglut;

extern "C" {

void glutMainLoop(void) {
  requireInit("glutMainLoop");
  State& s = state();
  if (s.windows.empty()) error(" ERROR:  glutMainLoop called with no windows created.");
  for (auto& [id, w] : s.windows)
    if (!w->cb.display) error(" ERROR:  No display callback registered for window %d", id);
  s.inMainLoop = true;
  s.leaveMainLoop = false;
  while (!s.leaveMainLoop && !s.windows.empty()) runFrame(true);
  s.inMainLoop = false;
  s.leaveMainLoop = false;
  const int action = s.actionOnWindowClose;
  glutExit();
  if (action == GLUT_ACTION_EXIT) std::exit(0);
}

void glutMainLoopEvent(void) {
  requireInit("glutMainLoopEvent");
  runFrame(false);
}

void glutLeaveMainLoop(void) {
  requireInit("glutLeaveMainLoop");
  state().leaveMainLoop = true;
}

}  // extern "C"
