// Menus: the structure is kept (so glutGet(GLUT_MENU_NUM_ITEMS) and scripted
// selections work) but a menu never pops up in the headless back end.
#include "glut_internal.hpp"

using namespace fglut;

namespace {

Menu* requireMenu(const char* function) {
  requireInit(function);
  Menu* m = state().currentMenu;
  if (!m) error(" Function <%s> called with no current menu defined.", function);
  return m;
}

int createMenu() {
  State& s = state();
  auto m = std::make_unique<Menu>();
  m->id = s.nextMenuId++;
  Menu* raw = m.get();
  s.menus[raw->id] = std::move(m);
  s.currentMenu = raw;
  return raw->id;
}

int buttonIndex(int button) {
  if (button == GLUT_LEFT_BUTTON) return 0;
  if (button == GLUT_MIDDLE_BUTTON) return 1;
  if (button == GLUT_RIGHT_BUTTON) return 2;
  return -1;
}

}  // namespace

extern "C" {

int glutCreateMenu(void (*cb)(int)) {
  requireInit("glutCreateMenu");
  int id = createMenu();
  state().currentMenu->select.set(cb);
  return id;
}
int __glutCreateMenuWithExit(void (*cb)(int), void (*)(int)) { return glutCreateMenu(cb); }

int glutCreateMenuUcall(void (*cb)(int, void*), void* data) {
  requireInit("glutCreateMenuUcall");
  int id = createMenu();
  state().currentMenu->select.set(cb, data);
  return id;
}
int __glutCreateMenuUcallWithExit(void (*cb)(int, void*), void (*)(int), void* data) {
  return glutCreateMenuUcall(cb, data);
}

void glutDestroyMenu(int id) {
  requireInit("glutDestroyMenu");
  State& s = state();
  auto it = s.menus.find(id);
  if (it == s.menus.end()) return;
  Menu* m = it->second.get();
  if (m->destroy) {
    Menu* prev = s.currentMenu;
    s.currentMenu = m;
    m->destroy();
    s.currentMenu = prev;
  }
  for (auto& [wid, w] : s.windows)
    for (int& b : w->menuForButton)
      if (b == id) b = 0;
  if (s.currentMenu == m) s.currentMenu = nullptr;
  s.menus.erase(it);
}

int glutGetMenu(void) {
  requireInit("glutGetMenu");
  return state().currentMenu ? state().currentMenu->id : 0;
}

void glutSetMenu(int id) {
  requireInit("glutSetMenu");
  auto it = state().menus.find(id);
  if (it == state().menus.end()) {
    warning("glutSetMenu(): menu ID %d not found!", id);
    return;
  }
  state().currentMenu = it->second.get();
}

void glutAddMenuEntry(const char* label, int value) {
  Menu* m = requireMenu("glutAddMenuEntry");
  m->entries.push_back({label ? label : "", value, false});
}

void glutAddSubMenu(const char* label, int sub) {
  Menu* m = requireMenu("glutAddSubMenu");
  if (!state().menus.count(sub)) error("glutAddSubMenu(): sub-menu %d not found", sub);
  m->entries.push_back({label ? label : "", sub, true});
}

void glutChangeToMenuEntry(int item, const char* label, int value) {
  Menu* m = requireMenu("glutChangeToMenuEntry");
  if (item < 1 || item > int(m->entries.size())) error("Menu item %d is out of range in glutChangeToMenuEntry", item);
  m->entries[size_t(item - 1)] = {label ? label : "", value, false};
}

void glutChangeToSubMenu(int item, const char* label, int sub) {
  Menu* m = requireMenu("glutChangeToSubMenu");
  if (item < 1 || item > int(m->entries.size())) error("Menu item %d is out of range in glutChangeToSubMenu", item);
  m->entries[size_t(item - 1)] = {label ? label : "", sub, true};
}

void glutRemoveMenuItem(int item) {
  Menu* m = requireMenu("glutRemoveMenuItem");
  if (item < 1 || item > int(m->entries.size())) error("Menu item %d is out of range in glutRemoveMenuItem", item);
  m->entries.erase(m->entries.begin() + (item - 1));
}

void glutAttachMenu(int button) {
  Window* w = requireWindow("glutAttachMenu");
  Menu* m = requireMenu("glutAttachMenu");
  int b = buttonIndex(button);
  if (b >= 0) w->menuForButton[b] = m->id;
}

void glutDetachMenu(int button) {
  Window* w = requireWindow("glutDetachMenu");
  int b = buttonIndex(button);
  if (b >= 0) w->menuForButton[b] = 0;
}

void* glutGetMenuData(void) { return requireMenu("glutGetMenuData")->userData; }
void glutSetMenuData(void* data) { requireMenu("glutSetMenuData")->userData = data; }

void glutSetMenuFont(int id, void* font) {
  auto it = state().menus.find(id);
  if (it != state().menus.end()) it->second->font = font;
}

void glutMenuDestroyFunc(void (*cb)(void)) { requireMenu("glutMenuDestroyFunc")->destroy.set(cb); }
void glutMenuDestroyFuncUcall(void (*cb)(void*), void* data) {
  requireMenu("glutMenuDestroyFuncUcall")->destroy.set(cb, data);
}

}  // extern "C"
