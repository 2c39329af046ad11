// Regression tests of the hardening issue: every defect a careful user found, through the binary
// as they met it. Each asserts the exit status and the one-line reason.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ggk/bases/diffusion_wavelet_basis.h"
#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/state_basis_factory.h"
#include "ggk/core/mdp.h"
#include "ggk/core/number_rule.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/solvers/lspi.h"
#include "ggk/solvers/lstdq.h"
#include "ggk/solvers/width_tuner.h"
#include "ggk/validation/tuned_trial.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string& Maze() {
  static const std::string maze = "--domain maze:" + testing::MazePath("sutton");
  return maze;
}

// One line on stderr, at most about 300 characters.
void ExpectOneLine(const CommandResult& run) {
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_LE(run.err.size(), 310u) << run.err;
}

TEST(GgkHardening, EmptyGoalListIsAnErrorNotACrash) {
  testing::TemporaryFolder folder;
  const std::string config =
      folder.Write("c.json", "{\"name\": \"x\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                                 "\", \"goals\": [], \"methods\": [{\"name\": \"G\"}]}");
  const CommandResult run = Ggk("experiment " + config + " --out " + folder.File("out"));
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr("field 'goals': has 0 items; at least 1 needed"));
  ExpectOneLine(run);
  EXPECT_FALSE(std::filesystem::exists(folder.File("out/config.json")));
}

TEST(GgkHardening, SeedsAreExactIntegers) {
  testing::TemporaryFolder folder;
  for (const char* seed : {"-1", "18446744073709551616", "1e23", "1.5", "0x10"}) {
    const CommandResult run = Ggk("sample " + Maze() + " --walks 1 --length 5 --seed " + seed +
                                  " --out " + folder.File("s.csv"));
    EXPECT_EQ(run.status, 2) << seed;
    EXPECT_THAT(run.err, HasSubstr("--seed")) << seed;
    EXPECT_THAT(run.err, HasSubstr("run 'ggk sample --help'")) << seed;
    ExpectOneLine(run);
  }
  const CommandResult max =
      Ggk("sample " + Maze() + " --walks 1 --length 5 --seed 18446744073709551615 --out " +
          folder.File("s.csv"));
  EXPECT_EQ(max.status, 0) << max.err;
}

// Issue 31, item 11: CLI11's PositiveNumber and Range printed "Value 0 not in range 0.000000 to
// 179769..." (the type's 309-digit limit) and lost the --help hint at the cut. Every range now
// reads as a rule, with the value, on one line that keeps the hint.
TEST(GgkHardening, RangesReadAsRulesWithoutTheTypesLimits) {
  testing::TemporaryFolder folder;
  const std::string out = " --out " + folder.File("s.csv");
  const struct {
    std::string args, rule, command;
  } cases[] = {
      {"sample " + Maze() + " --walks 0 --length 5" + out,
       "--walks: must be an integer from 1 to 1000000, not 0", "sample"},
      {"sample " + Maze() + " --walks 2 --length -3" + out,
       "--length: must be an integer from 1 to 100000000, not -3", "sample"},
      {"lspi " + Maze() + " --sigma 0", "--sigma: must be from 1e-100 to 1e+100, not 0", "lspi"},
      {"lspi " + Maze() + " --kernels 0", "--kernels: must be an integer from 1 to 100000, not 0",
       "lspi"},
      {"solve " + Maze() + " --tolerance -1", "--tolerance: must be greater than 0, not -1",
       "solve"},
      {"sp --graph g.gr --landmarks 65", "--landmarks: must be from 1 to 64, not 65", "sp"},
      {"compare x --confidence 0.3", "--confidence: must be from 0.5 to 0.999999, not 0.3",
       "compare"},
      {"lspi " + Maze() + " --sigma nan", "--sigma: must be a finite number, not 'nan'", "lspi"},
  };
  for (const auto& c : cases) {
    const CommandResult run = Ggk(c.args);
    EXPECT_EQ(run.status, 2) << c.args << "\n" << run.err;
    EXPECT_THAT(run.err, HasSubstr(c.rule)) << c.args;
    EXPECT_THAT(run.err, HasSubstr("run 'ggk " + c.command + " --help'")) << c.args;
    EXPECT_THAT(run.err, Not(HasSubstr("179769"))) << c.args;
    ExpectOneLine(run);
  }
}

