#include "mpi_trial_queue.h"

#include <fmt/format.h>
#include <mpi.h>
#include <signal.h>
#include <sys/prctl.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <tuple>

namespace ggk::cli {
namespace {

// Message tags (ranks > 0 to rank 0); every payload is text, so one receive path serves them all.
constexpr int kDone = 13;       // a trial's file is complete
constexpr int kHeartbeat = 14;  // still alive
constexpr int kFail = 15;       // "STATUS\nMESSAGE"
constexpr int kFinished = 16;   // "TRIALS KEPT REQUESTS WAIT MAX_WAIT": this rank takes no more

using Clock = std::chrono::steady_clock;

std::chrono::duration<double> Seconds(double s) { return std::chrono::duration<double>(s); }

// Polling with a back-off from 5 to `cap` microseconds: fast answers without spinning a core.
// The calling thread's timer slack is cut to 1 microsecond first: Linux's default (50) makes a
// 5-microsecond sleep last about 90 (measured here), which used to double the queue's round trip.
class Backoff {
 public:
  explicit Backoff(int cap_microseconds) : cap_(cap_microseconds) {
    thread_local const bool precise = [] {
      ::prctl(PR_SET_TIMERSLACK, 1000UL, 0UL, 0UL, 0UL);
      return true;
    }();
    (void)precise;
  }
  void Reset() { delay_ = std::chrono::microseconds(5); }
  void Wait() {
    std::this_thread::sleep_for(delay_);
    delay_ = std::min(delay_ * 2, cap_);
  }

