// OFF (Geomview's Object File Format), ASCII: an optional [ST][C][N]OFF keyword, the vertex,
// face and edge counts, one vertex per line (x y z, then colours, normals or texture
// coordinates, ignored) and one face per line (n, n corners, then an optional colour).
#include "io/mesh_reading.h"

#include "spheremesh/errors.h"

namespace spheremesh::io {
namespace {

// "OFF" with the optional prefixes for per-vertex texture coordinates, colours and normals,
// which only add columns after x y z. The 4D and n-dimensional variants are not meshes in 3D.
bool is_off_keyword(std::string_view token) {
  for (const std::string_view prefix : {"ST", "C", "N"}) {
    if (token.substr(0, prefix.size()) == prefix) token.remove_prefix(prefix.size());
  }
  return token == "OFF";
}

}  // namespace

TriangleMesh read_off(const std::string& path, const std::string& bytes) {
  TextLines lines(path, bytes, '#');
  if (!lines.next()) throw InputError(path + ": the file is empty");
  if (!is_off_keyword(lines.tokens()[0])) {
    if (lines.tokens()[0].find("OFF") != std::string_view::npos) {
      lines.fail("'" + std::string(lines.tokens()[0]) + "' files are not supported (only [ST][C][N]OFF)");
    }
    lines.fail("not an OFF file: it does not start with OFF");
  }
  if (lines.tokens().size() > 1 && lines.tokens()[1] == "BINARY") lines.fail("binary OFF is not supported");
  // The counts may follow the keyword on its line or come on the next one.
  size_t first_count = 1;
  if (lines.tokens().size() == 1) {
    if (!lines.next()) throw InputError(path + ": the file ends before the vertex and face counts");
    first_count = 0;
  }
  const auto& header = lines.tokens();
  if (header.size() - first_count < 2 || header.size() - first_count > 3) {
    lines.fail("expected the vertex, face and edge counts");
  }
  const long long vertex_count = lines.integer(header[first_count], "vertex count", 0, kMaxElementCount);
  const long long face_count = lines.integer(header[first_count + 1], "face count", 0, kMaxElementCount);

  MeshBuilder mesh;
  for (long long v = 0; v < vertex_count; ++v) {
    if (!lines.next()) {
      throw InputError(path + ": the file ends after " + std::to_string(v) + " of its " +
                       std::to_string(vertex_count) + " vertices");
    }
    const auto& tokens = lines.tokens();
    if (tokens.size() < 3) lines.fail("vertex " + std::to_string(v) + " has fewer than 3 coordinates");
    mesh.add_vertex(lines.coordinate(tokens[0]), lines.coordinate(tokens[1]), lines.coordinate(tokens[2]));
  }
  std::vector<long long> corners;
  for (long long f = 0; f < face_count; ++f) {
    if (!lines.next()) {
      throw InputError(path + ": the file ends after " + std::to_string(f) + " of its " +
                       std::to_string(face_count) + " faces");
    }
    const auto& tokens = lines.tokens();
    // Checked against the tokens on the line before anything is allocated for the corners.
    const long long corner_count = lines.integer(tokens[0], "corner count", 0, kMaxElementCount);
    if (corner_count > static_cast<long long>(tokens.size()) - 1) {
      lines.fail("face " + std::to_string(f) + " claims " + std::to_string(corner_count) +
                 " corners but its line holds " + std::to_string(tokens.size() - 1) + " numbers");
    }
    corners.clear();
    for (long long k = 1; k <= corner_count; ++k) {
      corners.push_back(lines.integer(tokens[k], "corner", -kMaxElementCount, kMaxElementCount));
    }
    const std::string problem = polygon_problem(corners, vertex_count);
    if (!problem.empty()) lines.fail("face " + std::to_string(f) + ": " + problem);
    mesh.add_polygon(corners);
  }
  // More lines would be faces or vertices the counts leave out: data lost without a word.
  if (lines.next()) {
    lines.fail("more data after the " + std::to_string(vertex_count) + " vertices and " +
               std::to_string(face_count) + " faces the header declares");
  }
  return mesh.finish(path);
}

}  // namespace spheremesh::io
