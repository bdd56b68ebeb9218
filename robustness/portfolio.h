// The default algorithm for (r,s)-robustness (robustness.h, kPortfolio): the
// exact searches of branch_and_bound.h and sat_search.h and the local search
// of local_search.h on one question, in turn and then side by side on
// threads sharing the incumbent (search_control.h). It is exact as they are:
// the answer comes from whichever search finishes the question first.
// (Before any search, robustness.cc tries the sufficient conditions of
// sufficient_conditions.h.)
//
// The searches are strong in different places: the branch and bound's cost
// bounds prove minimal costs and small-graph answers quickly, clause learning
// proves r-robustness of large sparse graphs and finds cheap pairs in dense
// ones. So the branch and bound runs alone for options.solo_seconds (most
// graphs end there, and a thread would cost more than their whole search). A
// threshold question (bound 1) then gets options.local_search_steps_per_agent
// moves per agent of the local search, which finds the near-bisection pairs
// of large graphs in milliseconds where they exist (it cannot prove their
// absence). Then the searches run side by side, sharing the incumbent bound:
//  * up to options.large_graph_agents agents (64): a branch and bound worker
//    and the SAT search for options.sat_partner_seconds (1 s), long enough
//    to contribute the cheap pairs it finds early in dense graphs, after
//    which it has not finished a minimisation that the branch and bound did
//    not (40-agent profiles), so its thread becomes a second worker; the
//    workers take anchor pairs from one counter, and the search is over when
//    both have run out or one search has finished the whole question;
//  * above it, fair shares: the branch and bound (while n <= 256) and the
//    SAT search each keep a thread to the end, and a threshold question adds
//    the saturated SAT formula as a third (faster than the plain one on some
//    k-in digraphs, slower on others). The first to finish stops the others.
//    So no single search should be more than about (searches / cores) =
//    1.5x faster than the portfolio, whichever kind of graph it is strong
//    on: the branch and bound on dense graphs (K_101 without the degree
//    proof: 1.3 s, where the SAT search is undecided at 10 s), the SAT
//    search on sparse ones (grown graphs: 0.24 s against over 10 s).
#ifndef DPMSR_ROBUSTNESS_PORTFOLIO_H_
#define DPMSR_ROBUSTNESS_PORTFOLIO_H_

#include "model/digraph.h"
#include "robustness/robustness.h"
#include "robustness/search_control.h"
#include "robustness/search_result.h"

namespace dpmsr::internal {

// Searches the admissible pairs for r with cost < bound: with first_only
// the first one any search finds, else a cheapest one. Complete unless
// DeadlineOf(options) passes (the time limit or, with stop_at_signal, a
// signal); the other options tune the phases above. Runs
// the branch and bound alone when the SAT formula would exceed
// kMaxSatClauses (the SAT search, which then throws InputError("graph"),
// when n > kMaxBranchAndBound too), and the SAT search alone when
// n > kMaxBranchAndBound, except on threshold questions, where the plain and
// the saturated formula run side by side. Requires n <= kMaxSat.
SearchResult PortfolioSearch(const Digraph& g, int r, int bound, bool first_only,
                             const RobustnessOptions& options);

// SatSearch (sat_search.h) with the same arguments, its pair completed with
// its X sets.
SearchResult SatSearchResult(const Digraph& g, int r, int bound, bool first_only,
                             const Deadline& deadline, SearchControl* control,
                             bool saturated = false);

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_PORTFOLIO_H_
