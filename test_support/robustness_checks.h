// Checks of robustness profiles shared by the exhaustive agreement test
// (tests/robustness/nauty_agreement_test.cc) and the robustness properties.
// Each returns the empty string when the check holds, else what is wrong.
#ifndef DPMSR_TEST_SUPPORT_ROBUSTNESS_CHECKS_H_
#define DPMSR_TEST_SUPPORT_ROBUSTNESS_CHECKS_H_

#include <string>
#include <vector>

#include "model/digraph.h"
#include "robustness/robustness.h"

namespace dpmsr::test {

// Every entry of a complete profile has its witness as the certificates
// promise: none when s_max(r) = n, else a pair of cost s_max(r) that
// CheckCertificate accepts against (r, s_max(r) + 1)-robustness.
std::string CheckProfileWitnesses(const Digraph& g, const RobustnessProfile& profile);

// The implications of Lemma `lemma:robust graphs` between entries of
// s_max (s_max[r-1] = the largest s with (r,s)-robustness, n agents):
//   (i)   (r,s) implies (r',s') for r' <= r, s' <= s: s_max non-increasing;
//   (ii)  (r,s) implies (r-1, s+1), s+1 capped at n;
//   and "(r+s-1)-robust implies (r,s)-robust".
std::string CheckLemmaIMonotone(const std::vector<int>& s_max);
std::string CheckLemmaIITradeRForS(const std::vector<int>& s_max, int n);
std::string CheckRPlusSMinusOneImpliesRS(const std::vector<int>& s_max);

}  // namespace dpmsr::test

#endif  // DPMSR_TEST_SUPPORT_ROBUSTNESS_CHECKS_H_
