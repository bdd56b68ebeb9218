#include "model/scenario_json.h"

#include "model/graph_generator.h"
#include "model/random.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace dpmsr {
namespace {

using nlohmann::json;

// Builds a json DOM from SAX events, keeping the text of every non-integer
// number (JSON floats become strings holding their lexeme, so "0.3" and 0.3
// are both read exactly later) and refusing duplicate keys, which the
// standard DOM parser would silently overwrite.
class ExactDomBuilder {
 public:
  explicit ExactDomBuilder(std::string_view source) : source_(source) {}

  bool null() { return Put(json(nullptr)); }
  bool boolean(bool b) { return Put(json(b)); }
  bool number_integer(json::number_integer_t v) { return Put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return Put(json(v)); }
  bool number_float(json::number_float_t, const json::string_t& lexeme) {
    return Put(json(lexeme));
  }
  bool string(json::string_t& s) { return Put(json(s)); }
  bool binary(json::binary_t&) { return Put(json(nullptr)); }
  bool start_object(std::size_t) {
    names_.push_back(NextName());
    Put(json::object());
    stack_.push_back(last_);
    keys_.emplace_back();
    return true;
  }
  bool key(json::string_t& k) {
    if (!keys_.back().insert(k).second) {
      const std::string path = Path();
      throw InputError(path.empty() ? k : path + "." + k, "the key appears twice in one object");
    }
    pending_key_ = k;
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    keys_.pop_back();
    names_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    names_.push_back(NextName());
    Put(json::array());
    stack_.push_back(last_);
    keys_.emplace_back();
    return true;
  }
  bool end_array() { return end_object(); }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) {
    const std::string what = ex.what();
    throw InputError(
        std::string(source_),
        fmt::format("invalid JSON near byte {}: {}{}", position, what,
                    what.find("overflow") != std::string::npos
                        ? " (write numbers beyond the double range as strings, e.g. \"1e400\")"
                        : ""));
  }

  json Take() { return std::move(root_); }

 private:
  bool Put(json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      last_ = &root_;
    } else if (stack_.back()->is_array()) {
      stack_.back()->push_back(std::move(value));
      last_ = &stack_.back()->back();
    } else {
      last_ = &(*stack_.back())[pending_key_];
      *last_ = std::move(value);
    }
    return true;
  }
  // The name of a container about to start: its key, or [index] in a list.
  std::string NextName() const {
    if (stack_.empty()) return "";
    if (stack_.back()->is_array()) return fmt::format("[{}]", stack_.back()->size());
    return pending_key_;
  }
  // The open containers as a field name, e.g. malicious.1 or delays[0].
  std::string Path() const {
    std::string out;
    for (const std::string& name : names_) {
      if (!out.empty() && !name.empty() && name.front() != '[') out += ".";
      out += name;
    }
    return out;
  }

  std::string_view source_;
  json root_;
  json* last_ = nullptr;
  std::vector<json*> stack_;
  std::vector<std::set<std::string>> keys_;
  std::vector<std::string> names_;  // parallel to stack_
  std::string pending_key_;
};

std::string Describe(const json& v) {
  std::string text = v.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

Rational ReadRational(const json& v, const std::string& field) {
  if (v.is_number_integer()) {
    return v.is_number_unsigned() ? Rational(v.get<uint64_t>()) : Rational(v.get<int64_t>());
  }
  if (v.is_string()) {
    try {
      return ParseRational(v.get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw InputError(field, e.what());
    }
  }
  throw InputError(field, fmt::format("expected a number, got {}", Describe(v)));
}

int64_t ReadInt(const json& v, const std::string& field, int64_t lo, int64_t hi) {
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<uint64_t>() > INT64_MAX)) {
    throw InputError(field, fmt::format("expected an integer, got {}", Describe(v)));
  }
  const int64_t value = v.get<int64_t>();
  if (value < lo || value > hi) {
    throw InputError(field, fmt::format("{} is outside [{}, {}]", value, lo, hi));
  }
  return value;
}

bool ReadBool(const json& v, const std::string& field) {
  if (!v.is_boolean())
    throw InputError(field, fmt::format("expected true or false, got {}", Describe(v)));
  return v.get<bool>();
}

// One of the named string values of an enumeration.
template <typename E>
E ReadChoice(const json& v, const std::string& field,
             std::initializer_list<std::pair<const char*, E>> choices) {
  std::string names;
  for (const auto& [name, value] : choices) {
    if (v.is_string() && v.get<std::string>() == name) return value;
    names += fmt::format("{}\"{}\"", names.empty() ? "" : " or ", name);
  }
  throw InputError(field, fmt::format("expected {}, got {}", names, Describe(v)));
}

