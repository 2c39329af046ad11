// End-to-end tests of `ggk lspi`, `ggk experiment` and `ggk reproduce`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::Shell;

TEST(GgkLspi, TabularFeaturesLearnTheOptimalPolicy) {
  testing::TemporaryFolder folder;
  const CommandResult run =
      Ggk("lspi --domain maze:" + testing::MazePath("sutton") +
          " --walks 40 --length 300 --seed 21 --basis tabular --max-iterations 60 --json --out " +
          folder.File("states.csv"));
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["fraction_optimal"], 1.0);
  EXPECT_EQ(j["termination"], "converged");
  EXPECT_LT(j["mse"].get<double>(), 1e-18);
  const std::string table = ReadAll(folder.File("states.csv"));
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "state,x,y,is_goal,v_star,v_hat,policy,optimal_policy,action_optimal,error,q_up,"
            "q_down,q_left,q_right");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 48);
}

// With p = n both diffusion-wavelet constructions span every function of the states, so LSTD-Q
// solves the tabular problem in another basis: the same iterations and the exact solution.
TEST(GgkLspi, BothWaveletConstructionsWithEveryFunctionSolveTheTabularProblem) {
  const std::string base = "lspi --domain maze:" + testing::MazePath("sutton") +
                           " --walks 40 --length 300 --seed 21 --max-iterations 60 --json --basis ";
  const CommandResult tabular = Ggk(base + "tabular");
  ASSERT_EQ(tabular.status, 0) << tabular.err;
  const nlohmann::json t = nlohmann::json::parse(tabular.out);
  for (const std::string construction : {"qr-tree", "spectral"}) {
    const CommandResult run = Ggk(base + "dw --kernels 47 --dw-construction " + construction);
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["dw_construction"], construction);
    EXPECT_EQ(j["fraction_optimal"], 1.0) << construction;
    EXPECT_LT(j["mse"].get<double>(), 1e-18) << construction;
    EXPECT_EQ(j["iterations"], t["iterations"]) << construction;
  }
  const CommandResult bad = Ggk(base + "dw --dw-construction svd");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("svd"));
}

