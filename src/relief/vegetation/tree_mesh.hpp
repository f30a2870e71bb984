#pragma once

#include "relief/core/mesh.hpp"
#include "relief/vegetation/turtle.hpp"

namespace relief::vegetation {

struct TreeMeshSettings {
  int sides = 8;               // around each branch, 3 to 64
  double min_radius = 0.0;     // branches thinner than this at their base are left out (metres)
  double leaf_fraction = 1.0;  // share of the leaves kept; the kept ones grow so the leaf area stays
  bool leaves = true;
};

struct TreeMesh {
  Mesh bark;    // branches: u around (0-1), v along the branch in units of its base circumference
  Mesh leaves;  // two-sided cards, uv 0-1 across each
  std::vector<std::size_t> branch_ends;  // bark.indices of branch k end at branch_ends[k]
};

// Each branch of the skeleton (a chain of points that continue one another, side branches starting at
// their parent point) becomes a generalised cylinder: a ring of `sides` vertices at each point, of the
// pipe-model radius, framed by parallel transport so the rings do not twist, closed by a cap at each
// end. Every branch is thus a closed surface on its own (side branches start inside their parent).
TreeMesh build_tree_mesh(const Skeleton& skeleton, const TreeMeshSettings& settings);

// The tree at three distances: the full mesh; a simplified one (half the sides, no branches thinner
// than four tip radii, a quarter of the leaves); and a billboard: two crossed vertical cards spanning
// the tree's bounds (uv 0-1), for a picture of the tree rendered onto them.
struct TreeLods {
  TreeMesh full;
  TreeMesh simplified;
  Mesh billboard;
  glm::vec3 low{0.0f}, high{0.0f};  // bounds of the full mesh
};
TreeLods build_tree_lods(const Skeleton& skeleton, const TurtleSettings& turtle);

}  // namespace relief::vegetation
