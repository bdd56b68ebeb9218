// What searches for the same cheapest admissible pair share when they run
// side by side (the portfolio of portfolio.h): a stop flag, raised when
// the answer is known, the cost of the cheapest pair any has found, so each
// prunes with the others' incumbent, and the next anchor pair for branch
// and bound workers that split the anchor pairs between them. Every field
// only ever moves one way (stop false -> true, bound down, next up), so
// relaxed atomics suffice.
#ifndef DPMSR_ROBUSTNESS_SEARCH_CONTROL_H_
#define DPMSR_ROBUSTNESS_SEARCH_CONTROL_H_

#include <atomic>

namespace dpmsr::internal {

struct SearchControl {
  explicit SearchControl(int initial_bound) : bound(initial_bound) {}

  std::atomic<bool> stop{false};
  // Only pairs cheaper than this are still of interest.
  std::atomic<int> bound;
  // Index of the next anchor pair a branch and bound worker takes.
  std::atomic<int> next_anchor_pair{0};

  bool stopped() const { return stop.load(std::memory_order_relaxed); }
  int current_bound() const { return bound.load(std::memory_order_relaxed); }
  // A pair of this cost was found: lower the shared bound to it.
  void Offer(int cost) {
    int b = bound.load(std::memory_order_relaxed);
    while (cost < b && !bound.compare_exchange_weak(b, cost, std::memory_order_relaxed)) {
    }
  }
};

}  // namespace dpmsr::internal

#endif  // DPMSR_ROBUSTNESS_SEARCH_CONTROL_H_
