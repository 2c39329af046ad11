// Every ggk domain as a steppable environment with the Gymnasium convention (ggk.make): reset()
// gives (observation, info), step(action) gives (observation, reward, terminated, truncated,
// info). Finite domains observe the state id, continuous ones the state vector.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "bindings.h"
#include "ggk/core/continuous_domain.h"
#include "ggk/core/domain.h"
#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/domains/khepera_domain.h"
#include "ggk/domains/state_space_domain.h"

namespace ggk::python {
namespace {

// The state of a finite episode before the first reset().
constexpr StateId kNoStart = -1;

class Environment {
 public:
  Environment(const std::string& spec, std::uint64_t seed, const std::string& goal,
              std::optional<int> max_episode_steps)
      : spec_(spec), rng_(Rng::ForStream(seed, 0, StreamPurpose::kSampling)) {
    if (IsContinuousDomainSpec(spec)) {
      continuous_ = LoadContinuousDomain(spec);
      if (const ContinuousTestProtocol* test = continuous_->test_protocol())
        max_steps_ = test->steps;
    } else {
      finite_ = LoadDomain(spec, GoalConventionFromString(goal));
      starts_ = finite_->StartStates();
      if (starts_.empty())
        throw InvalidArgument(fmt::format("{}: no state to start an episode in", spec));
    }
    if (max_episode_steps) {
      if (*max_episode_steps < 1)
        throw InvalidArgument(
            fmt::format("max_episode_steps = {} must be at least 1", *max_episode_steps));
      max_steps_ = *max_episode_steps;
    }
  }

  py::tuple Reset(std::optional<std::uint64_t> seed) {
    if (seed) rng_ = Rng::ForStream(*seed, 0, StreamPurpose::kSampling);
    steps_ = 0;
    ended_ = false;
    if (finite_) {
      state_ = starts_[rng_.UniformInt(starts_.size())];
      return py::make_tuple(state_, py::dict());
    }
    episode_ = continuous_->Reset(rng_);
    return py::make_tuple(Observation(), py::dict());
  }

  py::tuple Step(int action) {
    if (!started()) throw InvalidArgument(fmt::format("{}: call reset() before step()", spec_));
    if (ended_) {
      throw InvalidArgument(
          fmt::format("{}: the episode has ended (terminated or truncated); call reset()", spec_));
    }
    if (action < 0 || action >= num_actions()) {
      throw InvalidArgument(
          fmt::format("{}: action {} is outside [0, {})", spec_, action, num_actions()));
    }
    ++steps_;
    py::dict info;
    bool terminated = false;
    double reward = 0.0;
    py::object observation;
    if (finite_) {
      if (!finite_->IsAllowed(state_, action)) {
        throw InvalidArgument(
            fmt::format("{}: action {} is not allowed in state {} (allowed: "
                        "domain.allowed_actions(state))",
                        spec_, action, state_));
      }
      const Transition t = finite_->Step(state_, action, rng_);
      state_ = t.next;
      reward = t.reward;
      terminated = t.absorbing || finite_->AllowedActions(state_).empty();
      observation = py::int_(state_);
    } else {
      const ContinuousTransition t = episode_->Step(action, rng_);
      reward = t.reward;
      terminated = t.terminal;
      info["failed"] = t.failed;
      observation = Observation();
    }
    const bool truncated = !terminated && max_steps_ > 0 && steps_ >= max_steps_;
    ended_ = terminated || truncated;
    return py::make_tuple(observation, reward, terminated, truncated, info);
  }

  int num_actions() const { return finite_ ? finite_->num_actions() : continuous_->num_actions(); }
  std::vector<std::string> action_names() const {
    std::vector<std::string> out;
    for (ActionId a = 0; a < num_actions(); ++a)
      out.push_back(finite_ ? finite_->ActionName(a) : continuous_->ActionName(a));
    return out;
  }
  bool discrete() const { return finite_ != nullptr; }
  int num_states() const { return finite_ ? finite_->num_states() : 0; }
  // The observation box: the domain's box for the testbeds, the sensors' range for the Khepera.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> bounds() const {
    if (finite_) {
      Eigen::VectorXd lo(1), hi(1);
      lo[0] = 0.0;
      hi[0] = finite_->num_states() - 1;
      return {lo, hi};
    }
    if (const auto* s = dynamic_cast<const StateSpaceDomain*>(continuous_.get()))
      return {s->lower(), s->upper()};
    const int d = continuous_->dimension();
    if (dynamic_cast<const KheperaDomain*>(continuous_.get()) != nullptr) {
      return {Eigen::VectorXd::Zero(d), Eigen::VectorXd::Constant(d, 1023.0)};
    }
    return {Eigen::VectorXd::Constant(d, -std::numeric_limits<double>::infinity()),
            Eigen::VectorXd::Constant(d, std::numeric_limits<double>::infinity())};
  }
  std::optional<int> max_episode_steps() const {
    return max_steps_ > 0 ? std::optional<int>(max_steps_) : std::nullopt;
  }
  const std::string& spec() const { return spec_; }
  std::string name() const { return finite_ ? finite_->name() : continuous_->name(); }

 private:
  bool started() const { return finite_ ? state_ != kNoStart : episode_ != nullptr; }
  py::array_t<double> Observation() const {
    const Eigen::VectorXd& s = episode_->state();
    std::vector<double> values(s.data(), s.data() + s.size());
    return ToNumpy(std::move(values));
  }

  std::string spec_;
  Rng rng_;
  std::shared_ptr<Domain> finite_;
  std::vector<StateId> starts_;
  StateId state_ = kNoStart;
  std::shared_ptr<ContinuousDomain> continuous_;
  std::unique_ptr<ContinuousEpisode> episode_;
  int steps_ = 0;
  int max_steps_ = 0;
  bool ended_ = false;
};

}  // namespace

void BindEnvironments(py::module_& m) {
  py::class_<Environment>(m, "_Environment")
      .def(py::init<const std::string&, std::uint64_t, const std::string&, std::optional<int>>(),
           py::arg("spec"), py::arg("seed"), py::arg("goal"), py::arg("max_episode_steps"))
      .def("reset", &Environment::Reset, py::kw_only(), py::arg("seed") = py::none())
      .def("step", &Environment::Step, py::arg("action"))
      .def_property_readonly("num_actions", &Environment::num_actions)
      .def_property_readonly("action_names", &Environment::action_names)
      .def_property_readonly("discrete", &Environment::discrete)
      .def_property_readonly("num_states", &Environment::num_states)
      .def_property_readonly("bounds", &Environment::bounds)
      .def_property_readonly("max_episode_steps", &Environment::max_episode_steps)
      .def_property_readonly("spec", &Environment::spec)
      .def_property_readonly("name", &Environment::name);
}

}  // namespace ggk::python
