#include "ggk/core/continuous_sample_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;
using testing::TemporaryFolder;

std::string ErrorOf(const std::string& path, int min_actions = 0) {
  try {
    ContinuousSampleSet::ReadCsv(path, min_actions);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ContinuousSampleSet, CsvRoundTripIsExact) {
  Rng rng(7);
  ContinuousSampleSet set(3, 4);
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd s(3);
    Eigen::VectorXd t(3);
    // Values that need all 17 digits, tiny and huge magnitudes, and exact zeros.
    for (int k = 0; k < 3; ++k) {
      s[k] =
          (rng.UniformDouble() - 0.5) * std::pow(10.0, static_cast<int>(rng.UniformInt(40)) - 20);
      t[k] = i % 5 == 0 ? 0.0 : rng.UniformDouble() / 3.0;
    }
    set.Add(s, static_cast<ActionId>(rng.UniformInt(4)), rng.UniformDouble() - 0.5, t, i % 7 == 0);
  }
  TemporaryFolder folder;
  set.WriteCsv(folder.File("s.csv"));
  const ContinuousSampleSet back = ContinuousSampleSet::ReadCsv(folder.File("s.csv"));
  EXPECT_EQ(back, set);
  EXPECT_EQ(back.dimension(), 3);
  // A second write of the read set gives the same bytes.
  back.WriteCsv(folder.File("t.csv"));
  EXPECT_EQ(testing::ReadAll(folder.File("s.csv")), testing::ReadAll(folder.File("t.csv")));
}

TEST(ContinuousSampleSet, ActionCountIsLargestIndexPlusOneOrTheCountGiven) {
  TemporaryFolder folder;
  const std::string path =
      folder.Write("s.csv", "s0,a,r,t0,terminal\n0.5,0,1,0.25,0\n0.25,2,0,0.5,1\n");
  EXPECT_EQ(ContinuousSampleSet::ReadCsv(path).num_actions(), 3);
  EXPECT_EQ(ContinuousSampleSet::ReadCsv(path, 5).num_actions(), 5);
  // Fewer actions than the file uses is a mistake (issue 31, item 6), refused at the row.
  EXPECT_THAT(ErrorOf(path, 2), HasSubstr("s.csv:3:6: field 'a' = 2 is not an action of the 2"));
  const ContinuousSampleSet set = ContinuousSampleSet::ReadCsv(path);
  EXPECT_TRUE(set.terminal(1));
  EXPECT_EQ(set.next_state(0)[0], 0.25);
}

TEST(ContinuousSampleSet, EveryBadFileIsAnErrorWithItsPosition) {
  TemporaryFolder folder;
  const auto error = [&](const std::string& text) { return ErrorOf(folder.Write("x.csv", text)); };
  EXPECT_THAT(error(""), HasSubstr("x.csv:1:1: file is empty"));
  EXPECT_THAT(error("s0,a,r\n"), HasSubstr("the header has 3 columns"));
  EXPECT_THAT(error("s0,s1,a,r,t1,t0,terminal\n"),
              HasSubstr(":1:11: header column 5 is 't1', expected 't0'"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,0,0,1\n"), HasSubstr("x.csv:2:1: row has 4 fields"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,0,0,1,0\nx,0,0,1,0\n"),
              HasSubstr("x.csv:3:1: field 's0' = 'x' is not a number"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,0,0,inf,0\n"), HasSubstr(":2:7: field 't0'"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,1.5,0,1,0\n"),
              HasSubstr(":2:3: field 'a' = '1.5' is not an integer"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,-1,0,1,0\n"), HasSubstr(":2:3: field 'a' = -1 must be"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,5000,0,1,0\n"), HasSubstr("field 'a' = 5000"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,0,0,1,2\n"),
              HasSubstr(":2:9: field 'terminal' = 2 must be 0 or 1"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n"), HasSubstr("holds no samples"));
  // Finite but huge (issue 31): beyond the coordinate bound, with the field's position.
  EXPECT_THAT(error("s0,s1,a,r,t0,t1,terminal\n1,2,0,0,1,2,0\n1,1e308,0,0,1,2,0\n"),
              HasSubstr("x.csv:3:3: field 's1' = '1e308' is outside |x| <= 1e100"));
  EXPECT_THAT(error("s0,a,r,t0,terminal\n1,0,0,-1.5e100,0\n"),
              HasSubstr(":2:7: field 't0' = '-1.5e100' is outside |x| <= 1e100"));
  EXPECT_THAT(ErrorOf(folder.File("missing.csv")), HasSubstr("missing.csv"));
  EXPECT_THROW(
      ContinuousSampleSet::ReadCsv(folder.Write("y.csv", "s0,a,r,t0,terminal\n1,0,0,1,0\n"), 5000),
      InvalidArgument);
}

TEST(ContinuousSampleSet, AddChecksSizesActionsAndFiniteness) {
  ContinuousSampleSet set(2, 2);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(set.Add(Eigen::VectorXd::Zero(3), 0, 0, ok, false), InvalidArgument);
  EXPECT_THROW(set.Add(ok, 2, 0, ok, false), InvalidArgument);
  EXPECT_THROW(set.Add(ok, 0, std::nan(""), ok, false), InvalidArgument);
  Eigen::VectorXd bad = ok;
  bad[1] = INFINITY;
  EXPECT_THROW(set.Add(ok, 0, 0, bad, false), InvalidArgument);
  bad[1] = -2 * ContinuousSampleSet::kMaxCoordinate;
  EXPECT_THROW(set.Add(bad, 0, 0, ok, false), InvalidArgument);
  EXPECT_TRUE(set.empty());
  bad[1] = ContinuousSampleSet::kMaxCoordinate;  // the bound itself is accepted
  set.Add(bad, 0, 0, ok, false);
  EXPECT_EQ(set.size(), 1u);
  EXPECT_THROW(ContinuousSampleSet(0, 2), InvalidArgument);
  EXPECT_THROW(ContinuousSampleSet(2, 0), InvalidArgument);
}

}  // namespace
}  // namespace ggk
