// The engine contract (model/engine.h) on steps worked out by hand, one
// suite typed over the three engines: the exact engine, the fast double
// engine and the naive double engine. Every case states its scenario and
// the arithmetic in its comments; the expected values are the hand values,
// exact fractions. The scenarios are dyadic, so the double engines compute
// most of them exactly too (EngineTraits::ExpectValue says how each engine
// is held to a hand value). Then the cases that apply to the double engines
// only (values beyond the range of a double).
//
// What belongs to one engine stays with it: the paper's example in
// fractions, timings given step by step and the exact reductions in
// tests/reference/exact_engine_test.cc; threads, kernel paths, huge values
// and the forward error bound in tests/optimized/fast_engine_test.cc.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "model/engine.h"
#include "model/input_error.h"
#include "model/rational.h"
#include "model/scenario_json.h"
#include "optimized/fast_engine.h"
#include "optimized/naive_engine.h"
#include "reference/exact_engine.h"

namespace dpmsr {
namespace {

Scenario Parse(const std::string& json) { return ParseScenario(json, "test"); }

// How a hand value (an exact fraction) is held against engine E's number.
template <typename E>
struct EngineTraits;

template <>
struct EngineTraits<ExactEngine> {
  static constexpr const char* kName = "Exact";
  // position_hat keeps [k - tau, k] and throws std::out_of_range outside.
  static constexpr bool kKeepsStepBeforeWindow = false;
  static constexpr bool kThrowsOutsideWindow = true;
  // Exactly.
  static void ExpectValue(const Rational& actual, const char* expected) {
    EXPECT_EQ(actual, ParseRational(expected)) << "expected " << expected;
  }
  // The value of a used sample: the exact engine does not store it, so
  // x-hat_j[t] while position_hat still keeps time t.
  static void ExpectUsedValue(const ExactEngine& e, const HeldSample& s, const char* expected) {
    if (s.time >= e.k() - e.scenario().tau)
      ExpectValue(e.position_hat(s.neighbour, s.time), expected);
  }
};

// The double engines: exactly the hand value when it is a double (every
// operation on dyadic inputs with short mantissas is exact); otherwise
// within a few roundings, 2^-48 relative.
struct DoubleTraits {
  static void ExpectValue(double actual, const char* expected) {
    const Rational q = ParseRational(expected);
    const double nearest = ToDouble(q);
    if (FromDouble(nearest) == q) {
      EXPECT_EQ(actual, nearest) << "expected " << expected;
    } else {
      EXPECT_LE(std::abs(actual - nearest), 0x1p-48 * std::abs(nearest)) << "expected " << expected;
    }
  }
  // The value of a used sample, as the engine read it.
  template <typename E>
  static void ExpectUsedValue(const E& /*engine*/, const UsedSample& s, const char* expected) {
    ExpectValue(s.value, expected);
  }
};

template <>
struct EngineTraits<FastEngine> : DoubleTraits {
  static constexpr const char* kName = "Fast";
  // position_hat keeps [k - tau - 1, k]; outside it is a debug check only.
  static constexpr bool kKeepsStepBeforeWindow = true;
  static constexpr bool kThrowsOutsideWindow = false;
};

template <>
struct EngineTraits<NaiveEngine> : DoubleTraits {
  static constexpr const char* kName = "Naive";
  // position_hat keeps [k - tau - 1, k] and throws std::out_of_range outside.
  static constexpr bool kKeepsStepBeforeWindow = true;
  static constexpr bool kThrowsOutsideWindow = true;
};

struct EngineNames {
  template <typename E>
  static std::string GetName(int /*index*/) {
    return EngineTraits<E>::kName;
  }
};

template <DpMsrEngine E>
class EngineTest : public ::testing::Test {
 protected:
  using Traits = EngineTraits<E>;

