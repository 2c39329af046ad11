#pragma once
// The flags of ggk lspi, shared by the finite path (lspi_command.cc) and the continuous one
// (continuous_lspi_command.cc).

#include <set>
#include <string>

#include "domain_flags.h"

namespace ggk::cli {

struct LspiFlags {
  DomainFlags domain;
  SampleSourceFlags sampling;
  double gamma = 0.9;
  std::string basis = "ggk";
  int kernels = 10;
  double sigma = 5.0;
  // Compact support C of ogk/ggk (0: full support).
  double support = 0.0;
  std::string dw_construction = "qr-tree";
  bool quiet = false;
  double progress_after = 2.0;
  std::string center_strategy;
  std::string extension;
  std::string solver = "auto";
  double ridge = 0.0;
  std::string form = "fixed-point";
  int max_iterations = 20;
  std::string graph_method = "naive";
  std::string out;
  bool json = false;
  bool history = false;
  std::string trajectory_from = "A";
  std::string trajectory_out;
  // Continuous states (RunContinuousLspi).
  std::string continuous_samples;
  int actions = 0;
  std::string discretize = "som";
  std::string model_out;
  std::string weights_out;
  double rank_tolerance = 1e-10;
  std::string q_out;
  std::string test_domain;
  int trajectory_steps = 0;
  std::string reference;
  int eval_states = 1000;
  int threads = 1;
  // The options given on the command line ("--sigma"), to refuse those that do not apply.
  std::set<std::string> given;
};

/// ggk lspi on continuous states: --continuous-samples or a continuous --domain.
void RunContinuousLspi(const LspiFlags& flags);

}  // namespace ggk::cli
