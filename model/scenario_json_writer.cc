#include "model/scenario_json.h"

#include <string>

#include <nlohmann/json.hpp>

#include "model/names.h"

namespace dpmsr {
namespace {

using nlohmann::json;

json RationalJson(const Rational& r) { return json(FormatExact(r)); }

json RationalsJson(const std::vector<Rational>& values) {
  json out = json::array();
  for (const Rational& r : values) out.push_back(RationalJson(r));
  return out;
}

json EdgesJson(const Digraph& g) {
  json out = json::array();
  for (const Edge& e : g.edges()) out.push_back({e.from + 1, e.to + 1});
  return out;
}

json AgentsJson(const std::vector<int>& agents) {
  json out = json::array();
  for (int a : agents) out.push_back(a + 1);
  return out;
}

std::string StrategyName(const MaliciousAgent& agent) {
  return std::string(NameOf(kStrategyNames, agent.strategy));
}

// One malicious agent's entry: the strategy by name (omitted for the
// scripted "positions", the default) and the parameters it reads.
json MaliciousJson(const MaliciousAgent& agent) {
  using S = MaliciousAgent::Strategy;
  json a = json::object();
  switch (agent.strategy) {
    case S::kPositions:
      a["positions"] = RationalsJson(agent.positions);
      break;
    case S::kConstant:
      a["strategy"] = StrategyName(agent);
      if (agent.value) a["value"] = RationalJson(*agent.value);
      break;
    case S::kRandom:
      a = {{"strategy", StrategyName(agent)},
           {"lo", RationalJson(agent.lo)},
           {"hi", RationalJson(agent.hi)},
           {"seed", agent.seed}};
      break;
    case S::kNecessity:
      a["strategy"] = StrategyName(agent);
      break;
    case S::kInsideTrim:
      a = {{"strategy", StrategyName(agent)},
           {"side", std::string(NameOf(kSideNames, agent.side > 0 ? 1 : -1))}};
      if (!agent.targets.empty()) a["targets"] = AgentsJson(agent.targets);
      break;
    case S::kTwoFaced:
      a["strategy"] = StrategyName(agent);
      if (!agent.up_targets.empty()) a["up"] = AgentsJson(agent.up_targets);
      if (!agent.down_targets.empty()) a["down"] = AgentsJson(agent.down_targets);
      break;
    case S::kWorstCase:
      a = {{"strategy", StrategyName(agent)},
           {"objective", std::string(NameOf(kObjectiveNames, agent.objective))},
           {"horizon", agent.horizon}};
      if (agent.adversarial_timing) a["timing"] = std::string(NameOf(kTimingNames, true));
      break;
  }
  if (!agent.omit_times.empty()) a["omit"] = agent.omit_times;
  return a;
}

}  // namespace

std::string ToJson(const Scenario& s) {
  json out = json::object();
  out["agents"] = s.num_agents();
  out["edges"] = EdgesJson(s.graph);
  out["T"] = RationalJson(s.T);
  out["alpha"] = RationalJson(s.alpha);
  out["f"] = s.f;
  out["model"] = std::string(NameOf(kMaliciousModelNames, s.model));
  out["algorithm"] = std::string(NameOf(kAlgorithmNames, s.algorithm));
  if (s.weights == WeightPolicy::kExplicit) {
    json w = json::array();
    for (int e = 0; e < s.graph.num_edges(); ++e) {
      const Edge& edge = s.graph.edges()[e];
      w.push_back(
          {{"edge", {edge.from + 1, edge.to + 1}}, {"weight", RationalJson(s.edge_weights[e])}});
    }
    out["weights"] = w;
  } else {
    out["weights"] = s.weights == WeightPolicy::kKept ? "kept" : "degree";
  }
  out["x0"] = RationalsJson(s.x0);
  out["v0"] = RationalsJson(s.v0);
  out["delta"] = RationalsJson(s.delta);
  if (!s.history.empty()) {
    json h = json::array();
    for (const auto& row : s.history) h.push_back(RationalsJson(row));
    out["history"] = h;
  }
  if (!s.malicious.empty()) {
    json m = json::object();
    for (const MaliciousAgent& agent : s.malicious) {
      m[std::to_string(agent.agent + 1)] = MaliciousJson(agent);
    }
    out["malicious"] = m;
  }
  json updates = json::object();
  for (int i = 0; i < s.num_agents(); ++i) {
    const UpdateSchedule& u = s.updates[i];
    if (u.kind == UpdateSchedule::Kind::kPeriodic) {
      updates[std::to_string(i + 1)] = {{"period", u.period}, {"offset", u.offset}};
    } else if (u.kind == UpdateSchedule::Kind::kTimes) {
      updates[std::to_string(i + 1)] = {{"times", u.times}};
    }
    if (u.kind != UpdateSchedule::Kind::kEveryStep && !u.at_zero)
      updates[std::to_string(i + 1)]["at_zero"] = false;
  }
  if (!updates.empty()) out["updates"] = updates;
  if (!s.delays.empty()) {
    json d = json::array();
    for (const EdgeDelay& delay : s.delays) {
      d.push_back(
          {{"edge", {delay.edge.from + 1, delay.edge.to + 1}},
           {"delay", delay.delays.size() == 1 ? json(delay.delays[0]) : json(delay.delays)}});
    }
    out["delays"] = d;
  }
  out["tau"] = s.tau;
  if (s.steps >= 0) out["steps"] = s.steps;
  if (!s.edge_sets.empty()) {
    json e = json::array();
    for (const EdgeSetPiece& p : s.edge_sets)
      e.push_back({{"from", p.from}, {"edges", EdgesJson(p.graph)}});
    out["edge_sets"] = e;
    if (s.edge_set_period > 0) out["edge_set_period"] = s.edge_set_period;
  }
  if (s.allow_alpha_T_violation) out["allow_alpha_T_violation"] = true;
  // One key per line, each value on one line: readable as a counterexample
  // and diffable.
  std::string text = "{";
  for (auto it = out.begin(); it != out.end(); ++it) {
    text += (it == out.begin() ? "" : ",") + std::string("\n ") + json(it.key()).dump() + ": " +
            it.value().dump();
  }
  return text + "\n}";
}

}  // namespace dpmsr
