// Reading the formats of docs/interfaces.md: OFF, OBJ (n-gons), PLY (ASCII and binary), STL; and
// one-line errors naming the file, the line or element, and the problem, for every bad file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <limits>
#include <fstream>

#include "input_error_message.h"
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

// A file whose reading must fail, and the message expected after "<path>".
struct BadFile {
  const char* name;
  std::string contents;
  std::string expected;
};

void expect_rejected(const std::vector<BadFile>& cases) {
  for (const BadFile& bad : cases) {
    const std::string path = temporary(bad.name);
    write_file(path, bad.contents);
    EXPECT_EQ(test::input_error_message([&] { read_mesh(path); }), path + bad.expected) << bad.name;
    std::filesystem::remove(path);
  }
}

TriangleMesh read_text(const std::string& name, const std::string& contents) {
  const std::string path = temporary(name);
  write_file(path, contents);
  TriangleMesh mesh = read_mesh(path);
  std::filesystem::remove(path);
  return mesh;
}

// Appends `value`'s bytes to `data`, reversed for a big-endian file.
template <typename T>
void append(std::string& data, T value, bool big_endian = false) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  data.append(bytes, sizeof(T));
}

const std::string kTriangleOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";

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

// A mesh with a non-manifold edge: the third face is kept as it is (OpenMesh's reader used to
// split its corners) for preparation to find, rather than silently lost.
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

