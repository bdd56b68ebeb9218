// Each adversary does what it claims, on scenarios small enough to follow
// by hand: the frozen attack replays exactly, the inside-the-trim attacker
// is never trimmed by its targets, the two-faced attacker shows different
// positions to agents that sample it at different times, the worst-case
// search does at least as much damage as the constant attacker, and the
// necessity construction freezes its groups exactly.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/gap_attack.h"
#include "adversaries/kept_range.h"
#include "adversaries/measures.h"
#include "adversaries/necessity.h"
#include "adversaries/proposition_attack.h"
#include "adversaries/sampling.h"
#include "adversaries/timing.h"
#include "model/input_error.h"
#include "model/scenario_json.h"
#include "optimized/naive_engine.h"
#include "reference/exact_engine.h"
#include "robustness/constructions.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

using S = MaliciousAgent::Strategy;

Digraph Complete(int n) {
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j) edges.push_back({j, i});
    }
  }
  return Digraph(n, edges);
}

// The scenario of `dpmsr attack` on g with `agents` malicious.
Scenario Attack(const Digraph& g, int f, const std::vector<int>& agents, MaliciousAgent strategy,
                int64_t steps) {
  Scenario s = AttackScenario(g, f, MaliciousModel::kFTotal, steps, 1);
  SetMalicious(s, agents, strategy);
  return s;
}

MaliciousAgent Strategy(S kind, int agent = 0) {
  MaliciousAgent a;
  a.agent = agent;
  a.strategy = kind;
  return a;
}

// V at the end of the run (eqn: SecondOrderVariables).
Rational FinalV(AttackRun& run) {
  ExtremesWindow window(2);
  window.Push(NormalPositions(run.engine()));
  while (run.engine().k() < run.scenario().steps) {
    run.Step();
    window.Push(NormalPositions(run.engine()));
  }
  return window.V();
}

TEST(AttackRunTest, FrozenAttackReplaysExactlyOnTheEngine) {
  for (S kind : {S::kConstant, S::kRandom, S::kInsideTrim, S::kTwoFaced, S::kWorstCase}) {
    MaliciousAgent strategy = Strategy(kind);
    strategy.lo = -5;
    strategy.hi = 15;
    AttackRun run(Attack(Complete(6), 2, {1, 4}, strategy, 12));
    run.Run();
    const Scenario frozen = run.Frozen();
    ASSERT_TRUE(frozen.IsScripted());
    // Through the file format, as a user reruns it.
    ExactEngine replay(ParseScenario(ToJson(frozen), "frozen"));
    ExactEngine original(frozen);
    for (int64_t k = 0; k < 12; ++k) replay.Step();
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(replay.position(i), run.engine().position(i)) << StrategyName(kind) << " " << i;
      EXPECT_EQ(replay.velocity(i), run.engine().velocity(i)) << StrategyName(kind) << " " << i;
    }
  }
}

TEST(AttackRunTest, ScriptedPositionsThroughTheRunnerMatchTheEngine) {
  Scenario s = test::LoadExample("paper-sync-dpmsr");
  s.steps = 30;
  AttackRun run(s);
  ExactEngine engine(s);
  for (int k = 0; k < 30; ++k) {
    run.Step();
    engine.Step();
  }
  for (int i = 0; i < s.num_agents(); ++i) EXPECT_EQ(run.engine().position(i), engine.position(i));
}

TEST(AttackRunTest, EnginesRefuseAnAdaptiveStrategy) {
  const Scenario s = Attack(Complete(4), 1, {0}, Strategy(S::kInsideTrim), 3);
  try {
    ExactEngine engine(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "malicious.1.strategy");
  }
}

TEST(RandomAdversaryTest, StaysOnTheDyadicGridOfItsRangeAndRepeatsWithItsSeed) {
  MaliciousAgent strategy = Strategy(S::kRandom);
  strategy.lo = -2;
  strategy.hi = 6;
  strategy.seed = 7;
  AttackRun a(Attack(Complete(4), 1, {2}, strategy, 40));
  AttackRun b(Attack(Complete(4), 1, {2}, strategy, 40));
  a.Run();
  b.Run();
  EXPECT_EQ(a.trajectory(0), b.trajectory(0));
  std::set<Rational> distinct;
  for (const Rational& x : a.trajectory(0)) {
    EXPECT_GE(x, -2);
    EXPECT_LE(x, 6);
    const Rational grid = (x + 2) * (1 << 20) / 8;  // an integer on the grid
    EXPECT_EQ(denominator(grid), 1) << FormatExact(x);
    distinct.insert(x);
  }
  EXPECT_GT(distinct.size(), 30u);
}

