#include "robustness/graph_io.h"

#include <algorithm>
#include <charconv>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "model/input_error.h"
#include "model/out_of_memory.h"
#include "model/scenario_json.h"

namespace dpmsr {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    size_t end = text.find('\n');
    lines.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

Digraph Build(int n, std::vector<Edge> edges, const std::string& field) {
  try {
    return Digraph(n, std::move(edges));
  } catch (const std::invalid_argument& e) {
    throw InputError(field, e.what());
  }
}

// Decodes nauty's N(n) and the following bit vector of `bits` bits.
struct Decoded {
  int n = 0;
  std::vector<bool> bits;
};

// `format` ("graph6" or "digraph6") names the format in messages.
Decoded Decode(std::string_view s, const std::string& field, std::string_view format, bool square) {
  for (char c : s) {
    if (c < 63 || c > 126) {
      throw OutOfRange(field,
                       fmt::format("byte {}", static_cast<int>(static_cast<unsigned char>(c))), 63,
                       126, fmt::format("{} is printable ASCII", format));
    }
  }
  if (s.empty()) throw InputError(field, fmt::format("empty {} graph", format));
  int64_t n = 0;
  size_t pos = 0;
  auto value = [&](size_t count) {
    if (s.size() < pos + count) {
      throw InputError(field, fmt::format("truncated {} size field", format));
    }
    int64_t v = 0;
    for (size_t k = 0; k < count; ++k) v = (v << 6) | (s[pos + k] - 63);
    pos += count;
    return v;
  };
  if (s[0] != 126) {
    n = value(1);
  } else if (s.size() > 1 && s[1] != 126) {
    pos = 1;
    n = value(3);
  } else {
    pos = 2;
    n = value(6);
  }
  if (n < 1 || n > 100000) throw OutOfRange(field, fmt::format("{} agents", n), 1, 100000);
  int64_t nbits = square ? n * n : n * (n - 1) / 2;
  int64_t nbytes = (nbits + 5) / 6;
  if (static_cast<int64_t>(s.size() - pos) != nbytes) {
    throw InputError(field, fmt::format("{} agents need {} {} data bytes, got {}", n, nbytes,
                                        format, s.size() - pos));
  }
  Decoded d;
  d.n = static_cast<int>(n);
  d.bits.resize(nbits);
  for (int64_t k = 0; k < nbits; ++k) {
    int byte = s[pos + k / 6] - 63;
    d.bits[k] = (byte >> (5 - k % 6)) & 1;
  }
  return d;
}

std::string EncodeN(int n) {
  std::string out;
  if (n < 63) {
    out.push_back(static_cast<char>(n + 63));
  } else if (n < 258048) {
    out.push_back(126);
    for (int shift : {12, 6, 0}) out.push_back(static_cast<char>(((n >> shift) & 63) + 63));
  } else {
    out.append(2, static_cast<char>(126));
    for (int shift : {30, 24, 18, 12, 6, 0}) {
      out.push_back(static_cast<char>(((int64_t{n} >> shift) & 63) + 63));
    }
  }
  return out;
}

std::string EncodeBits(const std::vector<bool>& bits) {
  std::string out;
  for (size_t k = 0; k < bits.size(); k += 6) {
    int byte = 0;
    for (size_t b = 0; b < 6; ++b) {
      byte = (byte << 1) | (k + b < bits.size() && bits[k + b]);
    }
    out.push_back(static_cast<char>(byte + 63));
  }
  return out;
}

}  // namespace

// Each format with its name, the one table ParseGraphFormat and
// GraphFormatName read.
constexpr std::pair<GraphFormat, std::string_view> kFormatNames[] = {
    {GraphFormat::kScenario, "scenario"},
    {GraphFormat::kEdgeList, "edgelist"},
    {GraphFormat::kGraph6, "graph6"},
    {GraphFormat::kDigraph6, "digraph6"}};

