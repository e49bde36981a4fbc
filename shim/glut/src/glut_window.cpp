// Windows: each GLUT window is an OSMesa context rendering into a buffer the
// GLUT owns (the headless "window"). Sub-windows have their own buffer and are
// composited into their parent when a frame is captured. In window mode each
// top-level window also has a real window (glut_window_backend.hpp) that the
// calls below keep in step: title, size, position, visibility, cursor.
#include <GL/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "glut_internal.hpp"
#include "glut_window_backend.hpp"

namespace fglut {

Window* windowById(int id) {
  auto& ws = state().windows;
  auto it = ws.find(id);
  return it == ws.end() ? nullptr : it->second.get();
}

void bindWindow(Window* w) {
  State& s = state();
  if (!w) return;
  if (s.bound == w && OSMesaGetCurrentContext() == w->ctx) return;
  if (!OSMesaMakeCurrent(w->ctx, w->color.data(), GL_UNSIGNED_BYTE, w->width, w->height))
    error("OSMesaMakeCurrent failed for window %d (%dx%d)", w->id, w->width, w->height);
  s.bound = w;
}

void setCurrentWindow(Window* w) {
  state().current = w;
  bindWindow(w);
}

void resizeBuffers(Window* w, int width, int height) {
  State& s = state();
  if (width < 1) width = 1;
  if (height < 1) height = 1;
  w->width = width;
  w->height = height;
  w->color.assign(size_t(width) * size_t(height) * 4, 0);
  w->front.assign(w->color.size(), 0);
  w->hasFront = false;
  if (s.bound && (s.bound == w || s.bound->ctx == w->ctx)) s.bound = nullptr;
  if (s.current) bindWindow(s.current);
}

namespace {

Window* createWindow(const char* title, Window* parent, int x, int y, int width, int height) {
  State& s = state();
  unsigned mode = s.initMode;
  if (mode & GLUT_INDEX) error("Visual with necessary capabilities not found (colour index mode is not supported)");
  auto w = std::make_unique<Window>();
  w->id = s.nextWindowId++;
  w->parent = parent;
  w->title = title ? title : "";
  w->iconTitle = w->title;
  w->mode = mode;
  w->x = x;
  w->y = y;
  if (s.renderingContext == GLUT_USE_CURRENT_CONTEXT && s.current) {
    w->ctx = s.current->ctx;
    w->ownsContext = false;
  } else {
    const int depth = (mode & GLUT_DEPTH) ? 24 : 0;
    const int stencil = (mode & GLUT_STENCIL) ? 8 : 0;
    const int accum = (mode & GLUT_ACCUM) ? 16 : 0;
    w->ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, nullptr);
    if (!w->ctx) error("Unable to create an OSMesa context for window %d", w->id);
  }
  Window* raw = w.get();
  s.windows[raw->id] = std::move(w);
  if (parent) parent->children.push_back(raw->id);
  resizeBuffers(raw, width, height);
  if (!parent && wsys::active()) wsys::createWindow(raw);
  setCurrentWindow(raw);
  return raw;
}

}  // namespace

void destroyWindow(Window* w) {
  State& s = state();
  // Children first.
  std::vector<int> kids = w->children;
  for (int id : kids)
    if (Window* c = windowById(id)) destroyWindow(c);
  if (w->cb.close) {
    Window* prev = s.current;
    setCurrentWindow(w);
    w->cb.close();
    s.current = prev == w ? nullptr : prev;
  }
  if (w->parent) {
    auto& pc = w->parent->children;
    for (size_t i = 0; i < pc.size(); ++i)
      if (pc[i] == w->id) {
        pc.erase(pc.begin() + long(i));
        break;
      }
  }
  bool contextShared = false;
  for (auto& [id, other] : s.windows)
    if (other.get() != w && other->ctx == w->ctx) contextShared = true;
  if (s.bound == w) s.bound = nullptr;
  if (!contextShared && w->ctx) {
    if (OSMesaGetCurrentContext() == w->ctx) s.bound = nullptr;
    OSMesaDestroyContext(w->ctx);
  }
  if (s.current == w) s.current = nullptr;
  if (!w->parent && wsys::active()) wsys::destroyWindow(w);
  s.windows.erase(w->id);
  if (s.current) bindWindow(s.current);
}

}  // namespace fglut

using namespace fglut;

