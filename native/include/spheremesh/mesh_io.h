#pragma once
// Mesh files through OpenMesh's readers and writers: OFF, OBJ, PLY (ASCII and binary), STL.
#include <string>

#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// Reads a mesh file; polygons are fan-triangulated from their first corner (deterministic).
/// Faces OpenMesh cannot insert into a manifold structure are kept (it splits their corners;
/// prepare_mesh welds them back). Throws InputError("<path>: <problem>") when the file is
/// missing, of an unknown format, unreadable, or holds no triangle.
TriangleMesh read_mesh(const std::string& path);

/// Writes a triangle mesh; the format follows the extension (.obj, .off, .ply, .stl).
/// Throws InputError on an unknown extension or a write failure.
void write_mesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace spheremesh
