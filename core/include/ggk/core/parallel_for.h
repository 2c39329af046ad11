#pragma once
/// \file
/// Static-chunk parallel loops over independent rows (nearest-unit searches, feature rows).

#include <algorithm>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace ggk {

/// The thread count `requested` means: 0 is all hardware threads; clamped to [1, 1024].
inline int ResolveThreads(int requested) {
  const int threads =
      requested == 0 ? static_cast<int>(std::thread::hardware_concurrency()) : requested;
  return std::clamp(threads, 1, 1024);
}

/// Calls body(begin, end) on contiguous chunks covering [0, n), one chunk per thread, or once on
/// the calling thread when n < min_chunk * 2 or one thread is asked for. Each index is visited
/// exactly once, so a body that writes only its own rows gives results independent of threads.
inline void ParallelFor(std::size_t n, int num_threads,
                        const std::function<void(std::size_t, std::size_t)>& body,
                        std::size_t min_chunk = 512) {
  const auto threads = static_cast<std::size_t>(
      std::min<std::size_t>(static_cast<std::size_t>(ResolveThreads(num_threads)),
                            std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_chunk))));
  if (threads <= 1) {
    body(0, n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (std::size_t j = 0; j < threads; ++j) {
    const std::size_t begin = std::min(n, j * chunk);
    pool.emplace_back(body, begin, std::min(n, begin + chunk));
  }
  for (auto& th : pool) th.join();
}

}  // namespace ggk
