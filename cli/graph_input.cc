#include "cli/graph_input.h"

#include <iostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "model/input_error.h"
#include "model/text_file.h"

namespace dpmsr {

void AddGraphInputOptions(CLI::App* cmd, GraphInputOptions* o, std::string_view formats) {
  cmd->add_option("--format", o->format,
                  fmt::format("{} (default: guessed from the content)", formats));
  cmd->add_flag("--undirected", o->undirected,
                "edge lists: each line 'j i' is an undirected edge, read both ways");
}

GraphFormat ResolveGraphFormat(const GraphInputOptions& o, std::string_view text,
                               const std::string& path) {
  GraphFormat format;
  if (o.format) {
    format = ParseGraphFormat(*o.format);
  } else {
    const std::string name = path == "-" ? "standard input" : path;
    format = GuessGraphFormat(text, name);
    fmt::print(std::cerr, "note: {} read as {} (guessed from its content; --format chooses)\n",
               name, GraphFormatName(format));
  }
  if (o.undirected && format != GraphFormat::kEdgeList) {
    throw InputError("--undirected", fmt::format("only for edge lists; {} is read as {}", path,
                                                 GraphFormatName(format)));
  }
  return format;
}

std::vector<Digraph> ReadGraphText(const GraphInputOptions& o, std::string_view text,
                                   GraphFormat format, const std::string& path) {
  std::vector<std::string> warnings;
  std::vector<Digraph> graphs = ReadGraphs(text, format, path, {o.undirected, &warnings});
  for (const std::string& w : warnings) fmt::print(std::cerr, "warning: {}\n", w);
  return graphs;
}

std::vector<Digraph> ReadGraphFile(const GraphInputOptions& o, const std::string& path) {
  const std::string text = ReadTextFile(path);
  return ReadGraphText(o, text, ResolveGraphFormat(o, text, path), path);
}

}  // namespace dpmsr
