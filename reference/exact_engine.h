// The exact reference engine: DP-MSR and the conventional law on
// double-integrator agents, in rationals, step by step as the paper states
// them. Every value it produces is exact.
//
//   dynamics          eqn: SecondOrderDynamicsDicrete
//   control law       eq3 (synchronous), eqn: DelayControl1 (delays)
//   trimming          Section `dp-msr`, step 2 (reference/trimming.h)
//   asynchrony        Section `Subsec: AsynchFormulation`: a normal agent
//                     samples and trims only at its update times and holds
//                     the sampled positions and weights until the next one;
//                     its own current position and velocity are always used
//   omissive faults   Section "Further Results": missing m_i values, trim
//                     f - m_i on each side
//   time-varying G0   Corollary `Cor: Time-varying`
//
// Representation (why it is fast): all positions x-hat[k-tau..k] and
// velocities v[k] are kept as integers over one common denominator D. A
// step combines them with small rational coefficients (T, alpha, a_ij), so
// the new values are integers over D*M, M the lcm of the coefficients'
// denominators: no gcd per operation, which is what makes plain rational
// code slow. Every few steps the common factor of D and all numerators is
// divided out.
#ifndef DPMSR_REFERENCE_EXACT_ENGINE_H_
#define DPMSR_REFERENCE_EXACT_ENGINE_H_

#include <cstdint>
#include <vector>

#include "model/engine.h"
#include "model/rational.h"
#include "model/scenario.h"

namespace dpmsr {

// A neighbour position a normal agent uses: x-hat_j[time] with weight a_ij.
struct HeldSample {
  int neighbour = 0;
  int64_t time = 0;
  Rational weight;
};

// One step's update decisions and delays, given in place of the scenario's
// schedule and delays: the malicious agents of Section
// `Subsec: AsynchFormulation` know both, and in the worst case they choose
// them (adversaries/timing.h). update[i]: whether agent i samples and trims
// at k (ignored for malicious agents); delay[e]: tau_ij[k] of graph edge
// e = (j, i), in scenario().graph.edges() order, used where i updates.
struct StepTiming {
  std::vector<bool> update;
  std::vector<int64_t> delay;
};

class ExactEngine {
 public:
  using Number = Rational;

  // Validates the scenario (throws InputError) and sets the state at k = 0
  // from x0, v0, delta and the history z[0]. The engine keeps its own copy
  // (pass an rvalue to move a large scenario in).
  explicit ExactEngine(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  int64_t k() const { return k_; }

  // Advances from k to k + 1, the malicious agents moving to their scripted
  // positions.
  void Step();
  // Advances from k to k + 1 with the malicious agents' next physical
  // positions x_m[k+1] given, one per entry of scenario().malicious in its
  // order, in place of their scripts: how an adaptive adversary
  // (adversaries/) moves them. Throws std::invalid_argument on a size
  // mismatch.
  void Step(const std::vector<Rational>& malicious_next);
  // The same with the update decisions and delays of this step given
  // (ignoring the scenario's). Throws std::invalid_argument, naming the
  // agent or edge, unless they stay within the model (`eqn:delay_tau`):
  // update and delay sized n and num_edges, every delay in [0, tau], every
  // normal agent updating at k = 0, and an agent holding only while its
  // effective delay k - oldest_sample(i) is at most tau.
  void Step(const std::vector<Rational>& malicious_next, const StepTiming& timing);

  // Physical position x_i[k] = x-hat_i[k] + delta_i and velocity v_i[k].
  Rational position(int i) const;
  Rational velocity(int i) const;
  // x-hat_i[time] for time in [k - tau, k] (times before 0 come from z[0]);
  // throws std::out_of_range outside that window.
  Rational position_hat(int i, int64_t time) const;

  // What normal agent i used in the last step (from k-1 to k): the kept
  // neighbours with their sampling times and weights. Empty for malicious
  // agents and before the first step.
  const std::vector<HeldSample>& used(int i) const { return held_[i]; }
  // Whether agent i sampled and trimmed at time k-1 (an update time).
  bool updated_last_step(int i) const { return updated_[i]; }
  // tau_ji[k], the delay of edge (j, i) at time k (0 for unlisted edges);
  // requires (j, i) to be an edge of the graph.
  int64_t delay(int j, int i, int64_t k) const;
  // The neighbours agent i ignored at its last update (ascending), and the
  // number of values it missed then (omissive faults).
  const std::vector<int>& ignored(int i) const { return ignored_[i]; }
  int missed(int i) const { return missed_[i]; }
  // The oldest sampling time among the positions agent i received at its
  // last update (0 before the first step); while it holds, its effective
  // delay at k is k - oldest_sample(i).
  int64_t oldest_sample(int i) const { return oldest_sample_[i]; }

 private:
  // A linear form in the state: constant + sum of coefficient * slot, where
  // a slot is a position x-hat_j[t] or a velocity v_j at the current time.
  struct Term {
    int slot;
    Rational coefficient;
  };
  struct LinearForm {
    Rational constant;
    std::vector<Term> terms;
  };
  friend LinearForm operator+(LinearForm a, const LinearForm& b);
  friend LinearForm operator-(LinearForm a, const LinearForm& b);
  friend LinearForm operator*(const Rational& c, LinearForm a);

  LinearForm X(int j, int64_t time) const;  // x-hat_j[time]
  LinearForm V(int j) const;                // v_j[k]
  LinearForm Constant(const Rational& c) const;
  int Slot(int j, int64_t time) const;
  const BigInt& SlotValue(int slot) const;

  // Step with the scenario's timing (timing == nullptr) or the one given.
  void Advance(const std::vector<Rational>& malicious_next, const StepTiming* timing);
  void CheckTiming(const StepTiming& timing) const;
  void SampleAndTrim(int i, const Digraph& graph, const StepTiming* timing);
  void ReduceCommonFactor();

  Scenario scenario_;
  int n_ = 0;
  int64_t k_ = 0;
  int64_t ring_size_ = 1;  // tau + 1
  BigInt denominator_;
  // ring_[t mod (tau+1)][j]: numerator of x-hat_j[t] for t in [k-tau, k].
  std::vector<std::vector<BigInt>> ring_;
  std::vector<BigInt> velocity_;  // numerators of v[k]
  std::vector<int> delay_index_;  // per graph edge: index into delays or -1
  std::vector<std::vector<HeldSample>> held_;
  std::vector<bool> updated_;
  std::vector<std::vector<int>> ignored_;
  std::vector<int> missed_;
  std::vector<int64_t> oldest_sample_;
};

static_assert(DpMsrEngine<ExactEngine>);

}  // namespace dpmsr

#endif  // DPMSR_REFERENCE_EXACT_ENGINE_H_
