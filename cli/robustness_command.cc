#include "cli/robustness_command.h"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "cli/graph_input.h"
#include "cli/options.h"
#include "distributed/distribution.h"
#include "distributed/resume.h"
#include "model/exact_json.h"
#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/out_of_memory.h"
#include "model/text_file.h"
#include "robustness/graph_io.h"
#include "robustness/milp.h"
#include "robustness/opb.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

struct RobustnessCommandOptions {
  std::string path;
  std::optional<int> r, s;
  bool profile = false;
  GraphInputOptions input;
  bool certificate = false;
  std::string algorithm = "portfolio";
  std::optional<double> time_limit;
  bool json = false;
  bool omit_times = false;
  std::string resume;
  bool progress = false;
  std::string export_lp;
  std::string export_opb;
  CommandMode mode = CommandMode::kRun;
};

// The largest --time-limit, 10^7 s (116 days): far beyond any run, and
// small enough that the deadline, now plus the limit in the steady clock's
// nanoseconds, cannot overflow.
constexpr double kMaxTimeLimitSeconds = 1e7;

// The largest --r: no graph the decision searches has more than kMaxSat
// agents, and none of n agents is r-robust for r > ceil(n/2).
constexpr int kMaxR = (kMaxSat + 1) / 2;

// How often the progress line is printed.
constexpr auto kProgressPeriod = std::chrono::seconds(2);

std::vector<int> OneBased(const std::vector<int>& a) {
  std::vector<int> b;
  for (int v : a) b.push_back(v + 1);
  return b;
}

nlohmann::ordered_json PairJson(const RobustnessPair& p) {
  return {{"S1", OneBased(p.s1)},
          {"S2", OneBased(p.s2)},
          {"X1", OneBased(p.x1)},
          {"X2", OneBased(p.x2)},
          {"r", p.r}};
}

std::string PairText(const RobustnessPair& p) {
  return fmt::format("S1 = {{{}}}, S2 = {{{}}}, X^{}_S1 = {{{}}}, X^{}_S2 = {{{}}}",
                     fmt::join(OneBased(p.s1), ","), fmt::join(OneBased(p.s2), ","), p.r,
                     fmt::join(OneBased(p.x1), ","), p.r, fmt::join(OneBased(p.x2), ","));
}

nlohmann::ordered_json ProofJson(const RobustnessProof& p) {
  nlohmann::ordered_json j = {{"condition", ProofKindName(p.kind)}, {"r", p.r}};
  if (p.kind == RobustnessProof::Kind::kPercolatingSeed) j["seed"] = OneBased(p.seed);
  return j;
}

// What the proof shows, for a graph of n agents.
std::string ProofText(const RobustnessProof& p, int n) {
  if (p.kind == RobustnessProof::Kind::kMinInDegree) {
    return fmt::format(
        "(r,s)-robust for r <= {} and every s: every agent has at least "
        "floor(n/2) + {} - 1 = {} in-neighbours (minimum in-degree)",
        p.r, p.r, n / 2 + p.r - 1);
  }
  return fmt::format(
      "{}-robust, hence (r,s)-robust for r + s - 1 <= {}: every {} of the seed "
      "{{{}}} close to all agents (percolating seed)",
      p.r, p.r, p.r, fmt::join(OneBased(p.seed), ","));
}

RobustnessOptions MakeOptions(const RobustnessCommandOptions& o) {
  RobustnessOptions ro;
  ro.algorithm = ParseChoice("--algorithm", o.algorithm, kRobustnessAlgorithmNames);
  ro.stop_at_signal = true;
  if (o.time_limit) {
    ro.deadline = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(*o.time_limit));
  }
  return ro;
}

// A text answer's wall time, " (0.123 s)", or nothing with --omit-times.
std::string Seconds(const RobustnessCommandOptions& o, double seconds) {
  return o.omit_times ? std::string() : fmt::format(" ({:.3f} s)", seconds);
}

// Why an answer is undecided: a received signal, else the time limit.
std::string Undecided(const RobustnessCommandOptions& o) {
  if (const int signal = InterruptSignal(); signal != 0) {
    return fmt::format("undecided, interrupted by {}", SignalName(signal));
  }
  return fmt::format("undecided within {} s", *o.time_limit);
}

