// The experiment-config schema: every key once, with its reader, writer and documentation.

#include "ggk/validation/experiment_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "ggk/core/error.h"
#include "ggk/core/json_value.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/graph/discretization.h"
#include "ggk/validation/tuned_trial.h"

namespace ggk {
namespace {

using Json = nlohmann::ordered_json;

// Upper bounds that keep every allocation a config drives within reason; each is far above what
// the paper's protocols use (20 walks x 500, 100 trials, 40 kernels).
constexpr std::int64_t kMaxSamplesPerTrial = 50'000'000;  // about 1.2 GB of samples
constexpr std::int64_t kMaxTrials = 1'000'000;
constexpr std::int64_t kMaxRunsPerTrial = 100'000;

// One key: documentation, reader, writer, and when it applies (nullptr: always).
template <typename Target>
struct Key {
  ConfigKey doc;
  std::function<void(const JsonField&, Target&)> read;
  std::function<Json(const Target&)> write;
  std::function<bool(const Target&)> applies;
};

template <typename Enum, std::size_t N>
std::string Choices(const std::array<EnumName<Enum>, N>& names) {
  return "one of " + fmt::format("{}", fmt::join(EnumNames(names), ", "));
}

// Reads an enum through its FromString, turning its InvalidArgument into a field error.
template <typename Enum>
Enum ReadEnum(const JsonField& f, Enum (*from_string)(std::string_view)) {
  const std::string& text = f.String(64);
  try {
    return from_string(text);
  } catch (const InvalidArgument& e) {
    f.Fail(e.what());
  }
}

// A list (or one value) of distinct items read by `item`.
template <typename T>
std::vector<T> ReadDistinct(const JsonField& f, const std::function<T(const JsonField&)>& item) {
  std::vector<T> out;
  for (const JsonField& entry : f.ListOrOne()) {
    T value = item(entry);
    if (std::find(out.begin(), out.end(), value) != out.end())
      entry.Fail("repeats an earlier value (each value may appear once)");
    out.push_back(std::move(value));
  }
  return out;
}

bool IsKernel(const MethodSweep& m) {
  return m.method.basis.type == BasisType::kGeodesicGaussian ||
         m.method.basis.type == BasisType::kOrdinaryGaussian;
}
bool IsPeer(const MethodSweep& m) { return PeerBasisSpec::IsPeer(m.method.basis.type); }
bool IsTuned(const MethodSweep& m) { return m.method.tune; }
bool IsGle(const MethodSweep& m) { return m.method.basis.type == BasisType::kLaplacianEigen; }
bool IsDw(const MethodSweep& m) { return m.method.basis.type == BasisType::kDiffusionWavelet; }
bool IsExplicit(const MethodSweep& m) {
  return IsKernel(m) && m.method.basis.centers.strategy == CenterStrategy::kExplicit;
}

const std::string kBasisChoices =
    Choices(kBasisTypeNames) +
    "; the last four take parameters as NAME:KEY=VALUE,... (fourier:order=5; "
    "docs/bases-comparison.md)";

const std::vector<Key<MethodSweep>>& MethodKeys() {
  using K = Key<MethodSweep>;
  static const std::vector<K> keys = {
      {{"name", "string", "1 to 64 characters, no comma; distinct across methods", "required", "",
        "method", "label in the tables"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.name = f.String(64);
         if (m.method.name.empty()) f.Fail("must not be empty");
         if (m.method.name.find_first_of(",\n\r\"") != std::string::npos)
           f.Fail("must not contain a comma, a quote or a line break (it is a CSV field)");
       },
       [](const MethodSweep& m) { return Json(m.method.name); },
       nullptr},
      {{"basis", "string", kBasisChoices, "ggk", "", "basis", "the state-basis family"},
       [](const JsonField& f, MethodSweep& m) {
         if (PeerBasisSpec::IsPeerSpec(f.String())) {
           try {
             m.method.basis.peer = PeerBasisSpec::Parse(f.String());
           } catch (const InvalidArgument& e) {
             f.Fail(e.what());
           }
           m.method.basis.type = m.method.basis.peer.type;
         } else {
           m.method.basis.type = ReadEnum(f, &BasisTypeFromString);
         }
       },
       [](const MethodSweep& m) {
         return Json(IsPeer(m) ? m.method.basis.peer.ToString() : ToString(m.method.basis.type));
       },
       nullptr},
      {{"extension", "string", Choices(kActionExtensionNames), "shift for ggk, else copy", "",
        "extension", "Eq. 14 (copy) or Eq. 17 (shift)"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.extension = ReadEnum(f, &ActionExtensionFromString);
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.extension)); },
       nullptr},
      {{"centers", "string", Choices(kCenterStrategyNames), "goals-uniform", "ogk, ggk", "",
        "where the kernel centers go"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.basis.centers.strategy = ReadEnum(f, &CenterStrategyFromString);
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.basis.centers.strategy)); },
       IsKernel},
      {{"support", "number or \"full\"", kKernelSupportRule.Text() + ", or \"full\"", "full",
        "ogk, ggk", "", "compact support C: kernels are 0 beyond C sigma and the basis is sparse"},
       [](const JsonField& f, MethodSweep& m) {
         if (f.value().kind() == JsonValue::Kind::kString) {
           if (f.String() != "full") f.Fail("must be a number > 0 or \"full\"");
           m.method.basis.support = kFullSupport;
           return;
         }
         m.method.basis.support = f.Number(kKernelSupportRule);
       },
       [](const MethodSweep& m) {
         return m.method.basis.support == kFullSupport ? Json("full")
                                                       : Json(m.method.basis.support);
       },
       IsKernel},
      {{"center_states", "list of integers", "distinct state ids, 0 to states - 1",
        "required with explicit", "centers explicit", "",
        "the centers, in order; kernels defaults to their number and must equal it"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.basis.centers.centers = ReadDistinct<StateId>(f, [](const JsonField& e) {
           return static_cast<StateId>(e.Integer(0, std::numeric_limits<StateId>::max() - 1));
         });
       },
       [](const MethodSweep& m) { return Json(m.method.basis.centers.centers); },
       IsExplicit},
      {{"weights", "string", Choices(kEdgeWeightsNames), "unit", "maze, arm", "",
        "sample-graph edge weights (the Khepera's unit graph has Euclidean weights)"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.graph.weights = ReadEnum(f, &EdgeWeightsFromString);
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.graph.weights)); },
       [](const MethodSweep& m) { return !m.continuous; }},
      {{"graph", "string", std::string(GraphMethod::kForms) + "; continuous: naive or split",
        "naive", "all but peer bases on continuous states", "",
        "how the sample graph is built: every observed transition (naive, the paper's), a "
        "construction robust to rare short-cut transitions, or on continuous states the unit "
        "graph with straddling units split (docs/robust-graphs.md)"},
       [](const JsonField& f, MethodSweep& m) {
         const std::string& text = f.String(64);
         try {
           m.method.graph.method = GraphMethod::Parse(text);
         } catch (const InvalidArgument& e) {
           f.Fail(e.what());
         }
         const bool split = m.method.graph.method.kind == GraphMethod::Kind::kSplit;
         if (m.continuous && !split && m.method.graph.method.kind != GraphMethod::Kind::kNaive)
           f.Fail("continuous states' unit graphs take naive or split");
         if (!m.continuous && split)
           f.Fail(
               "split applies to continuous states' unit graphs (finite domains: naive, "
               "min-count:K, min-share:Q, neg-log-p or prune:R[:K])");
       },
       [](const MethodSweep& m) { return Json(m.method.graph.method.ToString()); },
       [](const MethodSweep& m) { return !(m.continuous && IsPeer(m)); }},
      {{"normalized", "boolean", "true or false", "false", "gle", "",
        "GLE on the normalized Laplacian"},
       [](const JsonField& f, MethodSweep& m) { m.method.basis.gle.normalized = f.Boolean(); },
       [](const MethodSweep& m) { return Json(m.method.basis.gle.normalized); },
       IsGle},
      {{"levels", "integer", DiffusionWaveletBasis::kLevelsRule.Text(), "10", "dw", "",
        "levels of the diffusion-wavelet tree"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.basis.dw.levels = static_cast<int>(f.Number(DiffusionWaveletBasis::kLevelsRule));
       },
       [](const MethodSweep& m) { return Json(m.method.basis.dw.levels); },
       IsDw},
      {{"precision", "number", DiffusionWaveletBasis::kPrecisionRule.Text(), "1e-10", "dw", "",
        "diffusion-wavelet compression precision"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.basis.dw.precision = f.Number(DiffusionWaveletBasis::kPrecisionRule);
       },
       [](const MethodSweep& m) { return Json(m.method.basis.dw.precision); },
       IsDw},
      {{"construction", "string", Choices(kDiffusionWaveletConstructionNames), "qr-tree", "dw", "",
        "diffusion-wavelet construction: the authors' QR tree, or spectral (ggk's sparse "
        "eigenspace construction of the coarse levels, not the paper's algorithm)"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.basis.dw.construction = ReadEnum(f, &DiffusionWaveletConstructionFromString);
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.basis.dw.construction)); },
       IsDw},
      {{"solver", "string", Choices(kLinearSolverTypeNames), "auto", "", "",
        "LSTD-Q back-end (auto: dense-qr for dense bases, sparse-lu, sparse-qr or bicgstab for "
        "sparse ones)"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.lspi.lstd.solver = ReadEnum(f, &LinearSolverTypeFromString);
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.lspi.lstd.solver)); },
       nullptr},
      {{"ridge", "number", LstdQ::kRidgeRule.Text(), "0", "", "", "ridge added to LSTD-Q's A"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.lspi.lstd.ridge = f.Number(LstdQ::kRidgeRule);
       },
       [](const MethodSweep& m) { return Json(m.method.lspi.lstd.ridge); },
       nullptr},
      {{"rank_tolerance", "number", LstdQ::kRankToleranceRule.Text(), "1e-10", "", "",
        "relative pivot under which LSTD-Q's A counts as rank deficient (minimum-norm solution; "
        "numpy's lstsq uses about 1e-14)"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.lspi.lstd.rank_tolerance = f.Number(LstdQ::kRankToleranceRule);
       },
       [](const MethodSweep& m) { return Json(m.method.lspi.lstd.rank_tolerance); },
       nullptr},
      {{"form", "string", Choices(kLstdFormNames), "fixed-point", "", "",
        "LSTD-Q fixed point or Bellman-residual minimisation"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.lspi.lstd.form = ReadEnum(f, &LstdFormFromString);
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.lspi.lstd.form)); },
       nullptr},
      {{"max_iterations", "integer", Lspi::kMaxIterationsRule.Text(), "20", "", "iterations",
        "cap on LSPI's policy-evaluation steps"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.lspi.max_iterations = static_cast<int>(f.Number(Lspi::kMaxIterationsRule));
       },
       [](const MethodSweep& m) { return Json(m.method.lspi.max_iterations); },
       nullptr},
      {{"tune", "string", Choices(kWidthObjectiveNames), "none (untuned)", "ogk, ggk",
        "tuned_sigma, tune_ms",
        "tune the width in every trial, starting LSPI from sigma (docs/tuning.md)"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tune = true;
         m.method.tuning.objective = ReadEnum(f, &WidthObjectiveFromString);
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.tuning.objective)); },
       [](const MethodSweep& m) { return IsKernel(m) && m.method.tune; }},
      {{"tune_per_kernel", "boolean", "true or false", "false", "tuned", "",
        "one width per kernel instead of one global width"},
       [](const JsonField& f, MethodSweep& m) { m.method.tuning.per_kernel = f.Boolean(); },
       [](const MethodSweep& m) { return Json(m.method.tuning.per_kernel); },
       IsTuned},
      {{"tune_refine_objective", "string", "cv-td, mspbe, oracle-mse", "cv-td",
        "policy-value with tune_per_kernel", "",
        "the Ceres objective that refines the searched width per kernel (docs/tuning.md)"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tuning.refine_objective = ReadEnum(f, &WidthObjectiveFromString);
         if (m.method.tuning.refine_objective == WidthObjective::kPolicyValue)
           f.Fail("must be a differentiable objective: cv-td, mspbe or oracle-mse");
       },
       [](const MethodSweep& m) { return Json(ToString(m.method.tuning.refine_objective)); },
       [](const MethodSweep& m) {
         return IsTuned(m) && m.method.tuning.objective == WidthObjective::kPolicyValue &&
                m.method.tuning.per_kernel;
       }},
      {{"tune_shrinkage", "number", WidthTuner::kShrinkageRule.Text(), "0", "tuned", "",
        "penalty pulling per-kernel log-widths toward their mean"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tuning.shrinkage = f.Number(WidthTuner::kShrinkageRule);
       },
       [](const MethodSweep& m) { return Json(m.method.tuning.shrinkage); },
       IsTuned},
      {{"tune_rounds", "integer", kTuneRoundsRule.Text(), "3", "tuned", "",
        "tune-then-LSPI rounds"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tune_rounds = static_cast<int>(f.Number(kTuneRoundsRule));
       },
       [](const MethodSweep& m) { return Json(m.method.tune_rounds); },
       IsTuned},
      {{"tune_folds", "integer", WidthTuner::kFoldsRule.Text(), "5", "tuned", "",
        "cross-validation folds"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tuning.folds = static_cast<int>(f.Number(WidthTuner::kFoldsRule));
       },
       [](const MethodSweep& m) { return Json(m.method.tuning.folds); },
       IsTuned},
      {{"tune_starts", "list of numbers", "distinct, within the sigma bounds", "[1, 4, 12]",
        "tuned", "", "starting widths of the multi-start"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tuning.starts =
             ReadDistinct<double>(f, [](const JsonField& e) { return e.Number(0.0, 1e300); });
       },
       [](const MethodSweep& m) { return Json(m.method.tuning.starts); },
       IsTuned},
      {{"tune_screen", "boolean", "true or false", "true", "tuned", "",
        "run only the start of smallest objective (true) or all starts"},
       [](const JsonField& f, MethodSweep& m) { m.method.tuning.screen_starts = f.Boolean(); },
       [](const MethodSweep& m) { return Json(m.method.tuning.screen_starts); },
       IsTuned},
      {{"tune_min_sigma", "number", kKernelWidthRule.Text() + ", below tune_max_sigma", "0.25",
        "tuned", "", "lower bound on the tuned widths"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tuning.min_sigma = f.Number(kKernelWidthRule);
       },
       [](const MethodSweep& m) { return Json(m.method.tuning.min_sigma); },
       IsTuned},
      {{"tune_max_sigma", "number", kKernelWidthRule.Text() + ", above tune_min_sigma", "30",
        "tuned", "", "upper bound on the tuned widths"},
       [](const JsonField& f, MethodSweep& m) {
         m.method.tuning.max_sigma = f.Number(kKernelWidthRule);
       },
       [](const MethodSweep& m) { return Json(m.method.tuning.max_sigma); },
       IsTuned},
      {{"sigma", "list of numbers", "distinct, each " + kKernelWidthRule.Text(), "5", "ogk, ggk",
        "sigma", "kernel widths to sweep (the starting width of a tuned method)"},
       [](const JsonField& f, MethodSweep& m) {
         m.sigmas =
             ReadDistinct<double>(f, [](const JsonField& e) { return e.Number(kKernelWidthRule); });
       },
       [](const MethodSweep& m) { return Json(m.sigmas); },
       IsKernel},
      {{"kernels", "list of integers", "distinct, each " + BasisOptions::kKernelsRule.Text(), "10",
        "all but tabular and the peer bases", "kernels, features",
        "numbers of state functions p to sweep (a peer basis' p follows from its parameters and "
        "fills the kernels column)"},
       [](const JsonField& f, MethodSweep& m) {
         m.kernels = ReadDistinct<int>(f, [](const JsonField& e) {
           return static_cast<int>(e.Number(BasisOptions::kKernelsRule));
         });
       },
       [](const MethodSweep& m) { return Json(m.kernels); },
       [](const MethodSweep& m) {
         return m.method.basis.type != BasisType::kTabular && !IsPeer(m);
       }},
  };
  return keys;
}

