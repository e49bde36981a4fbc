// Tests for fgl::Matrix. The main check runs random sequences of GL matrix
// calls in lock step on a real Mesa (OSMesa) context and on fgl::Matrix models
// of both matrix stacks, and compares bit for bit everything Mesa lets us read:
//  * the matrices themselves (glGetFloatv, after every call);
//  * the modelview inverse: glClipPlane stores plane * inverse(MV) and
//    glGetClipPlane returns it, so the four unit planes read the inverse
//    column by column (the call also makes Mesa analyse the modelview);
//  * TRANSFORM_POINT / TRANSFORM_DIRECTION via glLightfv + glGetLightfv;
//  * the Projection * Modelview product: an ARB vertex program copies one row
//    of state.matrix.mvp into texcoord 0 and feedback mode returns it raw.
// This binary must link only matrix.cpp, GTest and the system libOSMesa (the
// fixedgl libraries export gl* symbols of their own).
#include "transform/matrix.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
// OSMesa never frees the framebuffers of destroyed contexts; those leaks are Mesa's.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace {

using fgl::Matrix;
using Mat16 = std::array<float, 16>;

constexpr float kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

std::string hexFloat(float v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%a(0x%08x)", static_cast<double>(v), std::bit_cast<std::uint32_t>(v));
  return buf;
}

std::string describe(const float* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    if (i) s += ' ';
    s += hexFloat(v[i]);
  }
  return s + "]";
}

bool sameBits(const float* a, const float* b, int n) { return std::memcmp(a, b, sizeof(float) * n) == 0; }

// Bitwise equality, except that any two NaNs match. When two NaNs meet in an
// SSE add/multiply the result keeps the one in the destination register, and
// which operand the compiler puts there is not fixed by the C source, so
// NaN sign and payload are not reproducible from source alone (observed: Mesa's
// build keeps the first operand in some routines and the second in others).
// Everything else, including infinities, zero signs and subnormals, must match.
bool sameValues(const float* a, const float* b, int n) {
  for (int i = 0; i < n; ++i) {
    if (std::isnan(a[i]) && std::isnan(b[i])) continue;
    if (std::bit_cast<std::uint32_t>(a[i]) != std::bit_cast<std::uint32_t>(b[i])) return false;
  }
  return true;
}

// _mesa_transform_vector's order: u[j] = ((v0*m[4j] + v1*m[4j+1]) + v2*m[4j+2]) + v3*m[4j+3].
void rowVectorTimes(const float v[4], const float* m, float out[4]) {
  for (int j = 0; j < 4; ++j) out[j] = v[0] * m[4 * j] + v[1] * m[4 * j + 1] + v[2] * m[4 * j + 2] + v[3] * m[4 * j + 3];
}

// ---------------------------------------------------------------------------
// Deterministic random source (fixed seeds; libstdc++'s mt19937_64 is fully
// specified, and only its raw output is used).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t bits() { return engine_(); }
  int below(int n) { return static_cast<int>(bits() % static_cast<std::uint64_t>(n)); }
  double unit() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return unit() < p; }
  float uniform(double lo, double hi) { return static_cast<float>(lo + (hi - lo) * unit()); }
  double uniformDouble(double lo, double hi) { return lo + (hi - lo) * unit(); }

  // A matrix-call argument: exact specials (including -0), moderate and wide
  // ranges, tiny values.
  float coordinate() {
    static constexpr float kSpecials[] = {0.0F, -0.0F, 1.0F, -1.0F, 0.5F, 2.0F, -2.0F, 10.0F, 0.1F, 3.0F};
    switch (below(8)) {
      case 0: return kSpecials[below(10)];
      case 1: return uniform(-100, 100);
      case 2: return uniform(-1e-3, 1e-3);
      default: return uniform(-4, 4);
    }
  }
  // Non-finite, huge and subnormal values: NaN/Inf propagation is part of the contract.
  float extreme() {
    static constexpr float kExtremes[] = {INFINITY, -INFINITY, NAN, 3e38F, -3e38F, 1e-40F, -1e-40F, 1e20F, 1e-20F};
    return kExtremes[below(9)];
  }
  float matrixEntry() {
    switch (below(6)) {
      case 0: return 0.0F;
      case 1: return chance(0.5) ? 1.0F : -1.0F;
      default: return uniform(-3, 3);
    }
  }

 private:
  std::mt19937_64 engine_;
};

// ---------------------------------------------------------------------------
// OSMesa context (RAII) with four ARB vertex programs; program r writes row r
// of state.matrix.mvp to texcoord 0.
using ProgramStringFn = PFNGLPROGRAMSTRINGARBPROC;
using BindProgramFn = PFNGLBINDPROGRAMARBPROC;
using GenProgramsFn = PFNGLGENPROGRAMSARBPROC;

