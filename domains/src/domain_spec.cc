#include "ggk/domains/domain_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "ggk/core/error.h"
#include "ggk/domains/acrobot.h"
#include "ggk/domains/arm_domain.h"
#include "ggk/domains/chain_walk.h"
#include "ggk/domains/grid_world.h"
#include "ggk/domains/inverted_pendulum.h"
#include "ggk/domains/khepera_domain.h"
#include "ggk/domains/mountain_car.h"
#include "ggk/domains/noisy_domain.h"
#include "ggk/domains/noisy_observations.h"
#include "ggk/domains/pinball.h"
#include "ggk/domains/puddle_world.h"
#include "ggk/domains/wall_room.h"

namespace ggk {
namespace {

struct ParsedSpec {
  const DomainKind* kind;
  /// Empty for a kind named without a file.
  std::filesystem::path path;
  /// The @slip=E,teleport=T suffix of a finite kind (all zero without one).
  TransitionNoise noise;
  /// The @observation=X suffix of a continuous kind (0 without one).
  double observation = 0.0;
};

// "observation=X", X in [0, 1]: a continuous kind's noise suffix.
double ParseObservationNoise(std::string_view text, std::string_view spec) {
  const std::size_t equals = text.find('=');
  const std::string_view key = text.substr(0, std::min(equals, text.size()));
  if (key != "observation" || text.find(',') != std::string_view::npos) {
    throw InvalidArgument(fmt::format(
        "domain '{}': a continuous domain's noise suffix is @observation=X (a fraction of each "
        "component's range); slip and teleport apply to finite domains (maze:, arm:)",
        Printable(spec)));
  }
  const std::string_view value = text.substr(equals + 1);
  double x = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (value.empty() || error != std::errc() || end != value.data() + value.size() ||
      !(x >= 0.0 && x <= 1.0)) {
    throw InvalidArgument(fmt::format("domain '{}': observation={} must be a number from 0 to 1",
                                      Printable(spec), Printable(value)));
  }
  return x;
}

[[noreturn]] void UnknownKind(std::string_view spec) {
  std::string kinds;
  for (const DomainKind& k : DomainKinds()) {
    kinds += fmt::format("{}{}{}", kinds.empty() ? "" : ", ", k.name,
                         k.file_required ? ":PATH" : "[:PATH]");
  }
  throw InvalidArgument(
      fmt::format("domain '{}' is not understood: use {} (for example maze:data/mazes/sutton.txt, "
                  "chain, mountain-car)",
                  Printable(spec), kinds));
}

ParsedSpec Parse(std::string_view full_spec, const std::string& base_folder) {
  // A noise suffix: the text after the last '@', when it holds a key=value.
  std::string_view spec = full_spec;
  std::string_view suffix;
  bool has_noise = false;
  if (const std::size_t at = spec.rfind('@');
      at != std::string_view::npos && spec.find('=', at) != std::string_view::npos) {
    suffix = spec.substr(at + 1);
    has_noise = true;
    spec = spec.substr(0, at);
  }
  const std::size_t colon = spec.find(':');
  const std::string_view name = spec.substr(0, colon);
  const auto& kinds = DomainKinds();
  const auto kind =
      std::find_if(kinds.begin(), kinds.end(), [&](const DomainKind& k) { return k.name == name; });
  if (kind == kinds.end()) UnknownKind(spec);
  ParsedSpec parsed{&*kind, {}, {}, 0.0};
  if (has_noise && kind->continuous) {
    parsed.observation = ParseObservationNoise(suffix, full_spec);
  } else if (has_noise) {
    parsed.noise = TransitionNoise::Parse(suffix, full_spec);
  }
  if (colon == std::string_view::npos) {
    if (kind->file_required) {
      throw InvalidArgument(fmt::format("domain '{}' names no file: use {}:PATH, for example {}",
                                        Printable(spec), kind->name, kind->example));
    }
    return parsed;
  }
  parsed.path = std::filesystem::path(spec.substr(colon + 1));
  if (parsed.path.empty()) {
    throw InvalidArgument(
        fmt::format("domain '{}:' names no file: use {}:PATH{}", kind->name, kind->name,
                    kind->file_required ? "" : fmt::format(" or {}", kind->name)));
  }
  if (parsed.path.is_relative() && !base_folder.empty())
    parsed.path = std::filesystem::path(base_folder) / parsed.path;
  return parsed;
}

template <typename Options>
Options OptionsOf(const ParsedSpec& parsed) {
  return parsed.path.empty() ? Options()
                             : ReadDomainOptions<Options>(parsed.path.lexically_normal().string());
}

std::unique_ptr<Domain> LoadNoiseFree(const ParsedSpec& parsed, std::string_view spec,
                                      GoalConvention convention) {
  const std::string file = parsed.path.lexically_normal().string();
  const std::string_view kind = parsed.kind->name;
  if (parsed.kind->continuous) {
    throw InvalidArgument(fmt::format(
        "domain '{}' has continuous states: this command needs a finite domain (maze:, arm: or "
        "chain); continuous domains go to ggk sample, ggk lspi and ggk experiment",
        Printable(spec)));
  }
  if (kind == "arm") {
    ArmDomain::Options options;
    options.goal_convention = convention;
    return std::make_unique<ArmDomain>(ArmDomain::FromFile(file, options));
  }
  if (kind == "chain") {
    return std::make_unique<ChainWalk>(parsed.path.empty() ? ChainWalkOptions()
                                                           : ChainWalkOptions::FromFile(file));
  }
  GridWorld::Options options;
  options.goal_convention = convention;
  return std::make_unique<GridWorld>(GridWorld::FromFile(file, options));
}

}  // namespace

const std::vector<DomainKind>& DomainKinds() {
  static const std::vector<DomainKind> kinds = {
      {"maze", false, true, "maze:data/mazes/sutton.txt"},
      {"arm", false, true, "arm:data/arm/paper.json"},
      {"chain", false, false, "chain"},
      {"khepera", true, true, "khepera:data/khepera/training.json"},
      {"mountain-car", true, false, "mountain-car"},
      {"puddle-world", true, false, "puddle-world"},
      {"inverted-pendulum", true, false, "inverted-pendulum"},
      {"acrobot", true, false, "acrobot"},
      {"pinball", true, true, "pinball:data/classic/pinball-simple.cfg"},
      {"wall-room", true, false, "wall-room"},
  };
  return kinds;
}

std::string ResolveDomainSpec(std::string_view spec, const std::string& base_folder) {
  const ParsedSpec parsed = Parse(spec, base_folder);
  const std::string noise = parsed.noise.any() ? fmt::format("@{}", parsed.noise.ToString())
                            : parsed.observation > 0
                                ? fmt::format("@observation={}", parsed.observation)
                                : std::string();
  if (parsed.path.empty()) return std::string(parsed.kind->name) + noise;
  return fmt::format("{}:{}{}", parsed.kind->name,
                     std::filesystem::absolute(parsed.path).lexically_normal().string(), noise);
}

bool IsContinuousDomainSpec(std::string_view spec) {
  // The kind: up to a file's colon or a noise suffix's '@'.
  const std::string_view name = spec.substr(0, spec.find_first_of(":@"));
  for (const DomainKind& k : DomainKinds()) {
    if (k.name == name) return k.continuous;
  }
  return false;
}

std::unique_ptr<Domain> LoadDomain(std::string_view spec, GoalConvention convention,
                                   const std::string& base_folder) {
  const ParsedSpec parsed = Parse(spec, base_folder);
  std::unique_ptr<Domain> domain = LoadNoiseFree(parsed, spec, convention);
  if (!parsed.noise.any()) return domain;
  return std::make_unique<NoisyDomain>(std::move(domain), parsed.noise);
}

std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder) {
  return LoadContinuousDomain(spec, base_folder, KheperaOptions());
}

