#include "domain_flags.h"

#include <fmt/format.h>

#include "ggk/core/error.h"
#include "ggk/core/domain_spec.h"

namespace ggk::cli {

void DomainFlags::Add(CLI::App* command) {
  command->add_option("--domain", spec, "Domain to use: maze:PATH (a maze text file)")->required();
  command
      ->add_option("--goal", goal,
                   "Goal convention: absorbing (entering a goal ends the episode) or continuing")
      ->capture_default_str()
      ->check(CLI::IsMember({"absorbing", "continuing"}));
}

std::unique_ptr<Domain> DomainFlags::Load() const {
  if (spec.rfind("maze:", 0) != 0) {
    throw InvalidArgument(fmt::format(
        "--domain '{}' is not understood: use maze:PATH, for example maze:data/mazes/sutton.txt", spec));
  }
  return LoadDomain(spec, GoalConventionFromString(goal));
}

}  // namespace ggk::cli
