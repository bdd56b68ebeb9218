// The configurations of the exact algorithms that the agreement checks
// (tests/robustness/nauty_agreement_test.cc and
// properties/robustness/robustness_properties.cc) compare with the
// exhaustive baseline. The portfolio runs with both searches on threads from
// the start (solo_seconds = 0), so their sharing is exercised, in each of its
// pairings: without the sufficient conditions (proof_work = 0), so that the
// searches answer every question, and once with them first, as by default.
#ifndef DPMSR_TEST_SUPPORT_ALGORITHM_VARIANTS_H_
#define DPMSR_TEST_SUPPORT_ALGORITHM_VARIANTS_H_

#include <string>
#include <vector>

#include "robustness/robustness.h"

namespace dpmsr::test {

struct AlgorithmVariant {
  std::string name;  // for failure messages
  RobustnessOptions options;
};

inline std::vector<AlgorithmVariant> AlgorithmVariants() {
  std::vector<AlgorithmVariant> v(6);
  v[0].name = "bnb";
  v[0].options.algorithm = RobustnessAlgorithm::kBranchAndBound;
  v[1].name = "sat";
  v[1].options.algorithm = RobustnessAlgorithm::kSat;
  v[2].name = "portfolio (bnb + sat)";
  v[2].options.algorithm = RobustnessAlgorithm::kPortfolio;
  v[2].options.solo_seconds = 0;
  v[2].options.proof_work = 0;
  // The large-graph fair shares, the branch and bound beside the plain and
  // (on thresholds) the saturated SAT formula to the end, without the local
  // search, so that every pair comes from the exact searches.
  v[3].name = "portfolio (bnb + plain + saturated sat, fair shares)";
  v[3].options = v[2].options;
  v[3].options.large_graph_agents = 0;
  v[3].options.local_search_steps_per_agent = 0;
  v[4].name = "portfolio (two bnb workers)";
  v[4].options = v[2].options;
  v[4].options.sat_partner_seconds = 0;
  // The sufficient conditions first, seeds included (which the default
  // seeks above large_graph_agents agents only), then the fair shares.
  v[5].name = "portfolio (sufficient conditions, then fair shares)";
  v[5].options.algorithm = RobustnessAlgorithm::kPortfolio;
  v[5].options.solo_seconds = 0;
  v[5].options.large_graph_agents = 0;
  return v;
}

}  // namespace dpmsr::test

#endif  // DPMSR_TEST_SUPPORT_ALGORITHM_VARIANTS_H_
