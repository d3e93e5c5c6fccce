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

template <int Columns, typename Matrix>
Matrix rows_of(const nlohmann::json& document, const char* key) {
  if (!document.contains(key)) {
    if (std::string(key) == "spheres") throw InputError("missing \"spheres\"");
    return Matrix(0, Columns);
  }
  const nlohmann::json& list = document.at(key);
  if (!list.is_array()) throw InputError(std::string("\"") + key + "\" is not a list");
  Matrix m(static_cast<Eigen::Index>(list.size()), Columns);
  for (size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_array() || list[i].size() != Columns) {
      throw InputError(std::string("\"") + key + "\"[" + std::to_string(i) + "] does not have " +
                       std::to_string(Columns) + " numbers");
    }
    for (int k = 0; k < Columns; ++k) {
      if (!list[i][k].is_number()) {
        throw InputError(std::string("\"") + key + "\"[" + std::to_string(i) + "] is not numeric");
      }
      m(i, k) = list[i][k].get<typename Matrix::Scalar>();
    }
  }
  return m;
}

}  // namespace

SphereMesh sphere_mesh_from_json(const std::string& text) {
  const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
  if (document.is_discarded()) throw InputError("not valid JSON");
  if (!document.is_object() || document.value("format", "") != "spheremesh") {
    throw InputError("not a sphere-mesh file (expected \"format\": \"spheremesh\")");
  }
  if (document.value("version", 0) != 1) throw InputError("unsupported sphere-mesh version");
  SphereMesh sm;
  sm.spheres = rows_of<4, Spheres>(document, "spheres");
  sm.edges = rows_of<2, Edges>(document, "edges");
  sm.triangles = rows_of<3, Triangles>(document, "triangles");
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
