#pragma once
/// \file
/// Seeded, reproducible randomness.
///
/// Stream layout: one experiment seed S determines everything. The stream for trial t (and, inside
/// a trial, a purpose p such as "sampling" or "centers") is Rng::ForStream(S, t, p): its state is
/// derived by hashing (S, t, p) with SplitMix64, so trial t's numbers depend only on (S, t, p),
/// never on how many trials exist or which thread runs them. The generator is xoshiro256**, and
/// every distribution below is implemented here (not by the standard library, whose distributions
/// differ between implementations), so a seed gives the same numbers on every platform.

#include <cstdint>
#include <span>
#include <utility>

namespace ggk {

/// Named purposes of sub-streams inside one trial. New purposes are appended, never renumbered.
enum class StreamPurpose : std::uint64_t {
  kGeneral = 0,
  kSampling = 1,
  kCenters = 2,
  kLandmarks = 3,
  kQueries = 4,
  kGeneration = 5,
  kTest = 6,
  kDiscretization = 7,
  kRollout = 8,
};

/// xoshiro256** pseudo-random generator with portable distributions. Satisfies the standard
/// UniformRandomBitGenerator requirements. Not thread-safe: give each thread its own stream.
class Rng {
 public:
  using result_type = std::uint64_t;

  /// Seeds the state from one 64-bit seed through SplitMix64.
  explicit Rng(std::uint64_t seed = 0);

  /// The stream of trial `trial` and purpose `purpose` of experiment seed `seed` (see file docs).
  static Rng ForStream(std::uint64_t seed, std::uint64_t trial,
                       StreamPurpose purpose = StreamPurpose::kGeneral);

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return NextU64(); }

  /// Next raw 64-bit value.
  std::uint64_t NextU64();
  /// Uniform integer in [0, n), unbiased (Lemire's multiply-and-reject). Requires n >= 1.
  std::uint64_t UniformInt(std::uint64_t n);
  /// Uniform double in [0, 1) with 53 random bits.
  double UniformDouble();
  /// Standard normal deviate (Marsaglia's polar method on UniformDouble; the second deviate of
  /// each pair is discarded, so a draw depends only on the stream's position).
  double Normal();
  /// Fisher-Yates shuffle, portable (std::shuffle's algorithm is implementation-defined).
  template <typename T>
  void Shuffle(std::span<T> values) {
    for (std::size_t i = values.size(); i > 1; --i) {
      std::swap(values[i - 1], values[UniformInt(i)]);
    }
  }

 private:
  std::uint64_t state_[4];
};

/// SplitMix64 finaliser: a bijective 64-bit mix, used to derive stream seeds.
std::uint64_t SplitMix64(std::uint64_t x);

}  // namespace ggk
