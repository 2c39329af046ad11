#include "ggk/graph/fibonacci_heap.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "ggk/core/random.h"
#include "ggk/graph/binary_heap.h"

namespace ggk {
namespace {

// Runs a long random sequence of insert, extract-min and decrease-key against a std::multiset
// oracle. Keys are small integers so that ties are frequent; with ties any minimal id is valid, so
// the popped key (not the id) is compared, and the id must hold that key in the oracle.
template <class Heap>
void RunAgainstMultiset(std::uint64_t seed, int operations, bool check_invariants) {
  constexpr std::uint32_t kIds = 300;
  Rng rng(seed);
  Heap heap(kIds);
  std::multiset<std::pair<double, std::uint32_t>> oracle;
  std::vector<double> key_of(kIds, -1.0);
  for (int op = 0; op < operations; ++op) {
    const std::uint64_t kind = rng.UniformInt(10);
    const auto id = static_cast<std::uint32_t>(rng.UniformInt(kIds));
    if (kind < 4) {  // insert or decrease-key
      if (!heap.Contains(id)) {
        const double key = static_cast<double>(rng.UniformInt(1000));
        heap.Push(id, key);
        oracle.insert({key, id});
        key_of[id] = key;
      } else {
        const double key = key_of[id] - static_cast<double>(rng.UniformInt(50));
        heap.DecreaseKey(id, key);
        oracle.erase(oracle.find({key_of[id], id}));
        oracle.insert({key, id});
        key_of[id] = key;
      }
    } else if (kind < 7) {
      if (!heap.Contains(id)) continue;
      const double key = key_of[id] - static_cast<double>(rng.UniformInt(200));
      heap.DecreaseKey(id, key);
      oracle.erase(oracle.find({key_of[id], id}));
      oracle.insert({key, id});
      key_of[id] = key;
    } else if (kind < 9) {
      ASSERT_EQ(heap.empty(), oracle.empty());
      if (oracle.empty()) continue;
      const double top_key = heap.TopKey();
      ASSERT_EQ(top_key, oracle.begin()->first) << "op " << op;
      const std::uint32_t popped = heap.Pop();
      ASSERT_EQ(key_of[popped], top_key);
      oracle.erase(oracle.find({top_key, popped}));
      key_of[popped] = -1.0;
      ASSERT_FALSE(heap.Contains(popped));
    } else if (rng.UniformInt(50) == 0) {
      heap.Clear();
      oracle.clear();
      std::fill(key_of.begin(), key_of.end(), -1.0);
    }
    ASSERT_EQ(heap.size(), oracle.size());
    if constexpr (std::is_same_v<Heap, FibonacciHeap>) {
      if (check_invariants) {
        ASSERT_EQ(heap.CheckInvariants(), "") << "op " << op;
      }
    }
  }
  // Drain: keys come out in ascending order.
  double last = -1e300;
  while (!heap.empty()) {
    const double key = heap.TopKey();
    EXPECT_GE(key, last);
    last = key;
    heap.Pop();
  }
}

TEST(FibonacciHeap, MatchesMultisetOracleWithInvariantsChecked) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    RunAgainstMultiset<FibonacciHeap>(seed, 4000, true);
}

TEST(FibonacciHeap, MatchesMultisetOracleOnLongSequences) {
  for (std::uint64_t seed = 100; seed <= 104; ++seed)
    RunAgainstMultiset<FibonacciHeap>(seed, 100000, false);
}

TEST(BinaryHeap, MatchesMultisetOracleOnLongSequences) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    RunAgainstMultiset<BinaryHeap>(seed, 100000, false);
}

TEST(FibonacciHeap, CascadingCutsKeepDegreesLogarithmic) {
  // Build deep trees by inserting and popping, then decrease many keys; invariants include the
  // degree bound log_phi(n) + 1 that cascading cuts guarantee.
  FibonacciHeap heap(2000);
  for (std::uint32_t i = 0; i < 2000; ++i) heap.Push(i, 10000.0 + i);
  heap.Pop();
  ASSERT_EQ(heap.CheckInvariants(), "");
  for (std::uint32_t i = 1999; i > 1000; i -= 3) {
    heap.DecreaseKey(i, static_cast<double>(i) - 5000.0);
    ASSERT_EQ(heap.CheckInvariants(), "") << i;
  }
  EXPECT_EQ(heap.TopId(), 1003u);  // the smallest decreased key: 1003 - 5000
  for (int k = 0; k < 500; ++k) heap.Pop();
  EXPECT_EQ(heap.CheckInvariants(), "");
}

}  // namespace
}  // namespace ggk
