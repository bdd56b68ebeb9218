// The check of every claim of the registry (claims/registry.h), written once
// and called by `dpmsr reproduce`, by the claims tests and by the reproduce
// test. A check runs the exact tools of the layers below (engines,
// robustness, adversaries, verification) and concludes a status with the
// evidence; counterexamples, scenarios and figures are written under the
// output folder as files that rerun (`dpmsr simulate FILE`, `dpmsr
// robustness FILE`).
#ifndef DPMSR_CLAIMS_CHECKS_H_
#define DPMSR_CLAIMS_CHECKS_H_

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "claims/registry.h"

namespace dpmsr {

struct ClaimResult {
  ClaimStatus status = ClaimStatus::kNotCheckable;
  // What was run and what came out, in a few sentences (Markdown).
  std::string evidence;
  // Written under the output folder (paths relative to it): counterexamples,
  // scenarios, figures.
  std::vector<std::string> files;
  // Named results, exact where the quantity is ("S.lo" -> "1909/10000"),
  // for the report's tables and for tests against the paper's numbers.
  std::map<std::string, std::string> values;
};

struct FamilyRuns;  // runs shared by several claims within one context

// Where and how far the checks run.
class ClaimContext {
 public:
  // `out` is created if missing; InputError("--out") when it cannot be
  // created or written.
  ClaimContext(Budget budget, std::filesystem::path out);
  ~ClaimContext();

  Budget budget() const { return budget_; }
  bool full() const { return budget_ == Budget::kFull; }
  const std::filesystem::path& out() const { return out_; }
  // Writes `text` to out/relative (folders created) and returns relative.
  std::string Write(const std::string& relative, const std::string& text) const;
  // The theorem runs over graph families, computed once per context.
  FamilyRuns& families();

 private:
  Budget budget_;
  std::filesystem::path out_;
  std::unique_ptr<FamilyRuns> families_;
};

// Runs the check of `claim`. A claim of the registry without a check, or a
// check without a claim, is a std::logic_error (the claims test checks
// both directions). Exceptions of the check itself propagate.
ClaimResult CheckClaim(const Claim& claim, ClaimContext& context);

// The labels that have a check, for the registry's completeness test.
std::vector<std::string> CheckedLabels();

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_CHECKS_H_