  static void ExpectPosition(const E& e, int i, const char* expected) {
    SCOPED_TRACE(fmt::format("position of agent {} at k = {}", i + 1, e.k()));
    Traits::ExpectValue(e.position(i), expected);
  }
  static void ExpectVelocity(const E& e, int i, const char* expected) {
    SCOPED_TRACE(fmt::format("velocity of agent {} at k = {}", i + 1, e.k()));
    Traits::ExpectValue(e.velocity(i), expected);
  }
  static void ExpectWeight(const E& e, int i, size_t q, const char* expected) {
    SCOPED_TRACE(fmt::format("weight of agent {}'s used sample {} at k = {}", i + 1, q, e.k()));
    ASSERT_LT(q, e.used(i).size());
    Traits::ExpectValue(e.used(i)[q].weight, expected);
  }
  // The neighbours agent i used in the last step, in used() order.
  static std::vector<int> UsedNeighbours(const E& e, int i) {
    std::vector<int> out;
    for (const auto& s : e.used(i)) out.push_back(s.neighbour);
    return out;
  }
  // The sampling times of agent i's used samples.
  static std::vector<int64_t> UsedTimes(const E& e, int i) {
    std::vector<int64_t> out;
    for (const auto& s : e.used(i)) out.push_back(s.time);
    return out;
  }

  // Agent 1 at 0 receives agents 2..n at the given positions (T = 1/4,
  // alpha = 5, v0 = 0); the neighbours it ignores at k = 0 (0-based).
  static std::vector<int> IgnoredAtFirstStep(const std::string& positions, int f) {
    const int n = 1 + static_cast<int>(std::count(positions.begin(), positions.end(), ',')) + 1;
    std::string edges;
    for (int j = 2; j <= n; ++j) edges += (j > 2 ? "," : "") + fmt::format("[{},1]", j);
    std::string zeros;
    for (int j = 1; j <= n; ++j) zeros += j > 1 ? ",0" : "0";
    E e(Parse(fmt::format(R"({{"agents": {}, "edges": [{}], "T": "1/4", "alpha": 5, "f": {},
                               "x0": [0,{}], "v0": [{}], "steps": 1}})",
                          n, edges, f, positions, zeros)));
    e.Step();
    return e.ignored(0);
  }

  // Agent 1 (at 0, velocity v) receives agents 2..n at positions `others`;
  // T = 1/2, alpha = 3, so h = T^2/2 = 1/8. Agents 2..n receive nothing and
  // have v0 = 0.
  static E Star(const std::vector<int>& others, int f, int v) {
    std::string edges, x0 = "0", v0 = std::to_string(v);
    for (size_t q = 0; q < others.size(); ++q) {
      edges += fmt::format("{}[{},1]", q > 0 ? "," : "", q + 2);
      x0 += fmt::format(",{}", others[q]);
      v0 += ",0";
    }
    return E(Parse(fmt::format(R"({{"agents": {}, "edges": [{}], "T": "1/2", "alpha": 3,
                                   "f": {}, "x0": [{}], "v0": [{}], "steps": 1}})",
                               others.size() + 1, edges, f, x0, v0)));
  }
};

using Engines = ::testing::Types<ExactEngine, FastEngine, NaiveEngine>;
TYPED_TEST_SUITE(EngineTest, Engines, EngineNames);

// T = 1/2, alpha = 3: alpha T = 3/2 lies in [1 + 1/8, 2 - 1/8].
constexpr const char* kTriangle =
    R"("agents": 3, "edges": [[1,2],[1,3],[2,1],[2,3],[3,1],[3,2]], "T": "1/2", "alpha": 3)";