const std::vector<Key<ExperimentConfig>>& TopKeys() {
  using K = Key<ExperimentConfig>;
  static const std::vector<K> keys = {
      {{"name", "string", "1 to 100 letters, digits, '.', '_' or '-'", "required", "", "",
        "label of the experiment and of its default output folder results/<name>"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.name = f.String(100);
         if (c.name.empty()) f.Fail("must not be empty");
         for (char ch : c.name) {
           if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' ||
                 ch == '-'))
             f.Fail("may hold only letters, digits, '.', '_' and '-' (it names a folder)");
         }
       },
       [](const ExperimentConfig& c) { return Json(c.name); },
       nullptr},
      {{"description", "string", "at most 4096 bytes", "\"\"", "", "", "free text"},
       [](const JsonField& f, ExperimentConfig& c) { c.description = f.String(4096); },
       [](const ExperimentConfig& c) { return Json(c.description); },
       nullptr},
      {{"domain", "string",
        "a --domain spec: maze:PATH, arm:PATH, chain[:PATH], khepera:PATH, mountain-car[:PATH], "
        "puddle-world[:PATH], inverted-pendulum[:PATH], acrobot[:PATH], pinball:PATH; maze: and "
        "arm: may end in @slip=E,teleport=T (transition noise), the state-space testbeds in "
        "@observation=X (observation noise)",
        "required", "", "", "the domain; a relative PATH is relative to the config file"},
       nullptr,  // read by FromText: needs the base folder
       [](const ExperimentConfig& c) { return Json(c.domain); },
       nullptr},
      {{"test_domain", "string", "a continuous domain with a test", "the domain", "continuous",
        "test_score", "where continuous policies are tested (the paper: another arena)"},
       nullptr,  // read by FromText: needs the base folder
       [](const ExperimentConfig& c) { return Json(c.test_domain); },
       [](const ExperimentConfig& c) { return c.continuous(); }},
      {{"discretize", "string", "som, som:ROWSxCOLUMNS or kmeans:K", "som", "continuous", "",
        "how continuous states become graph nodes (default: 5 sqrt(n) SOM units)"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.discretize = f.String(64);
         try {
           DiscretizationFromString(c.discretize);
         } catch (const InvalidArgument& e) {
           f.Fail(e.what());
         }
       },
       [](const ExperimentConfig& c) { return Json(c.discretize); },
       [](const ExperimentConfig& c) { return c.continuous(); }},
      {{"simulator", "object",
        fmt::format("sensor_noise {}, cone_deg {}, wheel_slip {}, action_ms {}; each optional",
                    KheperaOptions::kSensorNoiseRule.Text(), KheperaOptions::kConeRule.Text(),
                    KheperaOptions::kSlipRule.Text(), KheperaOptions::kActionMsRule.Text()),
        "the RECON values (0.1, 30, 0.1, 200)", "khepera", "",
        "the Khepera simulator's reconstructed parameters, for both arenas (docs/khepera.md, "
        "sensitivity study)"},
       [](const JsonField& f, ExperimentConfig& c) { c.simulator.ReadRecon(f); },
       [](const ExperimentConfig& c) {
         return Json{{"sensor_noise", c.simulator.sensor_noise},
                     {"cone_deg", c.simulator.cone_deg},
                     {"wheel_slip", c.simulator.wheel_slip},
                     {"action_ms", c.simulator.action_ms}};
       },
       [](const ExperimentConfig& c) { return c.continuous(); }},
      {{"goals", "list of strings", "distinct, " + Choices(kGoalConventionNames), "[\"absorbing\"]",
        "maze, arm", "goal", "goal conventions; each trial runs under each"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.goals = ReadDistinct<GoalConvention>(
             f, [](const JsonField& e) { return ReadEnum(e, &GoalConventionFromString); });
       },
       [](const ExperimentConfig& c) {
         Json list = Json::array();
         for (GoalConvention g : c.goals) list.push_back(ToString(g));
         return list;
       },
       [](const ExperimentConfig& c) { return !c.continuous(); }},
      {{"gamma", "number", kDiscountRule.Text(), "0.9", "", "", "discount factor"},
       [](const JsonField& f, ExperimentConfig& c) { c.gamma = f.Number(kDiscountRule); },
       [](const ExperimentConfig& c) { return Json(c.gamma); },
       nullptr},
      {{"walks", "integer", RandomWalkSampler::kWalksRule.Text(), "20", "", "",
        "random-walk series N per trial"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.sampling.num_walks = static_cast<int>(f.Number(RandomWalkSampler::kWalksRule));
       },
       [](const ExperimentConfig& c) { return Json(c.sampling.num_walks); },
       nullptr},
      {{"length", "integer",
        fmt::format("{}, and walks x length at most {}", RandomWalkSampler::kLengthRule.Text(),
                    kMaxSamplesPerTrial),
        "300", "", "", "transitions L per series"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.sampling.walk_length = static_cast<int>(f.Number(RandomWalkSampler::kLengthRule));
       },
       [](const ExperimentConfig& c) { return Json(c.sampling.walk_length); },
       nullptr},
      {{"trials", "integer", fmt::format("1 to {}", kMaxTrials), "100", "", "trial",
        "trials of a full run"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.trials = static_cast<int>(f.Integer(1, kMaxTrials));
       },
       [](const ExperimentConfig& c) { return Json(c.trials); },
       nullptr},
      {{"quick_trials", "integer", fmt::format("1 to {}", kMaxTrials), "5", "", "trial",
        "trials of a --quick run"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.quick_trials = static_cast<int>(f.Integer(1, kMaxTrials));
       },
       [](const ExperimentConfig& c) { return Json(c.quick_trials); },
       nullptr},
      {{"seed", "integer", "0 to 18446744073709551615", "1", "", "",
        "one seed for the whole run (every trial's streams derive from it)"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.seed = f.Unsigned(0, std::numeric_limits<std::uint64_t>::max());
       },
       [](const ExperimentConfig& c) { return Json(c.seed); },
       nullptr},
      {{"save_states", "boolean", "true or false", "false", "", "",
        "write trial 0's per-state V-hat and policy of every run to states/"},
       [](const JsonField& f, ExperimentConfig& c) { c.save_states = f.Boolean(); },
       [](const ExperimentConfig& c) { return Json(c.save_states); },
       nullptr},
      {{"policy_errors", "boolean", "true or false", "false", "maze, arm", "",
        "count over all trials, per run and state, how often the policy is not optimal there "
        "(policy_errors.csv, a frequency map; each trial's list in trials/errors_NNNN.csv)"},
       [](const JsonField& f, ExperimentConfig& c) { c.policy_errors = f.Boolean(); },
       [](const ExperimentConfig& c) { return Json(c.policy_errors); },
       [](const ExperimentConfig& c) { return !c.continuous(); }},
      {{"trajectory_steps", "integer", "0 to 1000000", "0", "continuous", "",
        "trial 0 writes each run's roll-out of this many steps from the test start to "
        "trajectories/ (map building, Figure 19)"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.trajectory_steps = static_cast<int>(f.Integer(0, 1000000));
       },
       [](const ExperimentConfig& c) { return Json(c.trajectory_steps); },
       [](const ExperimentConfig& c) { return c.continuous(); }},
      {{"reference_resolution", "list of integers", "one per state component, each 2 to 65535",
        "none", "mountain-car, puddle-world, inverted-pendulum, acrobot, pinball", "mse",
        "a grid reference V* of this resolution (ggk reference), computed once with gamma; "
        "each run's MSE of V-hat against it on 1000 fixed evaluation states fills mse"},
       [](const JsonField& f, ExperimentConfig& c) {
         c.reference_resolution.clear();
         for (const JsonField& n : f.List(1))
           c.reference_resolution.push_back(static_cast<int>(n.Integer(2, 65535)));
       },
       [](const ExperimentConfig& c) {
         Json list = Json::array();
         for (int n : c.reference_resolution) list.push_back(n);
         return list;
       },
       [](const ExperimentConfig& c) { return c.continuous() && !c.reference_resolution.empty(); }},
      {{"budgets", "list of integers", "distinct, each from 1 to walks", "none (all the walks)", "",
        "walks",
        "learning curves: every run repeated on the first b walks of the trial's samples for each "
        "budget b (nested samples; scripts/plot curves draws them)"},
       [](const JsonField& f, ExperimentConfig& c) {
         const int walks = c.sampling.num_walks;
         c.budgets = ReadDistinct<int>(
             f, [walks](const JsonField& e) { return static_cast<int>(e.Integer(1, walks)); });
       },
       [](const ExperimentConfig& c) { return Json(c.budgets); },
       [](const ExperimentConfig& c) { return !c.budgets.empty(); }},
      {{"methods", "list of objects", "at least one; distinct names", "required", "", "",
        "the methods and their sweeps (keys below)"},
       nullptr,  // read by FromText: nested schema
       nullptr,
       nullptr},
  };
  return keys;
}

