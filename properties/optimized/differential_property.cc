// Differential properties of the fast engine against the exact engine: on
// seeded random scenarios whose inputs both
// arithmetics represent exactly (dyadic values and gains, from
// properties/generators.h), every trimming decision agrees at every step
// and every position and velocity agrees within the forward error bound of
// optimized/forward_error.h; a decision may differ only at a near tie
// (crosscheck/differential.h), which ends that scenario's comparison and is
// counted. The counts are printed by the last test of this file.
//
// The differential check runs the engine on its default kernel path; every
// other path (optimized/kernel_path.h: scalar and each Highway target) must
// give that engine's trajectory bit for bit (positions, velocities, update
// flags, trimming decisions at every step), so each path agrees with the
// exact engine as the default one does. Every property checks it; in the
// asynchronous one, omissions, G0[k] and explicit weights keep most
// scenarios on the scalar path (the large-trims property is asynchronous
// half of the time, on the vector path). The large-trims property draws
// graphs whose agents share in-degrees in aligned groups of 8 (a vector
// group on every target: 8, 4 or 2 lanes) with f up to 5, so that the
// vector path and every trim of the threshold kernel are reached.
#include <algorithm>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "crosscheck/differential.h"
#include "optimized/fast_engine.h"
#include "optimized/kernel_path.h"
#include "properties/generators.h"

