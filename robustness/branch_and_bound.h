// The second exact algorithm for (r,s)-robustness (robustness.h): a
// constraint-propagating branch and bound over the agents' memberships
// (docs/robustness.md), n <= kMaxBranchAndBound. Its cost bounds prove
// minimal costs and small-graph answers quickly; the portfolio (portfolio.h)
// runs it beside the SAT search.
#ifndef DPMSR_ROBUSTNESS_BRANCH_AND_BOUND_H_
#define DPMSR_ROBUSTNESS_BRANCH_AND_BOUND_H_

#include <cstdint>
#include <vector>

#include "model/digraph.h"
#include "robustness/bitset.h"
#include "robustness/search_control.h"
#include "robustness/search_result.h"

namespace dpmsr::internal {

// Searches the admissible pairs for r with cost < bound: with first_only
// the first one found, else a cheapest one. Complete unless the deadline
// passes or `control` (may be null) says stop; see BranchAndBound for the
// control and `shared_pairs`. Picks the bitset width by n (one word up to
// 64 agents, two up to 128, else four). Requires n <= kMaxBranchAndBound
// and, with shared_pairs, a control.
SearchResult BranchAndBoundSearch(const Digraph& g, int r, int bound, bool first_only,
                                  const Deadline& deadline, SearchControl* control,
                                  bool shared_pairs = false);

// Every agent has a domain, a subset of {in S1, in S2, in neither}, stored
// as three "value removed" bitsets. An admissible pair has a node t1 in
// S1 \ X1 and t2 in S2 \ X2 ("T-nodes"); every unordered pair is enumerated
// once with anchors a = min(S1 \ X1) < b = min(S2 \ X2), so nodes below a
// are no T-node of S1 and nodes below b are no T-node of S2; each side keeps
// the set of nodes known not to be its T-nodes, which the slack cores below
// enlarge. Propagation removes only values that no pair of cost < bound_
// obeying the anchors uses, except the dominance rule, which keeps at least
// one cheapest pair:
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
// W is the number of 64-bit words per bitset (n <= 64 * W). The members are
// defined in branch_and_bound.cc, whose BranchAndBoundSearch instantiates
// them for W = 1, 2 and 4: other files search through that function.
template <int W>
class BranchAndBound {
 public:
  using B = Bits<W>;

  // `control` (may be null) is polled with the deadline: a stop ends the
  // search as incomplete, a lower shared bound becomes the incumbent bound,
  // and every incumbent found is offered to it.
  BranchAndBound(const Digraph& g, int r, const Deadline& deadline,
                 SearchControl* control = nullptr);

  // Searches every anchor pair, or with `shared_pairs` those it takes from
  // the control's counter (workers on other threads take the rest); then
  // complete means that it finished every pair it took.
  SearchResult Run(int bound, bool first_only, bool shared_pairs = false);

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
  // The undecided in-neighbours U_v of v that may still join v's set and
  // how many of them must join for v to be a T-node (NeedOf).
  struct Need {
    B u;
    int need = 0;
  };
  // The cost of a value not in a node's domain.
  static constexpr int kNever = 1 << 20;

  // Whether the search is over: a first pair was asked for and found.
  bool Done() const;
  // Throws TimedOut when the deadline has passed or the control says stop;
  // lowers bound_ to the control's bound.
  void Poll();
  // The agents of internal nodes b, ascending.
  std::vector<int> Agents(const B& b) const;

  // One side of the propagation. in / no = surely in the set / value
  // removed; not_t = nodes that may not be T-nodes of it. Sets x (surely in
  // X: >= r in-neighbours surely outside, or in not_t and in the set);
  // returns false when a node of not_t is surely in the set yet surely a
  // T-node.
  bool SideX(const B& in, const B& no, const B& not_t, B& x) const;
  // U_v for `no` = value removed for v's set, and need = |U_v| - (r-1 -
  // in-neighbours surely outside).
  Need NeedOf(int v, const B& undecided, const B& no) const;
  // Can v (needing nv in its set) and the other side's anchor (needing
  // `partner` in its set) both be T-nodes? The two groups are disjoint
  // subsets of U_v u U_partner, v itself excluded.
  static bool Compatible(const Need& nv, const Need& partner, int v);
  // Cost of putting undecided node v in a set: 1 if it would surely be in
  // X there (>= r in-neighbours surely outside, known not to be a T-node,
  // or unable to be a T-node next to the other side's anchor), kNever if
  // the value is not in its domain, else 0.
  int SideCost(int v, const B& no, const B& not_t, const B& undecided, const Need& partner) const;
  // Applies the rules of the class comment to s until nothing changes;
  // false when no pair of cost < bound_ obeying s is left. Fills info from
  // the final s.
  bool Propagate(State& s, Info& info) const;

