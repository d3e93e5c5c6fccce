#pragma once
// Constrained minimisation of a sphere quadric (paper §2.2, §3.1): the sphere (q, r) with
// q in R^3 and r in [0, max_radius] of least SQEM, with fallbacks for rank-deficient quadrics.
#include <optional>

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

/// fit_sphere(quadric, max_radius, u, v), bit for bit, for every max_radius >= max_radius_floor
/// when its answer is provably the same for all of them: A well conditioned and the optimum
/// plausible with its radius in [0, max_radius_floor] or clamped to 0. Otherwise nothing, and
/// only fit_sphere with the true bound can tell. (The decimation knows a floor of a pair's
/// bound, the larger of its two nodes', long before it would know the bound itself.)
std::optional<SphereFit> fit_sphere_if_bound_slack(const SphereQuadric& quadric,
                                                   double max_radius_floor,
                                                   const Eigen::Vector3d& u,
                                                   const Eigen::Vector3d& v);

}  // namespace spheremesh
