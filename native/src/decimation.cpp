#include "spheremesh/decimation.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <vector>

#include "spheremesh/errors.h"
#include "spheremesh/sphere_fit.h"
#include "spheremesh/vertex_quadrics.h"

namespace spheremesh {
namespace {

// A candidate pair in the queue. Nodes are never reused (a collapse makes a new node), so an
// entry is stale exactly when one of its nodes has been merged away: no float comparison.
struct Candidate {
  double cost;
  int u, v;
  bool operator>(const Candidate& o) const {
    // Ties broken by ids so that the order, and so the hierarchy, is deterministic.
    return cost != o.cost ? cost > o.cost : (u != o.u ? u > o.u : v > o.v);
  }
};
using CandidateQueue = std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>>;

Normalization normalization_of(const Vertices& vertices) {
  Normalization n;
  const Eigen::Vector3d low = vertices.colwise().minCoeff().transpose();
  const Eigen::Vector3d high = vertices.colwise().maxCoeff().transpose();
  n.centre = 0.5 * (low + high);
  const double diagonal = (high - low).norm();
  n.scale = diagonal > 0.0 ? diagonal : 1.0;
  return n;
}

// Everything the collapse loop touches, sized once for all 2n - 1 possible nodes.
class Decimator {
 public:
  Decimator(const TriangleMesh& mesh, const DecimationOptions& options,
            const Eigen::VectorXd& importance)
      : mesh_(mesh), options_(options) {
    const int n = static_cast<int>(mesh.vertices.rows());
    const int max_nodes = 2 * n;
    leaf_count_ = n;
    quadric_ = vertex_quadrics(mesh, importance, options.point_pull);
    quadric_.resize(max_nodes);
    width_ = vertex_widths(mesh);
    width_.resize(max_nodes);
    centre_.resize(max_nodes);
    radius_.assign(max_nodes, 0.0);
    for (int i = 0; i < n; ++i) centre_[i] = mesh.vertices.row(i).transpose();
    merged_into_.assign(max_nodes, -1);
    neighbours_.resize(max_nodes);
    incident_triangles_.resize(max_nodes);
    alive_count_ = n;
    node_count_ = n;
  }

  void connect_mesh_edges() {
    for (Eigen::Index t = 0; t < mesh_.triangles.rows(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const int a = mesh_.triangles(t, k), b = mesh_.triangles(t, (k + 1) % 3);
        neighbours_[a].push_back(b);
        neighbours_[b].push_back(a);
        incident_triangles_[a].push_back(static_cast<int>(t));
      }
    }
    for (auto& list : neighbours_) sort_unique(list);
  }

  // Neighbourhood enrichment (§3.1): pairs closer than `radius` that share no edge, unless their
  // normals face each other across empty space. A uniform grid keeps it near linear.
  void connect_nearby_vertices(double radius);

  void seed_queue() {
    for (int u = 0; u < node_count_; ++u) {
      if (merged_into_[u] >= 0) continue;
      for (const int v : neighbours_[u])
        if (u < v) push_candidate(u, v);
    }
  }

  // Collapses until `target` spheres remain or no pair is left, recording each collapse.
  void run(int target, const ProgressCallback& progress, CollapseHierarchy& record) {
    const int total_work = std::max(1, alive_count_ - target);
    bool allow_flips = !options_.prevent_flips;
    int rejected_since_seed = 0;
    while (alive_count_ > target) {
      if (queue_.empty()) {
        // Pairs rejected for flipping are not re-scored when their neighbourhood changes;
        // give every remaining pair another chance, and on a second dead end, allow flips
        // rather than stop short of the requested count.
        if (rejected_since_seed == 0) break;
        const int before = alive_count_;
        rejected_since_seed = 0;
        seed_queue();
        if (queue_.empty()) break;
        if (before == last_seed_alive_count_) allow_flips = true;
        last_seed_alive_count_ = before;
        continue;
      }
      const Candidate top = queue_.top();
      queue_.pop();
      if (merged_into_[top.u] >= 0 || merged_into_[top.v] >= 0) continue;  // stale
      const SphereFit fit = fit_pair(top.u, top.v);
      if (!allow_flips && flips_a_triangle(top.u, top.v, fit.sphere.head<3>())) {
        ++rejected_since_seed;
        continue;
      }
      collapse(top.u, top.v, fit, record);
      const int done = leaf_count_ - alive_count_;
      if (progress && done % 1024 == 0 && !progress(std::min(1.0, double(done) / total_work))) {
        throw Cancelled();
      }
    }
  }

 private:
  static void sort_unique(std::vector<int>& list) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }

  int find(int node) {
    // Path halving over merged_into_: the current node a vertex (or old node) belongs to.
    while (merged_into_[node] >= 0) {
      const int next = merged_into_[node];
      if (merged_into_[next] >= 0) merged_into_[node] = merged_into_[next];
      node = merged_into_[node];
    }
    return node;
  }

