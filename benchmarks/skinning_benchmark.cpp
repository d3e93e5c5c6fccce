// Prints, in one run, the rig's figures (issue 4) beside their goals:
//   - on a ~100k-vertex mesh at 50 spheres: the factorisation of (L + lambda M), all weights
//     of that level, and one level switch (another level's extraction and weights, no refactor);
//   - the refit of a 204k-vertex hierarchy (median of several runs).
// The meshes are real meshes of the cache made finer by midpoint subdivision (which keeps their
// shape exactly, so the sphere-meshes stay those of the original).
//
// With --compare-solvers it then times, on the same system and right-hand sides, the sparse
// Cholesky candidates of docs/skinning.md: Eigen's SimplicialLDLT, CHOLMOD's supernodal LLT with
// its own solve (on Debian's reference BLAS), and the library's solver.
//
//   skinning_benchmark [MESH_DIR] [--repeat N] [--compare-solvers]
//                                                  (MESH_DIR default ~/.cache/spheremesh/meshes)
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include <omp.h>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>

#include "midpoint_subdivision.h"
#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/decimation.h"
#include "spheremesh/hierarchy_refit.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/skinning_weights.h"

namespace {

using namespace spheremesh;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the whole process (all threads), in ms: with the wall time it tells a slow run
// from a run that waited for a core.
double process_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Timing {
  double wall_ms;
  double cpu_ms;
};

// Medians of `repeat` runs of f (the machine is shared: the median shrugs off a run that lost
// its core).
template <typename F>
Timing median_timing(int repeat, F&& f) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeat; ++i) {
    const double cpu_start = process_cpu_ms();
    const auto start = Clock::now();
    f();
    wall.push_back(ms_since(start));
    cpu.push_back(process_cpu_ms() - cpu_start);
  }
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return {median(wall), median(cpu)};
}

// One row of the figures table; goal_ms <= 0 for a figure without a goal.
void print_figure(const char* what, const Timing& timing, double goal_ms) {
  if (goal_ms > 0)
    std::printf("%-46s %9.1f %9.1f %8.0f %7s\n", what, timing.wall_ms, timing.cpu_ms, goal_ms,
                timing.wall_ms < goal_ms ? "ok" : "MISSED");
  else
    std::printf("%-46s %9.1f %9.1f %8s %7s\n", what, timing.wall_ms, timing.cpu_ms, "-", "");
}

// The system and right-hand sides SkinningSolver builds (skinning_weights.h):
// (L + lambda M) W = lambda M P, lambda = 1 / (spread * bbd)^2, P the regions' indicators.
struct SkinningSystem {
  Eigen::SparseMatrix<double> matrix;
  Eigen::MatrixXd right_sides;  // #V x #P
};

SkinningSystem skinning_system(const TriangleMesh& mesh, const SphereMeshLevel& level) {
  const double diffusion_length = kDefaultSpread * bounding_box_diagonal(mesh.vertices);
  const Eigen::VectorXd screened_mass = lumped_mass(mesh) / (diffusion_length * diffusion_length);
  SkinningSystem system;
  system.matrix = cotangent_laplacian(mesh);
  system.matrix += screened_mass.asDiagonal();  // inserts the diagonal entries L may lack
  const std::vector<int> closest = closest_control_primitives(mesh.vertices, level);
  system.right_sides.setZero(mesh.vertices.rows(), control_primitive_count(level.sphere_mesh));
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) system.right_sides(i, closest[i]) = screened_mass[i];
  return system;
}

// Factor once, solve every primitive's column: the two costs of each candidate solver.
template <typename Solver>
void compare_solver(const char* name, const SkinningSystem& system) {
  char label[80];
  Solver solver;
  const Timing factor = median_timing(1, [&] { solver.compute(system.matrix); });
  std::snprintf(label, sizeof label, "%s: factorisation", name);
  print_figure(label, factor, 0);
  Eigen::MatrixXd solution;
  const Timing solve = median_timing(1, [&] { solution = solver.solve(system.right_sides); });
  std::snprintf(label, sizeof label, "%s: %lld solves", name, static_cast<long long>(system.right_sides.cols()));
  print_figure(label, solve, 0);
}

// The cached mesh, prepared and subdivided until it has at least `min_vertices` vertices.
TriangleMesh subdivided_mesh(const std::string& path, Eigen::Index min_vertices) {
  TriangleMesh mesh = prepare_mesh(read_mesh(path)).mesh;
  while (mesh.vertices.rows() < min_vertices) mesh = midpoint_subdivision(mesh);
  return mesh;
}