// The sparse path from the command line: auto picks a sparse back-end for tabular and
// compact-support features, reports it with A's non-zeros, gives the weights of the dense path
// (--solver dense-qr), prints progress when asked, and refuses a support where it does not apply.
TEST(GgkLspi, SparseFeaturesAreSolvedSparseAndReportedSo) {
  testing::TemporaryFolder folder;
  const std::string base = "lspi --domain maze:" + testing::MazePath("three_room") +
                           " --walks 5 --length 100 --seed 4 --json --quiet";
  const CommandResult tabular =
      Ggk(base + " --basis tabular --weights-out " + folder.File("a.csv"));
  ASSERT_EQ(tabular.status, 0) << tabular.err;
  const nlohmann::json t = nlohmann::json::parse(tabular.out);
  EXPECT_EQ(t["solver_requested"], "auto");
  EXPECT_THAT(t["solver"].get<std::string>(), ::testing::StartsWith("sparse-"));
  EXPECT_GT(t["unsampled_features"].get<int>(), 0);
  EXPECT_GT(t["nnz"].get<std::int64_t>(), 0);
  EXPECT_EQ(t["basis_nonzeros"], 92);
  EXPECT_EQ(t["support"], "full");
  const CommandResult dense =
      Ggk(base + " --basis tabular --solver dense-qr --weights-out " + folder.File("b.csv"));
  ASSERT_EQ(dense.status, 0) << dense.err;
  EXPECT_EQ(nlohmann::json::parse(dense.out)["solver"], "dense-qr");
  std::istringstream a(ReadAll(folder.File("a.csv")));
  std::istringstream b(ReadAll(folder.File("b.csv")));
  std::string la, lb;
  int rows = 0;
  std::getline(a, la);
  std::getline(b, lb);
  while (std::getline(a, la) && std::getline(b, lb)) {
    const double wa = std::stod(la.substr(la.rfind(',') + 1));
    const double wb = std::stod(lb.substr(lb.rfind(',') + 1));
    EXPECT_NEAR(wa, wb, 1e-9) << la << " / " << lb;
    ++rows;
  }
  EXPECT_EQ(rows, 4 * 92);

  const CommandResult cut =
      Ggk(base + " --basis ggk --kernels 20 --support 1.5 --progress-after 0");
  ASSERT_EQ(cut.status, 0) << cut.err;
  const nlohmann::json c = nlohmann::json::parse(cut.out);
  EXPECT_EQ(c["support"], 1.5);
  EXPECT_LT(c["basis_nonzeros"].get<int>(), 92 * 20);
  EXPECT_THAT(c["solver"].get<std::string>(), ::testing::StartsWith("sparse-"));
  EXPECT_EQ(cut.err, "") << "--quiet prints no progress";
  const CommandResult loud = Ggk("lspi --domain maze:" + testing::MazePath("three_room") +
                                 " --walks 5 --length 100 --basis tabular --progress-after 0");
  ASSERT_EQ(loud.status, 0) << loud.err;
  EXPECT_THAT(loud.err, HasSubstr("ggk lspi: iteration 1, ||dw|| = "));

  const CommandResult gle = Ggk(base + " --basis gle --support 2");
  EXPECT_EQ(gle.status, 2);
  EXPECT_THAT(gle.err, HasSubstr("--support applies to ogk, ggk and ggk-copy, not to --basis gle"));
  EXPECT_EQ(std::count(gle.err.begin(), gle.err.end(), '\n'), 1) << gle.err;
  const CommandResult zero = Ggk(base + " --basis ggk --support 0");
  EXPECT_EQ(zero.status, 2) << zero.err;
  for (const char* bad : {" --support nan", " --progress-after nan"}) {
    const CommandResult nan = Ggk(base + " --basis ggk" + bad);
    EXPECT_EQ(nan.status, 2) << bad;
    EXPECT_THAT(nan.err, HasSubstr(": must be a finite number, not 'nan'")) << bad;
  }
}

