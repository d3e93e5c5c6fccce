// The whole default `approximate` on large meshes, step by step, beside meshoptimizer's
// simplification of the same mesh in the same process (issue 19's goals):
//   read, preparation, hierarchy and the level's last fit at 100 spheres, in ms (best of the
//   runs); meshopt_simplify to 100 triangles; the ratios
//     fit / (preparation + hierarchy)                       goal <= 1
//     default / --refine 0, end to end (reading included)   goal <= 2
//     (preparation + hierarchy) / meshoptimizer             goal <= 4
//     default end to end / (read + meshoptimizer)           goal <= 3
//   and the peak heap per input triangle of the default run, reading included (goal <= 600 B).
// Meshes: refined_elephant and bunny00 of the cache, armadillo subdivided once (midpoint), and
// the Stanford dragon "res2" (Stanford 3D Scanning Repository), put into the cache by
// `tools/fetch_meshes.py --dragon dragon_vrip_res2.ply.gz`; missing meshes are listed.
// --busy-core runs a process that keeps one core busy beside the benchmark, as an artist's
// machine always has something else running. The engine runs with the CLI's OpenMP wait policy
// (passive unless OMP_WAIT_POLICY says otherwise: native/cli/passive_waiting.h).
//
//   pipeline_benchmark [MESH_DIR] [--repeat N] [--busy-core]   (MESH_DIR default ~/.cache/spheremesh/meshes)
#include <meshoptimizer.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "heap_accounting.h"
#include "midpoint_subdivision.h"
#include "passive_waiting.h"
#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/decimation.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"

namespace {

using Clock = std::chrono::steady_clock;

template <typename F>
double ms_of(F&& f) {
  const auto start = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr int kSpheres = 100;

struct Steps {
  double read = 1e300, preparation = 1e300, hierarchy = 1e300, fit = 1e300, meshopt = 1e300;
};

struct BenchmarkMesh {
  const char* label;
  const char* file;
  bool subdivide;
};

// A child process spinning on one core until killed (by its pid, at the end of main).
pid_t start_busy_process() {
  const pid_t pid = fork();
  if (pid == 0) {
    volatile unsigned long spin = 0;
    for (;;) ++spin;
  }
  return pid;
}

}  // namespace

int main(int argc, char** argv) {
  spheremesh::restart_with_passive_openmp_waiting(argv);
  std::string dir = std::string(std::getenv("HOME") ? std::getenv("HOME") : ".") + "/.cache/spheremesh/meshes";
  int repeat = 3;
  bool busy_core = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--busy-core") busy_core = true;
    else dir = arg;
  }
  const pid_t busy = busy_core ? start_busy_process() : -1;
  if (busy_core && busy < 0) {
    std::perror("pipeline_benchmark: fork");
    return 1;
  }
  const BenchmarkMesh meshes[] = {{"refined_elephant", "refined_elephant.off", false},
                                  {"bunny00", "bunny00.off", false},
                                  {"armadillo subdivided", "armadillo.off", true},
                                  {"dragon res2", "dragon_vrip_res2.ply", false}};
  std::printf("%d spheres, best of %d runs%s, OMP_WAIT_POLICY=%s; times in ms\n", kSpheres, repeat,
              busy_core ? ", one core kept busy by another process" : "",
              std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "unset");
  std::printf("%-21s %9s %7s %7s %9s %7s %8s %10s %11s %10s %9s %8s\n", "mesh", "triangles", "read", "prep",
              "hierarchy", "fit", "meshopt", "fit/hier", "dflt/ref0", "hier/mopt", "e2e/mopt", "B/tri");
  for (const BenchmarkMesh& entry : meshes) {
    const std::string path = dir + "/" + entry.file;
    if (!std::filesystem::exists(path)) {
      std::printf("%-21s missing %s (tools/fetch_meshes.py%s)\n", entry.label, path.c_str(),
                  entry.subdivide ? "" : " --dragon");
      continue;
    }
    // Armadillo is subdivided once on the first read; later runs read the same file again and
    // keep the subdivided mesh, so that "read" is the file's reading alone.
    const spheremesh::TriangleMesh finer = entry.subdivide ? midpoint_subdivision(spheremesh::read_mesh(path))
                                                           : spheremesh::TriangleMesh{};
    Steps best;
    size_t peak_bytes = 0;
    long long triangles = 0;
    for (int run = 0; run < repeat; ++run) {
      // Ours, then meshoptimizer: alternating, so that a change in the machine's speed meets both.
      const size_t base = heap_in_use.load();
      heap_peak = base;
      spheremesh::TriangleMesh mesh;
      best.read = std::min(best.read, ms_of([&] { mesh = spheremesh::read_mesh(path); }));
      if (entry.subdivide) mesh = finer;
      spheremesh::PreparedMesh prepared;
      best.preparation = std::min(best.preparation, ms_of([&] { prepared = spheremesh::prepare_mesh(mesh); }));
      // The hierarchy stays alive through the fit, as in `spheremesh approximate`.
      spheremesh::CollapseHierarchy hierarchy;
      spheremesh::SphereMeshLevel level;
      best.hierarchy = std::min(best.hierarchy, ms_of([&] {
        hierarchy = spheremesh::build_hierarchy(prepared.mesh, {});
        level = spheremesh::extract_level(hierarchy, kSpheres);
      }));
      best.fit = std::min(best.fit, ms_of([&] {
        spheremesh::refine_level_spheres(prepared.mesh, level.vertex_sphere, level.sphere_mesh);
      }));
      peak_bytes = heap_peak.load() - base;
      triangles = mesh.triangles.rows();

      std::vector<float> positions(mesh.vertices.size());
      for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i) positions[i] = static_cast<float>(mesh.vertices.data()[i]);
      std::vector<unsigned int> indices(mesh.triangles.data(), mesh.triangles.data() + mesh.triangles.size());
      std::vector<unsigned int> simplified(indices.size());
      best.meshopt = std::min(best.meshopt, ms_of([&] {
        meshopt_simplify(simplified.data(), indices.data(), indices.size(), positions.data(), mesh.vertices.rows(),
                         3 * sizeof(float), 3 * kSpheres, 1.0f, 0, nullptr);
      }));
    }
    const double decimation = best.preparation + best.hierarchy;
    std::printf("%-21s %9lld %7.0f %7.0f %9.0f %7.0f %8.1f %10.2f %11.2f %10.2f %9.2f %8.0f\n", entry.label, triangles,
                best.read, best.preparation, best.hierarchy, best.fit, best.meshopt, best.fit / decimation,
                (best.read + decimation + best.fit) / (best.read + decimation), decimation / best.meshopt,
                (best.read + decimation + best.fit) / (best.read + best.meshopt),
                static_cast<double>(peak_bytes) / std::max(1LL, triangles));
  }
  if (busy > 0) {
    kill(busy, SIGKILL);
    waitpid(busy, nullptr, 0);
  }
  return 0;
}
