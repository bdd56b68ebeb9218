// Small-scope exhaustive checking of Theorems `NecSufSynch` and
// `Theorem: DelaySuf` (`dpmsr verify`, docs/verification.md): one graph at a
// time, the graph's class decided exactly by the robustness library, then
// the checks each theorem implies for that class, run on the exact engine
// against the adversary library.
//
// Synchronous (VerifySynchronous):
//   (f+1,f+1)-robust  for every malicious set of 1..f agents (f-total: all
//                     of them, not a sample) and every adversary of
//                     Adversaries(): the checks of ConsensusWatch
//                     (adversaries/measures.h: S, monotone extremes from
//                     k = 1 on, the speed bound) and agreement to V(1)/64
//                     within the step cap;
//   not robust        the necessity attack of the proof
//                     (adversaries/necessity.h) keeps S1 at a and S2 at b
//                     exactly for the whole run: no consensus.
// Asynchronous (VerifyAsynchronous), for every tau = 1..tau_max:
//   (2f+1)-robust     as the robust synchronous case, with S_tau and the
//                     window tau + 2, every adversary under two schedules
//                     (Schedules()), and the worst-case search choosing
//                     update times and delays too (adversaries/timing.h);
//   the gap           the theorem claims nothing; the search for a run
//                     without consensus (GapSearch) tries the gap attack
//                     (adversaries/gap_attack.h), which proves non-consensus
//                     when it applies, and else the worst-case search with
//                     adversarial timing, checking what holds on every
//                     graph (S_tau, monotone extremes, the speed bound);
//   not robust        the necessity attack, as above (the synchronous run
//                     is one of the asynchronous model, tau = 0).
//
// A violation is the first check that fails, with its frozen attack (an
// ordinary scenario that `dpmsr simulate` reruns). Not agreeing within the
// cap is reported as such; it refutes the theorem only if agreement never
// comes, which a finite run cannot show. Set-up cost is nothing per graph
// beyond its robustness decisions, so a caller loops over nauty's
// enumerations.
#ifndef DPMSR_VERIFICATION_VERIFY_H_
#define DPMSR_VERIFICATION_VERIFY_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/digraph.h"
#include "model/names.h"
#include "model/rational.h"
#include "model/scenario.h"

