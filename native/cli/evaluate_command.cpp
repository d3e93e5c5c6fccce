// spheremesh evaluate INPUT APPROX [--json] [--samples N] [--resolution R]
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "commands.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/option_limits.h"
#include "spheremesh/sphere_mesh_json.h"

namespace {

// `value` to 9 significant digits: the figures are estimates from samples, and a reader should
// not see more digits than they hold.
double significant_digits(double value) {
  std::ostringstream text;
  text << std::setprecision(9) << value;
  std::istringstream(text.str()) >> value;
  return value;
}

const char kUsage[] =
    "spheremesh evaluate INPUT APPROX [--json] [--samples N] [--resolution R]\n"
    "  Distances between the mesh INPUT and its approximation APPROX, in percent of INPUT's\n"
    "  bounding-box diagonal: the Hausdorff distance H, the mean distance M12 from INPUT to\n"
    "  APPROX and M21 from APPROX to INPUT (the paper's Table 1).\n"
    "  APPROX is a sphere-mesh (.json), whose surface is the outer boundary of the union of its\n"
    "  spheres, round cones and slabs (enclosed voids, e.g. inside a hollow shell of slabs, are\n"
    "  filled; their share is printed apart), or a triangle mesh (OBJ, OFF, PLY, STL).\n"
    "  Sampling: each surface gets N points spread uniformly by area (deterministic: systematic\n"
    "  sampling of the cumulative area, R2 sequence inside triangles); means are over these.\n"
    "  Maxima are over them and the vertices of INPUT (and of a triangle-mesh APPROX), then\n"
    "  refined: the triangles around the worst points are split until the maximum is found to\n"
    "  1e-6 of the diagonal (or 32768 evaluations), whatever N. Point-to-triangle distances\n"
    "  are exact (AABB tree). A sphere-mesh is sampled through its boundary mesh, built by\n"
    "  marching tetrahedra on a grid of R cells along its longest side with every sample moved\n"
    "  onto the exact surface; input points outside the union get their exact distance to it.\n"
    "  --samples N     area samples per surface, default 200000, at most 10000000 (about 1 GB)\n"
    "  --resolution R  boundary grid cells along the sphere-mesh's longest side, default 128,\n"
    "                  in [2, 512] (memory grows as R^3: about 1 GB at 512)\n"
    "  --json          print {\"hausdorff\": H, \"m12\": M12, \"m21\": M21} on stdout";

bool is_sphere_mesh_file(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

}  // namespace

int run_evaluate(int argc, char** argv) {
  return run_reporting_errors(kUsage, [&] {
    const CommandLine args(argc, argv, {"--samples", "--resolution"}, {"--json", "--help"});
    if (args.has("--help")) {
      std::cout << kUsage << '\n';
      return 0;
    }
    args.require_positional(2, "INPUT and APPROX");
    const std::string input_path = args.positional()[0], approximation_path = args.positional()[1];
    spheremesh::ErrorSampling sampling;
    sampling.samples = args.integer("--samples", sampling.samples);
    sampling.boundary_resolution = args.integer("--resolution", sampling.boundary_resolution);
    spheremesh::check_option({"--samples", spheremesh::kSamplesRange.low, spheremesh::kSamplesRange.high},
                             sampling.samples);
    spheremesh::check_option({"--resolution", spheremesh::kBoundaryResolutionRange.low,
                              spheremesh::kBoundaryResolutionRange.high},
                             sampling.boundary_resolution);

    spheremesh::TriangleMesh input;
    try {
      input = spheremesh::prepare_mesh(spheremesh::read_mesh(input_path)).mesh;
    } catch (const spheremesh::InputError& error) {
      throw spheremesh::InputError(input_path + ": " + error.what());
    }
    spheremesh::ApproximationError error;
    try {
      if (is_sphere_mesh_file(approximation_path)) {
        error = spheremesh::measure_error(input, spheremesh::read_sphere_mesh(approximation_path), sampling);
      } else {
        error = spheremesh::measure_error(input, spheremesh::read_mesh(approximation_path), sampling);
      }
    } catch (const spheremesh::InputError& problem) {
      throw spheremesh::InputError(approximation_path + ": " + problem.what());
    }
    const double percent = 100.0 / error.bounding_box_diagonal;
    const double hausdorff = error.hausdorff * percent, m12 = error.mean_input_to_approximation * percent,
                 m21 = error.mean_approximation_to_input * percent;
    if (args.has("--json")) {
      const nlohmann::json figures = {{"hausdorff", significant_digits(hausdorff)},
                                      {"m12", significant_digits(m12)},
                                      {"m21", significant_digits(m21)}};
      std::cout << figures.dump() << "\n";
    } else {
      std::cout << std::fixed << std::setprecision(4) << "hausdorff " << hausdorff << " %  (input->approx max "
                << error.max_input_to_approximation * percent << " %, approx->input max "
                << error.max_approximation_to_input * percent << " %)\n"
                << "m12       " << m12 << " %  (mean input->approx)\n"
                << "m21       " << m21 << " %  (mean approx->input)\n";
      if (error.enclosed_void_area_fraction > 0.0) {
        std::cout << "voids     " << 100.0 * error.enclosed_void_area_fraction
                  << " % of the union's boundary area encloses voids (filled, not measured above), up to "
                  << error.max_enclosed_void_to_input * percent << " % from the input\n";
      }
      std::cout << "(percent of the input's bounding-box diagonal " << std::defaultfloat
                << error.bounding_box_diagonal << ")\n";
    }
    return 0;
  });
}
