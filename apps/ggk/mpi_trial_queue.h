#pragma once
// The experiment's trials spread over MPI ranks (docs/distributed.md): each worker thread of every
// rank takes the next trial from a counter in rank 0's memory when it is idle (dynamic load
// balancing, so a long trial stalls nobody); a dispatcher thread on rank 0 collects completions,
// failures and heartbeats; every rank writes its trial files into the shared output folder and
// rank 0 merges them. Ranks that go silent are noticed by a timeout.

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/validation/trial_queue.h"
#include "mpi_session.h"

namespace ggk::cli {

/// A failure the command line ends with: its exit status, whether the message was already printed
/// by another rank (this one then exits quietly), and whether the job must be aborted because a
/// rank is gone (MPI_Finalize would wait for it).
class RankFailure : public Error {
 public:
  RankFailure(const std::string& message, int status, bool quiet, bool abort)
      : Error(message), status_(status), quiet_(quiet), abort_(abort) {}
  int status() const { return status_; }
  bool quiet() const { return quiet_; }
  bool abort() const { return abort_; }

 private:
  int status_;
  bool quiet_;
  bool abort_;
};

struct MpiQueueOptions {
  /// A rank silent this long (seconds) is taken for dead (rank 0's view), and rank 0 silent this
  /// long ends a waiting rank. Live ranks send a heartbeat every timeout / 10.
  double timeout_seconds = 120.0;
};

/// What the queue measured, per rank: the trials it took and the time its workers waited for
/// them (the queue's per-trial overhead).
struct MpiQueueStats {
  int rank = 0;
  int trials = 0;
  /// Of those, the trials kept from an earlier run (not computed).
  int kept = 0;
  /// Calls of Next (one per trial, plus one per worker thread that found none left).
  int requests = 0;
  double wait_seconds = 0.0;
  double max_wait_seconds = 0.0;
};

class MpiTrialQueue final : public TrialQueue {
 public:
  MpiTrialQueue(MpiSession& session, MpiQueueOptions options);
  ~MpiTrialQueue() override;

  void Setup(const std::function<void()>& setup) override;
  void Start(int trials) override;
  std::optional<int> Next() override;
  void Finished(int t, bool kept) override;
  void Fail(const std::string& message, int status) override;
  bool Finish() override;

  /// For a failure before Setup (a config that does not load or fit): takes part in Setup's
  /// agreement as failed, so no rank waits for this one, then throws the RankFailure this rank
  /// ends with. The message is printed once: by the rank that failed, and by rank 0 alone when
  /// rank 0 failed too (every rank reads the same config).
  [[noreturn]] void Withdraw(const std::string& message, int status);
  bool entered_setup() const { return entered_setup_; }
  /// On ranks > 0: this rank's failure reached rank 0, which prints it.
  bool reported() const { return reported_; }

  /// Every rank's stats, on rank 0 after Finish (empty on the others).
  const std::vector<MpiQueueStats>& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;
  // Agreement before the run: every rank's status (0 ready), rank 0's status. Returns
  // {max status, rank 0's status}.
  std::pair<int, int> Agree(int status);
  // Adds `amount` to the trial counter in rank 0's window and returns its old value, or nothing
  // when rank 0 did not answer within the timeout. Call with mpi_mutex_ held.
  std::optional<int> FetchAdd(int amount);
  void Stop();      // no trial is handed out any more (rank 0, mpi_mutex_ held)
  void Dispatch();  // rank 0's thread: done, failure, heartbeat and finish messages
  void Beat();      // the heartbeat thread of ranks > 0
  void Send(int tag, const std::string& payload);
  void CloseWindow();
  void InjectFault(int finished);

  MpiSession& session_;
  MpiQueueOptions options_;
  bool entered_setup_ = false;
  int trials_ = 0;

  // Every rank: MPI calls from its threads are serialised by mpi_mutex_ (MPI_THREAD_SERIALIZED).
  // The trials are handed out by an atomic fetch-and-add on one integer in rank 0's window
  // (MPI one-sided), so taking a trial needs no thread of rank 0 to be scheduled.
  std::mutex mpi_mutex_;
  MPI_Win window_ = MPI_WIN_NULL;
  int* counter_ = nullptr;
  bool stopped_ = false;

  // Rank 0: what the dispatcher learns, read by Finish after it joined.
  std::mutex state_mutex_;
  std::vector<char> done_;  // trial -> complete
  std::string failure_;     // the first failure, with its rank
  int failure_status_ = 0;
  bool rank_lost_ = false;
  std::thread dispatcher_;
  std::vector<MpiQueueStats> stats_;

  // Ranks > 0.
  std::thread heartbeat_;
  std::mutex beat_mutex_;
  std::condition_variable beat_stop_;
  bool stop_beating_ = false;
  bool leader_lost_ = false;
  bool reported_ = false;
  std::atomic<int> finished_here_{0};

  // Every rank: what its workers took and waited.
  MpiQueueStats mine_;
};

}  // namespace ggk::cli
