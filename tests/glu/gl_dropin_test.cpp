// fixedgl's libGL.so.1 as a drop-in for a desktop libGL: glXGetProcAddress[ARB]
// answer exactly this library's gl*/glX* functions, the glX* calls that need an
// X display fail the way the GLX spec says, and GL_EXTENSIONS lists only what
// is implemented (each listed extension has a check here, run on fixedgl and
// compared with Mesa).
#include <GL/glxtokens.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "glu_side.hpp"

using fgl::diff::Surface;
using fgl::glutest::GluSide;

namespace {

// GLX's types, spelled out: <GL/glx.h> brings Xlib's None and Bool macros,
// which break gtest's headers. Only their ABI matters here (pointers, XIDs, int).
using Display = struct _XDisplay;
using XVisualInfo = struct XVisualInfoOpaque;
using GLXContext = struct __GLXcontextRec*;
using GLXFBConfig = struct __GLXFBConfigRec*;
using GLXDrawable = unsigned long;
using Bool = int;
constexpr Bool False = 0, True = 1;
constexpr GLXDrawable None = 0;
using __GLXextFuncPtr = void (*)();

GluSide& fixedgl() { return fgl::glutest::fixedglSide(); }
GluSide& mesa() { return fgl::glutest::mesaSide(); }

template <class F>
F glx(const char* name) {
  return reinterpret_cast<F>(dlsym(fixedgl().glHandle, name));
}

// Every GL 1.0-1.3 command, from the stubs generated out of gl.xml (each
// command has a weak stub there; implemented ones are overridden).
std::vector<std::string> gl13Commands() {
  std::ifstream in(FIXEDGL_GL_STUBS_SOURCE);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::vector<std::string> names;
  const std::regex re(R"(\b(gl[A-Z][A-Za-z0-9]*)\(void\))");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

TEST(GlxGetProcAddress, AnswersEveryGlCommandOfThisLibrary) {
  ASSERT_TRUE(fixedgl().error.empty()) << fixedgl().error;
  auto arb = glx<__GLXextFuncPtr (*)(const GLubyte*)>("glXGetProcAddressARB");
  auto core = glx<__GLXextFuncPtr (*)(const GLubyte*)>("glXGetProcAddress");
  ASSERT_NE(arb, nullptr);
  ASSERT_NE(core, nullptr);
  const auto names = gl13Commands();
  ASSERT_GT(names.size(), 300u) << "could not read the command list from " << FIXEDGL_GL_STUBS_SOURCE;
  for (const std::string& n : names) {
    void* exported = dlsym(fixedgl().glHandle, n.c_str());
    ASSERT_NE(exported, nullptr) << n << " is not exported by libGL.so.1";
    const auto* u = reinterpret_cast<const GLubyte*>(n.c_str());
    EXPECT_EQ(reinterpret_cast<void*>(arb(u)), exported) << n;
    EXPECT_EQ(reinterpret_cast<void*>(core(u)), exported) << n;
  }
  // The glX functions themselves are answered too (GLEW looks them up).
  for (const char* n : {"glXGetProcAddressARB", "glXGetCurrentDisplay", "glXQueryVersion", "glXChooseFBConfig"})
    EXPECT_EQ(reinterpret_cast<void*>(arb(reinterpret_cast<const GLubyte*>(n))), dlsym(fixedgl().glHandle, n)) << n;
}

TEST(GlxGetProcAddress, NullForNamesThisLibraryDoesNotDefine) {
  ASSERT_TRUE(fixedgl().error.empty()) << fixedgl().error;
  auto arb = glx<__GLXextFuncPtr (*)(const GLubyte*)>("glXGetProcAddressARB");
  ASSERT_NE(arb, nullptr);
  // "glob" and "gl_..." are not GL functions, though a lookup through the
  // library's dependencies finds glob in libc: the answer must be NULL.
  ASSERT_NE(dlsym(fixedgl().glHandle, "glob"), nullptr) << "the test assumes libc's glob is reachable";
  for (const char* n : {"glob", "globfree", "glFooBarEXT", "glBeginXYZ", "gluSphere", "glutInit", "OSMesaCreateContext",
                        "malloc", "", "glXNoSuchFunction", "glGenFramebuffers"})
    EXPECT_EQ(arb(reinterpret_cast<const GLubyte*>(n)), nullptr) << "'" << n << "'";
  EXPECT_EQ(arb(nullptr), nullptr);
}

TEST(GlxStubs, FailPerTheSpecAndRecordNoGlError) {
  ASSERT_TRUE(fixedgl().error.empty()) << fixedgl().error;
  Surface surface(fixedgl().gl, 8, 8);  // a current GL context, to see that no GL error is recorded
  ASSERT_TRUE(surface.ok());
  int major = -1, minor = -1, n = 7;
  EXPECT_EQ(glx<Bool (*)(Display*, int*, int*)>("glXQueryVersion")(nullptr, &major, &minor), False);
  EXPECT_EQ(glx<Bool (*)(Display*, int*, int*)>("glXQueryExtension")(nullptr, &major, &minor), False);
  EXPECT_EQ(glx<const char* (*)(Display*, int)>("glXGetClientString")(nullptr, GLX_VENDOR), nullptr);
  EXPECT_EQ(glx<const char* (*)(Display*, int)>("glXQueryExtensionsString")(nullptr, 0), nullptr);
  EXPECT_EQ(glx<GLXContext (*)()>("glXGetCurrentContext")(), nullptr);
  EXPECT_EQ(glx<Display* (*)()>("glXGetCurrentDisplay")(), nullptr);
  EXPECT_EQ(glx<GLXDrawable (*)()>("glXGetCurrentDrawable")(), GLXDrawable(None));
  EXPECT_EQ(glx<XVisualInfo* (*)(Display*, int, int*)>("glXChooseVisual")(nullptr, 0, nullptr), nullptr);
  EXPECT_EQ(glx<GLXFBConfig* (*)(Display*, int, const int*, int*)>("glXChooseFBConfig")(nullptr, 0, nullptr, &n), nullptr);
  EXPECT_EQ(n, 0);
  EXPECT_EQ(glx<GLXContext (*)(Display*, XVisualInfo*, GLXContext, Bool)>("glXCreateContext")(nullptr, nullptr, nullptr, True),
            nullptr);
  EXPECT_EQ(glx<Bool (*)(Display*, GLXDrawable, GLXContext)>("glXMakeCurrent")(nullptr, None, nullptr), False);
  EXPECT_EQ(glx<int (*)(Display*, XVisualInfo*, int, int*)>("glXGetConfig")(nullptr, nullptr, GLX_RGBA, &n), GLX_NO_EXTENSION);
  glx<void (*)(Display*, GLXDrawable)>("glXSwapBuffers")(nullptr, None);
  EXPECT_EQ(fixedgl().gl.glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlxSymbols, EverythingDebiansGlewImportsIsExported) {
  ASSERT_TRUE(fixedgl().error.empty()) << fixedgl().error;
  // What libGLEW.so.2.2 imports from libGL (nm -D | grep ' U '); load-time needs.
  for (const char* n : {"glXGetProcAddressARB", "glXQueryVersion", "glXGetClientString"})
    EXPECT_NE(dlsym(fixedgl().glHandle, n), nullptr) << n;
}

// ------------------------------------------------------------------ GL_EXTENSIONS
std::vector<std::string> words(const char* s) {
  std::vector<std::string> out;
  std::istringstream in(s ? s : "");
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

struct Rendered {
  std::basic_string<unsigned char> color;
  GLenum error;
};

Rendered render(GluSide& s, const std::function<void(fgl::diff::GlApi&)>& draw) {
  Surface surface(s.gl, 96, 96);
  EXPECT_TRUE(surface.ok());
  s.gl.glClearColor(0, 0, 0, 0);
  s.gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw(s.gl);
  const GLenum e = s.gl.glGetError();
  return {surface.readColor(), e};
}

// A lit fan of triangles under a non-uniform-free scale of 0.5, so rescaling
// the normals changes the light.
void litScaledFan(fgl::diff::GlApi& gl, bool rescale, bool separateSpecular) {
  const GLfloat pos[] = {0.3f, 0.5f, 1.0f, 0.0f};
  const GLfloat spec[] = {1, 1, 1, 1};
  const GLfloat diff[] = {0.8f, 0.5f, 0.2f, 1};
  gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
  gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
  gl.glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  gl.glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  if (rescale) gl.glEnable(GL_RESCALE_NORMAL_EXT);
  if (separateSpecular) gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL_EXT, GL_SEPARATE_SPECULAR_COLOR_EXT);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glScalef(0.5f, 0.5f, 0.5f);
  gl.glBegin(GL_TRIANGLES);
  for (int i = 0; i < 12; ++i) {
    const float a0 = float(i) * 0.5235988f, a1 = float(i + 1) * 0.5235988f;
    gl.glNormal3f(0, 0, 1);
    gl.glVertex3f(0, 0, 0);
    gl.glNormal3f(0.8f * std::cos(a0), 0.8f * std::sin(a0), 0.6f);
    gl.glVertex3f(1.8f * std::cos(a0), 1.8f * std::sin(a0), 0);
    gl.glNormal3f(0.8f * std::cos(a1), 0.8f * std::sin(a1), 0.6f);
    gl.glVertex3f(1.8f * std::cos(a1), 1.8f * std::sin(a1), 0);
  }
  gl.glEnd();
}

void checkRescaleNormal(GluSide& s) {
  Surface surface(s.gl, 8, 8);
  s.gl.glEnable(GL_RESCALE_NORMAL_EXT);
  EXPECT_EQ(s.gl.glIsEnabled(GL_RESCALE_NORMAL_EXT), GL_TRUE);
  GLboolean b = GL_FALSE;
  s.gl.glGetBooleanv(GL_RESCALE_NORMAL_EXT, &b);
  EXPECT_EQ(b, GL_TRUE);
  s.gl.glDisable(GL_RESCALE_NORMAL_EXT);
  EXPECT_EQ(s.gl.glIsEnabled(GL_RESCALE_NORMAL_EXT), GL_FALSE);
  EXPECT_EQ(s.gl.glGetError(), GLenum(GL_NO_ERROR));
  const Rendered on = render(s, [](fgl::diff::GlApi& gl) { litScaledFan(gl, true, false); });
  const Rendered off = render(s, [](fgl::diff::GlApi& gl) { litScaledFan(gl, false, false); });
  const Rendered ref = render(mesa(), [](fgl::diff::GlApi& gl) { litScaledFan(gl, true, false); });
  EXPECT_EQ(on.error, GLenum(GL_NO_ERROR));
  EXPECT_TRUE(on.color != off.color) << "GL_RESCALE_NORMAL_EXT changes nothing";
  EXPECT_TRUE(on.color == ref.color) << "GL_RESCALE_NORMAL_EXT renders differently from Mesa";
}

void checkSeparateSpecular(GluSide& s) {
  Surface surface(s.gl, 8, 8);
  GLint v = 0;
  s.gl.glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL_EXT, &v);
  EXPECT_EQ(v, GL_SINGLE_COLOR_EXT);
  s.gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL_EXT, GL_SEPARATE_SPECULAR_COLOR_EXT);
  s.gl.glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL_EXT, &v);
  EXPECT_EQ(v, GL_SEPARATE_SPECULAR_COLOR_EXT);
  EXPECT_EQ(s.gl.glGetError(), GLenum(GL_NO_ERROR));
  s.gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL_EXT, GL_FRONT);  // not a colour control value
  EXPECT_EQ(s.gl.glGetError(), GLenum(GL_INVALID_ENUM));
  const Rendered on = render(s, [](fgl::diff::GlApi& gl) { litScaledFan(gl, true, true); });
  const Rendered ref = render(mesa(), [](fgl::diff::GlApi& gl) { litScaledFan(gl, true, true); });
  EXPECT_EQ(on.error, GLenum(GL_NO_ERROR));
  EXPECT_TRUE(on.color == ref.color) << "separate specular renders differently from Mesa";
}

