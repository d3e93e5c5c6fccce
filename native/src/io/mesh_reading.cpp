#include "io/mesh_reading.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "spheremesh/errors.h"

namespace spheremesh::io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// from_chars takes no leading '+', which some exporters write.
std::string_view without_plus(std::string_view token) {
  return token.size() > 1 && token[0] == '+' ? token.substr(1) : token;
}

}  // namespace

std::string read_file_bytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  if (!file || !(bytes << file.rdbuf())) {
    // An empty file makes operator<< fail too: that is a file holding nothing, not a read error.
    if (file && file.peek() == std::ifstream::traits_type::eof()) return "";
    throw InputError(path + ": cannot read the file");
  }
  return std::move(bytes).str();
}

TextLines::TextLines(const std::string& path, std::string_view text, char comment)
    : path_(path), text_(text), comment_(comment) {}

bool TextLines::next() {
  while (position_ < text_.size()) {
    size_t end = text_.find('\n', position_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view line = text_.substr(position_, end - position_);
    position_ = end + 1 < text_.size() ? end + 1 : text_.size();
    ++line_number_;
    if (comment_ != '\0') line = line.substr(0, line.find(comment_));
    tokens_.clear();
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_space(line[i])) ++i;
      const size_t start = i;
      while (i < line.size() && !is_space(line[i])) ++i;
      if (i > start) tokens_.push_back(line.substr(start, i - start));
    }
    if (!tokens_.empty()) return true;
  }
  tokens_.clear();
  return false;
}

void TextLines::fail(const std::string& problem) const {
  throw InputError(path_ + ":" + std::to_string(line_number_) + ": " + problem);
}

double TextLines::coordinate(std::string_view token) const {
  const std::string_view digits = without_plus(token);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range || (error == std::errc() && !std::isfinite(value))) {
    fail("coordinate '" + std::string(token) + "' is not a finite number");
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    fail("coordinate '" + std::string(token) + "' is not a number");
  }
  return value;
}

long long TextLines::integer(std::string_view token, const char* what, long long minimum,
                             long long maximum) const {
  const std::string_view digits = without_plus(token);
  long long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::invalid_argument || end != digits.data() + digits.size()) {
    fail(std::string(what) + " '" + std::string(token) + "' is not a whole number");
  }
  if (error == std::errc::result_out_of_range || value < minimum || value > maximum) {
    fail(std::string(what) + " " + std::string(token) + " is out of range [" + std::to_string(minimum) +
         ", " + std::to_string(maximum) + "]");
  }
  return value;
}

void MeshBuilder::add_polygon(const std::vector<long long>& corners) {
  for (size_t k = 1; k + 1 < corners.size(); ++k) {
    triangle_corners_.insert(triangle_corners_.end(), {static_cast<int>(corners[0]), static_cast<int>(corners[k]),
                                                       static_cast<int>(corners[k + 1])});
  }
}

TriangleMesh MeshBuilder::finish(const std::string& path) const {
  if (triangle_corners_.empty()) throw InputError(path + ": the file holds no triangle");
  TriangleMesh mesh;
  mesh.vertices = Eigen::Map<const Vertices>(coordinates_.data(), vertex_count(), 3);
  mesh.triangles =
      Eigen::Map<const Triangles>(triangle_corners_.data(), static_cast<Eigen::Index>(triangle_corners_.size() / 3), 3);
  return mesh;
}

std::string polygon_problem(const std::vector<long long>& corners, long long vertex_count) {
  if (corners.size() < 3) {
    return "a face needs at least 3 corners, this one has " + std::to_string(corners.size());
  }
  for (const long long corner : corners) {
    if (corner < 0 || corner >= vertex_count) {
      return "corner " + std::to_string(corner) + " is out of range: " +
             (vertex_count == 0 ? std::string("the file has no vertex")
                                : "the vertices are 0 to " + std::to_string(vertex_count - 1));
    }
  }
  return "";
}

}  // namespace spheremesh::io
