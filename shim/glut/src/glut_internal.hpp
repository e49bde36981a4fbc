// Internal state of fixedgl's GLUT (libglut.so.3). The GLUT core is written
// against the OSMesa API and the gl* entry points only, so the same code runs
// over fixedgl's libOSMesa (build/lib/libglut.so.3) and over the real Mesa
// OSMesa (build/lib/mesa/libglut.so.3). See shim/glut/README.md.
#pragma once

#include <GL/freeglut.h>
#include <GL/osmesa.h>

#include <cstdarg>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fglut {

// A callback that may be registered in its plain GLUT form or in freeglut's
// "Ucall" form (same arguments plus a user-data pointer).
template <typename Plain, typename Ucall>
struct Callback {
  Plain plain = nullptr;
  Ucall ucall = nullptr;
  void* data = nullptr;

  void set(Plain p) {
    plain = p;
    ucall = nullptr;
    data = nullptr;
  }
  void set(Ucall u, void* d) {
    plain = nullptr;
    ucall = u;
    data = d;
  }
  explicit operator bool() const { return plain != nullptr || ucall != nullptr; }
  template <typename... A>
  void operator()(A... a) const {
    if (ucall)
      ucall(a..., data);
    else if (plain)
      plain(a...);
  }
};

using CbVoid = Callback<void (*)(void), void (*)(void*)>;
using CbInt = Callback<void (*)(int), void (*)(int, void*)>;
using CbInt2 = Callback<void (*)(int, int), void (*)(int, int, void*)>;
using CbInt3 = Callback<void (*)(int, int, int), void (*)(int, int, int, void*)>;
using CbInt4 = Callback<void (*)(int, int, int, int), void (*)(int, int, int, int, void*)>;
using CbInt5 = Callback<void (*)(int, int, int, int, int), void (*)(int, int, int, int, int, void*)>;
using CbKey = Callback<void (*)(unsigned char, int, int), void (*)(unsigned char, int, int, void*)>;
using CbJoystick = Callback<void (*)(unsigned int, int, int, int), void (*)(unsigned int, int, int, int, void*)>;

struct WindowCallbacks {
  CbVoid display, overlayDisplay, close, wmClose, initContext;
  CbInt2 reshape, position, motion, passiveMotion;
  CbKey keyboard, keyboardUp;
  CbInt3 special, specialUp;
  CbInt4 mouse, mouseWheel;
  CbInt visibility, windowStatus, entry, appStatus;
  CbInt3 spaceballMotion, spaceballRotate;
  CbInt2 spaceballButton, buttonBox, dials, tabletMotion;
  CbInt4 tabletButton;
  CbInt2 multiEntry;
  CbInt5 multiButton;
  CbInt3 multiMotion, multiPassive;
  CbJoystick joystick;
};

struct Window {
  int id = 0;
  Window* parent = nullptr;
  std::vector<int> children;
  std::string title, iconTitle;
  int x = 0, y = 0, width = 300, height = 300;
  unsigned mode = 0;
  OSMesaContext ctx = nullptr;
  bool ownsContext = true;
  std::vector<uint8_t> color;  // the render target, GL row order (bottom row first)
  std::vector<uint8_t> front;  // what the window shows (double-buffered: the last swapped image)
  bool hasFront = false;
  bool visible = true;          // not hidden / iconified
  bool notifiedVisible = false; // visibility / window-status callbacks delivered
  bool needReshape = true;
  bool needRedisplay = true;
  int requestW = -1, requestH = -1;  // glutReshapeWindow, applied by the main loop
  bool fullscreen = false;
  int savedX = 0, savedY = 0, savedW = 0, savedH = 0;
  int cursor = GLUT_CURSOR_INHERIT;
  void* userData = nullptr;
  int menuForButton[3] = {0, 0, 0};
  int buttonsDown = 0;  // bit per button (scripted input)
  int swapsInDisplay = 0;
  int displayDepth = 0;
  WindowCallbacks cb;
};

struct MenuEntry {
  std::string label;
  int value = 0;  // callback value, or the sub-menu id
  bool isSubMenu = false;
};

struct Menu {
  int id = 0;
  Callback<void (*)(int), void (*)(int, void*)> select;
  CbVoid destroy;
  std::vector<MenuEntry> entries;
  void* userData = nullptr;
  void* font = nullptr;
};

struct Timer {
  long long due = 0;
  unsigned long long seq = 0;
  Callback<void (*)(int), void (*)(int, void*)> cb;
  int value = 0;
};

