#pragma once
// The decimation's per-node lists (neighbours, incident triangles; simplify/decimation.cpp).
// Private to the library.
#include <algorithm>
#include <vector>

namespace spheremesh {

// Lists of ints by slot, each in its own block of one shared pool, with the blocks' begin, size
// and capacity in a flat array: no allocation per list, and a list's header is one load from its
// slot. A list that outgrows its block moves to a new one at the pool's end (the old block is
// left unused), so a pointer into the pool lasts only until the next append or replace.
class SlotLists {
 public:
  struct View {
    const int* first;
    const int* last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
    int size() const { return static_cast<int>(last - first); }
  };

  // Slot i's list is values[offsets[i], offsets[i + 1]), in a block with room for `slack` more.
  void assign(const std::vector<int>& offsets, const std::vector<int>& values, int slack) {
    const int slots = static_cast<int>(offsets.size()) - 1;
    block_.resize(slots);
    const size_t used = values.size() + size_t(slots) * slack;
    pool_.clear();
    pool_.reserve(used + values.size() / 2);
    pool_.resize(used);
    int begin = 0;
    for (int i = 0; i < slots; ++i) {
      const int size = offsets[i + 1] - offsets[i];
      block_[i] = {begin, size, size + slack};
      std::copy(values.begin() + offsets[i], values.begin() + offsets[i + 1], pool_.begin() + begin);
      begin += size + slack;
    }
  }

  View operator[](int slot) const {
    const int* first = pool_.data() + block_[slot].begin;
    return {first, first + block_[slot].size};
  }
  const void* header(int slot) const { return &block_[slot]; }

  // Makes values[0, count) (not in the pool) slot's list.
  void replace(int slot, const int* values, int count) {
    Block& block = block_[slot];
    if (count > block.capacity) move_to_new_block(block, count);
    std::copy(values, values + count, pool_.begin() + block.begin);
    block.size = count;
  }

  void clear(int slot) { block_[slot].size = 0; }

  // Drops the entries for which `drop` holds, keeping the order, then appends `value`. Every
  // entry is written and the count advanced by whether it stays: which go is unpredictable.
  template <typename Drop>
  void drop_and_append(int slot, Drop drop, int value) {
    Block& block = block_[slot];
    int* first = pool_.data() + block.begin;
    int kept = 0;
    for (int i = 0; i < block.size; ++i) {
      const int entry = first[i];
      first[kept] = entry;
      kept += !drop(entry);
    }
    block.size = kept;
    if (block.size == block.capacity) move_to_new_block(block, block.size + 1);
    pool_[block.begin + block.size++] = value;
  }

 private:
  struct Block {
    int begin, size, capacity;
  };
  void move_to_new_block(Block& block, int needed) {
    const int begin = static_cast<int>(pool_.size());
    const int capacity = needed + needed / 2;
    pool_.resize(pool_.size() + capacity);
    std::copy(pool_.begin() + block.begin, pool_.begin() + block.begin + block.size, pool_.begin() + begin);
    block.begin = begin;
    block.capacity = capacity;
  }

  std::vector<Block> block_;
  std::vector<int> pool_;
};
}  // namespace spheremesh
