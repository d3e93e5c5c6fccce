#include "spheremesh/vertex_quadrics.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace spheremesh {
namespace {

Eigen::Vector3d corner(const TriangleMesh& mesh, int t, int k) {
  return mesh.vertices.row(mesh.triangles(t, k)).transpose();
}

// Vertices on an edge used by one triangle only: their angle defect is measured against pi.
std::vector<char> boundary_vertices(const TriangleMesh& mesh) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * mesh.triangles.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(t, k), b = mesh.triangles(t, (k + 1) % 3);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<char> on_boundary(mesh.vertices.rows(), 0);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) on_boundary[edges[i].first] = on_boundary[edges[i].second] = 1;
    i = j;
  }
  return on_boundary;
}

}  // namespace

Eigen::VectorXd curvature_energy(const TriangleMesh& mesh) {
  const Eigen::Index n = mesh.vertices.rows();
  Eigen::MatrixX3d laplacian = Eigen::MatrixX3d::Zero(n, 3);  // sum of cot-weighted edge vectors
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
      laplacian.row(j) += cot * opposite.transpose();
      laplacian.row(l) -= cot * opposite.transpose();
    }
  }
  const std::vector<char> on_boundary = boundary_vertices(mesh);
  Eigen::VectorXd energy = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(area[i] > 0.0)) continue;
    // Laplace-Beltrami of the position is -2 H n: |.|^2 = 4 H^2.
    const double four_h2 = (laplacian.row(i) / (2.0 * area[i])).squaredNorm();
    const double gauss = ((on_boundary[i] ? M_PI : 2.0 * M_PI) - angle_sum[i]) / area[i];
    energy[i] = std::max(0.0, four_h2 - 2.0 * gauss);
  }
  return energy;
}

Eigen::VectorXd importance_kernel(const TriangleMesh& mesh, double sigma) {
  const Eigen::Index n = mesh.vertices.rows();
  if (sigma == 0.0) return Eigen::VectorXd::Ones(n);
  const double bbd = bounding_box_diagonal(mesh.vertices);
  return (Eigen::VectorXd::Ones(n) + sigma * bbd * bbd * curvature_energy(mesh)).eval();
}

std::vector<SphereQuadric> vertex_quadrics(const TriangleMesh& mesh,
                                           const Eigen::VectorXd& importance, double point_pull) {
  const Eigen::Index n = mesh.vertices.rows();
  std::vector<SphereQuadric> quadrics(n);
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
  return quadrics;
}

std::vector<WidthIntervals> vertex_widths(const TriangleMesh& mesh) {
  using Projection = std::array<float, kWidthDirectionCount>;
  const auto& directions = width_directions();
  const Eigen::Index n = mesh.vertices.rows();
  std::vector<Projection> projection(n);
  std::vector<WidthIntervals> widths(n, WidthIntervals::empty());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d x = mesh.vertices.row(i).transpose();
    for (int d = 0; d < kWidthDirectionCount; ++d) projection[i][d] = static_cast<float>(x.dot(directions[d]));
    widths[i].include(projection[i]);
  }
  // Projection is linear: the cell corners' projections are averages of the vertices' ones.
  Projection corner_value;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const int v[3] = {mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2)};
    for (int k = 0; k < 3; ++k) {
      const Projection& a = projection[v[k]];
      const Projection& b = projection[v[(k + 1) % 3]];
      const Projection& c = projection[v[(k + 2) % 3]];
      for (int d = 0; d < kWidthDirectionCount; ++d) corner_value[d] = 0.5f * (a[d] + b[d]);
      widths[v[k]].include(corner_value);
      for (int d = 0; d < kWidthDirectionCount; ++d) corner_value[d] = 0.5f * (a[d] + c[d]);
      widths[v[k]].include(corner_value);
      for (int d = 0; d < kWidthDirectionCount; ++d) corner_value[d] = (a[d] + b[d] + c[d]) / 3.0f;
      widths[v[k]].include(corner_value);
    }
  }
  return widths;
}

}  // namespace spheremesh
