// The verification of Theorem `NecSufSynch` on graphs whose class is known
// by hand or from the paper: the complete graphs K4 ((2,2)-robust, not
// 3-robust: r <= ceil(n/2)) and K5 (3-robust), the path on 4 agents
// (neither), Fig. 1 ((2,2)-robust but not 3-robust, Section
// `sect: simulations`) and Fig. 1 without edge (2,5) (not (2,2)-robust);
// the runs each class implies; and a violation, forced by a step cap too
// short for agreement, reported with a frozen attack that replays.
#include "verification/verify.h"

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/scenario_json.h"
#include "reference/exact_engine.h"
#include "robustness/constructions.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

Digraph Path4() { return Digraph(4, {{0, 1}, {1, 0}, {1, 2}, {2, 1}, {2, 3}, {3, 2}}); }

Digraph Fig1WithoutEdge25() {
  const Scenario fig1 = test::LoadExample("paper-sync-dpmsr");
  std::vector<Edge> edges;
  for (const Edge& e : fig1.graph.edges()) {
    if (!(e.from == 1 && e.to == 4)) edges.push_back(e);
  }
  return Digraph(5, edges);
}

TEST(ClassifyTest, GraphsOfKnownClass) {
  EXPECT_EQ(Classify(CompleteGraph(4), 1), GraphClass::kSyncRobustOnly);
  EXPECT_EQ(Classify(CompleteGraph(5), 1), GraphClass::kAsyncRobust);
  EXPECT_EQ(Classify(Path4(), 1), GraphClass::kNeither);
  EXPECT_EQ(Classify(test::LoadExample("paper-sync-dpmsr").graph, 1), GraphClass::kSyncRobustOnly);
  EXPECT_EQ(Classify(Fig1WithoutEdge25(), 1), GraphClass::kNeither);
  EXPECT_EQ(GraphClassName(GraphClass::kAsyncRobust, 1), "3-robust");
  EXPECT_EQ(GraphClassName(GraphClass::kSyncRobustOnly, 2), "(3,3)-robust only");
  EXPECT_THROW(Classify(CompleteGraph(3), 3), InputError);
}

TEST(VerifySynchronousTest, RobustGraphRunsEveryMaliciousSetAgainstEveryAdversary) {
  VerifyOptions o;
  o.f = 1;
  const GraphVerdict v = VerifySynchronous(CompleteGraph(4), o);
  EXPECT_TRUE(v.holds) << v.violation;
  EXPECT_EQ(v.checks, 4 * static_cast<int>(Adversaries().size()));
  EXPECT_FALSE(v.counterexample);
}

TEST(VerifySynchronousTest, NonRobustGraphGetsTheNecessityAttack) {
  const GraphVerdict v = VerifySynchronous(Fig1WithoutEdge25(), VerifyOptions{});
  EXPECT_TRUE(v.holds) << v.violation;
  EXPECT_EQ(v.checks, 1);
}

// Two steps cannot bring agreement to V(1)/64: the first run fails there,
// and its frozen attack replays on the engine.
TEST(VerifySynchronousTest, AViolationComesWithAFrozenAttackThatReplays) {
  VerifyOptions o;
  o.max_steps = 2;
  const GraphVerdict v = VerifySynchronous(CompleteGraph(4), o);
  EXPECT_FALSE(v.holds);
  EXPECT_EQ(v.violation, "constant 0, malicious {1}: no agreement to V(1)/64 within 2 steps");
  ASSERT_TRUE(v.counterexample);
  ExactEngine replay(ParseScenario(ToJson(*v.counterexample), "frozen"));
  replay.Step();
  replay.Step();
  EXPECT_EQ(replay.k(), 2);
}

}  // namespace
}  // namespace dpmsr
