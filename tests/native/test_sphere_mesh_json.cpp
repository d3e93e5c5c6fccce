// The sphere-mesh JSON reader: a file is read as written or refused with a message naming the
// entry, never with an index silently changed into another sphere's.
#include <gtest/gtest.h>

#include "input_error_message.h"
#include "spheremesh/sphere_mesh_json.h"

using namespace spheremesh;

namespace {

std::string with_edges(const std::string& edges) {
  return R"({"format": "spheremesh", "version": 1, "spheres": [[0,0,0,1],[1,0,0,1],[2,0,0,1]], "edges": )" +
         edges + "}";
}

std::string refusal(const std::string& text) {
  return test::input_error_message([&] { sphere_mesh_from_json(text); });
}

}  // namespace

TEST(SphereMeshJson, WritesAndReadsBackExactly) {
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.resize(4, 4);
  sphere_mesh.spheres << 0.1, 0.2, 0.3, 0.4, 1.0 / 3.0, 0, 0, 0.25, 0, 1e-300, 0, 0.5, 7e10, 0, 1, 0;
  sphere_mesh.edges.resize(1, 2);
  sphere_mesh.edges << 2, 3;
  sphere_mesh.triangles.resize(1, 3);
  sphere_mesh.triangles << 0, 1, 2;
  const SphereMesh read = sphere_mesh_from_json(sphere_mesh_to_json(sphere_mesh));
  EXPECT_EQ(read.spheres, sphere_mesh.spheres);  // 17 digits: the same doubles
  EXPECT_EQ(read.edges, sphere_mesh.edges);
  EXPECT_EQ(read.triangles, sphere_mesh.triangles);
}

// Each of these was read as another index before: 4294967297 wrapped to 1, 1.7 truncated to 1.
TEST(SphereMeshJson, RefusesEntriesThatAreNotSphereIndices) {
  EXPECT_EQ(refusal(with_edges("[[0, 1], [0, 4294967297]]")),
            "edges[1][1]: 4294967297 is not a sphere index (there are 3 spheres)");
  EXPECT_EQ(refusal(with_edges("[[0, 1], [1, 2], [0, 2], [0, 1.7]]")),
            "edges[3][1]: 1.7 is not a sphere index (there are 3 spheres)");
  EXPECT_EQ(refusal(with_edges("[[-1, 1]]")), "edges[0][0]: -1 is not a sphere index (there are 3 spheres)");
  EXPECT_EQ(refusal(with_edges("[[0, 3]]")), "edges[0][1]: 3 is not a sphere index (there are 3 spheres)");
  EXPECT_EQ(refusal(with_edges("[[0, 18446744073709551615]]")),
            "edges[0][1]: 18446744073709551615 is not a sphere index (there are 3 spheres)");
  EXPECT_EQ(refusal(with_edges("[[0, \"1\"]]")), "edges[0][1]: \"1\" is not a sphere index (there are 3 spheres)");
  EXPECT_EQ(refusal(with_edges("[[0, 1, 2]]")), "edges[0] is not a list of 2 numbers");
  EXPECT_EQ(refusal(with_edges("{}")), "edges is not a list");
  EXPECT_EQ(refusal(R"({"format": "spheremesh", "version": 1, "spheres": [[0,0,0,1],[1,0,0,1],[2,0,0,1]],
                        "triangles": [[0, 1, 2.0]]})"),
            "triangles[0][2]: 2.0 is not a sphere index (there are 3 spheres)");
  EXPECT_EQ(refusal(R"({"format": "spheremesh", "version": 1, "spheres": [[0,0,0,1],[1,0,0,null]]})"),
            "spheres[1][3]: null is not a number");
  EXPECT_EQ(refusal(R"({"format": "spheremesh", "version": 1})"), "missing \"spheres\"");
}

// Found by the sphere_mesh_json fuzzer (its input kept in the corpus): a "version" or "format" of
// another JSON type escaped as nlohmann's own type_error, which no caller expects, instead of
// an InputError saying what is wrong.
TEST(SphereMeshJson, RefusesAFormatOrVersionOfAnotherType) {
  EXPECT_EQ(refusal(R"({"format": "spheremesh", "version": [[0,0,0,-1]]})"),
            "unsupported sphere-mesh version [[0,0,0,-1]] (expected 1)");
  EXPECT_EQ(refusal(R"({"format": "spheremesh", "version": "1", "spheres": []})"),
            "unsupported sphere-mesh version \"1\" (expected 1)");
  EXPECT_EQ(refusal(R"({"format": ["spheremesh"], "version": 1})"),
            "not a sphere-mesh file (expected \"format\": \"spheremesh\")");
  EXPECT_EQ(refusal(R"({"version": 1})"), "not a sphere-mesh file (expected \"format\": \"spheremesh\")");
}
