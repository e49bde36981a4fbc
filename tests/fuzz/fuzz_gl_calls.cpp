// libFuzzer target: decodes its input (fuzz_input.hpp) into a sequence of GL
// calls with arbitrary arguments, made through the gl* C entry points of
// fixedgl's libGL on a fresh fgl::Context per input.
//
// Contract under test: whatever the arguments, fixedgl never crashes, never
// reads or writes memory the GL rules do not allow it to touch, never hits
// undefined behaviour, and reports bad input as GL errors.
//
// Memory the fuzzer hands to GL is sized exactly as the GL rules say it must
// be (arrays for glLightfv/glGet*, the glReadPixels destination from the pack
// state, the caller's colour buffer, index buffers), each a separate heap
// block, so AddressSanitizer catches any access past it. Client vertex arrays
// point into one arena the fuzzer owns; before every draw the fuzzer reads the
// engine's own array state and checks that every element the draw is allowed
// to fetch lies inside the arena (otherwise the draw is not made: it would be
// the program's error, not fixedgl's). Counts, strides and indices are still
// extreme: "the largest count that fits" ends the last element exactly at the
// end of the arena, so any over-read is caught.
//
// Work per input is bounded (vertices x framebuffer pixels, read-back bytes),
// so one execution stays in the milliseconds while single draws still reach
// 100 000 vertices on small framebuffers.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "core/engine.hpp"  // Engine::state(): the array and pack state the engine will actually use
#include "fixedgl/context.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace fglfuzz;

constexpr int64_t kPixelVertexBudget = int64_t(1) << 24;  // sum over vertices of max(framebuffer pixels, 128)
constexpr int64_t kMinVertexCost = 128;                    // so 100 000-vertex draws need a framebuffer of <= 167 pixels
constexpr int64_t kMaxVerticesPerInput = 150000;
constexpr int kMaxBurstVertices = 100000;
constexpr int64_t kMaxReadBytes = int64_t(8) << 20;
constexpr int kMaxFramebufferDim = 2048;
constexpr int kMaxOps = 4096;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_gl_calls: invariant violated: %s\n", what);
  std::abort();
}

// An exactly sized heap block (new T[n], so n == 0 is a real zero-byte block).
template <class T>
struct Block {
  std::unique_ptr<T[]> p;
  size_t n;
  explicit Block(size_t count) : p(new T[count]()), n(count) {}
  Block(size_t count, bool /*uninitialised*/) : p(new T[count]), n(count) {}  // the caller fills it
  T* get() { return p.get(); }
};

uint32_t xorshift(uint32_t& s) {
  s ^= s << 13;
  s ^= s >> 17;
  s ^= s << 5;
  return s;
}
float unit(uint32_t& s) { return static_cast<float>(xorshift(s) >> 8) * (1.0f / 16777216.0f); }  // [0, 1)
float signedUnit(uint32_t& s) { return unit(s) * 2.0f - 1.0f; }                                   // [-1, 1)

int componentBytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

class Session {
 public:
  explicit Session(Reader& in) : in_(in) {
    rng_ = 0x9e3779b9u ^ in_.u32();
    if (rng_ == 0) rng_ = 1;
    const uint8_t arenaSel = in_.u8();
    static constexpr size_t kArenaSizes[] = {64, 1024, 65536, 65536, 1 << 21};
    arenaSize_ = kArenaSizes[arenaSel % 5];  // allocated and filled at first use
    arenaStyle_ = static_cast<uint8_t>(arenaSel >> 4);
    const uint8_t options = in_.u8();  // (separate statements: argument evaluation order is unspecified)
    const int w = smallDim();
    const int h = smallDim();
    createContext(options, w, h);
  }

  ~Session() {
    // The context flushes into the caller's buffer when released: it goes first.
    ctx_.reset();
    surface_.reset();
  }

  void run() {
    static const bool trace = std::getenv("FUZZ_GL_TRACE") != nullptr;  // prints the decoded commands
    for (int n = 0; n < kMaxOps && !in_.empty(); ++n) {
      const Op op = static_cast<Op>(in_.u8() % kOpCount);
      if (trace) std::fprintf(stderr, "fuzz_gl_calls: op %d (%zu bytes left), surface %dx%d\n", op, in_.remaining(), width_, height_);
      step(op);
      if ((n & 15) == 15) checkInvariants();
    }
    checkInvariants();
    glGetError();
  }

 private:
  // ------------------------------------------------------------ context and surface
  int smallDim() {
    static constexpr int kDims[] = {1, 2, 3, 4, 5, 7, 8, 15, 16, 17, 31, 32, 33, 48, 63, 64, 100, 128};
    const uint8_t s = in_.u8();
    if (s < 200) return kDims[s % countOf(kDims)];
    if (s < 250) return 1 + in_.u8();
    static constexpr int kBig[] = {256, 512, 1023, 1024, 2047, kMaxFramebufferDim};
    return kBig[in_.u8() % countOf(kBig)];
  }
  int resizeDim() {
    const uint8_t s = in_.u8();
    if (s < 16) {
      static constexpr int kOdd[] = {0, -1, 1, 2, std::numeric_limits<int>::min(), 3, 1, 2048};
      return kOdd[s % countOf(kOdd)];
    }
    return smallDim();
  }

  void createContext(uint8_t options, int w, int h) {
    fgl::ContextOptions o;
    static constexpr fgl::Mode kModes[] = {fgl::Mode::Reference, fgl::Mode::Spec, fgl::Mode::Exact, fgl::Mode::Reference};
    o.mode = kModes[options & 3];
    o.specialisedKernels = (options & 4) == 0;
    o.depthBits = (options & 8) ? 0 : 24;
    o.stencilBits = (options & 16) ? 0 : 8;
    ctx_.reset();  // destroys the previous context even while it is current (and inside glBegin)
    ctx_ = std::make_unique<fgl::Context>(o);
    attach(w, h, 0, (options & 32) == 0, (options & 64) != 0);
    ctx_->makeCurrent();
  }