  SphereFit fit_pair(int u, int v) const {
    const SphereQuadric q = quadric_[u] + quadric_[v];
    WidthIntervals w = width_[u];
    w.merge(width_[v]);
    return fit_sphere(q, kRadiusBoundFactor * w.width(), centre_[u], centre_[v]);
  }

  void push_candidate(int u, int v) {
    const SphereFit fit = fit_pair(u, v);
    queue_.push({fit.cost, std::min(u, v), std::max(u, v)});
  }

  // Would moving u and v to `centre` turn a surviving triangle of the complex over?
  bool flips_a_triangle(int u, int v, const Eigen::Vector3d& centre) {
    for (const int node : {u, v}) {
      for (const int t : incident_triangles_[node]) {
        int corner[3];
        for (int k = 0; k < 3; ++k) corner[k] = find(mesh_.triangles(t, k));
        if (corner[0] == corner[1] || corner[1] == corner[2] || corner[0] == corner[2]) continue;
        int moving = -1, staying = 0;
        for (int k = 0; k < 3; ++k) {
          if (corner[k] == u || corner[k] == v) {
            if (moving >= 0) staying = -1;  // holds both: it degenerates into an edge
            moving = k;
          }
        }
        if (staying < 0 || moving < 0) continue;
        const Eigen::Vector3d& a = centre_[corner[(moving + 1) % 3]];
        const Eigen::Vector3d& b = centre_[corner[(moving + 2) % 3]];
        const Eigen::Vector3d before = (a - centre_[corner[moving]]).cross(b - centre_[corner[moving]]);
        const Eigen::Vector3d after = (a - centre).cross(b - centre);
        if (before.dot(after) < 0.0) return true;
      }
    }
    return false;
  }

  void collapse(int u, int v, const SphereFit& fit, CollapseHierarchy& record) {
    const int w = node_count_++;
    quadric_[w] = quadric_[u] + quadric_[v];
    width_[w] = width_[u];
    width_[w].merge(width_[v]);
    centre_[w] = fit.sphere.head<3>();
    radius_[w] = fit.sphere[3];
    merged_into_[u] = merged_into_[v] = w;
    --alive_count_;
    record.children.push_back({u, v});
    record.collapse_cost.push_back(fit.cost);

    // Neighbours of w: those of u and v, renamed in each neighbour's own list.
    std::vector<int>& nw = neighbours_[w];
    nw = std::move(neighbours_[u]);
    nw.insert(nw.end(), neighbours_[v].begin(), neighbours_[v].end());
    std::vector<int>().swap(neighbours_[v]);
    sort_unique(nw);
    nw.erase(std::remove_if(nw.begin(), nw.end(), [&](int x) { return x == u || x == v; }), nw.end());
    for (const int x : nw) {
      std::vector<int>& nx = neighbours_[x];
      nx.erase(std::remove_if(nx.begin(), nx.end(), [&](int y) { return y == u || y == v; }), nx.end());
      nx.push_back(w);
    }
    // Triangles of w: those of u and v that still span three nodes.
    std::vector<int>& tw = incident_triangles_[w];
    tw = std::move(incident_triangles_[u]);
    tw.insert(tw.end(), incident_triangles_[v].begin(), incident_triangles_[v].end());
    std::vector<int>().swap(incident_triangles_[v]);
    tw.erase(std::remove_if(tw.begin(), tw.end(), [&](int t) {
               const int a = find(mesh_.triangles(t, 0)), b = find(mesh_.triangles(t, 1)),
                         c = find(mesh_.triangles(t, 2));
               return a == b || b == c || a == c;
             }), tw.end());
    sort_unique(tw);
    for (const int x : nw) push_candidate(w, x);
  }