// The kept range counts the colluders at the agent's value, in their places
// of the tie order. The target at 0 receives agent 2 at 1; colluder 1 and
// agent 4 stand together; one value per side is trimmed. At 1 the tie order
// 1, 2, 4 drops the colluder, so the stack is kept only strictly below 1
// (1/1024 of the gap inside); alone, agent 4 at 1 is kept (agent 2 goes
// first), the control.
TEST(KeptRangeTest, ColludersStandWithTheAgentInTheTieOrder) {
  SampleEvent event;
  event.own = 0;
  event.other_agents = {1};
  event.others = {Rational(1)};
  event.colluders = {0};
  event.trim = 1;
  EXPECT_FALSE(Kept(event, 3, Rational(1)));
  EXPECT_TRUE(Kept(event, 3, Rational(1023, 1024)));
  EXPECT_EQ(KeptEnd(event, 3, 1), Rational(1023, 1024));
  SampleEvent alone = event;
  alone.colluders.clear();
  EXPECT_TRUE(Kept(alone, 3, Rational(1)));
  EXPECT_EQ(KeptEnd(alone, 3, 1), Rational(1));
}

// The double form of the kept range is the same code: on values that
// doubles hold exactly, the hand values of the test above.
TEST(KeptRangeTest, TheDoubleFormKeepsWhatTheExactOneKeeps) {
  SampleEventOf<double> event;
  event.own = 0;
  event.other_agents = {1};
  event.others = {1.0};
  event.colluders = {0};
  event.trim = 1;
  EXPECT_FALSE(Kept(event, 3, 1.0));
  EXPECT_TRUE(Kept(event, 3, 1023.0 / 1024));
  EXPECT_EQ(KeptEnd(event, 3, 1), 1023.0 / 1024);
  SampleEventOf<double> alone = event;
  alone.colluders.clear();
  EXPECT_TRUE(Kept(alone, 3, 1.0));
  EXPECT_EQ(KeptEnd(alone, 3, 1), 1.0);
}

// The adaptive adversaries choose in doubles (ChooseInDoubles on the naive
// engine) the moves they choose exactly: along each exact attack, a naive
// engine stepped with the exact moves (as doubles) gives every move of the
// exact run to within rounding (1e-9 relative), on Fig. 1 with agent 1
// malicious (f = 1) and on the complete graph of 6 agents with agents 2
// and 5 (f = 2), 40 steps.
TEST(AdaptiveAdversaryTest, ChoosesInDoublesTheMovesItChoosesExactly) {
  const Scenario fig1 = test::LoadExample("paper-sync-dpmsr");
  for (S kind : {S::kInsideTrim, S::kTwoFaced, S::kWorstCase}) {
    for (bool complete : {false, true}) {
      Scenario s = complete ? Attack(Complete(6), 2, {1, 4}, Strategy(kind), 40) : fig1;
      if (!complete) {
        s.steps = 40;
        s.malicious[0] = Strategy(kind, 0);
        s.malicious[0].side = -1;
      }
      const std::string name =
          fmt::format("{} on {}", StrategyName(kind), complete ? "K6" : "Fig. 1");
      AttackRun run(s);
      NaiveEngine twin(Scripted(s));
      std::vector<std::unique_ptr<Adversary>> in_doubles = MakeAdversaries(s);
      for (int64_t k = 0; k < s.steps; ++k) {
        std::vector<double> next;
        for (const MaliciousAgent& m : s.malicious) next.push_back(twin.position(m.agent));
        for (const auto& adversary : in_doubles) {
          ASSERT_TRUE(adversary->ChooseInDoubles(twin, next)) << name;
        }
        run.Step();
        std::vector<double> exact;
        for (size_t m = 0; m < s.malicious.size(); ++m) {
          exact.push_back(ToDouble(run.trajectory(static_cast<int>(m)).back()));
          EXPECT_NEAR(next[m], exact[m], 1e-9 * (1 + std::fabs(exact[m])))
              << name << ", malicious index " << m << " at k = " << k;
        }
        twin.Step(exact);
      }
    }
  }
}

