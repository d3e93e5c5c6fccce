#include "spheremesh/mesh_io.h"

// OpenMesh writes the files; native/src/io/ reads them.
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

}  // namespace

TriangleMesh read_mesh(const std::string& path) {
  require_known_format(path);
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  const std::string extension = lowercase_extension(path);
  const std::string bytes = io::read_file_bytes(path);
  if (extension == ".off") return io::read_off(path, bytes);
  if (extension == ".ply") return io::read_ply(path, bytes);
  if (extension == ".stl") return io::read_stl(path, bytes);
  return io::read_obj(path, bytes);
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
