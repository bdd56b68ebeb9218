// The matrix forms on hand-checkable cases: Q, R and the paper order of the
// synchronous example, and the scenario of docs/evidence where the printed
// Lambda_2k fails while the derived one reproduces the step.
#include "reference/matrix_forms.h"

#include <gtest/gtest.h>

#include "model/scenario_json.h"

namespace dpmsr {
namespace {

Scenario PaperSync() {
  return ParseScenario(R"({"agents": 5,
    "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
    "T": "0.3", "alpha": "3.67", "f": 1, "x0": ["10","4","2.5","1","8"],
    "v0": ["0","-6","-5","1","4"], "malicious": {"1": {"positions": ["10"]}}, "steps": 5})",
                       "paper");
}

TEST(MatrixFormsTest, PaperOrderAndQR) {
  MatrixFormVerifier v(PaperSync());
  // Normal agents 2..5 first, then the malicious agent 1.
  EXPECT_EQ(v.paper_order(), (std::vector<int>{1, 2, 3, 4, 0}));
  // eqn: MatrixNotation with T = 0.3, alpha = 3.67: normal rows
  // Q = 0.3 - 3.67 * 0.045 = 0.13485, R = 1 - 1.101 = -0.101; malicious rows
  // Q = T, R = 1.
  for (int p = 0; p < 4; ++p) {
    EXPECT_EQ(v.Q()(p, p), ParseRational("0.13485"));
    EXPECT_EQ(v.R()(p, p), ParseRational("-0.101"));
  }
  EXPECT_EQ(v.Q()(4, 4), ParseRational("0.3"));
  EXPECT_EQ(v.R()(4, 4), Rational(1));
  EXPECT_EQ(v.Q()(0, 1), Rational(0));
}

TEST(MatrixFormsTest, PaperExampleSatisfiesBothLemmas) {
  const Scenario s = PaperSync();
  ExactEngine e(s);
  MatrixFormVerifier v(s);
  v.Observe(e);
  while (e.k() < s.steps) {
    e.Step();
    v.Observe(e);
  }
  EXPECT_TRUE(v.failures().empty()) << v.failures().front();
  EXPECT_EQ(v.steps_checked(), 5);
  EXPECT_EQ(v.lemma_checks(), 4);  // k = 1..4
  EXPECT_EQ(v.phi_checks(), 4);
  // Phi_2k and Lambda_2k carry -R = -1 in the malicious row at every check.
  EXPECT_EQ(v.negative_malicious_rows(), 8);
}

TEST(MatrixFormsTest, PrintedLambda2FailsWhenTheGraphChanges) {
  // docs/evidence/lambda2-printed-index.json: G0[0] = {(2,1)}, G0[1] = {(3,1)}.
  const Scenario s = ParseScenario(R"({"agents": 3, "edges": [[1,2],[1,3],[2,1],[2,3],[3,1],[3,2]],
    "T": "1/2", "alpha": 3, "f": 0, "weights": "degree", "x0": [0, 4, 8], "v0": [0, 0, 0],
    "steps": 2, "edge_sets": [{"from": 0, "edges": [[2,1]]}, {"from": 1, "edges": [[3,1]]}]})",
                                   "evidence");
  ExactEngine e(s);
  MatrixFormVerifier v(s);
  v.Observe(e);
  e.Step();
  v.Observe(e);
  e.Step();
  v.Observe(e);
  EXPECT_TRUE(v.failures().empty());
  EXPECT_EQ(v.lemma_checks(), 1);
  EXPECT_EQ(v.printed_lambda2_mismatches(), 1);
}

}  // namespace
}  // namespace dpmsr
