// The C++ extension `dpmsr._dpmsr` of the Python module `dpmsr`
// (docs/python.md): scenarios, the runs of both engines into NumPy arrays,
// exact (r,s)-robustness with re-checked certificates and proofs, the
// adversaries of `dpmsr attack` and the checks of `dpmsr verify`, on the
// libraries the CLI uses. The package's Python part (dpmsr/__init__.py)
// converts NetworkX graphs, node labels and Fractions and builds the result
// classes from the plain values returned here.
//
// Graphs cross as (n, edges): edges a list of 0-based (j, i), agent i
// receiving agent j (the paper's edge (j,i)). Exact numbers cross as their
// FormatExact text ("p/q" or "p"), which fractions.Fraction reads exactly.
//
// Errors: InputError becomes dpmsr.InputError (a ValueError) with the CLI's
// "FIELD: what is wrong" text. Long calls release the GIL; while one runs,
// SIGINT is recorded for the libraries' interrupt polling
// (model/interrupt.h) and passed on to the interpreter's handler, so the
// call stops at its next poll (a step, a search's check, a graph) and
// raises KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "adversaries/attack.h"
#include "claims/embedded_data.h"
#include "model/digraph.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/rational.h"
#include "model/resource_limits.h"
#include "model/scenario.h"
#include "model/scenario_json.h"
#include "model/text_file.h"
#include "model/validation.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"
#include "robustness/sufficient_conditions.h"
#include "simulation/simulation.h"
#include "trajectory/selection.h"
#include "verification/verify.h"

namespace py = pybind11;

