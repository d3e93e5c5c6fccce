// Hierarchy.to_bytes / from_bytes: what is written reads back the same, and data that is not a
// usable hierarchy is refused (a session's stored hierarchy may be damaged or forged).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "input_error_message.h"
#include "mesh_fixtures.h"
#include "spheremesh/decimation.h"
#include "spheremesh/hierarchy_file.h"
#include "spheremesh/mesh_preparation.h"

using namespace spheremesh;

namespace {

CollapseHierarchy icosahedron_hierarchy(int target_spheres) {
  DecimationOptions options;
  options.target_spheres = target_spheres;
  return build_hierarchy(prepare_mesh(fixtures::icosphere(0)).mesh, options);
}

// Byte offset of the first node sphere's radius in serialize_hierarchy's layout.
size_t first_radius_offset(const CollapseHierarchy& h) {
  const size_t header = 8 + 3 * 8 + 2 * 4 + 4 * 8 + 4;
  const size_t arrays_before = 5 * 8 + (h.mesh.vertices.size() + h.importance.size() + h.collapse_cost.size()) * 8 +
                               h.mesh.triangles.size() * 4 + h.children.size() * 8;
  return header + arrays_before + 8 + 3 * 8;
}

}  // namespace

TEST(HierarchyFile, RoundTripsExactly) {
  const CollapseHierarchy h = icosahedron_hierarchy(0);
  const std::vector<int> prepared_vertex = {0, 1, -1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  std::vector<int> read_vertex;
  const CollapseHierarchy read = deserialize_hierarchy(serialize_hierarchy(h, prepared_vertex), read_vertex);
  EXPECT_EQ(read_vertex, prepared_vertex);
  EXPECT_EQ(read.children, h.children);
  EXPECT_EQ(read.collapse_cost, h.collapse_cost);
  EXPECT_EQ(read.node_spheres, h.node_spheres);
  EXPECT_EQ(read.parent, h.parent);
  EXPECT_EQ(read.mesh.triangles, h.mesh.triangles);
}

// Found by fuzz/hierarchy_bytes_fuzzer.cpp: an empty array (no collapse, no vertex map) passed
// a null pointer to memcpy, undefined behaviour that the sanitizer build reports.
TEST(HierarchyFile, EmptyArraysRoundTrip) {
  const CollapseHierarchy h = icosahedron_hierarchy(12);
  ASSERT_EQ(h.collapse_count(), 0);
  std::vector<int> read_vertex = {7};
  const CollapseHierarchy read = deserialize_hierarchy(serialize_hierarchy(h, {}), read_vertex);
  EXPECT_TRUE(read_vertex.empty());
  EXPECT_EQ(read.collapse_count(), 0);
  EXPECT_EQ(read.node_spheres, h.node_spheres);
}

TEST(HierarchyFile, RefusesDamagedData) {
  const CollapseHierarchy h = icosahedron_hierarchy(0);
  const std::string bytes = serialize_hierarchy(h, {});
  std::vector<int> prepared_vertex;
  const auto refusal = [&](const std::string& data) {
    return test::input_error_message([&] { deserialize_hierarchy(data, prepared_vertex); });
  };
  EXPECT_EQ(refusal(bytes.substr(0, bytes.size() - 1)), "hierarchy data is truncated");
  EXPECT_EQ(refusal("SPHMHIE0" + bytes.substr(8)), "not a sphere-mesh hierarchy (or one of another version)");

  const size_t radius_at = first_radius_offset(h);
  double radius;
  std::memcpy(&radius, bytes.data() + radius_at, sizeof radius);
  ASSERT_EQ(radius, 0.0);  // the layout above is the one written: a leaf's radius is 0
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::string damaged = bytes;
    std::memcpy(&damaged[radius_at], &bad, sizeof bad);
    EXPECT_EQ(refusal(damaged),
              "hierarchy data holds an option, a scale, an importance or a sphere that is not a valid number");
  }
  std::string negative = bytes;
  const double minus_one = -1.0;
  std::memcpy(&negative[radius_at], &minus_one, sizeof minus_one);
  EXPECT_EQ(refusal(negative), "hierarchy data holds a negative radius");
  std::string zero_scale = bytes;
  const double zero = 0.0;
  std::memcpy(&zero_scale[8 + 3 * 8 + 2 * 4 + 3 * 8], &zero, sizeof zero);
  EXPECT_EQ(refusal(zero_scale),
            "hierarchy data holds an option, a scale, an importance or a sphere that is not a valid number");
}

// Found by fuzz/hierarchy_bytes_fuzzer.cpp (corpus/hierarchy_bytes/point_pull_1e228.bin): a
// point pull of 1e228 was read back, and the refit's quadrics overflowed to NaN spheres. Every
// option is held to its documented range, as where it is first given.
TEST(HierarchyFile, RefusesOptionsOutsideTheirRanges) {
  CollapseHierarchy h = icosahedron_hierarchy(0);
  std::vector<int> prepared_vertex;
  const auto refusal = [&](const CollapseHierarchy& damaged) {
    return test::input_error_message([&] { deserialize_hierarchy(serialize_hierarchy(damaged, {}), prepared_vertex); });
  };
  CollapseHierarchy pull = h;
  pull.options.point_pull = 5.7e228;
  EXPECT_EQ(refusal(pull), "point_pull must be in [0, 1000], got 5.7e+228");
  CollapseHierarchy sigma = h;
  sigma.options.sigma = 1001.0;
  EXPECT_EQ(refusal(sigma), "sigma must be in [0, 1000], got 1001");
  CollapseHierarchy enrichment = h;
  enrichment.options.enrichment = 0.75;
  EXPECT_EQ(refusal(enrichment), "enrichment must be in [0, 0.5], got 0.75");
  // Found by the hierarchy_bytes fuzzer: an importance of 2.7e303 refitted to infinite spheres.
  CollapseHierarchy importance = h;
  importance.importance[0] = 2.7e303;
  EXPECT_EQ(refusal(importance), "importance must be in [1, 1000000000000], got 2.7e+303");
}
