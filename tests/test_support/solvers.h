// The external solvers that the exported formulas are checked and measured
// with: clasp (Debian package clasp) on the closed-pair formula
// (robustness/opb.h) and CBC (coinor-cbc) on the MILP (robustness/milp.h).
#ifndef DPMSR_TEST_SUPPORT_SOLVERS_H_
#define DPMSR_TEST_SUPPORT_SOLVERS_H_

#include <string>
#include <vector>

#include "test_support/child_process.h"

namespace dpmsr::test {

// clasp on the OPB text (read from standard input) with extra options.
// clasp exits with 10 (a model found), 20 (search space exhausted) or 30
// (both); its "s" line says which answer it is (ParseOpbSolution).
ProcessResult RunClasp(const std::string& opb, const std::vector<std::string>& options = {});

// cbc on the LP text, `seconds` of time limit when > 0; the solution file's
// text (ParseCbcSolution) in `out`, exit code 0 when cbc ran normally.
// Files are per process in /tmp, so concurrent builds do not collide.
ProcessResult RunCbc(const std::string& lp, double seconds = 0);

}  // namespace dpmsr::test

#endif  // DPMSR_TEST_SUPPORT_SOLVERS_H_
