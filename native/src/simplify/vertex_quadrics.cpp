#include "spheremesh/vertex_quadrics.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "simd/cpu_features.h"
#include "simd/leaf_kernels.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/option_limits.h"

namespace spheremesh {
namespace {

Eigen::Vector3d corner(const TriangleMesh& mesh, int t, int k) {
  return mesh.vertices.row(mesh.triangles(t, k)).transpose();
}

}  // namespace

Eigen::VectorXd curvature_energy(const TriangleMesh& mesh, const MeshAdjacency& adjacency) {
  const int n = static_cast<int>(mesh.vertices.rows());
  Eigen::VectorXd energy = Eigen::VectorXd::Zero(n);
  // Gathered per vertex (both cores, no shared writes), over its triangles in increasing index
  // and, within one, over the corners in increasing order.
#pragma omp parallel for schedule(dynamic, 1024)
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d laplacian = Eigen::Vector3d::Zero();  // cot-weighted edge sums
    double area = 0.0, angle_sum = 0.0;                    // barycentric cell area, angles at i
    for (int c = adjacency.triangle_offsets[i]; c < adjacency.triangle_offsets[i + 1]; ++c) {
      const int t = adjacency.vertex_corners[c] / 3, own = adjacency.vertex_corners[c] % 3;
      const Eigen::Vector3d x[3] = {corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2)};
      const double double_area = (x[1] - x[0]).cross(x[2] - x[0]).norm();
      if (!(double_area > 0.0)) continue;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d e1 = x[(k + 1) % 3] - x[k], e2 = x[(k + 2) % 3] - x[k];
        if (k == own) {
          angle_sum += std::atan2(double_area, e1.dot(e2));
          area += double_area / 6.0;
          continue;
        }
        // The angle at corner k weighs its opposite edge, whose ends are i and one other.
        const double cot = e1.dot(e2) / double_area;
        const Eigen::Vector3d opposite = x[(k + 2) % 3] - x[(k + 1) % 3];
        if ((k + 1) % 3 == own) laplacian += cot * opposite;
        else laplacian -= cot * opposite;
      }
    }
    if (!(area > 0.0)) continue;
    // Laplace-Beltrami of the position is -2 H n: |.|^2 = 4 H^2.
    const double four_h2 = (laplacian / (2.0 * area)).squaredNorm();
    const double full_turn = adjacency.on_boundary(i) ? M_PI : 2.0 * M_PI;
    const double gauss = (full_turn - angle_sum) / area;
    energy[i] = std::max(0.0, four_h2 - 2.0 * gauss);
  }
  return energy;
}

Eigen::VectorXd importance_kernel(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                  double sigma) {
  const Eigen::Index n = mesh.vertices.rows();
  if (sigma == 0.0) return Eigen::VectorXd::Ones(n);
  const double bbd = bounding_box_diagonal(mesh.vertices);
  return (Eigen::VectorXd::Ones(n) + sigma * bbd * bbd * curvature_energy(mesh, adjacency))
      .cwiseMin(kImportanceRange.high)
      .eval();
}

const double* width_direction_table() { return width_directions()[0].data(); }

std::vector<const LeafKernels*> runnable_leaf_kernels() {
  std::vector<const LeafKernels*> builds = {&baseline_kernel::leaf_kernels};
#if defined(__x86_64__) || defined(__i386__)
  if (avx2_kernel::leaf_kernels_built && cpu_features().avx2) builds.push_back(&avx2_kernel::leaf_kernels);
  if (avx512_kernel::leaf_kernels_built && cpu_features().avx512) builds.push_back(&avx512_kernel::leaf_kernels);
#endif
  return builds;
}

const LeafKernels& leaf_kernels() {
  static const LeafKernels& kernels = *runnable_leaf_kernels().back();
  return kernels;
}

namespace {

// Calls range(begin, end) once per OpenMP thread, on contiguous parts of [0, n).
template <typename Range>
void for_thread_ranges(int n, const Range& range) {
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), thread = omp_get_thread_num();
    const int begin = static_cast<int>(int64_t(n) * thread / threads);
    const int end = static_cast<int>(int64_t(n) * (thread + 1) / threads);
    if (begin < end) range(begin, end);
  }
}

LeafMeshView view_of(const TriangleMesh& mesh, const MeshAdjacency& adjacency) {
  return {mesh.vertices.data(),
          mesh.triangles.data(),
          adjacency.neighbour_offsets.data(),
          adjacency.neighbours.data(),
          adjacency.triangle_offsets.data(),
          adjacency.vertex_corners.data()};
}

}  // namespace

void triangle_planes(const TriangleMesh& mesh, const Eigen::VectorXd& importance,
                     std::vector<TrianglePlane>& planes) {
  static_assert(sizeof(TrianglePlane) == kPlaneDoubles * sizeof(double));
  const int m = static_cast<int>(mesh.triangles.rows());
  planes.resize(m);
  std::vector<double> corner_importance(3 * size_t(m));
#pragma omp parallel for schedule(static)
  for (int t = 0; t < m; ++t) {
    for (int k = 0; k < 3; ++k) {
      corner_importance[3 * t + k] =
          corner_importance_of(importance[mesh.triangles(t, k)], importance[mesh.triangles(t, (k + 1) % 3)],
                               importance[mesh.triangles(t, (k + 2) % 3)]);
    }
  }
  const auto kernel = leaf_kernels().planes;
  for_thread_ranges(m, [&](int begin, int end) {
    kernel(mesh.vertices.data(), mesh.triangles.data(), corner_importance.data(), begin, end,
           &planes[0].normal[0]);
  });
}

SphereQuadric vertex_quadric(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                             const std::vector<TrianglePlane>& planes, double point_pull, int i) {
  static_assert(offsetof(SphereQuadric, b) == 10 * sizeof(double) && offsetof(SphereQuadric, c) == 14 * sizeof(double));
  SphereQuadric q;
  leaf_kernels().cell_quadric(view_of(mesh, adjacency), &planes[0].normal[0], point_pull, i, q.a);
  return q;
}

std::vector<SphereQuadric> vertex_quadrics(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                           const Eigen::VectorXd& importance, double point_pull) {
  std::vector<TrianglePlane> planes;
  triangle_planes(mesh, importance, planes);
  const int n = static_cast<int>(mesh.vertices.rows());
  std::vector<SphereQuadric> quadrics(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) quadrics[i] = vertex_quadric(mesh, adjacency, planes, point_pull, i);
  return quadrics;
}

void width_projections(const Vertices& vertices, WidthProjections& projections) {
  const int n = static_cast<int>(vertices.rows());
  projections.resize(n);
  const auto kernel = leaf_kernels().projections;
  for_thread_ranges(n, [&](int begin, int end) {
    kernel(vertices.data(), begin, end, projections[0].data());
  });
}

WidthIntervals vertex_width(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                            const WidthProjections& projections, int i) {
  WidthIntervals w;
  leaf_kernels().cell_intervals(view_of(mesh, adjacency), projections[0].data(), i, w.low.data(),
                                w.high.data());
  return w;
}

std::vector<WidthIntervals> vertex_widths(const TriangleMesh& mesh, const MeshAdjacency& adjacency) {
  WidthProjections projections;
  width_projections(mesh.vertices, projections);
  const int n = static_cast<int>(mesh.vertices.rows());
  std::vector<WidthIntervals> widths(n);
#pragma omp parallel for schedule(dynamic, 1024)
  for (int i = 0; i < n; ++i) widths[i] = vertex_width(mesh, adjacency, projections, i);
  return widths;
}

}  // namespace spheremesh
