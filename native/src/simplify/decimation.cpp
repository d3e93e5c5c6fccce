#include "spheremesh/decimation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "simd/leaf_kernels.h"
#include "simplify/pair_queue.h"
#include "simplify/slot_lists.h"
#include "simplify/sphere_fit.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/option_limits.h"
#include "spheremesh/vertex_quadrics.h"

namespace spheremesh {
namespace {

// Enrichment distances below this would overflow the grid's cell indices. Above it, the pairs
// enrichment adds are bounded, per vertex and in all, which bounds its memory (about 100 bytes
// a pair) and the decimation's time; the usual distances (a few hundredths of the diagonal)
// add tens to a few hundred pairs per vertex on a scanned mesh, within the bound.
constexpr double kSmallestEnrichment = 1e-6;
constexpr size_t kMaxEnrichmentPairsPerVertex = 256;
constexpr size_t kMaxEnrichmentPairs = size_t(1) << 24;

[[noreturn]] void throw_too_many_enrichment_pairs(double enrichment, size_t max_pairs) {
  std::ostringstream message;
  message << "enrichment " << enrichment << " adds more than " << max_pairs << " pairs of vertices (at most "
          << kMaxEnrichmentPairsPerVertex << " per vertex and " << kMaxEnrichmentPairs
          << " in all), too many to decimate; use a smaller distance (typically 0.01 to 0.03)";
  throw InputError(message.str());
}

// A node's cheapest known pairs, sorted by cost: filled by its scans and by the scans of nodes
// made next to it later. Pairs with merged partners are purged. Pairs that did not fit cost at
// least `forgotten_floor`: a remembered pair cheaper than that is the node's best.
struct alignas(64) PairMemory {
  static constexpr int kKept = 8;
  double cost[kKept];
  int partner[kKept];
  int count;
  int queued_partner;  // the partner of the node's queue entry, or -1: beside the pairs, in cache
  double forgotten_floor;
  bool flips_skipped;  // a scan left out pairs that flipped then: rescan before trusting it
};

// Asks for the cache line at `address`. A loop of nothing but __builtin_prefetch calls has no
// effect the optimiser must keep, and GCC deletes it (C++ loops are assumed to do something);
// the empty volatile asm that uses the address keeps it.
inline void prefetch(const void* address) {
  __builtin_prefetch(address);
  asm volatile("" : : "r"(address));
}

// Asks for every cache line of `object`.
template <typename T>
void prefetch_object(const T& object) {
  const char* bytes = reinterpret_cast<const char*>(&object);
  for (size_t offset = 0; offset < sizeof(T); offset += 64) prefetch(bytes + offset);
}

// 1 when a triangle's corners are three distinct nodes' slots, else 0: an int, so that callers
// can count and combine it without a branch.
inline int spans_three_nodes(const std::array<int, 3>& corner) {
  return (corner[0] != corner[1]) & (corner[1] != corner[2]) & (corner[0] != corner[2]);
}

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
  Decimator(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
            const DecimationOptions& options, const Eigen::VectorXd& importance)
      : mesh_(mesh), options_(options), queue_(2 * static_cast<int>(mesh.vertices.rows())) {
    const int n = static_cast<int>(mesh.vertices.rows());
    const int max_nodes = 2 * n;
    leaf_count_ = n;
    // Quadrics, intervals, pair memories and lists by slot: a merged node takes its first
    // child's, so they need #V entries, not 2 #V, and the new node's stay where its child's were
    // just read.
    quadric_ = vertex_quadrics(mesh, adjacency, importance, options.point_pull);
    width_ = vertex_widths(mesh, adjacency);
    slot_width_.resize(n);
    for (int i = 0; i < n; ++i) {
      const WidthIntervals& w = width_[i];
      slot_width_[i] = kernels_.merged_width(w.low.data(), w.high.data(), w.low.data(), w.high.data());
    }
    slot_.resize(max_nodes);
    for (int i = 0; i < n; ++i) slot_[i] = i;
    centre_.resize(max_nodes);
    radius_.assign(max_nodes, 0.0);
    for (int i = 0; i < n; ++i) centre_[i] = mesh.vertices.row(i).transpose();
    slot_centre_.assign(centre_.begin(), centre_.begin() + n);
    merged_.assign(max_nodes, 0);
    memory_.resize(n);
    corner_slots_.resize(mesh.triangles.rows());
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
      for (int k = 0; k < 3; ++k) corner_slots_[t][k] = mesh.triangles(t, k);
    // A merged node's lists are at most its children's together; room for a few more lets most
    // of them stay in the first child's block.
    neighbours_.assign(adjacency.neighbour_offsets, adjacency.neighbours, kListSlack);
    incident_triangles_.assign(adjacency.triangle_offsets, adjacency.vertex_triangles, kListSlack);
    alive_count_ = n;
    node_count_ = n;
  }

