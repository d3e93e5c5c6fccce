#pragma once
// The sphere-mesh JSON file of CONTRACT.md:
//   {"format": "spheremesh", "version": 1, "spheres": [[x,y,z,r],...], "edges": [[i,j],...],
//    "triangles": [[i,j,k],...], ...}
#include <string>

#include "spheremesh/sphere_mesh.h"

namespace spheremesh {

/// The JSON text; `extra_json` (an object's members, e.g. "\"stats\": {...}", or empty) is
/// appended to the top-level object.
std::string sphere_mesh_to_json(const SphereMesh& sphere_mesh, const std::string& extra_json = {});

/// Parses and validates a sphere-mesh JSON text; throws InputError naming what is wrong.
SphereMesh sphere_mesh_from_json(const std::string& text);

/// Reads a file holding sphere-mesh JSON; throws InputError("<path>: ...").
SphereMesh read_sphere_mesh(const std::string& path);

}  // namespace spheremesh
