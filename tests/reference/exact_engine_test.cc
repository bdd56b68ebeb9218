// What only the exact engine does, on steps worked out by hand (the
// arithmetic is written out in the comments): the paper's example in exact
// fractions (DP-MSR and the conventional law), its safety intervals, the
// timing given step by step, and many steps across the common-factor
// reductions. The hand cases of every engine (asynchronous updates with
// delays and held samples, omissive faults, time-varying graphs, weight
// policies, malicious dynamics) run on all three in
// tests/engines/engine_test.cc.
#include "reference/exact_engine.h"

#include <gtest/gtest.h>

#include "model/scenario_json.h"
#include "reference/safety_interval.h"

namespace dpmsr {
namespace {

Rational Q(const char* text) { return ParseRational(text); }

constexpr const char* kFig1Edges =
    R"("edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]])";

Scenario PaperSync(const std::string& algorithm) {
  return ParseScenario(std::string(R"({"agents": 5, )") + kFig1Edges + R"(,
    "T": "0.3", "alpha": "3.67", "f": 1, "algorithm": ")" +
                           algorithm + R"(",
    "x0": ["10","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
    "malicious": {"1": {"positions": ["10"]}}, "steps": 3})",
                       "test");
}

std::vector<int> Neighbours(const ExactEngine& e, int i) {
  std::vector<int> out;
  for (const HeldSample& h : e.used(i)) out.push_back(h.neighbour);
  return out;
}

TEST(ExactEngineTest, PaperSynchronousFirstStepByHand) {
  ExactEngine e(PaperSync("dp-msr"));
  e.Step();
  // T^2/2 = 0.045. Agent 2 (x=4, v=-6): neighbours 1 (+6) and 4 (-3); f=1
  // drops both, so u = -alpha v = 22.02; x = 4 - 1.8 + 0.045*22.02 = 3.1909,
  // v = -6 + 0.3*22.02 = 0.606.
  EXPECT_TRUE(e.used(1).empty());
  EXPECT_EQ(e.position(1), Q("3.1909"));
  EXPECT_EQ(e.velocity(1), Q("0.606"));
  // Agent 3 (2.5, -5): neighbours 2 (+1.5), 4 (-1.5), 5 (+5.5); drops 5 and
  // 4, keeps 2 with a = 1/2: u = 0.75 + 18.35 = 19.1; x = 1 + 0.8595.
  EXPECT_EQ(Neighbours(e, 2), (std::vector<int>{1}));
  EXPECT_EQ(e.position(2), Q("1.8595"));
  EXPECT_EQ(e.velocity(2), Q("0.73"));
  // Agent 4 (1, 1): neighbours 1 (+9), 2 (+3); drops 1; u = 1.5 - 3.67.
  EXPECT_EQ(e.position(3), Q("1.20235"));
  EXPECT_EQ(e.velocity(3), Q("0.349"));
  // Agent 5 (8, 4): neighbours 1 (+2), 2 (-4), 4 (-7); keeps 2: u = -2 - 14.68.
  EXPECT_EQ(e.position(4), Q("8.4494"));
  EXPECT_EQ(e.velocity(4), Q("-1.004"));
  // The malicious agent stays at 10 with zero velocity (u = 0).
  EXPECT_EQ(e.position(0), Q("10"));
  EXPECT_EQ(e.velocity(0), Q("0"));
}

TEST(ExactEngineTest, PaperConventionalFirstStepByHand) {
  ExactEngine e(PaperSync("conventional"));
  e.Step();
  // Agent 2: a = 1/3 for neighbours 1 and 4: u = 2 - 1 + 22.02 = 23.02;
  // x = 2.2 + 0.045*23.02 = 3.2359, v = -6 + 6.906.
  EXPECT_EQ(e.position(1), Q("3.2359"));
  EXPECT_EQ(e.velocity(1), Q("0.906"));
  // Agent 3: a = 1/4: u = (1.5 - 1.5 + 5.5)/4 + 18.35 = 19.725.
  EXPECT_EQ(e.position(2), Q("1.887625"));
  EXPECT_EQ(e.velocity(2), Q("0.9175"));
}

TEST(ExactEngineTest, PaperSafetyIntervalByHand) {
  // T - alpha T^2/2 = 0.3 - 0.16515 = 0.13485; times v^N[0] = (-6, -5, 1, 4):
  // min -0.8091, max 0.5394; positions of agents 2..5 span [1, 8].
  const Interval s = SafetyInterval(PaperSync("dp-msr"));
  EXPECT_EQ(s.lo, Q("0.1909"));
  EXPECT_EQ(s.hi, Q("8.5394"));
}

