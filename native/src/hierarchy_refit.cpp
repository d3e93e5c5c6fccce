#include "spheremesh/hierarchy_refit.h"

#include <string>
#include <vector>

#include "spheremesh/errors.h"
#include "spheremesh/sphere_fit.h"
#include "spheremesh/vertex_quadrics.h"

namespace spheremesh {
namespace {

void check_refit_input(const CollapseHierarchy& hierarchy, const Vertices& vertices) {
  if (vertices.rows() != hierarchy.leaf_count) {
    throw InputError("refit: expected " + std::to_string(hierarchy.leaf_count) +
                     " vertices (the hierarchy's mesh), got " + std::to_string(vertices.rows()));
  }
  if (!vertices.allFinite()) throw InputError("refit: a vertex coordinate is not finite");
}

}  // namespace

void refit_hierarchy(CollapseHierarchy& hierarchy, const Vertices& vertices) {
  HierarchyRefitter().refit(hierarchy, vertices);
}

void HierarchyRefitter::refit(CollapseHierarchy& hierarchy, const Vertices& vertices) {
  check_refit_input(hierarchy, vertices);
  const Normalization& normalization = hierarchy.normalization;
  const int leaf_count = hierarchy.leaf_count;

  // 1. The mesh in the units the hierarchy was built in (the stored similarity, not a new one,
  //    so that quadrics and radius bounds are comparable with the recorded ones).
  TriangleMesh& normalised = normalised_;
  normalised.vertices.resize(vertices.rows(), 3);
  normalised.vertices = (vertices.rowwise() - normalization.centre.transpose()) / normalization.scale;
  if (normalised.triangles.rows() != hierarchy.mesh.triangles.rows() ||
      normalised.triangles != hierarchy.mesh.triangles) {
    normalised.triangles = hierarchy.mesh.triangles;
    adjacency_ = mesh_adjacency(normalised);
  }

  // 2. Leaf ingredients from the new positions.
  std::vector<SphereQuadric>& quadrics = quadrics_;
  std::vector<WidthIntervals>& widths = widths_;
  vertex_quadrics(normalised, hierarchy.importance, hierarchy.options.point_pull, quadrics);
  vertex_widths(normalised, adjacency_, widths, projections_);

  // 3. Internal nodes in collapse order. Every node is consumed once, by its parent, so the
  //    parent's quadric and intervals overwrite its first child's slot: the leaf buffers are
  //    the whole workspace and nothing is allocated in the loop. Centres are kept normalised
  //    in node_spheres while the loop runs and mapped back to input units at the end.
  Spheres& spheres = hierarchy.node_spheres;
  spheres.resize(hierarchy.node_count(), 4);
  spheres.topLeftCorner(leaf_count, 3) = normalised.vertices;
  spheres.topRightCorner(leaf_count, 1).setZero();
  std::vector<int>& slot = slot_;
  slot.resize(hierarchy.node_count());
  for (int i = 0; i < leaf_count; ++i) slot[i] = i;
  for (int k = 0; k < hierarchy.collapse_count(); ++k) {
    const int u = hierarchy.children[k][0];
    const int v = hierarchy.children[k][1];
    const int w = leaf_count + k;
    const int slot_u = slot[u];
    quadrics[slot_u] += quadrics[slot[v]];
    widths[slot_u].merge(widths[slot[v]]);
    slot[w] = slot_u;
    const Eigen::Vector3d centre_u = spheres.row(u).head<3>().transpose();
    const Eigen::Vector3d centre_v = spheres.row(v).head<3>().transpose();
    const SphereFit fit = fit_sphere(quadrics[slot_u], kRadiusBoundFactor * widths[slot_u].width(),
                                     centre_u, centre_v);
    spheres.row(w) = fit.sphere.transpose();
  }

  // 4. Back to input units, every node (leaves too) by the same arithmetic as the decimation,
  //    so that refitting the undeformed mesh reproduces its spheres bit for bit.
  spheres.leftCols<3>() =
      (spheres.leftCols<3>() * normalization.scale).rowwise() + normalization.centre.transpose();
  spheres.col(3) *= normalization.scale;
  hierarchy.mesh.vertices = vertices;
}

}  // namespace spheremesh
