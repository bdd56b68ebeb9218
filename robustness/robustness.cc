#include "robustness/robustness.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "model/debug_check.h"
#include "model/input_error.h"
#include "robustness/bitset.h"
#include "robustness/exhaustive_search.h"
#include "robustness/local_search.h"
#include "robustness/sat_search.h"
#include "robustness/search_control.h"
#include "robustness/search_result.h"

namespace dpmsr {
namespace {

using internal::Clock;
using internal::Deadline;
using internal::MakePair;
using internal::Passed;
using internal::SearchResult;

struct TimedOut {};

// ---------------------------------------------------------------------------
// Branch and bound. Every agent has a domain, a subset of {in S1, in S2, in
// neither}, stored as three "value removed" bitsets. An admissible pair has
// a node t1 in S1 \ X1 and t2 in S2 \ X2 ("T-nodes"); every unordered pair is
// enumerated once with anchors a = min(S1 \ X1) < b = min(S2 \ X2), so nodes
// below a are no T-node of S1 and nodes below b are no T-node of S2; each
// side keeps the set of nodes known not to be its T-nodes, which the slack
// cores below enlarge. Propagation
// removes only values that no pair of cost < bound_ obeying the anchors uses,
// except the dominance rule, which keeps at least one cheapest pair:
//  * a node surely in S1 with >= r in-neighbours surely outside S1 (or known
//    not to be a T-node of S1) is in X1; the cost is a sum over nodes, so
//    these plus, for each undecided node, the cheapest value of its domain
//    bound the cost below;
//  * when that bound leaves no unit of cost (tight), every node takes a
//    cheapest value: the k-core-like peeling of the r-robustness case;
//  * a T-node (an anchor, or when tight any S1 node not in X1) with exactly
//    r-1 in-neighbours surely outside S1 pulls its other in-neighbours in;
//  * disjoint supports: T-nodes v of S1 and w of S2 need disjoint groups of
//    their undecided in-neighbours inside their sets, which must fit in
//    U_v u U_w; a node that cannot be a T-node next to the other side's
//    anchor is in X (decided) or costs 1 on that side (undecided);
//  * dominance: a node in neither set with < r in-neighbours outside S1
//    could join S1 as a T-node at no cost, so "neither" is removed for it;
//  * sizes: a node v can be a T-node of a set of size sigma only if
//    sigma >= tau_v = d_v - r + 2 (d_v - r + 1 in-neighbours inside, v not
//    among them). The anchor needs a number of its undecided in-neighbours
//    in its set; those that cannot be T-nodes at the set's size cost 1 more
//    than the per-node bound counted, and so do decided members with
//    tau_v > sigma. The sizes obey sigma1 + sigma2 <= the nodes that may be
//    in a set; the least such extra over all sizes is added to the bound
//    (dense graphs, where it is what makes supporting an anchor expensive);
//  * slack cores: a T-node v of S1 has q_v = d_v - r + 1 in-neighbours in
//    S1 = T1 u X1, and at most |X1| - |x1| of them in X1 beyond the nodes x1
//    surely in X1. So if |X1| <= c, T1 lies in the c-core: what is left of
//    the possible T-nodes after repeatedly removing those v with fewer than
//    q_v in-neighbours among the core and x1 plus min(c - |x1|, the rest of
//    their in-neighbours that may be in S1). The least c whose core holds
//    the anchor bounds |X1| below, likewise |X2|; their sum must stay below
//    bound_, and nodes outside the core at the largest c that sum allows
//    are no T-nodes of that side (the pairs near a positive threshold,
//    where one set is small and pays for most of its support).
// Nodes are renumbered by decreasing in-degree; leaves and every search node
// (completed with all undecided nodes in neither set) update the incumbent.
template <int W>
class BranchAndBound {
 public:
  using B = internal::Bits<W>;

