// The fast engine on every kernel path (optimized/kernel_path.h) computes
// the same trajectory bit for bit: on scenarios that reach the vector path
// (groups of agents of equal in-degree), the scalar path (mixed degrees,
// malicious agents, the last partial group) and the trims of every kind
// (f up to 5, in-degrees up to 24, tie-heavy and continuous positions,
// synchronous and asynchronous with delays), every position and velocity
// is memcmp-equal to the scalar path's at every step, and so is every
// trimming decision (ignored()).
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/digraph.h"
#include "model/rational.h"
#include "model/scenario.h"
#include "optimized/fast_engine.h"
#include "optimized/kernel_path.h"

namespace dpmsr {
namespace {

struct Shape {
  int n = 0;
  int f = 0;
  // In-degrees are drawn from [min_degree, max_degree] for runs of agents
  // of random length (1..48), so that some aligned groups have equal
  // degrees and others mix them; equal bounds give one degree throughout.
  int min_degree = 0, max_degree = 0;
  bool asynchronous = false;
  bool tie_heavy = false;
  int malicious = 0;
  WeightPolicy weights = WeightPolicy::kKept;
  Algorithm algorithm = Algorithm::kDpMsr;
  uint64_t seed = 0;
};

Scenario MakeScenario(const Shape& shape) {
  std::mt19937_64 rng(shape.seed);
  auto below = [&rng](int bound) { return std::uniform_int_distribution<int>(0, bound - 1)(rng); };
  const int n = shape.n;
  std::vector<Edge> edges;
  int degree = shape.min_degree, run = 0;
  for (int i = 0; i < n; ++i) {
    if (run-- == 0) {
      degree = shape.min_degree + below(shape.max_degree - shape.min_degree + 1);
      run = below(48);
    }
    // `degree` distinct in-neighbours other than i.
    std::vector<uint8_t> taken(n, 0);
    taken[i] = 1;
    for (int q = 0; q < degree; ++q) {
      int j = below(n);
      while (taken[j]) j = (j + 1) % n;
      taken[j] = 1;
      edges.push_back({j, i});
    }
  }
  Scenario s;
  s.graph = Digraph(n, edges);
  s.T = Rational(1, 4);
  s.alpha = 5;
  s.f = shape.f;
  s.weights = shape.weights;
  s.algorithm = shape.algorithm;
  s.steps = 12;
  // Positions in [-64, 64] on a grid of 1/256 (continuous), or from
  // {-1, 0, 1} with zero velocities (ties at every threshold).
  auto position = [&]() {
    return shape.tie_heavy ? Rational(below(3) - 1) : Rational(below(32769) - 16384, 256);
  };
  for (int i = 0; i < n; ++i) {
    s.x0.push_back(position());
    s.v0.push_back(shape.tie_heavy ? Rational(0) : Rational(below(33) - 16, 16));
  }
  s.delta.assign(n, Rational(0));
  s.updates.assign(n, UpdateSchedule{});
  for (int m = 0; m < shape.malicious; ++m) {
    MaliciousAgent a;
    a.agent = m * (n / shape.malicious) + below(n / shape.malicious);
    a.positions = {Rational(1000), Rational(-1000), position()};
    s.malicious.push_back(a);
  }
  if (shape.asynchronous) {
    // Every other agent updates every second or third step; a fifth of the
    // edges have a constant delay of 1..3, and a few a cycling one; tau
    // covers the longest hold (2) plus the largest delay (3).
    s.tau = 5;
    for (int i = 0; i < n; i += 2) {
      if (s.IsMalicious(i)) continue;
      s.updates[i].kind = UpdateSchedule::Kind::kPeriodic;
      s.updates[i].period = 2 + below(2);
      s.updates[i].offset = below(static_cast<int>(s.updates[i].period));
    }
    for (const Edge& e : s.graph.edges()) {
      const int draw = below(20);
      if (draw < 4) s.delays.push_back({e, {1 + below(3)}});
      if (draw == 4) s.delays.push_back({e, {0, 3, 1}});
    }
  }
  return s;
}

// Runs the scenario on every path and compares each with the scalar path
// after every step. `vector_share`: the least fraction of the agents the
// vector paths must take (so that the comparison is not scalar against
// scalar).
void CheckPathsAgree(const Shape& shape, double vector_share) {
  const Scenario s = MakeScenario(shape);
  const std::vector<KernelPath> paths = AvailableKernelPaths();
  ASSERT_EQ(paths[0].name, "scalar");
  std::vector<FastEngine> engines;
  for (const KernelPath& path : paths) engines.emplace_back(s, path);
  EXPECT_EQ(engines[0].vector_agents(), 0);
  for (size_t p = 1; p < engines.size(); ++p) {
    EXPECT_GE(engines[p].vector_agents(), vector_share * s.num_agents()) << paths[p].name;
  }
  const int n = s.num_agents();
  for (int64_t k = 0; k < s.steps; ++k) {
    for (FastEngine& e : engines) e.Step();
    const FastEngine& scalar = engines[0];
    for (size_t p = 1; p < engines.size(); ++p) {
      const FastEngine& e = engines[p];
      for (int i = 0; i < n; ++i) {
        const double x = e.position_hat(i, e.k()), x_scalar = scalar.position_hat(i, e.k());
        const double v = e.velocity(i), v_scalar = scalar.velocity(i);
        ASSERT_EQ(std::memcmp(&x, &x_scalar, sizeof x), 0)
            << paths[p].name << " k " << e.k() << " agent " << i << ": x " << x << " vs "
            << x_scalar;
        ASSERT_EQ(std::memcmp(&v, &v_scalar, sizeof v), 0)
            << paths[p].name << " k " << e.k() << " agent " << i << ": v " << v << " vs "
            << v_scalar;
        ASSERT_EQ(e.updated_last_step(i), scalar.updated_last_step(i));
        const std::vector<int> ignored = e.ignored(i);
        ASSERT_EQ(ignored, scalar.ignored(i)) << paths[p].name << " k " << e.k() << " agent " << i;
      }
    }
  }
}

// n = 1003 and 517: never a multiple of a lane count, so the last group is
// partial and goes through the scalar path.
TEST(KernelPathsTest, EqualDegreesEveryTrim) {
  for (int f = 0; f <= 5; ++f) {
    for (const bool tie_heavy : {false, true}) {
      SCOPED_TRACE(testing::Message() << "f " << f << " tie_heavy " << tie_heavy);
      CheckPathsAgree({.n = 1003,
                       .f = f,
                       .min_degree = 2 * f + 2,
                       .max_degree = 2 * f + 2,
                       .tie_heavy = tie_heavy,
                       .seed = 10u + f},
                      0.99);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(KernelPathsTest, MixedDegreesAndMaliciousAgents) {
  for (int f = 1; f <= 5; ++f) {
    for (const bool tie_heavy : {false, true}) {
      SCOPED_TRACE(testing::Message() << "f " << f << " tie_heavy " << tie_heavy);
      CheckPathsAgree({.n = 517,
                       .f = f,
                       .min_degree = f,
                       .max_degree = 24,
                       .tie_heavy = tie_heavy,
                       .malicious = f,
                       .seed = 20u + f},
                      0.1);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(KernelPathsTest, AsynchronousWithDelays) {
  for (int f = 0; f <= 5; ++f) {
    for (const bool tie_heavy : {false, true}) {
      SCOPED_TRACE(testing::Message() << "f " << f << " tie_heavy " << tie_heavy);
      CheckPathsAgree({.n = 1003,
                       .f = f,
                       .min_degree = 2 * f + 4,
                       .max_degree = 2 * f + 4,
                       .asynchronous = true,
                       .tie_heavy = tie_heavy,
                       .malicious = f / 2,
                       .seed = 30u + f},
                      0.95);
      if (HasFatalFailure()) return;
      CheckPathsAgree({.n = 517,
                       .f = f,
                       .min_degree = f,
                       .max_degree = 24,
                       .asynchronous = true,
                       .tie_heavy = tie_heavy,
                       .malicious = f,
                       .seed = 40u + f},
                      0.1);
      if (HasFatalFailure()) return;
    }
  }
}

// The degree weight policy (1/(1 + d_i)), the conventional algorithm (no
// trim), and trims beyond the threshold kernel's limit (f = 9: selection).
TEST(KernelPathsTest, WeightPoliciesConventionalAndLargeTrims) {
  CheckPathsAgree({.n = 1003,
                   .f = 3,
                   .min_degree = 10,
                   .max_degree = 10,
                   .weights = WeightPolicy::kDegree,
                   .seed = 50},
                  0.99);
  if (HasFatalFailure()) return;
  CheckPathsAgree({.n = 1003,
                   .f = 2,
                   .min_degree = 10,
                   .max_degree = 10,
                   .algorithm = Algorithm::kConventional,
                   .seed = 51},
                  0.99);
  if (HasFatalFailure()) return;
  for (const bool tie_heavy : {false, true}) {
    CheckPathsAgree(
        {.n = 1003, .f = 9, .min_degree = 20, .max_degree = 20, .tie_heavy = tie_heavy, .seed = 52},
        0.99);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace dpmsr
