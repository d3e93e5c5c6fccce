#pragma once
// Refit of a recorded hierarchy to a deformed mesh (paper §5, SPEC §8): same connectivity, new
// positions; every node's sphere recomputed bottom-up without re-decimating.
#include <vector>

#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/sphere_quadric.h"
#include "spheremesh/triangle_mesh.h"
#include "spheremesh/vertex_quadrics.h"

namespace spheremesh {

/// Moves `hierarchy` onto `vertices` (#V x 3, input units, #V = hierarchy.leaf_count, same
/// order and connectivity as hierarchy.mesh) and recomputes every node sphere:
///   leaves: the vertex, radius 0;
///   collapse k (in order) of u, v into w: Q_w = Q_u + Q_v, widths merged,
///   s_w = fit_sphere(Q_w, 0.75 * width_w, centre_u, centre_v).
/// Leaf quadrics and widths come from the new positions mapped by the hierarchy's stored
/// Normalization, with its stored importance and options (neither is re-estimated, so the
/// refit of the undeformed mesh reproduces node_spheres exactly). Linear in #V + #F.
/// Writes hierarchy.mesh.vertices and hierarchy.node_spheres; topology is unchanged.
/// Throws InputError, leaving the hierarchy untouched, when `vertices` has the wrong row
/// count or a non-finite coordinate.
void refit_hierarchy(CollapseHierarchy& hierarchy, const Vertices& vertices);

/// refit_hierarchy for repeated use (an interactive session): keeps its workspace between
/// calls, so that refits after the first allocate nothing. A hierarchy's buffers are several
/// bytes per vertex times the 33 width directions; fresh pages for them cost more than the
/// arithmetic on some machines.
class HierarchyRefitter {
 public:
  /// As refit_hierarchy(hierarchy, vertices).
  void refit(CollapseHierarchy& hierarchy, const Vertices& vertices);

 private:
  TriangleMesh normalised_;
  std::vector<SphereQuadric> quadrics_;
  std::vector<WidthIntervals> widths_;
  WidthProjections projections_;
  MeshAdjacency adjacency_;  // of the hierarchy's connectivity, built on the first refit
  std::vector<int> slot_;
};

}  // namespace spheremesh