// Two agents that see each other, no trimming, T = 1/2, alpha = 3. By hand:
// a_12 = a_21 = 1/2 (one neighbour used); u_1 = (1 - 0)/2 = 1/2, x_1[1] =
// 0 + 0 + (1/8)(1/2) = 1/16, v_1[1] = 1/4; u_2 = -1/2, x_2[1] = 15/16,
// v_2[1] = -1/4. Step 2: u_1 = (15/16 - 1/16)/2 - 3/4 = -5/16, x_1[2] =
// 1/16 + 1/8 - 5/128 = 19/128, v_1[2] = 1/4 - 5/32 = 3/32.
TYPED_TEST(EngineTest, TwoAgentStepsByHand) {
  TypeParam e(Parse(R"({"agents": 2, "edges": [[1,2],[2,1]], "T": "1/2", "alpha": 3, "f": 0,
                        "x0": [0, 1], "v0": [0, 0], "steps": 2})"));
  EXPECT_EQ(e.k(), 0);
  EXPECT_TRUE(e.used(0).empty());  // before the first step
  e.Step();
  EXPECT_EQ(e.k(), 1);
  this->ExpectPosition(e, 0, "1/16");
  this->ExpectVelocity(e, 0, "1/4");
  this->ExpectPosition(e, 1, "15/16");
  this->ExpectVelocity(e, 1, "-1/4");
  EXPECT_EQ(this->UsedNeighbours(e, 0), (std::vector<int>{1}));
  this->ExpectWeight(e, 0, 0, "1/2");
  e.Step();
  this->ExpectPosition(e, 0, "19/128");
  this->ExpectVelocity(e, 0, "3/32");
  EXPECT_EQ(e.position_hat(0, 2), e.position(0));  // delta = 0
  if constexpr (TestFixture::Traits::kKeepsStepBeforeWindow) {
    // tau = 0, and x-hat[k - 1] is still kept.
    TestFixture::Traits::ExpectValue(e.position_hat(0, 1), "1/16");
  }
}

// The step-2 rule by hand (agents 0-based: neighbour q+1 has the q-th value).
TYPED_TEST(EngineTest, TrimmingRuleByHand) {
  // Values 0, 0, 1, 1, -1 and f = 1: the largest >= 0 is 1 (tie: agent 4
  // before 5), the smallest <= 0 is -1.
  EXPECT_EQ(this->IgnoredAtFirstStep("0,0,1,1,-1", 1), (std::vector<int>{3, 5}));
  // f = 2: both 1s; -1 and then the first 0 (agent 2).
  EXPECT_EQ(this->IgnoredAtFirstStep("0,0,1,1,-1", 2), (std::vector<int>{1, 3, 4, 5}));
  // All zero, f = 1: both rules pick agent 2; it is dropped once and
  // nothing else is dropped in its place.
  EXPECT_EQ(this->IgnoredAtFirstStep("0,0,0", 1), (std::vector<int>{1}));
  // Fewer than f values on a side: all of them go; the zero is on both.
  EXPECT_EQ(this->IgnoredAtFirstStep("0,5", 2), (std::vector<int>{1, 2}));
  // Larger f than neighbours (f = n = 4, the largest f): everything is dropped.
  EXPECT_EQ(this->IgnoredAtFirstStep("3,-2,7", 4), (std::vector<int>{1, 2, 3}));
  // Many values: the two largest and two smallest of 9, ties by agent.
  EXPECT_EQ(this->IgnoredAtFirstStep("4,-3,4,2,-3,-3,9,0,1", 2), (std::vector<int>{1, 2, 5, 7}));
}

// Agents 2..6 at 2, 2, -1, 0, -1 (relative values, agent 1 is at 0), f = 1.
// Largest >= 0: 2 (agents 2 and 3 tie: agent 2 goes). Smallest <= 0: -1
// (agents 4 and 6 tie: agent 4 goes). Used 3, 5, 6 with a = 1/4: u = (2 + 0
// - 1)/4 = 1/4, x_1[1] = h u = 1/32, v_1[1] = T u = 1/8.
TYPED_TEST(EngineTest, FirstStepWithTiesByHandFOne) {
  TypeParam e = this->Star({2, 2, -1, 0, -1}, 1, 0);
  e.Step();
  EXPECT_EQ(e.ignored(0), (std::vector<int>{1, 3}));
  EXPECT_EQ(this->UsedNeighbours(e, 0), (std::vector<int>{2, 4, 5}));
  EXPECT_EQ(this->UsedTimes(e, 0), (std::vector<int64_t>{0, 0, 0}));
  for (size_t q = 0; q < 3; ++q) this->ExpectWeight(e, 0, q, "1/4");
  ASSERT_EQ(e.used(0).size(), 3u);
  TestFixture::Traits::ExpectUsedValue(e, e.used(0)[2], "-1");
  EXPECT_EQ(e.missed(0), 0);
  EXPECT_TRUE(e.updated_last_step(0));
  this->ExpectPosition(e, 0, "1/32");
  this->ExpectVelocity(e, 0, "1/8");
  this->ExpectPosition(e, 1, "2");  // receives nothing, v = 0
}

