// Writes the valid seeds of corpus/hierarchy_bytes/: the hierarchies of a tetrahedron, an
// octahedron and a tetrahedron with an unreferenced vertex (a -1 in the vertex map), as
// Hierarchy.to_bytes stores them. Usage: write_hierarchy_seeds DIRECTORY
#include <fstream>
#include <iostream>
#include <string>

#include "spheremesh/approximation.h"
#include "spheremesh/hierarchy_file.h"

using namespace spheremesh;

namespace {

void write_seed(const std::string& path, const TriangleMesh& mesh) {
  const Approximation result = approximate(mesh, 1, DecimationOptions());
  std::ofstream(path, std::ios::binary) << serialize_hierarchy(result.hierarchy, result.prepared.prepared_vertex);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_hierarchy_seeds DIRECTORY\n";
    return 2;
  }
  const std::string directory = argv[1];
  TriangleMesh tetrahedron;
  tetrahedron.vertices.resize(4, 3);
  tetrahedron.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tetrahedron.triangles.resize(4, 3);
  tetrahedron.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  write_seed(directory + "/tetrahedron.bin", tetrahedron);

  TriangleMesh octahedron;
  octahedron.vertices.resize(6, 3);
  octahedron.vertices << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  octahedron.triangles.resize(8, 3);
  octahedron.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  write_seed(directory + "/octahedron.bin", octahedron);

  TriangleMesh with_unreferenced = tetrahedron;
  with_unreferenced.vertices.conservativeResize(5, 3);
  with_unreferenced.vertices.row(4) << 5, 5, 5;
  write_seed(directory + "/unreferenced_vertex.bin", with_unreferenced);
  return 0;
}
