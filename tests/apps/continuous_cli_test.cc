// The continuous pipeline through the command line (paper section 6.2): samples from the Khepera
// simulator or a user's CSV, ggk lspi --continuous-samples with a model file, and ggk policy
// acting from that file alone.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

const std::string kTraining = "khepera:" + testing::SourcePath("data/khepera/training.json");
const std::string kTest = "khepera:" + testing::SourcePath("data/khepera/test.json");

// The s0..s7 columns of a continuous sample file, as a states file for ggk policy.
std::string StatesOf(const std::string& samples, int d) {
  std::istringstream in(ReadAll(samples));
  std::ostringstream out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string f;
    for (int k = 0; k < d; ++k) {
      std::getline(fields, f, ',');
      out << (k > 0 ? "," : "") << f;
    }
    out << '\n';
    header = false;
  }
  (void)header;
  return out.str();
}

TEST(GgkContinuous, PolicyFromTheModelFileGivesExactlyTheTrainingQValues) {
  testing::TemporaryFolder folder;
  const std::string samples = folder.File("k.csv");
  const CommandResult sample = Ggk("sample --domain " + kTraining +
                                   " --walks 20 --length 100 --seed 3 --json --out " + samples);
  ASSERT_EQ(sample.status, 0) << sample.err;
  EXPECT_EQ(nlohmann::json::parse(sample.out)["samples"], 2000);
  for (const std::string basis : {"ggk", "ogk"}) {
    const CommandResult learn =
        Ggk("lspi --continuous-samples " + samples + " --discretize som:8x9 --basis " + basis +
            " --kernels 20 --sigma 500 --json --model-out " + folder.File("m.json") + " --q-out " +
            folder.File("q.csv"));
    ASSERT_EQ(learn.status, 0) << learn.err;
    const nlohmann::json j = nlohmann::json::parse(learn.out);
    EXPECT_EQ(j["discretization"]["units"], 72);
    EXPECT_EQ(j["features"], 80);
    EXPECT_GT(j["rewarded_samples"].get<int>(), 0);
    // Names from a file without a domain are a0.. and s0...
    EXPECT_EQ(j["actions"][0], "a0");
    const std::string states = folder.Write("s.csv", StatesOf(samples, 8));
    const CommandResult act = Ggk("policy --model " + folder.File("m.json") + " --states " +
                                  states + " --json --out " + folder.File("p.csv"));
    ASSERT_EQ(act.status, 0) << act.err;
    EXPECT_EQ(nlohmann::json::parse(act.out)["states"], 2000);
    // The same Q-hat, to the last digit, as training computed at the same states.
    EXPECT_EQ(ReadAll(folder.File("p.csv")), ReadAll(folder.File("q.csv"))) << basis;
  }
}

TEST(GgkContinuous, LearnsInTheSimulatorAndTestsInTheOtherArena) {
  testing::TemporaryFolder folder;
  const CommandResult run =
      Ggk("lspi --domain " + kTraining +
          " --walks 30 --length 100 --discretize som:8x9 "
          "--kernels 20 --sigma 1000 --test-domain " +
          kTest + " --json --trajectory-out " + folder.File("t.csv") + " --trajectory-steps 40");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["actions"][0], "forward");
  EXPECT_EQ(j["test_scores"].size(), 5u);
  EXPECT_EQ(j["test_steps"], 150);
  const double score = j["test_score"];
  EXPECT_GE(score, 0.0);
  EXPECT_LE(score, 150.0);
  EXPECT_EQ(j["trajectory_steps"], 40);
  const std::string trajectory = ReadAll(folder.File("t.csv"));
  EXPECT_THAT(trajectory, HasSubstr("step,x,y,heading_deg,s1,s2,s3,s4,s5,s6,s7,s8,action,"));
  // Starts at the test arena's start (60, 60).
  EXPECT_THAT(trajectory, HasSubstr("\n0,60,60,45,"));
  // One seed, one run.
  const CommandResult again = Ggk("lspi --domain " + kTraining +
                                  " --walks 30 --length 100 --discretize som:8x9 "
                                  "--kernels 20 --sigma 1000 --test-domain " +
                                  kTest + " --json --threads 2");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["test_scores"], j["test_scores"]);
}