class MesaContext {
 public:
  MesaContext() {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    if (!ctx_ || !OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, kSize, kSize)) return;
    auto genPrograms = reinterpret_cast<GenProgramsFn>(OSMesaGetProcAddress("glGenProgramsARB"));
    bindProgram_ = reinterpret_cast<BindProgramFn>(OSMesaGetProcAddress("glBindProgramARB"));
    auto programString = reinterpret_cast<ProgramStringFn>(OSMesaGetProcAddress("glProgramStringARB"));
    if (!genPrograms || !bindProgram_ || !programString) return;
    genPrograms(4, programs_);
    for (int row = 0; row < 4; ++row) {
      const std::string text = "!!ARBvp1.0\nMOV result.position, vertex.position;\nMOV result.texcoord[0], "
                               "state.matrix.mvp.row[" +
                               std::to_string(row) + "];\nEND\n";
      bindProgram_(GL_VERTEX_PROGRAM_ARB, programs_[row]);
      programString(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB, static_cast<GLsizei>(text.size()),
                    text.c_str());
    }
    ok_ = glGetError() == GL_NO_ERROR;
  }
  ~MesaContext() {
    if (!ctx_) return;
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // releases the framebuffer bound to ctx_
    OSMesaDestroyContext(ctx_);
  }
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;

  bool ok() const { return ok_; }

  // Draws one point per row with feedback on and returns the MVP Mesa used.
  // (glBegin validates state, which is an analysis point for the modelview.)
  Mat16 readModelViewProjection() {
    Mat16 mvp{};
    glEnable(GL_VERTEX_PROGRAM_ARB);
    for (int row = 0; row < 4; ++row) {
      bindProgram_(GL_VERTEX_PROGRAM_ARB, programs_[row]);
      GLfloat feedback[32] = {};
      glFeedbackBuffer(32, GL_4D_COLOR_TEXTURE, feedback);
      glRenderMode(GL_FEEDBACK);
      glBegin(GL_POINTS);
      glVertex4f(0, 0, 0, 1);
      glEnd();
      const GLint count = glRenderMode(GL_RENDER);
      // token, x y z w, r g b a, s t r q
      if (count != 13 || feedback[0] != static_cast<GLfloat>(GL_POINT_TOKEN)) {
        ADD_FAILURE() << "unexpected feedback, count " << count;
        break;
      }
      for (int col = 0; col < 4; ++col) mvp[static_cast<size_t>(col * 4 + row)] = feedback[9 + col];
    }
    glDisable(GL_VERTEX_PROGRAM_ARB);
    return mvp;
  }

 private:
  static constexpr int kSize = 4;
  OSMesaContext ctx_ = nullptr;
  std::array<unsigned char, kSize * kSize * 4> pixels_{};
  BindProgramFn bindProgram_ = nullptr;
  GLuint programs_[4] = {};
  bool ok_ = false;
};

Mat16 mesaMatrix(GLenum which) {
  Mat16 m{};
  glGetFloatv(which, m.data());
  return m;
}

// Mesa's inverse of the current modelview, read through glClipPlane: each
// unit plane e_k yields e_k * inverse.
void mesaModelviewInverseProducts(float out[4][4]) {
  for (int k = 0; k < 4; ++k) {
    GLdouble plane[4] = {0, 0, 0, 0};
    plane[k] = 1;
    glClipPlane(GL_CLIP_PLANE0, plane);
    GLdouble stored[4];
    glGetClipPlane(GL_CLIP_PLANE0, stored);
    for (int j = 0; j < 4; ++j) out[k][j] = static_cast<float>(stored[j]);
  }
}

// ---------------------------------------------------------------------------
// Lock-step driver: applies each random GL matrix call to Mesa and to the
// fgl::Matrix model, mirroring Mesa's stack and dirty-state bookkeeping.
struct StackModel {
  std::vector<Matrix> entries{Matrix()};
  bool changedSincePush = false;
  bool newState = true;  // Mesa's _NEW_MODELVIEW / _NEW_PROJECTION (set at context creation)
  Matrix& top() { return entries.back(); }
};

struct RunTotals {
  int sequences = 0;
  int matrices = 0;   // glGetFloatv after every call
  int inverses = 0;   // full modelview inverses (4 clip planes each)
  int lights = 0;     // light position / spot direction vectors
  int products = 0;   // MVP matrices (4 feedback points each)
  int nanEntries = 0; // compared entries where both sides were NaN (sign/payload not compared)
  int inverseKinds[7] = {};  // Matrix::Kind of the modelview at inverse checks
  int singularInverses = 0;
  void add(const RunTotals& o) {
    matrices += o.matrices, inverses += o.inverses, lights += o.lights, products += o.products;
    nanEntries += o.nanEntries, singularInverses += o.singularInverses;
    for (int k = 0; k < 7; ++k) inverseKinds[k] += o.inverseKinds[k];
  }
};

class LockstepRun {
 public:
  LockstepRun(Random& rnd, MesaContext& mesa, bool checkProduct) : rnd_(rnd), mesa_(mesa), checkProduct_(checkProduct) {
    glMatrixMode(GL_MODELVIEW);
  }

  // Returns false (after reporting) at the first mismatch.
  bool step() {
    const int op = rnd_.below(100);
    if (op < 14) return rotate();
    if (op < 24) return translate();
    if (op < 34) return scale();
    if (op < 37) return frustum();
    if (op < 40) return ortho();
    if (op < 49) return multiply();
    if (op < 56) return load();
    if (op < 60) return loadIdentity();
    if (op < 66) return push();
    if (op < 72) return pop();
    if (op < 77) return switchMode();
    if (op < 83) return compareInverse();
    if (op < 87) return lightPosition();
    if (op < 91) return spotDirection();
    if (op < 96) return checkProduct_ ? compareProduct() : true;
    return keepBounded();
  }

  bool finish() { return compareInverse() && (!checkProduct_ || compareProduct()); }

  const std::string& log() const { return log_; }
  const RunTotals& totals() const { return totals_; }

 private:
  StackModel& current() { return projectionMode_ ? projection_ : modelview_; }
  GLenum currentGetter() const { return projectionMode_ ? GL_PROJECTION_MATRIX : GL_MODELVIEW_MATRIX; }

  void noteChange() {
    current().changedSincePush = true;
    current().newState = true;
  }

  bool compareCurrent() {
    ++totals_.matrices;
    const Mat16 mesa = mesaMatrix(currentGetter());
    if (matchesCounted(mesa.data(), current().top().data(), 16)) return true;
    ADD_FAILURE() << "matrix differs after: " << log_ << "\n mesa  " << describe(mesa.data(), 16) << "\n fixed "
                  << describe(current().top().data(), 16);
    return false;
  }

  void record(const std::string& what) { log_ += what + "; "; }
  bool matchesCounted(const float* mesa, const float* fixed, int n) {
    for (int i = 0; i < n; ++i) totals_.nanEntries += (std::isnan(mesa[i]) && std::isnan(fixed[i])) ? 1 : 0;
    return sameValues(mesa, fixed, n);
  }
  static std::string f(float v) { return hexFloat(v); }

