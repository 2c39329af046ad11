#include "ggk/bases/state_box.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

StateBox StateBox::Of(const ContinuousBasis::PointMatrix& states) {
  if (states.rows() == 0 || states.cols() == 0)
    throw InvalidArgument("StateBox: no states to take the range of");
  StateBox box;
  box.low = states.colwise().minCoeff().transpose();
  box.high = states.colwise().maxCoeff().transpose();
  for (Eigen::Index k = 0; k < box.low.size(); ++k) {
    if (!(box.low[k] < box.high[k])) {
      box.low[k] -= 0.5;
      box.high[k] += 0.5;
    }
  }
  return box;
}

void StateBox::Validate(const char* owner) const {
  if (low.size() < 1 || low.size() != high.size()) {
    throw InvalidArgument(
        fmt::format("{}: the box has {} low and {} high bounds", owner, low.size(), high.size()));
  }
  for (Eigen::Index k = 0; k < low.size(); ++k) {
    if (!std::isfinite(low[k]) || !std::isfinite(high[k]) || !(low[k] < high[k])) {
      throw InvalidArgument(fmt::format(
          "{}: component {} of the box is [{}, {}]: bounds must be finite with low < high", owner,
          k, low[k], high[k]));
    }
  }
}

ContinuousBasis::PointMatrix StateBox::Scaled(const ContinuousBasis::PointMatrix& states) const {
  GGK_CHECK(states.cols() == low.size());
  return (states.rowwise() - low.transpose()).array().rowwise() / (high - low).transpose().array();
}

}  // namespace ggk