namespace dpmsr {
namespace {

// ---- Interrupts ----------------------------------------------------------

// While at least one InterruptScope lives, SIGINT goes to ChainSigint: it
// records the signal for the libraries' polls and calls the handler that
// was installed before (the interpreter's, which marks the signal for
// PyErr_CheckSignals). The last scope to end restores that handler.
std::mutex scope_mutex;
int scope_depth = 0;
struct sigaction previous_sigint;

extern "C" void ChainSigint(int signal) {
  RecordInterrupt(signal);
  if ((previous_sigint.sa_flags & SA_SIGINFO) == 0 && previous_sigint.sa_handler != SIG_DFL &&
      previous_sigint.sa_handler != SIG_IGN) {
    previous_sigint.sa_handler(signal);
  }
}

class InterruptScope {
 public:
  InterruptScope() {
    std::lock_guard lock(scope_mutex);
    if (scope_depth++ > 0) return;
    ClearInterrupt();
    struct sigaction chained = {};
    chained.sa_handler = ChainSigint;
    sigemptyset(&chained.sa_mask);
    sigaction(SIGINT, &chained, &previous_sigint);
  }
  ~InterruptScope() {
    std::lock_guard lock(scope_mutex);
    if (--scope_depth > 0) return;
    sigaction(SIGINT, &previous_sigint, nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// Raises the interpreter's reaction to the SIGINT the call stopped at
// (KeyboardInterrupt, unless a handler of the program's own does
// otherwise), else KeyboardInterrupt(`where`). Call with the GIL held.
[[noreturn]] void RaiseInterrupt(const std::string& where) {
  ClearInterrupt();
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  PyErr_SetString(PyExc_KeyboardInterrupt, where.c_str());
  throw py::error_already_set();
}

// Runs `work` without the GIL, SIGINT recorded for its polls; a call it
// stopped by Interrupted, or that returned after a SIGINT (a search that
// gives its bounds), raises KeyboardInterrupt.
template <typename Work>
auto Interruptible(Work&& work) -> decltype(work()) {
  std::optional<decltype(work())> result;
  std::string interrupted;
  {
    InterruptScope scope;
    py::gil_scoped_release release;
    try {
      result.emplace(work());
      if (const int signal = InterruptSignal(); signal != 0) {
        interrupted = fmt::format("interrupted by {}", SignalName(signal));
      }
    } catch (const Interrupted& e) {
      interrupted = e.what();
    }
  }
  if (!interrupted.empty()) RaiseInterrupt(interrupted);
  return std::move(*result);
}

// ---- Conversions ---------------------------------------------------------

std::string Exact(const Rational& value) { return FormatExact(value); }

Digraph MakeGraph(int n, const std::vector<std::pair<int, int>>& edges) {
  if (n < 1) throw InputError("graph", fmt::format("needs at least one agent, got {}", n));
  std::vector<Edge> list;
  list.reserve(edges.size());
  for (const auto& [j, i] : edges) list.push_back({j, i});
  return Digraph(n, std::move(list));
}

std::vector<std::pair<int, int>> EdgesOf(const Digraph& g) {
  std::vector<std::pair<int, int>> out;
  out.reserve(g.num_edges());
  for (const Edge& e : g.edges()) out.emplace_back(e.from, e.to);
  return out;
}

// A scenario as read, with its text and name (the HDF5 output and the
// adaptive strategies' freezing read them as the CLI does).
struct PyScenario {
  Scenario scenario;
  std::string text;
  std::string name;
};

PyScenario ScenarioFromText(std::string text, std::string name) {
  Scenario s = ParseScenario(text, name);
  return {std::move(s), std::move(text), std::move(name)};
}

PyScenario ScenarioFromFile(const std::string& path) {
  return ScenarioFromText(ReadTextFile(path), path);
}

PyScenario Example(const std::string& name) {
  for (const EmbeddedExample& e : EmbeddedExamples()) {
    if (e.name == name) return ScenarioFromText(std::string(e.json), std::string(e.name));
  }
  std::string names;
  for (const EmbeddedExample& e : EmbeddedExamples()) names += " " + std::string(e.name);
  throw InputError("example", fmt::format("unknown example \"{}\" (known:{})", name, names));
}

std::vector<std::string> ExampleNames() {
  std::vector<std::string> out;
  for (const EmbeddedExample& e : EmbeddedExamples()) out.emplace_back(e.name);
  return out;
}

py::dict ScenarioInfo(const PyScenario& p) {
  const Scenario& s = p.scenario;
  py::dict d;
  d["agents"] = s.num_agents();
  d["edges"] = EdgesOf(s.graph);
  d["T"] = Exact(s.T);
  d["alpha"] = Exact(s.alpha);
  d["f"] = s.f;
  d["steps"] = s.steps == kStepsNotGiven ? py::object(py::none()) : py::int_(s.steps);
  d["tau"] = s.tau;
  std::vector<int> malicious;
  for (const MaliciousAgent& m : s.malicious) malicious.push_back(m.agent);
  d["malicious"] = malicious;
  d["name"] = p.name;
  return d;
}

// ---- simulate ------------------------------------------------------------

// Runs the scenario as `dpmsr simulate` does, into NumPy arrays of the
// written steps x the selected agents. `agents` are 0-based (empty: all).
py::dict SimulateScenario(const PyScenario& p, const std::string& engine_name,
                          std::optional<int64_t> steps, int64_t every,
                          std::optional<std::vector<int>> agents, bool exact_values) {
  const EngineKind engine = ParseChoice("engine", engine_name, kEngineNames);
  if (every < 1 || every > kMaxAgentSteps) {
    throw InputError("every", fmt::format("must be in [1, {}], got {}", kMaxAgentSteps, every));
  }
  if (exact_values && engine != EngineKind::kExact) {
    throw InputError("exact", "needs engine=\"exact\"");
  }
  Scenario scenario = p.scenario;
  if (steps) scenario.steps = *steps;
  Validate(scenario);
  RequireSimulationMemory(scenario, engine);
  std::vector<std::string> warnings = ModelWarnings(scenario);
  for (std::string& w : UselessValueWarnings(scenario)) warnings.push_back(std::move(w));

  SimulationOutputs out;
  out.selection.steps = scenario.steps;
  out.selection.every = every;
  if (agents) {
    std::vector<int> sorted = *agents;
    std::sort(sorted.begin(), sorted.end());
    for (size_t a = 0; a < sorted.size(); ++a) {
      if (sorted[a] < 0 || sorted[a] >= scenario.num_agents()) {
        throw OutOfRange("agents", fmt::format("agent {}", sorted[a] + 1), 1,
                         scenario.num_agents());
      }
      if (a > 0 && sorted[a] == sorted[a - 1]) {
        throw InputError("agents", fmt::format("agent {} is listed twice", sorted[a] + 1));
      }
    }
    out.selection.agents = std::move(sorted);
  } else {
    out.selection.agents = AllAgents(scenario.num_agents());
  }
  const int64_t rows = out.selection.NumWrittenSteps();
  const auto width = static_cast<int64_t>(out.selection.agents.size());
  RequireMemory(
      "steps", fmt::format("the arrays x and v of {} written steps of {} agents", rows, width),
      rows > INT64_MAX / 16 / std::max<int64_t>(width, 1) ? INT64_MAX : rows * width * 16);
  py::array_t<double> x({rows, width});
  py::array_t<double> v({rows, width});
  if (rows * width > 0) {
    out.x = std::span<double>(x.mutable_data(), rows * width);
    out.v = std::span<double>(v.mutable_data(), rows * width);
  }
  std::vector<Rational> exact_x, exact_v;
  if (exact_values) {
    out.exact_x = &exact_x;
    out.exact_v = &exact_v;
  }
  const ScenarioSource source{p.text, p.name};
  SimulationOptions options;
  options.engine = engine;
  options.report = false;
  const SimulationSummary summary =
      Interruptible([&] { return Simulate(std::move(scenario), source, options, out); });

  py::dict d;
  d["x"] = x;
  d["v"] = v;
  d["k"] = out.selection.WrittenSteps();
  d["agents"] = out.selection.agents;
  d["warnings"] = warnings;
  d["asynchronous"] = summary.asynchronous;
  d["frozen"] = summary.frozen;
  d["safety_interval"] = std::pair(Exact(summary.safe_lo), Exact(summary.safe_hi));
  d["inside"] = summary.inside;
  d["first_exit"] =
      summary.inside ? py::object(py::none())
                     : py::object(py::make_tuple(summary.first_exit_k, summary.first_exit_agent));
  d["final_range"] = std::pair(Exact(summary.final_lo), Exact(summary.final_hi));
  d["initial_range"] = std::pair(Exact(summary.initial_lo), Exact(summary.initial_hi));
  d["max_speed"] = Exact(summary.max_speed);
  d["agreed"] = summary.agreed();
  d["loop_seconds"] = summary.loop_seconds;
  if (exact_values) {
    std::vector<std::string> xs, vs;
    xs.reserve(exact_x.size());
    vs.reserve(exact_v.size());
    for (const Rational& r : exact_x) xs.push_back(Exact(r));
    for (const Rational& r : exact_v) vs.push_back(Exact(r));
    d["exact_x"] = xs;
    d["exact_v"] = vs;
  }
  return d;
}

// ---- robustness ----------------------------------------------------------

// The largest r asked: as `dpmsr robustness --r`.
constexpr int kMaxR = (kMaxSat + 1) / 2;
constexpr double kMaxTimeLimitSeconds = 1e7;

py::dict PairDict(const RobustnessPair& p) {
  py::dict d;
  d["r"] = p.r;
  d["S1"] = p.s1;
  d["S2"] = p.s2;
  d["X1"] = p.x1;
  d["X2"] = p.x2;
  return d;
}

py::dict ProofDict(const RobustnessProof& p) {
  py::dict d;
  d["condition"] = ProofKindName(p.kind);
  d["r"] = p.r;
  if (p.kind == RobustnessProof::Kind::kPercolatingSeed) d["seed"] = p.seed;
  return d;
}

// Every certificate and proof of an answer is re-checked by the
// independent checkers (robustness.h CheckCertificate,
// sufficient_conditions.h CheckRobustnessProof); a failure is a bug, never
// an answer.
void Recheck(const std::string& problem, const std::string& what) {
  if (!problem.empty()) {
    throw std::logic_error(fmt::format("the {} failed its re-check: {}", what, problem));
  }
}

RobustnessOptions MakeRobustnessOptions(const std::string& algorithm,
                                        std::optional<double> time_limit) {
  RobustnessOptions o;
  o.algorithm = ParseChoice("algorithm", algorithm, kRobustnessAlgorithmNames);
  o.stop_at_signal = true;
  if (time_limit) {
    if (!(*time_limit > 0 && *time_limit <= kMaxTimeLimitSeconds)) {
      throw InputError("time_limit", fmt::format("must be in (0, {}] seconds, got {}",
                                                 kMaxTimeLimitSeconds, *time_limit));
    }
    o.deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(*time_limit));
  }
  return o;
}

py::dict Robustness(int n, const std::vector<std::pair<int, int>>& edges, std::optional<int> r,
                    std::optional<int> s, const std::string& algorithm,
                    std::optional<double> time_limit) {
  const Digraph g = MakeGraph(n, edges);
  if (s && !r) throw InputError("s", "needs r");
  if (r && (*r < 1 || *r > kMaxR)) {
    throw InputError("r", fmt::format("must be in [1, {}], got {}", kMaxR, *r));
  }
  if (s && (*s < 1 || *s > n)) {
    throw InputError("s",
                     fmt::format("must be in [1, {}] (the agents of the graph), got {}", n, *s));
  }
  // The deadline starts at the call, as the CLI's at each graph.
  const auto start = std::chrono::steady_clock::now();
  RobustnessOptions options = MakeRobustnessOptions(algorithm, time_limit);
  py::dict d;
  d["agents"] = n;
  d["edges"] = g.num_edges();
  if (r) {
    const int sv = s.value_or(1);
    const RobustnessDecision dec = Interruptible([&] {
      const Activity activity("deciding robustness");
      return DecideRobustness(g, *r, sv, options);
    });
    d["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    d["r"] = *r;
    d["s"] = sv;
    d["robust"] = dec.verdict == Verdict::kUndecided ? py::object(py::none())
                                                     : py::bool_(dec.verdict == Verdict::kRobust);
    if (dec.certificate) {
      Recheck(CheckCertificate(g, *r, sv, *dec.certificate), "certificate");
      d["certificate"] = PairDict(*dec.certificate);
    }
    if (dec.proof) {
      Recheck(CheckRobustnessProof(g, *dec.proof), "proof");
      d["proofs"] = std::vector<py::dict>{ProofDict(*dec.proof)};
    }
    return d;
  }
  const RobustnessProfile p = Interruptible([&] {
    const Activity activity("computing the robustness profile");
    return ComputeProfile(g, options);
  });
  d["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  d["complete"] = p.complete();
  d["max_r_bounds"] = std::pair(p.max_r_lower, p.max_r_upper);
  d["s_lower"] = p.s_lower;
  d["s_upper"] = p.s_upper;
  py::dict witnesses;
  for (size_t i = 0; i < p.witness.size(); ++i) {
    if (!p.witness[i]) continue;
    const int rr = static_cast<int>(i) + 1;
    Recheck(CheckCertificate(g, rr, p.s_upper[i] + 1, *p.witness[i]), "certificate");
    witnesses[py::int_(rr)] = PairDict(*p.witness[i]);
  }
  d["certificates"] = witnesses;
  std::vector<py::dict> proofs;
  for (const RobustnessProof& proof : p.proofs) {
    Recheck(CheckRobustnessProof(g, proof), "proof");
    proofs.push_back(ProofDict(proof));
  }
  d["proofs"] = proofs;
  return d;
}

// The graphs of a file or text in a format ("scenario", "edgelist",
// "graph6", "digraph6"; None: guessed from the content), as (n, edges).
std::vector<std::pair<int, std::vector<std::pair<int, int>>>> ReadGraphText(
    const std::string& text, const std::string& source, std::optional<std::string> format,
    bool undirected) {
  const GraphFormat f = format ? ParseGraphFormat(*format) : GuessGraphFormat(text, source);
  if (undirected && f != GraphFormat::kEdgeList) {
    throw InputError("undirected", fmt::format("only for edge lists; {} is read as {}", source,
                                               GraphFormatName(f)));
  }
  std::vector<std::pair<int, std::vector<std::pair<int, int>>>> out;
  for (const Digraph& g : ReadGraphs(text, f, source, {undirected, nullptr})) {
    out.emplace_back(g.num_agents(), EdgesOf(g));
  }
  return out;
}

// ---- attack and verify ---------------------------------------------------

// The attack of `dpmsr attack` on the graph (n, edges) or on `scenario`;
// `malicious` is the --malicious list (1-based text) or empty.
py::dict AttackGraph(int n, const std::vector<std::pair<int, int>>& edges,
                     const PyScenario* scenario, const AttackOptions& options) {
  AttackStrategy(options);
  AttackInput input;
  if (scenario) {
    input.graph = scenario->scenario.graph;
    input.scenario = scenario->scenario;
  } else {
    input.graph = MakeGraph(n, edges);
  }
  const AttackPlan plan = PlanAttack(options, std::move(input));
  const AttackOutcome outcome = Interruptible([&] { return RunAttack(plan); });
  py::dict d;
  d["frozen"] = PyScenario{outcome.frozen, ToJson(outcome.frozen), "the frozen attack"};
  d["malicious"] = outcome.malicious;
  d["chosen_by"] = outcome.chosen_by;
  d["agents"] = outcome.scenario.num_agents();
  d["f"] = outcome.scenario.f;
  d["steps"] = outcome.scenario.steps;
  d["initial_spread"] = Exact(outcome.initial_spread);
  d["final_spread"] = Exact(outcome.final_spread);
  d["max_speed"] = Exact(outcome.max_speed);
  d["inside"] = outcome.inside;
  d["agreed"] = outcome.agreed();
  if (outcome.necessity) {
    d["certificate"] = PairDict(outcome.necessity->certificate);
    d["groups_frozen"] = outcome.groups_frozen;
    d["groups_at"] = std::pair(Exact(outcome.necessity->a), Exact(outcome.necessity->b));
  }
  return d;
}

py::dict VerifyGraph(int n, const std::vector<std::pair<int, int>>& edges,
                     const std::string& theorem, int f, int64_t steps, int64_t freeze_steps,
                     int tau_max, const std::string& arithmetic, const std::string& initial_states,
                     int random_states, int look_ahead, int64_t steps_per_tau) {
  const Digraph g = MakeGraph(n, edges);
  if (theorem != "sync" && theorem != "async") {
    throw InputError("theorem",
                     fmt::format("unknown value \"{}\" (known: sync, async)", Excerpt(theorem)));
  }
  VerifyOptions options;
  options.f = f;
  options.max_steps = steps;
  options.freeze_steps = freeze_steps;
  options.tau_max = tau_max;
  options.arithmetic = ParseChoice("arithmetic", arithmetic, kArithmeticNames);
  options.initial_states = ParseInitialStates(initial_states, "initial_states");
  CheckBounds("random_states", random_states, 0, kMaxRandomStates);
  options.random_states = random_states;
  CheckBounds("look_ahead", look_ahead, 1, kMaxLookAhead);
  options.look_ahead = look_ahead;
  CheckBounds("steps_per_tau", steps_per_tau, 0, kMaxStepsPerTau);
  options.steps_per_tau = steps_per_tau;
  if (f < 0 || f >= n) {
    throw InputError("f",
                     fmt::format("f = {} needs at least {} agents; the graph has {}", f, f + 1, n));
  }
  const auto start = std::chrono::steady_clock::now();
  const GraphVerdict v = Interruptible([&] {
    return theorem == "async" ? VerifyAsynchronous(g, options) : VerifySynchronous(g, options);
  });
  py::dict d;
  d["agents"] = n;
  d["class"] = GraphClassName(v.graph_class, f);
  d["checked"] = v.checked;
  d["runs"] = v.checks;
  d["runs_in_doubles"] = v.runs_in_doubles;
  d["runs_in_long_double"] = v.runs_in_long_double;
  d["runs_in_192_bits"] = v.runs_in_192_bits;
  d["runs_exact"] = v.runs_exact;
  d["holds"] = v.holds;
  d["violation"] = v.holds ? py::object(py::none()) : py::str(v.violation);
  const std::optional<Scenario>& frozen =
      v.counterexample ? v.counterexample : v.gap.counterexample;
  d["counterexample"] = frozen ? py::cast(PyScenario{*frozen, ToJson(*frozen), "counterexample"})
                               : py::object(py::none());
  if (v.gap.outcome != GapOutcome::kNotSearched) {
    py::dict gap;
    gap["outcome"] = GapOutcomeName(v.gap.outcome);
    gap["tau"] = v.gap.tau > 0 ? py::object(py::int_(v.gap.tau)) : py::object(py::none());
    gap["how"] = v.gap.how.empty() ? py::object(py::none()) : py::object(py::str(v.gap.how));
    d["gap"] = gap;
  }
  d["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

}  // namespace
}  // namespace dpmsr

PYBIND11_MODULE(_dpmsr, m) {
  using namespace dpmsr;
  m.doc() = "The C++ core of the dpmsr package; use the functions of dpmsr itself.";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
  py::class_<PyScenario>(m, "_Scenario")
      .def_static("from_text", &ScenarioFromText, py::arg("text"), py::arg("name"))
      .def_static("from_file", &ScenarioFromFile, py::arg("path"))
      .def_static("example", &Example, py::arg("name"))
      .def("to_json", [](const PyScenario& p) { return ToJson(p.scenario); })
      .def("info", &ScenarioInfo)
      .def("validate", [](const PyScenario& p) { Validate(p.scenario); });
  m.def("example_names", &ExampleNames);
  m.def("simulate", &SimulateScenario, py::arg("scenario"), py::arg("engine"), py::arg("steps"),
        py::arg("every"), py::arg("agents"), py::arg("exact"));
  m.def("robustness", &Robustness, py::arg("n"), py::arg("edges"), py::arg("r"), py::arg("s"),
        py::arg("algorithm"), py::arg("time_limit"));
  m.def(
      "read_graphs",
      [](const std::string& text, const std::string& source, std::optional<std::string> format,
         bool undirected) { return ReadGraphText(text, source, format, undirected); },
      py::arg("text"), py::arg("source"), py::arg("format"), py::arg("undirected"));
  m.def(
      "read_file", [](const std::string& path) { return ReadTextFile(path); }, py::arg("path"));
  m.def(
      "parse_graph_line",
      [](const std::string& line, const std::string& where) {
        const Digraph g = line.starts_with('&') || line.starts_with(">>digraph6<<")
                              ? ParseDigraph6(line, where)
                              : ParseGraph6(line, where);
        return std::pair(g.num_agents(), EdgesOf(g));
      },
      py::arg("line"), py::arg("where"));
  m.def(
      "attack",
      [](int n, const std::vector<std::pair<int, int>>& edges, const PyScenario* scenario, int f,
         std::string strategy, std::string model, std::string malicious, std::optional<int64_t> tau,
         std::string objective, int horizon, std::string timing, std::string side,
         std::optional<int64_t> steps, uint64_t seed) {
        AttackOptions o;
        o.f = f;
        o.strategy = std::move(strategy);
        o.model = std::move(model);
        o.malicious = std::move(malicious);
        o.async = tau.has_value();
        o.tau = tau;
        o.objective = std::move(objective);
        o.horizon = horizon;
        o.timing = std::move(timing);
        o.side = std::move(side);
        o.steps = steps;
        o.seed = seed;
        return AttackGraph(n, edges, scenario, o);
      },
      py::arg("n"), py::arg("edges"), py::arg("scenario").none(true), py::arg("f"),
      py::arg("strategy"), py::arg("model"), py::arg("malicious"), py::arg("tau"),
      py::arg("objective"), py::arg("horizon"), py::arg("timing"), py::arg("side"),
      py::arg("steps"), py::arg("seed"));
  // The defaults of dpmsr verify's stronger checks, for verify()'s signature.
  m.attr("DEFAULT_INITIAL_STATES") = std::string(kDefaultInitialStates);
  m.attr("DEFAULT_RANDOM_STATES") = kDefaultRandomStates;
  m.attr("DEFAULT_LOOK_AHEAD") = kDefaultLookAhead;
  m.attr("DEFAULT_STEPS_PER_TAU") = kDefaultStepsPerTau;
  m.def("verify", &VerifyGraph, py::arg("n"), py::arg("edges"), py::arg("theorem"), py::arg("f"),
        py::arg("steps"), py::arg("freeze_steps"), py::arg("tau_max"), py::arg("arithmetic"),
        py::arg("initial_states"), py::arg("random_states"), py::arg("look_ahead"),
        py::arg("steps_per_tau"));
}
