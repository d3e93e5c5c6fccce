// PLY (Stanford polygon file), ASCII and binary of either byte order. The header is read as text
// and checked whole; the body is read element by element through one of two sources, each of
// which checks every count against what is left of its line (ASCII) or of the file (binary).
// Only vertex x y z and the face corner list are kept; other properties and elements are read
// past, so a malformed one is still an error.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "io/mesh_reading.h"
#include "spheremesh/errors.h"

namespace spheremesh::io {
namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<PlyType> ply_type(std::string_view name) {
  static const std::pair<std::string_view, PlyType> names[] = {
      {"char", PlyType::int8},     {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},   {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16}, {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},   {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32}, {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto& [type_name, type] : names) {
    if (name == type_name) return type;
  }
  return std::nullopt;
}

size_t size_of(PlyType type) {
  switch (type) {
    case PlyType::int8: case PlyType::uint8: return 1;
    case PlyType::int16: case PlyType::uint16: return 2;
    case PlyType::int32: case PlyType::uint32: case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 0;
}

bool is_integer(PlyType type) { return type != PlyType::float32 && type != PlyType::float64; }

std::pair<long long, long long> integer_range(PlyType type) {
  switch (type) {
    case PlyType::int8: return {-128, 127};
    case PlyType::uint8: return {0, 255};
    case PlyType::int16: return {-32768, 32767};
    case PlyType::uint16: return {0, 65535};
    case PlyType::uint32: return {0, 4294967295LL};
    default: return {-2147483648LL, 2147483647LL};
  }
}

struct PlyProperty {
  std::string name;
  PlyType type;                        // of the value, or of a list's items
  std::optional<PlyType> count_type;   // set for a list
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
  // What the mesh needs from it: positions of x y z (vertex), of the corner list (face).
  int x = -1, y = -1, z = -1, corners = -1;
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  long long vertex_count = 0;  // of the vertex element, what face corners index
};

int property_index(const PlyElement& element, std::initializer_list<std::string_view> names) {
  for (size_t p = 0; p < element.properties.size(); ++p) {
    for (const std::string_view name : names) {
      if (element.properties[p].name == name) return static_cast<int>(p);
    }
  }
  return -1;
}

// Checks the vertex and face elements hold what the mesh is made of.
void find_mesh_properties(PlyElement& element, const TextLines& lines) {
  if (element.name == "vertex") {
    element.x = property_index(element, {"x"});
    element.y = property_index(element, {"y"});
    element.z = property_index(element, {"z"});
    for (const int p : {element.x, element.y, element.z}) {
      if (p < 0) lines.fail("the vertex element lacks one of the properties x, y, z");
      if (element.properties[p].count_type) lines.fail("vertex property " + element.properties[p].name + " is a list");
    }
  } else if (element.name == "face") {
    element.corners = property_index(element, {"vertex_indices", "vertex_index"});
    if (element.corners < 0) lines.fail("the face element has no vertex_indices list");
    const PlyProperty& corners = element.properties[element.corners];
    if (!corners.count_type || !is_integer(corners.type) || !is_integer(*corners.count_type)) {
      lines.fail("the face element's " + corners.name + " is not a list of integers");
    }
  }
}

// Reads up to and with end_header, leaving `lines` on that line.
PlyHeader read_header(const std::string& path, TextLines& lines) {
  if (!lines.next() || lines.tokens().size() != 1 || lines.tokens()[0] != "ply") {
    throw InputError(path + ": not a PLY file: it does not start with 'ply'");
  }
  PlyHeader header;
  bool has_format = false;
  while (lines.next()) {
    const auto& tokens = lines.tokens();
    const std::string_view keyword = tokens[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (tokens.size() != 1) lines.fail("end_header followed by more on its line");
      if (!has_format) lines.fail("the header has no format line");
      if (!header.elements.empty()) find_mesh_properties(header.elements.back(), lines);
      return header;
    }
    if (keyword == "format") {
      if (tokens.size() != 3 || tokens[2] != "1.0") lines.fail("expected 'format <ascii|binary_...> 1.0'");
      if (tokens[1] == "ascii") header.format = PlyFormat::ascii;
      else if (tokens[1] == "binary_little_endian") header.format = PlyFormat::binary_little_endian;
      else if (tokens[1] == "binary_big_endian") header.format = PlyFormat::binary_big_endian;
      else lines.fail("unknown PLY format '" + std::string(tokens[1]) + "'");
      has_format = true;
    } else if (keyword == "element") {
      if (tokens.size() != 3) lines.fail("expected 'element <name> <count>'");
      if (!header.elements.empty()) find_mesh_properties(header.elements.back(), lines);
      PlyElement& element = header.elements.emplace_back();
      element.name = tokens[1];
      element.count = lines.integer(tokens[2], "element count", 0, kMaxElementCount);
      if (element.name == "vertex" || element.name == "face") {
        for (size_t e = 0; e + 1 < header.elements.size(); ++e) {
          if (header.elements[e].name == element.name) lines.fail("a second " + element.name + " element");
        }
      }
      if (element.name == "vertex") header.vertex_count = element.count;
    } else if (keyword == "property") {
      if (header.elements.empty()) lines.fail("property before any element");
      const bool is_list = tokens.size() > 1 && tokens[1] == "list";
      if (tokens.size() != (is_list ? 5u : 3u)) {
        lines.fail(is_list ? "expected 'property list <count type> <item type> <name>'"
                           : "expected 'property <type> <name>'");
      }
      PlyProperty property;
      property.name = tokens.back();
      const auto type = ply_type(tokens[is_list ? 3 : 1]);
      if (!type) lines.fail("unknown property type '" + std::string(tokens[is_list ? 3 : 1]) + "'");
      property.type = *type;
      if (is_list) {
        property.count_type = ply_type(tokens[2]);
        if (!property.count_type || !is_integer(*property.count_type)) {
          lines.fail("list count type '" + std::string(tokens[2]) + "' is not an integer type");
        }
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      lines.fail("unknown header line '" + std::string(keyword) + "'");
    }
  }
  throw InputError(path + ": the header ends without end_header");
}

// ASCII body: one element instance per line, read on from the header's lines.
class AsciiSource {
 public:
  explicit AsciiSource(TextLines& lines) : lines_(lines) {}

  void begin(const PlyElement& element, long long index) {
    element_ = &element;
    index_ = index;
    if (!lines_.next()) {
      throw InputError(lines_.path() + ": the file ends after " + std::to_string(index) + " of its " +
                       std::to_string(element.count) + " " + element.name + " elements");
    }
    next_token_ = 0;
  }
  double coordinate(PlyType) { return lines_.coordinate(token()); }
  long long integer(PlyType type, const char* what) {
    const auto [minimum, maximum] = integer_range(type);
    return lines_.integer(token(), what, minimum, maximum);
  }
  void skip(PlyType) { token(); }
  void require_list(long long count, PlyType) {
    const size_t left = lines_.tokens().size() - next_token_;
    if (count > static_cast<long long>(left)) {
      fail("a list claims " + std::to_string(count) + " items but its line holds " + std::to_string(left) + " more");
    }
  }
  void end() {
    if (next_token_ != lines_.tokens().size()) fail("more values on its line than it has properties");
  }
  void finish() {
    if (lines_.next()) lines_.fail("more data after the last element the header declares");
  }
  [[noreturn]] void fail(const std::string& problem) const {
    lines_.fail(element_->name + " " + std::to_string(index_) + ": " + problem);
  }

 private:
  std::string_view token() {
    if (next_token_ == lines_.tokens().size()) fail("fewer values on its line than it has properties");
    return lines_.tokens()[next_token_++];
  }

  TextLines& lines_;
  const PlyElement* element_ = nullptr;
  long long index_ = 0;
  size_t next_token_ = 0;
};

// Binary body: every read checks the bytes that are left first.
class BinarySource {
 public:
  BinarySource(const std::string& path, std::string_view body, bool big_endian)
      : path_(path), body_(body), swap_(big_endian != host_is_big_endian()) {}

  void begin(const PlyElement& element, long long index) {
    element_ = &element;
    index_ = index;
  }
  double coordinate(PlyType type) {
    const double value = read(type);
    if (!std::isfinite(value)) fail("coordinate " + std::to_string(value) + " is not a finite number");
    return value;
  }
  // Integer types only (the header checks): exact in a double.
  long long integer(PlyType type, const char*) { return static_cast<long long>(read(type)); }
  void skip(PlyType type) { take(size_of(type)); }
  void require_list(long long count, PlyType item) {
    const size_t left = body_.size() - position_;
    if (static_cast<unsigned long long>(count) > left / size_of(item)) {
      fail("a list claims " + std::to_string(count) + " items but only " + std::to_string(left) +
           " bytes are left in the file");
    }
  }
  void end() {}
  void finish() {
    if (position_ != body_.size()) {
      throw InputError(path_ + ": " + std::to_string(body_.size() - position_) +
                       " bytes after the last element the header declares");
    }
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(path_ + ": " + element_->name + " " + std::to_string(index_) + ": " + problem);
  }

 private:
  static bool host_is_big_endian() {
    const std::uint16_t one = 1;
    unsigned char first = 0;
    std::memcpy(&first, &one, 1);
    return first == 0;
  }
  const char* take(size_t size) {
    if (body_.size() - position_ < size) fail("the file ends inside it");
    const char* data = body_.data() + position_;
    position_ += size;
    return data;
  }
  template <typename T>
  double as_double(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return static_cast<double>(value);
  }
  double read(PlyType type) {
    unsigned char bytes[8];
    const size_t size = size_of(type);
    std::memcpy(bytes, take(size), size);
    if (swap_) std::reverse(bytes, bytes + size);
    switch (type) {
      case PlyType::int8: return as_double<std::int8_t>(bytes);
      case PlyType::uint8: return as_double<std::uint8_t>(bytes);
      case PlyType::int16: return as_double<std::int16_t>(bytes);
      case PlyType::uint16: return as_double<std::uint16_t>(bytes);
      case PlyType::int32: return as_double<std::int32_t>(bytes);
      case PlyType::uint32: return as_double<std::uint32_t>(bytes);
      case PlyType::float32: return as_double<float>(bytes);
      case PlyType::float64: return as_double<double>(bytes);
    }
    return 0.0;
  }

  const std::string& path_;
  std::string_view body_;
  bool swap_;
  size_t position_ = 0;
  const PlyElement* element_ = nullptr;
  long long index_ = 0;
};

// Every element in header order, the same for both sources: positions and corner lists go to
// the mesh, everything else is read past.
template <typename Source>
void read_body(Source& source, const PlyHeader& header, MeshBuilder& mesh) {
  std::vector<long long> corners;
  for (const PlyElement& element : header.elements) {
    for (long long i = 0; i < element.count; ++i) {
      source.begin(element, i);
      double position[3] = {0.0, 0.0, 0.0};
      corners.clear();
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.count_type) {
          const long long count = source.integer(*property.count_type, "list count");
          if (count < 0) source.fail("a list claims " + std::to_string(count) + " items");
          source.require_list(count, property.type);
          for (long long k = 0; k < count; ++k) {
            if (p == element.corners) corners.push_back(source.integer(property.type, "corner"));
            else source.skip(property.type);
          }
        } else if (p == element.x || p == element.y || p == element.z) {
          position[p == element.x ? 0 : p == element.y ? 1 : 2] = source.coordinate(property.type);
        } else {
          source.skip(property.type);
        }
      }
      source.end();
      if (element.x >= 0) mesh.add_vertex(position[0], position[1], position[2]);
      if (element.corners >= 0) {
        const std::string problem = polygon_problem(corners, header.vertex_count);
        if (!problem.empty()) source.fail(problem);
        mesh.add_polygon(corners);
      }
    }
  }
  source.finish();
}

}  // namespace

TriangleMesh read_ply(const std::string& path, const std::string& bytes) {
  TextLines lines(path, bytes, '\0');
  const PlyHeader header = read_header(path, lines);
  MeshBuilder mesh;
  if (header.format == PlyFormat::ascii) {
    AsciiSource source(lines);
    read_body(source, header, mesh);
  } else {
    BinarySource source(path, std::string_view(bytes).substr(lines.end_offset()),
                        header.format == PlyFormat::binary_big_endian);
    read_body(source, header, mesh);
  }
  return mesh.finish(path);
}

}  // namespace spheremesh::io
