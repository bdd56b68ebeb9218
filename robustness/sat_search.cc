#include "robustness/sat_search.h"

#include <cadical.hpp>

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "model/input_error.h"
#include "robustness/robustness.h"

namespace dpmsr::internal {
namespace {

// Clauses over DIMACS literals (variable v > 0 is literal v, its negation
// -v), added straight to the solver.
class Cnf {
 public:
  Cnf(CaDiCaL::Solver& solver, int num_fixed_vars) : solver_(solver), next_(num_fixed_vars + 1) {}

  int NewVar() { return next_++; }

  void Clause(std::span<const int> literals) {
    for (int l : literals) solver_.add(l);
    solver_.add(0);
  }
  void Clause(std::initializer_list<int> literals) {
    Clause(std::span<const int>(literals.begin(), literals.size()));
  }

  // The totalizer of Bailleux & Boufkhad (CP 2003), truncated at k: returns
  // o[0..min(k, |lits|) - 1] with "at least j+1 of lits true" implying
  // o[j]. Only that direction is encoded, which is all an upper bound needs.
  std::vector<int> Totalizer(std::span<const int> lits, int k) {
    if (lits.size() == 1) return {lits[0]};
    const size_t half = lits.size() / 2;
    std::vector<int> left = Totalizer(lits.first(half), k);
    std::vector<int> right = Totalizer(lits.subspan(half), k);
    const int size = std::min<int>(k, left.size() + right.size());
    std::vector<int> out(size);
    for (int& o : out) o = NewVar();
    for (int i = 0; i <= static_cast<int>(left.size()); ++i) {
      for (int j = 0; j <= static_cast<int>(right.size()); ++j) {
        if (i + j == 0 || i + j > size) continue;
        std::vector<int> c;
        if (i > 0) c.push_back(-left[i - 1]);
        if (j > 0) c.push_back(-right[j - 1]);
        c.push_back(out[i + j - 1]);
        Clause(c);
      }
    }
    return out;
  }

  // guard -> at most k of lits are true (guard = 0: unconditionally).
  void AtMost(std::span<const int> lits, int k, int guard) {
    if (k >= static_cast<int>(lits.size())) return;
    if (k == 0) {
      for (int l : lits) {
        if (guard)
          Clause({-l, -guard});
        else
          Clause({-l});
      }
      return;
    }
    std::vector<int> o = Totalizer(lits, k + 1);
    if (guard)
      Clause({-o[k], -guard});
    else
      Clause({-o[k]});
  }

 private:
  CaDiCaL::Solver& solver_;
  int next_;
};

class StopTerminator : public CaDiCaL::Terminator {
 public:
  StopTerminator(const Deadline& deadline, const SearchControl* control)
      : deadline_(deadline), control_(control) {}
  bool terminate() override { return (control_ && control_->stopped()) || Passed(deadline_); }

