#pragma once
// The plain-array mesh every part of the library speaks: #V by 3 positions, #F by 3 corner
// indices (0-based), row-major so that numpy arrays map onto them without copies.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace spheremesh {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;   // #V x 3
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;     // #F x 3
using Edges = Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>;         // #E x 2
using Spheres = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;    // #S x 4: x y z r

struct TriangleMesh {
  Vertices vertices;
  Triangles triangles;
};

/// Throws InputError if a coordinate is not finite or a corner index is out of [0, #V).
/// An empty mesh is valid here; callers that need faces check for them.
void validate_mesh(const TriangleMesh& mesh);

/// Diagonal of the axis-aligned bounding box (0 for fewer than two distinct points).
double bounding_box_diagonal(const Vertices& vertices);

/// Per vertex, a third of the area of every triangle it is a corner of (its barycentric area;
/// 0 for a vertex of no triangle), summed in triangle order.
Eigen::VectorXd vertex_areas(const TriangleMesh& mesh);

}  // namespace spheremesh
