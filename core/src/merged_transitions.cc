#include "ggk/core/merged_transitions.h"

#include <map>
#include <tuple>

#include "ggk/core/error.h"

namespace ggk {

MergedTransitions MergedTransitions::Of(const SampleSet& samples, std::span<const int> group) {
  GGK_CHECK(group.empty() || group.size() == samples.size());
  MergedTransitions rows;
  std::map<std::tuple<int, StateId, ActionId, StateId, bool>, std::size_t> index;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& x = samples[i];
    const int g = group.empty() ? 0 : group[i];
    const auto [it, inserted] =
        index.emplace(std::make_tuple(g, x.s, x.a, x.s_next, x.absorbing), rows.size());
    if (inserted) {
      rows.s.push_back(x.s);
      rows.a.push_back(x.a);
      rows.s_next.push_back(x.s_next);
      rows.absorbing.push_back(x.absorbing);
      rows.group.push_back(g);
      rows.count.push_back(0.0);
      rows.reward_sum.push_back(0.0);
      rows.reward_square_sum.push_back(0.0);
    }
    rows.count[it->second] += 1.0;
    rows.reward_sum[it->second] += x.r;
    rows.reward_square_sum[it->second] += x.r * x.r;
  }
  return rows;
}

}  // namespace ggk
