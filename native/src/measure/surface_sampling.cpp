// Systematic area sampling with low-discrepancy placement inside each triangle.
#include "measure/surface_sampling.h"

#include <cmath>

#include <Eigen/Geometry>

#include "spheremesh/errors.h"

namespace spheremesh {

Vertices sample_surface(const TriangleMesh& mesh, int sample_count) {
  std::vector<int> sample_triangle;
  return sample_surface(mesh, sample_count, sample_triangle);
}

Vertices sample_surface(const TriangleMesh& mesh, int sample_count, std::vector<int>& sample_triangle) {
  sample_triangle.clear();
  if (sample_count < 0) throw InputError("sample count " + std::to_string(sample_count) + " is negative");
  const Eigen::Index triangle_count = mesh.triangles.rows();
  Eigen::VectorXd area(triangle_count);
  for (Eigen::Index t = 0; t < triangle_count; ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    area[t] = 0.5 * (b - a).cross(c - a).norm();
  }
  const double total = area.sum();
  if (!(total > 0.0) || sample_count == 0) return Vertices(0, 3);

  // R2 sequence (Roberts 2018): additive recurrence on the plastic number, folded into the
  // triangle by reflecting the half of the unit square beyond the diagonal.
  const double g = 1.32471795724474602596;
  const double step_u = 1.0 / g, step_v = 1.0 / (g * g);
  Vertices samples(sample_count, 3);
  sample_triangle.resize(sample_count);
  const double spacing = total / sample_count;
  double cumulative = 0.0;
  Eigen::Index next = 0;  // next sample k sits at area (k + 1/2) · spacing
  for (Eigen::Index t = 0; t < triangle_count && next < sample_count; ++t) {
    cumulative += area[t];
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d ab = mesh.vertices.row(mesh.triangles(t, 1)).transpose() - a;
    const Eigen::Vector3d ac = mesh.vertices.row(mesh.triangles(t, 2)).transpose() - a;
    while (next < sample_count && (next + 0.5) * spacing < cumulative) {
      double u = std::fmod(0.5 + step_u * next, 1.0), v = std::fmod(0.5 + step_v * next, 1.0);
      if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
      sample_triangle[next] = static_cast<int>(t);
      samples.row(next++) = (a + u * ab + v * ac).transpose();
    }
  }
  // Round-off can leave the last few samples unplaced; put them on the last triangle with area.
  for (Eigen::Index t = triangle_count - 1; next < sample_count && t >= 0; --t) {
    if (!(area[t] > 0.0)) continue;
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d centroid = (a + mesh.vertices.row(mesh.triangles(t, 1)).transpose() +
                                      mesh.vertices.row(mesh.triangles(t, 2)).transpose()) / 3.0;
    while (next < sample_count) {
      sample_triangle[next] = static_cast<int>(t);
      samples.row(next++) = centroid.transpose();
    }
  }
  return samples;
}

}  // namespace spheremesh
