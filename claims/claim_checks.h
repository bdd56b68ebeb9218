// Inside the claims library: the table from label to check, filled by one
// function per subject (robustness_claims.cc, example_graph_claims.cc,
// proposition_claims.cc, matrix_claims.cc, theorem_claims.cc,
// simulation_claims.cc), and helpers they share.
#ifndef DPMSR_CLAIMS_CLAIM_CHECKS_H_
#define DPMSR_CLAIMS_CLAIM_CHECKS_H_

#include <any>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "claims/checks.h"
#include "model/digraph.h"
#include "model/scenario.h"
#include "verification/verify.h"

namespace dpmsr {

using ClaimCheck = std::function<ClaimResult(ClaimContext&)>;
using CheckTable = std::map<std::string, ClaimCheck>;

void AddRobustnessChecks(CheckTable& table);
void AddExampleGraphChecks(CheckTable& table);
void AddPropositionChecks(CheckTable& table);
void AddMatrixChecks(CheckTable& table);
void AddTheoremChecks(CheckTable& table);
void AddSimulationChecks(CheckTable& table);

// The verification of one theorem over one family, graph by graph.
struct FamilyRun {
  std::string family;  // "every digraph on 4 agents", ...
  std::vector<Digraph> graphs;
  std::vector<GraphVerdict> verdicts;  // one per graph
  double seconds = 0;
};

// What the matrix-form runs of one kind (synchronous or delayed) found
// (matrix_claims.cc).
struct MatrixTally {
  int scenarios = 0;
  int64_t steps = 0, lemma_checks = 0, printed_mismatches = 0, negative_rows = 0;
  std::string first_failure, failing_scenario;
  std::string printed_scenario, negative_scenario;  // the first with a mismatch / a negative row
};

// The runs of Corollary `cor:Synch` counted from time 1 (theorem_claims.cc):
// per run the factor 1 - beta^{n_N} of the proof and V(1 + j n_N) for
// j = 0..4 (V of `eqn: SecondOrderVariables`).
struct RateTally {
  int graphs = 0;
  std::vector<std::string> names;  // "adversary, malicious agent m" per run
  std::vector<Rational> factor;
  std::vector<std::vector<Rational>> v;
  std::vector<Scenario> frozen;  // per run, the attack frozen
};

// Runs shared by several claims (sufficiency, necessity and the safety
// interval come from the same runs; each lemma and its as-printed reading
// from the same matrix-form runs; the corollary and its rate from time 1
// from the same rate runs), computed on first use.
struct FamilyRuns {
  std::optional<std::vector<FamilyRun>> synchronous, asynchronous;
  std::optional<MatrixTally> matrices[2];  // [0] synchronous, [1] delayed
  std::optional<RateTally> rates;
  // The exact runs of the examples of Section `sect: simulations`
  // (simulation_claims.cc), by the scenario's JSON text: several claims and
  // controls read the same run.
  std::map<std::string, std::any> simulations;
};

// Every 3-robust digraph on 5 agents up to isomorphism
// (example_graph_claims.cc).
std::vector<Digraph> ThreeRobustDigraphsOnFive();

// The scenario of examples/NAME.json (compiled in).
Scenario EmbeddedScenario(const std::string& name);

// A result with its status and evidence.
ClaimResult Result(ClaimStatus status, std::string evidence);

// The file name form of a label: "fig:syncposrobust" -> "fig-syncposrobust".
std::string Slug(const std::string& label);

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_CLAIM_CHECKS_H_
