// The group kernels of every kernel path (optimized/kernel_path.h: the
// scalar one and each Highway target's vector one, one signature) against
// the reference rule of step 2 (reference/trimming.h on exact rationals):
// exhaustively on every vector of relative values in {-1, 0, 1}^d, d <= 7,
// and every trim 0..d+1; and on random doubles up to d = 64, tie-heavy and
// continuous, with trims up to the threshold limit and beyond. The dropped
// set must be the rule's, and the kept count and sum those of that set.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/rational.h"
#include "optimized/kernel_path.h"
#include "optimized/trimming_kernel.h"
#include "reference/trimming.h"

namespace dpmsr {
namespace {

// One agent's input: its own position and its received values in list
// order.
struct Agent {
  double own = 0;
  std::vector<double> values;
};

// The reference decision, on the exact relative values x_j - x_i (doubles
// are dyadic rationals, so FromDouble and the subtraction are exact: no
// rounding can merge two values the kernel tells apart).
std::vector<uint8_t> ReferenceDrop(const Agent& a, int trim) {
  std::vector<Rational> relative;
  for (const double v : a.values) relative.push_back(FromDouble(v) - FromDouble(a.own));
  const std::vector<bool> ignored = IgnoredByDpMsr<Rational>(relative, trim);
  return std::vector<uint8_t>(ignored.begin(), ignored.end());
}

// The scalar path at two group widths (it accepts any), and each vector path
// at its own.
struct Harness {
  KernelPath path;
  int lanes;
};
std::vector<Harness> Harnesses() {
  std::vector<Harness> out;
  for (const KernelPath& path : AvailableKernelPaths()) {
    if (path.target == 0) {
      out.push_back({path, 1});
      out.push_back({path, 3});
    } else {
      out.push_back({path, path.lanes});
    }
  }
  return out;
}

// Runs `h`'s group kernel on agents (all with the same number of values; as
// many as the harness's lanes) with one trim, and checks each lane against
// the reference: the dropped set, and the kept count and sum formed by an
// independent loop over the reference's kept values in list order.
void CheckGroup(const Harness& h, const std::vector<Agent>& agents, int trim) {
  const int lanes = h.lanes;
  ASSERT_EQ(static_cast<int>(agents.size()), lanes);
  const int d = static_cast<int>(agents[0].values.size());
  std::vector<double> value(static_cast<size_t>(lanes) * d), own(lanes);
  for (int l = 0; l < lanes; ++l) {
    own[l] = agents[l].own;
    for (int q = 0; q < d; ++q) value[q * lanes + l] = agents[l].values[q];
  }
  // Outputs pre-filled with values no lane may leave behind.
  std::vector<uint8_t> drop(value.size(), 2);
  std::vector<int> kept(lanes, -1);
  std::vector<double> sum(lanes, -1.5);
  std::vector<double> lane_value(d);
  std::vector<int> upper(d), lower(d);
  fast::TrimGroup g;
  g.lanes = lanes;
  g.received = d;
  g.trim = trim;
  g.value = value.data();
  g.own = own.data();
  g.drop = drop.data();
  g.kept = kept.data();
  g.sum = sum.data();
  g.lane_value = lane_value.data();
  g.scratch = {upper.data(), lower.data()};
  h.path.trim_group(g);
  for (int l = 0; l < lanes; ++l) {
    const std::vector<uint8_t> expected = ReferenceDrop(agents[l], trim);
    std::vector<uint8_t> got(d);
    for (int q = 0; q < d; ++q) got[q] = drop[l * d + q];
    std::string shown;
    for (const double v : agents[l].values) shown += std::to_string(v) + " ";
    ASSERT_EQ(got, expected) << h.path.name << " lanes " << lanes << " lane " << l << " trim "
                             << trim << " own " << agents[l].own << " values " << shown;
    int expected_kept = 0;
    double expected_sum = 0;
    for (int q = 0; q < d; ++q) {
      if (expected[q]) continue;
      ++expected_kept;
      expected_sum += agents[l].values[q];
    }
    ASSERT_EQ(kept[l], expected_kept) << h.path.name << " lane " << l;
    // Same additions in the same order (adding +0 for a dropped value
    // changes no sum that is not -0, and sums from +0 never are).
    ASSERT_EQ(sum[l], expected_sum) << h.path.name << " lane " << l;
  }
}

// The vector in {-1, 0, 1}^d numbered `index` (base 3, digit q = entry q).
std::vector<double> TernaryVector(int index, int d) {
  std::vector<double> v(d);
  for (int q = 0; q < d; ++q, index /= 3) v[q] = index % 3 - 1;
  return v;
}

TEST(TrimmingKernelPathsTest, PathsAreListedAndNamed) {
  const std::vector<KernelPath> paths = AvailableKernelPaths();
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths[0].name, "scalar");
  EXPECT_EQ(paths[0].lanes, 1);
  for (size_t p = 1; p < paths.size(); ++p) {
    EXPECT_NE(paths[p].target, 0) << paths[p].name;
    // Doubles per vector: 2 (SSE), 4 (AVX2), 8 (AVX-512).
    EXPECT_TRUE(paths[p].lanes == 2 || paths[p].lanes == 4 || paths[p].lanes == 8)
        << paths[p].name << " " << paths[p].lanes;
    EXPECT_EQ(KernelPathNamed(paths[p].name).target, paths[p].target);
  }
  const KernelPath best = BestKernelPath();
  EXPECT_TRUE(std::any_of(paths.begin(), paths.end(),
                          [&](const KernelPath& p) { return p.name == best.name; }));
  try {
    KernelPathNamed("AVX9");
    FAIL() << "no error for an unknown path";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "kernel");
    EXPECT_NE(std::string(e.what()).find("scalar"), std::string::npos) << e.what();
  }
}

