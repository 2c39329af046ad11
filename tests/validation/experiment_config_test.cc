#include "ggk/validation/experiment_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "ggk/core/error.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;
using testing::ReadAll;

class ExperimentConfigTest : public ::testing::Test {
 protected:
  // The message of the ParseError that parsing `text` throws ("no error" when it parses).
  std::string Error(const std::string& text) {
    try {
      ExperimentConfig::FromText(text, "bad.json", "");
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "bad.json");
      return e.what();
    }
    return "no error";
  }
  // A valid config around `methods` with `extra` top-level keys.
  static std::string Config(const std::string& methods, const std::string& extra = "") {
    return "{\"name\": \"x\", \"domain\": \"maze:m.txt\"" + extra + ", \"methods\": [" + methods +
           "]}";
  }
};

TEST_F(ExperimentConfigTest, EmptyGoalListIsRefused) {
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"goals\": []")),
              HasSubstr("field 'goals': has 0 items; at least 1 needed"));
}

TEST_F(ExperimentConfigTest, IntegersAreExact) {
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"walks\": 4294967297")),
              HasSubstr("field 'walks': must be an integer from 1 to 1000000, not 4294967297"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"walks\": 1.5")),
              HasSubstr("field 'walks': 1.5 must be an integer"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"walks\": 1e3")),
              HasSubstr("must be an integer (no fraction or exponent)"));
  const std::string huge(400, '9');
  const std::string message = Error(Config("{\"name\": \"G\"}", ", \"trials\": " + huge));
  EXPECT_THAT(message, HasSubstr("field 'trials': 9999"));
  EXPECT_THAT(message, HasSubstr("... is outside the range 1 to 1000000"));
  EXPECT_LT(message.size(), 300u);
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"seed\": -1")),
              HasSubstr("field 'seed': -1 is outside the range 0 to 18446744073709551615"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"seed\": 18446744073709551616")),
              HasSubstr("is outside the range 0 to 18446744073709551615"));
  const ExperimentConfig max = ExperimentConfig::FromText(
      Config("{\"name\": \"G\"}", ", \"seed\": 18446744073709551615"), "ok.json", "");
  EXPECT_EQ(max.seed, 18446744073709551615ull);
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"kernels\": [4, 2.0]}")),
              HasSubstr("field 'methods[0].kernels[1]': 2.0 must be an integer"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"gamma\": 1")),
              HasSubstr("field 'gamma': must be at least 0 and less than 1, not 1"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"gamma\": 1e400")),
              HasSubstr("is not a finite double-precision number"));
}

TEST_F(ExperimentConfigTest, DuplicatesAreRefused) {
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}, {\"name\": \"G\", \"basis\": \"ogk\"}")),
              HasSubstr("field 'methods[1].name': 'G' is the name of an earlier method"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"goals\": [\"absorbing\", \"absorbing\"]")),
              HasSubstr("field 'goals[1]': repeats an earlier value"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"sigma\": [1, 5, 1]}")),
              HasSubstr("field 'methods[0].sigma[2]': repeats an earlier value"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"kernels\": [5, 5]}")),
              HasSubstr("field 'methods[0].kernels[1]': repeats an earlier value"));
  // A repeated key is refused at its position, whatever the nesting.
  EXPECT_THAT(
      Error("{\"name\": \"x\",\n \"name\": \"y\", \"domain\": \"maze:m\", \"methods\": []}"),
      HasSubstr("bad.json:2:2: key 'name' appears twice in one object"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"sigma\": 1, \"sigma\": 2}")),
              HasSubstr("key 'sigma' appears twice"));
}

TEST_F(ExperimentConfigTest, EmptyListsAreRefused) {
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"kernels\": []}")),
              HasSubstr("field 'methods[0].kernels': has 0 items; at least 1 needed"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"sigma\": []}")),
              HasSubstr("field 'methods[0].sigma': has 0 items"));
  EXPECT_THAT(Error(Config("")), HasSubstr("field 'methods': has 0 items"));
}

