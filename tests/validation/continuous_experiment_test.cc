// Continuous (Khepera) experiment configs through the one runner: parsing and its rules, the
// canonical JSON round trip, results independent of --jobs, resume, and trial 0's files.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "ggk/core/error.h"
#include "ggk/validation/experiment.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"
#include "testing/trial_files.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;
using testing::ReadAll;

using testing::WithoutTimings;

class ContinuousExperiment : public ::testing::Test {
 protected:
  std::string Config(const std::string& methods, const std::string& extra = "") {
    return "{\"name\": \"kh\", \"domain\": \"khepera:" +
           testing::SourcePath("data/khepera/training.json") +
           "\", \"test_domain\": \"khepera:" + testing::SourcePath("data/khepera/test.json") +
           "\", \"discretize\": \"som:5x6\", \"walks\": 10, \"length\": 60, \"trials\": 3, "
           "\"quick_trials\": 2, \"seed\": 4" +
           extra + ", \"methods\": [" + methods + "]}";
  }
  ExperimentConfig Parse(const std::string& text) {
    return ExperimentConfig::FromText(text, "kh.json", folder_.File(""));
  }
  std::string ErrorOf(const std::string& text) {
    try {
      Parse(text);
    } catch (const ParseError& e) {
      return e.what();
    }
    return "no error";
  }
  ExperimentOptions Options(const std::string& out, int jobs) {
    ExperimentOptions options;
    options.out_folder = folder_.File(out);
    options.jobs = jobs;
    return options;
  }
  testing::TemporaryFolder folder_;
  const std::string methods_ =
      "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": [1000], \"kernels\": [4, 8]},"
      "{\"name\": \"OGK\", \"basis\": \"ogk\", \"sigma\": [1000], \"kernels\": [4, 8]}";
};

TEST_F(ContinuousExperiment, ParsesWithCopyAndUniformDefaultsAndRoundTrips) {
  const ExperimentConfig config = Parse(Config(methods_));
  EXPECT_TRUE(config.continuous());
  EXPECT_EQ(config.methods[0].method.extension, ActionExtension::kCopy);
  EXPECT_EQ(config.methods[0].method.basis.centers.strategy, CenterStrategy::kUniform);
  EXPECT_EQ(config.RunsPerTrial(), 4);
  const std::string canonical = config.CanonicalJson();
  EXPECT_THAT(canonical, HasSubstr("\"discretize\": \"som:5x6\""));
  EXPECT_THAT(canonical, ::testing::Not(HasSubstr("\"goals\"")));
  const ExperimentConfig back = ExperimentConfig::FromText(canonical, "c.json", "");
  EXPECT_EQ(back.CanonicalJson(), canonical);
  // Without test_domain the domain tests itself.
  const std::string own = Config(methods_);
  const std::size_t at = own.find("\"test_domain\"");
  const std::size_t end = own.find("\"discretize\"");
  EXPECT_EQ(Parse(own.substr(0, at) + own.substr(end)).test_domain, config.domain);
}

// The sensitivity study's key: the simulator's reconstructed parameters, read with their rules,
// written back by the canonical JSON, and applied to the runs (noise-free sensors and no slip
// give other samples, so other tables, than the defaults).
TEST_F(ContinuousExperiment, SimulatorKeySetsTheReconParametersAndRoundTrips) {
  const ExperimentConfig config =
      Parse(Config(methods_,
                   ", \"simulator\": {\"sensor_noise\": 0, \"cone_deg\": 10, \"wheel_slip\": 0, "
                   "\"action_ms\": 300}"));
  EXPECT_EQ(config.simulator.sensor_noise, 0.0);
  EXPECT_EQ(config.simulator.cone_deg, 10.0);
  EXPECT_EQ(config.simulator.wheel_slip, 0.0);
  EXPECT_EQ(config.simulator.action_ms, 300.0);
  EXPECT_EQ(config.simulator.rays_per_sensor, KheperaOptions().rays_per_sensor);
  const std::string canonical = config.CanonicalJson();
  EXPECT_THAT(canonical, HasSubstr("\"simulator\""));
  const ExperimentConfig back = ExperimentConfig::FromText(canonical, "c.json", "");
  EXPECT_EQ(back.CanonicalJson(), canonical);
  EXPECT_EQ(back.simulator.action_ms, 300.0);
  // The defaults are the RECON values.
  EXPECT_EQ(Parse(Config(methods_)).simulator.sensor_noise, KheperaOptions().sensor_noise);
  EXPECT_THAT(ErrorOf(Config(methods_, ", \"simulator\": {\"sensor_noise\": 1}")),
              HasSubstr("field 'simulator.sensor_noise'"));
  EXPECT_THAT(ErrorOf(Config(methods_, ", \"simulator\": {\"cone_deg\": 0}")),
              HasSubstr("greater than 0"));
  EXPECT_THAT(ErrorOf(Config(methods_, ", \"simulator\": {\"noise\": 0.1}")), HasSubstr("noise"));
  EXPECT_THAT(ErrorOf(Config(methods_, ", \"simulator\": 3")), HasSubstr("simulator"));
  EXPECT_THAT(ErrorOf("{\"name\": \"m\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                      "\", \"simulator\": {}, \"methods\": [{\"name\": \"G\"}]}"),
              HasSubstr("field 'simulator': applies only to khepera"));
  RunExperiment(Parse(Config(methods_)), Options("default", 1));
  RunExperiment(config, Options("changed", 1));
  EXPECT_NE(WithoutTimings(ReadAll(folder_.File("default/trials.csv"))),
            WithoutTimings(ReadAll(folder_.File("changed/trials.csv"))));
}