// scripts/scale-study --quick end to end, and its plot: every study has rows, every run
// completed, and sparse tabular LSPI gives dense-qr's weights.
TEST(ScaleStudy, QuickRunWritesTheTableAndThePlot) {
  testing::TemporaryFolder folder;
  const CommandResult run = Shell(testing::SourcePath("scripts/scale-study") + " --quick --out " +
                                  folder.File("scale") + " --ggk " + ggk::testing::GgkBinary());
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream table(ReadAll(folder.File("scale/scale.csv")));
  std::string line;
  std::getline(table, line);
  EXPECT_THAT(line, ::testing::StartsWith("study,maze,states,gamma,basis,kernels,sigma,support"));
  std::map<std::string, int> studies;
  int tabular_checked = 0;
  while (std::getline(table, line)) {
    ++studies[line.substr(0, line.find(','))];
    EXPECT_THAT(line, ::testing::EndsWith(",ok")) << line;
    if (line.rfind("tabular,", 0) == 0) {
      // max_weight_difference is the second-to-last field after flags: parse from the end.
      const std::size_t status = line.rfind(',');
      const std::size_t flags = line.rfind(',', status - 1);
      const std::size_t difference = line.rfind(',', flags - 1);
      EXPECT_LT(std::stod(line.substr(difference + 1, flags - difference - 1)), 1e-9) << line;
      ++tabular_checked;
    }
  }
  EXPECT_EQ(studies["states"], 2);
  EXPECT_EQ(studies["kernels"], 2);
  EXPECT_EQ(studies["support"], 8);
  EXPECT_EQ(tabular_checked, 2);
  const CommandResult plot =
      Shell(testing::SourcePath("scripts/plot") + " scale " + folder.File("scale/scale.csv") +
            " --out " + folder.File("scale.png"));
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_TRUE(std::filesystem::exists(folder.File("scale.png")));
  const CommandResult bad = Shell(testing::SourcePath("scripts/plot") + " scale " +
                                  testing::MazePath("sutton") + " --out " + folder.File("x.png"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("not scripts/scale-study's table"));
}

TEST(GgkLspi, GgkWithEnoughKernelsBeatsOgkOnTheTwoRoomMaze) {
  // The paper's Figure 4 in one number each: the same samples and centers, 40 kernels, sigma 5.
  const std::string base = "lspi --domain maze:" + testing::MazePath("two_room") +
                           " --walks 20 --length 500 --kernels 40 --json";
  const CommandResult ggk = Ggk(base + " --basis ggk");
  const CommandResult ogk = Ggk(base + " --basis ogk");
  ASSERT_EQ(ggk.status, 0) << ggk.err;
  ASSERT_EQ(ogk.status, 0) << ogk.err;
  EXPECT_GT(nlohmann::json::parse(ggk.out)["fraction_optimal"].get<double>(),
            nlohmann::json::parse(ogk.out)["fraction_optimal"].get<double>());
}

TEST(GgkExperiment, RunsAConfigAndRefusesBadOnes) {
  testing::TemporaryFolder folder;
  const std::string config = folder.Write(
      "tiny.json", "{\"name\": \"tiny\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                       "\", \"walks\": 4, \"length\": 100, \"trials\": 2, \"methods\": [{\"name\": "
                       "\"GGK\", \"kernels\": [4]}]}");
  const CommandResult run = Ggk("experiment " + config + " --jobs 2 --out " + folder.File("out"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("tiny (2 trials of 4 walks x 100)"));
  EXPECT_TRUE(std::filesystem::exists(folder.File("out/summary.csv")));
  EXPECT_THAT(run.err, HasSubstr("tiny: trial 1 done"));
  const std::string bad = folder.Write("bad.json", "{\"name\": \"x\"}");
  const CommandResult refused = Ggk("experiment " + bad + " --out " + folder.File("bad"));
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr(bad + ": field 'domain': is required"));
  EXPECT_EQ(Ggk("reproduce fig99").status, 2);
}

TEST(GgkReproduce, EveryShippedConfigParses) {
  // Each config the reproductions use is valid; running them is `ggk reproduce all --quick`.
  for (const char* name : {"fig1-4", "fig6-7-sutton", "fig6-7-three_room", "fig8-9-sutton",
                           "fig8-9-three_room", "sensitivity-sutton", "sensitivity-three_room"}) {
    testing::TemporaryFolder folder;
    const std::string config =
        testing::SourcePath(std::string("data/experiments/") + name + ".json");
    // A config with zero quick trials is impossible, so run one method of one trial through a
    // copy with a single trial: parsing and domain loading are what is checked here.
    std::ifstream in(config);
    ASSERT_TRUE(in) << config;
    nlohmann::json j = nlohmann::json::parse(in);
    j["quick_trials"] = 1;
    j["methods"] = nlohmann::json::array({j["methods"][0]});
    j["methods"][0]["kernels"] = 5;
    j["methods"][0]["sigma"] = 5;
    j["domain"] =
        "maze:" + testing::SourcePath(
                      "data/mazes/" +
                      std::string(j["domain"]).substr(std::string(j["domain"]).rfind('/') + 1));
    std::ofstream(folder.File("c.json")) << j.dump();
    const CommandResult run =
        Ggk("experiment " + folder.File("c.json") + " --quick --out " + folder.File("out"));
    EXPECT_EQ(run.status, 0) << name << ": " << run.err;
  }
}

}  // namespace
}  // namespace ggk

