// spheremesh qem INPUT --vertices N -o OUT.(obj|off|ply)
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/qem_simplification.h"

namespace {

const char kUsage[] =
    "spheremesh qem INPUT --vertices N -o OUT.(obj|off|ply)\n"
    "  The paper's QEM baseline: INPUT (repaired as for approximate: welded, oriented) simplified\n"
    "  to N vertices by OpenMesh's decimater, quadric error priority with the normal-flip veto.\n"
    "  An open mesh whose holes stall the collapses above N is decimated again from the start\n"
    "  with its holes closed by triangles (said on stderr). Stops above N when no legal collapse\n"
    "  is left (the count is printed on stderr).";

}  // namespace

int run_qem(int argc, char** argv) {
  return run_reporting_errors(kUsage, [&] {
    const CommandLine args(argc, argv, {"--vertices", "-o"}, {"--help"});
    if (args.has("--help")) {
      std::cout << kUsage << '\n';
      return 0;
    }
    args.require_positional(1, "one INPUT mesh");
    if (!args.has("--vertices")) throw UsageError("--vertices N is required");
    if (!args.has("-o")) throw UsageError("-o OUT.(obj|off|ply) is required");
    const std::string input_path = args.positional()[0], output_path = args.text("-o", "");
    spheremesh::QemSimplification simplified;
    try {
      simplified = spheremesh::simplify_qem(spheremesh::prepare_mesh(spheremesh::read_mesh(input_path)).mesh,
                                            args.integer("--vertices", 0));
    } catch (const spheremesh::InputError& error) {
      throw spheremesh::InputError(input_path + ": " + error.what());
    }
    spheremesh::write_mesh(output_path, simplified.mesh);
    if (simplified.open_stop > 0) {
      std::cerr << "spheremesh: " << input_path << ": with its holes open QEM stopped at "
                << simplified.open_stop << " vertices; closed " << simplified.closed_holes
                << " holes with " << simplified.fill_triangles
                << " triangles and decimated again\n";
    }
    if (simplified.unclosed_holes > 0) {
      std::cerr << "spheremesh: " << input_path << ": " << simplified.unclosed_holes
                << " holes could not be closed for QEM (non-manifold or inconsistently oriented "
                   "edges, or no diagonal left)\n";
    }
    if (simplified.mesh.vertices.rows() != args.integer("--vertices", 0)) {
      std::cerr << "spheremesh: " << input_path << ": QEM stopped at "
                << simplified.mesh.vertices.rows() << " vertices\n";
    }
    return 0;
  });
}
