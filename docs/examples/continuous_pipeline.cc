// Example: bring your own continuous-state simulator. A walker on a 2-D plane with a wall down the
// middle (4 <= x <= 6, open only for y >= 8) learns to reach the goal region x > 9 from random
// walks: SOM units, the unit graph, continuous GGK (Eq. 21) or OGK, LSPI, then the learned model
// acts. Five seeds each for GGK and OGK (--seeds N for fewer or more); the first GGK model is saved
// when a path is given. Built and run by ctest (docs_example_continuous_pipeline, with two seeds
// to keep the sanitizer run short), so it cannot drift from the library.
//
//   build/docs/examples/continuous_pipeline [--seeds N] [MODEL_OUT.json]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "ggk/core/continuous_domain.h"
#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/validation/continuous_rollout.h"
#include "ggk/validation/continuous_trial.h"

namespace {

// The simulator: state (x, y) in [0, 10]^2, four moves of 0.4 to 0.6 (uniform noise);
// moves into the wall are refused (the walker stays); entering x > 9 earns 1 and ends the episode.
class WalledPlane : public ggk::ContinuousDomain {
 public:
  std::string name() const override { return "walled-plane"; }
  int dimension() const override { return 2; }
  int num_actions() const override { return 4; }
  std::string ActionName(ggk::ActionId a) const override {
    static const char* names[] = {"east", "west", "north", "south"};
    return names[a];
  }
  std::unique_ptr<ggk::ContinuousEpisode> Reset(ggk::Rng& rng) const override {
    return std::make_unique<Episode>(
        Eigen::Vector2d(9 * rng.UniformDouble(), 10 * rng.UniformDouble()));
  }
  std::unique_ptr<ggk::ContinuousEpisode> ResetToTestStart(ggk::Rng&) const override {
    return std::make_unique<Episode>(Eigen::Vector2d(1.0, 1.0));
  }
  const ggk::ContinuousTestProtocol* test_protocol() const override { return &test_; }

 private:
  class Episode : public ggk::ContinuousEpisode {
   public:
    explicit Episode(Eigen::Vector2d s) : s_(std::move(s)), state_(s_) {}
    const Eigen::VectorXd& state() const override { return state_; }
    ggk::ContinuousTransition Step(ggk::ActionId a, ggk::Rng& rng) override {
      const double dx[] = {1, -1, 0, 0};
      const double dy[] = {0, 0, 1, -1};
      const double step = 0.5 * (0.8 + 0.4 * rng.UniformDouble());
      Eigen::Vector2d next(std::clamp(s_.x() + step * dx[a], 0.0, 10.0),
                           std::clamp(s_.y() + step * dy[a], 0.0, 10.0));
      // The wall fills 4 <= x <= 6 below y = 8: a move that would end in it or jump it is refused.
      const bool blocked =
          next.y() < 8 && (std::abs(next.x() - 5) <= 1 || (s_.x() < 5) != (next.x() < 5));
      if (!blocked) s_ = next;
      state_ = s_;
      ggk::ContinuousTransition t;
      t.next = state_;
      t.terminal = s_.x() > 9;
      t.reward = t.terminal ? 1.0 : 0.0;
      return t;
    }

   private:
    Eigen::Vector2d s_;
    Eigen::VectorXd state_;
  };
  ggk::ContinuousTestProtocol test_{60, 1};
};

}  // namespace

// One run: samples, SOM units, unit graph, kernels, LSPI; then the test from (1, 1): around the
// wall's end into x > 9 within 60 steps. Returns the steps taken, 0 when the goal was not reached.
int Run(const WalledPlane& domain, ggk::BasisType basis, std::uint64_t seed,
        const char* model_out) {
  ggk::RandomWalkSampler::Options walks;
  walks.num_walks = 200;
  walks.walk_length = 50;
  ggk::Rng rng = ggk::Rng::ForStream(seed, 0, ggk::StreamPurpose::kSampling);
  const ggk::ContinuousSampleSet samples = ggk::RandomWalkSampler(walks).Sample(domain, rng);

  ggk::DiscretizationOptions som;  // default size: 5 sqrt(n) units
  const ggk::UnitGraph units = ggk::BuildUnitGraphOf(samples, som);
  ggk::Rng centers_rng = ggk::Rng::ForStream(seed, 0, ggk::StreamPurpose::kCenters);
  ggk::ContinuousMethodSpec method;
  method.basis = basis;  // kGeodesicGaussian: Eq. 21; kOrdinaryGaussian: Euclidean
  method.kernels = 80;
  method.sigma = 2.0;
  const std::vector<int> centers = ggk::RandomUnits(
      static_cast<int>(units.discretization.units.rows()), method.kernels, centers_rng);
  const ggk::ContinuousLearning learned =
      ggk::LearnContinuous(samples, units, method, centers, /*gamma=*/0.95,
                           {"east", "west", "north", "south"}, {"x", "y"});
  if (model_out != nullptr) learned.model->WriteFile(model_out);

  ggk::Rng test_rng = ggk::Rng::ForStream(seed, 0, ggk::StreamPurpose::kTest);
  std::unique_ptr<ggk::ContinuousEpisode> episode = domain.ResetToTestStart(test_rng);
  const std::vector<ggk::ContinuousStep> path =
      ggk::FollowContinuousPolicy(*learned.model, *episode, 60, true, test_rng);
  std::printf("%s seed %d: %zu samples, %d x %d units, %zu edges, %s; ",
              ggk::ToString(basis).c_str(), static_cast<int>(seed), samples.size(),
              units.discretization.rows, units.discretization.columns, units.edges.size(),
              learned.lspi.message.c_str());
  const bool reached = !path.empty() && path.back().reward > 0;
  std::printf("%s (%zu steps)\n", reached ? "reaches the goal" : "does not reach the goal",
              path.size());
  return reached ? static_cast<int>(path.size()) : 0;
}

int main(int argc, char** argv) {
  int seeds = 5;
  const char* model_out = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seeds") == 0) {
      char* end = nullptr;
      const long n = i + 1 < argc ? std::strtol(argv[++i], &end, 10) : 0;
      if (end == nullptr || *end != '\0' || n < 1 || n > 1000) {
        std::fprintf(stderr,
                     "continuous_pipeline: --seeds must be a whole number from 1 to 1000\n");
        return 2;
      }
      seeds = static_cast<int>(n);
    } else {
      model_out = argv[i];
    }
  }
  try {
    const WalledPlane domain;
    for (ggk::BasisType basis :
         {ggk::BasisType::kGeodesicGaussian, ggk::BasisType::kOrdinaryGaussian}) {
      int reached = 0;
      for (int seed = 1; seed <= seeds; ++seed)
        reached += Run(domain, basis, static_cast<std::uint64_t>(seed),
                       seed == 1 ? model_out : nullptr) > 0
                       ? 1
                       : 0;
      std::printf("%s: %d of %d seeds reach the goal\n\n", ggk::ToString(basis).c_str(), reached,
                  seeds);
    }
    return 0;
  } catch (const ggk::Error& e) {
    std::fprintf(stderr, "continuous_pipeline: %s\n", e.what());
    return 2;
  }
}
