#include "domain_flags.h"

#include <fmt/format.h>

#include "flag_checks.h"
#include "ggk/core/error.h"
#include "ggk/core/input_file.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/domain_spec.h"

namespace ggk::cli {

void DomainFlags::Add(CLI::App* command, bool required, bool continuous) {
  CLI::Option* option = command->add_option(
      "--domain", spec,
      continuous ? "Domain to use: maze:PATH (a maze text file), arm:PATH (an arm geometry JSON "
                   "file), chain[:PATH] (the LSPI paper's chain walk), or with continuous states "
                   "khepera:PATH (a Khepera arena), mountain-car, puddle-world, "
                   "inverted-pendulum or acrobot (each [:PATH] of a parameter file), pinball:PATH "
                   "(an rlpy "
                   "configuration; "
                   "docs/classic.md)"
                 : "Domain to use: maze:PATH (a maze text file), arm:PATH (an arm geometry "
                   "JSON file) or chain[:PATH] (the LSPI paper's chain walk)");
  if (required) option->required();
  command
      ->add_option("--goal", goal,
                   "Goal convention: absorbing (entering a goal ends the episode) or continuing")
      ->capture_default_str()
      ->check(CLI::IsMember(EnumNames(kGoalConventionNames)));
}

bool DomainFlags::continuous() const { return IsContinuousDomainSpec(spec); }

std::unique_ptr<ContinuousDomain> DomainFlags::LoadContinuous() const {
  return LoadContinuousDomain(spec);
}

std::unique_ptr<Domain> DomainFlags::Load() const {
  return LoadDomain(spec, GoalConventionFromString(goal));
}

void DomainFlags::Record(const Domain& domain, nlohmann::json& j) const {
  j["domain"] = spec;
  j["goal"] = ToString(domain.goal_convention());
}

void SampleSourceFlags::Record(nlohmann::json& j) const {
  j["samples_file"] = samples.empty() ? nlohmann::json() : nlohmann::json(samples);
  j["walks"] = samples.empty() ? nlohmann::json(walks) : nlohmann::json();
  j["length"] = samples.empty() ? nlohmann::json(length) : nlohmann::json();
  j["seed"] = seed;
}

void SampleSourceFlags::Add(CLI::App* command) {
  command->add_option("--samples", samples,
                      "Sample CSV; without it, random walks are drawn (--walks, --length, --seed)");
  command->add_flag("--samples-unchecked", samples_unchecked,
                    "Check --samples only for ranges and allowed actions, not that the domain "
                    "can make each transition (for samples of another model)");
  command->add_option("--walks", walks, "Random-walk series N")
      ->capture_default_str()
      ->check(Rule(RandomWalkSampler::kWalksRule));
  command->add_option("--length", length, "Transitions per series L")
      ->capture_default_str()
      ->check(Rule(RandomWalkSampler::kLengthRule));
  AddSeedOption(command, seed, "Seed of samples, centers and folds");
}

double SampleSourceFlags::MaxCount() const {
  if (samples.empty()) return static_cast<double>(walks) * length;
  return static_cast<double>(CheckInputFile(samples, "sample file")) / 12.0;
}

SampleSet SampleSourceFlags::Load(const Domain& domain) const {
  if (!samples.empty()) return SampleSet::ReadCsv(samples, &domain, !samples_unchecked);
  RandomWalkSampler::Options protocol;
  protocol.num_walks = walks;
  protocol.walk_length = length;
  Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kSampling);
  return RandomWalkSampler(protocol).Sample(domain, rng);
}

}  // namespace ggk::cli