template <typename Target>
const Key<Target>* FindKey(const std::vector<Key<Target>>& keys, std::string_view name) {
  for (const Key<Target>& k : keys) {
    if (k.doc.key == name) return &k;
  }
  return nullptr;
}

template <typename Target>
std::string KeyNames(const std::vector<Key<Target>>& keys) {
  std::vector<std::string_view> names;
  for (const Key<Target>& k : keys) names.push_back(k.doc.key);
  return fmt::format("{}", fmt::join(names, ", "));
}

// Reads the members of `object` into `target` in the schema's order (so a key's reader can rely
// on the keys above it, for example extension on basis), refusing unknown keys, then refuses keys
// that were given but do not apply to the result.
template <typename Target>
void ReadObject(const JsonField& object, const std::vector<Key<Target>>& keys, Target& target,
                const std::function<void(const JsonField&, const Key<Target>&)>& special) {
  object.RequireObject();
  for (const JsonValue::Member& m : object.value().members()) {
    if (FindKey(keys, m.key) == nullptr) {
      object.Member(m).Fail(fmt::format("is not a known key (known: {})", KeyNames(keys)));
    }
  }
  for (const Key<Target>& k : keys) {
    for (const JsonValue::Member& m : object.value().members()) {
      if (m.key != k.doc.key) continue;
      if (k.read) {
        k.read(object.Member(m), target);
      } else {
        special(object.Member(m), k);
      }
    }
  }
  for (const JsonValue::Member& m : object.value().members()) {
    const Key<Target>& k = *FindKey(keys, m.key);
    if (k.applies && !k.applies(target)) {
      object.Member(m).Fail(fmt::format("applies only to {}; remove it here", k.doc.applies_to));
    }
  }
}

