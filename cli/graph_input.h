// The graph-file options of the commands that read graphs (robustness,
// attack, graph, verify), and the reading they share.
//
//   --format F    scenario, edgelist, graph6 or digraph6; absent: guessed
//                 from the content (GuessGraphFormat), the guess announced on
//                 stderr as "note: FILE read as F ..."
//   --undirected  an edge list's line "j i" is the edges (j,i) and (i,j)
//
// The readers' warnings (robustness/graph_io.h GraphReadOptions) go to
// stderr, each as "warning: ...". Bad input throws InputError naming the
// option, or the file and line.
#ifndef DPMSR_CLI_GRAPH_INPUT_H_
#define DPMSR_CLI_GRAPH_INPUT_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "model/digraph.h"
#include "robustness/graph_io.h"

namespace dpmsr {

struct GraphInputOptions {
  std::optional<std::string> format;
  bool undirected = false;
};

// Registers --format (whose help lists `formats`, the ones the command
// reads) and --undirected on cmd.
void AddGraphInputOptions(CLI::App* cmd, GraphInputOptions* o, std::string_view formats);

// The format of `text`, read from `path`: --format's, else the guess.
// Throws InputError("--undirected") unless the format is an edge list when
// --undirected is given.
GraphFormat ResolveGraphFormat(const GraphInputOptions& o, std::string_view text,
                               const std::string& path);

// The graphs of `text` (from `path`) in `format` under the options.
std::vector<Digraph> ReadGraphText(const GraphInputOptions& o, std::string_view text,
                                   GraphFormat format, const std::string& path);

// The graphs of the file at `path` (- for standard input).
std::vector<Digraph> ReadGraphFile(const GraphInputOptions& o, const std::string& path);

}  // namespace dpmsr

#endif  // DPMSR_CLI_GRAPH_INPUT_H_
