#include "spheremesh/hierarchy_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "spheremesh/errors.h"
#include "spheremesh/option_limits.h"

namespace spheremesh {
namespace {

constexpr char kMagic[8] = {'S', 'P', 'H', 'M', 'H', 'I', 'E', '1'};

class Writer {
 public:
  template <typename T>
  void value(const T& v) {
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void array(const T* data, size_t count) {
    value<uint64_t>(count);
    bytes_.append(reinterpret_cast<const char*>(data), count * sizeof(T));
  }
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T value() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <typename T>
  std::vector<T> array() {
    const uint64_t count = value<uint64_t>();
    if (count > (bytes_.size() - offset_) / sizeof(T)) throw InputError("hierarchy data is truncated");
    std::vector<T> v(count);
    take(v.data(), count * sizeof(T));
    return v;
  }
  void take(void* out, size_t size) {
    if (size > bytes_.size() - offset_) throw InputError("hierarchy data is truncated");
    if (size == 0) return;  // an empty array's data() may be null, which memcpy must not get
    std::memcpy(out, bytes_.data() + offset_, size);
    offset_ += size;
  }

 private:
  const std::string& bytes_;
  size_t offset_ = 0;
};

}  // namespace

std::string serialize_hierarchy(const CollapseHierarchy& h, const std::vector<int>& prepared_vertex) {
  Writer w;
  w.bytes_.append(kMagic, sizeof(kMagic));
  w.value(h.options.sigma);
  w.value(h.options.enrichment);
  w.value(h.options.point_pull);
  w.value<int32_t>(h.options.prevent_flips);
  w.value<int32_t>(h.options.target_spheres);
  w.value(h.normalization.centre.x());
  w.value(h.normalization.centre.y());
  w.value(h.normalization.centre.z());
  w.value(h.normalization.scale);
  w.value<int32_t>(h.leaf_count);
  w.array(h.mesh.vertices.data(), h.mesh.vertices.size());
  w.array(h.mesh.triangles.data(), h.mesh.triangles.size());
  w.array(h.importance.data(), h.importance.size());
  w.array(h.children.data(), h.children.size());
  w.array(h.collapse_cost.data(), h.collapse_cost.size());
  w.array(h.node_spheres.data(), h.node_spheres.size());
  w.array(prepared_vertex.data(), prepared_vertex.size());
  return w.bytes_;
}

CollapseHierarchy deserialize_hierarchy(const std::string& bytes, std::vector<int>& prepared_vertex) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw InputError("not a sphere-mesh hierarchy (or one of another version)");
  }
  Reader r(bytes);
  char magic[sizeof(kMagic)];
  r.take(magic, sizeof(magic));
  CollapseHierarchy h;
  h.options.sigma = r.value<double>();
  h.options.enrichment = r.value<double>();
  h.options.point_pull = r.value<double>();
  h.options.prevent_flips = r.value<int32_t>() != 0;
  h.options.target_spheres = r.value<int32_t>();
  const double cx = r.value<double>(), cy = r.value<double>(), cz = r.value<double>();
  h.normalization.centre = Eigen::Vector3d(cx, cy, cz);
  h.normalization.scale = r.value<double>();
  h.leaf_count = r.value<int32_t>();
  const auto vertices = r.array<double>();
  const auto triangles = r.array<int>();
  const auto importance = r.array<double>();
  h.children = r.array<std::array<int, 2>>();
  h.collapse_cost = r.array<double>();
  const auto spheres = r.array<double>();
  prepared_vertex = r.array<int>();

  const size_t n = static_cast<size_t>(h.leaf_count);
  const size_t nodes = n + h.children.size();
  if (h.leaf_count < 1 || vertices.size() != 3 * n || triangles.size() % 3 != 0 ||
      importance.size() != n || h.collapse_cost.size() != h.children.size() ||
      spheres.size() != 4 * nodes || h.children.size() >= n) {
    throw InputError("hierarchy data is inconsistent");
  }
  const auto finite_and_not_negative = [](const auto& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v) && v >= 0.0; });
  };
  const std::array<double, 3> options = {h.options.sigma, h.options.enrichment, h.options.point_pull};
  if (!finite_and_not_negative(options) || h.options.target_spheres < 0 || !h.normalization.centre.allFinite() ||
      !(std::isfinite(h.normalization.scale) && h.normalization.scale > 0.0) || !finite_and_not_negative(importance) ||
      !std::all_of(spheres.begin(), spheres.end(), [](double v) { return std::isfinite(v); }) ||
      std::any_of(h.collapse_cost.begin(), h.collapse_cost.end(), [](double v) { return std::isnan(v); })) {
    throw InputError("hierarchy data holds an option, a scale, an importance or a sphere that is not a valid number");
  }
  // The decimation's documented ranges (option_limits.h): a refit with a point pull of 1e228
  // overflows.
  check_option(kSigmaRange, h.options.sigma);
  check_option(kEnrichmentRange, h.options.enrichment);
  check_option(kPointPullRange, h.options.point_pull);
  for (const double k : importance) check_option(kImportanceRange, k);
  h.mesh.vertices = Eigen::Map<const Vertices>(vertices.data(), n, 3);
  if ((h.mesh.vertices.rowwise() - h.normalization.centre.transpose()).cwiseAbs().maxCoeff() >
      kFrameReach * h.normalization.scale) {
    throw InputError("hierarchy data holds a vertex more than " + std::to_string(static_cast<long long>(kFrameReach)) +
                     " bounding-box diagonals from its frame");
  }
  h.mesh.triangles = Eigen::Map<const Triangles>(triangles.data(), triangles.size() / 3, 3);
  validate_mesh(h.mesh);
  h.importance = Eigen::Map<const Eigen::VectorXd>(importance.data(), n);
  h.node_spheres = Eigen::Map<const Spheres>(spheres.data(), nodes, 4);
  if ((h.node_spheres.col(3).array() < 0.0).any()) throw InputError("hierarchy data holds a negative radius");
  h.parent.assign(nodes, -1);
  for (size_t k = 0; k < h.children.size(); ++k) {
    for (const int child : h.children[k]) {
      if (child < 0 || static_cast<size_t>(child) >= n + k || h.parent[child] != -1) {
        throw InputError("hierarchy data is inconsistent");
      }
      h.parent[child] = static_cast<int>(n + k);
    }
  }
  for (const int p : prepared_vertex) {
    if (p < -1 || p >= h.leaf_count) throw InputError("hierarchy data is inconsistent");
  }
  return h;
}

}  // namespace spheremesh
