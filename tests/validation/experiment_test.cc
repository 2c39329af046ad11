#include "ggk/validation/experiment.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <latch>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/method_comparison.h"
#include "ggk/validation/policy_error_record.h"
#include "ggk/validation/trial_queue.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"
#include "testing/trial_files.h"

namespace ggk {
namespace {

using testing::ReadAll;

using ::testing::HasSubstr;

using testing::WithoutTimings;

class Experiment : public ::testing::Test {
 protected:
  std::string WriteConfig(const std::string& methods, const std::string& extra = "") {
    return folder_.Write(
        "config.json", "{\"name\": \"tiny\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                           "\", \"walks\": 4, \"length\": 100, \"trials\": 4, \"quick_trials\": 2, "
                           "\"seed\": 3" +
                           extra + ", \"methods\": [" + methods + "]}");
  }
  ExperimentOptions Options(const std::string& out, int jobs) {
    ExperimentOptions options;
    options.out_folder = folder_.File(out);
    options.jobs = jobs;
    return options;
  }
  testing::TemporaryFolder folder_;
  const std::string methods_ =
      "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": [2, 5], \"kernels\": [4, 8]},"
      "{\"name\": \"GLE\", \"basis\": \"gle\", \"kernels\": [6]}";
};

TEST_F(Experiment, ResultsDoNotDependOnTheNumberOfJobs) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(methods_));
  const auto one = RunExperiment(config, Options("one", 1));
  const auto three = RunExperiment(config, Options("three", 3));
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("one/trials.csv"))),
            WithoutTimings(ReadAll(folder_.File("three/trials.csv"))));
  ASSERT_EQ(one.size(), 5u);  // GGK 2 sigmas x 2 kernels + GLE
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].trials, 4);
    EXPECT_EQ(one[i].fraction_optimal.mean, three[i].fraction_optimal.mean);
    EXPECT_EQ(one[i].mse.mean, three[i].mse.mean);
  }
  // 1 header + 4 trials x 5 runs.
  const std::string trials = ReadAll(folder_.File("one/trials.csv"));
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 21);
}

// Learning curves: each budget's rows are the rows of a run with that many walks and no budgets
// (the samples are the first walks of the trial's stream), so a curve is nested by construction.
TEST_F(Experiment, BudgetsRepeatEveryRunOnTheFirstWalks) {
  const std::string peers = methods_ + ",{\"name\": \"Poly\", \"basis\": \"poly:degree=3\"}";
  const ExperimentConfig curves =
      ExperimentConfig::FromFile(WriteConfig(peers, ", \"budgets\": [2, 4]"));
  EXPECT_EQ(curves.RunsPerTrial(), 12);
  const std::vector<SummaryRow> summary = RunExperiment(curves, Options("curves", 2));
  ASSERT_EQ(summary.size(), 12u);
  const std::vector<TrialRecord> rows = ReadTrialFile(folder_.File("curves/trials.csv"));
  ASSERT_EQ(rows.size(), 48u);
  for (int walks : {2, 4}) {
    const std::string text = ReadAll(WriteConfig(peers));
    std::string with = text;
    with.replace(with.find("\"walks\": 4"), 10, fmt::format("\"walks\": {}", walks));
    RunExperiment(ExperimentConfig::FromText(with, "config.json", folder_.File("")),
                  Options(fmt::format("walks{}", walks), 1));
    const std::vector<TrialRecord> alone =
        ReadTrialFile(folder_.File(fmt::format("walks{}/trials.csv", walks)));
    std::vector<TrialRecord> at_budget;
    for (const TrialRecord& r : rows) {
      if (r.walks == walks) at_budget.push_back(r);
    }
    ASSERT_EQ(at_budget.size(), alone.size());
    for (std::size_t i = 0; i < alone.size(); ++i) {
      EXPECT_EQ(alone[i].walks, walks);
      EXPECT_EQ(at_budget[i].method, alone[i].method);
      EXPECT_EQ(at_budget[i].kernels, alone[i].kernels);
      EXPECT_EQ(at_budget[i].mse, alone[i].mse) << alone[i].method << " at " << walks;
      EXPECT_EQ(at_budget[i].fraction_optimal, alone[i].fraction_optimal);
    }
  }
  // The peer basis' p is its number of functions: C(3 + 2, 2) monomials of the maze's (x, y).
  for (const TrialRecord& r : rows) {
    if (r.method == "Poly") {
      EXPECT_EQ(r.kernels, 10);
    }
  }
  // ggk compare needs the budget once the table has several.
  try {
    CompareMethods(rows, MethodSelector::Parse("GGK:2@4"), MethodSelector::Parse("GLE"),
                   "fraction_optimal");
    ADD_FAILURE() << "two budgets were mixed";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--walks"));
  }
  // A budget above walks is a field error.
  EXPECT_THROW(ExperimentConfig::FromFile(WriteConfig(methods_, ", \"budgets\": [2, 5]")),
               ParseError);
}