  // Neighbourhood enrichment (§3.1): pairs closer than `radius` that share no edge, unless their
  // normals face each other across empty space. A uniform grid keeps it near linear.
  void connect_nearby_vertices(double radius);

  // One entry per alive node. Without flip checks each pair is scored once, for both ends.
  void seed_queue(bool check_flips) {
    if (check_flips) {
      for (int u = 0; u < node_count_; ++u)
        if (!merged_[u]) scan_pairs(u, true);
      return;
    }
    std::vector<std::pair<int, int>> pairs;
    size_t ends = 0;
    for (int u = 0; u < node_count_; ++u)
      if (!merged_[u]) ends += neighbours_of(u).size();
    pairs.reserve(ends / 2);
    for (int u = 0; u < node_count_; ++u) {
      if (merged_[u]) continue;
      forget_pairs(u);
      for (const int v : neighbours_of(u))
        if (v > u) pairs.emplace_back(u, v);
    }
    // Scoring is independent per pair (both cores); remembering is in order (deterministic).
    const int pair_count = static_cast<int>(pairs.size());
    std::vector<double> cost(pair_count);
#pragma omp parallel for schedule(static)
    for (int begin = 0; begin < pair_count; begin += 4) {
      SphereFit fits[4];
      const int count = std::min(4, pair_count - begin);
      fit_pairs(count, [&](int k) { return pairs[begin + k]; }, fits);
      for (int k = 0; k < count; ++k) cost[begin + k] = fits[k].cost;
    }
    // The second ends' memories are scattered: each is asked for a few pairs ahead.
    constexpr size_t kAhead = 8;
    for (size_t p = 0; p < pairs.size(); ++p) {
      if (p + kAhead < pairs.size()) prefetch_object(memory_of(pairs[p + kAhead].second));
      remember_pair(pairs[p].first, cost[p], pairs[p].second);
      remember_pair(pairs[p].second, cost[p], pairs[p].first);
    }
    std::vector<PairQueue::Entry> entries;
    entries.reserve(alive_count_);
    for (int u = 0; u < node_count_; ++u) {
      PairQueue::Entry entry;
      if (!merged_[u] && remembered_best(u, entry)) entries.push_back(entry);
    }
    queue_.assign(entries);
  }

  // Collapses until `target` spheres remain or no pair is left, recording each collapse.
  void run(int target, const ProgressCallback& progress, CollapseHierarchy& record) {
    const int total_work = std::max(1, alive_count_ - target);
    bool allow_flips = !options_.prevent_flips;
    bool rejected_since_seed = false;
    while (alive_count_ > target) {
      if (queue_.empty()) {
        // A node whose pairs all flip a triangle drops out of the queue; its neighbourhood may
        // have changed since. Give every node another chance, and on a second dead end allow
        // flips rather than stop short of the requested count.
        if (!rejected_since_seed) break;
        if (alive_count_ == alive_at_last_seed_) allow_flips = true;
        alive_at_last_seed_ = alive_count_;
        rejected_since_seed = false;
        seed_queue(!allow_flips);
        continue;
      }
      const PairQueue::Entry top = queue_.top();
      const PairQueue::Entry* next_entry = queue_.next_after_top();
      const PairQueue::Entry next = next_entry ? *next_entry : top;
      look_ahead(Lookahead::kBeforeFit, top, next);
      const SphereFit fit = fit_pair(top.node, top.partner);
      if (!allow_flips && flips_a_triangle(top.node, top.partner, fit.sphere.head<3>())) {
        rejected_since_seed = true;
        scan_pairs(top.node, true);
        continue;
      }
      const int w = collapse(top.node, top.partner, fit, record);
      look_ahead(Lookahead::kAfterCollapse, top, next);
      scan_pairs(w, false, true);
      look_ahead(Lookahead::kAfterScan, top, next);
      const int done = leaf_count_ - alive_count_;
      if (progress && done % 1024 == 0 && !progress(std::min(1.0, double(done) / total_work))) {
        throw Cancelled();
      }
    }
  }

