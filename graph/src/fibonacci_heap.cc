#include "ggk/graph/fibonacci_heap.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

FibonacciHeap::FibonacciHeap(std::uint32_t capacity) : nodes_(capacity) {}

void FibonacciHeap::Reserve(std::uint32_t capacity) {
  GGK_CHECK(empty());
  if (capacity > nodes_.size()) nodes_.resize(capacity);
}

void FibonacciHeap::AddToRoots(std::uint32_t x) {
  Node& n = nodes_[x];
  n.parent = kNil;
  n.mark = false;
  if (min_ == kNil) {
    n.left = n.right = x;
    min_ = x;
    return;
  }
  // Insert to the right of min_.
  Node& m = nodes_[min_];
  n.left = min_;
  n.right = m.right;
  nodes_[m.right].left = x;
  m.right = x;
  if (n.key < m.key) min_ = x;
}

void FibonacciHeap::Unlink(std::uint32_t x) {
  Node& n = nodes_[x];
  nodes_[n.left].right = n.right;
  nodes_[n.right].left = n.left;
  n.left = n.right = x;
}

void FibonacciHeap::Push(std::uint32_t id, double key) {
  Node& n = nodes_[id];
  GGK_CHECK(!n.in_heap);
  n.key = key;
  n.child = kNil;
  n.degree = 0;
  n.in_heap = true;
  AddToRoots(id);
  ++size_;
}

void FibonacciHeap::Link(std::uint32_t child, std::uint32_t parent) {
  // child is a root already unlinked from the root list.
  Node& c = nodes_[child];
  Node& p = nodes_[parent];
  c.parent = parent;
  c.mark = false;
  if (p.child == kNil) {
    p.child = child;
    c.left = c.right = child;
  } else {
    Node& first = nodes_[p.child];
    c.left = p.child;
    c.right = first.right;
    nodes_[first.right].left = child;
    first.right = child;
  }
  ++p.degree;
}

void FibonacciHeap::Consolidate() {
  // Collect the roots first: linking rewrites the root list while we walk it.
  roots_scratch_.clear();
  std::uint32_t x = min_;
  do {
    roots_scratch_.push_back(x);
    x = nodes_[x].right;
  } while (x != min_);
  const std::size_t max_degree =
      static_cast<std::size_t>(std::log(static_cast<double>(size_) + 1.0) /
                               std::log(1.618033988749895)) +
      3;
  degree_table_.assign(max_degree, kNil);
  for (std::uint32_t root : roots_scratch_) {
    Unlink(root);
    std::uint32_t r = root;
    std::uint32_t d = nodes_[r].degree;
    while (degree_table_[d] != kNil) {
      std::uint32_t other = degree_table_[d];
      if (nodes_[other].key < nodes_[r].key) std::swap(other, r);
      Link(other, r);
      degree_table_[d] = kNil;
      ++d;
    }
    degree_table_[d] = r;
  }
  min_ = kNil;
  for (std::uint32_t r : degree_table_) {
    if (r != kNil) AddToRoots(r);
  }
}

std::uint32_t FibonacciHeap::Pop() {
  const std::uint32_t z = min_;
  Node& zn = nodes_[z];
  // Children of z become roots.
  if (zn.child != kNil) {
    std::uint32_t c = zn.child;
    do {
      const std::uint32_t next = nodes_[c].right;
      nodes_[c].parent = kNil;
      nodes_[c].mark = false;
      // Splice c into the root list right of z.
      nodes_[c].left = z;
      nodes_[c].right = zn.right;
      nodes_[zn.right].left = c;
      zn.right = c;
      c = next;
    } while (c != zn.child);
    zn.child = kNil;
  }
  const std::uint32_t successor = zn.right;
  Unlink(z);
  zn.in_heap = false;
  zn.degree = 0;
  --size_;
  if (successor == z) {
    min_ = kNil;
  } else {
    min_ = successor;
    Consolidate();
  }
  return z;
}

