#pragma once
// The sphere-mesh JSON file of docs/interfaces.md:
//   {"format": "spheremesh", "version": 1, "spheres": [[x,y,z,r],...], "edges": [[i,j],...],
//    "triangles": [[i,j,k],...], ...}
#include <string>

#include <nlohmann/json.hpp>

#include "spheremesh/sphere_mesh.h"

namespace spheremesh {

/// The JSON text, spheres to 17 significant digits; the members of `extra` (a JSON object, e.g.
/// {"parameters": {...}}) follow the sphere-mesh's in the top-level object.
std::string sphere_mesh_to_json(const SphereMesh& sphere_mesh, const nlohmann::json& extra = nlohmann::json::object());

/// Parses and validates a sphere-mesh JSON text; throws InputError naming what is wrong and
/// where, e.g. "edges[3][1]: 1.7 is not a sphere index (there are 4 spheres)": an index must be
/// a JSON integer within the spheres, never a float or a 64-bit value read as another index.
SphereMesh sphere_mesh_from_json(const std::string& text);

/// Reads a file holding sphere-mesh JSON; throws InputError("<path>: ...").
SphereMesh read_sphere_mesh(const std::string& path);

}  // namespace spheremesh