  bool rotate() {
    static constexpr float kAngles[] = {90, -90, 180, 45, 30, 360, 720, -270, 1e-30F, 1e-3F, 0, -0.0F};
    const float angle = rnd_.chance(0.4) ? kAngles[rnd_.below(12)] : rnd_.uniform(-400, 400);
    float axis[3];
    switch (rnd_.below(6)) {
      case 0:
      case 1: {  // along a coordinate axis, with +-0 elsewhere
        const int a = rnd_.below(3);
        for (float& v : axis) v = rnd_.chance(0.5) ? 0.0F : -0.0F;
        axis[a] = rnd_.chance(0.5) ? rnd_.uniform(0.1, 5) : -rnd_.uniform(0.1, 5);
        break;
      }
      case 2: {  // around the degenerate-axis threshold |axis| = 1e-4
        const float c = rnd_.uniform(4e-5, 8e-5);
        axis[0] = c, axis[1] = -c, axis[2] = c;
        break;
      }
      case 3: {  // one exact zero component
        for (float& v : axis) v = rnd_.uniform(-2, 2);
        axis[rnd_.below(3)] = 0;
        break;
      }
      default:
        for (float& v : axis) v = rnd_.coordinate();
    }
    if (rnd_.chance(0.3)) {
      // Double entry point: Mesa converts every argument to float first.
      const double da = static_cast<double>(angle) + rnd_.uniformDouble(-1e-6, 1e-6);
      glRotated(da, axis[0], axis[1], axis[2]);
      current().top().rotate(static_cast<float>(da), axis[0], axis[1], axis[2]);
      record("glRotated(" + f(static_cast<float>(da)) + "," + f(axis[0]) + "," + f(axis[1]) + "," + f(axis[2]) + ")");
    } else {
      glRotatef(angle, axis[0], axis[1], axis[2]);
      current().top().rotate(angle, axis[0], axis[1], axis[2]);
      record("glRotatef(" + f(angle) + "," + f(axis[0]) + "," + f(axis[1]) + "," + f(axis[2]) + ")");
    }
    if (angle != 0.0F) noteChange();
    return compareCurrent();
  }

  bool translate() {
    float x = rnd_.coordinate(), y = rnd_.coordinate(), z = rnd_.coordinate();
    if (rnd_.chance(0.03)) y = rnd_.extreme();
    glTranslatef(x, y, z);
    current().top().translate(x, y, z);
    noteChange();
    record("glTranslatef(" + f(x) + "," + f(y) + "," + f(z) + ")");
    return compareCurrent();
  }

  bool scale() {
    float x = 0, y = 0, z = 0;
    switch (rnd_.below(5)) {
      case 0: x = y = z = rnd_.chance(0.2) ? 1.0F : rnd_.uniform(-3, 3); break;
      case 1:  // within the 1e-8 "uniform" tolerance but not equal
        x = rnd_.uniform(0.01, 0.2);
        y = std::nextafter(x, 1.0F);
        z = x;
        break;
      case 2:  // may be singular or non-finite
        x = rnd_.coordinate(), y = rnd_.coordinate(), z = rnd_.coordinate();
        if (rnd_.chance(0.1)) z = rnd_.extreme();
        break;
      default: x = rnd_.uniform(0.25, 4), y = rnd_.uniform(0.25, 4), z = rnd_.chance(0.3) ? 1.0F : rnd_.uniform(0.25, 4);
    }
    glScalef(x, y, z);
    current().top().scale(x, y, z);
    noteChange();
    record("glScalef(" + f(x) + "," + f(y) + "," + f(z) + ")");
    return compareCurrent();
  }

  bool frustum() {
    const float l = rnd_.uniform(-3, 3);
    const float width = rnd_.uniform(0.1, 4);
    const float r = rnd_.chance(0.5) ? -l : l + (rnd_.chance(0.8) ? width : -width);
    const float b = rnd_.uniform(-3, 3);
    const float t = b + rnd_.uniform(0.1, 4);
    const float n = rnd_.chance(0.3) ? 1.0F : rnd_.uniform(0.01, 10);
    const float fa = rnd_.chance(0.5) ? n + rnd_.uniform(0.5, 500) : rnd_.uniform(0.001, 0.009);
    if (l == r || n == fa) return true;  // Mesa would reject the call; the generator just skips it
    glFrustum(l, r, b, t, n, fa);
    current().top().frustum(l, r, b, t, n, fa);
    noteChange();
    record("glFrustum(" + f(l) + "," + f(r) + "," + f(b) + "," + f(t) + "," + f(n) + "," + f(fa) + ")");
    return compareCurrent();
  }

  bool ortho() {
    const float l = rnd_.coordinate(), r = rnd_.coordinate();
    const float b = rnd_.uniform(-10, 10), t = rnd_.uniform(-10, 10);
    const float n = rnd_.uniform(-10, 10), fa = rnd_.chance(0.2) ? -n : rnd_.uniform(-100, 100);
    if (l == r || b == t || n == fa) return true;
    glOrtho(l, r, b, t, n, fa);
    current().top().ortho(l, r, b, t, n, fa);
    noteChange();
    record("glOrtho(" + f(l) + "," + f(r) + "," + f(b) + "," + f(t) + "," + f(n) + "," + f(fa) + ")");
    return compareCurrent();
  }