TEST(GgkHardening, GammaOneSaysTheRangeIsOpen) {
  const CommandResult run = Ggk("solve " + Maze() + " --gamma 1");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--gamma: must be at least 0 and less than 1, not 1"));
  EXPECT_THAT(run.err, HasSubstr("run 'ggk solve --help'"));
}

TEST(GgkHardening, UnknownCommandIsNamed) {
  const CommandResult run = Ggk("solv " + Maze());
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("'solv' is not a command (commands: solve, sample"));
  ExpectOneLine(run);
}

TEST(GgkHardening, FoldersAreNotFiles) {
  testing::TemporaryFolder folder;
  const CommandResult maze = Ggk("solve --domain maze:" + folder.File(""));
  EXPECT_EQ(maze.status, 2);
  EXPECT_THAT(maze.err, HasSubstr("is a folder, not a maze file"));
  const std::string graph = folder.File("g.gr");
  std::ofstream(graph) << "p sp 2 1\na 1 2 1\n";
  const CommandResult pairs = Ggk("sp --graph " + graph + " --pairs " + folder.File(""));
  EXPECT_EQ(pairs.status, 2) << pairs.out;
  EXPECT_THAT(pairs.err, HasSubstr("is a folder, not a file"));
  const CommandResult config = Ggk("experiment " + folder.File(""));
  EXPECT_EQ(config.status, 2);
  EXPECT_THAT(config.err, HasSubstr("is a folder"));
}

TEST(GgkHardening, SpRefusesMoreSourcesThanNodesAndAbsurdThreadCounts) {
  testing::TemporaryFolder folder;
  const std::string graph = folder.File("g.gr");
  std::ofstream(graph) << "p sp 3 2\na 1 2 1\na 2 3 1\n";
  const CommandResult sources = Ggk("sp --graph " + graph + " --num-sources 4");
  EXPECT_EQ(sources.status, 2);
  EXPECT_THAT(sources.err, HasSubstr("--num-sources 4 is more than the 3 nodes"));
  const CommandResult threads = Ggk("sp --graph " + graph + " --threads 100000");
  EXPECT_EQ(threads.status, 2);
  EXPECT_THAT(threads.err, HasSubstr("--threads 100000 is more than 4 x the"));
}

TEST(GgkHardening, TuneScanIsBoundedAndTuneTakesGamma) {
  const CommandResult scan = Ggk("tune " + Maze() + " --walks 2 --length 50 --scan 100000000");
  EXPECT_EQ(scan.status, 2);
  EXPECT_THAT(scan.err, HasSubstr("100000000 is outside the range 0 to 10000"));
  const CommandResult gamma = Ggk("tune " + Maze() + " --gamma 1.5");
  EXPECT_EQ(gamma.status, 2);
  EXPECT_THAT(gamma.err, HasSubstr("--gamma: must be at least 0 and less than 1, not 1.5"));
}

TEST(GgkHardening, TinyWidthIsRefusedNotNaN) {
  testing::TemporaryFolder folder;
  const std::string samples = folder.File("s.csv");
  ASSERT_EQ(Ggk("sample " + Maze() + " --walks 2 --length 50 --out " + samples).status, 0);
  const CommandResult run =
      Ggk("basis " + Maze() + " --samples " + samples +
          " --basis ggk --kernels 3 --sigma 1e-300 --out " + folder.File("b.csv"));
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_THAT(run.err, HasSubstr("--sigma: must be from 1e-100 to 1e+100, not 1e-300"));
  EXPECT_FALSE(std::filesystem::exists(folder.File("b.csv")));
}

