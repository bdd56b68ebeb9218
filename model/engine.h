// The contract of an engine of DP-MSR: what the exact engine
// (reference/exact_engine.h), the fast double engine
// (optimized/fast_engine.h) and the naive double engine
// (optimized/naive_engine.h) share, so that analyses and tests can be
// written once over all three. Each engine static_asserts it next to its
// class.
//
// An engine E runs one scripted scenario step by step. E::Number is the
// number type of its values (Rational for the exact engine, double for the
// others). It provides
//   E(Scenario)              validates the scenario (throws InputError) and
//                            sets the state at k = 0;
//   scenario(), k()          the scenario as run and the current time;
//   Step()                   advances from k to k + 1;
//   position(i), velocity(i) x_i[k] = x-hat_i[k] + delta_i and v_i[k];
//   position_hat(i, time)    x-hat_i[time], at least for time in
//                            [k - tau, k] and time >= -tau (times before 0
//                            come from z[0]); the double engines also keep
//                            time k - tau - 1;
//   updated_last_step(i)     whether agent i sampled and trimmed at k - 1;
//   ignored(i)               the neighbours agent i ignored in step 2 at its
//                            last update, ascending;
//   missed(i)                the number of values it missed then (omissive
//                            faults, Section "Further Results");
//   used(i)                  the neighbour positions it used in the last
//                            step (from k - 1 to k): a range of samples,
//                            ascending by neighbour, each with `neighbour`
//                            (j), `time` (t, the position x-hat_j[t]) and
//                            `weight` (a_ij, an E::Number); empty for
//                            malicious agents and before the first step.
// The words are the paper's: a normal agent ignores neighbours in step 2 of
// DP-MSR and uses the others in the update.
#ifndef DPMSR_MODEL_ENGINE_H_
#define DPMSR_MODEL_ENGINE_H_

#include <concepts>
#include <cstdint>
#include <ranges>
#include <type_traits>
#include <utility>
#include <vector>

#include "model/scenario.h"

namespace dpmsr {

// A sample of used(): its neighbour, time and weight.
template <typename S, typename Number>
concept UsedSampleOf = requires(const S& sample) {
  { sample.neighbour } -> std::convertible_to<int>;
  { sample.time } -> std::convertible_to<int64_t>;
  { sample.weight } -> std::convertible_to<Number>;
};

// E's number type.
template <typename E>
using EngineNumber = typename E::Number;

// The element type of E's used().
template <typename E>
using UsedSampleType =
    std::ranges::range_value_t<std::remove_cvref_t<decltype(std::declval<const E&>().used(0))>>;

// used() reports samples of E's number type.
template <typename E>
concept ReportsUsedSamples = UsedSampleOf<UsedSampleType<E>, EngineNumber<E>>;

// The engine contract of the file comment.
template <typename E>
concept DpMsrEngine = std::constructible_from<E, Scenario> &&
    requires(E& engine, const E& observed, int i, int64_t time) {
  typename E::Number;
  { observed.scenario() } -> std::same_as<const Scenario&>;
  { observed.k() } -> std::same_as<int64_t>;
  engine.Step();
  { observed.position(i) } -> std::same_as<typename E::Number>;
  { observed.velocity(i) } -> std::same_as<typename E::Number>;
  { observed.position_hat(i, time) } -> std::same_as<typename E::Number>;
  { observed.updated_last_step(i) } -> std::same_as<bool>;
  { observed.ignored(i) } -> std::same_as<const std::vector<int>&>;
  { observed.missed(i) } -> std::same_as<int>;
  { observed.used(i) } -> std::ranges::random_access_range;
} && ReportsUsedSamples<E>;

}  // namespace dpmsr

#endif  // DPMSR_MODEL_ENGINE_H_
