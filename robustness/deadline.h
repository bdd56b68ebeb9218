// When a search for admissible pairs stops before it has considered every
// pair: at a time point (none: no limit) and, when at_signal is set, once a
// SIGINT or SIGTERM has been received (model/interrupt.h InterruptSignal()),
// as if the time had passed. Either way the search says it is incomplete,
// never guessing, and what it proved so far stands.
#ifndef DPMSR_ROBUSTNESS_DEADLINE_H_
#define DPMSR_ROBUSTNESS_DEADLINE_H_

#include <chrono>
#include <optional>

#include "model/interrupt.h"

namespace dpmsr {

struct Deadline {
  using Clock = std::chrono::steady_clock;

  Deadline() = default;
  // Implicit, so that a time point, an optional one or std::nullopt is a
  // deadline.
  Deadline(std::optional<Clock::time_point> time,  // NOLINT(google-explicit-constructor)
           bool at_signal = false)
      : time(time), at_signal(at_signal) {}
  Deadline(Clock::time_point time) : time(time) {}  // NOLINT(google-explicit-constructor)
  Deadline(std::nullopt_t) {}                       // NOLINT(google-explicit-constructor)

  std::optional<Clock::time_point> time;
  bool at_signal = false;
};

// Whether the deadline has passed: its time has come, or a signal was
// received and the deadline stops at signals.
inline bool Passed(const Deadline& d) {
  return (d.at_signal && InterruptSignal() != 0) || (d.time && Deadline::Clock::now() >= *d.time);
}

}  // namespace dpmsr

#endif  // DPMSR_ROBUSTNESS_DEADLINE_H_
