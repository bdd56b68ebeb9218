// Step 2 of DP-MSR against hand-worked cases and against an independent
// formulation of the rule (a neighbour is dropped by the upper rule iff its
// value is >= 0 and fewer than t nonnegative values precede it in the order
// "larger first, then smaller agent number"), over a deterministic table of
// sizes, tie-heavy values and t = 0 .. size + 1.
#include "reference/trimming.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "model/rational.h"

namespace dpmsr {
namespace {

std::vector<bool> Independent(const std::vector<int>& r, int t) {
  std::vector<bool> out(r.size(), false);
  for (size_t q = 0; q < r.size(); ++q) {
    int ahead_upper = 0, ahead_lower = 0;
    for (size_t p = 0; p < r.size(); ++p) {
      if (p == q) continue;
      if (r[p] >= 0 && (r[p] > r[q] || (r[p] == r[q] && p < q))) ++ahead_upper;
      if (r[p] <= 0 && (r[p] < r[q] || (r[p] == r[q] && p < q))) ++ahead_lower;
    }
    out[q] = (r[q] >= 0 && ahead_upper < t) || (r[q] <= 0 && ahead_lower < t);
  }
  return out;
}

TEST(TrimmingTest, PaperExampleAgent3) {
  // Agent 3 of Section `sect: simulations` at k = 0: neighbours 2, 4, 5 at
  // relative positions 1.5, -1.5, 5.5; f = 1 drops agent 5 and agent 4.
  const std::vector<Rational> r = {Rational(3, 2), Rational(-3, 2), Rational(11, 2)};
  EXPECT_EQ(IgnoredByDpMsr<Rational>(r, 1), (std::vector<bool>{false, true, true}));
}

TEST(TrimmingTest, FewerThanFOnASideDropsAllOfThem) {
  // Two nonnegative values with f = 3: both dropped; the single negative too.
  const std::vector<int> r = {4, -1, 2};
  EXPECT_EQ(IgnoredByDpMsr<int>(r, 3), (std::vector<bool>{true, true, true}));
}

TEST(TrimmingTest, ZeroSelectedByBothRulesIsDroppedOnce) {
  // Values 0, 5, -5 with f = 1: the upper rule drops 5, the lower drops -5,
  // zero survives. With values 0, 0 and f = 1, the upper rule takes the first
  // zero (smaller number first) and so does the lower rule: only it goes.
  EXPECT_EQ(IgnoredByDpMsr<int>(std::vector<int>{0, 5, -5}, 1),
            (std::vector<bool>{false, true, true}));
  EXPECT_EQ(IgnoredByDpMsr<int>(std::vector<int>{0, 0}, 1), (std::vector<bool>{true, false}));
}

TEST(TrimmingTest, TiesGoToTheSmallerNumberFirst) {
  const std::vector<int> r = {3, 3, 3, -2, -2};
  EXPECT_EQ(IgnoredByDpMsr<int>(r, 2), (std::vector<bool>{true, true, false, true, true}));
}

TEST(TrimmingTest, ZeroTrimKeepsEverything) {
  const std::vector<int> r = {1, -1, 0};
  EXPECT_EQ(IgnoredByDpMsr<int>(r, 0), (std::vector<bool>(3, false)));
  EXPECT_TRUE(IgnoredByDpMsr<int>(std::vector<int>{}, 2).empty());
}

TEST(TrimmingTest, NegativeTrimIsRejected) {
  EXPECT_THROW(IgnoredByDpMsr<int>(std::vector<int>{1}, -1), std::invalid_argument);
}

TEST(TrimmingTest, AgreesWithIndependentRuleOnTieHeavyTable) {
  std::mt19937 rng(7);
  for (int size = 0; size <= 9; ++size) {
    for (int range : {0, 1, 2, 5}) {  // range 0: all zeros; small ranges: many ties
      for (int trial = 0; trial < 30; ++trial) {
        std::vector<int> r(size);
        for (int& v : r) v = std::uniform_int_distribution<int>(-range, range)(rng);
        for (int t = 0; t <= size + 1; ++t) {
          ASSERT_EQ(IgnoredByDpMsr<int>(r, t), Independent(r, t)) << "size " << size << " t " << t;
          // The same decisions on rationals and doubles.
          std::vector<Rational> rq(r.begin(), r.end());
          std::vector<double> rd(r.begin(), r.end());
          ASSERT_EQ(IgnoredByDpMsr<Rational>(rq, t), Independent(r, t));
          ASSERT_EQ(IgnoredByDpMsr<double>(rd, t), Independent(r, t));
        }
      }
    }
  }
}

}  // namespace
}  // namespace dpmsr