void FibonacciHeap::Cut(std::uint32_t x, std::uint32_t parent) {
  Node& p = nodes_[parent];
  if (nodes_[x].right == x) {
    p.child = kNil;
  } else {
    if (p.child == x) p.child = nodes_[x].right;
    Unlink(x);
  }
  --p.degree;
  AddToRoots(x);
}

void FibonacciHeap::DecreaseKey(std::uint32_t id, double key) {
  Node& n = nodes_[id];
  n.key = key;
  std::uint32_t parent = n.parent;
  if (parent != kNil && key < nodes_[parent].key) {
    Cut(id, parent);
    // Cascading cut: a non-root that has lost a second child is cut too.
    while (nodes_[parent].parent != kNil) {
      if (!nodes_[parent].mark) {
        nodes_[parent].mark = true;
        break;
      }
      const std::uint32_t grand = nodes_[parent].parent;
      Cut(parent, grand);
      parent = grand;
    }
  }
  if (key < nodes_[min_].key) min_ = id;
}

void FibonacciHeap::Clear() {
  if (min_ == kNil) return;
  // Walk the forest to reset exactly the ids in it.
  std::vector<std::uint32_t> stack;
  std::uint32_t x = min_;
  do {
    stack.push_back(x);
    x = nodes_[x].right;
  } while (x != min_);
  while (!stack.empty()) {
    const std::uint32_t u = stack.back();
    stack.pop_back();
    if (nodes_[u].child != kNil) {
      std::uint32_t c = nodes_[u].child;
      do {
        stack.push_back(c);
        c = nodes_[c].right;
      } while (c != nodes_[u].child);
    }
    nodes_[u] = Node();
  }
  min_ = kNil;
  size_ = 0;
}

std::string FibonacciHeap::CheckInvariants() const {
  if (size_ == 0) return min_ == kNil ? "" : "empty heap with a minimum";
  if (min_ == kNil || !nodes_[min_].in_heap) return "non-empty heap without a valid minimum";
  std::size_t counted = 0;
  const double max_degree =
      std::log(static_cast<double>(size_)) / std::log(1.618033988749895) + 1.0;
  // Checks the sibling list starting at `first` whose parent is `parent`; recurses via a stack.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> lists = {{min_, kNil}};
  while (!lists.empty()) {
    const auto [first, parent] = lists.back();
    lists.pop_back();
    std::uint32_t x = first;
    std::size_t length = 0;
    do {
      const Node& n = nodes_[x];
      if (!n.in_heap) return fmt::format("id {} is linked but not in the heap", x);
      if (n.parent != parent)
        return fmt::format("id {} has parent {} but is listed under {}", x, n.parent, parent);
      if (nodes_[n.right].left != x || nodes_[n.left].right != x) {
        return fmt::format("broken sibling links at id {}", x);
      }
      if (parent == kNil && n.mark) return fmt::format("root {} is marked", x);
      if (parent == kNil && n.key < nodes_[min_].key)
        return fmt::format("root {} is below the minimum", x);
      if (parent != kNil && n.key < nodes_[parent].key) {
        return fmt::format("heap order broken: id {} key {} < parent {} key {}", x, n.key, parent,
                           nodes_[parent].key);
      }
      if (n.degree > max_degree)
        return fmt::format("id {} has degree {} > log_phi(n) + 1", x, n.degree);
      std::uint32_t children = 0;
      if (n.child != kNil) {
        std::uint32_t c = n.child;
        do {
          ++children;
          c = nodes_[c].right;
        } while (c != n.child && children <= size_);
        lists.push_back({n.child, x});
      }
      if (children != n.degree)
        return fmt::format("id {} has degree {} but {} children", x, n.degree, children);
      ++counted;
      ++length;
      if (length > size_) return "sibling list longer than the heap";
      x = n.right;
    } while (x != first);
  }
  if (counted != size_) return fmt::format("size {} but {} nodes reachable", size_, counted);
  return "";
}

}  // namespace ggk
