#pragma once
// A compact binary form of a collapse hierarchy, so that a session (a .blend file, a pipeline
// step) can store it and resume without decimating again.
#include <string>
#include <vector>

#include "spheremesh/collapse_hierarchy.h"

namespace spheremesh {

/// The hierarchy plus the input-to-prepared vertex map (see PreparedMesh), as bytes.
std::string serialize_hierarchy(const CollapseHierarchy& hierarchy,
                                const std::vector<int>& prepared_vertex);

/// Inverse of serialize_hierarchy. Throws InputError on data that is not a hierarchy of this
/// version, or is truncated or inconsistent (sizes, a node merged twice or before it exists, a
/// vertex map out of range, a triangle out of range, a NaN, infinite or negative option,
/// importance, radius or scale), so that whatever it returns can be used.
CollapseHierarchy deserialize_hierarchy(const std::string& bytes, std::vector<int>& prepared_vertex);

}  // namespace spheremesh
