#pragma once
/// \file
/// The memory of a finite domain's true model and exact solution, whatever the domain: what
/// commands add to their estimates before they build TrueMdp and solve it.

#include "ggk/core/domain.h"
#include "ggk/core/memory_estimate.h"

namespace ggk {

/// NoisyDomain::Memory for a noisy domain (dense teleport rows), ChainWalk::Memory for the chain,
/// DeterministicDomain::Memory otherwise.
MemoryEstimate TrueModelMemory(const Domain& domain);

}  // namespace ggk