TEST(GgkHardening, SamplesAreCheckedAgainstTheDomainsTransitions) {
  testing::TemporaryFolder folder;
  const std::string samples = folder.File("s.csv");
  ASSERT_EQ(Ggk("sample " + Maze() + " --walks 1 --length 20 --seed 4 --out " + samples).status, 0);
  std::ifstream in(samples);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  in.close();
  // The first sample's next state replaced by a state two cells away, and by a reward never given.
  const auto rewrite = [&](const std::string& name, const std::string& line) {
    return folder.Write(name, header + "\n" + line + "\n");
  };
  std::vector<std::string> f;
  std::stringstream fields(row);
  for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
  ASSERT_EQ(f.size(), 5u);
  const int s = std::stoi(f[0]);
  const std::string jump =
      rewrite("jump.csv", f[0] + "," + f[1] + ",0," + std::to_string((s + 20) % 47) + ",0");
  const std::string reward = rewrite("reward.csv", f[0] + "," + f[1] + ",7," + f[3] + "," + f[4]);
  for (const std::string& bad : {jump, reward}) {
    const CommandResult run =
        Ggk("lspi " + Maze() + " --samples " + bad + " --basis ggk --kernels 3");
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_THAT(run.err, HasSubstr(":2:1: the transition s = " + f[0])) << run.err;
    EXPECT_THAT(run.err, HasSubstr("cannot happen in"));
    const CommandResult unchecked = Ggk("lspi " + Maze() + " --samples " + bad +
                                        " --samples-unchecked --basis ggk --kernels 3");
    EXPECT_EQ(unchecked.status, 0) << unchecked.err;
  }
}

TEST(GgkHardening, GraphHeadersCannotAskForGigabytes) {
  testing::TemporaryFolder folder;
  const std::string dimacs = folder.Write("big.gr", "p sp 4000000000 3\na 1 2 1\n");
  const CommandResult nodes = Ggk("sp --graph " + dimacs);
  EXPECT_EQ(nodes.status, 2);
  EXPECT_THAT(nodes.err, HasSubstr("nodes declared in a file of"));
  const std::string arcs = folder.Write("arcs.gr", "p sp 3 9000000000\na 1 2 1\n");
  const CommandResult many = Ggk("sp --graph " + arcs);
  EXPECT_EQ(many.status, 2);
  EXPECT_THAT(many.err, HasSubstr("9000000000 arcs declared, but a file of"));
  const std::string mtx = folder.Write(
      "big.mtx", "%%MatrixMarket matrix coordinate real general\n3000000 3000000 1\n1 2 1\n");
  const CommandResult rows = Ggk("sp --graph " + mtx);
  EXPECT_EQ(rows.status, 2);
  EXPECT_THAT(rows.err, HasSubstr("3000000 nodes declared"));
  // Within the plausibility rule, the memory budget still applies.
  const std::string budget = folder.Write("budget.gr", "p sp 1000000 1\na 1 2 1\n");
  const CommandResult limited =
      testing::Shell("GGK_MEMORY_LIMIT=1M " + ggk::testing::GgkBinary() + " sp --graph " + budget);
  EXPECT_EQ(limited.status, 3);  // resources: exit 3
  EXPECT_THAT(limited.err, HasSubstr("more than the 1048576 bytes ggk may use"));
}

// Issue 31, item 2: node 2 was reported at inf (unreachable) with predecessor 1, for every engine.
TEST(GgkHardening, WeightsThatCouldOverflowAPathAreRefusedByFile) {
  testing::TemporaryFolder folder;
  const std::string graph = folder.Write("huge.gr", "p sp 3 2\na 1 2 1e308\na 2 3 1e308\n");
  for (const std::string queries :
       {"--engine binary --sources 0", "--engine radix --sources 0",
        "--engine fibonacci --sources 0", "--engine bidirectional --random-pairs 1"}) {
    const CommandResult run =
        Ggk("sp --graph " + graph + " " + queries + " --paths " + folder.File("p.csv"));
    EXPECT_EQ(run.status, 2) << queries << "\n" << run.out << run.err;
    EXPECT_THAT(run.err, HasSubstr("huge.gr: weights up to 1e+308 over 3 nodes could overflow"));
    ExpectOneLine(run);
    EXPECT_FALSE(std::filesystem::exists(folder.File("p.csv")));
  }
}

TEST(GgkHardening, NaiveEngineNeedsForceOnLargeGraphs) {
  testing::TemporaryFolder folder;
  const std::string graph = folder.File("grid.gr");
  ASSERT_EQ(Ggk("graph --random-grid 400x400 --out " + graph).status, 0);
  const CommandResult refused = Ggk("sp --graph " + graph + " --engine naive");
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("unless forced (--force)"));
}