extern "C" {

int glutCreateWindow(const char* title) {
  requireInit("glutCreateWindow");
  State& s = state();
  int w = s.initW, h = s.initH;
  if (s.headless.sizeW > 0) {
    w = s.headless.sizeW;
    h = s.headless.sizeH;
  }
  Window* win = createWindow(title, nullptr, s.initX >= 0 ? s.initX : 0, s.initY >= 0 ? s.initY : 0, w, h);
  return win->id;
}

int __glutCreateWindowWithExit(const char* title, void (*)(int)) { return glutCreateWindow(title); }

int glutCreateSubWindow(int parentId, int x, int y, int width, int height) {
  requireInit("glutCreateSubWindow");
  Window* parent = windowById(parentId);
  if (!parent) error("glutCreateSubWindow(): parent window %d not found", parentId);
  if (x < 0) {
    x = parent->width + x;
    if (width >= 0) x -= width;
  }
  if (y < 0) {
    y = parent->height + y;
    if (height >= 0) y -= height;
  }
  if (width < 0) width = parent->width - x + width;
  if (height < 0) height = parent->height - y + height;
  Window* win = createWindow("", parent, x, y, width < 1 ? 1 : width, height < 1 ? 1 : height);
  return win->id;
}

void glutDestroyWindow(int id) {
  requireInit("glutDestroyWindow");
  Window* w = windowById(id);
  if (!w) {
    warning("glutDestroyWindow(): window ID %d not found!", id);
    return;
  }
  destroyWindow(w);
}

void glutSetWindow(int id) {
  requireInit("glutSetWindow");
  Window* w = windowById(id);
  if (!w) {
    warning("glutSetWindow(): window ID %d not found!", id);
    return;
  }
  setCurrentWindow(w);
}

int glutGetWindow(void) {
  requireInit("glutGetWindow");
  return state().current ? state().current->id : 0;
}

void glutSetWindowTitle(const char* title) {
  Window* w = requireWindow("glutSetWindowTitle");
  if (!w->parent) {
    w->title = title ? title : "";
    if (wsys::active()) wsys::setTitle(w);
  }
}

void glutSetIconTitle(const char* title) {
  Window* w = requireWindow("glutSetIconTitle");
  if (!w->parent) w->iconTitle = title ? title : "";
}

void glutReshapeWindow(int width, int height) {
  Window* w = requireWindow("glutReshapeWindow");
  if (width < 1) width = 1;
  if (height < 1) height = 1;
  w->requestW = width;
  w->requestH = height;
  w->fullscreen = false;
  if (!w->parent && wsys::active()) wsys::setSize(w, width, height);
}

void glutPositionWindow(int x, int y) {
  Window* w = requireWindow("glutPositionWindow");
  if (!state().allowNegativePosition && !w->parent) {
    if (x < 0) x = 0;
    if (y < 0) y = 0;
  }
  w->x = x;
  w->y = y;
  w->fullscreen = false;
  if (!w->parent && wsys::active()) wsys::setPosition(w, x, y);
}

void glutShowWindow(void) {
  Window* w = requireWindow("glutShowWindow");
  if (!w->visible) {
    w->visible = true;
    w->notifiedVisible = false;
    w->needRedisplay = true;
  }
  if (!w->parent && wsys::active()) wsys::setVisible(w, true, false);
}

static void hideWindow(Window* w, bool iconify) {
  if (w->visible) {
    w->visible = false;
    w->notifiedVisible = false;
  }
  if (!w->parent && wsys::active()) wsys::setVisible(w, false, iconify);
}

void glutHideWindow(void) { hideWindow(requireWindow("glutHideWindow"), false); }

void glutIconifyWindow(void) { hideWindow(requireWindow("glutIconifyWindow"), true); }
void glutPushWindow(void) { requireWindow("glutPushWindow"); }
void glutPopWindow(void) { requireWindow("glutPopWindow"); }

void glutFullScreen(void) {
  Window* w = requireWindow("glutFullScreen");
  if (w->parent) {
    warning("glutFullScreen called on a subwindow, ignoring...");
    return;
  }
  if (w->fullscreen) return;
  State& s = state();
  w->savedX = w->x;
  w->savedY = w->y;
  w->savedW = w->width;
  w->savedH = w->height;
  // Headless: full screen is a resize to the screen (or to FIXEDGL_GLUT_SIZE when given).
  w->requestW = s.headless.sizeW > 0 ? s.headless.sizeW : s.headless.screenW;
  w->requestH = s.headless.sizeW > 0 ? s.headless.sizeH : s.headless.screenH;
  w->x = w->y = 0;
  w->fullscreen = true;
  if (wsys::active()) {
    // No window-manager full-screen state: the window is moved to 0,0 and sized to the screen.
    wsys::setPosition(w, 0, 0);
    wsys::setSize(w, w->requestW, w->requestH);
  }
}

void glutLeaveFullScreen(void) {
  Window* w = requireWindow("glutLeaveFullScreen");
  if (!w->fullscreen) return;
  w->x = w->savedX;
  w->y = w->savedY;
  w->requestW = w->savedW;
  w->requestH = w->savedH;
  w->fullscreen = false;
  if (wsys::active()) {
    wsys::setPosition(w, w->x, w->y);
    wsys::setSize(w, w->requestW, w->requestH);
  }
}

void glutFullScreenToggle(void) {
  Window* w = requireWindow("glutFullScreenToggle");
  if (w->fullscreen)
    glutLeaveFullScreen();
  else
    glutFullScreen();
}

void glutPostRedisplay(void) { requireWindow("glutPostRedisplay")->needRedisplay = true; }

void glutPostWindowRedisplay(int id) {
  requireInit("glutPostWindowRedisplay");
  Window* w = windowById(id);
  if (!w) error("Window %d not found in glutPostWindowRedisplay", id);
  w->needRedisplay = true;
}

void glutSwapBuffers(void) {
  Window* w = requireWindow("glutSwapBuffers");
  present(w);
}

void glutWarpPointer(int x, int y) {
  Window* w = requireWindow("glutWarpPointer");
  state().pointerX = x;
  state().pointerY = y;
  if (wsys::active()) {
    for (; w->parent; w = w->parent) {
      x += w->x;
      y += w->y;
    }
    wsys::warpPointer(w, x, y);
  }
}

void glutSetCursor(int cursor) {
  Window* w = requireWindow("glutSetCursor");
  w->cursor = cursor;
  if (wsys::active()) {
    while (w->parent) w = w->parent;
    wsys::setCursor(w, cursor);
  }
}

void* glutGetWindowData(void) { return requireWindow("glutGetWindowData")->userData; }
void glutSetWindowData(void* data) { requireWindow("glutSetWindowData")->userData = data; }

// Overlays: freeglut supports none; these are accepted and do nothing.
void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay(void) {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}

// Colour index: not supported (no index visuals), as with freeglut on a TrueColor display.
void glutSetColor(int, GLfloat, GLfloat, GLfloat) { warning("glutSetColor: colour index mode is not supported"); }
GLfloat glutGetColor(int, int) { return -1.0f; }
void glutCopyColormap(int) {}

// Video resizing: not available.
int glutVideoResizeGet(GLenum) { return 0; }
void glutSetupVideoResizing(void) {}
void glutStopVideoResizing(void) {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}

// Game mode: a full-screen top-level window.
void glutGameModeString(const char* str) { state().gameModeString = str ? str : ""; }

int glutEnterGameMode(void) {
  requireInit("glutEnterGameMode");
  State& s = state();
  int w = s.headless.screenW, h = s.headless.screenH;
  int gw = 0, gh = 0;
  if (std::sscanf(s.gameModeString.c_str(), "%dx%d", &gw, &gh) == 2 && gw > 0 && gh > 0) {
    w = gw;
    h = gh;
  }
  if (s.headless.sizeW > 0) {
    w = s.headless.sizeW;
    h = s.headless.sizeH;
  }
  Window* win = createWindow("FREEGLUT", nullptr, 0, 0, w, h);
  win->fullscreen = true;
  return win->id;
}

void glutLeaveGameMode(void) {}

int glutGameModeGet(GLenum what) {
  State& s = state();
  switch (what) {
    case GLUT_GAME_MODE_ACTIVE: return 0;
    case GLUT_GAME_MODE_POSSIBLE: return 1;
    case GLUT_GAME_MODE_WIDTH: return s.headless.screenW;
    case GLUT_GAME_MODE_HEIGHT: return s.headless.screenH;
    case GLUT_GAME_MODE_PIXEL_DEPTH: return 32;
    case GLUT_GAME_MODE_REFRESH_RATE: return 60;
    case GLUT_GAME_MODE_DISPLAY_CHANGED: return 0;
    default: return -1;
  }
}

// Vertex attribute locations for the shapes in core profiles: fixedgl's GLUT
// always draws with the fixed-function entry points, so these are recorded only.
void glutSetVertexAttribCoord3(GLint) {}
void glutSetVertexAttribNormal(GLint) {}
void glutSetVertexAttribTexCoord2(GLint) {}

}  // extern "C"

// freeglut's joystick tuning entry points (exported by libglut, declared in no
// public header). There is no joystick: every query answers "none".
extern "C" {
int glutJoystickNotWorking(int) { return 1; }
int glutJoystickGetNumAxes(int) { return 0; }
int glutJoystickGetNumButtons(int) { return 0; }
float glutJoystickGetDeadBand(int, int) { return 0.0f; }
void glutJoystickSetDeadBand(int, int, float) {}
float glutJoystickGetSaturation(int, int) { return 0.0f; }
void glutJoystickSetSaturation(int, int, float) {}
void glutJoystickSetMinRange(int, float*) {}
void glutJoystickSetMaxRange(int, float*) {}
void glutJoystickSetCenter(int, float*) {}
void glutJoystickGetMinRange(int, float*) {}
void glutJoystickGetMaxRange(int, float*) {}
void glutJoystickGetCenter(int, float*) {}
}
