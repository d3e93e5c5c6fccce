#include "spheremesh/vertex_quadrics.h"

#include "spheremesh/mesh_adjacency.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace spheremesh {
namespace {

Eigen::Vector3d corner(const TriangleMesh& mesh, int t, int k) {
  return mesh.vertices.row(mesh.triangles(t, k)).transpose();
}

}  // namespace

Eigen::VectorXd curvature_energy(const TriangleMesh& mesh, const MeshAdjacency& adjacency) {
  const Eigen::Index n = mesh.vertices.rows();
  std::vector<Eigen::Vector3d> laplacian(n, Eigen::Vector3d::Zero());  // cot-weighted edge sums
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n);             // barycentric cell areas
  Eigen::VectorXd angle_sum = Eigen::VectorXd::Zero(n);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d x[3] = {corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2)};
    const double double_area = (x[1] - x[0]).cross(x[2] - x[0]).norm();
    if (!(double_area > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.triangles(t, k);
      const int j = mesh.triangles(t, (k + 1) % 3), l = mesh.triangles(t, (k + 2) % 3);
      const Eigen::Vector3d e1 = x[(k + 1) % 3] - x[k], e2 = x[(k + 2) % 3] - x[k];
      const double cot = e1.dot(e2) / double_area;  // cotangent of the angle at corner k
      angle_sum[i] += std::atan2(double_area, e1.dot(e2));
      area[i] += double_area / 6.0;
      // The angle at i weighs the opposite edge (j, l).
      const Eigen::Vector3d opposite = x[(k + 2) % 3] - x[(k + 1) % 3];
      laplacian[j] += cot * opposite;
      laplacian[l] -= cot * opposite;
    }
  }
  Eigen::VectorXd energy = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(area[i] > 0.0)) continue;
    // Laplace-Beltrami of the position is -2 H n: |.|^2 = 4 H^2.
    const double four_h2 = (laplacian[i] / (2.0 * area[i])).squaredNorm();
    const double full_turn = adjacency.on_boundary(static_cast<int>(i)) ? M_PI : 2.0 * M_PI;
    const double gauss = (full_turn - angle_sum[i]) / area[i];
    energy[i] = std::max(0.0, four_h2 - 2.0 * gauss);
  }
  return energy;
}

Eigen::VectorXd importance_kernel(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                  double sigma) {
  const Eigen::Index n = mesh.vertices.rows();
  if (sigma == 0.0) return Eigen::VectorXd::Ones(n);
  const double bbd = bounding_box_diagonal(mesh.vertices);
  return (Eigen::VectorXd::Ones(n) + sigma * bbd * bbd * curvature_energy(mesh, adjacency)).eval();
}

std::vector<SphereQuadric> vertex_quadrics(const TriangleMesh& mesh,
                                           const Eigen::VectorXd& importance, double point_pull) {
  std::vector<SphereQuadric> quadrics;
  vertex_quadrics(mesh, importance, point_pull, quadrics);
  return quadrics;
}

void vertex_quadrics(const TriangleMesh& mesh, const Eigen::VectorXd& importance,
                     double point_pull, std::vector<SphereQuadric>& quadrics) {
  const Eigen::Index n = mesh.vertices.rows();
  quadrics.assign(n, SphereQuadric{});
  Eigen::VectorXd cell_weight = Eigen::VectorXd::Zero(n);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d x0 = corner(mesh, t, 0), x1 = corner(mesh, t, 1), x2 = corner(mesh, t, 2);
    const Eigen::Vector3d cross = (x1 - x0).cross(x2 - x0);
    const double double_area = cross.norm();
    if (!(double_area > 0.0)) continue;
    const SphereQuadric plane =
        SphereQuadric::from_plane((x0 + x1 + x2) / 3.0, cross / double_area, 1.0);
    const double third_area = double_area / 6.0;
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.triangles(t, k);
      const int j = mesh.triangles(t, (k + 1) % 3), l = mesh.triangles(t, (k + 2) % 3);
      // Exact integral over cell_i ∩ t of an importance linear over t (SPEC §3).
      const double w =
          third_area * (11.0 / 18.0 * importance[i] + 7.0 / 36.0 * (importance[j] + importance[l]));
      SphereQuadric& q = quadrics[i];
      for (int m = 0; m < 10; ++m) q.a[m] += w * plane.a[m];
      for (int m = 0; m < 4; ++m) q.b[m] += w * plane.b[m];
      q.c += w * plane.c;
      cell_weight[i] += w;
    }
  }
  if (point_pull > 0.0) {
    for (Eigen::Index i = 0; i < n; ++i) {
      quadrics[i] += SphereQuadric::from_point(mesh.vertices.row(i).transpose(),
                                               point_pull * cell_weight[i]);
    }
  }
}

std::vector<WidthIntervals> vertex_widths(const TriangleMesh& mesh) {
  std::vector<WidthIntervals> widths;
  WidthProjections projections;
  vertex_widths(mesh, widths, projections);
  return widths;
}

void vertex_widths(const TriangleMesh& mesh, std::vector<WidthIntervals>& widths,
                   WidthProjections& projection) {
  using Projection = WidthProjections::value_type;
  const auto& directions = width_directions();
  const Eigen::Index n = mesh.vertices.rows();
  projection.resize(n);
  widths.resize(n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d x = mesh.vertices.row(i).transpose();
    for (int d = 0; d < kWidthDirectionCount; ++d) projection[i][d] = static_cast<float>(x.dot(directions[d]));
    widths[i] = WidthIntervals::empty();
    widths[i].include(projection[i]);
  }
  // Projection is linear: the cell corners' projections are averages of the vertices' ones.
  // Vertex k's cell in a triangle has corners k, the midpoints of its two sides and the centroid.
  Projection middle[3], centroid;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const int v[3] = {mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2)};
    const Projection &a = projection[v[0]], &b = projection[v[1]], &c = projection[v[2]];
#pragma omp simd
    for (int d = 0; d < kWidthDirectionCount; ++d) {
      middle[0][d] = 0.5f * (a[d] + b[d]);  // side 0-1
      middle[1][d] = 0.5f * (b[d] + c[d]);  // side 1-2
      middle[2][d] = 0.5f * (c[d] + a[d]);  // side 2-0
      centroid[d] = (a[d] + b[d] + c[d]) * (1.0f / 3.0f);
    }
    for (int k = 0; k < 3; ++k) {
      WidthIntervals& w = widths[v[k]];
      const Projection &before = middle[(k + 2) % 3], &after = middle[k];
#pragma omp simd
      for (int d = 0; d < kWidthDirectionCount; ++d) {
        w.low[d] = lesser(w.low[d], lesser(lesser(before[d], after[d]), centroid[d]));
        w.high[d] = greater(w.high[d], greater(greater(before[d], after[d]), centroid[d]));
      }
    }
  }
}

}  // namespace spheremesh
