#pragma once
/// \file
/// The memory a command will need, estimated part by part from its inputs' sizes and checked
/// against MemoryBudget() before the work starts.

#include <string>
#include <string_view>
#include <vector>

namespace ggk {

/// The bytes a piece of work will need: a sum of parts, each a count of items times the bytes of
/// one item. Counts are doubles, so an absurd count (2^64 - 1 pairs, 2^31 x 2^31 samples) gives a
/// huge estimate instead of a wrapped-around small one; Check() refuses it before anything is
/// allocated.
///
///     MemoryEstimate estimate;
///     estimate.Add("samples", walks * length, sizeof(Sample)).Add("A matrix", k * k, 8);
///     estimate.Check("ggk lspi");  // throws ResourceExhausted above the budget
class MemoryEstimate {
 public:
  /// One part: `count` items of `bytes_each` bytes, named `what` (for example "samples").
  /// Parts with a zero count are kept out of the message.
  MemoryEstimate& Add(std::string what, double count, double bytes_each);
  /// Every part of `other`, each times `factor` (for example trials running side by side).
  MemoryEstimate& Add(const MemoryEstimate& other, double factor = 1.0);

  /// The estimate in bytes.
  double bytes() const;
  /// "2.4 GiB: A matrix 1.3 GiB, samples 1.1 GiB", the two largest parts (then "...").
  std::string Describe() const;
  /// Throws ResourceExhausted when bytes() > MemoryBudget():
  /// "WHAT needs about 2.4 GiB: A matrix 1.3 GiB, samples 1.1 GiB, more than the M bytes ggk may
  /// use (GGK_MEMORY_LIMIT raises it)".
  void Check(std::string_view what) const;

 private:
  struct Part {
    std::string what;
    double bytes;
  };
  std::vector<Part> parts_;
};

/// `bytes` as a person reads it: "512 bytes", "60.0 KiB", "2.4 GiB" (powers of 1024).
std::string ReadableBytes(double bytes);

}  // namespace ggk
