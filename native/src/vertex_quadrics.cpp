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
  vertex_widths(mesh, mesh_adjacency(mesh), widths, projections);
  return widths;
}

void vertex_widths(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                   std::vector<WidthIntervals>& widths, WidthProjections& projection) {
  using Projection = WidthProjections::value_type;
  const auto& directions = width_directions();
  const int n = static_cast<int>(mesh.vertices.rows());
  projection.resize(n);
  widths.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = mesh.vertices.row(i).transpose();
    for (int d = 0; d < kWidthDirectionCount; ++d) projection[i][d] = static_cast<float>(x.dot(directions[d]));
  }
  // Projection is linear: the cell corners' projections are averages of the vertices' ones.
  // Vertex i's cell in a triangle has corners i, the midpoints of its two sides at i and the
  // centroid. Gathered per vertex (so both cores can work without sharing a vertex), with
  // each average summed in a fixed order so that the result does not depend on the thread.
#pragma omp parallel for schedule(dynamic, 1024)
  for (int i = 0; i < n; ++i) {
    WidthIntervals w = WidthIntervals::empty();
    const Projection& own = projection[i];
    w.include(own);
    for (int k = adjacency.triangle_offsets[i]; k < adjacency.triangle_offsets[i + 1]; ++k) {
      const int t = adjacency.vertex_triangles[k];
      const int c0 = mesh.triangles(t, 0), c1 = mesh.triangles(t, 1), c2 = mesh.triangles(t, 2);
      const int corner = c0 == i ? 0 : (c1 == i ? 1 : 2);
      const Projection& next = projection[corner == 0 ? c1 : (corner == 1 ? c2 : c0)];
      const Projection& previous = projection[corner == 0 ? c2 : (corner == 1 ? c0 : c1)];
      const Projection &a = projection[c0], &b = projection[c1], &c = projection[c2];
#pragma omp simd
      for (int d = 0; d < kWidthDirectionCount; ++d) {
        const float to_next = 0.5f * (own[d] + next[d]);
        const float to_previous = 0.5f * (own[d] + previous[d]);
        const float centroid = (a[d] + b[d] + c[d]) * (1.0f / 3.0f);
        w.low[d] = lesser(w.low[d], lesser(lesser(to_next, to_previous), centroid));
        w.high[d] = greater(w.high[d], greater(greater(to_next, to_previous), centroid));
      }
    }
    widths[i] = w;
  }
}

}  // namespace spheremesh
