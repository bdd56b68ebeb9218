#include "cli/graph_command.h"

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
#include "model/input_error.h"
#include "model/out_of_memory.h"
#include "model/text_file.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"

namespace dpmsr {
namespace {

struct GraphOptions {
  std::string path;
  std::string construction;
  std::optional<int> agents, k, r, f;
  std::optional<double> p;
  std::optional<uint64_t> seed;
  GraphInputOptions input;
  std::string to = "edgelist";
  CommandMode mode = CommandMode::kRun;
};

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

// Builds the checked construction: the work of the command (BeginWork),
// whose activity an out-of-memory error names ("building the kin
// construction of 100 agents").
template <typename Build>
Digraph Built(CommandMode mode, const std::string& activity, Build build) {
  BeginWork(mode);
  const Activity doing(activity);
  return build();
}

// "building the NAME construction of N agents".
std::string Building(const std::string& name, int n) {
  return fmt::format("building the {} construction of {} agents", name, n);
}

Digraph Construct(const GraphOptions& o) {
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
    if (n < 1 || n > kMaxGraphAgents) {
      throw InputError("--agents", fmt::format("must be in 1..{}, got {}", kMaxGraphAgents, n));
    }
  }
  if (name == "complete") return Built(o.mode, Building(name, n), [&] { return CompleteGraph(n); });
  if (name == "fig1")
    return Built(o.mode, "building the fig1 construction", [] { return Fig1Graph(); });
  if (name == "proposition") {
    const int f = Require(o.f, "--f", name);
    if (f < 1 || 7L * f > kMaxGraphAgents) {
      throw InputError("--f",
                       fmt::format("must be in 1..{} (7f agents), got {}", kMaxGraphAgents / 7, f));
    }
    return Built(o.mode, fmt::format("building the proposition construction for f = {}", f),
                 [&] { return PropositionGraph(f, LiteralPropositionWiring(f)); });
  }
  if (name == "circulant") {
    const int k = Require(o.k, "--k", name);
    if (k < 1 || 2L * k > n - 1) {
      throw InputError("--k", fmt::format("must satisfy 1 <= k and 2k <= agents - 1 = {}, "
                                          "got {}",
                                          n - 1, k));
    }
    return Built(o.mode, Building(name, n), [&] { return CirculantGraph(n, k); });
  }
  if (name == "attachment") {
    const int r = Require(o.r, "--r", name);
    if (r < 1 || 2L * r - 1 > n) {
      throw InputError("--r", fmt::format("must satisfy 1 <= r and 2r - 1 <= agents = {}, "
                                          "got {}",
                                          n, r));
    }
    return Built(o.mode, Building(name, n),
                 [&] { return PreferentialAttachmentGraph(n, r, seed); });
  }
  if (name == "er") {
    const double p = Require(o.p, "--p", name);
    if (!(p >= 0 && p <= 1)) throw InputError("--p", fmt::format("must be in [0, 1], got {}", p));
    return Built(o.mode, Building(name, n), [&] { return ErdosRenyiDigraph(n, p, seed); });
  }
  const int k = Require(o.k, "--k", name);  // kin
  if (k < 0 || k >= n) {
    throw InputError("--k", fmt::format("must be in 0..agents - 1 = {}, got {}", n - 1, k));
  }
  return Built(o.mode, Building(name, n), [&] { return KInDigraph(n, k, seed); });
}

void Run(const GraphOptions& o) {
  if (o.path.empty() == o.construction.empty()) {
    throw InputError("--construction", "give either a graph FILE or --construction NAME");
  }
  if (o.input.format && o.path.empty()) throw InputError("--format", "only with a graph FILE");
  if (o.input.undirected && o.path.empty()) {
    throw InputError("--undirected", "only with a graph FILE");
  }
  if (o.to != "edgelist" && o.to != "graph6" && o.to != "digraph6" && o.to != "dot") {
    throw InputError("--to", fmt::format("unknown '{}' (edgelist, graph6, digraph6, dot)", o.to));
  }
  std::vector<Digraph> graphs;
  if (!o.construction.empty()) {
    graphs.push_back(Construct(o));
  } else {
    graphs = ReadGraphFile(o.input, o.path);
  }
  if ((o.to == "edgelist" || o.to == "dot") && graphs.size() != 1) {
    throw InputError("--to", fmt::format("{} holds one graph, the input has {}; use graph6 "
                                         "or digraph6",
                                         o.to, graphs.size()));
  }
  BeginWork(o.mode);
  const Activity activity(fmt::format("writing the {} as {}",
                                      o.construction.empty() ? "graphs" : "construction", o.to));
  for (const Digraph& g : graphs) {
    if (o.to == "edgelist") {
      std::cout << ToEdgeList(g);
    } else if (o.to == "dot") {
      std::cout << ToDot(g);
    } else if (o.to == "digraph6") {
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
  auto o = std::make_shared<GraphOptions>();
  o->mode = mode;
  CLI::App* cmd = app.add_subcommand(
      "graph", "Write a construction, or convert graphs, as edge list, graph6, digraph6 or DOT");
  cmd->add_option("FILE", o->path, "graph file to convert, or - for standard input");
  cmd->add_option("--construction", o->construction,
                  "complete, fig1, proposition, circulant, attachment, er or kin");
  cmd->add_option("--agents", o->agents,
                  "number of agents (complete, circulant, attachment, er, kin)");
  cmd->add_option("--k", o->k, "neighbours a side (circulant) or in-neighbours (kin)");
  cmd->add_option("--p", o->p, "edge probability (er)");
  cmd->add_option("--r", o->r, "the robustness the growth keeps (attachment)");
  cmd->add_option("--f", o->f, "malicious agents the proposition's graph is built for");
  cmd->add_option("--seed", o->seed, "seed of the random constructions (default 1)");
  AddGraphInputOptions(cmd, &o->input, "with FILE: scenario, edgelist, graph6 or digraph6");
  cmd->add_option("--to", o->to, "edgelist (default), graph6, digraph6 or dot");
  cmd->callback([o] { Run(*o); });
}

}  // namespace dpmsr
