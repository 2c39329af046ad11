#include "ggk/core/sample_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/domains/grid_world.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::ReadAll;

using ::testing::HasSubstr;
using testing::TemporaryFolder;

TEST(SampleSet, CsvRoundTripIsExact) {
  TemporaryFolder folder;
  Rng rng(17);
  SampleSet samples;
  for (int i = 0; i < 500; ++i) {
    // Rewards with full 53-bit mantissas, tiny and huge magnitudes and negative zero.
    const double r = i == 0 ? -0.0
                            : (rng.UniformDouble() - 0.5) *
                                  std::pow(10.0, static_cast<int>(rng.UniformInt(40)) - 20);
    samples.push_back({static_cast<StateId>(rng.UniformInt(1000)),
                       static_cast<ActionId>(rng.UniformInt(4)), r,
                       static_cast<StateId>(rng.UniformInt(1000)), rng.UniformInt(2) == 1});
  }
  const std::string path = folder.File("samples.csv");
  samples.WriteCsv(path);
  const SampleSet back = SampleSet::ReadCsv(path);
  ASSERT_EQ(back.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(back[i], samples[i]) << "sample " << i;
    EXPECT_EQ(std::signbit(back[i].r), std::signbit(samples[i].r));
  }
  EXPECT_EQ(ReadAll(path).substr(0, 23), "s,a,r,s_next,absorbing\n");
}

TEST(SampleSet, ColumnsMayComeInAnyOrder) {
  TemporaryFolder folder;
  const std::string path =
      folder.Write("x.csv", "absorbing,s_next,r,a,s\n1,4,0.5,2,3\n\n0,0,-1,0,1\n");
  const SampleSet samples = SampleSet::ReadCsv(path);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0], (Sample{3, 2, 0.5, 4, true}));
  EXPECT_EQ(samples[1], (Sample{1, 0, -1.0, 0, false}));
}

// Reads `text` as a sample file (checked against the tiny maze) and returns the error.
ParseError ReadFailure(const std::string& text, bool with_domain = false) {
  TemporaryFolder folder;
  const std::string path = folder.Write("bad.csv", text);
  const GridWorld maze = GridWorld::FromString("..G\n...\n", "tiny");
  try {
    SampleSet::ReadCsv(path, with_domain ? &maze : nullptr);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return ParseError("", 0, 0, "");
}

TEST(SampleSetCsv, WrongHeaderNamesTheColumn) {
  const ParseError e = ReadFailure("s,a,reward,s_next,absorbing\n0,0,0,0,0\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 5);
  EXPECT_THAT(e.reason(), HasSubstr("unknown column 'reward'"));
  EXPECT_THAT(ReadFailure("s,a,r,s_next\n").reason(), HasSubstr("lacks column 'absorbing'"));
  EXPECT_THAT(ReadFailure("s,a,r,s,s_next,absorbing\n").reason(), HasSubstr("'s' appears twice"));
  EXPECT_THAT(ReadFailure("").reason(), HasSubstr("file is empty"));
}

TEST(SampleSetCsv, NonNumericFieldNamesLineAndColumn) {
  const ParseError e = ReadFailure("s,a,r,s_next,absorbing\n0,1,0,1,0\n0,1,abc,1,0\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 5);
  EXPECT_THAT(e.reason(), HasSubstr("field 'r' = 'abc' is not a number"));
  EXPECT_THAT(ReadFailure("s,a,r,s_next,absorbing\n1.5,0,0,1,0\n").reason(),
              HasSubstr("field 's' = '1.5' is not an integer"));
  EXPECT_THAT(ReadFailure("s,a,r,s_next,absorbing\n0,0,nan,1,0\n").reason(),
              HasSubstr("not finite"));
  EXPECT_THAT(ReadFailure("s,a,r,s_next,absorbing\n0,0,0,1,2\n").reason(),
              HasSubstr("must be 0 or 1"));
  EXPECT_THAT(ReadFailure("s,a,r,s_next,absorbing\n0,0,0,1\n").reason(),
              HasSubstr("row has 4 fields"));
  EXPECT_THAT(ReadFailure("s,a,r,s_next,absorbing\n-1,0,0,1,0\n").reason(), HasSubstr("negative"));
}

TEST(SampleSetCsv, StateOrActionOutOfRangeOrDisallowedNamesTheLine) {
  const std::string header = "s,a,r,s_next,absorbing\n0,3,0,1,0\n";
  ParseError e = ReadFailure(header + "6,0,0,1,0\n", true);
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.reason(), HasSubstr("state s = 6 is outside [0, 6)"));
  EXPECT_THAT(ReadFailure(header + "0,0,0,9,0\n", true).reason(), HasSubstr("s_next = 9"));
  EXPECT_THAT(ReadFailure(header + "0,4,0,1,0\n", true).reason(),
              HasSubstr("action a = 4 is outside"));
  e = ReadFailure(header + "0,0,0,1,0\n", true);  // up from the top row
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.reason(), HasSubstr("action a = 0 (up) is not allowed in state s = 0"));
}

TEST(SampleSetCsv, MissingFileIsAnError) {
  try {
    SampleSet::ReadCsv("/nonexistent/samples.csv");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/samples.csv: cannot open"));
  }
}

TEST(WriteFileAtomically, FailureLeavesTheOldFileIntact) {
  TemporaryFolder folder;
  const std::string path = folder.Write("out.csv", "old contents\n");
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << "partial";
                                     throw IoError("simulated failure");
                                   }),
               IoError);
  EXPECT_EQ(ReadAll(path), "old contents\n");
  // No temporary file is left behind.
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(SampleSet().WriteCsv("/nonexistent/folder/out.csv"), IoError);
}

}  // namespace
}  // namespace ggk
