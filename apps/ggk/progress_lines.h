#pragma once
// Progress lines on stderr for runs that take more than a few seconds (off with --quiet).

#include <functional>

#include "ggk/solvers/lspi.h"

namespace ggk::cli {

/// One line per LSPI iteration once the run passes `after_ms`: iteration, ||dw||, policy
/// changes, solver, features and non-zeros, elapsed time.
void PrintLspiProgress(const Lspi::Iteration& iteration, int number, double elapsed_ms,
                       double after_ms);

/// A DiffusionWaveletBasis::Options::progress that prints one line per level once the
/// construction passes `after_ms`: level, K_j of K_{j-1}, elapsed time.
std::function<void(int level, int kept, int previous, double elapsed_ms)> DiffusionWaveletProgress(
    double after_ms);

}  // namespace ggk::cli