 private:
  SphereFit fit_pair(int u, int v) const {
    const int a = slot_[u], b = slot_[v];
    // The merged intervals hold both nodes', so the pair's width is at least the larger of
    // theirs; most fits do not reach that, and need not merge the intervals at all.
    const double floor = kRadiusBoundFactor * std::max(slot_width_[a], slot_width_[b]);
    const auto bound = [&] {
      return kRadiusBoundFactor * kernels_.merged_width(width_[a].low.data(), width_[a].high.data(),
                                                        width_[b].low.data(), width_[b].high.data());
    };
    return fit_sphere_with_bound_floor(quadric_[a] + quadric_[b], floor, bound, slot_centre_[a],
                                       slot_centre_[b]);
  }

  // fit_pair(pair(k)) for k in [0, count), into fits: four at a time through the lane kernel,
  // and one by one for the lanes it leaves (about one in fifteen), which mostly need the
  // pair's intervals: those of a group of pairs are asked for together, so that their misses
  // overlap. Spare lanes repeat the last pair.
  template <typename Pair>
  void fit_pairs(int count, const Pair& pair, SphereFit* fits) const {
    constexpr int kGroup = 16;
    for (int group = 0; group < count; group += kGroup) {
      const int group_end = std::min(count, group + kGroup);
      int left[kGroup];
      int left_count = 0;
      for (int begin = group; begin < group_end; begin += 4) {
        PairFitLanes lanes;
        for (int lane = 0; lane < 4; ++lane) {
          const auto [u, v] = pair(std::min(begin + lane, group_end - 1));
          const int a = slot_[u], b = slot_[v];
          lanes.first_quadric[lane] = quadric_[a].a;
          lanes.second_quadric[lane] = quadric_[b].a;
          lanes.first_centre[lane] = slot_centre_[a].data();
          lanes.second_centre[lane] = slot_centre_[b].data();
          lanes.radius_floor[lane] = kRadiusBoundFactor * std::max(slot_width_[a], slot_width_[b]);
        }
        double spheres[16], costs[4];
        const int settled = kernels_.fit_pairs(lanes, spheres, costs);
        for (int lane = 0; lane < 4 && begin + lane < group_end; ++lane) {
          SphereFit& fit = fits[begin + lane];
          fit.sphere = Eigen::Map<const Eigen::Vector4d>(spheres + 4 * lane);
          fit.cost = costs[lane];
          left[left_count] = begin + lane;
          left_count += !(settled >> lane & 1);
        }
      }
      for (int i = 0; i < left_count; ++i) {
        const auto [u, v] = pair(left[i]);
        prefetch_object(width_[slot_[u]]);
        prefetch_object(width_[slot_[v]]);
      }
      for (int i = 0; i < left_count; ++i) {
        const auto [u, v] = pair(left[i]);
        fits[left[i]] = fit_pair(u, v);
      }
    }
  }

  SlotLists::View neighbours_of(int node) const { return neighbours_[slot_[node]]; }

  // Room for `count` ints outside the pools, valid until the next call.
  int* buffer_for(int count) {
    if (merge_buffer_.size() < size_t(count)) merge_buffer_.resize(2 * size_t(count));
    return merge_buffer_.data();
  }

