#pragma once
// The refit's private parts (spheremesh/hierarchy_refit.h): the traversal plan made once per
// connectivity, each subtree's own piece of the mesh, and the buffers a HierarchyRefitter keeps
// between refits. Private to the library.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "simd/leaf_kernels.h"
#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/directional_width.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/sphere_quadric.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {
namespace refit {

// A subtree's own piece of the mesh, in local vertex ids: its leaves first (in the order the
// traversal meets them), then the neighbours they need from other subtrees; the triangles at
// its leaves; its leaves' adjacency (LeafMeshView's arrays), each leaf's triangles listed in
// their original order, the order the decimation sums them in. A subtree then computes its
// planes and projections into buffers of its own, which stay in cache, instead of reading the
// whole mesh's from memory.
struct SubtreeMesh {
  std::vector<int> vertices;  // hierarchy vertex of each local vertex
  int leaf_count = 0;
  std::vector<int> triangles;  // 3 local vertices each
  std::vector<double> corner_importance;  // 3 per triangle (corner_importance_of)
  std::vector<int> neighbour_offsets, neighbours, triangle_offsets, vertex_corners;
};

// A subtree's fits are made after its quadrics and widths, four at a time (LeafKernels::
// fit_spheres), in slots ordered by height above the leaves: a slot's children are in lower
// heights, whose fits are done. Each height's slots start a new group of four; the slots
// left over at its end are padding.
struct SubtreeFits {
  std::vector<int> merge_slots;  // per merge of the subtree, in post-order: its slot
  // Per slot: its node's children (u = children[k][0], v = children[k][1]) as centres: a
  // leaf as its local vertex, a merge as ~slot; a padding slot as {kPadding, kPadding}.
  std::vector<std::array<int, 2>> slot_children;
};
constexpr int kPadding = 1 << 30;

// The traversal: the forest cut into subtrees small enough to share between threads, each
// listed in post-order with its larger child first (so a subtree of n leaves needs a stack
// of at most log2(n) + 1 pending nodes), and the few nodes above them.
struct Plan {
  // The subtrees' nodes, subtree after subtree, by id.
  std::vector<int> post_order;
  std::vector<int> subtree_offsets;  // subtree s: post_order[offsets[s] .. offsets[s + 1])
  std::vector<int> subtree_first_stage;  // staging row of subtree s's slot 0
  std::vector<SubtreeMesh> subtree_meshes;
  std::vector<SubtreeFits> subtree_fits;
  std::vector<int> upper_nodes;   // nodes above the subtrees, children before parents
  std::vector<int> slot;          // per node: its pending state among subtree roots and
                                  // upper nodes (the subtree's last node is its root), else -1
  int slot_count = 0;
  // Per collapse k: the row where node leaf_count + k's sphere is staged (a subtree's slots
  // in order, subtree after subtree, then the upper nodes). Spheres are written in slot
  // order and gathered into node order in one pass, so that the stores of the fits stay
  // sequential instead of scattering over the node array. (Leaves are written from the
  // positions.)
  std::vector<int> staged_at;
  int staged_count = 0;
  int max_stack_depth = 0;        // of any subtree's post-order evaluation
  int max_subtree_vertices = 0, max_subtree_triangles = 0, max_subtree_slots = 0;

  int subtree_count() const { return static_cast<int>(subtree_offsets.size()) - 1; }
};

// The plan of `hierarchy` (its connectivity, collapses and importance).
Plan make_plan(const CollapseHierarchy& hierarchy);

// The piece of a subtree with these leaves; local_vertex and local_triangle are scratch
// (#V and #F entries, all -1 before and after).
SubtreeMesh mesh_piece(const CollapseHierarchy& hierarchy, const MeshAdjacency& adjacency,
                       const std::vector<int>& leaves, std::vector<int>& local_vertex,
                       std::vector<int>& local_triangle);

// What a node hands to its parent (centre in normalised units; in a subtree's traversal, the
// centre is not known yet and is left out).
struct NodeState {
  SphereQuadric quadric;
  WidthIntervals widths;
  Eigen::Vector3d centre;
};

// One thread's buffers for the subtree it evaluates, kept between refits.
struct SubtreeBuffers {
  std::vector<double> positions, planes;
  std::vector<float> projections, centroids;  // per local vertex, per local triangle
  std::vector<NodeState> stack;
  std::vector<FitLanes> fits;         // per group of four slots
  std::vector<double> slot_centres;   // 3 per slot, once fitted
};

// What a HierarchyRefitter keeps between refits.
struct Cache {
  // Connectivity and importance the plan was made for.
  std::vector<std::array<int, 2>> children;
  Triangles triangles;
  Eigen::VectorXd importance;
  Plan plan;
  std::vector<SubtreeBuffers> buffers;    // per thread
  std::vector<NodeState> pending_states;  // per plan slot
  Spheres staged;                         // per plan.staged_at
};

}  // namespace refit

}  // namespace spheremesh