// A queue shared by `processes` RunExperiment calls on threads, standing in for processes that
// share a folder (the command line's MPI queue): one sets the folder up while the others wait,
// trials go out in a scrambled order, and process 0 merges after everyone is done.
class SharedQueue {
 public:
  SharedQueue(int processes, std::vector<int> order)
      : order_(std::move(order)), ready_(processes), finished_(processes) {}

  class View final : public TrialQueue {
   public:
    View(SharedQueue& shared, int process) : shared_(shared), process_(process) {}
    void Setup(const std::function<void()>& setup) override {
      if (process_ == 0) setup();
      shared_.ready_.arrive_and_wait();
    }
    void Start(int trials) override { EXPECT_EQ(trials, static_cast<int>(shared_.order_.size())); }
    std::optional<int> Next() override {
      const int i = shared_.next_.fetch_add(1);
      if (i >= static_cast<int>(shared_.order_.size())) return std::nullopt;
      return shared_.order_[static_cast<std::size_t>(i)];
    }
    void Finished(int t, bool) override {
      std::lock_guard<std::mutex> lock(shared_.mutex_);
      ++shared_.finished_trials_[t];
    }
    void Fail(const std::string& message, int) override { ADD_FAILURE() << message; }
    bool Finish() override {
      shared_.finished_.arrive_and_wait();
      return process_ == 0;
    }

   private:
    SharedQueue& shared_;
    int process_;
  };

  std::mutex mutex_;
  std::map<int, int> finished_trials_;

 private:
  std::vector<int> order_;
  std::atomic<int> next_{0};
  std::latch ready_;
  std::latch finished_;
};

TEST_F(Experiment, ProcessesSharingAQueueWriteTheTablesOfOne) {
  const ExperimentConfig config =
      ExperimentConfig::FromFile(WriteConfig(methods_, ", \"policy_errors\": true"));
  RunExperiment(config, Options("alone", 1));
  SharedQueue shared(3, {2, 0, 3, 1});
  std::vector<std::vector<SummaryRow>> summaries(3);
  std::vector<std::unique_ptr<SharedQueue::View>> views;
  for (int p = 0; p < 3; ++p) views.push_back(std::make_unique<SharedQueue::View>(shared, p));
  {
    std::vector<std::thread> processes;
    for (int p = 0; p < 3; ++p) {
      processes.emplace_back([&, p] {
        ExperimentOptions options = Options("shared", p == 1 ? 2 : 1);
        options.queue = views[static_cast<std::size_t>(p)].get();
        summaries[static_cast<std::size_t>(p)] = RunExperiment(config, options);
      });
    }
    for (std::thread& t : processes) t.join();
  }
  EXPECT_EQ(shared.finished_trials_, (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}, {3, 1}}));
  EXPECT_FALSE(summaries[0].empty());  // process 0 merged
  EXPECT_TRUE(summaries[1].empty());
  EXPECT_TRUE(summaries[2].empty());
  const std::string trials = ReadAll(folder_.File("alone/trials.csv"));
  ASSERT_FALSE(trials.empty());
  EXPECT_EQ(WithoutTimings(trials), WithoutTimings(ReadAll(folder_.File("shared/trials.csv"))));
  EXPECT_EQ(ReadAll(folder_.File("alone/policy_errors.csv")),
            ReadAll(folder_.File("shared/policy_errors.csv")));
  const auto alone = Summarize(ReadTrialFile(folder_.File("alone/trials.csv")));
  ASSERT_EQ(alone.size(), summaries[0].size());
  for (std::size_t i = 0; i < alone.size(); ++i) {
    EXPECT_EQ(alone[i].fraction_optimal.mean, summaries[0][i].fraction_optimal.mean);
    EXPECT_EQ(alone[i].mse.mean, summaries[0][i].mse.mean);
  }
}

