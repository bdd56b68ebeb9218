#include "cli/robustness_command.h"

#include <chrono>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "cli/graph_input.h"
#include "model/input_error.h"
#include "model/out_of_memory.h"
#include "model/text_file.h"
#include "robustness/graph_io.h"
#include "robustness/milp.h"
#include "robustness/opb.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

struct CliOptions {
  std::string path;
  std::optional<int> r, s;
  bool profile = false;
  GraphInputOptions input;
  bool certificate = false;
  std::string algorithm = "portfolio";
  std::optional<double> time_limit;
  bool json = false;
  std::string export_lp;
  std::string export_opb;
  CommandMode mode = CommandMode::kRun;
};

// The largest --time-limit, 10^7 s (116 days): far beyond any run, and
// small enough that the deadline, now plus the limit in the steady clock's
// nanoseconds, cannot overflow.
constexpr double kMaxTimeLimitSeconds = 1e7;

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

RobustnessOptions MakeOptions(const CliOptions& o) {
  RobustnessOptions ro;
  ro.algorithm = ParseRobustnessAlgorithm(o.algorithm);
  if (o.time_limit) {
    ro.deadline = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(*o.time_limit));
  }
  return ro;
}

std::string Undecided(const CliOptions& o) {
  return fmt::format("undecided within {} s", *o.time_limit);
}

void Decide(const CliOptions& o, const Digraph& g, int index) {
  const Activity activity("deciding robustness");
  auto start = std::chrono::steady_clock::now();
  RobustnessDecision d = DecideRobustness(g, *o.r, o.s.value_or(1), MakeOptions(o));
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int s = o.s.value_or(1);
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
    return;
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
}

void Profile(const CliOptions& o, const Digraph& g, int index) {
  const Activity activity("computing the robustness profile");
  auto start = std::chrono::steady_clock::now();
  RobustnessProfile p = ComputeProfile(g, MakeOptions(o));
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
    return;
  }
  std::string prof;
  for (int r = 1; r <= rmax; ++r) {
    int lo = p.s_lower[r - 1], hi = p.s_upper[r - 1];
    prof += lo == hi ? fmt::format(" {}:{}", r, hi) : fmt::format(" {}:{}..{}", r, lo, hi);
  }
  if (p.complete()) {
    fmt::print("graph {}: {} agents, {} edges, max r {}, largest s per r{} ({:.3f} s)\n", index,
               g.num_agents(), g.num_edges(), p.max_r_upper, prof, seconds);
  } else {
    fmt::print(
        "graph {}: {} agents, {} edges: {}; proven: max r in {}..{}, "
        "largest s per r{} ({:.3f} s)\n",
        index, g.num_agents(), g.num_edges(), Undecided(o), p.max_r_lower, p.max_r_upper, prof,
        seconds);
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

void Run(const CliOptions& o) {
  if (o.path.empty()) throw InputError("FILE", "give a graph file, or - for stdin");
  if (o.r && o.profile) throw InputError("--profile", "give either --r (and --s) or --profile");
  if (o.s && !o.r) throw InputError("--s", "needs --r");
  if (o.r && *o.r <= 0) throw InputError("--r", fmt::format("must be >= 1, got {}", *o.r));
  if (o.s && *o.s <= 0) throw InputError("--s", fmt::format("must be >= 1, got {}", *o.s));
  // (Also refuses nan and inf.)
  if (o.time_limit && !(*o.time_limit > 0 && *o.time_limit <= kMaxTimeLimitSeconds)) {
    throw InputError("--time-limit", fmt::format("must be in (0, {}] seconds, got {}",
                                                 kMaxTimeLimitSeconds, *o.time_limit));
  }
  ParseRobustnessAlgorithm(o.algorithm);
  std::vector<Digraph> graphs = ReadGraphFile(o.input, o.path);
  for (const Digraph& g : graphs) {
    if (o.s && *o.s > g.num_agents()) {
      throw InputError("--s", fmt::format("must be <= n = {}, got {}", g.num_agents(), *o.s));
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
  int index = 0;
  for (const Digraph& g : graphs) {
    ++index;
    if (o.r) {
      Decide(o, g, index);
    } else {
      Profile(o, g, index);
    }
  }
}

}  // namespace

void AddRobustnessCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<CliOptions>();
  o->mode = mode;
  CLI::App* cmd =
      app.add_subcommand("robustness", "Exact (r,s)-robustness: decide, profile, certify");
  cmd->add_option("FILE", o->path, "graph file, or - for standard input");
  cmd->add_option("--r", o->r, "decide (r,s)-robustness for this r (>= 1)");
  cmd->add_option("--s", o->s, "with --r: the s to decide (1..n, default 1)");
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
  cmd->add_option("--export-lp", o->export_lp,
                  "write the Usevitch-Panagou MILP (LP format) instead: the (r,s) "
                  "programme with --r, else the largest-r programme");
  cmd->add_option("--export-opb", o->export_opb,
                  "with --r: write the question 'two disjoint closed sets?' as a "
                  "pseudo-Boolean problem (OPB) instead; unsatisfiable iff r-robust");
  cmd->callback([o] { Run(*o); });
}

}  // namespace dpmsr
