// One mesh reader (SPHEREMESH_FUZZ_READER, e.g. read_off) on arbitrary bytes: it returns a valid
// mesh, which mesh preparation then accepts or refuses, or throws InputError; never more memory
// or time than the bytes justify (libFuzzer's -rss_limit_mb and -timeout catch both).
#include <cstdint>
#include <string>

#include "fuzz_invariant.h"
#include "io/mesh_reading.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_preparation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace spheremesh;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  TriangleMesh mesh;
  try {
    mesh = io::SPHEREMESH_FUZZ_READER("fuzz-input", bytes);
  } catch (const InputError&) {
    return 0;
  }
  FUZZ_REQUIRE(mesh.triangles.rows() > 0);
  validate_mesh(mesh);  // finite coordinates, indices in range: an InputError here is a bug
  try {
    const PreparedMesh prepared = prepare_mesh(mesh);
    validate_mesh(prepared.mesh);
    FUZZ_REQUIRE(prepared.prepared_vertex.size() == static_cast<size_t>(mesh.vertices.rows()));
  } catch (const InputError&) {
    // nothing usable once degenerate triangles are dropped
  }
  return 0;
}