// Each case once crashed, hung, took gigabytes or lost data silently (OpenMesh's reader); now
// each is one error naming the line.
TEST(MeshIo, BadOffFilesAreErrorsNamingTheLine) {
  expect_rejected({
      // Used to read uninitialised counts.
      {"counts_missing.off", "OFF\n", ": the file ends before the vertex and face counts"},
      // Used to hang printing a warning per missing face.
      {"many_faces.off", "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       ": the file ends after 1 of its 2000000000 faces"},
      // Used to allocate 2e9 corners (over 8 GB) before finding the line short.
      {"many_corners.off", kTriangleOff + "2000000000 0 1 2\n",
       ":6: face 0 claims 2000000000 corners but its line holds 3 numbers"},
      // Faces with bad indices used to be dropped and the rest approximated.
      {"index_past_end.off", kTriangleOff + "3 0 1 3\n",
       ":6: face 0: corner 3 is out of range: the vertices are 0 to 2"},
      {"negative_index.off", kTriangleOff + "3 0 -1 2\n",
       ":6: face 0: corner -1 is out of range: the vertices are 0 to 2"},
      {"two_corners.off", kTriangleOff + "2 0 1\n", ":6: face 0: a face needs at least 3 corners, this one has 2"},
      {"bad_corner.off", kTriangleOff + "3 0 1 two\n", ":6: corner 'two' is not a whole number"},
      // Vertices with NaN, Inf or garbage used to vanish with their faces.
      {"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", ":4: coordinate 'nan' is not a finite number"},
      {"inf.off", "OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n", ":4: coordinate '-inf' is not a finite number"},
      {"overflow.off", "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n",
       ":4: coordinate '1e999' is not a finite number"},
      {"garbage.off", "OFF\n3 1 0\n0 0 0\n1 0x 0\n0 1 0\n3 0 1 2\n", ":4: coordinate '0x' is not a number"},
      {"short_vertex.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", ":4: vertex 1 has fewer than 3 coordinates"},
      {"few_vertices.off", "OFF\n3 1 0\n0 0 0\n", ": the file ends after 1 of its 3 vertices"},
      {"negative_count.off", "OFF\n-3 1 0\n", ":2: vertex count -3 is out of range [0, 2147483647]"},
      // Faces past the declared count would be lost.
      {"extra_face.off", kTriangleOff + "3 0 1 2\n3 0 2 1\n", ":7: more data after the 3 vertices and 1 faces the header declares"},
      {"four_d.off", "4OFF\n", ":1: '4OFF' files are not supported (only [ST][C][N]OFF)"},
  });
}

// Counts on the keyword's line, comments, colours after the coordinates and a polygon (fanned).
TEST(MeshIo, ReadsOffVariants) {
  const TriangleMesh quad =
      read_text("variants.off", "COFF 4 1 0 # a quad\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                "1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n\n4 0 1 2 3 1 0 0\n");
  ASSERT_EQ(quad.triangles.rows(), 2);
  EXPECT_EQ(quad.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
}

// Coordinates are doubles: a mesh far from the origin keeps its detail (float32 kept 7 digits).
TEST(MeshIo, CoordinatesKeepDoublePrecision) {
  const TriangleMesh far = read_text("far.off", "OFF\n3 1 0\n10000000.25 0 0\n10000000.5 1 0\n10000000 0 1\n3 0 1 2\n");
  EXPECT_EQ(far.vertices(0, 0), 10000000.25);
  EXPECT_EQ(far.vertices(1, 0), 10000000.5);
}

const std::string kAsciiPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kBinaryPlyHeader =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";

// A binary PLY of one triangle whose second vertex has x = `x` and whose face is `corners`.
std::string binary_ply(float x, std::vector<int> corners, int claimed_corners) {
  std::string data = kBinaryPlyHeader;
  for (const float value : {0.f, 0.f, 0.f, x, 0.f, 0.f, 0.f, 1.f, 0.f}) append(data, value);
  append(data, claimed_corners);
  for (const int corner : corners) append(data, corner);
  return data;
}

TEST(MeshIo, BadPlyFilesAreErrorsNamingTheLineOrElement) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect_rejected({
      // Used to segfault OpenMesh's reader.
      {"property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", ":3: property before any element"},
      // A binary header cut short used to hang.
      {"cut_header.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n",
       ": the header ends without end_header"},
      {"cut_body.ply", kBinaryPlyHeader + std::string(20, '\0'), ": vertex 1: the file ends inside it"},
      // A corner count is checked against the bytes left before anything is allocated.
      {"many_corners.ply", binary_ply(1.f, {0, 1, 2}, 2000000000),
       ": face 0: a list claims 2000000000 items but only 12 bytes are left in the file"},
      // Bad corners and coordinates used to drop faces and vertices silently.
      {"negative_index.ply", binary_ply(1.f, {0, -1, 2}, 3), ": face 0: corner -1 is out of range: the vertices are 0 to 2"},
      {"nan.ply", binary_ply(nan, {0, 1, 2}, 3), ": vertex 1: coordinate nan is not a finite number"},
      {"trailing.ply", binary_ply(1.f, {0, 1, 2, 0}, 3), ": 4 bytes after the last element the header declares"},
      {"index_past_end_ascii.ply", kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
       ":13: face 0: corner 3 is out of range: the vertices are 0 to 2"},
      {"inf_ascii.ply", kAsciiPlyHeader + "0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", ":11: coordinate 'inf' is not a finite number"},
      {"short_line_ascii.ply", kAsciiPlyHeader + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
       ":11: vertex 1: fewer values on its line than it has properties"},
      {"long_list_ascii.ply", kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n",
       ":13: face 0: a list claims 200 items but its line holds 3 more"},
      {"few_faces_ascii.ply", kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n", ": the file ends after 0 of its 1 face elements"},
      {"no_xyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
       ":5: the vertex element lacks one of the properties x, y, z"},
  });
}

// Doubles are read as doubles (OpenMesh stored float32), in either byte order; properties and
// elements the mesh does not use are read past.
TEST(MeshIo, ReadsDoublePrecisionPlyOfBothByteOrders) {
  for (const bool big_endian : {false, true}) {
    std::string data = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\ncomment far from the origin\nelement vertex 3\nproperty double x\nproperty double y\n"
                       "property double z\nproperty uchar red\nelement face 1\nproperty uchar flags\n"
                       "property list uchar uint vertex_indices\nelement edge 1\nproperty int vertex1\n"
                       "property int vertex2\nend_header\n";
    for (const double x : {10000000.25, 10000000.5, 10000000.0}) {
      append(data, x, big_endian);
      append(data, x == 10000000.5 ? 1.0 : 0.0, big_endian);
      append(data, x == 10000000.0 ? 1.0 : 0.0, big_endian);
      append(data, std::uint8_t{255});
    }
    append(data, std::uint8_t{0});
    append(data, std::uint8_t{3});
    for (const std::uint32_t corner : {0u, 1u, 2u}) append(data, corner, big_endian);
    append(data, 0, big_endian);
    append(data, 1, big_endian);
    const TriangleMesh far = read_text(big_endian ? "far_big.ply" : "far_little.ply", data);
    ASSERT_EQ(far.vertices.rows(), 3);
    EXPECT_EQ(far.vertices(0, 0), 10000000.25);
    EXPECT_EQ(far.vertices(1, 0), 10000000.5);
    EXPECT_EQ(far.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  }
}

// A binary STL of the given triangles (9 floats each); the header begins with "solid", as some
// exporters write it, to check the size decides and not the first word.
std::string binary_stl(const std::vector<std::array<float, 9>>& triangles, std::uint32_t claimed) {
  std::string data = "solid binary";
  data.resize(80, ' ');
  append(data, claimed);
  for (const auto& corners : triangles) {
    for (int n = 0; n < 3; ++n) append(data, 0.f);
    for (const float value : corners) append(data, value);
    append(data, std::uint16_t{0});
  }
  return data;
}

const std::string kAsciiStlFacet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";

TEST(MeshIo, BadStlFilesAreErrorsNamingTheLineOrTriangle) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect_rejected({
      {"nan_ascii.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 nan 0\n", ":4: coordinate 'nan' is not a finite number"},
      {"two_corners.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid s\n",
       ":7: a facet has 2 vertices, not 3"},
      // Cut short: the facets after the cut would be lost.
      {"cut.stl", "solid s\n" + kAsciiStlFacet, ": the file ends inside a solid (no endsolid)"},
      {"unknown_word.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertx 0 0 0\n", ":4: unexpected 'vertx'"},
      // A count the bytes cannot hold is an error, not a loop over 2e9 triangles.
      {"many_triangles.stl", binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}}, 2000000000),
       ": binary STL header claims 2000000000 triangles (100000000084 bytes) but the file holds 134 bytes"},
      {"nan_binary.stl", binary_stl({{0, 0, 0, 1, 0, 0, 0, nan, 0}}, 1), ": triangle 0: coordinate nan is not a finite number"},
      {"tiny.stl", "xyz", ": neither ASCII STL (solid, then facet) nor binary STL (3 bytes, fewer than the 84 of the header)"},
  });
}

