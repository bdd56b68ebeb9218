// The first exact algorithm for (r,s)-robustness (robustness.h), the
// baseline the others are checked against: the enumeration of LeBlanc &
// Koutsoukos over every pair of disjoint nonempty subsets (about 3^n / 2
// pairs), for n <= kMaxExhaustive. It tabulates, for every subset S,
// whether X^r_S != S and |X^r_S|, then enumerates every unordered pair once
// (S1 holds the lowest agent of S1 u S2).
#ifndef DPMSR_ROBUSTNESS_EXHAUSTIVE_SEARCH_H_
#define DPMSR_ROBUSTNESS_EXHAUSTIVE_SEARCH_H_

#include "model/digraph.h"
#include "robustness/search_result.h"

namespace dpmsr::internal {

// Searches the admissible pairs for r with cost < bound: with first_only
// the first one found in the enumeration order, else a cheapest one (the
// first of that cost). Complete unless the deadline passes. Requires
// n <= kMaxExhaustive (the table has 2^n entries).
SearchResult ExhaustiveSearch(const Digraph& g, int r, int bound, bool first_only,
                              const Deadline& deadline);

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_EXHAUSTIVE_SEARCH_H_
