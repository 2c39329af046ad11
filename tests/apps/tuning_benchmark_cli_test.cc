// ggk reproduce tuning on a small data folder: every layout's config runs, and the benchmark
// tables carry each layout's tuning.csv shares and their summary per half.

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::TemporaryFolder;

std::vector<std::vector<std::string>> Csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream f(line);
    for (std::string field; std::getline(f, field, ',');) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

std::string Config(const std::string& name, const std::string& layout) {
  return "{\"name\": \"" + name + "\", \"domain\": \"maze:../../" + layout +
         "\", \"walks\": 10, \"length\": 200, \"trials\": 4, \"quick_trials\": 2, \"seed\": 1, "
         "\"methods\": ["
         "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": [1, 5, 20], \"kernels\": [10]},"
         "{\"name\": \"GGK-pv\", \"basis\": \"ggk\", \"sigma\": [5], \"kernels\": [10], "
         "\"tune\": \"policy-value\", \"tune_min_sigma\": 1, \"tune_max_sigma\": 20},"
         "{\"name\": \"GGK-pvpk\", \"basis\": \"ggk\", \"sigma\": [5], \"kernels\": [10], "
         "\"tune\": \"policy-value\", \"tune_per_kernel\": true, \"tune_min_sigma\": 1, "
         "\"tune_max_sigma\": 20}]}";
}

TEST(GgkReproduceTuning, SummarisesEveryLayoutsTuningTable) {
  TemporaryFolder folder;
  std::filesystem::create_directories(folder.File("data/experiments/tuning"));
  ASSERT_EQ(Ggk("maze --size 12x9 --rooms 3 --seed 1 --out " + folder.File("data/a.txt")).status,
            0);
  ASSERT_EQ(Ggk("maze --size 14x8 --rooms 2 --goals 2 --seed 2 --out " + folder.File("data/b.txt"))
                .status,
            0);
  folder.Write("data/experiments/tuning/tuning-design-00.json",
               Config("tuning-design-00", "a.txt"));
  folder.Write("data/experiments/tuning/tuning-heldout-01.json",
               Config("tuning-heldout-01", "b.txt"));
  const CommandResult r = Ggk("reproduce tuning --quick --data " + folder.File("data") + " --out " +
                              folder.File("out"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("width-selection benchmark"));
  const auto rows = Csv(ReadAll(folder.File("out/tuning/benchmark-quick.csv")));
  ASSERT_EQ(rows.size(), 5u);  // header, two tuned methods at one p per layout
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string layout = rows[i][0];
    // The share is the layout's own tuning.csv share.
    const auto own = Csv(ReadAll(folder.File("out/tuning/" + layout + "-quick/tuning.csv")));
    ASSERT_EQ(own.size(), 3u);
    const std::size_t row = rows[i][2] == own[1][1] ? 1 : 2;
    EXPECT_EQ(rows[i][2], own[row][1]) << layout;
    EXPECT_EQ(std::stod(rows[i][8]), std::stod(own[row][10])) << layout;
    EXPECT_EQ(rows[i][1], layout.find("design") != std::string::npos ? "design" : "heldout");
  }
  const auto summary = Csv(ReadAll(folder.File("out/tuning/benchmark-summary-quick.csv")));
  ASSERT_EQ(summary.size(), 5u);
  EXPECT_EQ(summary[1][0], "design");
  EXPECT_EQ(summary[3][0], "heldout");
  // scripts/tuning-table: the paired difference of the two tuned methods, per half, equals the
  // difference of their tuned fractions in benchmark-quick.csv (one layout per half here).
  const CommandResult table =
      testing::Shell(testing::SourcePath("scripts/tuning-table") + " " + folder.File("out") +
                     " --quick --paired GGK-pvpk,GGK-pv");
  ASSERT_EQ(table.status, 0) << table.err;
  for (const std::string split : {"design", "heldout"}) {
    double pvpk = 0.0, pv = 0.0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (rows[i][1] != split) continue;
      (rows[i][2] == "GGK-pvpk" ? pvpk : pv) = std::stod(rows[i][7]);
    }
    EXPECT_THAT(table.out, HasSubstr(fmt::format("| {} | 10 | 1 | {:+.3f} (no interval) |", split,
                                                 pvpk - pv)));
  }
  const CommandResult unknown =
      testing::Shell(testing::SourcePath("scripts/tuning-table") + " " + folder.File("out") +
                     " --quick --paired GGK-x,GGK-pv");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("--paired GGK-x,GGK-pv"));
}

TEST(GgkReproduceTuning, NamesAMissingBenchmark) {
  TemporaryFolder folder;
  std::filesystem::create_directories(folder.File("data/experiments"));
  const CommandResult r = Ggk("reproduce tuning --quick --data " + folder.File("data"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("data/tuning/generate"));
  // The Khepera's factorial is written by its script from the sensitivity study's results.
  const CommandResult factorial =
      Ggk("reproduce khepera-factorial --quick --data " + folder.File("data"));
  EXPECT_EQ(factorial.status, 2);
  EXPECT_THAT(factorial.err, HasSubstr("scripts/khepera-factorial writes them"));
}

}  // namespace
}  // namespace ggk