  // Matrices that hit each classification branch (and the no-op paths).
  Mat16 randomMatrix() {
    Mat16 m{};
    for (float& v : m) v = rnd_.matrixEntry();
    switch (rnd_.below(12)) {
      case 0: break;  // dense, projective
      case 10:  // occasionally a few extreme entries (they poison the matrix until a reload)
        if (rnd_.chance(0.7)) break;
        for (int i = 0, n = 1 + rnd_.below(3); i < n; ++i) m[static_cast<size_t>(rnd_.below(16))] = rnd_.extreme();
        if (rnd_.chance(0.5)) m[3] = m[7] = m[11] = 0, m[15] = 1;
        break;
      case 1: m[3] = m[7] = m[11] = 0, m[15] = 1; break;  // affine
      case 2:  // perspective pattern
        m[4] = m[12] = m[1] = m[13] = m[2] = m[6] = m[3] = m[7] = m[15] = 0;
        m[11] = -1;
        break;
      case 3:  // diagonal + translation, sometimes 2D (m[10] = 1, m[14] = 0)
        m = Mat16{rnd_.uniform(-3, 3), 0, 0, 0, 0, rnd_.uniform(-3, 3), 0, 0, 0, 0, 1, 0, rnd_.coordinate(),
                  rnd_.coordinate(), 0, 1};
        if (rnd_.chance(0.5)) m[10] = rnd_.uniform(-3, 3), m[14] = rnd_.coordinate();
        if (rnd_.chance(0.3)) m[0] = m[5] = m[10];
        break;
      case 4: {  // signed permutation: exact rotation or reflection
        const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
        const int* p = perms[rnd_.below(6)];
        m = Mat16{};
        for (int c = 0; c < 3; ++c) m[static_cast<size_t>(c * 4 + p[c])] = rnd_.chance(0.5) ? 1.0F : -1.0F;
        m[15] = 1;
        if (rnd_.chance(0.5)) m[12] = rnd_.coordinate(), m[13] = rnd_.coordinate(), m[14] = rnd_.coordinate();
        break;
      }
      case 5: std::memcpy(m.data(), kIdentity, sizeof(kIdentity)); break;  // no-op for glMultMatrix
      case 6:
        std::memcpy(m.data(), kIdentity, sizeof(kIdentity));
        m[rnd_.below(2) ? 4 : 1] = -0.0F;  // equal to, but not bitwise, identity
        break;
      case 7: std::memcpy(m.data(), current().top().data(), sizeof(float) * 16); break;  // no-op for glLoadMatrix
      case 8: {  // singular: two equal columns
        const int a = rnd_.below(4), b = (a + 1 + rnd_.below(3)) % 4;
        for (int r = 0; r < 4; ++r) m[static_cast<size_t>(b * 4 + r)] = m[static_cast<size_t>(a * 4 + r)];
        break;
      }
      case 9: {  // a slightly perturbed rotation (within the classification tolerance)
        Matrix rot;
        const float angle = rnd_.uniform(-180, 180);
        const float ax = rnd_.uniform(-1, 1);
        const float ay = rnd_.uniform(-1, 1);
        rot.rotate(angle, ax, ay, 1);
        std::memcpy(m.data(), rot.data(), sizeof(float) * 16);
        const int col = rnd_.below(3);
        const int row = rnd_.below(3);
        m[static_cast<size_t>(col * 4 + row)] += rnd_.chance(0.5) ? 1e-7F : 2e-6F;
        break;
      }
      default: {  // 2D affine
        m[8] = m[9] = m[2] = m[6] = m[14] = m[3] = m[7] = m[11] = 0;
        m[10] = m[15] = 1;
        break;
      }
    }
    return m;
  }

  bool multiply() {
    const Mat16 m = randomMatrix();
    if (rnd_.chance(0.3)) {
      double d[16];
      for (int i = 0; i < 16; ++i) d[i] = static_cast<double>(m[static_cast<size_t>(i)]);
      glMultMatrixd(d);
    } else {
      glMultMatrixf(m.data());
    }
    if (std::memcmp(m.data(), kIdentity, sizeof(kIdentity)) != 0) noteChange();
    current().top().multiply(m.data());
    record("glMultMatrixf(" + describe(m.data(), 16) + ")");
    return compareCurrent();
  }

  bool load() {
    const Mat16 m = randomMatrix();
    if (std::memcmp(m.data(), current().top().data(), sizeof(float) * 16) != 0) noteChange();
    glLoadMatrixf(m.data());
    current().top().load(m.data());
    record("glLoadMatrixf(" + describe(m.data(), 16) + ")");
    return compareCurrent();
  }

  bool loadIdentity() {
    glLoadIdentity();
    current().top().setIdentity();
    noteChange();
    record("glLoadIdentity()");
    return compareCurrent();
  }

  bool push() {
    if (current().entries.size() >= 6) return true;
    glPushMatrix();
    current().top().analyse();  // Mesa analyses the matrix it pushes
    current().entries.push_back(current().top());
    current().changedSincePush = false;
    record("glPushMatrix()");
    return compareCurrent();
  }

  bool pop() {
    if (current().entries.size() <= 1) return true;
    glPopMatrix();
    StackModel& s = current();
    const Matrix popped = s.top();
    s.entries.pop_back();
    if (s.changedSincePush && !popped.sameState(s.top())) s.newState = true;
    s.changedSincePush = true;
    record("glPopMatrix()");
    return compareCurrent();
  }

  bool switchMode() {
    projectionMode_ = !projectionMode_;
    glMatrixMode(projectionMode_ ? GL_PROJECTION : GL_MODELVIEW);
    record(projectionMode_ ? "glMatrixMode(GL_PROJECTION)" : "glMatrixMode(GL_MODELVIEW)");
    return compareCurrent();
  }

  bool compareInverse() {
    float mesa[4][4];
    mesaModelviewInverseProducts(mesa);
    const float* inv = modelview_.top().inverse();  // glClipPlane analyses the modelview
    record("glClipPlane x4");
    ++totals_.inverses;
    ++totals_.inverseKinds[static_cast<int>(modelview_.top().kind())];
    totals_.singularInverses += (modelview_.top().flags() & Matrix::kSingular) ? 1 : 0;
    for (int k = 0; k < 4; ++k) {
      float plane[4] = {0, 0, 0, 0};
      plane[k] = 1;
      float expected[4];
      rowVectorTimes(plane, inv, expected);
      if (!matchesCounted(mesa[k], expected, 4)) {
        ADD_FAILURE() << "inverse differs (unit plane " << k << ") after: " << log_ << "\n mesa  "
                      << describe(mesa[k], 4) << "\n fixed " << describe(expected, 4)
                      << "\n fixed inverse " << describe(inv, 16) << " kind " << static_cast<int>(modelview_.top().kind())
                      << " flags 0x" << std::hex << modelview_.top().flags();
        return false;
      }
    }
    return true;
  }

  bool lightPosition() {
    const float p[4] = {rnd_.coordinate(), rnd_.coordinate(), rnd_.coordinate(), rnd_.chance(0.5) ? 0.0F : rnd_.coordinate()};
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    float mesa[4];
    glGetLightfv(GL_LIGHT0, GL_POSITION, mesa);
    float expected[4];
    modelview_.top().transformPoint(p, expected);
    record("glLightfv(GL_POSITION)");
    ++totals_.lights;
    if (matchesCounted(mesa, expected, 4)) return true;
    ADD_FAILURE() << "light position differs after: " << log_ << "\n mesa  " << describe(mesa, 4) << "\n fixed "
                  << describe(expected, 4);
    return false;
  }

