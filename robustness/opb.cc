#include "robustness/opb.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {

std::string ClosedPairsOpb(const Digraph& g, int r) {
  if (r < 1) throw InputError("r", fmt::format("must be >= 1, got {}", r));
  const int n = g.num_agents();
  // The variable number of "agent v in S1" (set 0) or "in S2" (set 1).
  auto x = [n](int set, int v) { return set * n + v + 1; };
  std::vector<std::string> rows;
  for (int v = 0; v < n; ++v) {
    rows.push_back(fmt::format("-1 x{} -1 x{} >= -1 ;", x(0, v), x(1, v)));
    const int q = g.in_degree(v) - r + 1;
    if (q <= 0) continue;  // v has fewer than r in-neighbours: always closed
    for (int set : {0, 1}) {
      std::string row;
      for (int u : g.in_neighbours(v)) row += fmt::format("+1 x{} ", x(set, u));
      rows.push_back(row + fmt::format("-{} x{} >= 0 ;", q, x(set, v)));
    }
  }
  for (int set : {0, 1}) {
    std::string row;
    for (int v = 0; v < n; ++v) row += fmt::format("{}+1 x{}", v ? " " : "", x(set, v));
    rows.push_back(row + " >= 1 ;");
  }
  for (int v = 0; v < n; ++v) {
    std::string row;
    for (int u = 0; u < v; ++u) row += fmt::format("+1 x{} ", x(0, u));
    rows.push_back(row + fmt::format("-1 x{} >= 0 ;", x(1, v)));
  }
  std::string opb = fmt::format("* #variable= {} #constraint= {}\n", 2 * n, rows.size());
  for (const std::string& row : rows) opb += row + "\n";
  return opb;
}

std::optional<RobustnessPair> ParseOpbSolution(const std::string& text, int n, int r) {
  const std::string field = "PB solver answer";
  std::istringstream lines(text);
  std::string line, status;
  RobustnessPair pair;
  pair.r = r;
  // named[v] for the variable xv: 0 not in the model, 1 true, -1 false.
  std::vector<int> named(2 * n + 1, 0);
  int lineno = 0;
  while (std::getline(lines, line)) {
    ++lineno;
    if (line.starts_with("s ")) {
      if (!status.empty()) throw InputError(LineField(field, lineno), "a second 's' line");
      status = line.substr(2);
    }
    if (!line.starts_with("v ")) continue;
    std::istringstream literals(line.substr(2));
    std::string lit;
    while (literals >> lit) {
      const bool negated = lit.starts_with("-");
      const std::string_view name = std::string_view(lit).substr(negated ? 1 : 0);
      if (name == "0") continue;  // the end of the model
      int var = 0;
      const char* const digits = name.data() + 1;
      const auto [end, error] = std::from_chars(digits, name.data() + name.size(), var);
      if (!name.starts_with("x") || error != std::errc() || end != name.data() + name.size() ||
          var < 1 || var > 2 * n) {
        throw InputError(LineField(field, lineno),
                         fmt::format("literal '{}' is not one of x1..x{}", Excerpt(lit), 2 * n));
      }
      if (named[var] != 0) {
        throw InputError(LineField(field, lineno), fmt::format("x{} is assigned twice", var));
      }
      named[var] = negated ? -1 : 1;
      if (!negated) (var <= n ? pair.s1 : pair.s2).push_back((var - 1) % n);
    }
  }
  if (status == "UNSATISFIABLE") return std::nullopt;
  if (status != "SATISFIABLE") {
    throw InputError(field, status.empty()
                                ? std::string("no 's' line")
                                : fmt::format("the PB solver reports '{}'", Excerpt(status)));
  }
  if (pair.s1.empty() || pair.s2.empty()) {
    throw InputError(field, "the model leaves S1 or S2 empty (no 'v' lines?)");
  }
  for (int v = 1; v <= n; ++v) {
    if (named[v] == 1 && named[v + n] == 1) {
      throw InputError(field, fmt::format("the model puts agent {} in both S1 (x{}) and S2 (x{}), "
                                          "which the formula forbids",
                                          v, v, v + n));
    }
  }
  std::sort(pair.s1.begin(), pair.s1.end());
  std::sort(pair.s2.begin(), pair.s2.end());
  return pair;
}

}  // namespace dpmsr
