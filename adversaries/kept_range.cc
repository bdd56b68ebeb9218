#include "adversaries/kept_range.h"

#include <algorithm>
#include <optional>

#include "adversaries/sampling.h"
#include "model/digraph.h"

namespace dpmsr {
namespace {

// The normal agents that receive agent m in the graph, ascending.
std::vector<int> NormalOutNeighbours(const Scenario& s, int m) {
  const OutNeighbourLists lists(s.graph);
  std::vector<int> out;
  for (int i : lists.out_neighbours(m)) {
    if (!s.IsMalicious(i)) out.push_back(i);
  }
  return out;
}

}  // namespace

KeptRangeAdversary::KeptRangeAdversary(const Scenario& scenario, int index,
                                       std::map<int, int> sides)
    : index_(index), agent_(scenario.malicious[index].agent), sides_(std::move(sides)) {}

std::map<int, int> KeptRangeAdversary::InsideTrimSides(const Scenario& s,
                                                       const MaliciousAgent& agent) {
  std::map<int, int> sides;
  const std::vector<int> targets =
      agent.targets.empty() ? NormalOutNeighbours(s, agent.agent) : agent.targets;
  for (int t : targets) sides[t] = agent.side;
  return sides;
}

std::map<int, int> KeptRangeAdversary::TwoFacedSides(const Scenario& s,
                                                     const MaliciousAgent& agent) {
  std::map<int, int> sides;
  if (!agent.up_targets.empty() || !agent.down_targets.empty()) {
    for (int t : agent.up_targets) sides[t] = 1;
    for (int t : agent.down_targets) sides[t] = -1;
    return sides;
  }
  std::vector<Rational> normal;
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i)) normal.push_back(s.x0[i] - s.delta[i]);
  }
  std::sort(normal.begin(), normal.end());
  const Rational median = normal.size() % 2 == 1
                              ? normal[normal.size() / 2]
                              : (normal[normal.size() / 2 - 1] + normal[normal.size() / 2]) / 2;
  for (int t : NormalOutNeighbours(s, agent.agent))
    sides[t] = s.x0[t] - s.delta[t] > median ? 1 : -1;
  return sides;
}

template <typename Engine>
void KeptRangeAdversary::ChooseOn(const Engine& engine,
                                  std::vector<EngineNumber<Engine>>& next) const {
  using Number = EngineNumber<Engine>;
  std::vector<std::vector<SampleEventOf<Number>>> predicted = PredictSamples(engine);
  std::vector<SampleEventOf<Number>> events;
  for (SampleEventOf<Number>& e : predicted[index_]) {
    if (sides_.count(e.target)) events.push_back(std::move(e));
  }
  const Number delta = NumberOf<Number>(engine.scenario().delta[agent_]);
  if (events.empty()) {
    next[index_] = engine.position(agent_);
    return;
  }
  std::vector<Number> candidates;
  for (const SampleEventOf<Number>& e : events) {
    for (int side : {1, -1}) {
      if (std::optional<Number> end = KeptEnd(e, agent_, side)) candidates.push_back(*end);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  // With no value kept by any target, the attack cannot be inside the
  // trim: it holds its position.
  std::optional<Number> best;
  int best_kept = -1;
  Number best_pull{};
  for (const Number& c : candidates) {
    // pull = sum of side * (c - own) over the targets keeping c, summed as
    // (sum of sides) c - sum of side * own: equal to it exactly, and in
    // doubles a set of targets whose sides cancel gives every candidate the
    // same pull, as exactly (then the smaller value wins in both).
    int kept = 0, sides = 0;
    Number owns = 0;
    for (const SampleEventOf<Number>& e : events) {
      if (!Kept(e, agent_, c)) continue;
      ++kept;
      sides += sides_.at(e.target);
      owns += sides_.at(e.target) * e.own;
    }
    const Number pull = sides * c - owns;
    if (kept > best_kept || (kept == best_kept && pull > best_pull)) {
      best = c;
      best_kept = kept;
      best_pull = pull;
    }
  }
  next[index_] = best ? *best + delta : engine.position(agent_);
}

void KeptRangeAdversary::Choose(const ExactEngine& engine, std::vector<Rational>& next) {
  ChooseOn(engine, next);
}

bool KeptRangeAdversary::ChooseInDoubles(const NaiveEngine& engine, std::vector<double>& next) {
  ChooseOn(engine, next);
  return true;
}

}  // namespace dpmsr
