// RapidCheck generators for the domain types: named genX() factories and an
// Arbitrary<Scenario>, plus showValue so that a counterexample prints as a
// scenario file the CLI can rerun.
//
// Every number generated is an integer times 2^-m (dyadic), so the exact
// and the double engine start from identical states. Tie-heavy values
// (equal positions, exact zeros) are deliberately frequent.
#ifndef DPMSR_PROPERTIES_GENERATORS_H_
#define DPMSR_PROPERTIES_GENERATORS_H_

#include <ostream>
#include <string>

#include <rapidcheck.h>

#include "model/digraph.h"
#include "model/rational.h"
#include "model/scenario.h"

namespace dpmsr {

struct ScenarioShape {
  int min_agents = 2;
  int max_agents = 8;
  int max_steps = 20;
  bool asynchronous = false;  // schedules, delays, history, omissions
  bool time_varying = false;  // edge_sets
  int max_f = 2;
  int max_delay = 3;
  // > 0: the graph is genGroupedDigraph(n, group_lanes) instead of
  // genDigraph(n), so that aligned runs of group_lanes agents share an
  // in-degree (the fast engine's vector path takes such groups).
  int group_lanes = 0;
};

// n/4^m style dyadic values in [-range, range] with step 2^-bits; one time
// in three drawn from {-1, 0, 1} so that ties and zeros are common.
rc::Gen<Rational> genDyadic(int range, int bits);

// A digraph on n agents, density drawn from {0.3, 0.6, 1}.
rc::Gen<Digraph> genDigraph(int n);

// A digraph on n agents whose agents, in aligned runs of `lanes`
// (0..lanes-1, lanes..2 lanes-1, ...), share an in-degree drawn from
// [0, n - 1] (uniform, or near n / 2 or n - 1 half of the time, so that
// large trims find enough values), with distinct random in-neighbours; one
// run in four mixes degrees instead.
rc::Gen<Digraph> genGroupedDigraph(int n, int lanes);

// A valid scenario (Validate passes) of the given shape: T and alpha from a
// table of dyadic pairs satisfying eqn:alpha_T, f-total with at most f
// malicious agents (the theorems' setting), all three weight policies, both
// algorithms (DP-MSR four times in five).
rc::Gen<Scenario> genScenario(const ScenarioShape& shape);

// Prints the scenario as JSON (the scenario format): a counterexample is a
// file `dpmsr simulate` can rerun.
void showValue(const Scenario& scenario, std::ostream& os);

// Writes the scenario to counterexample-<property>.json in the working
// directory and says so on stderr. Called on every failing attempt, so after
// shrinking the file holds the smallest counterexample.
void SaveCounterexample(const Scenario& scenario, const std::string& property);

}  // namespace dpmsr

namespace rc {
template <>
struct Arbitrary<dpmsr::Scenario> {
  static Gen<dpmsr::Scenario> arbitrary() { return dpmsr::genScenario({}); }
};
}  // namespace rc

// RC_ASSERT that also saves the scenario as a rerunnable file on failure.
#define DPMSR_RC_ASSERT_SCENARIO(condition, scenario, property)        \
  do {                                                                 \
    if (!(condition)) ::dpmsr::SaveCounterexample(scenario, property); \
    RC_ASSERT(condition);                                              \
  } while (false)

#endif  // DPMSR_PROPERTIES_GENERATORS_H_
