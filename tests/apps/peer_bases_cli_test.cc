// The peer bases through the command line (docs/bases-comparison.md): ggk lspi on a continuous
// testbed and on a finite domain, the model through ggk policy, the experiment runner's basis key
// against ggk lspi, and the refusals.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ggk/solvers/continuous_model.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;

TEST(GgkPeerBases, ContinuousLspiWritesAModelThatPolicyAnswersLikeTheLibrary) {
  testing::TemporaryFolder folder;
  const CommandResult run =
      Ggk("lspi --domain mountain-car --walks 40 --length 50 --seed 3 --ridge 1e-3 "
          "--basis tiles:tilings=4,tiles=6 --json --model-out " +
          folder.File("m.json"));
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["basis"], "tiles");
  EXPECT_EQ(j["basis_spec"], "tiles:tilings=4,tiles=6x6,offsets=asymmetric,hash_size=0");
  EXPECT_EQ(j["state_features"], 4 * 49);
  EXPECT_EQ(j["features"], 3 * 4 * 49);
  EXPECT_EQ(j["feature_nonzeros"], 40 * 50 * 4);  // 4 ones per sample: the sparse path's input
  EXPECT_TRUE(j["discretization"].is_null());
  EXPECT_TRUE(j["kernels"].is_null());
  // ggk policy's Q-hat is the model's, to the last digit printed.
  const ContinuousModel model = ContinuousModel::FromFile(folder.File("m.json"));
  const std::string states = folder.Write("s.csv", "s0,s1\n-0.5,0\n0.1,0.03\n-1.1,-0.06\n");
  const CommandResult policy = Ggk("policy --model " + folder.File("m.json") + " --states " +
                                   states + " --out " + folder.File("q.csv"));
  ASSERT_EQ(policy.status, 0) << policy.err;
  ContinuousBasis::PointMatrix x(3, 2);
  x << -0.5, 0, 0.1, 0.03, -1.1, -0.06;
  const Eigen::MatrixXd q = model.QValues(x);
  const std::string table = ReadAll(folder.File("q.csv"));
  EXPECT_THAT(table, HasSubstr(fmt::format(",{},{},{}\n", q(0, 0), q(0, 1), q(0, 2))));
}

TEST(GgkPeerBases, TheExperimentsRowEqualsLspiOnTheChain) {
  testing::TemporaryFolder folder;
  const std::string config = folder.Write("c.json", R"({"name": "peer", "domain": "chain",
    "goals": ["continuing"], "walks": 50, "length": 100, "trials": 1, "seed": 4,
    "methods": [{"name": "Poly", "basis": "poly:degree=4"}]})");
  const CommandResult run = Ggk("experiment " + config + " --out " + folder.File("out"));
  ASSERT_EQ(run.status, 0) << run.err;
  const CommandResult lspi =
      Ggk("lspi --domain chain --goal continuing --walks 50 --length 100 --seed 4 --basis "
          "poly:degree=4 --json");
  ASSERT_EQ(lspi.status, 0) << lspi.err;
  const nlohmann::json j = nlohmann::json::parse(lspi.out);
  EXPECT_EQ(j["features"], 2 * 5);
  const std::string trials = ReadAll(folder.File("out/trials.csv"));
  EXPECT_THAT(trials, HasSubstr(",Poly,poly,copy,0,5,10,"));
  EXPECT_THAT(trials, HasSubstr(fmt::format(",{},", j["mse"].get<double>())));
  EXPECT_THAT(ReadAll(folder.File("out/config.json")), HasSubstr("\"basis\": \"poly:degree=4\""));
}

TEST(GgkPeerBases, BadSpecsAreOneLineAndExitTwo) {
  for (const std::string& args :
       {std::string("lspi --domain chain --basis fourier:order=-1"),
        std::string("lspi --domain chain --basis tiles:tilings=8,tilings=4"),
        std::string("lspi --domain chain --basis poly:power=2"),
        std::string("lspi --domain chain --basis rbf-grid --kernels 5"),
        std::string("lspi --domain mountain-car --basis fourier --discretize kmeans:10"),
        std::string("lspi --domain mountain-car --basis fourier --kernels 5"),
        std::string("lspi --domain mountain-car --basis rbf-grid --sigma 0.3"),
        std::string("lspi --domain mountain-car --basis tiles:tiles=3x3x3"),
        std::string("lspi --domain mountain-car --basis tiles:hash_size=12")}) {
    const CommandResult r = Ggk(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace ggk