 private:
  std::chrono::microseconds cap_;
  std::chrono::microseconds delay_{5};
};

// The dispatcher sleeps at most this long between polls when idle (it also drives the progress of
// one-sided operations where the network cannot do them alone); a rank waiting for its trial
// polls more often, since it has nothing else to do; the final barrier waits gently.
constexpr int kDispatcherPollMicroseconds = 200;
constexpr int kAnswerPollMicroseconds = 20;
constexpr int kBarrierPollMicroseconds = 1000;

// Waits for a non-blocking operation until `deadline`; false when it passed.
bool WaitUntil(MPI_Request* request, Clock::time_point deadline,
               int poll_microseconds = kAnswerPollMicroseconds) {
  Backoff backoff(poll_microseconds);
  for (;;) {
    int flag = 0;
    MPI_Test(request, &flag, MPI_STATUS_IGNORE);
    if (flag) return true;
    if (Clock::now() > deadline) return false;
    backoff.Wait();
  }
}

// Receives the message whose envelope `status` describes.
std::string Receive(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string payload(static_cast<std::size_t>(count), '\0');
  MPI_Recv(payload.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return payload;
}

int ToInt(const std::string& text) {
  int value = -1;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

// "3 trials (5, 7, 9)" with at most ten listed; "no trials" for none.
std::string ListTrials(const std::vector<int>& trials) {
  if (trials.empty()) return "no trials";
  std::string list;
  for (std::size_t i = 0; i < trials.size() && i < 10; ++i)
    list += fmt::format("{}{}", i == 0 ? "" : ", ", trials[i]);
  if (trials.size() > 10) list += ", ...";
  return fmt::format("{} trial{} ({})", trials.size(), trials.size() == 1 ? "" : "s", list);
}

}  // namespace

MpiTrialQueue::MpiTrialQueue(MpiSession& session, MpiQueueOptions options)
    : session_(session), options_(options) {
  mine_.rank = session.rank();
}

MpiTrialQueue::~MpiTrialQueue() {
  {
    std::lock_guard<std::mutex> lock(beat_mutex_);
    stop_beating_ = true;
  }
  beat_stop_.notify_all();
  if (heartbeat_.joinable()) heartbeat_.join();
  if (dispatcher_.joinable()) dispatcher_.join();
}

void MpiTrialQueue::Send(int tag, const std::string& payload) {
  MPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
}

std::pair<int, int> MpiTrialQueue::Agree(int status) {
  int in[2] = {session_.rank() == 0 ? status : 0, status};
  int out[2] = {0, 0};
  MPI_Request request;
  MPI_Iallreduce(in, out, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &request);
  if (!WaitUntil(&request, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              Seconds(options_.timeout_seconds)))) {
    throw RankFailure(
        fmt::format("{}not every rank reached the start of the run within {:g} s (--rank-timeout)",
                    session_.Prefix(), options_.timeout_seconds),
        3, false, true);
  }
  return {out[1], out[0]};
}

void MpiTrialQueue::Setup(const std::function<void()>& setup) {
  entered_setup_ = true;
  const auto [worst, leader] = Agree(0);
  if (worst != 0) {
    // Another rank withdrew; it (or rank 0) printed why.
    throw RankFailure(session_.rank() == 0 ? "stopped before the first trial: another rank "
                                             "failed (its message is above)"
                                           : "",
                      worst, session_.rank() != 0, false);
  }
  int result = 0;
  std::string message;
  if (session_.rank() == 0) {
    try {
      setup();
    } catch (...) {
      std::tie(message, result) = FailureOf(std::current_exception());
    }
  }
  MPI_Request request;
  MPI_Ibcast(&result, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
  if (!WaitUntil(&request, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              Seconds(options_.timeout_seconds)))) {
    throw RankFailure(fmt::format("{}rank 0 did not prepare the output folder within {:g} s",
                                  session_.Prefix(), options_.timeout_seconds),
                      3, false, true);
  }
  if (result != 0) throw RankFailure(message, result, session_.rank() != 0, false);
}

void MpiTrialQueue::Withdraw(const std::string& message, int status) {
  entered_setup_ = true;
  const auto [worst, leader] = Agree(std::max(status, 1));
  (void)worst;
  if (session_.rank() == 0) throw RankFailure(message, status, false, false);
  // Every rank reads the same config: when rank 0 failed too, its message says it once.
  if (leader != 0) throw RankFailure("", status, true, false);
  throw RankFailure(session_.Prefix() + message, status, false, false);
}

void MpiTrialQueue::Start(int trials) {
  trials_ = trials;
  // The counter: one integer in rank 0's window, set to 0 before anyone fetches from it.
  MPI_Win_allocate(session_.rank() == 0 ? static_cast<MPI_Aint>(sizeof(int)) : 0,
                   static_cast<int>(sizeof(int)), MPI_INFO_NULL, MPI_COMM_WORLD, &counter_,
                   &window_);
  if (session_.rank() == 0) {
    MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, window_);
    *counter_ = 0;
    MPI_Win_unlock(0, window_);
    done_.assign(static_cast<std::size_t>(trials), 0);
  }
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  if (!WaitUntil(&request, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              Seconds(options_.timeout_seconds)))) {
    throw RankFailure(fmt::format("{}not every rank reached the first trial within {:g} s",
                                  session_.Prefix(), options_.timeout_seconds),
                      3, false, true);
  }
  MPI_Win_lock_all(0, window_);
  if (session_.rank() == 0) {
    if (session_.size() > 1) dispatcher_ = std::thread([this] { Dispatch(); });
  } else {
    heartbeat_ = std::thread([this] { Beat(); });
  }
}

std::optional<int> MpiTrialQueue::FetchAdd(int amount) {
  int old = 0;
  MPI_Request request;
  MPI_Rget_accumulate(&amount, 1, MPI_INT, &old, 1, MPI_INT, 0, 0, 1, MPI_INT, MPI_SUM, window_,
                      &request);
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(Seconds(options_.timeout_seconds));
  if (!WaitUntil(&request, deadline)) return std::nullopt;
  return old;
}

void MpiTrialQueue::Stop() {
  if (stopped_) return;
  stopped_ = true;
  FetchAdd(trials_);  // every later fetch sees at least trials_: none left
}

