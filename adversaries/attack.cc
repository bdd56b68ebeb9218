#include "adversaries/attack.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/measures.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/resource_limits.h"
#include "reference/safety_interval.h"
#include "trajectory/selection.h"

namespace dpmsr {
namespace {

using S = MaliciousAgent::Strategy;

// Steps of the runs that rate candidate malicious sets.
constexpr int64_t kRatingSteps = 20;

// --async: the staggered schedule, or only the bound tau when the
// adversary chooses the timing.
void MakeAsynchronous(const AttackPlan& plan, Scenario& s) {
  if (!plan.options.async) return;
  if (plan.strategy.adversarial_timing) {
    s.tau = *plan.options.tau;
  } else {
    StaggerUpdates(s, *plan.options.tau);
  }
}

// Runs the attack to the end, watching the safety interval and (for the
// necessity attack) whether S1 and S2 stay exactly at a and b, into `out`.
// On SIGINT or SIGTERM it stops at the next step boundary and throws
// Interrupted saying where; nothing has been written then (`out_path`,
// the --out file, is written only after the run).
void Watch(AttackRun& run, const std::string& strategy, const std::string& out_path,
           AttackOutcome& out) {
  const Scenario& s = run.scenario();
  const bool asynchronous = s.IsAsynchronous() || s.tau > 0;
  const Interval safe = asynchronous ? DelaySafetyInterval(s) : SafetyInterval(s);
  const std::vector<Rational> x0 = NormalPositions(run.engine());
  out.initial_spread = MaxOf(x0) - MinOf(x0);
  const std::optional<NecessityAttack>& necessity = out.necessity;
  auto observe = [&] {
    const ExactEngine& e = run.engine();
    for (int i = 0; i < s.num_agents(); ++i) {
      if (s.IsMalicious(i)) continue;
      const Rational x = e.position_hat(i, e.k());
      if (!safe.Contains(x)) out.inside = false;
      if (necessity) {
        const RobustnessPair& c = necessity->certificate;
        if (std::count(c.s1.begin(), c.s1.end(), i) && x != necessity->a) out.groups_frozen = false;
        if (std::count(c.s2.begin(), c.s2.end(), i) && x != necessity->b) out.groups_frozen = false;
      }
    }
  };
  // The activity an out-of-memory error names.
  const std::string doing = strategy == "worst-case"
                                ? std::string("running the worst-case search")
                                : fmt::format("running the {} attack", strategy);
  Activity activity(doing + " at k = 0");
  observe();
  while (run.engine().k() < s.steps) {
    StopIfInterrupted([&] {
      return fmt::format(
          "stopped at k = {} of {} of the attack; no report{}", run.engine().k(), s.steps,
          out_path.empty() ? std::string() : fmt::format(", \"{}\" not written", out_path));
    });
    activity.Update(fmt::format("{} at k = {}", doing, run.engine().k() + 1));
    run.Step();
    observe();
  }
  const std::vector<Rational> x = NormalPositions(run.engine());
  out.final_spread = MaxOf(x) - MinOf(x);
  out.max_speed = MaxNormalSpeed(run.engine());
}

}  // namespace

MaliciousAgent AttackStrategy(const AttackOptions& o) {
  if (!o.f) throw InputError("--f", "missing (required)");
  if (o.strategy.empty()) throw InputError("--strategy", "missing (required)");
  MaliciousAgent a;
  a.strategy = ParseChoice("--strategy", o.strategy, kAttackStrategyNames);
  a.objective = ParseChoice("--objective", o.objective, kObjectiveNames);
  a.side = ParseChoice("--side", o.side, kSideNames);
  CheckBounds("--horizon", o.horizon, 1, kMaxAttackHorizon);
  a.horizon = o.horizon;
  a.adversarial_timing = ParseChoice("--timing", o.timing, kTimingNames);
  if (a.adversarial_timing && a.strategy != S::kWorstCase) {
    throw InputError("--timing", "adversarial timing is an option of --strategy worst-case");
  }
  // The random attacker moves within the initial range of the bare-graph
  // scenario, [0, 10], seeded by --seed.
  a.lo = 0;
  a.hi = 10;
  a.seed = o.seed;
  ParseChoice("--model", o.model, kMaliciousModelNames);
  if (o.tau) CheckBounds("--tau", *o.tau, 1, kMaxTau, "the history ring holds tau + 1 steps");
  if (o.tau && !o.async) throw InputError("--tau", "needs --async");
  if (o.async && !o.tau) throw InputError("--tau", "--async needs --tau TAU (>= 1)");
  if (a.adversarial_timing && !o.async) {
    throw InputError("--timing",
                     "adversarial timing chooses delays within tau: needs --async --tau");
  }
  return a;
}

AttackPlan PlanAttack(const AttackOptions& o, AttackInput input) {
  AttackPlan plan;
  plan.strategy = AttackStrategy(o);
  plan.options = o;
  const int n = input.graph.num_agents();
  CheckBounds("--f", *o.f, 0, n - 1, "below the graph's agents");
  plan.steps = o.steps.value_or(kDefaultAttackSteps);
  if (!o.steps && input.scenario && input.scenario->steps != kStepsNotGiven) {
    plan.steps = input.scenario->steps;
  }
  if (plan.strategy.strategy == S::kNecessity && !o.malicious.empty()) {
    throw InputError("--malicious", "the necessity attack takes X_S1 and X_S2 of its certificate");
  }
  if (!o.malicious.empty()) plan.given = ParseAgentList(o.malicious, n, "--malicious");
  CheckBounds("--steps", plan.steps, 0, kMaxAgentSteps / n,
              fmt::format("2^62 agent-steps over {} agents", n));
  const int64_t tau = o.tau.value_or(input.scenario ? input.scenario->tau : 0);
  RequireMemory(o.tau ? "--tau" : "GRAPH",
                fmt::format("{} agents, {} edges and tau = {} on the exact engine", n,
                            input.graph.num_edges(), tau),
                EstimatedRunBytes(n, input.graph.num_edges(), tau, EngineKind::kExact));
  // The frozen attack holds every malicious agent's position at every step
  // (a GMP rational of about 48 bytes; steps * n <= 2^62 checked above).
  constexpr int64_t kBytesPerPosition = 48;
  const int64_t agent_steps = plan.steps * n;
  RequireMemory(
      "--steps",
      fmt::format("the positions of {} steps of up to {} malicious agents", plan.steps, n),
      agent_steps > INT64_MAX / kBytesPerPosition ? INT64_MAX : agent_steps * kBytesPerPosition);
  plan.input = std::move(input);
  return plan;
}

bool AttackOutcome::agreed() const {
  return initial_spread > 0 ? final_spread * 1000 <= initial_spread : final_spread == 0;
}

AttackOutcome RunAttack(const AttackPlan& plan) {
  const AttackOptions& o = plan.options;
  const MaliciousModel model = ParseChoice("--model", o.model, kMaliciousModelNames);
  AttackOutcome out;
  Scenario s;
  if (plan.strategy.strategy == S::kNecessity) {
    const std::optional<Scenario>& given = plan.input.scenario;
    const Rational T = given ? given->T : Rational(3, 10);
    const Rational alpha = given ? given->alpha : Rational(367, 100);
    const Activity activity(
        fmt::format("deciding ({0},{0})-robustness for the necessity attack", *o.f + 1));
    out.necessity = BuildNecessityAttack(plan.input.graph, *o.f, T, alpha, plan.steps);
    s = out.necessity->scenario;
    s.model = model;
    MakeAsynchronous(plan, s);
    for (const MaliciousAgent& m : s.malicious) out.malicious.push_back(m.agent);
    out.chosen_by = "X_S1 and X_S2 of the certificate";
  } else {
    if (plan.input.scenario) {
      s = *plan.input.scenario;
      s.f = *o.f;
      s.model = model;
      s.steps = plan.steps;
      s.malicious.clear();
    } else {
      s = AttackScenario(plan.input.graph, *o.f, model, plan.steps, o.seed);
    }
    MakeAsynchronous(plan, s);
    if (!plan.given.empty()) {
      out.malicious = plan.given;
      out.chosen_by = "given";
    } else {
      const RatedSet worst = WorstMaliciousSet(s, plan.strategy, kRatingSteps, "--malicious");
      out.malicious = worst.agents;
      out.chosen_by = fmt::format("rated worst of {} sets ({} agents each) by V after {} steps",
                                  worst.sets_rated, s.f, std::min(plan.steps, kRatingSteps));
    }
    SetMalicious(s, out.malicious, plan.strategy);
    CheckMaliciousModel(s, "--malicious");
  }
  std::optional<AttackRun> run;
  {
    const Activity activity(fmt::format("setting up the {} attack", o.strategy));
    run.emplace(s);
  }
  Watch(*run, o.strategy, o.out, out);
  out.scenario = run->scenario();
  if (o.freeze) {
    const Activity activity(o.out.empty() ? std::string("freezing the attack")
                                          : fmt::format("freezing the attack into \"{}\"", o.out));
    out.frozen = run->Frozen();
  }
  return out;
}

}  // namespace dpmsr
