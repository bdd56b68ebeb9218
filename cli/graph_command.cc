#include "cli/graph_command.h"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/graph_input.h"
#include "cli/options.h"
#include "model/input_error.h"
#include "model/names.h"
#include "model/out_of_memory.h"
#include "model/resource_limits.h"
#include "model/text_file.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"

namespace dpmsr {
namespace {

struct GraphCommandOptions {
  std::string path;
  std::string construction;
  std::optional<int> agents, k, r, f;
  std::optional<double> p;
  std::optional<uint64_t> seed;
  GraphInputOptions input;
  std::string to = "edgelist";
  CommandMode mode = CommandMode::kRun;
};

// The outputs of --to.
enum class OutputFormat { kEdgeList, kGraph6, kDigraph6, kDot };
constexpr NameTable<OutputFormat, 4> kOutputFormatNames = {{
    {"edgelist", OutputFormat::kEdgeList},
    {"graph6", OutputFormat::kGraph6},
    {"digraph6", OutputFormat::kDigraph6},
    {"dot", OutputFormat::kDot},
}};

// The parameters each construction takes (--seed is optional where listed).
const std::map<std::string, std::set<std::string>>& Parameters() {
  static const auto* kParameters = new std::map<std::string, std::set<std::string>>{
      {"complete", {"--agents"}},
      {"fig1", {}},
      {"proposition", {"--f"}},
      {"circulant", {"--agents", "--k"}},
      {"attachment", {"--agents", "--r", "--seed"}},
      {"er", {"--agents", "--p", "--seed"}},
      {"kin", {"--agents", "--k", "--seed"}},
  };
  return *kParameters;
}

template <typename T>
T Require(const std::optional<T>& value, const char* flag, const std::string& name) {
  if (!value) throw InputError(flag, fmt::format("the {} construction needs it", name));
  return *value;
}

// The bytes a construction of `edges` edges needs while it is built and
// written: the graph's edge list, in-neighbour lists and the output text
// (measured 26 to 33 bytes per edge on complete and proposition graphs of
// 10^6 edges, release build).
constexpr int64_t kBytesPerEdge = 48;

// Builds the checked construction of at most `edges` edges, refused as
// RequireMemory words it (naming `field`) when they would not fit: the
// work of the command (BeginWork), whose `activity` an out-of-memory error
// names ("building the kin construction of 100 agents").
template <typename Build>
Digraph Built(CommandMode mode, const char* field, const std::string& name, int64_t edges,
              const std::string& activity, Build build) {
  RequireMemory(field, fmt::format("the {} construction's {} edges", name, edges),
                edges * kBytesPerEdge);
  BeginWork(mode);
  const Activity doing(activity);
  return build();
}

// "building the NAME construction of N agents".
std::string Building(const std::string& name, int n) {
  return fmt::format("building the {} construction of {} agents", name, n);
}

Digraph Construct(const GraphCommandOptions& o) {
  const auto it = Parameters().find(o.construction);
  if (it == Parameters().end()) {
    throw InputError("--construction",
                     fmt::format("unknown '{}' (complete, fig1, proposition, circulant, "
                                 "attachment, er, kin)",
                                 o.construction));
  }
  const std::string& name = o.construction;
  const std::vector<std::pair<const char*, bool>> given = {
      {"--agents", o.agents.has_value()}, {"--k", o.k.has_value()}, {"--p", o.p.has_value()},
      {"--r", o.r.has_value()},           {"--f", o.f.has_value()}, {"--seed", o.seed.has_value()}};
  for (const auto& [flag, present] : given) {
    if (present && !it->second.contains(flag)) {
      throw InputError(flag, fmt::format("not a parameter of the {} construction", name));
    }
  }
  const uint64_t seed = o.seed.value_or(1);
  int n = 0;
  if (it->second.contains("--agents")) {
    n = Require(o.agents, "--agents", name);
  }
  const int64_t agents = n;
  if (name == "complete") {
    return Built(o.mode, "--agents", name, agents * (agents - 1), Building(name, n),
                 [&] { return CompleteGraph(n); });
  }
  if (name == "fig1") {
    return Built(o.mode, "--construction", name, 13, "building the fig1 construction",
                 [] { return Fig1Graph(); });
  }
  if (name == "proposition") {
    const int f = Require(o.f, "--f", name);
    // 7f agents and 7f(4f - 1) edges (counted on f = 1, 2, 10, 100).
    return Built(o.mode, "--f", name, int64_t{7} * f * (4 * int64_t{f} - 1),
                 fmt::format("building the proposition construction for f = {}", f),
                 [&] { return PropositionGraph(f, LiteralPropositionWiring(f)); });
  }
  if (name == "circulant") {
    const int k = Require(o.k, "--k", name);
    CheckBounds("--k", k, 1, (n - 1) / 2, "2k <= agents - 1");
    return Built(o.mode, "--agents", name, 2 * agents * k, Building(name, n),
                 [&] { return CirculantGraph(n, k); });
  }
  if (name == "attachment") {
    const int r = Require(o.r, "--r", name);
    CheckBounds("--r", r, 1, (n + 1) / 2, "2r - 1 <= agents");
    // K_{2r-1}, then 2r edges per further agent.
    const int64_t core = 2 * int64_t{r} - 1;
    return Built(o.mode, "--agents", name, core * (core - 1) + 2 * int64_t{r} * (agents - core),
                 Building(name, n), [&] { return PreferentialAttachmentGraph(n, r, seed); });
  }
  if (name == "er") {
    const double p = Require(o.p, "--p", name);
    if (!(p >= 0 && p <= 1)) throw InputError("--p", fmt::format("must be in [0, 1], got {}", p));
    // The expected p n (n - 1) edges and six standard deviations.
    const double expected = p * static_cast<double>(agents * (agents - 1));
    return Built(o.mode, "--agents", name,
                 static_cast<int64_t>(expected + 6 * std::sqrt(expected) + 16), Building(name, n),
                 [&] { return ErdosRenyiDigraph(n, p, seed); });
  }
  const int k = Require(o.k, "--k", name);  // kin
  CheckBounds("--k", k, 0, n - 1, "below the agents");
  return Built(o.mode, "--agents", name, agents * k, Building(name, n),
               [&] { return KInDigraph(n, k, seed); });
}

void RunGraphCommand(const GraphCommandOptions& o) {
  if (o.path.empty() == o.construction.empty()) {
    throw InputError("--construction", "give either a graph FILE or --construction NAME");
  }
  if (o.input.format && o.path.empty()) throw InputError("--format", "only with a graph FILE");
  if (o.input.undirected && o.path.empty()) {
    throw InputError("--undirected", "only with a graph FILE");
  }
  const OutputFormat to = ParseChoice("--to", o.to, kOutputFormatNames);
  std::vector<Digraph> graphs;
  if (!o.construction.empty()) {
    graphs.push_back(Construct(o));
  } else {
    graphs = ReadGraphFile(o.input, o.path);
  }
  if ((to == OutputFormat::kEdgeList || to == OutputFormat::kDot) && graphs.size() != 1) {
    throw InputError("--to", fmt::format("{} holds one graph, the input has {}; use graph6 "
                                         "or digraph6",
                                         o.to, graphs.size()));
  }
  BeginWork(o.mode);
  const Activity activity(fmt::format("writing the {} as {}",
                                      o.construction.empty() ? "graphs" : "construction", o.to));
  for (const Digraph& g : graphs) {
    if (to == OutputFormat::kEdgeList) {
      std::cout << ToEdgeList(g);
    } else if (to == OutputFormat::kDot) {
      std::cout << ToDot(g);
    } else if (to == OutputFormat::kDigraph6) {
      std::cout << ToDigraph6(g) << "\n";
    } else {
      try {
        std::cout << ToGraph6(g) << "\n";
      } catch (const std::invalid_argument& e) {
        throw InputError("--to", e.what());
      }
    }
  }
}

}  // namespace

void AddGraphCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<GraphCommandOptions>();
  o->mode = mode;
  CLI::App* cmd = app.add_subcommand(
      "graph", "Write a construction, or convert graphs, as edge list, graph6, digraph6 or DOT");
  cmd->add_option("FILE", o->path, "graph file to convert, or - for standard input");
  cmd->add_option("--construction", o->construction,
                  "complete, fig1, proposition, circulant, attachment, er or kin");
  AddBoundedOption(cmd, "--agents", &o->agents, 1, kMaxGraphAgents,
                   "number of agents, {range} (complete, circulant, attachment, er, kin)");
  cmd->add_option("--k", o->k,
                  "neighbours a side, 1..(agents - 1)/2 (circulant), or in-neighbours, "
                  "0..agents - 1 (kin)");
  cmd->add_option("--p", o->p, "edge probability in [0, 1] (er)");
  cmd->add_option("--r", o->r, "the robustness the growth keeps, 1..(agents + 1)/2 (attachment)");
  AddBoundedOption(cmd, "--f", &o->f, 1, kMaxGraphAgents / 7,
                   "malicious agents the proposition's graph is built for, {range} (7f agents)",
                   "7f agents");
  AddSeedOption(cmd, "--seed", &o->seed, "seed of the random constructions, {range} (default 1)");
  AddGraphInputOptions(cmd, &o->input, "with FILE: scenario, edgelist, graph6 or digraph6");
  cmd->add_option("--to", o->to,
                  fmt::format("{} (default {})", NamesList(kOutputFormatNames, ", "),
                              kOutputFormatNames[0].name));
  cmd->callback([o] { RunGraphCommand(*o); });
}

}  // namespace dpmsr
