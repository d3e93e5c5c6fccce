// The engine on small random triangle soups decoded from the bytes: prepare, build the whole
// hierarchy, extract a level, then (as the input asks) refine it a little and compute skinning
// weights. InputError is an accepted outcome of preparation and of the build (nothing usable,
// no area); everything after a successful build must succeed with finite, valid outputs.
//
// Layout: [flags] [vertex count] [level] [scale] [offset] then 3 bytes per vertex (lattice
// coordinates, so that coincident points, flat parts and slivers are common), then 3 bytes per
// triangle (corner indices modulo the vertex count) up to the end.
#include <cmath>
#include <cstdint>

#include "fuzz_invariant.h"
#include "spheremesh/decimation.h"
#include "spheremesh/errors.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/skinning_weights.h"

namespace {

using namespace spheremesh;

constexpr size_t kHeaderSize = 5;
constexpr int kMaxVertices = 24;
constexpr int kMaxTriangles = 48;

struct FuzzCase {
  TriangleMesh soup;
  DecimationOptions options;
  uint8_t level_choice = 0;
  bool refine = false;
  bool judge = false;
  bool skin = false;
};

bool decode(const uint8_t* data, size_t size, FuzzCase& out) {
  if (size < kHeaderSize) return false;
  const uint8_t flags = data[0];
  const int vertex_count = 3 + data[1] % (kMaxVertices - 2);
  out.level_choice = data[2];
  // Sizes from 2^-20 to 2^20 and offsets up to 1e6: the engine must not depend on either.
  const double scale = std::ldexp(1.0, data[3] % 41 - 20);
  const double offset = (data[4] % 8) * std::pow(10.0, data[4] / 8 % 7);
  const uint8_t* coordinates = data + kHeaderSize;
  if (size < kHeaderSize + 3 * static_cast<size_t>(vertex_count)) return false;
  out.soup.vertices.resize(vertex_count, 3);
  for (int i = 0; i < vertex_count; ++i)
    for (int k = 0; k < 3; ++k) out.soup.vertices(i, k) = offset + scale * (coordinates[3 * i + k] % 8);
  const uint8_t* corners = coordinates + 3 * vertex_count;
  const size_t triangle_count =
      std::min<size_t>(kMaxTriangles, (size - kHeaderSize - 3 * vertex_count) / 3);
  if (triangle_count == 0) return false;
  out.soup.triangles.resize(static_cast<Eigen::Index>(triangle_count), 3);
  for (size_t t = 0; t < triangle_count; ++t)
    for (int k = 0; k < 3; ++k) out.soup.triangles(t, k) = corners[3 * t + k] % vertex_count;
  out.options.prevent_flips = flags & 1;
  out.options.sigma = (flags & 2) ? 1.0 : 0.0;
  out.options.enrichment = (flags & 4) ? 0.3 : 0.0;
  out.options.point_pull = (flags & 8) ? 0.0 : DecimationOptions().point_pull;
  out.refine = flags & 16;
  out.skin = flags & 32;
  out.judge = flags & 64;
  return true;
}

void check_level(const SphereMeshLevel& level, int sphere_count, int vertex_count) {
  FUZZ_REQUIRE(level.sphere_mesh.spheres.rows() == sphere_count);
  validate_sphere_mesh(level.sphere_mesh);
  FUZZ_REQUIRE(level.vertex_sphere.size() == static_cast<size_t>(vertex_count));
  for (const int s : level.vertex_sphere) FUZZ_REQUIRE(s >= 0 && s < sphere_count);
}

void check_weights(const SkinningWeights& skinning, int vertex_count, int primitive_count) {
  FUZZ_REQUIRE(skinning.weights.rows() == vertex_count && skinning.primitives.rows() == vertex_count);
  FUZZ_REQUIRE(skinning.weights.allFinite());
  for (Eigen::Index v = 0; v < vertex_count; ++v) {
    double sum = 0.0;
    for (Eigen::Index k = 0; k < skinning.weights.cols(); ++k) {
      const int primitive = skinning.primitives(v, k);
      const double weight = skinning.weights(v, k);
      FUZZ_REQUIRE(weight >= 0.0);
      FUZZ_REQUIRE(primitive == -1 ? weight == 0.0 : primitive >= 0 && primitive < primitive_count);
      sum += weight;
    }
    FUZZ_REQUIRE(std::abs(sum - 1.0) < 1e-9);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzCase input;
  if (!decode(data, size, input)) return 0;
  CollapseHierarchy hierarchy;
  try {
    const PreparedMesh prepared = prepare_mesh(input.soup);
    hierarchy = build_hierarchy(prepared.mesh, input.options);
  } catch (const InputError&) {
    return 0;
  }
  FUZZ_REQUIRE(hierarchy.node_spheres.allFinite());
  const int vertex_count = hierarchy.leaf_count;
  const int range = vertex_count - hierarchy.min_spheres() + 1;
  const int sphere_count = hierarchy.min_spheres() + input.level_choice % range;
  SphereMeshLevel level = extract_level(hierarchy, sphere_count);
  check_level(level, sphere_count, vertex_count);
  if (input.refine) {
    // One step, no peak rounds: the fit's every stage at a cost a fuzzer can repeat. The
    // judgement's two boundary meshes cost a hundred times more under the sanitizers, so only
    // the inputs that ask for it pay for it, and on a coarser grid than the measure's (at 128
    // cells one input took over 30 s).
    LevelRefinementOptions refinement;
    refinement.iterations = 1;
    refinement.peak_weight = 0.0;
    refinement.no_worse_than_decimation = input.judge;
    refinement.surface_resolution = 32;
    const double objective = refine_level_spheres(hierarchy.mesh, level.vertex_sphere, level.sphere_mesh, refinement);
    FUZZ_REQUIRE(std::isfinite(objective));
    check_level(level, sphere_count, vertex_count);
  }
  if (input.skin) {
    check_weights(skinning_weights(hierarchy.mesh, level), vertex_count, control_primitive_count(level.sphere_mesh));
  }
  return 0;
}
