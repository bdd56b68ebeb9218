// Exact (r,s)-robustness of digraphs, Definition `(def:robustgraph)` of
// Dibaji & Ishii (2017).
//
// For a set S of agents, X^r_S is the set of agents of S with at least r
// in-neighbours outside S. G is (r,s)-robust iff for every pair of nonempty
// disjoint S1, S2 (not necessarily covering V) X^r_S1 = S1, or X^r_S2 = S2,
// or |X^r_S1| + |X^r_S2| >= s.
//
// Call a pair *admissible* for r when X^r_S1 != S1 and X^r_S2 != S2, and let
// its cost be |X^r_S1| + |X^r_S2|. Then G is (r,s)-robust iff every
// admissible pair costs at least s, so everything here reduces to
//   m_r = min cost over admissible pairs (n when there is none),
// and G is (r,s)-robust iff s <= m_r. The profile stores m_r (capped at n,
// which it can only reach when no admissible pair exists, since a pair costs
// at most n - 2).
//
// Four exact algorithms compute m_r and must agree (the agreement test
// compares the last three with the first on every graph of up to 8 agents):
// three independent searches and a portfolio of two of them.
//  * kExhaustive: the enumeration of LeBlanc & Koutsoukos over all pairs of
//    disjoint nonempty subsets (about 3^n / 2 pairs), n <= kMaxExhaustive
//    (exhaustive_search.h);
//  * kBranchAndBound: a constraint-propagating branch and bound
//    (branch_and_bound.h and docs/robustness.md), n <= kMaxBranchAndBound;
//  * kSat: the same search as a propositional formula decided by the CDCL
//    solver CaDiCaL (sat_search.h), n <= kMaxSat and a clause budget;
//  * kPortfolio (the default): first the sufficient conditions of
//    sufficient_conditions.h, which prove robustness in polynomial time
//    where the structure allows it; then the branch and bound alone for a
//    moment, then both it and the SAT search on two threads, sharing the
//    incumbent; the first to finish answers (portfolio.h says why).
#ifndef DPMSR_ROBUSTNESS_ROBUSTNESS_H_
#define DPMSR_ROBUSTNESS_ROBUSTNESS_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/digraph.h"
#include "model/names.h"
#include "robustness/sufficient_conditions.h"

