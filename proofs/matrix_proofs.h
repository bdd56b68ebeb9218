// Symbolic proofs with Z3 (docs/proofs.md) of the side conditions of the
// matrix lemmas, about the closed-form entries of reference/matrix_entries.h
// (which the MatrixFormVerifier checks the matrices it builds against at
// every step): each proof states a claim for all real parameters and asks
// Z3 whether its negation has a solution. "unsat" proves the claim; "sat"
// is expected only where the claim is that a counterexample exists;
// "unknown" (Z3's reason given) never counts as a proof. Called by the
// proof tests (tests/proofs, label proof) and by the claims registry.
#ifndef DPMSR_PROOFS_MATRIX_PROOFS_H_
#define DPMSR_PROOFS_MATRIX_PROOFS_H_

#include <string>
#include <vector>

#include "model/rational.h"

namespace dpmsr {

struct ProofResult {
  std::string name;      // what is proved, in a few words
  std::string expected;  // "unsat" (a proof) or "sat" (a counterexample exists)
  std::string answer;    // Z3's: "unsat", "sat" or "unknown (REASON)"
  double milliseconds = 0;
  std::string model;  // Z3's model when the answer is sat
  bool passed() const { return answer == expected; }
};

// Lemma `lemmapositionupdates`: the normal-row entries are nonnegative for
// all T > 0, alpha under `eqn:alpha_T`, weight sums in [0, 1] and weights
// >= 0; the neighbour entry is linear in the weight; the rows sum to one for
// every weight sum (so for every number of kept neighbours), and directly
// for m + m' = 4 neighbours.
std::vector<ProofResult> PositionUpdatesProofs();

// Lemma `Lemma: DelayFinalEqu` with L_tau[k-1]: the entries of the products
// -R Gamma[k-1] - T Q L_tau[k-1] equal the closed forms (own, neighbour).
std::vector<ProofResult> DelayFinalEquProofs();

// As printed (L_tau[k]): under `eqn:alpha_T` the printed own entry can
// differ from the derived one (sat: the printed form is not the step); no
// printed entry is negative (unsat); its rows sum to one (unsat).
std::vector<ProofResult> PrintedIndexProofs();

// The necessity of `eqn:alpha_T` for nonnegativity on one side (below:
// alpha T < 1 + T^2/2, else above 2 - T^2/2): with T = 1/2 and one
// neighbour of weight a in (0, 1), Z3's alpha and a with a negative entry,
// and that entry (Phi_2k(i,i) below, Phi_1k(i,i) above) in exact rationals.
struct NecessityWitness {
  ProofResult proof;  // expected sat
  Rational T, alpha, weight, entry;
};
NecessityWitness AlphaTNecessity(bool below);

// The witness on the exact engine: two agents, f = 0, one edge each way
// with the witness's weight (explicit), `allow_alpha_T_violation`, two
// steps under the MatrixFormVerifier; the entry of agent 1's row it built
// (Phi_2k(1,1) below, Phi_1k(1,1) above) and the verifier's failures.
struct EngineEntry {
  Rational entry;
  std::vector<std::string> failures;
};
EngineEntry BuildOnEngine(const NecessityWitness& witness, bool below);

// The safety step: under `eqn:alpha_T`, T - alpha T^2/2 > 0, and the first
// step maps positions in [lo, hi] (velocities in [v_lo, v_hi]) into S of
// `eqn:  SafetyInterval` (S_tau when [lo, hi] spans times 0..-tau), for
// 1..max_neighbours kept neighbours.
std::vector<ProofResult> SafetyStepProofs(int max_neighbours);

}  // namespace dpmsr

#endif  // DPMSR_PROOFS_MATRIX_PROOFS_H_
