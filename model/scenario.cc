#include "model/scenario.h"

#include <algorithm>

namespace dpmsr {

bool UpdateSchedule::IsUpdateTime(int64_t k) const {
  if (k == 0 && at_zero) return true;
  switch (kind) {
    case Kind::kEveryStep:
      return true;
    case Kind::kPeriodic:
      return k >= offset && (k - offset) % period == 0;
    case Kind::kTimes:
      return std::binary_search(times.begin(), times.end(), k);
  }
  return true;
}

bool MaliciousAgent::OmitsAt(int64_t k) const {
  return std::binary_search(omit_times.begin(), omit_times.end(), k);
}

int Scenario::MaliciousIndex(int agent) const {
  // `malicious` is ascending by agent (its contract), so a binary search:
  // this is asked per agent and per neighbour in the engines' step loops.
  auto it = std::lower_bound(malicious.begin(), malicious.end(), agent,
                             [](const MaliciousAgent& m, int a) { return m.agent < a; });
  return it != malicious.end() && it->agent == agent ? static_cast<int>(it - malicious.begin())
                                                     : -1;
}

bool Scenario::IsAsynchronous() const {
  for (int i = 0; i < num_agents(); ++i) {
    if (!IsMalicious(i) && updates[i].kind != UpdateSchedule::Kind::kEveryStep) return true;
  }
  for (const EdgeDelay& d : delays) {
    for (int64_t value : d.delays) {
      if (value != 0) return true;
    }
  }
  return false;
}

bool Scenario::IsScripted() const {
  return std::all_of(malicious.begin(), malicious.end(),
                     [](const MaliciousAgent& m) { return m.IsScripted(); });
}

const Digraph& GraphAt(const Scenario& scenario, int64_t k) {
  if (scenario.edge_sets.empty()) return scenario.graph;
  const int64_t t = scenario.edge_set_period > 0 ? k % scenario.edge_set_period : k;
  auto it = std::upper_bound(scenario.edge_sets.begin(), scenario.edge_sets.end(), t,
                             [](int64_t time, const EdgeSetPiece& p) { return time < p.from; });
  return std::prev(it)->graph;
}

}  // namespace dpmsr
