// Which steps and agents a trajectory output holds (`dpmsr simulate
// --every N --agents LIST`): the steps k = 0, N, 2N, ... and always the
// last step K, and a set of agents written in ascending order.
#ifndef DPMSR_TRAJECTORY_SELECTION_H_
#define DPMSR_TRAJECTORY_SELECTION_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dpmsr {

struct TrajectorySelection {
  // The run covers k = 0..steps (steps >= 0); every >= 1.
  int64_t steps = 0;
  int64_t every = 1;
  // 0-based agent indices, ascending and distinct.
  std::vector<int> agents;

  // Whether step k (0 <= k <= steps) is written.
  bool Writes(int64_t k) const { return k % every == 0 || k == steps; }
  // The number of written steps: floor(steps / every) + 1, and one more
  // (the last step) when every does not divide steps.
  int64_t NumWrittenSteps() const { return steps / every + 1 + (steps % every != 0 ? 1 : 0); }
  // The written steps, ascending.
  std::vector<int64_t> WrittenSteps() const;
};

// The agents 0..num_agents-1.
std::vector<int> AllAgents(int num_agents);

// Reads a list of 1-based agent numbers: comma-separated items, each a
// number A or a range A-B (A <= B, both included), in any order; returns
// the 0-based indices, ascending. Throws InputError(option, ...) naming the
// offending item when an item is empty or not a number or range, names an
// agent outside 1..num_agents, is an empty range (B < A), or repeats an
// agent already listed.
std::vector<int> ParseAgentList(std::string_view list, int num_agents, const std::string& option);

}  // namespace dpmsr

#endif  // DPMSR_TRAJECTORY_SELECTION_H_
