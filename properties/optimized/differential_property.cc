// Differential properties of the fast engine against the exact engine: on
// seeded random scenarios whose inputs both
// arithmetics represent exactly (dyadic values and gains, from
// properties/generators.h), every trimming decision agrees at every step
// and every position and velocity agrees within the forward error bound of
// optimized/forward_error.h; a decision may differ only at a near tie
// (crosscheck/differential.h), which ends that scenario's comparison and is
// counted. The counts are printed by the last test of this file.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "crosscheck/differential.h"
#include "properties/generators.h"

namespace dpmsr {
namespace {

struct Tally {
  int scenarios = 0;
  int near_ties = 0;
  int64_t steps = 0;
  double max_error = 0, max_bound = 0;
  std::string first_near_tie;
};
Tally& TallyFor(const char* name) {
  static std::map<std::string, Tally> tallies;
  return tallies[name];
}
const char* const kNames[] = {"synchronous", "asynchronous", "tie-heavy"};

// rc::gen::inRange scales with RapidCheck's size, which starts at 0, so the
// generator's early scenarios are tiny; these properties draw every scenario
// at full size (n, steps, delays, densities over their whole ranges).
rc::Gen<Scenario> FullSize(const ScenarioShape& shape) {
  return rc::gen::resize(100, genScenario(shape));
}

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

TEST(FastEngineDifferential, ReportNearTies) {
  for (const char* name : kNames) {
    const Tally& t = TallyFor(name);
    std::cout << std::scientific << std::setprecision(3) << name << ": " << t.scenarios
              << " scenarios, " << t.steps << " steps compared, " << t.near_ties
              << " ended at a near tie; max |x-hat error| " << t.max_error << ", max final bound "
              << t.max_bound << "\n";
    if (t.near_ties > 0) std::cout << "  first near tie: " << t.first_near_tie << "\n";
  }
}

}  // namespace
}  // namespace dpmsr