// The merging process refuses to write tables from a trial file another process should have
// written but that is not there (a folder that is not shared).
TEST_F(Experiment, TheMergingProcessNamesATrialFileItCannotSee) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(methods_));
  class Skipping final : public TrialQueue {
   public:
    void Setup(const std::function<void()>& setup) override { setup(); }
    void Start(int) override {}
    std::optional<int> Next() override {
      if (next_ > 0) return std::nullopt;  // trials 1-3 "ran elsewhere"
      return next_++;
    }
    void Finished(int, bool) override {}
    void Fail(const std::string&, int) override {}
    bool Finish() override { return true; }

   private:
    int next_ = 0;
  } queue;
  ExperimentOptions options = Options("unshared", 1);
  options.queue = &queue;
  try {
    RunExperiment(config, options);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("trial_0001.csv"));
    EXPECT_THAT(e.what(), HasSubstr("ran in another process"));
  }
  EXPECT_FALSE(std::filesystem::exists(folder_.File("unshared/summary.csv")));
}

TEST_F(Experiment, ResumesFromTheTrialsAlreadyFinished) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(methods_));
  ExperimentOptions quick = Options("run", 1);
  quick.quick = true;
  RunExperiment(config, quick);  // trials 0 and 1
  EXPECT_TRUE(std::filesystem::exists(folder_.File("run/trials/trial_0001.csv")));
  EXPECT_FALSE(std::filesystem::exists(folder_.File("run/trials/trial_0002.csv")));
  const std::string kept = ReadAll(folder_.File("run/trials/trial_0000.csv"));
  RunExperiment(config, Options("run", 2));  // resumes: runs 2 and 3 only
  EXPECT_EQ(ReadAll(folder_.File("run/trials/trial_0000.csv")), kept);
  RunExperiment(config, Options("fresh", 1));
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("run/trials.csv"))),
            WithoutTimings(ReadAll(folder_.File("fresh/trials.csv"))));
  // A different config in the same folder is refused.
  const ExperimentConfig other =
      ExperimentConfig::FromFile(WriteConfig(methods_, ", \"gamma\": 0.8"));
  EXPECT_THAT(
      [&] { RunExperiment(other, Options("run", 1)); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("holds results of a different config")));
}

