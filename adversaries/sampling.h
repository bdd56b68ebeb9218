// What an omniscient adversary knows about the trimming of its value: when
// the normal agents will sample x-hat_m[k+1], what else they will have
// received then, and which values of x-hat_m[k+1] survive step 2 of DP-MSR
// (reference/trimming.h) at each such sampling.
//
// Written once for both arithmetics: on the exact engine (Rational, the
// definition) and on the naive double engine (optimized/naive_engine.h),
// from which a certified run's adaptive adversaries choose
// (verification/certified.h). The same code, so the double form computes
// what the exact one does, with each operation rounded.
#ifndef DPMSR_ADVERSARIES_SAMPLING_H_
#define DPMSR_ADVERSARIES_SAMPLING_H_

#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

#include "model/engine.h"
#include "model/rational.h"
#include "optimized/naive_engine.h"
#include "reference/exact_engine.h"

namespace dpmsr {

// Normal agent `target` samples x-hat_m[k+1] at its update time `time`
// (time - tau_mi[time] = k + 1). `own` is x-hat_target[time]; `others` the
// values x-hat_j[time - tau_ji[time]] of the normal neighbours it received
// then (ascending agent order), `colluders` the other malicious neighbours
// it received, `trim` the number it trims on each side (f - m_i under
// omissive faults). The colluders' values are not predicted: the kept range
// below assumes they stand with m at the same value, which is how malicious
// agents of one strategy, computing the same range, stay inside the trim
// together.
// `value` as a Number: itself (Rational) or rounded to the nearest double.
template <typename Number>
Number NumberOf(const Rational& value) {
  if constexpr (std::is_same_v<Number, double>) {
    return ToDouble(value);
  } else {
    return value;
  }
}

template <typename Number>
struct SampleEventOf {
  int target = 0;
  int64_t time = 0;
  Number own{};
  std::vector<int> other_agents;
  std::vector<Number> others;
  std::vector<int> colluders;
  int trim = 0;
};
using SampleEvent = SampleEventOf<Rational>;

// For each malicious index m (into engine.scenario().malicious), the events
// at which normal agents sample x-hat_m[k+1], at update times k+1 ..
// k+1+tau, in time order. Exact for the samplings at time k+1 (the normal
// positions at k+1 do not depend on x_m[k+1]); later samplings are
// predicted with every malicious agent held at x_m[k], which is what the
// adversary commits to only for this step (it re-plans at the next one).
// Defined for ExactEngine and NaiveEngine.
template <typename Engine>
std::vector<std::vector<SampleEventOf<EngineNumber<Engine>>>> PredictSamples(const Engine& engine);

// Whether agent `m` (the malicious agent's number, which orders ties) at
// x-hat value `value`, with the colluders at the same value, survives the
// trimming of `event`, and so do all the colluders (so that agents of one
// strategy agree on what is kept). Defined for Rational and double.
template <typename Number>
bool Kept(const SampleEventOf<Number>& event, int m, const Number& value);

// The largest (side = +1) or smallest (side = -1) x-hat value of agent m
// that `event` keeps. The kept range is an interval whose ends are among the
// breakpoints (the other values and the own one) and are open or closed by
// the tie order: a breakpoint is taken when the tie order keeps it, else the
// point 1/1024 of the gap inside it (an omniscient adversary can come as
// close as it likes; this fixes how close). Beyond all breakpoints (only
// kept when nothing is trimmed) the value is one span (at least 1) outside.
// Empty when no value is kept. Defined for Rational and double.
template <typename Number>
std::optional<Number> KeptEnd(const SampleEventOf<Number>& event, int m, int side);

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_SAMPLING_H_