// On the complete graph of 7 agents with f = 2 every normal agent receives
// four normal values and the two attackers: a value between the second
// smallest and the second largest of the others is always kept.
TEST(InsideTrimAdversaryTest, IsNeverTrimmedByItsTargets) {
  for (int side : {1, -1}) {
    MaliciousAgent strategy = Strategy(S::kInsideTrim);
    strategy.side = side;
    AttackRun run(Attack(Complete(7), 2, {0, 3}, strategy, 40));
    int updates = 0;
    while (run.engine().k() < 40) {
      run.Step();
      for (int i = 0; i < 7; ++i) {
        if (run.scenario().IsMalicious(i) || !run.engine().updated_last_step(i)) continue;
        if (run.engine().k() == 1) continue;  // k = 0: x_m[0] is x0, chosen by nobody
        ++updates;
        const std::vector<int>& ignored = run.engine().ignored(i);
        EXPECT_EQ(std::count(ignored.begin(), ignored.end(), 0), 0) << "k " << run.engine().k();
        EXPECT_EQ(std::count(ignored.begin(), ignored.end(), 3), 0) << "k " << run.engine().k();
      }
    }
    EXPECT_EQ(updates, 39 * 5);
  }
}

// The control: a constant attacker far above everyone is trimmed at every
// update, so the check above can fail.
TEST(InsideTrimAdversaryTest, AConstantAttackerOutsideTheRangeIsTrimmed) {
  MaliciousAgent strategy = Strategy(S::kConstant);
  strategy.value = Rational(100);
  AttackRun run(Attack(Complete(7), 2, {0, 3}, strategy, 5));
  run.Step();
  run.Step();
  const std::vector<int>& ignored = run.engine().ignored(1);
  EXPECT_EQ(std::count(ignored.begin(), ignored.end(), 0), 1);
}

// The inside-the-trim value pulls: attacking up leaves the normal agents
// higher than attacking down.
TEST(InsideTrimAdversaryTest, PullsTowardItsSide) {
  Rational mean[2];
  for (int q = 0; q < 2; ++q) {
    MaliciousAgent strategy = Strategy(S::kInsideTrim);
    strategy.side = q == 0 ? 1 : -1;
    AttackRun run(Attack(Complete(7), 2, {0, 3}, strategy, 30));
    run.Run();
    for (const Rational& x : NormalPositions(run.engine())) mean[q] += x;
  }
  EXPECT_GT(mean[0], mean[1]);
}

// The asynchronous example of Section `sect: simulations`: agent 4 is
// sampled by agents 1, 2, 3, 5 at their own update times (period 12,
// offsets 6, 9, 11, 4). Two-faced with agents 2, 3 up and 1, 5 down, agent
// 2 and 3 must see it higher than agents 1 and 5 do.
TEST(TwoFacedAdversaryTest, ShowsDifferentFacesToAgentsSamplingAtDifferentTimes) {
  Scenario s = test::LoadExample("paper-async-dpmsr");
  s.steps = 120;
  s.malicious[0] = Strategy(S::kTwoFaced, 3);
  s.malicious[0].up_targets = {1, 2};
  s.malicious[0].down_targets = {0, 4};
  AttackRun run(s);
  std::vector<Rational> seen_up, seen_down;
  while (run.engine().k() < s.steps) {
    run.Step();
    for (int i : {0, 1, 2, 4}) {
      if (!run.engine().updated_last_step(i) || run.engine().k() == 1) continue;
      for (const HeldSample& h : run.engine().used(i)) {
        if (h.neighbour != 3) continue;
        const Rational x = run.trajectory(0)[h.time - 1];
        (i == 1 || i == 2 ? seen_up : seen_down).push_back(x);
      }
    }
  }
  ASSERT_FALSE(seen_up.empty());
  ASSERT_FALSE(seen_down.empty());
  EXPECT_GT(*std::min_element(seen_up.begin(), seen_up.end()),
            *std::max_element(seen_down.begin(), seen_down.end()));
}

TEST(TwoFacedAdversaryTest, DefaultSidesSplitTheTargetsAtTheMedian) {
  Scenario s = test::LoadExample("paper-async-dpmsr");
  const MaliciousAgent agent = Strategy(S::kTwoFaced, 3);
  s.malicious[0] = agent;
  // Normal x0: 4, 10, 8, 1 (agents 1, 2, 3, 5); median 6: 2 and 3 up.
  const std::map<int, int> sides = KeptRangeAdversary::TwoFacedSides(s, agent);
  EXPECT_EQ(sides, (std::map<int, int>{{0, -1}, {1, 1}, {2, 1}, {4, -1}}));
}

