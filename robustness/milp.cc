#include "robustness/milp.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

// "+ d b1_i - b1_j - ..." : (L b)_i with variable prefix p (1-based names);
// callers skip agents without in-neighbours, for which (L b)_i = 0.
std::string LaplacianRow(const Digraph& g, int i, const std::string& p) {
  std::string row;
  row += fmt::format(" + {} {}{}", g.in_degree(i), p, i + 1);
  for (int j : g.in_neighbours(i)) row += fmt::format(" - {}{}", p, j + 1);
  return row;
}

std::string Sum(int n, const std::string& p) {
  std::string s;
  for (int i = 0; i < n; ++i) s += fmt::format(" + {}{}", p, i + 1);
  return s;
}

std::string Binaries(int n, std::initializer_list<const char*> prefixes) {
  std::string s = "Binaries\n";
  for (const char* p : prefixes) {
    for (int i = 0; i < n; ++i) s += fmt::format(" {}{}\n", p, i + 1);
  }
  return s;
}

}  // namespace

std::string MaxRobustnessLp(const Digraph& g) {
  const int n = g.num_agents();
  std::string lp = fmt::format(
      "\\ Usevitch-Panagou MILP: the optimum is the largest r such that the "
      "graph ({} agents, {} edges) is r-robust.\n"
      "Minimize\n obj: t\nSubject To\n",
      n, g.num_edges());
  for (int i = 0; i < n; ++i) {
    if (g.in_degree(i) > 0) {
      for (const char* p : {"b1_", "b2_"}) {
        lp += fmt::format(" l{}{}:{} - t <= 0\n", p, i + 1, LaplacianRow(g, i, p));
      }
    }
    lp += fmt::format(" d{}: b1_{} + b2_{} <= 1\n", i + 1, i + 1, i + 1);
  }
  lp += fmt::format(" n1:{} >= 1\n n2:{} >= 1\n", Sum(n, "b1_"), Sum(n, "b2_"));
  lp += "Bounds\n t >= 0\n";
  lp += Binaries(n, {"b1_", "b2_"});
  lp += "End\n";
  return lp;
}

std::string MinCostLp(const Digraph& g, int r) {
  if (r < 1) throw InputError("r", fmt::format("must be >= 1, got {}", r));
  const int n = g.num_agents();
  std::string lp = fmt::format(
      "\\ Usevitch-Panagou MILP: min(n, optimum) is the largest s such that "
      "the graph ({} agents, {} edges) is ({},s)-robust; infeasible means "
      "s = n.\nMinimize\n obj:{}{}\nSubject To\n",
      n, g.num_edges(), r, Sum(n, "y1_"), Sum(n, "y2_"));
  for (int k = 1; k <= 2; ++k) {
    std::string b = fmt::format("b{}_", k), y = fmt::format("y{}_", k);
    for (int i = 0; i < n; ++i) {
      if (g.in_degree(i) > 0) {
        lp += fmt::format(" x{}{}:{} - {} {}{} <= {}\n", y, i + 1, LaplacianRow(g, i, b),
                          g.in_degree(i), y, i + 1, r - 1);
      }
      lp += fmt::format(" s{}{}: {}{} - {}{} <= 0\n", y, i + 1, y, i + 1, b, i + 1);
    }
    std::string t;
    for (int i = 0; i < n; ++i) t += fmt::format(" + {}{} - {}{}", b, i + 1, y, i + 1);
    lp += fmt::format(" t{}:{} >= 1\n", k, t);
  }
  for (int i = 0; i < n; ++i) {
    lp += fmt::format(" d{}: b1_{} + b2_{} <= 1\n", i + 1, i + 1, i + 1);
  }
  lp += Binaries(n, {"b1_", "b2_", "y1_", "y2_"});
  lp += "End\n";
  return lp;
}

std::optional<double> ParseCbcSolution(const std::string& text) {
  const std::string field = "CBC solution";
  std::string first = text.substr(0, text.find('\n'));
  if (first.starts_with("Infeasible") || first.starts_with("Integer infeasible")) {
    return std::nullopt;
  }
  const std::string key = "objective value";
  size_t at = first.find(key);
  if (!first.starts_with("Optimal") || at == std::string::npos) {
    throw InputError(field, fmt::format("CBC did not prove optimality: '{}'", Excerpt(first)));
  }
  // The value: one finite number, then nothing but blanks.
  const std::string rest = first.substr(at + key.size());
  const char* const end = rest.data() + rest.size();
  const char* const start = rest.data() + std::min(rest.find_first_not_of(" \t"), rest.size());
  double value = 0;
  const auto [stop, error] = std::from_chars(start, end, value);
  if (error != std::errc() || !std::isfinite(value) ||
      std::string_view(stop, end).find_first_not_of(" \t\r") != std::string_view::npos) {
    throw InputError(field,
                     fmt::format("expected a finite objective value, got '{}'", Excerpt(first)));
  }
  return value;
}

}  // namespace dpmsr