// The bounds of a profile, in the words of the undecided answer: "max r in
// 4..4, largest s per r 1:16 2:1..11 ...".
std::string ProfileBoundsText(const RobustnessProfile& p) {
  std::string text = fmt::format("max r in {}..{}, largest s per r", p.max_r_lower, p.max_r_upper);
  for (size_t i = 0; i < p.s_upper.size(); ++i) {
    const int lo = p.s_lower[i], hi = p.s_upper[i];
    text += lo == hi ? fmt::format(" {}:{}", i + 1, hi) : fmt::format(" {}:{}..{}", i + 1, lo, hi);
  }
  return text;
}

// While alive (when enabled), prints "progress: graph N: T s; STATE" on
// stderr every kProgressPeriod from a thread of its own, for the graph
// begun last and not yet answered, T seconds after Begin(), STATE the last
// Begin() or Update() ("proven: ..."). The searches never wait for it:
// Update() only copies a string under the lock that the printing thread
// takes briefly. One thread serves a whole stream of graphs.
class ProgressReporter {
 public:
  explicit ProgressReporter(bool enabled) {
    if (enabled) thread_ = std::thread([this] { Print(); });
  }
  ~ProgressReporter() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) thread_.join();
  }
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  bool enabled() const { return thread_.joinable(); }
  // Graph `index` starts.
  void Begin(int index, std::string state) {
    if (!enabled()) return;
    std::lock_guard lock(mutex_);
    index_ = index;
    start_ = std::chrono::steady_clock::now();
    state_ = std::move(state);
  }
  void Update(std::string state) {
    if (!enabled()) return;
    std::lock_guard lock(mutex_);
    state_ = std::move(state);
  }
  // The graph begun last is answered: nothing to print until the next.
  void End() {
    if (!enabled()) return;
    std::lock_guard lock(mutex_);
    index_ = 0;
  }

 private:
  void Print() {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, kProgressPeriod, [this] { return done_; })) {
      if (index_ == 0) continue;
      const std::string line = fmt::format(
          "progress: graph {}: {:.0f} s; {}\n", index_,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(), state_);
      lock.unlock();  // a slow stderr must not hold up Update()
      std::fputs(line.c_str(), stderr);
      std::fflush(stderr);
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  int index_ = 0;  // 0: no graph in progress
  std::chrono::steady_clock::time_point start_;
  std::string state_;
  std::thread thread_;
};

// The output of one graph: its lines, and whether its answer is decided
// (complete, for a profile).
struct GraphAnswer {
  std::string text;
  bool decided = false;
};

// The answer for graph `index`.
GraphAnswer Decide(const RobustnessCommandOptions& o, const Digraph& g, int64_t index,
                   ProgressReporter& progress) {
  const Activity activity("deciding robustness");
  auto start = std::chrono::steady_clock::now();
  const int s = o.s.value_or(1);
  progress.Begin(index, fmt::format("({},{})-robust: not decided yet", *o.r, s));
  RobustnessDecision d = DecideRobustness(g, *o.r, s, MakeOptions(o));
  progress.End();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool decided = d.verdict != Verdict::kUndecided;
  std::string status = d.verdict == Verdict::kRobust      ? "robust"
                       : d.verdict == Verdict::kNotRobust ? "not robust"
                                                          : Undecided(o);
  if (o.json) {
    nlohmann::json j = {{"agents", g.num_agents()},
                        {"edges", g.num_edges()},
                        {"r", *o.r},
                        {"s", s},
                        {"status", status}};
    if (!o.omit_times) j["seconds"] = seconds;
    j["robust"] = d.verdict == Verdict::kUndecided ? nlohmann::json(nullptr)
                                                   : nlohmann::json(d.verdict == Verdict::kRobust);
    if (o.certificate && d.certificate) j["certificate"] = PairJson(*d.certificate);
    if (o.certificate && d.proof) j["proof"] = ProofJson(*d.proof);
    return {j.dump() + "\n", decided};
  }
  std::string text = fmt::format("graph {}: {} agents, {} edges: ({},{})-robust: {}{}\n", index,
                                 g.num_agents(), g.num_edges(), *o.r, s,
                                 d.verdict == Verdict::kRobust      ? "yes"
                                 : d.verdict == Verdict::kNotRobust ? "no"
                                                                    : status,
                                 Seconds(o, seconds));
  if (o.certificate && d.certificate) {
    text += fmt::format("  certificate: {}\n", PairText(*d.certificate));
  }
  if (o.certificate && d.proof) {
    text += fmt::format("  proof: {}\n", ProofText(*d.proof, g.num_agents()));
  }
  return {text, decided};
}

