// End-to-end tests of `ggk basis` and of scripts/plot on its output.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ggk/bases/diffusion_wavelet_basis.h"
#include "ggk/bases/state_basis_factory.h"
#include "ggk/graph/sample_graph.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::Shell;

class GgkBasis : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(
        Ggk("sample" + maze_flag_ + " --walks 20 --length 300 --seed 2 --out " + samples_).status,
        0);
  }
  testing::TemporaryFolder folder_;
  std::string maze_path_ = testing::MazePath("sutton");
  std::string maze_flag_ = " --domain maze:" + testing::MazePath("sutton");
  std::string samples_ = folder_.File("s.csv");
};

TEST_F(GgkBasis, CsvEqualsTheLibraryForEveryFamily) {
  const GridWorld maze = GridWorld::FromFile(maze_path_);
  const SampleSet samples = SampleSet::ReadCsv(samples_, &maze);
  const Graph graph = BuildSampleGraph(samples, maze);
  for (const char* family : {"ogk", "ggk", "gle", "dw"}) {
    const std::string csv = folder_.File(std::string(family) + ".csv");
    const CommandResult run =
        Ggk("basis" + maze_flag_ + " --samples " + samples_ + " --basis " + family +
            " --kernels 8 --seed 5 --out " + csv + " --json" +
            (std::string(family) == "ogk" || std::string(family) == "ggk" ? " --sigma 3" : ""));
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["states"], 47);
    EXPECT_EQ(j["kernels"], 8);
    BasisOptions options;
    options.type = BasisTypeFromString(family);
    options.num_features = 8;
    options.sigma = 3.0;
    Rng rng = Rng::ForStream(5, 0, StreamPurpose::kCenters);
    const auto basis = CreateStateBasis(options, maze, graph, rng);
    if (!basis->centers().empty()) {
      EXPECT_EQ(j["centers"].get<std::vector<StateId>>(), basis->centers());
    }
    if (options.type == BasisType::kLaplacianEigen) {
      EXPECT_EQ(j["eigenvalues"].size(), 8u);
    }
    if (options.type == BasisType::kDiffusionWavelet) {
      EXPECT_FALSE(j["level_sizes"].empty());
    }
    std::istringstream in(ReadAll(csv));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "state,x,y,f0,f1,f2,f3,f4,f5,f6,f7");
    for (StateId s = 0; std::getline(in, line); ++s) {
      std::vector<double> fields;
      std::stringstream row(line);
      for (std::string field; std::getline(row, field, ',');) fields.push_back(std::stod(field));
      ASSERT_EQ(fields.size(), 11u);
      EXPECT_EQ(fields[1], maze.x(s));
      EXPECT_EQ(fields[2], maze.y(s));
      for (int k = 0; k < 8; ++k)
        EXPECT_EQ(fields[3 + k], basis->values()(s, k)) << family << " " << s << " " << k;
    }
  }
}

