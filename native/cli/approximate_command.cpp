// spheremesh approximate INPUT --spheres N [--sigma S] [--enrich EPS] [--refine N] [--peak-weight W] [-o OUT.json] [--stats]
#include <chrono>
#include <iostream>
#include <tuple>

#include "command_line.h"
#include "commands.h"
#include "spheremesh/approximation.h"
#include "spheremesh/errors.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/option_limits.h"
#include "spheremesh/sphere_mesh_json.h"

namespace {

const char kUsage[] =
    "spheremesh approximate INPUT --spheres N [--sigma S] [--enrich EPS] [--point-pull W] [--refine N]\n"
    "                       [--peak-weight W] [-o OUT.json] [--stats]\n"
    "  Approximates the mesh INPUT (OFF, OBJ, PLY, STL) by a sphere-mesh of N spheres and writes\n"
    "  it as JSON (to stdout without -o, or with -o -).\n"
    "  --sigma S     importance of curvature in [0, 1000], default 1 (0: plain area weights)\n"
    "  --enrich EPS  neighbourhood enrichment distance as a fraction of the bounding-box\n"
    "                diagonal, default 0 (off); e.g. 0.02 lets thin shells become sheets; at most\n"
    "                0.5, and refused when it links more than 64 other vertices per vertex\n"
    "  --point-pull W  weight of the centre's pull toward its region (regularises tube fits),\n"
    "                relative to the plane terms, in [0, 1000]; default 1e-2, 0 = the paper's plain metric\n"
    "  --refine N    after extraction, N damped Gauss-Newton steps moving the spheres (centres\n"
    "                and radii, each within its bound) to reduce the squared distances between the\n"
    "                input and the union, both ways, then two rounds of N on the peak term below\n"
    "                (docs/design.md); default 8, at most 100, 0 = the decimation's spheres; the complex\n"
    "                and the hierarchy are unchanged\n"
    "  --peak-weight W  in each round, distances beyond 0.7 times the largest (input points, and\n"
    "                the union's boundary seen from outside) pay W times more on their excess,\n"
    "                which lowers the Hausdorff distance; the round whose spheres measured the\n"
    "                smallest maximum is kept; default 1000, at most 1e6, 0 = no rounds (several times faster)\n"
    "  --stats       print counts, mesh repairs and timings on stderr";

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int run_approximate(int argc, char** argv) {
  return run_reporting_errors(kUsage, [&] {
    const CommandLine args(argc, argv, {"--spheres", "--sigma", "--enrich", "--point-pull", "--refine", "--peak-weight", "-o"}, {"--stats", "--help"});
    if (args.has("--help")) {
      std::cout << kUsage << '\n';
      return 0;
    }
    args.require_positional(1, "one INPUT mesh");
    if (!args.has("--spheres")) throw UsageError("--spheres N is required");
    const std::string input_path = args.positional()[0];
    spheremesh::DecimationOptions options;
    options.sigma = args.number("--sigma", 1.0);
    options.enrichment = args.number("--enrich", 0.0);
    options.point_pull = args.number("--point-pull", options.point_pull);
    const int spheres = args.integer("--spheres", 0);
    spheremesh::LevelRefinementOptions refinement;
    refinement.iterations = args.integer("--refine", refinement.iterations);
    refinement.peak_weight = args.number("--peak-weight", refinement.peak_weight);
    // Checked before reading, so that a bad option is not reported against the file (the
    // engine checks them again, and the enrichment's pair budget once it sees the mesh).
    for (const auto& [flag, range, value] :
         {std::tuple{"--sigma", spheremesh::kSigmaRange, options.sigma},
          {"--enrich", spheremesh::kEnrichmentRange, options.enrichment},
          {"--point-pull", spheremesh::kPointPullRange, options.point_pull},
          {"--refine", spheremesh::kRefineIterationsRange, double(refinement.iterations)},
          {"--peak-weight", spheremesh::kPeakWeightRange, refinement.peak_weight}})
      spheremesh::check_option({flag, range.low, range.high}, value);

    const auto start = std::chrono::steady_clock::now();
    const spheremesh::TriangleMesh mesh = spheremesh::read_mesh(input_path);
    const double read_ms = milliseconds_since(start);
    spheremesh::Approximation result;
    try {
      result = spheremesh::approximate(mesh, spheres, options);
    } catch (const spheremesh::InputError& error) {
      throw spheremesh::InputError(input_path + ": " + error.what());
    }
    const auto refine_start = std::chrono::steady_clock::now();
    if (refinement.iterations > 0)
      spheremesh::refine_level_spheres(result.prepared.mesh, result.level.vertex_sphere, result.level.sphere_mesh,
                                       refinement);
    const double refine_ms = milliseconds_since(refine_start);
    const double total_ms = milliseconds_since(start);
    const auto& sm = result.level.sphere_mesh;

    const nlohmann::json parameters = {{"spheres", spheres}, {"sigma", options.sigma},
                                       {"enrich", options.enrichment}, {"refine", refinement.iterations},
                                       {"peak_weight", refinement.peak_weight}};
    write_text_output(args.text("-o", "-"), spheremesh::sphere_mesh_to_json(sm, {{"parameters", parameters}}));
    if (args.has("--stats")) {
      std::cerr << input_path << ": " << mesh.vertices.rows() << " vertices, "
                << mesh.triangles.rows() << " triangles\n"
                << result.prepared.report.summary() << "sphere-mesh: " << sm.spheres.rows()
                << " spheres, " << sm.edges.rows() << " wire edges, " << sm.triangles.rows()
                << " triangles\nhierarchy: " << result.hierarchy.collapse_count()
                << " collapses, levels " << result.hierarchy.min_spheres() << ".."
                << result.hierarchy.leaf_count << " spheres\ntime: read " << read_ms
                << " ms, refine " << refine_ms << " ms, total " << total_ms << " ms\n";
    }
    return 0;
  });
}
