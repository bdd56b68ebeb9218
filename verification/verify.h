// Small-scope exhaustive checking of Theorem `NecSufSynch` (`dpmsr
// verify`, docs/verification.md): one graph at a time, the graph's class
// decided exactly by the robustness library, then the checks the theorem
// implies for that class, run on the exact engine against the adversary
// library:
//
//   (f+1,f+1)-robust  for every malicious set of 1..f agents (f-total: all
//                     of them, not a sample) and every adversary of
//                     Adversaries(): the normal agents stay in S, x-bar
//                     never increases and x-under never decreases from
//                     k = 1 on (`eqn: SecondOrderVariables`), and positions
//                     and speeds agree to V(1)/64 (adversaries/measures.h)
//                     within the step cap;
//   not robust        the necessity attack of the proof
//                     (adversaries/necessity.h) keeps S1 at a and S2 at b
//                     exactly for the whole run: no consensus.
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

struct VerifyOptions {
  int f = 1;
  int64_t max_steps = 400;  // cap of the agreement runs and the necessity run
};

// One adversary of the verification, by name as the scenario format spells
// its strategy and parameters.
struct NamedAdversary {
  std::string name;
  MaliciousAgent strategy;  // agent unset
};

// constant at 0 and at 10 (the ends of the initial range), random on
// [0, 10], inside-trim up and down, two-faced, worst-case (spread, horizon 1).
std::vector<NamedAdversary> Adversaries();

struct GraphVerdict {
  GraphClass graph_class = GraphClass::kNeither;
  int checks = 0;  // runs made
  bool holds = true;
  std::string violation;                   // empty when holds
  std::optional<Scenario> counterexample;  // the frozen run of the violation
};

// The checks above on g (Theorem `NecSufSynch`, f-total).
GraphVerdict VerifySynchronous(const Digraph& g, const VerifyOptions& options);

}  // namespace dpmsr

#endif  // DPMSR_VERIFICATION_VERIFY_H_