  // Propagate in rounds: each reads the domains s and writes those of the
  // next round, t (a copy of s that the rules shrink), until t == s. What a
  // round derives besides info: the undecided nodes and what each anchor
  // needs (a of S1, b of S2).
  struct Round {
    B undecided;
    Need need_a, need_b;
  };
  // The X sets and consistency: fills info's in and x sets from s (x also
  // holding the decided nodes that cannot be T-nodes next to the other
  // side's anchor) and round. False when a node has no value left, a node of
  // not_t is surely a T-node, or an anchor is surely in X.
  bool DeriveX(const State& s, Info& info, Round& round) const;
  // The dominance rule: removes "neither" in t for every node with fewer
  // than r in-neighbours not surely in S1, or fewer than r not surely in S2
  // (info's in sets).
  void Dominance(const Info& info, State& t) const;
  // The node costs and the per-node lower bound, from t after Dominance:
  // fills base_, side1_ and side2_ for the undecided nodes (the cheapest
  // value, the costs in S1 and S2; SideCost) and returns |x1| + |x2| plus
  // every undecided node's cheapest value, or kNever when a node has none.
  int NodeCostBound(const State& t, const Info& info, const Round& round) const;
  // The tight bound's rule, with base_ and side_ from NodeCostBound: removes
  // in t each value of an undecided node that costs more than its cheapest.
  void CheapestValues(const B& undecided, State& t) const;
  // The disjoint-supports rule for the T-nodes of S1 and S2 (the anchors,
  // or when tight every decided node not in X): false when two of them
  // cannot both be T-nodes; when their supports use every node of
  // U_v u U_w, removes "neither" for those nodes in t and puts U_v \ U_w in
  // S1, U_w \ U_v in S2.
  bool DisjointSupports(const State& s, const Info& info, const B& undecided, State& t) const;
  // The pull rule: a T-node (the anchor, or when tight every decided node
  // not in X) with exactly r-1 in-neighbours surely outside its set puts in
  // t, in its set, every other in-neighbour that may still join it.
  void Pull(const State& s, const Info& info, State& t) const;

  // The slack core of one set (class comment): its possible T-nodes (not in
  // no, not_t or x) that survive peeling when |X| <= c, x = surely in X.
  // With an anchor, stops as soon as the anchor is peeled.
  B SlackCore(const B& x, const B& no, const B& not_t, int c, int anchor = -1) const;
  // The least c in lo..hi whose slack core holds `anchor`; hi + 1 if none.
  int LeastSlack(const B& x, const B& no, const B& not_t, int anchor, int lo, int hi) const;
  // The slack-core rule: false when no pair of cost < bound_ is left, else
  // adds the nodes outside each side's core to its not_t (`shrank` tells
  // whether any was added).
  bool SlackCores(State& s, const Info& info, bool& shrank) const;

  // The least size of a set in which v can be a T-node (q_v in-neighbours
  // inside, v itself not among them), within 0..n.
  int Tau(int v) const;
  // One set's part of the size bound: cost[sigma] for sigma = 0..hi, the
  // extra cost a set of size sigma forces beyond the per-node bound (base_,
  // side_ = the node costs there, filled by NodeCostBound), kNever when the
  // anchor cannot be a T-node at that size or the size is below the decided
  // members plus the supporters the anchor needs. Returns hi, the most
  // nodes the set can hold.
  int SizeCosts(const B& in, const B& x, const B& no, int anchor, const Need& need,
                const std::vector<int>& side, std::vector<int>& cost) const;
  // The size bound (class comment): the least extra cost over the sizes the
  // two sets can take; kNever when none fit.
  int SizeBound(const State& s, const Info& info, const Need& need_a, const Need& need_b) const;

  // Records the pair (in1, in2) with all undecided nodes in neither set if
  // it is admissible and cheaper than bound_.
  void TryCompletion(const Info& info);
  // Searches the subtree below a propagated state: tries its completion,
  // then branches on one undecided node.
  void Search(const State& s, const Info& info);

  const Digraph& g_;
  const int n_;
  const int r_;
  const Deadline deadline_;
  SearchControl* const control_;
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

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_BRANCH_AND_BOUND_H_
