// Update decisions and delays chosen by the adversary: the option
// "timing": "adversarial" of the worst-case search (adversaries/worst_case.h).
// The malicious agents of Section `Subsec: AsynchFormulation` know every
// update time and delay; in the worst case they pick them, within the model:
// delays in [0, tau] (`eqn:delay_tau`), holds only while the effective delay
// stays within tau, every normal agent updating at k = 0. The choice is
// among a finite set of rules, each giving one StepTiming from the exact
// state:
//   fresh  every normal agent updates, every delay 0 (the synchronous step);
//   hold   every normal agent that may hold keeps its samples and weights,
//          the others update fresh;
//   high   every normal agent updates and samples each neighbour at the
//          delay in [0, tau] that shows its highest position (ties: the
//          smallest delay);
//   low    the same with the lowest position;
//   split  agents above the lower median of the normal positions sample
//          high, the others low: each group sees the world as far from the
//          other as the delays allow (the mechanism of Proposition
//          `Prop: Asynch2frobust`).
//
// Needs to know: the positions of the last tau + 1 times and each normal
// agent's oldest held sample.
#ifndef DPMSR_ADVERSARIES_TIMING_H_
#define DPMSR_ADVERSARIES_TIMING_H_

#include <string>

#include "reference/exact_engine.h"

namespace dpmsr {

enum class TimingRule { kFresh, kHold, kHigh, kLow, kSplit };
inline constexpr TimingRule kTimingRules[] = {
    TimingRule::kFresh, TimingRule::kHold, TimingRule::kHigh, TimingRule::kLow, TimingRule::kSplit};

// "fresh", "hold", "high", "low", "split".
std::string TimingRuleName(TimingRule rule);

// The timing of the coming step k -> k+1 under `rule`; always accepted by
// engine.Step(next, timing).
StepTiming MakeTiming(const ExactEngine& engine, TimingRule rule);

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_TIMING_H_
