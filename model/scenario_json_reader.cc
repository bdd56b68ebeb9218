// Reading the scenario format: ParseScenario reads each top-level key with
// the reader of its section below, in a fixed order, so that of several
// faults the same one is always reported.
#include "model/scenario_json.h"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/exact_json.h"
#include "model/graph_generator.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/random.h"
#include "model/text_file.h"

namespace dpmsr {
namespace {

using internal::Describe;
using internal::ExpectArray;
using internal::ExpectObject;
using internal::ReadBool;
using internal::ReadChoice;
using internal::ReadInt;
using internal::ReadObject;
using internal::ReadRational;
using internal::ReadRationals;
using internal::ReadString;
using internal::RejectUnknownKeys;
using internal::RequireKeys;
using nlohmann::json;

// {"generator": "uniform", "lo": a, "hi": b, "seed": s} (seed >= 0) for n agents.
std::vector<Rational> ReadUniformValues(const json& v, const std::string& field, int n) {
  ReadObject(v, field, {"generator", "lo", "hi", "seed"}, {"lo", "hi"});
  const Rational lo = ReadRational(v["lo"], field + ".lo");
  const Rational hi = ReadRational(v["hi"], field + ".hi");
  if (hi < lo) {
    throw InputError(field + ".hi",
                     fmt::format("{} is below lo = {}", FormatExact(hi), FormatExact(lo)));
  }
  const int64_t seed = v.contains("seed") ? ReadInt(v["seed"], field + ".seed", 0, INT64_MAX) : 0;
  Random rng(static_cast<uint64_t>(seed));
  const DyadicUniform uniform(lo, hi);
  std::vector<Rational> out(n);
  for (Rational& x : out) x = uniform(rng);
  return out;
}

// x0, v0 or delta: a list of n numbers, or a generator
// {"generator": "constant", "value": c} or a "uniform" one (above).
std::vector<Rational> ReadValues(const json& v, const std::string& field, int n) {
  if (!v.is_object()) return ReadRationals(v, field);
  const std::string kind = v.contains("generator") && v["generator"].is_string()
                               ? v["generator"].get<std::string>()
                               : "";
  if (kind == "constant") {
    ReadObject(v, field, {"generator", "value"}, {"value"});
    return std::vector<Rational>(n, ReadRational(v["value"], field + ".value"));
  }
  if (kind == "uniform") return ReadUniformValues(v, field, n);
  throw WrongType(field + ".generator",
                  "a list of numbers or a generator \"constant\" or \"uniform\"", Describe(v));
}

std::vector<int64_t> ReadTimes(const json& v, const std::string& field) {
  std::vector<int64_t> out;
  ExpectArray(v, field);
  for (size_t k = 0; k < v.size(); ++k) {
    out.push_back(ReadInt(v[k], IndexField(field, k), 0, INT64_MAX));
    if (k > 0 && out[k] <= out[k - 1]) {
      throw InputError(IndexField(field, k), "times must be strictly increasing");
    }
  }
  return out;
}

// An agent number 1..n, given as an object key.
int ReadAgentKey(const std::string& key, const std::string& field, int n) {
  int64_t value = -1;
  if (!key.empty() && key.size() < 10 && key[0] != '0' &&
      std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    value = std::stoll(key);
  }
  if (value < 1 || value > n) {
    throw InputError(field, fmt::format("\"{}\" is not an agent number in 1..{}", Excerpt(key), n));
  }
  return static_cast<int>(value - 1);
}

Edge ReadEdge(const json& v, const std::string& field, int n) {
  if (!v.is_array() || v.size() != 2) throw WrongType(field, "an edge [j, i]", Describe(v));
  const int64_t j = ReadInt(v[0], field + "[0]");
  const int64_t i = ReadInt(v[1], field + "[1]");
  if (j < 1 || j > n || i < 1 || i > n) {
    throw InputError(
        field, fmt::format("edge [{},{}] names an unknown agent (agents are 1..{})", j, i, n));
  }
  return {static_cast<int>(j - 1), static_cast<int>(i - 1)};
}

Digraph ReadGraph(const json& v, const std::string& field, int n, bool undirected) {
  std::vector<Edge> edges;
  ExpectArray(v, field);
  for (size_t k = 0; k < v.size(); ++k) {
    const Edge e = ReadEdge(v[k], IndexField(field, k), n);
    edges.push_back(e);
    if (undirected) edges.push_back({e.to, e.from});
  }
  try {
    return Digraph(n, std::move(edges));
  } catch (const std::invalid_argument& e) {
    throw InputError(field,
                     std::string(e.what()) +
                         (undirected ? " (\"undirected\": true adds every reverse edge)" : ""));
  }
}

// "graph" (generated), or "agents" and "edges"; "undirected" adds the
// reverse of every edge.
Digraph ReadGraphSection(const json& root, bool undirected, const ScenarioLimits& limits) {
  if (root.contains("graph")) {
    const GraphGeneratorSpec spec = ParseGraphGenerator(root["graph"]);
    if (spec.agents > limits.max_agents) {
      throw OutOfRange("graph.agents", spec.agents, 2, limits.max_agents, "the reader's limit");
    }
    Digraph g = GenerateGraph(spec);
    return undirected ? g.Symmetrized() : g;
  }
  const int n = static_cast<int>(ReadInt(root["agents"], "agents", 2, limits.max_agents));
  return ReadGraph(root["edges"], "edges", n, undirected);
}

// "kept", "degree", or one {"edge", "weight"} per edge of the graph.
void ReadWeights(const json& w, Scenario& s) {
  if (w == "kept") {
    s.weights = WeightPolicy::kKept;
    return;
  }
  if (w == "degree") {
    s.weights = WeightPolicy::kDegree;
    return;
  }
  if (!w.is_array()) {
    throw WrongType("weights", "\"kept\", \"degree\" or a list of {\"edge\", \"weight\"}",
                    Describe(w));
  }
  s.weights = WeightPolicy::kExplicit;
  std::vector<std::optional<Rational>> given(s.graph.num_edges());
  for (size_t k = 0; k < w.size(); ++k) {
    const std::string field = IndexField("weights", k);
    ReadObject(w[k], field, {"edge", "weight"}, {"edge", "weight"});
    const Edge e = ReadEdge(w[k]["edge"], field + ".edge", s.num_agents());
    const int index = s.graph.EdgeIndex(e.from, e.to);
    if (index < 0) throw InputError(field + ".edge", EdgeName(e) + " is not an edge of the graph");
    if (given[index]) throw InputError(field + ".edge", EdgeName(e) + " has two weights");
    given[index] = ReadRational(w[k]["weight"], field + ".weight");
  }
  for (int index = 0; index < s.graph.num_edges(); ++index) {
    if (!given[index]) {
      throw InputError("weights", "edge " + EdgeName(s.graph.edges()[index]) + " has no weight");
    }
    s.edge_weights.push_back(*given[index]);
  }
}

// x[-1], x[-2], ...: lists of numbers.
std::vector<std::vector<Rational>> ReadHistory(const json& h) {
  std::vector<std::vector<Rational>> out;
  ExpectArray(h, "history");
  for (size_t l = 0; l < h.size(); ++l)
    out.push_back(ReadRationals(h[l], IndexField("history", l)));
  return out;
}

// A list of distinct agent numbers 1..n (0-based, ascending).
std::vector<int> ReadAgentList(const json& v, const std::string& field, int n) {
  std::vector<int> out;
  ExpectArray(v, field);
  for (size_t q = 0; q < v.size(); ++q) {
    out.push_back(static_cast<int>(ReadInt(v[q], IndexField(field, q), 1, n)) - 1);
  }
  std::sort(out.begin(), out.end());
  if (std::adjacent_find(out.begin(), out.end()) != out.end()) {
    throw InputError(field, "lists an agent twice");
  }
  return out;
}

// The parameters of one strategy (docs/scenario-format.md lists them); the
// known keys depend on the strategy, "strategy" and "omit" are always known.
void ReadStrategyParameters(const json& v, const std::string& field, int n, MaliciousAgent& agent) {
  using S = MaliciousAgent::Strategy;
  switch (agent.strategy) {
    case S::kPositions:
      ReadObject(v, field, {"strategy", "positions", "omit"}, {"positions"});
      agent.positions = ReadRationals(v["positions"], field + ".positions");
      return;
    case S::kConstant:
      ReadObject(v, field, {"strategy", "value", "omit"}, {});
      if (v.contains("value")) agent.value = ReadRational(v["value"], field + ".value");
      return;
    case S::kRandom:
      ReadObject(v, field, {"strategy", "lo", "hi", "seed", "omit"}, {"lo", "hi"});
      agent.lo = ReadRational(v["lo"], field + ".lo");
      agent.hi = ReadRational(v["hi"], field + ".hi");
      if (agent.hi < agent.lo) {
        throw InputError(field + ".hi", fmt::format("{} is below lo = {}", FormatExact(agent.hi),
                                                    FormatExact(agent.lo)));
      }
      if (v.contains("seed")) {
        agent.seed = static_cast<uint64_t>(ReadInt(v["seed"], field + ".seed", 0, INT64_MAX));
      }
      return;
    case S::kNecessity:
      ReadObject(v, field, {"strategy", "omit"}, {});
      return;
    case S::kInsideTrim:
      ReadObject(v, field, {"strategy", "side", "targets", "omit"}, {});
      if (v.contains("side")) {
        agent.side = ReadChoice(v["side"], field + ".side", kSideNames);
      }
      if (v.contains("targets")) agent.targets = ReadAgentList(v["targets"], field + ".targets", n);
      return;
    case S::kTwoFaced:
      ReadObject(v, field, {"strategy", "up", "down", "omit"}, {});
      if (v.contains("up")) agent.up_targets = ReadAgentList(v["up"], field + ".up", n);
      if (v.contains("down")) agent.down_targets = ReadAgentList(v["down"], field + ".down", n);
      return;
    case S::kWorstCase:
      ReadObject(v, field, {"strategy", "objective", "horizon", "timing", "omit"}, {});
      if (v.contains("objective")) {
        agent.objective = ReadChoice(v["objective"], field + ".objective", kObjectiveNames);
      }
      if (v.contains("horizon")) {
        agent.horizon =
            static_cast<int>(ReadInt(v["horizon"], field + ".horizon", 1, kMaxAttackHorizon));
      }
      if (v.contains("timing")) {
        agent.adversarial_timing = ReadChoice(v["timing"], field + ".timing", kTimingNames);
      }
      return;
  }
}

// {"m": {"strategy": NAME, ...its parameters, "omit": [...]}}, sorted by
// agent. Without "strategy", the strategy is "positions".
std::vector<MaliciousAgent> ReadMalicious(const json& m, int n) {
  std::vector<MaliciousAgent> out;
  ExpectObject(m, "malicious");
  for (const auto& [key, value] : m.items()) {
    const std::string field = KeyField("malicious", key);
    MaliciousAgent agent;
    agent.agent = ReadAgentKey(key, field, n);
    ExpectObject(value, field);
    if (value.contains("strategy")) {
      agent.strategy = ReadChoice(value["strategy"], field + ".strategy", kStrategyNames);
    }
    ReadStrategyParameters(value, field, n, agent);
    if (value.contains("omit")) agent.omit_times = ReadTimes(value["omit"], field + ".omit");
    out.push_back(std::move(agent));
  }
  std::sort(out.begin(), out.end(),
            [](const MaliciousAgent& a, const MaliciousAgent& b) { return a.agent < b.agent; });
  return out;
}

// {"period": p, "offset": o} or {"times": [...]}, each with an optional
// "at_zero": false.
UpdateSchedule ReadSchedule(const json& v, const std::string& field) {
  ExpectObject(v, field);
  RejectUnknownKeys(v, field, {"period", "offset", "times", "at_zero"});
  UpdateSchedule s;
  if (v.contains("at_zero")) s.at_zero = ReadBool(v["at_zero"], field + ".at_zero");
  if (v.contains("times")) {
    if (v.contains("period") || v.contains("offset")) {
      throw InputError(field, "give either \"times\" or \"period\"/\"offset\", not both");
    }
    s.kind = UpdateSchedule::Kind::kTimes;
    s.times = ReadTimes(v["times"], field + ".times");
    return s;
  }
  if (!v.contains("period")) throw InputError(field, "needs \"period\" or \"times\"");
  s.kind = UpdateSchedule::Kind::kPeriodic;
  s.period = ReadInt(v["period"], field + ".period", 1, INT64_MAX);
  s.offset = v.contains("offset") ? ReadInt(v["offset"], field + ".offset", 0, s.period - 1) : 0;
  return s;
}

// {"i": schedule}; unlisted agents update at every step.
std::vector<UpdateSchedule> ReadUpdates(const json& u, int n) {
  std::vector<UpdateSchedule> out(n);
  ExpectObject(u, "updates");
  for (const auto& [key, value] : u.items()) {
    const std::string field = KeyField("updates", key);
    out[ReadAgentKey(key, field, n)] = ReadSchedule(value, field);
  }
  return out;
}

// [{"edge": [j, i], "delay": d or [d0, d1, ...]}], one entry per edge of
// the graph at most, sorted by edge.
std::vector<EdgeDelay> ReadDelays(const json& d, const Digraph& graph) {
  std::vector<EdgeDelay> out;
  ExpectArray(d, "delays");
  std::set<Edge> seen;
  for (size_t k = 0; k < d.size(); ++k) {
    const std::string field = IndexField("delays", k);
    ReadObject(d[k], field, {"edge", "delay"}, {"edge", "delay"});
    EdgeDelay delay;
    delay.edge = ReadEdge(d[k]["edge"], field + ".edge", graph.num_agents());
    if (!graph.HasEdge(delay.edge.from, delay.edge.to)) {
      throw InputError(field + ".edge", EdgeName(delay.edge) + " is not an edge of the graph");
    }
    if (!seen.insert(delay.edge).second) {
      throw InputError(field + ".edge", EdgeName(delay.edge) + " has two delay entries");
    }
    const json& value = d[k]["delay"];
    if (value.is_array()) {
      if (value.empty()) throw InputError(field + ".delay", "the list of delays is empty");
      for (size_t t = 0; t < value.size(); ++t) {
        delay.delays.push_back(ReadInt(value[t], IndexField(field + ".delay", t)));
      }
    } else {
      delay.delays.push_back(ReadInt(value, field + ".delay"));
    }
    out.push_back(std::move(delay));
  }
  std::sort(out.begin(), out.end(),
            [](const EdgeDelay& a, const EdgeDelay& b) { return a.edge < b.edge; });
  return out;
}

// [{"from": k, "edges": [...]}], each piece's edges read like "edges".
std::vector<EdgeSetPiece> ReadEdgeSets(const json& e, int n, bool undirected) {
  std::vector<EdgeSetPiece> out;
  ExpectArray(e, "edge_sets");
  for (size_t k = 0; k < e.size(); ++k) {
    const std::string field = IndexField("edge_sets", k);
    ReadObject(e[k], field, {"from", "edges"}, {"from", "edges"});
    out.push_back({ReadInt(e[k]["from"], field + ".from", 0, INT64_MAX),
                   ReadGraph(e[k]["edges"], field + ".edges", n, undirected)});
  }
  return out;
}

// The object itself, its keys, and the keys it must have.
void ReadTopLevelKeys(const json& root, std::string_view source) {
  ExpectObject(root, std::string(source));
  RejectUnknownKeys(root, "",
                    {"description",
                     "graph",
                     "agents",
                     "edges",
                     "undirected",
                     "T",
                     "alpha",
                     "f",
                     "model",
                     "algorithm",
                     "weights",
                     "x0",
                     "v0",
                     "delta",
                     "history",
                     "malicious",
                     "updates",
                     "delays",
                     "tau",
                     "steps",
                     "edge_sets",
                     "edge_set_period",
                     "allow_alpha_T_violation"});
  if (root.contains("graph")) {
    if (root.contains("agents") || root.contains("edges")) {
      throw InputError("graph",
                       "give either a generated \"graph\" or \"agents\" and \"edges\", not both");
    }
    RequireKeys(root, "", {"T", "alpha", "f", "x0", "v0"});
  } else {
    RequireKeys(root, "", {"agents", "edges", "T", "alpha", "f", "x0", "v0"});
  }
}

// T, alpha, f, the malicious model and the algorithm.
void ReadLaw(const json& root, Scenario& s) {
  s.T = ReadRational(root["T"], "T");
  s.alpha = ReadRational(root["alpha"], "alpha");
  s.f = static_cast<int>(ReadInt(root["f"], "f", INT32_MIN, INT32_MAX));
  if (root.contains("model")) {
    s.model = ReadChoice(root["model"], "model", kMaliciousModelNames);
  }
  if (root.contains("algorithm")) {
    s.algorithm = ReadChoice(root["algorithm"], "algorithm", kAlgorithmNames);
  }
}

}  // namespace

Scenario ParseScenario(std::string_view text, std::string_view source,
                       const ScenarioLimits& limits) {
  const Activity activity("reading the scenario");
  const json root = internal::ParseExactJson(text, source);
  ReadTopLevelKeys(root, source);
  // Free text, not kept; anything but a string is refused.
  if (root.contains("description")) ReadString(root["description"], "description");
  Scenario s;
  const bool undirected = root.contains("undirected") && ReadBool(root["undirected"], "undirected");
  s.graph = ReadGraphSection(root, undirected, limits);
  const int n = s.graph.num_agents();
  ReadLaw(root, s);
  if (root.contains("weights")) ReadWeights(root["weights"], s);
  s.x0 = ReadValues(root["x0"], "x0", n);
  s.v0 = ReadValues(root["v0"], "v0", n);
  s.delta = root.contains("delta") ? ReadValues(root["delta"], "delta", n)
                                   : std::vector<Rational>(n, Rational(0));
  s.tau = root.contains("tau") ? ReadInt(root["tau"], "tau") : 0;
  s.steps =
      root.contains("steps") ? ReadInt(root["steps"], "steps", INT64_MIN + 1) : kStepsNotGiven;
  if (root.contains("history")) s.history = ReadHistory(root["history"]);
  if (root.contains("malicious")) s.malicious = ReadMalicious(root["malicious"], n);
  s.updates =
      root.contains("updates") ? ReadUpdates(root["updates"], n) : std::vector<UpdateSchedule>(n);
  if (root.contains("delays")) s.delays = ReadDelays(root["delays"], s.graph);
  if (root.contains("edge_sets")) s.edge_sets = ReadEdgeSets(root["edge_sets"], n, undirected);
  if (root.contains("edge_set_period")) {
    s.edge_set_period = ReadInt(root["edge_set_period"], "edge_set_period", 1, INT64_MAX);
  }
  s.allow_alpha_T_violation = root.contains("allow_alpha_T_violation") &&
                              ReadBool(root["allow_alpha_T_violation"], "allow_alpha_T_violation");
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  const Activity activity("reading the scenario");
  return ParseScenario(ReadTextFile(path), path);
}

}  // namespace dpmsr
