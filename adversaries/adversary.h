// The interface of an omniscient adversary (Definition `normal node`: the
// malicious agents move arbitrarily and know everything: the graph, every
// state, every update time and delay). Before each step k -> k+1 an
// adversary reads the exact engine and chooses x_m[k+1] for the malicious
// agents it moves; the engine derives their inputs u exactly.
#ifndef DPMSR_ADVERSARIES_ADVERSARY_H_
#define DPMSR_ADVERSARIES_ADVERSARY_H_

#include <vector>

#include "model/rational.h"
#include "optimized/naive_engine.h"
#include "reference/exact_engine.h"

namespace dpmsr {

class Adversary {
 public:
  virtual ~Adversary() = default;
  // Sets next[m] = x_m[k+1] (physical) for each index m into
  // engine.scenario().malicious that this adversary moves. On entry, next
  // holds every agent's current position x_m[k] except those already chosen
  // by adversaries called before this one (AttackRun calls the colluding
  // worst-case search last, so it sees the others' choices).
  virtual void Choose(const ExactEngine& engine, std::vector<Rational>& next) = 0;
  // The same choice read from a double engine's state (the naive engine,
  // optimized/naive_engine.h, one code for both arithmetics: the adaptive
  // adversaries' kept ranges and look-ahead), for a certified run
  // (verification/certified.h) that freezes the moves into exact values.
  // `next` as for Choose, in doubles. Returns false, leaving `next`
  // unchanged, for an adversary whose moves do not depend on the state
  // (the oblivious ones, adversaries/scripted.h): their exact moves are
  // taken from Choose.
  virtual bool ChooseInDoubles(const NaiveEngine& /*engine*/, std::vector<double>& /*next*/) {
    return false;
  }
  // The update decisions and delays this adversary chose with its last
  // Choose for the coming step, or nullptr when it leaves them to the
  // scenario. At most one adversary of a run chooses them (the colluding
  // worst-case search).
  virtual const StepTiming* timing() const { return nullptr; }
};

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_ADVERSARY_H_
