// What the exact searches of robustness.h (exhaustive_search.h,
// branch_and_bound.h, portfolio.h) share: each looks for admissible pairs
// cheaper than a bound and returns a SearchResult, which is complete when
// every pair was considered, so that "no pair found" proves that none
// exists. A search that sees its deadline (deadline.h) pass stops and says
// it is incomplete, never guessing.
#ifndef DPMSR_ROBUSTNESS_SEARCH_RESULT_H_
#define DPMSR_ROBUSTNESS_SEARCH_RESULT_H_

#include <chrono>
#include <optional>
#include <utility>
#include <vector>

#include "model/digraph.h"
#include "robustness/deadline.h"
#include "robustness/robustness.h"

namespace dpmsr::internal {

using Clock = std::chrono::steady_clock;

// The deadline the options give the searches: their time limit and, with
// stop_at_signal, a received signal.
inline Deadline DeadlineOf(const RobustnessOptions& o) { return {o.deadline, o.stop_at_signal}; }

// The outcome of one search for admissible pairs of cost < bound.
struct SearchResult {
  bool complete = true;                // every pair was considered
  std::optional<RobustnessPair> best;  // cheapest pair found with cost < bound
};

// The pair (S1, S2) for r with its X^r sets computed from the graph; S1 and
// S2 are agent lists, ascending.
inline RobustnessPair MakePair(const Digraph& g, int r, std::vector<int> s1, std::vector<int> s2) {
  RobustnessPair p;
  p.r = r;
  p.x1 = ReachableSet(g, s1, r);
  p.x2 = ReachableSet(g, s2, r);
  p.s1 = std::move(s1);
  p.s2 = std::move(s2);
  return p;
}

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_SEARCH_RESULT_H_
