// A simulation scenario: everything both engines need to run DP-MSR or the
// conventional law on a network of double integrators (Section
// `sect:problemsetting`). It mirrors the JSON scenario format documented in
// docs/scenario-format.md; agents are 0-based here, 1-based in files.
#ifndef DPMSR_MODEL_SCENARIO_H_
#define DPMSR_MODEL_SCENARIO_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/digraph.h"
#include "model/rational.h"

namespace dpmsr {

enum class Algorithm {
  kDpMsr,         // Sections `dp-msr` and `Subsec: AsynchFormulation`
  kConventional,  // control law `eq3` with the weights of the original graph
};

enum class MaliciousModel { kFTotal, kFLocal };

// How a_ij[k] is chosen; every policy keeps a_ij >= gamma > 0 and
// sum_j a_ij <= 1 as Section `graphnot` requires.
enum class WeightPolicy {
  kKept,      // a_ij = 1 / (1 + number of neighbours kept at the last update)
  kDegree,    // a_ij = 1 / (1 + d_i[k]), d_i[k] the in-degree in G0[k]
  kExplicit,  // a_ij given per edge in Scenario::edge_weights
};

// When a normal agent updates (samples and trims). By the scenario format's
// convention k = 0 is an update time of every normal agent, whatever the
// schedule says; the paper does not state it, and `at_zero` = false drops it
// (then the agent holds no sample before its first update: u = -alpha v).
struct UpdateSchedule {
  enum class Kind { kEveryStep, kPeriodic, kTimes };
  Kind kind = Kind::kEveryStep;
  int64_t period = 1;  // kPeriodic: k = offset + m * period
  int64_t offset = 0;
  std::vector<int64_t> times;  // kTimes: ascending, distinct
  bool at_zero = true;         // kPeriodic, kTimes: k = 0 is an update time
  bool IsUpdateTime(int64_t k) const;
};

// tau_ij[k] for one edge: delays[k mod delays.size()] (a constant delay is a
// list of one). Edges not listed have delay 0.
struct EdgeDelay {
  Edge edge;
  std::vector<int64_t> delays;
  int64_t At(int64_t k) const { return delays[static_cast<size_t>(k) % delays.size()]; }
};

// What the worst-case adversary maximises after its look-ahead
// (adversaries/worst_case.h defines each).
enum class AttackObjective { kSpread, kBias, kRate };

// A malicious agent (Definition `normal node`): same double-integrator
// dynamics, arbitrary input. Its strategy picks each next position and the
// engine derives u exactly from `eqn: SecondOrderDynamicsDicrete`.
//
// kPositions is scripted: the engines run it directly. Every other strategy
// is omniscient and adaptive (it looks at the whole exact state before each
// step); the adversary library (adversaries/) runs it on the exact engine
// and freezes the run into kPositions, which is what the engines accept.
struct MaliciousAgent {
  enum class Strategy {
    kPositions,   // x_m[1], x_m[2], ... from `positions`, cycling
    kConstant,    // held at `value` (its x0 when no value is given)
    kRandom,      // seeded, uniform on a dyadic grid of [lo, hi]
    kNecessity,   // held at its x0, as the X_S agents of the proof of NecSufSynch
    kInsideTrim,  // just inside the kept range of its targets, toward `side`
    kTwoFaced,    // inside the trim of each target at the times it samples,
                  // toward that target's side (up_targets / down_targets)
    kWorstCase,   // look-ahead search over candidate positions for `objective`
  };
  int agent = 0;
  Strategy strategy = Strategy::kPositions;
  // kPositions: x_m[1], x_m[2], ... cycle through this list (x_m[0] is x0).
  std::vector<Rational> positions;
  // kConstant: the position held (empty: x0).
  std::optional<Rational> value;
  // kRandom: x_m[k] = lo + (hi - lo) * u / 2^20, u uniform in 0..2^20 from
  // the project's random source seeded by `seed`.
  Rational lo, hi;
  uint64_t seed = 0;
  // kInsideTrim: +1 pulls the targets up, -1 down.
  int side = 1;
  // kInsideTrim: the normal agents attacked (empty: every normal
  // out-neighbour). kTwoFaced: pulled up and pulled down (both empty: the
  // normal out-neighbours above the median of the normal x0 go up, the
  // others down).
  std::vector<int> targets, up_targets, down_targets;
  // kWorstCase: what is maximised, over how many steps of look-ahead.
  AttackObjective objective = AttackObjective::kSpread;
  int horizon = 1;
  // kWorstCase: the search also chooses every normal agent's update times
  // and delays within tau (adversaries/timing.h) instead of taking the
  // scenario's; the scenario then lists none and has tau >= 1.
  bool adversarial_timing = false;
  // Times k at which this agent omits its transmission: a normal agent that
  // updates at such k receives nothing from it (omissive fault, Section
  // "Further Results"). Ascending, distinct.
  std::vector<int64_t> omit_times;
  bool OmitsAt(int64_t k) const;
  bool IsScripted() const { return strategy == Strategy::kPositions; }
};

// The look-ahead of the worst-case search is at most this many steps (its
// cost grows with candidates^agents * horizon per step).
inline constexpr int kMaxAttackHorizon = 16;

// One piece of a time-varying edge set G0[k] (Corollary `Cor: Time-varying`):
// from time `from` on (until the next piece), E[k] = edges.
struct EdgeSetPiece {
  int64_t from = 0;
  Digraph graph;
};

// Scenario::steps when the file gives none (the CLI's --steps may supply it).
inline constexpr int64_t kStepsNotGiven = INT64_MIN;

struct Scenario {
  Digraph graph;  // the underlying graph G (every G0[k] is a subgraph)
  Rational T;
  Rational alpha;
  int f = 0;
  MaliciousModel model = MaliciousModel::kFTotal;
  Algorithm algorithm = Algorithm::kDpMsr;
  WeightPolicy weights = WeightPolicy::kKept;
  std::vector<Rational> edge_weights;   // kExplicit: one per graph.edges()
  std::vector<Rational> x0, v0, delta;  // physical positions x, not x-hat
  // history[l-1] = x[-l] for l = 1..tau (physical positions); together with
  // x0 it forms z[0]. Empty means x0 repeated (nothing is materialised, so a
  // large scenario costs no tau * n rationals); read it via HistoryPosition.
  std::vector<std::vector<Rational>> history;
  std::vector<MaliciousAgent> malicious;  // ascending by agent
  std::vector<UpdateSchedule> updates;    // one per agent
  std::vector<EdgeDelay> delays;          // ascending by edge
  int64_t tau = 0;
  int64_t steps = kStepsNotGiven;
  // Empty: G0[k] = G for all k. Else pieces ascending by `from`, the first
  // from 0; with edge_set_period > 0, G0[k] = piece at k mod period.
  std::vector<EdgeSetPiece> edge_sets;
  int64_t edge_set_period = 0;
  // Run even though `eqn:alpha_T` fails (the lemmas then make no promise).
  bool allow_alpha_T_violation = false;

  int num_agents() const { return graph.num_agents(); }
  // x_j[-l] for l = 1..tau: history[l-1][j], or x0[j] when history is empty.
  const Rational& HistoryPosition(int64_t l, int j) const {
    return history.empty() ? x0[j] : history[l - 1][j];
  }
  // Index into `malicious`, or -1 for a normal agent.
  int MaliciousIndex(int agent) const;
  bool IsMalicious(int agent) const { return MaliciousIndex(agent) >= 0; }
  // True when some normal agent does not update at every step, or some
  // delay is nonzero: the asynchronous DP-MSR of Section
  // `Subsec: AsynchFormulation` then applies.
  bool IsAsynchronous() const;
  // Whether every malicious agent is scripted (kPositions), as the engines
  // require.
  bool IsScripted() const;
};

// G0[k]: scenario.graph, or the piece of edge_sets in force at time k.
const Digraph& GraphAt(const Scenario& scenario, int64_t k);

}  // namespace dpmsr

#endif  // DPMSR_MODEL_SCENARIO_H_