// Continuous domains (khepera): kernels on SOM units, copied over actions, centers drawn
// uniformly over units; everything that needs a finite model is refused by name.
void CheckContinuousMethod(const JsonField& f, MethodSweep& m) {
  if (!IsKernel(m) && !IsPeer(m)) {
    (f.value().Find("basis") != nullptr ? f.Required("basis") : f)
        .Fail(
            "continuous domains take ggk (Eq. 21) or ogk kernels on units, or a peer basis "
            "(fourier, poly, tiles, rbf-grid)");
  }
  if (f.value().Find("extension") == nullptr) {
    m.method.extension = ActionExtension::kCopy;
  } else if (m.method.extension != ActionExtension::kCopy) {
    f.Required("extension").Fail("must be copy on continuous domains (Eq. 14; shift needs P-hat)");
  }
  if (f.value().Find("centers") == nullptr) {
    m.method.basis.centers.strategy = CenterStrategy::kUniform;
  } else if (m.method.basis.centers.strategy != CenterStrategy::kUniform) {
    f.Required("centers").Fail("must be uniform on continuous domains (kernels on random units)");
  }
  if (f.value().Find("tune") != nullptr)
    f.Required("tune").Fail("does not apply to continuous domains; remove it here");
}

MethodSweep ReadMethod(const JsonField& f, std::uint64_t seed, bool continuous) {
  MethodSweep m;
  m.continuous = continuous;
  f.RequireObject();
  f.Required("name");
  ReadObject<MethodSweep>(f, MethodKeys(), m, nullptr);
  if (continuous) CheckContinuousMethod(f, m);
  if (f.value().Find("support") != nullptr && continuous && m.method.basis.support != kFullSupport)
    f.Required("support").Fail("must be \"full\" on continuous domains");
  if (f.value().Find("support") != nullptr && m.method.tune &&
      m.method.basis.support != kFullSupport && !TunesCompactSupport(m.method.tuning)) {
    f.Required("support").Fail(
        "a compact support is tuned only by \"tune\": \"policy-value\" without "
        "tune_per_kernel (the other objectives differentiate full kernels)");
  }
  // A default that depends on another key.
  if (f.value().Find("extension") == nullptr && !continuous)
    m.method.extension = DefaultExtension(m.method.basis.type);
  if (!IsKernel(m)) m.sigmas = {0.0};
  // p is the number of states (tabular) or follows from the peer basis' parameters.
  if (m.method.basis.type == BasisType::kTabular || IsPeer(m)) m.kernels = {0};
  if (IsExplicit(m)) {
    f.Required("center_states");
    const int count = static_cast<int>(m.method.basis.centers.centers.size());
    if (f.value().Find("kernels") == nullptr) {
      m.kernels = {count};
    } else if (m.kernels != std::vector<int>{count}) {
      f.Required("kernels").Fail(fmt::format("must be [{}], the number of center_states", count));
    }
  }
  m.method.tuning.seed = seed;
  try {
    m.method.lspi.Validate();
    if (m.method.tune) m.method.tuning.Validate();
  } catch (const InvalidArgument& e) {
    f.Fail(e.what());
  }
  return m;
}

