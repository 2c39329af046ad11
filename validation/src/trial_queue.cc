#include "ggk/validation/trial_queue.h"

namespace ggk {

void LocalTrialQueue::Start(int trials) {
  std::lock_guard<std::mutex> lock(mutex_);
  trials_ = trials;
  next_ = 0;
  stopped_ = false;
}

std::optional<int> LocalTrialQueue::Next() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_ || next_ >= trials_) return std::nullopt;
  return next_++;
}

void LocalTrialQueue::Fail(const std::string&, int) {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
}

}  // namespace ggk