GraphFormat ParseGraphFormat(std::string_view name) {
  for (const auto& [format, format_name] : kFormatNames) {
    if (name == format_name) return format;
  }
  throw InputError("format", fmt::format("unknown format '{}' (expected "
                                         "scenario, edgelist, graph6 or "
                                         "digraph6)",
                                         name));
}

std::string_view GraphFormatName(GraphFormat format) {
  for (const auto& [f, name] : kFormatNames) {
    if (f == format) return name;
  }
  return "";
}

GraphFormat GuessGraphFormat(std::string_view text, std::string_view source) {
  for (std::string_view raw : Lines(text)) {
    const std::string_view line = Trim(raw);
    if (line.empty()) continue;
    if (line.front() == '{') return GraphFormat::kScenario;
    if (line.front() == '#' || line.starts_with("agents") ||
        (line.front() >= '0' && line.front() <= '9')) {
      return GraphFormat::kEdgeList;
    }
    if (line.front() == '&' || line.starts_with(">>digraph6<<")) return GraphFormat::kDigraph6;
    // (':' and ';' start sparse6, which the graph6 reader names and refuses.)
    if (line.starts_with(">>graph6<<") || line.front() == ':' || line.front() == ';' ||
        std::all_of(line.begin(), line.end(), [](char c) { return c >= 63 && c <= 126; })) {
      return GraphFormat::kGraph6;
    }
    break;
  }
  throw InputError("--format", fmt::format("cannot tell the format of {} from its first line; "
                                           "give --format scenario, edgelist, graph6 or digraph6",
                                           source));
}

Digraph ParseGraph6(std::string_view line, std::string_view source) {
  const std::string field(source);
  line = Trim(line);
  if (line.starts_with(">>graph6<<")) line.remove_prefix(10);
  if (line.starts_with(":") || line.starts_with(";")) {
    throw InputError(field, "sparse6 is not supported; use graph6");
  }
  if (line.starts_with("&")) {
    throw InputError(field, "this is digraph6; use --format digraph6");
  }
  Decoded d = Decode(line, field, "graph6", /*square=*/false);
  std::vector<Edge> edges;
  int64_t k = 0;
  for (int j = 1; j < d.n; ++j) {
    for (int i = 0; i < j; ++i, ++k) {
      if (d.bits[k]) {
        edges.push_back({i, j});
        edges.push_back({j, i});
      }
    }
  }
  return Build(d.n, std::move(edges), field);
}

Digraph ParseDigraph6(std::string_view line, std::string_view source) {
  const std::string field(source);
  line = Trim(line);
  if (line.starts_with(">>digraph6<<")) line.remove_prefix(12);
  if (!line.starts_with("&")) {
    throw InputError(field, "a digraph6 graph starts with '&'");
  }
  line.remove_prefix(1);
  Decoded d = Decode(line, field, "digraph6", /*square=*/true);
  std::vector<Edge> edges;
  for (int i = 0; i < d.n; ++i) {
    for (int j = 0; j < d.n; ++j) {
      if (d.bits[int64_t{i} * d.n + j]) {
        if (i == j) {
          throw InputError(field, fmt::format("agent {} has a self-loop", i + 1));
        }
        edges.push_back({i, j});
      }
    }
  }
  return Build(d.n, std::move(edges), field);
}

