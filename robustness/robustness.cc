#include "robustness/robustness.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "model/input_error.h"
#include "robustness/branch_and_bound.h"
#include "robustness/exhaustive_search.h"
#include "robustness/portfolio.h"
#include "robustness/search_result.h"

namespace dpmsr {
namespace {

using internal::MakePair;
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

SearchResult Search(const Digraph& g, int r, int bound, bool first_only,
                    const RobustnessOptions& o) {
  const Deadline deadline = internal::DeadlineOf(o);
  switch (o.algorithm) {
    case RobustnessAlgorithm::kExhaustive:
      return internal::ExhaustiveSearch(g, r, bound, first_only, deadline);
    case RobustnessAlgorithm::kBranchAndBound:
      return internal::BranchAndBoundSearch(g, r, bound, first_only, deadline, nullptr);
    case RobustnessAlgorithm::kSat:
      return internal::SatSearchResult(g, r, bound, first_only, deadline, nullptr);
    case RobustnessAlgorithm::kPortfolio:
      return internal::PortfolioSearch(g, r, bound, first_only, o);
  }
  return {};
}

int MaxProfileR(int n) { return (n + 1) / 2; }

bool UsesProofs(const RobustnessOptions& o) {
  return o.algorithm == RobustnessAlgorithm::kPortfolio && o.proof_work > 0;
}

// The seed search's work for g: none up to o.large_graph_agents agents,
// where the searches answer in milliseconds and a seed search that fails
// costs as much (25-agent profiles: 32% slower in total with it).
int64_t SeedWork(const Digraph& g, const RobustnessOptions& o) {
  return g.num_agents() > o.large_graph_agents ? o.proof_work : 0;
}

// The portfolio's proofs of a whole profile (sufficient_conditions.h).
std::vector<RobustnessProof> PortfolioProofs(const Digraph& g, const RobustnessOptions& o) {
  if (SeedWork(g, o) > 0) return ProveRobustness(g, o.proof_work, internal::DeadlineOf(o));
  std::vector<RobustnessProof> proofs;
  if (std::optional<RobustnessProof> p = MinInDegreeProof(g)) proofs.push_back(std::move(*p));
  return proofs;
}

// Sets p's bounds of max r from its entries: r-robust iff s_max(r) >= 1,
// and refuting r refutes every larger r.
void SetMaxRBounds(RobustnessProfile& p) {
  const int rmax = static_cast<int>(p.s_lower.size());
  p.max_r_lower = 0;
  while (p.max_r_lower < rmax && p.s_lower[p.max_r_lower] >= 1) ++p.max_r_lower;
  p.max_r_upper = 0;
  while (p.max_r_upper < rmax && p.s_upper[p.max_r_upper] >= 1) ++p.max_r_upper;
}

}  // namespace

std::string_view AlgorithmName(RobustnessAlgorithm a) {
  return NameOf(kRobustnessAlgorithmNames, a);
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
  RobustnessDecision d;
  if (UsesProofs(o)) {
    // (r,s) follows from (r+s-1)-robustness (Lemma `lemma:robust graphs`).
    std::optional<RobustnessProof> proof = MinInDegreeProof(g);
    if ((!proof || ProvenS(*proof, r, g.num_agents()) < s) && SeedWork(g, o) > 0) {
      proof = FindPercolatingSeed(g, r + s - 1, SeedWork(g, o), internal::DeadlineOf(o));
    }
    if (proof && ProvenS(*proof, r, g.num_agents()) >= s) {
      d.verdict = Verdict::kRobust;
      d.proof = std::move(proof);
      return d;
    }
  }
  CheckSize(g, o.algorithm);
  SearchResult res = Search(g, r, s, /*first_only=*/true, o);
  if (res.best) {
    d.verdict = Verdict::kNotRobust;
    d.certificate = std::move(res.best);
  } else {
    d.verdict = res.complete ? Verdict::kRobust : Verdict::kUndecided;
  }
  return d;
}

bool IsRobust(const Digraph& g, int r, int s) {
  RobustnessOptions options;
  options.algorithm = RobustnessAlgorithm::kBranchAndBound;
  return DecideRobustness(g, r, s, options).verdict == Verdict::kRobust;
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
  if (!UsesProofs(o)) CheckSize(g, o.algorithm);
  const int n = g.num_agents();
  const int rmax = MaxProfileR(n);
  RobustnessProfile p;
  p.num_agents = n;
  p.s_lower.assign(rmax, 0);
  p.s_upper.assign(rmax, n);
  p.witness.assign(rmax, std::nullopt);
  const auto publish = [&] {
    if (!o.on_profile_bounds) return;
    SetMaxRBounds(p);
    o.on_profile_bounds(p);
  };
  if (UsesProofs(o)) {
    p.proofs = PortfolioProofs(g, o);
    for (const RobustnessProof& proof : p.proofs) {
      for (int r = 1; r <= rmax; ++r) {
        p.s_lower[r - 1] = std::max(p.s_lower[r - 1], ProvenS(proof, r, n));
      }
    }
    // The searches' size limit applies once some entry needs a search.
    if (std::ranges::any_of(p.s_lower, [n](int s) { return s < n; })) CheckSize(g, o.algorithm);
  }
  publish();
  if (o.algorithm == RobustnessAlgorithm::kExhaustive) {
    // The baseline computes every r on its own.
    for (int r = 1; r <= rmax; ++r) {
      MinCostResult m = MinAdmissibleCost(g, r, o);
      p.s_lower[r - 1] = m.lower;
      p.s_upper[r - 1] = m.upper;
      p.witness[r - 1] = std::move(m.witness);
      publish();
    }
  } else {
    // The threshold first: g is r-robust iff m_r >= 1, and the search for a
    // pair of cost 0 (two disjoint sets in which no agent has r in-neighbours
    // outside its own set) is the most constrained there is. A pair of cost
    // 0 for r is one for every larger r (X^{r+1}_S is a subset of X^r_S), so
    // the first r that fails settles all the larger ones.
    for (int r = 1; r <= rmax; ++r) {
      if (p.s_lower[r - 1] >= 1) continue;  // proved without search
      SearchResult res = Search(g, r, 1, /*first_only=*/true, o);
      if (res.best) {
        for (int q = r; q <= rmax; ++q) {
          p.s_lower[q - 1] = p.s_upper[q - 1] = 0;
          p.witness[q - 1] = MakePair(g, q, res.best->s1, res.best->s2);
        }
        publish();
        break;
      }
      if (!res.complete) break;
      p.s_lower[r - 1] = 1;
      publish();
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
      if (res.complete || p.s_upper[i] <= p.s_lower[i]) p.s_lower[i] = p.s_upper[i];
      publish();
    }
  }
  SetMaxRBounds(p);
  return p;
}

MaxRResult MaxRobustness(const Digraph& g, const RobustnessOptions& o) {
  const int rmax = MaxProfileR(g.num_agents());
  // The thresholds the sufficient conditions prove need no search.
  int proven = 0;
  if (UsesProofs(o)) {
    for (const RobustnessProof& proof : PortfolioProofs(g, o)) {
      proven = std::max(proven, proof.r);
    }
  }
  MaxRResult m;
  if (proven >= rmax) {
    m.lower = m.upper = rmax;
    return m;
  }
  CheckSize(g, o.algorithm);
  for (int r = proven + 1; r <= rmax; ++r) {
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