  // Points the context at a new colour buffer: the caller's (exactly the bytes
  // the rows need) or one the context allocates itself.
  void attach(int w, int h, int rowLength, bool yUp, bool callerBuffer) {
    w = std::clamp(w, -1, kMaxFramebufferDim);
    h = std::clamp(h, -1, kMaxFramebufferDim);
    std::unique_ptr<Block<uint8_t>> surface;
    void* buffer = nullptr;
    if (callerBuffer) {
      const int64_t rl = rowLength > 0 ? rowLength : w;
      const int64_t bytes = (w > 0 && h > 0) ? ((int64_t(h) - 1) * rl + w) * 4 : 0;
      surface = std::make_unique<Block<uint8_t>>(static_cast<size_t>(bytes));
      std::memset(surface->get(), 0xa5, surface->n);
      buffer = surface->get();
    }
    ctx_->attachColorBuffer(buffer, w, h, rowLength, yUp);  // draws anything pending into the old buffer first
    surface_ = std::move(surface);
    width_ = std::max(0, w);
    height_ = std::max(0, h);
  }

  void resize() {
    const int w = std::max(resizeDim(), -1), h = std::max(resizeDim(), -1);
    const uint8_t sel = in_.u8();
    const bool callerBuffer = (sel & 0x80) != 0;
    int rowLength = 0;
    switch (sel % 6) {
      case 1: rowLength = w; break;
      case 2: rowLength = w + 1 + (sel >> 3); break;
      case 3: rowLength = 2 * w; break;
      case 4: rowLength = std::max(1, w / 2); break;  // shorter than the width
      case 5: rowLength = callerBuffer ? -(sel >> 3) : std::numeric_limits<int>::max(); break;  // owned: ignored
      default: break;
    }
    if (callerBuffer) rowLength = std::min(rowLength, 2 * kMaxFramebufferDim);
    attach(w, h, rowLength, (sel & 0x40) == 0, callerBuffer);
    if (in_.flag()) ctx_->makeCurrent();
  }

  // ------------------------------------------------------------ budget
  int64_t vertexCost() const {
    int64_t cost = std::max<int64_t>(int64_t(width_) * height_, kMinVertexCost);
    // A stippled line is walked pixel by pixel across the viewport, on the framebuffer or not.
    const fgl::GLState& st = ctx_->engine().state();
    if (st.raster.lineStippleEnabled) cost = std::max<int64_t>(cost, 4 * (int64_t(st.viewport.width) + st.viewport.height));
    return cost;
  }
  // Clamps a vertex count to what the input's budget still allows.
  int64_t affordVertices(int64_t count) {
    if (count <= 0) return count;
    const int64_t byBudget = (kPixelVertexBudget - pixelVertexUsed_) / vertexCost();
    const int64_t byTotal = kMaxVerticesPerInput - verticesUsed_;
    count = std::max<int64_t>(0, std::min({count, byBudget, byTotal}));
    pixelVertexUsed_ += count * vertexCost();
    verticesUsed_ += count;
    return count;
  }
  bool affordPixels() {  // a clear or another full-surface operation
    if (pixelVertexUsed_ + vertexCost() > kPixelVertexBudget) return false;
    pixelVertexUsed_ += vertexCost();
    return true;
  }

  int vertexCount() {
    const uint8_t s = in_.u8();
    if (s < 160) return s % 17;
    if (s < 240) {
      static constexpr int kCounts[] = {17, 31, 32, 33, 63, 64, 100, 255, 256, 1000, 1023, 1024,
                                        4095, 4096, 4097, 4098, 8192, 12289, 65536, kMaxBurstVertices};
      return kCounts[s % countOf(kCounts)];
    }
    return static_cast<int>(in_.u32() % (kMaxBurstVertices + 1));
  }

  // ------------------------------------------------------------ arena (client arrays)
  Block<uint8_t>& arena() {
    if (!arena_) {
      arena_ = std::make_unique<Block<uint8_t>>(arenaSize_, true);  // every byte is filled below
      fillArena(0, arena_->n, arenaStyle_);
    }
    return *arena_;
  }

  void fillArena(size_t offset, size_t bytes, uint8_t style) {
    uint8_t* a = arena().get();
    bytes = std::min(bytes, arena().n - offset);
    uint32_t s = rng_ | 1u;
    uint8_t* p = a + offset;
    const size_t words = bytes / 4;
    auto fill = [&](auto next) {  // one loop per style (this runs over megabytes)
      for (size_t i = 0; i < words; ++i) {
        const float f = next();
        std::memcpy(p + 4 * i, &f, 4);
      }
    };
    switch (style & 3) {
      case 0: fill([&] { return signedUnit(s) * 2.0f; }); break;                // ordinary coordinates and colours
      case 1: fill([&] { return kFloats[xorshift(s) % kFloatCount]; }); break;  // the interesting values
      case 2: fill([&] { return std::bit_cast<float>(xorshift(s)); }); break;    // any bits
      default: fill([&] { return static_cast<float>(static_cast<int>(xorshift(s) % 64) - 32); }); break;
    }
    std::memcpy(p + 4 * words, &s, bytes % 4);  // (sizes are multiples of 4; a tail gets bits too)
  }

  const uint8_t* arenaPointer() {
    const uint8_t mode = in_.u8();
    if (mode % 5 == 0) return nullptr;
    uint8_t* a = arena().get();
    const size_t n = arena().n;
    switch (mode % 5) {
      case 1: return a + in_.u32() % (n + 1);
      case 2: return a + n - in_.u32() % (n + 1);
      case 3: return a + (in_.u8() % 64) * 4 % (n + 1);  // near the start, aligned
      default: return a;
    }
  }

  struct ArrayView {
    int64_t offset;  // of element 0 from the arena start (may be outside it)
    int64_t stride;
    int64_t bytes;   // of one element
  };