#if !GGK_HAVE_MPI
// Built without MPI (the sanitizer build), ggk started as one of several ranks refuses to run
// instead of running every trial in every rank.
TEST(GgkHardening, RanksWithoutMpiAreRefused) {
  testing::TemporaryFolder folder;
  const CommandResult run = testing::Shell(
      "env OMPI_COMM_WORLD_SIZE=2 " + ggk::testing::GgkBinary() + " experiment " +
      testing::SourcePath("data/experiments/fig1-4.json") + " --quick --out " + folder.File("x"));
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("built without MPI"));
  ExpectOneLine(run);
  EXPECT_FALSE(std::filesystem::exists(folder.File("x")));
}
#endif

// Issue 31, items 4 and 5: absurd counts were exit 1 ("unexpected error: vector::reserve"), and
// the memory budget covered only graph headers and diffusion wavelets. Now each command checks
// one estimate of what it will allocate before it starts: exit 3, the estimate and the limit.
CommandResult Limited(const std::string& limit, const std::string& arguments) {
  return testing::Shell("GGK_MEMORY_LIMIT=" + limit + " " + ggk::testing::GgkBinary() + " " +
                        arguments);
}

void ExpectRefusedForMemory(const CommandResult& run, const std::string& what) {
  EXPECT_EQ(run.status, 3) << run.err;
  EXPECT_THAT(run.err, HasSubstr(what));
  EXPECT_THAT(run.err, HasSubstr("GGK_MEMORY_LIMIT raises it"));
  ExpectOneLine(run);
}

TEST(GgkHardening, AbsurdCountsAreRefusedBeforeAnythingIsAllocated) {
  testing::TemporaryFolder folder;
  ExpectRefusedForMemory(Ggk("sp --graph " + testing::SourcePath("data/fuzz/dimacs/tiny.gr") +
                             " --random-pairs 18446744073709551615"),
                         "--random-pairs 18446744073709551615 needs about");
  // Counts beyond a setting's rule are refused by the rule, naming the flag (exit 2); within
  // the rules, the product is refused by the memory estimate (exit 3).
  for (const std::string& command :
       {"lspi " + Maze(), "sample " + Maze() + " --out " + folder.File("s.csv")}) {
    const CommandResult rule = Ggk(command + " --walks 2147483647 --length 2147483647");
    EXPECT_EQ(rule.status, 2) << command;
    EXPECT_THAT(rule.err,
                HasSubstr("--walks: must be an integer from 1 to 1000000, not 2147483647"));
    ExpectOneLine(rule);
  }
  ExpectRefusedForMemory(Ggk("lspi " + Maze() + " --walks 1000000 --length 100000000"),
                         "ggk lspi needs about");
  ExpectRefusedForMemory(
      Ggk("sample " + Maze() + " --walks 1000000 --length 100000000 --out " + folder.File("s.csv")),
      "1000000 random-walk series of 100000000 transitions needs about");
  EXPECT_FALSE(std::filesystem::exists(folder.File("s.csv")));
  // A k-nearest-neighbour graph of 2^31 - 1 points of 32 components.
  ExpectRefusedForMemory(Ggk("graph --knn 2147483647 --dimension 32 --out " + folder.File("g.gr")),
                         "--knn 2147483647 (k = 8, d = 32) needs about");
  // A 44000 x 44000 random grid allocated 1.9 GB before it ran out.
  ExpectRefusedForMemory(Ggk("graph --random-grid 44000x44000 --out " + folder.File("g.gr")),
                         "--random-grid 44000x44000 needs about");
  EXPECT_FALSE(std::filesystem::exists(folder.File("g.gr")));
}

