#include "model/resource_limits.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

constexpr int64_t kInt64Max = std::numeric_limits<int64_t>::max();

struct EngineCosts {
  int64_t per_edge;
  int64_t per_agent;
  int64_t per_history_entry;
  int64_t extra_rows;  // history rows beyond tau
};

// Measured (peak resident set, one step on k-in graphs of 20000 agents with
// k = 25 and 50): the fast engine 20 bytes per edge and about 500 per agent,
// the exact engine 555 per edge (held samples with their rational weights)
// and 1200 per agent. A history entry is a double, or a GMP integer with its
// limbs.
constexpr EngineCosts kExactCosts{600, 1200, 48, 1};
constexpr EngineCosts kFastCosts{24, 500, 8, 2};

// a * b + c for non-negative operands, saturating at INT64_MAX.
int64_t MulAdd(int64_t a, int64_t b, int64_t c) {
  if (a != 0 && b > kInt64Max / a) return kInt64Max;
  const int64_t product = a * b;
  return product > kInt64Max - c ? kInt64Max : product + c;
}

}  // namespace

int64_t EstimatedRunBytes(int64_t agents, int64_t edges, int64_t tau, EngineKind engine) {
  const EngineCosts& c = engine == EngineKind::kExact ? kExactCosts : kFastCosts;
  const int64_t rows = std::max<int64_t>(tau, 0) > kInt64Max - c.extra_rows
                           ? kInt64Max
                           : std::max<int64_t>(tau, 0) + c.extra_rows;
  const int64_t history = MulAdd(MulAdd(rows, agents, 0), c.per_history_entry, 0);
  const int64_t state = MulAdd(agents, c.per_agent, history);
  return MulAdd(edges, c.per_edge, state);
}

int64_t MemoryLimitBytes() {
  int64_t limit = kInt64Max;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page_size > 0) limit = MulAdd(pages, page_size, 0);
  rlimit address_space{};
  if (getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY &&
      address_space.rlim_cur < static_cast<rlim_t>(limit)) {
    limit = static_cast<int64_t>(address_space.rlim_cur);
  }
  return limit;
}

void RequireMemory(const std::string& field, const std::string& what, int64_t bytes) {
  const int64_t limit = MemoryLimitBytes();
  if (bytes <= limit) return;
  throw InputError(
      field, fmt::format("{} need about {:.3g} GB, more than the {:.3g} GB this process may "
                         "use (physical memory, ulimit -v)",
                         what, static_cast<double>(bytes) / 1e9, static_cast<double>(limit) / 1e9));
}

}  // namespace dpmsr
