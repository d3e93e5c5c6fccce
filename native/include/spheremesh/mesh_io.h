#pragma once
// Mesh files: OFF, OBJ, PLY (ASCII and binary, either byte order), STL (ASCII and binary).
// Read by our own readers (native/src/io/), written through OpenMesh's writers.
#include <string>

#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// Reads a mesh file: coordinates as doubles, polygons fan-triangulated from their first
/// corner (deterministic), in file order; STL corners at one position share a vertex. The
/// reader never trusts a count: memory and time are bounded by the file's size. Nothing is
/// dropped: degenerate and non-manifold faces are kept for prepare_mesh to repair and report.
/// Throws InputError when the file is missing, of an unknown format, malformed, or holds no
/// triangle; the message is one line, "<path>:<line>: <problem>" for text, "<path>: <element>
/// <index>: <problem>" for binary, e.g. a face corner out of range, a coordinate that is not a
/// finite number, a count the file cannot hold, a file cut short or data after the last face.
TriangleMesh read_mesh(const std::string& path);

/// Writes a triangle mesh; the format follows the extension (.obj, .off, .ply, .stl).
/// Throws InputError on an unknown extension or a write failure.
void write_mesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace spheremesh