  // The union of the sorted lists a and b, without the entries for which `drop` holds, into
  // out; returns its size. The steps choose by arithmetic, not by branches: which list is ahead
  // is unpredictable.
  template <typename Drop>
  static int merge_sorted(SlotLists::View a, SlotLists::View b, Drop drop, int* out) {
    const int* i = a.begin();
    const int* j = b.begin();
    int count = 0;
    while (i != a.end() && j != b.end()) {
      const int x = *i, y = *j;
      const int next = x < y ? x : y;
      out[count] = next;
      count += !drop(next);
      i += x <= y;
      j += y <= x;
    }
    const bool a_left = i != a.end();
    for (const int* rest = a_left ? i : j; rest != (a_left ? a.end() : b.end()); ++rest) {
      out[count] = *rest;
      count += !drop(*rest);
    }
    return count;
  }
  PairMemory& memory_of(int node) { return memory_[slot_[node]]; }
  const PairMemory& memory_of(int node) const { return memory_[slot_[node]]; }

  // Scores every pair of u, remembers the cheapest, pushes the best (with `check_flips`, only
  // pairs that flip nothing count; when every pair flips, u waits for a re-seed). New
  // neighbours learn their pair's cost, so that they need not rescan for it.
  void scan_pairs(int u, bool check_flips, bool is_new = false) {
    forget_pairs(u);
    // The partners' data is scattered: ask for all of it at once, so that the cache misses
    // overlap instead of each fit waiting for its own. A new node's was asked for a collapse
    // earlier (prefetch_pair_neighbourhood).
    if (!is_new) {
      for (const int v : neighbours_of(u)) {
        const int b = slot_[v];
        prefetch_object(quadric_[b]);
        prefetch_object(slot_centre_[b]);
        prefetch_object(memory_[b]);
      }
    }
    // All the fits first (they read nothing the bookkeeping writes). A new node's scan can
    // rescan a neighbour, which is not new: each kind has its own buffer.
    const SlotLists::View neighbours = neighbours_of(u);
    std::vector<SphereFit>& fits = scan_fits_[is_new];
    if (fits.size() < size_t(neighbours.size())) fits.resize(2 * size_t(neighbours.size()));
    fit_pairs(neighbours.size(), [&](int k) { return std::pair(u, neighbours.begin()[k]); }, fits.data());
    for (int k = 0; k < neighbours.size(); ++k) {
      const int v = neighbours.begin()[k];
      const SphereFit& fit = fits[k];
      // A new node's pairs are new to its neighbours too, and a neighbour whose entry named one
      // of the merged nodes is re-scored now.
      if (is_new) {
        remember_pair(v, fit.cost, u);
        const int partner = memory_of(v).queued_partner;
        if (partner >= 0 && merged_[partner]) rescore(v);
      }
      if (check_flips && fit.cost < worst_remembered(u) &&
          flips_a_triangle(u, v, fit.sphere.head<3>())) {
        memory_of(u).flips_skipped = true;
        continue;
      }
      remember_pair(u, fit.cost, v);
    }
    push_remembered_best(u);
  }

  void forget_pairs(int u) {
    PairMemory& memory = memory_of(u);
    memory.count = 0;
    memory.forgotten_floor = std::numeric_limits<double>::infinity();
    memory.flips_skipped = false;
  }

  double worst_remembered(int u) const {
    const PairMemory& memory = memory_of(u);
    return memory.count < PairMemory::kKept ? std::numeric_limits<double>::infinity()
                                            : memory.cost[PairMemory::kKept - 1];
  }

  // Drops remembered pairs whose partner has been merged away, keeping the order.
  void purge_merged(int u) {
    PairMemory& memory = memory_of(u);
    int kept = 0;
    for (int i = 0; i < memory.count; ++i) {
      memory.cost[kept] = memory.cost[i];
      memory.partner[kept] = memory.partner[i];
      kept += !merged_[memory.partner[i]];
    }
    memory.count = kept;
  }

  // Keeps (cost, v) among u's cheapest pairs; the first met wins a tie. Merged partners are
  // purged only when room is needed (every reader purges first): the same pairs are kept.
  void remember_pair(int u, double cost, int v) {
    PairMemory& memory = memory_of(u);
    if (memory.count == PairMemory::kKept) purge_merged(u);
    if (memory.count == PairMemory::kKept) {
      const double dropped = std::max(cost, memory.cost[PairMemory::kKept - 1]);
      memory.forgotten_floor = std::min(memory.forgotten_floor, dropped);
      if (!(cost < memory.cost[PairMemory::kKept - 1])) return;
      --memory.count;
    }
    int slot = memory.count++;
    for (; slot > 0 && cost < memory.cost[slot - 1]; --slot) {
      memory.cost[slot] = memory.cost[slot - 1];
      memory.partner[slot] = memory.partner[slot - 1];
    }
    memory.cost[slot] = cost;
    memory.partner[slot] = v;
  }

