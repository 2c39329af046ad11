#include "ggk/validation/trial_queue.h"

#include <fmt/format.h>

#include <new>
#include <stdexcept>

#include "ggk/core/error.h"

namespace ggk {

std::pair<std::string, int> FailureOf(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::bad_alloc&) {
    return {
        "out of memory: the input needs more memory than this machine has free (use a "
        "smaller input, or lower the sizes it asks for)",
        3};
  } catch (const std::length_error& e) {
    // A container asked for more than the address space (vector::reserve of an absurd count).
    return {fmt::format("out of memory: a request larger than any memory ({}); lower the sizes "
                        "the input asks for",
                        e.what()),
            3};
  } catch (const ResourceExhausted& e) {
    return {e.what(), 3};
  } catch (const Error& e) {
    return {e.what(), 2};
  } catch (const std::exception& e) {
    return {fmt::format("unexpected error: {}", e.what()), 1};
  } catch (...) {
    return {"unexpected error", 1};
  }
}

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