std::string MarkdownTable(const std::vector<ConfigKey>& keys) {
  std::string out = "| key | type | rule | default | applies to | column | meaning |\n";
  out += "|---|---|---|---|---|---|---|\n";
  for (const ConfigKey& k : keys) {
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", k.key, k.type, k.rule,
                       k.default_value, k.applies_to.empty() ? "all" : k.applies_to,
                       k.column.empty() ? "" : fmt::format("`{}`", k.column), k.meaning);
  }
  return out;
}

ExperimentConfig FromJson(const JsonValue& root_value, const std::string& source,
                          const std::string& base_folder) {
  const JsonField root(root_value, source, "");
  if (root_value.kind() != JsonValue::Kind::kObject)
    throw ParseError(source, root_value.line(), root_value.column(),
                     "the config must be a JSON object {...}");
  for (std::string_view key : {"name", "domain", "methods"}) {
    if (root_value.Find(key) == nullptr)
      throw ParseError(source, 0, 0, fmt::format("field '{}': is required", key));
  }
  ExperimentConfig c;
  ReadObject<ExperimentConfig>(
      root, TopKeys(), c, [&](const JsonField& f, const Key<ExperimentConfig>& k) {
        if (k.doc.key == "domain" || k.doc.key == "test_domain") {
          try {
            (k.doc.key == "domain" ? c.domain : c.test_domain) =
                ResolveDomainSpec(f.String(), base_folder);
          } catch (const InvalidArgument& e) {
            f.Fail(e.what());
          }
          if (k.doc.key == "test_domain" && !IsContinuousDomainSpec(c.test_domain))
            f.Fail(
                "must be a continuous domain (khepera:PATH, mountain-car, puddle-world, "
                "inverted-pendulum, acrobot, pinball:PATH)");
        } else if (k.doc.key == "methods") {
          std::set<std::string> names;
          for (const JsonField& m : f.List(1)) {
            c.methods.push_back(ReadMethod(m, c.seed, c.continuous()));
            if (!names.insert(c.methods.back().method.name).second) {
              m.Required("name").Fail(
                  fmt::format("'{}' is the name of an earlier method (names must differ: "
                              "they key the summary rows)",
                              c.methods.back().method.name));
            }
          }
        }
      });
  // A continuous config without test_domain tests in its own domain.
  if (c.continuous() && c.test_domain.empty()) c.test_domain = c.domain;
  const std::int64_t samples =
      static_cast<std::int64_t>(c.sampling.num_walks) * c.sampling.walk_length;
  if (samples > kMaxSamplesPerTrial) {
    const JsonValue* length = root_value.Find("length");
    JsonField(length != nullptr ? *length : root_value, source, "length")
        .Fail(fmt::format("walks x length = {} samples per trial is more than the {} allowed",
                          samples, kMaxSamplesPerTrial));
  }
  if (c.RunsPerTrial() > kMaxRunsPerTrial) {
    throw ParseError(source, 0, 0,
                     fmt::format("field 'methods': {} runs per trial is more than the {} allowed",
                                 c.RunsPerTrial(), kMaxRunsPerTrial));
  }
  return c;
}

}  // namespace