  // u's queue entry: its cheapest remembered pair, noted in its memory as queued; false if it
  // remembers none.
  bool remembered_best(int u, PairQueue::Entry& entry) {
    PairMemory& memory = memory_of(u);
    memory.queued_partner = memory.count > 0 ? memory.partner[0] : -1;
    entry = {memory.partner[0], u, memory.cost[0]};
    return memory.count > 0;
  }

  void push_remembered_best(int u) {
    PairQueue::Entry entry;
    if (remembered_best(u, entry)) queue_.set(u, entry.cost, entry.partner);
    else queue_.erase(u);
  }

  // u's best partner was merged away: its next best is the cheapest remembered pair still alive
  // (an alive partner is unchanged, so is its cost) if that is cheaper than every forgotten pair;
  // otherwise, rescan.
  void rescore(int u) {
    purge_merged(u);
    const PairMemory& memory = memory_of(u);
    const bool known = memory.count > 0 && memory.cost[0] < memory.forgotten_floor;
    const bool nothing_left = memory.count == 0 && memory.forgotten_floor == std::numeric_limits<double>::infinity();
    if (memory.flips_skipped || !(known || nothing_left)) {
      scan_pairs(u, false);
      return;
    }
    push_remembered_best(u);
  }

  // The collapse loop's one prefetch hook, called between the steps of a collapse. The next
  // collapse is nearly always the next entry's (`next`): its scattered data is asked for a
  // level at a time, each level's addresses read from what the level before asked for, so that
  // every level's loads have a step of work to arrive in. Before the fit, the current pair's
  // neighbours' lists are asked for too (the merge renames entries in them).
  enum class Lookahead { kBeforeFit, kAfterCollapse, kAfterScan };
  void look_ahead(Lookahead step, const PairQueue::Entry& top, const PairQueue::Entry& next) const {
    switch (step) {
      case Lookahead::kBeforeFit:
        prefetch_pair(next.node, next.partner);
        prefetch_neighbour_lists(top.node, top.partner);
        break;
      case Lookahead::kAfterCollapse:
        prefetch_pair_lists(next.node, next.partner);
        break;
      case Lookahead::kAfterScan:
        prefetch_pair_neighbourhood(next.node, next.partner);
        break;
    }
  }

  // What scoring, testing and collapsing u and v reads first: each a load away from the slots.
  void prefetch_pair(int u, int v) const {
    for (const int slot : {slot_[u], slot_[v]}) {
      prefetch_object(quadric_[slot]);
      prefetch_object(width_[slot]);
      prefetch(&slot_centre_[slot]);
      prefetch(&slot_width_[slot]);
      prefetch(neighbours_.header(slot));
      prefetch(incident_triangles_.header(slot));
    }
  }

  // The lists of u and v (their headers asked for by prefetch_pair).
  void prefetch_pair_lists(int u, int v) const {
    for (const int slot : {slot_[u], slot_[v]}) {
      prefetch(neighbours_[slot].begin());
      prefetch(incident_triangles_[slot].begin());
    }
  }

  // What the lists of u and v point to (asked for by prefetch_pair_lists): their triangles'
  // corners, and their neighbours' lists and the data scoring w's pairs reads and writes.
  void prefetch_pair_neighbourhood(int u, int v) const {
    for (const int slot : {slot_[u], slot_[v]}) {
      for (const int t : incident_triangles_[slot]) prefetch(&corner_slots_[t]);
      for (const int x : neighbours_[slot]) {
        const int b = slot_[x];
        prefetch(neighbours_.header(b));
        prefetch_object(quadric_[b]);
        prefetch(&slot_centre_[b]);
        prefetch(&slot_width_[b]);
        prefetch_object(memory_[b]);
      }
    }
  }

