#include "spheremesh/triangle_mesh.h"

#include <string>

#include "spheremesh/errors.h"

namespace spheremesh {

void validate_mesh(const TriangleMesh& mesh) {
  if (!mesh.vertices.allFinite()) {
    throw InputError("vertex coordinates contain NaN or infinity");
  }
  const Eigen::Index vertex_count = mesh.vertices.rows();
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      const int index = mesh.triangles(t, corner);
      if (index < 0 || index >= vertex_count) {
        throw InputError("triangle " + std::to_string(t) + " refers to vertex " +
                         std::to_string(index) + " but the mesh has " +
                         std::to_string(vertex_count) + " vertices");
      }
    }
  }
}

double bounding_box_diagonal(const Vertices& vertices) {
  if (vertices.rows() == 0) return 0.0;
  return (vertices.colwise().maxCoeff() - vertices.colwise().minCoeff()).norm();
}

Eigen::VectorXd vertex_areas(const TriangleMesh& mesh) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.vertices.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const auto corner = mesh.triangles.row(t);
    const Eigen::Vector3d a = mesh.vertices.row(corner[1]) - mesh.vertices.row(corner[0]);
    const Eigen::Vector3d b = mesh.vertices.row(corner[2]) - mesh.vertices.row(corner[0]);
    const double third = a.cross(b).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area[corner[k]] += third;
  }
  return area;
}

}  // namespace spheremesh
