#pragma once
// Distances to a sphere-mesh's geometry (paper §2; docs/design.md): a sphere, a round cone (the
// convex hull of two spheres), a slab (the convex hull of three spheres), and the union of a
// whole sphere-mesh's primitives through a bounding-volume hierarchy.
//
// Every primitive is the union of the spheres interpolated linearly over its simplex, so its
// signed distance is  min over the simplex of |p - c(λ)| - r(λ):  exact outside (the distance
// to the set) and exact inside (minus the depth) for these convex hulls. For a whole
// sphere-mesh, the minimum over its primitives is exact outside the union and at its boundary;
// inside it is negative with |value| <= the true depth (a point covered by two primitives may
// be deeper in their union than in either).
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "measure/aabb_tree.h"
#include "spheremesh/sphere_mesh.h"

namespace spheremesh {

/// Signed distance (negative inside) from a point to one primitive, the nearest point of the
/// primitive's surface, and the interpolated sphere (core point, radius) whose surface it is on.
struct PrimitiveDistance {
  double signed_distance;
  Eigen::Vector3d closest_point;
  Eigen::Vector3d core_point;
  double core_radius;
};

/// `sphere` is (x, y, z, r), r >= 0 (r = 0: a point). Not validated (hot path).
PrimitiveDistance distance_to_sphere(const Eigen::Vector3d& point, const Eigen::Vector4d& sphere);

/// Hull of two spheres. Handles one sphere inside the other (-> the larger sphere), equal radii
/// (a capsule), zero radii (a segment) and coincident centres.
PrimitiveDistance distance_to_round_cone(const Eigen::Vector3d& point, const Eigen::Vector4d& sphere0,
                                         const Eigen::Vector4d& sphere1);

/// What distance_to_round_cone derives from the two spheres alone (the axis, its length, the
/// half-angle's tangent: square roots and divisions), computed once for many queries.
struct RoundCone {
  Eigen::Vector4d hull_sphere;         // when one sphere holds the other: the larger one
  bool is_sphere = false;              // ... and then only hull_sphere is used
  Eigen::Vector3d base, axis, unit_axis, fallback_direction;
  double length = 0.0, base_radius = 0.0, radius_change = 0.0, tangent = 0.0;
};
RoundCone round_cone(const Eigen::Vector4d& sphere0, const Eigen::Vector4d& sphere1);
PrimitiveDistance distance_to_round_cone(const Eigen::Vector3d& point, const RoundCone& cone);

/// Hull of three spheres. Where the point's nearest interpolated sphere lies inside the
/// triangle of centres, the distance is to the face plane tangent to all three spheres on the
/// point's side; otherwise (and for collinear or coincident centres, or spheres with no common
/// tangent plane) it is the nearest of the three edge round cones.
PrimitiveDistance distance_to_slab(const Eigen::Vector3d& point, const Eigen::Vector4d& sphere0,
                                   const Eigen::Vector4d& sphere1, const Eigen::Vector4d& sphere2);

/// What distance_to_slab derives from the three spheres alone (face normals, the centres'
/// Gram matrix, its edges' cones), computed once for many queries.
struct Slab {
  bool has_faces = false;  // false: collinear centres or no common tangent plane (edges only)
  Eigen::Vector3d base, edge1, edge2, normal, in_plane_normal;
  double out_of_plane = 0.0;  // |component of the face normals along `normal`|
  double g11 = 0.0, g12 = 0.0, g22 = 0.0, inverse_det = 0.0;  // Gram matrix of edge1, edge2
  double base_radius = 0.0, radius_change1 = 0.0, radius_change2 = 0.0;
  RoundCone edge_cone[3];  // edge_cone[k]: the edge opposite corner k
};
Slab slab(const Eigen::Vector4d& sphere0, const Eigen::Vector4d& sphere1, const Eigen::Vector4d& sphere2);
PrimitiveDistance distance_to_slab(const Eigen::Vector3d& point, const Slab& slab);

/// One primitive of a sphere-mesh: sphere `index` (only spheres in no edge or triangle are
/// primitives of the union), wire edge `index`, or triangle `index`.
enum class PrimitiveKind : int { sphere = 0, edge = 1, triangle = 2 };
struct SphereMeshPrimitive {
  PrimitiveKind kind;
  int index;
};

/// Distance to one primitive of `sphere_mesh` (indices not checked: use validated meshes).
PrimitiveDistance distance_to_primitive(const SphereMesh& sphere_mesh, SphereMeshPrimitive primitive,
                                        const Eigen::Vector3d& point);

struct SphereMeshClosest {
  double signed_distance;         // +inf for a sphere-mesh with no sphere
  Eigen::Vector3d closest_point;  // on the nearest primitive's surface
  SphereMeshPrimitive primitive;  // index -1 for a sphere-mesh with no sphere
  // The nearest primitive's interpolated sphere whose surface holds closest_point
  // (PrimitiveDistance::core_point, core_radius); `point` and 0 when there is no sphere.
  Eigen::Vector3d core_point = Eigen::Vector3d::Zero();
  double core_radius = 0.0;
  int primitive_number = -1;  // `primitive` as an index into SphereMeshDistance::primitives()
};

/// Builds the hierarchy over a sphere-mesh's primitives once, then answers many queries
/// (each O(log #primitives) in practice). Thread-safe for concurrent queries.
class SphereMeshDistance {
 public:
  /// Validates (InputError as validate_sphere_mesh) and copies the sphere-mesh. An empty
  /// sphere-mesh is accepted; every query then returns +inf.
  explicit SphereMeshDistance(const SphereMesh& sphere_mesh);