  // The lists of u's and v's neighbours, which the merge renames (their headers asked for by
  // prefetch_pair_neighbourhood).
  void prefetch_neighbour_lists(int u, int v) const {
    for (const int slot : {slot_[u], slot_[v]})
      for (const int x : neighbours_[slot]) prefetch(neighbours_[slot_[x]].begin());
  }

  // Would moving u and v to `centre` turn a surviving triangle of the complex over?
  bool flips_a_triangle(int u, int v, const Eigen::Vector3d& centre) {
    const int a = slot_[u], b = slot_[v];
    // First the triangles that keep an orientation, as (moving, next, previous) corner slots:
    // not one that has degenerated, nor one that holds both and becomes an edge. Which they are
    // is unpredictable, so they are gathered by arithmetic, and the tests that follow do not
    // branch on it.
    const SlotLists::View of_a = incident_triangles_[a], of_b = incident_triangles_[b];
    if (flip_candidates_.size() < size_t(of_a.size() + of_b.size()))
      flip_candidates_.resize(2 * size_t(of_a.size() + of_b.size()));
    int count = 0;
    for (const auto& [own, other, list] : {std::tuple(a, b, of_a), std::tuple(b, a, of_b)}) {
      for (const int t : list) {
        const std::array<int, 3>& corner = corner_slots_[t];
        const int moving = (corner[1] == own) + 2 * (corner[2] == own);
        const int ring[5] = {corner[0], corner[1], corner[2], corner[0], corner[1]};
        flip_candidates_[count] = {ring[moving], ring[moving + 1], ring[moving + 2]};
        count += spans_three_nodes(corner) & (corner[0] != other) & (corner[1] != other) &
                 (corner[2] != other) & (ring[moving] == own);
      }
    }
    for (int i = 0; i < count; ++i) {
      const std::array<int, 3>& corner = flip_candidates_[i];
      const Eigen::Vector3d& c = slot_centre_[corner[0]];
      const Eigen::Vector3d& p = slot_centre_[corner[1]];
      const Eigen::Vector3d& q = slot_centre_[corner[2]];
      const Eigen::Vector3d before = (p - c).cross(q - c);
      const Eigen::Vector3d after = (p - centre).cross(q - centre);
      if (before.dot(after) < 0.0) return true;
    }
    return false;
  }

  int collapse(int u, int v, const SphereFit& fit, CollapseHierarchy& record) {
    const int w = node_count_++;
    const int slot = slot_[w] = slot_[u];
    quadric_[slot] += quadric_[slot_[v]];
    slot_width_[slot] = kernels_.merge_intervals(width_[slot].low.data(), width_[slot].high.data(),
                                                 width_[slot_[v]].low.data(), width_[slot_[v]].high.data());
    centre_[w] = slot_centre_[slot] = fit.sphere.head<3>();
    radius_[w] = fit.sphere[3];
    merged_[u] = merged_[v] = 1;
    queue_.erase(v);
    queue_.hand_over(u, w);  // w's own entry is set by its scan, next
    --alive_count_;
    record.children.push_back({u, v});
    record.collapse_cost.push_back(fit.cost);

    // Neighbours of w: those of u and v, renamed in each neighbour's own list. Lists stay
    // sorted (w is the largest id yet), so w's is a merge, into u's slot (w's now).
    const int v_slot = slot_[v];
    const auto is_u_or_v = [u, v](int x) { return (x == u) | (x == v); };
    const SlotLists::View nu = neighbours_[slot], nv = neighbours_[v_slot];
    int* merged = buffer_for(nu.size() + nv.size());
    const int count = merge_sorted(nu, nv, is_u_or_v, merged);
    neighbours_.replace(slot, merged, count);
    neighbours_.clear(v_slot);
    // (Their headers and entries were asked for a collapse earlier, and at this one's start.)
    for (int i = 0; i < count; ++i) neighbours_.drop_and_append(slot_[merged[i]], is_u_or_v, w);
    // Triangles of w: those of u and v, with v's slot renamed to w's (u's), that still span
    // three nodes. One that held both u and v degenerates, so none is kept twice.
    const SlotLists::View tu = incident_triangles_[slot], tv = incident_triangles_[v_slot];
    int* triangles = buffer_for(tu.size() + tv.size());
    int kept = 0;
    for (const SlotLists::View list : {tu, tv}) {
      for (const int t : list) {
        std::array<int, 3>& corner = corner_slots_[t];
        for (int& corner_slot : corner) corner_slot = corner_slot == v_slot ? slot : corner_slot;
        triangles[kept] = t;
        kept += spans_three_nodes(corner);
      }
    }
    incident_triangles_.replace(slot, triangles, kept);
    incident_triangles_.clear(v_slot);
    return w;
  }

