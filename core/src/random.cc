#include "ggk/core/random.h"

#include <cmath>

namespace ggk {
namespace {
__extension__ using Uint128 = unsigned __int128;
inline std::uint64_t RotateLeft(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng::Rng(std::uint64_t seed) {
  // Four consecutive SplitMix64 outputs, as recommended by xoshiro's authors; never all zero.
  for (std::uint64_t i = 0; i < 4; ++i) state_[i] = SplitMix64(seed + i * 0x9e3779b97f4a7c15ULL);
}

Rng Rng::ForStream(std::uint64_t seed, std::uint64_t trial, StreamPurpose purpose) {
  // Chained mixing: distinct (seed, trial, purpose) give unrelated generator seeds.
  const std::uint64_t h1 = SplitMix64(seed ^ 0x6a09e667f3bcc909ULL);
  const std::uint64_t h2 = SplitMix64(h1 ^ trial);
  const std::uint64_t h3 = SplitMix64(h2 ^ static_cast<std::uint64_t>(purpose));
  return Rng(h3);
}

std::uint64_t Rng::NextU64() {
  const std::uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = RotateLeft(state_[3], 45);
  return result;
}

std::uint64_t Rng::UniformInt(std::uint64_t n) {
  // Lemire, "Fast random integer generation in an interval" (2019): unbiased.
  Uint128 m = static_cast<Uint128>(NextU64()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<Uint128>(NextU64()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

double Rng::UniformDouble() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

double Rng::Normal() {
  for (;;) {
    const double u = 2.0 * UniformDouble() - 1.0;
    const double v = 2.0 * UniformDouble() - 1.0;
    const double r = u * u + v * v;
    if (r > 0.0 && r < 1.0) return u * std::sqrt(-2.0 * std::log(r) / r);
  }
}

}  // namespace ggk
