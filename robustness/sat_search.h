// The third exact algorithm for (r,s)-robustness (robustness.h): the search
// for a cheap admissible pair as a propositional formula, decided by the
// CDCL solver CaDiCaL. Clause learning finds the counting arguments that a
// proof at the robustness threshold needs (100-agent k-in digraphs, where
// every closed set holds about half of the agents), which neither the
// exhaustive enumeration nor the branch and bound can reach.
#ifndef DPMSR_ROBUSTNESS_SAT_SEARCH_H_
#define DPMSR_ROBUSTNESS_SAT_SEARCH_H_

#include <chrono>
#include <optional>
#include <vector>

#include "model/digraph.h"
#include "robustness/deadline.h"
#include "robustness/search_control.h"

namespace dpmsr::internal {

struct SatOutcome {
  bool complete = true;  // false when the deadline stopped the solver
  // The cheapest admissible pair found with cost < bound (S1, S2 as agent
  // lists, ascending); absent when none was found.
  std::optional<std::pair<std::vector<int>, std::vector<int>>> pair;
};

// Searches the admissible pairs for r with |X^r_S1| + |X^r_S2| < bound
// (1 <= bound): with first_only the first one found, else a cheapest one
// (the bound is lowered after every model until the formula is
// unsatisfiable). Complete unless the deadline passes or `control` (may be
// null) says stop; with a control, found costs are offered to it and its
// bound is obeyed from the next solver call on. With `saturated` and
// bound == 1 the formula also says that no agent outside both sets could
// join one (see sat_search.cc); it changes the speed, never the answer.
SatOutcome SatSearch(const Digraph& g, int r, int bound, bool first_only, const Deadline& deadline,
                     SearchControl* control = nullptr, bool saturated = false);

// Whether SatSearch(g, r, bound, ...) stays within kMaxSatClauses (it
// throws InputError("graph") otherwise).
bool SatFits(const Digraph& g, int r, int bound);

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_SAT_SEARCH_H_
