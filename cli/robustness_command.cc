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

// Prints the answer for graph `index`; returns whether it is decided.
bool Decide(const RobustnessCommandOptions& o, const Digraph& g, int index,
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
    nlohmann::json j = {{"agents", g.num_agents()}, {"edges", g.num_edges()}, {"r", *o.r}, {"s", s},
                        {"status", status},         {"seconds", seconds}};
    j["robust"] = d.verdict == Verdict::kUndecided ? nlohmann::json(nullptr)
                                                   : nlohmann::json(d.verdict == Verdict::kRobust);
    if (o.certificate && d.certificate) j["certificate"] = PairJson(*d.certificate);
    if (o.certificate && d.proof) j["proof"] = ProofJson(*d.proof);
    std::cout << j.dump() << "\n";
    return decided;
  }
  fmt::print("graph {}: {} agents, {} edges: ({},{})-robust: {} ({:.3f} s)\n", index,
             g.num_agents(), g.num_edges(), *o.r, s,
             d.verdict == Verdict::kRobust      ? "yes"
             : d.verdict == Verdict::kNotRobust ? "no"
                                                : status,
             seconds);
  if (o.certificate && d.certificate) {
    fmt::print("  certificate: {}\n", PairText(*d.certificate));
  }
  if (o.certificate && d.proof) {
    fmt::print("  proof: {}\n", ProofText(*d.proof, g.num_agents()));
  }
  return decided;
}

// Prints the profile of graph `index`; returns whether it is complete.
bool Profile(const RobustnessCommandOptions& o, const Digraph& g, int index,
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
    j["seconds"] = seconds;
    if (!p.complete()) j["status"] = Undecided(o);
    std::cout << j.dump() << "\n";
    return p.complete();
  }
  if (p.complete()) {
    std::string prof;
    for (int r = 1; r <= rmax; ++r) prof += fmt::format(" {}:{}", r, p.s_upper[r - 1]);
    fmt::print("graph {}: {} agents, {} edges, max r {}, largest s per r{} ({:.3f} s)\n", index,
               g.num_agents(), g.num_edges(), p.max_r_upper, prof, seconds);
  } else {
    fmt::print("graph {}: {} agents, {} edges: {}; proven: {} ({:.3f} s)\n", index, g.num_agents(),
               g.num_edges(), Undecided(o), ProfileBoundsText(p), seconds);
  }
  if (o.certificate) {
    for (const RobustnessProof& proof : p.proofs) {
      fmt::print("  proof: {}\n", ProofText(proof, g.num_agents()));
    }
    for (int r = 1; r <= rmax; ++r) {
      if (p.witness[r - 1]) {
        fmt::print("  r = {}: not ({},{})-robust: {}\n", r, r, p.s_upper[r - 1] + 1,
                   PairText(*p.witness[r - 1]));
      }
    }
  }
  return p.complete();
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

void RunRobustnessCommand(const RobustnessCommandOptions& o) {
  if (o.path.empty()) throw InputError("FILE", "give a graph file, or - for stdin");
  if (o.r && o.profile) throw InputError("--profile", "give either --r (and --s) or --profile");
  if (o.s && !o.r) throw InputError("--s", "needs --r");
  // (Also refuses nan and inf.)
  if (o.time_limit && !(*o.time_limit > 0 && *o.time_limit <= kMaxTimeLimitSeconds)) {
    throw InputError("--time-limit", fmt::format("must be in (0, {}] seconds, got {}",
                                                 kMaxTimeLimitSeconds, *o.time_limit));
  }
  ParseChoice("--algorithm", o.algorithm, kRobustnessAlgorithmNames);
  std::vector<Digraph> graphs = ReadGraphFile(o.input, o.path);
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
  const int total = static_cast<int>(graphs.size());
  int answered = 0;  // in full, before a signal
  ProgressReporter progress(o.progress || isatty(STDERR_FILENO) == 1);
  for (const Digraph& g : graphs) {
    const int index = answered + 1;
    const bool decided = o.r ? Decide(o, g, index, progress) : Profile(o, g, index, progress);
    if (const int signal = InterruptSignal(); signal != 0) {
      // The answer printed stands (undecided, with what was proven); the
      // exit status says the run was cut short.
      if (decided) ++answered;
      FlushStandardOutput();
      throw Interrupted(signal, fmt::format("stopped at graph {} of {}; {} answered in full", index,
                                            total, answered));
    }
    ++answered;
  }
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