namespace dpmsr {
namespace {

struct Tally {
  int scenarios = 0;
  int near_ties = 0;
  int64_t steps = 0;
  double max_error = 0, max_bound = 0;
  int64_t vector_agent_steps = 0;  // in vector groups, summed over the paths
  std::string first_near_tie;
};
Tally& TallyFor(const char* name) {
  static std::map<std::string, Tally> tallies;
  return tallies[name];
}
const char* const kNames[] = {"synchronous", "asynchronous", "tie-heavy", "large-trims"};

// rc::gen::inRange scales with RapidCheck's size, which starts at 0, so the
// generator's early scenarios are tiny; these properties draw every scenario
// at full size (n, steps, delays, densities over their whole ranges).
rc::Gen<Scenario> FullSize(const ScenarioShape& shape) {
  return rc::gen::resize(100, genScenario(shape));
}

// Whether two doubles are the same bits.
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every kernel path against the default one, step by step, bit for bit.
// Returns how many agent-steps were in vector groups, over all paths.
int64_t CheckEveryPath(const Scenario& s, const std::string& property) {
  const std::vector<KernelPath> paths = AvailableKernelPaths();
  const std::string best_name = BestKernelPath().name;
  std::vector<FastEngine> engines;
  size_t best = 0;
  int64_t vector_agent_steps = 0;
  for (const KernelPath& path : paths) {
    if (path.name == best_name) best = engines.size();
    engines.emplace_back(s, path);
    vector_agent_steps += engines.back().vector_agents() * s.steps;
  }
  for (int64_t k = 0; k < s.steps; ++k) {
    for (FastEngine& e : engines) e.Step();
    const FastEngine& b = engines[best];
    for (size_t p = 0; p < engines.size(); ++p) {
      const FastEngine& e = engines[p];
      for (int i = 0; i < s.num_agents() && p != best; ++i) {
        const bool same = SameBits(e.position_hat(i, k + 1), b.position_hat(i, k + 1)) &&
                          SameBits(e.velocity(i), b.velocity(i)) &&
                          e.updated_last_step(i) == b.updated_last_step(i) &&
                          e.missed(i) == b.missed(i) && e.ignored(i) == b.ignored(i);
        if (!same) {
          RC_LOG() << "path " << paths[p].name << " differs from " << best_name << " at agent "
                   << i + 1 << ", k = " << k + 1 << "\n";
        }
        DPMSR_RC_ASSERT_SCENARIO(same, s, property);
      }
    }
  }
  return vector_agent_steps;
}

// The differential check against the exact engine, then CheckEveryPath.
void Check(const Scenario& s, const char* name) {
  const DifferentialResult r = RunDifferential(s);
  RC_CLASSIFY(r.outcome == DifferentialResult::Outcome::kNearTie, "near tie");
  RC_LOG() << r.message << "\n";
  DPMSR_RC_ASSERT_SCENARIO(r.outcome != DifferentialResult::Outcome::kMismatch, s,
                           std::string("fast-engine-") + name);
  DPMSR_RC_ASSERT_SCENARIO(
      r.outcome != DifferentialResult::Outcome::kAgree || r.steps_compared == s.steps, s,
      std::string("fast-engine-") + name);
  Tally& t = TallyFor(name);
  ++t.scenarios;
  if (r.outcome == DifferentialResult::Outcome::kNearTie && t.near_ties++ == 0)
    t.first_near_tie = r.message;
  t.steps += r.steps_compared;
  t.max_error = std::max(t.max_error, r.max_position_error);
  t.max_bound = std::max(t.max_bound, r.final_position_bound);
  t.vector_agent_steps += CheckEveryPath(s, std::string("fast-engine-paths-") + name);
}

RC_GTEST_PROP(FastEngineDifferential, Synchronous, ()) {
  ScenarioShape shape;
  shape.max_steps = 30;
  Check(*FullSize(shape), kNames[0]);
}

RC_GTEST_PROP(FastEngineDifferential, AsynchronousDelaysOmissionsTimeVarying, ()) {
  ScenarioShape shape;
  shape.max_steps = 30;
  shape.asynchronous = true;
  shape.time_varying = true;
  Check(*FullSize(shape), kNames[1]);
}

// Equal positions and exact zeros everywhere: positions from {-1, 0, 1},
// velocities zero, so that at k = 0 most relative values tie or are zero,
// and symmetric agents stay tied for several steps.
RC_GTEST_PROP(FastEngineDifferential, TieHeavy, ()) {
  ScenarioShape shape;
  shape.max_steps = 20;
  shape.asynchronous = *rc::gen::arbitrary<bool>();
  Scenario s = *genScenario(shape);
  for (Rational& x : s.x0) x = *rc::gen::element(-1, 0, 1);
  for (Rational& v : s.v0) v = 0;
  for (Rational& d : s.delta) d = 0;
  for (auto& row : s.history) row = s.x0;
  for (MaliciousAgent& m : s.malicious) {
    for (Rational& p : m.positions) p = *rc::gen::element(-1, 0, 1);
  }
  Check(s, kNames[2]);
}

// f up to 5 and in-degrees up to n - 1 = 15 in groups of equal degree:
// trims 0..5 on every path, vector groups on every target. Few steps: the
// exact engine's numbers grow with every step, and the decisions of the
// first steps already cover every trim.
RC_GTEST_PROP(FastEngineDifferential, LargeTrimsEveryPath, ()) {
  ScenarioShape shape;
  shape.min_agents = 8;
  shape.max_agents = 16;
  shape.max_steps = 5;
  shape.max_f = 5;
  shape.group_lanes = 8;
  shape.asynchronous = *rc::gen::arbitrary<bool>();
  Check(*FullSize(shape), kNames[3]);
}

TEST(FastEngineDifferential, ReportNearTies) {
  for (const char* name : kNames) {
    const Tally& t = TallyFor(name);
    std::cout << std::scientific << std::setprecision(3) << name << ": " << t.scenarios
              << " scenarios, " << t.steps << " steps compared, " << t.near_ties
              << " ended at a near tie; max |x-hat error| " << t.max_error << ", max final bound "
              << t.max_bound << "; " << t.vector_agent_steps << " agent-steps in vector groups\n";
    if (t.near_ties > 0) std::cout << "  first near tie: " << t.first_near_tie << "\n";
  }
  // The large-trims property must have reached the vector paths, if this
  // machine has any.
  const Tally& large = TallyFor(kNames[3]);
  if (large.scenarios > 0 && AvailableKernelPaths().size() > 1) {
    EXPECT_GT(large.vector_agent_steps, 0);
  }
}

}  // namespace
}  // namespace dpmsr
