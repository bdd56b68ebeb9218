#include "verification/verify.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/measures.h"
#include "adversaries/necessity.h"
#include "model/input_error.h"
#include "reference/safety_interval.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

bool IsRobust(const Digraph& g, int r, int s) {
  RobustnessOptions options;
  options.algorithm = RobustnessAlgorithm::kBranchAndBound;
  return DecideRobustness(g, r, s, options).verdict == Verdict::kRobust;
}

std::string AgentsText(const std::vector<int>& agents) {
  std::string out;
  for (int a : agents) out += (out.empty() ? "" : ",") + std::to_string(a + 1);
  return "{" + out + "}";
}

// Every set of 1..f agents, in lexicographic order of ascending lists.
std::vector<std::vector<int>> MaliciousSets(int n, int f) {
  std::vector<std::vector<int>> out;
  std::vector<int> set;
  auto extend = [&](auto&& self, int from) -> void {
    if (!set.empty()) out.push_back(set);
    if (static_cast<int>(set.size()) == f) return;
    for (int a = from; a < n; ++a) {
      set.push_back(a);
      self(self, a + 1);
      set.pop_back();
    }
  };
  extend(extend, 0);
  return out;
}

// Runs the attack to agreement (or the cap); returns what failed, empty
// when every check holds.
std::string RunSufficiency(AttackRun& run, const Interval& safe, int64_t cap) {
  const Scenario& s = run.scenario();
  const Rational speed_factor = SpeedBoundFactor(s);
  const Rational c = std::max(speed_factor, Rational(1));
  ExtremesWindow extremes(2);
  extremes.Push(NormalPositions(run.engine()));
  extremes.Push(NormalPositions(run.engine()));
  Rational upper, lower, eps;
  while (run.engine().k() < cap) {
    run.Step();
    const ExactEngine& e = run.engine();
    for (int i = 0; i < s.num_agents(); ++i) {
      if (!s.IsMalicious(i) && !safe.Contains(e.position_hat(i, e.k()))) {
        return fmt::format("agent {} leaves the safety interval S at k = {}", i + 1, e.k());
      }
    }
    extremes.Push(NormalPositions(e));
    if (e.k() >= 2 && (extremes.upper() > upper || extremes.lower() < lower)) {
      return fmt::format("x-bar or x-under moves outward at k = {}", e.k());
    }
    upper = extremes.upper();
    lower = extremes.lower();
    if (MaxNormalSpeed(e) > speed_factor * extremes.V()) {
      return fmt::format("a speed exceeds the speed bound at k = {}", e.k());
    }
    if (e.k() == 1) eps = extremes.V() / 64;
    if (c * extremes.V() <= eps) return "";
  }
  return fmt::format("no agreement to V(1)/64 within {} steps", cap);
}

}  // namespace

std::string GraphClassName(GraphClass c, int f) {
  switch (c) {
    case GraphClass::kAsyncRobust:
      return fmt::format("{}-robust", 2 * f + 1);
    case GraphClass::kSyncRobustOnly:
      return fmt::format("({0},{0})-robust only", f + 1);
    case GraphClass::kNeither:
      return "neither";
  }
  return "";
}

GraphClass Classify(const Digraph& g, int f) {
  const int n = g.num_agents();
  if (f < 0 || f + 1 > n) {
    throw InputError("f", fmt::format("need 0 <= f and f + 1 <= n = {}, got {}", n, f));
  }
  if (!IsRobust(g, f + 1, f + 1)) return GraphClass::kNeither;
  if (2 * f + 1 <= n && IsRobust(g, 2 * f + 1, 1)) return GraphClass::kAsyncRobust;
  return GraphClass::kSyncRobustOnly;
}

std::vector<NamedAdversary> Adversaries() {
  using S = MaliciousAgent::Strategy;
  std::vector<NamedAdversary> out;
  auto add = [&](std::string name, S kind, auto&& set) {
    MaliciousAgent a;
    a.strategy = kind;
    set(a);
    out.push_back({std::move(name), std::move(a)});
  };
  add("constant 0", S::kConstant, [](MaliciousAgent& a) { a.value = Rational(0); });
  add("constant 10", S::kConstant, [](MaliciousAgent& a) { a.value = Rational(10); });
  add("random [0, 10]", S::kRandom, [](MaliciousAgent& a) {
    a.lo = 0;
    a.hi = 10;
    a.seed = 1;
  });
  add("inside-trim up", S::kInsideTrim, [](MaliciousAgent& a) { a.side = 1; });
  add("inside-trim down", S::kInsideTrim, [](MaliciousAgent& a) { a.side = -1; });
  add("two-faced", S::kTwoFaced, [](MaliciousAgent&) {});
  add("worst-case spread", S::kWorstCase, [](MaliciousAgent& a) {
    a.objective = AttackObjective::kSpread;
    a.horizon = 1;
  });
  return out;
}

GraphVerdict VerifySynchronous(const Digraph& g, const VerifyOptions& o) {
  GraphVerdict verdict;
  verdict.graph_class = Classify(g, o.f);
  if (verdict.graph_class == GraphClass::kNeither) {
    NecessityAttack attack =
        BuildNecessityAttack(g, o.f, Rational(3, 10), Rational(367, 100), o.max_steps);
    AttackRun run(attack.scenario);
    verdict.checks = 1;
    const RobustnessPair& c = attack.certificate;
    // The first normal agent of S1 (S2) not at a (b), or -1.
    auto moved = [&] {
      for (const auto& [set, value] : {std::pair{&c.s1, &attack.a}, std::pair{&c.s2, &attack.b}}) {
        for (int i : *set) {
          if (!run.scenario().IsMalicious(i) && run.engine().position(i) != *value) return i;
        }
      }
      return -1;
    };
    while (run.engine().k() < o.max_steps) {
      run.Step();
      const int i = moved();
      if (i >= 0) {
        verdict.holds = false;
        verdict.violation =
            fmt::format("necessity attack (S1 = {}, S2 = {}): agent {} moves at k = {}",
                        AgentsText(c.s1), AgentsText(c.s2), i + 1, run.engine().k());
        verdict.counterexample = run.Frozen();
        break;
      }
    }
    return verdict;
  }
  const Scenario base = AttackScenario(g, o.f, MaliciousModel::kFTotal, o.max_steps, 1);
  for (const std::vector<int>& set : MaliciousSets(g.num_agents(), o.f)) {
    for (const NamedAdversary& adversary : Adversaries()) {
      Scenario s = base;
      SetMalicious(s, set, adversary.strategy);
      // S of the normal agents of this run (eqn: SafetyInterval).
      const Interval safe = SafetyInterval(s);
      AttackRun run(s);
      ++verdict.checks;
      const std::string failure = RunSufficiency(run, safe, o.max_steps);
      if (!failure.empty()) {
        verdict.holds = false;
        verdict.violation =
            fmt::format("{}, malicious {}: {}", adversary.name, AgentsText(set), failure);
        verdict.counterexample = run.Frozen();
        return verdict;
      }
    }
  }
  return verdict;
}

}  // namespace dpmsr
