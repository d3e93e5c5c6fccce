// Hierarchy.from_bytes (deserialize_hierarchy) on arbitrary bytes, then what a session does
// with what it accepts: extract a level and refit to the stored vertices. Each step gives a
// valid, finite result; an accepted hierarchy survives a second round trip.
#include <cstdint>
#include <string>

#include "fuzz_invariant.h"
#include "spheremesh/errors.h"
#include "spheremesh/hierarchy_file.h"
#include "spheremesh/hierarchy_refit.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace spheremesh;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::vector<int> prepared_vertex;
  CollapseHierarchy hierarchy;
  try {
    hierarchy = deserialize_hierarchy(bytes, prepared_vertex);
  } catch (const InputError&) {
    return 0;
  }
  std::vector<int> prepared_vertex_again;
  const CollapseHierarchy again =
      deserialize_hierarchy(serialize_hierarchy(hierarchy, prepared_vertex), prepared_vertex_again);
  FUZZ_REQUIRE(again.children == hierarchy.children && prepared_vertex_again == prepared_vertex);

  // Nothing below may throw on an accepted hierarchy: any level in [min_spheres, leaf_count]
  // exists (this one picked by the input's length), and the refit to the stored vertices only
  // refuses a wrong row count or a non-finite coordinate, which deserialize_hierarchy refused.
  const int range = hierarchy.leaf_count - hierarchy.min_spheres() + 1;
  const int sphere_count = hierarchy.min_spheres() + static_cast<int>(size % static_cast<size_t>(range));
  const SphereMeshLevel level = extract_level(hierarchy, sphere_count);
  FUZZ_REQUIRE(level.sphere_mesh.spheres.rows() == sphere_count);
  validate_sphere_mesh(level.sphere_mesh);
  refit_hierarchy(hierarchy, hierarchy.mesh.vertices);
  FUZZ_REQUIRE(hierarchy.node_spheres.allFinite());
  return 0;
}
