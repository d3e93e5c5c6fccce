// Closed-form distances to spheres, round cones and slabs, and the BVH over a sphere-mesh.
#include "measure/sphere_mesh_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace spheremesh {

namespace {

// The interpolated sphere (core, radius) nearest to `point` in the sense of |p - c| - r, and
// the direction to use when the point sits exactly on the core.
PrimitiveDistance from_core(const Eigen::Vector3d& point, const Eigen::Vector3d& core, double radius,
                            const Eigen::Vector3d& fallback_direction) {
  const Eigen::Vector3d offset = point - core;
  const double length = offset.norm();
  const Eigen::Vector3d direction = length > 0.0 ? Eigen::Vector3d(offset / length) : fallback_direction;
  return {length - radius, core + radius * direction, core, radius};
}

const PrimitiveDistance& nearer(const PrimitiveDistance& a, const PrimitiveDistance& b) {
  return b.signed_distance < a.signed_distance ? b : a;
}

// An interpolated sphere.
struct Core {
  Eigen::Vector3d centre;
  double radius;
};

// The cone's interpolated sphere nearest to `point` (the hull sphere when one holds the other).
Core round_cone_core(const Eigen::Vector3d& point, const RoundCone& cone) {
  if (cone.is_sphere) return {cone.hull_sphere.head<3>(), cone.hull_sphere[3]};
  // In the plane of the axis and the point: along-axis coordinate a, radial distance b. The
  // nearest interpolated sphere satisfies (a - λL) / |p - c(λ)| = sin, i.e. a - λL = b tan.
  const Eigen::Vector3d relative = point - cone.base;
  const double along = relative.dot(cone.unit_axis);
  const double radial = (relative - along * cone.unit_axis).norm();
  const double lambda = std::clamp((along - radial * cone.tangent) / cone.length, 0.0, 1.0);
  return {cone.base + lambda * cone.axis, cone.base_radius + lambda * cone.radius_change};
}

// Where the slab's nearest interpolated sphere to `point` lies: on its face (`core`, with the
// face normal on the point's side), or on one of the edges flagged in `edge` (the minimum of a
// convex function over the triangle lies on an edge whose side the plane's minimiser is beyond).
struct SlabCore {
  bool on_face = false;
  Core core;
  Eigen::Vector3d face_normal = Eigen::Vector3d::Zero();
  std::array<bool, 3> edge{};  // edge k: slab.edge_cone[k]
};

SlabCore slab_core(const Eigen::Vector3d& point, const Slab& slab) {
  SlabCore result;
  if (!slab.has_faces) {  // the minimum over the triangle lies on its boundary
    result.edge = {true, true, true};
    return result;
  }
  const double height = slab.normal.dot(point - slab.base);
  const double out_of_plane = std::copysign(slab.out_of_plane, height);
  result.face_normal = slab.in_plane_normal + out_of_plane * slab.normal;
  // Walk from the point against the face normal down to the centres' plane.
  const Eigen::Vector3d core = point - (height / out_of_plane) * result.face_normal;
  const Eigen::Vector3d w = core - slab.base;
  const double w1 = w.dot(slab.edge1), w2 = w.dot(slab.edge2);
  const double b1 = (slab.g22 * w1 - slab.g12 * w2) * slab.inverse_det;
  const double b2 = (slab.g11 * w2 - slab.g12 * w1) * slab.inverse_det;
  const double b0 = 1.0 - b1 - b2;
  result.on_face = b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0;
  result.core = {core, slab.base_radius + b1 * slab.radius_change1 + b2 * slab.radius_change2};
  result.edge = {b0 < 0.0, b1 < 0.0, b2 < 0.0};
  return result;
}

// Only the signed distance (no closest point): what the tree's search compares, the same bits
// as the full forms' signed_distance (from_core's length - radius).
double core_signed_distance(const Eigen::Vector3d& point, const Core& core) {
  return (point - core.centre).norm() - core.radius;
}

double round_cone_signed_distance(const Eigen::Vector3d& point, const RoundCone& cone) {
  return core_signed_distance(point, round_cone_core(point, cone));
}

double slab_signed_distance(const Eigen::Vector3d& point, const Slab& slab) {
  const SlabCore where = slab_core(point, slab);
  if (where.on_face) return core_signed_distance(point, where.core);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (where.edge[k]) best = std::min(best, round_cone_signed_distance(point, slab.edge_cone[k]));
  return best;
}

}  // namespace

