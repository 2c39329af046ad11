#include "ggk/domains/true_model_memory.h"

#include "ggk/domains/chain_walk.h"
#include "ggk/domains/deterministic_domain.h"
#include "ggk/domains/noisy_domain.h"

namespace ggk {

MemoryEstimate TrueModelMemory(const Domain& domain) {
  const double n = domain.num_states();
  const int m = domain.num_actions();
  if (const auto* noisy = dynamic_cast<const NoisyDomain*>(&domain))
    return NoisyDomain::Memory(n, m, noisy->noise());
  if (dynamic_cast<const ChainWalk*>(&domain) != nullptr) return ChainWalk::Memory(n);
  return DeterministicDomain::Memory(n, m);
}

}  // namespace ggk
