// The decimation's queue of pairs and its per-node lists (native/src/simplify/pair_queue.h,
// slot_lists.h), against plain models: the order of the pops, ties, changes in place, and the
// lists' moves when they outgrow their blocks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "simplify/pair_queue.h"
#include "simplify/slot_lists.h"

namespace spheremesh {
namespace {

using Popped = std::tuple<double, int, int>;  // cost, node, partner

// Every entry, top first, each erased once read.
std::vector<Popped> drain(PairQueue& queue) {
  std::vector<Popped> popped;
  while (!queue.empty()) {
    const PairQueue::Entry top = queue.top();
    popped.emplace_back(top.cost, top.node, top.partner);
    queue.erase(top.node);
  }
  return popped;
}

TEST(PairQueue, PopsByCostThenNode) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> cost(0, 20);  // few values: many ties
  const int nodes = 200;
  PairQueue queue(nodes);
  std::vector<Popped> expected;
  for (int node = 0; node < nodes; node += 2) {
    const double c = cost(random) * 0.25;
    const int partner = nodes - 1 - node;
    queue.set(node, c, partner);
    expected.emplace_back(c, node, partner);
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(drain(queue), expected);
}

TEST(PairQueue, TiesGoToTheLowerNodeWhateverThePartner) {
  PairQueue queue(16);
  queue.set(7, 1.5, 0);
  queue.set(3, 1.5, 15);
  queue.set(5, 1.5, 1);
  queue.set(9, 0.5, 2);
  EXPECT_EQ(drain(queue), (std::vector<Popped>{{0.5, 9, 2}, {1.5, 3, 15}, {1.5, 5, 1}, {1.5, 7, 0}}));
}

TEST(PairQueue, NegativeZeroOrdersAsZero) {
  PairQueue queue(8);
  queue.set(3, -0.0, 0);
  queue.set(1, 0.0, 0);
  queue.set(2, 1e-300, 0);
  const std::vector<Popped> popped = drain(queue);
  ASSERT_EQ(popped.size(), 3u);
  EXPECT_EQ(std::get<1>(popped[0]), 1);
  EXPECT_EQ(std::get<1>(popped[1]), 3);
  EXPECT_EQ(std::get<1>(popped[2]), 2);
}

TEST(PairQueue, SetChangesANodesEntryInPlace) {
  PairQueue queue(20);  // holds 20 / 2 + 1 entries: one per alive node of 20 nodes
  for (int node = 0; node < 10; ++node) queue.set(node, 1.0 + node, node ^ 1);
  queue.set(6, 0.25, 2);  // up to the top
  EXPECT_EQ(queue.top().node, 6);
  EXPECT_EQ(queue.top().partner, 2);
  queue.set(6, 100.0, 3);  // down to the bottom
  queue.set(0, 5.5, 4);    // into the middle
  const std::vector<Popped> popped = drain(queue);
  ASSERT_EQ(popped.size(), 10u);  // still one entry per node
  EXPECT_EQ(popped.back(), Popped(100.0, 6, 3));
  EXPECT_EQ(popped[4], Popped(5.5, 0, 4));
  EXPECT_EQ(popped[5], Popped(6.0, 5, 4));
}

TEST(PairQueue, EraseRemovesOnlyThatNode) {
  PairQueue queue(24);
  for (int node = 0; node < 12; ++node) queue.set(node, (node * 7) % 12, 0);
  queue.erase(4);
  queue.erase(4);   // already gone
  queue.erase(11);
  std::vector<Popped> expected;
  for (int node = 0; node < 12; ++node)
    if (node != 4 && node != 11) expected.emplace_back((node * 7) % 12, node, 0);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(drain(queue), expected);
  queue.erase(3);  // on an empty queue
  EXPECT_TRUE(queue.empty());
}

TEST(PairQueue, HandOverMovesTheEntryToTheNewNode) {
  PairQueue queue(16);
  queue.set(2, 1.0, 8);
  queue.set(5, 1.0, 9);
  queue.set(6, 3.0, 1);
  queue.hand_over(2, 12);  // 12 takes 2's cost and partner; ties now put it after 5
  queue.hand_over(4, 13);  // 4 has no entry: nothing happens
  queue.erase(2);          // 2's entry is gone already
  EXPECT_EQ(drain(queue), (std::vector<Popped>{{1.0, 5, 9}, {1.0, 12, 8}, {3.0, 6, 1}}));
}

TEST(PairQueue, AssignPopsAsSettingOneByOne) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> cost(0.0, 4.0);
  const int nodes = 301;
  std::vector<PairQueue::Entry> entries;
  for (int node = 0; node < nodes; node += 3) entries.push_back({(node + 5) % nodes, node, cost(random)});
  PairQueue assigned(nodes), set(nodes);
  assigned.set(1, 0.0, 2);  // replaced by the assignment
  assigned.assign(entries);
  for (const PairQueue::Entry& entry : entries) set.set(entry.node, entry.cost, entry.partner);
  const std::vector<Popped> expected = drain(set);
  EXPECT_EQ(expected.size(), entries.size());
  EXPECT_EQ(drain(assigned), expected);
}

TEST(PairQueue, NextAfterTopIsTheTopOnceThePairIsGone) {
  std::mt19937 random(3);
  std::uniform_int_distribution<int> cost(0, 50);
  const int nodes = 64;
  for (int trial = 0; trial < 200; ++trial) {
    PairQueue queue(2 * nodes);
    for (int node = 0; node < nodes; ++node) queue.set(node, cost(random), (node + 1 + trial % 63) % nodes);
    for (int step = 0; step < 20 && !queue.empty(); ++step) {
      const PairQueue::Entry top = queue.top();
      const PairQueue::Entry* next = queue.next_after_top();
      const bool predicted = next != nullptr;
      const PairQueue::Entry expected = predicted ? *next : top;  // read before the erases move it
      queue.erase(top.node);
      queue.erase(top.partner);
      ASSERT_EQ(predicted, !queue.empty());
      if (!predicted) break;
      EXPECT_EQ(queue.top().node, expected.node);
      EXPECT_EQ(queue.top().cost, expected.cost);
    }
  }
}

std::vector<int> values_of(const SlotLists& lists, int slot) {
  const SlotLists::View view = lists[slot];
  return std::vector<int>(view.begin(), view.end());
}

TEST(SlotLists, AssignLaysOutEveryList) {
  SlotLists lists;
  lists.assign({0, 2, 2, 5}, {10, 11, 20, 21, 22}, 1);
  EXPECT_EQ(values_of(lists, 0), (std::vector<int>{10, 11}));
  EXPECT_TRUE(values_of(lists, 1).empty());
  EXPECT_EQ(values_of(lists, 2), (std::vector<int>{20, 21, 22}));
  EXPECT_EQ(lists[2].size(), 3);
  EXPECT_NE(lists.header(0), lists.header(1));
}

TEST(SlotLists, ReplaceWithinAndBeyondItsBlock) {
  SlotLists lists;
  lists.assign({0, 2, 4}, {1, 2, 3, 4}, 1);
  const int shorter[] = {7};
  lists.replace(0, shorter, 1);
  EXPECT_EQ(values_of(lists, 0), (std::vector<int>{7}));
  const int longer[] = {5, 6, 7, 8, 9, 10};  // more than the block holds: moves
  lists.replace(0, longer, 6);
  EXPECT_EQ(values_of(lists, 0), (std::vector<int>(longer, longer + 6)));
  EXPECT_EQ(values_of(lists, 1), (std::vector<int>{3, 4}));  // untouched
  lists.clear(1);
  EXPECT_TRUE(values_of(lists, 1).empty());
  EXPECT_EQ(values_of(lists, 0), (std::vector<int>(longer, longer + 6)));
}

TEST(SlotLists, DropAndAppendKeepsTheOrder) {
  SlotLists lists;
  lists.assign({0, 5, 6}, {1, 2, 3, 4, 5, 60}, 0);
  lists.drop_and_append(0, [](int value) { return value % 2 == 0; }, 9);
  EXPECT_EQ(values_of(lists, 0), (std::vector<int>{1, 3, 5, 9}));
  lists.drop_and_append(0, [](int) { return false; }, 11);  // full block: drops nothing, grows
  EXPECT_EQ(values_of(lists, 0), (std::vector<int>{1, 3, 5, 9, 11}));
  lists.drop_and_append(0, [](int) { return true; }, 12);
  EXPECT_EQ(values_of(lists, 0), (std::vector<int>{12}));
  EXPECT_EQ(values_of(lists, 1), (std::vector<int>{60}));
}

TEST(SlotLists, GrowthKeepsEveryListAsAModel) {
  std::mt19937 random(5);
  const int slots = 20;
  std::vector<int> offsets = {0}, values;
  std::vector<std::vector<int>> model(slots);
  for (int slot = 0; slot < slots; ++slot) {
    for (int k = 0; k < slot % 4; ++k) {
      values.push_back(100 * slot + k);
      model[slot].push_back(100 * slot + k);
    }
    offsets.push_back(static_cast<int>(values.size()));
  }
  SlotLists lists;
  lists.assign(offsets, values, 2);
  std::uniform_int_distribution<int> pick(0, slots - 1), operation(0, 3), length(0, 12);
  for (int step = 0; step < 2000; ++step) {
    const int slot = pick(random);
    std::vector<int>& list = model[slot];
    switch (operation(random)) {
      case 0: {  // replace with a list of any length
        std::vector<int> fresh(length(random));
        for (int& value : fresh) value = pick(random) * 1000 + step;
        lists.replace(slot, fresh.data(), static_cast<int>(fresh.size()));
        list = fresh;
        break;
      }
      case 1: {  // drop one value's multiples, append a new one
        const int divisor = 2 + pick(random) % 5;
        auto drop = [divisor](int value) { return value % divisor == 0; };
        lists.drop_and_append(slot, drop, step);
        list.erase(std::remove_if(list.begin(), list.end(), drop), list.end());
        list.push_back(step);
        break;
      }
      case 2:
        lists.drop_and_append(slot, [](int) { return false; }, -step);
        list.push_back(-step);
        break;
      default:
        if (step % 50 == 0) {
          lists.clear(slot);
          list.clear();
        }
    }
    for (int s = 0; s < slots; ++s) ASSERT_EQ(values_of(lists, s), model[s]) << "step " << step << ", slot " << s;
  }
}

}  // namespace
}  // namespace spheremesh