PrimitiveDistance distance_to_sphere(const Eigen::Vector3d& point, const Eigen::Vector4d& sphere) {
  return from_core(point, sphere.head<3>(), sphere[3], Eigen::Vector3d::UnitX());
}

RoundCone round_cone(const Eigen::Vector4d& sphere0, const Eigen::Vector4d& sphere1) {
  RoundCone cone;
  cone.base = sphere0.head<3>();
  cone.axis = sphere1.head<3>() - cone.base;
  cone.base_radius = sphere0[3];
  cone.radius_change = sphere1[3] - sphere0[3];
  cone.length = cone.axis.norm();
  // sin of the cone's half-angle; |sin| >= 1 means one sphere holds the other.
  const double sine = cone.length > 0.0 ? -cone.radius_change / cone.length : 2.0;
  const double cosine_squared = 1.0 - sine * sine;
  if (!(cosine_squared > 1e-18)) {
    cone.is_sphere = true;
    cone.hull_sphere = sphere0[3] >= sphere1[3] ? sphere0 : sphere1;
    return cone;
  }
  cone.unit_axis = cone.axis / cone.length;
  cone.fallback_direction = cone.unit_axis.unitOrthogonal();
  cone.tangent = sine / std::sqrt(cosine_squared);
  return cone;
}

PrimitiveDistance distance_to_round_cone(const Eigen::Vector3d& point, const RoundCone& cone) {
  const Core core = round_cone_core(point, cone);
  return from_core(point, core.centre, core.radius, cone.is_sphere ? Eigen::Vector3d::UnitX() : cone.fallback_direction);
}

PrimitiveDistance distance_to_round_cone(const Eigen::Vector3d& point, const Eigen::Vector4d& sphere0,
                                         const Eigen::Vector4d& sphere1) {
  return distance_to_round_cone(point, round_cone(sphere0, sphere1));
}

Slab slab(const Eigen::Vector4d& sphere0, const Eigen::Vector4d& sphere1, const Eigen::Vector4d& sphere2) {
  Slab result;
  result.edge_cone[0] = round_cone(sphere1, sphere2);
  result.edge_cone[1] = round_cone(sphere0, sphere2);
  result.edge_cone[2] = round_cone(sphere0, sphere1);
  result.base = sphere0.head<3>();
  result.edge1 = sphere1.head<3>() - result.base;
  result.edge2 = sphere2.head<3>() - result.base;
  result.base_radius = sphere0[3];
  result.radius_change1 = sphere1[3] - sphere0[3];
  result.radius_change2 = sphere2[3] - sphere0[3];
  const Eigen::Vector3d& e1 = result.edge1;
  const Eigen::Vector3d& e2 = result.edge2;
  const Eigen::Vector3d normal_raw = e1.cross(e2);
  const double twice_area = normal_raw.norm();
  // Relative collinearity test: |e1 x e2| against |e1||e2| (scale-free).
  if (!(twice_area > 1e-12 * e1.norm() * e2.norm())) return result;
  result.normal = normal_raw / twice_area;
  result.g11 = e1.squaredNorm(), result.g12 = e1.dot(e2), result.g22 = e2.squaredNorm();
  const double det = result.g11 * result.g22 - result.g12 * result.g12;
  result.inverse_det = 1.0 / det;
  // The in-plane part of the face normal n: n.e1 = -dr1, n.e2 = -dr2 (tangent to all three).
  const double dr1 = result.radius_change1, dr2 = result.radius_change2;
  const double alpha = (result.g22 * -dr1 - result.g12 * -dr2) / det;
  const double beta = (result.g11 * -dr2 - result.g12 * -dr1) / det;
  result.in_plane_normal = alpha * e1 + beta * e2;
  const double in_plane_squared = result.in_plane_normal.squaredNorm();
  if (in_plane_squared < 1.0 - 1e-12) {
    result.has_faces = true;
    result.out_of_plane = std::sqrt(1.0 - in_plane_squared);
  }
  return result;
}

