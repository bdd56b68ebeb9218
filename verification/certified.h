// Certified runs: the verdicts of a run that must agree (verify.h's
// RunToAgreement) decided on the double engine, filtered by its proven
// forward error bound (optimized/forward_error.h), in the manner of
// filtered geometric predicates: each comparison a verdict needs is decided
// in doubles when the error bound cannot flip it, and the run is undecided
// otherwise, for the caller to rerun exactly. A decided run is a proof
// about the exact run of the same attack:
//   trimming  at every update, the set of neighbours the exact engine
//             ignores is determined by the double values and their bounds
//             (CertainIgnored) and the double engine ignored that set, so
//             the double state stays within the bound of the exact one;
//   verdicts  every check of ConsensusWatch (adversaries/measures.h) holds
//             for every exact state within the bound: each normal agent
//             inside S (or S_tau), x-bar and x-under not moving outward
//             from k = 2 on, max |v_i| <= SpeedBoundFactor * V, and
//             agreement c V(k) <= V(1) / 64 at the last step.
// Only success is decided in doubles; a failing check, a near tie, a
// non-finite value or a scenario outside what the filter handles makes the
// run undecided, so every violation is found and reported by the exact
// path, which stays the definition.
//
// The same run in long double (Precision::kLongDouble: the naive engine in
// that type, optimized/naive_engine.h, with the bound at its unit
// roundoff) decides what is too close to call in doubles but not closer
// than about 2^-11 of that: agents converging on each other, an extreme
// agent nearly at rest, a move a double's rounding away from a value it is
// compared with. Precision::kWide (a 192-bit mantissa, 2^139 finer than
// double; Boost's cpp_bin_float, about 70 ns an operation) decides what
// long double leaves open a few hundred steps later (agents converging
// exponentially), at a small part of an exact run's cost when that run is
// long. Its adversaries choose from the same double twin (with
// the twin's own bound where a move is moved off a tie), so it certifies
// the attack the double run chose.
//
// The adversaries are those of AttackRun (adversaries/attack_run.h),
// choosing from double positions: the adaptive ones (inside-trim,
// two-faced, worst-case) read a naive double engine (optimized/
// naive_engine.h) stepped with the same moves, through the double form of
// their code (Adversary::ChooseInDoubles: the kept ranges and the
// look-ahead written once for both arithmetics), and each move is a
// double, so the frozen attack is a scripted scenario with dyadic
// positions that both engines represent exactly. For the oblivious
// strategies (constant, random) the moves are those of the exact path; the
// adaptive ones choose from positions within the error bound of the exact
// ones, with every operation of their search rounded, so their attack may
// differ from the exact path's in the last bits of a move.
#ifndef DPMSR_VERIFICATION_CERTIFIED_H_
#define DPMSR_VERIFICATION_CERTIFIED_H_

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/scenario.h"

namespace dpmsr {

// A value a normal agent received at an update: the sender, the floating
// value read (double, long double or WideFloat) and a bound on its
// distance from the exact value.
template <typename Float>
struct BasicBoundedSample {
  int agent = 0;
  Float value = 0;
  double error = 0;
  // Samples of one class >= 0, and the own value when own_class is it,
  // are exactly equal whatever their doubles (-1: no such knowledge).
  int equal_class = -1;
};
using BoundedSample = BasicBoundedSample<double>;

// The neighbours step 2 of DP-MSR (reference/trimming.h) drops, ascending,
// when that set is the same for every choice of exact values within the
// bounds (own within own_error of `own`, each sample within its error of
// its value); nullopt when the bounds allow two outcomes. Values with error
// 0 are exact, so ties between them are decided by the tie rule. `samples`
// are in ascending agent order; `trim` >= 0 values are dropped per side.
// Exactly equal values (both bounds 0 and equal doubles, or one equal_class)
// are ties, decided by the tie rule.
// (The finer runs use the same rule on their values.)
std::optional<std::vector<int>> CertainIgnored(double own, double own_error,
                                               const std::vector<BoundedSample>& samples, int trim,
                                               int own_class = -1);

// Whether the filter handles `scenario`: DP-MSR or the conventional law,
// no omissions, a fixed graph, malicious strategies constant, necessity
// (constant at its x0), random,
// inside-trim, two-faced or worst-case, and no adaptive strategy when the
// scenario is asynchronous or delayed; adversarial timing is never
// handled.
bool Certifiable(const Scenario& scenario);

struct CertifiedRun {
  bool decided = false;   // every check proven for the exact run of the attack
  int64_t steps = 0;      // the steps run in floating point
  std::string undecided;  // why not decided, for a report
  // Undecided only because a comparison was within the bound (or no
  // agreement was proven within the cap), which a finer precision may
  // decide; false for what no precision decides here (a scenario not
  // handled, a move the type cannot hold, an overflow, no error bound).
  bool close = false;
};

// kWide: WideFloat (model/rational.h), a 192-bit mantissa.
enum class Precision { kDouble, kLongDouble, kWide };

// Runs `scenario` in `precision` until its normal agents provably agree or
// `cap` steps have passed (see the file comment).
CertifiedRun RunCertified(const Scenario& scenario, int64_t cap,
                          Precision precision = Precision::kDouble);

// Whether the exact run of `scenario` keeps every agent of `frozen`
// (agent, physical value) exactly at its value at every step 1..steps,
// proven in doubles: the trimming at every update as in RunCertified, and
// each listed agent's state known exactly throughout (v = 0 and every value
// it used exact and equal to its position, so u = 0 in both engines).
// false when that is not proven, for the caller to run the exact check,
// which stays the definition (a group that moves is found there).
bool CertifiedFrozen(const Scenario& scenario, int64_t steps,
                     const std::vector<std::pair<int, Rational>>& frozen);

// The attack of `scenario` as a certified run chooses it, for `steps` steps
// whatever the checks find: every malicious agent scripted with its moves
// x_m[1..k] (dyadic), steps = k (fewer than `steps` only if a move was not
// a double). Its exact rerun measures how strong the attack chosen from
// double positions is. Every precision chooses the same attack (their
// adversaries read the same double twin). Requires Certifiable(scenario)
// (std::invalid_argument otherwise).
Scenario ChosenInDoubles(const Scenario& scenario, int64_t steps,
                         Precision precision = Precision::kDouble);

}  // namespace dpmsr

#endif  // DPMSR_VERIFICATION_CERTIFIED_H_
