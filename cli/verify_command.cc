#include "cli/verify_command.h"

#include <unistd.h>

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

// The arithmetics of `verify --arithmetic`.
constexpr NameTable<Arithmetic, 2> kArithmeticNames = {{
    {"certified", Arithmetic::kCertified},
    {"exact", Arithmetic::kExact},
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
  std::string arithmetic = "certified";
  std::string shard = "0/1";
  std::string counterexamples = ".";
  bool json = false;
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

// The counts of a run, or of the per-graph lines of several.
struct Summary {
  long graphs = 0;
  std::map<std::string, long> classes;
  std::map<std::string, long> gap;  // outcome of the gap search (async)
  long runs = 0;
  // Of the runs: decided in doubles, and run exactly; absent from lines of
  // outputs that do not count them (then neither is printed).
  long runs_in_doubles = 0, runs_exact = 0;
  bool counted = true;
  long violations = 0;
  double seconds = 0;

  void Add(const std::string& graph_class, const std::optional<std::string>& gap_outcome,
           long graph_runs, bool holds, double graph_seconds,
           std::optional<std::pair<long, long>> doubles_exact) {
    ++graphs;
    if (doubles_exact) {
      runs_in_doubles += doubles_exact->first;
      runs_exact += doubles_exact->second;
    } else {
      counted = false;
    }
    ++classes[graph_class];
    if (gap_outcome) ++gap[*gap_outcome];
    runs += graph_runs;
    violations += holds ? 0 : 1;
    seconds += graph_seconds;
  }
  void Print(bool json) const {
    if (json) {
      nlohmann::ordered_json j;
      j["graphs"] = graphs;
      j["classes"] = classes;
      if (!gap.empty()) j["gap"] = gap;
      j["runs"] = runs;
      if (counted) {
        j["runs_in_doubles"] = runs_in_doubles;
        j["runs_exact"] = runs_exact;
      }
      j["violations"] = violations;
      j["seconds"] = seconds;
      fmt::print("{}\n", nlohmann::ordered_json{{"summary", j}}.dump());
      return;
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
        counted ? fmt::format(" ({} decided in doubles, {} exact)", runs_in_doubles, runs_exact)
                : "";
    fmt::print("verified {} graphs ({}{}), {} runs{}, {} violations, {:.1f} s\n", graphs, counts,
               gaps, runs, split, violations, seconds);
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
      nlohmann::json j;
      try {
        j = internal::ParseJson(raw, where);
      } catch (const InputError& e) {
        throw InputError(where,
                         fmt::format("not a line of dpmsr verify --json: {}",
                                     std::string_view(e.what()).substr(e.field().size() + 2)));
      }
      if (!j.is_object()) {
        throw InputError(
            where, fmt::format("not a line of dpmsr verify --json: {}", internal::Describe(j)));
      }
      if (j.contains("summary")) continue;
      const int64_t input_line = LineInteger(j, where, "line", 1);
      const std::string graph = LineString(j, where, "graph");
      const auto [first, inserted] = seen.emplace(std::pair(input_line, graph), where);
      if (!inserted) {
        throw InputError(where, fmt::format("graph {} of input line {} is already summarized "
                                            "from {} (the same shard twice, or overlapping shards)",
                                            internal::Describe(graph), input_line, first->second));
      }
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
      const nlohmann::json& seconds = LineKey(j, where, "seconds");
      if (!seconds.is_number() || !(seconds.get<double>() >= 0) ||
          !std::isfinite(seconds.get<double>())) {
        throw InputError(where, fmt::format("seconds: expected a number >= 0, got {}",
                                            internal::Describe(seconds)));
      }
      std::optional<std::pair<long, long>> doubles_exact;
      if (j.contains("runs_in_doubles") || j.contains("runs_exact")) {
        const int64_t in_doubles = LineInteger(j, where, "runs_in_doubles", 0);
        const int64_t exact = LineInteger(j, where, "runs_exact", 0);
        if (in_doubles > runs || exact != runs - in_doubles) {
          throw InputError(where, fmt::format("runs_in_doubles + runs_exact: expected runs = {}, "
                                              "got {} + {}",
                                              runs, in_doubles, exact));
        }
        doubles_exact = std::pair<long, long>(in_doubles, exact);
      }
      summary.Add(graph_class, gap, runs, holds.get<bool>(), seconds.get<double>(), doubles_exact);
    }
  }
  return summary;
}

void RunVerifyCommand(const VerifyCommandOptions& o) {
  if (!o.summarize.empty()) {
    SummarizeFiles(o.summarize).Print(o.json);
    return;
  }
  if (o.theorem.empty()) throw InputError("--theorem", "missing (required)");
  const bool async = ParseChoice("--theorem", o.theorem, kTheoremNames) == Theorem::kAsynchronous;
  if (!o.f) throw InputError("--f", "missing (required)");
  const Arithmetic arithmetic = ParseChoice("--arithmetic", o.arithmetic, kArithmeticNames);
  if (o.path.empty()) throw InputError("GRAPHS", "missing: a file, or - for standard input");
  const Shard shard = ParseShard(o.shard);
  const std::vector<GraphInput> inputs = ReadShard(o, shard);
  for (const GraphInput& in : inputs) {
    if (*o.f >= in.graph.num_agents()) {
      throw InputError("--f", fmt::format("f = {} needs at least {} agents; the graph on line {} "
                                          "has {}",
                                          *o.f, *o.f + 1, in.line, in.graph.num_agents()));
    }
  }
  BeginWork(o.mode);
  ProgressLine progress(isatty(STDERR_FILENO) == 1);
  Summary summary;
  VerifyOptions options;
  options.f = *o.f;
  options.max_steps = o.steps;
  options.freeze_steps = o.freeze_steps;
  options.tau_max = o.tau_max;
  options.arithmetic = arithmetic;
  // The activity an out-of-memory error names: the graph being verified.
  Activity activity("verifying the graphs");
  for (const GraphInput& in : inputs) {
    // SIGINT or SIGTERM stops the run between graphs: every line written
    // is a whole graph's, and no summary line follows.
    StopIfInterrupted([&] {
      return fmt::format(
          "stopped after {} of {} graphs (each graph's line written whole, no summary); resume "
          "from input line {}{}",
          summary.graphs, inputs.size(), in.line,
          shard.count > 1 ? fmt::format(" (its graph {} of shard {})", summary.graphs + 1, o.shard)
                          : "");
    });
    activity.Update(fmt::format("verifying graph {} of {} of {} (input line {})",
                                summary.graphs + 1, inputs.size(), o.path, in.line));
    const auto graph_start = Clock::now();
    const GraphVerdict v =
        async ? VerifyAsynchronous(in.graph, options) : VerifySynchronous(in.graph, options);
    const double seconds = std::chrono::duration<double>(Clock::now() - graph_start).count();
    // The frozen run of a violation, else of the gap search's finding.
    const std::optional<Scenario>& frozen =
        v.counterexample ? v.counterexample : v.gap.counterexample;
    std::optional<std::string> file;
    if (frozen) {
      file = fmt::format("{}/{}-{}.json", o.counterexamples, v.counterexample ? "verify" : "gap",
                         in.line);
      WriteTextFile(*file, ToJson(*frozen) + "\n", "--counterexamples");
    }
    const std::string class_name = GraphClassName(v.graph_class, *o.f);
    const bool searched = v.gap.outcome != GapOutcome::kNotSearched;
    summary.Add(class_name,
                searched ? std::optional<std::string>(GapOutcomeName(v.gap.outcome)) : std::nullopt,
                v.checks, v.holds, seconds, std::pair<long, long>(v.runs_in_doubles, v.runs_exact));
    if (o.json) {
      nlohmann::ordered_json j;
      j["graph"] = in.text;
      j["line"] = in.line;
      j["agents"] = in.graph.num_agents();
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
      j["runs"] = v.checks;
      j["runs_in_doubles"] = v.runs_in_doubles;
      j["runs_exact"] = v.runs_exact;
      j["holds"] = v.holds;
      j["violation"] =
          v.holds ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v.violation);
      j["counterexample"] = file ? nlohmann::ordered_json(*file) : nlohmann::ordered_json(nullptr);
      j["seconds"] = seconds;
      fmt::print("{}\n", j.dump());
    } else if (!v.holds) {
      fmt::print("line {} ({}): {}: {}{}\n", in.line, in.text, class_name, v.violation,
                 file ? ", counterexample " + *file : std::string());
    } else if (v.gap.counterexample) {
      fmt::print("line {} ({}): {}: {} at tau = {} ({}), {}\n", in.line, in.text, class_name,
                 GapOutcomeName(v.gap.outcome), v.gap.tau, v.gap.how, *file);
    }
    // Whole lines reach the output as each graph ends: a run stopped early
    // keeps every graph it finished, and a failed write stops the run.
    FlushStandardOutput();
    if (progress.Due()) {
      progress.Draw(fmt::format("{}/{} graphs, {} violations, {:.3g} graphs/s", summary.graphs,
                                inputs.size(), summary.violations,
                                summary.graphs / progress.seconds()));
    }
  }
  progress.Finish();
  summary.Print(o.json);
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
  cmd->add_option("--arithmetic", o->arithmetic,
                  "certified: each run that must agree decided in doubles under the proven error "
                  "bound, rerun exactly when that cannot decide it; exact: every run exact "
                  "(default certified; the verdicts are the same)");
  cmd->add_option("--shard", o->shard,
                  fmt::format("I/N: only the graphs with index = I mod N, 0-based, N in 1..{} "
                              "(default 0/1)",
                              kMaxShards));
  cmd->add_option("--counterexamples", o->counterexamples,
                  "folder for the frozen attacks of violations and gap findings (default: .)");
  cmd->add_flag("--json", o->json, "one JSON line per graph and a summary line");
  cmd->add_option("--summarize", o->summarize,
                  "print the summary of the per-graph lines of these --json outputs")
      ->expected(1, -1);
  cmd->callback([o] { RunVerifyCommand(*o); });
}

}  // namespace dpmsr
