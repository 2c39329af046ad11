#pragma once
/// \file
/// Domains named by a specification string, as on the command line (--domain NAME[:FILE]), in
/// experiment configs and from Python: the one registry of ggk's domains.
///
///   maze:PATH                 a GridWorld maze file (finite)
///   arm:PATH                  an ArmDomain geometry (finite)
///   chain[:PATH]              the chain walk of the LSPI paper, or its parameter file (finite)
///   khepera:PATH              a Khepera arena (continuous)
///   mountain-car[:PATH]       mountain car (continuous; StateSpaceDomain)
///   puddle-world[:PATH]       puddle world (continuous; StateSpaceDomain)
///   inverted-pendulum[:PATH]  the LSPI paper's inverted pendulum (continuous; StateSpaceDomain)
///   acrobot[:PATH]            acrobot (continuous; StateSpaceDomain)
///   pinball:PATH              pinball in an rlpy configuration (continuous; StateSpaceDomain)
///   wall-room[:PATH]          a room split by a thin wall with a door (continuous;
///                             StateSpaceDomain; docs/robust-graphs.md)
///
/// A finite deterministic spec takes a noise suffix, `maze:PATH@slip=0.1,teleport=0.01`: the
/// domain under TransitionNoise (NoisyDomain, noisy_domain.h); a state-space testbed takes
/// `@observation=X`: Gaussian observation noise of X times each component's range
/// (NoisyObservations, noisy_observations.h).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/continuous_domain.h"
#include "ggk/core/domain.h"
#include "ggk/core/goal_convention.h"

namespace ggk {
struct KheperaOptions;
}

namespace ggk {

/// One kind of domain in the registry.
struct DomainKind {
  std::string_view name;
  bool continuous;
  /// Whether the kind needs a file (maze:, arm:, khepera:) or takes an optional parameter file.
  bool file_required;
  /// An example spec, for messages and docs.
  std::string_view example;
};

/// Every kind, in the order messages list them.
const std::vector<DomainKind>& DomainKinds();

/// Loads the finite domain `spec` names. A relative PATH is taken relative to `base_folder` when
/// given (experiment configs name files relative to themselves), else to the working folder.
/// \throws InvalidArgument for an unknown or continuous kind; ParseError for a bad or missing
///   file.
std::unique_ptr<Domain> LoadDomain(std::string_view spec, GoalConvention convention,
                                   const std::string& base_folder = "");

/// `spec` with its path made absolute and normal (relative paths taken against `base_folder`, or
/// the working folder when that is empty), so that it names the same file from any folder; a
/// kind without a file stays as it is.
/// \throws InvalidArgument for an unknown kind or a missing required path.
std::string ResolveDomainSpec(std::string_view spec, const std::string& base_folder = "");

/// Whether `spec` names a continuous-state domain (khepera:, mountain-car, ...). False for an
/// unknown kind (LoadDomain then explains).
bool IsContinuousDomainSpec(std::string_view spec);

/// Loads the continuous domain `spec` names, relative paths as LoadDomain; `khepera` sets the
/// Khepera simulator's parameters (other kinds have their own parameter files).
/// \throws InvalidArgument for a finite or unknown kind; ParseError for a bad or missing file.
std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder,
                                                       const KheperaOptions& khepera);
/// The same with the Khepera simulator's default parameters.
std::unique_ptr<ContinuousDomain> LoadContinuousDomain(std::string_view spec,
                                                       const std::string& base_folder = "");

}  // namespace ggk
