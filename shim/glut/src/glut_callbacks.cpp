// Callback registration (plain GLUT and freeglut "Ucall" forms).
#include "glut_internal.hpp"

using namespace fglut;

#define FGLUT_WINDOW_CB(Name, field, PlainSig, UcallSig)                                   \
  void glut##Name##Func(void(*cb) PlainSig) { requireWindow("glut" #Name "Func")->cb.field.set(cb); } \
  void glut##Name##FuncUcall(void(*cb) UcallSig, void* data) {                             \
    requireWindow("glut" #Name "FuncUcall")->cb.field.set(cb, data);                        \
  }

extern "C" {

void glutDisplayFunc(void (*cb)(void)) {
  if (!cb) error("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+");
  requireWindow("glutDisplayFunc")->cb.display.set(cb);
}
void glutDisplayFuncUcall(void (*cb)(void*), void* data) {
  if (!cb) error("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+");
  requireWindow("glutDisplayFuncUcall")->cb.display.set(cb, data);
}

FGLUT_WINDOW_CB(Reshape, reshape, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(Position, position, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(Keyboard, keyboard, (unsigned char, int, int), (unsigned char, int, int, void*))
FGLUT_WINDOW_CB(KeyboardUp, keyboardUp, (unsigned char, int, int), (unsigned char, int, int, void*))
FGLUT_WINDOW_CB(Special, special, (int, int, int), (int, int, int, void*))
FGLUT_WINDOW_CB(SpecialUp, specialUp, (int, int, int), (int, int, int, void*))
FGLUT_WINDOW_CB(Mouse, mouse, (int, int, int, int), (int, int, int, int, void*))
FGLUT_WINDOW_CB(MouseWheel, mouseWheel, (int, int, int, int), (int, int, int, int, void*))
FGLUT_WINDOW_CB(Motion, motion, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(PassiveMotion, passiveMotion, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(Entry, entry, (int), (int, void*))
FGLUT_WINDOW_CB(WindowStatus, windowStatus, (int), (int, void*))
FGLUT_WINDOW_CB(Close, close, (void), (void*))
FGLUT_WINDOW_CB(WMClose, wmClose, (void), (void*))
FGLUT_WINDOW_CB(OverlayDisplay, overlayDisplay, (void), (void*))
FGLUT_WINDOW_CB(SpaceballMotion, spaceballMotion, (int, int, int), (int, int, int, void*))
FGLUT_WINDOW_CB(SpaceballRotate, spaceballRotate, (int, int, int), (int, int, int, void*))
FGLUT_WINDOW_CB(SpaceballButton, spaceballButton, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(ButtonBox, buttonBox, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(Dials, dials, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(TabletMotion, tabletMotion, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(TabletButton, tabletButton, (int, int, int, int), (int, int, int, int, void*))
FGLUT_WINDOW_CB(MultiEntry, multiEntry, (int, int), (int, int, void*))
FGLUT_WINDOW_CB(MultiButton, multiButton, (int, int, int, int, int), (int, int, int, int, int, void*))
FGLUT_WINDOW_CB(MultiMotion, multiMotion, (int, int, int), (int, int, int, void*))
FGLUT_WINDOW_CB(MultiPassive, multiPassive, (int, int, int), (int, int, int, void*))
FGLUT_WINDOW_CB(InitContext, initContext, (void), (void*))
FGLUT_WINDOW_CB(AppStatus, appStatus, (int), (int, void*))

// The visibility callback: the headless window is visible, so it is called
// with GLUT_VISIBLE before the first display (many GLUT 3.7 demos install their
// idle callback only then).
void glutVisibilityFunc(void (*cb)(int)) {
  Window* w = requireWindow("glutVisibilityFunc");
  w->cb.visibility.set(cb);
  if (cb && w->visible) w->notifiedVisible = false;
}
void glutVisibilityFuncUcall(void (*cb)(int, void*), void* data) {
  Window* w = requireWindow("glutVisibilityFuncUcall");
  w->cb.visibility.set(cb, data);
  if (cb && w->visible) w->notifiedVisible = false;
}

void glutJoystickFunc(void (*cb)(unsigned int, int, int, int), int) {
  requireWindow("glutJoystickFunc")->cb.joystick.set(cb);
}
void glutJoystickFuncUcall(void (*cb)(unsigned int, int, int, int, void*), int, void* data) {
  requireWindow("glutJoystickFuncUcall")->cb.joystick.set(cb, data);
}
void glutForceJoystickFunc(void) {}

void glutIdleFunc(void (*cb)(void)) {
  requireInit("glutIdleFunc");
  state().idle.set(cb);
}
void glutIdleFuncUcall(void (*cb)(void*), void* data) {
  requireInit("glutIdleFuncUcall");
  state().idle.set(cb, data);
}

void glutTimerFunc(unsigned int msecs, void (*cb)(int), int value) {
  requireInit("glutTimerFunc");
  State& s = state();
  Timer t;
  t.due = elapsedMs() + msecs;
  t.seq = s.timerSeq++;
  t.cb.set(cb);
  t.value = value;
  s.timers.push_back(t);
}
void glutTimerFuncUcall(unsigned int msecs, void (*cb)(int, void*), int value, void* data) {
  requireInit("glutTimerFuncUcall");
  State& s = state();
  Timer t;
  t.due = elapsedMs() + msecs;
  t.seq = s.timerSeq++;
  t.cb.set(cb, data);
  t.value = value;
  s.timers.push_back(t);
}

void glutMenuStatusFunc(void (*cb)(int, int, int)) { state().menuStatus.set(cb); }
void glutMenuStatusFuncUcall(void (*cb)(int, int, int, void*), void* data) { state().menuStatus.set(cb, data); }
void glutMenuStateFunc(void (*cb)(int)) { state().menuState.set(cb); }

}  // extern "C"
