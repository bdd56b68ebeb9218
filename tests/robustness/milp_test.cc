// The exported Usevitch-Panagou programmes, solved by CBC (Debian package
// coinor-cbc), give the profile the exhaustive baseline computes.
#include "robustness/milp.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "robustness/constructions.h"
#include "robustness/robustness.h"
#include "test_support/external_tool.h"
#include "test_support/solvers.h"

namespace dpmsr {
namespace {

// Objective of `lp` solved by cbc; nullopt if infeasible.
std::optional<double> SolveWithCbc(const std::string& lp) {
  const test::ProcessResult result = test::RunCbc(lp);
  EXPECT_EQ(result.exit_code, 0) << "is Debian's coinor-cbc installed? " << result.err;
  return ParseCbcSolution(result.out);
}

TEST(Milp, CbcAgreesWithTheExhaustiveProfile) {
  DPMSR_REQUIRE_TOOL("cbc", "coinor-cbc");
  RobustnessOptions ex;
  ex.algorithm = RobustnessAlgorithm::kExhaustive;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    int n = 4 + static_cast<int>(seed % 6);
    Digraph g = ErdosRenyiDigraph(n, 0.25 + 0.05 * static_cast<double>(seed % 10), seed);
    RobustnessProfile p = ComputeProfile(g, ex);
    std::optional<double> max_r = SolveWithCbc(MaxRobustnessLp(g));
    ASSERT_TRUE(max_r.has_value());
    EXPECT_EQ(std::lround(*max_r), p.max_r_upper) << seed;
    for (int r = 1; r <= (n + 1) / 2; ++r) {
      std::optional<double> m = SolveWithCbc(MinCostLp(g, r));
      int s = m ? std::min(n, static_cast<int>(std::lround(*m))) : n;
      EXPECT_EQ(s, p.s_upper[r - 1]) << "seed " << seed << " r " << r;
    }
  }
  EXPECT_FALSE(SolveWithCbc(MinCostLp(CompleteGraph(5), 2)).has_value());
}

TEST(Milp, ParsesCbcStatus) {
  EXPECT_EQ(ParseCbcSolution("Optimal - objective value 3.00000000\n      0 t 3 0\n"), 3.0);
  EXPECT_FALSE(ParseCbcSolution("Infeasible - objective value 0.0\n").has_value());
  EXPECT_FALSE(ParseCbcSolution("Integer infeasible - objective value 0.0\n").has_value());
  EXPECT_THROW(ParseCbcSolution("Stopped on time - objective value 4\n"), InputError);
}

// The value must be one finite number: std::stod took "nan", "1e999"
// (out_of_range, not an InputError) and "3 junk".
TEST(Milp, RefusesObjectiveValuesThatAreNoNumber) {
  for (const char* text : {"Optimal - objective value nan\n", "Optimal - objective value 1e999\n",
                           "Optimal - objective value 3 junk\n", "Optimal - objective value\n",
                           "Optimal - objective value inf\n"}) {
    EXPECT_THROW(ParseCbcSolution(text), InputError) << text;
  }
  EXPECT_EQ(ParseCbcSolution("Optimal - objective value -2.5e1 \r\n"), -25.0);
}

// A long first line is quoted by its first 60 bytes and its length, never
// copied whole (found by the fuzz target's 100 KB inputs).
TEST(Milp, LongLinesAreQuotedByTheirExcerpt) {
  const std::string digits(100'000, '7');
  const std::string optimal = "Optimal - objective value ";  // 26 bytes
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {optimal + digits + "\n", "CBC solution: expected a finite objective value, got '" +
                                         optimal + std::string(34, '7') + "... (100026 bytes)'"},
           {digits + "\n", "CBC solution: CBC did not prove optimality: '" + std::string(60, '7') +
                               "... (100000 bytes)'"}}) {
    try {
      ParseCbcSolution(text);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
}

}  // namespace
}  // namespace dpmsr
