#include "adversaries/attack_run.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "adversaries/kept_range.h"
#include "adversaries/scripted.h"
#include "adversaries/worst_case.h"
#include "model/interrupt.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/validation.h"

namespace dpmsr {
namespace {

// A scripted agent with the given positions and omissions.
MaliciousAgent ScriptedAgent(int agent, std::vector<Rational> positions,
                             std::vector<int64_t> omit_times) {
  MaliciousAgent m;
  m.agent = agent;
  m.positions = std::move(positions);
  m.omit_times = std::move(omit_times);
  return m;
}

}  // namespace

Scenario Scripted(Scenario s) {
  for (MaliciousAgent& m : s.malicious) {
    const Rational x0 = s.x0[m.agent];
    m = ScriptedAgent(m.agent, {x0}, m.omit_times);
  }
  return s;
}

std::vector<std::unique_ptr<Adversary>> MakeAdversaries(const Scenario& s) {
  using S = MaliciousAgent::Strategy;
  std::vector<std::unique_ptr<Adversary>> out;
  std::vector<int> worst_case;
  for (int index = 0; index < static_cast<int>(s.malicious.size()); ++index) {
    const MaliciousAgent& m = s.malicious[index];
    switch (m.strategy) {
      case S::kPositions:
        out.push_back(std::make_unique<ScriptedAdversary>(index, m.positions));
        break;
      case S::kConstant:
        out.push_back(std::make_unique<ConstantAdversary>(index, m.value.value_or(s.x0[m.agent])));
        break;
      case S::kNecessity:
        out.push_back(std::make_unique<ConstantAdversary>(index, s.x0[m.agent]));
        break;
      case S::kRandom:
        out.push_back(std::make_unique<RandomAdversary>(index, m.lo, m.hi, m.seed));
        break;
      case S::kInsideTrim:
        out.push_back(std::make_unique<KeptRangeAdversary>(
            s, index, KeptRangeAdversary::InsideTrimSides(s, m)));
        break;
      case S::kTwoFaced:
        out.push_back(std::make_unique<KeptRangeAdversary>(
            s, index, KeptRangeAdversary::TwoFacedSides(s, m)));
        break;
      case S::kWorstCase:
        worst_case.push_back(index);
        break;
    }
  }
  // Last, so that the search sees the others' choices.
  if (!worst_case.empty()) out.push_back(std::make_unique<WorstCaseAdversary>(s, worst_case));
  return out;
}

std::string StrategyName(MaliciousAgent::Strategy strategy) {
  return std::string(NameOf(kStrategyNames, strategy));
}

AttackRun::AttackRun(Scenario scenario)
    : scenario_((Validate(scenario), std::move(scenario))),
      engine_(Scripted(scenario_)),
      adversaries_(MakeAdversaries(scenario_)),
      trajectory_(scenario_.malicious.size()) {}

void AttackRun::Step() {
  std::vector<Rational> next;
  for (const MaliciousAgent& m : scenario_.malicious) next.push_back(engine_.position(m.agent));
  const StepTiming* timing = nullptr;
  for (const auto& adversary : adversaries_) {
    adversary->Choose(engine_, next);
    if (adversary->timing()) timing = adversary->timing();
  }
  if (timing) {
    engine_.Step(next, *timing);
    timings_.push_back(*timing);
  } else {
    engine_.Step(next);
  }
  for (size_t m = 0; m < next.size(); ++m) trajectory_[m].push_back(std::move(next[m]));
}

void AttackRun::Run() {
  Activity activity("running the malicious strategies on the exact engine at k = 0");
  while (engine_.k() < scenario_.steps) {
    StopIfInterrupted([&] {
      return fmt::format(
          "stopped at k = {} of {} of the malicious strategies' run on the exact engine, before "
          "any trajectory was written",
          engine_.k(), scenario_.steps);
    });
    activity.Update(fmt::format("running the malicious strategies on the exact engine at k = {}",
                                engine_.k() + 1));
    Step();
  }
}

Scenario AttackRun::Frozen() const {
  Scenario s = scenario_;
  for (size_t index = 0; index < s.malicious.size(); ++index) {
    MaliciousAgent& m = s.malicious[index];
    std::vector<Rational> positions = trajectory_[index];
    if (positions.empty()) positions.push_back(s.x0[m.agent]);
    m = ScriptedAgent(m.agent, std::move(positions), m.omit_times);
  }
  s.steps = engine_.k();
  if (timings_.empty()) return s;
  const int64_t steps = s.steps;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (s.IsMalicious(i)) continue;
    s.updates[i].kind = UpdateSchedule::Kind::kTimes;
    s.updates[i].times.clear();
    for (int64_t k = 0; k < steps; ++k) {
      if (timings_[k].update[i]) s.updates[i].times.push_back(k);
    }
  }
  s.delays.clear();
  for (int e = 0; e < s.graph.num_edges(); ++e) {
    const Edge& edge = s.graph.edges()[e];
    if (s.IsMalicious(edge.to)) continue;
    EdgeDelay delay{edge, std::vector<int64_t>(steps, 0)};
    bool any = false;
    for (int64_t k = 0; k < steps; ++k) {
      // A value omitted at k was not received: its delay is left 0, so that
      // the frozen effective delays are the ones the engine checked.
      const int m = s.MaliciousIndex(edge.from);
      const bool omitted = m >= 0 && s.malicious[m].OmitsAt(k);
      if (timings_[k].update[edge.to] && !omitted) delay.delays[k] = timings_[k].delay[e];
      any = any || delay.delays[k] != 0;
    }
    if (any) s.delays.push_back(std::move(delay));
  }
  std::sort(s.delays.begin(), s.delays.end(),
            [](const EdgeDelay& a, const EdgeDelay& b) { return a.edge < b.edge; });
  return s;
}

}  // namespace dpmsr