// The synchronous example with agent 1 malicious: the search of look-ahead
// 2 leaves a larger V after 30 steps than the paper's constant attacker at 10.
TEST(WorstCaseAdversaryTest, DoesAtLeastTheDamageOfTheConstantAttacker) {
  Scenario s = test::LoadExample("paper-sync-dpmsr");
  s.steps = 30;
  AttackRun constant(s);
  const Rational constant_v = FinalV(constant);
  s.malicious[0] = Strategy(S::kWorstCase, 0);
  s.malicious[0].horizon = 2;
  AttackRun worst(s);
  const Rational worst_v = FinalV(worst);
  EXPECT_GE(worst_v, constant_v);
  EXPECT_GT(worst_v, 0);
}

TEST(WorstCaseAdversaryTest, CollidingAgentsNeedOneObjective) {
  Scenario s = Attack(Complete(5), 2, {0, 1}, Strategy(S::kWorstCase), 3);
  s.malicious[1].objective = AttackObjective::kBias;
  try {
    AttackRun run(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "malicious.2");
  }
}

// Each timing rule against the samples computed here from the engine's
// window: high / low take, per edge, the smallest delay of the highest /
// lowest x-hat_j[k - d] over d in [0, tau]; split does high above the lower
// median of the normal positions and low at or below it; hold keeps every
// agent that may. Every rule's timing is accepted by the engine.
TEST(TimingTest, RulesPickTheExtremeSamplesWithinTau) {
  MaliciousAgent at_seven = Strategy(S::kPositions);
  at_seven.positions = {Rational(7)};
  Scenario s = Attack(Complete(5), 1, {0}, at_seven, 6);
  s.tau = 2;
  s.v0 = {Rational(0), Rational(3), Rational(-2), Rational(1), Rational(-4)};
  ExactEngine engine(s);
  for (int k = 0; k < 4; ++k) {
    if (k >= 1) {
      std::vector<Rational> normal = NormalPositions(engine);
      std::sort(normal.begin(), normal.end());
      const Rational median = normal[(normal.size() - 1) / 2];
      for (TimingRule rule : kTimingRules) {
        const StepTiming timing = MakeTiming(engine, rule);
        for (int i = 1; i < 5; ++i) {
          if (rule == TimingRule::kHold) {
            EXPECT_EQ(timing.update[i], k - engine.oldest_sample(i) > s.tau) << i;
            continue;
          }
          EXPECT_TRUE(timing.update[i]);
          const bool up = rule == TimingRule::kHigh ||
                          (rule == TimingRule::kSplit && engine.position_hat(i, k) > median);
          for (int j : s.graph.in_neighbours(i)) {
            const int64_t d = timing.delay[s.graph.EdgeIndex(j, i)];
            if (rule == TimingRule::kFresh) {
              EXPECT_EQ(d, 0);
              continue;
            }
            for (int64_t other = 0; other <= s.tau; ++other) {
              const Rational here = engine.position_hat(j, k - d);
              const Rational there = engine.position_hat(j, k - other);
              EXPECT_TRUE(up ? here > there || (here == there && d <= other)
                             : here < there || (here == there && d <= other))
                  << TimingRuleName(rule) << " edge " << j + 1 << " -> " << i + 1;
            }
          }
        }
        ExactEngine copy = engine;
        EXPECT_NO_THROW(copy.Step({Rational(7)}, timing)) << TimingRuleName(rule);
      }
    }
    engine.Step({Rational(7)}, MakeTiming(engine, k % 2 ? TimingRule::kSplit : TimingRule::kHigh));
  }
}

