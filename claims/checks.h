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
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "claims/registry.h"

namespace dpmsr {

// A hypothesis of the statement (or of the reading checked) and how a
// counterexample meets it: every non-reproduced claim lists them one by one.
struct HypothesisMet {
  std::string hypothesis;  // "G is (f+1,f+1)-robust"
  std::string how;         // "K4 is (2,2)-robust, decided exactly"
};

// One reasonable reading of the statement, what was checked under it and
// the outcome. A reading-dependent claim lists each; the reading that gives
// every hypothesis a role comes first.
struct Reading {
  std::string reading;
  bool holds = false;
  std::string outcome;
};

// A convention the scenario format adds to the paper (every agent updates at
// k = 0, the weights a_ij) where it changes an outcome, with the outcome
// without it.
struct Convention {
  std::string convention;
  std::string with, without;
};

// A control: a nearby statement run through the same check machinery, so
// that the report shows the check able to decide the other way. For a check
// that passes it is a nearby false statement (a perturbed bound, a weaker
// hypothesis, an off-by-one index) that must come out refuted; for a check
// that fails it is a nearby true statement that must come out holding.
struct Control {
  std::string statement;
  bool expect_refuted = true;  // what a sound check concludes
  bool refuted = false;        // what the machinery concluded
  std::string evidence;
  bool AsExpected() const { return refuted == expect_refuted; }
};

// A bound of the paper beside the quantity measured under it. `weak`: the
// bound is looser than the observation by more than three orders of
// magnitude (for rates: in the exponent per block), and `tightest` is the
// tightest statement the evidence supports.
struct Margin {
  std::string quantity;
  std::string bound;
  std::string measured;
  bool weak = false;
  std::string tightest;
};

struct ClaimResult {
  ClaimStatus status = ClaimStatus::kNotCheckable;
  // What was run and what came out, in a few sentences (Markdown).
  std::string evidence;
  // kProofStepFails: the step of the proof that fails, named as the paper
  // writes it; kUnderdetermined: the data the paper does not give.
  std::string failed_step, missing;
  std::vector<HypothesisMet> hypotheses;
  std::vector<Reading> readings;
  std::vector<Convention> conventions;
  // Every check has a control, or `no_control` says why none can be built.
  std::optional<Control> control;
  std::string no_control;
  std::vector<Margin> margins;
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
  // `out` is created if missing; an earlier run's report there (report.json)
  // is removed with its evidence/ and figures/. InputError("--out") when it
  // cannot be created or written.
  ClaimContext(Budget budget, std::filesystem::path out);
  ~ClaimContext();

  Budget budget() const { return budget_; }
  bool full() const { return budget_ == Budget::kFull; }
  const std::filesystem::path& out() const { return out_; }
  // Writes `text` to out/relative (folders created; WriteTextFile, so the
  // file is complete or absent) and returns relative.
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