namespace dpmsr {

// The classes of the theorems' conditions; (2f+1)-robust implies
// (f+1,f+1)-robust (Lemma `lemma:robust graphs`).
enum class GraphClass { kAsyncRobust, kSyncRobustOnly, kNeither };

// With f spelled out: for f = 1 "3-robust", "(2,2)-robust only", "neither".
std::string GraphClassName(GraphClass c, int f);

// Decided exactly (branch and bound). Requires 0 <= f and f + 1 <= n
// (InputError("f") otherwise); a graph with n < 2f + 1 is not
// (2f+1)-robust.
GraphClass Classify(const Digraph& g, int f);

// How the runs that must agree are decided: certified in doubles with an
// exact rerun of each run the filter leaves undecided
// (verification/certified.h), or exact from the first step.
enum class Arithmetic { kCertified, kExact };

// The initial states of the runs on a robust graph, each with its x0 and
// v0, dyadic so that the exact and the double engine start identical:
//   uniform     x0 uniform on the dyadic grid of [0, 10] (seed 1), v0 = 0;
//   clusters    agents 1..ceil(n/2) at 0, the others at 10, v0 = 0: the two
//               ends of the range, where the proofs' extremes start;
//   apart       for each agent a in turn: a at 10, every other agent at 0,
//               v0 = 0 (n states);
//   one-apart   the first of these alone: agent 1 at 10, the others at 0;
//   velocities  the clusters moving apart: v0 = -1 at 0 and +1 at 10 (the
//               velocity term of S at its widest);
//   random      seeds 2, 3, ... (random_states of them): x0 uniform on the
//               dyadic grid of [0, 10], v0 on that of [-1, 1].
enum class InitialStateKind { kUniform, kClusters, kApart, kOneApart, kVelocities, kRandom };

struct InitialState {
  std::string name;  // "uniform", "clusters", "apart 3", "velocities", "random seed 2"
  std::vector<Rational> x0, v0;
};

// The states of `kinds` in that order for n agents (apart: agents 1..n;
// random: `random_states` of them).
std::vector<InitialState> InitialStates(int n, const std::vector<InitialStateKind>& kinds,
                                        int random_states);

struct VerifyOptions {
  int f = 1;
  Arithmetic arithmetic = Arithmetic::kCertified;
  // Cap of the runs that must agree (they stop at agreement, so a large cap
  // costs only where agreement is slow).
  int64_t max_steps = 3000;
  // Length of the runs whose groups must stay frozen (necessity, gap
  // attack); the freeze holds for ever by the induction of their proofs.
  int64_t freeze_steps = 400;
  int tau_max = 3;  // asynchronous: every tau = 1..tau_max
  // The cap of a run with delay bound tau is max_steps + steps_per_tau *
  // tau (asynchronous agreement is slower: an agent may hold its samples
  // for tau steps).
  int64_t steps_per_tau = 0;
  // The initial states of every run on a robust graph (the gap search's
  // too), and how many random ones.
  std::vector<InitialStateKind> initial_states = {InitialStateKind::kUniform};
  int random_states = 0;
  // The look-ahead (horizon) of the worst-case search, of the adversary
  // list's and the adversarial timing's.
  int look_ahead = 1;
};

// The names of the arithmetics and initial states, as `dpmsr verify
// --arithmetic` and `--initial-states` and the Python module spell them.
inline constexpr NameTable<Arithmetic, 2> kArithmeticNames = {{
    {"certified", Arithmetic::kCertified},
    {"exact", Arithmetic::kExact},
}};
inline constexpr NameTable<InitialStateKind, 6> kInitialStateNames = {{
    {"uniform", InitialStateKind::kUniform},
    {"clusters", InitialStateKind::kClusters},
    {"apart", InitialStateKind::kApart},
    {"one-apart", InitialStateKind::kOneApart},
    {"velocities", InitialStateKind::kVelocities},
    {"random", InitialStateKind::kRandom},
}};

// The kinds of a comma-separated list of those names, in its order.
// Throws InputError(field) on an unknown or empty name, a name listed
// twice, or apart with one-apart (which apart already holds).
std::vector<InitialStateKind> ParseInitialStates(const std::string& text, const std::string& field);

// The stronger checks of `dpmsr verify` and of the Python module's verify
// when not given (VerifyOptions{} keeps one uniform state and look-ahead 1,
// the checks of the claims registry's runs).
inline constexpr char kDefaultInitialStates[] = "uniform,clusters,one-apart,velocities,random";
inline constexpr int kDefaultRandomStates = 2;
inline constexpr int kDefaultLookAhead = 2;
inline constexpr int64_t kDefaultStepsPerTau = 1000;

// The largest random_states (--random-states): each state reruns every malicious set
// against every adversary.
inline constexpr int kMaxRandomStates = 100;

// The largest look_ahead (--look-ahead), as `attack --horizon`: each step of the
// worst-case search runs the look-ahead on an exact copy for every
// candidate.
inline constexpr int kMaxLookAhead = 16;

// The largest steps_per_tau (--steps-per-tau): with --steps and --tau-max at their bounds
// a cap stays below 2^31 steps.
inline constexpr int64_t kMaxStepsPerTau = 1'000'000;

// The cap of the runs with delay bound tau (0: synchronous) under `options`.
int64_t StepCap(const VerifyOptions& options, int64_t tau);

// One adversary of the verification, by name as the scenario format spells
// its strategy and parameters.
struct NamedAdversary {
  std::string name;
  MaliciousAgent strategy;  // agent unset
};

// constant at 0 and at 10 (the ends of the initial range), random on
// [0, 10], inside-trim up and down, two-faced, worst-case (spread, horizon
// `look_ahead`).
std::vector<NamedAdversary> Adversaries(int look_ahead = 1);

// A fixed asynchronous timing within tau for the adversaries that do not
// choose one: a scenario's updates and delays.
struct NamedSchedule {
  std::string name;
  std::vector<UpdateSchedule> updates;  // per agent
  std::vector<EdgeDelay> delays;        // ascending by edge
};

// "staggered": agent i updates with period tau + 1 at offset i mod (tau + 1)
// (as in Section `sect: simulations`), no delay, so each holds its samples
// for up to tau steps; "delayed": every agent updates at every step and edge
// (j, i) has the delays (i + j + q) mod (tau + 1), q = 0, 1, ..., so every
// delay 0..tau occurs on every edge. Requires tau >= 1.
std::vector<NamedSchedule> Schedules(const Digraph& g, int64_t tau);

// What the search for an asynchronous run without consensus found on a
// graph of the gap.
enum class GapOutcome {
  kNotSearched,  // not a graph of the gap
  kSplit,        // the gap attack split the normal agents: a proof
  kUnagreed,     // a run had not agreed within the cap: evidence, no proof
  kNothing,      // every run agreed within the cap
};

// "not searched", "split", "no agreement within the cap", "nothing found".
std::string GapOutcomeName(GapOutcome outcome);

struct GapSearch {
  GapOutcome outcome = GapOutcome::kNotSearched;
  int64_t tau = 0;                         // the smallest tau of the split or unagreed run
  std::string how;                         // the attack, malicious set and groups, for a report
  std::optional<Scenario> counterexample;  // the run, frozen
};

struct GraphVerdict {
  GraphClass graph_class = GraphClass::kNeither;
  std::vector<std::string> checked;  // what was checked, for a report
  int checks = 0;                    // runs made
  // Of the runs made: decided in doubles (certified), decided in long
  // double (certified, after doubles left them undecided), and run exactly
  // (the freeze runs, the adversarial timing, the runs both filters left
  // undecided and, with Arithmetic::kExact, every run).
  int runs_in_doubles = 0;
  int runs_in_long_double = 0;
  int runs_in_192_bits = 0;  // then in WideFloat
  int runs_exact = 0;
  // The names of the initial states the runs started from (empty when no
  // run used them: the necessity and gap attacks have their own).
  std::vector<std::string> initial_states;
  bool holds = true;
  std::string violation;                   // empty when holds
  std::optional<Scenario> counterexample;  // the frozen run of the violation
  GapSearch gap;                           // asynchronous, the gap only
};

// A run that must agree: `scenario` (any strategies, f-total or f-local,
// any timing) stepped on the exact engine under the checks of
// ConsensusWatch (S, or S_tau when tau > 0, with the window tau + 2) until
// the normal agents agree or `cap` steps have passed. `failure` is the
// first check that failed, or "no agreement to V(1)/64 within CAP steps",
// or empty when the run agreed with every check holding; `counterexample`
// is the frozen run when it failed. With Arithmetic::kCertified the run is
// first certified in doubles, then in long double, then in 192 bits (verification/
// certified.h; `in_doubles` or `in_long_double` when that decided it,
// `steps` then the certified run's, which may pass the exact run's first
// agreed step) and else run exactly.
struct AgreementRun {
  std::string failure;
  int64_t steps = 0;
  std::optional<Scenario> counterexample;
  bool in_doubles = false;
  bool in_long_double = false;
  bool in_192_bits = false;
};
AgreementRun RunToAgreement(Scenario scenario, int64_t cap,
                            Arithmetic arithmetic = Arithmetic::kExact);

// The checks above on g (Theorem `NecSufSynch`, f-total).
GraphVerdict VerifySynchronous(const Digraph& g, const VerifyOptions& options);

// The asynchronous checks above on g (Theorem `Theorem: DelaySuf`, f-total).
// Requires tau_max >= 1 (InputError("tau_max") otherwise).
GraphVerdict VerifyAsynchronous(const Digraph& g, const VerifyOptions& options);

}  // namespace dpmsr

#endif  // DPMSR_VERIFICATION_VERIFY_H_