// a and b as one mesh of two parts, b moved along x clear of a.
TriangleMesh side_by_side(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh both;
  both.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  both.vertices.topRows(a.vertices.rows()) = a.vertices;
  const double shift = a.vertices.col(0).maxCoeff() - b.vertices.col(0).minCoeff() +
                       0.5 * (a.vertices.colwise().maxCoeff() - a.vertices.colwise().minCoeff()).norm();
  both.vertices.bottomRows(b.vertices.rows()) = b.vertices.rowwise() + Eigen::RowVector3d(shift, 0.0, 0.0);
  both.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  both.triangles.topRows(a.triangles.rows()) = a.triangles;
  both.triangles.bottomRows(b.triangles.rows()) = b.triangles.array() + static_cast<int>(a.vertices.rows());
  return both;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = std::string(std::getenv("HOME") ? std::getenv("HOME") : ".") + "/.cache/spheremesh/meshes";
  int repeat = 5;
  bool compare_solvers = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--compare-solvers") compare_solvers = true;
    else dir = arg;
  }
  // fandisk (6475 vertices) subdivides to 103k; refined_elephant (44460) to 178k, and elk
  // (1645) to 26k beside it make the refit's 204k.
  const std::string skinning_mesh_path = dir + "/fandisk.off";
  const std::string refit_mesh_path = dir + "/refined_elephant.off";
  const std::string refit_second_path = dir + "/elk.off";
  for (const std::string& path : {skinning_mesh_path, refit_mesh_path, refit_second_path})
    if (!std::filesystem::exists(path)) {
      std::printf("%s missing (run tools/fetch_meshes.py)\n", path.c_str());
      return 1;
    }
  constexpr int kSpheres = 50;
  constexpr int kSwitchSpheres = 60;
  constexpr int kMaxInfluences = 4;

  if (std::FILE* load = std::fopen("/proc/loadavg", "r")) {
    double one_minute = 0;
    if (std::fscanf(load, "%lf", &one_minute) == 1)
      std::printf("load average %.1f on %u hardware threads (wall > cpu / threads: the run waited)\n",
                  one_minute, std::thread::hardware_concurrency());
    std::fclose(load);
  }

  // Skinning on ~100k vertices.
  const TriangleMesh mesh = subdivided_mesh(skinning_mesh_path, 100000);
  auto start = Clock::now();
  const CollapseHierarchy hierarchy = build_hierarchy(mesh, DecimationOptions{});
  const double hierarchy_ms = ms_since(start);
  const SphereMeshLevel level = extract_level(hierarchy, kSpheres);
  std::printf("skinning mesh: fandisk.off subdivided, %lld vertices, %lld triangles "
              "(hierarchy built in %.0f ms)\n",
              static_cast<long long>(mesh.vertices.rows()), static_cast<long long>(mesh.triangles.rows()),
              hierarchy_ms);
  std::printf("level: %d spheres, %lld wire edges, %lld triangles = %d control primitives, "
              "K = %d influences\n\n",
              kSpheres, static_cast<long long>(level.sphere_mesh.edges.rows()),
              static_cast<long long>(level.sphere_mesh.triangles.rows()),
              control_primitive_count(level.sphere_mesh), kMaxInfluences);

  std::printf("%-46s %9s %9s %8s %7s\n", "figure (median of runs)", "wall_ms", "cpu_ms", "goal_ms", "");
  print_figure("factorisation of L + lambda M",
               median_timing(std::max(1, repeat / 2), [&] { SkinningSolver solver(mesh); }), 0);
  const SkinningSolver solver(mesh);
  print_figure("all weights at 50 spheres", median_timing(repeat, [&] {
                 solver.weights(level, mesh.vertices, kMaxInfluences);
               }), 1000);
  print_figure("level switch to 60 spheres (no refactor)", median_timing(repeat, [&] {
                 const SphereMeshLevel other = extract_level(hierarchy, kSwitchSpheres);
                 solver.weights(other, mesh.vertices, kMaxInfluences);
               }), 300);

  if (compare_solvers) {
    std::printf("\nsolver comparison, same system, all %d primitives of the 50-sphere level (one run each)\n",
                control_primitive_count(level.sphere_mesh));
    const SkinningSystem system = skinning_system(mesh, level);
    compare_solver<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>("Eigen SimplicialLDLT (AMD)", system);
    compare_solver<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>>("CHOLMOD supernodal, own solve", system);
    print_figure("library: factorisation (METIS or AMD)", median_timing(1, [&] { SkinningSolver s(mesh); }), 0);
    print_figure("library: all weights (blocked solves, top 4)", median_timing(1, [&] {
                   solver.weights(level, mesh.vertices, kMaxInfluences);
                 }), 0);
    std::printf("\n");
  }

  // Refit of a ~200k-vertex hierarchy to its own (undeformed) mesh: the same work as after a
  // deformation, since the refit has no early exit. Its leaf ingredients are timed alone too.
  const TriangleMesh refit_mesh =
      side_by_side(subdivided_mesh(refit_mesh_path, 150000), subdivided_mesh(refit_second_path, 25000));
  CollapseHierarchy refit_hierarchy_copy = build_hierarchy(refit_mesh, DecimationOptions{});
  char label[80];
  std::snprintf(label, sizeof label, "refit, %lld-vertex hierarchy",
                static_cast<long long>(refit_mesh.vertices.rows()));
  print_figure(label, median_timing(2 * repeat + 1, [&] {
                 refit_hierarchy(refit_hierarchy_copy, refit_mesh.vertices);
               }), 0);
  // A session keeps its refitter: after the first call its workspace is in place.
  HierarchyRefitter refitter;
  std::snprintf(label, sizeof label, "refit in a session (HierarchyRefitter), %lld vertices",
                static_cast<long long>(refit_mesh.vertices.rows()));
  print_figure(label, median_timing(2 * repeat + 1, [&] {
                 refitter.refit(refit_hierarchy_copy, refit_mesh.vertices);
               }), 20);
  // The same on one thread: what the split into subtrees gains on this machine.
  omp_set_num_threads(1);
  print_figure("  the same on one thread", median_timing(2 * repeat + 1, [&] {
                 refitter.refit(refit_hierarchy_copy, refit_mesh.vertices);
               }), 0);
  omp_set_num_threads(omp_get_num_procs());
  return 0;
}
