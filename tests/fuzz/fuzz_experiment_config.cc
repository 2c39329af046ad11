// Fuzz harness: experiment configs. A config that parses writes canonical JSON that parses back
// to the same canonical JSON; anything else must be a ParseError, never a crash.

#include <cstdint>
#include <string_view>

#include "fuzz_target.h"
#include "ggk/core/error.h"
#include "ggk/validation/experiment_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ggk::ExperimentConfig config = ggk::ExperimentConfig::FromText(text, "fuzz.json", "/d");
    const std::string canonical = config.CanonicalJson();
    const ggk::ExperimentConfig back =
        ggk::ExperimentConfig::FromText(canonical, "canonical.json", "/elsewhere");
    FUZZ_CHECK(back.CanonicalJson() == canonical);
    FUZZ_CHECK(config.RunsPerTrial() >= 1);
  } catch (const ggk::ParseError&) {
  }
  return 0;
}