// T = 1/2, alpha = 3: alpha T = 3/2 lies in [1 + 1/8, 2 - 1/8].
constexpr const char* kTriangle =
    R"("agents": 3, "edges": [[1,2],[1,3],[2,1],[2,3],[3,1],[3,2]], "T": "1/2", "alpha": 3)";

TEST(ExactEngineTest, SafetyIntervalsSpanOnlyTheNormalAgentsByHand) {
  // T - alpha T^2/2 = 1/2 - 3/8 = 1/8; times the normal v0 (2, -1): 1/4 and
  // -1/8. Agent 3 is malicious, far outside, with the largest velocity.
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 1, "tau": 1,
      "x0": [1, 2, 50], "v0": [2, -1, 7], "history": [[0, 3, -40]],
      "malicious": {"3": {"positions": [100]}}, "steps": 1})",
                                   "test");
  // S: the normal x0 span [1, 2], widened to [1 - 1/8, 2 + 1/4].
  const Interval sync = SafetyInterval(s);
  EXPECT_EQ(sync.lo, Q("7/8"));
  EXPECT_EQ(sync.hi, Q("9/4"));
  // S_tau: the normal x0 and x[-1] (1, 0 and 2, 3) span [0, 3].
  const Interval delayed = DelaySafetyInterval(s);
  EXPECT_EQ(delayed.lo, Q("-1/8"));
  EXPECT_EQ(delayed.hi, Q("13/4"));
}

// The timing given step by step (as an adversary gives it) in place of the
// schedule and delays of EngineTest.AsynchronousHoldAndDelayByHand
// (tests/engines/engine_test.cc) spelled out: the same values, by the same
// hand arithmetic. Then the model's limits.
TEST(ExactEngineTest, GivenTimingEqualsTheScheduleItSpellsOut) {
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 0,
      "x0": [0, 4, 8], "v0": [0, 0, 0], "tau": 2, "steps": 3})",
                                   "test");
  const int edge_21 = s.graph.EdgeIndex(1, 0);
  StepTiming first{{true, true, true}, std::vector<int64_t>(s.graph.num_edges(), 0)};
  first.delay[edge_21] = 1;
  StepTiming second{{false, true, true}, std::vector<int64_t>(s.graph.num_edges(), 0)};
  ExactEngine e(s);
  EXPECT_THROW(e.Step({}, second), std::invalid_argument);  // holds at k = 0
  StepTiming too_late = first;
  too_late.delay[edge_21] = 3;
  EXPECT_THROW(e.Step({}, too_late), std::invalid_argument);  // beyond tau = 2
  e.Step({}, first);
  EXPECT_EQ(e.used(0)[0].time, -1);
  EXPECT_EQ(e.oldest_sample(0), -1);
  EXPECT_EQ(e.position(0), Q("1/2"));
  EXPECT_EQ(e.velocity(0), Q("2"));
  e.Step({}, second);
  EXPECT_FALSE(e.updated_last_step(0));
  EXPECT_EQ(e.position(0), Q("29/24"));
  EXPECT_EQ(e.velocity(0), Q("5/6"));
  EXPECT_EQ(e.position(1), Q("4"));
  // At k = 2 agent 1 would use x2[-1]: effective delay 3 > tau.
  EXPECT_THROW(e.Step({}, second), std::invalid_argument);
  EXPECT_THROW(e.Step({}, StepTiming{{true, true}, first.delay}), std::invalid_argument);
}

TEST(ExactEngineTest, ManyStepsStayExactAcrossReductions) {
  // Run past several common-factor reductions and check an invariant that
  // holds exactly: with f = 0, no malicious agent and symmetric weights
  // (degree policy on a complete graph), sum of velocities obeys
  // sum v[k+1] = (1 - alpha T) sum v[k] (the Laplacian terms cancel).
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 0,
      "weights": "degree", "x0": ["0.1", 4, 8], "v0": [1, "-1/3", 0], "steps": 40})",
                                   "test");
  ExactEngine e(s);
  for (int k = 0; k < 40; ++k) {
    const Rational before = e.velocity(0) + e.velocity(1) + e.velocity(2);
    e.Step();
    EXPECT_EQ(e.velocity(0) + e.velocity(1) + e.velocity(2), Rational(-1, 2) * before) << k;
  }
}

}  // namespace
}  // namespace dpmsr
