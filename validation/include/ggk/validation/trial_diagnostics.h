#pragma once
/// \file
/// What a reader of a run must not miss: ill-conditioned or rank-deficient LSTD-Q systems, LSPI
/// stopped at its iteration cap or diverging, Q-hat
/// outside the range rewards allow, samples that never reach a goal or see a reward, a sample
/// graph in pieces, states that cannot reach a goal. Each becomes a flag (a short name, in
/// trials.csv and the summaries' `flagged` count) and a sentence (in `ggk lspi --json`
/// `warnings`).

#include <string>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/core/sample_set.h"
#include "ggk/graph/graph.h"
#include "ggk/solvers/lspi.h"

namespace ggk {

/// LSTD-Q systems whose condition estimate exceeds this are flagged "ill-conditioned".
inline constexpr double kIllConditioned = 1e8;

/// Flagged "weights-diverging" when LSPI's last weight change is more than this times the smallest
/// earlier one (three iterations at least).
inline constexpr double kDivergingGrowth = 10.0;

/// Flags and sentences of one run.
struct RunDiagnostics {
  std::vector<std::string> flags;
  std::vector<std::string> warnings;
  void Add(std::string flag, std::string warning);
};

/// "ill-conditioned" (the last iteration's condition estimate above kIllConditioned),
/// "max-iterations" (LSPI stopped at its cap, not converged and not in a policy cycle),
/// "weights-diverging" (the last weight change above kDivergingGrowth times the smallest earlier
/// one) and "rank-deficient" (any iteration fell back to the minimum-norm solution).
void DiagnoseLstd(const Lspi::Summary& summary, RunDiagnostics* out);

/// The number of distinct goal states that the samples' transitions enter (s_next a goal): how
/// much of the reward the samples ever show LSPI (the arm's success follows it, issue 32).
int GoalsEntered(const Domain& domain, const SampleSet& samples);

/// A finite-domain run: DiagnoseLstd, plus "q-out-of-range" (an allowed Q-hat outside
/// [min(0, r_min), max(0, r_max)] / (1 - gamma), r over the samples), "no-goal-sampled" (no
/// sample enters a goal) and, as a warning only (a property of the domain, not of the run),
/// states from which no goal can be reached.
void DiagnoseFiniteRun(const Domain& domain, const SampleSet& samples, const Lspi::Summary& summary,
                       const Lspi::Result& result, double gamma, RunDiagnostics* out);

/// "graph-disconnected": the states the samples visit fall into more than one component of the
/// sample graph, so geodesic kernels are 0 between them.
void DiagnoseSampleGraph(const SampleSet& samples, const Graph& graph, RunDiagnostics* out);

/// The flags as one trials.csv field: names joined by ';', empty when there is none.
std::string JoinFlags(const std::vector<std::string>& flags);

}  // namespace ggk