TEST_F(ExperimentConfigTest, ErrorsNameTheJsonPathLineAndColumn) {
  const std::string text =
      "{\"name\": \"x\", \"domain\": \"maze:m.txt\",\n"
      " \"methods\": [{\"name\": \"A\"},\n"
      "   {\"name\": \"B\", \"kernels\": [3, 0]}]}";
  EXPECT_THAT(
      Error(text),
      HasSubstr("bad.json:3:33: field 'methods[1].kernels[1]': must be an integer from 1 to "
                "100000, not 0"));
  EXPECT_THAT(Error("{\"name\": \"x\""), HasSubstr("bad.json:1:13: not valid JSON"));
  EXPECT_THAT(Error("[1]"), HasSubstr("the config must be a JSON object"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"kernel\": 5}")),
              HasSubstr("field 'methods[0].kernel': is not a known key"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\"}", ", \"walks\": \"many\"")),
              HasSubstr("field 'walks': must be an integer, not a string (\"many\")"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"basis\": \"rbf\"}")),
              HasSubstr("field 'methods[0].basis': basis"));
  EXPECT_THAT(Error("{\"domain\": \"maze:x\", \"methods\": [{}]}"),
              HasSubstr("field 'name': is required"));
  EXPECT_THAT(Error(Config("{}")), HasSubstr("field 'methods[0]': the key 'name' is required"));
  // Bytes that are not printable are escaped in messages.
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"basis\": \"\\u0001x\"}")), HasSubstr("\\x01x"));
}

TEST_F(ExperimentConfigTest, KeysThatDoNotApplyAreRefused) {
  EXPECT_THAT(Error(Config("{\"name\": \"L\", \"basis\": \"gle\", \"sigma\": [1, 2]}")),
              HasSubstr("field 'methods[0].sigma': applies only to ogk, ggk"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"tune_folds\": 3}")),
              HasSubstr("field 'methods[0].tune_folds': applies only to tuned"));
  EXPECT_THAT(Error(Config("{\"name\": \"L\", \"basis\": \"gle\", \"tune\": \"cv-td\"}")),
              HasSubstr("field 'methods[0].tune': applies only to ogk, ggk"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"levels\": 3}")),
              HasSubstr("field 'methods[0].levels': applies only to dw"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"construction\": \"spectral\"}")),
              HasSubstr("field 'methods[0].construction': applies only to dw"));
  EXPECT_THAT(Error(Config("{\"name\": \"D\", \"basis\": \"dw\", \"construction\": \"svd\"}")),
              HasSubstr("svd"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"center_states\": [1]}")),
              HasSubstr("applies only to centers explicit"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"tune\": \"mspbe\", \"tune_starts\": [0.1]}")),
              HasSubstr("start 0.1 is outside"));
  EXPECT_THAT(Error(Config("{\"name\": \"L\", \"basis\": \"gle\", \"support\": 3}")),
              HasSubstr("field 'methods[0].support': applies only to ogk, ggk"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"support\": 0}")),
              HasSubstr("must be greater than 0 and at most 1000000, not 0"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"support\": \"half\"}")),
              HasSubstr("must be a number > 0 or \"full\""));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"support\": 3, \"tune\": \"cv-td\"}")),
              HasSubstr("field 'methods[0].support': a compact support is tuned only by \"tune\": "
                        "\"policy-value\" without tune_per_kernel"));
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"support\": 3, \"tune\": \"policy-value\", "
                           "\"tune_per_kernel\": true}")),
              HasSubstr("a compact support is tuned only by"));
}