// The profile of graph `index`.
GraphAnswer Profile(const RobustnessCommandOptions& o, const Digraph& g, int64_t index,
                    ProgressReporter& progress) {
  const Activity activity("computing the robustness profile");
  auto start = std::chrono::steady_clock::now();
  progress.Begin(index, "proven: nothing yet");
  RobustnessOptions options = MakeOptions(o);
  if (progress.enabled()) {
    options.on_profile_bounds = [&](const RobustnessProfile& bounds) {
      progress.Update("proven: " + ProfileBoundsText(bounds));
    };
  }
  RobustnessProfile p = ComputeProfile(g, options);
  progress.End();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int rmax = static_cast<int>(p.s_upper.size());
  if (o.json) {
    // Ordered, so that the entries of r appear as 1, 2, ..., 10 rather than
    // in string order; the keys of the line are inserted alphabetically.
    using Ordered = nlohmann::ordered_json;
    Ordered j = {{"agents", g.num_agents()}};
    if (o.certificate) {
      Ordered certs = Ordered::object();
      for (int r = 1; r <= rmax; ++r) {
        if (p.witness[r - 1]) certs[std::to_string(r)] = PairJson(*p.witness[r - 1]);
      }
      j["certificates"] = certs;
      Ordered proofs = Ordered::array();
      for (const RobustnessProof& proof : p.proofs) proofs.push_back(ProofJson(proof));
      j["proofs"] = proofs;
    }
    j["edges"] = g.num_edges();
    Ordered prof = Ordered::object();
    if (p.complete()) {
      j["max_r"] = p.max_r_upper;
      for (int r = 1; r <= rmax; ++r) prof[std::to_string(r)] = p.s_upper[r - 1];
      j["profile"] = prof;
    } else {
      j["max_r_bounds"] = {p.max_r_lower, p.max_r_upper};
      for (int r = 1; r <= rmax; ++r) {
        prof[std::to_string(r)] = {p.s_lower[r - 1], p.s_upper[r - 1]};
      }
      j["profile_bounds"] = prof;
    }
    if (!o.omit_times) j["seconds"] = seconds;
    if (!p.complete()) j["status"] = Undecided(o);
    return {j.dump() + "\n", p.complete()};
  }
  std::string text;
  if (p.complete()) {
    std::string prof;
    for (int r = 1; r <= rmax; ++r) prof += fmt::format(" {}:{}", r, p.s_upper[r - 1]);
    text = fmt::format("graph {}: {} agents, {} edges, max r {}, largest s per r{}{}\n", index,
                       g.num_agents(), g.num_edges(), p.max_r_upper, prof, Seconds(o, seconds));
  } else {
    text = fmt::format("graph {}: {} agents, {} edges: {}; proven: {}{}\n", index, g.num_agents(),
                       g.num_edges(), Undecided(o), ProfileBoundsText(p), Seconds(o, seconds));
  }
  if (o.certificate) {
    for (const RobustnessProof& proof : p.proofs) {
      text += fmt::format("  proof: {}\n", ProofText(proof, g.num_agents()));
    }
    for (int r = 1; r <= rmax; ++r) {
      if (p.witness[r - 1]) {
        text += fmt::format("  r = {}: not ({},{})-robust: {}\n", r, r, p.s_upper[r - 1] + 1,
                            PairText(*p.witness[r - 1]));
      }
    }
  }
  return {text, p.complete()};
}

// Writes text_of(g) for the one graph g of `graphs` to `path`; `flag` names
// the export option in errors.
void Export(const char* flag, const std::string& path, const std::vector<Digraph>& graphs,
            const std::function<std::string(const Digraph&)>& text_of) {
  if (graphs.size() != 1) {
    throw InputError(flag, fmt::format("needs exactly one graph, got {}", graphs.size()));
  }
  WriteTextFile(path, text_of(graphs[0]), flag);
}

// What an earlier, possibly cut, output of this run holds (--resume): its
// first `graphs` answers, in `bytes`.
struct Held {
  size_t graphs = 0;
  size_t bytes = 0;
};