TEST_F(Experiment, TunedRunsRecordRankFallbackAndTimes) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(
      "{\"name\": \"T\", \"basis\": \"ggk\", \"sigma\": 3, \"kernels\": 6, \"tune\": \"cv-td\", "
      "\"tune_rounds\": 1, \"tune_starts\": [2]},"
      "{\"name\": \"U\", \"basis\": \"ggk\", \"sigma\": 3, \"kernels\": 6}"));
  ExperimentOptions options = Options("tuned", 1);
  options.quick = true;
  RunExperiment(config, options);
  const std::vector<TrialRecord> rows = ReadTrialFile(folder_.File("tuned/trials.csv"));
  ASSERT_EQ(rows.size(), 4u);  // 2 trials x 2 methods
  for (const TrialRecord& r : rows) {
    EXPECT_GT(r.rank, 0) << r.method;
    EXPECT_LE(r.rank, r.features) << r.method;
    EXPECT_EQ(r.features, 6 * 4) << r.method;
    EXPECT_GT(r.graph_ms, 0.0) << r.method;
    EXPECT_GT(r.basis_ms, 0.0) << r.method;
    EXPECT_GT(r.lspi_ms, 0.0) << r.method;
    EXPECT_GE(r.total_ms, r.graph_ms + r.basis_ms) << r.method;
    if (r.method == "T") {
      EXPECT_GT(r.tuned_sigma, 0.0);
      EXPECT_GT(r.tune_ms, 0.0);
    } else {
      EXPECT_EQ(r.tuned_sigma, 0.0);
      EXPECT_EQ(r.tune_ms, 0.0);
    }
  }
}

TEST_F(Experiment, TuningCsvJudgesTunedWidthsAgainstTheBestGridWidth) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(
      "{\"name\": \"T\", \"basis\": \"ggk\", \"sigma\": 3, \"kernels\": [4, 6], \"tune\": "
      "\"cv-td\", \"tune_rounds\": 1, \"tune_starts\": [2]},"
      "{\"name\": \"G\", \"basis\": \"ggk\", \"sigma\": [1, 3, 9], \"kernels\": [4, 6]}"));
  const std::vector<SummaryRow> summary = RunExperiment(config, Options("tuning", 2));
  const std::vector<TrialRecord> records = ReadTrialFile(folder_.File("tuning/trials.csv"));
  // The oracle: the best grid width and the paired difference, from the tables directly.
  std::istringstream csv(ReadAll(folder_.File("tuning/tuning.csv")));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.substr(0, 29), "goal,method,grid_method,kerne");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 16u) << line;
    const int p = std::stoi(f[3]);
    const SummaryRow* best = nullptr;
    const SummaryRow* tuned = nullptr;
    for (const SummaryRow& r : summary) {
      if (r.kernels != p) continue;
      if (r.method == "G" &&
          (best == nullptr || r.fraction_optimal.mean > best->fraction_optimal.mean))
        best = &r;
      if (r.method == "T") tuned = &r;
    }
    ASSERT_NE(best, nullptr);
    ASSERT_NE(tuned, nullptr);
    EXPECT_EQ(f[1], "T");
    EXPECT_EQ(f[2], "G");
    EXPECT_EQ(std::stod(f[4]), best->sigma);
    EXPECT_NEAR(std::stod(f[5]), best->fraction_optimal.mean, 1e-12);
    EXPECT_NEAR(std::stod(f[8]), tuned->fraction_optimal.mean, 1e-12);
    if (best->fraction_optimal.mean > 0) {
      EXPECT_NEAR(std::stod(f[10]), tuned->fraction_optimal.mean / best->fraction_optimal.mean,
                  1e-12);
    }
    double difference = 0.0;
    int n = 0;
    for (const TrialRecord& t : records) {
      if (t.method != "T" || t.kernels != p) continue;
      for (const TrialRecord& g : records) {
        if (g.method == "G" && g.kernels == p && g.sigma == best->sigma && g.trial == t.trial) {
          difference += t.fraction_optimal - g.fraction_optimal;
          ++n;
        }
      }
    }
    EXPECT_EQ(n, 4);
    EXPECT_NEAR(std::stod(f[11]), difference / n, 1e-12);
    EXPECT_LE(std::stod(f[12]), std::stod(f[11]));
    EXPECT_GE(std::stod(f[13]), std::stod(f[11]));
    EXPECT_EQ(f[14], "4");
    EXPECT_GT(std::stod(f[15]), 0.0);
    ++rows;
  }
  EXPECT_EQ(rows, 2);
  // One trial: no interval, empty fields, and the run still finishes.
  const std::string one = folder_.Write(
      "one.json", "{\"name\": \"one\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                      "\", \"walks\": 4, \"length\": 100, \"trials\": 1, \"methods\": ["
                      "{\"name\": \"T\", \"basis\": \"ggk\", \"sigma\": 3, \"kernels\": 4, "
                      "\"tune\": \"cv-td\", \"tune_rounds\": 1, \"tune_starts\": [2]},"
                      "{\"name\": \"G\", \"basis\": \"ggk\", \"sigma\": [1, 3], \"kernels\": 4}]}");
  RunExperiment(ExperimentConfig::FromFile(one), Options("one", 1));
  const std::string single = ReadAll(folder_.File("one/tuning.csv"));
  EXPECT_THAT(single, HasSubstr(",,,1,"));  // difference, low, high empty; 1 trial
}

