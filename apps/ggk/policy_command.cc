// ggk policy: act with a saved continuous model, without the samples or the graph it came from.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/csv_reader.h"
#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"
#include "ggk/solvers/continuous_model.h"

namespace ggk::cli {
namespace {

struct PolicyFlags {
  std::string model;
  std::string states;
  std::string out;
  int threads = 1;
  bool json = false;
};

void Run(const PolicyFlags& flags) {
  const ContinuousModel model = ContinuousModel::FromFile(flags.model);
  const ContinuousKernelBasis::PointMatrix states =
      ContinuousSampleSet::ReadStatesCsv(flags.states, model.basis().dimension());
  const Stopwatch watch;
  const Eigen::MatrixXd q = model.QValues(states, flags.threads);
  const double ms = watch.ElapsedMs();
  const auto write = [&](std::ostream& out) { WriteGreedyTable(out, model.action_names(), q); };
  if (flags.out.empty()) {
    write(std::cout);
    return;
  }
  WriteFileAtomically(flags.out, write);
  const double per_second = ms > 0 ? 1000.0 * static_cast<double>(q.rows()) / ms : 0.0;
  if (flags.json) {
    std::cout << nlohmann::json{{"model", flags.model},
                                {"states", q.rows()},
                                {"kernels", model.basis().num_features()},
                                {"basis", model.basis().name()},
                                {"threads", flags.threads},
                                {"ms", ms},
                                {"states_per_second", per_second},
                                {"out", flags.out}}
                     .dump()
              << '\n';
  } else {
    std::cout << fmt::format(
        "{} states, {} model with {} kernels: {:.2f} ms ({:.3g} states per second)\nwrote {}\n",
        q.rows(), model.basis().name(), model.basis().num_features(), ms, per_second, flags.out);
  }
}

}  // namespace

void AddPolicyCommand(CLI::App& app) {
  auto flags = std::make_shared<PolicyFlags>();
  CLI::App* command = app.add_subcommand(
      "policy", "Greedy actions and Q-hat of a saved continuous model (ggk lspi --model-out)");
  command->add_option("--model", flags->model, "Model JSON file")->required();
  command->add_option("--states", flags->states, "CSV of states: header s0,...,s{d-1}")->required();
  command->add_option("--out", flags->out,
                      "CSV row,action,q_<action>...; without it the table goes to stdout");
  command->add_option("--threads", flags->threads, "Threads (0 = all); results do not depend on it")
      ->capture_default_str()
      ->check(IntegerIn(0, 1024));
  command->add_flag("--json", flags->json, "With --out: print the summary as one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