const json& ExpectArray(const json& v, const std::string& field) {
  if (!v.is_array()) throw InputError(field, fmt::format("expected a list, got {}", Describe(v)));
  return v;
}

const json& ExpectObject(const json& v, const std::string& field) {
  if (!v.is_object()) {
    throw InputError(field, fmt::format("expected an object, got {}", Describe(v)));
  }
  return v;
}

void RejectUnknownKeys(const json& object, const std::string& field,
                       std::initializer_list<const char*> known) {
  for (const auto& [key, value] : object.items()) {
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      std::string list;
      for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
      throw InputError(field.empty() ? key : field + "." + key,
                       fmt::format("unknown key (known keys: {})", list));
    }
  }
}

std::vector<Rational> ReadRationals(const json& v, const std::string& field) {
  std::vector<Rational> out;
  ExpectArray(v, field);
  for (size_t k = 0; k < v.size(); ++k) {
    out.push_back(ReadRational(v[k], fmt::format("{}[{}]", field, k)));
  }
  return out;
}

// Resolution of the "uniform" value generator: values are lo + (hi - lo) m /
// 2^20 with m uniform in 0..2^20, exact rationals (dyadic when lo and hi are,
// so both engines start from identical states).
constexpr int kUniformBits = 20;

// x0, v0 or delta: a list of n numbers, or a generator
// {"generator": "constant", "value": c} or
// {"generator": "uniform", "lo": a, "hi": b, "seed": s} (seed >= 0).
std::vector<Rational> ReadValues(const json& v, const std::string& field, int n) {
  if (!v.is_object()) return ReadRationals(v, field);
  const std::string kind = v.contains("generator") && v["generator"].is_string()
                               ? v["generator"].get<std::string>()
                               : "";
  if (kind == "constant") {
    RejectUnknownKeys(v, field, {"generator", "value"});
    if (!v.contains("value")) throw InputError(field + ".value", "missing (required)");
    return std::vector<Rational>(n, ReadRational(v["value"], field + ".value"));
  }
  if (kind == "uniform") {
    RejectUnknownKeys(v, field, {"generator", "lo", "hi", "seed"});
    for (const char* key : {"lo", "hi"}) {
      if (!v.contains(key)) throw InputError(field + "." + key, "missing (required)");
    }
    const Rational lo = ReadRational(v["lo"], field + ".lo");
    const Rational hi = ReadRational(v["hi"], field + ".hi");
    if (hi < lo)
      throw InputError(field + ".hi",
                       fmt::format("{} is below lo = {}", FormatExact(hi), FormatExact(lo)));
    const int64_t seed = v.contains("seed") ? ReadInt(v["seed"], field + ".seed", 0, INT64_MAX) : 0;
    Random rng(static_cast<uint64_t>(seed));
    const Rational step = (hi - lo) / Rational(BigInt(1) << kUniformBits);
    std::vector<Rational> out(n);
    for (Rational& x : out) x = lo + step * Rational(rng.Below((uint64_t{1} << kUniformBits) + 1));
    return out;
  }
  throw InputError(
      field + ".generator",
      fmt::format("expected a list of numbers or a generator \"constant\" or \"uniform\", got {}",
                  Describe(v)));
}

std::vector<int64_t> ReadTimes(const json& v, const std::string& field) {
  std::vector<int64_t> out;
  ExpectArray(v, field);
  for (size_t k = 0; k < v.size(); ++k) {
    out.push_back(ReadInt(v[k], fmt::format("{}[{}]", field, k), 0, INT64_MAX));
    if (k > 0 && out[k] <= out[k - 1]) {
      throw InputError(fmt::format("{}[{}]", field, k), "times must be strictly increasing");
    }
  }
  return out;
}

// An agent number 1..n, given as a JSON integer or as an object key.
int ReadAgentKey(const std::string& key, const std::string& field, int n) {
  int64_t value = -1;
  if (!key.empty() && key.size() < 10 && key[0] != '0' &&
      std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    value = std::stoll(key);
  }
  if (value < 1 || value > n) {
    throw InputError(field, fmt::format("\"{}\" is not an agent number in 1..{}", key, n));
  }
  return static_cast<int>(value - 1);
}