 public:
  const TriangleMesh& mesh_;
  const DecimationOptions& options_;
  int leaf_count_ = 0;
  int node_count_ = 0;
  int alive_count_ = 0;
  int alive_at_last_seed_ = -1;
  std::vector<int> slot_;  // per node: where its quadric and intervals are
  std::vector<SphereQuadric> quadric_;
  std::vector<WidthIntervals> width_;
  std::vector<double> slot_width_;  // by slot: the width of width_'s intervals
  std::vector<Eigen::Vector3d> centre_;       // per node (the output)
  std::vector<Eigen::Vector3d> slot_centre_;  // by slot: the alive nodes', beside their quadrics
  std::vector<double> radius_;
  std::vector<char> merged_;  // per node: 1 once merged into another (record.children says which)
  std::vector<PairMemory> memory_;  // by slot (a merged node's is never read again)
  static constexpr int kListSlack = 4;
  SlotLists neighbours_;  // by slot, sorted
  std::vector<int> merge_buffer_;  // a collapse's merged lists, built outside the pools
  std::vector<std::array<int, 3>> flip_candidates_;  // the flip test's triangles
  std::vector<SphereFit> scan_fits_[2];  // a scan's pair fits, by whether its node is new
  const LeafKernels& kernels_ = leaf_kernels();
  SlotLists incident_triangles_;  // by slot: mesh triangles spanning 3 nodes
  // Per mesh triangle: the slots of the nodes its corners belong to now (kept while it spans
  // three nodes; alive nodes have distinct slots).
  std::vector<std::array<int, 3>> corner_slots_;
  PairQueue queue_;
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
  const size_t max_pairs = std::min(kMaxEnrichmentPairsPerVertex * static_cast<size_t>(n), kMaxEnrichmentPairs);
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
            if (pairs.size() >= max_pairs) throw_too_many_enrichment_pairs(radius, max_pairs);
            pairs.emplace_back(u, v);
          }
        }
  }
  std::vector<std::vector<int>> lists(n);
  for (int u = 0; u < n; ++u) lists[u].assign(neighbours_[u].begin(), neighbours_[u].end());
  for (const auto& [u, v] : pairs) {
    lists[u].push_back(v);
    lists[v].push_back(u);
  }
  std::vector<int> offsets(1, 0), values;
  for (std::vector<int>& list : lists) {
    // Hash collisions can list a pair twice.
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    values.insert(values.end(), list.begin(), list.end());
    offsets.push_back(static_cast<int>(values.size()));
  }
  neighbours_.assign(offsets, values, kListSlack);
}

}  // namespace

CollapseHierarchy build_hierarchy(const TriangleMesh& prepared_mesh,
                                  const DecimationOptions& options,
                                  const ProgressCallback& progress) {
  validate_mesh(prepared_mesh);
  if (prepared_mesh.triangles.rows() == 0) throw InputError("the mesh has no triangles");
  check_option(kSigmaRange, options.sigma);
  check_option(kEnrichmentRange, options.enrichment);
  if (options.enrichment > 0.0 && options.enrichment < kSmallestEnrichment)
    throw InputError("enrichment must be 0 (off) or at least 1e-06");
  check_option(kPointPullRange, options.point_pull);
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
  const MeshAdjacency adjacency = mesh_adjacency(unit);
  record.importance = importance_kernel(unit, adjacency, options.sigma);

  Decimator decimator(unit, adjacency, options, record.importance);
  if (options.enrichment > 0.0) decimator.connect_nearby_vertices(options.enrichment);
  decimator.seed_queue(false);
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
