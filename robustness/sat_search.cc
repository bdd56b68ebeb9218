#include "robustness/sat_search.h"

#include <cadical.hpp>

#include <algorithm>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "model/input_error.h"
#include "robustness/robustness.h"

namespace dpmsr::internal {
namespace {

using Clock = std::chrono::steady_clock;

// Clauses over DIMACS literals (variable v > 0 is literal v, its negation
// -v), added straight to the solver.
class Cnf {
 public:
  Cnf(CaDiCaL::Solver& solver, int num_fixed_vars)
      : solver_(solver), next_(num_fixed_vars + 1) {}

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
        if (guard) Clause({-l, -guard}); else Clause({-l});
      }
      return;
    }
    std::vector<int> o = Totalizer(lits, k + 1);
    if (guard) Clause({-o[k], -guard}); else Clause({-o[k]});
  }

 private:
  CaDiCaL::Solver& solver_;
  int next_;
};

class StopTerminator : public CaDiCaL::Terminator {
 public:
  StopTerminator(const std::optional<Clock::time_point>& deadline,
                 const SearchControl* control)
      : deadline_(deadline), control_(control) {}
  bool terminate() override {
    return (control_ && control_->stopped()) ||
           (deadline_ && Clock::now() >= *deadline_);
  }

 private:
  std::optional<Clock::time_point> deadline_;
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

// |X^r_S| for S given by membership.
int XSize(const Digraph& g, const std::vector<char>& in, int r) {
  int x = 0;
  for (int v = 0; v < g.num_agents(); ++v) {
    if (!in[v]) continue;
    int outside = 0;
    for (int u : g.in_neighbours(v)) outside += !in[u];
    x += outside >= r;
  }
  return x;
}

}  // namespace

// The formula, for agents v (a_v: v in S1, b_v: v in S2):
//  * not (a_v and b_v);
//  * T-node literals t1_v -> a_v, t2_v -> b_v, and t1_v -> at most r-1 of
//    v's in-neighbours outside S1 (at most r-1 of the not a_u), likewise for
//    t2_v: a true t1_v means v is in S1 \ X^r_S1;
//  * some t1_v and some t2_v (the pair is admissible);
//  * cost: y1_v >= a_v and not t1_v (likewise y2_v), and sum y < bound. A
//    node of X^r_S1 cannot have t1_v, so sum y >= |X^r_S1| + |X^r_S2|, and
//    any admissible pair satisfies the formula with y = its X sets;
//  * symmetry: the lowest T-node of the pair is in S1 (swapping S1 and S2
//    maps any admissible pair to one that obeys this; prefix variables p_v
//    = "some t1_u with u < v" keep it linear in n).
// When bound == 1 no node may cost anything: t1_v is a_v itself, no y.
bool SatFits(const Digraph& g, int r, int bound) {
  return EstimatedClauses(g, r, bound) <= kMaxSatClauses;
}

SatOutcome SatSearch(const Digraph& g, int r, int bound, bool first_only,
                     const std::optional<Clock::time_point>& deadline,
                     SearchControl* control) {
  const int n = g.num_agents();
  SatOutcome result;
  if (n < 2 || bound < 1) return result;
  if (const long clauses = EstimatedClauses(g, r, bound);
      clauses > kMaxSatClauses) {
    throw InputError(
        "graph", fmt::format("the SAT formula for r = {} would hold about {} "
                             "clauses (at most {}); try --algorithm bnb",
                             r, clauses, kMaxSatClauses));
  }
  CaDiCaL::Solver solver;
  auto a = [](int v) { return 1 + v; };
  auto b = [n](int v) { return 1 + n + v; };
  Cnf cnf(solver, 2 * n);
  std::vector<int> t1(n), t2(n), y;
  for (int v = 0; v < n; ++v) {
    cnf.Clause({-a(v), -b(v)});
    if (bound == 1) {
      t1[v] = a(v);
      t2[v] = b(v);
      continue;
    }
    t1[v] = cnf.NewVar();
    t2[v] = cnf.NewVar();
    int y1 = cnf.NewVar(), y2 = cnf.NewVar();
    cnf.Clause({-t1[v], a(v)});
    cnf.Clause({-t2[v], b(v)});
    cnf.Clause({-a(v), t1[v], y1});
    cnf.Clause({-b(v), t2[v], y2});
    y.push_back(y1);
    y.push_back(y2);
  }
  for (int v = 0; v < n; ++v) {
    std::vector<int> out1, out2;
    for (int u : g.in_neighbours(v)) {
      out1.push_back(-a(u));
      out2.push_back(-b(u));
    }
    cnf.AtMost(out1, r - 1, t1[v]);
    cnf.AtMost(out2, r - 1, t2[v]);
  }
  cnf.Clause(t1);
  cnf.Clause(t2);
  cnf.Clause({-t2[0]});
  int prefix = 0;  // p_v; none for v = 0 (no u < 0)
  for (int v = 1; v < n; ++v) {
    int p = cnf.NewVar();
    cnf.Clause({-t1[v - 1], p});
    if (prefix) cnf.Clause({-prefix, p});
    cnf.Clause({-t2[v], p});
    prefix = p;
  }
  std::vector<int> at_least;  // at_least[j]: sum y >= j + 1 (implied)
  if (bound > 1) {
    at_least = cnf.Totalizer(y, bound);
    cnf.Clause({-at_least[bound - 1]});
  }

  StopTerminator terminator(deadline, control);
  solver.connect_terminator(&terminator);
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
    std::vector<char> in1(n), in2(n);
    std::vector<int> s1, s2;
    for (int v = 0; v < n; ++v) {
      in1[v] = solver.val(a(v)) > 0;
      in2[v] = solver.val(b(v)) > 0;
      if (in1[v]) s1.push_back(v);
      if (in2[v]) s2.push_back(v);
    }
    result.pair.emplace(std::move(s1), std::move(s2));
    const int cost = XSize(g, in1, r) + XSize(g, in2, r);
    if (control) control->Offer(cost);
    if (first_only || cost == 0) break;
    current = cost;
    cnf.Clause({-at_least[cost - 1]});  // from now on: sum y < cost
  }
  solver.disconnect_terminator();
  return result;
}

}  // namespace dpmsr::internal