std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder,
                                                       const KheperaOptions& khepera) {
  const ParsedSpec parsed = Parse(spec, base_folder);
  const std::string_view kind = parsed.kind->name;
  if (!parsed.kind->continuous) {
    throw InvalidArgument(fmt::format(
        "domain '{}' is finite; a continuous domain is khepera:PATH, mountain-car, puddle-world, "
        "inverted-pendulum, acrobot, pinball:PATH or wall-room",
        Printable(spec)));
  }
  if (kind == "khepera") {
    if (parsed.observation > 0.0) {
      throw InvalidArgument(fmt::format(
          "domain '{}': observation noise applies to the state-space testbeds (mountain-car, "
          "puddle-world, inverted-pendulum, acrobot, pinball, wall-room); the Khepera's sensors "
          "have the simulator's sensor_noise",
          Printable(spec)));
    }
    return std::make_unique<KheperaDomain>(
        KheperaDomain::FromFile(parsed.path.lexically_normal().string(), khepera));
  }
  std::unique_ptr<StateSpaceDomain> domain;
  if (kind == "mountain-car") {
    domain = std::make_unique<MountainCar>(OptionsOf<MountainCarOptions>(parsed));
  } else if (kind == "puddle-world") {
    domain = std::make_unique<PuddleWorld>(OptionsOf<PuddleWorldOptions>(parsed));
  } else if (kind == "inverted-pendulum") {
    domain = std::make_unique<InvertedPendulum>(OptionsOf<InvertedPendulumOptions>(parsed));
  } else if (kind == "wall-room") {
    domain = std::make_unique<WallRoom>(OptionsOf<WallRoomOptions>(parsed));
  } else if (kind == "pinball") {
    domain = std::make_unique<Pinball>(Pinball::FromFile(parsed.path.lexically_normal().string()));
  } else {
    domain = std::make_unique<Acrobot>(OptionsOf<AcrobotOptions>(parsed));
  }
  if (parsed.observation > 0.0)
    return std::make_unique<NoisyObservations>(std::move(domain), parsed.observation);
  return domain;
}

}  // namespace ggk
