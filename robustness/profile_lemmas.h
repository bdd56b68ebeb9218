// The implications of Lemma `lemma:robust graphs` between the entries of a
// robustness profile, s_max[r-1] = the largest s with (r,s)-robustness (0
// when not r-robust) of a graph on n agents. Each returns the empty string
// when the implication holds on the profile, else which entries break it.
// Used by the claims registry, the exhaustive agreement test and the
// robustness properties.
#ifndef DPMSR_ROBUSTNESS_PROFILE_LEMMAS_H_
#define DPMSR_ROBUSTNESS_PROFILE_LEMMAS_H_

#include <string>
#include <vector>

namespace dpmsr {

// (i) (r,s)-robust implies (r',s')-robust for r' <= r, s' <= s: s_max is
// non-increasing in r.
std::string CheckLemmaIMonotone(const std::vector<int>& s_max);
// (ii) (r,s)-robust implies (r-1,s+1)-robust (s+1 capped at n).
std::string CheckLemmaIITradeRForS(const std::vector<int>& s_max, int n);
// "(r+s-1)-robust implies (r,s)-robust".
std::string CheckRPlusSMinusOneImpliesRS(const std::vector<int>& s_max);

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_PROFILE_LEMMAS_H_
