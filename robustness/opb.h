// Export of the threshold question of r-robustness as a pseudo-Boolean
// satisfiability problem in the OPB format of the pseudo-Boolean
// competitions, which clasp (Debian package clasp), Sat4j, RoundingSat and
// MiniSat+ read. The solvers' native cardinality reasoning proves some
// thresholds of 100-agent k-in digraphs faster than our clause encoding
// (docs/benchmarks.md), so users can hand the hard ones to any of them.
//
// A set S is closed for r when no agent of S has r in-neighbours outside it,
// i.e. X^r_S = {}; g is r-robust iff there are no two nonempty disjoint
// closed sets, i.e. (r,1)-robust iff the formula below is unsatisfiable.
#ifndef DPMSR_ROBUSTNESS_OPB_H_
#define DPMSR_ROBUSTNESS_OPB_H_

#include <optional>
#include <string>

#include "model/digraph.h"
#include "robustness/robustness.h"

namespace dpmsr {

// Variables x1..xn (agent i in S1: x(i+1)) and x(n+1)..x(2n) (in S2):
//   x(i) + x(n+i) <= 1                       (disjoint)
//   sum_{j in N_i} x(j) >= q_i x(i), likewise for S2, q_i = d_i - r + 1
//                                            (closed; omitted when q_i <= 0)
//   sum x(1..n) >= 1, sum x(n+1..2n) >= 1    (nonempty)
//   x(n+i) <= sum_{j < i} x(j)               (the lowest agent of S1 u S2
//                                             is in S1: breaks the swap)
// written as ">=" constraints with integer coefficients. The symmetry rows
// hold about n^2 / 2 terms. Throws InputError("r") for r < 1.
std::string ClosedPairsOpb(const Digraph& g, int r);

// Reads the output of a PB solver run on ClosedPairsOpb(g, r) for a graph of
// n agents ("s SATISFIABLE" with "v" lines listing the literals, or
// "s UNSATISFIABLE"): nullopt when unsatisfiable (g is r-robust), else the
// pair of the model (r set, X sets empty; check it with CheckCertificate).
// Throws InputError ("PB solver answer", with the line where there is one)
// for any other status (e.g. UNKNOWN on a time limit) or none, a second
// status, a literal that is not one of x1..x(2n) (or 0), a variable
// assigned twice, a model that names no agent of one of the sets or puts
// an agent in both.
std::optional<RobustnessPair> ParseOpbSolution(const std::string& text, int n, int r);

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_OPB_H_