// STL stores corners by position: corners at one position (-0 and +0 alike) are one vertex.
TEST(MeshIo, StlCornersAtOnePositionShareAVertex) {
  const TriangleMesh binary =
      read_text("square.stl", binary_stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}, {-0.f, 0, 0, 1, 1, 0, 0, 1, 0}}, 2));
  EXPECT_EQ(binary.vertices.rows(), 4);
  EXPECT_EQ(binary.triangles.rows(), 2);
  const TriangleMesh ascii = read_text("two_solids.stl", "solid a\n" + kAsciiStlFacet + "endsolid a\nsolid b\n" +
                                                             kAsciiStlFacet + "endsolid b\n");
  EXPECT_EQ(ascii.vertices.rows(), 3);
  EXPECT_EQ(ascii.triangles.rows(), 2);
}

const std::string kObjVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(MeshIo, BadObjFilesAreErrorsNamingTheLine) {
  expect_rejected({
      // Faces with bad indices used to be dropped and the rest approximated.
      {"past_end.obj", kObjVertices + "f 1 2 4\n", ":4: corner 4 is out of range: the file has 3 vertices before this line"},
      {"zero.obj", kObjVertices + "f 0 1 2\n", ":4: corner 0 is out of range: the file has 3 vertices before this line"},
      {"relative.obj", kObjVertices + "f -1 -2 -4\n", ":4: corner -4 is out of range: the file has 3 vertices before this line"},
      {"bad_corner.obj", kObjVertices + "f a/1 2 3\n", ":4: corner 'a' is not a whole number"},
      {"two_corners.obj", kObjVertices + "f 1 2\n", ":4: a face needs at least 3 corners, this one has 2"},
      // Vertices with NaN or garbage used to vanish with their faces.
      {"nan.obj", "v 0 0 0\nv 0 nan 0\nv 0 1 0\nf 1 2 3\n", ":2: coordinate 'nan' is not a finite number"},
      {"comma.obj", "v 0 0 0\nv 0 1,5 0\nv 0 1 0\nf 1 2 3\n", ":2: coordinate '1,5' is not a number"},
      {"short_vertex.obj", "v 0 0 0\nv 1 0\n", ":2: expected 'v x y z'"},
      {"no_face.obj", kObjVertices, ": the file holds no triangle"},
  });
}

// Corners with texture and normal indices, negative (relative) corners, comments, and the lines
// that are not surface (vt, vn, g, usemtl, l) passed over.
TEST(MeshIo, ReadsObjCornerForms) {
  const TriangleMesh mesh =
      read_text("forms.obj", "# two triangles\nmtllib a.mtl\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\n"
                             "v 0 1 0\nvt 0 0\nvn 0 0 1\ng quad\nusemtl red\nf 1/1/1 2//1 3/1\n"
                             "f -4 -2 -1 # relative\nl 1 2\n");
  ASSERT_EQ(mesh.triangles.rows(), 2);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
}

// A file cut anywhere (a download or a copy broken off) is read or rejected with an InputError:
// never a crash, a hang or another exception. Every prefix of one good file per format.
TEST(MeshIo, EveryTruncationIsReadOrAnInputError) {
  const std::vector<std::pair<const char*, std::string>> files = {
      {"cut.off", kTriangleOff + "3 0 1 2\n"},
      {"cut_ascii.ply", kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"cut_binary.ply", binary_ply(1.f, {0, 1, 2}, 3)},
      {"cut_ascii.stl", "solid s\n" + kAsciiStlFacet + "endsolid s\n"},
      {"cut_binary.stl", binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}}, 1)},
      {"cut.obj", kObjVertices + "f 1 2 3\n"},
  };
  for (const auto& [name, contents] : files) {
    const std::string path = temporary(name);
    for (size_t length = 0; length <= contents.size(); ++length) {
      write_file(path, contents.substr(0, length));
      try {
        read_mesh(path);
      } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()).rfind(path, 0), 0u) << name << " cut at " << length;
      }
    }
    std::filesystem::remove(path);
  }
}
