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
#include <GL/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "glut_internal.hpp"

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

void closeWindowByScript(Window* w) {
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

void deliverScriptEvent(const ScriptEvent& e) {
  State& s = state();
  Window* w = eventWindow();
  if (!w) return;
  if (e.x >= 0) s.pointerX = e.x;
  if (e.y >= 0) s.pointerY = e.y;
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
        deliver(w, mods, [&] { cb.mouseWheel(0, e.code, x, y); });
      } else if (cb.mouse) {
        const int button = e.code > 0 ? 3 : 4;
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

void captureFrame() {
  State& s = state();
  const HeadlessConfig& cfg = s.headless;
  Window* prevBound = s.current;
  for (auto& [id, wp] : s.windows) {
    Window* w = wp.get();
    if (w->parent || !w->visible) continue;
    std::vector<uint8_t> img;
    composeImage(w, img);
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

void endFrame() {
  State& s = state();
  captureFrame();
  if (s.frame + 1 >= s.headless.frames) finishRun();
  s.frame++;
  s.nowMs = static_cast<long long>(s.frame) * s.headless.frameMs;
}

// glutMainLoopEvent's work: window work and events, timers, reshape/display.
void processEvents() {
  State& s = state();
  s.nowMs = static_cast<long long>(s.frame) * s.headless.frameMs;
  applyWindowWork();
  auto& evs = s.headless.events;
  while (s.nextEvent < evs.size() && evs[s.nextEvent].frame <= s.frame) {
    const ScriptEvent e = evs[s.nextEvent++];
    if (e.frame == s.frame) deliverScriptEvent(e);
  }
  fireTimers();
  displayWindows();
}

}  // namespace

void runFrame(bool withIdle) {
  State& s = state();
  processEvents();
  // As in freeglut, the idle callback belongs to glutMainLoop (not to
  // glutMainLoopEvent) and still runs in the iteration that left the loop.
  if (withIdle && s.idle && !s.windows.empty()) s.idle();
  endFrame();
}

void present(Window* w) {
  State& s = state();
  bindWindow(w);
  glFinish();
  // A display callback that loops on its own (draw, swap, draw, swap, ...)
  // never returns to the main loop: each further swap ends a frame.
  if (w->displayDepth > 0 && ++w->swapsInDisplay > 1 && !w->parent) endFrame();
  if (w->mode & GLUT_DOUBLE) {
    w->front = w->color;
    w->hasFront = true;
  }
  (void)s;
}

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