void MpiTrialQueue::Dispatch() {
  const int size = session_.size();
  std::vector<Clock::time_point> last(static_cast<std::size_t>(size), Clock::now());
  std::vector<char> out(static_cast<std::size_t>(size), 0);  // finished, or taken for dead
  out[0] = 1;
  int remaining = size - 1;
  const auto timeout =
      std::chrono::duration_cast<Clock::duration>(Seconds(options_.timeout_seconds));
  Backoff backoff(kDispatcherPollMicroseconds);
  while (remaining > 0) {
    int flag = 0;
    MPI_Status status;
    std::string payload;
    {
      std::lock_guard<std::mutex> mpi(mpi_mutex_);
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (flag) payload = Receive(status);
    }
    if (!flag) {
      const Clock::time_point now = Clock::now();
      for (int r = 1; r < size; ++r) {
        if (out[static_cast<std::size_t>(r)] || now - last[static_cast<std::size_t>(r)] <= timeout)
          continue;
        {
          std::lock_guard<std::mutex> lock(state_mutex_);
          if (failure_.empty()) {
            failure_ = fmt::format(
                "rank {} of {} sent nothing for {:g} s (--rank-timeout): it died or hangs", r, size,
                options_.timeout_seconds);
            failure_status_ = 3;
          }
          rank_lost_ = true;
        }
        {
          std::lock_guard<std::mutex> mpi(mpi_mutex_);
          Stop();
        }
        out[static_cast<std::size_t>(r)] = 1;
        --remaining;
      }
      backoff.Wait();
      continue;
    }
    backoff.Reset();
    const int r = status.MPI_SOURCE;
    last[static_cast<std::size_t>(r)] = Clock::now();
    if (out[static_cast<std::size_t>(r)]) continue;  // late word of a rank taken for dead
    switch (status.MPI_TAG) {
      case kDone: {
        const int t = ToInt(payload);
        std::lock_guard<std::mutex> lock(state_mutex_);
        if (t >= 0 && t < trials_) done_[static_cast<std::size_t>(t)] = 1;
        break;
      }
      case kFail: {
        const std::size_t cut = payload.find('\n');
        {
          std::lock_guard<std::mutex> lock(state_mutex_);
          if (failure_.empty()) {
            failure_ = payload.substr(cut == std::string::npos ? 0 : cut + 1);
            failure_status_ = std::max(1, ToInt(payload.substr(0, cut)));
          }
        }
        std::lock_guard<std::mutex> mpi(mpi_mutex_);
        Stop();
        break;
      }
      case kFinished: {
        MpiQueueStats s;
        s.rank = r;
        std::sscanf(payload.c_str(), "%d %d %d %lf %lf", &s.trials, &s.kept, &s.requests,
                    &s.wait_seconds, &s.max_wait_seconds);
        std::lock_guard<std::mutex> lock(state_mutex_);
        stats_.push_back(s);
        out[static_cast<std::size_t>(r)] = 1;
        --remaining;
        break;
      }
      default:  // kHeartbeat
        break;
    }
  }
}

std::optional<int> MpiTrialQueue::Next() {
  const Clock::time_point started = Clock::now();
  std::optional<int> t;
  {
    std::lock_guard<std::mutex> lock(mpi_mutex_);
    if (leader_lost_ || stopped_) return std::nullopt;
    const std::optional<int> old = FetchAdd(1);
    if (!old) {
      leader_lost_ = true;
      return std::nullopt;
    }
    if (*old < trials_) t = *old;
  }
  const double waited = std::chrono::duration<double>(Clock::now() - started).count();
  std::lock_guard<std::mutex> lock(state_mutex_);
  mine_.wait_seconds += waited;
  mine_.max_wait_seconds = std::max(mine_.max_wait_seconds, waited);
  ++mine_.requests;
  if (t) ++mine_.trials;
  return t;
}

void MpiTrialQueue::Finished(int t, bool kept) {
  if (kept) {
    std::lock_guard<std::mutex> lock(state_mutex_);
    ++mine_.kept;
  }
  if (session_.rank() == 0) {
    std::lock_guard<std::mutex> lock(state_mutex_);
    done_[static_cast<std::size_t>(t)] = 1;
  } else {
    std::lock_guard<std::mutex> lock(mpi_mutex_);
    Send(kDone, std::to_string(t));
  }
  InjectFault(++finished_here_);
}