PrimitiveDistance distance_to_slab(const Eigen::Vector3d& point, const Slab& slab) {
  const SlabCore where = slab_core(point, slab);
  if (where.on_face) return from_core(point, where.core.centre, where.core.radius, where.face_normal);
  PrimitiveDistance best{std::numeric_limits<double>::infinity(), point, point, 0.0};
  for (int k = 0; k < 3; ++k)
    if (where.edge[k]) best = nearer(best, distance_to_round_cone(point, slab.edge_cone[k]));
  return best;
}

PrimitiveDistance distance_to_slab(const Eigen::Vector3d& point, const Eigen::Vector4d& sphere0,
                                   const Eigen::Vector4d& sphere1, const Eigen::Vector4d& sphere2) {
  return distance_to_slab(point, slab(sphere0, sphere1, sphere2));
}

PrimitiveDistance distance_to_primitive(const SphereMesh& sphere_mesh, SphereMeshPrimitive primitive,
                                        const Eigen::Vector3d& point) {
  const Spheres& spheres = sphere_mesh.spheres;
  switch (primitive.kind) {
    case PrimitiveKind::sphere:
      return distance_to_sphere(point, spheres.row(primitive.index).transpose());
    case PrimitiveKind::edge: {
      const auto edge = sphere_mesh.edges.row(primitive.index);
      return distance_to_round_cone(point, spheres.row(edge[0]).transpose(),
                                    spheres.row(edge[1]).transpose());
    }
    case PrimitiveKind::triangle:
    default: {
      const auto triangle = sphere_mesh.triangles.row(primitive.index);
      return distance_to_slab(point, spheres.row(triangle[0]).transpose(),
                              spheres.row(triangle[1]).transpose(), spheres.row(triangle[2]).transpose());
    }
  }
}

SphereMeshDistance::SphereMeshDistance(const SphereMesh& sphere_mesh) : sphere_mesh_(sphere_mesh) {
  validate_sphere_mesh(sphere_mesh_);
  const Spheres& spheres = sphere_mesh_.spheres;
  // Spheres of an edge or a triangle lie inside its hull: only lone spheres are primitives.
  std::vector<char> in_simplex(spheres.rows(), 0);
  for (int e = 0; e < sphere_mesh_.edges.rows(); ++e)
    for (int k = 0; k < 2; ++k) in_simplex[sphere_mesh_.edges(e, k)] = 1;
  for (int t = 0; t < sphere_mesh_.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) in_simplex[sphere_mesh_.triangles(t, k)] = 1;
  for (int s = 0; s < spheres.rows(); ++s)
    if (!in_simplex[s]) primitives_.push_back({PrimitiveKind::sphere, s});
  cone_start_ = static_cast<int>(primitives_.size());
  for (int e = 0; e < sphere_mesh_.edges.rows(); ++e) {
    primitives_.push_back({PrimitiveKind::edge, e});
    const auto edge = sphere_mesh_.edges.row(e);
    cones_.push_back(round_cone(spheres.row(edge[0]).transpose(), spheres.row(edge[1]).transpose()));
  }
  slab_start_ = static_cast<int>(primitives_.size());
  for (int t = 0; t < sphere_mesh_.triangles.rows(); ++t) {
    primitives_.push_back({PrimitiveKind::triangle, t});
    const auto triangle = sphere_mesh_.triangles.row(t);
    slabs_.push_back(slab(spheres.row(triangle[0]).transpose(), spheres.row(triangle[1]).transpose(),
                          spheres.row(triangle[2]).transpose()));
  }

  // A primitive's box: the union of its spheres' boxes (the hull lies inside it).
  const int count = static_cast<int>(primitives_.size());
  BoxCorners& box_min = box_min_;
  BoxCorners& box_max = box_max_;
  box_min.resize(count, 3);
  box_max.resize(count, 3);
  bounds_min_.setConstant(std::numeric_limits<double>::infinity());
  bounds_max_ = -bounds_min_;
  for (int p = 0; p < count; ++p) {
    const SphereMeshPrimitive primitive = primitives_[p];
    int corners[3] = {primitive.index, -1, -1};
    int corner_count = 1;
    if (primitive.kind == PrimitiveKind::edge) {
      corner_count = 2;
      for (int k = 0; k < 2; ++k) corners[k] = sphere_mesh_.edges(primitive.index, k);
    } else if (primitive.kind == PrimitiveKind::triangle) {
      corner_count = 3;
      for (int k = 0; k < 3; ++k) corners[k] = sphere_mesh_.triangles(primitive.index, k);
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int k = 0; k < corner_count; ++k) {
      const Eigen::Vector3d centre = spheres.row(corners[k]).head<3>().transpose();
      const double radius = spheres(corners[k], 3);
      lo = lo.cwiseMin(centre - Eigen::Vector3d::Constant(radius));
      hi = hi.cwiseMax(centre + Eigen::Vector3d::Constant(radius));
    }
    box_min.row(p) = lo.transpose();
    box_max.row(p) = hi.transpose();
    bounds_min_ = bounds_min_.cwiseMin(lo);
    bounds_max_ = bounds_max_.cwiseMax(hi);
  }
  tree_ = build_aabb_tree(box_min, box_max);
}

