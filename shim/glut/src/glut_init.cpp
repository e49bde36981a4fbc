// Initialisation, options, state queries and diagnostics.
#include <GL/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "glut_internal.hpp"

namespace fglut {

State& state() {
  // Never destroyed: programs leave through exit() from inside callbacks, and
  // the windows (and their contexts) stay valid, and reachable, until the end.
  static State* s = new State;
  return *s;
}

namespace {

void vreport(bool isError, const char* fmt, va_list ap) {
  State& s = state();
  auto& fn = isError ? s.errorFunc : s.warningFunc;
  if (fn) {
    fn(fmt, ap);
    return;
  }
  std::fprintf(stderr, "fixedgl glut (%s): ", s.programName.c_str());
  std::vfprintf(stderr, fmt, ap);
  std::fputc('\n', stderr);
}

}  // namespace

void error(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vreport(true, fmt, ap);
  va_end(ap);
  std::exit(1);
}

void warning(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vreport(false, fmt, ap);
  va_end(ap);
}

void configError(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  std::fprintf(stderr, "fixedgl glut: ");
  std::vfprintf(stderr, fmt, ap);
  std::fputc('\n', stderr);
  va_end(ap);
  std::exit(2);
}

void requireInit(const char* function) {
  if (!state().initialised) error("Function <%s> called without first calling 'glutInit'.", function);
}

Window* requireWindow(const char* function) {
  requireInit(function);
  Window* w = state().current;
  if (!w) error("Function <%s> called with no current window defined.", function);
  return w;
}

}  // namespace fglut

using namespace fglut;

namespace {

// X11 geometry string "WxH+X+Y" (each part optional), as XParseGeometry reads it.
void parseGeometry(const char* g) {
  State& s = state();
  int w = 0, h = 0, x = 0, y = 0;
  char sx = 0, sy = 0;
  const char* p = g;
  if (*p == '=') ++p;
  if (std::sscanf(p, "%dx%d", &w, &h) == 2) {
    if (w > 0 && h > 0) {
      s.initW = w;
      s.initH = h;
    }
    while (*p && *p != '+' && *p != '-') ++p;
  }
  if (*p && std::sscanf(p, "%c%d%c%d", &sx, &x, &sy, &y) == 4) {
    s.initX = sx == '-' ? -x : x;
    s.initY = sy == '-' ? -y : y;
  }
}

unsigned modeFromString(const char* str) {
  unsigned mode = 0;
  std::string all(str ? str : "");
  size_t i = 0;
  while (i < all.size()) {
    while (i < all.size() && (all[i] == ' ' || all[i] == '\t')) ++i;
    size_t j = i;
    while (j < all.size() && all[j] != ' ' && all[j] != '\t') ++j;
    std::string tok = all.substr(i, j - i);
    i = j;
    size_t cut = tok.find_first_of("=<>!~");
    std::string name = tok.substr(0, cut);
    if (name.empty()) continue;
    if (name == "rgba" || name == "rgb" || name == "red" || name == "green" || name == "blue") mode |= GLUT_RGBA;
    else if (name == "alpha") mode |= GLUT_ALPHA;
    else if (name == "acca" || name == "acc") mode |= GLUT_ACCUM;
    else if (name == "depth") mode |= GLUT_DEPTH;
    else if (name == "stencil") mode |= GLUT_STENCIL;
    else if (name == "double") mode |= GLUT_DOUBLE;
    else if (name == "single") mode |= GLUT_SINGLE;
    else if (name == "samples") mode |= GLUT_MULTISAMPLE;
    else if (name == "stereo") mode |= GLUT_STEREO;
    else if (name == "index" || name == "luminance") mode |= GLUT_INDEX;
    else if (name == "buffer" || name == "conformant" || name == "num" || name == "slow" || name == "win32pdf" ||
             name == "xvisual" || name == "xstaticgray" || name == "xgrayscale" || name == "xstaticcolor" ||
             name == "xpseudocolor" || name == "xtruecolor" || name == "xdirectcolor" || name == "aux" ||
             name == "borderless")
      ;
    else
      warning("Display string token not recognized: %s", name.c_str());
  }
  return mode;
}

}  // namespace