namespace ggk {
namespace {

TEST(GgkTune, ReportsTheTunedWidthsAndTheirPolicy) {
  const std::string base = "tune --domain maze:" + testing::MazePath("sutton") +
                           " --kernels 10 --walks 10 --length 200 --json";
  // The Ceres objectives (minimised).
  for (const char* flags :
       {" --objective cv-td", " --objective cv-td --per-kernel", " --objective mspbe",
        " --objective mspbe --per-kernel", " --objective cv-td --per-kernel --shrinkage 0.1",
        " --objective oracle-mse", " --objective cv-td --basis ogk"}) {
    const testing::CommandResult run = testing::Ggk(base + flags);
    ASSERT_EQ(run.status, 0) << flags << ": " << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    for (const char* key : {"sigma", "objective_before", "objective_after", "fraction_optimal",
                            "mse", "tune_ms", "evaluations", "lspi_ms"}) {
      EXPECT_TRUE(j.contains(key)) << flags << " " << key;
    }
    EXPECT_LE(j["objective_after"].get<double>(), j["objective_before"].get<double>() * (1 + 1e-9))
        << flags;
    EXPECT_GE(j["sigma"].get<double>(), 0.25);
    EXPECT_LE(j["sigma"].get<double>(), 30.0);
    EXPECT_EQ(j.contains("sigmas"), std::string(flags).find("--per-kernel") != std::string::npos);
    EXPECT_GT(j["evaluations"].get<int>(), 0);
    if (j.contains("sigmas")) {
      EXPECT_EQ(j["sigmas"].size(), 10u);
    }
  }
  // The default, policy-value (maximised): a search whose evaluations are LSPI runs, one per
  // width tried, each listed with its score.
  for (const char* flags : {"", " --basis ogk"}) {
    const testing::CommandResult run = testing::Ggk(base + flags);
    ASSERT_EQ(run.status, 0) << flags << ": " << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["objective"], "policy-value");
    EXPECT_EQ(j["scan"].size(), j["evaluations"].get<std::size_t>());
    double best = -1.0;
    for (const auto& tried : j["scan"]) best = std::max(best, tried[1].get<double>());
    EXPECT_EQ(j["objective_after"].get<double>(), best) << flags;
    EXPECT_LE(j["evaluations"].get<int>(), 14);
    EXPECT_GE(j["sigma"].get<double>(), 0.25);
    EXPECT_LE(j["sigma"].get<double>(), 30.0);
  }
  // policy-value with --per-kernel: the searched width, then a Ceres refinement per kernel,
  // reported with its score and whether it was kept (kept: the widths are the refined ones).
  for (const char* refine : {"", " --refine-objective mspbe"}) {
    const testing::CommandResult per_kernel = testing::Ggk(base + " --per-kernel" + refine);
    ASSERT_EQ(per_kernel.status, 0) << per_kernel.err;
    const nlohmann::json j = nlohmann::json::parse(per_kernel.out);
    EXPECT_EQ(j["refine_objective"], *refine ? "mspbe" : "cv-td");
    ASSERT_EQ(j["sigmas"].size(), 10u);
    EXPECT_EQ(j["evaluations"].get<std::size_t>(), j["scan"].size() + 1);
    double best = -1.0;
    for (const auto& tried : j["scan"]) best = std::max(best, tried[1].get<double>());
    const double refined = j["refined_score"].get<double>();
    EXPECT_EQ(j["refined"].get<bool>(), refined >= best);
    EXPECT_EQ(j["objective_after"].get<double>(), j["refined"].get<bool>() ? refined : best);
    if (!j["refined"].get<bool>()) {
      for (const auto& w : j["sigmas"]) EXPECT_EQ(w.get<double>(), j["sigma"].get<double>());
    }
  }
  // Bounds that exclude the Ceres objectives' default starts: policy-value has no starts.
  for (const char* flags : {" --min-sigma 4", " --min-sigma 4 --per-kernel"}) {
    const testing::CommandResult bounded = testing::Ggk(base + flags);
    ASSERT_EQ(bounded.status, 0) << flags << ": " << bounded.err;
    const nlohmann::json j = nlohmann::json::parse(bounded.out);
    EXPECT_GE(j["sigma"].get<double>(), 4.0) << flags;
    for (const auto& tried : j["scan"]) EXPECT_GE(tried[0].get<double>(), 4.0) << flags;
  }
  // A compact support: policy-value searches the cut kernels, and the width it keeps gives, in
  // ggk lspi with the same support, samples and seed, the same policy's scores.
  const testing::CommandResult cut = testing::Ggk(base + " --support 2");
  ASSERT_EQ(cut.status, 0) << cut.err;
  const nlohmann::json tuned_cut = nlohmann::json::parse(cut.out);
  EXPECT_EQ(tuned_cut["support"].get<double>(), 2.0);
  const testing::CommandResult again =
      testing::Ggk("lspi --domain maze:" + testing::MazePath("sutton") +
                   " --basis ggk --kernels 10 --walks 10 --length 200 --json --support 2 --sigma " +
                   tuned_cut["sigma"].dump());
  ASSERT_EQ(again.status, 0) << again.err;
  const nlohmann::json direct = nlohmann::json::parse(again.out);
  EXPECT_EQ(direct["fraction_optimal"], tuned_cut["fraction_optimal"]);
  EXPECT_EQ(direct["mse"], tuned_cut["mse"]);
  for (const char* flags : {" --support 2 --objective mspbe", " --support 2 --per-kernel"}) {
    const testing::CommandResult no = testing::Ggk(base + flags);
    EXPECT_EQ(no.status, 2) << flags;
    EXPECT_THAT(no.err, ::testing::HasSubstr("a compact support (C = 2) is tuned by policy-value"))
        << flags;
  }
  const testing::CommandResult refused =
      testing::Ggk(base + " --per-kernel --refine-objective policy-value");
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, ::testing::HasSubstr("--refine-objective"));
  const testing::CommandResult text =
      testing::Ggk("tune --domain maze:" + testing::MazePath("sutton") +
                   " --kernels 10 --walks 10 --length 200 --objective mspbe");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_THAT(text.out, ::testing::HasSubstr("tuned one width by mspbe"));
  EXPECT_THAT(text.out, ::testing::HasSubstr("objective evaluations"));
  const testing::CommandResult bounded = testing::Ggk(
      base + " --objective cv-td --min-sigma 2 --max-sigma 9 --starts 3,8 --all-starts");
  ASSERT_EQ(bounded.status, 0) << bounded.err;
  const double sigma = nlohmann::json::parse(bounded.out)["sigma"].get<double>();
  EXPECT_GE(sigma, 2.0);
  EXPECT_LE(sigma, 9.0);
  const testing::CommandResult scanned =
      testing::Ggk(base + " --min-sigma 2 --max-sigma 8 --starts 3,6 --scan 3 --objective mspbe");
  ASSERT_EQ(scanned.status, 0) << scanned.err;
  const nlohmann::json scan = nlohmann::json::parse(scanned.out)["scan"];
  ASSERT_EQ(scan.size(), 3u);
  EXPECT_DOUBLE_EQ(scan[0][0].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(scan[1][0].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(scan[2][0].get<double>(), 8.0);
  for (const auto& point : scan) EXPECT_GT(point[1].get<double>(), 0.0);
  const testing::CommandResult outside =
      testing::Ggk(base + " --objective cv-td --min-sigma 2 --starts 1");
  EXPECT_EQ(outside.status, 2);
  EXPECT_THAT(outside.err, ::testing::HasSubstr("start 1 is outside [2, 30]"));
  const testing::CommandResult no_starts = testing::Ggk(base + " --starts 3");
  EXPECT_EQ(no_starts.status, 2);
  EXPECT_THAT(no_starts.err, ::testing::HasSubstr("policy-value has no starts"));
  EXPECT_EQ(testing::Ggk(base + " --basis gle").status, 2);
  EXPECT_EQ(testing::Ggk(base + " --objective msbe").status, 2);
  EXPECT_EQ(testing::Ggk(base + " --folds 1").status, 2);
}

}  // namespace
}  // namespace ggk
