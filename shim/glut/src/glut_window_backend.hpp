// The window back end (FIXEDGL_GLUT_BACKEND=window): one real X11 window per
// GLUT top-level window, opened through GLFW with no client API, so GLFW never
// loads a GL of its own (the process's libGL.so.1 is fixedgl's, or the Mesa
// stub). Frames are presented with XPutImage from the RGBA buffer the GLUT
// already owns, which is why both builds of the GLUT (over fixedgl and over
// Mesa) share this code unchanged.
//
// GLFW's callbacks only queue events; the main loop delivers them to the GLUT
// callbacks after the GLFW call returned, so a program may exit() or destroy
// windows from any GLUT callback without re-entering GLFW.
#pragma once

#include <vector>

#include "glut_internal.hpp"

namespace fglut::wsys {

// One event of the window system, already in GLUT terms.
struct Event {
  int window = 0;  // GLUT window id (top-level)
  enum Kind { Input, Resize, Move } kind = Input;
  ScriptEvent input;  // Input: kind, code, state, modifiers, x/y in window coordinates (y down)
  int a = 0, b = 0;   // Resize: width, height; Move: x, y
};

// Opens the X display through GLFW; on failure prints one line and exits with 2.
void init();
bool active();

// Top-level windows only (sub-windows are composited into their parent).
void createWindow(Window* w);
void destroyWindow(Window* w);
void setTitle(Window* w);
void setSize(Window* w, int width, int height);
void setPosition(Window* w, int x, int y);
void setVisible(Window* w, bool visible, bool iconify);
void setCursor(Window* w, int cursor);
void warpPointer(Window* w, int x, int y);

// Shows a top-level window's image (GL row order, RGBA8, w->width x w->height).
void present(Window* w, const std::vector<uint8_t>& rgba);

// Collects pending events; waits up to timeoutMs for the first one (0: no wait,
// negative: until one arrives).
void pump(double timeoutMs);
std::vector<Event> takeEvents();

// Milliseconds since init(), from a monotonic clock.
long long elapsedMs();

}  // namespace fglut::wsys
