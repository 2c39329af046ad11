#pragma once
/// \file
/// Domains named by a specification string, as on the command line and in experiment configs.

#include <memory>
#include <string>
#include <string_view>

#include "ggk/core/continuous_domain.h"
#include "ggk/core/domain.h"
#include "ggk/core/goal_convention.h"

namespace ggk {
struct KheperaOptions;
}

namespace ggk {

/// Loads the domain `spec` names: "maze:PATH" (a GridWorld maze file) or "arm:PATH" (an
/// ArmDomain geometry file). A relative PATH is taken
/// relative to `base_folder` when given (experiment configs name mazes relative to themselves),
/// else to the working folder.
/// \throws InvalidArgument for an unknown kind; ParseError for a bad or missing file.
std::unique_ptr<Domain> LoadDomain(std::string_view spec, GoalConvention convention,
                                   const std::string& base_folder = "");

/// `spec` with its path made absolute and normal (relative paths taken against `base_folder`, or
/// the working folder when that is empty), so that it names the same file from any folder.
/// \throws InvalidArgument for an unknown kind or an empty path.
std::string ResolveDomainSpec(std::string_view spec, const std::string& base_folder = "");

/// Whether `spec` names a continuous-state domain ("khepera:PATH", a KheperaDomain arena).
bool IsContinuousDomainSpec(std::string_view spec);

/// Loads the continuous domain `spec` names ("khepera:PATH"), relative paths as LoadDomain, with
/// the simulator's parameters `khepera`.
/// \throws InvalidArgument for a finite or unknown kind; ParseError for a bad or missing file.
std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder,
                                                       const KheperaOptions& khepera);
/// The same with the simulator's default parameters.
std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder = "");

}  // namespace ggk
