#include "robustness/portfolio.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <optional>
#include <thread>
#include <utility>

#include "robustness/branch_and_bound.h"
#include "robustness/local_search.h"
#include "robustness/sat_search.h"

namespace dpmsr::internal {
namespace {

// `seconds` from now, or `deadline` if that comes first (stopping at
// signals as `deadline` does).
Deadline Within(double seconds, const Deadline& deadline) {
  const Clock::time_point t = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(seconds));
  return deadline.time && *deadline.time < t ? deadline : Deadline(t, deadline.at_signal);
}

// Keeps the cheaper of two candidate pairs in `into`.
void KeepCheaper(std::optional<RobustnessPair>& into, std::optional<RobustnessPair> candidate) {
  if (candidate && (!into || candidate->cost() < into->cost())) {
    into = std::move(candidate);
  }
}

}  // namespace

SearchResult PortfolioSearch(const Digraph& g, int r, int bound, bool first_only,
                             const RobustnessOptions& o) {
  const Deadline deadline = DeadlineOf(o);
  const int n = g.num_agents();
  const bool fits_bnb = n <= kMaxBranchAndBound;
  const bool large = n > o.large_graph_agents;
  if (!SatFits(g, r, bound)) {
    // Too large a formula: the branch and bound alone (beyond its own size
    // limit the SAT search throws the error that names the formula size).
    return fits_bnb ? BranchAndBoundSearch(g, r, bound, first_only, deadline, nullptr)
                    : SatSearchResult(g, r, bound, first_only, deadline, nullptr);
  }
  // Above the branch and bound's size limit only the SAT searches run: the
  // plain formula alone, or on threshold searches beside the saturated one.
  const bool saturated_runs = large && bound == 1;
  if (!fits_bnb && !saturated_runs) {
    return SatSearchResult(g, r, bound, first_only, deadline, nullptr);
  }
  SearchResult result;
  if (fits_bnb) {
    result =
        BranchAndBoundSearch(g, r, bound, first_only, Within(o.solo_seconds, deadline), nullptr);
    if (result.complete || Passed(deadline)) return result;
  }
  if (bound == 1 && o.local_search_steps_per_agent > 0) {
    const int64_t steps = std::min(int64_t{o.local_search_steps_per_agent} * n,
                                   o.local_search_work / (n + g.num_edges()));
    if (auto pair = LocalSearchClosedPair(g, r, steps, deadline)) {
      result.best = MakePair(g, r, std::move(pair->first), std::move(pair->second));
      result.complete = true;  // cost 0: nothing is cheaper
      return result;
    }
    if (Passed(deadline)) {
      result.complete = false;
      return result;
    }
  }
  if (result.best) bound = result.best->cost();
  SearchControl control(bound);
  // Small graphs: the SAT thread becomes a second branch and bound worker
  // after options.sat_partner_seconds. Large ones: every search keeps its
  // thread to the end (fair shares).
  const bool switch_to_worker = !large && fits_bnb;
  // The SAT thread's result and, once it has become one, its branch and
  // bound worker's. A worker that finishes leaves the other worker its
  // anchor pair; anything else that finishes ends every search.
  SearchResult sat, second, saturated, other;
  saturated.complete = other.complete = false;  // until they run and finish
  std::atomic<bool> second_worker{false};
  std::exception_ptr sat_error, saturated_error;
  std::thread sat_thread([&] {
    try {
      sat = SatSearchResult(g, r, bound, first_only,
                            switch_to_worker ? Within(o.sat_partner_seconds, deadline) : deadline,
                            &control);
      if (!sat.complete && switch_to_worker && !control.stopped() && !Passed(deadline)) {
        second_worker = true;
        second = BranchAndBoundSearch(g, r, control.current_bound(), first_only, deadline, &control,
                                      /*shared_pairs=*/true);
      }
    } catch (...) {
      sat_error = std::current_exception();
    }
    if (!second_worker || (first_only && second.best)) control.stop = true;
  });
  std::thread saturated_thread;
  if (saturated_runs) {
    saturated_thread = std::thread([&] {
      try {
        saturated = SatSearchResult(g, r, bound, first_only, deadline, &control,
                                    /*saturated=*/true);
      } catch (...) {
        saturated_error = std::current_exception();
      }
      control.stop = true;
    });
  }
  if (fits_bnb) {
    other = BranchAndBoundSearch(g, r, bound, first_only, deadline, &control,
                                 /*shared_pairs=*/switch_to_worker);
    if (!second_worker || (first_only && other.best)) control.stop = true;
  }
  sat_thread.join();
  if (saturated_thread.joinable()) saturated_thread.join();
  if (sat_error) std::rethrow_exception(sat_error);
  if (saturated_error) std::rethrow_exception(saturated_error);
  result.complete =
      sat.complete || saturated.complete || (other.complete && (!second_worker || second.complete));
  KeepCheaper(result.best, std::move(other.best));
  KeepCheaper(result.best, std::move(second.best));
  KeepCheaper(result.best, std::move(sat.best));
  KeepCheaper(result.best, std::move(saturated.best));
  return result;
}

SearchResult SatSearchResult(const Digraph& g, int r, int bound, bool first_only,
                             const Deadline& deadline, SearchControl* control, bool saturated) {
  SatOutcome sat = SatSearch(g, r, bound, first_only, deadline, control, saturated);
  SearchResult result;
  result.complete = sat.complete;
  if (sat.pair) {
    result.best = MakePair(g, r, std::move(sat.pair->first), std::move(sat.pair->second));
  }
  return result;
}

}  // namespace dpmsr::internal
