// The classic testbeds through the command line (docs/classic.md): ggk reference, ggk lspi
// --reference and the experiment key reference_resolution, which must agree with each other.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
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

const std::string kCar =
    "mountain-car:" + testing::SourcePath("data/classic/mountain-car-anywhere.json");

// trials.csv's mse of trial 0 for `method`.
double TrialMse(const std::string& trials, const std::string& method) {
  std::istringstream in(ReadAll(trials));
  const auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    return f;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  const auto mse =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), "mse") - header.begin());
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    if (f.size() > mse && f[0] == "0" && f[2] == method) return std::stod(f[mse]);
  }
  ADD_FAILURE() << "no trial 0 of " << method << " in " << trials;
  return 0.0;
}

TEST(GgkClassic, AnExperimentsReferenceMseEqualsLspiAgainstTheSameReference) {
  const testing::TemporaryFolder folder;
  std::string config = R"({"name": "car", "domain": ")";
  config += kCar;
  config += R"(", "discretize": "kmeans:60", "gamma": 0.95, "walks": 30, "length": 40,
    "trials": 1, "seed": 7, "reference_resolution": [41, 41],
    "methods": [{"name": "GGK", "basis": "ggk", "sigma": [0.2], "kernels": [20]},
                {"name": "OGK", "basis": "ogk", "sigma": [0.2], "kernels": [20]}]})";
  const std::string path = folder.Write("car.json", config);
  const CommandResult run = Ggk("experiment " + path + " --out " + folder.File("out"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("MSE vs reference"));
  const CommandResult ref =
      Ggk("reference --domain " + kCar + " --resolution 41x41 --gamma 0.95 --json --out " +
          folder.File("car.ref"));
  ASSERT_EQ(ref.status, 0) << ref.err;
  const nlohmann::json r = nlohmann::json::parse(ref.out);
  EXPECT_TRUE(r["converged"].get<bool>());
  for (const std::string basis : {"ggk", "ogk"}) {
    const CommandResult lspi =
        Ggk("lspi --domain " + kCar + " --discretize kmeans:60 --gamma 0.95 --walks 30 " +
            "--length 40 --seed 7 --basis " + basis + " --sigma 0.2 --kernels 20 --reference " +
            folder.File("car.ref") + " --json");
    ASSERT_EQ(lspi.status, 0) << lspi.err;
    const nlohmann::json j = nlohmann::json::parse(lspi.out);
    // The same samples, units, centers and reference: the same MSE to the last bit.
    EXPECT_EQ(j["reference"]["mse"].get<double>(),
              TrialMse(folder.File("out/trials.csv"), basis == "ggk" ? "GGK" : "OGK"))
        << basis;
    EXPECT_EQ(j["reference"]["evaluation_states"].get<int>(), 1000);
  }
}

TEST(GgkClassic, AReferenceIsRefusedForAnotherGammaOrDomain) {
  const testing::TemporaryFolder folder;
  ASSERT_EQ(Ggk("reference --domain mountain-car --resolution 21x21 --gamma 0.9 --out " +
                folder.File("car.ref"))
                .status,
            0);
  const CommandResult gamma =
      Ggk("lspi --domain mountain-car --gamma 0.95 --kernels 5 --sigma 0.2 --discretize "
          "kmeans:20 --walks 5 --length 20 --reference " +
          folder.File("car.ref"));
  EXPECT_EQ(gamma.status, 2);
  EXPECT_THAT(gamma.err, HasSubstr("gamma 0.9"));
  const CommandResult domain =
      Ggk("lspi --domain puddle-world --gamma 0.9 --kernels 5 --sigma 0.2 --discretize "
          "kmeans:20 --walks 5 --length 20 --reference " +
          folder.File("car.ref"));
  EXPECT_EQ(domain.status, 2);
  EXPECT_THAT(domain.err, HasSubstr("car.ref:2"));
  const CommandResult resolution = Ggk("reference --domain acrobot --resolution 10x10");
  EXPECT_EQ(resolution.status, 2);
  EXPECT_THAT(resolution.err, HasSubstr("NxNxNxN"));
  const CommandResult khepera =
      Ggk("reference --domain khepera:" + testing::SourcePath("data/khepera/training.json") +
          " --resolution 10x10");
  EXPECT_EQ(khepera.status, 2);
  EXPECT_THAT(khepera.err, HasSubstr("stepped from any state"));
}

TEST(GgkClassic, TheChainWalkSolvesAndLearnsFromTheCommandLine) {
  const CommandResult solve = Ggk("solve --domain chain --gamma 0.9 --json");
  ASSERT_EQ(solve.status, 0) << solve.err;
  const nlohmann::json s = nlohmann::json::parse(solve.out);
  EXPECT_EQ(s["states"].get<int>(), 50);
  EXPECT_EQ(s["components"].get<int>(), 1);
  // With the tabular basis LSTD-Q is exact policy evaluation on the samples' model, so with
  // 100,000 samples LSPI must find the optimal policy (every seed; the LSPI paper's 5,000-sample
  // claim is a statistical one, tested over trials by ggk reproduce classic). The chain is
  // random, so fraction_optimal (one roll-out) is undefined: null, not a number.
  for (int seed = 1; seed <= 5; ++seed) {
    const CommandResult lspi =
        Ggk("lspi --domain chain --basis tabular --walks 200 --length 500 "
            "--json --seed " +
            std::to_string(seed));
    ASSERT_EQ(lspi.status, 0) << lspi.err;
    const nlohmann::json l = nlohmann::json::parse(lspi.out);
    EXPECT_EQ(l["fraction_locally_optimal"].get<double>(), 1.0) << seed;
    EXPECT_LT(l["mse"].get<double>(), 0.01) << seed;
    EXPECT_TRUE(l["fraction_optimal"].is_null());
    EXPECT_EQ(l["goal"], "continuing");
  }
}

}  // namespace
}  // namespace ggk
