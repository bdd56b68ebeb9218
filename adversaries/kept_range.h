// The strongest attack that is never removed: the inside-the-trim and the
// two-faced adversaries. Both place x_m[k+1] at the end of the range that
// the targets sampling it will keep (adversaries/sampling.h), toward the side
// each target is pulled to; they differ only in the sides. The two-faced
// one pulls some targets up and others down, which pays when they sample m
// at different times (asynchrony, delays): each then sees its own face of
// the one trajectory, the mechanism of Proposition `Prop: Asynch2frobust`
// and of the asynchronous example of Section `sect: simulations`.
//
// Needs to know: the graph, the update times and delays of the next tau + 1
// steps, every state (to predict what the targets receive).
#ifndef DPMSR_ADVERSARIES_KEPT_RANGE_H_
#define DPMSR_ADVERSARIES_KEPT_RANGE_H_

#include <map>
#include <vector>

#include "adversaries/adversary.h"
#include "model/scenario.h"

namespace dpmsr {

class KeptRangeAdversary : public Adversary {
 public:
  // `sides` maps each target (a normal agent) to +1 (pull up) or -1 (pull
  // down); the adversary moves malicious index `index` of `scenario`.
  KeptRangeAdversary(const Scenario& scenario, int index, std::map<int, int> sides);

  // "inside-trim": every target (default: the normal out-neighbours) on
  // agent.side. "two-faced": up_targets up, down_targets down (default: the
  // normal out-neighbours whose x-hat_i[0] is above the median of the normal
  // agents' x-hat[0] up, the others down).
  static std::map<int, int> InsideTrimSides(const Scenario& scenario, const MaliciousAgent& agent);
  static std::map<int, int> TwoFacedSides(const Scenario& scenario, const MaliciousAgent& agent);

  // Among the kept-range ends of every sampling of x_m[k+1] by a target,
  // takes the value kept by the most targets, and among those the one
  // pulling hardest (largest sum of side * (value - own) over the targets
  // that keep it); ties go to the smaller value. With no target sampling
  // x_m[k+1], holds x_m[k].
  void Choose(const ExactEngine& engine, std::vector<Rational>& next) override;
  // The same rule in doubles (adversaries/sampling.h's double form).
  bool ChooseInDoubles(const NaiveEngine& engine, std::vector<double>& next) override;

 private:
  template <typename Engine>
  void ChooseOn(const Engine& engine, std::vector<EngineNumber<Engine>>& next) const;

  int index_;
  int agent_;
  std::map<int, int> sides_;
};

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_KEPT_RANGE_H_
