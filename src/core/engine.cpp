// Engine core: construction, errors, immediate mode, the draw path.
#include "core/engine.hpp"

#include <algorithm>
#include <cstring>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "primitive/assembly.hpp"
#include "vertex/vertex_processor.hpp"

namespace fgl {
namespace {

thread_local Engine* tlsCurrent = nullptr;

// GL 1.x primitives plus the adjacency ones the reference's compatibility
// context also accepts (drawn as their plain primitive when no geometry shader runs).
bool isValidPrimitive(GLenum mode) { return mode <= GL_TRIANGLE_STRIP_ADJACENCY; }

// Consecutive glBegin/glEnd blocks of these types are concatenated into one
// draw, as the reference's vertex buffer does (it changes the quad split).
bool canMerge(GLenum mode, int previousCount) {
  switch (mode) {
    case GL_POINTS: return true;
    case GL_LINES: return previousCount % 2 == 0;
    case GL_TRIANGLES: return previousCount % 3 == 0;
    case GL_QUADS: return previousCount % 4 == 0;
    default: return false;
  }
}

}  // namespace

Engine* currentEngine() { return tlsCurrent; }
void setCurrentEngine(Engine* engine) { tlsCurrent = engine; }

Engine::Engine(const ContextOptions& options)
    : options_(options),
      mode_(options.mode.value_or(modeFromEnvironment())),
      specialisedKernels_(options.specialisedKernels.value_or(specialisedKernelsFromEnvironment())) {
  fb_.hasDepth = options.depthBits > 0;
  fb_.hasStencil = options.stencilBits > 0;
  fb_.depthBits = fb_.hasDepth ? 24 : 0;
  fb_.stencilBits = fb_.hasStencil ? 8 : 0;
  fb_.accum.bits = options.accumBits > 0 ? 16 : 0;  // accumulation buffer: RGBA16 whatever the request
  if (options.width > 0 && options.height > 0)
    attachColorBuffer(options.colorBuffer, options.width, options.height, options.rowLength, options.yUp);
}

void Engine::attachColorBuffer(void* buffer, int width, int height, int rowLength, bool yUp) {
  flushVertices();
  flushBitmapCache();
  width = std::clamp(width, 0, kMaxViewportDim);
  height = std::clamp(height, 0, kMaxViewportDim);
  const bool resized = width != fb_.width || height != fb_.height;
  fb_.width = width;
  fb_.height = height;
  fb_.colorRowLength = rowLength > 0 ? rowLength : width;
  fb_.yUp = yUp;
  if (buffer) {
    fb_.color = static_cast<uint8_t*>(buffer);
    fb_.ownedColor.clear();
  } else {
    // The row length describes a caller's buffer; the context's own has rows of
    // exactly `width` pixels (a shorter row length allocated too little, a huge
    // one allocated without bound).
    fb_.colorRowLength = width;
    fb_.ownedColor.assign(static_cast<size_t>(fb_.colorRowLength) * static_cast<size_t>(height) * 4, 0);
    fb_.color = fb_.ownedColor.data();
  }
  if (resized || fb_.depthStencil.empty())
    fb_.depthStencil.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0x00ffffffu);
  markDirty();
}

void Engine::onMakeCurrent() {
  if (!viewportInitialised_ && fb_.width > 0) {
    // GL: the viewport and scissor box start as the window's size at first bind.
    st_.viewport.width = fb_.width;
    st_.viewport.height = fb_.height;
    st_.scissor.width = fb_.width;
    st_.scissor.height = fb_.height;
    viewportInitialised_ = true;
    markDirty();
  }
}

void Engine::recordError(GLenum error) {
  if (error_ == GL_NO_ERROR) error_ = error;
}

GLenum Engine::getError() {
  if (rejectInsideBeginEnd()) return 0;
  const GLenum e = error_;
  error_ = GL_NO_ERROR;
  return e;
}