TEST(GgkHardening, EveryCommandChecksItsMemoryEstimateUnderASmallLimit) {
  testing::TemporaryFolder folder;
  // 10^8 samples (2.2 GiB), 10^8 random pairs, 10^7 samples for LSPI.
  ExpectRefusedForMemory(
      Limited("64M",
              "sample " + Maze() + " --walks 10000 --length 10000 --out " + folder.File("s.csv")),
      "needs about 2.2 GiB");
  ExpectRefusedForMemory(
      Limited("64M", "sp --graph " + testing::SourcePath("data/fuzz/dimacs/tiny.gr") +
                         " --random-pairs 100000000"),
      "--random-pairs 100000000 needs about");
  ExpectRefusedForMemory(Limited("64M", "lspi " + Maze() + " --walks 1000 --length 10000 --quiet"),
                         "ggk lspi needs about");
  ExpectRefusedForMemory(Limited("64M", "tune " + Maze() + " --walks 1000 --length 10000"),
                         "ggk tune needs about");
  // A maze of 600 x 600 free cells: its tables are refused before they are filled.
  std::string rows(600 * 601, '.');
  for (int r = 1; r <= 600; ++r) rows[static_cast<std::size_t>(r) * 601 - 1] = '\n';
  rows[0] = 'G';
  const std::string maze = folder.Write("big.txt", rows);
  ExpectRefusedForMemory(Limited("32M", "lspi --domain maze:" + maze + " --quiet"),
                         "a maze of 600 x 600 cells needs about");
  ExpectRefusedForMemory(Limited("32M", "solve --domain maze:" + maze),
                         "a maze of 600 x 600 cells needs about");
  // The paper's arm with 1,584 kernels: LSTD-Q's dense system of (4 x 1584)^2 entries alone is
  // far above 100 MiB.
  ExpectRefusedForMemory(
      Limited("100M", "lspi --domain arm:" + testing::SourcePath("data/arm/paper.json") +
                          " --kernels 1584 --quiet"),
      "LSTD-Q's A and its working copies");
  // An experiment of 5 x 10^7 samples a trial: refused before config.json is written.
  const std::string config =
      folder.Write("c.json", "{\"name\": \"x\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                                 "\", \"walks\": 5000, \"length\": 10000, \"trials\": 2, "
                                 "\"methods\": [{\"name\": \"G\", \"kernels\": [10]}]}");
  const CommandResult experiment =
      Limited("256M", "experiment " + config + " --jobs 2 --out " + folder.File("out"));
  ExpectRefusedForMemory(experiment, "the experiment (2 trial(s) side by side");
  EXPECT_FALSE(std::filesystem::exists(folder.File("out/config.json")));
  // ggk basis with 10^5 dense kernels on Sutton's maze: 47 x 10^5 doubles, above 1 MiB.
  const std::string samples = folder.File("s.csv");
  ASSERT_EQ(Ggk("sample " + Maze() + " --walks 2 --length 50 --out " + samples).status, 0);
  ExpectRefusedForMemory(Limited("1M", "basis " + Maze() + " --samples " + samples +
                                           " --kernels 100000 --out " + folder.File("b.csv")),
                         "ggk basis needs about 35.9 MiB");
  // 1,024 actions of continuous samples: LSTD-Q's dense A of (1024 p)^2 entries, refused.
  ExpectRefusedForMemory(
      Limited("100M", "lspi --continuous-samples " +
                          testing::SourcePath("data/fuzz/continuous/samples.csv") +
                          " --actions 1024 --kernels 5 --sigma 100"),
      "the continuous pipeline needs about 800.0 MiB: LSTD-Q's A and its working copies");
  // Within the budget the same commands run.
  const CommandResult fits = Limited("64M", "lspi " + Maze() + " --quiet --json");
  EXPECT_EQ(fits.status, 0) << fits.err;
}

// Issue 31, item 7: a tolerance at the rewards' scale stopped after one sweep, reported converged.
TEST(GgkHardening, AToleranceTooCoarseForTheRewardsIsRefused) {
  const CommandResult run = Ggk("solve " + Maze() + " --tolerance 1e300 --sweep jacobi --json");
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_THAT(run.err,
              HasSubstr("tolerance 1e+300 is too coarse for rewards up to 1 at gamma 0.9"));
  ExpectOneLine(run);
  EXPECT_EQ(Ggk("solve " + Maze() + " --tolerance 1e-3 --sweep jacobi --json").status, 0);
}

