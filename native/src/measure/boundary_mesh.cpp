// Marching tetrahedra on the Freudenthal (Kuhn) subdivision of a grid: every cube is cut into
// six tetrahedra around its main diagonal, the same way in every cube, so neighbouring cubes
// share their tetrahedra's faces and the surface closes up with no case table beyond 3 cases.
// Blocks of 16³ cells are meshed in parallel and merged by grid edge, in block order.
#include "spheremesh/boundary_mesh.h"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/parallel_exceptions.h"
#include "measure/sphere_mesh_distance.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/option_limits.h"

namespace spheremesh {

namespace {

constexpr int kBlockCells = 16;  // values are cached per block of 16³ cells
constexpr int kLeafCells = 2;    // the narrow band is refined down to boxes of 2³ cells

// The six tetrahedra of a cube as corner bit masks (x = 1, y = 2, z = 4): monotone paths from
// corner 0 to corner 7, one per order of the axes.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = {{
    {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

struct Grid {
  Eigen::Vector3d origin;
  double cell = 0.0;
  std::array<int, 3> cells{};  // per axis

  Eigen::Vector3d point(int i, int j, int k) const { return origin + cell * Eigen::Vector3d(i, j, k); }
  long long point_index(int i, int j, int k) const {
    return (static_cast<long long>(i) * (cells[1] + 1) + j) * (cells[2] + 1) + k;
  }
};

// One block's part of the surface; vertices on the block's faces appear in both blocks and
// are merged by their grid edge.
struct BlockSurface {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<long long> vertex_edge;         // per vertex: its grid edge's key
  std::vector<long long> vertex_outside_point;  // per vertex: its edge's end outside the union
  std::vector<std::array<int, 3>> triangles;  // into `vertices`
};

class TetrahedraMesher {
 public:
  TetrahedraMesher(const SphereMeshDistance& distance, const Grid& grid) : distance_(distance), grid_(grid) {}

  // Meshes the cells [start, start + size), reading corner values from `values`.
  template <class GridValues>
  void mesh_cells(const std::array<int, 3>& start, const std::array<int, 3>& size, GridValues& values) {
    for (int i = start[0]; i < start[0] + size[0]; ++i)
      for (int j = start[1]; j < start[1] + size[1]; ++j)
        for (int k = start[2]; k < start[2] + size[2]; ++k) {
          std::array<double, 8> corner_value;
          int inside = 0;
          for (int c = 0; c < 8; ++c) {
            corner_value[c] = values(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
            inside += corner_value[c] < 0.0;
          }
          if (inside == 0 || inside == 8) continue;
          mesh_cube({i, j, k}, corner_value);
        }
  }

  // The primitives the next cells' crossings are searched among (see mesh_narrow_band).
  void use(const std::vector<int>& near) { near_ = &near; }

  // Where the next cells' triangles go (one block's surface at a time).
  void start_block(BlockSurface& surface) {
    surface_ = &surface;
    vertex_of_edge_.clear();
  }

 private:
  void mesh_cube(const std::array<int, 3>& cube, const std::array<double, 8>& corner_value) {
    for (const auto& tetrahedron : kTetrahedra) {
      std::array<int, 4> inside, outside;
      int inside_count = 0, outside_count = 0;
      for (int corner : tetrahedron) {
        if (corner_value[corner] < 0.0)
          inside[inside_count++] = corner;
        else
          outside[outside_count++] = corner;
      }
      if (inside_count == 0 || outside_count == 0) continue;
      // Orientation from the grid: the triangle through the midpoints of the cut edges (never
      // degenerate, unlike the crossings themselves) must face from inside to outside corners.
      auto offset = [](int corner) { return Eigen::Vector3d(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1); };
      Eigen::Vector3d outward = Eigen::Vector3d::Zero();
      for (int n = 0; n < outside_count; ++n) outward += offset(outside[n]) / outside_count;
      for (int n = 0; n < inside_count; ++n) outward -= offset(inside[n]) / inside_count;
      auto add_triangle = [&](std::array<std::array<int, 2>, 3> cut_edges) {
        auto midpoint = [&](int n) -> Eigen::Vector3d { return 0.5 * (offset(cut_edges[n][0]) + offset(cut_edges[n][1])); };
        const Eigen::Vector3d normal = (midpoint(1) - midpoint(0)).cross(midpoint(2) - midpoint(0));
        if (normal.dot(outward) < 0.0) std::swap(cut_edges[1], cut_edges[2]);
        std::array<int, 3> corners;
        for (int n = 0; n < 3; ++n) corners[n] = edge_vertex(cube, cut_edges[n][0], cut_edges[n][1], corner_value);
        surface_->triangles.push_back(corners);
      };
      if (inside_count == 1 || outside_count == 1) {
        // One corner cut off: the triangle on its three edges.
        const bool lone_inside = inside_count == 1;
        const int lone = lone_inside ? inside[0] : outside[0];
        const std::array<int, 4>& others = lone_inside ? outside : inside;
        add_triangle({{{lone, others[0]}, {lone, others[1]}, {lone, others[2]}}});
      } else {
        // Two against two: the quad on edges a-c, a-d, b-d, b-c, in this cyclic order.
        const int a = inside[0], b = inside[1], c = outside[0], d = outside[1];
        add_triangle({{{a, c}, {a, d}, {b, d}}});
        add_triangle({{{a, c}, {b, d}, {b, c}}});
      }
    }
  }

  int edge_vertex(const std::array<int, 3>& cube, int corner_a, int corner_b,
                  const std::array<double, 8>& corner_value) {
    // Kuhn edges join corners whose masks nest: key the edge by its lower end and direction.
    const int low = corner_a < corner_b ? corner_a : corner_b, high = corner_a ^ corner_b ^ low;
    const long long key = grid_.point_index(cube[0] + (low & 1), cube[1] + ((low >> 1) & 1),
                                            cube[2] + ((low >> 2) & 1)) * 8 + (high ^ low);
    const auto found = vertex_of_edge_.find(key);
    if (found != vertex_of_edge_.end()) return found->second;
    auto corner_point = [&](int c) {
      return grid_.point(cube[0] + (c & 1), cube[1] + ((c >> 1) & 1), cube[2] + ((c >> 2) & 1));
    };
    const int index = static_cast<int>(surface_->vertices.size());
    // From the lower end always, so that blocks sharing the edge find the same point.
    surface_->vertices.push_back(surface_crossing(corner_point(low), corner_value[low], corner_point(high),
                                                  corner_value[high]));
    surface_->vertex_edge.push_back(key);
    const int outside = corner_value[low] < 0.0 ? high : low;
    surface_->vertex_outside_point.push_back(
        grid_.point_index(cube[0] + (outside & 1), cube[1] + ((outside >> 1) & 1), cube[2] + ((outside >> 2) & 1)));
    vertex_of_edge_.emplace(key, index);
    return index;
  }

  // The zero of the signed distance on segment [a, b] (values of opposite sign at its ends),
  // by regula falsi with the Illinois correction: superlinear, never leaves the bracket.
  Eigen::Vector3d surface_crossing(Eigen::Vector3d a, double value_a, Eigen::Vector3d b, double value_b) const {
    const double tolerance = 1e-5 * grid_.cell;
    Eigen::Vector3d x = a;
    int last_side = 0;
    for (int iteration = 0; iteration < 8; ++iteration) {
      x = a + (value_a / (value_a - value_b)) * (b - a);
      const double value = distance_.signed_distance_among(x, *near_);
      if (std::abs(value) <= tolerance) break;
      if ((value < 0.0) == (value_a < 0.0)) {
        a = x, value_a = value;
        if (last_side == -1) value_b *= 0.5;
        last_side = -1;
      } else {
        b = x, value_b = value;
        if (last_side == 1) value_a *= 0.5;
        last_side = 1;
      }
    }
    return x;
  }

  const SphereMeshDistance& distance_;
  const Grid& grid_;
  const std::vector<int>* near_ = nullptr;
  BlockSurface* surface_ = nullptr;
  std::unordered_map<long long, int> vertex_of_edge_;  // of the current block
};

// Signed distances at the grid points of one block, evaluated on first use.
class BlockValues {
 public:
  BlockValues(const SphereMeshDistance& distance, const Grid& grid) : distance_(distance), grid_(grid) {}

  void reset(const std::array<int, 3>& start, const std::array<int, 3>& size) {
    start_ = start;
    size_ = size;
    values_.assign(static_cast<size_t>(size[0] + 1) * (size[1] + 1) * (size[2] + 1),
                   std::numeric_limits<double>::quiet_NaN());
  }

  // The primitives the next values are evaluated among (see mesh_narrow_band).
  void use(const std::vector<int>& near) { near_ = &near; }

  double operator()(int i, int j, int k) {
    double& value = values_[((i - start_[0]) * (size_[1] + 1) + (j - start_[1])) * (size_[2] + 1) + (k - start_[2])];
    if (std::isnan(value)) value = distance_.signed_distance_among(grid_.point(i, j, k), *near_);
    return value;
  }

 private:
  const SphereMeshDistance& distance_;
  const Grid& grid_;
  std::array<int, 3> start_{}, size_{};
  const std::vector<int>* near_ = nullptr;
  std::vector<double> values_;
};

// Octree descent over the cells [start, start + size): the distance is 1-Lipschitz, so a box
// whose centre is farther from the surface than its half diagonal holds no crossing.
void mesh_narrow_band(const SphereMeshDistance& distance, const Grid& grid, const std::array<int, 3>& start,
                      const std::array<int, 3>& size, BlockValues& values, TetrahedraMesher& mesher) {
  const Eigen::Vector3d half = 0.5 * grid.cell * Eigen::Vector3d(size[0], size[1], size[2]);
  const double reach = half.norm() * (1.0 + 1e-9);
  const double centre_distance = distance.signed_distance(grid.point(start[0], start[1], start[2]) + half, reach);
  if (centre_distance >= reach || centre_distance < -reach) return;
  if (size[0] <= kLeafCells && size[1] <= kLeafCells && size[2] <= kLeafCells) {
    // What the meshing reads is exact among the primitives within two cells of the leaf: the
    // corners' signs, and the values on cut edges, which are no longer than a cube's diagonal
    // (√3 cells) and end inside the union. A corner's value beyond that reach, which only its
    // sign matters for, may differ from the whole search's, but not its sign.
    const std::vector<int> near = distance.primitives_near(
        grid.point(start[0], start[1], start[2]), grid.point(start[0] + size[0], start[1] + size[1], start[2] + size[2]),
        2.0 * grid.cell);
    values.use(near);
    mesher.use(near);
    mesher.mesh_cells(start, size, values);
    return;
  }
  std::array<int, 3> low_size, high_size;
  for (int axis = 0; axis < 3; ++axis) {
    low_size[axis] = size[axis] > kLeafCells ? size[axis] / 2 : size[axis];
    high_size[axis] = size[axis] - low_size[axis];
  }
  for (int child = 0; child < 8; ++child) {
    std::array<int, 3> child_start = start, child_size;
    bool empty = false;
    for (int axis = 0; axis < 3; ++axis) {
      const bool high = (child >> axis) & 1;
      child_size[axis] = high ? high_size[axis] : low_size[axis];
      if (high) child_start[axis] += low_size[axis];
      empty |= child_size[axis] == 0;
    }
    if (!empty) mesh_narrow_band(distance, grid, child_start, child_size, values, mesher);
  }
}

// The blocks' surfaces as one mesh, in block order (so the result does not depend on the
// number of threads), each grid edge's vertex once; `outside_point` per merged vertex.
TriangleMesh merge_block_surfaces(const std::vector<BlockSurface>& surfaces, std::vector<long long>& outside_point) {
  size_t vertex_count = 0, triangle_count = 0;
  for (const BlockSurface& surface : surfaces) {
    vertex_count += surface.vertices.size();
    triangle_count += surface.triangles.size();
  }
  std::unordered_map<long long, int> vertex_of_edge;
  vertex_of_edge.reserve(vertex_count);
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(vertex_count);
  outside_point.clear();
  outside_point.reserve(vertex_count);
  TriangleMesh mesh;
  mesh.triangles.resize(static_cast<Eigen::Index>(triangle_count), 3);
  Eigen::Index next_triangle = 0;
  std::vector<int> merged;
  for (const BlockSurface& surface : surfaces) {
    merged.resize(surface.vertices.size());
    for (size_t v = 0; v < surface.vertices.size(); ++v) {
      const auto [entry, added] = vertex_of_edge.emplace(surface.vertex_edge[v], static_cast<int>(vertices.size()));
      if (added) {
        vertices.push_back(surface.vertices[v]);
        outside_point.push_back(surface.vertex_outside_point[v]);
      }
      merged[v] = entry->second;
    }
    for (const std::array<int, 3>& triangle : surface.triangles) {
      for (int k = 0; k < 3; ++k) mesh.triangles(next_triangle, k) = merged[triangle[k]];
      ++next_triangle;
    }
  }
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t v = 0; v < vertices.size(); ++v) mesh.vertices.row(v) = vertices[v].transpose();
  return mesh;
}

// Per grid point, min(signed distance, cell), evaluated only near the surface: the distance is
// 1-Lipschitz, so a box of points whose centre is farther out than its half diagonal plus a
// cell has every point a cell or more outside, and one deeper in than its half diagonal (the
// distance inside is a lower bound of the depth) is inside throughout.
void fill_clearance(const SphereMeshDistance& distance, const Grid& grid, const std::array<int, 3>& start,
                    const std::array<int, 3>& size, std::vector<float>& clearance) {
  const Eigen::Vector3d half = 0.5 * grid.cell * Eigen::Vector3d(size[0] - 1, size[1] - 1, size[2] - 1);
  const double reach = half.norm() * (1.0 + 1e-9);
  const bool leaf = size[0] <= kLeafCells && size[1] <= kLeafCells && size[2] <= kLeafCells;
  const double centre_distance =
      leaf ? 0.0 : distance.signed_distance(grid.point(start[0], start[1], start[2]) + half, reach + grid.cell);
  const bool outside = centre_distance >= reach + grid.cell, inside = centre_distance < -reach;
  if (leaf || outside || inside) {
    // min(signed distance, cell) is exact among the primitives within a cell of the leaf's points.
    const std::vector<int> near =
        leaf ? distance.primitives_near(grid.point(start[0], start[1], start[2]),
                                        grid.point(start[0] + size[0] - 1, start[1] + size[1] - 1, start[2] + size[2] - 1),
                                        grid.cell)
             : std::vector<int>{};
    for (int i = start[0]; i < start[0] + size[0]; ++i)
      for (int j = start[1]; j < start[1] + size[1]; ++j)
        for (int k = start[2]; k < start[2] + size[2]; ++k) {
          clearance[grid.point_index(i, j, k)] = static_cast<float>(
              outside  ? grid.cell
              : inside ? -grid.cell
                       : distance.signed_distance_among(grid.point(i, j, k), near, grid.cell));
        }
    return;
  }
  for (int child = 0; child < 8; ++child) {
    std::array<int, 3> child_start = start, child_size;
    bool empty = false;
    for (int axis = 0; axis < 3; ++axis) {
      const int low_size = size[axis] > kLeafCells ? size[axis] / 2 : size[axis];
      const bool high = (child >> axis) & 1;
      child_size[axis] = high ? size[axis] - low_size : low_size;
      if (high) child_start[axis] += low_size;
      empty |= child_size[axis] == 0;
    }
    if (!empty) fill_clearance(distance, grid, child_start, child_size, clearance);
  }
}

// Whether the segment from `from` to its grid neighbour `to` (both outside the union, with the
// given clearances) misses the union: sphere tracing, the last stretch covered by `to`'s
// clearance ball. A segment that grazes the surface closer than kGrazing cells, or needs more
// than kTraceSteps steps, counts as blocked.
bool step_is_clear(const SphereMeshDistance& distance, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                   double from_clearance, double to_clearance, double cell) {
  constexpr int kTraceSteps = 24;
  constexpr double kGrazing = 1e-4;
  const Eigen::Vector3d direction = (to - from) / cell;
  double travelled = from_clearance;
  for (int step = 0; step < kTraceSteps; ++step) {
    if (travelled + to_clearance >= cell) return true;
    const double clearance = distance.signed_distance(from + travelled * direction, cell);
    if (clearance < kGrazing * cell) return false;
    travelled += clearance;
  }
  return false;
}

// Per grid point: 1 when a path from the grid's outer layer (a cell and a half outside the
// union) reaches it through the union's exterior. A step between neighbours is taken when
// their clearance balls cover it, or else when tracing it finds it clear, so no wall is crossed
// however thin (a slab whose spheres have radius 0 is a wall of no thickness); gaps narrower
// than about a cell count as closed.
std::vector<char> exterior_grid_points(const SphereMeshDistance& distance, const Grid& grid,
                                       std::vector<float>& clearance) {
  const std::array<int, 3> points = {grid.cells[0] + 1, grid.cells[1] + 1, grid.cells[2] + 1};
  clearance.assign(static_cast<size_t>(points[0]) * points[1] * points[2], 0.0f);
  // Blocks of points (not cells) so that every point is written by one thread.
  std::vector<std::array<int, 3>> block_starts;
  for (int i = 0; i < points[0]; i += kBlockCells)
    for (int j = 0; j < points[1]; j += kBlockCells)
      for (int k = 0; k < points[2]; k += kBlockCells) block_starts.push_back({i, j, k});
#pragma omp parallel for schedule(dynamic)
  for (int block = 0; block < static_cast<int>(block_starts.size()); ++block) {
    const std::array<int, 3>& start = block_starts[block];
    std::array<int, 3> size;
    for (int axis = 0; axis < 3; ++axis) size[axis] = std::min(kBlockCells, points[axis] - start[axis]);
    fill_clearance(distance, grid, start, size, clearance);
  }
  std::vector<char> exterior(clearance.size(), 0);
  std::vector<std::array<int, 3>> frontier = {{0, 0, 0}};
  exterior[grid.point_index(0, 0, 0)] = 1;
  while (!frontier.empty()) {
    const std::array<int, 3> from = frontier.back();
    frontier.pop_back();
    const float from_clearance = clearance[grid.point_index(from[0], from[1], from[2])];
    for (int neighbour = 0; neighbour < 6; ++neighbour) {
      std::array<int, 3> to = from;
      to[neighbour / 2] += neighbour % 2 ? 1 : -1;
      if (to[neighbour / 2] < 0 || to[neighbour / 2] >= points[neighbour / 2]) continue;
      const long long index = grid.point_index(to[0], to[1], to[2]);
      if (exterior[index] || clearance[index] <= 0.0f) continue;
      if (from_clearance + clearance[index] < grid.cell &&
          !step_is_clear(distance, grid.point(from[0], from[1], from[2]), grid.point(to[0], to[1], to[2]),
                         from_clearance, clearance[index], grid.cell))
        continue;
      exterior[index] = 1;
      frontier.push_back(to);
    }
  }
  return exterior;
}

// Per triangle of `mesh`: on an enclosed void or not. A triangle faces the outside ends of its
// vertices' grid edges: one of them reached from outside makes it outer boundary, else one
// clearly outside (a hundredth of a cell) makes it a void wall. Triangles whose ends all touch
// the surface take the answer of the nearest decided triangles across shared vertices
// (breadth first, in index order).
std::vector<bool> enclosed_void_triangles(const TriangleMesh& mesh, const std::vector<long long>& outside_point,
                                          const std::vector<char>& exterior, const std::vector<float>& clearance,
                                          double cell) {
  enum : signed char { kUndecided = -1, kOuter = 0, kVoid = 1 };
  const Eigen::Index triangle_count = mesh.triangles.rows();
  std::vector<signed char> side(triangle_count, kUndecided);
  std::vector<int> decided;
  for (Eigen::Index t = 0; t < triangle_count; ++t) {
    for (int k = 0; k < 3; ++k) {
      const long long point = outside_point[mesh.triangles(t, k)];
      if (exterior[point]) {
        side[t] = kOuter;
        break;
      }
      if (clearance[point] >= 0.01 * cell) side[t] = kVoid;
    }
    if (side[t] != kUndecided) decided.push_back(static_cast<int>(t));
  }
  const MeshAdjacency adjacency = mesh_adjacency(mesh);
  for (size_t next = 0; next < decided.size(); ++next) {
    const int t = decided[next];
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(t, k);
      for (int n = adjacency.triangle_offsets[v]; n < adjacency.triangle_offsets[v + 1]; ++n) {
        const int other = adjacency.vertex_triangles[n];
        if (side[other] != kUndecided) continue;
        side[other] = side[t];
        decided.push_back(other);
      }
    }
  }
  std::vector<bool> on_void(triangle_count);
  for (Eigen::Index t = 0; t < triangle_count; ++t) on_void[t] = side[t] == kVoid;  // undecided: outer
  return on_void;
}

}  // namespace

BoundaryMesh boundary_mesh(const SphereMeshDistance& distance, int resolution, bool mark_enclosed_voids) {
  check_option(kBoundaryResolutionRange, resolution);
  BoundaryMesh result;
  const Eigen::Vector3d extent = distance.bounds_max() - distance.bounds_min();
  if (distance.primitives().empty() || !(extent.maxCoeff() > 0.0)) return result;

  // Pad by more than a cell so that the grid's outer layer is outside the union.
  Grid grid;
  grid.cell = extent.maxCoeff() / resolution;
  grid.origin = distance.bounds_min() - Eigen::Vector3d::Constant(1.5 * grid.cell);
  for (int axis = 0; axis < 3; ++axis) {
    grid.cells[axis] = static_cast<int>(std::ceil(extent[axis] / grid.cell)) + 3;
  }
  result.cell_size = grid.cell;

  std::vector<std::array<int, 3>> block_starts;
  for (int i = 0; i < grid.cells[0]; i += kBlockCells)
    for (int j = 0; j < grid.cells[1]; j += kBlockCells)
      for (int k = 0; k < grid.cells[2]; k += kBlockCells) block_starts.push_back({i, j, k});
  // Blocks are independent: each thread meshes whole blocks into their own surfaces.
  std::vector<BlockSurface> surfaces(block_starts.size());
  // The mesher's tables and the surfaces grow in the region: a failure is kept and rethrown
  // after it (a thread that could not set up still reaches the loop's barrier).
  ParallelExceptions errors;
#pragma omp parallel
  {
    std::optional<TetrahedraMesher> mesher;
    std::optional<BlockValues> values;
    errors.run([&] {
      mesher.emplace(distance, grid);
      values.emplace(distance, grid);
    });
#pragma omp for schedule(dynamic)
    for (int block = 0; block < static_cast<int>(block_starts.size()); ++block) {
      errors.run([&] {
        const std::array<int, 3>& start = block_starts[block];
        std::array<int, 3> size;
        for (int axis = 0; axis < 3; ++axis) size[axis] = std::min(kBlockCells, grid.cells[axis] - start[axis]);
        values->reset(start, size);
        mesher->start_block(surfaces[block]);
        mesh_narrow_band(distance, grid, start, size, *values, *mesher);
      });
    }
  }
  errors.rethrow();
  std::vector<long long> outside_point;
  result.mesh = merge_block_surfaces(surfaces, outside_point);
  if (mark_enclosed_voids) {
    std::vector<float> clearance;
    const std::vector<char> exterior = exterior_grid_points(distance, grid, clearance);
    result.on_enclosed_void = enclosed_void_triangles(result.mesh, outside_point, exterior, clearance, grid.cell);
    result.grid_origin = grid.origin;
    result.grid_cells = grid.cells;
    result.exterior_point = exterior;
  }
  return result;
}

BoundaryMesh boundary_mesh(const SphereMesh& sphere_mesh, int resolution, bool mark_enclosed_voids) {
  return boundary_mesh(SphereMeshDistance(sphere_mesh), resolution, mark_enclosed_voids);
}

bool reaches_exterior(const BoundaryMesh& boundary, const SphereMeshDistance& distance,
                      const Eigen::Vector3d& point) {
  if (boundary.on_enclosed_void.size() != static_cast<size_t>(boundary.mesh.triangles.rows()))
    throw InputError("reaches_exterior needs a boundary mesh with its enclosed voids marked");
  if (boundary.exterior_point.empty()) return false;
  Grid grid;
  grid.origin = boundary.grid_origin;
  grid.cell = boundary.cell_size;
  grid.cells = boundary.grid_cells;
  const double start_clearance = distance.signed_distance(point, grid.cell);
  constexpr int kTraceSteps = 256;
  constexpr double kBlocked = 1e-9;
  if (!(start_clearance >= kBlocked * grid.cell)) return false;
  const Eigen::Vector3d cell_position = (point - grid.origin) / grid.cell;
  std::array<int, 3> low;
  for (int axis = 0; axis < 3; ++axis) {
    // Outside the grid (checked before the conversion, which would overflow far away).
    if (!(cell_position[axis] >= 0.0 && cell_position[axis] < grid.cells[axis])) return false;
    low[axis] = static_cast<int>(std::floor(cell_position[axis]));
  }
  // Sphere tracing toward each reached corner: a step never exceeds the clearance, so it never
  // crosses a surface; a clearance below kBlocked cells, or a trace longer than kTraceSteps,
  // counts as blocked. Starting just off a wall of no thickness is fine: moving away from it,
  // the clearance grows geometrically.
  for (int corner = 0; corner < 8; ++corner) {
    const int i = low[0] + (corner & 1), j = low[1] + ((corner >> 1) & 1), k = low[2] + ((corner >> 2) & 1);
    if (!boundary.exterior_point[grid.point_index(i, j, k)]) continue;
    const Eigen::Vector3d target = grid.point(i, j, k);
    const double length = (target - point).norm();
    const Eigen::Vector3d direction = (target - point) / std::max(length, 1e-300);
    double travelled = 0.0, clearance = start_clearance;
    for (int step = 0; step < kTraceSteps; ++step) {
      if (clearance < kBlocked * grid.cell) break;
      if (travelled + clearance >= length) return true;  // the ball here holds the target
      travelled += clearance;
      clearance = distance.signed_distance(point + travelled * direction, grid.cell);
    }
  }
  return false;
}

TriangleMesh boundary_part(const BoundaryMesh& boundary, bool on_enclosed_void) {
  if (boundary.on_enclosed_void.size() != static_cast<size_t>(boundary.mesh.triangles.rows()))
    throw InputError("boundary_part needs a boundary mesh with its enclosed voids marked");
  std::vector<int> new_index(boundary.mesh.vertices.rows(), -1);
  std::vector<int> kept;
  int vertex_count = 0;
  for (Eigen::Index t = 0; t < boundary.mesh.triangles.rows(); ++t) {
    if (boundary.on_enclosed_void[t] != on_enclosed_void) continue;
    kept.push_back(static_cast<int>(t));
    for (int k = 0; k < 3; ++k) {
      int& index = new_index[boundary.mesh.triangles(t, k)];
      if (index < 0) index = vertex_count++;
    }
  }
  TriangleMesh part;
  part.vertices.resize(vertex_count, 3);
  for (Eigen::Index v = 0; v < boundary.mesh.vertices.rows(); ++v)
    if (new_index[v] >= 0) part.vertices.row(new_index[v]) = boundary.mesh.vertices.row(v);
  part.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t n = 0; n < kept.size(); ++n)
    for (int k = 0; k < 3; ++k) part.triangles(n, k) = new_index[boundary.mesh.triangles(kept[n], k)];
  return part;
}

}  // namespace spheremesh
