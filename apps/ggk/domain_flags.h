#pragma once
// The --domain and --goal flags shared by every command that works on a domain.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "ggk/core/continuous_domain.h"
#include "ggk/core/domain.h"
#include "ggk/core/sample_set.h"

namespace ggk::cli {

struct DomainFlags {
  std::string spec;
  std::string goal = "absorbing";

  /// Adds --domain (required unless told otherwise) and --goal to `command`; `continuous` says
  /// that the command also takes continuous domains (khepera:PATH).
  void Add(CLI::App* command, bool required = true, bool continuous = false);
  /// Whether --domain names a continuous domain (khepera:PATH).
  bool continuous() const;
  std::unique_ptr<ContinuousDomain> LoadContinuous() const;
  /// Loads the domain; throws ggk::Error subtypes with a one-line reason.
  std::unique_ptr<Domain> Load() const;
  /// Records the inputs in a command's --json object: "domain" (the spec) and "goal", the goal
  /// convention `domain` (the one loaded) has: the chain walk's is continuing whatever --goal says.
  void Record(const Domain& domain, nlohmann::json& j) const;
};

/// --samples FILE, or random walks drawn with --walks, --length and --seed.
struct SampleSourceFlags {
  std::string samples;
  bool samples_unchecked = false;
  int walks = 20;
  int length = 300;
  std::uint64_t seed = 1;

  void Add(CLI::App* command);
  /// Reads the file (checked against `domain`) or draws the walks from stream (seed, 0, sampling).
  SampleSet Load(const Domain& domain) const;
  /// How many samples Load() gives at most, for the memory estimate: walks x length, or the rows
  /// the file's size can hold (12 bytes a row, "12,3,0,13,0\n").
  double MaxCount() const;
  /// Records the inputs that determine the samples: "samples_file" (or null), "walks",
  /// "length" (null with a file) and "seed".
  void Record(nlohmann::json& j) const;
};

}  // namespace ggk::cli
