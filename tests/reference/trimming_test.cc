// Step 2 of DP-MSR, one typed test run for every implementation of the rule:
// the reference (reference/trimming.h) on int, Rational and double, and the
// double engine's trimming kernel (optimized/trimming_kernel.h). Each is
// checked against hand-worked cases (chosen to reach each of the kernel's
// paths: thresholds for trims 1 and 2 with and without ties at a threshold,
// selection for trims above 2, sides with fewer than t entries, values equal
// to x_i) and against an independent formulation of the rule (a neighbour is
// dropped by the upper rule iff its value is >= 0 and fewer than t
// nonnegative values precede it in the order "larger first, then smaller
// agent number"), over a deterministic table of sizes, tie-heavy values and
// t = 0 .. size + 1.
#include <cstdint>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/rational.h"
#include "optimized/trimming_kernel.h"
#include "reference/trimming.h"

namespace dpmsr {
namespace {

// The implementations under test: Ignored(relative, t) on Value.
template <typename V>
struct Reference {
  using Value = V;
  static std::string Name();
  static std::vector<bool> Ignored(std::span<const V> relative, int t) {
    return IgnoredByDpMsr<V>(relative, t);
  }
};

struct FastKernel {
  using Value = double;
  static std::string Name() { return "FastKernel"; }
  static std::vector<bool> Ignored(std::span<const double> relative, int t) {
    return fast::IgnoredByDpMsr<double>(relative, t);
  }
};

using Implementations =
    ::testing::Types<Reference<int>, Reference<Rational>, Reference<double>, FastKernel>;

template <>
std::string Reference<int>::Name() {
  return "ReferenceInt";
}
template <>
std::string Reference<Rational>::Name() {
  return "ReferenceRational";
}
template <>
std::string Reference<double>::Name() {
  return "ReferenceDouble";
}

struct ImplementationName {
  template <typename Implementation>
  static std::string GetName(int) {
    return Implementation::Name();
  }
};

template <typename Implementation>
class TrimmingTest : public ::testing::Test {
 protected:
  // The decision on integer relative values, converted to Value (exactly:
  // every value of these tests is a small integer).
  static std::vector<bool> Ignored(const std::vector<int>& relative, int t) {
    using Value = typename Implementation::Value;
    const std::vector<Value> values(relative.begin(), relative.end());
    return Implementation::Ignored(values, t);
  }
};
TYPED_TEST_SUITE(TrimmingTest, Implementations, ImplementationName);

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

using Flags = std::vector<bool>;

TYPED_TEST(TrimmingTest, PaperExampleAgent3) {
  // Agent 3 of Section `sect: simulations` at k = 0: neighbours 2, 4, 5 at
  // relative positions 1.5, -1.5, 5.5 (here doubled: the rule compares
  // values only, so scaling by 2 keeps every decision); f = 1 drops agent 5
  // and agent 4.
  EXPECT_EQ(this->Ignored({3, -3, 11}, 1), (Flags{false, true, true}));
}

TYPED_TEST(TrimmingTest, FewerThanTOnASideDropsAllOfThem) {
  // Two nonnegative values with t = 3: both dropped; the single negative too.
  EXPECT_EQ(this->Ignored({4, -1, 2}, 3), (Flags{true, true, true}));
  // The same with t = 2 (thresholds: each side's threshold is x_i).
  EXPECT_EQ(this->Ignored({4, -1}, 2), (Flags{true, true}));
  EXPECT_EQ(this->Ignored({4, -1, -6}, 2), (Flags{true, true, true}));
  // One side empty: t = 1 and t = 2 drop only on the other side.
  EXPECT_EQ(this->Ignored({3, 1, 2}, 1), (Flags{true, false, false}));
  EXPECT_EQ(this->Ignored({-3, -1, -2}, 2), (Flags{true, false, true}));
  EXPECT_EQ(this->Ignored({-3, -1, -2, -5, -4}, 4), (Flags{true, false, true, true, true}));
}

TYPED_TEST(TrimmingTest, ZeroSelectedByBothRulesIsDroppedOnce) {
  // Values 0, 5, -5 with t = 1: the upper rule drops 5, the lower drops -5,
  // zero survives. With values 0, 0 and t = 1, the upper rule takes the
  // first zero (smaller number first) and so does the lower rule: only it
  // goes.
  EXPECT_EQ(this->Ignored({0, 5, -5}, 1), (Flags{false, true, true}));
  EXPECT_EQ(this->Ignored({0, 0}, 1), (Flags{true, false}));
  // t = 2: each side is 1 or -1 and then the first zero.
  EXPECT_EQ(this->Ignored({0, 1, 0, -1}, 2), (Flags{true, true, false, true}));
  // t = 3 (selection): each side has three entries, all go.
  EXPECT_EQ(this->Ignored({0, 1, 0, -1}, 3), (Flags{true, true, true, true}));
  // t = 3 with five zeros and 2, -2: each side takes its non-zero value and
  // the first two zeros.
  EXPECT_EQ(this->Ignored({0, 2, 0, 0, -2, 0, 0}, 3),
            (Flags{true, true, true, false, true, false, false}));
}

TYPED_TEST(TrimmingTest, TiesGoToTheSmallerNumberFirst) {
  EXPECT_EQ(this->Ignored({3, 3, 3, -2, -2}, 2), (Flags{true, true, false, true, true}));
  // t = 1, ties at both thresholds.
  EXPECT_EQ(this->Ignored({-2, 3, -2, 3, 3}, 1), (Flags{true, true, false, false, false}));
  // t = 2, one value beyond the threshold and ties at it: 5 and the first 3
  // go; -4 and the first -1.
  EXPECT_EQ(this->Ignored({3, -1, 5, 3, -4, -1, 3}, 2),
            (Flags{true, true, true, false, true, false, false}));
  // t = 2, ties at the upper threshold only, the lower side decided.
  EXPECT_EQ(this->Ignored({1, 1, 1, -3, -2, -1}, 2), (Flags{true, true, false, true, true, false}));
}

TYPED_TEST(TrimmingTest, TrimsAboveTwoSelect) {
  // t = 3 and 4 on ties: the first entries of each side's order.
  EXPECT_EQ(this->Ignored({4, 4, 1, 4, 4, -1, -1, -1, -1}, 3),
            (Flags{true, true, false, true, false, true, true, true, false}));
  EXPECT_EQ(this->Ignored({4, 4, 1, 4, 4, -1, -1, -1, -1}, 4),
            (Flags{true, true, false, true, true, true, true, true, true}));
  // Distinct values: the three largest and the three smallest.
  EXPECT_EQ(this->Ignored({9, -7, 2, 8, -1, 6, -8, 1, -9, 3}, 3),
            (Flags{true, true, false, true, false, true, true, false, true, false}));
}

TYPED_TEST(TrimmingTest, AllEqualValues) {
  // Above x_i: only the upper rule applies, the first t go.
  EXPECT_EQ(this->Ignored({2, 2, 2, 2}, 1), (Flags{true, false, false, false}));
  EXPECT_EQ(this->Ignored({2, 2, 2, 2}, 2), (Flags{true, true, false, false}));
  EXPECT_EQ(this->Ignored({2, 2, 2, 2}, 3), (Flags{true, true, true, false}));
  EXPECT_EQ(this->Ignored({-1, -1, -1}, 2), (Flags{true, true, false}));
  // At x_i: both rules pick the same first t.
  EXPECT_EQ(this->Ignored({0, 0, 0}, 1), (Flags{true, false, false}));
  EXPECT_EQ(this->Ignored({0, 0, 0, 0, 0}, 3), (Flags{true, true, true, false, false}));
}

TYPED_TEST(TrimmingTest, ZeroTrimKeepsEverythingAndFullTrimDropsEverything) {
  const std::vector<int> r = {1, -1, 0, 4, 4};
  EXPECT_EQ(this->Ignored(r, 0), Flags(5, false));
  // t = n: every value is on a side of at most n entries.
  EXPECT_EQ(this->Ignored(r, 5), Flags(5, true));
  EXPECT_EQ(this->Ignored(r, 6), Flags(5, true));
  EXPECT_EQ(this->Ignored({7}, 1), Flags{true});
  EXPECT_EQ(this->Ignored({7, 7}, 2), (Flags{true, true}));
  EXPECT_TRUE(this->Ignored({}, 0).empty());
  EXPECT_TRUE(this->Ignored({}, 2).empty());
  EXPECT_TRUE(this->Ignored({}, 3).empty());
}

TYPED_TEST(TrimmingTest, NegativeTrimIsRejected) {
  EXPECT_THROW(this->Ignored({1}, -1), std::invalid_argument);
}

// The deterministic table: sizes 0..9 and 16, 31 (past the threshold
// path's reach), ranges 0 (all zeros) and small ranges (many ties),
// t = 0 .. size + 1.
TYPED_TEST(TrimmingTest, AgreesWithIndependentRuleOnTieHeavyTable) {
  std::mt19937 rng(7);
  for (int size : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 16, 31}) {
    for (int range : {0, 1, 2, 5}) {
      for (int trial = 0; trial < 30; ++trial) {
        std::vector<int> r(size);
        for (int& v : r) v = std::uniform_int_distribution<int>(-range, range)(rng);
        for (int t = 0; t <= size + 1; ++t) {
          ASSERT_EQ(this->Ignored(r, t), Independent(r, t))
              << "size " << size << " range " << range << " trial " << trial << " t " << t;
        }
      }
    }
  }
}

// The kernel's core as the engine calls it: on positions with the agent's
// own position x_i != 0, and with the marking pass's per-entry callback.
// Its decision is the rule's on the relative values, and when it says the
// marks it passed were the decision, they are drop[] exactly, each entry
// once in list order.
TEST(TrimmingKernelTest, CoreOnPositionsAgreesAndMarksAreTheDecision) {
  std::mt19937 rng(11);
  for (int size : {0, 1, 2, 3, 5, 8, 13}) {
    for (int range : {0, 1, 3}) {
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<int> r(size);
        for (int& v : r) v = std::uniform_int_distribution<int>(-range, range)(rng);
        for (double own : {-0.75, 1000.5}) {
          std::vector<double> positions;
          for (int v : r) positions.push_back(own + v);
          for (int t = 0; t <= size + 1; ++t) {
            std::vector<uint8_t> drop(size, 2);  // every entry is written
            std::vector<int> upper(size), lower(size);
            std::vector<int> visited;
            std::vector<uint8_t> marks;
            const bool decided =
                fast::MarkIgnoredByDpMsr(positions, own, t, drop.data(),
                                         {upper.data(), lower.data()}, [&](int q, uint8_t mark) {
                                           visited.push_back(q);
                                           marks.push_back(mark);
                                         });
            SCOPED_TRACE(testing::Message() << "size " << size << " own " << own << " t " << t);
            const Flags expected = Independent(r, t);
            ASSERT_EQ(drop, std::vector<uint8_t>(expected.begin(), expected.end()));
            if (t > fast::kMaxThresholdTrim) {
              EXPECT_FALSE(decided);
              EXPECT_TRUE(visited.empty());
              continue;
            }
            std::vector<int> in_order(size);
            for (int q = 0; q < size; ++q) in_order[q] = q;
            ASSERT_EQ(visited, in_order);
            if (decided) {
              ASSERT_EQ(marks, drop);
            }
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace dpmsr
