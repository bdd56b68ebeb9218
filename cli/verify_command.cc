#include "cli/verify_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "cli/graph_input.h"
#include "cli/options.h"
#include "distributed/distribution.h"
#include "distributed/resume.h"
#include "model/exact_json.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/resource_limits.h"
#include "model/scenario_json.h"
#include "model/text_file.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"
#include "simulation/progress_line.h"
#include "verification/verify.h"

namespace dpmsr {
namespace {

using Clock = std::chrono::steady_clock;

// The theorems of --theorem: Theorem NecSufSynch and Theorem DelaySuf
// (with the search of the gap between its two conditions).
enum class Theorem { kSynchronous, kAsynchronous };
constexpr NameTable<Theorem, 2> kTheoremNames = {{
    {"sync", Theorem::kSynchronous},
    {"async", Theorem::kAsynchronous},
}};

// The largest --steps and --freeze-steps: an exact run's fractions grow
// with every step, so its time grows with the square of the steps (the
// paper's 5-agent example: 1000 steps in 0.3 s, 2000 in 1.2 s on the
// 2-core machine), and 10^6 steps of one run would take days.
constexpr int64_t kMaxVerifySteps = 1'000'000;

// The most shards of --shard I/N: nauty's own split (geng's res/mod) takes
// a C int, and more shards than graphs leave shards empty.
constexpr int64_t kMaxShards = INT32_MAX;

struct VerifyCommandOptions {
  std::string path;
  std::string theorem;
  std::optional<int> f;
  GraphInputOptions input;
  int64_t steps = 3000;
  int64_t freeze_steps = 400;
  int tau_max = 3;
  int64_t steps_per_tau = kDefaultStepsPerTau;
  std::string initial_states = kDefaultInitialStates;
  int random_states = kDefaultRandomStates;
  int look_ahead = kDefaultLookAhead;
  std::string arithmetic = "certified";
  std::string shard = "0/1";
  std::string counterexamples = ".";
  bool json = false;
  bool omit_times = false;
  std::string resume;
  std::vector<std::string> summarize;
  CommandMode mode = CommandMode::kRun;
};

struct Shard {
  int64_t index = 0, count = 1;
};

// "I/N" with 1 <= N <= kMaxShards and 0 <= I < N.
Shard ParseShard(const std::string& text) {
  Shard s;
  const size_t slash = text.find('/');
  try {
    size_t used = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.index = std::stoll(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    s.count = std::stoll(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("count");
  } catch (const std::logic_error&) {
    throw InputError("--shard", fmt::format("expected I/N, got \"{}\"", Excerpt(text)));
  }
  if (s.count < 1 || s.count > kMaxShards) {
    throw InputError("--shard", fmt::format("N must be in [1, {}], got {}", kMaxShards, s.count));
  }
  if (s.index < 0 || s.index >= s.count) {
    throw InputError("--shard", fmt::format("need 0 <= I < N, got {}/{}", s.index, s.count));
  }
  return s;
}

// The lines of `text` (without their '\n'), numbered from 1.
std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> out;
  for (size_t at = 0; at < text.size();) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    out.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

// One graph of the input: its text as given (a graph6 / digraph6 line, or
// the file name of an edge list) and its line number (1 for an edge list).
struct GraphInput {
  std::string text;
  int line = 1;
  Digraph graph;
};

// Throws InputError(where) for a graph beyond what the robustness decision
// (the portfolio) accepts, or whose exact runs with delay bounds up to
// `tau_max` (a delay list of tau + 1 entries per edge) would not fit in
// memory, as soon as it is read.
void CheckGraphSize(const Digraph& graph, const std::string& where, int tau_max) {
  const int n = graph.num_agents();
  if (n > kMaxSat) {
    throw OutOfRange(where, fmt::format("{} agents", n), 2, kMaxSat,
                     "the agents whose robustness verify decides");
  }
  const int64_t edges = graph.num_edges();
  RequireMemory(
      where, fmt::format("the exact runs of {} agents and {} edges", n, edges),
      EstimatedRunBytes(n, edges, tau_max, EngineKind::kExact) + edges * (tau_max + 1) * 8);
}

// The graphs of the input with index = shard.index mod shard.count, parsed
// (InputError naming the input and the line at fault).
std::vector<GraphInput> ReadShard(const VerifyCommandOptions& o, const Shard& shard) {
  const Activity activity(fmt::format("reading the graphs of {}", o.path));
  const std::string text = ReadTextFile(o.path);
  const GraphFormat format = ResolveGraphFormat(o.input, text, o.path);
  if (format == GraphFormat::kScenario) {
    throw InputError("--format", "verify reads graph6, digraph6 or edgelist");
  }
  std::vector<GraphInput> out;
  if (format == GraphFormat::kEdgeList) {
    out.push_back({o.path, 1, ReadGraphText(o.input, text, format, o.path)[0]});
    CheckGraphSize(out.back().graph, o.path, o.tau_max);
    return out;
  }
  int64_t index = 0;
  int line = 0;
  for (std::string_view raw : SplitLines(text)) {
    ++line;
    while (!raw.empty() && (raw.back() == '\r' || raw.back() == ' ')) raw.remove_suffix(1);
    // (A >>graph6<< / >>digraph6<< header prefixes the first graph's line;
    // the parsers strip it.)
    if (raw.empty()) continue;
    if (index++ % shard.count != shard.index) continue;
    const std::string where = fmt::format("{}:{}", o.path, line);
    out.push_back(
        {std::string(raw), line,
         format == GraphFormat::kGraph6 ? ParseGraph6(raw, where) : ParseDigraph6(raw, where)});
    CheckGraphSize(out.back().graph, where, o.tau_max);
  }
  if (index == 0)
    throw InputError(o.path, fmt::format("no {} graph in the input", GraphFormatName(format)));
  return out;
}

// How a graph's runs were decided: in doubles, in long double, in 192
// bits, exactly.
struct RunCounts {
  long in_doubles = 0, in_long_double = 0, in_192_bits = 0, exact = 0;
};

// The counts of a run, or of the per-graph lines of several.
struct Summary {
  long graphs = 0;
  std::map<std::string, long> classes;
  std::map<std::string, long> gap;  // outcome of the gap search (async)
  long runs = 0;
  // Of the runs: decided in doubles, in long double, in 192 bits, and run
  // exactly;
  // absent from lines of outputs that do not count them (then none is
  // printed).
  RunCounts decided;
  bool counted = true;
  long violations = 0;
  double seconds = 0;
  // Whether every line held its wall time (absent with --omit-times); the
  // summary's seconds are printed only then.
  bool timed = true;
  // What the graphs whose runs used initial states tried: how many graphs,
  // their states in all, and the graphs per look-ahead and per tau_max
  // (asynchronous).
  long tried_graphs = 0, tried_states = 0;
  std::map<int64_t, long> look_ahead, tau_max;

  void AddTried(long states, int64_t graph_look_ahead, std::optional<int64_t> graph_tau_max) {
    ++tried_graphs;
    tried_states += states;
    ++look_ahead[graph_look_ahead];
    if (graph_tau_max) ++tau_max[*graph_tau_max];
  }
  void Add(const std::string& graph_class, const std::optional<std::string>& gap_outcome,
           long graph_runs, bool holds, std::optional<double> graph_seconds,
           std::optional<RunCounts> counts) {
    ++graphs;
    if (counts) {
      decided.in_doubles += counts->in_doubles;
      decided.in_long_double += counts->in_long_double;
      decided.in_192_bits += counts->in_192_bits;
      decided.exact += counts->exact;
    } else {
      counted = false;
    }
    ++classes[graph_class];
    if (gap_outcome) ++gap[*gap_outcome];
    runs += graph_runs;
    violations += holds ? 0 : 1;
    if (graph_seconds) {
      seconds += *graph_seconds;
    } else {
      timed = false;
    }
  }
  // The summary line (with its '\n').
  std::string Text(bool json) const {
    if (json) {
      nlohmann::ordered_json j;
      j["graphs"] = graphs;
      j["classes"] = classes;
      if (!gap.empty()) j["gap"] = gap;
      j["runs"] = runs;
      if (counted) {
        j["runs_in_doubles"] = decided.in_doubles;
        j["runs_in_long_double"] = decided.in_long_double;
        j["runs_in_192_bits"] = decided.in_192_bits;
        j["runs_exact"] = decided.exact;
      }
      j["violations"] = violations;
      if (timed) j["seconds"] = seconds;
      if (tried_graphs > 0) {
        nlohmann::ordered_json tried;
        tried["graphs"] = tried_graphs;
        tried["initial_states"] = tried_states;
        auto counts = [](const std::map<int64_t, long>& m) {
          nlohmann::ordered_json out = nlohmann::ordered_json::object();
          for (const auto& entry : m) out[std::to_string(entry.first)] = entry.second;
          return out;
        };
        tried["look_ahead"] = counts(look_ahead);
        if (!tau_max.empty()) tried["tau_max"] = counts(tau_max);
        j["tried"] = tried;
      }
      return nlohmann::ordered_json{{"summary", j}}.dump() + "\n";
    }
    std::string counts;
    for (const auto& [name, count] : classes) {
      counts += fmt::format("{}{}: {}", counts.empty() ? "" : ", ", name, count);
    }
    std::string gaps;
    for (const auto& [name, count] : gap) {
      gaps += fmt::format("{}{}: {}", gaps.empty() ? "; gap: " : ", ", name, count);
    }
    const std::string split =
        counted
            ? fmt::format(" ({} decided in doubles, {} in long double, {} in 192 bits, {} exact)",
                          decided.in_doubles, decided.in_long_double, decided.in_192_bits,
                          decided.exact)
            : "";
    std::string tried;
    if (tried_graphs > 0) {
      tried = fmt::format("; tried {} initial states on {} graphs", tried_states, tried_graphs);
      for (const auto& entry : look_ahead) {
        tried += fmt::format(", look-ahead {}: {}", entry.first, entry.second);
      }
      for (const auto& entry : tau_max) {
        tried += fmt::format(", tau max {}: {}", entry.first, entry.second);
      }
    }
    return fmt::format("verified {} graphs ({}{}), {} runs{}, {} violations{}{}\n", graphs, counts,
                       gaps, runs, split, violations,
                       timed ? fmt::format(", {:.1f} s", seconds) : std::string(), tried);
  }
};

// A per-graph line's key `key`, which must be there; `where` is its
// FILE:LINE.
const nlohmann::json& LineKey(const nlohmann::json& j, const std::string& where, const char* key) {
  if (!j.contains(key)) throw InputError(where, fmt::format("{}: missing (required)", key));
  return j[key];
}

// The integer at `key` of a per-graph line, which must be in [lo, INT64_MAX]:
// a JSON integer, not a fraction, an exponent form (1e30) or a string.
int64_t LineInteger(const nlohmann::json& j, const std::string& where, const char* key,
                    int64_t lo) {
  const nlohmann::json& v = LineKey(j, where, key);
  const bool fits = v.is_number_unsigned() ? v.get<uint64_t>() <= static_cast<uint64_t>(INT64_MAX)
                                           : v.is_number_integer() && v.get<int64_t>() >= lo;
  if (!fits) {
    throw InputError(where, fmt::format("{}: expected an integer in {}..{}, got {}", key, lo,
                                        INT64_MAX, internal::Describe(v)));
  }
  return v.get<int64_t>();
}

std::string LineString(const nlohmann::json& j, const std::string& where, const char* key) {
  const nlohmann::json& v = LineKey(j, where, key);
  if (!v.is_string() || v.get<std::string>().empty()) {
    throw InputError(
        where, fmt::format("{}: expected a non-empty string, got {}", key, internal::Describe(v)));
  }
  return v.get<std::string>();
}

// A per-graph JSON line of `verify --json`, as read back: the graph and its
// input line, which identify it.
struct HeldGraph {
  int64_t line = 0;
  std::string graph;
};

// Parses one line of `verify --json` at `where` (FILE:LINE): nullopt for a
// summary line, else the graph it is of, its counts added to `summary`.
// Each field is checked (InputError "FILE:LINE: KEY: ...").
std::optional<HeldGraph> ReadLine(std::string_view raw, const std::string& where,
                                  Summary& summary) {
  nlohmann::json j;
  try {
    j = internal::ParseJson(raw, where);
  } catch (const InputError& e) {
    throw InputError(where, fmt::format("not a line of dpmsr verify --json: {}",
                                        std::string_view(e.what()).substr(e.field().size() + 2)));
  }
  if (!j.is_object()) {
    throw InputError(where,
                     fmt::format("not a line of dpmsr verify --json: {}", internal::Describe(j)));
  }
  if (j.contains("summary")) return std::nullopt;
  HeldGraph held;
  held.line = LineInteger(j, where, "line", 1);
  held.graph = LineString(j, where, "graph");
  std::optional<std::string> gap;
  if (j.contains("gap")) {
    const nlohmann::json& g = j["gap"];
    if (!g.is_object()) {
      throw InputError(where,
                       fmt::format("gap: expected an object, got {}", internal::Describe(g)));
    }
    gap = LineString(g, where + ": gap", "outcome");
  }
  const std::string graph_class = LineString(j, where, "class");
  const int64_t runs = LineInteger(j, where, "runs", 0);
  if (runs > INT64_MAX - summary.runs) {
    throw InputError(where, fmt::format("runs: the total exceeds {}", INT64_MAX));
  }
  const nlohmann::json& holds = LineKey(j, where, "holds");
  if (!holds.is_boolean()) {
    throw InputError(
        where, fmt::format("holds: expected true or false, got {}", internal::Describe(holds)));
  }
  // Absent from the lines of --omit-times.
  std::optional<double> seconds;
  if (j.contains("seconds")) {
    const nlohmann::json& s = j["seconds"];
    if (!s.is_number() || !(s.get<double>() >= 0) || !std::isfinite(s.get<double>())) {
      throw InputError(
          where, fmt::format("seconds: expected a number >= 0, got {}", internal::Describe(s)));
    }
    seconds = s.get<double>();
  }
  // (runs_in_long_double and runs_in_192_bits are absent from the lines of
  // older outputs: 0.)
  std::optional<RunCounts> counts;
  if (j.contains("runs_in_doubles") || j.contains("runs_exact")) {
    auto optional = [&](const char* key) {
      return j.contains(key) ? LineInteger(j, where, key, 0) : int64_t{0};
    };
    const int64_t in_doubles = LineInteger(j, where, "runs_in_doubles", 0);
    const int64_t in_long_double = optional("runs_in_long_double");
    const int64_t in_192_bits = optional("runs_in_192_bits");
    const int64_t exact = LineInteger(j, where, "runs_exact", 0);
    if (in_doubles > runs || in_long_double > runs - in_doubles ||
        in_192_bits > runs - in_doubles - in_long_double ||
        exact != runs - in_doubles - in_long_double - in_192_bits) {
      throw InputError(where,
                       fmt::format("runs_in_doubles + runs_in_long_double + runs_in_192_bits + "
                                   "runs_exact: expected runs = {}, got {} + {} + {} + {}",
                                   runs, in_doubles, in_long_double, in_192_bits, exact));
    }
    counts = RunCounts{in_doubles, in_long_double, in_192_bits, exact};
  }
  summary.Add(graph_class, gap, runs, holds.get<bool>(), seconds, counts);
  if (j.contains("tried")) {
    const nlohmann::json& t = j["tried"];
    if (!t.is_object()) {
      throw InputError(where,
                       fmt::format("tried: expected an object, got {}", internal::Describe(t)));
    }
    const nlohmann::json& states = LineKey(t, where + ": tried", "initial_states");
    if (!states.is_array() || states.empty()) {
      throw InputError(where, fmt::format("tried: initial_states: expected a non-empty list, "
                                          "got {}",
                                          internal::Describe(states)));
    }
    const int64_t look = LineInteger(t, where + ": tried", "look_ahead", 1);
    std::optional<int64_t> tau;
    if (t.contains("tau_max")) tau = LineInteger(t, where + ": tried", "tau_max", 1);
    summary.AddTried(static_cast<long>(states.size()), look, tau);
  }
  return held;
}

// The summary of the per-graph JSON lines in `paths` (summary lines
// skipped). Each line's fields are checked (InputError "FILE:LINE: KEY:
// ..."), and a graph at the same line of its input read twice (the same
// shard given twice, overlapping shards) is refused, so nothing is
// counted twice.
Summary SummarizeFiles(const std::vector<std::string>& paths) {
  Summary summary;
  // Where each (input line, graph) was read.
  std::map<std::pair<int64_t, std::string>, std::string> seen;
  for (const std::string& path : paths) {
    const Activity activity(fmt::format("summarizing {}", path));
    const std::string text = ReadTextFile(path);
    int line = 0;
    for (std::string_view raw : SplitLines(text)) {
      ++line;
      if (raw.empty()) continue;
      const std::string where = fmt::format("{}:{}", path, line);
      const std::optional<HeldGraph> held = ReadLine(raw, where, summary);
      if (!held) continue;
      const auto [first, inserted] = seen.emplace(std::pair(held->line, held->graph), where);
      if (!inserted) {
        throw InputError(where,
                         fmt::format("graph {} of input line {} is already summarized "
                                     "from {} (the same shard twice, or overlapping shards)",
                                     internal::Describe(held->graph), held->line, first->second));
      }
    }
  }
  return summary;
}

// What an earlier, possibly cut, output of this run holds (--resume).
struct Held {
  size_t graphs = 0;      // its first graphs, each checked against the input's
  size_t bytes = 0;       // the bytes trusted: those graphs' lines, and the summary's
  bool complete = false;  // it ends with the summary: nothing to add
};

// Reads the output at o.resume: every whole line must be of this run's
// graphs, in order (the graph and its input line the same), a summary line
// only the last; a last line cut or not parseable is dropped. Adds the
// held graphs' counts to `summary`.
Held ReadHeld(const VerifyCommandOptions& o, const std::vector<GraphInput>& inputs,
              Summary& summary) {
  const Activity activity(fmt::format("reading {}", o.resume));
  const std::string text = ReadHeldOutput(o.resume, "--resume");
  const std::vector<std::string_view> lines = HeldLines(text);
  Held held;
  for (size_t k = 0; k < lines.size(); ++k) {
    const std::string where = fmt::format("--resume: {}:{}", o.resume, k + 1);
    std::optional<HeldGraph> graph;
    try {
      graph = ReadLine(lines[k], where, summary);
    } catch (const InputError&) {
      if (k + 1 == lines.size()) break;  // the last line, not trusted
      throw;
    }
    if (!graph) {
      if (held.graphs != inputs.size() || k + 1 != lines.size()) {
        throw InputError(where, fmt::format("a summary after {} of the input's {} graphs",
                                            held.graphs, inputs.size()));
      }
      held.complete = true;
    } else if (held.graphs >= inputs.size() || graph->graph != inputs[held.graphs].text ||
               graph->line != inputs[held.graphs].line) {
      throw InputError(
          where, held.graphs >= inputs.size()
                     ? fmt::format("graph {} of input line {}, beyond the input's {} graphs",
                                   internal::Describe(graph->graph), graph->line, inputs.size())
                     : fmt::format(
                           "graph {} of input line {}, but the input's graph {} is {} of line {} "
                           "(not an output of this input and shard)",
                           internal::Describe(graph->graph), graph->line, held.graphs + 1,
                           internal::Describe(inputs[held.graphs].text), inputs[held.graphs].line));
    } else {
      ++held.graphs;
    }
    held.bytes += lines[k].size() + 1;
  }
  return held;
}

// The work of one graph, on any rank: the payload is a JSON object with
// the graph (on MPI ranks "digraph6"; in one process "at", its index in
// `graphs`, so that no graph is copied), its text as given, input line and
// activity; the
// result a JSON object with the graph's output text ("out"), its counts
// and its counterexample file's name and content.
struct GraphWork {
  bool async = false;
  int f = 1;
  VerifyOptions options;
  std::string counterexamples;
  bool json = false;
  bool omit_times = false;
  std::shared_ptr<const std::vector<GraphInput>> graphs;

  std::string operator()(const std::string& payload) const {
    const nlohmann::json in = nlohmann::json::parse(payload);
    const std::string text = in["text"].get<std::string>();
    const int line = in["line"].get<int>();
    const Activity activity(in["activity"].get<std::string>());
    std::optional<Digraph> parsed;
    if (!in.contains("at")) {
      parsed = ParseDigraph6(in["digraph6"].get<std::string>(), "the graph handed out");
    }
    const Digraph& graph = parsed ? *parsed : (*graphs)[in["at"].get<size_t>()].graph;
    const auto graph_start = Clock::now();
    const GraphVerdict v =
        async ? VerifyAsynchronous(graph, options) : VerifySynchronous(graph, options);
    const double seconds = std::chrono::duration<double>(Clock::now() - graph_start).count();
    // The frozen run of a violation, else of the gap search's finding.
    const std::optional<Scenario>& frozen =
        v.counterexample ? v.counterexample : v.gap.counterexample;
    nlohmann::ordered_json result;
    std::optional<std::string> file;
    if (frozen) {
      file =
          fmt::format("{}/{}-{}.json", counterexamples, v.counterexample ? "verify" : "gap", line);
      result["file"] = *file;
      result["counterexample"] = ToJson(*frozen) + "\n";
    }
    const std::string class_name = GraphClassName(v.graph_class, f);
    const bool searched = v.gap.outcome != GapOutcome::kNotSearched;
    result["class"] = class_name;
    if (searched) result["gap"] = GapOutcomeName(v.gap.outcome);
    result["runs"] = v.checks;
    result["holds"] = v.holds;
    result["seconds"] = seconds;
    result["runs_in_doubles"] = v.runs_in_doubles;
    result["runs_in_long_double"] = v.runs_in_long_double;
    result["runs_in_192_bits"] = v.runs_in_192_bits;
    result["runs_exact"] = v.runs_exact;
    const bool tried = !v.initial_states.empty();
    if (tried) result["tried_states"] = v.initial_states.size();
    std::string out;
    if (json) {
      nlohmann::ordered_json j;
      j["graph"] = text;
      j["line"] = line;
      j["agents"] = graph.num_agents();
      j["class"] = class_name;
      j["checked"] = v.checked;
      if (searched) {
        nlohmann::ordered_json gap;
        gap["outcome"] = GapOutcomeName(v.gap.outcome);
        gap["tau"] = v.gap.tau > 0 ? nlohmann::ordered_json(v.gap.tau) : nullptr;
        gap["how"] =
            v.gap.how.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v.gap.how);
        j["gap"] = gap;
      }
      if (tried) {
        nlohmann::ordered_json t;
        t["initial_states"] = v.initial_states;
        t["look_ahead"] = options.look_ahead;
        if (async) t["tau_max"] = options.tau_max;
        t["step_cap"] = options.max_steps;
        t["steps_per_tau"] = async ? nlohmann::ordered_json(options.steps_per_tau) : nullptr;
        j["tried"] = t;
      }
      j["runs"] = v.checks;
      j["runs_in_doubles"] = v.runs_in_doubles;
      j["runs_in_long_double"] = v.runs_in_long_double;
      j["runs_in_192_bits"] = v.runs_in_192_bits;
      j["runs_exact"] = v.runs_exact;
      j["holds"] = v.holds;
      j["violation"] =
          v.holds ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v.violation);
      j["counterexample"] = file ? nlohmann::ordered_json(*file) : nlohmann::ordered_json(nullptr);
      if (!omit_times) j["seconds"] = seconds;
      out = j.dump() + "\n";
    } else if (!v.holds) {
      out = fmt::format("line {} ({}): {}: {}{}\n", line, text, class_name, v.violation,
                        file ? ", counterexample " + *file : std::string());
    } else if (v.gap.counterexample) {
      out = fmt::format("line {} ({}): {}: {} at tau = {} ({}), {}\n", line, text, class_name,
                        GapOutcomeName(v.gap.outcome), v.gap.tau, v.gap.how, *file);
    }
    result["out"] = out;
    return result.dump();
  }
};

void RunVerifyCommand(const VerifyCommandOptions& o) {
  Distribution& distribution = CurrentDistribution();
  if (!o.summarize.empty()) {
    if (distribution.size() > 1) {
      throw InputError("--summarize", "runs in one process: run it without mpirun");
    }
    fmt::print("{}", SummarizeFiles(o.summarize).Text(o.json));
    return;
  }
  if (o.theorem.empty()) throw InputError("--theorem", "missing (required)");
  const bool async = ParseChoice("--theorem", o.theorem, kTheoremNames) == Theorem::kAsynchronous;
  if (!o.f) throw InputError("--f", "missing (required)");
  const Arithmetic arithmetic = ParseChoice("--arithmetic", o.arithmetic, kArithmeticNames);
  const std::vector<InitialStateKind> initial_states =
      ParseInitialStates(o.initial_states, "--initial-states");
  if (o.path.empty()) throw InputError("GRAPHS", "missing: a file, or - for standard input");
  const Shard shard = ParseShard(o.shard);
  if (!o.resume.empty() && !o.json) {
    throw InputError("--resume",
                     "needs --json: the plain output has no line for a graph that holds");
  }
  // The root reads and checks the input; the other ranks get its graphs.
  const auto shared_inputs = std::make_shared<std::vector<GraphInput>>();
  std::vector<GraphInput>& inputs = *shared_inputs;
  Summary summary;
  Held held;
  if (distribution.is_root()) {
    inputs = ReadShard(o, shard);
    for (const GraphInput& in : inputs) {
      if (*o.f >= in.graph.num_agents()) {
        throw InputError("--f", fmt::format("f = {} needs at least {} agents; the graph on line {} "
                                            "has {}",
                                            *o.f, *o.f + 1, in.line, in.graph.num_agents()));
      }
    }
    if (!o.resume.empty()) held = ReadHeld(o, inputs, summary);
  }
  BeginWork(o.mode);
  if (held.complete) return;
  std::optional<StreamOutput> out;
  if (distribution.is_root()) {
    if (o.resume.empty()) {
      out.emplace();
    } else {
      out.emplace(o.resume, static_cast<int64_t>(held.bytes), "--resume");
    }
  }
  ProgressLine progress(distribution.is_root() && isatty(STDERR_FILENO) == 1);
  GraphWork work;
  work.async = async;
  work.f = *o.f;
  work.options.f = *o.f;
  work.options.max_steps = o.steps;
  work.options.freeze_steps = o.freeze_steps;
  work.options.tau_max = o.tau_max;
  work.options.steps_per_tau = o.steps_per_tau;
  work.options.initial_states = initial_states;
  work.options.random_states = o.random_states;
  work.options.look_ahead = o.look_ahead;
  work.options.arithmetic = arithmetic;
  work.counterexamples = o.counterexamples;
  work.json = o.json;
  work.omit_times = o.omit_times;
  work.graphs = shared_inputs;
  WorkStream stream;
  for (size_t k = held.graphs; k < inputs.size(); ++k) {
    const GraphInput& in = inputs[k];
    stream.payloads.push_back(nlohmann::json{
        {distribution.size() > 1 ? "digraph6" : "at",
         distribution.size() > 1 ? nlohmann::json(ToDigraph6(in.graph)) : nlohmann::json(k)},
        {"text", in.text},
        {"line", in.line},
        {"activity",
         fmt::format("verifying graph {} of {} of {} (input line {})", k + 1, inputs.size(), o.path,
                     in.line)}}.dump());
  }
  stream.work = work;
  stream.emit = [&](int64_t, const std::string& bytes) {
    const nlohmann::json result = nlohmann::json::parse(bytes);
    if (result.contains("file")) {
      WriteTextFile(result["file"].get<std::string>(), result["counterexample"].get<std::string>(),
                    "--counterexamples");
    }
    summary.Add(
        result["class"].get<std::string>(),
        result.contains("gap") ? std::optional<std::string>(result["gap"].get<std::string>())
                               : std::nullopt,
        result["runs"].get<long>(), result["holds"].get<bool>(),
        o.omit_times ? std::nullopt : std::optional<double>(result["seconds"].get<double>()),
        RunCounts{result["runs_in_doubles"].get<long>(), result["runs_in_long_double"].get<long>(),
                  result["runs_in_192_bits"].get<long>(), result["runs_exact"].get<long>()});
    if (result.contains("tried_states")) {
      summary.AddTried(result["tried_states"].get<long>(), o.look_ahead,
                       async ? std::optional<int64_t>(o.tau_max) : std::nullopt);
    }
    // Whole lines reach the output as each graph ends: a run stopped early
    // keeps every graph it finished, and a failed write stops the run.
    out->Write(result["out"].get<std::string>());
    if (progress.Due()) {
      progress.Draw(fmt::format("{}/{} graphs, {} violations, {:.3g} graphs/s", summary.graphs,
                                inputs.size(), summary.violations,
                                summary.graphs / progress.seconds()));
    }
  };
  // SIGINT or SIGTERM stops the run between graphs: every line written is
  // a whole graph's, and no summary line follows.
  stream.interrupted_where = [&](int64_t emitted) {
    const size_t next = held.graphs + static_cast<size_t>(emitted);
    std::string where = fmt::format(
        "stopped after {} of {} graphs (each graph's line written whole, no summary); resume "
        "from input line {}{}",
        next, inputs.size(), inputs[next].line,
        shard.count > 1 ? fmt::format(" (its graph {} of shard {})", next + 1, o.shard) : "");
    if (!o.resume.empty()) {
      where += fmt::format("; rerun the same command to continue {}", o.resume);
    } else if (distribution.size() > 1) {
      where += "; rerun with --json --resume FILE to continue an output FILE";
    }
    return where;
  };
  distribution.Run(stream);
  if (!distribution.is_root()) return;
  progress.Finish();
  out->Write(summary.Text(o.json));
  out->Close();
}

}  // namespace

void AddVerifyCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<VerifyCommandOptions>();
  o->mode = mode;
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Check Theorem NecSufSynch or DelaySuf on every graph of a file (nauty's graph6 / "
      "digraph6)");
  cmd->add_option("GRAPHS", o->path, "graph file, or - for standard input");
  cmd->add_option("--theorem", o->theorem,
                  "sync: Theorem NecSufSynch; async: Theorem DelaySuf and the search of the gap "
                  "(required)");
  AddBoundedOption(cmd, "--f", &o->f, 0, kMaxSat - 1,
                   "trimming parameter f, {range} and below every graph's agents (required)",
                   "below the agents of the largest graph verify decides");
  AddGraphInputOptions(cmd, &o->input, "graph6, digraph6 or edgelist");
  AddBoundedOption(cmd, "--steps", &o->steps, 1, kMaxVerifySteps,
                   "step cap of the runs that must agree, {range}; they stop at agreement "
                   "(default 3000)",
                   "an exact run's time grows with the square of its steps");
  AddBoundedOption(cmd, "--freeze-steps", &o->freeze_steps, 1, kMaxVerifySteps,
                   "length of the necessity and gap-attack runs, whose groups must stay frozen, "
                   "{range} (default 400)",
                   "an exact run's time grows with the square of its steps");
  AddBoundedOption(cmd, "--tau-max", &o->tau_max, 1, kMaxVerifyTau,
                   "async: every delay bound tau = 1..this, {range} (default 3)",
                   "each tau reruns every malicious set against every adversary");
  AddBoundedOption(cmd, "--steps-per-tau", &o->steps_per_tau, 0, kMaxStepsPerTau,
                   "async: the cap of a run with delay bound tau is --steps + this * tau, "
                   "{range} (default 1000)",
                   "with --steps and --tau-max at their bounds a cap stays below 2^31 steps");
  cmd->add_option(
      "--initial-states", o->initial_states,
      fmt::format("the initial states of every run on a robust graph, a comma-separated "
                  "list of {} (default "
                  "uniform,clusters,one-apart,velocities,random; docs/verification.md)",
                  NamesList(kInitialStateNames, ", ")));
  AddBoundedOption(cmd, "--random-states", &o->random_states, 0, kMaxRandomStates,
                   "how many random initial states (seeds 2, 3, ...), {range} (default 2)",
                   "each state reruns every malicious set against every adversary");
  AddBoundedOption(cmd, "--look-ahead", &o->look_ahead, 1, kMaxLookAhead,
                   "look-ahead of the worst-case search, {range} (default 2)",
                   "each step of the search runs the look-ahead for every candidate");
  cmd->add_option("--arithmetic", o->arithmetic,
                  "certified: each run that must agree decided in doubles under the proven error "
                  "bound, then in long double where doubles cannot decide it, rerun exactly when "
                  "neither can; exact: every run exact (default certified; the verdicts are the "
                  "same)");
  cmd->add_option("--shard", o->shard,
                  fmt::format("I/N: only the graphs with index = I mod N, 0-based, N in 1..{} "
                              "(default 0/1)",
                              kMaxShards));
  cmd->add_option("--counterexamples", o->counterexamples,
                  "folder for the frozen attacks of violations and gap findings (default: .)");
  cmd->add_flag("--json", o->json, "one JSON line per graph and a summary line");
  cmd->add_flag("--omit-times", o->omit_times,
                "leave out the wall times (each line's and the summary's seconds), so that "
                "outputs compare byte for byte");
  cmd->add_option("--resume", o->resume,
                  "with --json: write to FILE, continuing the output an earlier run of the same "
                  "command left there (a cut last line dropped), or all of it when absent");
  cmd->add_option("--summarize", o->summarize,
                  "print the summary of the per-graph lines of these --json outputs")
      ->expected(1, -1);
  cmd->callback([o] { RunVerifyCommand(*o); });
}

}  // namespace dpmsr