extern "C" {

void glutInit(int* pargc, char** argv) {
  State& s = state();
  if (s.initialised) error("illegal glutInit() reinitialization attempt");
  if (pargc && argv && *pargc > 0 && argv[0]) {
    const char* base = std::strrchr(argv[0], '/');
    s.programName = base ? base + 1 : argv[0];
  }
  // Remove the X11 options freeglut consumes.
  if (pargc && argv) {
    int argc = *pargc;
    int out = 1;
    for (int i = 1; i < argc; ++i) {
      const char* a = argv[i];
      if (!std::strcmp(a, "-display") || !std::strcmp(a, "-geometry")) {
        if (i + 1 >= argc) error("%s option requires an argument", a);
        if (a[1] == 'g') parseGeometry(argv[i + 1]);
        ++i;
      } else if (!std::strcmp(a, "-direct") || !std::strcmp(a, "-indirect") || !std::strcmp(a, "-iconic") ||
                 !std::strcmp(a, "-gldebug") || !std::strcmp(a, "-sync")) {
        // accepted and ignored headless
      } else {
        argv[out++] = argv[i];
      }
    }
    if (out < argc) argv[out] = nullptr;
    *pargc = out;
  }
  loadHeadlessConfig();
  s.initialised = true;
}

void __glutInitWithExit(int* pargc, char** argv, void (*)(int)) { glutInit(pargc, argv); }

void glutExit(void) {
  State& s = state();
  while (!s.windows.empty()) destroyWindow(s.windows.begin()->second.get());
  s.menus.clear();
  s.currentMenu = nullptr;
  s.timers.clear();
  s.idle = {};
  s.initialised = false;
}

void glutInitWindowPosition(int x, int y) {
  state().initX = x;
  state().initY = y;
}

void glutInitWindowSize(int width, int height) {
  if (width > 0 && height > 0) {
    state().initW = width;
    state().initH = height;
  }
}

void glutInitDisplayMode(unsigned int mode) { state().initMode = mode; }
void glutInitDisplayString(const char* str) { state().initMode = modeFromString(str); }

void glutInitContextVersion(int major, int minor) {
  state().contextMajor = major;
  state().contextMinor = minor;
}
void glutInitContextFlags(int flags) { state().contextFlags = flags; }
void glutInitContextProfile(int profile) { state().contextProfile = profile; }

void glutInitErrorFunc(void (*cb)(const char*, va_list)) { state().errorFunc.set(cb); }
void glutInitErrorFuncUcall(void (*cb)(const char*, va_list, void*), void* d) { state().errorFunc.set(cb, d); }
void glutInitWarningFunc(void (*cb)(const char*, va_list)) { state().warningFunc.set(cb); }
void glutInitWarningFuncUcall(void (*cb)(const char*, va_list, void*), void* d) { state().warningFunc.set(cb, d); }

void glutSetOption(GLenum option, int value) {
  State& s = state();
  switch (option) {
    case GLUT_INIT_WINDOW_X: s.initX = value; break;
    case GLUT_INIT_WINDOW_Y: s.initY = value; break;
    case GLUT_INIT_WINDOW_WIDTH: if (value > 0) s.initW = value; break;
    case GLUT_INIT_WINDOW_HEIGHT: if (value > 0) s.initH = value; break;
    case GLUT_INIT_DISPLAY_MODE: s.initMode = static_cast<unsigned>(value); break;
    case GLUT_ACTION_ON_WINDOW_CLOSE: s.actionOnWindowClose = value; break;
    case GLUT_RENDERING_CONTEXT: s.renderingContext = value; break;
    case GLUT_DIRECT_RENDERING: s.directRendering = value; break;
    case GLUT_WINDOW_CURSOR: if (s.current) s.current->cursor = value; break;
    case GLUT_AUX: s.aux = value; break;
    case GLUT_MULTISAMPLE: s.samples = value; break;
    case GLUT_SKIP_STALE_MOTION_EVENTS: s.skipStaleMotion = value; break;
    case GLUT_GEOMETRY_VISUALIZE_NORMALS: s.visualizeNormals = value; break;
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS: s.strokeJoinDots = value; break;
    case GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: s.allowNegativePosition = value; break;
    case GLUT_INIT_MAJOR_VERSION: s.contextMajor = value; break;
    case GLUT_INIT_MINOR_VERSION: s.contextMinor = value; break;
    case GLUT_INIT_FLAGS: s.contextFlags = value; break;
    case GLUT_INIT_PROFILE: s.contextProfile = value; break;
    default: warning("glutSetOption(): missing enum handle %d", static_cast<int>(option)); break;
  }
}

int glutGet(GLenum what) {
  State& s = state();
  switch (what) {
    case GLUT_INIT_STATE: return s.initialised;
    case GLUT_ELAPSED_TIME: return static_cast<int>(elapsedMs());  // real time in window mode
    case GLUT_VERSION: return 30400;
    default: break;
  }
  requireInit("glutGet");
  Window* w = s.current;
  auto glInt = [&](GLenum pname) {
    if (!w) return 0;
    bindWindow(w);
    GLint v = 0;
    glGetIntegerv(pname, &v);
    return static_cast<int>(v);
  };
  auto modeBit = [&](unsigned bit) { return w ? int((w->mode & bit) != 0) : 0; };
  switch (what) {
    case GLUT_SCREEN_WIDTH: return s.headless.screenW;
    case GLUT_SCREEN_HEIGHT: return s.headless.screenH;
    case GLUT_SCREEN_WIDTH_MM: return s.headless.screenW * 254 / 960;  // 96 dpi
    case GLUT_SCREEN_HEIGHT_MM: return s.headless.screenH * 254 / 960;
    case GLUT_INIT_WINDOW_X: return s.initX;
    case GLUT_INIT_WINDOW_Y: return s.initY;
    case GLUT_INIT_WINDOW_WIDTH: return s.initW;
    case GLUT_INIT_WINDOW_HEIGHT: return s.initH;
    case GLUT_INIT_DISPLAY_MODE: return static_cast<int>(s.initMode);
    case GLUT_INIT_MAJOR_VERSION: return s.contextMajor;
    case GLUT_INIT_MINOR_VERSION: return s.contextMinor;
    case GLUT_INIT_FLAGS: return s.contextFlags;
    case GLUT_INIT_PROFILE: return s.contextProfile;
    case GLUT_ACTION_ON_WINDOW_CLOSE: return s.actionOnWindowClose;
    case GLUT_RENDERING_CONTEXT: return s.renderingContext;
    case GLUT_DIRECT_RENDERING: return s.directRendering;
    case GLUT_AUX: return s.aux;
    case GLUT_MULTISAMPLE: return s.samples;
    case GLUT_SKIP_STALE_MOTION_EVENTS: return s.skipStaleMotion;
    case GLUT_GEOMETRY_VISUALIZE_NORMALS: return s.visualizeNormals;
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS: return s.strokeJoinDots;
    case GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: return s.allowNegativePosition;
    case GLUT_DISPLAY_MODE_POSSIBLE: return (s.initMode & GLUT_INDEX) ? 0 : 1;
    case GLUT_MENU_NUM_ITEMS: return s.currentMenu ? static_cast<int>(s.currentMenu->entries.size()) : 0;
    case GLUT_WINDOW_X: return w ? w->x : 0;
    case GLUT_WINDOW_Y: return w ? w->y : 0;
    case GLUT_WINDOW_WIDTH: return w ? w->width : 0;  // a pending glutReshapeWindow applies in the main loop
    case GLUT_WINDOW_HEIGHT: return w ? w->height : 0;
    case GLUT_WINDOW_BORDER_WIDTH: return 0;
    case GLUT_WINDOW_HEADER_HEIGHT: return 0;
    case GLUT_WINDOW_BUFFER_SIZE: return glInt(GL_RED_BITS) + glInt(GL_GREEN_BITS) + glInt(GL_BLUE_BITS) + glInt(GL_ALPHA_BITS);
    case GLUT_WINDOW_STENCIL_SIZE: return glInt(GL_STENCIL_BITS);
    case GLUT_WINDOW_DEPTH_SIZE: return glInt(GL_DEPTH_BITS);
    case GLUT_WINDOW_RED_SIZE: return glInt(GL_RED_BITS);
    case GLUT_WINDOW_GREEN_SIZE: return glInt(GL_GREEN_BITS);
    case GLUT_WINDOW_BLUE_SIZE: return glInt(GL_BLUE_BITS);
    case GLUT_WINDOW_ALPHA_SIZE: return glInt(GL_ALPHA_BITS);
    case GLUT_WINDOW_ACCUM_RED_SIZE:
    case GLUT_WINDOW_ACCUM_GREEN_SIZE:
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return modeBit(GLUT_ACCUM) ? 16 : 0;
    case GLUT_WINDOW_DOUBLEBUFFER: return modeBit(GLUT_DOUBLE);
    case GLUT_WINDOW_RGBA: return w ? 1 : 0;
    case GLUT_WINDOW_PARENT: return w && w->parent ? w->parent->id : 0;
    case GLUT_WINDOW_NUM_CHILDREN: return w ? static_cast<int>(w->children.size()) : 0;
    case GLUT_WINDOW_COLORMAP_SIZE: return 0;
    case GLUT_WINDOW_NUM_SAMPLES: return 0;
    case GLUT_WINDOW_STEREO: return 0;
    case GLUT_WINDOW_CURSOR: return w ? w->cursor : 0;
    case GLUT_WINDOW_FORMAT_ID: return w ? 1 : 0;
    case GLUT_FULL_SCREEN: return w ? int(w->fullscreen) : 0;
    case GLUT_WINDOW_SRGB: return 0;
    default: warning("glutGet(): missing enum handle %d", static_cast<int>(what)); return -1;
  }
}

int glutDeviceGet(GLenum what) {
  State& s = state();
  switch (what) {
    case GLUT_HAS_KEYBOARD: return 1;
    case GLUT_HAS_MOUSE: return 1;
    case GLUT_NUM_MOUSE_BUTTONS: return 3;
    case GLUT_HAS_SPACEBALL: return 0;
    case GLUT_HAS_DIAL_AND_BUTTON_BOX: return 0;
    case GLUT_HAS_TABLET: return 0;
    case GLUT_NUM_SPACEBALL_BUTTONS: return 0;
    case GLUT_NUM_BUTTON_BOX_BUTTONS: return 0;
    case GLUT_NUM_DIALS: return 0;
    case GLUT_NUM_TABLET_BUTTONS: return 0;
    case GLUT_DEVICE_IGNORE_KEY_REPEAT: return s.ignoreKeyRepeat;
    case GLUT_DEVICE_KEY_REPEAT: return s.keyRepeat;
    case GLUT_HAS_JOYSTICK: return 0;
    case GLUT_OWNS_JOYSTICK: return 0;
    case GLUT_JOYSTICK_BUTTONS: return 0;
    case GLUT_JOYSTICK_AXES: return 0;
    case GLUT_JOYSTICK_POLL_RATE: return 0;
    default: warning("glutDeviceGet(): missing enum handle %d", static_cast<int>(what)); return -1;
  }
}

int glutLayerGet(GLenum what) {
  switch (what) {
    case GLUT_OVERLAY_POSSIBLE: return 0;
    case GLUT_LAYER_IN_USE: return GLUT_NORMAL;
    case GLUT_HAS_OVERLAY: return 0;
    case GLUT_TRANSPARENT_INDEX: return -1;
    case GLUT_NORMAL_DAMAGED: return 0;
    case GLUT_OVERLAY_DAMAGED: return -1;
    default: warning("glutLayerGet(): missing enum handle %d", static_cast<int>(what)); return -1;
  }
}

int glutGetModifiers(void) {
  State& s = state();
  if (s.modifiers < 0) {
    warning("glutGetModifiers() called outside an input callback");
    return 0;
  }
  return s.modifiers;
}

int* glutGetModeValues(GLenum mode, int* size) {
  if (size) *size = 0;
  if (mode == GLUT_MULTISAMPLE || mode == GLUT_AUX) return nullptr;
  return nullptr;
}

int glutExtensionSupported(const char* extension) {
  if (!extension || !*extension || std::strchr(extension, ' ')) return 0;
  Window* w = state().current;
  if (!w) return 0;
  bindWindow(w);
  const char* all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!all) return 0;
  size_t n = std::strlen(extension);
  for (const char* p = all; (p = std::strstr(p, extension)) != nullptr; p += n) {
    if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  }
  return 0;
}

void glutReportErrors(void) {
  if (!state().current) return;
  GLenum e;
  while ((e = glGetError()) != GL_NO_ERROR) warning("GL error: 0x%04x", e);
}

void glutIgnoreKeyRepeat(int ignore) { state().ignoreKeyRepeat = ignore != 0; }
void glutSetKeyRepeat(int mode) { state().keyRepeat = mode; }

GLUTproc glutGetProcAddress(const char* name);

}  // extern "C"
