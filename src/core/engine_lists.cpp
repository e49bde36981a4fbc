// Display lists: glNewList/glEndList compilation, glCallList(s) execution.
//
// While a list is compiled, every command that the spec says is compiled stores
// a closure over copies of its arguments (FGL_COMPILED at the top of the
// command) and, for GL_COMPILE, does nothing else. Vertices between glBegin and
// glEnd go into a vertex node instead; any other compiled command closes the
// node. A node is replayed as one indexed draw with the attributes given inside
// it as per-vertex data and the others taken from the current values at
// execution, then the current values become those of its last vertex — the way
// the reference compiles and replays lists, which decides the GL_QUADS
// diagonal, which attributes the lighting reads as constants, and how line
// strips are stippled. GL_COMPILE_AND_EXECUTE executes a node call by call when
// it is closed (the reference's loopback), like immediate mode.
#include <algorithm>
#include <cstring>

#include "core/engine.hpp"

namespace fgl {
namespace {

constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING, the reference's value

bool validPrimitive(GLenum mode) { return mode <= GL_TRIANGLE_STRIP_ADJACENCY && mode != GL_PATCHES; }

}  // namespace

// ---------------------------------------------------------------- names

GLuint Engine::genLists(GLsizei range) {
  if (rejectInsideBeginEnd()) return 0;
  if (range < 0) {
    recordError(GL_INVALID_VALUE);
    return 0;
  }
  return lists_.generate(range);
}

void Engine::deleteLists(GLuint list, GLsizei range) {
  if (rejectInsideBeginEnd()) return;
  if (range < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  lists_.remove(list, range);
}

GLboolean Engine::isList(GLuint list) {
  if (rejectInsideBeginEnd()) return GL_FALSE;
  return list != 0 && lists_.exists(list) ? GL_TRUE : GL_FALSE;
}

void Engine::listBase(GLuint base) {
  FGL_COMPILED(listBase(base));
  touchAttribGroups(GL_LIST_BIT);
  if (rejectInsideBeginEnd()) return;
  listBase_ = base;
}

// ---------------------------------------------------------------- compilation

void Engine::newList(GLuint list, GLenum mode) {
  flushVertices();
  if (rejectInsideBeginEnd()) return;
  if (list == 0) return recordError(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return recordError(GL_INVALID_ENUM);
  if (compile_.active) return recordError(GL_INVALID_OPERATION);
  compile_ = ListCompiler{};
  compile_.active = true;
  compile_.execute = mode == GL_COMPILE_AND_EXECUTE;
  compile_.name = list;
  compile_.list = std::make_shared<DisplayList>();
  // Compiled vertices start from the current attributes (those given inside a
  // node replace them; the others are read again at execution).
  std::memcpy(compile_.current.color, st_.current.color.data(), sizeof(compile_.current.color));
  std::memcpy(compile_.current.secondaryColor, st_.current.secondaryColor.data(), sizeof(compile_.current.secondaryColor));
  std::memcpy(compile_.current.normal, st_.current.normal.data(), sizeof(compile_.current.normal));
  std::memcpy(compile_.current.texCoord, st_.current.texCoord.data(), sizeof(compile_.current.texCoord));
  compile_.current.edgeFlag = st_.current.edgeFlag;
}

void Engine::endList() {
  if (compile_.active) closeListNode();
  flushVertices();
  if (compile_.execute && compile_.inBeginEnd) recordError(GL_INVALID_OPERATION);
  if (!compile_.active) return recordError(GL_INVALID_OPERATION);
  lists_.store(compile_.name, std::move(compile_.list));
  compile_ = ListCompiler{};
}

bool Engine::recordCompiled(ListCommand command, bool validInsideBeginEnd) {
  if ((compile_.inBeginEnd && !compile_.opcodeBeginEnd) && !validInsideBeginEnd) {
    compileError(GL_INVALID_OPERATION);
    return false;
  }
  closeListNode();
  compile_.list->commands.push_back(std::move(command));
  return compile_.execute;
}

void Engine::compileError(GLenum error) {
  // Stored in the list (raised when it executes), and raised now as well when
  // the list is also being executed.
  compile_.list->commands.push_back([error](Engine& e) { e.recordError(error); });
  if (compile_.execute) recordError(error);
}

void Engine::compileBegin(GLenum mode) {
  if (!validPrimitive(mode)) return compileError(mode == GL_PATCHES ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
  if (compile_.inBeginEnd) return compileError(GL_INVALID_OPERATION);
  compile_.inBeginEnd = true;
  compile_.opcodeBeginEnd = false;
  compile_.node.prims.push_back(ListPrim{mode, static_cast<int>(compile_.node.vertices.size()), 0, false});
}

void Engine::compileEnd() {
  if (!compile_.inBeginEnd || compile_.opcodeBeginEnd) {
    // Outside a compiled block: stored as a command (the list may be called
    // inside a glBegin/glEnd the application started).
    compile_.inBeginEnd = compile_.opcodeBeginEnd = false;
    closeListNode();
    compile_.list->commands.push_back([](Engine& e) { e.end(); });
    if (compile_.execute) {
      compile_.active = false;  // executed, not compiled again
      end();
      compile_.active = true;
    }
    return;
  }
  ListPrim& p = compile_.node.prims.back();
  p.count = static_cast<int>(compile_.node.vertices.size()) - p.start;
  p.ended = true;
  compile_.inBeginEnd = false;
}

void Engine::compileVertex(const float pos[4]) {
  if (!compile_.inBeginEnd || compile_.opcodeBeginEnd) {
    const float x = pos[0], y = pos[1], z = pos[2], w = pos[3];
    closeListNode();
    compile_.list->commands.push_back([=](Engine& e) { e.vertex(x, y, z, w); });
    if (compile_.execute) {
      compile_.active = false;
      vertex(x, y, z, w);
      compile_.active = true;
    }
    return;
  }
  RawVertex v = compile_.current;
  std::memcpy(v.position, pos, sizeof(v.position));
  compile_.node.vertices.push_back(v);
}

// An attribute call while compiling: per-vertex data of the node inside a
// compiled glBegin/glEnd, a stored command outside.
bool Engine::compileAttribute(uint8_t attrib, const float* values) {
  if (!compile_.inBeginEnd || compile_.opcodeBeginEnd) {
    closeListNode();
    std::array<float, 4> v{};
    const int n = attrib == kListNormal ? 3 : attrib == kListEdgeFlag ? 1 : 4;
    std::copy_n(values, n, v.begin());
    storeListAttribute(attrib, values);
    compile_.list->commands.push_back([attrib, v](Engine& e) { e.setAttribute(attrib, v.data()); });
    return compile_.execute;
  }
  ListVertexNode& node = compile_.node;
  if (!(node.attribs & attrib)) {
    const ListPrim& p = node.prims.back();
    const int inThisBlock = static_cast<int>(node.vertices.size()) - p.start;
    if (inThisBlock == 0 && p.start > 0) {
      // A new vertex format: the blocks before this one become their own node.
      const ListPrim open = p;
      node.prims.pop_back();
      closeListNode();
      compile_.node.prims.push_back(ListPrim{open.mode, 0, 0, false});
    }
    // (Within a block the earlier vertices keep the value the list had.)
    compile_.node.attribs |= attrib;
  }
  storeListAttribute(attrib, values);
  return false;
}

void Engine::storeListAttribute(uint8_t attrib, const float* v) {
  RawVertex& c = compile_.current;
  switch (attrib) {
    case kListColor: std::copy_n(v, 4, c.color); break;
    case kListSecondaryColor: std::copy_n(v, 4, c.secondaryColor); break;
    case kListNormal: std::copy_n(v, 3, c.normal); break;
    case kListTexCoord: std::copy_n(v, 4, c.texCoord); break;
    default: c.edgeFlag = v[0] != 0.0f; break;
  }
}

void Engine::setAttribute(uint8_t attrib, const float* v) {
  switch (attrib) {
    case kListColor: color(v[0], v[1], v[2], v[3]); break;
    case kListSecondaryColor: secondaryColor(v[0], v[1], v[2]); break;
    case kListNormal: normal(v[0], v[1], v[2]); break;
    case kListTexCoord: texCoord(v[0], v[1], v[2], v[3]); break;
    default: edgeFlag(v[0] != 0.0f); break;
  }
}

void Engine::closeListNode() {
  ListVertexNode& node = compile_.node;
  if (node.prims.empty()) return;
  if (compile_.inBeginEnd && !compile_.opcodeBeginEnd && !node.prims.back().ended) {
    // Cut inside a block (glCallList inside glBegin/glEnd, or glEndList): the
    // node is replayed call by call, and the block's rest becomes commands.
    ListPrim& p = node.prims.back();
    p.count = static_cast<int>(node.vertices.size()) - p.start;
    p.ended = false;
    node.inlineCommands.emplace_back(static_cast<int>(node.vertices.size()), ListCommand{});
    compile_.opcodeBeginEnd = true;
  }
  auto compiled = std::make_shared<ListVertexNode>(std::move(node));
  compile_.node = ListVertexNode{};
  if (!compiled->vertices.empty()) compiled->lastVertex = compiled->vertices.back();
  if (compiled->inlineCommands.empty()) compileListDraws(*compiled);
  compile_.list->commands.push_back([compiled](Engine& e) { e.executeListNode(*compiled); });
  if (compile_.execute) {
    const bool active = compile_.active;
    compile_.active = false;
    loopbackListNode(*compiled);
    compile_.active = active;
  }
}

// ---------------------------------------------------------------- execution

void Engine::callList(GLuint list) {
  if (compile_.active) {
    // Valid inside glBegin/glEnd; the reference cuts the node there.
    if (compile_.inBeginEnd && !compile_.opcodeBeginEnd) closeListNode();
    compile_.materialKnown.fill(false);
    if (!recordCompiled([list](Engine& e) { e.callList(list); }, true)) return;
  }
  const bool active = compile_.active;
  compile_.active = false;
  executeList(list);
  compile_.active = active;
}

void Engine::callLists(GLsizei n, GLenum type, const void* names) {
  int bytes = 0;
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: bytes = 1; break;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: bytes = 2; break;
    case GL_3_BYTES: bytes = 3; break;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: bytes = 4; break;
    default: break;
  }
  if (compile_.active) {
    if (compile_.inBeginEnd && !compile_.opcodeBeginEnd) closeListNode();
    compile_.materialKnown.fill(false);
    std::vector<uint8_t> copy;
    if (n > 0 && bytes > 0 && names) {
      const auto* p = static_cast<const uint8_t*>(names);
      copy.assign(p, p + static_cast<size_t>(n) * static_cast<size_t>(bytes));
    }
    auto shared = std::make_shared<const std::vector<uint8_t>>(std::move(copy));
    const bool hadNames = names != nullptr;
    if (!recordCompiled([n, type, shared, hadNames](Engine& e) { e.callLists(n, type, hadNames ? shared->data() : nullptr); },
                        true))
      return;
  }
  if (type < GL_BYTE || type > GL_4_BYTES) return recordError(GL_INVALID_ENUM);
  if (n < 0) return recordError(GL_INVALID_VALUE);
  if (n == 0 || !names) return;
  const auto* p = static_cast<const uint8_t*>(names);
  const bool active = compile_.active;
  compile_.active = false;
  for (GLsizei i = 0; i < n; ++i) {
    const uint8_t* q = p + static_cast<size_t>(i) * static_cast<size_t>(bytes);
    int64_t offset = 0;
    switch (type) {
      case GL_BYTE: offset = static_cast<int8_t>(q[0]); break;
      case GL_UNSIGNED_BYTE: offset = q[0]; break;
      case GL_SHORT: { int16_t s; std::memcpy(&s, q, 2); offset = s; break; }
      case GL_UNSIGNED_SHORT: { uint16_t s; std::memcpy(&s, q, 2); offset = s; break; }
      case GL_INT: { int32_t s; std::memcpy(&s, q, 4); offset = s; break; }
      case GL_UNSIGNED_INT: { uint32_t s; std::memcpy(&s, q, 4); offset = s; break; }
      case GL_FLOAT: {
        float f; std::memcpy(&f, q, 4);
        offset = f >= -2147483648.0f && f < 2147483648.0f ? static_cast<int64_t>(f) : 0;
        break;
      }
      case GL_2_BYTES: offset = q[0] * 256 + q[1]; break;
      case GL_3_BYTES: offset = (q[0] * 256 + q[1]) * 256 + q[2]; break;
      default: offset = ((int64_t(q[0]) * 256 + q[1]) * 256 + q[2]) * 256 + q[3]; break;
    }
    executeList(static_cast<GLuint>(listBase_ + static_cast<uint32_t>(offset)));
  }
  compile_.active = active;
}

void Engine::executeList(GLuint name) {
  if (name == 0 || listDepth_ >= kMaxListNesting) return;
  const std::shared_ptr<const DisplayList> list = lists_.find(name);
  if (!list) return;
  ++listDepth_;
  for (const ListCommand& c : list->commands) c(*this);
  --listDepth_;
}

void Engine::executeListNode(const ListVertexNode& node) {
  if (inBeginEnd_) {
    // The node starts primitives: not possible inside the application's own
    // glBegin/glEnd.
    if (!node.prims.empty()) recordError(GL_INVALID_OPERATION);
    return;
  }
  if (!node.inlineCommands.empty()) return loopbackListNode(node);
  flushVertices();
  if (!node.drawVertices.empty()) {
    batch_ = node.drawVertices;
    const uint8_t a = node.attribs;
    for (RawVertex& v : batch_) {
      if (!(a & kListColor)) std::memcpy(v.color, st_.current.color.data(), sizeof(v.color));
      if (!(a & kListSecondaryColor))
        std::memcpy(v.secondaryColor, st_.current.secondaryColor.data(), sizeof(v.secondaryColor));
      if (!(a & kListNormal)) std::memcpy(v.normal, st_.current.normal.data(), sizeof(v.normal));
      if (!(a & kListTexCoord)) std::memcpy(v.texCoord, st_.current.texCoord.data(), sizeof(v.texCoord));
      if (!(a & kListEdgeFlag)) v.edgeFlag = st_.current.edgeFlag;
    }
    for (const ListDraw& d : node.draws) prims_.push_back(Prim{d.mode, d.start, d.count, true});
    formatHasColor_ = (a & kListColor) != 0;
    batchIndexed_ = true;
    drawBatch();
    prims_.clear();
    batch_.clear();
    processedCount_ = 0;
    batchIndexed_ = false;
    formatHasPosition_ = formatHasColor_ = false;
  }
  if (node.updatesCurrent && !node.vertices.empty()) {
    if (node.attribs) touchAttribGroups(GL_CURRENT_BIT);
    const RawVertex& v = node.lastVertex;
    const uint8_t a = node.attribs;
    if (a & kListColor) st_.current.color = {v.color[0], v.color[1], v.color[2], v.color[3]};
    if (a & kListSecondaryColor)
      st_.current.secondaryColor = {v.secondaryColor[0], v.secondaryColor[1], v.secondaryColor[2], v.secondaryColor[3]};
    if (a & kListNormal) st_.current.normal = {v.normal[0], v.normal[1], v.normal[2]};
    if (a & kListTexCoord) st_.current.texCoord = {v.texCoord[0], v.texCoord[1], v.texCoord[2], v.texCoord[3]};
    if (a & kListEdgeFlag) st_.current.edgeFlag = v.edgeFlag;
    if (a & kListColor) updateColorMaterialFromCurrent();
  }
}

// Replays a node as the immediate-mode calls that compiled it.
void Engine::loopbackListNode(const ListVertexNode& node) {
  size_t nextInline = 0;
  auto runInline = [&](int beforeVertex) {
    while (nextInline < node.inlineCommands.size() && node.inlineCommands[nextInline].first <= beforeVertex) {
      if (node.inlineCommands[nextInline].second) node.inlineCommands[nextInline].second(*this);
      ++nextInline;
    }
  };
  for (const ListPrim& p : node.prims) {
    begin(p.mode);
    for (int i = p.start; i < p.start + p.count; ++i) {
      runInline(i);
      const RawVertex& v = node.vertices[static_cast<size_t>(i)];
      if (node.attribs & kListEdgeFlag) edgeFlag(v.edgeFlag);
      if (node.attribs & kListTexCoord) texCoord(v.texCoord[0], v.texCoord[1], v.texCoord[2], v.texCoord[3]);
      if (node.attribs & kListSecondaryColor) secondaryColor(v.secondaryColor[0], v.secondaryColor[1], v.secondaryColor[2]);
      if (node.attribs & kListColor) color(v.color[0], v.color[1], v.color[2], v.color[3]);
      if (node.attribs & kListNormal) normal(v.normal[0], v.normal[1], v.normal[2]);
      vertex(v.position[0], v.position[1], v.position[2], v.position[3]);
    }
    runInline(p.start + p.count);
    if (p.ended) end();
  }
}

}  // namespace fgl

namespace fgl {

// glMaterial while compiling: face and pname are checked now (a bad one becomes
// the list's error), a value the list already set is not stored again, and
// inside a compiled glBegin/glEnd the call stays between its vertices.
bool Engine::compileMaterial(GLenum face, GLenum pname, const float* p, bool vectorCall) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) {
    compileError(GL_INVALID_ENUM);
    return false;
  }
  int n = 4;
  int props[2] = {-1, -1};  // ambient 0, diffuse 1, specular 2, emission 3, shininess 4, indexes 5
  switch (pname) {
    case GL_AMBIENT: props[0] = 0; break;
    case GL_DIFFUSE: props[0] = 1; break;
    case GL_SPECULAR: props[0] = 2; break;
    case GL_EMISSION: props[0] = 3; break;
    case GL_AMBIENT_AND_DIFFUSE: props[0] = 0; props[1] = 1; break;
    case GL_SHININESS: props[0] = 4; n = 1; break;
    case GL_COLOR_INDEXES: props[0] = 5; n = 3; break;
    default: compileError(GL_INVALID_ENUM); return false;
  }
  if (!p) return false;
  std::array<float, 4> v{};
  if (vectorCall || n == 1)
    std::copy_n(p, n, v.begin());
  else
    v[0] = p[0];
  bool changed = false;
  for (int f = 0; f < 2; ++f) {
    if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT)) continue;
    for (const int prop : props) {
      if (prop < 0) continue;
      const size_t i = static_cast<size_t>(prop + 6 * f);
      if (compile_.materialKnown[i] && std::memcmp(compile_.material[i].data(), v.data(), sizeof(float) * n) == 0) continue;
      compile_.materialKnown[i] = true;
      compile_.material[i] = v;
      changed = true;
    }
  }
  const bool execute = compile_.execute;
  if (!changed) return execute;
  ListCommand command = [face, pname, v](Engine& e) { e.material(face, pname, v.data(), true); };
  if (compile_.inBeginEnd && !compile_.opcodeBeginEnd) {
    compile_.node.inlineCommands.emplace_back(static_cast<int>(compile_.node.vertices.size()), std::move(command));
  } else {
    closeListNode();
    compile_.list->commands.push_back(std::move(command));
  }
  return execute;
}

}  // namespace fgl

