// The closed-pair formula (robustness/opb.h): its text on a graph small
// enough to write by hand, and, solved by clasp (Debian package clasp), the
// verdict of the exhaustive profile on random digraphs, with every model a
// pair that the certificate checker accepts.
#include "robustness/opb.h"

#include <stdexcept>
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

// clasp's answer on `opb`; clasp exits with 10 (a model found), 20 (search
// space exhausted) or 30 (both), and the "s" line read later says which.
std::string SolveWithClasp(const std::string& opb) {
  const test::ProcessResult result = test::RunClasp(opb);
  EXPECT_TRUE(result.exit_code == 10 || result.exit_code == 20 || result.exit_code == 30)
      << "is Debian's clasp installed? exit status " << result.exit_code << ": " << result.err;
  return result.out;
}

// Agent 2 receives agent 1 (the path 1 -> 2), r = 1: q_1 = 0 (no row),
// q_2 = 1. Its closed sets are {1} and {1,2}, so no two are disjoint: the
// path is 1-robust and the formula unsatisfiable.
TEST(Opb, PathFormulaByHand) {
  Digraph g(2, {{0, 1}});
  EXPECT_EQ(ClosedPairsOpb(g, 1),
            "* #variable= 4 #constraint= 8\n"
            "-1 x1 -1 x3 >= -1 ;\n"
            "-1 x2 -1 x4 >= -1 ;\n"
            "+1 x1 -1 x2 >= 0 ;\n"
            "+1 x3 -1 x4 >= 0 ;\n"
            "+1 x1 +1 x2 >= 1 ;\n"
            "+1 x3 +1 x4 >= 1 ;\n"
            "-1 x3 >= 0 ;\n"
            "+1 x1 -1 x4 >= 0 ;\n");
  EXPECT_FALSE(ParseOpbSolution(SolveWithClasp(ClosedPairsOpb(g, 1)), 2, 1).has_value());
  EXPECT_THROW(ClosedPairsOpb(g, 0), InputError);
}

TEST(Opb, ClaspAgreesWithTheExhaustiveProfile) {
  DPMSR_REQUIRE_TOOL("clasp", "clasp");
  RobustnessOptions ex;
  ex.algorithm = RobustnessAlgorithm::kExhaustive;
  int satisfiable = 0, unsatisfiable = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const int n = 2 + static_cast<int>(seed % 8);
    Digraph g = ErdosRenyiDigraph(n, 0.3 + 0.05 * static_cast<double>(seed % 12), seed);
    RobustnessProfile p = ComputeProfile(g, ex);
    ASSERT_TRUE(p.complete());
    // Beyond ceil(n/2) no graph is r-robust (Lemma (v)): satisfiable too.
    for (int r = 1; r <= (n + 1) / 2 + 1; ++r) {
      const bool robust = r <= (n + 1) / 2 && p.s_upper[r - 1] >= 1;
      std::optional<RobustnessPair> pair =
          ParseOpbSolution(SolveWithClasp(ClosedPairsOpb(g, r)), n, r);
      EXPECT_EQ(!pair.has_value(), robust) << "seed " << seed << " r " << r;
      if (pair) {
        EXPECT_EQ(CheckCertificate(g, r, 1, *pair), "") << "seed " << seed << " r " << r;
        ++satisfiable;
      } else {
        ++unsatisfiable;
      }
    }
  }
  // Both verdicts occur, so the agreement means something.
  EXPECT_GT(satisfiable, 10);
  EXPECT_GT(unsatisfiable, 10);
}

TEST(Opb, ParsesSolverStatus) {
  EXPECT_FALSE(ParseOpbSolution("c clasp\ns UNSATISFIABLE\n", 2, 1).has_value());
  std::optional<RobustnessPair> pair =
      ParseOpbSolution("v -x1 x2 x3\nv -x4 0\ns SATISFIABLE\n", 2, 1);
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->s1, std::vector<int>{1});
  EXPECT_EQ(pair->s2, std::vector<int>{0});
  EXPECT_EQ(pair->r, 1);
  EXPECT_THROW(ParseOpbSolution("s UNKNOWN\n", 2, 1), InputError);
  EXPECT_THROW(ParseOpbSolution("s SATISFIABLE\n", 2, 1), InputError);
  EXPECT_THROW(ParseOpbSolution("v x5\ns SATISFIABLE\n", 2, 1), InputError);
  EXPECT_THROW(ParseOpbSolution("v x1 xb\ns SATISFIABLE\n", 2, 1), InputError);
}

// A model that would mean a wrong pair is refused, naming the line where
// there is one: a variable given twice (S1 would list agent 1 twice), an
// agent in both sets (x1 and x3 with n = 2), no status, two statuses.
TEST(Opb, RefusesModelsThatAreNoPair) {
  auto message = [](const std::string& text) {
    try {
      ParseOpbSolution(text, 2, 1);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("v x1 x4\nv x1\ns SATISFIABLE\n"), "PB solver answer:2: x1 is assigned twice");
  EXPECT_EQ(message("v x1 -x1 x4\ns SATISFIABLE\n"), "PB solver answer:1: x1 is assigned twice");
  EXPECT_EQ(message("v x1 x3\ns SATISFIABLE\n"),
            "PB solver answer: the model puts agent 1 in both S1 (x1) and S2 (x3), which the "
            "formula forbids");
  EXPECT_EQ(message("v x1 x4\n"), "PB solver answer: no 's' line");
  EXPECT_EQ(message("s SATISFIABLE\ns UNSATISFIABLE\n"), "PB solver answer:2: a second 's' line");
}

// A long token of the answer is quoted by its first 60 bytes and its
// length, never copied whole (found by the fuzz target's 100 KB inputs).
TEST(Opb, LongTokensAreQuotedByTheirExcerpt) {
  const std::string digits(100'000, '7');
  const std::string sixty(59, '7');
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {"v x" + digits + "\n",
            "PB solver answer:1: literal 'x" + sixty + "... (100001 bytes)' is not one of x1..x4"},
           {"s " + digits + "\n",
            "PB solver answer: the PB solver reports '" + sixty + "7" + "... (100000 bytes)'"}}) {
    try {
      ParseOpbSolution(text, 2, 1);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
}

}  // namespace
}  // namespace dpmsr
