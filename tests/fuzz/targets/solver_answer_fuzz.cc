// The readers of the external solvers' answers: a PB solver's (clasp) model
// for ClosedPairsOpb (robustness/opb.h) and CBC's solution file
// (robustness/milp.h). The first byte chooses the reader (bit 0) and, for
// the PB answer, the graph size n = 1 + byte / 2 (1..128); the rest is the
// answer. Every input is accepted or refused with an InputError; an
// accepted PB model is a pair of disjoint, nonempty, sorted sets of agents
// 0..n-1 without repeats; an accepted CBC value is finite.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "robustness/milp.h"
#include "robustness/opb.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using dpmsr::fuzz::AcceptedOrRefused;
  using dpmsr::fuzz::Check;
  if (size == 0) return 0;
  const std::string text(dpmsr::fuzz::Text(data + 1, size - 1));
  if (data[0] & 1) {
    const auto value = AcceptedOrRefused([&] { return dpmsr::ParseCbcSolution(text); });
    if (value && *value) Check(std::isfinite(**value), "a CBC value that is not finite");
    return 0;
  }
  const int n = 1 + data[0] / 2;
  const auto pair = AcceptedOrRefused([&] { return dpmsr::ParseOpbSolution(text, n, 1); });
  if (!pair || !*pair) return 0;
  for (const std::vector<int>* set : {&(*pair)->s1, &(*pair)->s2}) {
    Check(!set->empty(), "an empty set in an accepted PB model");
    Check(std::is_sorted(set->begin(), set->end()) &&
              std::adjacent_find(set->begin(), set->end()) == set->end(),
          "a PB model set that is not sorted or repeats an agent");
    Check(set->front() >= 0 && set->back() < n, "a PB model agent outside 0..n-1");
  }
  for (int a : (*pair)->s1) {
    Check(!std::binary_search((*pair)->s2.begin(), (*pair)->s2.end(), a),
          "an agent in both sets of an accepted PB model");
  }
  return 0;
}
