#include "trajectory/selection.h"

#include <algorithm>
#include <charconv>
#include <numeric>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {

std::vector<int64_t> TrajectorySelection::WrittenSteps() const {
  std::vector<int64_t> written;
  written.reserve(NumWrittenSteps());
  for (int64_t k = 0; k <= steps; k += every) written.push_back(k);
  if (steps % every != 0) written.push_back(steps);
  return written;
}

std::vector<int> AllAgents(int num_agents) {
  std::vector<int> agents(num_agents);
  std::iota(agents.begin(), agents.end(), 0);
  return agents;
}

namespace {

// Reads the agent number `text` of `item`; throws unless it is a decimal
// number in 1..num_agents.
int ReadAgent(std::string_view text, std::string_view item, int num_agents,
              const std::string& option) {
  const bool digits_only = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  if (!digits_only) {
    throw InputError(option, fmt::format("\"{}\" is not an agent number or a range A-B", item));
  }
  // All digits: from_chars fails only by overflow, which is outside the
  // range too.
  int64_t agent = 0;
  const std::from_chars_result read =
      std::from_chars(text.data(), text.data() + text.size(), agent);
  if (read.ec != std::errc() || agent < 1 || agent > num_agents) {
    throw InputError(option,
                     fmt::format("agent {} (in \"{}\") is outside 1..{}", text, item, num_agents));
  }
  return static_cast<int>(agent);
}

}  // namespace

std::vector<int> ParseAgentList(std::string_view list, int num_agents, const std::string& option) {
  std::vector<int> agents;
  std::vector<bool> listed(num_agents, false);
  size_t position = 1;
  for (size_t begin = 0;; ++position) {
    const size_t comma = std::min(list.find(',', begin), list.size());
    const std::string_view item = list.substr(begin, comma - begin);
    if (item.empty()) {
      throw InputError(option, fmt::format("item {} of \"{}\" is empty", position, list));
    }
    // A '-' after the first character separates a range; a leading '-' is
    // a negative number, refused by ReadAgent.
    const size_t dash = item.find('-', 1);
    const int first = ReadAgent(item.substr(0, dash), item, num_agents, option);
    const int last = dash == std::string_view::npos
                         ? first
                         : ReadAgent(item.substr(dash + 1), item, num_agents, option);
    if (last < first) {
      throw InputError(option,
                       fmt::format("\"{}\" is an empty range ({} > {})", item, first, last));
    }
    for (int a = first; a <= last; ++a) {
      if (listed[a - 1]) {
        throw InputError(option,
                         fmt::format("agent {} is listed twice (again in \"{}\")", a, item));
      }
      listed[a - 1] = true;
      agents.push_back(a - 1);
    }
    if (comma == list.size()) break;
    begin = comma + 1;
  }
  std::sort(agents.begin(), agents.end());
  return agents;
}

}  // namespace dpmsr
