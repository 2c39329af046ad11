#pragma once
/// \file
/// Indexed binary min-heap over ids in [0, capacity) with decrease-key.

#include <cstdint>
#include <vector>

#include "ggk/core/error.h"

namespace ggk {

/// Binary min-heap of (key, id) pairs where each id appears at most once. Positions are kept in an
/// id-indexed array, so DecreaseKey and Contains are O(1) lookups; Push, Pop and DecreaseKey are
/// O(log size). The position array is allocated once (capacity ids) and reused: Clear() costs
/// O(size), not O(capacity). Not thread-safe; use one heap per thread.
class BinaryHeap {
 public:
  explicit BinaryHeap(std::uint32_t capacity = 0) : position_(capacity, kAbsent) {}

  /// Grows the id range to at least `capacity` (never shrinks); the heap must be empty.
  void Reserve(std::uint32_t capacity) {
    GGK_CHECK(empty());
    if (capacity > position_.size()) position_.resize(capacity, kAbsent);
  }

  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  bool Contains(std::uint32_t id) const { return position_[id] != kAbsent; }
  /// Key of a contained id.
  double KeyOf(std::uint32_t id) const { return items_[position_[id]].key; }

  /// Inserts an id that is not contained.
  void Push(std::uint32_t id, double key) {
    items_.push_back({key, id});
    position_[id] = static_cast<std::uint32_t>(items_.size() - 1);
    SiftUp(items_.size() - 1);
  }
  /// Id with the smallest key; the heap must not be empty.
  std::uint32_t TopId() const { return items_.front().id; }
  double TopKey() const { return items_.front().key; }
  /// Removes the top item and returns its id. Bottom-up deletion (Wegener): the hole at the root
  /// moves down along the smaller children to a leaf, then the last item is sifted up from there;
  /// one comparison per level instead of two, which Dijkstra's pop-heavy load rewards.
  std::uint32_t Pop() {
    const std::uint32_t top = items_.front().id;
    position_[top] = kAbsent;
    const Item last = items_.back();
    items_.pop_back();
    const std::size_t n = items_.size();
    if (n == 0) return top;
    std::size_t hole = 0;
    for (std::size_t child = 1; child < n; child = 2 * hole + 1) {
      if (child + 1 < n && items_[child + 1].key < items_[child].key) ++child;
      items_[hole] = items_[child];
      position_[items_[hole].id] = static_cast<std::uint32_t>(hole);
      hole = child;
    }
    items_[hole] = last;
    SiftUp(hole);
    return top;
  }
  /// Lowers the key of a contained id; `key` must not exceed its current key.
  void DecreaseKey(std::uint32_t id, double key) {
    const std::uint32_t i = position_[id];
    items_[i].key = key;
    SiftUp(i);
  }
  void Clear() {
    for (const Item& item : items_) position_[item.id] = kAbsent;
    items_.clear();
  }

 private:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;
  struct Item {
    double key;
    std::uint32_t id;
  };

  void SiftUp(std::size_t i) {
    const Item moving = items_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!(moving.key < items_[parent].key)) break;
      items_[i] = items_[parent];
      position_[items_[i].id] = static_cast<std::uint32_t>(i);
      i = parent;
    }
    items_[i] = moving;
    position_[moving.id] = static_cast<std::uint32_t>(i);
  }
  std::vector<Item> items_;
  std::vector<std::uint32_t> position_;
};

}  // namespace ggk
