// Fuzz harness: the arm geometry JSON (ggk --domain arm:PATH). An input that parses must be a
// consistent domain: every move stays on the grid of free configurations or is disallowed, the
// states and the grid index agree, at least one goal, and its true model builds; anything else must
// be a ggk::Error.

#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_target.h"
#include "ggk/core/error.h"
#include "ggk/domains/arm_domain.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ggk::ArmDomain arm = ggk::ArmDomain::FromString(text, "fuzz.json", {});
    const int n = arm.num_states();
    FUZZ_CHECK(n > 0 && !arm.goals().empty());
    for (ggk::StateId s = 0; s < n; ++s) {
      FUZZ_CHECK(arm.StateAtIndex(arm.index1(s), arm.index2(s)) == s);
      for (ggk::ActionId a = 0; a < arm.num_actions(); ++a) {
        const ggk::StateId next = arm.Successor(s, a);
        FUZZ_CHECK(next >= -1 && next < n);
      }
    }
    const ggk::Mdp mdp = arm.TrueMdp(0.9);
    FUZZ_CHECK(mdp.num_states() == n);
  } catch (const ggk::Error&) {
  }
  return 0;
}
