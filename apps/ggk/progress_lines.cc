#include "progress_lines.h"

#include <fmt/format.h>

#include <iostream>

namespace ggk::cli {

void PrintLspiProgress(const Lspi::Iteration& iteration, int number, double elapsed_ms,
                       double after_ms) {
  if (elapsed_ms < after_ms) return;
  std::cerr << fmt::format(
      "ggk lspi: iteration {}, ||dw|| = {:.3g}, {} policy changes, {} on {} features ({} "
      "non-zeros), {:.1f} s\n",
      number, iteration.weight_change, iteration.policy_changes, ToString(iteration.lstd.solver),
      iteration.lstd.num_features, iteration.lstd.nnz, elapsed_ms / 1000.0);
}

std::function<void(int level, int kept, int previous, double elapsed_ms)> DiffusionWaveletProgress(
    double after_ms) {
  return [after_ms](int level, int kept, int previous, double elapsed_ms) {
    if (elapsed_ms < after_ms) return;
    std::cerr << fmt::format(
        "ggk: diffusion wavelets level {}: {} of {} functions kept, {:.1f} s\n", level, kept,
        previous, elapsed_ms / 1000.0);
  };
}

}  // namespace ggk::cli
