#pragma once
/// \file
/// Where RunExperiment's workers take their trial numbers from. The default queue hands trials
/// 0..T-1 to the threads of one process; another queue may spread them over several processes
/// (the command line's MPI queue, docs/distributed.md) as long as it hands each trial to one
/// worker. Every process then runs RunExperiment with the same config and folder; each writes the
/// files of the trials it ran, and the one process whose Finish returns true merges them into
/// trials.csv and summary.csv. Trial t's result depends only on the config's seed and t, so the
/// tables do not depend on which process ran which trial.

#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

namespace ggk {

/// An exception as the message TrialQueue::Fail reports and the exit status it deserves: 3 for
/// resources (std::bad_alloc and std::length_error, "out of memory: ...", and ResourceExhausted,
/// over the memory budget), 2 for any other ggk::Error, 1 for anything else ("unexpected error:
/// ..."). The one mapping of the command line, the experiment runner and the MPI path.
std::pair<std::string, int> FailureOf(const std::exception_ptr& error);

/// The interface RunExperiment schedules through. Calls from one process: Setup once, Start
/// once, then Next and Finished from any number of worker threads, Fail at most once, Finish
/// once.
class TrialQueue {
 public:
  virtual ~TrialQueue() = default;

  /// Runs `setup` (creating the output folder, writing config.json, removing stale temporary
  /// files) in exactly one process before any process takes a trial; the other processes wait
  /// for it, and an error thrown by `setup` is thrown in every process.
  virtual void Setup(const std::function<void()>& setup) = 0;

  /// Begins handing out trials 0 to `trials` - 1.
  virtual void Start(int trials) = 0;

  /// The next trial for this process to run, or nothing when no trial is left or the run
  /// stops. Thread-safe; may block while another process answers.
  virtual std::optional<int> Next() = 0;

  /// Trial `t` (from Next) is complete: its file is written, or (`kept`) was kept from an
  /// earlier run. Thread-safe.
  virtual void Finished(int t, bool kept) = 0;

  /// This process failed with `message`; no process takes a new trial after this. `status` is
  /// the exit status the failure deserves (2 bad input, 3 resources ran out).
  virtual void Fail(const std::string& message, int status) = 0;

  /// Waits until every process has stopped taking trials. Returns true in the process that
  /// merges the tables (it then reads the trial files the others wrote), false in the others.
  /// \throws Error in the merging process when another process failed (naming it and the trials
  ///   left unfinished).
  virtual bool Finish() = 0;
};

/// The queue of one process: trials in increasing order to its threads.
class LocalTrialQueue final : public TrialQueue {
 public:
  void Setup(const std::function<void()>& setup) override { setup(); }
  void Start(int trials) override;
  std::optional<int> Next() override;
  void Finished(int, bool) override {}
  void Fail(const std::string&, int) override;
  bool Finish() override { return true; }

 private:
  std::mutex mutex_;
  int trials_ = 0;
  int next_ = 0;
  bool stopped_ = false;
};

}  // namespace ggk
