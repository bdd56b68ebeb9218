// Running the registry and writing its report: DIR/report.md (a headline
// counting every status, a table of claim, statement, kind, status, control,
// evidence and rerun command, then a section per claim not reproduced, the
// figures and the details of every claim) and DIR/report.json ({"headline",
// "claims": [{"label", "statement", "kind", "status", "evidence", "command",
// "seconds", "files", "values", "failed_step", "missing", "hypotheses",
// "readings", "conventions", "control", "no_control", "margins"}, ...]}).
#ifndef DPMSR_CLAIMS_REPORT_H_
#define DPMSR_CLAIMS_REPORT_H_

#include <functional>
#include <string>
#include <vector>

#include "claims/checks.h"
#include "claims/registry.h"

namespace dpmsr {

struct ClaimReport {
  Claim claim;
  ClaimResult result;
  double seconds = 0;
  bool completed = true;  // false: the check threw; the status is then "not checkable"
};

// Checks each claim in order, calling `progress(i, claim)` before claim i
// (0-based) and `done(report)` after it. A check that throws is reported as
// not checkable, with the error as its reason, and completed = false.
std::vector<ClaimReport> RunClaims(const std::vector<Claim>& claims, ClaimContext& context,
                                   const std::function<void(size_t, const Claim&)>& progress,
                                   const std::function<void(const ClaimReport&)>& done);

// Writes report.md and report.json into the context's folder; `producer`
// names the binary and its revision.
void WriteReport(const ClaimContext& context, const std::vector<ClaimReport>& reports,
                 const std::string& producer);

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_REPORT_H_
