// spheremesh: the command-line face of the engine (docs/interfaces.md). Dispatches to subcommands.
#include <cstring>
#include <iostream>

#include "commands.h"
#include "passive_waiting.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

const Command kCommands[] = {
    {"approximate", run_approximate, "INPUT --spheres N [--sigma S] [--enrich EPS] [-o OUT.json] [--stats]"},
    {"evaluate", run_evaluate, "INPUT APPROX [--json] [--samples N] [--resolution R]"},
    {"qem", run_qem, "INPUT --vertices N -o OUT.(obj|off|ply)"},
};

void print_usage(std::ostream& out) {
  out << "usage: spheremesh COMMAND ...\n";
  for (const Command& c : kCommands) out << "  spheremesh " << c.name << ' ' << c.summary << '\n';
  out << "Run 'spheremesh COMMAND --help' for details.\n";
}

}  // namespace

int main(int argc, char** argv) {
  spheremesh::restart_with_passive_openmp_waiting(argv);
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  for (const Command& c : kCommands) {
    if (!std::strcmp(argv[1], c.name)) return c.run(argc - 2, argv + 2);
  }
  std::cerr << "spheremesh: unknown command '" << argv[1] << "'\n";
  print_usage(std::cerr);
  return 2;
}
