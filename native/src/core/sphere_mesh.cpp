#include "spheremesh/sphere_mesh.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "spheremesh/errors.h"

namespace spheremesh {

void validate_sphere_mesh(const SphereMesh& sm) {
  const Eigen::Index count = sm.spheres.rows();
  if (!sm.spheres.allFinite()) throw InputError("a sphere has a NaN or infinite coordinate");
  for (Eigen::Index s = 0; s < count; ++s) {
    if (sm.spheres(s, 3) < 0.0) throw InputError("sphere " + std::to_string(s) + " has a negative radius");
  }
  auto check_index = [&](int index, const char* what, Eigen::Index row) {
    if (index < 0 || index >= count) {
      throw InputError(std::string(what) + " " + std::to_string(row) + " refers to sphere " +
                       std::to_string(index) + " but there are " + std::to_string(count));
    }
  };
  std::set<std::pair<int, int>> triangle_sides;
  for (Eigen::Index t = 0; t < sm.triangles.rows(); ++t) {
    const int a = sm.triangles(t, 0), b = sm.triangles(t, 1), c = sm.triangles(t, 2);
    for (const int i : {a, b, c}) check_index(i, "triangle", t);
    if (a == b || b == c || a == c) throw InputError("triangle " + std::to_string(t) + " repeats a sphere");
    triangle_sides.insert({std::min(a, b), std::max(a, b)});
    triangle_sides.insert({std::min(b, c), std::max(b, c)});
    triangle_sides.insert({std::min(a, c), std::max(a, c)});
  }
  for (Eigen::Index e = 0; e < sm.edges.rows(); ++e) {
    const int a = sm.edges(e, 0), b = sm.edges(e, 1);
    check_index(a, "edge", e);
    check_index(b, "edge", e);
    if (a == b) throw InputError("edge " + std::to_string(e) + " repeats a sphere");
    if (triangle_sides.count({std::min(a, b), std::max(a, b)})) {
      throw InputError("edge " + std::to_string(e) + " lies in a triangle (wire edges must not)");
    }
  }
}

}  // namespace spheremesh
