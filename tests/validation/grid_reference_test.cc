// The grid reference: value iteration on a grid against a closed form, its convergence as the
// grid refines, its independence of the thread count, and its file.

#include "ggk/validation/grid_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "ggk/core/error.h"
#include "ggk/domains/mountain_car.h"
#include "ggk/domains/pinball.h"
#include "ggk/domains/puddle_world.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

// A drift towards x = 1 in the unit square: "slow" moves x by 0.125, "fast" by 0.25, each step
// costs -1, x >= 1 ends the episode; y does nothing. V*(x) = -(1 - gamma^k) / (1 - gamma) with
// k = ceil((1 - x) / 0.25) fast steps; nodes at multiples of 0.125 make the grid exact.
class Drift : public StateSpaceDomain {
 public:
  Drift() : StateSpaceDomain(ContinuousTestProtocol{100, 1}) {}
  std::string settings() const override { return "drift"; }
  std::string name() const override { return "drift"; }
  int dimension() const override { return 2; }
  int num_actions() const override { return 2; }
  std::string ActionName(ActionId a) const override { return a == 0 ? "slow" : "fast"; }
  Eigen::VectorXd lower() const override { return Eigen::Vector2d(0.0, 0.0); }
  Eigen::VectorXd upper() const override { return Eigen::Vector2d(1.0, 1.0); }
  bool IsTerminal(const Eigen::VectorXd& s) const override { return s[0] >= 1.0; }
  Eigen::VectorXd SampleStart(Rng&) const override { return Eigen::Vector2d(0.0, 0.5); }
  Eigen::VectorXd TestStart(Rng&) const override { return Eigen::Vector2d(0.0, 0.5); }
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng&) const override {
    ContinuousTransition t;
    t.next = Eigen::Vector2d(std::min(1.0, s[0] + (a == 0 ? 0.125 : 0.25)), s[1]);
    t.reward = -1.0;
    t.terminal = t.next[0] >= 1.0;
    return t;
  }
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override {
    Rng unused(0);
    return {WeightedTransition{1.0, StepFrom(s, a, unused)}};
  }
};

TEST(GridReference, ValueIterationOnTheGridMatchesTheClosedForm) {
  const Drift drift;
  GridReference::Options options;
  options.resolution = {9, 3};
  options.gamma = 0.9;
  const GridReference ref = GridReference::Compute(drift, options);
  EXPECT_TRUE(ref.converged());
  for (int i = 0; i <= 8; ++i) {
    const double x = i * 0.125;
    const int k = static_cast<int>(std::ceil((1.0 - x) / 0.25 - 1e-12));
    const double expected = -(1.0 - std::pow(0.9, k)) / (1.0 - 0.9);
    EXPECT_NEAR(ref.Value(Eigen::Vector2d(x, 0.3)), expected, 1e-8) << x;
  }
  // Fast is the greedy action everywhere short of the goal.
  EXPECT_EQ(ref.GreedyAction(drift, Eigen::Vector2d(0.3, 0.5)), 1);
}

TEST(GridReference, MountainCarValuesConvergeAsTheGridRefines) {
  const MountainCar car;
  const std::vector<Eigen::VectorXd> states = car.EvaluationStates(400);
  std::vector<GridReference> refs;
  for (int n : {31, 61, 121}) {
    GridReference::Options options;
    options.resolution = {n, n};
    options.gamma = 0.95;
    options.tolerance = 1e-7;
    refs.push_back(GridReference::Compute(car, options));
    EXPECT_TRUE(refs.back().converged()) << n;
  }
  const RefinementError coarse = CompareReferences(refs[0], refs[1], states);
  const RefinementError fine = CompareReferences(refs[1], refs[2], states);
  EXPECT_GT(coarse.rms, 0.0);
  EXPECT_LT(fine.rms, coarse.rms);
  // Values lie between the worst case (never arriving) and 0.
  for (const Eigen::VectorXd& s : states) {
    const double v = refs[2].Value(s);
    EXPECT_LE(v, 0.0);
    EXPECT_GE(v, -1.0 / (1.0 - 0.95) - 1e-9);
  }
}

TEST(GridReference, ResultsDoNotDependOnTheThreadCount) {
  const PuddleWorld world;
  GridReference::Options options;
  options.resolution = {21, 21};
  options.gamma = 0.9;
  options.num_threads = 1;
  const GridReference one = GridReference::Compute(world, options);
  options.num_threads = 2;
  const GridReference two = GridReference::Compute(world, options);
  EXPECT_EQ(one.values(), two.values());
  EXPECT_EQ(one.sweeps(), two.sweeps());
}

TEST(GridReference, FilesRoundTripAndAreRefusedForAnotherDomainOrWhenCut) {
  const testing::TemporaryFolder folder;
  const MountainCar car;
  GridReference::Options options;
  options.resolution = {11, 7};
  options.gamma = 0.9;
  const GridReference ref = GridReference::Compute(car, options);
  const std::string path = folder.File("car.reference");
  ref.WriteFile(path);
  const GridReference back = GridReference::ReadFile(path, car);
  EXPECT_EQ(back.values(), ref.values());
  EXPECT_EQ(back.resolution(), ref.resolution());
  EXPECT_EQ(back.gamma(), ref.gamma());
  EXPECT_EQ(back.sweeps(), ref.sweeps());
  EXPECT_EQ(back.residual(), ref.residual());
  EXPECT_EQ(back.converged(), ref.converged());
  // Another setting of the same domain: refused, naming the line.
  MountainCarOptions stronger;
  stronger.force = 0.002;
  try {
    GridReference::ReadFile(path, MountainCar(stronger));
    ADD_FAILURE() << "a reference for other settings was accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("car.reference:3"), std::string::npos) << e.what();
  }
  // Settings with commas (pinball's polygons) read back too.
  const Pinball pinball = Pinball::FromFile(testing::SourcePath("data/classic/pinball-simple.cfg"));
  ASSERT_NE(pinball.settings().find(','), std::string::npos);
  GridReference::Options coarse;
  coarse.resolution = {5, 5, 3, 3};
  coarse.gamma = 0.9;
  const GridReference table = GridReference::Compute(pinball, coarse);
  table.WriteFile(folder.File("pinball.reference"));
  EXPECT_EQ(GridReference::ReadFile(folder.File("pinball.reference"), pinball).values(),
            table.values());
  // Cut after a few values.
  std::ifstream in(path);
  std::string text, line;
  for (int i = 0; i < 15 && std::getline(in, line); ++i) text += line + "\n";
  const std::string cut = folder.Write("cut.reference", text);
  try {
    GridReference::ReadFile(cut, car);
    ADD_FAILURE() << "a cut reference was accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("ends after 4 of 77 values"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ggk
