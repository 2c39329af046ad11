#include "ggk/validation/experiment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ggk/core/error.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::ReadAll;

using ::testing::HasSubstr;

// trials.csv without the timing columns (graph_ms .. total_ms and tune_ms), which legitimately
// differ between runs; the last six columns are dropped (tuned_sigma is among them, it is 0 here).
std::string WithoutTimings(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    for (int k = 0; k < 6; ++k) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

class Experiment : public ::testing::Test {
 protected:
  std::string WriteConfig(const std::string& methods, const std::string& extra = "") {
    return folder_.Write(
        "config.json", "{\"name\": \"tiny\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                           "\", \"walks\": 4, \"length\": 100, \"trials\": 4, \"quick_trials\": 2, "
                           "\"seed\": 3" +
                           extra + ", \"methods\": [" + methods + "]}");
  }
  ExperimentOptions Options(const std::string& out, int jobs) {
    ExperimentOptions options;
    options.out_folder = folder_.File(out);
    options.jobs = jobs;
    options.progress = false;
    return options;
  }
  testing::TemporaryFolder folder_;
  const std::string methods_ =
      "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": [2, 5], \"kernels\": [4, 8]},"
      "{\"name\": \"GLE\", \"basis\": \"gle\", \"kernels\": [6]}";
};

TEST_F(Experiment, ResultsDoNotDependOnTheNumberOfJobs) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(methods_));
  const auto one = RunExperiment(config, Options("one", 1));
  const auto three = RunExperiment(config, Options("three", 3));
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("one/trials.csv"))),
            WithoutTimings(ReadAll(folder_.File("three/trials.csv"))));
  ASSERT_EQ(one.size(), 5u);  // GGK 2 sigmas x 2 kernels + GLE
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].trials, 4);
    EXPECT_EQ(one[i].optimal_mean, three[i].optimal_mean);
    EXPECT_EQ(one[i].mse_mean, three[i].mse_mean);
  }
  // 1 header + 4 trials x 5 runs.
  const std::string trials = ReadAll(folder_.File("one/trials.csv"));
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 21);
}

TEST_F(Experiment, ResumesFromTheTrialsAlreadyFinished) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(methods_));
  ExperimentOptions quick = Options("run", 1);
  quick.quick = true;
  RunExperiment(config, quick);  // trials 0 and 1
  EXPECT_TRUE(std::filesystem::exists(folder_.File("run/trials/trial_0001.csv")));
  EXPECT_FALSE(std::filesystem::exists(folder_.File("run/trials/trial_0002.csv")));
  const std::string kept = ReadAll(folder_.File("run/trials/trial_0000.csv"));
  RunExperiment(config, Options("run", 2));  // resumes: runs 2 and 3 only
  EXPECT_EQ(ReadAll(folder_.File("run/trials/trial_0000.csv")), kept);
  RunExperiment(config, Options("fresh", 1));
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("run/trials.csv"))),
            WithoutTimings(ReadAll(folder_.File("fresh/trials.csv"))));
  // A different config in the same folder is refused.
  const ExperimentConfig other =
      ExperimentConfig::FromFile(WriteConfig(methods_, ", \"gamma\": 0.8"));
  EXPECT_THAT(
      [&] { RunExperiment(other, Options("run", 1)); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("holds results of a different config")));
}

TEST_F(Experiment, BadConfigsNameTheFieldAndRule) {
  const auto error = [&](const std::string& text) {
    const std::string path = folder_.Write("bad.json", text);
    try {
      ExperimentConfig::FromFile(path);
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), path);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("{\"name\": \"x\""), HasSubstr("not valid JSON at byte"));
  EXPECT_THAT(error("{\"domain\": \"maze:x\", \"methods\": [{}]}"),
              HasSubstr("field 'name': is required"));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"method\": []}"),
              HasSubstr("field 'method': is not a config key"));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"methods\": []}"),
              HasSubstr("field 'methods'"));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"methods\": [{\"name\": \"G\", "
                    "\"sigma\": [1, -2]}]}"),
              HasSubstr("field 'methods[0].sigma': -2 must be finite and > 0"));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"methods\": [{\"name\": \"G\", "
                    "\"basis\": \"rbf\"}]}"),
              HasSubstr("methods[0]."));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"gamma\": 1.5, \"methods\": "
                    "[{\"name\": \"G\"}]}"),
              HasSubstr("field 'gamma': 1.5 is outside [0, 1)"));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"walks\": \"many\", \"methods\": "
                    "[{\"name\": \"G\"}]}"),
              HasSubstr("field 'walks': has the wrong type"));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"methods\": [{\"name\": \"G\", "
                    "\"kernel\": 5}]}"),
              HasSubstr("field 'methods[0].kernel': is not a method key"));
  EXPECT_THAT(error("{\"name\": \"x\", \"domain\": \"maze:x\", \"methods\": [{\"name\": \"G\", "
                    "\"tune\": \"mspbe\", \"tune_starts\": [0.1]}]}"),
              HasSubstr("start 0.1 is outside"));
}

}  // namespace
}  // namespace ggk