  // The enabled client arrays the engine would fetch from, from its own state.
  // False when one of them is not a layout GL defines (then no draw is made).
  bool enabledArrays(std::vector<ArrayView>& out) {
    out.clear();
    const fgl::ClientArrays& A = ctx_->engine().state().arrays;
    // (No arena yet: no array can point into it, and nothing fits.)
    const auto base = arena_ ? reinterpret_cast<uintptr_t>(arena_->get()) : uintptr_t(0);
    auto add = [&](const fgl::ClientArray& a, int comps, int bytesPerComponent) {
      if (!a.enabled || !a.pointer) return true;
      if (comps < 1 || comps > 4 || bytesPerComponent == 0) return false;
      const int64_t elem = int64_t(comps) * bytesPerComponent;
      const int64_t stride = a.stride != 0 ? a.stride : elem;
      const int64_t offset = static_cast<int64_t>(reinterpret_cast<uintptr_t>(a.pointer) - base);
      out.push_back(ArrayView{offset, stride, elem});
      return true;
    };
    return add(A.vertex, A.vertex.size, componentBytes(A.vertex.type)) &&
           add(A.normal, 3, componentBytes(A.normal.type)) &&
           add(A.color, A.color.size == GL_BGRA ? 4 : A.color.size, componentBytes(A.color.type)) &&
           add(A.texCoord, A.texCoord.size, componentBytes(A.texCoord.type)) && add(A.edgeFlag, 1, 1);
  }

  // Elements lo..hi of every enabled array lie inside the arena.
  bool fits(const std::vector<ArrayView>& views, int64_t lo, int64_t hi) const {
    const int64_t n = arena_ ? static_cast<int64_t>(arena_->n) : 0;
    for (const ArrayView& v : views) {
      for (const int64_t i : {lo, hi}) {
        const int64_t start = v.offset + v.stride * i;
        if (start < 0 || start > n - v.bytes) return false;
      }
    }
    return true;
  }

  // The largest hi >= lo with fits(lo, hi), or lo - 1 when none.
  int64_t maxFitting(const std::vector<ArrayView>& views, int64_t lo) const {
    if (!fits(views, lo, lo)) return lo - 1;
    int64_t good = lo, bad = int64_t(1) << 31;
    while (bad - good > 1) {
      const int64_t mid = good + (bad - good) / 2;
      (fits(views, lo, mid) ? good : bad) = mid;
    }
    return good;
  }

  // ------------------------------------------------------------ immediate mode
  void vertexCall() {
    const uint8_t variant = in_.u8() % 24;
    const int dims = 2 + variant % 3;
    const int type = (variant / 3) % 4;
    const bool vector = variant >= 12;
    if (affordVertices(1) != 1) return;
    switch (type) {
      case 0: {
        Block<GLshort> v(static_cast<size_t>(dims));
        for (int i = 0; i < dims; ++i) v.get()[i] = static_cast<GLshort>(in_.i32());
        if (vector) {
          if (dims == 2) glVertex2sv(v.get()); else if (dims == 3) glVertex3sv(v.get()); else glVertex4sv(v.get());
        } else {
          const GLshort* p = v.get();
          if (dims == 2) glVertex2s(p[0], p[1]); else if (dims == 3) glVertex3s(p[0], p[1], p[2]); else glVertex4s(p[0], p[1], p[2], p[3]);
        }
        break;
      }
      case 1: {
        Block<GLint> v(static_cast<size_t>(dims));
        for (int i = 0; i < dims; ++i) v.get()[i] = in_.i32();
        if (vector) {
          if (dims == 2) glVertex2iv(v.get()); else if (dims == 3) glVertex3iv(v.get()); else glVertex4iv(v.get());
        } else {
          const GLint* p = v.get();
          if (dims == 2) glVertex2i(p[0], p[1]); else if (dims == 3) glVertex3i(p[0], p[1], p[2]); else glVertex4i(p[0], p[1], p[2], p[3]);
        }
        break;
      }
      case 2: {
        Block<GLfloat> v(static_cast<size_t>(dims));
        for (int i = 0; i < dims; ++i) v.get()[i] = in_.f32();
        if (vector) {
          if (dims == 2) glVertex2fv(v.get()); else if (dims == 3) glVertex3fv(v.get()); else glVertex4fv(v.get());
        } else {
          const GLfloat* p = v.get();
          if (dims == 2) glVertex2f(p[0], p[1]); else if (dims == 3) glVertex3f(p[0], p[1], p[2]); else glVertex4f(p[0], p[1], p[2], p[3]);
        }
        break;
      }
      default: {
        Block<GLdouble> v(static_cast<size_t>(dims));
        for (int i = 0; i < dims; ++i) v.get()[i] = in_.f64();
        if (vector) {
          if (dims == 2) glVertex2dv(v.get()); else if (dims == 3) glVertex3dv(v.get()); else glVertex4dv(v.get());
        } else {
          const GLdouble* p = v.get();
          if (dims == 2) glVertex2d(p[0], p[1]); else if (dims == 3) glVertex3d(p[0], p[1], p[2]); else glVertex4d(p[0], p[1], p[2], p[3]);
        }
        break;
      }
    }
  }

  void colorCall() {
    const uint8_t variant = in_.u8() % 32;
    const bool four = variant & 1;
    const bool vector = variant & 2;
    const int type = variant >> 2;  // b ub s us i ui f d
    const size_t n = four ? 4 : 3;
#define FGL_FUZZ_COLOR(T, S, READ)                                                           \
  {                                                                                          \
    Block<T> v(n);                                                                           \
    for (size_t i = 0; i < n; ++i) v.get()[i] = static_cast<T>(READ);                        \
    const T* p = v.get();                                                                    \
    if (vector) {                                                                            \
      if (four) glColor4##S##v(p); else glColor3##S##v(p);                                   \
    } else {                                                                                 \
      if (four) glColor4##S(p[0], p[1], p[2], p[3]); else glColor3##S(p[0], p[1], p[2]);     \
    }                                                                                        \
    break;                                                                                   \
  }
    switch (type) {
      case 0: FGL_FUZZ_COLOR(GLbyte, b, in_.i32())
      case 1: FGL_FUZZ_COLOR(GLubyte, ub, in_.i32())
      case 2: FGL_FUZZ_COLOR(GLshort, s, in_.i32())
      case 3: FGL_FUZZ_COLOR(GLushort, us, in_.i32())
      case 4: FGL_FUZZ_COLOR(GLint, i, in_.i32())
      case 5: FGL_FUZZ_COLOR(GLuint, ui, static_cast<uint32_t>(in_.i32()))
      case 6: FGL_FUZZ_COLOR(GLfloat, f, in_.f32())
      default: FGL_FUZZ_COLOR(GLdouble, d, in_.f64())
    }
#undef FGL_FUZZ_COLOR
  }

