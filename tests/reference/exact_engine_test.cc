// The exact engine on steps worked out by hand (the arithmetic is written
// out in the comments), for every algorithm variant: synchronous DP-MSR
// (the paper's example), the conventional law, asynchronous updates with
// delays and held samples, omissive faults, time-varying graphs, weight
// policies and malicious dynamics.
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

TEST(ExactEngineTest, AsynchronousHoldAndDelayByHand) {
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 0,
      "x0": [0, 4, 8], "v0": [0, 0, 0], "updates": {"1": {"times": [0, 2]}},
      "delays": [{"edge": [2, 1], "delay": 1}], "tau": 2, "steps": 2})",
                                   "test");
  ExactEngine e(s);
  e.Step();
  // k = 0: agent 1 samples x2[-1] = 4 (history = x0) and x3[0] = 8, a = 1/3:
  // u = 4/3 + 8/3 = 4, x = 0 + 0 + 4/8 = 1/2, v = 2.
  EXPECT_EQ(e.used(0)[0].time, -1);
  EXPECT_EQ(e.position(0), Q("1/2"));
  EXPECT_EQ(e.velocity(0), Q("2"));
  EXPECT_EQ(e.position(1), Q("4"));     // u = -4/3 + 4/3 = 0
  EXPECT_EQ(e.position(2), Q("15/2"));  // u = -8/3 - 4/3 = -4
  e.Step();
  // k = 1: agent 1 does not update: it holds x2[-1] = 4, x3[0] = 8 and a = 1/3
  // with its current x = 1/2, v = 2: u = (7/2 + 15/2)/3 - 6 = -7/3,
  // x = 1/2 + 1 - 7/24 = 29/24, v = 2 - 7/6 = 5/6.
  EXPECT_FALSE(e.updated_last_step(0));
  EXPECT_EQ(e.position(0), Q("29/24"));
  EXPECT_EQ(e.velocity(0), Q("5/6"));
  // Agent 2 updates with x1[1] = 1/2, x3[1] = 15/2: u = (-7/2 + 7/2)/3 = 0.
  EXPECT_TRUE(e.updated_last_step(1));
  EXPECT_EQ(e.position(1), Q("4"));
}

// The timing given step by step (as an adversary gives it) in place of the
// schedule and delays of AsynchronousHoldAndDelayByHand spelled out: the
// same values, by the same hand arithmetic. Then the model's limits.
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

TEST(ExactEngineTest, OmissiveFaultTrimsFMinusMissed) {
  // Complete graph on 4 agents, f = 1, agent 4 malicious at 100 omitting at
  // k = 0. Agent 3 (x = 2) receives 1 (-2) and 2 (-1) only: m = 1, so it
  // trims f - m = 0 and keeps both with a = 1/3: u = -1, x = 2 - 1/8.
  // (Without the omission it would drop 4 and 1 and keep 2 with a = 1/2.)
  const Scenario s = ParseScenario(R"({"agents": 4, "edges": [[1,2],[1,3],[1,4],[2,1],[2,3],
      [2,4],[3,1],[3,2],[3,4],[4,1],[4,2],[4,3]], "T": "1/2", "alpha": 3, "f": 1,
      "x0": [0, 1, 2, 100], "v0": [0, 0, 0, 0],
      "malicious": {"4": {"positions": [100], "omit": [0]}}, "steps": 1})",
                                   "test");
  ExactEngine e(s);
  e.Step();
  EXPECT_EQ(e.missed(2), 1);
  EXPECT_TRUE(e.ignored(2).empty());
  EXPECT_EQ(Neighbours(e, 2), (std::vector<int>{0, 1}));
  EXPECT_EQ(e.used(2)[0].weight, Q("1/3"));
  EXPECT_EQ(e.position(2), Q("15/8"));
  EXPECT_EQ(e.velocity(2), Q("-1/2"));
}

