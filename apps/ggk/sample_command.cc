// ggk sample: random-walk samples of a domain, written as CSV.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "command.h"
#include "domain_flags.h"
#include "flag_checks.h"
#include "ggk/core/random_walk_sampler.h"

namespace ggk::cli {
namespace {

struct SampleFlags {
  DomainFlags domain;
  int walks = 20;
  int length = 300;
  std::uint64_t seed = 1;
  std::string out;
  bool json = false;
};

// A continuous domain (khepera:PATH): the same walks, written as a continuous sample CSV.
void RunContinuous(const SampleFlags& flags, const RandomWalkSampler::Options& options, Rng& rng) {
  const std::unique_ptr<ContinuousDomain> domain = flags.domain.LoadContinuous();
  const ContinuousSampleSet samples = RandomWalkSampler(options).Sample(*domain, rng);
  samples.WriteCsv(flags.out);
  int positive = 0;
  int negative = 0;
  int terminal = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    positive += samples.reward(i) > 0 ? 1 : 0;
    negative += samples.reward(i) < 0 ? 1 : 0;
    terminal += samples.terminal(i) ? 1 : 0;
  }
  if (flags.json) {
    std::cout << nlohmann::json{{"domain", domain->name()},
                                {"samples", samples.size()},
                                {"dimension", samples.dimension()},
                                {"actions", samples.num_actions()},
                                {"positive_rewards", positive},
                                {"negative_rewards", negative},
                                {"terminal", terminal},
                                {"seed", flags.seed},
                                {"walks", flags.walks},
                                {"length", flags.length},
                                {"out", flags.out}}
                     .dump()
              << '\n';
  } else {
    std::cout << fmt::format(
        "{}: {} samples ({} walks x {}) of {}-dimensional states, {} with a positive reward, {} "
        "with a negative one, {} terminal\nwrote {}\n",
        domain->name(), samples.size(), flags.walks, flags.length, samples.dimension(), positive,
        negative, terminal, flags.out);
  }
}

void Run(const SampleFlags& flags) {
  RandomWalkSampler::Options options;
  options.num_walks = flags.walks;
  options.walk_length = flags.length;
  Rng rng = Rng::ForStream(flags.seed, 0, StreamPurpose::kSampling);
  if (flags.domain.continuous()) {
    RunContinuous(flags, options, rng);
    return;
  }
  const std::unique_ptr<Domain> domain = flags.domain.Load();
  const SampleSet samples = RandomWalkSampler(options).Sample(*domain, rng);
  samples.WriteCsv(flags.out);
  std::set<StateId> visited;
  int absorbing = 0;
  for (const Sample& x : samples) {
    visited.insert(x.s);
    visited.insert(x.s_next);
    absorbing += x.absorbing ? 1 : 0;
  }
  if (flags.json) {
    std::cout << nlohmann::json{{"domain", domain->name()},
                                {"samples", samples.size()},
                                {"absorbing", absorbing},
                                {"visited_states", visited.size()},
                                {"states", domain->num_states()},
                                {"seed", flags.seed},
                                {"walks", flags.walks},
                                {"length", flags.length},
                                {"out", flags.out}}
                     .dump()
              << '\n';
  } else {
    std::cout << fmt::format(
        "{}: {} samples ({} walks x {}), {} absorbing, {} of {} states visited\n"
        "wrote {}\n",
        domain->name(), samples.size(), flags.walks, flags.length, absorbing, visited.size(),
        domain->num_states(), flags.out);
  }
}

}  // namespace

void AddSampleCommand(CLI::App& app) {
  auto flags = std::make_shared<SampleFlags>();
  CLI::App* command =
      app.add_subcommand("sample",
                         "Draw random-walk samples (s,a,r,s_next,absorbing; for continuous "
                         "domains s0..,a,r,t0..,terminal)");
  flags->domain.Add(command, true, true);
  command->add_option("--walks", flags->walks, "Number of random-walk series N")
      ->capture_default_str()
      ->check(Rule(RandomWalkSampler::kWalksRule));
  command->add_option("--length", flags->length, "Transitions per series L")
      ->capture_default_str()
      ->check(Rule(RandomWalkSampler::kLengthRule));
  AddSeedOption(command, flags->seed, "Seed; one seed gives one sample set");
  command->add_option("--out", flags->out, "Output CSV file")->required();
  command->add_flag("--json", flags->json, "Print the summary as one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
