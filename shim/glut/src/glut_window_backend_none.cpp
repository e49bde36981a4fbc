// The window back end when the GLUT was built without GLFW/X11: window mode is
// refused at glutInit with one line and exit status 2, like any bad setting.
#include "glut_window_backend.hpp"

namespace fglut::wsys {

void init() { configError("FIXEDGL_GLUT_BACKEND=window: this libglut was built without GLFW/X11 (no window back end)"); }
bool active() { return false; }
void createWindow(Window*) {}
void destroyWindow(Window*) {}
void setTitle(Window*) {}
void setSize(Window*, int, int) {}
void setPosition(Window*, int, int) {}
void setVisible(Window*, bool, bool) {}
void setCursor(Window*, int) {}
void warpPointer(Window*, int, int) {}
void present(Window*, const std::vector<uint8_t>&) {}
void pump(double) {}
std::vector<Event> takeEvents() { return {}; }
long long elapsedMs() { return 0; }

}  // namespace fglut::wsys