Edge ReadEdge(const json& v, const std::string& field, int n) {
  if (!v.is_array() || v.size() != 2) {
    throw InputError(field, fmt::format("expected an edge [j, i], got {}", Describe(v)));
  }
  const int64_t j = ReadInt(v[0], field + "[0]", INT64_MIN, INT64_MAX);
  const int64_t i = ReadInt(v[1], field + "[1]", INT64_MIN, INT64_MAX);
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
    const Edge e = ReadEdge(v[k], fmt::format("{}[{}]", field, k), n);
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

UpdateSchedule ReadSchedule(const json& v, const std::string& field) {
  ExpectObject(v, field);
  RejectUnknownKeys(v, field, {"period", "offset", "times"});
  UpdateSchedule s;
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

}  // namespace

Scenario ParseScenario(std::string_view text, std::string_view source) {
  ExactDomBuilder builder(source);
  json::sax_parse(text.begin(), text.end(), &builder);
  const json root = builder.Take();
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
  const bool generated = root.contains("graph");
  if (generated && (root.contains("agents") || root.contains("edges"))) {
    throw InputError("graph",
                     "give either a generated \"graph\" or \"agents\" and \"edges\", not both");
  }
  for (const char* required : {"agents", "edges", "T", "alpha", "f", "x0", "v0"}) {
    if (generated && (std::string(required) == "agents" || std::string(required) == "edges"))
      continue;
    if (!root.contains(required)) throw InputError(required, "missing (required)");
  }
  Scenario s;
  const bool undirected = root.contains("undirected") && ReadBool(root["undirected"], "undirected");
  if (generated) {
    s.graph = GenerateGraph(ParseGraphGenerator(root["graph"]));
    if (undirected) s.graph = s.graph.Symmetrized();
  } else {
    s.graph =
        ReadGraph(root["edges"], "edges",
                  static_cast<int>(ReadInt(root["agents"], "agents", 2, 100000000)), undirected);
  }
  const int n = s.graph.num_agents();
  s.T = ReadRational(root["T"], "T");
  s.alpha = ReadRational(root["alpha"], "alpha");
  s.f = static_cast<int>(ReadInt(root["f"], "f", INT32_MIN, INT32_MAX));
  if (root.contains("model")) {
    s.model = ReadChoice<MaliciousModel>(
        root["model"], "model",
        {{"f-total", MaliciousModel::kFTotal}, {"f-local", MaliciousModel::kFLocal}});
  }
  if (root.contains("algorithm")) {
    s.algorithm = ReadChoice<Algorithm>(
        root["algorithm"], "algorithm",
        {{"dp-msr", Algorithm::kDpMsr}, {"conventional", Algorithm::kConventional}});
  }
  if (root.contains("weights")) {
    const json& w = root["weights"];
    if (w == "kept") {
      s.weights = WeightPolicy::kKept;
    } else if (w == "degree") {
      s.weights = WeightPolicy::kDegree;
    } else if (w.is_array()) {
      s.weights = WeightPolicy::kExplicit;
      std::vector<std::optional<Rational>> given(s.graph.num_edges());
      for (size_t k = 0; k < w.size(); ++k) {
        const std::string field = fmt::format("weights[{}]", k);
        ExpectObject(w[k], field);
        RejectUnknownKeys(w[k], field, {"edge", "weight"});
        if (!w[k].contains("edge") || !w[k].contains("weight")) {
          throw InputError(field, "needs \"edge\" and \"weight\"");
        }
        const Edge e = ReadEdge(w[k]["edge"], field + ".edge", n);
        const int index = s.graph.EdgeIndex(e.from, e.to);
        if (index < 0)
          throw InputError(field + ".edge", EdgeName(e) + " is not an edge of the graph");
        if (given[index]) throw InputError(field + ".edge", EdgeName(e) + " has two weights");
        given[index] = ReadRational(w[k]["weight"], field + ".weight");
      }
      for (int index = 0; index < s.graph.num_edges(); ++index) {
        if (!given[index]) {
          throw InputError("weights",
                           "edge " + EdgeName(s.graph.edges()[index]) + " has no weight");
        }
        s.edge_weights.push_back(*given[index]);
      }
    } else {
      throw InputError(
          "weights",
          fmt::format("expected \"kept\", \"degree\" or a list of {{\"edge\", \"weight\"}}, got {}",
                      Describe(w)));
    }
  }
  s.x0 = ReadValues(root["x0"], "x0", n);
  s.v0 = ReadValues(root["v0"], "v0", n);
  s.delta = root.contains("delta") ? ReadValues(root["delta"], "delta", n)
                                   : std::vector<Rational>(n, Rational(0));
  s.tau = root.contains("tau") ? ReadInt(root["tau"], "tau", INT64_MIN, INT64_MAX) : 0;
  s.steps = root.contains("steps") ? ReadInt(root["steps"], "steps", INT64_MIN + 1, INT64_MAX)
                                   : kStepsNotGiven;
  if (root.contains("history")) {
    const json& h = ExpectArray(root["history"], "history");
    for (size_t l = 0; l < h.size(); ++l) {
      s.history.push_back(ReadRationals(h[l], fmt::format("history[{}]", l)));
    }
  }
  if (root.contains("malicious")) {
    const json& m = ExpectObject(root["malicious"], "malicious");
    for (const auto& [key, value] : m.items()) {
      const std::string field = "malicious." + key;
      MaliciousAgent agent;
      agent.agent = ReadAgentKey(key, field, n);
      ExpectObject(value, field);
      RejectUnknownKeys(value, field, {"strategy", "positions", "omit"});
      if (value.contains("strategy") && value["strategy"] != "positions") {
        throw InputError(
            field + ".strategy",
            fmt::format("unknown strategy {} (known: \"positions\")", Describe(value["strategy"])));
      }
      if (!value.contains("positions")) throw InputError(field, "needs \"positions\"");
      agent.positions = ReadRationals(value["positions"], field + ".positions");
      if (value.contains("omit")) agent.omit_times = ReadTimes(value["omit"], field + ".omit");
      s.malicious.push_back(std::move(agent));
    }
    std::sort(s.malicious.begin(), s.malicious.end(),
              [](const MaliciousAgent& a, const MaliciousAgent& b) { return a.agent < b.agent; });
  }
  s.updates.assign(n, UpdateSchedule{});
  if (root.contains("updates")) {
    const json& u = ExpectObject(root["updates"], "updates");
    for (const auto& [key, value] : u.items()) {
      const std::string field = "updates." + key;
      s.updates[ReadAgentKey(key, field, n)] = ReadSchedule(value, field);
    }
  }
  if (root.contains("delays")) {
    const json& d = ExpectArray(root["delays"], "delays");
    std::set<Edge> seen;
    for (size_t k = 0; k < d.size(); ++k) {
      const std::string field = fmt::format("delays[{}]", k);
      ExpectObject(d[k], field);
      RejectUnknownKeys(d[k], field, {"edge", "delay"});
      if (!d[k].contains("edge") || !d[k].contains("delay")) {
        throw InputError(field, "needs \"edge\" and \"delay\"");
      }
      EdgeDelay delay;
      delay.edge = ReadEdge(d[k]["edge"], field + ".edge", n);
      if (!s.graph.HasEdge(delay.edge.from, delay.edge.to)) {
        throw InputError(field + ".edge", EdgeName(delay.edge) + " is not an edge of the graph");
      }
      if (!seen.insert(delay.edge).second) {
        throw InputError(field + ".edge", EdgeName(delay.edge) + " has two delay entries");
      }
      const json& value = d[k]["delay"];
      if (value.is_array()) {
        if (value.empty()) throw InputError(field + ".delay", "the list of delays is empty");
        for (size_t t = 0; t < value.size(); ++t) {
          delay.delays.push_back(
              ReadInt(value[t], fmt::format("{}.delay[{}]", field, t), INT64_MIN, INT64_MAX));
        }
      } else {
        delay.delays.push_back(ReadInt(value, field + ".delay", INT64_MIN, INT64_MAX));
      }
      s.delays.push_back(std::move(delay));
    }
    std::sort(s.delays.begin(), s.delays.end(),
              [](const EdgeDelay& a, const EdgeDelay& b) { return a.edge < b.edge; });
  }
  if (root.contains("edge_sets")) {
    const json& e = ExpectArray(root["edge_sets"], "edge_sets");
    for (size_t k = 0; k < e.size(); ++k) {
      const std::string field = fmt::format("edge_sets[{}]", k);
      ExpectObject(e[k], field);
      RejectUnknownKeys(e[k], field, {"from", "edges"});
      if (!e[k].contains("from") || !e[k].contains("edges")) {
        throw InputError(field, "needs \"from\" and \"edges\"");
      }
      s.edge_sets.push_back({ReadInt(e[k]["from"], field + ".from", 0, INT64_MAX),
                             ReadGraph(e[k]["edges"], field + ".edges", n, undirected)});
    }
  }
  if (root.contains("edge_set_period")) {
    s.edge_set_period = ReadInt(root["edge_set_period"], "edge_set_period", 1, INT64_MAX);
  }
  s.allow_alpha_T_violation = root.contains("allow_alpha_T_violation") &&
                              ReadBool(root["allow_alpha_T_violation"], "allow_alpha_T_violation");
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the scenario file");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return ParseScenario(text, path);
}

std::string ToJson(const Scenario& s) {
  json out = json::object();
  out["agents"] = s.num_agents();
  out["edges"] = EdgesJson(s.graph);
  out["T"] = RationalJson(s.T);
  out["alpha"] = RationalJson(s.alpha);
  out["f"] = s.f;
  out["model"] = s.model == MaliciousModel::kFTotal ? "f-total" : "f-local";
  out["algorithm"] = s.algorithm == Algorithm::kDpMsr ? "dp-msr" : "conventional";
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
      json a = {{"positions", RationalsJson(agent.positions)}};
      if (!agent.omit_times.empty()) a["omit"] = agent.omit_times;
      m[std::to_string(agent.agent + 1)] = a;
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
