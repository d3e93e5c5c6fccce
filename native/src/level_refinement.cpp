#include "spheremesh/level_refinement.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "spheremesh/directional_width.h"
#include "spheremesh/errors.h"
#include "spheremesh/sphere_mesh_distance.h"

namespace spheremesh {

namespace {

// The spheres of a primitive (1, 2 or 3) and the weights of its core point over them.
int primitive_spheres(const SphereMesh& sphere_mesh, SphereMeshPrimitive primitive, std::array<int, 3>& spheres) {
  if (primitive.kind == PrimitiveKind::sphere) {
    spheres[0] = primitive.index;
    return 1;
  }
  if (primitive.kind == PrimitiveKind::edge) {
    spheres[0] = sphere_mesh.edges(primitive.index, 0);
    spheres[1] = sphere_mesh.edges(primitive.index, 1);
    return 2;
  }
  for (int k = 0; k < 3; ++k) spheres[k] = sphere_mesh.triangles(primitive.index, k);
  return 3;
}

void core_weights(const SphereMesh& sphere_mesh, int count, const std::array<int, 3>& spheres,
                  const Eigen::Vector3d& core, std::array<double, 3>& weight) {
  if (count == 1) {
    weight[0] = 1.0;
    return;
  }
  const Eigen::Vector3d a = sphere_mesh.spheres.row(spheres[0]).head<3>().transpose();
  const Eigen::Vector3d b = sphere_mesh.spheres.row(spheres[1]).head<3>().transpose();
  if (count == 2) {
    const double length2 = (b - a).squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((core - a).dot(b - a) / length2, 0.0, 1.0) : 0.5;
    weight[0] = 1.0 - t;
    weight[1] = t;
    return;
  }
  const Eigen::Vector3d c = sphere_mesh.spheres.row(spheres[2]).head<3>().transpose();
  const Eigen::Vector3d e1 = b - a, e2 = c - a, r = core - a;
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), det = g11 * g22 - g12 * g12;
  if (!(det > 1e-12 * g11 * g22)) {
    weight = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
    return;
  }
  double u = std::max(0.0, (g22 * e1.dot(r) - g12 * e2.dot(r)) / det);
  double v = std::max(0.0, (g11 * e2.dot(r) - g12 * e1.dot(r)) / det);
  if (u + v > 1.0) {
    const double sum = u + v;
    u /= sum;
    v /= sum;
  }
  weight = {1.0 - u - v, u, v};
}

double objective(const SphereMesh& sphere_mesh, const Vertices& points, const Eigen::VectorXd& area) {
  const SphereMeshDistance to_union(sphere_mesh);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const double d = to_union.signed_distance(points.row(i).transpose());
    sum += area[i] * d * d;
  }
  return sum;
}

}  // namespace

double refine_level_spheres(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere,
                            SphereMesh& sphere_mesh, const LevelRefinementOptions& options) {
  validate_mesh(mesh);
  validate_sphere_mesh(sphere_mesh);
  const Eigen::Index n = mesh.vertices.rows();
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  if (static_cast<Eigen::Index>(vertex_sphere.size()) != n)
    throw InputError("refine_level_spheres: vertex_sphere must have one entry per mesh vertex");
  for (int s : vertex_sphere)
    if (s < 0 || s >= sphere_count) throw InputError("refine_level_spheres: vertex_sphere out of range");

  // Barycentric vertex areas, region areas and radius bounds (3/4 of the region's width over
  // its vertices, never below the radius the decimation gave).
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n), region_area = Eigen::VectorXd::Zero(sphere_count);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)), b = mesh.vertices.row(mesh.triangles(t, 1)),
                          c = mesh.vertices.row(mesh.triangles(t, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area[mesh.triangles(t, k)] += third;
  }
  std::vector<WidthIntervals> widths(sphere_count, WidthIntervals::empty());
  for (Eigen::Index i = 0; i < n; ++i) {
    std::array<float, kWidthDirectionCount> projections;
    for (int j = 0; j < kWidthDirectionCount; ++j)
      projections[j] = static_cast<float>(mesh.vertices.row(i).dot(width_directions()[j].transpose()));
    widths[vertex_sphere[i]].include(projections);
    region_area[vertex_sphere[i]] += area[i];
  }
  Eigen::VectorXd radius_bound(sphere_count);
  for (int s = 0; s < sphere_count; ++s) {
    const double width = region_area[s] > 0.0 ? widths[s].width() : 0.0;
    radius_bound[s] = std::max(sphere_mesh.spheres(s, 3), kRadiusBoundFactor * width);
  }

  const int unknowns = 4 * sphere_count;
  double value = objective(sphere_mesh, mesh.vertices, area), damping = 1e-3;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    // Normal equations of the linearised residuals (each touches at most 3 spheres).
    const SphereMeshDistance to_union(sphere_mesh);
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(unknowns, unknowns);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(unknowns);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(area[i] > 0.0)) continue;
      const Eigen::Vector3d p = mesh.vertices.row(i).transpose();
      const SphereMeshClosest closest = to_union.closest(p);
      const PrimitiveDistance nearest = distance_to_primitive(sphere_mesh, closest.primitive, p);
      std::array<int, 3> spheres;
      std::array<double, 3> weight;
      const int count = primitive_spheres(sphere_mesh, closest.primitive, spheres);
      core_weights(sphere_mesh, count, spheres, nearest.core_point, weight);
      Eigen::Vector3d direction = p - nearest.core_point;
      const double length = direction.norm();
      if (!(length > 0.0)) continue;
      direction /= length;
      // d = |p − Σ λ_k c_k| − Σ λ_k r_k: ∂d/∂c_k = −λ_k direction, ∂d/∂r_k = −λ_k.
      std::array<int, 12> index;
      std::array<double, 12> derivative;
      int used = 0;
      for (int k = 0; k < count; ++k) {
        for (int axis = 0; axis < 3; ++axis) {
          index[used] = 4 * spheres[k] + axis;
          derivative[used++] = -weight[k] * direction[axis];
        }
        index[used] = 4 * spheres[k] + 3;
        derivative[used++] = -weight[k];
      }
      for (int x = 0; x < used; ++x) {
        gradient[index[x]] += area[i] * derivative[x] * closest.signed_distance;
        for (int y = 0; y < used; ++y) normal(index[x], index[y]) += area[i] * derivative[x] * derivative[y];
      }
    }
    const double mean_diagonal = normal.trace() / unknowns;
    bool accepted = false;
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      Eigen::MatrixXd system = normal;
      for (int k = 0; k < unknowns; ++k)
        system(k, k) += damping * (normal(k, k) + 1e-6 * mean_diagonal) + options.proximity * region_area[k / 4];
      const Eigen::VectorXd step = system.ldlt().solve(-gradient);
      SphereMesh trial = sphere_mesh;
      for (int s = 0; s < sphere_count; ++s) {
        for (int c = 0; c < 4; ++c) trial.spheres(s, c) += step[4 * s + c];
        trial.spheres(s, 3) = std::clamp(trial.spheres(s, 3), 0.0, radius_bound[s]);
      }
      if (!trial.spheres.allFinite()) {
        damping *= 10.0;
        continue;
      }
      const double trial_value = objective(trial, mesh.vertices, area);
      if (trial_value < value) {
        sphere_mesh = std::move(trial);
        value = trial_value;
        damping = std::max(1e-6, damping * 0.3);
        accepted = true;
      } else {
        damping *= 10.0;
      }
    }
    if (!accepted) break;
  }
  return value;
}

}  // namespace spheremesh
