// The matrix forms of Lemmas `lemmapositionupdates` and `Lemma:
// DelayFinalEqu` reproduce the direct step exactly, and their matrices are
// nonnegative with unit row sums in the normal agents' rows, on seeded
// random scenarios (synchronous, and asynchronous with random schedules,
// delays, omissions and time-varying graphs). The seed is printed by
// RapidCheck; replay with RC_PARAMS="seed=...".
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "model/scenario_json.h"
#include "model/validation.h"
#include "properties/generators.h"
#include "reference/exact_engine.h"
#include "reference/matrix_forms.h"

namespace dpmsr {
namespace {

void CheckMatrixForms(const Scenario& s, const char* property) {
  ExactEngine engine(s);
  MatrixFormVerifier verifier(s);
  verifier.Observe(engine);
  while (engine.k() < s.steps) {
    engine.Step();
    verifier.Observe(engine);
  }
  RC_TAG(verifier.printed_lambda2_mismatches() > 0 ? "printed Lambda_2k differs"
                                                   : "printed Lambda_2k agrees");
  RC_TAG(verifier.negative_malicious_rows() > 0 ? "negative malicious rows"
                                                : "no negative malicious rows");
  if (!verifier.failures().empty()) RC_LOG() << verifier.failures().front() << "\n";
  DPMSR_RC_ASSERT_SCENARIO(verifier.failures().empty(), s, property);
  RC_ASSERT(verifier.steps_checked() == s.steps);
}

RC_GTEST_PROP(MatrixForms, SynchronousStepsMatchLemmas, ()) {
  const Scenario s = *genScenario({});
  CheckMatrixForms(s, "matrix-forms-sync");
  MatrixFormVerifier probe(s);
  RC_ASSERT(probe.paper_order().size() == static_cast<size_t>(s.num_agents()));
}

RC_GTEST_PROP(MatrixForms, AsynchronousStepsMatchLemmas, ()) {
  ScenarioShape shape;
  shape.asynchronous = true;
  shape.time_varying = true;
  shape.max_agents = 6;
  CheckMatrixForms(*genScenario(shape), "matrix-forms-async");
}

// Every generated scenario is valid and survives the JSON round trip, so a
// printed counterexample is a file the CLI reruns as it was.
RC_GTEST_PROP(Generators, ScenariosAreValidAndRoundTrip, ()) {
  ScenarioShape shape;
  shape.asynchronous = *rc::gen::arbitrary<bool>();
  shape.time_varying = *rc::gen::arbitrary<bool>();
  const Scenario s = *genScenario(shape);
  Validate(s);
  RC_ASSERT(ToJson(ParseScenario(ToJson(s), "round trip")) == ToJson(s));
}

}  // namespace
}  // namespace dpmsr
