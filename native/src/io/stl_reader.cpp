// STL, binary (80-byte header, a uint32 triangle count, 50 bytes per triangle) or ASCII
// (solid / facet / outer loop / vertex / endloop / endfacet / endsolid). STL stores every corner
// by position, so corners at the same position become one vertex here: that is the format, not a
// repair prepare_mesh should report.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "io/mesh_reading.h"
#include "spheremesh/errors.h"

namespace spheremesh::io {
namespace {

constexpr size_t kBinaryHeaderSize = 84;    // 80 bytes of text, the uint32 triangle count
constexpr size_t kBinaryTriangleSize = 50;  // normal, three corners (float32 x 12), uint16

// Gives each distinct position one vertex index.
class CornerVertices {
 public:
  explicit CornerVertices(MeshBuilder& mesh) : mesh_(mesh) {}
  long long vertex_at(double x, double y, double z) {
    // + 0.0 turns -0 into +0, which compare equal and must share a vertex.
    const Position position{x + 0.0, y + 0.0, z + 0.0};
    const auto [it, added] = index_.try_emplace(position, mesh_.vertex_count());
    if (added) mesh_.add_vertex(x, y, z);
    return it->second;
  }

 private:
  using Position = std::array<double, 3>;
  struct PositionHash {
    size_t operator()(const Position& p) const {
      size_t hash = 0;
      for (const double coordinate : p) {
        std::uint64_t bits;
        std::memcpy(&bits, &coordinate, sizeof bits);
        hash = hash * 1000003u ^ std::hash<std::uint64_t>()(bits);
      }
      return hash;
    }
  };
  MeshBuilder& mesh_;
  std::unordered_map<Position, long long, PositionHash> index_;
};

std::uint32_t binary_triangle_count(const std::string& bytes) {
  std::uint32_t count = 0;
  for (int b = 3; b >= 0; --b) count = count << 8 | static_cast<unsigned char>(bytes[80 + b]);
  return count;
}

float little_endian_float(const char* bytes) {
  std::uint32_t bits = 0;
  for (int b = 3; b >= 0; --b) bits = bits << 8 | static_cast<unsigned char>(bytes[b]);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// "solid" and, on the next line, "facet" or "endsolid": a binary header that begins with "solid"
// is followed by its count, not by either word.
bool looks_like_ascii_stl(const std::string& bytes) {
  const size_t solid = bytes.find_first_not_of(" \t\r\n");
  if (solid == std::string::npos || bytes.compare(solid, 5, "solid") != 0) return false;
  const size_t next_line = bytes.find('\n', solid);
  if (next_line == std::string::npos) return false;
  const size_t word = bytes.find_first_not_of(" \t\r\n", next_line);
  return word != std::string::npos && (bytes.compare(word, 5, "facet") == 0 || bytes.compare(word, 8, "endsolid") == 0);
}

TriangleMesh read_binary_stl(const std::string& path, const std::string& bytes, std::uint32_t count) {
  MeshBuilder mesh;
  CornerVertices vertices(mesh);
  std::vector<long long> corners(3);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* corner_data = bytes.data() + kBinaryHeaderSize + t * kBinaryTriangleSize + 12;
    for (int k = 0; k < 3; ++k) {
      double position[3];
      for (int axis = 0; axis < 3; ++axis) {
        position[axis] = little_endian_float(corner_data + 12 * k + 4 * axis);
        if (!std::isfinite(position[axis])) {
          throw InputError(path + ": triangle " + std::to_string(t) + ": coordinate " +
                           std::to_string(position[axis]) + " is not a finite number");
        }
      }
      corners[k] = vertices.vertex_at(position[0], position[1], position[2]);
    }
    mesh.add_polygon(corners);
  }
  return mesh.finish(path);
}

TriangleMesh read_ascii_stl(const std::string& path, const std::string& bytes) {
  TextLines lines(path, bytes, '\0');
  MeshBuilder mesh;
  CornerVertices vertices(mesh);
  bool in_solid = false, in_facet = false;
  std::vector<long long> corners;
  while (lines.next()) {
    const auto& tokens = lines.tokens();
    const std::string_view keyword = tokens[0];
    if (keyword == "solid") {
      if (in_solid) lines.fail("'solid' inside a solid");
      in_solid = true;
    } else if (keyword == "endsolid") {
      if (!in_solid || in_facet) lines.fail("'endsolid' outside a solid or inside a facet");
      in_solid = false;
    } else if (keyword == "facet") {
      if (!in_solid || in_facet) lines.fail("'facet' outside a solid or inside a facet");
      in_facet = true;
      corners.clear();
    } else if (keyword == "vertex") {
      if (!in_facet) lines.fail("'vertex' outside a facet");
      if (tokens.size() != 4) lines.fail("expected 'vertex x y z'");
      corners.push_back(vertices.vertex_at(lines.coordinate(tokens[1]), lines.coordinate(tokens[2]),
                                           lines.coordinate(tokens[3])));
    } else if (keyword == "endfacet") {
      if (!in_facet) lines.fail("'endfacet' outside a facet");
      if (corners.size() != 3) lines.fail("a facet has " + std::to_string(corners.size()) + " vertices, not 3");
      mesh.add_polygon(corners);
      in_facet = false;
    } else if ((keyword != "outer" && keyword != "endloop") || !in_facet) {
      lines.fail("unexpected '" + std::string(keyword) + "'");
    }
  }
  // A file cut short loses the facets after the cut.
  if (in_solid) throw InputError(path + ": the file ends inside a solid (no endsolid)");
  return mesh.finish(path);
}

}  // namespace

TriangleMesh read_stl(const std::string& path, const std::string& bytes) {
  // A binary header may begin with "solid" too: a size that matches its count decides first.
  if (bytes.size() >= kBinaryHeaderSize) {
    const std::uint32_t count = binary_triangle_count(bytes);
    const unsigned long long expected = kBinaryHeaderSize + 1ull * count * kBinaryTriangleSize;
    if (bytes.size() == expected) return read_binary_stl(path, bytes, count);
  }
  if (looks_like_ascii_stl(bytes)) return read_ascii_stl(path, bytes);
  if (bytes.size() < kBinaryHeaderSize) {
    throw InputError(path + ": neither ASCII STL (solid, then facet) nor binary STL (" + std::to_string(bytes.size()) +
                     " bytes, fewer than the 84 of the header)");
  }
  const std::uint32_t count = binary_triangle_count(bytes);
  throw InputError(path + ": binary STL header claims " + std::to_string(count) + " triangles (" +
                   std::to_string(kBinaryHeaderSize + 1ull * count * kBinaryTriangleSize) +
                   " bytes) but the file holds " + std::to_string(bytes.size()) + " bytes");
}

}  // namespace spheremesh::io
