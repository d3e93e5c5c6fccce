#pragma once
// What every mesh reader shares: the file's bytes, a line tokenizer that keeps line numbers for
// errors, one number parser, and the builder that fan-triangulates polygons. Nothing here trusts
// a count from the file: memory grows only with what has been read.
#include <string>
#include <string_view>
#include <vector>

#include "spheremesh/triangle_mesh.h"

namespace spheremesh::io {

/// The whole file; throws InputError("<path>: cannot read the file") if it cannot be read.
std::string read_file_bytes(const std::string& path);

/// Splits text into lines and whitespace-separated tokens. Lines holding no token (after a
/// comment, when `comment` is not '\0') are skipped.
class TextLines {
 public:
  TextLines(const std::string& path, std::string_view text, char comment);

  /// Moves to the next line holding a token; false at the end of the text.
  bool next();
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  const std::string& path() const { return path_; }
  /// 1-based number of the current line.
  size_t line_number() const { return line_number_; }
  /// Byte offset just past the current line's end of line (where a binary PLY body starts).
  size_t end_offset() const { return position_; }

  /// Throws InputError("<path>:<line>: <problem>").
  [[noreturn]] void fail(const std::string& problem) const;
  /// A finite double, else fails naming the token.
  double coordinate(std::string_view token) const;
  /// A whole number in [minimum, maximum], else fails naming `what`.
  long long integer(std::string_view token, const char* what, long long minimum, long long maximum) const;

 private:
  const std::string& path_;
  std::string_view text_;
  char comment_;
  size_t position_ = 0;
  size_t line_number_ = 0;
  std::vector<std::string_view> tokens_;
};

/// Collects vertices and polygons; polygons are fan-triangulated from their first corner, in
/// file order (deterministic), so degenerate fans reach prepare_mesh, which counts them.
class MeshBuilder {
 public:
  void add_vertex(double x, double y, double z) { coordinates_.insert(coordinates_.end(), {x, y, z}); }
  int vertex_count() const { return static_cast<int>(coordinates_.size() / 3); }
  /// Corners must already be checked with polygon_problem.
  void add_polygon(const std::vector<long long>& corners);
  /// Throws InputError("<path>: the file holds no triangle") when no polygon was added.
  TriangleMesh finish(const std::string& path) const;

 private:
  std::vector<double> coordinates_;  // x y z per vertex
  std::vector<int> triangle_corners_;  // three per triangle
};

/// Why `corners` is not a polygon of a mesh with `vertex_count` vertices (fewer than three
/// corners, a negative index, one past the last vertex), or "" when it is one.
std::string polygon_problem(const std::vector<long long>& corners, long long vertex_count);

/// Largest vertex or face count a reader accepts: indices are ints.
constexpr long long kMaxElementCount = 2147483647;

// The readers, given the file's path (for messages) and bytes; each throws InputError naming
// the file and the line (text) or element (binary) of the first problem.
TriangleMesh read_off(const std::string& path, const std::string& bytes);
TriangleMesh read_ply(const std::string& path, const std::string& bytes);
TriangleMesh read_stl(const std::string& path, const std::string& bytes);
TriangleMesh read_obj(const std::string& path, const std::string& bytes);

}  // namespace spheremesh::io
