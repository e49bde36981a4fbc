// Display-list storage and the compiled form of a vertex node.
#include "lists/display_list.hpp"

#include <algorithm>
#include <limits>

namespace fgl {
namespace {

// Smallest vertex count of one primitive of each kind (the reference pads a
// shorter block with copies of its last vertex).
int minimumVertices(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES: case GL_LINE_LOOP: case GL_LINE_STRIP: return 2;
    case GL_QUADS: case GL_QUAD_STRIP: case GL_LINES_ADJACENCY: case GL_LINE_STRIP_ADJACENCY: return 4;
    case GL_TRIANGLES_ADJACENCY: case GL_TRIANGLE_STRIP_ADJACENCY: return 6;
    default: return 3;
  }
}

// A 2-vertex strip is one line, a 3-vertex strip or fan one triangle.
GLenum simplified(GLenum mode, int count) {
  if (mode == GL_LINE_STRIP && count == 2) return GL_LINES;
  if ((mode == GL_TRIANGLE_STRIP || mode == GL_TRIANGLE_FAN) && count == 3) return GL_TRIANGLES;
  return mode;
}

// Whether block `b` can extend block `a` when the list is compiled: same
// independent primitive type, contiguous, `a` holding whole primitives only.
// (Line strips and loops never merge here: each restarts the stipple.)
bool extends(const ListPrim& a, const ListPrim& b) {
  if (a.mode != b.mode || a.start + a.count != b.start) return false;
  switch (a.mode) {
    case GL_POINTS: return true;
    case GL_LINES: return a.count % 2 == 0;
    case GL_TRIANGLES: return a.count % 3 == 0;
    case GL_QUADS: case GL_LINES_ADJACENCY: return a.count % 4 == 0;
    case GL_TRIANGLES_ADJACENCY: return a.count % 6 == 0;
    default: return false;
  }
}

bool neverMergesAsDraw(GLenum mode) {
  return mode == GL_LINE_LOOP || mode == GL_TRIANGLE_FAN || mode == GL_QUAD_STRIP || mode == GL_POLYGON;
}

}  // namespace

void compileListDraws(ListVertexNode& node) {
  node.drawVertices.clear();
  node.draws.clear();
  std::vector<RawVertex>& verts = node.vertices;
  std::vector<ListPrim> prims = node.prims;
  if (prims.empty() || verts.empty()) return;

  // A closing GL_LINE_LOOP becomes a strip back to its first vertex.
  ListPrim& last = prims.back();
  if (last.mode == GL_LINE_LOOP) {
    if (last.ended && last.count > 0) {
      verts.insert(verts.begin() + last.start + last.count, verts[static_cast<size_t>(last.start)]);
      ++last.count;
    }
    last.mode = GL_LINE_STRIP;
  }

  // Merge blocks that are plain continuations of the previous one.
  std::vector<ListPrim> merged;
  merged.push_back(prims[0]);
  for (size_t i = 1; i < prims.size(); ++i) {
    ListPrim p = prims[i];
    p.mode = simplified(p.mode, p.count);
    if (extends(merged.back(), p)) {
      merged.back().count += p.count;
      merged.back().ended = p.ended;
    } else {
      merged.push_back(p);
    }
  }

  // The index buffer, expanded: one entry per vertex the draw reads.
  std::vector<int> index;
  auto push = [&](int i) { index.push_back(i); };
  for (size_t i = 0; i < merged.size(); ++i) {
    const ListPrim& p = merged[i];
    if (p.count == 0) continue;
    GLenum mode = p.mode == GL_LINE_STRIP ? GL_LINES : p.mode;
    const bool merge = !node.draws.empty() && node.draws.back().mode == mode && !neverMergesAsDraw(mode);
    if (merge && mode == GL_TRIANGLE_STRIP) {
      // Join the strips with degenerate triangles, keeping the winding.
      const int trianglesSoFar = node.draws.back().count - 2;
      const int previous = index.back();
      push(previous);
      push(p.start);
      node.draws.back().count += 2;
      if (trianglesSoFar % 2) {
        push(p.start);
        node.draws.back().count += 1;
      }
    }
    const int start = static_cast<int>(index.size());
    const bool nextIsLine = i + 1 < merged.size() &&
                            (merged[i + 1].mode == GL_LINE_STRIP || merged[i + 1].mode == GL_LINES);
    if (p.mode == GL_LINE_STRIP && (merge || nextIsLine)) {
      for (int j = 0; j < p.count; ++j) {
        push(p.start + j);
        if (j && j != p.count - 1) push(p.start + j);
      }
    } else {
      mode = p.mode;
      for (int j = 0; j < p.count; ++j) push(p.start + j);
    }
    for (int j = p.count; j < minimumVertices(mode); ++j) push(p.start + p.count - 1);
    const int added = static_cast<int>(index.size()) - start;
    if (merge)
      node.draws.back().count += added;
    else
      node.draws.push_back(ListDraw{mode, start, added});
    node.draws.back().mode = mode;
  }
  node.drawVertices.reserve(index.size());
  for (const int i : index) node.drawVertices.push_back(verts[static_cast<size_t>(i)]);
}

GLuint DisplayListStore::generate(GLsizei range) {
  if (range <= 0) return 0;
  // Lowest free run after the highest name in use (names are sparse in practice).
  GLuint first = lists_.empty() ? 1 : lists_.rbegin()->first + 1;
  if (first == 0 || std::numeric_limits<GLuint>::max() - first < static_cast<GLuint>(range) - 1) {
    // Wrapped: search from the start for a gap.
    first = 1;
    for (const auto& [name, list] : lists_) {
      if (name - first >= static_cast<GLuint>(range)) break;
      first = name + 1;
      if (first == 0) return 0;
    }
    if (std::numeric_limits<GLuint>::max() - first < static_cast<GLuint>(range) - 1) return 0;
  }
  static const auto kEmpty = std::make_shared<const DisplayList>();
  for (GLsizei i = 0; i < range; ++i) lists_[first + static_cast<GLuint>(i)] = kEmpty;
  return first;
}

void DisplayListStore::remove(GLuint first, GLsizei range) {
  if (range <= 0) return;
  const GLuint lastName = std::numeric_limits<GLuint>::max() - first < static_cast<GLuint>(range) - 1
                              ? std::numeric_limits<GLuint>::max()
                              : first + static_cast<GLuint>(range) - 1;
  lists_.erase(lists_.lower_bound(first), lists_.upper_bound(lastName));
}

std::shared_ptr<const DisplayList> DisplayListStore::find(GLuint name) const {
  const auto it = lists_.find(name);
  return it == lists_.end() ? nullptr : it->second;
}

void DisplayListStore::store(GLuint name, std::shared_ptr<const DisplayList> list) { lists_[name] = std::move(list); }

}  // namespace fgl
