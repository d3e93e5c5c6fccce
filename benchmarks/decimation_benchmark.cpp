// Prints, per mesh: triangles, initialisation ms, whole-hierarchy ms (best of the runs, and the
// first run alone), peak heap memory, and,
// in the same process on the same mesh, meshoptimizer's meshopt_simplify to 100 triangles
// with the ratio between the two (issue 2's speed goal: ratio <= 4 on refined_elephant.off).
//
//   decimation_benchmark [MESH_DIR] [--repeat N]     (MESH_DIR default ~/.cache/spheremesh/meshes)
#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "spheremesh/decimation.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/vertex_quadrics.h"

#include "heap_accounting.h"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

template <typename F>
double ms_of(F&& f) {
  const auto start = Clock::now();
  f();
  return ms_since(start);
}

template <typename F>
double best_of(int repeat, F&& f) {
  double best = 1e300;
  for (int i = 0; i < repeat; ++i) best = std::min(best, ms_of(f));
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  // Freed memory stays in the process, so that every run after the first reuses its pages
  // whatever the allocation pattern (glibc otherwise returns the heap's top to the system when
  // enough of it is free at once, and which runs then fault their pages in again depends on
  // fragmentation). Best-of-N figures are then the work itself, for both libraries; the
  // first run, with its first-touch faults, is printed too.
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  std::string dir = std::string(std::getenv("HOME") ? std::getenv("HOME") : ".") + "/.cache/spheremesh/meshes";
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else dir = arg;
  }
  const char* names[] = {"refined_elephant.off", "bunny00.off", "camel.off", "fandisk.off",
                         "cow.off", "elephant.off", "elk.off", "hand.off"};
  std::printf("%-22s %9s %9s %12s %9s %11s %10s %12s %8s\n", "mesh", "triangles", "init_ms",
              "hierarchy_ms", "first_ms", "peak_MiB", "B/triangle", "meshopt_ms", "ratio");
  for (const char* name : names) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) {
      std::printf("%-22s missing (run tools/fetch_meshes.py)\n", name);
      continue;
    }
    const spheremesh::PreparedMesh prepared = spheremesh::prepare_mesh(spheremesh::read_mesh(path));
    const spheremesh::TriangleMesh& mesh = prepared.mesh;
    const spheremesh::DecimationOptions options;

    const double init_ms = best_of(repeat, [&] {
      const spheremesh::MeshAdjacency adjacency = spheremesh::mesh_adjacency(mesh);
      const Eigen::VectorXd importance = spheremesh::importance_kernel(mesh, adjacency, options.sigma);
      const auto quadrics = spheremesh::vertex_quadrics(mesh, adjacency, importance, options.point_pull);
      const auto widths = spheremesh::vertex_widths(mesh, adjacency);
    });
    std::vector<float> positions(mesh.vertices.size());
    for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i) positions[i] = static_cast<float>(mesh.vertices.data()[i]);
    std::vector<unsigned int> indices(mesh.triangles.data(), mesh.triangles.data() + mesh.triangles.size());
    std::vector<unsigned int> simplified(indices.size());
    // The two alternate, run by run, so that a change in this VM's speed meets both alike.
    size_t peak_bytes = 0;
    double hierarchy_ms = 1e300, meshopt_ms = 1e300, first_ms = 0.0;
    for (int run = 0; run < repeat; ++run) {
      const double run_ms = ms_of([&] {
        const size_t base = heap_in_use.load();
        heap_peak = base;
        const spheremesh::CollapseHierarchy h = spheremesh::build_hierarchy(mesh, options);
        peak_bytes = heap_peak.load() - base;
      });
      if (run == 0) first_ms = run_ms;
      hierarchy_ms = std::min(hierarchy_ms, run_ms);
      meshopt_ms = std::min(meshopt_ms, ms_of([&] {
        meshopt_simplify(simplified.data(), indices.data(), indices.size(), positions.data(),
                         mesh.vertices.rows(), 3 * sizeof(float), 300, 1.0f, 0, nullptr);
      }));
    }
    const double triangles = static_cast<double>(mesh.triangles.rows());
    std::printf("%-22s %9lld %9.1f %12.1f %9.1f %11.1f %10.0f %12.1f %8.2f\n", name,
                static_cast<long long>(mesh.triangles.rows()), init_ms, hierarchy_ms, first_ms,
                peak_bytes / 1048576.0, peak_bytes / triangles, meshopt_ms, hierarchy_ms / meshopt_ms);
  }
  return 0;
}
