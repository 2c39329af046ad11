// Fuzz harness: point-to-point pair files. Pairs that parse are in range and read back from
// their re-serialisation unchanged; anything else must be a ggk::Error.

#include <cstdint>
#include <fstream>

#include "fuzz_target.h"
#include "ggk/core/error.h"
#include "ggk/graph/node_pairs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr ggk::NodeId kNodes = 1000;
  const std::string path = ggk::fuzz::WriteScratch(data, size, ".pairs");
  try {
    const std::vector<ggk::NodePair> pairs = ggk::ReadNodePairs(path, kNodes);
    const std::string copy = ggk::fuzz::ScratchPath("copy.pairs");
    {
      std::ofstream out(copy, std::ios::trunc);
      for (const auto& [s, t] : pairs) {
        FUZZ_CHECK(s < kNodes && t < kNodes);
        out << s << ' ' << t << '\n';
      }
    }
    FUZZ_CHECK(ggk::ReadNodePairs(copy, kNodes) == pairs);
  } catch (const ggk::Error&) {
  }
  return 0;
}
