// The numerical example of Section `sect: simulations`, run with the exact
// engine on the embedded example files, against what the text states.
// Where the text and the exact run disagree, the test asserts the exact
// value by the paper's own definitions and docs/findings.md records the
// difference.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "model/scenario_json.h"
#include "reference/exact_engine.h"
#include "reference/safety_interval.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

Scenario Example(const std::string& name) { return test::LoadExample(name); }

Rational Spread(const ExactEngine& e) {
  std::vector<Rational> x;
  for (int i = 0; i < e.scenario().num_agents(); ++i) {
    if (!e.scenario().IsMalicious(i)) x.push_back(e.position_hat(i, e.k()));
  }
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return *hi - *lo;
}

// Rounds to two decimals as the paper prints intervals.
std::string TwoDecimals(const Rational& r) { return FormatSignificant(r, r < 1 ? 2 : 3); }

struct RunOutcome {
  bool stayed_in_safety = true;
  bool agent_5_never_used_a_neighbour = true;
};

RunOutcome RunToEnd(ExactEngine& e, const Interval& safe) {
  RunOutcome run;
  while (e.k() < e.scenario().steps) {
    e.Step();
    if (e.scenario().num_agents() >= 5 && !e.used(4).empty())
      run.agent_5_never_used_a_neighbour = false;
    for (int i = 0; i < e.scenario().num_agents(); ++i) {
      if (!e.scenario().IsMalicious(i) && !safe.Contains(e.position_hat(i, e.k())))
        run.stayed_in_safety = false;
    }
  }
  return run;
}

TEST(PaperExampleTest, SynchronousDpMsrReachesConsensusInsideS) {
  const Scenario s = Example("paper-sync-dpmsr");
  const Interval safe = SafetyInterval(s);
  // "By eqn: SafetyInterval, the safety interval is S = [0.19, 8.54]."
  EXPECT_EQ(safe.lo, Rational(1909, 10000));
  EXPECT_EQ(safe.hi, Rational(42697, 5000));
  EXPECT_EQ(TwoDecimals(safe.lo), "0.19");
  EXPECT_EQ(TwoDecimals(safe.hi), "8.54");
  ExactEngine e(s);
  const RunOutcome run = RunToEnd(e, safe);
  // "the normal agents are not affected by the malicious agent 1 and
  // achieve consensus inside the safety region S".
  EXPECT_TRUE(run.stayed_in_safety);
  EXPECT_LT(Spread(e), Rational(1, 1000000));
  for (int i = 1; i < 5; ++i) EXPECT_LT(abs(e.velocity(i)), Rational(1, 1000000));
}

TEST(PaperExampleTest, ConventionalLawFollowsTheMaliciousAgent) {
  const Scenario s = Example("paper-sync-conventional");
  const Interval safe = SafetyInterval(s);
  ExactEngine e(s);
  const RunOutcome run = RunToEnd(e, safe);
  // "The normal agents achieve agreement, but by following the malicious
  // agent. Thus, the safety condition is not met."
  EXPECT_FALSE(run.stayed_in_safety);
  for (int i = 1; i < 5; ++i)
    EXPECT_LT(abs(e.position(i) - 10), Rational(1, 100)) << "agent " << i + 1;
}

TEST(PaperExampleTest, WithoutEdge25AgentFiveCannotUpdateAndNoConsensus) {
  const Scenario s = Example("paper-sync-not-robust");
  EXPECT_FALSE(s.graph.HasEdge(1, 4));
  EXPECT_EQ(s.graph.in_degree(4), 2);  // "it has only two neighbors"
  ExactEngine e(s);
  const RunOutcome run = RunToEnd(e, SafetyInterval(s));
  // "agent 5 cannot make any updates" and "consensus is not attained".
  EXPECT_TRUE(run.agent_5_never_used_a_neighbour);
  EXPECT_GT(Spread(e), Rational(1));
}

TEST(PaperExampleTest, AsynchronousOverFig1SplitsIntoTwoGroups) {
  const Scenario s = Example("paper-async-dpmsr");
  const Interval safe = DelaySafetyInterval(s);
  // eqn: DelaySafetyInterval over the normal agents 1, 2, 3, 5 (x = 4, 10,
  // 8, 1; v = 0, -1, -1, 3; T - alpha T^2/2 = 0.13485) gives
  // [1 - 0.13485, 10 + 3 * 0.13485] = [0.86515, 10.40455]. The paper prints
  // [0.865, 10.54]: its upper end 10 + 4 * 0.13485 uses v = 4, the initial
  // velocity of the malicious agent 4 (docs/findings.md).
  EXPECT_EQ(safe.lo, Rational(17303, 20000));
  EXPECT_EQ(safe.hi, Rational(208091, 20000));
  EXPECT_EQ(TwoDecimals(safe.lo), "0.87");
  EXPECT_EQ(Rational(10) + Rational(4) * (s.T - s.alpha * s.T * s.T / 2),
            Rational(52697, 5000));  // 10.5394, printed 10.54
  ExactEngine e(s);
  const RunOutcome run = RunToEnd(e, safe);
  EXPECT_TRUE(run.stayed_in_safety);
  // "the normal agents do not come to consensus": agents 2 and 3 stay
  // around 9.
  EXPECT_GT(Spread(e), Rational(1));
  EXPECT_LT(abs(e.position(1) - 9), Rational(1, 100));
  EXPECT_LT(abs(e.position(2) - 9), Rational(1, 100));
}

TEST(PaperExampleTest, AsynchronousOverCompleteGraphReachesConsensus) {
  const Scenario s = Example("paper-async-complete");
  const Interval safe = DelaySafetyInterval(s);
  ExactEngine e(s);
  const RunOutcome run = RunToEnd(e, safe);
  EXPECT_TRUE(run.stayed_in_safety);
  EXPECT_LT(Spread(e), Rational(1, 1000000));
}

}  // namespace
}  // namespace dpmsr
