// Fuzz harness: sample CSV files, read without a domain and against a small maze. Samples that
// parse are written back and read to the same samples; anything else must be a ggk::Error.

#include <cstdint>

#include "fuzz_target.h"
#include "ggk/core/error.h"
#include "ggk/core/sample_set.h"
#include "ggk/domains/grid_world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ggk::GridWorld maze = ggk::GridWorld::FromString("..#.\n....\n.#.G\n", "fuzz-maze");
  const std::string path = ggk::fuzz::WriteScratch(data, size, ".csv");
  for (const ggk::Domain* domain :
       {static_cast<const ggk::Domain*>(nullptr), static_cast<const ggk::Domain*>(&maze)}) {
    try {
      const ggk::SampleSet samples = ggk::SampleSet::ReadCsv(path, domain);
      const std::string copy = ggk::fuzz::ScratchPath("copy.csv");
      samples.WriteCsv(copy);
      const ggk::SampleSet back = ggk::SampleSet::ReadCsv(copy, domain);
      FUZZ_CHECK(back.size() == samples.size());
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const ggk::Sample& a = samples.samples()[i];
        const ggk::Sample& b = back.samples()[i];
        FUZZ_CHECK(a.s == b.s && a.a == b.a && a.r == b.r && a.s_next == b.s_next &&
                   a.absorbing == b.absorbing);
      }
    } catch (const ggk::Error&) {
    }
  }
  return 0;
}