namespace dpmsr {

enum class RobustnessAlgorithm { kExhaustive, kBranchAndBound, kSat, kPortfolio };

inline constexpr int kMaxExhaustive = 20;
inline constexpr int kMaxBranchAndBound = 256;
inline constexpr int kMaxSat = 16384;
// The SAT formula for one r may hold at most this many clauses (about 2 GB
// in the solver); beyond it the search throws InputError("graph").
inline constexpr long kMaxSatClauses = 20'000'000;

// The searches' names, as `dpmsr robustness --algorithm` and the JSON
// answers spell them.
inline constexpr NameTable<RobustnessAlgorithm, 4> kRobustnessAlgorithmNames = {{
    {"exhaustive", RobustnessAlgorithm::kExhaustive},
    {"bnb", RobustnessAlgorithm::kBranchAndBound},
    {"sat", RobustnessAlgorithm::kSat},
    {"portfolio", RobustnessAlgorithm::kPortfolio},
}};

// The name of `a` in kRobustnessAlgorithmNames.
std::string_view AlgorithmName(RobustnessAlgorithm a);

// A pair (S1, S2) with its X^r sets, agents 0-based and ascending. As a
// certificate against (r,s)-robustness it claims: S1, S2 nonempty and
// disjoint, X^r_S1 != S1, X^r_S2 != S2 and |X^r_S1| + |X^r_S2| < s.
struct RobustnessPair {
  int r = 0;
  std::vector<int> s1, s2, x1, x2;
  int cost() const { return static_cast<int>(x1.size() + x2.size()); }
};

// X^r_S for S given as agent list (any order, no duplicates); ascending.
std::vector<int> ReachableSet(const Digraph& g, const std::vector<int>& s, int r);

// The independent checker: empty string iff `pair` proves that g is not
// (r,s)-robust (it recomputes X^r_S1 and X^r_S2 from scratch and compares
// them with the stored ones), else a message saying what is wrong.
std::string CheckCertificate(const Digraph& g, int r, int s, const RobustnessPair& pair);

struct RobustnessProfile;

struct RobustnessOptions {
  RobustnessAlgorithm algorithm = RobustnessAlgorithm::kPortfolio;
  // kPortfolio: how long the branch and bound runs alone on each search
  // before the SAT search joins it (0: from the start).
  double solo_seconds = 0.02;
  // kPortfolio: how long the SAT search runs beside the branch and bound
  // before its thread becomes a second branch and bound worker, taking the
  // anchor pairs not yet searched (not on graphs of more than
  // large_graph_agents agents; portfolio.h says why).
  double sat_partner_seconds = 1.0;
  // kPortfolio: on graphs with more agents than this every search keeps its
  // thread to the end (no second branch and bound worker), and threshold
  // searches (two disjoint closed sets) add the saturated SAT formula as a
  // third search (portfolio.h says why).
  int large_graph_agents = 64;
  // kPortfolio: moves per agent of the local search for two disjoint closed
  // sets (local_search.h) that runs on threshold searches after the solo
  // phase, before the exact searches (0: none).
  int local_search_steps_per_agent = 100;
  // kPortfolio: and at most this many elementary steps of it, each move
  // scanning every agent and arc once (n + m steps): the moves per agent
  // alone would take 5 s before any exact search on a 2000-agent k-in
  // digraph (k = 8) and minutes on 10,000 agents.
  int64_t local_search_work = 200'000'000;
  // kPortfolio: elementary steps (about 1 ns each) the search for a
  // percolating seed may take for each r (sufficient_conditions.h), on
  // graphs of more than large_graph_agents agents (below, only the minimum
  // in-degree condition is tried); 0: no sufficient conditions at all.
  int64_t proof_work = 100'000'000;
  // No deadline when empty. When it passes, the answer is undecided (never
  // guessed) and carries the bounds proven so far.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  // When set, a received SIGINT or SIGTERM (model/interrupt.h) acts as a
  // passed deadline: the answer is undecided and carries the bounds proven
  // so far. Off by default, since callers that give no deadline rely on a
  // decided answer.
  bool stop_at_signal = false;
  // ComputeProfile calls it, on the calling thread, with the bounds proven
  // so far (max_r_lower/upper set, witnesses and proofs as in the result)
  // each time they change, and once before the first search.
  std::function<void(const RobustnessProfile&)> on_profile_bounds;
};

enum class Verdict { kRobust, kNotRobust, kUndecided };

struct RobustnessDecision {
  Verdict verdict = Verdict::kUndecided;
  std::optional<RobustnessPair> certificate;  // set iff kNotRobust
  // Set when a sufficient condition proved kRobust (kPortfolio only).
  std::optional<RobustnessProof> proof;
};

// Is g (r,s)-robust? Requires 1 <= r and 1 <= s <= n (throws InputError
// naming "r" or "s" with the value otherwise) and n within the limit of the
// algorithm (throws InputError("graph")).
RobustnessDecision DecideRobustness(const Digraph& g, int r, int s,
                                    const RobustnessOptions& options = {});

// Whether g is (r,s)-robust, decided by the branch and bound alone (no
// threads, no time limit: always decided; for the small graphs of loops
// over whole families). Preconditions as DecideRobustness.
bool IsRobust(const Digraph& g, int r, int s);

// m_r as defined above, with the time limit: `lower <= m_r <= upper`, exact
// iff lower == upper. `witness` is a cheapest admissible pair found (its
// cost is `upper`), absent when upper == n.
struct MinCostResult {
  int lower = 0;
  int upper = 0;
  std::optional<RobustnessPair> witness;
  bool exact() const { return lower == upper; }
};
MinCostResult MinAdmissibleCost(const Digraph& g, int r, const RobustnessOptions& options = {});

// The robustness profile: for r = 1..ceil(n/2), s_max[r-1] = the largest s
// with g (r,s)-robust (0 if not r-robust, n if (r,n)-robust), and max_r =
// the largest r with g r-robust (0 if none). With a deadline the entries
// are intervals: s_lower[i] <= s_max <= s_upper[i].
struct RobustnessProfile {
  int num_agents = 0;
  std::vector<int> s_lower, s_upper;
  std::vector<std::optional<RobustnessPair>> witness;  // cost == s_upper
  // kPortfolio: the sufficient conditions that proved lower bounds (each
  // s_lower[r-1] >= ProvenS of each), before any search.
  std::vector<RobustnessProof> proofs;
  int max_r_lower = 0, max_r_upper = 0;
  bool complete() const;
};
RobustnessProfile ComputeProfile(const Digraph& g, const RobustnessOptions& options = {});

// The largest r with g r-robust, deciding every threshold r = 1, 2, ... up to
// the first that fails, without computing the s parts of the profile.
// {lower, upper} bounds; equal unless the deadline passed, when upper is
// also capped by max(1, minimum in-degree).
struct MaxRResult {
  int lower = 0;
  int upper = 0;
  std::optional<RobustnessPair> witness;  // for r = upper + 1 when found
};
MaxRResult MaxRobustness(const Digraph& g, const RobustnessOptions& options = {});

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_ROBUSTNESS_H_
