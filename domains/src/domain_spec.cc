#include "ggk/domains/domain_spec.h"

#include <fmt/format.h>

#include <algorithm>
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
#include "ggk/domains/pinball.h"
#include "ggk/domains/puddle_world.h"
#include "ggk/domains/wall_room.h"

namespace ggk {
namespace {

struct ParsedSpec {
  const DomainKind* kind;
  /// Empty for a kind named without a file.
  std::filesystem::path path;
  /// The @slip=E,teleport=T suffix (all zero without one).
  TransitionNoise noise;
};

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
  TransitionNoise noise;
  bool has_noise = false;
  if (const std::size_t at = spec.rfind('@');
      at != std::string_view::npos && spec.find('=', at) != std::string_view::npos) {
    noise = TransitionNoise::Parse(spec.substr(at + 1), full_spec);
    has_noise = true;
    spec = spec.substr(0, at);
  }
  const std::size_t colon = spec.find(':');
  const std::string_view name = spec.substr(0, colon);
  const auto& kinds = DomainKinds();
  const auto kind =
      std::find_if(kinds.begin(), kinds.end(), [&](const DomainKind& k) { return k.name == name; });
  if (kind == kinds.end()) UnknownKind(spec);
  ParsedSpec parsed{&*kind, {}, noise};
  if (has_noise && kind->continuous) {
    throw InvalidArgument(fmt::format(
        "domain '{}': slip and teleport noise apply to finite domains (maze:, arm:); {} is "
        "continuous",
        Printable(full_spec), kind->name));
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
  const std::string noise =
      parsed.noise.any() ? fmt::format("@{}", parsed.noise.ToString()) : std::string();
  if (parsed.path.empty()) return std::string(parsed.kind->name) + noise;
  return fmt::format("{}:{}{}", parsed.kind->name,
                     std::filesystem::absolute(parsed.path).lexically_normal().string(), noise);
}

bool IsContinuousDomainSpec(std::string_view spec) {
  const std::string_view name = spec.substr(0, spec.find(':'));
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
    return std::make_unique<KheperaDomain>(
        KheperaDomain::FromFile(parsed.path.lexically_normal().string(), khepera));
  }
  if (kind == "mountain-car")
    return std::make_unique<MountainCar>(OptionsOf<MountainCarOptions>(parsed));
  if (kind == "puddle-world")
    return std::make_unique<PuddleWorld>(OptionsOf<PuddleWorldOptions>(parsed));
  if (kind == "inverted-pendulum")
    return std::make_unique<InvertedPendulum>(OptionsOf<InvertedPendulumOptions>(parsed));
  if (kind == "wall-room") return std::make_unique<WallRoom>(OptionsOf<WallRoomOptions>(parsed));
  if (kind == "pinball")
    return std::make_unique<Pinball>(Pinball::FromFile(parsed.path.lexically_normal().string()));
  return std::make_unique<Acrobot>(OptionsOf<AcrobotOptions>(parsed));
}

}  // namespace ggk
