#include "robustness/robustness.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "model/input_error.h"
#include "robustness/branch_and_bound.h"
#include "robustness/exhaustive_search.h"
#include "robustness/local_search.h"
#include "robustness/sat_search.h"
#include "robustness/search_control.h"
#include "robustness/search_result.h"

namespace dpmsr {
namespace {

using internal::BranchAndBoundSearch;
using internal::Clock;
using internal::Deadline;
using internal::MakePair;
using internal::Passed;
using internal::SearchResult;

void CheckSize(const Digraph& g, RobustnessAlgorithm a) {
  int limit = a == RobustnessAlgorithm::kExhaustive       ? kMaxExhaustive
              : a == RobustnessAlgorithm::kBranchAndBound ? kMaxBranchAndBound
                                                          : kMaxSat;
  if (g.num_agents() > limit) {
    throw InputError("graph", fmt::format("{} agents is too large for the {} algorithm "
                                          "(at most {})",
                                          g.num_agents(), AlgorithmName(a), limit));
  }
}

SearchResult SatSearchResult(const Digraph& g, int r, int bound, bool first_only,
                             const Deadline& deadline, internal::SearchControl* control,
                             bool saturated = false) {
  internal::SatOutcome sat =
      internal::SatSearch(g, r, bound, first_only, deadline, control, saturated);
  SearchResult result;
  result.complete = sat.complete;
  if (sat.pair) {
    result.best = MakePair(g, r, std::move(sat.pair->first), std::move(sat.pair->second));
  }
  return result;
}

// `seconds` from now, or `deadline` if that comes first.
Deadline Within(double seconds, const Deadline& deadline) {
  const Clock::time_point t = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(seconds));
  return deadline && *deadline < t ? deadline : Deadline(t);
}

// Keeps the cheaper of two candidate pairs in `into`.
void KeepCheaper(std::optional<RobustnessPair>& into, std::optional<RobustnessPair> candidate) {
  if (candidate && (!into || candidate->cost() < into->cost())) {
    into = std::move(candidate);
  }
}

// The portfolio. The searches are strong in different places: the branch
// and bound's cost bounds prove minimal costs and small-graph answers
// quickly, clause learning proves r-robustness of large sparse graphs and
// finds cheap pairs in dense ones. So the branch and bound runs alone for
// options.solo_seconds (most graphs end there, and a thread would cost more
// than their whole search). A threshold question (bound 1) then gets
// options.local_search_steps_per_agent moves per agent of the local
// search, which finds the near-bisection pairs of large graphs in
// milliseconds where they exist (it cannot prove their absence). Then two
// threads search side by side, sharing the incumbent bound. The first is a
// branch and bound worker, the second the SAT search for
// options.sat_partner_seconds (1 s): long enough to contribute the cheap
// pairs it finds early in dense graphs, after which it has not finished a
// minimisation that the branch and bound did not (40-agent profiles), so
// its thread becomes a second worker; the workers take anchor pairs from
// one counter, and the search is over when both have run out or one
// search has finished the whole question. On the threshold question
// (bound 1) of graphs with more than options.bnb_partner_max_agents agents
// (64) closed sets are large, the branch and bound has never finished a
// proof that the SAT search did not (100-agent k-in digraphs), and the two
// threads run the plain and the saturated SAT formula, each faster on some
// of those graphs; the first to finish stops the other.
SearchResult PortfolioSearch(const Digraph& g, int r, int bound, bool first_only,
                             const RobustnessOptions& o) {
  const int n = g.num_agents();
  const bool fits_bnb = n <= kMaxBranchAndBound;
  const bool two_sats = n > o.bnb_partner_max_agents && bound == 1;
  if (!internal::SatFits(g, r, bound)) {
    // Too large a formula: the branch and bound alone (beyond its own size
    // limit the SAT search throws the error that names the formula size).
    return fits_bnb ? BranchAndBoundSearch(g, r, bound, first_only, o.deadline, nullptr)
                    : SatSearchResult(g, r, bound, first_only, o.deadline, nullptr);
  }
  if (!fits_bnb && !two_sats) {
    return SatSearchResult(g, r, bound, first_only, o.deadline, nullptr);
  }
  SearchResult result;
  if (fits_bnb) {
    result =
        BranchAndBoundSearch(g, r, bound, first_only, Within(o.solo_seconds, o.deadline), nullptr);
    if (result.complete || Passed(o.deadline)) return result;
  }
  if (bound == 1 && o.local_search_steps_per_agent > 0) {
    const int64_t steps = int64_t{o.local_search_steps_per_agent} * n;
    if (auto pair = internal::LocalSearchClosedPair(g, r, steps, o.deadline)) {
      result.best = MakePair(g, r, std::move(pair->first), std::move(pair->second));
      result.complete = true;  // cost 0: nothing is cheaper
      return result;
    }
    if (Passed(o.deadline)) {
      result.complete = false;
      return result;
    }
  }
  if (result.best) bound = result.best->cost();
  internal::SearchControl control(bound);
  // The SAT thread's result and, once it has become one, its branch and
  // bound worker's. A worker that finishes leaves the other worker its
  // anchor pair; anything else that finishes ends every search.
  SearchResult sat, second;
  std::atomic<bool> second_worker{false};
  std::exception_ptr sat_error;
  std::thread sat_thread([&] {
    try {
      sat = SatSearchResult(g, r, bound, first_only,
                            two_sats ? o.deadline : Within(o.sat_partner_seconds, o.deadline),
                            &control);
      if (!sat.complete && !two_sats && !control.stopped() && !Passed(o.deadline)) {
        second_worker = true;
        second =
            BranchAndBoundSearch(g, r, control.current_bound(), first_only, o.deadline, &control,
                                 /*shared_pairs=*/true);
      }
    } catch (...) {
      sat_error = std::current_exception();
    }
    if (!second_worker || (first_only && second.best)) control.stop = true;
  });
  SearchResult other = two_sats
                           ? SatSearchResult(g, r, bound, first_only, o.deadline, &control,
                                             /*saturated=*/true)
                           : BranchAndBoundSearch(g, r, bound, first_only, o.deadline, &control,
                                                  /*shared_pairs=*/true);
  if (two_sats || !second_worker || (first_only && other.best)) {
    control.stop = true;
  }
  sat_thread.join();
  if (sat_error) std::rethrow_exception(sat_error);
  result.complete = sat.complete || (other.complete && (!second_worker || second.complete));
  KeepCheaper(result.best, std::move(other.best));
  KeepCheaper(result.best, std::move(second.best));
  KeepCheaper(result.best, std::move(sat.best));
  return result;
}

SearchResult Search(const Digraph& g, int r, int bound, bool first_only,
                    const RobustnessOptions& o) {
  switch (o.algorithm) {
    case RobustnessAlgorithm::kExhaustive:
      return internal::ExhaustiveSearch(g, r, bound, first_only, o.deadline);
    case RobustnessAlgorithm::kBranchAndBound:
      return BranchAndBoundSearch(g, r, bound, first_only, o.deadline, nullptr);
    case RobustnessAlgorithm::kSat:
      return SatSearchResult(g, r, bound, first_only, o.deadline, nullptr);
    case RobustnessAlgorithm::kPortfolio:
      return PortfolioSearch(g, r, bound, first_only, o);
  }
  return {};
}

int MaxProfileR(int n) { return (n + 1) / 2; }

}  // namespace

