// Reading and writing graphs: the scenario JSON format (model/), plain edge
// lists, nauty's graph6 and digraph6, and DOT output.
//
// Edge lists: one edge "j i" per line, agents 1-based, meaning agent i
// receives agent j (the paper's (j,i)), or with `undirected` the edges (j,i)
// and (i,j); '#' starts a comment; an optional line "agents N" fixes the
// number of agents (otherwise the largest agent named, with a warning). An
// edge given twice or a self-loop is refused with both lines named. graph6
// (undirected, read as the symmetric digraph) and digraph6 (arc u->v read as
// Edge{u, v}: v receives u) hold one graph per line, with an optional
// >>graph6<< / >>digraph6<< header; blank lines are skipped.
//
// Every reader throws InputError naming the format and the line at fault.
#ifndef DPMSR_ROBUSTNESS_GRAPH_IO_H_
#define DPMSR_ROBUSTNESS_GRAPH_IO_H_

#include <string>
#include <string_view>
#include <vector>

#include "model/digraph.h"

namespace dpmsr {

enum class GraphFormat { kScenario, kEdgeList, kGraph6, kDigraph6 };

// "scenario", "edgelist", "graph6", "digraph6"; throws InputError("format").
GraphFormat ParseGraphFormat(std::string_view name);
std::string_view GraphFormatName(GraphFormat format);

// The format of `text` judged by its first line that is not blank: '{'
// scenario JSON; '#', "agents N" or an agent number an edge list; '&' or a
// >>digraph6<< header digraph6; a >>graph6<< header or nothing but bytes
// 63..126 graph6 (which excludes digits, so no edge list looks like one).
// Throws InputError("--format") listing the formats when none fits.
GraphFormat GuessGraphFormat(std::string_view text, std::string_view source);

// How the readers take their input, and where they report what they read
// without refusing it.
struct GraphReadOptions {
  // Edge lists: each line "j i" is an undirected edge, read both ways.
  bool undirected = false;
  // When set, receives the warnings (whole sentences naming the source): an
  // edge list of more than one edge none of which has its reverse (an
  // undirected graph written once, read as a digraph?), and an agent count
  // taken from the highest agent named, with the agents no edge names.
  std::vector<std::string>* warnings = nullptr;
  // Edge lists: the largest agent number (and "agents N") accepted; the
  // reader allocates in proportion to it. graph6 and digraph6 hold at most
  // 100,000 agents and must carry the data their size announces, so their
  // memory is bounded by the input's length.
  int max_agents = 1'000'000;
};

// All graphs in `text` (one for scenario and edge lists, one per line for
// graph6 / digraph6). `source` names the input in messages.
std::vector<Digraph> ReadGraphs(std::string_view text, GraphFormat format, std::string_view source,
                                const GraphReadOptions& options = {});

Digraph ParseEdgeList(std::string_view text, std::string_view source,
                      const GraphReadOptions& options = {});
Digraph ParseGraph6(std::string_view line, std::string_view source);
Digraph ParseDigraph6(std::string_view line, std::string_view source);

// graph6 requires a symmetric graph (throws std::invalid_argument otherwise).
std::string ToGraph6(const Digraph& g);
std::string ToDigraph6(const Digraph& g);
std::string ToEdgeList(const Digraph& g);
// "digraph G { 1 -> 2; ... }" with agents 1-based.
std::string ToDot(const Digraph& g);

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_GRAPH_IO_H_