TEST_F(Experiment, SavedConfigLoadsBackAndResumes) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(
      methods_ +
      ",{\"name\": \"T\", \"basis\": \"ogk\", \"tune\": \"cv-td\", \"tune_rounds\": 1}"));
  ExperimentOptions options = Options("saved", 1);
  options.quick = true;
  RunExperiment(config, options);
  const ExperimentConfig saved = ExperimentConfig::FromFile(folder_.File("saved/config.json"));
  EXPECT_EQ(saved.CanonicalJson(), config.CanonicalJson());
  // The saved config, run in its own folder, resumes there (nothing is rerun).
  const std::string kept = ReadAll(folder_.File("saved/trials/trial_0001.csv"));
  RunExperiment(saved, options);
  EXPECT_EQ(ReadAll(folder_.File("saved/trials/trial_0001.csv")), kept);
}

TEST_F(Experiment, IncompleteTrialFilesAreRunAgain) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(methods_));
  ExperimentOptions options = Options("run", 1);
  options.quick = true;
  std::vector<ExperimentEvent> events;
  options.progress = [&](const ExperimentEvent& e) { events.push_back(e); };
  const auto first = RunExperiment(config, options);
  const std::string trial0 = folder_.File("run/trials/trial_0000.csv");
  const std::string trial1 = folder_.File("run/trials/trial_0001.csv");
  const std::string expected = WithoutTimings(ReadAll(folder_.File("run/trials.csv")));
  const std::string full = ReadAll(trial1);
  // Empty, and cut after the first row: both must be detected and rerun, not counted.
  std::ofstream(trial0, std::ios::trunc).close();
  std::ofstream(trial1, std::ios::trunc) << full.substr(0, full.find('\n', full.find('\n') + 1));
  // A temporary file of a killed writer (a PID that cannot run) is removed.
  const std::string stale = trial0 + ".tmp-999999999-0";
  std::ofstream(stale) << "half";
  events.clear();
  const auto second = RunExperiment(config, options);
  EXPECT_FALSE(std::filesystem::exists(stale));
  int incomplete = 0;
  int removed = 0;
  for (const ExperimentEvent& e : events) {
    incomplete += e.kind == ExperimentEvent::Kind::kTrialIncomplete;
    if (e.kind == ExperimentEvent::Kind::kStaleFilesRemoved) removed += e.count;
  }
  EXPECT_EQ(incomplete, 2);
  EXPECT_EQ(removed, 1);
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("run/trials.csv"))), expected);
  ASSERT_EQ(second.size(), first.size());
  for (const SummaryRow& row : second) EXPECT_EQ(row.trials, 2);
}

