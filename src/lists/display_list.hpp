// Display lists: the stored commands of glNewList/glEndList and the vertex
// "nodes" that the vertices between glBegin/glEnd are compiled into.
//
// A command is a closure over copies of its arguments (pointer arguments are
// copied when the command is compiled, as the spec requires). Vertices are not
// stored as commands: like the reference's display-list compiler, a run of
// glBegin/glEnd blocks with no state change in between becomes one node that is
// replayed as a single indexed draw (which decides, e.g., the GL_QUADS diagonal).
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "vertex/vertex_types.hpp"

namespace fgl {

class Engine;

using ListCommand = std::function<void(Engine&)>;

// Per-vertex attributes of a node (its vertex format). Attributes outside the
// format come from the current values when the list is executed.
enum ListAttrib : uint8_t {
  kListColor = 1,
  kListSecondaryColor = 2,
  kListNormal = 4,
  kListTexCoord = 8,
  kListEdgeFlag = 16,
};

// One glBegin/glEnd block as compiled.
struct ListPrim {
  GLenum mode;
  int start, count;
  bool ended;  // glEnd was compiled (a block cut by glEndList is not)
};

// One draw of a compiled node: `count` vertices of `mode` starting at `start`
// in ListVertexNode::drawVertices.
struct ListDraw {
  GLenum mode;
  int start, count;
};

struct ListVertexNode {
  uint8_t attribs = 0;
  bool updatesCurrent = true;  // false for vertices taken from client arrays
  std::vector<RawVertex> vertices;  // in glVertex order
  std::vector<ListPrim> prims;
  RawVertex lastVertex{};  // becomes the current values after a replay
  // The reference's compiled form: primitives converted and merged, each vertex
  // of its index buffer expanded in place.
  std::vector<RawVertex> drawVertices;
  std::vector<ListDraw> draws;
  // Commands that must run between two vertices (glMaterial inside
  // glBegin/glEnd): such a node is replayed call by call (the reference's
  // "loopback"), keyed by the index of the vertex they precede.
  std::vector<std::pair<int, ListCommand>> inlineCommands;
};

// Turns a node's glBegin/glEnd blocks into its draws as the reference compiles
// them: a final GL_LINE_LOOP becomes a strip that returns to its first vertex,
// degenerate strips and fans become lists, consecutive blocks of the same kind
// merge, line strips next to lines become lines, and incomplete primitives are
// padded with their last vertex.
void compileListDraws(ListVertexNode& node);

struct DisplayList {
  std::vector<ListCommand> commands;
};

// The names and contents of a context's display lists.
class DisplayListStore {
 public:
  // First of `range` consecutive unused names, reserved as empty lists; 0 if none.
  GLuint generate(GLsizei range);
  void remove(GLuint first, GLsizei range);
  bool exists(GLuint name) const { return lists_.count(name) != 0; }
  // Shared ownership: a list stays alive while it executes even if replaced.
  std::shared_ptr<const DisplayList> find(GLuint name) const;
  void store(GLuint name, std::shared_ptr<const DisplayList> list);

 private:
  std::map<GLuint, std::shared_ptr<const DisplayList>> lists_;
};

}  // namespace fgl