// Issue 31, item 10: stopping at the iteration cap was never a flag.
TEST(GgkHardening, LspiStoppedAtItsCapIsFlagged) {
  const CommandResult capped = Ggk("lspi " + Maze() + " --max-iterations 1 --json --quiet");
  ASSERT_EQ(capped.status, 0) << capped.err;
  const nlohmann::json j = nlohmann::json::parse(capped.out);
  ASSERT_EQ(j["termination"], "max-iterations");
  EXPECT_THAT(j["flags"].get<std::vector<std::string>>(), ::testing::Contains("max-iterations"));
  EXPECT_THAT(j["warnings"].dump(), HasSubstr("LSPI stopped at its cap of 1 iterations"));
  const CommandResult converged = Ggk("lspi " + Maze() + " --json --quiet");
  ASSERT_EQ(converged.status, 0) << converged.err;
  const nlohmann::json c = nlohmann::json::parse(converged.out);
  ASSERT_NE(c["termination"], "max-iterations");
  EXPECT_THAT(c["flags"].get<std::vector<std::string>>(),
              Not(::testing::Contains("max-iterations")));
}

// Issue 31, item 8: a sample file of only the header gave ggk graph and ggk basis an all-zero
// output with exit 0; a pairs file without pairs ran 0 queries.
TEST(GgkHardening, EmptySampleAndPairFilesAreRefused) {
  testing::TemporaryFolder folder;
  const std::string samples = folder.Write("empty.csv", "s,a,r,s_next,absorbing\n");
  for (const std::string& command :
       {"graph " + Maze() + " --samples " + samples + " --out " + folder.File("g.gr"),
        "basis " + Maze() + " --samples " + samples + " --kernels 2 --out " + folder.File("b.csv"),
        "lspi " + Maze() + " --samples " + samples}) {
    const CommandResult run = Ggk(command);
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_THAT(run.err, HasSubstr(samples + ":2:1: the file holds no samples, only the header"))
        << command;
    ExpectOneLine(run);
  }
  EXPECT_FALSE(std::filesystem::exists(folder.File("b.csv")));
  const std::string pairs = folder.Write("pairs.txt", "# no pairs\n\n");
  const CommandResult run =
      Ggk("sp --graph " + testing::SourcePath("data/fuzz/dimacs/tiny.gr") + " --pairs " + pairs);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr(pairs + ":3:1: the file holds no pairs"));
  ExpectOneLine(run);
}