// With adversarial timing the search chooses update times and delays; the
// frozen scenario lists them (times per agent, a delay per step) and
// replays the run exactly through the file format.
TEST(WorstCaseAdversaryTest, AdversarialTimingFreezesIntoTimesAndDelaysThatReplayExactly) {
  MaliciousAgent strategy = Strategy(S::kWorstCase);
  strategy.adversarial_timing = true;
  Scenario s = Attack(Complete(5), 1, {0}, strategy, 15);
  s.tau = 2;
  AttackRun run(s);
  run.Run();
  const Scenario frozen = run.Frozen();
  ASSERT_TRUE(frozen.IsScripted());
  EXPECT_FALSE(frozen.delays.empty());
  for (int i = 1; i < 5; ++i) EXPECT_EQ(frozen.updates[i].kind, UpdateSchedule::Kind::kTimes);
  ExactEngine replay(ParseScenario(ToJson(frozen), "frozen"));
  for (int64_t k = 0; k < 15; ++k) replay.Step();
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(replay.position(i), run.engine().position(i)) << i;
    EXPECT_EQ(replay.velocity(i), run.engine().velocity(i)) << i;
  }
}

TEST(WorstCaseAdversaryTest, AdversarialTimingNeedsTauAndNoScheduleOfItsOwn) {
  MaliciousAgent strategy = Strategy(S::kWorstCase);
  strategy.adversarial_timing = true;
  const Scenario base = Attack(Complete(5), 1, {0}, strategy, 3);
  Scenario no_tau = base;
  Scenario with_delays = base;
  with_delays.tau = 1;
  with_delays.delays.push_back({Edge{1, 2}, {1}});
  Scenario with_schedule = base;
  StaggerUpdates(with_schedule, 1);
  for (const Scenario& s : {no_tau, with_delays, with_schedule}) {
    try {
      AttackRun run(s);
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "malicious.1.timing");
    }
  }
}

// Fig. 1 without edge (2,5) (Section `sect: simulations`) is not
// (2,2)-robust; the proof's scenario keeps S1 at a and S2 at b exactly.
TEST(NecessityAttackTest, FreezesTheGroupsOfTheCertificateExactly) {
  const Digraph g = test::LoadExample("paper-sync-not-robust").graph;
  const NecessityAttack attack =
      BuildNecessityAttack(g, 1, Rational(3, 10), Rational(367, 100), 60);
  const RobustnessPair& c = attack.certificate;
  EXPECT_EQ(CheckCertificate(g, 2, 2, c), "");
  EXPECT_LE(c.cost(), 1);
  AttackRun run(attack.scenario);
  while (run.engine().k() < 60) {
    run.Step();
    for (int i : c.s1) {
      if (!run.scenario().IsMalicious(i)) {
        EXPECT_EQ(run.engine().position(i), attack.a);
      }
    }
    for (int i : c.s2) {
      if (!run.scenario().IsMalicious(i)) {
        EXPECT_EQ(run.engine().position(i), attack.b);
      }
    }
  }
}

TEST(NecessityAttackTest, DoesNotExistOnARobustGraph) {
  const Digraph g = test::LoadExample("paper-sync-dpmsr").graph;  // (2,2)-robust
  try {
    BuildNecessityAttack(g, 1, Rational(3, 10), Rational(367, 100), 10);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "graph");
  }
}

// Whether the normal agents of S1 stay exactly at a and those of S2 at b for
// `steps` steps of the exact engine.
bool GroupsStay(const GapAttack& attack, int64_t steps) {
  AttackRun run(attack.scenario);
  while (run.engine().k() < steps) {
    run.Step();
    for (int i : attack.certificate.s1) {
      if (run.engine().position(i) != attack.a) return false;
    }
    for (int i : attack.certificate.s2) {
      if (run.engine().position(i) != attack.b) return false;
    }
  }
  return true;
}