TEST_F(ContinuousExperiment, RefusesWhatNeedsAFiniteModelByName) {
  EXPECT_THAT(ErrorOf(Config("{\"name\": \"G\", \"basis\": \"gle\", \"kernels\": [4]}")),
              HasSubstr("field 'methods[0].basis': continuous domains take ggk"));
  EXPECT_THAT(ErrorOf(Config("{\"name\": \"G\", \"extension\": \"shift\"}")),
              HasSubstr("field 'methods[0].extension': must be copy"));
  EXPECT_THAT(ErrorOf(Config("{\"name\": \"G\", \"centers\": \"goals-uniform\"}")),
              HasSubstr("must be uniform"));
  EXPECT_THAT(ErrorOf(Config("{\"name\": \"G\", \"tune\": \"cv-td\"}")),
              HasSubstr("does not apply to continuous domains"));
  EXPECT_THAT(ErrorOf(Config(methods_, ", \"goals\": [\"absorbing\"]")),
              HasSubstr("field 'goals': applies only to maze, arm"));
  EXPECT_THAT(ErrorOf(Config(methods_, ", \"discretize\": \"som:5\"")), HasSubstr("discretize"));
  EXPECT_THAT(ErrorOf("{\"name\": \"m\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                      "\", \"discretize\": \"som\", \"methods\": [{\"name\": \"G\"}]}"),
              HasSubstr("field 'discretize': applies only to continuous"));
  const ExperimentConfig big =
      Parse(Config("{\"name\": \"G\", \"basis\": \"ggk\", \"kernels\": [31]}"));
  EXPECT_THROW(RunExperiment(big, Options("big", 1)), InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(folder_.File("big")));
}

TEST_F(ContinuousExperiment, SameTablesForAnyJobsAndAfterResume) {
  const ExperimentConfig config = Parse(Config(methods_,
                                               ", \"save_states\": true, "
                                               "\"trajectory_steps\": 30"));
  const std::vector<SummaryRow> one = RunExperiment(config, Options("one", 1));
  RunExperiment(config, Options("two", 2));
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("one/trials.csv"))),
            WithoutTimings(ReadAll(folder_.File("two/trials.csv"))));
  ASSERT_EQ(one.size(), 4u);
  for (const SummaryRow& r : one) {
    EXPECT_EQ(r.goal, "none");
    EXPECT_EQ(r.trials, 3);
    EXPECT_GE(r.test_score.mean, 0.0);
    EXPECT_LE(r.test_score.mean, 150.0);
    EXPECT_TRUE(std::isnan(r.mse.mean));
  }
  // The summary leaves the exact-solution columns empty and fills test_score.
  const std::string summary = ReadAll(folder_.File("one/summary.csv"));
  EXPECT_THAT(summary, HasSubstr("test_score_mean,test_score_std,test_score_se"));
  EXPECT_THAT(summary, HasSubstr("none,GGK,1000,4,10,3,,,,,,,,,,,"));
  // Resume: a quick run (2 trials) extended to the full 3 keeps its trials.
  ExperimentOptions quick = Options("resume", 1);
  quick.quick = true;
  RunExperiment(config, quick);
  int kept = 0;
  ExperimentOptions rest = Options("resume", 1);
  rest.progress = [&](const ExperimentEvent& e) {
    kept += e.kind == ExperimentEvent::Kind::kTrialKept ? 1 : 0;
  };
  RunExperiment(config, rest);
  EXPECT_EQ(kept, 2);
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("resume/trials.csv"))),
            WithoutTimings(ReadAll(folder_.File("one/trials.csv"))));
  // Trial 0's units, graph, per-unit actions and roll-outs.
  for (const std::string f : {"states/units.csv", "states/graph.csv", "states/GGK_s1000_p8.csv",
                              "trajectories/OGK_s1000_p4.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(folder_.File("one/" + f))) << f;
  }
  const std::string units = ReadAll(folder_.File("one/states/units.csv"));
  EXPECT_EQ(std::count(units.begin(), units.end(), '\n'), 31);  // header + 5 x 6 units
  const std::string actions = ReadAll(folder_.File("one/states/GGK_s1000_p8.csv"));
  EXPECT_THAT(actions, HasSubstr("row,action,q_forward,q_left,q_right,q_backward"));
  const std::string path = ReadAll(folder_.File("one/trajectories/OGK_s1000_p4.csv"));
  EXPECT_EQ(std::count(path.begin(), path.end(), '\n'), 31);
}

}  // namespace
}  // namespace ggk