TEST_F(ExperimentConfigTest, ExplicitCentersAreGivenByCenterStates) {
  EXPECT_THAT(Error(Config("{\"name\": \"G\", \"centers\": \"explicit\"}")),
              HasSubstr("the key 'center_states' is required"));
  EXPECT_THAT(
      Error(Config("{\"name\": \"G\", \"centers\": \"explicit\", \"center_states\": [1, 4], "
                   "\"kernels\": [3]}")),
      HasSubstr("field 'methods[0].kernels': must be [2], the number of center_states"));
  EXPECT_THAT(
      Error(Config("{\"name\": \"G\", \"centers\": \"explicit\", \"center_states\": [1, 1]}")),
      HasSubstr("field 'methods[0].center_states[1]': repeats an earlier value"));
  const ExperimentConfig c = ExperimentConfig::FromText(
      Config("{\"name\": \"G\", \"centers\": \"explicit\", \"center_states\": [7, 2, 5]}"),
      "ok.json", "");
  ASSERT_EQ(c.methods.size(), 1u);
  EXPECT_EQ(c.methods[0].method.basis.centers.centers, (std::vector<StateId>{7, 2, 5}));
  EXPECT_EQ(c.methods[0].kernels, std::vector<int>{3});
}

TEST_F(ExperimentConfigTest, DefaultsFollowTheSchema) {
  const ExperimentConfig c =
      ExperimentConfig::FromText(Config("{\"name\": \"G\"}, {\"name\": \"O\", \"basis\": \"ogk\"}, "
                                        "{\"name\": \"T\", \"basis\": \"tabular\"}"),
                                 "ok.json", "/some/folder");
  EXPECT_EQ(c.domain, "maze:/some/folder/m.txt");
  EXPECT_EQ(c.gamma, 0.9);
  EXPECT_EQ(c.sampling.num_walks, 20);
  EXPECT_EQ(c.trials, 100);
  EXPECT_EQ(c.methods[0].method.extension, ActionExtension::kShift);
  EXPECT_EQ(c.methods[1].method.extension, ActionExtension::kCopy);
  EXPECT_EQ(c.methods[0].sigmas, std::vector<double>{5.0});
  EXPECT_EQ(c.methods[0].kernels, std::vector<int>{10});
  EXPECT_EQ(c.methods[2].sigmas, std::vector<double>{0.0});
  EXPECT_EQ(c.methods[2].kernels, std::vector<int>{0});
  EXPECT_FALSE(c.methods[0].method.tune);
  EXPECT_EQ(c.RunsPerTrial(), 3);
}