TEST(ExactEngineTest, TimeVaryingGraphAndDegreeWeights) {
  // G0[0] = {(2,1)}, G0[k >= 1] = {(3,1)}; f = 0, weights 1/(1 + d_i[k]).
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 0,
      "weights": "degree", "x0": [0, 4, 8], "v0": [0, 0, 0], "steps": 2,
      "edge_sets": [{"from": 0, "edges": [[2,1]]}, {"from": 1, "edges": [[3,1]]}]})",
                                   "test");
  ExactEngine e(s);
  e.Step();
  // k = 0: agent 1 hears agent 2 only, a = 1/2: u = 2, x = 1/4, v = 1.
  EXPECT_EQ(Neighbours(e, 0), (std::vector<int>{1}));
  EXPECT_EQ(e.used(0)[0].weight, Q("1/2"));
  EXPECT_EQ(e.position(0), Q("1/4"));
  EXPECT_TRUE(e.used(1).empty());  // agent 2 has no in-edge in G0[0]
  e.Step();
  // k = 1: agent 1 hears agent 3 (x3[1] = 8): u = (8 - 1/4)/2 - 3 = 7/8,
  // x = 1/4 + 1/2 + 7/64 = 55/64.
  EXPECT_EQ(Neighbours(e, 0), (std::vector<int>{2}));
  EXPECT_EQ(e.position(0), Q("55/64"));
}

TEST(ExactEngineTest, ExplicitWeights) {
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 0,
      "weights": [{"edge": [1,2], "weight": "1/4"}, {"edge": [1,3], "weight": "1/2"},
                  {"edge": [2,1], "weight": "1/8"}, {"edge": [2,3], "weight": "1/2"},
                  {"edge": [3,1], "weight": "1/8"}, {"edge": [3,2], "weight": "1/4"}],
      "x0": [0, 4, 8], "v0": [0, 0, 0], "steps": 1})",
                                   "test");
  ExactEngine e(s);
  e.Step();
  // Agent 1: u = 4/8 + 8/8 = 3/2, x = 3/16. Agent 2: u = -4/4 + 4/4 = 0.
  EXPECT_EQ(e.position(0), Q("3/16"));
  EXPECT_EQ(e.position(1), Q("4"));
}

TEST(ExactEngineTest, MaliciousPositionsCycleAndInputIsDerived) {
  // Agent 3 malicious with positions 2, 9 cycling from x3[0] = 8, v3[0] = 1:
  // v[k+1] = (2/T)(x[k+1] - x[k]) - v[k]: v[1] = 4(2 - 8) - 1 = -25,
  // v[2] = 4(9 - 2) + 25 = 53, x[3] = 2 again.
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 1,
      "x0": [0, 4, 8], "v0": [0, 0, 1], "malicious": {"3": {"positions": [2, 9]}},
      "steps": 3})",
                                   "test");
  ExactEngine e(s);
  e.Step();
  EXPECT_EQ(e.position(2), Q("2"));
  EXPECT_EQ(e.velocity(2), Q("-25"));
  e.Step();
  EXPECT_EQ(e.position(2), Q("9"));
  EXPECT_EQ(e.velocity(2), Q("53"));
  e.Step();
  EXPECT_EQ(e.position(2), Q("2"));
}

TEST(ExactEngineTest, FormationOffsetsUseRelativePositions) {
  // delta = (0, 2, 0): x-hat = x - delta, so agent 2 at x = 6 acts as 4.
  // With f = 0, agent 1 (x-hat 0) sees 4 and 8: u = 4, x = 1/2 as above.
  const Scenario s = ParseScenario(std::string("{") + kTriangle + R"(, "f": 0,
      "x0": [0, 6, 8], "v0": [0, 0, 0], "delta": [0, 2, 0], "steps": 1})",
                                   "test");
  ExactEngine e(s);
  e.Step();
  EXPECT_EQ(e.position(0), Q("1/2"));
  EXPECT_EQ(e.position(1), Q("6"));  // x-hat stays 4 (u = 0), x = 4 + 2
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
