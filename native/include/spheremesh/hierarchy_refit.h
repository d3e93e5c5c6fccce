#pragma once
// Refit of a recorded hierarchy to a deformed mesh (docs/skinning.md): same connectivity, new
// positions; every node's sphere recomputed bottom-up without re-decimating.
#include <memory>

#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

namespace refit {
struct Cache;  // the plan and the buffers a refitter keeps (native/src/rig/refit_plan.h)
}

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
/// so that refits after the first allocate nothing. Runs on all OpenMP threads. Copies carry
/// the cached plan and buffers; a moved-from refitter starts afresh at its next refit.
class HierarchyRefitter {
 public:
  HierarchyRefitter();
  ~HierarchyRefitter();
  HierarchyRefitter(const HierarchyRefitter& other);
  HierarchyRefitter(HierarchyRefitter&& other) noexcept;
  HierarchyRefitter& operator=(const HierarchyRefitter& other);
  HierarchyRefitter& operator=(HierarchyRefitter&& other) noexcept;
  /// As refit_hierarchy(hierarchy, vertices).
  void refit(CollapseHierarchy& hierarchy, const Vertices& vertices);

 private:
  std::unique_ptr<refit::Cache> cache_;
};

}  // namespace spheremesh
