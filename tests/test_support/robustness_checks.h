// The witness check of robustness profiles shared by the exhaustive
// agreement test (tests/robustness/nauty_agreement_test.cc) and the
// robustness properties: the empty string when it holds, else what is wrong.
// (The Lemma's implications between profile entries: robustness/profile_lemmas.h.)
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

}  // namespace dpmsr::test

#endif  // DPMSR_TEST_SUPPORT_ROBUSTNESS_CHECKS_H_
