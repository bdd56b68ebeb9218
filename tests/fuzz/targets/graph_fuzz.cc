// The graph readers (robustness/graph_io.h): edge lists (directed and
// --undirected), graph6, digraph6, and the format guess. The first byte
// chooses: bits 0-1 the format (0: guessed from the content, 1: edge list,
// 2: graph6, 3: digraph6), bit 2 the undirected reading of edge lists; the
// rest is the file. Every input is accepted or refused with an InputError
// naming its line; every accepted graph survives digraph6 and, for its own
// format, the writer of that format (graph6 when symmetric, edge list) with
// its agents and edges unchanged. A guessed scenario is left to the
// scenario target. Memory is bounded by the input: graph6 and digraph6
// sizes must match their data, edge lists name at most 5000 agents here
// (GraphReadOptions::max_agents).
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "robustness/graph_io.h"

namespace {

using dpmsr::Digraph;
using dpmsr::GraphFormat;
using dpmsr::fuzz::AcceptedOrRefused;
using dpmsr::fuzz::Check;

constexpr int kMaxDigraph6Agents = 2000;

bool Same(const Digraph& a, const Digraph& b) {
  return a.num_agents() == b.num_agents() && a.edges() == b.edges();
}

// `write` then reading its text as `format` gives `g` back.
template <typename Write>
void CheckRoundTrip(const Digraph& g, Write write, GraphFormat format) {
  const std::string text = write(g);
  const std::optional<std::vector<Digraph>> back =
      AcceptedOrRefused([&] { return dpmsr::ReadGraphs(text, format, "writer's output"); });
  Check(back && back->size() == 1 && Same(back->front(), g),
        std::string("a graph changed through ") + std::string(dpmsr::GraphFormatName(format)) +
            ": " + text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int choice = data[0] & 3;
  dpmsr::GraphReadOptions options;
  options.undirected = (data[0] & 4) != 0;
  std::vector<std::string> warnings;
  options.warnings = &warnings;
  // Within the readers' own limit (10^6), small enough that every input
  // runs in well under a millisecond.
  options.max_agents = 5000;
  const std::string_view text = dpmsr::fuzz::Text(data + 1, size - 1);
  const std::optional<GraphFormat> format = AcceptedOrRefused([&] {
    constexpr GraphFormat kChosen[] = {GraphFormat::kScenario, GraphFormat::kEdgeList,
                                       GraphFormat::kGraph6, GraphFormat::kDigraph6};
    return choice == 0 ? dpmsr::GuessGraphFormat(text, "fuzz") : kChosen[choice];
  });
  if (!format || *format == GraphFormat::kScenario) return 0;
  if (*format != GraphFormat::kEdgeList) options.undirected = false;
  const std::optional<std::vector<Digraph>> graphs =
      AcceptedOrRefused([&] { return dpmsr::ReadGraphs(text, *format, "fuzz", options); });
  if (!graphs) return 0;
  for (const std::string& w : warnings)
    Check(w.starts_with("fuzz"), "a warning not naming its source: " + w);
  for (const Digraph& g : *graphs) {
    // digraph6 takes n^2 bits: an edge list of 10^6 agents would need
    // 166 GB.
    if (g.num_agents() > kMaxDigraph6Agents) continue;
    CheckRoundTrip(g, dpmsr::ToDigraph6, GraphFormat::kDigraph6);
    if (*format == GraphFormat::kGraph6) CheckRoundTrip(g, dpmsr::ToGraph6, GraphFormat::kGraph6);
    if (*format == GraphFormat::kEdgeList) {
      CheckRoundTrip(g, dpmsr::ToEdgeList, GraphFormat::kEdgeList);
    }
  }
  return 0;
}
