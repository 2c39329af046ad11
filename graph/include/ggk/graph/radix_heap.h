#pragma once
/// \file
/// A monotone priority queue for integer keys (a radix heap; Ahuja, Mehlhorn, Orlin and Tarjan
/// 1990), the queue of the radix engine for graphs with integer weights.

#include <array>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

#include "ggk/core/error.h"

namespace ggk {

/// Min-queue of (key, id) with unsigned integer keys that never go below the last popped key
/// (Dijkstra's keys do not). Entry e lives in bucket 0 when its key equals the last popped key,
/// else in bucket 1 + floor(log2(key XOR last)); popping from an empty bucket 0 redistributes the
/// smallest non-empty bucket around its minimum, and every entry only moves to lower buckets, so
/// a push and its pop cost O(log C) amortised for keys below C. No decrease-key: push again and
/// skip stale entries. Not thread-safe; use one heap per thread.
class RadixHeap {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  /// Inserts (key, id); key must be >= the last popped key.
  void Push(std::uint64_t key, std::uint32_t id) {
    GGK_CHECK(key >= last_);
    buckets_[Bucket(key)].push_back({key, id});
    ++size_;
  }

  /// Removes and returns an entry with the smallest key; the heap must not be empty.
  std::pair<std::uint64_t, std::uint32_t> Pop() {
    GGK_CHECK(size_ > 0);
    if (buckets_[0].empty()) {
      std::size_t i = 1;
      while (buckets_[i].empty()) ++i;
      std::uint64_t smallest = buckets_[i].front().first;
      for (const auto& e : buckets_[i]) smallest = std::min(smallest, e.first);
      last_ = smallest;
      for (const auto& e : buckets_[i]) buckets_[Bucket(e.first)].push_back(e);
      buckets_[i].clear();
    }
    const auto top = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return top;
  }

  /// Empties the heap and resets the last popped key to 0; keeps the buckets' memory.
  void Clear() {
    for (auto& b : buckets_) b.clear();
    size_ = 0;
    last_ = 0;
  }

 private:
  std::size_t Bucket(std::uint64_t key) const {
    return key == last_ ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(key ^ last_));
  }

  std::array<std::vector<std::pair<std::uint64_t, std::uint32_t>>, 65> buckets_;
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace ggk