 public:
  const TriangleMesh& mesh_;
  const DecimationOptions& options_;
  int leaf_count_ = 0;
  int node_count_ = 0;
  int alive_count_ = 0;
  int last_seed_alive_count_ = -1;
  std::vector<SphereQuadric> quadric_;
  std::vector<WidthIntervals> width_;
  std::vector<Eigen::Vector3d> centre_;
  std::vector<double> radius_;
  std::vector<int> merged_into_;  // per node: the node it was merged into, -1 while alive
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::vector<int>> incident_triangles_;  // mesh triangles spanning 3 nodes
  CandidateQueue queue_;
};

void Decimator::connect_nearby_vertices(double radius) {
  const int n = leaf_count_;
  Vertices normals = Vertices::Zero(n, 3);
  for (Eigen::Index t = 0; t < mesh_.triangles.rows(); ++t) {
    const Eigen::RowVector3d a = mesh_.vertices.row(mesh_.triangles(t, 0));
    const Eigen::RowVector3d area_normal =
        (mesh_.vertices.row(mesh_.triangles(t, 1)) - a).cross(mesh_.vertices.row(mesh_.triangles(t, 2)) - a);
    for (int k = 0; k < 3; ++k) normals.row(mesh_.triangles(t, k)) += area_normal;
  }
  // Vertices sorted by grid cell; a cell's members are a contiguous run.
  const Eigen::RowVector3d low = mesh_.vertices.colwise().minCoeff();
  auto cell_of = [&](int i) {
    const Eigen::RowVector3d c = ((mesh_.vertices.row(i) - low) / radius).array().floor();
    return Eigen::Vector3i(int(c[0]), int(c[1]), int(c[2]));
  };
  auto key = [](const Eigen::Vector3i& c) {
    return (int64_t(c[0]) * 73856093) ^ (int64_t(c[1]) * 19349663) ^ (int64_t(c[2]) * 83492791);
  };
  std::vector<std::pair<int64_t, int>> sorted(n);
  for (int i = 0; i < n; ++i) sorted[i] = {key(cell_of(i)), i};
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<int, int>> pairs;
  const double radius2 = radius * radius;
  for (int u = 0; u < n; ++u) {
    const Eigen::Vector3i cu = cell_of(u);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int64_t k = key(cu + Eigen::Vector3i(dx, dy, dz));
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(k, -1));
          for (; it != sorted.end() && it->first == k; ++it) {
            const int v = it->second;
            if (v <= u) continue;
            const Eigen::RowVector3d d = mesh_.vertices.row(v) - mesh_.vertices.row(u);
            if (d.squaredNorm() >= radius2) continue;
            if (normals.row(u).dot(d) > 0.0 && normals.row(v).dot(-d) > 0.0) continue;
            if (std::binary_search(neighbours_[u].begin(), neighbours_[u].end(), v)) continue;
            pairs.emplace_back(u, v);
          }
        }
  }
  for (const auto& [u, v] : pairs) {
    neighbours_[u].push_back(v);
    neighbours_[v].push_back(u);
  }
  // Hash collisions can list a pair twice.
  for (auto& list : neighbours_) sort_unique(list);
}

}  // namespace

CollapseHierarchy build_hierarchy(const TriangleMesh& prepared_mesh,
                                  const DecimationOptions& options,
                                  const ProgressCallback& progress) {
  validate_mesh(prepared_mesh);
  if (prepared_mesh.triangles.rows() == 0) throw InputError("the mesh has no triangles");
  if (!(options.sigma >= 0.0) || !std::isfinite(options.sigma))
    throw InputError("sigma must be a finite number >= 0");
  if (!(options.enrichment >= 0.0) || !(options.enrichment < 1.0))
    throw InputError("enrichment must be in [0, 1) (a fraction of the bounding-box diagonal)");
  if (!(options.point_pull >= 0.0) || !std::isfinite(options.point_pull))
    throw InputError("point_pull must be a finite number >= 0");
  const int n = static_cast<int>(prepared_mesh.vertices.rows());
  if (options.target_spheres < 0 || options.target_spheres > n)
    throw InputError("target_spheres must be in [0, " + std::to_string(n) + "]");

  CollapseHierarchy record;
  record.options = options;
  record.normalization = normalization_of(prepared_mesh.vertices);
  record.mesh = prepared_mesh;
  record.leaf_count = n;
  // Work in the unit-diagonal box: every tolerance below is then relative to the model.
  TriangleMesh unit;
  unit.vertices = (prepared_mesh.vertices.rowwise() - record.normalization.centre.transpose()) /
                  record.normalization.scale;
  unit.triangles = prepared_mesh.triangles;
  record.importance = importance_kernel(unit, options.sigma);

  Decimator decimator(unit, options, record.importance);
  decimator.connect_mesh_edges();
  if (options.enrichment > 0.0) decimator.connect_nearby_vertices(options.enrichment);
  decimator.seed_queue();
  record.children.reserve(n);
  record.collapse_cost.reserve(n);
  decimator.run(options.target_spheres, progress, record);

  const int nodes = record.node_count();
  record.parent.assign(nodes, -1);
  record.node_spheres.resize(nodes, 4);
  for (int k = 0; k < record.collapse_count(); ++k) {
    for (const int child : record.children[k]) record.parent[child] = n + k;
  }
  for (int node = 0; node < nodes; ++node) {
    const Eigen::Vector3d centre =
        decimator.centre_[node] * record.normalization.scale + record.normalization.centre;
    record.node_spheres.row(node) << centre.x(), centre.y(), centre.z(),
        decimator.radius_[node] * record.normalization.scale;
  }
  if (progress && !progress(1.0)) throw Cancelled();
  return record;
}

}  // namespace spheremesh
