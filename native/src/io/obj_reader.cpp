// Wavefront OBJ: "v x y z" vertices and "f" polygons whose corners are "i", "i/t", "i//n" or
// "i/t/n", 1-based or negative (counted back from the last vertex so far). Texture coordinates,
// normals, groups, materials and lines are not part of the surface and are passed over.
#include <string>

#include "io/mesh_reading.h"

namespace spheremesh::io {

TriangleMesh read_obj(const std::string& path, const std::string& bytes) {
  TextLines lines(path, bytes, '#');
  MeshBuilder mesh;
  std::vector<long long> corners;
  while (lines.next()) {
    const auto& tokens = lines.tokens();
    if (tokens[0] == "v") {
      // A fourth number is a weight or the start of a colour: not part of the position.
      if (tokens.size() < 4) lines.fail("expected 'v x y z'");
      mesh.add_vertex(lines.coordinate(tokens[1]), lines.coordinate(tokens[2]), lines.coordinate(tokens[3]));
    } else if (tokens[0] == "f") {
      corners.clear();
      for (size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view vertex = tokens[k].substr(0, tokens[k].find('/'));
        const long long index = lines.integer(vertex, "corner", -kMaxElementCount, kMaxElementCount);
        const long long corner = index < 0 ? mesh.vertex_count() + index : index - 1;
        if (index == 0 || corner < 0 || corner >= mesh.vertex_count()) {
          lines.fail("corner " + std::string(vertex) + " is out of range: the file has " +
                     std::to_string(mesh.vertex_count()) + " vertices before this line");
        }
        corners.push_back(corner);
      }
      const std::string problem = polygon_problem(corners, mesh.vertex_count());
      if (!problem.empty()) lines.fail(problem);
      mesh.add_polygon(corners);
    }
  }
  return mesh.finish(path);
}

}  // namespace spheremesh::io
