#include "robustness/profile_lemmas.h"

#include <algorithm>

#include <fmt/format.h>

namespace dpmsr {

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

}  // namespace dpmsr