std::string_view AlgorithmName(RobustnessAlgorithm a) {
  switch (a) {
    case RobustnessAlgorithm::kExhaustive:
      return "exhaustive";
    case RobustnessAlgorithm::kBranchAndBound:
      return "bnb";
    case RobustnessAlgorithm::kSat:
      return "sat";
    case RobustnessAlgorithm::kPortfolio:
      return "portfolio";
  }
  return "";
}

RobustnessAlgorithm ParseRobustnessAlgorithm(std::string_view name) {
  if (name == "exhaustive") return RobustnessAlgorithm::kExhaustive;
  if (name == "bnb") return RobustnessAlgorithm::kBranchAndBound;
  if (name == "sat") return RobustnessAlgorithm::kSat;
  if (name == "portfolio") return RobustnessAlgorithm::kPortfolio;
  throw InputError("algorithm", fmt::format("unknown algorithm '{}' (expected exhaustive, "
                                            "bnb, sat or portfolio)",
                                            name));
}

std::vector<int> ReachableSet(const Digraph& g, const std::vector<int>& s, int r) {
  std::vector<char> inside(g.num_agents(), 0);
  for (int v : s) inside[v] = 1;
  std::vector<int> x;
  for (int v : s) {
    int outside = 0;
    for (int u : g.in_neighbours(v)) outside += !inside[u];
    if (outside >= r) x.push_back(v);
  }
  std::sort(x.begin(), x.end());
  return x;
}