// GGK_MPI_FAULT=RANK:K:KIND makes rank RANK, once it has completed K trials, exit at once
// (exit, as if killed), stop (SIGSTOP: silent, as if hung) or throw (an error in the trial).
// For the fault tests (docs/distributed.md); unset, it does nothing.
void MpiTrialQueue::InjectFault(int finished) {
  const char* spec = std::getenv("GGK_MPI_FAULT");
  if (spec == nullptr) return;
  int rank = -1;
  int after = -1;
  char kind[16] = {0};
  if (std::sscanf(spec, "%d:%d:%15s", &rank, &after, kind) != 3) return;
  if (rank != session_.rank() || after != finished) return;
  const std::string k = kind;
  if (k == "exit") std::_Exit(9);
  if (k == "stop") ::raise(SIGSTOP);
  if (k == "throw") {
    throw IoError(fmt::format("a fault injected by GGK_MPI_FAULT after {} trials", finished));
  }
}

void MpiTrialQueue::Fail(const std::string& message, int status) {
  if (session_.rank() == 0) {
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      if (failure_.empty()) {
        failure_ = session_.Prefix() + message;
        failure_status_ = status;
      }
    }
    std::lock_guard<std::mutex> mpi(mpi_mutex_);
    Stop();
    return;
  }
  std::lock_guard<std::mutex> lock(mpi_mutex_);
  Send(kFail, fmt::format("{}\n{}{}", status, session_.Prefix(), message));
  reported_ = true;
}

void MpiTrialQueue::Beat() {
  const auto interval = std::chrono::duration_cast<Clock::duration>(
      Seconds(std::max(0.01, options_.timeout_seconds / 10.0)));
  std::unique_lock<std::mutex> lock(beat_mutex_);
  while (!beat_stop_.wait_for(lock, interval, [this] { return stop_beating_; })) {
    std::lock_guard<std::mutex> mpi(mpi_mutex_);
    Send(kHeartbeat, "");
  }
}

// Ends the passive epoch and frees the window once every rank is done with it. The barrier is
// waited for gently and without a deadline: rank 0 may still be running a long last trial, and a
// rank that died ends the job through mpirun.
void MpiTrialQueue::CloseWindow() {
  if (window_ == MPI_WIN_NULL) return;
  std::lock_guard<std::mutex> lock(mpi_mutex_);
  MPI_Win_unlock_all(window_);
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  WaitUntil(&request, Clock::time_point::max(), kBarrierPollMicroseconds);
  MPI_Win_free(&window_);
  window_ = MPI_WIN_NULL;
}

bool MpiTrialQueue::Finish() {
  if (session_.rank() != 0) {
    {
      std::lock_guard<std::mutex> lock(beat_mutex_);
      stop_beating_ = true;
    }
    beat_stop_.notify_all();
    if (heartbeat_.joinable()) heartbeat_.join();
    {
      std::lock_guard<std::mutex> lock(mpi_mutex_);
      Send(kFinished, fmt::format("{} {} {} {:.9g} {:.9g}", mine_.trials, mine_.kept,
                                  mine_.requests, mine_.wait_seconds, mine_.max_wait_seconds));
    }
    if (leader_lost_) {
      throw RankFailure(fmt::format("{}rank 0 sent nothing for {:g} s (--rank-timeout): it died "
                                    "or hangs; this rank stops",
                                    session_.Prefix(), options_.timeout_seconds),
                        3, false, true);
    }
    CloseWindow();
    return false;
  }
  if (dispatcher_.joinable()) dispatcher_.join();
  if (!rank_lost_) CloseWindow();  // a lost rank never joins the barrier; the job is aborted
  stats_.push_back(mine_);
  std::sort(stats_.begin(), stats_.end(),
            [](const MpiQueueStats& a, const MpiQueueStats& b) { return a.rank < b.rank; });
  if (failure_.empty()) return true;
  std::vector<int> unfinished;
  for (int t = 0; t < trials_; ++t) {
    if (!done_[static_cast<std::size_t>(t)]) unfinished.push_back(t);
  }
  const std::string left =
      unfinished.empty()
          ? std::string("every trial is complete; rerun the same command to write the tables")
          : fmt::format(
                "{} not complete; rerun the same command (with any number of ranks) to "
                "run them",
                ListTrials(unfinished));
  throw RankFailure(fmt::format("stopped: {}; {}", failure_, left), failure_status_, false,
                    rank_lost_);
}

}  // namespace ggk::cli
