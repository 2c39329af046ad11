#include "ggk/core/memory_estimate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/core/sample_set.h"
#include "ggk/domains/grid_world.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

// Sets GGK_MEMORY_LIMIT for one test and restores the previous value.
class ScopedMemoryLimit {
 public:
  explicit ScopedMemoryLimit(const char* limit) {
    if (const char* old = ::getenv("GGK_MEMORY_LIMIT")) old_ = old;
    ::setenv("GGK_MEMORY_LIMIT", limit, 1);
  }
  ~ScopedMemoryLimit() {
    if (old_.empty()) {
      ::unsetenv("GGK_MEMORY_LIMIT");
    } else {
      ::setenv("GGK_MEMORY_LIMIT", old_.c_str(), 1);
    }
  }

 private:
  std::string old_;
};

TEST(MemoryEstimate, SumsItsPartsAndNamesTheLargest) {
  MemoryEstimate estimate;
  estimate.Add("samples", 1000, 24).Add("A matrix", 100 * 100, 16).Add("nothing", 0, 8);
  EXPECT_DOUBLE_EQ(estimate.bytes(), 1000.0 * 24 + 100.0 * 100 * 16);
  // 184,000 bytes = 179.7 KiB; the A matrix (156.2 KiB) first, the empty part left out.
  EXPECT_EQ(estimate.Describe(), "179.7 KiB: A matrix 156.2 KiB, samples 23.4 KiB");
  MemoryEstimate twice;
  twice.Add(estimate, 2.0);
  EXPECT_DOUBLE_EQ(twice.bytes(), 2 * estimate.bytes());
}

TEST(MemoryEstimate, ReadableBytesUsesPowersOf1024) {
  EXPECT_EQ(ReadableBytes(512), "512 bytes");
  EXPECT_EQ(ReadableBytes(60 * 1024), "60.0 KiB");
  EXPECT_EQ(ReadableBytes(1.5 * 1024 * 1024 * 1024), "1.5 GiB");
}

TEST(MemoryEstimate, AbsurdCountsGiveAHugeEstimateNotAWrappedOne) {
  // 2^64 - 1 pairs of 8 bytes wraps to a small number in 64-bit integers.
  MemoryEstimate estimate;
  estimate.Add("pairs", 18446744073709551615.0, 8);
  EXPECT_GT(estimate.bytes(), 1e20);
  try {
    estimate.Check("--random-pairs 18446744073709551615");
    FAIL() << "not refused";
  } catch (const ResourceExhausted& e) {
    EXPECT_THAT(e.what(), HasSubstr("--random-pairs 18446744073709551615 needs about 128.0 EiB"));
    EXPECT_THAT(e.what(), HasSubstr("GGK_MEMORY_LIMIT raises it"));
  }
}

TEST(MemoryEstimate, ChecksAgainstTheBudgetFromTheEnvironment) {
  const ScopedMemoryLimit limit("1M");
  MemoryEstimate fits;
  fits.Add("rows", 1024, 1024);  // exactly the budget
  EXPECT_NO_THROW(fits.Check("rows"));
  MemoryEstimate over;
  over.Add("rows", 1025, 1024);
  EXPECT_THAT([&] { over.Check("the rows"); },
              ::testing::ThrowsMessage<ResourceExhausted>(
                  HasSubstr("the rows needs about 1.0 MiB, more than the 1048576 bytes ggk may use "
                            "(GGK_MEMORY_LIMIT raises it)")));
}

TEST(MemoryEstimate, TheSamplerRefusesBeforeAllocating) {
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  RandomWalkSampler::Options options;
  // The largest protocol the rules allow: 10^6 series of 10^8 transitions.
  options.num_walks = 1'000'000;
  options.walk_length = 100'000'000;
  const RandomWalkSampler sampler(options);
  EXPECT_DOUBLE_EQ(sampler.Memory().bytes(), 1e14 * sizeof(Sample));
  Rng rng(1);
  EXPECT_THAT([&] { sampler.Sample(maze, rng); },
              ::testing::ThrowsMessage<ResourceExhausted>(
                  HasSubstr("1000000 random-walk series of 100000000 transitions needs")));
  // Continuous samples of d coordinates: s and s_next, the reward, the action, the flag.
  EXPECT_DOUBLE_EQ(sampler.Memory(2).bytes(), 1e14 * (32 + 8 + sizeof(ActionId) + 1));
}

TEST(MemoryEstimate, AMazeIsCheckedBeforeItsTablesAreFilled) {
  const ScopedMemoryLimit limit("64K");
  std::string text;
  for (int r = 0; r < 40; ++r) text += std::string(40, r == 0 ? 'G' : '.') + "\n";
  // 1,600 cells: 1,600 x (4 x 40 + 64) bytes of tables, more than 64 KiB.
  EXPECT_THAT([&] { GridWorld::FromString(text, "big.txt", GridWorld::Options()); },
              ::testing::ThrowsMessage<ResourceExhausted>(
                  HasSubstr("big.txt: a maze of 40 x 40 cells needs about")));
  std::string small;
  for (int r = 0; r < 10; ++r) small += std::string(10, r == 0 ? 'G' : '.') + "\n";
  EXPECT_EQ(GridWorld::FromString(small, "small.txt", GridWorld::Options()).num_states(), 100);
}

}  // namespace
}  // namespace ggk
