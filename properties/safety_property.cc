// The safety half of Theorems `NecSufSynch` and `Theorem: DelaySuf`: with at
// most f malicious agents (f-total) and condition eqn:alpha_T, every normal
// agent stays in S (synchronous DP-MSR) or S_tau (asynchronous DP-MSR with
// delays) at every step, whatever the graph. The proofs of safety use no
// robustness, so the property is checked on arbitrary random graphs with
// malicious agents that jump far outside the normal range.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "properties/generators.h"
#include "reference/exact_engine.h"
#include "reference/safety_interval.h"

namespace dpmsr {
namespace {

void CheckSafety(Scenario s, const Interval& safe, const char* property) {
  s.algorithm = Algorithm::kDpMsr;
  ExactEngine e(s);
  while (e.k() < s.steps) {
    e.Step();
    for (int i = 0; i < s.num_agents(); ++i) {
      if (s.IsMalicious(i)) continue;
      const bool inside = safe.Contains(e.position_hat(i, e.k()));
      if (!inside) {
        RC_LOG() << "agent " << i + 1 << " at k = " << e.k() << " is at "
                 << FormatSignificant(e.position_hat(i, e.k()), 8) << ", outside ["
                 << FormatSignificant(safe.lo, 8) << ", " << FormatSignificant(safe.hi, 8) << "]\n";
      }
      DPMSR_RC_ASSERT_SCENARIO(inside, s, property);
    }
  }
}

RC_GTEST_PROP(Safety, SynchronousDpMsrStaysInS, ()) {
  const Scenario s = *genScenario({});
  CheckSafety(s, SafetyInterval(s), "safety-sync");
}

RC_GTEST_PROP(Safety, AsynchronousDpMsrStaysInSTau, ()) {
  ScenarioShape shape;
  shape.asynchronous = true;
  shape.time_varying = true;
  const Scenario s = *genScenario(shape);
  CheckSafety(s, DelaySafetyInterval(s), "safety-async");
}

}  // namespace
}  // namespace dpmsr
