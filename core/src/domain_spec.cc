#include "ggk/core/domain_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "ggk/core/arm_domain.h"
#include "ggk/core/error.h"
#include "ggk/core/grid_world.h"
#include "ggk/core/khepera_domain.h"

namespace ggk {
namespace {

// The kinds of domain spec: "KIND:PATH".
constexpr std::array<std::string_view, 3> kKinds = {"maze", "arm", "khepera"};

[[noreturn]] void UnknownKind(std::string_view spec) {
  throw InvalidArgument(
      fmt::format("domain '{}' is not understood: use maze:PATH (a maze text file, for example "
                  "maze:data/mazes/sutton.txt), arm:PATH (an arm geometry, for example "
                  "arm:data/arm/paper.json) or khepera:PATH (a Khepera arena, for example "
                  "khepera:data/khepera/training.json)",
                  Printable(spec)));
}

// Splits "KIND:PATH" into the kind and the path taken against base_folder.
std::pair<std::string_view, std::filesystem::path> Split(std::string_view spec,
                                                         const std::string& base_folder) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string_view::npos) UnknownKind(spec);
  const std::string_view kind = spec.substr(0, colon);
  if (std::find(kKinds.begin(), kKinds.end(), kind) == kKinds.end()) UnknownKind(spec);
  std::filesystem::path path(spec.substr(colon + 1));
  if (path.empty()) {
    throw InvalidArgument(fmt::format("domain '{}:' names no file: use {}:PATH", kind, kind));
  }
  if (path.is_relative() && !base_folder.empty()) path = std::filesystem::path(base_folder) / path;
  return {kind, path};
}

}  // namespace

std::string ResolveDomainSpec(std::string_view spec, const std::string& base_folder) {
  const auto [kind, path] = Split(spec, base_folder);
  return fmt::format("{}:{}", kind, std::filesystem::absolute(path).lexically_normal().string());
}

std::unique_ptr<Domain> LoadDomain(std::string_view spec, GoalConvention convention,
                                   const std::string& base_folder) {
  const auto [kind, path] = Split(spec, base_folder);
  const std::string file = path.lexically_normal().string();
  if (kind == "khepera") {
    throw InvalidArgument(fmt::format(
        "domain '{}' has continuous states: this command needs a finite domain (maze: or arm:); "
        "continuous domains go to ggk sample, ggk lspi and ggk experiment",
        Printable(spec)));
  }
  if (kind == "arm") {
    ArmDomain::Options options;
    options.goal_convention = convention;
    return std::make_unique<ArmDomain>(ArmDomain::FromFile(file, options));
  }
  GridWorld::Options options;
  options.goal_convention = convention;
  return std::make_unique<GridWorld>(GridWorld::FromFile(file, options));
}

std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder) {
  return LoadContinuousDomain(spec, base_folder, KheperaOptions());
}

bool IsContinuousDomainSpec(std::string_view spec) { return spec.starts_with("khepera:"); }

std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder,
                                                       const KheperaOptions& khepera) {
  const auto [kind, path] = Split(spec, base_folder);
  if (kind != "khepera") {
    throw InvalidArgument(
        fmt::format("domain '{}' is finite; a continuous domain is khepera:PATH (a Khepera arena)",
                    Printable(spec)));
  }
  return std::make_unique<KheperaDomain>(
      KheperaDomain::FromFile(path.lexically_normal().string(), khepera));
}

}  // namespace ggk
