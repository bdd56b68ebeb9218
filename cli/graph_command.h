// `dpmsr graph (--construction NAME [--agents N] [--k K] [--p P] [--r R]
//  [--f F] [--seed S] | FILE|- [--format F] [--undirected]) [--to edgelist|graph6|digraph6|dot]`:
// writes a construction of robustness/constructions.h, or converts the graphs
// of a file, to standard output (edge list by default), e.g.
//   dpmsr graph --construction kin --agents 100 --k 9 --seed 1 |
//     dpmsr robustness - --format edgelist --r 5
//
// Constructions and the parameters each takes (all others are refused):
//   complete --agents N          K_N
//   fig1                         the five-agent graph of Fig. 1
//   proposition --f F            Proposition `Prop: Asynch2frobust`, literal
//                                wiring (7F agents)
//   circulant --agents N --k K   i receives i +- 1..K (mod N), 2K <= N - 1
//   attachment --agents N --r R [--seed S]  LeBlanc's growth, r-robust
//   er --agents N --p P [--seed S]          Erdos-Renyi digraph
//   kin --agents N --k K [--seed S]         every agent receives K agents
// (--seed defaults to 1). At most kMaxGraphAgents agents, and edges that fit
// in memory (48 bytes each, checked before the build). graph6 needs an
// undirected graph; an edge list or DOT file holds one graph, graph6 and
// digraph6 one per line. Bad input throws InputError naming the option.
#ifndef DPMSR_CLI_GRAPH_COMMAND_H_
#define DPMSR_CLI_GRAPH_COMMAND_H_

#include <CLI/CLI.hpp>

#include "cli/command_mode.h"

namespace dpmsr {

inline constexpr int kMaxGraphAgents = 10'000;

// Adds the command to `app`; `mode` says whether it works or only checks its
// input (cli/command_mode.h).
void AddGraphCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace dpmsr

#endif  // DPMSR_CLI_GRAPH_COMMAND_H_