 private:
  Deadline deadline_;
  const SearchControl* control_;
};

// About the number of clauses of the formula: a totalizer over d inputs
// truncated at k has at most about d * k.
long EstimatedClauses(const Digraph& g, int r, int bound) {
  const int n = g.num_agents();
  long clauses = 2L * n * bound;
  for (int v = 0; v < n; ++v) {
    clauses += 2L * g.in_degree(v) * std::min(g.in_degree(v), r);
  }
  return clauses;
}

// The membership variables, the formula's first 2n: a(v) says that agent v
// is in S1, b(v) that it is in S2.
struct Membership {
  int n;
  int a(int v) const { return 1 + v; }
  int b(int v) const { return 1 + n + v; }
};

// The T-node literals of every agent for S1 and S2 and the cost literals y.
struct PairLiterals {
  std::vector<int> t1, t2, y;
  bool stopped = false;  // the stop came before every clause was added
};

// Adds the clauses of SatSearch's formula that both cases share (every
// item of its comment but the symmetry breaking) and returns their
// literals; with bound == 1 the T-node literals are the membership ones and
// there is no y. Stops early (PairLiterals::stopped) when `stop` says so.
PairLiterals AddPairClauses(const Digraph& g, int r, int bound, const Membership& m, Cnf& cnf,
                            StopTerminator& stop) {
  const int n = m.n;
  PairLiterals lits;
  std::vector<int>& t1 = lits.t1;
  std::vector<int>& t2 = lits.t2;
  t1.resize(n);
  t2.resize(n);
  for (int v = 0; v < n; ++v) {
    cnf.Clause({-m.a(v), -m.b(v)});
    if (bound == 1) {
      t1[v] = m.a(v);
      t2[v] = m.b(v);
      continue;
    }
    t1[v] = cnf.NewVar();
    t2[v] = cnf.NewVar();
    int y1 = cnf.NewVar(), y2 = cnf.NewVar();
    cnf.Clause({-t1[v], m.a(v)});
    cnf.Clause({-t2[v], m.b(v)});
    cnf.Clause({-m.a(v), t1[v], y1});
    cnf.Clause({-m.b(v), t2[v], y2});
    lits.y.push_back(y1);
    lits.y.push_back(y2);
  }
  for (int v = 0; v < n; ++v) {
    // The totalizers of dense graphs take seconds to build: the deadline is
    // looked at every 16 agents.
    if (v % 16 == 0 && stop.terminate()) {
      lits.stopped = true;
      return lits;
    }
    std::vector<int> out1, out2;
    for (int u : g.in_neighbours(v)) {
      out1.push_back(-m.a(u));
      out2.push_back(-m.b(u));
    }
    cnf.AtMost(out1, r - 1, t1[v]);
    cnf.AtMost(out2, r - 1, t2[v]);
  }
  cnf.Clause(t1);
  cnf.Clause(t2);
  return lits;
}

// S1 and S2 of the solver's model.
std::pair<std::vector<int>, std::vector<int>> ModelPair(CaDiCaL::Solver& solver,
                                                        const Membership& m) {
  std::pair<std::vector<int>, std::vector<int>> pair;
  for (int v = 0; v < m.n; ++v) {
    if (solver.val(m.a(v)) > 0) pair.first.push_back(v);
    if (solver.val(m.b(v)) > 0) pair.second.push_back(v);
  }
  return pair;
}

// The saturated formula's extra clauses (bound == 1): an agent v in neither
// set with q_v in-neighbours in S1 could join S1 (it is closed there, and
// the others only gain), so adding such agents to a pair until none is left
// gives a pair, with the same anchor, in which every agent of neither set
// has fewer than q_v in-neighbours in S1 and in S2; requiring that keeps
// every answer, and the exclusions of SearchClosedPair stay sound (a
// saturated pair never takes an agent that is in no pair). Measured: it
// helps k-in digraphs with k <= 7 and slows k >= 8, so the portfolio runs it
// next to the plain formula. False when `stop` said stop before the clauses
// were all added.
bool AddSaturationClauses(const Digraph& g, int r, const Membership& m, Cnf& cnf,
                          StopTerminator& stop) {
  for (int v = 0; v < m.n; ++v) {
    if (v % 16 == 0 && stop.terminate()) return false;
    const int q = g.in_degree(v) - r + 1;
    if (q <= 0) {  // v is closed on its own: it joins any set
      cnf.Clause({m.a(v), m.b(v)});
      continue;
    }
    std::vector<int> in1, in2;
    for (int u : g.in_neighbours(v)) {
      in1.push_back(m.a(u));
      in2.push_back(m.b(u));
    }
    const int neither = cnf.NewVar();
    cnf.Clause({-neither, -m.a(v)});
    cnf.Clause({-neither, -m.b(v)});
    cnf.Clause({m.a(v), m.b(v), neither});
    cnf.AtMost(in1, q - 1, neither);
    cnf.AtMost(in2, q - 1, neither);
  }
  return true;
}

// The threshold search (bound == 1): two disjoint closed sets, one anchor at
// a time (cube and conquer): "some pair has `best` in S1" unsatisfiable
// means, by the swap symmetry, that no pair uses `best` at all, so it is
// excluded for good and the solver keeps what it learnt. An agent with
// fewer than q_v = d_v - r + 1 in-neighbours left cannot be in a closed set
// (peeling). Anchors by most out-neighbours that their exclusion peels at
// once, then by most out-neighbours left: excluding them peels most.
SatOutcome SearchClosedPair(const Digraph& g, int r, const Membership& m, CaDiCaL::Solver& solver,
                            Cnf& cnf) {
  const int n = m.n;
  SatOutcome result;
  const OutNeighbourLists out(g);
  std::vector<char> excluded(n, 0);
  std::vector<int> left(n);  // in-neighbours not excluded
  for (int v = 0; v < n; ++v) left[v] = g.in_degree(v);
  auto peelable = [&](int v) { return left[v] < g.in_degree(v) - r + 1; };
  std::vector<int> queue;
  auto mark = [&](int v) {
    excluded[v] = 1;
    cnf.Clause({-m.a(v)});
    cnf.Clause({-m.b(v)});
    queue.push_back(v);
  };
  // Excludes the marked agents' out-neighbours that become peelable.
  auto peel = [&] {
    while (!queue.empty()) {
      int u = queue.back();
      queue.pop_back();
      for (int w : out.out_neighbours(u)) {
        --left[w];
        if (!excluded[w] && peelable(w)) mark(w);
      }
    }
  };
  for (int v = 0; v < n; ++v) {
    if (peelable(v)) mark(v);
  }
  peel();
  for (;;) {
    // Score: the out-neighbours that excluding v peels at once (one
    // in-neighbour short of peelable), then those left at all.
    int best = -1;
    int64_t best_score = -1;
    for (int v = 0; v < n; ++v) {
      if (excluded[v]) continue;
      int64_t score = 0;
      for (int w : out.out_neighbours(v)) {
        if (!excluded[w]) score += 1 + (left[w] == g.in_degree(w) - r + 1 ? int64_t{n} : 0);
      }
      if (score > best_score) best = v, best_score = score;
    }
    if (best < 0) break;  // every agent excluded: no pair
    solver.assume(m.a(best));
    const int status = solver.solve();
    if (status == 10) {
      result.pair = ModelPair(solver, m);
      break;
    }
    if (status != 20) {
      result.complete = false;
      break;
    }
    mark(best);
    peel();
  }
  return result;
}

// The search with costs allowed (bound > 1): the lowest T-node of the pair
// is in S1 (prefix variables p_v = "some t1_u with u < v" keep this linear
// in n), and the cost is lowered after every model until the formula is
// unsatisfiable.
SatOutcome MinimiseCost(const Digraph& g, int r, int bound, bool first_only, SearchControl* control,
                        const Membership& m, const PairLiterals& lits, CaDiCaL::Solver& solver,
                        Cnf& cnf) {
  SatOutcome result;
  cnf.Clause({-lits.t2[0]});
  int prefix = 0;  // p_v; none for v = 0 (no u < 0)
  for (int v = 1; v < m.n; ++v) {
    int p = cnf.NewVar();
    cnf.Clause({-lits.t1[v - 1], p});
    if (prefix) cnf.Clause({-prefix, p});
    cnf.Clause({-lits.t2[v], p});
    prefix = p;
  }
  // at_least[j]: sum y >= j + 1 (implied)
  const std::vector<int> at_least = cnf.Totalizer(lits.y, bound);
  cnf.Clause({-at_least[bound - 1]});
  int current = bound;
  for (;;) {
    if (control && control->current_bound() < current) {
      current = control->current_bound();
      if (current <= 0) break;  // a pair of cost 0 is known: none is cheaper
      cnf.Clause({-at_least[current - 1]});
    }
    const int status = solver.solve();
    if (status == 20) break;  // unsatisfiable: no cheaper pair
    if (status != 10) {
      result.complete = false;
      break;
    }
    result.pair = ModelPair(solver, m);
    const int cost = static_cast<int>(ReachableSet(g, result.pair->first, r).size() +
                                      ReachableSet(g, result.pair->second, r).size());
    if (control) control->Offer(cost);
    if (first_only || cost == 0) break;
    current = cost;
    cnf.Clause({-at_least[cost - 1]});  // from now on: sum y < cost
  }
  return result;
}

}  // namespace

bool SatFits(const Digraph& g, int r, int bound) {
  return EstimatedClauses(g, r, bound) <= kMaxSatClauses;
}

// The formula, for agents v (a_v: v in S1, b_v: v in S2):
//  * not (a_v and b_v);
//  * T-node literals t1_v -> a_v, t2_v -> b_v, and t1_v -> at most r-1 of
//    v's in-neighbours outside S1 (at most r-1 of the not a_u), likewise for
//    t2_v: a true t1_v means v is in S1 \ X^r_S1;
//  * some t1_v and some t2_v (the pair is admissible);
//  * cost: y1_v >= a_v and not t1_v (likewise y2_v), and sum y < bound. A
//    node of X^r_S1 cannot have t1_v, so sum y >= |X^r_S1| + |X^r_S2|, and
//    any admissible pair satisfies the formula with y = its X sets;
//  * the swap symmetry of S1 and S2 broken (SearchClosedPair and
//    MinimiseCost, one for each case).
// When bound == 1 no node may cost anything: t1_v is a_v itself, no y, and
// the pair is two disjoint closed sets.
SatOutcome SatSearch(const Digraph& g, int r, int bound, bool first_only, const Deadline& deadline,
                     SearchControl* control, bool saturated) {
  const int n = g.num_agents();
  if (n < 2 || bound < 1) return {};
  if (const long clauses = EstimatedClauses(g, r, bound); clauses > kMaxSatClauses) {
    throw InputError("graph", fmt::format("the SAT formula for r = {} would hold about {} "
                                          "clauses (at most {}); try --algorithm bnb",
                                          r, clauses, kMaxSatClauses));
  }
  CaDiCaL::Solver solver;
  // No messages on stdout (CaDiCaL reports, e.g., an exclusion that
  // falsifies "some agent in S1" as "c found falsified original clause").
  solver.set("quiet", 1);
  // Stable mode measured 5-10% faster on the closed-pair formulas (options
  // must be set before the first clause).
  if (bound == 1) solver.set("stabilizeonly", 1);
  const Membership m{n};
  Cnf cnf(solver, 2 * n);
  StopTerminator terminator(deadline, control);
  const PairLiterals lits = AddPairClauses(g, r, bound, m, cnf, terminator);
  SatOutcome result;
  if (lits.stopped ||
      (bound == 1 && saturated && !AddSaturationClauses(g, r, m, cnf, terminator))) {
    result.complete = false;
    return result;
  }
  solver.connect_terminator(&terminator);
  if (bound == 1) {
    result = SearchClosedPair(g, r, m, solver, cnf);
  } else {
    result = MinimiseCost(g, r, bound, first_only, control, m, lits, solver, cnf);
  }
  solver.disconnect_terminator();
  return result;
}

}  // namespace dpmsr::internal
