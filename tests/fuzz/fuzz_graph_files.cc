// Fuzz harness: DIMACS (.gr) or Matrix Market (.mtx) graph files, chosen by the first byte. A
// file that parses is written back and read to an equal graph; anything else must be a
// ggk::Error, never a crash or a huge allocation.

#include <cstdint>

#include "fuzz_target.h"
#include "ggk/core/error.h"
#include "ggk/graph/dimacs.h"
#include "ggk/graph/matrix_market.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool dimacs = size == 0 || data[0] != '%';
  const std::string path = ggk::fuzz::WriteScratch(data, size, dimacs ? ".gr" : ".mtx");
  try {
    const ggk::Graph graph = dimacs ? ggk::ReadDimacs(path) : ggk::ReadMatrixMarket(path);
    const std::string copy = ggk::fuzz::ScratchPath(dimacs ? "copy.gr" : "copy.mtx");
    if (dimacs) {
      ggk::WriteDimacs(graph, copy);
      FUZZ_CHECK(ggk::ReadDimacs(copy) == graph);
    } else {
      ggk::WriteMatrixMarket(graph, copy);
      FUZZ_CHECK(ggk::ReadMatrixMarket(copy) == graph);
    }
  } catch (const ggk::Error&) {
  }
  return 0;
}