  // `control` (may be null) is polled with the deadline: a stop ends the
  // search as incomplete, a lower shared bound becomes the incumbent bound,
  // and every incumbent found is offered to it.
  BranchAndBound(const Digraph& g, int r, const Deadline& deadline,
                 internal::SearchControl* control = nullptr)
      : g_(g),
        n_(g.num_agents()),
        r_(r),
        deadline_(deadline),
        control_(control),
        all_(internal::FirstBits<W>(n_)),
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

  // Searches every anchor pair, or with `shared_pairs` those it takes from
  // the control's counter (workers on other threads take the rest); then
  // complete means that it finished every pair it took.
  SearchResult Run(int bound, bool first_only, bool shared_pairs = false) {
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
        s.not_t1 = internal::FirstBits<W>(a);
        s.not_t2 = internal::FirstBits<W>(b);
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

 private:
  struct State {
    B no1, no2, no0;   // value removed from the domain
    B must1, must2;    // anchors: must be T-nodes
    B not_t1, not_t2;  // known not to be T-nodes of S1 / S2
    friend bool operator==(const State&, const State&) = default;
  };
  // What the last propagation derived.
  struct Info {
    B in1, in2;  // surely in S1 / S2
    B x1, x2;    // surely in X1 / X2
    bool tight = false;
  };

  bool Done() const { return first_only_ && found_; }

  void Poll() {
    if (Passed(deadline_)) throw TimedOut{};
    if (control_) {
      if (control_->stopped()) throw TimedOut{};
      bound_ = std::min(bound_, control_->current_bound());
    }
  }

  std::vector<int> Agents(const B& b) const {
    std::vector<int> a;
    b.ForEach([&](int k) { a.push_back(agent_[k]); });
    std::sort(a.begin(), a.end());
    return a;
  }

  // One side of the propagation. in / no = surely in the set / value
  // removed; not_t = nodes that may not be T-nodes of it. Sets x (surely in
  // X: >= r in-neighbours surely outside, or in not_t and in the set);
  // returns false when a node of not_t is surely in the set yet surely a
  // T-node.
  bool SideX(const B& in, const B& no, const B& not_t, B& x) const {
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

  // The undecided in-neighbours U_v of v that may still join v's set (`no`
  // = value removed for that set) and how many of them must join for v to
  // be a T-node: need = |U_v| - (r-1 - in-neighbours surely outside).
  struct Need {
    B u;
    int need = 0;
  };
  Need NeedOf(int v, const B& undecided, const B& no) const {
    Need n;
    n.u = AndNot(in_[v] & undecided, no);
    n.need = n.u.Count() - (r_ - 1 - CountAnd(in_[v], no));
    return n;
  }
  // Can v (needing nv in its set) and the other side's anchor (needing
  // `partner` in its set) both be T-nodes? The two groups are disjoint
  // subsets of U_v u U_partner, v itself excluded.
  static bool Compatible(const Need& nv, const Need& partner, int v) {
    if (nv.need <= 0 || partner.need <= 0) return true;
    B room = nv.u | partner.u;
    room.Reset(v);
    return nv.need + partner.need <= room.Count();
  }

  // Cost of putting undecided node v in a set: 1 if it would surely be in
  // X there (>= r in-neighbours surely outside, known not to be a T-node,
  // or unable to be a T-node next to the other side's anchor), kNever if
  // the value is not in its domain.
  static constexpr int kNever = 1 << 20;
  int SideCost(int v, const B& no, const B& not_t, const B& undecided, const Need& partner) const {
    if (no.Test(v)) return kNever;
    if (not_t.Test(v) || CountAnd(in_[v], no) >= r_) return 1;
    return !Compatible(NeedOf(v, undecided, no), partner, v);
  }

  bool Propagate(State& s, Info& info) const {
    for (;;) {
      if ((s.no1 & s.no2 & s.no0).Any()) return false;
      info.in1 = s.no2 & s.no0;
      info.in2 = s.no1 & s.no0;
      if (!SideX(info.in1, s.no1, s.not_t1, info.x1) ||
          !SideX(info.in2, s.no2, s.not_t2, info.x2)) {
        return false;
      }
      if ((info.x1 & s.must1).Any() || (info.x2 & s.must2).Any()) return false;
      B undecided = AndNot(all_, info.in1 | info.in2 | (s.no1 & s.no2));
      const Need need_a = NeedOf(s.must1.First(), undecided, s.no1);
      const Need need_b = NeedOf(s.must2.First(), undecided, s.no2);
      // A decided node that cannot be a T-node next to the other anchor
      // will be in X.
      AndNot(info.in1, info.x1 | s.must1).ForEach([&](int v) {
        if (!Compatible(NeedOf(v, undecided, s.no1), need_b, v)) info.x1.Set(v);
      });
      AndNot(info.in2, info.x2 | s.must2).ForEach([&](int v) {
        if (!Compatible(NeedOf(v, undecided, s.no2), need_a, v)) info.x2.Set(v);
      });
      auto cost1 = [&](int v) { return SideCost(v, s.no1, s.not_t1, undecided, need_b); };
      auto cost2 = [&](int v) { return SideCost(v, s.no2, s.not_t2, undecided, need_a); };
      State t = s;
      // Dominance: a node in neither set with fewer than r in-neighbours
      // outside S1 could join S1 as a T-node without raising the cost (it
      // only lowers outside counts in S1 and changes nothing for S2), so
      // some cheapest pair puts no such node in neither set.
      AndNot(all_, s.no0).ForEach([&](int v) {
        if (CountAnd(in_[v], AndNot(all_, info.in1)) < r_ ||
            CountAnd(in_[v], AndNot(all_, info.in2)) < r_) {
          t.no0.Set(v);
        }
      });
      // Lower bound: the cost is the sum over nodes of "in X"; a decided
      // node adds its X status, an undecided one at least the cheapest of
      // its values (0 for neither, 1 for a side where it is surely in X).
      int lb = info.x1.Count() + info.x2.Count();
      bool ok = true;
      undecided.ForEach([&](int v) {
        int c0 = t.no0.Test(v) ? kNever : 0;
        side1_[v] = cost1(v);
        side2_[v] = cost2(v);
        int m = std::min({c0, side1_[v], side2_[v]});
        if (m == kNever) ok = false;
        base_[v] = m;
        lb += m;
      });
      if (!ok || lb >= bound_) return false;
      if (lb + SizeBound(s, info, need_a, need_b) >= bound_) return false;
      bool cores_shrank = false;
      if (!SlackCores(s, info, cores_shrank)) return false;
      if (cores_shrank) continue;  // x and the node costs depend on not_t
      info.tight = lb == bound_ - 1;
      if (info.tight) {
        // No unit of cost is left: every node takes a cheapest value and
        // every decided node not in X stays a T-node.
        undecided.ForEach([&](int v) {
          if (side1_[v] > base_[v]) t.no1.Set(v);
          if (side2_[v] > base_[v]) t.no2.Set(v);
        });
      }
      // A T-node v of S1 with gap g_v = r-1-(in-neighbours surely outside
      // S1) needs all but g_v of its undecided in-neighbours U_v in S1, and
      // a T-node w of S2 likewise; those two groups are disjoint, so
      // (|U_v| - g_v) + (|U_w| - g_w) <= |U_v u U_w|, and on equality every
      // node of U_v u U_w is used: U_v \ U_w in S1, U_w \ U_v in S2.
      {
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
        if (!feasible) return false;
      }
      // A T-node with r-1 in-neighbours surely outside its set pulls its
      // other in-neighbours in.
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
      if (t == s) return true;
      s = t;
    }
  }

  // The slack core of one set (class comment): its possible T-nodes (not in
  // no, not_t or x) that survive peeling when |X| <= c, x = surely in X.
  // With an anchor, stops as soon as the anchor is peeled.
  B SlackCore(const B& x, const B& no, const B& not_t, int c, int anchor = -1) const {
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

  // The least c in lo..hi whose slack core holds `anchor`; hi + 1 if none.
  // Upwards from lo, where it usually is (cores only grow with c).
  int LeastSlack(const B& x, const B& no, const B& not_t, int anchor, int lo, int hi) const {
    int c = lo;
    while (c <= hi && !SlackCore(x, no, not_t, c, anchor).Test(anchor)) ++c;
    return c;
  }

  // The slack-core rule: false when no pair of cost < bound_ is left, else
  // adds the nodes outside each side's core to its not_t (`shrank` tells
  // whether any was added). |X2| >= c2 leaves S1 at most bound_ - 1 - c2;
  // S2 is limited by |x1| only, which saves computing the least c1.
  bool SlackCores(State& s, const Info& info, bool& shrank) const {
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

  // The least size of a set in which v can be a T-node (q_v in-neighbours
  // inside, v itself not among them), within 0..n.
  int Tau(int v) const { return std::clamp(q_[v] + 1, 0, n_); }

  // One set's part of the size bound: cost[sigma] for sigma = 0..hi, the
  // extra cost a set of size sigma forces beyond the per-node bound (base_,
  // side_ = the node costs there, filled by Propagate), kNever when the
  // anchor cannot be a T-node at that size or the size is below the decided
  // members plus the supporters the anchor needs. Returns hi, the most
  // nodes the set can hold.
  int SizeCosts(const B& in, const B& x, const B& no, int anchor, const Need& need,
                const std::vector<int>& side, std::vector<int>& cost) const {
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

  // The size bound (class comment): the least extra cost over the sizes the
  // two sets can take; kNever when none fit.
  int SizeBound(const State& s, const Info& info, const Need& need_a, const Need& need_b) const {
    const int hi1 =
        SizeCosts(info.in1, info.x1, s.no1, s.must1.First(), need_a, side1_, size_cost1_);
    const int hi2 =
        SizeCosts(info.in2, info.x2, s.no2, s.must2.First(), need_b, side2_, size_cost2_);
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

  // Records the pair (in1, in2) with all undecided nodes in neither set if
  // it is admissible and cheaper than bound_.
  void TryCompletion(const Info& info) {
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

  void Search(const State& s, const Info& info) {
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
      if ((val == 1 && s.no1.Test(u)) || (val == 2 && s.no2.Test(u)) ||
          (val == 0 && s.no0.Test(u))) {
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

  const Digraph& g_;
  const int n_;
  const int r_;
  const Deadline deadline_;
  internal::SearchControl* const control_;
  const B all_;
  std::vector<B> in_;       // in-neighbours, internal numbering
  std::vector<int> agent_;  // internal node -> agent
  std::vector<int> q_;      // in-neighbours a T-node needs inside its set
  // Propagate's scratch: per undecided node its per-node bound and its costs
  // in S1 and S2; the size bound's cost per size of each set.
  mutable std::vector<int> base_, side1_, side2_;
  mutable std::vector<int> size_cost1_, size_cost2_;
  mutable std::vector<int> size_decided_, size_conditional_;  // SizeCosts'
  int bound_ = 0;
  bool first_only_ = false;
  bool found_ = false;
  B best1_, best2_;
  uint64_t nodes_ = 0;
};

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

SearchResult BranchAndBoundSearch(const Digraph& g, int r, int bound, bool first_only,
                                  const Deadline& deadline, internal::SearchControl* control,
                                  bool shared_pairs = false) {
  const int n = g.num_agents();
  if (n <= 64) {
    return BranchAndBound<1>(g, r, deadline, control).Run(bound, first_only, shared_pairs);
  }
  if (n <= 128) {
    return BranchAndBound<2>(g, r, deadline, control).Run(bound, first_only, shared_pairs);
  }
  return BranchAndBound<4>(g, r, deadline, control).Run(bound, first_only, shared_pairs);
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