  bool spotDirection() {
    const float d[3] = {rnd_.coordinate(), rnd_.coordinate(), rnd_.coordinate()};
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    modelview_.top().analyse();  // Mesa analyses a stale modelview here (and then ignores the inverse)
    float mesa[3];
    glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, mesa);
    float expected[3];
    modelview_.top().transformDirection(d, expected);
    record("glLightfv(GL_SPOT_DIRECTION)");
    ++totals_.lights;
    if (matchesCounted(mesa, expected, 3)) return true;
    ADD_FAILURE() << "spot direction differs after: " << log_ << "\n mesa  " << describe(mesa, 3) << "\n fixed "
                  << describe(expected, 3);
    return false;
  }

  // Draw-time validation: Mesa analyses the modelview if it changed and forms
  // Projection * Modelview only when either changed (the old product survives
  // otherwise, even if an analysis changed an input's classification since).
  bool compareProduct() {
    if (modelview_.newState || projection_.newState) {
      if (modelview_.newState) modelview_.top().analyse();
      product_ = Matrix::product(projection_.top(), modelview_.top());
      modelview_.newState = projection_.newState = false;
    }
    const Mat16 mesa = mesa_.readModelViewProjection();
    record("draw");
    ++totals_.products;
    if (matchesCounted(mesa.data(), product_.data(), 16)) return true;
    ADD_FAILURE() << "MVP differs after: " << log_ << "\n mesa  " << describe(mesa.data(), 16) << "\n fixed "
                  << describe(product_.data(), 16);
    return false;
  }

  // Keeps entries in a sane range (repeated scaling would overflow).
  bool keepBounded() {
    float biggest = 0;
    bool finite = true;
    for (int i = 0; i < 16; ++i) {
      biggest = std::fmax(biggest, std::fabs(current().top().data()[i]));
      finite = finite && std::isfinite(current().top().data()[i]);
    }
    if (finite && biggest < 1e6F && biggest > 1e-6F) return true;
    return loadIdentity();
  }

  Random& rnd_;
  MesaContext& mesa_;
  bool checkProduct_;
  bool projectionMode_ = false;
  StackModel modelview_;
  StackModel projection_;
  Matrix product_;
  std::string log_;
  RunTotals totals_;
};



RunTotals runSequences(std::uint64_t seed, int sequences, int stepsPerSequence, bool checkProduct) {
  Random rnd(seed);
  RunTotals totals;
  for (int s = 0; s < sequences; ++s) {
    MesaContext mesa;  // fresh context: Mesa's hidden classification starts from scratch too
    if (!mesa.ok()) {
      ADD_FAILURE() << "OSMesa context setup failed";
      return totals;
    }
    LockstepRun run(rnd, mesa, checkProduct);
    bool ok = true;
    for (int i = 0; i < stepsPerSequence && ok; ++i) ok = run.step();
    if (ok) ok = run.finish();
    totals.add(run.totals());
    if (!ok) {
      ADD_FAILURE() << "sequence " << s << " (seed " << seed << ") diverged";
      return totals;
    }
    ++totals.sequences;
  }
  return totals;
}

void report(const RunTotals& t) {
  std::printf("[   info   ] %d sequences matched; compared %d matrices, %d inverses, %d light vectors, %d MVPs "
              "(%d NaN entries compared as NaN only)\n",
              t.sequences, t.matrices, t.inverses, t.lights, t.products, t.nanEntries);
  std::printf("[   info   ] inverse checks by kind: general %d, identity %d, 3d-no-rot %d, perspective %d, 2d %d, "
              "2d-no-rot %d, 3d %d; singular %d\n",
              t.inverseKinds[0], t.inverseKinds[1], t.inverseKinds[2], t.inverseKinds[3], t.inverseKinds[4],
              t.inverseKinds[5], t.inverseKinds[6], t.singularInverses);
}

TEST(MatrixVsMesa, RandomSequencesBitExact) {
  const RunTotals totals = runSequences(20240611, 3000, 40, /*checkProduct=*/false);
  EXPECT_EQ(totals.sequences, 3000);
  report(totals);
}

TEST(MatrixVsMesa, RandomSequencesWithDrawsBitExact) {
  // Fewer, longer runs: a context with vertex programs costs far more to set
  // up than the calls themselves.
  const RunTotals totals = runSequences(777, 100, 600, /*checkProduct=*/true);
  EXPECT_EQ(totals.sequences, 100);
  report(totals);
}

// ---------------------------------------------------------------------------
// Targeted reference behaviours, each checked against Mesa.
class MesaQuirks : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(mesa_.ok()); }

  void expectInverseMatches(Matrix& model, const char* what) {
    float mesa[4][4];
    mesaModelviewInverseProducts(mesa);
    const float* inv = model.inverse();
    for (int k = 0; k < 4; ++k) {
      float plane[4] = {0, 0, 0, 0};
      plane[k] = 1;
      float expected[4];
      rowVectorTimes(plane, inv, expected);
      EXPECT_TRUE(sameBits(mesa[k], expected, 4))
          << what << " plane " << k << "\n mesa  " << describe(mesa[k], 4) << "\n fixed " << describe(expected, 4);
    }
  }

  MesaContext mesa_;
};

TEST_F(MesaQuirks, LoadIdentityKeepsClassificationBits) {
  // After glScalef(1,2,3) the general-scale bit survives glLoadIdentity, so a
  // following rotation is inverted with the adjugate instead of a transpose.
  Matrix model;
  glScalef(1, 2, 3);
  model.scale(1, 2, 3);
  glLoadIdentity();
  model.setIdentity();
  EXPECT_TRUE(model.isGeneralScale());
  glRotatef(33, 0.3F, 0.4F, 0.5F);
  model.rotate(33, 0.3F, 0.4F, 0.5F);
  expectInverseMatches(model, "rotation after stale general scale");
  EXPECT_EQ(model.kind(), Matrix::Kind::Affine3D);
  EXPECT_FALSE(model.isLengthPreserving());  // stale bit: Mesa would light in eye space here
}