// Agents 2..8 at 1, 3, -1, 1, -2, -1, 1, f = 2, v_1[0] = 1. Upper: 3 (agent
// 3), then the tied 1s in agent order: agent 2 goes, 5 and 8 stay. Lower:
// -2 (agent 6), then the tied -1s: agent 4 goes, 7 stays. Used 5, 7, 8:
// u = (1 - 1 + 1)/4 - 3 = -11/4, x_1[1] = T v + h u = 1/2 - 11/32 = 5/32,
// v_1[1] = 1 - 11/8 = -3/8.
TYPED_TEST(EngineTest, FirstStepWithTiesByHandFTwo) {
  TypeParam e = this->Star({1, 3, -1, 1, -2, -1, 1}, 2, 1);
  e.Step();
  EXPECT_EQ(e.ignored(0), (std::vector<int>{1, 2, 3, 5}));
  EXPECT_EQ(this->UsedNeighbours(e, 0), (std::vector<int>{4, 6, 7}));
  this->ExpectPosition(e, 0, "5/32");
  this->ExpectVelocity(e, 0, "-3/8");
}

// Agents 2..5 at 0, 0, 4, -4, f = 2: upper drops 4 and agent 2's zero,
// lower drops -4 and the same zero, which goes once and is not replaced:
// agent 3's zero is used, a = 1/2. u = 0 - 3 = -3, x_1[1] = 1/2 - 3/8 = 1/8,
// v_1[1] = 1 - 3/2 = -1/2.
TYPED_TEST(EngineTest, ZeroTakenByBothRulesIsDroppedOnce) {
  TypeParam e = this->Star({0, 0, 4, -4}, 2, 1);
  e.Step();
  EXPECT_EQ(e.ignored(0), (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(this->UsedNeighbours(e, 0), (std::vector<int>{2}));
  this->ExpectWeight(e, 0, 0, "1/2");
  this->ExpectPosition(e, 0, "1/8");
  this->ExpectVelocity(e, 0, "-1/2");
}

// Agent 1 updates at k = 0 and 3 only and samples agent 2 with delay 1; T =
// 1/4, alpha = 5, h = 1/32. At k = 0 it reads x-hat_2[-1] = 2 from the
// history: u = 2/2 = 1, x_1[1] = 1/32, v_1[1] = 1/4. At k = 1 it holds that
// sample against its own new position: u = (2 - 1/32)/2 - 5/4 = -17/64,
// x_1[2] = 1/32 + 1/16 - 17/2048 = 175/2048, v_1[2] = 1/4 - 17/256 = 47/256.
// At k = 3 it samples x-hat_2[2].
TYPED_TEST(EngineTest, HeldDelayedSampleByHand) {
  TypeParam e(Parse(R"({"agents": 2, "edges": [[2,1]], "T": "1/4", "alpha": 5, "f": 0, "tau": 3,
                        "x0": [0, 1], "v0": [0, 0], "history": [[0, 2], [0, 2], [0, 2]],
                        "updates": {"1": {"times": [3]}},
                        "delays": [{"edge": [2, 1], "delay": 1}], "steps": 4})"));
  e.Step();
  EXPECT_TRUE(e.updated_last_step(0));
  ASSERT_EQ(e.used(0).size(), 1u);
  EXPECT_EQ(e.used(0)[0].time, -1);
  TestFixture::Traits::ExpectUsedValue(e, e.used(0)[0], "2");
  this->ExpectPosition(e, 0, "1/32");
  this->ExpectVelocity(e, 0, "1/4");
  e.Step();
  EXPECT_FALSE(e.updated_last_step(0));
  ASSERT_EQ(e.used(0).size(), 1u);
  EXPECT_EQ(e.used(0)[0].time, -1);
  this->ExpectPosition(e, 0, "175/2048");
  this->ExpectVelocity(e, 0, "47/256");
  TestFixture::Traits::ExpectValue(e.position_hat(0, 1), "1/32");
  if constexpr (TestFixture::Traits::kThrowsOutsideWindow) {
    EXPECT_THROW(e.position_hat(0, 3), std::out_of_range);
  }
  e.Step();
  e.Step();
  EXPECT_TRUE(e.updated_last_step(0));
  EXPECT_EQ(this->UsedTimes(e, 0), (std::vector<int64_t>{2}));
}

// Agent 1 samples and trims at k = 0 and 2 only, and reads agent 2 with
// delay 1 (x2[-1] = 4 from the history = x0); tau = 2, f = 0, a = 1/3.
TYPED_TEST(EngineTest, AsynchronousHoldAndDelayByHand) {
  TypeParam e(Parse(std::string("{") + kTriangle + R"(, "f": 0,
      "x0": [0, 4, 8], "v0": [0, 0, 0], "updates": {"1": {"times": [0, 2]}},
      "delays": [{"edge": [2, 1], "delay": 1}], "tau": 2, "steps": 2})"));
  e.Step();
  // k = 0: agent 1 samples x2[-1] = 4 and x3[0] = 8: u = 4/3 + 8/3 = 4,
  // x = 0 + 0 + 4/8 = 1/2, v = 2.
  EXPECT_EQ(this->UsedTimes(e, 0), (std::vector<int64_t>{-1, 0}));
  this->ExpectPosition(e, 0, "1/2");
  this->ExpectVelocity(e, 0, "2");
  this->ExpectPosition(e, 1, "4");     // u = -4/3 + 4/3 = 0
  this->ExpectPosition(e, 2, "15/2");  // u = -8/3 - 4/3 = -4
  e.Step();
  // k = 1: agent 1 does not update: it holds x2[-1] = 4, x3[0] = 8 and a = 1/3
  // with its current x = 1/2, v = 2: u = (7/2 + 15/2)/3 - 6 = -7/3,
  // x = 1/2 + 1 - 7/24 = 29/24, v = 2 - 7/6 = 5/6.
  EXPECT_FALSE(e.updated_last_step(0));
  EXPECT_EQ(this->UsedTimes(e, 0), (std::vector<int64_t>{-1, 0}));
  this->ExpectPosition(e, 0, "29/24");
  this->ExpectVelocity(e, 0, "5/6");
  // Agent 2 updates with x1[1] = 1/2, x3[1] = 15/2: u = (-7/2 + 7/2)/3 = 0.
  EXPECT_TRUE(e.updated_last_step(1));
  this->ExpectPosition(e, 1, "4");
}

// Complete graph on 4 agents, f = 1, agent 4 malicious at 100 omitting at
// k = 0. Agent 3 (x = 2) receives 1 (-2) and 2 (-1) only: m = 1, so it
// trims f - m = 0 and uses both with a = 1/3: u = -1, x = 2 - 1/8.
// (Without the omission it would drop 4 and 1 and use 2 with a = 1/2.)
TYPED_TEST(EngineTest, OmissiveFaultTrimsFMinusMissed) {
  TypeParam e(Parse(R"({"agents": 4, "edges": [[1,2],[1,3],[1,4],[2,1],[2,3],
      [2,4],[3,1],[3,2],[3,4],[4,1],[4,2],[4,3]], "T": "1/2", "alpha": 3, "f": 1,
      "x0": [0, 1, 2, 100], "v0": [0, 0, 0, 0],
      "malicious": {"4": {"positions": [100], "omit": [0]}}, "steps": 1})"));
  e.Step();
  EXPECT_EQ(e.missed(2), 1);
  EXPECT_TRUE(e.ignored(2).empty());
  EXPECT_EQ(this->UsedNeighbours(e, 2), (std::vector<int>{0, 1}));
  this->ExpectWeight(e, 2, 0, "1/3");
  this->ExpectPosition(e, 2, "15/8");
  this->ExpectVelocity(e, 2, "-1/2");
}

// Agent 1 (malicious, at 100 then -20) omits at k = 0 only: agent 2 then
// trims f - 1 = 0 values and uses agent 3 although f = 1; at k = 1 it
// receives both and trims the malicious value.
TYPED_TEST(EngineTest, OmissionTrimsFewerOnlyWhileItLasts) {
  TypeParam e(Parse(R"({"agents": 3, "edges": [[1,2],[3,2]], "T": "1/4", "alpha": 5, "f": 1,
                        "x0": [100, 0, 50], "v0": [0, 0, 0],
                        "malicious": {"1": {"positions": [100, -20], "omit": [0]}},
                        "steps": 2})"));
  e.Step();
  EXPECT_EQ(e.missed(1), 1);
  EXPECT_TRUE(e.ignored(1).empty());
  EXPECT_EQ(this->UsedNeighbours(e, 1), (std::vector<int>{2}));
  this->ExpectPosition(e, 0, "100");
  EXPECT_FALSE(e.updated_last_step(0));
  EXPECT_TRUE(e.used(0).empty());  // malicious
  e.Step();
  EXPECT_EQ(e.missed(1), 0);
  EXPECT_EQ(e.ignored(1), (std::vector<int>{0}));
  this->ExpectPosition(e, 0, "-20");
}

// G0[0] = {(2,1)}, G0[k >= 1] = {(3,1)}; f = 0, weights 1/(1 + d_i[k]).
TYPED_TEST(EngineTest, TimeVaryingGraphAndDegreeWeights) {
  TypeParam e(Parse(std::string("{") + kTriangle + R"(, "f": 0,
      "weights": "degree", "x0": [0, 4, 8], "v0": [0, 0, 0], "steps": 2,
      "edge_sets": [{"from": 0, "edges": [[2,1]]}, {"from": 1, "edges": [[3,1]]}]})"));
  e.Step();
  // k = 0: agent 1 hears agent 2 only, a = 1/2: u = 2, x = 1/4, v = 1.
  EXPECT_EQ(this->UsedNeighbours(e, 0), (std::vector<int>{1}));
  this->ExpectWeight(e, 0, 0, "1/2");
  this->ExpectPosition(e, 0, "1/4");
  EXPECT_TRUE(e.used(1).empty());  // agent 2 has no in-edge in G0[0]
  e.Step();
  // k = 1: agent 1 hears agent 3 (x3[1] = 8): u = (8 - 1/4)/2 - 3 = 7/8,
  // x = 1/4 + 1/2 + 7/64 = 55/64.
  EXPECT_EQ(this->UsedNeighbours(e, 0), (std::vector<int>{2}));
  this->ExpectPosition(e, 0, "55/64");
}

TYPED_TEST(EngineTest, ExplicitWeights) {
  TypeParam e(Parse(std::string("{") + kTriangle + R"(, "f": 0,
      "weights": [{"edge": [1,2], "weight": "1/4"}, {"edge": [1,3], "weight": "1/2"},
                  {"edge": [2,1], "weight": "1/8"}, {"edge": [2,3], "weight": "1/2"},
                  {"edge": [3,1], "weight": "1/8"}, {"edge": [3,2], "weight": "1/4"}],
      "x0": [0, 4, 8], "v0": [0, 0, 0], "steps": 1})"));
  e.Step();
  // Agent 1: u = 4/8 + 8/8 = 3/2, x = 3/16. Agent 2: u = -4/4 + 4/4 = 0.
  this->ExpectPosition(e, 0, "3/16");
  this->ExpectPosition(e, 1, "4");
  this->ExpectWeight(e, 0, 0, "1/8");
  this->ExpectWeight(e, 0, 1, "1/8");
}

// Agent 3 malicious with positions 2, 9 cycling from x3[0] = 8, v3[0] = 1:
// v[k+1] = (2/T)(x[k+1] - x[k]) - v[k]: v[1] = 4(2 - 8) - 1 = -25,
// v[2] = 4(9 - 2) + 25 = 53, x[3] = 2 again.
TYPED_TEST(EngineTest, MaliciousPositionsCycleAndInputIsDerived) {
  TypeParam e(Parse(std::string("{") + kTriangle + R"(, "f": 1,
      "x0": [0, 4, 8], "v0": [0, 0, 1], "malicious": {"3": {"positions": [2, 9]}},
      "steps": 3})"));
  e.Step();
  this->ExpectPosition(e, 2, "2");
  this->ExpectVelocity(e, 2, "-25");
  e.Step();
  this->ExpectPosition(e, 2, "9");
  this->ExpectVelocity(e, 2, "53");
  e.Step();
  this->ExpectPosition(e, 2, "2");
}

// delta = (0, 2, 0): x-hat = x - delta, so agent 2 at x = 6 acts as 4.
// With f = 0, agent 1 (x-hat 0) sees 4 and 8: u = 4, x = 1/2 as above.
TYPED_TEST(EngineTest, FormationOffsetsUseRelativePositions) {
  TypeParam e(Parse(std::string("{") + kTriangle + R"(, "f": 0,
      "x0": [0, 6, 8], "v0": [0, 0, 0], "delta": [0, 2, 0], "steps": 1})"));
  e.Step();
  this->ExpectPosition(e, 0, "1/2");
  this->ExpectPosition(e, 1, "6");  // x-hat stays 4 (u = 0), x = 4 + 2
  TestFixture::Traits::ExpectValue(e.position_hat(1, 1), "4");
}

// The double engines only: what a double cannot hold.
template <DpMsrEngine E>
class DoubleEngineTest : public ::testing::Test {};

using DoubleEngines = ::testing::Types<FastEngine, NaiveEngine>;
TYPED_TEST_SUITE(DoubleEngineTest, DoubleEngines, EngineNames);

TYPED_TEST(DoubleEngineTest, RefusesValuesBeyondDouble) {
  try {
    TypeParam e(Parse(R"({"agents": 2, "edges": [[1,2]], "T": "1/4", "alpha": 5, "f": 0,
                          "x0": ["1e400", 0], "v0": [0, 0], "steps": 1})"));
    FAIL() << "accepted 1e400";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "x0[1]");
    EXPECT_NE(std::string(e.what()).find("--engine exact"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TypeParam(Parse(R"({"agents": 2, "edges": [[1,2]], "T": "1/4", "alpha": 5, "f": 1,
                                   "x0": [0, 0], "v0": [0, 0], "malicious": {"1": {"positions": ["-2e308"]}},
                                   "steps": 1})")),
               InputError);
}

// Two untrimmed malicious values of 1.5e308 overflow agent 3's sum: the step
// refuses, naming the agent and the time, instead of carrying inf or NaN.
TYPED_TEST(DoubleEngineTest, OverflowIsRefused) {
  TypeParam e(Parse(R"({"agents": 3, "edges": [[1,3],[2,3]], "T": "1/4", "alpha": 5, "f": 0,
                        "x0": ["1.5e308", "1.5e308", 0], "v0": [0, 0, 0],
                        "malicious": {"1": {"positions": ["1.5e308"]}, "2": {"positions": ["1.5e308"]}},
                        "steps": 1})"));
  try {
    e.Step();
    FAIL() << "no overflow reported";
  } catch (const std::overflow_error& err) {
    EXPECT_NE(std::string(err.what()).find("agent 3 at k = 1"), std::string::npos) << err.what();
  }
}

// The same scenario trimmed (f = 2): the huge values never enter a sum.
TYPED_TEST(DoubleEngineTest, NearMaxValuesAreFineWhenTrimmed) {
  TypeParam e(Parse(R"({"agents": 3, "edges": [[1,3],[2,3]], "T": "1/4", "alpha": 5, "f": 2,
                        "x0": ["1.5e308", "-1.5e308", 0], "v0": [0, 0, 0],
                        "malicious": {"1": {"positions": ["1.5e308"]}, "2": {"positions": ["-1.5e308"]}},
                        "steps": 3})"));
  for (int k = 0; k < 3; ++k) e.Step();
  EXPECT_EQ(e.position(2), 0.0);
  EXPECT_EQ(e.ignored(2), (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace dpmsr