// Every config the project ships, and a config with every optional key set, survive
// CanonicalJson -> FromText unchanged (the saved config.json of a run loads back).
TEST_F(ExperimentConfigTest, CanonicalJsonRoundTrips) {
  int checked = 0;
  // Every shipped config, the width-selection benchmark's in experiments/tuning/ too.
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(testing::SourcePath("data/experiments"))) {
    if (entry.path().extension() != ".json") continue;
    const ExperimentConfig c = ExperimentConfig::FromFile(entry.path().string());
    const std::string canonical = c.CanonicalJson();
    const ExperimentConfig back = ExperimentConfig::FromText(canonical, "canonical.json", "/else");
    EXPECT_EQ(back.CanonicalJson(), canonical) << entry.path();
    EXPECT_EQ(back.domain, c.domain);
    EXPECT_EQ(back.trials, c.trials);
    ASSERT_EQ(back.methods.size(), c.methods.size());
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      EXPECT_EQ(back.methods[i].sigmas, c.methods[i].sigmas);
      EXPECT_EQ(back.methods[i].kernels, c.methods[i].kernels);
      EXPECT_EQ(back.methods[i].method.tune, c.methods[i].method.tune);
    }
    ++checked;
  }
  EXPECT_GE(checked, 7 + 42);
  const std::string full = Config(
      "{\"name\": \"T\", \"basis\": \"ogk\", \"extension\": \"shift\", \"centers\": \"uniform\", "
      "\"weights\": \"euclidean\", \"solver\": \"sparse-lu\", \"ridge\": 1e-7, \"form\": "
      "\"bellman-residual\", \"max_iterations\": 7, \"tune\": \"mspbe\", \"tune_per_kernel\": "
      "true, \"tune_shrinkage\": 0.3, \"tune_rounds\": 2, \"tune_folds\": 4, \"tune_starts\": [2, "
      "3.5], \"tune_screen\": false, \"tune_min_sigma\": 0.5, \"tune_max_sigma\": 20, \"sigma\": "
      "[0.1, 1e-3], \"kernels\": [3, 9]}, {\"name\": \"D\", \"basis\": \"dw\", \"levels\": 4, "
      "\"precision\": 1e-6, \"construction\": \"spectral\"}, {\"name\": \"L\", \"basis\": \"gle\", "
      "\"normalized\": true}, "
      "{\"name\": \"E\", \"centers\": \"explicit\", \"center_states\": [3, 1], "
      "\"support\": 2.5}, {\"name\": \"R\", \"tune\": \"policy-value\", \"tune_per_kernel\": "
      "true, \"tune_refine_objective\": \"mspbe\"}, {\"name\": \"C\", \"tune\": \"policy-value\", "
      "\"support\": 3}",
      ", \"description\": \"all \\\"keys\\\"\", \"goals\": [\"continuing\", \"absorbing\"], "
      "\"gamma\": 0.95, \"walks\": 3, \"length\": 7, \"trials\": 9, \"quick_trials\": 2, "
      "\"seed\": 18446744073709551615, \"save_states\": true");
  const ExperimentConfig c = ExperimentConfig::FromText(full, "full.json", "/data");
  const ExperimentConfig back = ExperimentConfig::FromText(c.CanonicalJson(), "c.json", "/x");
  EXPECT_EQ(back.CanonicalJson(), c.CanonicalJson());
  EXPECT_EQ(back.methods[0].method.tuning.starts, (std::vector<double>{2.0, 3.5}));
  EXPECT_EQ(back.methods[0].sigmas, (std::vector<double>{0.1, 1e-3}));
  EXPECT_EQ(back.methods[0].method.lspi.lstd.ridge, 1e-7);
  EXPECT_EQ(back.seed, 18446744073709551615ull);
  EXPECT_EQ(back.description, "all \"keys\"");
  EXPECT_EQ(back.methods[3].method.basis.centers.centers, (std::vector<StateId>{3, 1}));
  EXPECT_EQ(back.methods[3].method.basis.support, 2.5);
  EXPECT_EQ(back.methods[0].method.basis.support, kFullSupport);
  EXPECT_EQ(back.methods[4].method.tuning.refine_objective, WidthObjective::kMspbe);
  EXPECT_EQ(back.methods[5].method.basis.support, 3.0);
  EXPECT_EQ(back.methods[1].method.basis.dw.construction, DiffusionWaveletConstruction::kSpectral);
  EXPECT_EQ(back.methods[0].method.basis.dw.construction, DiffusionWaveletConstruction::kQrTree);
  EXPECT_TRUE(back.methods[5].method.tune);
  EXPECT_EQ(back.methods[5].method.tuning.objective, WidthObjective::kPolicyValue);
  EXPECT_NE(c.CanonicalJson().find("\"tune_refine_objective\": \"mspbe\""), std::string::npos);
  // Written only where it acts: not for the mspbe-tuned method T.
  EXPECT_EQ(c.CanonicalJson().find("tune_refine_objective"),
            c.CanonicalJson().rfind("tune_refine_objective"));
  EXPECT_THAT(Error(Config("{\"name\": \"R\", \"tune\": \"policy-value\", \"tune_per_kernel\": "
                           "true, \"tune_refine_objective\": \"policy-value\"}")),
              HasSubstr("field 'methods[0].tune_refine_objective': must be a differentiable"));
}

TEST_F(ExperimentConfigTest, DocsShowTheSchemaTables) {
  const std::string docs = ReadAll(testing::SourcePath("docs/experiments.md"));
  EXPECT_THAT(docs, HasSubstr(ConfigKeysMarkdown()))
      << "docs/experiments.md is out of date: paste `ggk experiment --keys` into it";
}

}  // namespace
}  // namespace ggk
