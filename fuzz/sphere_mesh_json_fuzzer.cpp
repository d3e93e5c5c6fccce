// The sphere-mesh JSON reader on arbitrary text: a valid sphere-mesh or InputError, and what it
// accepts writes back to the same sphere-mesh.
#include <cstdint>
#include <string>

#include "fuzz_invariant.h"
#include "spheremesh/errors.h"
#include "spheremesh/sphere_mesh_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace spheremesh;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SphereMesh sphere_mesh;
  try {
    sphere_mesh = sphere_mesh_from_json(text);
  } catch (const InputError&) {
    return 0;
  }
  validate_sphere_mesh(sphere_mesh);
  const SphereMesh written_back = sphere_mesh_from_json(sphere_mesh_to_json(sphere_mesh));
  FUZZ_REQUIRE(written_back.spheres == sphere_mesh.spheres);
  FUZZ_REQUIRE(written_back.edges == sphere_mesh.edges);
  FUZZ_REQUIRE(written_back.triangles == sphere_mesh.triangles);
  return 0;
}
