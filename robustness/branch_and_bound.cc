#include "robustness/branch_and_bound.h"

#include <algorithm>
#include <vector>

#include "model/debug_check.h"

namespace dpmsr::internal {
namespace {

// Thrown by Poll when the search must end; Run catches it and returns an
// incomplete result.
struct TimedOut {};

}  // namespace

// The members are defined inline, as they were when defined in the class:
// with that hint GCC inlines the propagation helpers (SideX, NeedOf,
// SizeCosts, ...) into Propagate and Search, which the search's speed
// depends on. BranchAndBoundSearch, at the end, instantiates the class.

template <int W>
BranchAndBound<W>::BranchAndBound(const Digraph& g, int r, const Deadline& deadline,
                                  SearchControl* control)
    : g_(g),
      n_(g.num_agents()),
      r_(r),
      deadline_(deadline),
      control_(control),
      all_(FirstBits<W>(n_)),
      in_(n_),
      agent_(n_),
      q_(n_),
      base_(n_),
      side1_(n_),
      side2_(n_) {
  // Internal node k is agent agent_[k]; agents by decreasing in-degree, so
  // the first anchors need many in-neighbours inside and propagate most.
  for (int v = 0; v < n_; ++v) agent_[v] = v;
  std::stable_sort(agent_.begin(), agent_.end(),
                   [&](int u, int v) { return g.in_degree(u) > g.in_degree(v); });
  std::vector<int> node(n_);
  for (int k = 0; k < n_; ++k) node[agent_[k]] = k;
  for (int k = 0; k < n_; ++k) {
    for (int u : g.in_neighbours(agent_[k])) in_[k].Set(node[u]);
    q_[k] = g.in_degree(agent_[k]) - r + 1;
  }
}

template <int W>
inline SearchResult BranchAndBound<W>::Run(int bound, bool first_only, bool shared_pairs) {
  DPMSR_DCHECK(!shared_pairs || control_);
  bound_ = bound;
  first_only_ = first_only;
  SearchResult result;
  const int pairs = n_ * (n_ - 1) / 2;
  int next = 0;
  try {
    while (!Done()) {
      int i = shared_pairs ? control_->next_anchor_pair.fetch_add(1, std::memory_order_relaxed)
                           : next++;
      if (i >= pairs) break;
      int a = 0;  // pair i in the order (0, 1), (0, 2), ..., (1, 2), ...
      while (i >= n_ - 1 - a) {
        i -= n_ - 1 - a;
        ++a;
      }
      const int b = a + 1 + i;
      Poll();
      State s;
      s.not_t1 = FirstBits<W>(a);
      s.not_t2 = FirstBits<W>(b);
      s.no2.Set(a);
      s.no0.Set(a);
      s.must1.Set(a);
      s.no1.Set(b);
      s.no0.Set(b);
      s.must2.Set(b);
      Info info;
      if (Propagate(s, info)) Search(s, info);
    }
  } catch (const TimedOut&) {
    result.complete = false;
  }
  if (found_) {
    result.best = MakePair(g_, r_, Agents(best1_), Agents(best2_));
  }
  return result;
}

template <int W>
inline bool BranchAndBound<W>::Done() const {
  return first_only_ && found_;
}

template <int W>
inline void BranchAndBound<W>::Poll() {
  if (Passed(deadline_)) throw TimedOut{};
  if (control_) {
    if (control_->stopped()) throw TimedOut{};
    bound_ = std::min(bound_, control_->current_bound());
  }
}

template <int W>
inline std::vector<int> BranchAndBound<W>::Agents(const B& b) const {
  std::vector<int> a;
  b.ForEach([&](int k) { a.push_back(agent_[k]); });
  std::sort(a.begin(), a.end());
  return a;
}

template <int W>
inline bool BranchAndBound<W>::SideX(const B& in, const B& no, const B& not_t, B& x) const {
  bool ok = true;
  x = in & not_t;
  AndNot(in, not_t).ForEach([&](int v) {
    if (CountAnd(in_[v], no) >= r_) x.Set(v);
  });
  (in & not_t).ForEach([&](int v) {
    if (CountAnd(in_[v], AndNot(all_, in)) < r_) ok = false;
  });
  return ok;
}

template <int W>
inline auto BranchAndBound<W>::NeedOf(int v, const B& undecided, const B& no) const -> Need {
  Need n;
  n.u = AndNot(in_[v] & undecided, no);
  n.need = n.u.Count() - (r_ - 1 - CountAnd(in_[v], no));
  return n;
}

template <int W>
inline bool BranchAndBound<W>::Compatible(const Need& nv, const Need& partner, int v) {
  if (nv.need <= 0 || partner.need <= 0) return true;
  B room = nv.u | partner.u;
  room.Reset(v);
  return nv.need + partner.need <= room.Count();
}

template <int W>
inline int BranchAndBound<W>::SideCost(int v, const B& no, const B& not_t, const B& undecided,
                                       const Need& partner) const {
  if (no.Test(v)) return kNever;
  if (not_t.Test(v) || CountAnd(in_[v], no) >= r_) return 1;
  return !Compatible(NeedOf(v, undecided, no), partner, v);
}

template <int W>
inline bool BranchAndBound<W>::Propagate(State& s, Info& info) const {
  for (;;) {
    Round round;
    if (!DeriveX(s, info, round)) return false;
    State t = s;
    Dominance(info, t);
    const int lb = NodeCostBound(t, info, round);
    if (lb >= bound_) return false;
    if (lb + SizeBound(s, info, round.need_a, round.need_b) >= bound_) return false;
    bool cores_shrank = false;
    if (!SlackCores(s, info, cores_shrank)) return false;
    if (cores_shrank) continue;  // x and the node costs depend on not_t
    info.tight = lb == bound_ - 1;
    if (info.tight) CheapestValues(round.undecided, t);
    if (!DisjointSupports(s, info, round.undecided, t)) return false;
    Pull(s, info, t);
    if (t == s) return true;
    s = t;
  }
}

template <int W>
inline bool BranchAndBound<W>::DeriveX(const State& s, Info& info, Round& round) const {
  if ((s.no1 & s.no2 & s.no0).Any()) return false;
  info.in1 = s.no2 & s.no0;
  info.in2 = s.no1 & s.no0;
  if (!SideX(info.in1, s.no1, s.not_t1, info.x1) || !SideX(info.in2, s.no2, s.not_t2, info.x2)) {
    return false;
  }
  if ((info.x1 & s.must1).Any() || (info.x2 & s.must2).Any()) return false;
  round.undecided = AndNot(all_, info.in1 | info.in2 | (s.no1 & s.no2));
  round.need_a = NeedOf(s.must1.First(), round.undecided, s.no1);
  round.need_b = NeedOf(s.must2.First(), round.undecided, s.no2);
  // A decided node that cannot be a T-node next to the other anchor will be
  // in X.
  AndNot(info.in1, info.x1 | s.must1).ForEach([&](int v) {
    if (!Compatible(NeedOf(v, round.undecided, s.no1), round.need_b, v)) info.x1.Set(v);
  });
  AndNot(info.in2, info.x2 | s.must2).ForEach([&](int v) {
    if (!Compatible(NeedOf(v, round.undecided, s.no2), round.need_a, v)) info.x2.Set(v);
  });
  return true;
}

// A node in neither set with fewer than r in-neighbours outside S1 could
// join S1 as a T-node without raising the cost (it only lowers outside
// counts in S1 and changes nothing for S2), so some cheapest pair puts no
// such node in neither set.
template <int W>
inline void BranchAndBound<W>::Dominance(const Info& info, State& t) const {
  AndNot(all_, t.no0).ForEach([&](int v) {
    if (CountAnd(in_[v], AndNot(all_, info.in1)) < r_ ||
        CountAnd(in_[v], AndNot(all_, info.in2)) < r_) {
      t.no0.Set(v);
    }
  });
}

// The cost is the sum over nodes of "in X"; a decided node adds its X
// status, an undecided one at least the cheapest of its values (0 for
// neither, 1 for a side where it is surely in X).
template <int W>
inline int BranchAndBound<W>::NodeCostBound(const State& t, const Info& info,
                                            const Round& round) const {
  auto cost1 = [&](int v) { return SideCost(v, t.no1, t.not_t1, round.undecided, round.need_b); };
  auto cost2 = [&](int v) { return SideCost(v, t.no2, t.not_t2, round.undecided, round.need_a); };
  int lb = info.x1.Count() + info.x2.Count();
  bool ok = true;
  round.undecided.ForEach([&](int v) {
    int c0 = t.no0.Test(v) ? kNever : 0;
    side1_[v] = cost1(v);
    side2_[v] = cost2(v);
    int m = std::min({c0, side1_[v], side2_[v]});
    if (m == kNever) ok = false;
    base_[v] = m;
    lb += m;
  });
  return ok ? lb : kNever;
}

// No unit of cost is left: every node takes a cheapest value and every
// decided node not in X stays a T-node (the latter is what info.tight tells
// DisjointSupports, Pull and Search).
template <int W>
inline void BranchAndBound<W>::CheapestValues(const B& undecided, State& t) const {
  undecided.ForEach([&](int v) {
    if (side1_[v] > base_[v]) t.no1.Set(v);
    if (side2_[v] > base_[v]) t.no2.Set(v);
  });
}

// A T-node v of S1 with gap g_v = r-1-(in-neighbours surely outside S1)
// needs all but g_v of its undecided in-neighbours U_v in S1, and a T-node
// w of S2 likewise; those two groups are disjoint, so (|U_v| - g_v) +
// (|U_w| - g_w) <= |U_v u U_w|, and on equality every node of U_v u U_w is
// used: U_v \ U_w in S1, U_w \ U_v in S2.
template <int W>
inline bool BranchAndBound<W>::DisjointSupports(const State& s, const Info& info,
                                                const B& undecided, State& t) const {
  B m1 = info.tight ? AndNot(info.in1, info.x1) : s.must1;
  B m2 = info.tight ? AndNot(info.in2, info.x2) : s.must2;
  std::vector<Need> needs2;
  m2.ForEach([&](int w) {
    Need nw = NeedOf(w, undecided, s.no2);
    if (nw.need > 0) needs2.push_back(nw);
  });
  bool feasible = true;
  m1.ForEach([&](int v) {
    if (!feasible) return;
    Need nv = NeedOf(v, undecided, s.no1);
    if (nv.need <= 0) return;
    for (const Need& nw : needs2) {
      int room = (nv.u | nw.u).Count();
      if (nv.need + nw.need > room) {
        feasible = false;
        return;
      }
      if (nv.need + nw.need == room) {
        t.no0 = t.no0 | nv.u | nw.u;
        t.no2 = t.no2 | AndNot(nv.u, nw.u);
        t.no1 = t.no1 | AndNot(nw.u, nv.u);
      }
    }
  });
  return feasible;
}

template <int W>
inline void BranchAndBound<W>::Pull(const State& s, const Info& info, State& t) const {
  auto pull = [&](const B& in, const B& x, const B& no, const B& must, B& into_no_other) {
    AndNot(in, x).ForEach([&](int v) {
      if ((info.tight || must.Test(v)) && CountAnd(in_[v], no) == r_ - 1) {
        B p = AndNot(in_[v], in | no);
        t.no0 = t.no0 | p;
        into_no_other = into_no_other | p;
      }
    });
  };
  pull(info.in1, info.x1, s.no1, s.must1, t.no2);
  pull(info.in2, info.x2, s.no2, s.must2, t.no1);
}

template <int W>
inline auto BranchAndBound<W>::SlackCore(const B& x, const B& no, const B& not_t, int c,
                                         int anchor) const -> B {
  const B allowed = AndNot(all_, no);
  const int slack = c - x.Count();
  B core = AndNot(allowed, not_t | x);
  B inside = core | x;  // kept equal to core | x (x and core are disjoint)
  for (bool shrank = true; shrank;) {
    shrank = false;
    const B before = core;
    before.ForEach([&](int v) {
      const int support =
          CountAnd(in_[v], inside) + std::min(slack, CountAnd(in_[v], AndNot(allowed, inside)));
      if (support < q_[v]) {
        core.Reset(v);
        inside.Reset(v);
        shrank = true;
      }
    });
    if (anchor >= 0 && !core.Test(anchor)) break;
  }
  return core;
}

// Upwards from lo, where it usually is (cores only grow with c).
template <int W>
inline int BranchAndBound<W>::LeastSlack(const B& x, const B& no, const B& not_t, int anchor,
                                         int lo, int hi) const {
  int c = lo;
  while (c <= hi && !SlackCore(x, no, not_t, c, anchor).Test(anchor)) ++c;
  return c;
}

// |X2| >= c2 leaves S1 at most bound_ - 1 - c2; S2 is limited by |x1| only,
// which saves computing the least c1.
template <int W>
inline bool BranchAndBound<W>::SlackCores(State& s, const Info& info, bool& shrank) const {
  const int hi2 = bound_ - 1 - info.x1.Count();
  const int c2 = LeastSlack(info.x2, s.no2, s.not_t2, s.must2.First(), info.x2.Count(), hi2);
  if (c2 > hi2) return false;
  const int hi1 = bound_ - 1 - c2;
  const B core1 = SlackCore(info.x1, s.no1, s.not_t1, hi1, s.must1.First());
  if (!core1.Test(s.must1.First())) return false;
  auto shrink = [&](const B& x, const B& no, B& not_t, const B& core) {
    const B outside = AndNot(AndNot(all_, no | not_t | x), core);
    if (outside.Any()) {
      not_t = not_t | outside;
      shrank = true;
    }
  };
  shrink(info.x1, s.no1, s.not_t1, core1);
  shrink(info.x2, s.no2, s.not_t2, SlackCore(info.x2, s.no2, s.not_t2, hi2));
  return true;
}

template <int W>
inline int BranchAndBound<W>::Tau(int v) const {
  return std::clamp(q_[v] + 1, 0, n_);
}

template <int W>
inline int BranchAndBound<W>::SizeCosts(const B& in, const B& x, const B& no, int anchor,
                                        const Need& need, const std::vector<int>& side,
                                        std::vector<int>& cost) const {
  const int hi = n_ - no.Count();
  // decided[t] / conditional[t]: decided members that are T-nodes only
  // from size t on / supporters with no extra cost from size t on.
  std::vector<int>& decided = size_decided_;
  std::vector<int>& conditional = size_conditional_;
  decided.assign(n_ + 1, 0);
  conditional.assign(n_ + 1, 0);
  AndNot(in, x).ForEach([&](int v) {
    if (v != anchor) ++decided[Tau(v)];
  });
  int free_supporters = 0;  // already counted at cost 1: no extra
  need.u.ForEach([&](int u) {
    if (base_[u] > 0) {
      ++free_supporters;
    } else if (side[u] == 0) {
      ++conditional[Tau(u)];
    }
  });
  const int lo = std::max(in.Count() + std::max(0, need.need), Tau(anchor));
  int decided_x = 0;  // members with tau_v > sigma
  for (int t = 0; t <= n_; ++t) decided_x += decided[t];
  cost.assign(hi + 1, kNever);
  int supporters = free_supporters;  // supporters with no extra at sigma
  for (int sigma = 0; sigma <= hi; ++sigma) {
    decided_x -= decided[sigma];
    supporters += conditional[sigma];
    if (sigma >= lo) {
      cost[sigma] = decided_x + std::max(0, need.need - supporters);
    }
  }
  return hi;
}

template <int W>
inline int BranchAndBound<W>::SizeBound(const State& s, const Info& info, const Need& need_a,
                                        const Need& need_b) const {
  const int hi1 = SizeCosts(info.in1, info.x1, s.no1, s.must1.First(), need_a, side1_, size_cost1_);
  const int hi2 = SizeCosts(info.in2, info.x2, s.no2, s.must2.First(), need_b, side2_, size_cost2_);
  const int avail = n_ - (s.no1 & s.no2).Count();
  int best = kNever;
  for (int sigma1 = 0; sigma1 <= hi1 && sigma1 <= avail; ++sigma1) {
    // The second set's cost only falls as it grows, so take it as large
    // as the first one leaves room for.
    const int sigma2 = std::min(hi2, avail - sigma1);
    best = std::min(best, size_cost1_[sigma1] + size_cost2_[sigma2]);
  }
  return best;
}

template <int W>
inline void BranchAndBound<W>::TryCompletion(const Info& info) {
  B out1 = AndNot(all_, info.in1), out2 = AndNot(all_, info.in2);
  int cost = 0;
  bool t1 = false, t2 = false;
  info.in1.ForEach([&](int v) {
    if (CountAnd(in_[v], out1) >= r_)
      ++cost;
    else
      t1 = true;
  });
  info.in2.ForEach([&](int v) {
    if (CountAnd(in_[v], out2) >= r_)
      ++cost;
    else
      t2 = true;
  });
  if (t1 && t2 && cost < bound_) {
    bound_ = cost;
    if (control_) control_->Offer(cost);
    best1_ = info.in1;
    best2_ = info.in2;
    found_ = true;
  }
}

template <int W>
inline void BranchAndBound<W>::Search(const State& s, const Info& info) {
  if ((++nodes_ & 1023) == 0) Poll();
  TryCompletion(info);
  if (Done()) return;
  B undecided = AndNot(all_, info.in1 | info.in2 | (s.no1 & s.no2));
  if (!undecided.Any()) return;
  // Branch on an undecided in-neighbour of the T-node closest to its limit
  // of r-1 outside in-neighbours.
  int u = -1, side = 0, best_gap = r_ + 1;
  auto consider = [&](const B& in, const B& x, const B& out, const B& must, int which) {
    AndNot(in, x).ForEach([&](int v) {
      if (!info.tight && !must.Test(v)) return;
      int gap = r_ - 1 - CountAnd(in_[v], out);
      if (gap >= best_gap) return;
      int c = (in_[v] & undecided).First();
      if (c >= 0) u = c, side = which, best_gap = gap;
    });
  };
  consider(info.in1, info.x1, s.no1, s.must1, 1);
  consider(info.in2, info.x2, s.no2, s.must2, 2);
  if (u < 0) u = undecided.First();
  const int order[3][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}};
  for (int val : order[side]) {
    State c = s;
    if ((val == 1 && s.no1.Test(u)) || (val == 2 && s.no2.Test(u)) || (val == 0 && s.no0.Test(u))) {
      continue;
    }
    if (val != 1) c.no1.Set(u);
    if (val != 2) c.no2.Set(u);
    if (val != 0) c.no0.Set(u);
    Info ci;
    if (Propagate(c, ci)) Search(c, ci);
    if (Done()) return;
  }
}

SearchResult BranchAndBoundSearch(const Digraph& g, int r, int bound, bool first_only,
                                  const Deadline& deadline, SearchControl* control,
                                  bool shared_pairs) {
  const int n = g.num_agents();
  if (n <= 64) {
    return BranchAndBound<1>(g, r, deadline, control).Run(bound, first_only, shared_pairs);
  }
  if (n <= 128) {
    return BranchAndBound<2>(g, r, deadline, control).Run(bound, first_only, shared_pairs);
  }
  return BranchAndBound<4>(g, r, deadline, control).Run(bound, first_only, shared_pairs);
}

}  // namespace dpmsr::internal