Digraph ParseEdgeList(std::string_view text, std::string_view source,
                      const GraphReadOptions& options) {
  std::vector<Edge> edges;
  std::vector<int> edge_line;  // the line of each edge, for the repeat error
  int declared = -1, largest = 0, lineno = 0;
  for (std::string_view raw : Lines(text)) {
    ++lineno;
    const std::string field = LineField(source, lineno);
    std::string_view line = raw.substr(0, raw.find('#'));
    line = Trim(line);
    if (line.empty()) continue;
    // The first three words at most: a longer line is refused at its third
    // word, without splitting the rest of it.
    std::vector<std::string_view> words;
    while (!line.empty() && words.size() < 3) {
      size_t end = line.find_first_of(" \t");
      words.push_back(line.substr(0, end));
      line = end == std::string_view::npos ? std::string_view{} : Trim(line.substr(end));
    }
    const bool more = words.size() == 3;
    auto number = [&](std::string_view w) {
      long long v = 0;
      // No agent number has more than 19 digits: a longer word is refused
      // without reading it.
      const size_t read = std::min<size_t>(w.size(), 20);
      auto [p, ec] = std::from_chars(w.data(), w.data() + read, v);
      if (ec == std::errc::invalid_argument || p != w.data() + read) {
        throw WrongType(field, "an agent number", fmt::format("'{}'", Excerpt(w)));
      }
      if (ec != std::errc() || read < w.size() || v < 1 || v > options.max_agents) {
        throw OutOfRange(field, fmt::format("agent {}", Excerpt(w)), 1, options.max_agents);
      }
      return static_cast<int>(v);
    };
    if (words[0] == "agents") {
      if (words.size() != 2) throw InputError(field, "expected 'agents N'");
      if (declared >= 0 || !edges.empty()) {
        throw InputError(field, "'agents N' must come once, before the edges");
      }
      declared = number(words[1]);
      continue;
    }
    if (words.size() != 2) {
      throw InputError(field, fmt::format("expected two agents 'j i', got {}",
                                          more ? "more than two words" : "one word"));
    }
    int j = number(words[0]), i = number(words[1]);
    if (declared >= 0 && (j > declared || i > declared)) {
      throw OutOfRange(field, fmt::format("agent {}", std::max(i, j)), 1, declared,
                       fmt::format("the line 'agents {}'", declared));
    }
    if (i == j) throw InputError(field, fmt::format("agent {} has a self-loop", i));
    largest = std::max({largest, i, j});
    edges.push_back({j - 1, i - 1});
    edge_line.push_back(lineno);
    if (options.undirected) {
      edges.push_back({i - 1, j - 1});
      edge_line.push_back(lineno);
    }
  }
  int n = declared >= 0 ? declared : largest;
  if (n < 1) {
    throw InputError(std::string(source), "no agents in the edge list: give edges or 'agents N'");
  }
  // Repeats and reverses through the edges sorted by (from, to, line): a
  // map of a million edges took seconds, the sort a tenth of that.
  std::vector<int> order(edges.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int q) { return std::tuple(edges[q].from, edges[q].to, edge_line[q]); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  auto same_edge = [&](int a, int b) {
    return edges[a].from == edges[b].from && edges[a].to == edges[b].to;
  };
  // The first repeat in file order and the line it repeats: the earliest
  // second line of an edge, which sorts right after the edge's first line.
  int repeat = -1, repeated = -1;
  for (size_t q = 1; q < order.size(); ++q) {
    if (same_edge(order[q], order[q - 1]) &&
        (repeat < 0 || edge_line[order[q]] < edge_line[repeat])) {
      repeat = order[q];
      repeated = order[q - 1];
    }
  }
  if (repeat >= 0) {
    const Edge& e = edges[repeat];
    throw InputError(
        LineField(source, edge_line[repeat]),
        fmt::format("edge {} {} repeats line {}{}", e.from + 1, e.to + 1, edge_line[repeated],
                    options.undirected ? " (with --undirected each line is both directions)" : ""));
  }
  if (options.warnings) {
    auto has = [&](int from, int to) {
      const auto it = std::lower_bound(order.begin(), order.end(), std::pair(from, to),
                                       [&](int q, const std::pair<int, int>& k) {
                                         return std::pair(edges[q].from, edges[q].to) < k;
                                       });
      return it != order.end() && edges[*it].from == from && edges[*it].to == to;
    };
    if (!options.undirected && edges.size() > 1 &&
        std::none_of(edges.begin(), edges.end(),
                     [&](const Edge& e) { return has(e.to, e.from); })) {
      options.warnings->push_back(fmt::format(
          "{}: no edge has its reverse; read as a digraph (each line 'j i': agent i receives "
          "j); if each line is an undirected edge, give --undirected",
          source));
    }
    if (declared < 0) {
      std::vector<bool> named(n + 1, false);
      for (const Edge& e : edges) named[e.from + 1] = named[e.to + 1] = true;
      std::vector<int> unnamed;
      for (int v = 1; v <= n; ++v) {
        if (!named[v]) unnamed.push_back(v);
      }
      std::string gaps;
      if (!unnamed.empty()) {
        gaps = fmt::format("; no edge names agent{} {}", unnamed.size() == 1 ? "" : "s",
                           fmt::join(unnamed, ", "));
      }
      options.warnings->push_back(fmt::format(
          "{}: no 'agents N' line, so the agents are 1..{}, the highest named (an agent above {} "
          "with no edge would be missing: add 'agents N'){}",
          source, n, n, gaps));
    }
  }
  return Build(n, std::move(edges), std::string(source));
}

std::vector<Digraph> ReadGraphs(std::string_view text, GraphFormat format, std::string_view source,
                                const GraphReadOptions& options) {
  const Activity activity("reading the graph");
  std::vector<Digraph> graphs;
  switch (format) {
    case GraphFormat::kScenario:
      graphs.push_back(ParseScenario(text, source).graph);
      break;
    case GraphFormat::kEdgeList:
      graphs.push_back(ParseEdgeList(text, source, options));
      break;
    case GraphFormat::kGraph6:
    case GraphFormat::kDigraph6: {
      int lineno = 0;
      for (std::string_view line : Lines(text)) {
        ++lineno;
        if (Trim(line).empty()) continue;
        const std::string where = LineField(source, lineno);
        graphs.push_back(format == GraphFormat::kGraph6 ? ParseGraph6(line, where)
                                                        : ParseDigraph6(line, where));
      }
      if (graphs.empty()) {
        throw InputError(std::string(source),
                         fmt::format("no {} graph in the input", GraphFormatName(format)));
      }
      break;
    }
  }
  return graphs;
}

std::string ToGraph6(const Digraph& g) {
  const int n = g.num_agents();
  std::vector<bool> bits;
  for (int j = 1; j < n; ++j) {
    for (int i = 0; i < j; ++i) {
      bool a = g.HasEdge(i, j), b = g.HasEdge(j, i);
      if (a != b) {
        throw std::invalid_argument(
            fmt::format("graph6 needs an undirected graph, but only one of edges [{},{}] "
                        "and [{},{}] is present",
                        i + 1, j + 1, j + 1, i + 1));
      }
      bits.push_back(a);
    }
  }
  return EncodeN(n) + EncodeBits(bits);
}

std::string ToDigraph6(const Digraph& g) {
  const int n = g.num_agents();
  std::vector<bool> bits(static_cast<size_t>(n) * n, false);
  for (const Edge& e : g.edges()) bits[static_cast<size_t>(e.from) * n + e.to] = true;
  return "&" + EncodeN(n) + EncodeBits(bits);
}

std::string ToEdgeList(const Digraph& g) {
  std::string out = fmt::format("agents {}\n", g.num_agents());
  for (const Edge& e : g.edges()) out += fmt::format("{} {}\n", e.from + 1, e.to + 1);
  return out;
}

std::string ToDot(const Digraph& g) {
  std::string out = "digraph G {\n";
  for (int v = 0; v < g.num_agents(); ++v) out += fmt::format("  {};\n", v + 1);
  for (const Edge& e : g.edges()) {
    out += fmt::format("  {} -> {};\n", e.from + 1, e.to + 1);
  }
  out += "}\n";
  return out;
}

}  // namespace dpmsr