// Issue 31, item 9: a trial file edited to hold fraction_optimal = 1.5 was merged on resume.
TEST_F(Experiment, TrialRowsOutsideTheirRangesAreRunAgain) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(methods_));
  ExperimentOptions options = Options("run", 1);
  options.quick = true;
  RunExperiment(config, options);
  const std::string expected = WithoutTimings(ReadAll(folder_.File("run/trials.csv")));
  const std::string trial1 = folder_.File("run/trials/trial_0001.csv");
  std::string text = ReadAll(trial1);
  // Replace the first row's fraction_optimal field by 1.5.
  const std::string header = text.substr(0, text.find('\n'));
  int column = 0;
  for (std::size_t at = 0; at < header.find("fraction_optimal"); ++at) column += header[at] == ',';
  std::size_t start = header.size() + 1;
  for (int c = 0; c < column; ++c) start = text.find(',', start) + 1;
  text.replace(start, text.find(',', start) - start, "1.5");
  std::ofstream(trial1, std::ios::trunc) << text;
  std::vector<std::string> reasons;
  options.progress = [&](const ExperimentEvent& e) {
    if (e.kind == ExperimentEvent::Kind::kTrialIncomplete) reasons.push_back(e.message);
  };
  RunExperiment(config, options);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_THAT(reasons[0], HasSubstr("column 'fraction_optimal' = 1.5 is outside [0, 1]"));
  EXPECT_EQ(WithoutTimings(ReadAll(folder_.File("run/trials.csv"))), expected);
}

TEST_F(Experiment, PolicyErrorsCountEveryTrialsNonOptimalStates) {
  const ExperimentConfig config = ExperimentConfig::FromFile(WriteConfig(
      methods_, ", \"goals\": [\"absorbing\", \"continuing\"], \"policy_errors\": true"));
  RunExperiment(config, Options("run", 2));
  // The oracle: every trial's runs again, each state's roll-out and action judged here.
  std::map<std::string, std::vector<int>> not_optimal;  // "goal method sigma p" -> per state
  std::map<std::string, std::vector<int>> not_local;
  int num_states = 0;
  for (GoalConvention g : config.goals) {
    const auto domain = LoadDomain(config.domain, g);
    num_states = domain->num_states();
    const ExactSolution exact = SolveExactly(domain->TrueMdp(config.gamma), ExactSolverOptions());
    const auto distance = domain->DistanceToGoal();
    for (int t = 0; t < config.trials; ++t) {
      Rng rng =
          Rng::ForStream(config.seed, static_cast<std::uint64_t>(t), StreamPurpose::kSampling);
      const SampleSet samples = RandomWalkSampler(config.sampling).Sample(*domain, rng);
      for (const MethodSweep& sweep : config.methods) {
        for (double sigma : sweep.sigmas) {
          for (int kernels : sweep.kernels) {
            MethodSpec method = sweep.method;
            method.basis.sigma = sigma > 0 ? sigma : 5.0;
            method.basis.num_features = std::max(kernels, 1);
            const TrialResult r = RunTrial(method, *domain, samples, exact, config.gamma,
                                           config.seed, static_cast<std::uint64_t>(t));
            const std::string key =
                fmt::format("{} {} {} {}", ToString(g), sweep.method.name, sigma, kernels);
            not_optimal[key].resize(static_cast<std::size_t>(num_states));
            not_local[key].resize(static_cast<std::size_t>(num_states));
            for (StateId s = 0; s < num_states; ++s) {
              if (domain->IsGoal(s)) continue;
              const std::vector<StateId> path =
                  FollowPolicy(*domain, r.lspi.policy, s, std::max(distance[s], 0));
              const bool optimal = distance[s] >= 1 &&
                                   static_cast<int>(path.size()) - 1 == distance[s] &&
                                   domain->IsGoal(path.back());
              not_optimal[key][static_cast<std::size_t>(s)] += optimal ? 0 : 1;
              not_local[key][static_cast<std::size_t>(s)] +=
                  IsActionOptimal(exact, s, r.lspi.policy[s]) ? 0 : 1;
            }
          }
        }
      }
    }
  }
  const auto read_map = [&] {
    std::map<std::string, std::pair<std::vector<int>, std::vector<int>>> out;
    std::istringstream in(ReadAll(folder_.File("run/policy_errors.csv")));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "goal,method,sigma,kernels,state,x,y,trials,not_optimal,not_locally_optimal");
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream fields(line);
      for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
      EXPECT_EQ(f.size(), 10u) << line;
      if (f.size() != 10u) continue;
      EXPECT_EQ(f[7], "4") << line;  // trials
      auto& [a, b] = out[f[0] + " " + f[1] + " " + f[2] + " " + f[3]];
      a.resize(static_cast<std::size_t>(num_states), -1);
      b.resize(static_cast<std::size_t>(num_states), -1);
      a[static_cast<std::size_t>(std::stoi(f[4]))] = std::stoi(f[8]);
      b[static_cast<std::size_t>(std::stoi(f[4]))] = std::stoi(f[9]);
    }
    return out;
  };
  const auto map = read_map();
  ASSERT_EQ(map.size(), not_optimal.size());
  int nonzero = 0;
  for (const auto& [key, counts] : not_optimal) {
    ASSERT_EQ(map.count(key), 1u) << key;
    const auto& [optimal_counts, local_counts] = map.at(key);
    for (std::size_t s = 0; s < counts.size(); ++s) {
      // Goal states have no row (-1 here).
      if (optimal_counts[s] < 0) continue;
      EXPECT_EQ(optimal_counts[s], counts[s]) << key << " state " << s;
      EXPECT_EQ(local_counts[s], not_local.at(key)[s]) << key << " state " << s;
      nonzero += counts[s] > 0;
    }
  }
  EXPECT_GT(nonzero, 0);  // these tiny sample sets leave errors to count
  // A trial's errors file round-trips.
  const std::string errors1 = folder_.File("run/trials/errors_0001.csv");
  const std::string text = ReadAll(errors1);
  std::string again = PolicyErrorHeader() + "\n";
  for (const PolicyErrorRecord& r : ReadPolicyErrorFile(errors1, num_states))
    again += FormatPolicyErrorRecord(r);
  EXPECT_EQ(again, text);
  // A missing or malformed errors file makes its trial run again; the map comes out the same.
  const std::string before = ReadAll(folder_.File("run/policy_errors.csv"));
  std::filesystem::remove(folder_.File("run/trials/errors_0002.csv"));
  std::ofstream(errors1, std::ios::trunc)
      << PolicyErrorHeader() << "\n1,absorbing,GGK,2,4,999999,\n";
  ExperimentOptions again_options = Options("run", 1);
  int incomplete = 0;
  again_options.progress = [&](const ExperimentEvent& e) {
    incomplete += e.kind == ExperimentEvent::Kind::kTrialIncomplete;
  };
  RunExperiment(config, again_options);
  EXPECT_EQ(incomplete, 2);
  EXPECT_EQ(ReadAll(folder_.File("run/policy_errors.csv")), before);
  EXPECT_EQ(ReadAll(errors1), text);
}