std::string CheckCertificate(const Digraph& g, int r, int s, const RobustnessPair& p) {
  const int n = g.num_agents();
  if (p.r != r) return fmt::format("certificate is for r = {}, not {}", p.r, r);
  std::vector<int> owner(n, 0);
  for (int side = 1; side <= 2; ++side) {
    const std::vector<int>& set = side == 1 ? p.s1 : p.s2;
    if (set.empty()) return fmt::format("S{} is empty", side);
    for (int v : set) {
      if (v < 0 || v >= n) {
        return fmt::format("S{} names agent {} outside 1..{}", side, v + 1, n);
      }
      if (owner[v]) {
        return fmt::format("agent {} is listed twice in S1 u S2", v + 1);
      }
      owner[v] = side;
    }
  }
  auto x1 = ReachableSet(g, p.s1, r), x2 = ReachableSet(g, p.s2, r);
  if (x1 != p.x1) return fmt::format("X^{}_S1 is {}, not {}", r, x1, p.x1);
  if (x2 != p.x2) return fmt::format("X^{}_S2 is {}, not {}", r, x2, p.x2);
  if (x1.size() == p.s1.size()) return "X^r_S1 = S1";
  if (x2.size() == p.s2.size()) return "X^r_S2 = S2";
  if (static_cast<int>(x1.size() + x2.size()) >= s) {
    return fmt::format("|X^r_S1| + |X^r_S2| = {} >= s = {}", x1.size() + x2.size(), s);
  }
  return "";
}

RobustnessDecision DecideRobustness(const Digraph& g, int r, int s, const RobustnessOptions& o) {
  if (r < 1) throw InputError("r", fmt::format("must be >= 1, got {}", r));
  if (s < 1 || s > g.num_agents()) {
    throw InputError("s", fmt::format("must be in 1..{} (the number of "
                                      "agents), got {}",
                                      g.num_agents(), s));
  }
  CheckSize(g, o.algorithm);
  SearchResult res = Search(g, r, s, /*first_only=*/true, o);
  RobustnessDecision d;
  if (res.best) {
    d.verdict = Verdict::kNotRobust;
    d.certificate = std::move(res.best);
  } else {
    d.verdict = res.complete ? Verdict::kRobust : Verdict::kUndecided;
  }
  return d;
}

MinCostResult MinAdmissibleCost(const Digraph& g, int r, const RobustnessOptions& o) {
  if (r < 1) throw InputError("r", fmt::format("must be >= 1, got {}", r));
  CheckSize(g, o.algorithm);
  const int n = g.num_agents();
  SearchResult res = Search(g, r, n, /*first_only=*/false, o);
  MinCostResult m;
  m.upper = res.best ? res.best->cost() : n;
  m.lower = res.complete ? m.upper : 0;
  m.witness = std::move(res.best);
  return m;
}

bool RobustnessProfile::complete() const { return s_lower == s_upper; }

