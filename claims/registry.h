// The claims registry: every checkable claim of the paper
// (../shared/paper/), as listed in claims/registry.json (compiled into the
// binary), and the vocabulary of its checks and reports.
#ifndef DPMSR_CLAIMS_REGISTRY_H_
#define DPMSR_CLAIMS_REGISTRY_H_

#include <string>
#include <string_view>
#include <vector>

namespace dpmsr {

struct Claim {
  std::string label;      // the LaTeX label, with the part in parentheses
  std::string section;    // the LaTeX label of its section
  std::string statement;  // one line
  std::string kind;       // one of ClaimKinds()
  std::string command;    // checks it alone
};

// "exact computation", "exhaustive enumeration", "property", "symbolic proof".
const std::vector<std::string>& ClaimKinds();

// The claims of claims/registry.json, in its order. The file is validated
// on first use: every field present and a string, labels unique, kinds
// known, the command `dpmsr reproduce --claim '<label>'` (std::logic_error
// naming the entry otherwise: the registry is part of the program).
const std::vector<Claim>& Registry();

// The claim with this label; InputError("--claim") naming the unknown label
// and listing the known ones otherwise.
const Claim& FindClaim(std::string_view label);

// What a check concluded. Nothing is reproduced because it was assumed or
// skipped: every status is the outcome of a computation that ran. A claim is
// refuted only when no status below fits: false under every reading
// consistent with the paper's own hypotheses and definitions.
enum class ClaimStatus {
  kReproduced,        // the exact computation agrees with the statement
  kRefuted,           // false under every reading; a counterexample meeting
                      // every hypothesis, written as a file that reruns
  kProofStepFails,    // the statement holds on every check, a named step of
                      // its proof does not
  kReadingDependent,  // the outcome depends on a reading of the text: each
                      // reading stated, checked and its outcome given
  kDiffers,           // a printed number or formula that the paper's own
                      // definitions contradict; both shown
  kUnderdetermined,   // the paper lacks the data to decide: what is missing
                      // named, the outcome under each choice shown
  kNotCheckable,      // with the reason
};
// "reproduced", "refuted", "proof step fails", "reading-dependent",
// "differs", "underdetermined", "not checkable".
std::string ClaimStatusName(ClaimStatus status);
// Every status, in the order of the report's headline.
const std::vector<ClaimStatus>& AllClaimStatuses();

// quick: the small families and budgets (`./run.sh main`, under 5 minutes);
// full: the exhaustive checks and the larger budgets of docs/reproduction.md.
enum class Budget { kQuick, kFull };
// "quick" or "full"; InputError("--budget") otherwise.
Budget ParseBudget(std::string_view name);
std::string BudgetName(Budget budget);

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_REGISTRY_H_