TEST_F(MesaQuirks, SingularBitSurvivesUntilNextSuccessfulInverse) {
  Matrix model;
  glScalef(0, 1, 1);
  model.scale(0, 1, 1);
  expectInverseMatches(model, "singular scale");
  EXPECT_TRUE(model.flags() & Matrix::kSingular);
  EXPECT_TRUE(sameBits(model.storedInverse(), kIdentity, 16));  // failure leaves the identity
  glLoadIdentity();
  model.setIdentity();
  EXPECT_TRUE(model.flags() & Matrix::kSingular);
  glTranslatef(1, 2, 3);
  model.translate(1, 2, 3);
  expectInverseMatches(model, "translation after singular");
  EXPECT_EQ(model.kind(), Matrix::Kind::General);  // the singular bit forces the 4x4 path
  EXPECT_FALSE(model.flags() & Matrix::kSingular);
}

TEST_F(MesaQuirks, AffineInverseKeepsPreviousBottomRow) {
  Matrix model;
  const float general[16] = {1, 2, 0, 0.5F, 0, 1, 3, 0.25F, 1, 0, 1, 0.125F, 0, 1, 0, 2};
  glLoadMatrixf(general);
  model.load(general);
  expectInverseMatches(model, "general");
  const float rotation[16] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};
  glLoadMatrixf(rotation);
  model.load(rotation);
  expectInverseMatches(model, "rotation after general");
  const float* inv = model.storedInverse();
  EXPECT_FALSE(inv[3] == 0.0F && inv[7] == 0.0F && inv[11] == 0.0F && inv[15] == 1.0F)
      << "bottom row should be the stale one: " << describe(inv, 16);
}

TEST_F(MesaQuirks, NoOpCallsLeaveClassificationAlone) {
  Matrix model;
  glScalef(2, 3, 4);
  model.scale(2, 3, 4);
  model.analyse();
  const Matrix before = model;
  model.load(model.data());      // bitwise equal content
  model.multiply(kIdentity);     // bitwise identity
  model.rotate(0, 1, 0, 0);      // zero angle
  model.rotate(45, 0, 0, 0);     // zero axis
  model.rotate(45, 5e-5F, 5e-5F, 5e-5F);  // |axis| <= 1e-4
  EXPECT_TRUE(model.sameState(before));
  EXPECT_FALSE(model.isDirty());
}

TEST_F(MesaQuirks, ProductIsFormedOnlyWhenAMatrixChanged) {
  // P = translate(0.5, 0, 0) loaded as floats (classified "projective" until
  // analysed); MV a rotation whose first column is (-0, -1, -0). With P
  // unanalysed the product takes the full 4x4 path and MVP[0] = (-0) + 0.5*0 = +0;
  // with both affine the short path leaves -0.
  const float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5F, 0, 0, 1};
  const float modelview[16] = {-0.0F, -1, -0.0F, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  Matrix p, mv;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(projection);
  p.load(projection);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(modelview);
  mv.load(modelview);

  mv.analyse();  // draw-time validation analyses the changed modelview only
  const Matrix first = Matrix::product(p, mv);
  EXPECT_TRUE(sameBits(mesa_.readModelViewProjection().data(), first.data(), 16));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(first.data()[0]), 0u);

  // glPushMatrix analyses P, glPopMatrix restores an identical copy: no state
  // change, so Mesa keeps the old product although P's classification changed.
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glPopMatrix();
  p.analyse();
  glMatrixMode(GL_MODELVIEW);
  EXPECT_TRUE(sameBits(mesa_.readModelViewProjection().data(), first.data(), 16));
  const Matrix recomputed = Matrix::product(p, mv);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(recomputed.data()[0]), 0x80000000u);  // would be wrong here

  // A real modelview change makes Mesa form the product again, now with P's new bits.
  glTranslatef(0, 0, 0);
  mv.translate(0, 0, 0);
  mv.analyse();
  const Matrix third = Matrix::product(p, mv);
  EXPECT_TRUE(sameBits(mesa_.readModelViewProjection().data(), third.data(), 16));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(third.data()[0]), 0x80000000u);
}

// ---------------------------------------------------------------------------
// Inverse properties, independent of Mesa.

// Independent inverse in double (Gauss-Jordan with full pivoting).
bool invertInDouble(const float* in, double out[16]) {
  double a[4][8];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      a[r][c] = in[c * 4 + r];
      a[r][4 + c] = r == c ? 1 : 0;
    }
  }
  for (int p = 0; p < 4; ++p) {
    int best = p;
    for (int r = p + 1; r < 4; ++r)
      if (std::fabs(a[r][p]) > std::fabs(a[best][p])) best = r;
    if (a[best][p] == 0) return false;
    for (int c = 0; c < 8; ++c) std::swap(a[p][c], a[best][c]);
    const double d = a[p][p];
    for (double& v : a[p]) v /= d;
    for (int r = 0; r < 4; ++r) {
      if (r == p) continue;
      const double k = a[r][p];
      for (int c = 0; c < 8; ++c) a[r][c] -= k * a[p][c];
    }
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c * 4 + r] = a[r][4 + c];
  return true;
}

double infNorm(const double* m) {
  double best = 0;
  for (int r = 0; r < 4; ++r) {
    double sum = 0;
    for (int c = 0; c < 4; ++c) sum += std::fabs(m[c * 4 + r]);
    best = std::fmax(best, sum);
  }
  return best;
}