// Every vector of {-1, 0, 1}^d, d = 0..7, own position 0, every trim
// 0..d+1 (so t = 0, t at and beyond each side's size), on every path. The
// lanes of a group hold different vectors: consecutive numbers (which
// differ in their first entries) and numbers a stride apart (which differ
// in their last), so that one group mixes lanes with ties at a threshold,
// lanes without and lanes whose sides are smaller than the trim.
TEST(TrimmingKernelPathsTest, ExhaustiveOnTernaryVectors) {
  for (const Harness& h : Harnesses()) {
    for (int d = 0; d <= 7; ++d) {
      int count = 1;
      for (int q = 0; q < d; ++q) count *= 3;
      for (int trim = 0; trim <= d + 1; ++trim) {
        for (const bool strided : {false, true}) {
          const int groups = (count + h.lanes - 1) / h.lanes;
          for (int gi = 0; gi < groups; ++gi) {
            std::vector<Agent> agents(h.lanes);
            for (int l = 0; l < h.lanes; ++l) {
              const int index = strided ? (gi + l * groups) % count : (gi * h.lanes + l) % count;
              agents[l].values = TernaryVector(index, d);
            }
            CheckGroup(h, agents, trim);
            if (HasFatalFailure()) return;
          }
        }
      }
    }
  }
}

// Random doubles, d up to 64: tie-heavy draws (small integer sets around the
// own position, own among them) and continuous draws; trims from 0 to 8 (the
// threshold kernel's limit), and beyond it (selection), up to d + 1.
TEST(TrimmingKernelPathsTest, RandomValuesAgainstReference) {
  static_assert(fast::kMaxThresholdTrim == 8);
  std::mt19937_64 rng(20261218);
  for (const Harness& h : Harnesses()) {
    for (int trial = 0; trial < 300; ++trial) {
      const int d = std::uniform_int_distribution<int>(0, 64)(rng);
      const int kind = trial % 3;  // 0: {-1, 0, 1}, 1: {0..4} + own, 2: continuous
      std::vector<int> trims = {0, 1, 2, 3, 5, 8, 9, 12, d / 2, d + 1};
      for (const int trim : trims) {
        std::vector<Agent> agents(h.lanes);
        for (Agent& a : agents) {
          a.own = kind == 2 ? std::uniform_real_distribution<double>(-10, 10)(rng)
                            : std::uniform_int_distribution<int>(-3, 3)(rng) + 0.5;
          for (int q = 0; q < d; ++q) {
            switch (kind) {
              case 0:
                a.values.push_back(std::uniform_int_distribution<int>(-1, 1)(rng));
                break;
              case 1:
                a.values.push_back(a.own + std::uniform_int_distribution<int>(-2, 2)(rng));
                break;
              default:
                a.values.push_back(std::uniform_real_distribution<double>(-10, 10)(rng));
            }
          }
        }
        CheckGroup(h, agents, trim);
        if (HasFatalFailure()) return;
      }
    }
  }
}

// Values at the own position only, and both infinities' neighbours: a side
// of size d made of x_i itself (picked by both rules, dropped once), and
// the largest finite doubles, whose insertion network must not overflow.
TEST(TrimmingKernelPathsTest, BoundaryValues) {
  const double big = std::numeric_limits<double>::max();
  for (const Harness& h : Harnesses()) {
    for (int d = 0; d <= 10; ++d) {
      for (int trim = 0; trim <= 9; ++trim) {
        std::vector<Agent> agents(h.lanes);
        for (int l = 0; l < h.lanes; ++l) {
          agents[l].own = l % 2 == 0 ? 0.0 : -big;
          for (int q = 0; q < d; ++q) {
            agents[l].values.push_back(l % 2 == 0 ? 0.0 : (q % 3 == 0 ? big : -big));
          }
        }
        CheckGroup(h, agents, trim);
        if (HasFatalFailure()) return;
      }
    }
  }
}

}  // namespace
}  // namespace dpmsr
