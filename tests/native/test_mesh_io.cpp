// Reading the formats of CONTRACT.md through OpenMesh: OFF, OBJ (with n-gons), PLY (ASCII and
// binary), STL; and one-line errors naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mesh_fixtures.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"

using namespace spheremesh;

namespace {

std::string temporary(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("spheremesh_test_" + name)).string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

// Each writable format gives back the same mesh (after welding: STL stores no indices).
TEST(MeshIo, RoundTripThroughEveryFormat) {
  const TriangleMesh sphere = fixtures::icosphere(2, 1.5);
  for (const char* extension : {".off", ".obj", ".ply", ".stl"}) {
    const std::string path = temporary(std::string("round_trip") + extension);
    write_mesh(path, sphere);
    const PreparedMesh back = prepare_mesh(read_mesh(path));
    EXPECT_EQ(back.mesh.vertices.rows(), sphere.vertices.rows()) << extension;
    EXPECT_EQ(back.mesh.triangles.rows(), sphere.triangles.rows()) << extension;
    EXPECT_NEAR(back.mesh.vertices.rowwise().norm().maxCoeff(), 1.5, 1e-5) << extension;
    std::filesystem::remove(path);
  }
}

// Quads and n-gons are fan-triangulated: a unit cube of six quads gives twelve triangles.
TEST(MeshIo, PolygonsAreTriangulated) {
  const std::string path = temporary("cube.obj");
  write_file(path,
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
             "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const TriangleMesh cube = read_mesh(path);
  EXPECT_EQ(cube.vertices.rows(), 8);
  EXPECT_EQ(cube.triangles.rows(), 12);
  std::filesystem::remove(path);
}

// Binary PLY, written by hand (little-endian floats and int lists) as exporters do.
TEST(MeshIo, ReadsBinaryPly) {
  const std::string path = temporary("binary.ply");
  std::string data =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  data.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  data.push_back(3);
  const int corners[3] = {0, 1, 2};
  data.append(reinterpret_cast<const char*>(corners), sizeof(corners));
  write_file(path, data);
  const TriangleMesh triangle = read_mesh(path);
  EXPECT_EQ(triangle.vertices.rows(), 3);
  ASSERT_EQ(triangle.triangles.rows(), 1);
  EXPECT_DOUBLE_EQ(triangle.vertices(1, 0), 1.0);
  std::filesystem::remove(path);
}

// A mesh with a non-manifold edge: OpenMesh cannot insert the third face as it is; it is kept
// (with split corners, which preparation welds back) rather than silently lost.
TEST(MeshIo, NonManifoldFacesAreKept) {
  const std::string path = temporary("nonmanifold.off");
  write_file(path, "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n3 0 1 4\n");
  const PreparedMesh prepared = prepare_mesh(read_mesh(path));
  EXPECT_EQ(prepared.mesh.triangles.rows(), 3);
  EXPECT_EQ(prepared.mesh.vertices.rows(), 5);
  EXPECT_EQ(prepared.report.nonmanifold_edges, 1);
  std::filesystem::remove(path);
}

// Errors name the file and the problem.
TEST(MeshIo, ErrorsNameTheFile) {
  auto message_of = [](const std::string& path) {
    try {
      read_mesh(path);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(message_of("/no/such/mesh.off").find("/no/such/mesh.off: no such file"), std::string::npos);
  EXPECT_NE(message_of("mesh.xyz").find("unknown mesh format"), std::string::npos);
  const std::string garbage = temporary("garbage.off");
  write_file(garbage, "this is not a mesh\n");
  EXPECT_NE(message_of(garbage).find(garbage), std::string::npos);
  std::filesystem::remove(garbage);
}
