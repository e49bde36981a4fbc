// Engine state setters: argument validation with the spec's errors, then the
// state change (after flushing buffered vertices).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/engine.hpp"

namespace fgl {
namespace {

bool isCompareFunc(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

bool isBlendSrc(GLenum f) {
  switch (f) {
    case GL_ZERO: case GL_ONE: case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA: case GL_ONE_MINUS_DST_ALPHA: case GL_SRC_ALPHA_SATURATE:
    case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR:
      return true;
    default:
      return false;
  }
}

bool isConstantFactor(GLenum f) {
  return f == GL_CONSTANT_COLOR || f == GL_ONE_MINUS_CONSTANT_COLOR || f == GL_CONSTANT_ALPHA ||
         f == GL_ONE_MINUS_CONSTANT_ALPHA;
}

// The reference accepts GL_SRC_ALPHA_SATURATE as a destination factor too.
bool isBlendDst(GLenum f) { return isBlendSrc(f); }

}  // namespace

// ---------------------------------------------------------------- enables

void Engine::setEnabled(GLenum cap, bool on) {
  FGL_COMPILED(setEnabled(cap, on));
  if (rejectInsideBeginEnd()) return;
  bool* flag = nullptr;
  switch (cap) {
    case GL_LIGHTING: flag = &st_.lighting.enabled; break;
    case GL_COLOR_MATERIAL: flag = &st_.lighting.colorMaterialEnabled; break;
    case GL_NORMALIZE: flag = &st_.transform.normalize; break;
    case GL_RESCALE_NORMAL: flag = &st_.transform.rescaleNormal; break;
    case GL_CULL_FACE: flag = &st_.raster.cullEnabled; break;
    case GL_POLYGON_OFFSET_FILL: flag = &st_.raster.offsetFill; break;
    case GL_POLYGON_OFFSET_LINE: flag = &st_.raster.offsetLine; break;
    case GL_POLYGON_OFFSET_POINT: flag = &st_.raster.offsetPoint; break;
    case GL_LINE_STIPPLE: flag = &st_.raster.lineStippleEnabled; break;
    case GL_LINE_SMOOTH: flag = &st_.raster.lineSmooth; break;
    case GL_POINT_SMOOTH: flag = &st_.raster.pointSmooth; break;
    case GL_POLYGON_SMOOTH: flag = &st_.raster.polygonSmooth; break;
    case GL_SCISSOR_TEST: flag = &st_.scissor.enabled; break;
    case GL_DEPTH_TEST: flag = &st_.depth.testEnabled; break;
    case GL_ALPHA_TEST: flag = &st_.color.alphaTestEnabled; break;
    case GL_BLEND: flag = &st_.color.blendEnabled; break;
    case GL_DITHER: flag = &st_.color.dither; break;
    case GL_STENCIL_TEST: flag = &st_.stencil.testEnabled; break;
    default: break;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) flag = &st_.lighting.lights[cap - GL_LIGHT0].enabled;
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) {
    beforeStateChange();
    const uint32_t bit = 1u << (cap - GL_CLIP_PLANE0);
    if (((st_.transform.clipPlanesEnabled & bit) != 0) != on) touchAttribGroups(attribGroupsOfCap(cap));
    st_.transform.clipPlanesEnabled = on ? (st_.transform.clipPlanesEnabled | bit) : (st_.transform.clipPlanesEnabled & ~bit);
    return;
  }
  if (!flag) {
    // The compatibility profile also accepts the client arrays here.
    if (cap == GL_VERTEX_ARRAY || cap == GL_NORMAL_ARRAY || cap == GL_COLOR_ARRAY || cap == GL_TEXTURE_COORD_ARRAY ||
        cap == GL_EDGE_FLAG_ARRAY || cap == GL_INDEX_ARRAY) {
      enableClientState(cap, on);
      return;
    }
    const int tracked = TrackedCaps::indexOf(cap);
    if (tracked < 0) {
      recordError(GL_INVALID_ENUM);
      return;
    }
    beforeStateChange();
    if (st_.trackedCaps.enabled[static_cast<size_t>(tracked)] != on) touchAttribGroups(attribGroupsOfCap(cap));
    st_.trackedCaps.enabled[static_cast<size_t>(tracked)] = on;
    return;
  }
  if (*flag == on) return;
  beforeStateChange();
  if (cap == GL_SCISSOR_TEST) flushBitmapCache();  // as the reference: the scissor enable applies after
  touchAttribGroups(attribGroupsOfCap(cap));
  *flag = on;
  if (cap == GL_COLOR_MATERIAL && on) updateColorMaterialFromCurrent();
}

GLboolean Engine::isEnabled(GLenum cap) {
  if (rejectInsideBeginEnd()) return GL_FALSE;
  switch (cap) {
    case GL_LIGHTING: return st_.lighting.enabled;
    case GL_COLOR_MATERIAL: return st_.lighting.colorMaterialEnabled;
    case GL_NORMALIZE: return st_.transform.normalize;
    case GL_RESCALE_NORMAL: return st_.transform.rescaleNormal;
    case GL_CULL_FACE: return st_.raster.cullEnabled;
    case GL_POLYGON_OFFSET_FILL: return st_.raster.offsetFill;
    case GL_POLYGON_OFFSET_LINE: return st_.raster.offsetLine;
    case GL_POLYGON_OFFSET_POINT: return st_.raster.offsetPoint;
    case GL_LINE_STIPPLE: return st_.raster.lineStippleEnabled;
    case GL_LINE_SMOOTH: return st_.raster.lineSmooth;
    case GL_POINT_SMOOTH: return st_.raster.pointSmooth;
    case GL_POLYGON_SMOOTH: return st_.raster.polygonSmooth;
    case GL_SCISSOR_TEST: return st_.scissor.enabled;
    case GL_DEPTH_TEST: return st_.depth.testEnabled;
    case GL_ALPHA_TEST: return st_.color.alphaTestEnabled;
    case GL_BLEND: return st_.color.blendEnabled;
    case GL_DITHER: return st_.color.dither;
    case GL_STENCIL_TEST: return st_.stencil.testEnabled;
    case GL_VERTEX_ARRAY: return st_.arrays.vertex.enabled;
    case GL_NORMAL_ARRAY: return st_.arrays.normal.enabled;
    case GL_COLOR_ARRAY: return st_.arrays.color.enabled;
    case GL_TEXTURE_COORD_ARRAY: return st_.arrays.texCoord.enabled;
    case GL_EDGE_FLAG_ARRAY: return st_.arrays.edgeFlag.enabled;
    case GL_INDEX_ARRAY: return st_.arrays.index.enabled;
    default: break;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return st_.lighting.lights[cap - GL_LIGHT0].enabled;
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes)
    return (st_.transform.clipPlanesEnabled >> (cap - GL_CLIP_PLANE0)) & 1u;
  if (const int tracked = TrackedCaps::indexOf(cap); tracked >= 0)
    return st_.trackedCaps.enabled[static_cast<size_t>(tracked)];
  recordError(GL_INVALID_ENUM);
  return GL_FALSE;
}

// ---------------------------------------------------------------- transform

MatrixStack& Engine::currentStack() {
  switch (st_.transform.matrixMode) {
    case GL_PROJECTION: return st_.transform.projection;
    case GL_TEXTURE: return st_.transform.texture;
    default: return st_.transform.modelview;
  }
}

void Engine::matrixChanged() { markDirty(); }

void Engine::matrixMode(GLenum mode) {
  FGL_COMPILED(matrixMode(mode));
  FGL_TOUCH(st_.transform.matrixMode, GL_TRANSFORM_BIT);
  if (rejectInsideBeginEnd()) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  st_.transform.matrixMode = mode;
}

void Engine::loadIdentity() {
  FGL_COMPILED(loadIdentity());
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  currentStack().top().setIdentity();
  currentStack().exactTop() = glm::dmat4(1.0);
}

void Engine::loadMatrix(const float m[16]) {
  if (compile_.active && m) {
    std::array<float, 16> copy;
    std::copy_n(m, 16, copy.begin());
    if (!recordCompiled([copy](Engine& e) { e.loadMatrix(copy.data()); })) return;
  }
  if (rejectInsideBeginEnd()) return;
  if (!m) return;
  beforeStateChange();
  currentStack().top().load(m);
  currentStack().exactTop() = glm::dmat4(glm::make_mat4(m));
}

void Engine::multMatrix(const float m[16]) {
  if (compile_.active && m) {
    std::array<float, 16> copy;
    std::copy_n(m, 16, copy.begin());
    if (!recordCompiled([copy](Engine& e) { e.multMatrix(copy.data()); })) return;
  }
  if (rejectInsideBeginEnd()) return;
  if (!m) return;
  beforeStateChange();
  currentStack().top().multiply(m);
  currentStack().exactTop() *= glm::dmat4(glm::make_mat4(m));
}

void Engine::translate(float x, float y, float z) {
  FGL_COMPILED(translate(x, y, z));
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  currentStack().top().translate(x, y, z);
  currentStack().exactTop() = glm::translate(currentStack().exactTop(), glm::dvec3(x, y, z));
}

void Engine::rotate(float angle, float x, float y, float z) {
  FGL_COMPILED(rotate(angle, x, y, z));
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  currentStack().top().rotate(angle, x, y, z);
  const glm::dvec3 axis(x, y, z);
  if (glm::length(axis) > 0.0)
    currentStack().exactTop() = glm::rotate(currentStack().exactTop(), glm::radians(double(angle)), glm::normalize(axis));
}

void Engine::scale(float x, float y, float z) {
  FGL_COMPILED(scale(x, y, z));
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  currentStack().top().scale(x, y, z);
  currentStack().exactTop() = glm::scale(currentStack().exactTop(), glm::dvec3(x, y, z));
}

void Engine::frustum(double l, double r, double b, double t, double n, double f) {
  FGL_COMPILED(frustum(l, r, b, t, n, f));
  if (rejectInsideBeginEnd()) return;
  // The reference converts to float before validating.
  const float fl = static_cast<float>(l), fr = static_cast<float>(r), fb = static_cast<float>(b),
              ft = static_cast<float>(t), fn = static_cast<float>(n), ff = static_cast<float>(f);
  if (fn <= 0.0f || ff <= 0.0f || fn == ff || fl == fr || fb == ft) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  beforeStateChange();
  currentStack().top().frustum(fl, fr, fb, ft, fn, ff);
  currentStack().exactTop() *= glm::frustum(l, r, b, t, n, f);
}

void Engine::ortho(double l, double r, double b, double t, double n, double f) {
  FGL_COMPILED(ortho(l, r, b, t, n, f));
  if (rejectInsideBeginEnd()) return;
  const float fl = static_cast<float>(l), fr = static_cast<float>(r), fb = static_cast<float>(b),
              ft = static_cast<float>(t), fn = static_cast<float>(n), ff = static_cast<float>(f);
  if (fl == fr || fb == ft || fn == ff) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  beforeStateChange();
  currentStack().top().ortho(fl, fr, fb, ft, fn, ff);
  currentStack().exactTop() *= glm::ortho(l, r, b, t, n, f);
}

void Engine::pushMatrix() {
  FGL_COMPILED(pushMatrix());
  if (rejectInsideBeginEnd()) return;
  MatrixStack& s = currentStack();
  if (static_cast<int>(s.entries.size()) >= s.maxDepth) {
    recordError(GL_STACK_OVERFLOW);
    return;
  }
  flushVertices();
  // The reference analyses the matrix being pushed.
  s.top().analyse();
  s.entries.push_back(s.top());
  s.exact.push_back(s.exactTop());
}

void Engine::popMatrix() {
  FGL_COMPILED(popMatrix());
  if (rejectInsideBeginEnd()) return;
  MatrixStack& s = currentStack();
  if (s.entries.size() <= 1) {
    recordError(GL_STACK_UNDERFLOW);
    return;
  }
  beforeStateChange();
  s.entries.pop_back();
  s.exact.pop_back();
}

void Engine::viewport(GLint x, GLint y, GLsizei w, GLsizei h) {
  FGL_COMPILED(viewport(x, y, w, h));
  FGL_TOUCH(st_.viewport, GL_VIEWPORT_BIT);
  if (rejectInsideBeginEnd()) return;
  if (w < 0 || h < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  beforeStateChange();
  // The reference clamps the origin to its viewport bounds; this also keeps
  // window coordinates (and the fixed-point edge products) in range.
  st_.viewport.x = std::clamp(x, -2 * kMaxViewportDim, 2 * kMaxViewportDim - 1);
  st_.viewport.y = std::clamp(y, -2 * kMaxViewportDim, 2 * kMaxViewportDim - 1);
  st_.viewport.width = std::min(w, kMaxViewportDim);
  st_.viewport.height = std::min(h, kMaxViewportDim);
  viewportInitialised_ = true;
}

void Engine::depthRange(double n, double f) {
  FGL_COMPILED(depthRange(n, f));
  FGL_TOUCH(st_.viewport, GL_VIEWPORT_BIT);
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  // The reference keeps the depth range in float.
  st_.viewport.nearVal = static_cast<float>(std::clamp(n, 0.0, 1.0));
  st_.viewport.farVal = static_cast<float>(std::clamp(f, 0.0, 1.0));
}

void Engine::clipPlane(GLenum plane, const double eq[4]) {
  if (compile_.active && eq) {
    const std::array<double, 4> copy{eq[0], eq[1], eq[2], eq[3]};
    if (!recordCompiled([plane, copy](Engine& e) { e.clipPlane(plane, copy.data()); })) return;
  }
  FGL_TOUCH(st_.transform.eyeClipPlanes, GL_TRANSFORM_BIT);
  if (rejectInsideBeginEnd()) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  Matrix& mv = st_.transform.modelview.top();
  const float* inv = mv.inverse();
  const float e[4] = {static_cast<float>(eq[0]), static_cast<float>(eq[1]), static_cast<float>(eq[2]),
                      static_cast<float>(eq[3])};
  // Exact mode: the plane times the inverse modelview, in double.
  st_.transform.eyeClipPlanesExact[plane - GL_CLIP_PLANE0] =
      glm::transpose(glm::inverse(st_.transform.modelview.exactTop())) * glm::dvec4(eq[0], eq[1], eq[2], eq[3]);
  auto& out = st_.transform.eyeClipPlanes[plane - GL_CLIP_PLANE0];
  for (int i = 0; i < 4; ++i)
    out[static_cast<size_t>(i)] = e[0] * inv[4 * i] + e[1] * inv[4 * i + 1] + e[2] * inv[4 * i + 2] + e[3] * inv[4 * i + 3];
}

void Engine::getClipPlane(GLenum plane, double eq[4]) {
  if (rejectInsideBeginEnd()) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  const auto& p = st_.transform.eyeClipPlanes[plane - GL_CLIP_PLANE0];
  for (int i = 0; i < 4; ++i) eq[i] = p[static_cast<size_t>(i)];
}

// ---------------------------------------------------------------- rasterisation

void Engine::cullFace(GLenum mode) {
  FGL_COMPILED(cullFace(mode));
  FGL_TOUCH(st_.raster, GL_POLYGON_BIT);
  if (rejectInsideBeginEnd()) return;
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.raster.cullFace = mode;
}

void Engine::frontFace(GLenum mode) {
  FGL_COMPILED(frontFace(mode));
  FGL_TOUCH(st_.raster, GL_POLYGON_BIT);
  if (rejectInsideBeginEnd()) return;
  if (mode != GL_CW && mode != GL_CCW) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.raster.frontFace = mode;
}

void Engine::polygonMode(GLenum face, GLenum mode) {
  FGL_COMPILED(polygonMode(face, mode));
  FGL_TOUCH(st_.raster, GL_POLYGON_BIT);
  if (rejectInsideBeginEnd()) return;
  if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
      (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  if (face != GL_BACK) st_.raster.polygonModeFront = mode;
  if (face != GL_FRONT) st_.raster.polygonModeBack = mode;
}

void Engine::polygonOffset(float factor, float units) {
  FGL_COMPILED(polygonOffset(factor, units));
  FGL_TOUCH(st_.raster, GL_POLYGON_BIT);
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  st_.raster.offsetFactor = factor;
  st_.raster.offsetUnits = units;
}

void Engine::lineWidth(float width) {
  FGL_COMPILED(lineWidth(width));
  FGL_TOUCH(st_.raster, GL_LINE_BIT);
  if (rejectInsideBeginEnd()) return;
  if (width <= 0.0f) {  // NaN passes, as in the reference
    recordError(GL_INVALID_VALUE);
    return;
  }
  beforeStateChange();
  st_.raster.lineWidth = width;
}

void Engine::lineStipple(GLint factor, GLushort pattern) {
  FGL_COMPILED(lineStipple(factor, pattern));
  FGL_TOUCH(st_.raster, GL_LINE_BIT);
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  st_.raster.lineStippleFactor = std::clamp(factor, 1, 256);
  st_.raster.lineStipplePattern = pattern;
}

void Engine::pointSize(float size) {
  FGL_COMPILED(pointSize(size));
  FGL_TOUCH(st_.raster, GL_POINT_BIT);
  if (rejectInsideBeginEnd()) return;
  if (size <= 0.0f) {  // NaN passes, as in the reference
    recordError(GL_INVALID_VALUE);
    return;
  }
  beforeStateChange();
  st_.raster.pointSize = size;
}

void Engine::hint(GLenum target, GLenum mode) {
  FGL_COMPILED(hint(target, mode));
  FGL_TOUCH(st_.hints, GL_HINT_BIT);
  if (rejectInsideBeginEnd()) return;
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  HintState& h = st_.hints;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: h.perspectiveCorrection = mode; break;
    case GL_POINT_SMOOTH_HINT: h.pointSmooth = mode; break;
    case GL_LINE_SMOOTH_HINT: h.lineSmooth = mode; break;
    case GL_POLYGON_SMOOTH_HINT: h.polygonSmooth = mode; break;
    case GL_FOG_HINT: h.fog = mode; break;
    case GL_TEXTURE_COMPRESSION_HINT: case GL_GENERATE_MIPMAP_HINT: break;  // accepted, no effect
    default: recordError(GL_INVALID_ENUM); return;
  }
}

// ---------------------------------------------------------------- fragment state

void Engine::scissor(GLint x, GLint y, GLsizei w, GLsizei h) {
  FGL_COMPILED(scissor(x, y, w, h));
  FGL_TOUCH(st_.scissor, GL_SCISSOR_BIT);
  if (rejectInsideBeginEnd()) return;
  if (w < 0 || h < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  beforeStateChange();
  st_.scissor.x = x;
  st_.scissor.y = y;
  st_.scissor.width = w;
  st_.scissor.height = h;
}

void Engine::depthFunc(GLenum func) {
  FGL_COMPILED(depthFunc(func));
  FGL_TOUCH(st_.depth, GL_DEPTH_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  if (!isCompareFunc(func)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.depth.func = func;
}

void Engine::depthMask(bool flag) {
  FGL_COMPILED(depthMask(flag));
  FGL_TOUCH(st_.depth, GL_DEPTH_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  st_.depth.writeMask = flag;
}

void Engine::clearDepth(double depth) {
  FGL_COMPILED(clearDepth(depth));
  FGL_TOUCH(st_.depth, GL_DEPTH_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  st_.depth.clearValue = std::clamp(depth, 0.0, 1.0);
}

void Engine::clearColor(float r, float g, float b, float a) {
  FGL_COMPILED(clearColor(r, g, b, a));
  FGL_TOUCH(st_.color, GL_COLOR_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  st_.color.clearColor = {r, g, b, a};
}

void Engine::clearStencil(GLint s) {
  FGL_COMPILED(clearStencil(s));
  FGL_TOUCH(st_.stencil, GL_STENCIL_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  st_.stencil.clearValue = s;
}

void Engine::colorMask(bool r, bool g, bool b, bool a) {
  FGL_COMPILED(colorMask(r, g, b, a));
  FGL_TOUCH(st_.color, GL_COLOR_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  st_.color.writeMask = {r, g, b, a};
}

void Engine::alphaFunc(GLenum func, float ref) {
  FGL_COMPILED(alphaFunc(func, ref));
  FGL_TOUCH(st_.color, GL_COLOR_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  if (!isCompareFunc(func)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.color.alphaFunc = func;
  st_.color.alphaRef = std::clamp(ref, 0.0f, 1.0f);
}

void Engine::blendFunc(GLenum src, GLenum dst) {
  FGL_COMPILED(blendFunc(src, dst));
  FGL_TOUCH(st_.color, GL_COLOR_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  if (!(isBlendSrc(src) || isConstantFactor(src)) || !(isBlendDst(dst) || isConstantFactor(dst))) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.color.blendSrc = src;
  st_.color.blendDst = dst;
}

void Engine::stencilFunc(GLenum func, GLint ref, GLuint mask) {
  FGL_COMPILED(stencilFunc(func, ref, mask));
  FGL_TOUCH(st_.stencil, GL_STENCIL_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  if (!isCompareFunc(func)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.stencil.func = func;
  st_.stencil.ref = ref;
  st_.stencil.valueMask = mask;
}

void Engine::stencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  FGL_COMPILED(stencilOp(fail, zfail, zpass));
  FGL_TOUCH(st_.stencil, GL_STENCIL_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  auto valid = [](GLenum op) {
    return op == GL_KEEP || op == GL_ZERO || op == GL_REPLACE || op == GL_INCR || op == GL_DECR || op == GL_INVERT ||
           op == GL_INCR_WRAP || op == GL_DECR_WRAP;
  };
  if (!valid(fail) || !valid(zfail) || !valid(zpass)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.stencil.failOp = fail;
  st_.stencil.depthFailOp = zfail;
  st_.stencil.passOp = zpass;
}

void Engine::stencilMask(GLuint mask) {
  FGL_COMPILED(stencilMask(mask));
  FGL_TOUCH(st_.stencil, GL_STENCIL_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  st_.stencil.writeMask = mask;
}

void Engine::shadeModel(GLenum mode) {
  FGL_COMPILED(shadeModel(mode));
  FGL_TOUCH(st_.lighting, GL_LIGHTING_BIT);
  if (rejectInsideBeginEnd()) return;
  if (mode != GL_FLAT && mode != GL_SMOOTH) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  beforeStateChange();
  st_.lighting.shadeModel = mode;
}

void Engine::logicOp(GLenum opcode) {
  FGL_COMPILED(logicOp(opcode));
  FGL_TOUCH(st_.color, GL_COLOR_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  if (opcode < GL_CLEAR || opcode > GL_SET) return recordError(GL_INVALID_ENUM);
  beforeStateChange();
  st_.color.logicOp = opcode;
}

void Engine::index(float c) {
  if (compile_.active && !recordCompiled([c](Engine& e) { e.index(c); }, true)) return;
  touchAttribGroups(GL_CURRENT_BIT);
  st_.current.index = c;  // valid inside glBegin/glEnd, like the other attributes
}

void Engine::clearIndex(float c) {
  FGL_COMPILED(clearIndex(c));
  FGL_TOUCH(st_.color, GL_COLOR_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  // The reference stores (GLuint) c; out-of-range values saturate here.
  st_.color.clearIndex = c >= 0.0f && c < 4294967296.0f ? static_cast<GLuint>(c) : 0u;
}

void Engine::indexMask(GLuint mask) {
  FGL_COMPILED(indexMask(mask));
  FGL_TOUCH(st_.color, GL_COLOR_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  st_.color.indexMask = mask;
}

void Engine::flush() {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  flushBitmapCache();
}

void Engine::finish() {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  flushBitmapCache();
}

}  // namespace fgl
