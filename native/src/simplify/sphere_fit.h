#pragma once
// Constrained minimisation of a sphere quadric (paper §2.2, §3.1): the sphere (q, r) with
// q in R^3 and r in [0, max_radius] of least SQEM, with fallbacks for rank-deficient quadrics.
#include <Eigen/Core>

#include "spheremesh/sphere_quadric.h"

namespace spheremesh {

struct SphereFit {
  Eigen::Vector4d sphere;  // x y z r, r in [0, max_radius]
  double cost;             // quadric at sphere, >= 0, never NaN
};

/// Minimises `quadric` over centres in R^3 and radii in [0, max_radius] (max_radius >= 0).
/// Well-conditioned A: the free optimum, or with r clamped to the violated bound. A singular or
/// ill-conditioned A (a planar region, a ring of a tube; tested relative to the quadric's own
/// scale): the centre is restricted to the segment [u, v] between the spheres being merged; if
/// that is degenerate too, the midpoint with its best radius. Never returns NaN for finite input.
SphereFit fit_sphere(const SphereQuadric& quadric, double max_radius, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& v);

/// fit_sphere(quadric, max_radius(), u, v), bit for bit, where max_radius() is asked for (once)
/// only when the answer could depend on more than max_radius_floor, a floor of it: when the
/// optimum's radius is above the floor, or the floor's reach makes a centre implausible, or A is
/// ill-conditioned. (The decimation knows a floor of a pair's bound, 0.75 x the larger of its
/// two nodes' widths, and the bound itself only by merging their 33 intervals.)
SphereFit fit_sphere_with_bound_floor(const SphereQuadric& quadric, double max_radius_floor,
                                      double (*max_radius)(const void* context), const void* context,
                                      const Eigen::Vector3d& u, const Eigen::Vector3d& v);

template <typename MaxRadius>
SphereFit fit_sphere_with_bound_floor(const SphereQuadric& quadric, double max_radius_floor,
                                      const MaxRadius& max_radius, const Eigen::Vector3d& u,
                                      const Eigen::Vector3d& v) {
  return fit_sphere_with_bound_floor(
      quadric, max_radius_floor,
      [](const void* context) { return (*static_cast<const MaxRadius*>(context))(); }, &max_radius, u, v);
}

}  // namespace spheremesh
