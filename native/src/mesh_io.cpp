#include "spheremesh/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <filesystem>
#include <vector>

#include "io/mesh_reading.h"
#include "spheremesh/errors.h"

namespace spheremesh {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

void require_known_format(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  if (extension != ".off" && extension != ".obj" && extension != ".ply" && extension != ".stl") {
    throw InputError(path + ": unknown mesh format '" + extension +
                     "' (expected .off, .obj, .ply or .stl)");
  }
}

// The formats our own readers do not cover yet.
TriangleMesh read_through_openmesh(const std::string& path) {
  PolyMesh poly;
  OpenMesh::IO::Options options;
  // OpenMesh prints its own complaints on std::cerr; what matters to us is the result.
  if (!OpenMesh::IO::read_mesh(poly, path, options)) {
    throw InputError(path + ": not a readable mesh file");
  }
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(poly.n_vertices()), 3);
  for (const auto vertex : poly.vertices()) {
    const auto& point = poly.point(vertex);
    mesh.vertices.row(vertex.idx()) << point[0], point[1], point[2];
  }
  std::vector<int> corners;
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(poly.n_faces());
  for (const auto face : poly.faces()) {
    corners.clear();
    for (const auto vertex : poly.fv_range(face)) corners.push_back(vertex.idx());
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
      triangles.emplace_back(corners[0], corners[k], corners[k + 1]);
    }
  }
  if (triangles.empty()) throw InputError(path + ": the file holds no triangle");
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t) mesh.triangles.row(t) = triangles[t].transpose();
  if (!mesh.vertices.allFinite()) throw InputError(path + ": vertex coordinates contain NaN or infinity");
  return mesh;
}

}  // namespace

TriangleMesh read_mesh(const std::string& path) {
  require_known_format(path);
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  const std::string extension = lowercase_extension(path);
  if (extension == ".off") return io::read_off(path, io::read_file_bytes(path));
  if (extension == ".ply") return io::read_ply(path, io::read_file_bytes(path));
  if (extension == ".stl") return io::read_stl(path, io::read_file_bytes(path));
  return read_through_openmesh(path);
}

void write_mesh(const std::string& path, const TriangleMesh& mesh) {
  require_known_format(path);
  validate_mesh(mesh);
  PolyMesh poly;
  std::vector<PolyMesh::VertexHandle> handles;
  handles.reserve(mesh.vertices.rows());
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
    handles.push_back(poly.add_vertex({mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2)}));
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    poly.add_face(handles[mesh.triangles(t, 0)], handles[mesh.triangles(t, 1)],
                  handles[mesh.triangles(t, 2)]);
  }
  if (!OpenMesh::IO::write_mesh(poly, path)) throw InputError(path + ": could not write the mesh");
}

}  // namespace spheremesh