  void normalCall() {
    const uint8_t variant = in_.u8() % 10;
    const bool vector = variant & 1;
#define FGL_FUZZ_NORMAL(T, S, READ)                               \
  {                                                               \
    Block<T> v(3);                                                \
    for (size_t i = 0; i < 3; ++i) v.get()[i] = static_cast<T>(READ); \
    const T* p = v.get();                                         \
    if (vector) glNormal3##S##v(p); else glNormal3##S(p[0], p[1], p[2]); \
    break;                                                        \
  }
    switch (variant >> 1) {
      case 0: FGL_FUZZ_NORMAL(GLbyte, b, in_.i32())
      case 1: FGL_FUZZ_NORMAL(GLshort, s, in_.i32())
      case 2: FGL_FUZZ_NORMAL(GLint, i, in_.i32())
      case 3: FGL_FUZZ_NORMAL(GLfloat, f, in_.f32())
      default: FGL_FUZZ_NORMAL(GLdouble, d, in_.f64())
    }
#undef FGL_FUZZ_NORMAL
  }

  void texCoordCall() {
    const uint8_t variant = in_.u8() % 32;
    const int dims = 1 + (variant & 3);
    const bool vector = variant & 4;
#define FGL_FUZZ_TEX(T, S, READ)                                                                   \
  {                                                                                                \
    Block<T> v(static_cast<size_t>(dims));                                                         \
    for (int i = 0; i < dims; ++i) v.get()[i] = static_cast<T>(READ);                              \
    const T* p = v.get();                                                                          \
    if (vector) {                                                                                  \
      if (dims == 1) glTexCoord1##S##v(p); else if (dims == 2) glTexCoord2##S##v(p);               \
      else if (dims == 3) glTexCoord3##S##v(p); else glTexCoord4##S##v(p);                         \
    } else {                                                                                       \
      if (dims == 1) glTexCoord1##S(p[0]); else if (dims == 2) glTexCoord2##S(p[0], p[1]);         \
      else if (dims == 3) glTexCoord3##S(p[0], p[1], p[2]); else glTexCoord4##S(p[0], p[1], p[2], p[3]); \
    }                                                                                              \
    break;                                                                                         \
  }
    switch (variant >> 3) {
      case 0: FGL_FUZZ_TEX(GLshort, s, in_.i32())
      case 1: FGL_FUZZ_TEX(GLint, i, in_.i32())
      case 2: FGL_FUZZ_TEX(GLfloat, f, in_.f32())
      default: FGL_FUZZ_TEX(GLdouble, d, in_.f64())
    }
#undef FGL_FUZZ_TEX
  }

  void rectCall() {
    const uint8_t variant = in_.u8() % 8;
    const bool vector = variant & 1;
    if (affordVertices(4) != 4) return;
#define FGL_FUZZ_RECT(T, S, READ)                                        \
  {                                                                      \
    Block<T> a(2), b(2);                                                 \
    a.get()[0] = static_cast<T>(READ); a.get()[1] = static_cast<T>(READ); \
    b.get()[0] = static_cast<T>(READ); b.get()[1] = static_cast<T>(READ); \
    if (vector) glRect##S##v(a.get(), b.get());                          \
    else glRect##S(a.get()[0], a.get()[1], b.get()[0], b.get()[1]);      \
    break;                                                               \
  }
    switch (variant >> 1) {
      case 0: FGL_FUZZ_RECT(GLshort, s, in_.i32())
      case 1: FGL_FUZZ_RECT(GLint, i, in_.i32())
      case 2: FGL_FUZZ_RECT(GLfloat, f, in_.f32())
      default: FGL_FUZZ_RECT(GLdouble, d, in_.f64())
    }
#undef FGL_FUZZ_RECT
  }