// Reads the output at o.resume: every answer must be of this run's graphs,
// in order (the index of a text answer, and the agents and edges of
// either, the same). An answer cut short by a signal, a last line cut or
// not parseable, and with --certificate in text the last answer (whose
// certificate lines may be cut) are dropped and computed again.
Held ReadHeld(const RobustnessCommandOptions& o, const std::vector<Digraph>& graphs) {
  const Activity activity(fmt::format("reading {}", o.resume));
  const std::string text = ReadHeldOutput(o.resume, "--resume");
  const std::vector<std::string_view> lines = HeldLines(text);
  Held held;
  size_t bytes = 0;  // through the line read last
  for (size_t k = 0; k < lines.size(); ++k) {
    const std::string where = fmt::format("{}:{}", o.resume, k + 1);
    const std::string_view line = lines[k];
    if (!o.json && line.starts_with("  ")) {
      if (held.graphs == 0) throw InputError("--resume", where + ": not an answer's line");
      bytes += line.size() + 1;
      held.bytes = bytes;
      continue;
    }
    int agents = -1;
    int64_t edges = -1;
    bool interrupted = false;
    if (o.json) {
      nlohmann::json j;
      try {
        j = internal::ParseJson(line, where);
      } catch (const InputError&) {
        if (k + 1 == lines.size()) break;  // the last line, not trusted
        throw InputError("--resume", where + ": not a line of dpmsr robustness --json");
      }
      if (!j.is_object() || !j.contains("agents") || !j["agents"].is_number_integer() ||
          !j.contains("edges") || !j["edges"].is_number_integer()) {
        throw InputError("--resume", where + ": not a line of dpmsr robustness --json");
      }
      agents = j["agents"].get<int>();
      edges = j["edges"].get<int64_t>();
      interrupted = j.contains("status") && j["status"].is_string() &&
                    j["status"].get<std::string>().find("interrupted by") != std::string::npos;
    } else {
      const std::string prefix = fmt::format("graph {}: ", held.graphs + 1);
      if (!line.starts_with(prefix) || std::sscanf(std::string(line.substr(prefix.size())).c_str(),
                                                   "%d agents, %ld edges", &agents, &edges) != 2) {
        if (k + 1 == lines.size()) break;
        throw InputError("--resume",
                         fmt::format("{}: expected the answer \"{}...\"", where, prefix));
      }
      interrupted = line.find(", interrupted by ") != std::string_view::npos;
    }
    if (interrupted) break;
    if (held.graphs >= graphs.size() || graphs[held.graphs].num_agents() != agents ||
        graphs[held.graphs].num_edges() != edges) {
      throw InputError(
          "--resume",
          held.graphs >= graphs.size()
              ? fmt::format("{}: an answer beyond the input's {} graphs", where, graphs.size())
              : fmt::format("{}: an answer of {} agents and {} edges, but the input's graph {} "
                            "has {} and {} (not an output of this input)",
                            where, agents, edges, held.graphs + 1, graphs[held.graphs].num_agents(),
                            graphs[held.graphs].num_edges()));
    }
    ++held.graphs;
    bytes += line.size() + 1;
    held.bytes = bytes;
  }
  if (!o.json && o.certificate && held.graphs > 0) {
    // The last answer's certificate lines may be cut: it starts again.
    --held.graphs;
    const std::string prefix = fmt::format("graph {}: ", held.graphs + 1);
    const size_t before = text.rfind("\n" + prefix, held.bytes);
    held.bytes = before == std::string::npos ? 0 : before + 1;
  }
  return held;
}