TEST(GgkContinuous, KMeansDiscretisationWorksToo) {
  const CommandResult run = Ggk("lspi --domain " + kTraining +
                                " --walks 10 --length 100 --discretize kmeans:40 --kernels 10 "
                                "--sigma 800 --basis ogk --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["discretization"]["method"], "kmeans");
  EXPECT_TRUE(j["discretization"]["topographic_error"].is_null());
}

TEST(GgkContinuous, BadInputIsOneLineAndExitTwo) {
  testing::TemporaryFolder folder;
  const std::string samples =
      folder.Write("k.csv", "s0,a,r,t0,terminal\n0.5,0,1,0.25,0\n0.25,1,0,0.5,0\n0.75,0,0,0.5,0\n");
  const auto fails = [&](const std::string& args, const std::string& message) {
    const CommandResult r = Ggk(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  fails("lspi --continuous-samples " + samples + " --discretize som:2", "ROWSxCOLUMNS");
  fails("lspi --continuous-samples " + samples + " --discretize som:3x3", "more than the");
  fails("lspi --continuous-samples " + samples + " --basis gle", "ggk (Eq. 21) or ogk");
  fails("lspi --continuous-samples " + samples + " --extension shift", "copy extension");
  fails("lspi --continuous-samples " + samples + " --discretize kmeans:2 --kernels 5",
        "5 kernels on 2 units");
  fails("lspi --continuous-samples " + folder.File("missing.csv"), "missing.csv");
  fails("lspi --domain " + kTraining + " --continuous-samples " + samples, "2 actions");
  fails("lspi --domain maze:" + testing::SourcePath("data/mazes/sutton.txt") + " --model-out x",
        "--model-out is for continuous states");
  fails("solve --domain " + kTraining, "continuous states");
  fails("lspi --domain " + kTraining + " --samples " + samples, "read with --continuous-samples");
  fails("policy --model " + folder.Write("m.json", "{}") + " --states " + samples,
        "the key 'format' is required");
  // A model, then states with the wrong header.
  ASSERT_EQ(Ggk("lspi --continuous-samples " + samples +
                " --discretize kmeans:2 --kernels 2 "
                "--sigma 1 --model-out " +
                folder.File("good.json"))
                .status,
            0);
  fails("policy --model " + folder.File("good.json") + " --states " + samples,
        "the header has 5 columns; the model's states have 1 (s0)");
  fails("policy --model " + folder.File("good.json") + " --states " +
            folder.Write("st.csv", "s0\n0.5\nx\n"),
        "st.csv:3:1: field 's0' = 'x' is not a number");
}

// Issue 31, items 1 and 3: one coordinate of 1e308 crashed every SOM setting (SIGSEGV) and hit an
// internal check with k-means; a state 1e200 from every unit got the previous row's Q-hat. Both
// files are refused at the field, for every discretisation.
TEST(GgkContinuous, FiniteButHugeCoordinatesAreRefusedAtTheField) {
  testing::TemporaryFolder folder;
  const std::string huge =
      folder.Write("huge.csv",
                   "s0,s1,a,r,t0,t1,terminal\n0.5,0.5,0,1,0.25,0.5,0\n0.25,1e308,1,0,0.5,0.5,0\n"
                   "0.75,0.5,0,0,0.5,0.5,0\n");
  for (const char* discretize : {"som:1x2", "som:2x1", "kmeans:2", "kmeans:4"}) {
    const CommandResult r = Ggk("lspi --continuous-samples " + huge + " --discretize " +
                                discretize + " --kernels 1 --sigma 1");
    EXPECT_EQ(r.status, 2) << discretize << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr("huge.csv:3:6: field 's1' = '1e308' is outside |x| <= 1e100"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const std::string samples =
      folder.Write("k.csv", "s0,a,r,t0,terminal\n0.5,0,1,0.25,0\n0.25,1,0,0.5,0\n0.75,0,0,0.5,0\n");
  for (const char* basis : {"ggk", "ogk"}) {
    const std::string model = folder.File(std::string(basis) + ".json");
    ASSERT_EQ(Ggk("lspi --continuous-samples " + samples + " --discretize kmeans:2 --kernels 2 " +
                  "--sigma 1 --basis " + basis + " --model-out " + model)
                  .status,
              0);
    const CommandResult far = Ggk("policy --model " + model + " --states " +
                                  folder.Write("far.csv", "s0\n0.5\n1e200\n0.75\n"));
    EXPECT_EQ(far.status, 2) << basis;
    EXPECT_THAT(far.err, HasSubstr("far.csv:3:1: field 's0' = '1e200' is outside |x| <= 1e100"));
    // Inside the bound, a far state's Q-hat is 0 for every action, whatever row precedes it.
    const std::string out = folder.File("q.csv");
    ASSERT_EQ(Ggk("policy --model " + model + " --states " +
                  folder.Write("edge.csv", "s0\n0.5\n1e99\n") + " --out " + out)
                  .status,
              0);
    std::istringstream rows(ReadAll(out));
    std::string line;
    std::getline(rows, line);  // header
    std::getline(rows, line);  // row 0
    std::getline(rows, line);  // row 1: the far state
    EXPECT_THAT(line, ::testing::MatchesRegex("1,[^,]+,-?0,-?0")) << basis << ": " << line;
  }
}

}  // namespace
}  // namespace ggk
