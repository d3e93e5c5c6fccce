#pragma once
// Refit of a recorded hierarchy to a deformed mesh (docs/skinning.md): same connectivity, new
// positions; every node's sphere recomputed bottom-up without re-decimating.
#include <array>
#include <vector>

#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/directional_width.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/sphere_quadric.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

struct FitLanes;  // four fits side by side (the library's private leaf_kernels.h)

/// Moves `hierarchy` onto `vertices` (#V x 3, input units, #V = hierarchy.leaf_count, same
/// order and connectivity as hierarchy.mesh) and recomputes every node sphere:
///   leaves: the vertex, radius 0;
///   collapse k of u, v into w: Q_w = Q_u + Q_v, widths merged,
///   s_w = fit_sphere(Q_w, 0.75 * width_w, centre_u, centre_v).
/// Leaf quadrics and widths come from the new positions mapped by the hierarchy's stored
/// Normalization, with its stored importance and options (neither is re-estimated, so the
/// refit of the undeformed mesh reproduces node_spheres exactly). Linear in #V + #F.
/// Writes hierarchy.mesh.vertices and hierarchy.node_spheres; topology is unchanged.
/// Throws InputError, leaving the hierarchy untouched, when `vertices` has the wrong row
/// count or a non-finite coordinate.
void refit_hierarchy(CollapseHierarchy& hierarchy, const Vertices& vertices);

/// refit_hierarchy for repeated use (an interactive session): keeps what depends only on the
/// hierarchy's connectivity, collapses and importance (the traversal plan and each subtree's
/// piece of the mesh, rebuilt when any of them differs from the last call's) and its buffers,
/// so that refits after the first allocate nothing. Runs on all OpenMP threads.
class HierarchyRefitter {
 public:
  // Defined where FitLanes is complete.
  HierarchyRefitter();
  ~HierarchyRefitter();
  HierarchyRefitter(const HierarchyRefitter&);
  HierarchyRefitter(HierarchyRefitter&&) noexcept;
  HierarchyRefitter& operator=(const HierarchyRefitter&);
  HierarchyRefitter& operator=(HierarchyRefitter&&) noexcept;
  /// As refit_hierarchy(hierarchy, vertices).
  void refit(CollapseHierarchy& hierarchy, const Vertices& vertices);

 private:
  // A subtree's own piece of the mesh, in local vertex ids: its leaves first (in the order the
  // traversal meets them), then the neighbours they need from other subtrees; the triangles at
  // its leaves; its leaves' adjacency (LeafMeshView's arrays), each leaf's triangles listed in
  // their original order, the order the decimation sums them in. A subtree then computes its
  // planes and projections into buffers of its own, which stay in cache, instead of the
  // whole mesh's (70 MB of memory traffic per refit otherwise).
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
  static constexpr int kPadding = 1 << 30;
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
    // order and gathered into node order in one pass: written straight into node order, the
    // scattered stores cost a third of the refit. (Leaves are written from the positions.)
    std::vector<int> staged_at;
    int staged_count = 0;
    int max_stack_depth = 0;        // of any subtree's post-order evaluation
    int max_subtree_vertices = 0, max_subtree_triangles = 0, max_subtree_slots = 0;
  };
  static Plan make_plan(const CollapseHierarchy& hierarchy);
  // The piece of a subtree with these leaves; local_vertex and local_triangle are scratch
  // (#V and #F entries, all -1 before and after).
  static SubtreeMesh mesh_piece(const CollapseHierarchy& hierarchy, const MeshAdjacency& adjacency,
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

  // Connectivity and importance the cached parts were built for.
  std::vector<std::array<int, 2>> children_;
  Triangles triangles_;
  Eigen::VectorXd importance_;
  Plan plan_;
  std::vector<SubtreeBuffers> buffers_;    // per thread
  std::vector<NodeState> pending_states_;  // per plan slot
  Spheres staged_;                         // per plan_.staged_at
};

}  // namespace spheremesh
