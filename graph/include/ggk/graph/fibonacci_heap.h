#pragma once
/// \file
/// Fibonacci min-heap over ids in [0, capacity) with O(1) amortised decrease-key.

#include <cstdint>
#include <string>
#include <vector>

namespace ggk {

/// Fredman-Tarjan Fibonacci heap. Nodes live in an id-indexed pool allocated once; Push and
/// DecreaseKey are O(1) amortised, Pop is O(log n) amortised (consolidation by degree, cuts and
/// cascading cuts on decrease-key). Each id appears at most once. Clear() costs O(number of ids
/// touched since the last Clear). Not thread-safe; use one heap per thread.
class FibonacciHeap {
 public:
  explicit FibonacciHeap(std::uint32_t capacity = 0);

  /// Grows the id range to at least `capacity`; the heap must be empty.
  void Reserve(std::uint32_t capacity);

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  bool Contains(std::uint32_t id) const { return nodes_[id].in_heap; }
  double KeyOf(std::uint32_t id) const { return nodes_[id].key; }

  /// Inserts an id that is not contained: O(1).
  void Push(std::uint32_t id, double key);
  std::uint32_t TopId() const { return min_; }
  double TopKey() const { return nodes_[min_].key; }
  /// Removes the minimum and returns its id: O(log n) amortised.
  std::uint32_t Pop();
  /// Lowers the key of a contained id (key must not exceed its current key): O(1) amortised.
  void DecreaseKey(std::uint32_t id, double key);
  void Clear();

  /// Checks every structural invariant (heap order, circular sibling lists, parent links, degrees,
  /// marks only on non-roots, the minimum pointer, the size, degree <= log_phi(size) + 1) and
  /// returns an empty string when all hold, else the first violation. O(size); for tests.
  std::string CheckInvariants() const;

 private:
  static constexpr std::uint32_t kNil = 0xffffffffu;
  struct Node {
    double key = 0.0;
    std::uint32_t parent = kNil;
    std::uint32_t child = kNil;
    std::uint32_t left = kNil;
    std::uint32_t right = kNil;
    std::uint32_t degree = 0;
    bool mark = false;
    bool in_heap = false;
  };

  void AddToRoots(std::uint32_t x);
  void Unlink(std::uint32_t x);  // removes x from its sibling list
  void Link(std::uint32_t child, std::uint32_t parent);
  void Cut(std::uint32_t x, std::uint32_t parent);
  void Consolidate();

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> degree_table_;
  std::vector<std::uint32_t> roots_scratch_;
  std::uint32_t min_ = kNil;
  std::size_t size_ = 0;
};

}  // namespace ggk
