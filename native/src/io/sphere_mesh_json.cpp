#include "spheremesh/sphere_mesh_json.h"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "spheremesh/errors.h"

namespace spheremesh {

std::string sphere_mesh_to_json(const SphereMesh& sm, const nlohmann::json& extra) {
  if (!extra.is_object()) throw InputError("sphere_mesh_to_json: the extra members must be a JSON object");
  std::ostringstream out;
  out << std::setprecision(17);
  out << "{\"format\": \"spheremesh\", \"version\": 1,\n \"spheres\": [";
  for (Eigen::Index s = 0; s < sm.spheres.rows(); ++s) {
    out << (s ? ",\n  [" : "\n  [") << sm.spheres(s, 0) << ", " << sm.spheres(s, 1) << ", "
        << sm.spheres(s, 2) << ", " << sm.spheres(s, 3) << "]";
  }
  out << "],\n \"edges\": [";
  for (Eigen::Index e = 0; e < sm.edges.rows(); ++e) {
    out << (e ? ", [" : "[") << sm.edges(e, 0) << ", " << sm.edges(e, 1) << "]";
  }
  out << "],\n \"triangles\": [";
  for (Eigen::Index t = 0; t < sm.triangles.rows(); ++t) {
    out << (t ? ", [" : "[") << sm.triangles(t, 0) << ", " << sm.triangles(t, 1) << ", "
        << sm.triangles(t, 2) << "]";
  }
  out << "]";
  for (const auto& [key, value] : extra.items()) out << ",\n " << nlohmann::json(key).dump() << ": " << value.dump();
  out << "}\n";
  return out.str();
}

namespace {

// The list `key`, checked to hold rows of `columns` entries each; nullptr when absent.
const nlohmann::json* rows_of(const nlohmann::json& document, const char* key, size_t columns) {
  if (!document.contains(key)) return nullptr;
  const nlohmann::json& list = document.at(key);
  if (!list.is_array()) throw InputError(std::string(key) + " is not a list");
  for (size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_array() || list[i].size() != columns) {
      throw InputError(std::string(key) + "[" + std::to_string(i) + "] is not a list of " +
                       std::to_string(columns) + " numbers");
    }
  }
  return &list;
}

std::string entry_name(const char* key, size_t row, size_t column) {
  return std::string(key) + "[" + std::to_string(row) + "][" + std::to_string(column) + "]";
}

Spheres spheres_of(const nlohmann::json& document) {
  const nlohmann::json* list = rows_of(document, "spheres", 4);
  if (!list) throw InputError("missing \"spheres\"");
  Spheres spheres(static_cast<Eigen::Index>(list->size()), 4);
  for (size_t i = 0; i < list->size(); ++i) {
    for (size_t k = 0; k < 4; ++k) {
      const nlohmann::json& entry = (*list)[i][k];
      if (!entry.is_number()) throw InputError(entry_name("spheres", i, k) + ": " + entry.dump() + " is not a number");
      spheres(i, k) = entry.get<double>();
    }
  }
  return spheres;
}

// Rows of sphere indices: each entry a JSON integer in [0, sphere_count), never a float
// truncated or a 64-bit value wrapped to another index.
template <typename Matrix>
Matrix sphere_indices_of(const nlohmann::json& document, const char* key, Eigen::Index sphere_count) {
  constexpr int columns = Matrix::ColsAtCompileTime;
  const nlohmann::json* list = rows_of(document, key, columns);
  if (!list) return Matrix(0, columns);
  Matrix rows(static_cast<Eigen::Index>(list->size()), columns);
  for (size_t i = 0; i < list->size(); ++i) {
    for (size_t k = 0; k < columns; ++k) {
      const nlohmann::json& entry = (*list)[i][k];
      const bool in_range = entry.is_number_unsigned() ? entry.get<uint64_t>() < static_cast<uint64_t>(sphere_count)
                            : entry.is_number_integer() ? entry.get<int64_t>() >= 0 && entry.get<int64_t>() < sphere_count
                                                        : false;
      if (!in_range) {
        throw InputError(entry_name(key, i, k) + ": " + entry.dump() + " is not a sphere index (there are " +
                         std::to_string(sphere_count) + " spheres)");
      }
      rows(i, k) = static_cast<int>(entry.get<int64_t>());
    }
  }
  return rows;
}

}  // namespace

SphereMesh sphere_mesh_from_json(const std::string& text) {
  const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
  if (document.is_discarded()) throw InputError("not valid JSON");
  // json::value() throws its own type_error on a member of another type: each is looked at first.
  const auto member = [&](const char* key) {
    const auto found = document.find(key);
    return found == document.end() ? nlohmann::json() : *found;
  };
  if (!document.is_object() || member("format") != "spheremesh") {
    throw InputError("not a sphere-mesh file (expected \"format\": \"spheremesh\")");
  }
  const nlohmann::json version = member("version");
  if (!version.is_number_integer() || version != 1) {
    throw InputError("unsupported sphere-mesh version " + version.dump() + " (expected 1)");
  }
  SphereMesh sm;
  sm.spheres = spheres_of(document);
  sm.edges = sphere_indices_of<Edges>(document, "edges", sm.spheres.rows());
  sm.triangles = sphere_indices_of<Triangles>(document, "triangles", sm.spheres.rows());
  validate_sphere_mesh(sm);
  return sm;
}

SphereMesh read_sphere_mesh(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  try {
    return sphere_mesh_from_json(text.str());
  } catch (const InputError& error) {
    throw InputError(path + ": " + error.what());
  }
}

}  // namespace spheremesh
