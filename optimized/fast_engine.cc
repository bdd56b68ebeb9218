// The fast engine's construction and what it reports (the class and its
// contract: optimized/fast_engine.h). The constructor validates the
// scenario, converts every input to a finite double (InputError naming the
// first that does not convert) and lays out the state: gains, the ring of
// positions with z[0], the malicious agents' targets, per-edge delays,
// weights and edge sets, the per-thread scratch, and the groups of the
// vector path. The accessors read the state and the per-edge statuses the
// last step recorded. The step itself is in optimized/fast_engine_step.cc.
#include "optimized/fast_engine.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "model/debug_check.h"
#include "model/input_error.h"
#include "model/validation.h"

namespace dpmsr {
namespace {

double Convert(const Rational& value, const std::string& field) {
  const double out = ToDouble(value);
  if (!std::isfinite(out)) {
    throw InputError(field, fmt::format("{} is beyond the range of a double; the fast engine "
                                        "cannot represent it (use --engine exact)",
                                        FormatSignificant(value, 6)));
  }
  return out;
}

// x - delta in double, refused when it overflows.
double Hat(double x, double delta, const std::string& field) {
  const double out = x - delta;
  if (!std::isfinite(out)) {
    throw InputError(field, "position minus delta overflows a double (use --engine exact)");
  }
  return out;
}

}  // namespace

FastEngine::FastEngine(Scenario scenario, KernelPath path)
    : scenario_(std::move(scenario)), path_(std::move(path)), n_(scenario_.num_agents()) {
  Validate(scenario_);
  RequireScripted(scenario_);
  SetGains();
  SetInitialState();
  SetMaliciousAgents();
  omitting_.assign(n_, 0);
  updated_.assign(n_, 0);
  missed_.assign(n_, 0);
  held_sum_.assign(n_, 0.0);
  held_weight_.assign(n_, 0.0);
  // Before the first step nothing was kept or ignored (as in ExactEngine).
  status_.assign(scenario_.graph.num_edges(), kAbsent);
  if (!synchronous_) {
    last_update_.assign(n_, 0);
    next_update_.assign(n_, 0);
    update_period_.assign(n_, 1);
    for (int i = 0; i < n_; ++i) {
      const UpdateSchedule& u = scenario_.updates[i];
      if (u.kind == UpdateSchedule::Kind::kTimes) update_period_[i] = 0;
      if (u.kind == UpdateSchedule::Kind::kPeriodic) {
        update_period_[i] =
            u.period <= std::numeric_limits<int32_t>::max() ? static_cast<int32_t>(u.period) : 0;
        if (!u.at_zero) next_update_[i] = u.offset;
      }
    }
  }
  // Per-edge arrays exist only when the scenario uses them: at a million
  // agents every byte per edge is 10 MB.
  SetEdgeDelays();
  SetEdgeWeightsAndSets();
  AllocateScratch();
  PlanGroups();
}

void FastEngine::SetGains() {
  const Scenario& s = scenario_;
  ring_size_ = s.tau + 2;
  synchronous_ = !s.IsAsynchronous();
  T_ = Convert(s.T, "T");
  alpha_ = Convert(s.alpha, "alpha");
  // T^2/2 and its inverse are rounded once from the exact values.
  half_t2_ = Convert(s.T * s.T / 2, "T");
  inv_half_t2_ = Convert(2 / (s.T * s.T), "T");
}

void FastEngine::SetInitialState() {
  const Scenario& s = scenario_;
  delta_.resize(n_);
  velocity_.resize(n_);
  ring_.assign(static_cast<size_t>(ring_size_) * n_, 0.0);
  for (int j = 0; j < n_; ++j) {
    const std::string agent = std::to_string(j + 1);
    delta_[j] = Convert(s.delta[j], "delta[" + agent + "]");
    velocity_[j] = Convert(s.v0[j], "v0[" + agent + "]");
    ring_[RingIndex(0) * n_ + j] =
        Hat(Convert(s.x0[j], "x0[" + agent + "]"), delta_[j], "x0[" + agent + "]");
    // Without a history z[0] is x0 repeated: the x0 row's value, with no
    // conversion per row.
    const double x_hat0 = ring_[RingIndex(0) * n_ + j];
    for (int64_t l = 1; l <= s.tau; ++l) {
      if (s.history.empty()) {
        ring_[RingIndex(-l) * n_ + j] = x_hat0;
        continue;
      }
      const std::string field = fmt::format("history[{}][{}]", l, agent);
      ring_[RingIndex(-l) * n_ + j] =
          Hat(Convert(s.HistoryPosition(l, j), field), delta_[j], field);
    }
  }
  // The one slot before z[0] is never read (sampling times are >= -tau);
  // it holds x-hat[-tau] so that the ring contains no garbage.
  for (int j = 0; j < n_; ++j)
    ring_[RingIndex(-s.tau - 1) * n_ + j] = ring_[RingIndex(-s.tau) * n_ + j];
}

void FastEngine::SetMaliciousAgents() {
  const Scenario& s = scenario_;
  malicious_index_.assign(n_, -1);
  targets_.resize(s.malicious.size());
  for (size_t m = 0; m < s.malicious.size(); ++m) {
    const MaliciousAgent& a = s.malicious[m];
    malicious_index_[a.agent] = static_cast<int>(m);
    any_omissions_ = any_omissions_ || !a.omit_times.empty();
    for (size_t q = 0; q < a.positions.size(); ++q) {
      const std::string field = fmt::format("malicious[{}].positions[{}]", a.agent + 1, q);
      targets_[m].push_back(Hat(Convert(a.positions[q], field), delta_[a.agent], field));
    }
  }
}

void FastEngine::SetEdgeDelays() {
  const Scenario& s = scenario_;
  const Digraph& g = s.graph;
  // A constant delay below kDelayEscape (the common case) is stored in the
  // per-edge byte itself, so reading it costs no indirection into
  // scenario.delays (two dependent cache misses per delayed edge at a
  // million agents, and a modulo in EdgeDelay::At); a byte rather than an
  // int saves 3 bytes per edge. Other delays escape to delay_escapes_.
  if (!s.delays.empty()) edge_delay_.assign(g.num_edges(), 0);
  for (size_t d = 0; d < s.delays.size(); ++d) {
    const EdgeDelay& delay = s.delays[d];
    const int e = g.EdgeIndex(delay.edge.from, delay.edge.to);
    if (delay.delays.size() == 1 && delay.delays[0] < kDelayEscape) {
      edge_delay_[e] = static_cast<uint8_t>(delay.delays[0]);
    } else {
      edge_delay_[e] = kDelayEscape;
      delay_escapes_.push_back({e, static_cast<int>(d)});
    }
  }
  std::sort(delay_escapes_.begin(), delay_escapes_.end());
  row_of_delay_.resize(std::min<int64_t>(s.tau, kDelayEscape - 1) + 1);
}

void FastEngine::SetEdgeWeightsAndSets() {
  const Scenario& s = scenario_;
  const Digraph& g = s.graph;
  const int edges = g.num_edges();
  if (s.weights == WeightPolicy::kExplicit) {
    edge_weight_.resize(edges);
    for (int e = 0; e < edges; ++e) {
      edge_weight_[e] =
          Convert(s.edge_weights[e], fmt::format("weights of edge {}", EdgeName(g.edges()[e])));
    }
  }
  for (const EdgeSetPiece& piece : s.edge_sets) {
    std::vector<uint8_t> present(edges, 0);
    for (const Edge& e : piece.graph.edges()) present[g.EdgeIndex(e.from, e.to)] = 1;
    present_.push_back(std::move(present));
  }
}

void FastEngine::AllocateScratch() {
  const Digraph& g = scenario_.graph;
  int max_degree = 0;
  for (int i = 0; i < n_; ++i) max_degree = std::max(max_degree, g.in_degree(i));
  inverse_.resize(max_degree + 2);
  for (int m = 1; m <= max_degree + 1; ++m) inverse_[m] = 1.0 / m;
  scratch_.resize(omp_get_max_threads());
  for (Scratch& sc : scratch_) {
    sc.value.resize(max_degree);
    sc.slot.resize(max_degree);
    sc.upper.resize(max_degree);
    sc.lower.resize(max_degree);
    sc.drop.resize(max_degree);
    sc.group_value.resize(static_cast<size_t>(path_.lanes) * max_degree);
    sc.group_drop.resize(static_cast<size_t>(path_.lanes) * max_degree);
    sc.group_own.resize(path_.lanes);
    sc.group_sum.resize(path_.lanes);
    sc.group_kept.resize(path_.lanes);
    sc.group_held_sum.resize(path_.lanes);
    sc.group_held_weight.resize(path_.lanes);
  }
}

void FastEngine::PlanGroups() {
  const Scenario& s = scenario_;
  const int lanes = path_.lanes;
  // What StepGroup does not handle, for the whole scenario: omissions (trims
  // of f - m_i differ between agents), G0[k] (received counts differ),
  // explicit weights (sums of a_ij x_j, not of x_j).
  if (lanes <= 1 || any_omissions_ || !present_.empty() || s.weights == WeightPolicy::kExplicit)
    return;
  const Digraph& g = s.graph;
  vector_group_.assign(n_ / lanes, 0);
  for (int b = 0; b < n_ / lanes; ++b) {
    bool fits = true;
    for (int i = b * lanes; i < (b + 1) * lanes; ++i) {
      fits = fits && malicious_index_[i] < 0 && g.in_degree(i) == g.in_degree(b * lanes);
    }
    vector_group_[b] = fits;
    vector_agents_ += fits ? lanes : 0;
  }
  if (vector_agents_ > 0) {
    group_lanes_ = lanes;
  } else {
    vector_group_.clear();
  }
}

double FastEngine::position_hat(int i, int64_t time) const {
  DPMSR_DCHECK(time <= k_ && time >= k_ - scenario_.tau - 1 && time >= -scenario_.tau);
  return ring_[RingIndex(time) * n_ + i];
}

const std::vector<int>& FastEngine::ignored(int i) const {
  ignored_scratch_.clear();
  const Digraph& g = scenario_.graph;
  const auto neighbours = g.in_neighbours(i);
  const int first = static_cast<int>(neighbours.data() - g.in_neighbours(0).data());
  for (size_t q = 0; q < neighbours.size(); ++q) {
    if (status_[first + q] == kIgnored) ignored_scratch_.push_back(neighbours[q]);
  }
  return ignored_scratch_;
}

std::vector<UsedSample> FastEngine::used(int i) const {
  std::vector<UsedSample> out;
  if (malicious_index_[i] >= 0 || k_ == 0) return out;
  const Digraph& g = scenario_.graph;
  const auto neighbours = g.in_neighbours(i);
  const int first = static_cast<int>(neighbours.data() - g.in_neighbours(0).data());
  // The uniform weight 1/(1 + m) is not stored (8 bytes per agent): m is
  // the number of kept (kKept) or of present (kDegree) neighbours at the
  // last update, which the statuses record.
  int m = 0;
  for (size_t q = 0; q < neighbours.size(); ++q) {
    const uint8_t status = status_[first + q];
    m += scenario_.weights == WeightPolicy::kKept ? status == kKept : status != kAbsent;
  }
  for (size_t q = 0; q < neighbours.size(); ++q) {
    const int e = first + static_cast<int>(q);
    if (status_[e] != kKept) continue;
    const int64_t time = synchronous_ ? k_ - 1 : last_update_[i] - DelayAt(e, last_update_[i]);
    const double weight = edge_weight_.empty() ? inverse_[1 + m] : edge_weight_[e];
    out.push_back({neighbours[q], time, weight, position_hat(neighbours[q], time)});
  }
  return out;
}

}  // namespace dpmsr
