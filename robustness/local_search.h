// An incomplete companion of the exact searches (robustness.h): a local
// search for the threshold question, two disjoint nonempty closed sets. Where
// such pairs exist on large graphs they are near-bisections (100-agent k-in
// digraphs: 45-55 agents on each side), which clause learning reaches only
// after seconds and this search in a few hundred steps. It can never prove
// that no pair exists; the portfolio runs it before the exact searches.
#ifndef DPMSR_ROBUSTNESS_LOCAL_SEARCH_H_
#define DPMSR_ROBUSTNESS_LOCAL_SEARCH_H_

#include <chrono>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "model/digraph.h"
#include "robustness/deadline.h"

namespace dpmsr::internal {

// Looks for disjoint nonempty S1, S2 in which every agent has at most r-1
// in-neighbours outside its own set (an admissible pair of cost 0 for r).
// Returns them as ascending agent lists, or nothing when none was found
// within max_steps moves or before the deadline. Deterministic: the same
// graph, r and budget give the same answer (unless the deadline cuts it
// short). Requires r >= 1 and max_steps >= 0.
std::optional<std::pair<std::vector<int>, std::vector<int>>> LocalSearchClosedPair(
    const Digraph& g, int r, int64_t max_steps, const Deadline& deadline);

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_LOCAL_SEARCH_H_
