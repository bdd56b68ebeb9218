#include "verification/verify.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/gap_attack.h"
#include "adversaries/measures.h"
#include "adversaries/necessity.h"
#include "model/input_error.h"
#include "model/random.h"
#include "reference/safety_interval.h"
#include "robustness/robustness.h"
#include "verification/certified.h"

namespace dpmsr {
namespace {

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

// Runs the attack to agreement (or the cap) under ConsensusWatch with the
// safety interval and window of the scenario's tau (S and 2, or S_tau and
// tau + 2); returns what failed, empty when every check holds.
// `unagreed` (when given) receives the failure to agree instead of the
// return value, for the runs where the theorem does not promise agreement.
std::string RunSufficiency(AttackRun& run, int64_t cap, bool* unagreed = nullptr) {
  const Scenario& s = run.scenario();
  const bool delayed = s.tau > 0;
  ConsensusWatch watch(run.engine(), delayed ? DelaySafetyInterval(s) : SafetyInterval(s),
                       static_cast<int>(s.tau) + 2);
  while (run.engine().k() < cap) {
    run.Step();
    std::string failure = watch.Observe(run.engine());
    if (!failure.empty()) return failure;
    if (watch.agreed()) return "";
  }
  if (unagreed != nullptr) {
    *unagreed = true;
    return "";
  }
  return fmt::format("no agreement to V(1)/64 within {} steps", cap);
}

// Runs a frozen-groups attack for `steps` steps; returns empty when every
// normal agent of S1 stays at a and of S2 at b at every step, else which
// agent moved first and when.
std::string GroupsMove(AttackRun& run, const RobustnessPair& c, const Rational& a,
                       const Rational& b, int64_t steps) {
  while (run.engine().k() < steps) {
    run.Step();
    for (const auto& [set, value] : {std::pair{&c.s1, &a}, std::pair{&c.s2, &b}}) {
      for (int i : *set) {
        if (!run.scenario().IsMalicious(i) && run.engine().position(i) != *value) {
          return fmt::format("agent {} moves at k = {}", i + 1, run.engine().k());
        }
      }
    }
  }
  return "";
}

// The worst-case search with adversarial timing, for a report.
std::string AdversarialTimingName(int64_t tau, const std::vector<int>& set,
                                  const std::string& state) {
  return fmt::format(
      "worst-case spread with adversarial timing, tau = {}, malicious {}, initial state {}", tau,
      AgentsText(set), state);
}

// Throws InputError naming the option at fault unless the options are
// within what the runs accept.
void CheckOptions(const VerifyOptions& o) {
  if (o.look_ahead < 1 || o.look_ahead > 16) {
    throw InputError("look_ahead", fmt::format("must be in [1, 16], got {}", o.look_ahead));
  }
  if (o.initial_states.empty()) throw InputError("initial_states", "empty: give at least one");
  if (o.random_states < 0) {
    throw InputError("random_states", fmt::format("must be >= 0, got {}", o.random_states));
  }
  if (o.steps_per_tau < 0) {
    throw InputError("steps_per_tau", fmt::format("must be >= 0, got {}", o.steps_per_tau));
  }
}

// The attack scenario on g from `state`, with the step cap `cap`.
Scenario StateScenario(const Digraph& g, const VerifyOptions& o, const InitialState& state,
                       int64_t cap) {
  Scenario s = AttackScenario(g, o.f, MaliciousModel::kFTotal, cap, 1);
  s.x0 = state.x0;
  s.v0 = state.v0;
  return s;
}

// The initial states of the runs on g, their names recorded in the verdict.
std::vector<InitialState> RecordStates(const Digraph& g, const VerifyOptions& o,
                                       GraphVerdict& verdict) {
  std::vector<InitialState> states =
      InitialStates(g.num_agents(), o.initial_states, o.random_states);
  verdict.initial_states.clear();
  for (const InitialState& state : states) verdict.initial_states.push_back(state.name);
  return states;
}

// Not (f+1,f+1)-robust: the necessity attack must freeze S1 at a and S2 at
// b for the whole run; certified in doubles when `o.arithmetic` says so and
// the filter proves it (CertifiedFrozen), else run exactly.
void CheckNecessity(const Digraph& g, const VerifyOptions& o, GraphVerdict& verdict) {
  NecessityAttack attack =
      BuildNecessityAttack(g, o.f, Rational(3, 10), Rational(367, 100), o.freeze_steps);
  verdict.checked = {"necessity"};
  verdict.checks = 1;
  const RobustnessPair& c = attack.certificate;
  if (o.arithmetic == Arithmetic::kCertified) {
    std::vector<std::pair<int, Rational>> frozen;
    for (int i : c.s1) {
      if (!attack.scenario.IsMalicious(i)) frozen.emplace_back(i, attack.a);
    }
    for (int i : c.s2) {
      if (!attack.scenario.IsMalicious(i)) frozen.emplace_back(i, attack.b);
    }
    if (CertifiedFrozen(attack.scenario, o.freeze_steps, frozen)) {
      verdict.runs_in_doubles = 1;
      return;
    }
  }
  AttackRun run(attack.scenario);
  verdict.runs_exact = 1;
  const std::string moved = GroupsMove(run, c, attack.a, attack.b, o.freeze_steps);
  if (!moved.empty()) {
    verdict.holds = false;
    verdict.violation = fmt::format("necessity attack (S1 = {}, S2 = {}): {}", AgentsText(c.s1),
                                    AgentsText(c.s2), moved);
    verdict.counterexample = run.Frozen();
  }
}

// The precision that certified `s` to agreement within `cap` (doubles,
// then long double, then 192 bits, each tried only while the last was
// undecided for closeness alone) with the certified run, or nullopt.
std::optional<std::pair<Precision, CertifiedRun>> CertifyInTiers(const Scenario& s, int64_t cap) {
  for (const Precision p : {Precision::kDouble, Precision::kLongDouble, Precision::kWide}) {
    CertifiedRun run = RunCertified(s, cap, p);
    if (run.decided) return std::pair(p, std::move(run));
    if (!run.close) break;
  }
  return std::nullopt;
}

// Counts a run certified in `p` into the verdict's split.
void CountCertified(Precision p, GraphVerdict& verdict) {
  switch (p) {
    case Precision::kDouble:
      ++verdict.runs_in_doubles;
      return;
    case Precision::kLongDouble:
      ++verdict.runs_in_long_double;
      return;
    case Precision::kWide:
      ++verdict.runs_in_192_bits;
      return;
  }
}

// Runs `s` under the sufficiency checks, certified in doubles, else in long
// double, else in 192 bits, when `arithmetic` says so and a filter decides
// it, else exactly;
// on a failure records the violation and returns false.
bool Sufficient(Scenario s, const std::string& what, int64_t cap, Arithmetic arithmetic,
                GraphVerdict& verdict) {
  ++verdict.checks;
  if (arithmetic == Arithmetic::kCertified) {
    if (const auto certified = CertifyInTiers(s, cap)) {
      CountCertified(certified->first, verdict);
      return true;
    }
  }
  ++verdict.runs_exact;
  AttackRun run(std::move(s));
  const std::string failure = RunSufficiency(run, cap);
  if (failure.empty()) return true;
  verdict.holds = false;
  verdict.violation = fmt::format("{}: {}", what, failure);
  verdict.counterexample = run.Frozen();
  return false;
}

// The worst-case search (spread, look-ahead `look_ahead`) choosing update
// times and delays within tau too.
MaliciousAgent AdversarialTiming(int look_ahead) {
  MaliciousAgent a;
  a.strategy = MaliciousAgent::Strategy::kWorstCase;
  a.objective = AttackObjective::kSpread;
  a.horizon = look_ahead;
  a.adversarial_timing = true;
  return a;
}

// The gap: the gap attack when it applies (a proof of non-consensus), else
// the worst-case search with adversarial timing for every malicious set and
// tau. Safety, monotonicity and the speed bound hold on every graph, so
// their failure is a violation; not agreeing is the search's finding.
void SearchGap(const Digraph& g, const VerifyOptions& o, GraphVerdict& verdict) {
  GapSearch& gap = verdict.gap;
  if (std::optional<GapAttack> attack =
          BuildGapAttack(g, o.f, Rational(3, 10), Rational(367, 100), o.freeze_steps)) {
    const RobustnessPair& c = attack->certificate;
    const std::string how =
        fmt::format("gap attack, malicious {}, S1 = {}, S2 = {}", AgentsText(attack->malicious),
                    AgentsText(c.s1), AgentsText(c.s2));
    AttackRun run(attack->scenario);
    verdict.checked = {"gap attack"};
    verdict.checks = 1;
    verdict.runs_exact = 1;
    const std::string moved = GroupsMove(run, c, attack->a, attack->b, o.freeze_steps);
    if (!moved.empty()) {
      // The construction's induction failed: a defect of the construction
      // or of the engine, never silently a "nothing found".
      verdict.holds = false;
      verdict.violation = fmt::format("{}: {}", how, moved);
      verdict.counterexample = run.Frozen();
      return;
    }
    gap.outcome = GapOutcome::kSplit;
    gap.tau = 1;
    gap.how = how;
    gap.counterexample = run.Frozen();
    return;
  }
  verdict.checked = {"safety", "monotone", "speed bound", "adversarial timing search"};
  gap.outcome = GapOutcome::kNothing;
  const std::vector<InitialState> states = RecordStates(g, o, verdict);
  for (int64_t tau = 1; tau <= o.tau_max; ++tau) {
    const int64_t cap = StepCap(o, tau);
    for (const InitialState& state : states) {
      const Scenario base = StateScenario(g, o, state, cap);
      for (const std::vector<int>& set : MaliciousSets(g.num_agents(), o.f)) {
        Scenario s = base;
        s.tau = tau;
        SetMalicious(s, set, AdversarialTiming(o.look_ahead));
        AttackRun run(s);
        ++verdict.checks;
        ++verdict.runs_exact;
        bool unagreed = false;
        const std::string failure = RunSufficiency(run, cap, &unagreed);
        const std::string how = AdversarialTimingName(tau, set, state.name);
        if (!failure.empty()) {
          verdict.holds = false;
          verdict.violation = fmt::format("{}: {}", how, failure);
          verdict.counterexample = run.Frozen();
          return;
        }
        if (unagreed) {
          gap.outcome = GapOutcome::kUnagreed;
          gap.tau = tau;
          gap.how = fmt::format("{}: no agreement within {} steps", how, cap);
          gap.counterexample = run.Frozen();
          return;
        }
      }
    }
  }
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

AgreementRun RunToAgreement(Scenario scenario, int64_t cap, Arithmetic arithmetic) {
  AgreementRun result;
  if (arithmetic == Arithmetic::kCertified) {
    if (const auto certified = CertifyInTiers(scenario, cap)) {
      result.steps = certified->second.steps;
      result.in_doubles = certified->first == Precision::kDouble;
      result.in_long_double = certified->first == Precision::kLongDouble;
      result.in_192_bits = certified->first == Precision::kWide;
      return result;
    }
  }
  AttackRun run(std::move(scenario));
  result.failure = RunSufficiency(run, cap);
  result.steps = run.engine().k();
  if (!result.failure.empty()) result.counterexample = run.Frozen();
  return result;
}

std::vector<InitialState> InitialStates(int n, const std::vector<InitialStateKind>& kinds,
                                        int random_states) {
  std::vector<InitialState> out;
  const std::vector<Rational> still(n, Rational(0));
  std::vector<Rational> clusters;
  for (int i = 0; i < n; ++i) clusters.push_back(Rational(i < (n + 1) / 2 ? 0 : 10));
  for (InitialStateKind kind : kinds) {
    switch (kind) {
      case InitialStateKind::kUniform:
        // The state of AttackScenario with seed 1.
        out.push_back({"uniform",
                       AttackScenario(Digraph(n, {}), 0, MaliciousModel::kFTotal, 1, 1).x0, still});
        break;
      case InitialStateKind::kClusters:
        out.push_back({"clusters", clusters, still});
        break;
      case InitialStateKind::kApart:
        for (int a = 0; a < n; ++a) {
          std::vector<Rational> x(n, Rational(0));
          x[a] = 10;
          out.push_back({fmt::format("apart {}", a + 1), std::move(x), still});
        }
        break;
      case InitialStateKind::kOneApart: {
        std::vector<Rational> x(n, Rational(0));
        x[0] = 10;
        out.push_back({"apart 1", std::move(x), still});
        break;
      }
      case InitialStateKind::kVelocities: {
        std::vector<Rational> v;
        for (const Rational& x : clusters) v.push_back(Rational(x == 0 ? -1 : 1));
        out.push_back({"velocities", clusters, std::move(v)});
        break;
      }
      case InitialStateKind::kRandom:
        for (int q = 0; q < random_states; ++q) {
          const uint64_t seed = 2 + static_cast<uint64_t>(q);
          Random random(seed);
          const DyadicUniform position(0, 10), velocity(-1, 1);
          InitialState state{.name = fmt::format("random seed {}", seed), .x0 = {}, .v0 = {}};
          for (int i = 0; i < n; ++i) state.x0.push_back(position(random));
          for (int i = 0; i < n; ++i) state.v0.push_back(velocity(random));
          out.push_back(std::move(state));
        }
        break;
    }
  }
  return out;
}

std::vector<InitialStateKind> ParseInitialStates(const std::string& text,
                                                 const std::string& field) {
  std::vector<InitialStateKind> out;
  size_t at = 0;
  while (true) {
    const size_t comma = text.find(',', at);
    const std::string name =
        text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    const InitialStateKind kind = ParseChoice(field, name, kInitialStateNames);
    if (std::find(out.begin(), out.end(), kind) != out.end()) {
      throw InputError(field, fmt::format("\"{}\" is listed twice", Excerpt(name)));
    }
    out.push_back(kind);
    const auto listed = [&](InitialStateKind k) {
      return std::find(out.begin(), out.end(), k) != out.end();
    };
    if (listed(InitialStateKind::kApart) && listed(InitialStateKind::kOneApart)) {
      throw InputError(field, "apart already holds one-apart's state: give one");
    }
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}

int64_t StepCap(const VerifyOptions& o, int64_t tau) { return o.max_steps + o.steps_per_tau * tau; }

std::vector<NamedAdversary> Adversaries(int look_ahead) {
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
  add(look_ahead == 1 ? std::string("worst-case spread")
                      : fmt::format("worst-case spread, look-ahead {}", look_ahead),
      S::kWorstCase, [look_ahead](MaliciousAgent& a) {
        a.objective = AttackObjective::kSpread;
        a.horizon = look_ahead;
      });
  return out;
}

std::string GapOutcomeName(GapOutcome outcome) {
  switch (outcome) {
    case GapOutcome::kNotSearched:
      return "not searched";
    case GapOutcome::kSplit:
      return "split";
    case GapOutcome::kUnagreed:
      return "no agreement within the cap";
    case GapOutcome::kNothing:
      return "nothing found";
  }
  return "";
}

std::vector<NamedSchedule> Schedules(const Digraph& g, int64_t tau) {
  if (tau < 1) throw std::invalid_argument(fmt::format("Schedules: tau = {} < 1", tau));
  const int n = g.num_agents();
  NamedSchedule staggered{.name = "staggered", .updates = {}, .delays = {}};
  for (int i = 0; i < n; ++i) {
    UpdateSchedule u;
    u.kind = UpdateSchedule::Kind::kPeriodic;
    u.period = tau + 1;
    u.offset = i % (tau + 1);
    staggered.updates.push_back(u);
  }
  NamedSchedule delayed{
      .name = "delayed", .updates = std::vector<UpdateSchedule>(n, UpdateSchedule{}), .delays = {}};
  for (const Edge& e : g.edges()) {  // ascending
    EdgeDelay d{.edge = e, .delays = {}};
    for (int64_t q = 0; q <= tau; ++q) d.delays.push_back((e.to + e.from + q) % (tau + 1));
    delayed.delays.push_back(std::move(d));
  }
  return {staggered, delayed};
}

GraphVerdict VerifySynchronous(const Digraph& g, const VerifyOptions& o) {
  CheckOptions(o);
  GraphVerdict verdict;
  verdict.graph_class = Classify(g, o.f);
  if (verdict.graph_class == GraphClass::kNeither) {
    CheckNecessity(g, o, verdict);
    return verdict;
  }
  verdict.checked = {"safety", "monotone", "speed bound", "agreement"};
  const int64_t cap = StepCap(o, 0);
  const std::vector<NamedAdversary> adversaries = Adversaries(o.look_ahead);
  for (const InitialState& state : RecordStates(g, o, verdict)) {
    const Scenario base = StateScenario(g, o, state, cap);
    for (const std::vector<int>& set : MaliciousSets(g.num_agents(), o.f)) {
      for (const NamedAdversary& adversary : adversaries) {
        Scenario s = base;
        SetMalicious(s, set, adversary.strategy);
        if (!Sufficient(std::move(s),
                        fmt::format("{}, malicious {}, initial state {}", adversary.name,
                                    AgentsText(set), state.name),
                        cap, o.arithmetic, verdict)) {
          return verdict;
        }
      }
    }
  }
  return verdict;
}

GraphVerdict VerifyAsynchronous(const Digraph& g, const VerifyOptions& o) {
  if (o.tau_max < 1) {
    throw InputError("tau_max", fmt::format("must be >= 1, got {}", o.tau_max));
  }
  CheckOptions(o);
  GraphVerdict verdict;
  verdict.graph_class = Classify(g, o.f);
  switch (verdict.graph_class) {
    case GraphClass::kNeither:
      CheckNecessity(g, o, verdict);
      return verdict;
    case GraphClass::kSyncRobustOnly:
      SearchGap(g, o, verdict);
      return verdict;
    case GraphClass::kAsyncRobust:
      break;
  }
  verdict.checked = {
      "safety",           "monotone",          "speed bound", "agreement", "staggered schedule",
      "delayed schedule", "adversarial timing"};
  const std::vector<InitialState> states = RecordStates(g, o, verdict);
  const std::vector<NamedAdversary> adversaries = Adversaries(o.look_ahead);
  for (int64_t tau = 1; tau <= o.tau_max; ++tau) {
    const int64_t cap = StepCap(o, tau);
    const std::vector<NamedSchedule> schedules = Schedules(g, tau);
    for (const InitialState& state : states) {
      const Scenario base = StateScenario(g, o, state, cap);
      for (const std::vector<int>& set : MaliciousSets(g.num_agents(), o.f)) {
        for (const NamedSchedule& schedule : schedules) {
          for (const NamedAdversary& adversary : adversaries) {
            Scenario s = base;
            s.tau = tau;
            s.updates = schedule.updates;
            s.delays = schedule.delays;
            SetMalicious(s, set, adversary.strategy);
            if (!Sufficient(
                    std::move(s),
                    fmt::format("{}, {} schedule, tau = {}, malicious {}, initial state {}",
                                adversary.name, schedule.name, tau, AgentsText(set), state.name),
                    cap, o.arithmetic, verdict)) {
              return verdict;
            }
          }
        }
        Scenario s = base;
        s.tau = tau;
        SetMalicious(s, set, AdversarialTiming(o.look_ahead));
        if (!Sufficient(std::move(s), AdversarialTimingName(tau, set, state.name), cap,
                        o.arithmetic, verdict)) {
          return verdict;
        }
      }
    }
  }
  return verdict;
}

}  // namespace dpmsr