RobustnessProfile ComputeProfile(const Digraph& g, const RobustnessOptions& o) {
  CheckSize(g, o.algorithm);
  const int n = g.num_agents();
  const int rmax = MaxProfileR(n);
  RobustnessProfile p;
  p.num_agents = n;
  p.s_lower.assign(rmax, 0);
  p.s_upper.assign(rmax, n);
  p.witness.assign(rmax, std::nullopt);
  if (o.algorithm == RobustnessAlgorithm::kExhaustive) {
    // The baseline computes every r on its own.
    for (int r = 1; r <= rmax; ++r) {
      MinCostResult m = MinAdmissibleCost(g, r, o);
      p.s_lower[r - 1] = m.lower;
      p.s_upper[r - 1] = m.upper;
      p.witness[r - 1] = std::move(m.witness);
    }
  } else {
    // The threshold first: g is r-robust iff m_r >= 1, and the search for a
    // pair of cost 0 (two disjoint sets in which no agent has r in-neighbours
    // outside its own set) is the most constrained there is. A pair of cost
    // 0 for r is one for every larger r (X^{r+1}_S is a subset of X^r_S), so
    // the first r that fails settles all the larger ones.
    for (int r = 1; r <= rmax; ++r) {
      SearchResult res = Search(g, r, 1, /*first_only=*/true, o);
      if (res.best) {
        for (int q = r; q <= rmax; ++q) {
          p.s_lower[q - 1] = p.s_upper[q - 1] = 0;
          p.witness[q - 1] = MakePair(g, q, res.best->s1, res.best->s2);
        }
        break;
      }
      if (!res.complete) break;
      p.s_lower[r - 1] = 1;
    }
    // Then m_r below the threshold by minimization. m_r <= m_{r-1}: an
    // admissible pair for r-1 is admissible for r and costs no more, so only
    // pairs cheaper than m_{r-1} are searched.
    for (int r = 1; r <= rmax && p.s_upper[r - 1] > 0; ++r) {
      const int i = r - 1;
      std::optional<RobustnessPair> prev;
      int bound = n;
      if (i > 0) {
        bound = p.s_upper[i - 1];
        if (p.witness[i - 1]) {
          prev = MakePair(g, r, p.witness[i - 1]->s1, p.witness[i - 1]->s2);
          bound = std::min(bound, prev->cost());
        }
      }
      SearchResult res;
      if (bound > p.s_lower[i]) {
        res = Search(g, r, bound, /*first_only=*/false, o);
      }
      if (res.best) {
        p.witness[i] = std::move(res.best);
        p.s_upper[i] = p.witness[i]->cost();
      } else {
        p.witness[i] = std::move(prev);
        p.s_upper[i] = bound;
      }
      if (res.complete) p.s_lower[i] = p.s_upper[i];
    }
  }
  // r-robust iff s_max(r) >= 1; refuting r refutes every larger r.
  p.max_r_lower = 0;
  while (p.max_r_lower < rmax && p.s_lower[p.max_r_lower] >= 1) ++p.max_r_lower;
  p.max_r_upper = 0;
  while (p.max_r_upper < rmax && p.s_upper[p.max_r_upper] >= 1) ++p.max_r_upper;
  return p;
}

MaxRResult MaxRobustness(const Digraph& g, const RobustnessOptions& o) {
  CheckSize(g, o.algorithm);
  const int rmax = MaxProfileR(g.num_agents());
  MaxRResult m;
  for (int r = 1; r <= rmax; ++r) {
    RobustnessDecision d = DecideRobustness(g, r, 1, o);
    if (d.verdict == Verdict::kNotRobust) {
      m.lower = m.upper = r - 1;
      m.witness = std::move(d.certificate);
      return m;
    }
    if (d.verdict == Verdict::kUndecided) {
      // An agent v with in-degree d < r >= 2 refutes r: S1 = {v} keeps v a
      // T-node and in S2 = V \ {v} every agent has at most one in-neighbour
      // (v) outside, so both X sets are empty.
      int min_degree = g.in_degree(0);
      for (int v = 1; v < g.num_agents(); ++v) {
        min_degree = std::min(min_degree, g.in_degree(v));
      }
      m.lower = r - 1;
      m.upper = std::max(m.lower, std::min(rmax, std::max(1, min_degree)));
      return m;
    }
  }
  m.lower = m.upper = rmax;
  return m;
}

}  // namespace dpmsr