// Fig. 1 (Section `sect: simulations`, (2,2)-robust): in-neighbours
// N2 = {1, 4}, N3 = {2, 4, 5}, N4 = {1, 2}, N5 = {1, 2, 4}. Without agent 1,
// S1 = {3, 4, 5} and S2 = {2} each have at most one in-neighbour outside
// (agent 2 for 3, 4, 5; agent 4 for 2), so G - {1} is not 2-robust: by
// hand, the first F of the search. Two-faced through the delays, agent 1
// holds them at 0 and 10 exactly.
TEST(GapAttackTest, SplitsFig1WithTheGroupsFoundByHand) {
  const Digraph g = test::LoadExample("paper-sync-dpmsr").graph;
  const std::optional<GapAttack> attack =
      BuildGapAttack(g, 1, Rational(3, 10), Rational(367, 100), 200);
  ASSERT_TRUE(attack);
  EXPECT_EQ(attack->malicious, std::vector<int>{0});
  EXPECT_EQ(attack->certificate.s1, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(attack->certificate.s2, std::vector<int>{1});
  EXPECT_EQ(attack->scenario.tau, 1);
  EXPECT_TRUE(GroupsStay(*attack, 200));
}

// With agent 4 removed instead (the paper's malicious agent), N1 = {2},
// N2 = {1}, N3 = {2, 5}, N5 = {1, 2}: {1, 5} and {2, 3} each have one
// in-neighbour outside, the two groups of Fig. `fig:asyncposnotrobust`
// (agents 2, 3 near 9, agents 1, 5 near 3.7). The robustness library's
// checker confirms the pair on G - {4} (agents 1, 2, 3, 5 renumbered 0..3).
TEST(GapAttackTest, WithoutAgentFourFig1SplitsIntoThePapersGroups) {
  const Digraph g = test::LoadExample("paper-sync-dpmsr").graph;
  const std::vector<int> renumber = {0, 1, 2, -1, 3};
  std::vector<Edge> edges;
  for (const Edge& e : g.edges()) {
    if (renumber[e.from] >= 0 && renumber[e.to] >= 0) {
      edges.push_back({renumber[e.from], renumber[e.to]});
    }
  }
  const Digraph without4(4, edges);
  RobustnessPair pair;
  pair.r = 2;
  pair.s1 = {0, 3};
  pair.s2 = {1, 2};
  EXPECT_EQ(CheckCertificate(without4, 2, 1, pair), "");
}

// An agent i with at most 2f in-neighbours is enough: F = f of them,
// S1 = {i}, S2 = the rest (each of whose agents has only i outside S2 and
// F). Checked on K6 with the edges into agent 1 cut to 2 (f = 1) and to 4
// (f = 2).
TEST(GapAttackTest, AnAgentWithAtMostTwoFInNeighboursIsEnough) {
  for (int f = 1; f <= 2; ++f) {
    const Digraph complete = Complete(6);
    std::vector<Edge> edges;
    for (const Edge& e : complete.edges()) {
      if (e.to != 0 || e.from <= 2 * f) edges.push_back(e);
    }
    const Digraph g(6, edges);
    ASSERT_EQ(g.in_degree(0), 2 * f);
    const std::optional<GapAttack> attack =
        BuildGapAttack(g, f, Rational(3, 10), Rational(367, 100), 40);
    ASSERT_TRUE(attack) << "f = " << f;
    EXPECT_TRUE(GroupsStay(*attack, 40)) << "f = " << f;
  }
}

// The control: with the delays of S1 and S2 exchanged, agent 1 shows b to
// S1 and a to S2, and the groups move (the check above can fail).
TEST(GapAttackTest, ExchangedDelaysLetTheGroupsMove) {
  const Digraph g = test::LoadExample("paper-sync-dpmsr").graph;
  std::optional<GapAttack> attack = BuildGapAttack(g, 1, Rational(3, 10), Rational(367, 100), 20);
  ASSERT_TRUE(attack);
  for (EdgeDelay& d : attack->scenario.delays) std::swap(d.delays[0], d.delays[1]);
  EXPECT_FALSE(GroupsStay(*attack, 20));
}

// Removing f agents from a (2f+1)-robust graph leaves it (f+1)-robust, so
// the attack does not exist on K5 (3-robust); and the graph of Proposition
// `Prop: Asynch2frobust`, which the proposition says fails under
// asynchrony, is split for f = 1, 2.
TEST(GapAttackTest, AbsentOnA3RobustGraphPresentOnThePropositionGraphs) {
  EXPECT_FALSE(BuildGapAttack(Complete(5), 1, Rational(3, 10), Rational(367, 100), 10));
  for (int f = 1; f <= 2; ++f) {
    const Digraph g = PropositionGraph(f, LiteralPropositionWiring(f));
    const std::optional<GapAttack> attack =
        BuildGapAttack(g, f, Rational(3, 10), Rational(367, 100), 60);
    ASSERT_TRUE(attack) << "f = " << f;
    EXPECT_LE(static_cast<int>(attack->malicious.size()), f);
    EXPECT_TRUE(GroupsStay(*attack, 60)) << "f = " << f;
  }
  EXPECT_THROW(BuildGapAttack(Complete(3), 3, Rational(3, 10), Rational(367, 100), 10), InputError);
}

// Proposition `Prop: Asynch2frobust`, the attack of its proof for f = 1, 2,
// 3. What the proof claims: G3 sees the malicious G2 always at a, G4 always
// at b, and "x-hat_i[k] = a and x-hat_j[k] = b for all i in V3 and j in V4".
// What the exact engine shows: G3 and G1 never move (a and c), so there is
// no agreement, but G4 does not stay at b: it receives all 4f agents of G1
// at c and trims only f of them (docs/reproduction.md, finding 7).
TEST(PropositionAttackTest, NoAgreementButG4LeavesB) {
  for (int f = 1; f <= 3; ++f) {
    const Scenario s = PropositionAttackScenario(f, 30);
    AttackRun run(s);
    const int g2 = 4 * f, g3 = 5 * f, g4 = 6 * f, n = 7 * f;
    while (run.engine().k() < 30) {
      run.Step();
      const ExactEngine& e = run.engine();
      for (int i = 0; i < g2; ++i) EXPECT_EQ(e.position(i), 5) << "G1, f " << f;
      for (int i = g3; i < g4; ++i) EXPECT_EQ(e.position(i), 0) << "G3, f " << f;
      // The faces: every sample of G2 held by G3 is a, by G4 is b.
      for (int i = g3; i < n; ++i) {
        for (const HeldSample& h : e.used(i)) {
          if (h.neighbour < g2 || h.neighbour >= g3) continue;
          const Rational seen = h.time % 2 == 0 ? Rational(0) : Rational(10);
          EXPECT_EQ(seen, i < g4 ? 0 : 10) << "agent " << i + 1 << " sampled time " << h.time;
        }
      }
    }
    for (int i = g4; i < n; ++i) {
      EXPECT_LT(run.engine().position(i), 10) << "G4 leaves b, f " << f;
      EXPECT_GT(run.engine().position(i), 5) << "G4 stays above c, f " << f;
    }
  }
}

// Corollary `cor:Synch` as printed, V(k n_N) <= (1 - beta^{n_N} eta)^k V(0),
// on docs/evidence/cor-synch-initial-velocities.json: the normal agents
// start together (V(0) = 0) with nonzero velocities, so V(n_N) > 0 refutes
// it for every beta and eta (docs/reproduction.md, finding 4). From time 1,
// where the quantities of `eqn: SecondOrderVariables` are monotone, the
// contraction holds with the lower bound of beta.
TEST(CorollarySynchTest, AsPrintedFailsWithInitialVelocitiesAndHoldsFromTimeOne) {
  Scenario s =
      LoadScenarioFile(DPMSR_SOURCE_DIR "/docs/evidence/cor-synch-initial-velocities.json");
  const int n_normal = 3;
  s.steps = 1 + 2 * n_normal;
  AttackRun run(s);
  ExtremesWindow window(2);
  window.Push(NormalPositions(run.engine()));
  window.Push(NormalPositions(run.engine()));
  std::vector<Rational> v = {window.V()};
  while (run.engine().k() < s.steps) {
    run.Step();
    window.Push(NormalPositions(run.engine()));
    v.push_back(window.V());
  }
  EXPECT_EQ(v[0], 0);
  EXPECT_GT(v[n_normal], 0);  // the printed bound says <= 0
  const Rational beta = BetaLowerBound(s);
  EXPECT_GT(beta, 0);
  Rational beta_power = 1;
  for (int q = 0; q < n_normal; ++q) beta_power *= beta;
  const Rational step = 1 - beta_power / 2;  // eta = 1/2
  Rational c = 1;
  for (int j = 1; 1 + j * n_normal <= s.steps; ++j) {
    c *= step;
    EXPECT_LE(v[1 + j * n_normal], c * v[1]) << "j " << j;
  }
}

// beta for the gains of Section `sect: simulations` on the complete graph
// of 4 agents, by hand: T^2/2 = 0.045, alpha T = 1.101. Off-diagonal
// 0.045/(1 + w), smallest 0.045/4 = 0.01125 (w = 3); diagonal of Phi_1:
// 2 - 1.101 - 0.045 q/(w+1) >= 0.899 - 0.045 * 3/4; diagonal of Phi_2:
// 1.101 - 1 - 0.045 q/(w+1), smallest 0.101 - 0.03375 = 0.06725. So
// beta >= 0.01125.
TEST(CorollarySynchTest, BetaLowerBoundByHand) {
  Scenario s =
      LoadScenarioFile(DPMSR_SOURCE_DIR "/docs/evidence/cor-synch-initial-velocities.json");
  EXPECT_EQ(BetaLowerBound(s), Rational(45, 4000));
}

// The speed bound factor (2 |1 - alpha T| + T^2) / (T (2 - alpha T)) by
// hand: the paper's gains T = 0.3, alpha = 3.67 give (0.202 + 0.09) /
// (0.3 * 0.899) = 2920/2697; T = 1, alpha = 3/2 give (1 + 1) / (1/2) = 4.
// And the bound itself on one step written out: two agents, no trimming
// (f = 0), x-hat = (0, 1), v = (1, 0), T = 1, alpha = 3/2, kept weights
// 1/2: u_1 = (1 - 0)/2 - 3/2 = -1, v_1[1] = 0, x_1[1] = 1 + 1/2 (-1) = 1/2;
// u_2 = (0 - 1)/2 = -1/2, v_2[1] = -1/2, x_2[1] = 1 - 1/4 = 3/4. V(1) over
// times 0 and 1 is 1 - 0 = 1 and max |v[1]| = 1/2 <= 4 V(1).
TEST(SpeedBoundTest, FactorByHandAndOneStep) {
  Scenario s =
      LoadScenarioFile(DPMSR_SOURCE_DIR "/docs/evidence/cor-synch-initial-velocities.json");
  EXPECT_EQ(SpeedBoundFactor(s), Rational(2920, 2697));
  s = Attack(Complete(2), 0, {}, Strategy(S::kConstant), 1);
  s.T = 1;
  s.alpha = Rational(3, 2);
  s.x0 = {Rational(0), Rational(1)};
  s.v0 = {Rational(1), Rational(0)};
  EXPECT_EQ(SpeedBoundFactor(s), Rational(4));
  ExactEngine engine(s);
  engine.Step();
  EXPECT_EQ(engine.position(0), Rational(1, 2));
  EXPECT_EQ(engine.position(1), Rational(3, 4));
  EXPECT_EQ(engine.velocity(0), Rational(0));
  EXPECT_EQ(engine.velocity(1), Rational(-1, 2));
  s.alpha = 2;
  EXPECT_THROW(SpeedBoundFactor(s), std::invalid_argument);
}

TEST(StrategyFormatTest, EveryStrategyRoundTripsThroughTheScenarioFormat) {
  Scenario s = Attack(Complete(6), 2, {0, 1, 2, 3, 4}, Strategy(S::kConstant), 4);
  s.malicious[0] = Strategy(S::kConstant, 0);
  s.malicious[0].value = Rational(1, 3);
  s.malicious[1] = Strategy(S::kRandom, 1);
  s.malicious[1].lo = -1;
  s.malicious[1].hi = 2;
  s.malicious[1].seed = 9;
  s.malicious[2] = Strategy(S::kInsideTrim, 2);
  s.malicious[2].side = -1;
  s.malicious[2].targets = {5};
  s.malicious[3] = Strategy(S::kTwoFaced, 3);
  s.malicious[3].up_targets = {5};
  s.malicious[4] = Strategy(S::kWorstCase, 4);
  s.malicious[4].objective = AttackObjective::kRate;
  s.malicious[4].horizon = 3;
  s.malicious[4].adversarial_timing = true;
  s.malicious[4].omit_times = {2};
  const std::string text = ToJson(s);
  const Scenario back = ParseScenario(text, "round trip");
  EXPECT_EQ(ToJson(back), text);
  EXPECT_EQ(back.malicious[0].value, Rational(1, 3));
  EXPECT_EQ(back.malicious[1].seed, 9u);
  EXPECT_EQ(back.malicious[2].side, -1);
  EXPECT_EQ(back.malicious[2].targets, std::vector<int>{5});
  EXPECT_EQ(back.malicious[3].up_targets, std::vector<int>{5});
  EXPECT_EQ(back.malicious[4].objective, AttackObjective::kRate);
  EXPECT_EQ(back.malicious[4].horizon, 3);
  EXPECT_TRUE(back.malicious[4].adversarial_timing);
  EXPECT_EQ(back.malicious[4].omit_times, std::vector<int64_t>{2});
}

}  // namespace
}  // namespace dpmsr