// Issue 31, item 6: the command line and the config applied different rules to one setting. Each
// setting now has one NumberRule, read by the flag, the config key and the library; the oracle
// here is that rule's own text, which both refusals must carry.
TEST(GgkHardening, FlagsAndConfigKeysShareOneRulePerSetting) {
  testing::TemporaryFolder folder;
  struct Setting {
    std::string command;  // the flag's command, the flag and the bad value
    std::string key;      // the config's key and value, in the method object or the top one
    bool top;
    std::string basis;
    NumberRule rule;
  };
  const std::vector<Setting> settings = {
      {"lspi --sigma 1e-101", "\"sigma\": 1e-101", false, "ggk", kKernelWidthRule},
      {"lspi --kernels 100001", "\"kernels\": 100001", false, "ggk", BasisOptions::kKernelsRule},
      {"basis --basis dw --levels 65", "\"levels\": 65", false, "dw",
       DiffusionWaveletBasis::kLevelsRule},
      {"basis --basis dw --precision 2", "\"precision\": 2", false, "dw",
       DiffusionWaveletBasis::kPrecisionRule},
      {"lspi --ridge 2e6", "\"ridge\": 2e6", false, "ggk", LstdQ::kRidgeRule},
      {"lspi --rank-tolerance 0.5", "\"rank_tolerance\": 0.5", false, "ggk",
       LstdQ::kRankToleranceRule},
      {"lspi --max-iterations 10001", "\"max_iterations\": 10001", false, "ggk",
       Lspi::kMaxIterationsRule},
      {"lspi --walks 1000001", "\"walks\": 1000001", true, "ggk", RandomWalkSampler::kWalksRule},
      {"lspi --gamma 1", "\"gamma\": 1", true, "ggk", kDiscountRule},
      {"tune --folds 101", "\"tune\": \"cv-td\", \"tune_folds\": 101", false, "ggk",
       WidthTuner::kFoldsRule},
      {"tune --shrinkage 2e6", "\"tune\": \"cv-td\", \"tune_shrinkage\": 2e6", false, "ggk",
       WidthTuner::kShrinkageRule},
      {"tune --rounds 101", "\"tune\": \"cv-td\", \"tune_rounds\": 101", false, "ggk",
       kTuneRoundsRule},
  };
  for (const Setting& s : settings) {
    const std::string flag = s.command.substr(0, s.command.rfind(' '));
    const CommandResult cli = Ggk(s.command + " " + Maze() + " --samples x.csv");
    EXPECT_EQ(cli.status, 2) << s.command;
    EXPECT_THAT(cli.err, HasSubstr("must be " + s.rule.Text())) << s.command << ": " << cli.err;
    const std::string method =
        "{\"name\": \"M\", \"basis\": \"" + s.basis + "\"" + (s.top ? "" : ", " + s.key) + "}";
    const std::string config = folder.Write(
        "c.json", "{\"name\": \"x\", \"domain\": \"maze:" + testing::MazePath("sutton") + "\", " +
                      (s.top ? s.key + ", " : "") + "\"methods\": [" + method + "]}");
    const CommandResult run = Ggk("experiment " + config + " --out " + folder.File("out"));
    EXPECT_EQ(run.status, 2) << s.key;
    EXPECT_THAT(run.err, HasSubstr("must be " + s.rule.Text())) << s.key << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(folder.File("out/config.json"))) << s.key;
  }
  // The config that used to be written and then refused runs, corrected, in the same folder.
  const std::string fixed = folder.Write(
      "fixed.json", "{\"name\": \"x\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                        "\", \"walks\": 2, \"length\": 50, \"trials\": 1, \"methods\": "
                        "[{\"name\": \"M\", \"sigma\": 1e-100, \"kernels\": 2}]}");
  const CommandResult ran = Ggk("experiment " + fixed + " --out " + folder.File("out"));
  EXPECT_EQ(ran.status, 0) << ran.err;
}

// Issue 31, item 6: options that do not apply were accepted and ignored.
TEST(GgkHardening, OptionsThatDoNotApplyAreRefusedByName) {
  testing::TemporaryFolder folder;
  const std::string samples = folder.File("s.csv");
  ASSERT_EQ(Ggk("sample " + Maze() + " --walks 2 --length 50 --out " + samples).status, 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"lspi " + Maze() + " --basis gle --sigma 3",
       "--sigma applies to ogk, ggk and ggk-copy, "
       "not to --basis gle"},
      {"lspi " + Maze() + " --threads 2", "--threads is for continuous states"},
      {"lspi " + Maze() + " --basis ogk --dw-construction spectral",
       "--dw-construction applies to dw, not to --basis ogk"},
      {"basis " + Maze() + " --samples " + samples + " --basis ggk --levels 3 --out " +
           folder.File("b.csv"),
       "--levels applies to dw, not to --basis ggk"},
      {"lspi --continuous-samples " + testing::SourcePath("data/fuzz/continuous/samples.csv") +
           " --discretize som:0x0",
       "rows '0' must be an integer in [1, 1e6]"},
  };
  for (const auto& [command, message] : cases) {
    const CommandResult run = Ggk(command);
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_THAT(run.err, HasSubstr(message)) << command;
    ExpectOneLine(run);
  }
  // --actions below the actions a file uses was ignored.
  const std::string continuous =
      folder.Write("c.csv", "s0,a,r,t0,terminal\n0.1,0,0,0.2,0\n0.2,3,1,0.3,0\n0.3,1,0,0.4,0\n");
  const CommandResult actions =
      Ggk("lspi --continuous-samples " + continuous + " --actions 1 --kernels 1 --sigma 1");
  EXPECT_EQ(actions.status, 2);
  EXPECT_THAT(actions.err, HasSubstr(continuous + ":3:"));
  EXPECT_THAT(actions.err, HasSubstr("field 'a' = 3 is not an action of the 1 given (--actions)"));
}

}  // namespace
}  // namespace ggk
