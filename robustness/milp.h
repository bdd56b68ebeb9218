// Export of the mixed-integer programmes of Usevitch & Panagou ("Determining
// r- and (r,s)-robustness of digraphs using mixed integer linear
// programming", Automatica 2020) in CPLEX LP format, which CBC, GLPK
// (glpsol --lp), HiGHS, SCIP, Gurobi and CPLEX read.
//
// With L = D - A the in-Laplacian, (L b)_i = d_i b_i - sum_{j in N_i} b_j is,
// for an indicator vector b of a set S and i in S, the number of
// in-neighbours of i outside S (and <= 0 for i outside S).
#ifndef DPMSR_ROBUSTNESS_MILP_H_
#define DPMSR_ROBUSTNESS_MILP_H_

#include <optional>
#include <string>

#include "model/digraph.h"

namespace dpmsr {

// The largest r such that g is r-robust is the optimum of
//   min t  s.t.  t >= (L b1)_i, t >= (L b2)_i (all i), b1 + b2 <= 1,
//                sum b1 >= 1, sum b2 >= 1, b1, b2 binary.
// (Infeasible only for n = 1.)
std::string MaxRobustnessLp(const Digraph& g);

// For fixed r >= 1, the largest s with g (r,s)-robust is min(n, optimum) of
//   min sum y1 + sum y2  s.t.  (L bk)_i - d_i yk_i <= r - 1, yk <= bk,
//                sum (bk - yk) >= 1 (k = 1, 2), b1 + b2 <= 1, all binary,
// and n when infeasible: yk marks X^r_Sk, and sum (bk - yk) >= 1 asks for
// a node with fewer than r in-neighbours outside Sk, i.e. X^r_Sk != Sk.
std::string MinCostLp(const Digraph& g, int r);

// Optimal objective value from a CBC solution file (`cbc f.lp solve solu
// out`): the value, or nullopt when CBC reports the problem infeasible
// ("Infeasible" or "Integer infeasible").
// Throws InputError ("CBC solution") for any other status (e.g. stopped on
// time) and for a value that is not one finite number.
std::optional<double> ParseCbcSolution(const std::string& text);

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_MILP_H_