// Builds well-conditioned matrices of every kind through the public API.
// (Random draws go into named locals first: argument evaluation order is
// unspecified and would make the cases compiler dependent.)
Matrix randomWellConditioned(Random& rnd, int kind) {
  float v[6];
  for (float& x : v) x = rnd.uniform(-1, 1);
  const float angle = rnd.uniform(-180, 180);
  Matrix m;
  switch (kind) {
    case 0: m.rotate(angle, v[0], v[1], v[2]); break;
    case 1:
      m.translate(10 * v[3], 10 * v[4], 10 * v[5]);
      m.rotate(angle, v[0], v[1], v[2]);
      break;
    case 2: {
      const float s = 1.25F + 0.75F * v[0];
      m.rotate(angle, 0, 0, 1);
      m.scale(s, s, s);
      m.translate(10 * v[1], 10 * v[2], 0);
      break;
    }
    case 3:
      m.scale(1.25F + 0.75F * v[0], 1.25F + 0.75F * v[1], 1.25F + 0.75F * v[2]);
      m.translate(1, -2, 3);
      break;
    case 4:
      m.scale(1.25F + 0.75F * v[0], 1.25F + 0.75F * v[1], 1);
      m.translate(5 * v[2], 5 * v[3], 0);
      break;
    case 5:
      m.frustum(-1, 1, -0.75F, 0.75F, 1.25F + 0.75F * v[0], 12.5F + 7.5F * v[1]);
      m.rotate(angle, 1, 1, 0);
      break;
    case 6:
      m.ortho(-2, 3, -1, 4, -5, 5);
      m.rotate(angle, 0.2F, -1, 0.4F);
      break;
    default: {
      float g[16];
      for (float& x : g) x = rnd.uniform(-1, 1);
      for (int i = 0; i < 4; ++i) g[i * 5] += 3;  // diagonally dominant
      m.load(g);
      break;
    }
  }
  return m;
}

TEST(MatrixInverse, AgreesWithDoublePrecisionWithinConditionBound) {
  // Backward-stable inversion in float has a forward error of order
  // c * n * u * kappa(A) * ||A^-1|| (Higham, Accuracy and Stability, ch. 14),
  // n = 4, u = 2^-24, kappa the infinity-norm condition number computed here in
  // double. For the small Gauss-Jordan / adjugate routines c = 8 covers the
  // partial-pivoting growth factor (<= 2^(n-1) = 8) with room; every case is
  // well conditioned (kappa < 1e3), so the bound is still tight (~5e-4 relative
  // at worst), while any wrong operation or branch would be off by O(1).
  Random rnd(99);
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    Matrix m = randomWellConditioned(rnd, i % 8);
    const float* inv = m.inverse();
    double ref[16];
    ASSERT_TRUE(invertInDouble(m.data(), ref));
    double a[16];
    for (int k = 0; k < 16; ++k) a[k] = m.data()[k];
    const double kappa = infNorm(a) * infNorm(ref);
    ASSERT_LT(kappa, 1e3) << "generator produced an ill-conditioned case";
    const double bound = 8.0 * 4.0 * 0x1.0p-24 * kappa * infNorm(ref);
    for (int k = 0; k < 16; ++k) {
      ASSERT_LE(std::fabs(inv[k] - ref[k]), bound)
          << "case " << i << " entry " << k << " kind " << static_cast<int>(m.kind()) << "\n inv "
          << describe(inv, 16);
    }
    // Residual A * inv - I under the same bound (scaled by ||A||).
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        double sum = 0;
        for (int k = 0; k < 4; ++k) sum += a[k * 4 + r] * static_cast<double>(inv[c * 4 + k]);
        ASSERT_LE(std::fabs(sum - (r == c ? 1.0 : 0.0)), bound * infNorm(a)) << "case " << i;
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, 4000);
}

TEST(MatrixInverse, RotationInverseIsExactTranspose) {
  Random rnd(5);
  for (int i = 0; i < 500; ++i) {
    Matrix m;
    const float angle = rnd.uniform(-360, 360);
    const float x = rnd.uniform(-1, 1), y = rnd.uniform(-1, 1), z = rnd.uniform(0.1, 1);
    m.rotate(angle, x, y, z);
    const float* inv = m.inverse();
    ASSERT_EQ(m.kind(), Matrix::Kind::Affine3D);
    ASSERT_TRUE(m.isLengthPreserving());
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(std::bit_cast<std::uint32_t>(inv[c * 4 + r]), std::bit_cast<std::uint32_t>(m.data()[r * 4 + c]));
    for (int r = 0; r < 3; ++r) EXPECT_EQ(std::bit_cast<std::uint32_t>(inv[12 + r]), 0u);  // +0, not computed
    EXPECT_EQ(inv[15], 1.0F);
  }
}

TEST(MatrixInverse, DiagonalInversesAreExactReciprocals) {
  Matrix s3;
  s3.scale(2, 2, 2);
  EXPECT_EQ(s3.inverse()[0], 0.5F);
  EXPECT_EQ(s3.kind(), Matrix::Kind::NoRotation3D);
  EXPECT_EQ(s3.inverse()[10], 0.5F);

  Matrix s2;
  s2.translate(3, 5, 0);
  s2.scale(4, 8, 1);
  const float* inv = s2.inverse();
  EXPECT_EQ(s2.kind(), Matrix::Kind::NoRotation2D);
  EXPECT_EQ(inv[0], 0.25F);
  EXPECT_EQ(inv[5], 0.125F);
  EXPECT_EQ(inv[12], -0.75F);  // m = T * S, so the inverse translation is -(3 / 4)
  EXPECT_EQ(inv[13], -0.625F);
  EXPECT_EQ(inv[14], 0.0F);
}

TEST(MatrixInverse, FailureLeavesIdentityAndMarksSingular) {
  Matrix m;
  const float singular[16] = {1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 1, 5, 1, 2, 0};
  m.load(singular);
  EXPECT_TRUE(sameBits(m.inverse(), kIdentity, 16));
  EXPECT_TRUE(m.flags() & Matrix::kSingular);
  EXPECT_FALSE(m.isLengthPreserving());
}

// ---------------------------------------------------------------------------
// Classification, products, helpers.