TEST_F(GgkBasis, SpectralWaveletsEqualTheLibraryAndReportTheirLevels) {
  const GridWorld maze = GridWorld::FromFile(maze_path_);
  const Graph graph = BuildSampleGraph(SampleSet::ReadCsv(samples_, &maze), maze);
  const std::string csv = folder_.File("dw.csv");
  const CommandResult run =
      Ggk("basis" + maze_flag_ + " --samples " + samples_ +
          " --basis dw --dw-construction spectral --kernels 6 --out " + csv + " --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  DiffusionWaveletBasis::Options options;
  options.num_features = 6;
  options.construction = DiffusionWaveletConstruction::kSpectral;
  const DiffusionWaveletBasis basis(graph, options);
  EXPECT_EQ(j["construction"], "spectral");
  EXPECT_EQ(j["dw_solver"], basis.solver());
  EXPECT_EQ(j["first_level"], basis.first_level());
  EXPECT_EQ(j["level_sizes"].get<std::vector<int>>(), basis.level_sizes());
  std::istringstream in(ReadAll(csv));
  std::string line;
  std::getline(in, line);
  for (StateId s = 0; std::getline(in, line); ++s) {
    std::stringstream row(line);
    std::vector<double> fields;
    for (std::string field; std::getline(row, field, ',');) fields.push_back(std::stod(field));
    ASSERT_EQ(fields.size(), 9u);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(fields[3 + k], basis.values()(s, k)) << s << " " << k;
  }
  // Progress: one line per built level once past --progress-after, none with --quiet.
  const std::string tree =
      "basis" + maze_flag_ + " --samples " + samples_ + " --basis dw --kernels 6";
  const CommandResult loud = Ggk(tree + " --progress-after 0");
  ASSERT_EQ(loud.status, 0) << loud.err;
  const auto lines = std::count(loud.err.begin(), loud.err.end(), '\n');
  EXPECT_EQ(lines,
            static_cast<long>(
                nlohmann::json::parse(Ggk(tree + " --json --quiet").out)["level_sizes"].size()));
  EXPECT_THAT(loud.err, HasSubstr("ggk: diffusion wavelets level 1: "));
  EXPECT_EQ(Ggk(tree + " --progress-after 0 --quiet").err, "");
  EXPECT_EQ(Ggk(tree).err, "");  // the tree on 47 states takes far less than 2 s
  // Both constructions check their dense matrices against the memory budget before allocating.
  for (const std::string construction : {"qr-tree", "spectral"}) {
    const CommandResult small = Shell("GGK_MEMORY_LIMIT=60K " + ggk::testing::GgkBinary() + " " +
                                      tree + " --dw-construction " + construction);
    EXPECT_EQ(small.status, 3) << construction;
    EXPECT_THAT(small.err, HasSubstr("47-state")) << construction;
    EXPECT_THAT(small.err, HasSubstr("more than the 61440 bytes ggk may use")) << construction;
  }
  const CommandResult local =
      Ggk("basis" + maze_flag_ + " --samples " + samples_ +
          " --basis dw --dw-construction spectral --dw-order local-first --kernels 6");
  EXPECT_EQ(local.status, 2);
  EXPECT_THAT(local.err, HasSubstr("local-first needs the qr-tree construction"));
  const CommandResult unknown =
      Ggk("basis" + maze_flag_ + " --samples " + samples_ + " --basis dw --dw-construction svd");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("svd"));
}

TEST_F(GgkBasis, PlotDrawsTheBasisOverTheMaze) {
  const std::string csv = folder_.File("ggk.csv");
  ASSERT_EQ(
      Ggk("basis" + maze_flag_ + " --samples " + samples_ + " --kernels 4 --out " + csv).status, 0);
  const std::string png = folder_.File("ggk.png");
  const CommandResult run = Shell(testing::SourcePath("scripts/plot") + " basis " + csv +
                                  " --maze " + maze_path_ + " --features 0,1,2,3 --out " + png);
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_EQ(ReadAll(png).substr(1, 3), "PNG");
  const CommandResult bad = Shell(testing::SourcePath("scripts/plot") + " basis " + csv +
                                  " --maze " + maze_path_ + " --features 9 --out " + png);
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("no column f9"));
}

TEST_F(GgkBasis, BadRequestsExitWithStatusTwo) {
  const std::string base = "basis" + maze_flag_ + " --samples " + samples_;
  CommandResult run = Ggk(base + " --kernels 48");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("p = 48 exceeds the 47 states"));
  run = Ggk(base + " --center-strategy explicit --centers 1,2,2 --kernels 3");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("appears twice"));
  run = Ggk(base + " --centers 1,2");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--centers needs --center-strategy explicit"));
  run = Ggk(base + " --basis gle --kernels 60");
  EXPECT_EQ(run.status, 2);
  run = Ggk(base + " --sigma -1");
  EXPECT_EQ(run.status, 2);
}

}  // namespace
}  // namespace ggk
