#include "test_support/robustness_checks.h"

#include <algorithm>

#include <fmt/format.h>

namespace dpmsr::test {

std::string CheckProfileWitnesses(const Digraph& g, const RobustnessProfile& p) {
  for (size_t i = 0; i < p.s_upper.size(); ++i) {
    const int r = static_cast<int>(i) + 1;
    if (p.s_upper[i] == g.num_agents()) {
      if (p.witness[i]) return fmt::format("r = {}: s_max = n, yet a witness is given", r);
      continue;
    }
    if (!p.witness[i])
      return fmt::format("r = {}: s_max = {} < n without a witness", r, p.s_upper[i]);
    if (p.witness[i]->cost() != p.s_upper[i]) {
      return fmt::format("r = {}: the witness costs {}, s_max = {}", r, p.witness[i]->cost(),
                         p.s_upper[i]);
    }
    const std::string problem = CheckCertificate(g, r, p.s_upper[i] + 1, *p.witness[i]);
    if (!problem.empty()) return fmt::format("r = {}: {}", r, problem);
  }
  return "";
}

}  // namespace dpmsr::test
