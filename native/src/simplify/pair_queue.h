#pragma once
// The decimation's priority queue of candidate pairs (simplify/decimation.cpp). Private to the
// library.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace spheremesh {

// The queue holds one entry per node that has a pair: its cheapest pair when the entry was set.
// Costs of a node's other pairs are at least that, and pairs with a node made later are covered
// by the new node's own entry. When a node is merged, every node whose entry names it is a
// neighbour of the new node and is re-scored then, so every entry names two alive nodes and
// their pair's exact cost (an alive pair's cost never changes): nothing in the queue is stale.
//
// Re-scoring is cheap: a pair's cost changes only when one of its nodes is merged away, so each
// node remembers its few cheapest pairs (including those with nodes made since its scan) and
// only rescans all its neighbours when none of the remembered ones is known to be its best.
//
// A 4-ary heap, indexed by node so that an entry is changed or removed in place; ties are broken
// by node id, so that the order, and so the hierarchy, is deterministic.
class PairQueue {
 public:
  // Laid out so that its 16 bytes, read as one unsigned 128-bit integer, order entries by cost
  // and then node: a cost >= 0 orders as its bits do, and the partner, below the node, never
  // decides (a node has one entry).
  struct Entry {
    int partner, node;
    double cost;
  };

  // At most one entry per alive node, so nodes / 2 + 1 entries. Entry 0 sits 16 bytes before
  // a cache line, so that the four children of every entry share one line.
  explicit PairQueue(int nodes) : position_(nodes, -1), storage_(nodes / 2 + 1 + 4) {
    heap_ = storage_.data();
    while (reinterpret_cast<std::uintptr_t>(heap_ + 1) % 64 != 0) ++heap_;
  }
  PairQueue(const PairQueue&) = delete;  // heap_ points into storage_
  PairQueue& operator=(const PairQueue&) = delete;
  bool empty() const { return size_ == 0; }
  const Entry& top() const { return heap_[0]; }
  // The entry that will be on top once the top's pair has been merged, if no entry made by the
  // merge is cheaper (the top's partner's entry, usually the same pair, goes too), or null.
  const Entry* next_after_top() const {
    const int size = size_;
    const int partner = heap_[0].partner;
    int best = -1;
    auto consider = [&](int i) {
      if (i < size && heap_[i].node != partner && (best < 0 || before(heap_[i], heap_[best]))) best = i;
    };
    int second = -1;
    for (int c = 1; c < std::min(5, size); ++c)
      if (second < 0 || before(heap_[c], heap_[second])) second = c;
    if (second < 0) return nullptr;
    for (int c = 1; c < 5; ++c) consider(c);
    if (heap_[second].node == partner)
      for (int c = 4 * second + 1; c < 4 * second + 5; ++c) consider(c);
    return best < 0 ? nullptr : &heap_[best];
  }

  void set(int node, double cost, int partner) {
    const int i = position_[node] < 0 ? size_++ : position_[node];
    restore(i, keyed(partner, node, cost));
  }

  // `to` takes over from's entry (same cost and partner), as if from's were erased and to's
  // set: one sift instead of two. Only down: to's id, the tie-breaker, is the larger.
  void hand_over(int from, int to) {
    const int i = position_[from];
    if (i < 0) return;
    position_[from] = -1;
    Entry entry = heap_[i];
    entry.node = to;
    sift_down(i, entry);
  }

  // Makes `entries` (one per node) the queue's contents in linear time (Floyd's construction).
  // The pops come in the same order as after setting them one by one: no two entries tie.
  void assign(const std::vector<Entry>& entries) {
    for (int i = 0; i < size_; ++i) position_[heap_[i].node] = -1;
    size_ = static_cast<int>(entries.size());
    for (int i = 0; i < size_; ++i) place(i, keyed(entries[i].partner, entries[i].node, entries[i].cost));
    for (int i = (size_ - 2) / 4; i >= 0 && size_ > 1; --i) {
      const Entry entry = heap_[i];
      sift_down(i, entry);
    }
  }

  void erase(int node) {
    const int i = position_[node];
    if (i < 0) return;
    position_[node] = -1;
    const Entry last = heap_[--size_];
    if (i != size_) restore(i, last);
  }

 private:
  using Key = unsigned __int128;
  static_assert(sizeof(Entry) == sizeof(Key), "an entry is read as one key");
  static Key key(const Entry& entry) {
    Key key;
    std::memcpy(&key, &entry, sizeof key);
    return key;
  }
  static bool before(const Entry& a, const Entry& b) { return key(a) < key(b); }
  // The entry as the heap keeps it: + 0.0, since -0.0 would order as the largest.
  static Entry keyed(int partner, int node, double cost) { return {partner, node, cost + 0.0}; }
  // Puts entry at i, then up or down to where the heap order wants it.
  void restore(int i, const Entry& entry) {
    if (i > 0 && before(entry, heap_[(i - 1) / 4])) sift_up(i, entry);
    else sift_down(i, entry);
  }
  void place(int i, const Entry& entry) {
    heap_[i] = entry;
    position_[entry.node] = i;
  }
  void sift_up(int i, const Entry& entry) {
    while (i > 0) {
      const int parent = (i - 1) / 4;
      if (!before(entry, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, entry);
  }
  void sift_down(int i, const Entry& entry) {
    const int size = size_;
    const Key entry_key = key(entry);
    for (;;) {
      const int first = 4 * i + 1;
      if (first >= size) break;
      int best = first;
      Key best_key = key(heap_[first]);
      const int end = std::min(first + 4, size);
      for (int c = first + 1; c < end; ++c) {
        const Key child = key(heap_[c]);
        if (child < best_key) {
          best_key = child;
          best = c;
        }
      }
      if (!(best_key < entry_key)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, entry);
  }

  std::vector<int> position_;  // per node: its entry's index in heap_, or -1
  std::vector<Entry> storage_;
  Entry* heap_ = nullptr;  // in storage_
  int size_ = 0;
};
}  // namespace spheremesh