void RunRobustnessCommand(const RobustnessCommandOptions& o) {
  Distribution& distribution = CurrentDistribution();
  if (o.path.empty()) throw InputError("FILE", "give a graph file, or - for stdin");
  if (o.r && o.profile) throw InputError("--profile", "give either --r (and --s) or --profile");
  if (o.s && !o.r) throw InputError("--s", "needs --r");
  // (Also refuses nan and inf.)
  if (o.time_limit && !(*o.time_limit > 0 && *o.time_limit <= kMaxTimeLimitSeconds)) {
    throw InputError("--time-limit", fmt::format("must be in (0, {}] seconds, got {}",
                                                 kMaxTimeLimitSeconds, *o.time_limit));
  }
  ParseChoice("--algorithm", o.algorithm, kRobustnessAlgorithmNames);
  if (distribution.size() > 1) {
    for (const auto& [flag, path] :
         {std::pair("--export-lp", o.export_lp), std::pair("--export-opb", o.export_opb)}) {
      if (!path.empty()) throw InputError(flag, "runs in one process: run it without mpirun");
    }
  }
  if (!o.resume.empty() && !(o.export_lp.empty() && o.export_opb.empty())) {
    throw InputError("--resume", "continues a stream's answers, not an export");
  }
  // The root reads and checks the input; the other ranks get its graphs.
  const auto shared_graphs = std::make_shared<std::vector<Digraph>>();
  std::vector<Digraph>& graphs = *shared_graphs;
  if (distribution.is_root()) graphs = ReadGraphFile(o.input, o.path);
  // s counts agents: the decision takes 1 <= s <= n, so an s beyond some
  // graph is refused before any graph is decided. An r beyond ceil(n/2) is
  // a question with an answer, no (the two halves are a certificate): a
  // stream of graphs of several sizes answers its small graphs rather than
  // stopping at them, and the first is noted.
  bool noted = false;
  for (size_t i = 0; i < graphs.size(); ++i) {
    const int n = graphs[i].num_agents();
    if (o.s) CheckBounds("--s", *o.s, 1, n, fmt::format("the agents of graph {}", i + 1));
    if (o.r && !noted && *o.r > (n + 1) / 2 && o.export_lp.empty() && o.export_opb.empty()) {
      fmt::print(std::cerr,
                 "warning: --r: {} is above ceil(n/2) = {} for graph {} ({} agents), which is "
                 "therefore not {}-robust{}\n",
                 *o.r, (n + 1) / 2, i + 1, n, *o.r,
                 graphs.size() > 1 ? " (nor is any later graph of fewer than 2r - 1 agents)" : "");
      noted = true;
    }
  }
  if (!o.export_lp.empty() && !o.export_opb.empty()) {
    throw InputError("--export-opb", "give either --export-lp or --export-opb");
  }
  if (!o.export_opb.empty()) {
    if (!o.r)
      throw InputError("--export-opb", "needs --r: the formula asks whether the graph is r-robust");
    if (o.s && *o.s != 1) {
      throw InputError("--s", fmt::format("--export-opb asks (r,1)-robustness only, got {}", *o.s));
    }
  }
  Held held;
  if (!o.resume.empty() && distribution.is_root()) held = ReadHeld(o, graphs);
  BeginWork(o.mode);
  if (!o.export_opb.empty()) {
    Export("--export-opb", o.export_opb, graphs,
           [&](const Digraph& g) { return ClosedPairsOpb(g, *o.r); });
    return;
  }
  if (!o.export_lp.empty()) {
    Export("--export-lp", o.export_lp, graphs,
           [&](const Digraph& g) { return o.r ? MinCostLp(g, *o.r) : MaxRobustnessLp(g); });
    return;
  }
  const size_t total = graphs.size();
  size_t answered = held.graphs;  // in full, before a signal
  std::optional<StreamOutput> out;
  if (distribution.is_root()) {
    if (o.resume.empty()) {
      out.emplace();
    } else {
      out.emplace(o.resume, static_cast<int64_t>(held.bytes), "--resume");
    }
  }
  // One process shows the bounds proven so far; ranks do not.
  auto progress = std::make_shared<ProgressReporter>(distribution.size() == 1 &&
                                                     (o.progress || isatty(STDERR_FILENO) == 1));
  WorkStream stream;
  for (size_t k = held.graphs; k < total; ++k) {
    // On MPI ranks the graph itself; in one process its index, so that no
    // graph is copied.
    stream.payloads.push_back(nlohmann::json{
        {distribution.size() > 1 ? "digraph6" : "at",
         distribution.size() > 1 ? nlohmann::json(ToDigraph6(graphs[k])) : nlohmann::json(k)},
        {"index", k + 1}}.dump());
  }
  stream.work = [o, progress, shared_graphs](const std::string& payload) {
    const nlohmann::json in = nlohmann::json::parse(payload);
    std::optional<Digraph> parsed;
    if (!in.contains("at")) {
      parsed = ParseDigraph6(in["digraph6"].get<std::string>(), "the graph handed out");
    }
    const Digraph& g = parsed ? *parsed : (*shared_graphs)[in["at"].get<size_t>()];
    const int64_t index = in["index"].get<int64_t>();
    const GraphAnswer answer =
        o.r ? Decide(o, g, index, *progress) : Profile(o, g, index, *progress);
    return nlohmann::json{{"text", answer.text}, {"decided", answer.decided}}.dump();
  };
  const auto stopped_at = [&](size_t index) {
    std::string where =
        fmt::format("stopped at graph {} of {}; {} answered in full", index, total, answered);
    if (!o.resume.empty()) {
      where += fmt::format("; rerun the same command to continue {}", o.resume);
    } else if (distribution.size() > 1) {
      where += "; rerun with --resume FILE to continue an output FILE";
    }
    return where;
  };
  stream.emit = [&](int64_t i, const std::string& bytes) {
    const nlohmann::json result = nlohmann::json::parse(bytes);
    out->Write(result["text"].get<std::string>());
    const bool decided = result["decided"].get<bool>();
    if (const int signal = InterruptSignal(); signal != 0) {
      // The answer printed stands (undecided, with what was proven); the
      // exit status says the run was cut short.
      if (decided) ++answered;
      throw Interrupted(signal, stopped_at(held.graphs + i + 1));
    }
    ++answered;
  };
  stream.interrupted_where = [&](int64_t emitted) { return stopped_at(held.graphs + emitted + 1); };
  distribution.Run(stream);
  if (out) out->Close();
}

}  // namespace

void AddRobustnessCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<RobustnessCommandOptions>();
  o->mode = mode;
  CLI::App* cmd =
      app.add_subcommand("robustness", "Exact (r,s)-robustness: decide, profile, certify");
  cmd->add_option("FILE", o->path, "graph file, or - for standard input");
  AddBoundedOption(cmd, "--r", &o->r, 1, kMaxR,
                   "decide (r,s)-robustness for this r, {range} (above ceil(n/2): no)",
                   fmt::format("no graph robustness searches is more than {}-robust", kMaxR));
  AddBoundedOption(cmd, "--s", &o->s, 1, kMaxSat,
                   "with --r: the s to decide, {range} and at most each graph's agents "
                   "(default 1)",
                   "the agents of the largest graph robustness searches");
  cmd->add_flag("--profile", o->profile,
                "largest s for each r = 1..ceil(n/2) and the largest r (default)");
  AddGraphInputOptions(cmd, &o->input, "scenario, edgelist, graph6 or digraph6");
  cmd->add_flag("--certificate", o->certificate,
                "print a violating pair (S1, S2) with X^r_S1, X^r_S2, and the "
                "sufficient conditions that proved robustness without search");
  cmd->add_option("--algorithm", o->algorithm,
                  fmt::format("portfolio (default: sufficient conditions, then bnb and "
                              "sat side by side, n <= {}), bnb (n <= {}), sat (n <= {}) or "
                              "exhaustive (n <= {})",
                              kMaxSat, kMaxBranchAndBound, kMaxSat, kMaxExhaustive));
  cmd->add_option("--time-limit", o->time_limit,
                  fmt::format("seconds per graph, at most {}; then 'undecided within N s' and "
                              "proven bounds",
                              kMaxTimeLimitSeconds));
  cmd->add_flag("--json", o->json, "one JSON line per graph");
  cmd->add_flag("--omit-times", o->omit_times,
                "leave out the wall times (seconds), so that outputs compare byte for byte");
  cmd->add_option("--resume", o->resume,
                  "write to FILE, continuing the answers an earlier run of the same command left "
                  "there (a cut last answer dropped), or all of them when absent");
  cmd->add_flag("--progress", o->progress,
                "print the bounds proven so far on stderr every 2 s (the default when stderr "
                "is a terminal)");
  cmd->add_option("--export-lp", o->export_lp,
                  "write the Usevitch-Panagou MILP (LP format) instead: the (r,s) "
                  "programme with --r, else the largest-r programme");
  cmd->add_option("--export-opb", o->export_opb,
                  "with --r: write the question 'two disjoint closed sets?' as a "
                  "pseudo-Boolean problem (OPB) instead; unsatisfiable iff r-robust");
  cmd->callback([o] { RunRobustnessCommand(*o); });
}

}  // namespace dpmsr
