// Client vertex arrays: pointers, glArrayElement, glDrawArrays, glDrawElements,
// glInterleavedArrays.
#include <algorithm>
#include <cstring>

#include "core/engine.hpp"

namespace fgl {
namespace {

// One draw call is expanded into a vertex batch; past this many vertices the
// allocation is refused with GL_OUT_OF_MEMORY instead of exhausting memory.
constexpr GLsizei kMaxDrawVertices = 1 << 24;

int typeBytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

// Raw component as float (positions, texture coordinates: not normalised).
float fetchRaw(GLenum type, const uint8_t* p) {
  switch (type) {
    case GL_BYTE: return static_cast<float>(load<int8_t>(p));
    case GL_UNSIGNED_BYTE: return static_cast<float>(load<uint8_t>(p));
    case GL_SHORT: return static_cast<float>(load<int16_t>(p));
    case GL_UNSIGNED_SHORT: return static_cast<float>(load<uint16_t>(p));
    case GL_INT: return static_cast<float>(load<int32_t>(p));
    case GL_UNSIGNED_INT: return static_cast<float>(load<uint32_t>(p));
    case GL_DOUBLE: return static_cast<float>(load<double>(p));
    default: return load<float>(p);
  }
}

// Normalised component as the reference's vertex fetch converts it (the arrays
// become UNORM/SNORM vertex formats): x * (1 / (2^n - 1)) with the scale
// rounded to float, and for signed types the GL 4.2 rule x / (2^(n-1) - 1)
// clamped at -1 — unlike the immediate-mode glColor3b, which uses (2x + 1) / 255.
float fetchNormalized(GLenum type, const uint8_t* p) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return static_cast<float>(load<uint8_t>(p)) * static_cast<float>(1.0 / 255.0);
    case GL_UNSIGNED_SHORT: return static_cast<float>(load<uint16_t>(p)) * static_cast<float>(1.0 / 65535.0);
    case GL_UNSIGNED_INT: return static_cast<float>(load<uint32_t>(p) * (1.0 / 4294967295.0));
    case GL_BYTE: return std::max(static_cast<float>(load<int8_t>(p)) * static_cast<float>(1.0 / 127.0), -1.0f);
    case GL_SHORT: return std::max(static_cast<float>(load<int16_t>(p)) * static_cast<float>(1.0 / 32767.0), -1.0f);
    case GL_INT: return std::max(static_cast<float>(load<int32_t>(p) * (1.0 / 2147483647.0)), -1.0f);
    case GL_DOUBLE: return static_cast<float>(load<double>(p));
    default: return load<float>(p);
  }
}

const uint8_t* elementAddress(const ClientArray& a, int index, int componentBytes) {
  const int stride = a.stride != 0 ? a.stride : a.size * componentBytes;
  return static_cast<const uint8_t*>(a.pointer) + static_cast<int64_t>(stride) * index;
}

}  // namespace

void Engine::vertexPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
  if (rejectInsideBeginEnd()) return;
  if (size < 2 || size > 4) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (stride < 0) recordError(GL_INVALID_VALUE);  // and, like the reference, still applied
  flushVertices();
  st_.arrays.vertex = {st_.arrays.vertex.enabled, size, type, stride, ptr};
}

void Engine::normalPointer(GLenum type, GLsizei stride, const void* ptr) {
  if (rejectInsideBeginEnd()) return;
  if (type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (stride < 0) recordError(GL_INVALID_VALUE);  // and still applied
  flushVertices();
  st_.arrays.normal = {st_.arrays.normal.enabled, 3, type, stride, ptr};
}

void Engine::colorPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
  if (rejectInsideBeginEnd()) return;
  if (typeBytes(type) == 0) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (size == GL_BGRA) {  // GL 1.2 BGRA colour arrays: unsigned bytes only
    if (type != GL_UNSIGNED_BYTE) {
      recordError(GL_INVALID_OPERATION);
      return;
    }
  } else if (size < 3 || size > 4) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  if (stride < 0) recordError(GL_INVALID_VALUE);  // and still applied
  flushVertices();
  st_.arrays.color = {st_.arrays.color.enabled, size, type, stride, ptr};
}

void Engine::texCoordPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
  if (rejectInsideBeginEnd()) return;
  if (size < 1 || size > 4) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (stride < 0) recordError(GL_INVALID_VALUE);  // and still applied
  flushVertices();
  st_.arrays.texCoord = {st_.arrays.texCoord.enabled, size, type, stride, ptr};
}