  // glBegin, many generated vertices with attributes, glEnd (sometimes forgotten).
  void burst() {
    const GLenum mode = in_.glEnum(kPrims);
    const int64_t count = affordVertices(vertexCount());
    const uint8_t attrs = in_.u8();
    const uint8_t pattern = in_.u8();
    const float scale = in_.f32();
    const float special = in_.f32();
    const int every = in_.u8();
    uint32_t s = in_.u32() | 1u;
    glBegin(mode);
    const float material[4] = {0.2f, 0.7f, 0.4f, 1.0f};
    for (int64_t i = 0; i < count; ++i) {
      float p[4] = {0, 0, 0, 1};
      const float t = count > 1 ? static_cast<float>(i) / static_cast<float>(count - 1) : 0.0f;
      switch (pattern % 8) {
        case 0: p[0] = signedUnit(s); p[1] = signedUnit(s); p[2] = signedUnit(s); break;
        case 1:  // a fan around one point
          if (i != 0) {
            p[0] = std::cos(t * 6.2831853f);
            p[1] = std::sin(t * 6.2831853f);
          }
          break;
        case 2: p[0] = t * 2.0f - 1.0f; p[1] = (i & 1) ? 1.0f : -1.0f; break;  // a strip
        case 3: p[0] = 0.25f; p[1] = 0.25f; break;                            // all one point
        case 4: p[0] = t; p[1] = 2.0f * t; p[2] = -t; break;                  // collinear slivers
        case 5: p[0] = signedUnit(s); p[1] = signedUnit(s); p[2] = signedUnit(s); p[3] = signedUnit(s); break;  // w <= 0
        case 6:  // magnitudes from 1e-38 to 1e38
          for (int c = 0; c < 3; ++c) p[c] = std::ldexp(signedUnit(s), static_cast<int>(xorshift(s) % 256) - 128);
          break;
        default:  // pixel-aligned grid
          p[0] = static_cast<float>(xorshift(s) % 64) / 32.0f - 1.0f;
          p[1] = static_cast<float>(xorshift(s) % 64) / 32.0f - 1.0f;
          break;
      }
      for (int c = 0; c < 3; ++c) p[c] *= scale;
      if (every != 0 && i % every == every - 1) p[i % 4] = special;
      if (attrs & 1) glColor4f(unit(s) * 1.5f - 0.25f, unit(s), unit(s), unit(s));
      if (attrs & 2) glNormal3f(signedUnit(s), signedUnit(s), (attrs & 0x40) ? special : signedUnit(s));
      if (attrs & 4) glTexCoord4f(unit(s), unit(s), 0.0f, 1.0f);
      if (attrs & 8) glEdgeFlag(((i / 3) & 1) ? GL_TRUE : GL_FALSE);
      if ((attrs & 16) && i % 97 == 0) glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, material);
      switch ((attrs >> 5) & 3) {
        case 0: glVertex2f(p[0], p[1]); break;
        case 1: glVertex3f(p[0], p[1], p[2]); break;
        case 2: glVertex4f(p[0], p[1], p[2], p[3]); break;
        default: glVertex4d(p[0], p[1], p[2], p[3]); break;
      }
    }
    if (!(attrs & 0x80) || (count & 1)) glEnd();  // otherwise: a forgotten glEnd
  }

  // ------------------------------------------------------------ matrices
  void matrixArg(float f[16], double d[16]) {
    // Identity with the entries of a 16-bit mask replaced.
    const uint16_t mask = in_.u16();
    for (int i = 0; i < 16; ++i) {
      const double v = (mask >> i) & 1 ? in_.f64() : (i % 5 == 0 ? 1.0 : 0.0);
      d[i] = v;
      f[i] = static_cast<float>(v);
    }
  }

  void matrixCall(bool load) {
    const bool useDouble = in_.flag();
    float f[16];
    double d[16];
    matrixArg(f, d);
    if (useDouble) {
      Block<GLdouble> m(16);
      std::memcpy(m.get(), d, sizeof(d));
      if (load) glLoadMatrixd(m.get()); else glMultMatrixd(m.get());
    } else {
      Block<GLfloat> m(16);
      std::memcpy(m.get(), f, sizeof(f));
      if (load) glLoadMatrixf(m.get()); else glMultMatrixf(m.get());
    }
  }

  // ------------------------------------------------------------ lighting
  void lightCall(Op op) {
    const uint8_t variant = in_.u8() % 4;  // f i fv iv
    GLenum target = 0;
    if (op == kLight) target = in_.glEnum(kLights);
    if (op == kMaterial) target = in_.glEnum(kFaces);
    const GLenum pname = op == kLightModel ? in_.glEnum(kLightModelParams) : in_.glEnum(kLightParams);
    const bool enumValue = in_.u8() < 32;  // e.g. GL_SEPARATE_SPECULAR_COLOR as the value
    const size_t n = static_cast<size_t>(lightParamCount(pname));
    Block<GLfloat> fv(n);
    Block<GLint> iv(n);
    for (size_t i = 0; i < n; ++i) {
      if (enumValue) {
        const GLenum e = in_.glEnum(kColorControl);
        fv.get()[i] = static_cast<float>(e);
        iv.get()[i] = static_cast<GLint>(e);
      } else if (variant == 1 || variant == 3) {
        iv.get()[i] = in_.i32();
      } else {
        fv.get()[i] = in_.f32();
      }
    }
    switch (op) {
      case kLight:
        if (variant == 0) glLightf(target, pname, fv.get()[0]);
        else if (variant == 1) glLighti(target, pname, iv.get()[0]);
        else if (variant == 2) glLightfv(target, pname, fv.get());
        else glLightiv(target, pname, iv.get());
        break;
      case kMaterial:
        if (variant == 0) glMaterialf(target, pname, fv.get()[0]);
        else if (variant == 1) glMateriali(target, pname, iv.get()[0]);
        else if (variant == 2) glMaterialfv(target, pname, fv.get());
        else glMaterialiv(target, pname, iv.get());
        break;
      default:
        if (variant == 0) glLightModelf(pname, fv.get()[0]);
        else if (variant == 1) glLightModeli(pname, iv.get()[0]);
        else if (variant == 2) glLightModelfv(pname, fv.get());
        else glLightModeliv(pname, iv.get());
        break;
    }
  }

  void getLightCall(bool material) {
    const bool integer = in_.flag();
    const GLenum target = material ? in_.glEnum(kFaces) : in_.glEnum(kLights);
    const GLenum pname = in_.glEnum(kLightParams);
    const size_t n = static_cast<size_t>(lightParamCount(pname));
    if (integer) {
      Block<GLint> v(n);
      if (material) glGetMaterialiv(target, pname, v.get()); else glGetLightiv(target, pname, v.get());
    } else {
      Block<GLfloat> v(n);
      if (material) glGetMaterialfv(target, pname, v.get()); else glGetLightfv(target, pname, v.get());
    }
  }

  // ------------------------------------------------------------ pixels
  // Bytes glReadPixels may write for this call under the current pack state, by
  // the GL rules (§4.3.2 / §3.7.4); -1 when the call is an error (nothing written).
  int64_t readPixelsBytes(GLsizei w, GLsizei h, GLenum format, GLenum type) {
    int comps = 0;
    switch (format) {
      case GL_RGBA: case GL_BGRA: comps = 4; break;
      case GL_RGB: case GL_BGR: comps = 3; break;
      case GL_LUMINANCE_ALPHA: comps = 2; break;
      case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT:
      case GL_STENCIL_INDEX:
        comps = 1;
        break;
      default: return -1;
    }
    int elementBytes = 0, packedComponents = 0;
    switch (type) {
      case GL_UNSIGNED_BYTE: case GL_BYTE: elementBytes = 1; break;
      case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: elementBytes = 2; break;
      case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: elementBytes = 4; break;
      case GL_BITMAP: {
        // Stencil as bits (the only format GL_BITMAP reads): an upper bound,
        // whole padded rows of (skip + row length) bits.
        if (format != GL_STENCIL_INDEX || w < 0 || h < 0) return -1;
        if (w == 0 || h == 0) return 0;
        const fgl::PixelStoreModes& bp = ctx_->engine().state().pack;
        const int64_t bits = int64_t(bp.skipPixels) + (bp.rowLength > 0 ? bp.rowLength : w);
        const int64_t rowBytes = ((bits + 7) / 8 + bp.alignment - 1) / bp.alignment * bp.alignment;
        const int64_t rows = int64_t(bp.skipRows) + h;
        if (rows > kMaxReadBytes / rowBytes) return kMaxReadBytes + 1;
        return rows * rowBytes;
      }
      case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: elementBytes = 1; packedComponents = 3; break;
      case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: elementBytes = 2; packedComponents = 3; break;
      case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
      case GL_UNSIGNED_SHORT_1_5_5_5_REV:
        elementBytes = 2; packedComponents = 4; break;
      case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
      case GL_UNSIGNED_INT_2_10_10_10_REV:
        elementBytes = 4; packedComponents = 4; break;
      default: return -1;
    }
    if (packedComponents != 0 && packedComponents != comps) return -1;
    if (w < 0 || h < 0) return -1;
    if (w == 0 || h == 0) return 0;
    const fgl::PixelStoreModes& pk = ctx_->engine().state().pack;
    const int64_t pixelBytes = packedComponents ? elementBytes : int64_t(comps) * elementBytes;
    const int64_t rowPixels = pk.rowLength > 0 ? pk.rowLength : w;
    int64_t rowBytes = rowPixels * pixelBytes;
    // Rows padded to the alignment whatever the element size, as the reference
    // (_mesa_image_row_stride) and so fixedgl write them (not the spec's rule).
    const int64_t a = pk.alignment;
    rowBytes = (rowBytes + a - 1) / a * a;
    // The last row holds only its w pixels. (Anything over the fuzzer's limit is just "too big".)
    const int64_t rows = int64_t(pk.skipRows) + h - 1;
    if (rows > kMaxReadBytes / rowBytes) return kMaxReadBytes + 1;
    return rows * rowBytes + (int64_t(pk.skipPixels) + w) * pixelBytes;
  }

  void readPixelsCall() {
    const GLint x = in_.i32(), y = in_.i32();
    const GLsizei w = in_.i32(), h = in_.i32();
    const GLenum format = in_.glEnum(kPixelFormats);
    const GLenum type = in_.glEnum(kPixelTypes);
    const int64_t bytes = readPixelsBytes(w, h, format, type);
    if (bytes > kMaxReadBytes) return;  // a legal call, but more memory than the fuzzer spends
    if (bytes > 0 && !affordPixels()) return;
    Block<uint8_t> dst(static_cast<size_t>(std::max<int64_t>(bytes, 0)));
    if (dst.n) std::memset(dst.get(), 0x5a, dst.n);
    glReadPixels(x, y, w, h, format, type, dst.get());
  }

  // ------------------------------------------------------------ client arrays
  void arrayPointerCall() {
    const uint8_t which = in_.u8() % 6;
    GLint size = in_.i32();
    if (in_.u8() < 24) size = GL_BGRA;
    const GLenum type = in_.glEnum(kArrayTypes);
    const GLsizei stride = in_.i32();
    const void* ptr = arenaPointer();
    switch (which) {
      case 0: glVertexPointer(size, type, stride, ptr); break;
      case 1: glNormalPointer(type, stride, ptr); break;
      case 2: glColorPointer(size, type, stride, ptr); break;
      case 3: glTexCoordPointer(size, type, stride, ptr); break;
      case 4: glEdgeFlagPointer(stride, ptr); break;
      default: glIndexPointer(type, stride, ptr); break;
    }
  }

  void arrayElementCall() {
    const GLint i = in_.i32();
    std::vector<ArrayView> views;
    if (i >= 0 && (!enabledArrays(views) || !fits(views, i, i))) return;
    if (affordVertices(1) != 1) return;
    glArrayElement(i);
  }

  void drawArraysCall() {
    const GLenum mode = in_.glEnum(kPrims);
    const GLint first = in_.i32();
    const uint8_t countSel = in_.u8();
    const bool largest = countSel >= 4 && countSel < 64;  // the largest count the arrays allow
    int64_t count = countSel < 4 ? -1 - countSel : largest ? kMaxBurstVertices : vertexCount();
    if (first >= 0 && count > 0) {
      std::vector<ArrayView> views;
      if (!enabledArrays(views)) return;
      const int64_t fit = maxFitting(views, first) - first + 1;
      count = std::min(count, fit);
    }
    count = affordVertices(count);
    glDrawArrays(mode, first, static_cast<GLsizei>(count));
  }

  void drawElementsCall() {
    const GLenum mode = in_.glEnum(kPrims);
    const GLenum type = in_.glEnum(kIndexTypes);
    int64_t count = vertexCount();
    const uint8_t sel = in_.u8();
    uint32_t s = in_.u32() | 1u;
    if (sel < 4) count = -1 - sel;
    std::vector<ArrayView> views;
    if (!enabledArrays(views)) return;
    const int64_t maxIndex = maxFitting(views, 0);
    if (maxIndex < 0 && count > 0) return;  // no element of the arrays is in memory
    count = affordVertices(count);
    const int bytesPer = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
    Block<uint8_t> indices(static_cast<size_t>(std::max<int64_t>(count, 0) * bytesPer));
    const uint32_t range = static_cast<uint32_t>(std::min<int64_t>(maxIndex, 0x7ffffffe) + 1);
    for (int64_t i = 0; i < count; ++i) {
      uint32_t idx;
      switch (sel % 4) {
        case 0: idx = static_cast<uint32_t>(i); break;
        case 1: idx = range - 1; break;  // the last element in memory
        default: idx = xorshift(s); break;
      }
      if (range != 0) idx %= range;
      if (bytesPer == 1) {
        indices.get()[i] = static_cast<uint8_t>(idx);
      } else if (bytesPer == 2) {
        const uint16_t v = static_cast<uint16_t>(idx);
        std::memcpy(indices.get() + 2 * i, &v, 2);
      } else {
        std::memcpy(indices.get() + 4 * i, &idx, 4);
      }
    }
    glDrawElements(mode, static_cast<GLsizei>(count), type, (sel & 0x80) && count == 0 ? nullptr : indices.get());
  }

  void arenaWrite() {
    const uint8_t mode = in_.u8();
    const size_t offset = in_.u32() % arena().n;
    const size_t len = in_.u8();
    if (mode & 1) {
      fillArena(offset & ~size_t(3), len * 4, mode >> 1);
      rng_ = rng_ * 1664525u + 1013904223u;
      return;
    }
    for (size_t i = 0; i < len && offset + i < arena().n; ++i) arena().get()[offset + i] = in_.u8();
  }

  // ------------------------------------------------------------ queries
  void getCall() {
    const uint8_t variant = in_.u8() % 4;
    const GLenum pname = in_.flag() ? in_.glEnum(kCaps) : in_.glEnum(kQueries);
    const size_t n = static_cast<size_t>(queryValueCount(pname));
    switch (variant) {
      case 0: { Block<GLboolean> v(n); glGetBooleanv(pname, v.get()); break; }
      case 1: { Block<GLint> v(n); glGetIntegerv(pname, v.get()); break; }
      case 2: { Block<GLfloat> v(n); glGetFloatv(pname, v.get()); break; }
      default: { Block<GLdouble> v(n); glGetDoublev(pname, v.get()); break; }
    }
  }

  void getErrorCall() {
    const GLenum e = glGetError();
    switch (e) {
      case GL_NO_ERROR: case GL_INVALID_ENUM: case GL_INVALID_VALUE: case GL_INVALID_OPERATION:
      case GL_STACK_OVERFLOW: case GL_STACK_UNDERFLOW: case GL_OUT_OF_MEMORY:
        return;
      default:
        fail("glGetError returned a value that is not a GL error");
    }
  }

  // ------------------------------------------------------------ invariants
  void checkInvariants() {
    fgl::GLState& st = ctx_->engine().state();
    for (const fgl::MatrixStack* s : {&st.transform.modelview, &st.transform.projection, &st.transform.texture}) {
      if (s->entries.empty() || static_cast<int>(s->entries.size()) > s->maxDepth) fail("matrix stack depth out of range");
      if (s->entries.size() != s->exact.size()) fail("float and exact matrix stacks disagree in depth");
    }
    if (st.viewport.width < 0 || st.viewport.height < 0 || st.scissor.width < 0 || st.scissor.height < 0)
      fail("negative viewport or scissor size stored");
    if (st.pack.alignment != 1 && st.pack.alignment != 2 && st.pack.alignment != 4 && st.pack.alignment != 8)
      fail("pack alignment not 1, 2, 4 or 8");
    if (st.pack.rowLength < 0 || st.pack.skipRows < 0 || st.pack.skipPixels < 0) fail("negative pack parameter stored");
  }

  // ------------------------------------------------------------ dispatch
  void step(Op op) {
    switch (op) {
      case kEnable: glEnable(in_.glEnum(kCaps)); break;
      case kDisable: glDisable(in_.glEnum(kCaps)); break;
      case kIsEnabled: (void)glIsEnabled(in_.glEnum(kCaps)); break;
      case kBegin: glBegin(in_.glEnum(kPrims)); break;
      case kEnd: glEnd(); break;
      case kVertex: vertexCall(); break;
      case kColor: colorCall(); break;
      case kNormal: normalCall(); break;
      case kTexCoord: texCoordCall(); break;
      case kEdgeFlag: {
        Block<GLboolean> f(1);
        f.get()[0] = in_.u8();
        if (f.get()[0] & 0x80) glEdgeFlagv(f.get()); else glEdgeFlag(f.get()[0]);
        break;
      }
      case kRect: rectCall(); break;
      case kBurst: burst(); break;
      case kMatrixMode: glMatrixMode(in_.glEnum(kMatrixModes)); break;
      case kLoadIdentity: glLoadIdentity(); break;
      case kLoadMatrix: matrixCall(true); break;
      case kMultMatrix: matrixCall(false); break;
      case kTranslate: {
        const bool d = in_.flag();
        const double x = in_.f64(), y = in_.f64(), z = in_.f64();
        if (d) glTranslated(x, y, z); else glTranslatef(float(x), float(y), float(z));
        break;
      }
      case kRotate: {
        const bool d = in_.flag();
        const double a = in_.f64(), x = in_.f64(), y = in_.f64(), z = in_.f64();
        if (d) glRotated(a, x, y, z); else glRotatef(float(a), float(x), float(y), float(z));
        break;
      }
      case kScale: {
        const bool d = in_.flag();
        const double x = in_.f64(), y = in_.f64(), z = in_.f64();
        if (d) glScaled(x, y, z); else glScalef(float(x), float(y), float(z));
        break;
      }
      case kFrustum:
      case kOrtho: {
        double v[6];
        for (double& x : v) x = in_.f64();
        if (op == kFrustum) glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]);
        else glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]);
        break;
      }
      case kPush:
      case kPop: {
        const int n = 1 + in_.u8() % 40;  // deep enough to overflow every stack
        for (int i = 0; i < n; ++i) {
          if (op == kPush) glPushMatrix(); else glPopMatrix();
        }
        break;
      }
      case kViewport: {
        const GLint x = in_.i32(), y = in_.i32();
        const GLsizei w = in_.i32(), h = in_.i32();
        glViewport(x, y, w, h);
        break;
      }
      case kDepthRange: { const double n = in_.f64(), f = in_.f64(); glDepthRange(n, f); break; }
      case kClipPlane: {
        const GLenum plane = in_.glEnum(kClipPlanes);
        Block<GLdouble> eq(4);
        for (int i = 0; i < 4; ++i) eq.get()[i] = in_.f64();
        glClipPlane(plane, eq.get());
        break;
      }
      case kGetClipPlane: {
        Block<GLdouble> eq(4);
        glGetClipPlane(in_.glEnum(kClipPlanes), eq.get());
        break;
      }
      case kLight: case kLightModel: case kMaterial: lightCall(op); break;
      case kColorMaterial: { const GLenum f = in_.glEnum(kFaces); glColorMaterial(f, in_.glEnum(kLightParams)); break; }
      case kShadeModel: glShadeModel(in_.glEnum(kShadeModels)); break;
      case kGetLight: getLightCall(false); break;
      case kGetMaterial: getLightCall(true); break;
      case kCullFace: glCullFace(in_.glEnum(kFaces)); break;
      case kFrontFace: glFrontFace(in_.glEnum(kFrontFaces)); break;
      case kPolygonMode: { const GLenum f = in_.glEnum(kFaces); glPolygonMode(f, in_.glEnum(kPolygonModes)); break; }
      case kPolygonOffset: { const float f = in_.f32(), u = in_.f32(); glPolygonOffset(f, u); break; }
      case kLineWidth: glLineWidth(in_.f32()); break;
      case kLineStipple: { const GLint f = in_.i32(); glLineStipple(f, in_.u16()); break; }
      case kPointSize: glPointSize(in_.f32()); break;
      case kHint: { const GLenum t = in_.glEnum(kHintTargets); glHint(t, in_.glEnum(kHintModes)); break; }
      case kScissor: {
        const GLint x = in_.i32(), y = in_.i32();
        const GLsizei w = in_.i32(), h = in_.i32();
        glScissor(x, y, w, h);
        break;
      }
      case kDepthFunc: glDepthFunc(in_.glEnum(kCompareFuncs)); break;
      case kDepthMask: glDepthMask(in_.u8()); break;
      case kClearDepth: glClearDepth(in_.f64()); break;
      case kClearColor: {
        const float r = in_.f32(), g = in_.f32(), b = in_.f32(), a = in_.f32();
        glClearColor(r, g, b, a);
        break;
      }
      case kClearStencil: glClearStencil(in_.i32()); break;
      case kColorMask: {
        const uint8_t m = in_.u8();
        glColorMask(m & 1, (m >> 1) & 1, (m >> 2) & 1, static_cast<GLboolean>(m >> 3));
        break;
      }
      case kAlphaFunc: { const GLenum f = in_.glEnum(kCompareFuncs); glAlphaFunc(f, in_.f32()); break; }
      case kBlendFunc: { const GLenum s = in_.glEnum(kBlendFactors); glBlendFunc(s, in_.glEnum(kBlendFactors)); break; }
      case kStencilFunc: {
        const GLenum f = in_.glEnum(kCompareFuncs);
        const GLint ref = in_.i32();
        glStencilFunc(f, ref, in_.u32());
        break;
      }
      case kStencilOp: {
        const GLenum a = in_.glEnum(kStencilOps), b = in_.glEnum(kStencilOps), c = in_.glEnum(kStencilOps);
        glStencilOp(a, b, c);
        break;
      }
      case kStencilMask: glStencilMask(in_.u32()); break;
      case kClear: {
        const uint8_t s = in_.u8();
        GLbitfield mask = 0;
        if (s & 1) mask |= GL_COLOR_BUFFER_BIT;
        if (s & 2) mask |= GL_DEPTH_BUFFER_BIT;
        if (s & 4) mask |= GL_STENCIL_BUFFER_BIT;
        if (s & 8) mask |= GL_ACCUM_BUFFER_BIT;
        if (s & 16) mask |= in_.u32();
        if (affordPixels()) glClear(mask);
        break;
      }
      case kPixelStore: {
        const bool f = in_.flag();
        const GLenum pname = in_.glEnum(kPixelStoreParams);
        if (f) glPixelStoref(pname, in_.f32()); else glPixelStorei(pname, in_.i32());
        break;
      }
      case kReadPixels: readPixelsCall(); break;
      case kArrayPointer: arrayPointerCall(); break;
      case kInterleaved: {
        const GLenum format = in_.glEnum(kInterleavedFormats);
        const GLsizei stride = in_.i32();
        glInterleavedArrays(format, stride, arenaPointer());
        break;
      }
      case kClientState: {
        const bool on = in_.flag();
        const GLenum a = in_.glEnum(kClientArrays);
        if (on) glEnableClientState(a); else glDisableClientState(a);
        break;
      }
      case kArrayElement: arrayElementCall(); break;
      case kDrawArrays: drawArraysCall(); break;
      case kDrawElements: drawElementsCall(); break;
      case kGetPointer: {
        Block<GLvoid*> p(1);
        glGetPointerv(in_.glEnum(kPointerNames), p.get());
        break;
      }
      case kArenaWrite: arenaWrite(); break;
      case kGet: getCall(); break;
      case kGetError: getErrorCall(); break;
      case kGetString: {
        const GLubyte* s = glGetString(in_.glEnum(kStrings));
        if (s && std::strlen(reinterpret_cast<const char*>(s)) == 0) fail("empty glGetString answer");
        break;
      }
      case kFlush: if (in_.flag()) glFlush(); else glFinish(); break;
      case kResize: resize(); break;
      case kReleaseCurrent: {
        // With no current context every call is ignored (and must not crash).
        fgl::Context::releaseCurrent();
        glBegin(GL_TRIANGLES);
        glVertex3f(0, 0, 0);
        glEnd();
        glClear(GL_COLOR_BUFFER_BIT);
        GLint v[4] = {0, 0, 0, 0};
        glGetIntegerv(GL_VIEWPORT, v);
        if (glGetError() != GL_NO_ERROR) fail("glGetError without a context is not GL_NO_ERROR");
        if (in_.flag()) ctx_->makeCurrent();
        break;
      }
      case kRecreate: {
        const uint8_t options = in_.u8();
        const int w = smallDim(), h = smallDim();
        createContext(options, w, h);
        break;
      }
      default: break;
    }
  }

  Reader& in_;
  uint32_t rng_ = 1;
  size_t arenaSize_ = 0;
  uint8_t arenaStyle_ = 0;
  std::unique_ptr<Block<uint8_t>> arena_;
  std::unique_ptr<Block<uint8_t>> surface_;  // the caller's colour buffer (null: the context owns one)
  std::unique_ptr<fgl::Context> ctx_;
  int width_ = 0, height_ = 0;
  int64_t pixelVertexUsed_ = 0, verticesUsed_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader in(data, size);
  {
    Session session(in);
    session.run();
  }
  fgl::Context::releaseCurrent();
  return 0;
}