// One check per extension fixedgl may list; an extension listed without an
// entry here fails the test, so the string cannot claim what is not checked.
const std::map<std::string, std::function<void(GluSide&)>>& extensionChecks() {
  static const std::map<std::string, std::function<void(GluSide&)>> checks = {
      {"GL_EXT_rescale_normal", checkRescaleNormal},
      {"GL_EXT_separate_specular_color", checkSeparateSpecular},
  };
  return checks;
}

TEST(GlExtensions, EveryListedExtensionWorks) {
  ASSERT_TRUE(fixedgl().error.empty()) << fixedgl().error;
  ASSERT_TRUE(mesa().error.empty()) << mesa().error;
  std::vector<std::string> listed, mesaListed;
  {
    Surface a(fixedgl().gl, 8, 8);
    listed = words(reinterpret_cast<const char*>(fixedgl().gl.glGetString(GL_EXTENSIONS)));
  }
  {
    Surface b(mesa().gl, 8, 8);
    mesaListed = words(reinterpret_cast<const char*>(mesa().gl.glGetString(GL_EXTENSIONS)));
  }
  const std::set<std::string> mesaSet(mesaListed.begin(), mesaListed.end());
  std::set<std::string> seen;
  for (const std::string& e : listed) {
    SCOPED_TRACE(e);
    EXPECT_TRUE(seen.insert(e).second) << "listed twice";
    EXPECT_TRUE(mesaSet.count(e)) << "not an extension the reference has either";
    const auto it = extensionChecks().find(e);
    if (it == extensionChecks().end()) {
      ADD_FAILURE() << e << " is listed in GL_EXTENSIONS but nothing checks that it works";
      continue;
    }
    it->second(fixedgl());
  }
}

}  // namespace
