// Pinned outputs: the whole hierarchy (every node's sphere, children and cost), a level's last
// fit and a refit, on the bundled elephant and two generated shapes, compared bit for bit with
// tests/native/golden/outputs.txt. CTest runs this for every kernel build the processor has and
// for 1 and 2 threads (tests/CMakeLists.txt): all of them must give the same bits.
//
// A change that moves an output fails here. If the move is intended, rewrite the file with
//   SPHEREMESH_UPDATE_GOLDEN=1 build/tests/spheremesh_unit_tests --gtest_filter='GoldenOutputs.*'
// and say in the commit why the values moved (the file's summaries show by how much).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "mesh_fixtures.h"
#include "simd/cpu_features.h"
#include "spheremesh/approximation.h"
#include "spheremesh/hierarchy_refit.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/mesh_io.h"

namespace {

using namespace spheremesh;

const std::string kGoldenFile = std::string(SPHEREMESH_SOURCE_DIR) + "/tests/native/golden/outputs.txt";

/// FNV-1a over the exact bytes of what it is given, with a readable sum beside it so that a
/// mismatch shows how far the values moved.
class Digest {
 public:
  void add(double value) {
    bytes(&value, sizeof value);
    sum_ += value;
  }
  void add(int value) {
    bytes(&value, sizeof value);
    sum_ += value;
  }
  std::string line(const std::string& name) const {
    char text[160];
    std::snprintf(text, sizeof text, "%s %016llx sum %.12g", name.c_str(),
                  static_cast<unsigned long long>(hash_), sum_);
    return text;
  }

 private:
  void bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  std::uint64_t hash_ = 14695981039346656037ull;
  double sum_ = 0.0;
};

void add_spheres(Digest& digest, const Spheres& spheres) {
  for (Eigen::Index i = 0; i < spheres.rows(); ++i)
    for (int c = 0; c < 4; ++c) digest.add(spheres(i, c));
}

void add_complex(Digest& digest, const SphereMesh& sphere_mesh) {
  for (Eigen::Index e = 0; e < sphere_mesh.edges.rows(); ++e)
    for (int c = 0; c < 2; ++c) digest.add(sphere_mesh.edges(e, c));
  for (Eigen::Index t = 0; t < sphere_mesh.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) digest.add(sphere_mesh.triangles(t, c));
}

/// A smooth bend about the z axis, growing along x: a deformation every node feels.
Vertices bent(const Vertices& vertices) {
  Vertices out = vertices;
  const double extent = vertices.col(0).maxCoeff() - vertices.col(0).minCoeff();
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    const double angle = 0.6 * (vertices(i, 0) - vertices.col(0).minCoeff()) / extent;
    out(i, 0) = std::cos(angle) * vertices(i, 0) - std::sin(angle) * vertices(i, 1);
    out(i, 1) = std::sin(angle) * vertices(i, 0) + std::cos(angle) * vertices(i, 1);
  }
  return out;
}

/// The pinned lines of one input: hierarchy, a level's last fit, a refit and a level after it.
std::vector<std::string> golden_lines(const std::string& name, const TriangleMesh& input, int spheres) {
  const Approximation approximation = approximate(input, spheres, DecimationOptions{});
  const CollapseHierarchy& hierarchy = approximation.hierarchy;
  Digest topology, costs, nodes;
  for (const auto& pair : hierarchy.children) topology.add(pair[0]), topology.add(pair[1]);
  for (double cost : hierarchy.collapse_cost) costs.add(cost);
  add_spheres(nodes, hierarchy.node_spheres);

  SphereMesh fitted = approximation.level.sphere_mesh;
  refine_level_spheres(approximation.prepared.mesh, approximation.level.vertex_sphere, fitted);
  Digest last_fit;
  add_spheres(last_fit, fitted.spheres);
  add_complex(last_fit, fitted);

  CollapseHierarchy refitted = hierarchy;
  refit_hierarchy(refitted, bent(hierarchy.mesh.vertices));
  Digest refit_nodes, refit_level;
  add_spheres(refit_nodes, refitted.node_spheres);
  const SphereMeshLevel level = extract_level(refitted, spheres);
  add_spheres(refit_level, level.sphere_mesh.spheres);
  add_complex(refit_level, level.sphere_mesh);
  for (int s : level.vertex_sphere) refit_level.add(s);

  return {topology.line(name + " children"), costs.line(name + " collapse_cost"),
          nodes.line(name + " node_spheres"), last_fit.line(name + " last_fit_" + std::to_string(spheres)),
          refit_nodes.line(name + " refit_node_spheres"),
          refit_level.line(name + " refit_level_" + std::to_string(spheres))};
}

std::vector<std::string> all_golden_lines() {
  std::vector<std::string> lines;
  for (const auto& [name, mesh, spheres] :
       {std::make_tuple(std::string("elephant"), read_mesh(std::string(SPHEREMESH_SOURCE_DIR) + "/data/elephant.off"), 45),
        std::make_tuple(std::string("capsule"), fixtures::capsule(3.0, 0.5, 24, 12, 6), 8),
        std::make_tuple(std::string("box"), fixtures::box(1.0, 2.0, 0.5, 6), 10)}) {
    const std::vector<std::string> more = golden_lines(name, mesh, spheres);
    lines.insert(lines.end(), more.begin(), more.end());
  }
  return lines;
}

TEST(GoldenOutputs, MatchThePinnedFile) {
  const char* wanted = std::getenv("SPHEREMESH_KERNELS");
  if (wanted != nullptr && std::strcmp(wanted, kernel_build_name()) != 0)
    GTEST_SKIP() << "this processor cannot run the " << wanted << " kernels";
  const std::vector<std::string> lines = all_golden_lines();
  if (std::getenv("SPHEREMESH_UPDATE_GOLDEN") != nullptr) {
    const std::string staged = kGoldenFile + ".tmp";
    {
      std::ofstream out(staged);
      for (const std::string& line : lines) out << line << '\n';
      out.flush();
      ASSERT_TRUE(out.good()) << "could not write " << staged;
    }
    ASSERT_EQ(std::rename(staged.c_str(), kGoldenFile.c_str()), 0) << "could not replace " << kGoldenFile;
    GTEST_SKIP() << "rewrote " << kGoldenFile;
  }
  std::ifstream in(kGoldenFile);
  ASSERT_TRUE(in.good()) << "cannot read " << kGoldenFile;
  std::vector<std::string> pinned;
  for (std::string line; std::getline(in, line);) pinned.push_back(line);
  ASSERT_EQ(pinned.size(), lines.size()) << kGoldenFile << " has " << pinned.size() << " lines, not " << lines.size();
  for (size_t i = 0; i < lines.size(); ++i)
    EXPECT_EQ(lines[i], pinned[i]) << "kernels " << kernel_build_name() << ": line " << i + 1 << " moved";
}

}  // namespace
