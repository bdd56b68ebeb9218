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

std::string CheckLemmaIMonotone(const std::vector<int>& p) {
  for (size_t i = 1; i < p.size(); ++i) {
    if (p[i] > p[i - 1]) {
      return fmt::format("Lemma (i): s_max({}) = {} > s_max({}) = {}", i + 1, p[i], i, p[i - 1]);
    }
  }
  return "";
}

std::string CheckLemmaIITradeRForS(const std::vector<int>& p, int n) {
  for (size_t i = 1; i < p.size(); ++i) {
    if (p[i] >= 1 && p[i - 1] < std::min(n, p[i] + 1)) {
      return fmt::format("Lemma (ii): ({},{})-robust but s_max({}) = {}", i + 1, p[i], i, p[i - 1]);
    }
  }
  return "";
}

std::string CheckRPlusSMinusOneImpliesRS(const std::vector<int>& p) {
  const int rmax = static_cast<int>(p.size());
  for (int r = 1; r <= rmax; ++r) {
    for (int s = 1; r + s - 1 <= rmax; ++s) {
      if (p[r + s - 2] >= 1 && p[r - 1] < s) {
        return fmt::format("{}-robust but not ({},{})-robust", r + s - 1, r, s);
      }
    }
  }
  return "";
}

}  // namespace dpmsr::test