bool Engine::rejectInsideBeginEnd() {
  if (!inBeginEnd_) return false;
  recordError(GL_INVALID_OPERATION);
  return true;
}

std::string Engine::pipelineKey() { return validate().key.toString(); }

const DerivedState& Engine::validate() {
  if (!derivedValid_) {
    computeDerivedState(st_, fb_, mode_, activeTexture(), derived_);
    if (derived_.texturing) {
      samplerView_ = tex::makeSamplerView(derived_.texture, st_.texture.lodBias);
      derived_.fragment.sampler = &samplerView_;
    }
    updatePolygonStipple();
    derived_.specialisedKernels = specialisedKernels_;
    derivedValid_ = true;
  }
  return derived_;
}

// ---------------------------------------------------------------- immediate mode

void Engine::begin(GLenum mode) {
  if (compile_.active) return compileBegin(mode);
  if (inBeginEnd_) {
    recordError(GL_INVALID_OPERATION);
    return;
  }
  if (mode == GL_PATCHES) {  // valid enum, but no tessellation: the reference's error
    recordError(GL_INVALID_OPERATION);
    return;
  }
  if (!isValidPrimitive(mode)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (batchIndexed_) flushVertices();
  // Attributes set since the last flush but before any vertex are current values, not per-vertex data.
  if (!formatHasPosition_) formatHasColor_ = false;
  inBeginEnd_ = true;
  beginMode_ = mode;
  beginStart_ = static_cast<int>(batch_.size());
}

void Engine::end() {
  if (compile_.active) return compileEnd();
  if (!inBeginEnd_) {
    recordError(GL_INVALID_OPERATION);
    return;
  }
  inBeginEnd_ = false;
  GLenum mode = beginMode_;
  const int count = static_cast<int>(batch_.size()) - beginStart_;
  if (count > 0) storedSinceFlush_ = true;
  // The reference's prim conversions before merging.
  if (mode == GL_LINE_STRIP && count == 2) mode = GL_LINES;
  if ((mode == GL_TRIANGLE_STRIP || mode == GL_TRIANGLE_FAN) && count == 3) mode = GL_TRIANGLES;
  if (!prims_.empty()) {
    Prim& last = prims_.back();
    if (last.mode == mode && last.start + last.count == beginStart_ && canMerge(mode, last.count)) {
      last.count += count;
      updateColorMaterialFromCurrent();
      return;
    }
  }
  prims_.push_back(Prim{mode, beginStart_, count, false});
  updateColorMaterialFromCurrent();
}

void Engine::emitVertex(const float pos[4]) {
  RawVertex v;
  std::memcpy(v.position, pos, sizeof(v.position));
  std::memcpy(v.color, st_.current.color.data(), sizeof(v.color));
  std::memcpy(v.secondaryColor, st_.current.secondaryColor.data(), sizeof(v.secondaryColor));
  std::memcpy(v.normal, st_.current.normal.data(), sizeof(v.normal));
  std::memcpy(v.texCoord, st_.current.texCoord.data(), sizeof(v.texCoord));
  v.edgeFlag = st_.current.edgeFlag;
  batch_.push_back(v);
}

void Engine::vertex(float x, float y, float z, float w) {
  if (compile_.active) {
    const float p[4] = {x, y, z, w};
    return compileVertex(p);
  }
  // Outside Begin/End a vertex has no effect (the spec leaves it undefined).
  if (!inBeginEnd_) return;
  const float p[4] = {x, y, z, w};
  formatHasPosition_ = true;
  emitVertex(p);
}

void Engine::color(float r, float g, float b, float a) {
  if (compile_.active) {
    const float v[4] = {r, g, b, a};
    if (!compileAttribute(kListColor, v)) return;
  }
  if (!formatHasColor_) {
    // Adding colour to the vertex format draws what was buffered without it
    // first (the reference's format upgrade); inside glBegin/glEnd the open
    // primitive stays buffered.
    if (!inBeginEnd_ && !prims_.empty()) {
      flushVerticesKeepFormat();
    } else if (inBeginEnd_ && !prims_.empty()) {
      std::vector<RawVertex> open(batch_.begin() + beginStart_, batch_.end());
      batch_.resize(static_cast<size_t>(beginStart_));
      flushVerticesKeepFormat();
      batch_ = std::move(open);
      beginStart_ = 0;
    }
    formatHasColor_ = true;
  }
  const Vec4 c{r, g, b, a};
  if (std::memcmp(&c, &st_.current.color, sizeof(c)) != 0) touchAttribGroups(GL_CURRENT_BIT);
  st_.current.color = c;
  if (!inBeginEnd_) updateColorMaterialFromCurrent();
}

void Engine::secondaryColor(float r, float g, float b) {
  const float v[4] = {r, g, b, 1.0f};
  if (compile_.active && !compileAttribute(kListSecondaryColor, v)) return;
  touchAttribGroups(GL_CURRENT_BIT);
  st_.current.secondaryColor = {r, g, b, 1.0f};
}

void Engine::normal(float x, float y, float z) {
  const float v[4] = {x, y, z, 0.0f};
  if (compile_.active && !compileAttribute(kListNormal, v)) return;
  touchAttribGroups(GL_CURRENT_BIT);
  st_.current.normal = {x, y, z};
}

void Engine::texCoord(float s, float t, float r, float q) {
  const float v[4] = {s, t, r, q};
  if (compile_.active && !compileAttribute(kListTexCoord, v)) return;
  touchAttribGroups(GL_CURRENT_BIT);
  st_.current.texCoord = {s, t, r, q};
}

void Engine::edgeFlag(bool flag) {
  const float v[4] = {flag ? 1.0f : 0.0f, 0, 0, 0};
  if (compile_.active && !compileAttribute(kListEdgeFlag, v)) return;
  touchAttribGroups(GL_CURRENT_BIT);
  st_.current.edgeFlag = flag;
}

void Engine::rect(float x1, float y1, float x2, float y2) {
  if (compile_.active) {
    // Compiled as a GL_QUADS block (immediate mode draws a GL_POLYGON).
    if (compile_.inBeginEnd) return compileError(GL_INVALID_OPERATION);
    compileBegin(GL_QUADS);
    const float corners[4][4] = {{x1, y1, 0, 1}, {x2, y1, 0, 1}, {x2, y2, 0, 1}, {x1, y2, 0, 1}};
    for (const auto& c : corners) compileVertex(c);
    return compileEnd();
  }
  if (rejectInsideBeginEnd()) return;
  begin(GL_POLYGON);
  vertex(x1, y1, 0, 1);
  vertex(x2, y1, 0, 1);
  vertex(x2, y2, 0, 1);
  vertex(x1, y2, 0, 1);
  end();
}

void Engine::updateColorMaterialFromCurrent() {
  LightingState& ls = st_.lighting;
  if (!ls.colorMaterialEnabled) return;
  const Vec4& c = st_.current.color;
  for (int face = 0; face < 2; ++face) {
    if (face == 0 && ls.colorMaterialFace == GL_BACK) continue;
    if (face == 1 && ls.colorMaterialFace == GL_FRONT) continue;
    Material& m = ls.material[static_cast<size_t>(face)];
    switch (ls.colorMaterialMode) {
      case GL_AMBIENT: m.ambient = c; break;
      case GL_DIFFUSE: m.diffuse = c; break;
      case GL_SPECULAR: m.specular = c; break;
      case GL_EMISSION: m.emission = c; break;
      default: m.ambient = c; m.diffuse = c; break;
    }
  }
  if (prims_.empty()) markDirty();
}

// ---------------------------------------------------------------- drawing

void Engine::flushVertices() {
  if (inBeginEnd_) return;  // only materials change inside Begin/End, handled by processPendingVertices
  flushVerticesKeepFormat();
  // The reference resets its vertex format at a flush once a glEnd has stored
  // vertices, even if they were already drawn by a format upgrade.
  if (storedSinceFlush_) {
    formatHasPosition_ = formatHasColor_ = false;
    storedSinceFlush_ = false;
  }
}

void Engine::flushVerticesKeepFormat() {
  if (!prims_.empty()) drawBatch();
  prims_.clear();
  batch_.clear();
  processedCount_ = 0;
  batchIndexed_ = false;
}

BatchInputs Engine::batchInputs() const {
  BatchInputs in;
  in.colorVaries = batchFromArrays_ ? st_.arrays.color.enabled : formatHasColor_;
  in.currentColor = st_.current.color.data();
  in.currentSecondaryColor = st_.current.secondaryColor.data();
  return in;
}

namespace {
// The reference runs its whole draw (vertex program, clipping, setup, rasterisation) with
// denormals flushed to zero (draw_vbo and the rasteriser threads set MXCSR FTZ|DAZ), while its
// CPU-side state derivation runs with the caller's MXCSR. Default mode does the same around
// vertex processing and primitive assembly, so a denormal intermediate (e.g. the squared length
// of a 1e-20 normal under GL_NORMALIZE) becomes 0 exactly as there; spec and exact mode keep
// IEEE denormals.
class ReferenceFpState {
 public:
  explicit ReferenceFpState(Mode mode) {
#if defined(__SSE__)
    if (mode != Mode::Reference) return;
    saved_ = _mm_getcsr();
    active_ = true;
    _mm_setcsr(saved_ | _MM_FLUSH_ZERO_ON | 0x0040u /* DAZ */);
#else
    (void)mode;
#endif
  }
  ~ReferenceFpState() {
#if defined(__SSE__)
    if (active_) _mm_setcsr(saved_);
#endif
  }
  ReferenceFpState(const ReferenceFpState&) = delete;
  ReferenceFpState& operator=(const ReferenceFpState&) = delete;

 private:
  unsigned saved_ = 0;
  bool active_ = false;
};
}  // namespace

void Engine::processPendingVertices() {
  if (processedCount_ >= batch_.size()) return;
  const DerivedState& d = validate();
  const ReferenceFpState fp(mode_);
  processed_.resize(batch_.size());
  const int count = static_cast<int>(batch_.size() - processedCount_);
  if (mode_ == Mode::Exact)
    processVerticesExact(d.exact, batchInputs(), batch_.data() + processedCount_, count, processed_.data() + processedCount_);
  else
    processVertices(d, batchInputs(), batch_.data() + processedCount_, count, processed_.data() + processedCount_,
                    scratch_, specialisedKernels_);
  if (d.fog) computeFogCoordinates(d, batch_.data() + processedCount_, count, processed_.data() + processedCount_);
  if (d.texturing)
    computeTexCoords(d.texcoords, d.modelview, d.modelviewInverse, batch_.data() + processedCount_, count,
                     processed_.data() + processedCount_);
  processedCount_ = batch_.size();
}

void Engine::drawBatch() {
  if (!fb_.valid()) return;
  flushBitmapCache();  // bitmaps given before these vertices are drawn first
  processPendingVertices();
  const DerivedState& d = validate();
  if (d.drawsNothing && selectFeedback_.renderMode == GL_RENDER) return;
  lineStipple_.pattern = st_.raster.lineStipplePattern;
  lineStipple_.factor = st_.raster.lineStippleFactor;
  const ReferenceFpState fp(mode_);
  // GL_SELECT / GL_FEEDBACK: the primitives go to the selection/feedback stage instead (engine_select.cpp).
  if (selectFeedback_.renderMode != GL_RENDER) return drawSelectFeedback(d);
  PrimitiveAssembler assembler(d, fb_, lineStipple_, batchInputs().constantColors(d));
  for (const Prim& p : prims_) assembler.draw(p.mode, processed_.data() + p.start, p.count, p.indexed);
}

}  // namespace fgl