  /// The nearest primitive to `point` and the signed distance to it (see the file comment).
  SphereMeshClosest closest(const Eigen::Vector3d& point) const;
  /// The same, starting from primitive `hint` (an index into primitives(), e.g. the answer for
  /// this point before the spheres moved, or for a nearby point): its distance bounds the search
  /// from the start, so fewer boxes are opened. The same signed distance as closest(point); at
  /// a tie the hint is kept. A hint out of range (e.g. -1) is no hint.
  SphereMeshClosest closest(const Eigen::Vector3d& point, int hint) const;
  /// min(signed distance, upper_bound): a finite bound prunes the search (faster "is it at
  /// least this far?" tests).
  double signed_distance(const Eigen::Vector3d& point,
                         double upper_bound = std::numeric_limits<double>::infinity()) const;

  /// The primitives that can be nearest to a point of the box [lo, hi] whose signed distance is
  /// at most `reach`: those whose box lies within `reach` of it, which include every primitive
  /// holding such a point. Many queries in a small box then skip the tree (boundary_mesh's cells).
  std::vector<int> primitives_near(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double reach) const;
  /// min(signed distance over the primitives `near`, upper_bound) for a point of the box they were
  /// gathered for: the same as signed_distance(point, upper_bound) wherever the signed distance
  /// is at most their reach; beyond it, a value beyond it too.
  double signed_distance_among(const Eigen::Vector3d& point, const std::vector<int>& near,
                               double upper_bound = std::numeric_limits<double>::infinity()) const;

  const SphereMesh& sphere_mesh() const { return sphere_mesh_; }
  /// The primitives of the union, in the tree's numbering.
  const std::vector<SphereMeshPrimitive>& primitives() const { return primitives_; }
  /// Corners of the box holding the whole union (min = +inf, max = -inf when empty).
  Eigen::Vector3d bounds_min() const { return bounds_min_; }
  Eigen::Vector3d bounds_max() const { return bounds_max_; }

 private:
  // Primitive p in the tree's numbering: a lone sphere, cones_[p - cone_start_] or
  // slabs_[p - slab_start_], with their constants precomputed.
  PrimitiveDistance primitive_distance(int p, const Eigen::Vector3d& point) const;
  double primitive_signed_distance(int p, const Eigen::Vector3d& point) const;  // the same, cheaper

  SphereMesh sphere_mesh_;
  std::vector<SphereMeshPrimitive> primitives_;
  std::vector<RoundCone> cones_;
  std::vector<Slab> slabs_;
  int cone_start_ = 0, slab_start_ = 0;
  BoxCorners box_min_, box_max_;  // per primitive: the box of its spheres
  AabbTree tree_;
  Eigen::Vector3d bounds_min_, bounds_max_;
};

}  // namespace spheremesh
