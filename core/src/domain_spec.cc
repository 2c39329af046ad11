#include "ggk/core/domain_spec.h"

#include <fmt/format.h>

#include <filesystem>

#include "ggk/core/error.h"
#include "ggk/core/grid_world.h"

namespace ggk {
namespace {
constexpr std::string_view kMaze = "maze:";

[[noreturn]] void UnknownKind(std::string_view spec) {
  throw InvalidArgument(fmt::format(
      "domain '{}' is not understood: use maze:PATH, for example maze:data/mazes/sutton.txt",
      Printable(spec)));
}
}  // namespace

std::string ResolveDomainSpec(std::string_view spec, const std::string& base_folder) {
  if (spec.substr(0, kMaze.size()) != kMaze) UnknownKind(spec);
  std::filesystem::path path(spec.substr(kMaze.size()));
  if (path.empty()) throw InvalidArgument("domain 'maze:' names no file: use maze:PATH");
  if (path.is_relative() && !base_folder.empty()) path = std::filesystem::path(base_folder) / path;
  return std::string(kMaze) + std::filesystem::absolute(path).lexically_normal().string();
}

std::unique_ptr<Domain> LoadDomain(std::string_view spec, GoalConvention convention,
                                   const std::string& base_folder) {
  if (spec.substr(0, kMaze.size()) == kMaze) {
    std::filesystem::path path(spec.substr(kMaze.size()));
    if (path.is_relative() && !base_folder.empty())
      path = std::filesystem::path(base_folder) / path;
    GridWorld::Options options;
    options.goal_convention = convention;
    return std::make_unique<GridWorld>(
        GridWorld::FromFile(path.lexically_normal().string(), options));
  }
  UnknownKind(spec);
}

}  // namespace ggk
