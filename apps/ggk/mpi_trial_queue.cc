#include "mpi_trial_queue.h"

#include <fmt/format.h>
#include <mpi.h>
#include <signal.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace ggk::cli {
namespace {

// Message tags; every payload is text, so one receive path serves them all.
constexpr int kRequest = 11;    // rank > 0 asks for a trial
constexpr int kTrial = 12;      // rank 0 answers: the trial, or -1 for none
constexpr int kDone = 13;       // a trial's file is complete
constexpr int kHeartbeat = 14;  // still alive
constexpr int kFail = 15;       // "STATUS\nMESSAGE"
constexpr int kFinished = 16;   // "TRIALS REQUESTS WAIT MAX_WAIT": this rank takes no more trials

using Clock = std::chrono::steady_clock;

std::chrono::duration<double> Seconds(double s) { return std::chrono::duration<double>(s); }

// Polling with a back-off from 10 to 200 microseconds: fast answers without spinning a core.
class Backoff {
 public:
  void Reset() { delay_ = std::chrono::microseconds(10); }
  void Wait() {
    std::this_thread::sleep_for(delay_);
    delay_ = std::min(delay_ * 2, std::chrono::microseconds(200));
  }

 private:
  std::chrono::microseconds delay_{10};
};

// Waits for a non-blocking operation until `deadline`; false when it passed.
bool WaitUntil(MPI_Request* request, Clock::time_point deadline) {
  Backoff backoff;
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
    } catch (const std::bad_alloc&) {
      result = 3;
      message = "out of memory";
    } catch (const Error& e) {
      result = 2;
      message = e.what();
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
  if (session_.rank() == 0) {
    owner_.assign(static_cast<std::size_t>(trials), -1);
    done_.assign(static_cast<std::size_t>(trials), 0);
    if (session_.size() > 1) dispatcher_ = std::thread([this] { Dispatch(); });
  } else {
    heartbeat_ = std::thread([this] { Beat(); });
  }
}

std::optional<int> MpiTrialQueue::Take(int rank) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (stopping_ || next_ >= trials_) return std::nullopt;
  owner_[static_cast<std::size_t>(next_)] = rank;
  return next_++;
}

void MpiTrialQueue::Dispatch() {
  const int size = session_.size();
  std::vector<Clock::time_point> last(static_cast<std::size_t>(size), Clock::now());
  std::vector<char> out(static_cast<std::size_t>(size), 0);  // finished, or taken for dead
  out[0] = 1;
  int remaining = size - 1;
  const auto timeout =
      std::chrono::duration_cast<Clock::duration>(Seconds(options_.timeout_seconds));
  Backoff backoff;
  while (remaining > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      const Clock::time_point now = Clock::now();
      for (int r = 1; r < size; ++r) {
        if (out[static_cast<std::size_t>(r)] || now - last[static_cast<std::size_t>(r)] <= timeout)
          continue;
        std::lock_guard<std::mutex> lock(state_mutex_);
        std::vector<int> lost;
        for (int t = 0; t < trials_; ++t) {
          if (owner_[static_cast<std::size_t>(t)] == r && !done_[static_cast<std::size_t>(t)])
            lost.push_back(t);
        }
        if (failure_.empty()) {
          failure_ = fmt::format(
              "rank {} of {} sent nothing for {:g} s (--rank-timeout): it died or hangs, with {} "
              "unfinished",
              r, size, options_.timeout_seconds, ListTrials(lost));
          failure_status_ = 3;
        }
        rank_lost_ = true;
        stopping_ = true;
        out[static_cast<std::size_t>(r)] = 1;
        --remaining;
      }
      backoff.Wait();
      continue;
    }
    backoff.Reset();
    const std::string payload = Receive(status);
    const int r = status.MPI_SOURCE;
    last[static_cast<std::size_t>(r)] = Clock::now();
    if (out[static_cast<std::size_t>(r)]) continue;  // late word of a rank taken for dead
    switch (status.MPI_TAG) {
      case kRequest: {
        const std::optional<int> t = Take(r);
        const std::string answer = std::to_string(t ? *t : -1);
        MPI_Send(answer.data(), static_cast<int>(answer.size()), MPI_CHAR, r, kTrial,
                 MPI_COMM_WORLD);
        break;
      }
      case kDone: {
        const int t = ToInt(payload);
        std::lock_guard<std::mutex> lock(state_mutex_);
        if (t >= 0 && t < trials_) done_[static_cast<std::size_t>(t)] = 1;
        break;
      }
      case kFail: {
        const std::size_t cut = payload.find('\n');
        std::lock_guard<std::mutex> lock(state_mutex_);
        if (failure_.empty()) {
          failure_ = payload.substr(cut == std::string::npos ? 0 : cut + 1);
          failure_status_ = std::max(1, ToInt(payload.substr(0, cut)));
        }
        stopping_ = true;
        break;
      }
      case kFinished: {
        MpiQueueStats s;
        s.rank = r;
        std::sscanf(payload.c_str(), "%d %d %lf %lf", &s.trials, &s.requests, &s.wait_seconds,
                    &s.max_wait_seconds);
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
  if (session_.rank() == 0) {
    t = Take(0);
  } else {
    std::lock_guard<std::mutex> lock(mpi_mutex_);
    if (leader_lost_) return std::nullopt;
    Send(kRequest, "");
    const Clock::time_point deadline =
        started + std::chrono::duration_cast<Clock::duration>(Seconds(options_.timeout_seconds));
    Backoff backoff;
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(0, kTrial, MPI_COMM_WORLD, &flag, &status);
      if (flag) {
        const int answer = ToInt(Receive(status));
        if (answer >= 0) t = answer;
        break;
      }
      if (Clock::now() > deadline) {
        leader_lost_ = true;
        return std::nullopt;
      }
      backoff.Wait();
    }
  }
  const double waited = std::chrono::duration<double>(Clock::now() - started).count();
  std::lock_guard<std::mutex> lock(state_mutex_);
  mine_.wait_seconds += waited;
  mine_.max_wait_seconds = std::max(mine_.max_wait_seconds, waited);
  ++mine_.requests;
  if (t) ++mine_.trials;
  return t;
}

void MpiTrialQueue::Finished(int t) {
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
    std::lock_guard<std::mutex> lock(state_mutex_);
    if (failure_.empty()) {
      failure_ = session_.Prefix() + message;
      failure_status_ = status;
    }
    stopping_ = true;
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
      Send(kFinished, fmt::format("{} {} {:.9g} {:.9g}", mine_.trials, mine_.requests,
                                  mine_.wait_seconds, mine_.max_wait_seconds));
    }
    if (leader_lost_) {
      throw RankFailure(fmt::format("{}rank 0 sent nothing for {:g} s (--rank-timeout): it died "
                                    "or hangs; this rank stops",
                                    session_.Prefix(), options_.timeout_seconds),
                        3, false, true);
    }
    return false;
  }
  if (dispatcher_.joinable()) dispatcher_.join();
  stats_.push_back(mine_);
  std::sort(stats_.begin(), stats_.end(),
            [](const MpiQueueStats& a, const MpiQueueStats& b) { return a.rank < b.rank; });
  std::lock_guard<std::mutex> lock(state_mutex_);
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