void Engine::edgeFlagPointer(GLsizei stride, const void* ptr) {
  if (rejectInsideBeginEnd()) return;
  if (stride < 0) recordError(GL_INVALID_VALUE);  // and still applied
  flushVertices();
  st_.arrays.edgeFlag = {st_.arrays.edgeFlag.enabled, 1, GL_UNSIGNED_BYTE, stride, ptr};
}

void Engine::indexPointer(GLenum type, GLsizei stride, const void* ptr) {
  if (rejectInsideBeginEnd()) return;
  if (stride < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  if (type != GL_UNSIGNED_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  st_.arrays.index = {st_.arrays.index.enabled, 1, type, stride, ptr};
}

void Engine::enableClientState(GLenum array, bool enable) {
  if (rejectInsideBeginEnd()) return;
  ClientArray* a = nullptr;
  switch (array) {
    case GL_VERTEX_ARRAY: a = &st_.arrays.vertex; break;
    case GL_NORMAL_ARRAY: a = &st_.arrays.normal; break;
    case GL_COLOR_ARRAY: a = &st_.arrays.color; break;
    case GL_TEXTURE_COORD_ARRAY: a = &st_.arrays.texCoord; break;
    case GL_EDGE_FLAG_ARRAY: a = &st_.arrays.edgeFlag; break;
    case GL_INDEX_ARRAY: a = &st_.arrays.index; break;
    default: recordError(GL_INVALID_ENUM); return;
  }
  flushVertices();
  a->enabled = enable;
}

void Engine::getPointerv(GLenum pname, void** params) {
  if (rejectInsideBeginEnd() || !params) return;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: *params = const_cast<void*>(st_.arrays.vertex.pointer); return;
    case GL_NORMAL_ARRAY_POINTER: *params = const_cast<void*>(st_.arrays.normal.pointer); return;
    case GL_COLOR_ARRAY_POINTER: *params = const_cast<void*>(st_.arrays.color.pointer); return;
    case GL_TEXTURE_COORD_ARRAY_POINTER: *params = const_cast<void*>(st_.arrays.texCoord.pointer); return;
    case GL_EDGE_FLAG_ARRAY_POINTER: *params = const_cast<void*>(st_.arrays.edgeFlag.pointer); return;
    case GL_INDEX_ARRAY_POINTER: *params = const_cast<void*>(st_.arrays.index.pointer); return;
    // selection and feedback
    case GL_FEEDBACK_BUFFER_POINTER: *params = selectFeedback_.feedbackBuffer; return;
    case GL_SELECTION_BUFFER_POINTER: *params = selectFeedback_.selectBuffer; return;
    default: recordError(GL_INVALID_ENUM); return;
  }
}

void Engine::fetchArrayElement(int index, RawVertex& v) const {
  const ClientArrays& A = st_.arrays;
  std::memcpy(v.color, st_.current.color.data(), sizeof(v.color));
  std::memcpy(v.secondaryColor, st_.current.secondaryColor.data(), sizeof(v.secondaryColor));
  std::memcpy(v.normal, st_.current.normal.data(), sizeof(v.normal));
  std::memcpy(v.texCoord, st_.current.texCoord.data(), sizeof(v.texCoord));
  v.edgeFlag = st_.current.edgeFlag;
  v.position[0] = v.position[1] = v.position[2] = 0.0f;
  v.position[3] = 1.0f;
  if (A.vertex.enabled && A.vertex.pointer) {
    const int cb = typeBytes(A.vertex.type);
    const uint8_t* p = elementAddress(A.vertex, index, cb);
    for (int c = 0; c < A.vertex.size; ++c) v.position[c] = fetchRaw(A.vertex.type, p + c * cb);
  }
  if (A.normal.enabled && A.normal.pointer) {
    const int cb = typeBytes(A.normal.type);
    const uint8_t* p = elementAddress(A.normal, index, cb);
    for (int c = 0; c < 3; ++c) v.normal[c] = fetchNormalized(A.normal.type, p + c * cb);
  }
  if (A.color.enabled && A.color.pointer) {
    const int cb = typeBytes(A.color.type);
    if (A.color.size == GL_BGRA) {
      ClientArray bgra = A.color;
      bgra.size = 4;
      const uint8_t* p = elementAddress(bgra, index, cb);
      static constexpr int kFromBgra[4] = {2, 1, 0, 3};
      for (int c = 0; c < 4; ++c) v.color[c] = fetchNormalized(A.color.type, p + kFromBgra[c] * cb);
    } else {
      const uint8_t* p = elementAddress(A.color, index, cb);
      for (int c = 0; c < A.color.size; ++c) v.color[c] = fetchNormalized(A.color.type, p + c * cb);
      if (A.color.size == 3) v.color[3] = 1.0f;
    }
  }
  if (A.texCoord.enabled && A.texCoord.pointer) {
    const int cb = typeBytes(A.texCoord.type);
    const uint8_t* p = elementAddress(A.texCoord, index, cb);
    v.texCoord[0] = v.texCoord[1] = v.texCoord[2] = 0.0f;
    v.texCoord[3] = 1.0f;
    for (int c = 0; c < A.texCoord.size; ++c) v.texCoord[c] = fetchRaw(A.texCoord.type, p + c * cb);
  }
  if (A.edgeFlag.enabled && A.edgeFlag.pointer) v.edgeFlag = *elementAddress(A.edgeFlag, index, 1) == 1;
}

void Engine::arrayElement(GLint i) {
  if (i < 0) return;  // no error in the reference; fixedgl refuses to read before the array
  RawVertex v;
  fetchArrayElement(i, v);
  // glArrayElement behaves as the glColor/glNormal/glTexCoord/glEdgeFlag/glVertex
  // calls for the enabled arrays, in that order: it sets the current values,
  // makes them per-vertex data, and emits a vertex when the vertex array is on.
  const ClientArrays& A = st_.arrays;
  if (A.edgeFlag.enabled) edgeFlag(v.edgeFlag);
  if (A.texCoord.enabled) texCoord(v.texCoord[0], v.texCoord[1], v.texCoord[2], v.texCoord[3]);
  if (A.color.enabled) color(v.color[0], v.color[1], v.color[2], v.color[3]);
  if (A.normal.enabled) normal(v.normal[0], v.normal[1], v.normal[2]);
  if (A.vertex.enabled) vertex(v.position[0], v.position[1], v.position[2], v.position[3]);
}

bool Engine::validateDrawMode(GLenum mode) {
  if (rejectInsideBeginEnd()) return false;
  if (mode == GL_PATCHES) {
    recordError(GL_INVALID_OPERATION);
    return false;
  }
  if (mode > GL_TRIANGLE_STRIP_ADJACENCY) {
    recordError(GL_INVALID_ENUM);
    return false;
  }
  return true;
}

void Engine::drawArrays(GLenum mode, GLint first, GLsizei count) {
  if (compile_.active) {
    if (first < 0) return compileArrayDraw(mode, count < 0 ? count : 0, [](GLsizei) { return int64_t(0); });
    return compileArrayDraw(mode, count, [first](GLsizei i) { return int64_t(first) + i; });
  }
  if (!validateDrawMode(mode)) return;
  if (count < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  flushVertices();
  // The reference raises no error for first < 0 and would read before the
  // arrays; fixedgl draws nothing rather than read out of bounds.
  if (first < 0) return;
  if (!st_.arrays.vertex.enabled || !st_.arrays.vertex.pointer || count == 0) return;
  if (count > kMaxDrawVertices) {
    recordError(GL_OUT_OF_MEMORY);
    return;
  }
  batch_.resize(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) fetchArrayElement(first + i, batch_[static_cast<size_t>(i)]);
  prims_.push_back(Prim{mode, 0, count, false});
  batchFromArrays_ = true;
  flushVertices();
  batchFromArrays_ = false;
}

void Engine::drawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  if (compile_.active) {
    // (The reference checks the type after mode and count, and reports GL_INVALID_VALUE.)
    const bool typeValid = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
    const auto* ip = static_cast<const uint8_t*>(indices);
    if (!ip) return compileArrayDraw(mode, count < 0 ? count : 0, [](GLsizei) { return int64_t(0); }, typeValid);
    return compileArrayDraw(mode, count, [ip, type](GLsizei i) -> int64_t {
      if (type == GL_UNSIGNED_BYTE) return ip[i];
      if (type == GL_UNSIGNED_SHORT) return load<uint16_t>(ip + 2 * i);
      return load<uint32_t>(ip + 4 * i);
    }, typeValid);
  }
  if (!validateDrawMode(mode)) return;
  if (count < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  flushVertices();
  if (!st_.arrays.vertex.enabled || !st_.arrays.vertex.pointer || count == 0 || !indices) return;
  if (count > kMaxDrawVertices) {
    recordError(GL_OUT_OF_MEMORY);
    return;
  }
  batch_.resize(static_cast<size_t>(count));
  const uint8_t* ip = static_cast<const uint8_t*>(indices);
  for (int i = 0; i < count; ++i) {
    uint32_t idx;
    if (type == GL_UNSIGNED_BYTE)
      idx = ip[i];
    else if (type == GL_UNSIGNED_SHORT)
      idx = load<uint16_t>(ip + 2 * i);
    else
      idx = load<uint32_t>(ip + 4 * i);
    fetchArrayElement(static_cast<int>(std::min<uint32_t>(idx, 0x7fffffffu)), batch_[static_cast<size_t>(i)]);
  }
  prims_.push_back(Prim{mode, 0, count, true});
  batchIndexed_ = true;
  batchFromArrays_ = true;
  flushVertices();
  batchFromArrays_ = false;
}

void Engine::interleavedArrays(GLenum format, GLsizei stride, const void* ptr) {
  if (rejectInsideBeginEnd()) return;
  if (stride < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  // Layout per format (spec table 2.5): texcoord size, colour size/type, normal, vertex size; offsets follow.
  int tc = 0, cs = 0, vs = 0;
  GLenum ctype = GL_FLOAT;
  bool normal = false;
  switch (format) {
    case GL_V2F: vs = 2; break;
    case GL_V3F: vs = 3; break;
    case GL_C4UB_V2F: cs = 4; ctype = GL_UNSIGNED_BYTE; vs = 2; break;
    case GL_C4UB_V3F: cs = 4; ctype = GL_UNSIGNED_BYTE; vs = 3; break;
    case GL_C3F_V3F: cs = 3; vs = 3; break;
    case GL_N3F_V3F: normal = true; vs = 3; break;
    case GL_C4F_N3F_V3F: cs = 4; normal = true; vs = 3; break;
    case GL_T2F_V3F: tc = 2; vs = 3; break;
    case GL_T4F_V4F: tc = 4; vs = 4; break;
    case GL_T2F_C4UB_V3F: tc = 2; cs = 4; ctype = GL_UNSIGNED_BYTE; vs = 3; break;
    case GL_T2F_C3F_V3F: tc = 2; cs = 3; vs = 3; break;
    case GL_T2F_N3F_V3F: tc = 2; normal = true; vs = 3; break;
    case GL_T2F_C4F_N3F_V3F: tc = 2; cs = 4; normal = true; vs = 3; break;
    case GL_T4F_C4F_N3F_V4F: tc = 4; cs = 4; normal = true; vs = 4; break;
    default: recordError(GL_INVALID_ENUM); return;
  }
  const int f = 4;
  const int colorBytes = cs == 0 ? 0 : (ctype == GL_UNSIGNED_BYTE ? 4 : cs * f);
  const int pc = tc * f;
  const int pn = pc + colorBytes;
  const int pv = pn + (normal ? 3 * f : 0);
  const int s = stride != 0 ? stride : pv + vs * f;
  // Integer arithmetic: ptr may be null (nothing to draw from, but legal), and
  // offsetting a null pointer is undefined behaviour.
  const auto at = [ptr](int offset) {
    return reinterpret_cast<const void*>(reinterpret_cast<uintptr_t>(ptr) + static_cast<uintptr_t>(offset));
  };
  flushVertices();
  ClientArrays& A = st_.arrays;
  A.texCoord.enabled = tc != 0;
  if (tc) A.texCoord = {true, tc, GL_FLOAT, s, ptr};
  A.color.enabled = cs != 0;
  if (cs) A.color = {true, cs, ctype, s, at(pc)};
  A.normal.enabled = normal;
  if (normal) A.normal = {true, 3, GL_FLOAT, s, at(pn)};
  A.vertex = {true, vs, GL_FLOAT, s, at(pv)};
  A.edgeFlag.enabled = false;
  A.index.enabled = false;
}

}  // namespace fgl
