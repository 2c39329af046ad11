#pragma once
// Comparing experiment tables across runs: everything but the timing columns.

#include <sstream>
#include <string>

#include "ggk/validation/trial_table.h"

namespace ggk::testing {

/// A trials file without its timing columns (TrialColumn::timing), which legitimately differ
/// between runs.
inline std::string WithoutTimings(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (const TrialColumn& column : TrialColumns()) {
      std::getline(fields, field, ',');
      if (!column.timing) out += field + ",";
    }
    out += "\n";
  }
  return out;
}

}  // namespace ggk::testing