// One scripted input event (FIXEDGL_GLUT_EVENTS).
struct ScriptEvent {
  int frame = 0;
  int line = 0;
  enum Kind { Key, KeyUp, Special, SpecialUp, Mouse, Motion, Passive, Reshape, Entry, Menu, Wheel, Close } kind = Key;
  int modifiers = 0;
  int code = 0;       // key / special key / button / entry state / wheel direction
  int wheel = 0;      // Wheel: 0 vertical, 1 horizontal
  int state = 0;      // GLUT_DOWN / GLUT_UP
  int x = -1, y = -1; // -1: the last pointer position
  std::vector<int> path;  // menu entry path (1-based)
};

struct HeadlessConfig {
  bool window = false;      // FIXEDGL_GLUT_BACKEND=window: real windows, real clock
  int frames = 1;
  bool framesSet = false;   // FIXEDGL_GLUT_FRAMES given (window mode: otherwise no limit)
  bool screenSet = false;   // FIXEDGL_GLUT_SCREEN given (window mode: otherwise the X screen's)
  std::string output;  // empty: frames are rendered but not written
  int sizeW = 0, sizeH = 0;  // 0: the program's own size
  int screenW = 1920, screenH = 1080;
  int frameMs = 16;
  bool rgba = false;  // PNG with alpha (default: RGB, what a window shows)
  std::vector<ScriptEvent> events;
};

struct State {
  bool initialised = false;
  std::string programName = "glut";
  int initX = -1, initY = -1, initW = 300, initH = 300;
  unsigned initMode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH;
  int contextMajor = 1, contextMinor = 0, contextFlags = 0, contextProfile = 0;

  std::map<int, std::unique_ptr<Window>> windows;
  int nextWindowId = 1;
  Window* current = nullptr;
  Window* bound = nullptr;  // the window whose buffer the current OSMesa context draws to

  std::map<int, std::unique_ptr<Menu>> menus;
  int nextMenuId = 1;
  Menu* currentMenu = nullptr;
  Callback<void (*)(int, int, int), void (*)(int, int, int, void*)> menuStatus;
  Callback<void (*)(int), void (*)(int, void*)> menuState;

  std::vector<Timer> timers;
  unsigned long long timerSeq = 0;
  CbVoid idle;

  // Options (glutSetOption / glutGet)
  int actionOnWindowClose = GLUT_ACTION_EXIT;
  int renderingContext = GLUT_CREATE_NEW_CONTEXT;
  int directRendering = GLUT_TRY_DIRECT_CONTEXT;
  int aux = 0, samples = 4;
  int skipStaleMotion = 0, visualizeNormals = 0, strokeJoinDots = 0, allowNegativePosition = 0;
  int ignoreKeyRepeat = 0, keyRepeat = GLUT_KEY_REPEAT_DEFAULT;
  std::string gameModeString;

  int modifiers = -1;  // -1 outside an input callback
  int pointerX = 0, pointerY = 0;

  // Virtual clock (ms) and frame (tick) counter.
  long long nowMs = 0;
  int frame = 0;
  bool inMainLoop = false;
  bool leaveMainLoop = false;

  Callback<void (*)(const char*, va_list), void (*)(const char*, va_list, void*)> errorFunc, warningFunc;

  HeadlessConfig headless;
  size_t nextEvent = 0;
};

State& state();

// Diagnostics in freeglut's style. error() calls the registered error function
// (if any) and exits with status 1.
[[noreturn]] void error(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void warning(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
// A fatal problem with the headless configuration (environment): exit status 2.
[[noreturn]] void configError(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void requireInit(const char* function);
Window* requireWindow(const char* function);

Window* windowById(int id);
void bindWindow(Window* w);       // makes w's context current on w's buffer
void setCurrentWindow(Window* w); // glutSetWindow semantics (binds too)
void resizeBuffers(Window* w, int width, int height);
void destroyWindow(Window* w);

// Headless back end
void loadHeadlessConfig();  // from the environment; exits with a message on bad values
void runFrame(bool withIdle);  // one frame of the main loop (glutMainLoop: with idle)
void present(Window* w);    // glutSwapBuffers
long long elapsedMs();      // GLUT_ELAPSED_TIME: the virtual clock, or the real one in window mode
[[noreturn]] void finishRun();  // budget reached: exit(0)
bool writePng(const std::string& path, int width, int height, const uint8_t* rgbaTopDown, bool alpha, std::string* err);

// Fonts / shapes helpers
void drawTeapot(double size, bool solid, int which);  // which: 0 teapot, 1 teacup, 2 teaspoon

}  // namespace fglut