TEST_F(Experiment, NothingIsWrittenForAConfigTheDomainRefuses) {
  // Center 500 does not exist in the sutton maze: refused before config.json is written, so the
  // corrected config then runs in the same folder.
  const std::string bad =
      WriteConfig("{\"name\": \"E\", \"centers\": \"explicit\", \"center_states\": [3, 500]}");
  EXPECT_THAT([&] { RunExperiment(ExperimentConfig::FromFile(bad), Options("explicit", 1)); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("methods[0].center_states: state 500 does not exist")));
  EXPECT_FALSE(std::filesystem::exists(folder_.File("explicit/config.json")));
  const std::string good =
      WriteConfig("{\"name\": \"E\", \"centers\": \"explicit\", \"center_states\": [3, 40]}");
  ExperimentOptions options = Options("explicit", 1);
  options.quick = true;
  const auto rows = RunExperiment(ExperimentConfig::FromFile(good), options);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].kernels, 2);
  EXPECT_EQ(rows[0].trials, 2);
  EXPECT_THAT(
      [&] {
        RunExperiment(
            ExperimentConfig::FromFile(WriteConfig("{\"name\": \"G\", \"kernels\": 5000}")),
            Options("toomany", 1));
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("5000 is more than the")));
}

}  // namespace
}  // namespace ggk
