// RapidCheck generators for the theorems' properties: graphs whose
// robustness the exact robustness library has decided (robust ones, and
// ones just below the threshold: one edge removed from a robust graph), the
// adversaries of adversaries/ with their parameters, and scenarios that put
// them together. Values are dyadic, as in properties/generators.h.
#ifndef DPMSR_PROPERTIES_ATTACK_GENERATORS_H_
#define DPMSR_PROPERTIES_ATTACK_GENERATORS_H_

#include <ostream>

#include <rapidcheck.h>

#include "model/digraph.h"
#include "model/scenario.h"

namespace dpmsr {

// A digraph on max(2f+2, 2r-1)..max_agents agents that is (r,s)-robust, decided
// exactly: a dense random digraph, kept only when robust (else the draw is
// discarded and retried).
rc::Gen<Digraph> genRobustDigraph(int f, int r, int s, int max_agents);

// A digraph that is not (f+1,f+1)-robust but becomes so when one edge is
// added back: edges removed one by one from a robust dense digraph until
// the property fails. Half the time an arbitrary sparse non-robust digraph
// instead.
rc::Gen<Digraph> genJustBelowDigraph(int f, int max_agents);

// One of the strategies constant, random, inside-trim, two-faced and
// worst-case (horizon 1, a random objective), with its parameters.
rc::Gen<MaliciousAgent> genAdversary();

struct AttackShape {
  int f = 1;
  int max_steps = 30;
  // Staggered periodic updates, tau in 1..3; a worst-case search chooses
  // the update times and delays itself half the time.
  bool asynchronous = false;
  // f-local: as many malicious agents as keep at most f in every normal
  // agent's neighbourhood (often more than f in all); else f-total.
  MaliciousModel model = MaliciousModel::kFTotal;
  bool omissions = false;  // malicious agents omit at random times
  // Jointly robust time-varying edge sets (Corollary `Cor: Time-varying`):
  // the edges split at random into h = 2 or 3 pieces, G0[k] = piece k mod h,
  // tau = h (the corollary's h <= tau), every normal agent updating at
  // every step; the union over any h consecutive steps is the whole graph.
  bool time_varying = false;
};

// A valid scenario on `g`: gains from the dyadic table of
// properties/generators.h, dyadic x0 and v0, f malicious agents (f-total)
// or a maximal random f-local set, all following one generated adversary.
rc::Gen<Scenario> genAttackScenario(const Digraph& g, const AttackShape& shape);

}  // namespace dpmsr

#endif  // DPMSR_PROPERTIES_ATTACK_GENERATORS_H_