namespace fgl {

// glDrawArrays/glDrawElements while compiling: the array contents are copied
// now, into a node of their own whose per-vertex attributes are the enabled
// arrays; replaying it leaves the current values alone.
void Engine::compileArrayDraw(GLenum mode, GLsizei count, const std::function<int64_t(GLsizei)>& element,
                              bool typeValid) {
  if (compile_.inBeginEnd && !compile_.opcodeBeginEnd) return compileError(GL_INVALID_OPERATION);
  if (!validPrimitive(mode)) return compileError(mode == GL_PATCHES ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
  if (count < 0 || !typeValid) return compileError(GL_INVALID_VALUE);
  closeListNode();
  const ClientArrays& A = st_.arrays;
  ListVertexNode& node = compile_.node;
  node.updatesCurrent = false;
  node.attribs = static_cast<uint8_t>((A.color.enabled ? kListColor : 0) | (A.normal.enabled ? kListNormal : 0) |
                                      (A.texCoord.enabled ? kListTexCoord : 0) | (A.edgeFlag.enabled ? kListEdgeFlag : 0));
  node.prims.push_back(ListPrim{mode, 0, 0, true});
  if (A.vertex.enabled && A.vertex.pointer && count <= (1 << 24)) {
    node.vertices.reserve(static_cast<size_t>(count));
    for (GLsizei i = 0; i < count; ++i) {
      const int64_t index = element(i);
      if (index < 0 || index > 0x7fffffff) continue;
      RawVertex v;
      fetchArrayElement(static_cast<int>(index), v);
      node.vertices.push_back(v);
    }
  } else if (count > (1 << 24)) {
    recordError(GL_OUT_OF_MEMORY);
  }
  node.prims.back().count = static_cast<int>(node.vertices.size());
  closeListNode();
}

}  // namespace fgl