PrimitiveDistance SphereMeshDistance::primitive_distance(int p, const Eigen::Vector3d& point) const {
  if (p >= slab_start_) return distance_to_slab(point, slabs_[p - slab_start_]);
  if (p >= cone_start_) return distance_to_round_cone(point, cones_[p - cone_start_]);
  return distance_to_sphere(point, sphere_mesh_.spheres.row(primitives_[p].index).transpose());
}

double SphereMeshDistance::primitive_signed_distance(int p, const Eigen::Vector3d& point) const {
  if (p >= slab_start_) return slab_signed_distance(point, slabs_[p - slab_start_]);
  if (p >= cone_start_) return round_cone_signed_distance(point, cones_[p - cone_start_]);
  const auto sphere = sphere_mesh_.spheres.row(primitives_[p].index);
  return core_signed_distance(point, {sphere.head<3>().transpose(), sphere[3]});
}

SphereMeshClosest SphereMeshDistance::closest(const Eigen::Vector3d& point) const { return closest(point, -1); }

SphereMeshClosest SphereMeshDistance::closest(const Eigen::Vector3d& point, int hint) const {
  const bool hinted = hint >= 0 && hint < static_cast<int>(primitives_.size());
  const PrimitiveDistance at_hint = hinted ? primitive_distance(hint, point) : PrimitiveDistance{};
  double best = 0.0;
  int nearest = closest_primitive(
      tree_, point,
      [&](int p) { return primitive_signed_distance(p, point); },
      best, hinted ? at_hint.signed_distance : std::numeric_limits<double>::infinity());
  if (nearest < 0 && hinted) nearest = hint;
  if (nearest < 0) {
    return {std::numeric_limits<double>::infinity(), point, {PrimitiveKind::sphere, -1}, point, 0.0, -1};
  }
  const PrimitiveDistance found = nearest == hint ? at_hint : primitive_distance(nearest, point);
  return {found.signed_distance, found.closest_point, primitives_[nearest], found.core_point, found.core_radius,
          nearest};
}

std::vector<int> SphereMeshDistance::primitives_near(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                                    double reach) const {
  std::vector<int> near;
  primitives_near_box(tree_, box_min_, box_max_, lo, hi, reach, near);
  return near;
}

double SphereMeshDistance::signed_distance_among(const Eigen::Vector3d& point, const std::vector<int>& near,
                                                 double upper_bound) const {
  double best = upper_bound;
  for (int p : near) {
    if (signed_distance_to_box(point, box_min_.row(p).transpose(), box_max_.row(p).transpose()) >= best) continue;
    best = std::min(best, primitive_signed_distance(p, point));
  }
  return best;
}

double SphereMeshDistance::signed_distance(const Eigen::Vector3d& point, double upper_bound) const {
  double best = 0.0;
  closest_primitive(
      tree_, point,
      [&](int p) { return primitive_signed_distance(p, point); },
      best, upper_bound);
  return best;
}

}  // namespace spheremesh