bool ExperimentConfig::continuous() const { return IsContinuousDomainSpec(domain); }

std::int64_t ExperimentConfig::RunsPerTrial() const {
  std::int64_t runs = 0;
  for (const MethodSweep& m : methods)
    runs +=
        static_cast<std::int64_t>(m.sigmas.size()) * static_cast<std::int64_t>(m.kernels.size());
  return runs * (continuous() ? 1 : static_cast<std::int64_t>(goals.size())) *
         static_cast<std::int64_t>(WalkBudgets().size());
}

std::vector<int> ExperimentConfig::WalkBudgets() const {
  return budgets.empty() ? std::vector<int>{sampling.num_walks} : budgets;
}

ExperimentConfig ExperimentConfig::FromText(std::string_view text, const std::string& source,
                                            const std::string& base_folder) {
  return FromJson(JsonValue::Parse(text, source), source, base_folder);
}

ExperimentConfig ExperimentConfig::FromFile(const std::string& path) {
  return FromJson(JsonValue::ParseFile(path), path,
                  std::filesystem::path(path).parent_path().string());
}

std::string ExperimentConfig::CanonicalJson(bool with_trial_counts) const {
  Json root = Json::object();
  for (const Key<ExperimentConfig>& k : TopKeys()) {
    if (!with_trial_counts && (k.doc.key == "trials" || k.doc.key == "quick_trials")) continue;
    if (k.applies && !k.applies(*this)) continue;
    if (k.doc.key == "methods") {
      Json list = Json::array();
      for (const MethodSweep& m : methods) {
        Json object = Json::object();
        for (const Key<MethodSweep>& mk : MethodKeys()) {
          if (mk.applies && !mk.applies(m)) continue;
          object[std::string(mk.doc.key)] = mk.write(m);
        }
        list.push_back(std::move(object));
      }
      root["methods"] = std::move(list);
    } else {
      root[std::string(k.doc.key)] = k.write(*this);
    }
  }
  return root.dump(2) + "\n";
}

std::vector<ConfigKey> ExperimentConfigKeys() {
  std::vector<ConfigKey> out;
  for (const auto& k : TopKeys()) out.push_back(k.doc);
  return out;
}

std::vector<ConfigKey> MethodConfigKeys() {
  std::vector<ConfigKey> out;
  for (const auto& k : MethodKeys()) out.push_back(k.doc);
  return out;
}

std::string ConfigKeysMarkdown() {
  return "Config keys:\n\n" + MarkdownTable(ExperimentConfigKeys()) +
         "\nKeys of each `methods[]` object:\n\n" + MarkdownTable(MethodConfigKeys());
}

}  // namespace ggk