TEST(MatrixClassification, FromCallsAndFromScratch) {
  Matrix fresh;
  EXPECT_TRUE(fresh.isIdentity());
  EXPECT_FALSE(fresh.isDirty());
  EXPECT_TRUE(fresh.isLengthPreserving());

  Matrix rot;
  rot.rotate(30, 0, 0, 1);
  EXPECT_TRUE(rot.isDirty());
  rot.analyse();
  EXPECT_EQ(rot.kind(), Matrix::Kind::Affine2D);
  EXPECT_TRUE(rot.hasRotation());
  EXPECT_TRUE(rot.isLengthPreserving());

  Matrix loaded;
  loaded.load(rot.data());  // same floats, but classified from scratch
  loaded.analyse();
  EXPECT_EQ(loaded.kind(), Matrix::Kind::Affine2D);
  EXPECT_EQ(loaded.flags() & 0xff, Matrix::kRotation);

  Matrix uniform;
  uniform.scale(3, 3, 3);
  uniform.rotate(10, 1, 2, 3);
  uniform.analyse();
  EXPECT_FALSE(uniform.isLengthPreserving());
  EXPECT_EQ(uniform.kind(), Matrix::Kind::Affine3D);

  Matrix persp;
  persp.frustum(-1, 1, -1, 1, 1, 10);
  persp.analyse();
  EXPECT_EQ(persp.kind(), Matrix::Kind::Perspective);
  Matrix perspLoaded;
  perspLoaded.load(persp.data());
  perspLoaded.analyse();
  EXPECT_EQ(perspLoaded.kind(), Matrix::Kind::Perspective);
  EXPECT_TRUE(perspLoaded.flags() & Matrix::kProjective);

  Matrix general;
  const float g[16] = {1, 0, 0, 0.5F, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  general.load(g);
  general.analyse();
  EXPECT_TRUE(general.isGeneral());
}

TEST(MatrixProduct, FlagUnionAndAffineShortcut) {
  Matrix projection;
  projection.ortho(-1, 1, -1, 1, -1, 1);
  Matrix modelview;
  modelview.rotate(20, 1, 1, 1);
  modelview.analyse();
  const Matrix mvp = Matrix::product(projection, modelview);
  EXPECT_EQ(mvp.flags() & 0xff, Matrix::kGeneralScale | Matrix::kTranslation | Matrix::kRotation);
  EXPECT_TRUE(mvp.flags() & Matrix::kStaleKind);
  EXPECT_TRUE(mvp.flags() & Matrix::kStaleInverse);
  // Affine shortcut: bottom row written as exact 0 0 0 1.
  EXPECT_EQ(std::bit_cast<std::uint32_t>(mvp.data()[3]), 0u);
  EXPECT_EQ(mvp.data()[15], 1.0F);

  // Left-to-right sums with no fusion.
  Matrix persp;
  persp.frustum(-1, 1, -1, 1, 1, 100);
  const Matrix full = Matrix::product(persp, modelview);
  const float* a = persp.data();
  const float* b = modelview.data();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      float expect = a[r] * b[c * 4];
      expect = expect + a[4 + r] * b[c * 4 + 1];
      expect = expect + a[8 + r] * b[c * 4 + 2];
      expect = expect + a[12 + r] * b[c * 4 + 3];
      EXPECT_EQ(std::bit_cast<std::uint32_t>(full.data()[c * 4 + r]), std::bit_cast<std::uint32_t>(expect));
    }
  }
  // A stale "classify from scratch" bit propagates into the product.
  Matrix loaded;
  loaded.load(a);
  EXPECT_TRUE(Matrix::product(loaded, modelview).flags() & Matrix::kStaleFlags);
}

TEST(MatrixHelpers, VectorTransformsUseReferenceOrder) {
  Matrix m;
  m.rotate(37, 1, 2, 3);
  m.translate(0.1F, 0.2F, 0.3F);
  m.scale(1.5F, 0.5F, 2);
  const float* d = m.data();
  const float p[4] = {0.3F, -1.7F, 2.9F, 0.6F};
  float q[4];
  m.transformPoint(p, q);
  for (int i = 0; i < 4; ++i) {
    float e = d[i] * p[0];
    e = e + d[4 + i] * p[1];
    e = e + d[8 + i] * p[2];
    e = e + d[12 + i] * p[3];
    EXPECT_EQ(std::bit_cast<std::uint32_t>(q[i]), std::bit_cast<std::uint32_t>(e));
  }
  float n[3];
  Matrix::transformNormal(p, d, n);
  for (int j = 0; j < 3; ++j) {
    float e = p[0] * d[4 * j];
    e = e + p[1] * d[4 * j + 1];
    e = e + p[2] * d[4 * j + 2];
    EXPECT_EQ(std::bit_cast<std::uint32_t>(n[j]), std::bit_cast<std::uint32_t>(e));
  }
  float aliased[4] = {p[0], p[1], p[2], p[3]};
  m.transformPoint(aliased, aliased);
  EXPECT_TRUE(sameBits(aliased, q, 4));
}

TEST(MatrixHelpers, ModelviewInverseScale) {
  Matrix rot;
  rot.rotate(50, 1, 1, 0);
  rot.translate(1, 2, 3);
  EXPECT_EQ(fgl::modelviewInverseScale(rot, true), 1.0F);
  EXPECT_EQ(fgl::modelviewInverseScale(rot, false), 1.0F);

  Matrix scaled;
  scaled.scale(4, 4, 4);  // inverse row 2 = (0, 0, 0.25): f = 1/16
  EXPECT_EQ(fgl::modelviewInverseScale(scaled, true), 4.0F);
  EXPECT_EQ(fgl::modelviewInverseScale(scaled, false), 0.25F);

  Matrix huge;
  huge.scale(1e7F, 1e7F, 1e7F);  // f = 1e-14 < 1e-12 -> treated as 1
  EXPECT_EQ(fgl::modelviewInverseScale(huge, true), 1.0F);

  Matrix general;
  general.scale(1, 2, 3);
  general.rotate(30, 1, 0, 0);
  const float* inv = general.inverse();
  const float f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10];
  EXPECT_EQ(fgl::modelviewInverseScale(general, true), 1.0F / std::sqrt(f));
  EXPECT_EQ(fgl::modelviewInverseScale(general, false), std::sqrt(f));
}

TEST(MatrixHelpers, EqualityIsBitwiseOnData) {
  Matrix a, b;
  EXPECT_TRUE(a == b);
  b.scale(1, 1, 1);  // same floats, different classification
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a.sameState(b));
  float negZero[16];
  std::memcpy(negZero, kIdentity, sizeof(negZero));
  negZero[4] = -0.0F;
  b.load(negZero);
  EXPECT_FALSE(a == b);
}

}  // namespace
