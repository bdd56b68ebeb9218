#include "optimized/fast_engine.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>

#include <fmt/format.h>
#include <omp.h>

#include "model/debug_check.h"
#include "model/input_error.h"
#include "model/validation.h"
#include "optimized/trimming_kernel.h"

namespace dpmsr {
namespace {

// Below this many agents a step runs on one thread: the fork/join of a
// parallel region costs more than the work.
constexpr int kParallelThreshold = 4096;

// How many agents ahead Step() prefetches neighbour positions: enough to
// cover a memory latency (~100 ns) with a step's per-agent work (~25-50 ns).
// Further ahead puts more prefetches in flight than the miss buffers hold,
// and the prefetch instructions stall: at n = 10^6 on the vector path, 8
// agents ahead ran about 10% slower than 4, 16 about 20%.
constexpr int kPrefetchAgents = 4;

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

using fast::Masked;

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

int64_t FastEngine::DelayAt(int e, int64_t k) const {
  if (edge_delay_.empty()) return 0;
  const int d = edge_delay_[e];
  if (d != kDelayEscape) return d;
  const auto it = std::lower_bound(delay_escapes_.begin(), delay_escapes_.end(), std::pair{e, 0});
  return scenario_.delays[it->second].At(k);
}

const double* FastEngine::RowAt(int e) const {
  return ring_.data() + RingIndex(k_ - DelayAt(e, k_)) * n_;
}

int64_t FastEngine::RingIndex(int64_t time) const {
  return ((time % ring_size_) + ring_size_) % ring_size_;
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

// The arrays the stages of a sample-and-trim share, as local pointers (see
// SampleAndTrim).
struct FastEngine::SampleArrays {
  Scratch* scratch;
  double* value;    // the received values, in list order
  int* slot;        // their CSR slots
  uint8_t* drop;    // the trimming decision per received value
  uint8_t* status;  // status_
};

// What Gather passes on: how many values were received (value[] and
// slot[]), how many neighbours omitted, how many are present in G0[k].
struct FastEngine::Gathered {
  int received = 0;
  int missed = 0;
  int degree_now = 0;
};

// What MarkAndSum passes on. decided: `kept` (the number of kept values),
// `sum` (theirs, in list order) and the statuses of the received slots are
// the decision's; otherwise only drop[] is.
struct FastEngine::Marked {
  int kept = 0;
  double sum = 0;
  bool decided = false;
};

// The held part of u_i: sum_kept a_ij x-hat_j[t_j] and sum_kept a_ij.
struct FastEngine::HeldSums {
  double sum = 0;
  double weight = 0;
};

// Gather (step 1): for each in-neighbour j of agent i in list order, at the
// update time k = k_, its slot gets kAbsent if the edge is not in G0[k],
// else kMissed if j omits now, else x-hat_j[k - tau_ij[k]] is appended to
// value[] and the slot to slot[]. Received slots' statuses are left to
// MarkAndSum and Weights.
[[gnu::always_inline]] inline FastEngine::Gathered FastEngine::Gather(int i, int64_t row_now,
                                                                      const SampleArrays& a) const {
  double* const value = a.value;
  int* const slot = a.slot;
  uint8_t* const status = a.status;
  const double* const ring = ring_.data();
  const uint8_t* const present = present_now_ ? present_now_->data() : nullptr;
  const uint8_t* const omitting = any_omissions_ ? omitting_.data() : nullptr;
  const uint8_t* const edge_delay = edge_delay_.empty() ? nullptr : edge_delay_.data();
  const double* const* const rows = row_of_delay_.data();
  const int64_t n = n_;

  const Digraph& g = scenario_.graph;
  const auto neighbours = g.in_neighbours(i);
  const int* const nb = neighbours.data();
  const int d = static_cast<int>(neighbours.size());
  // CSR: agent i's in-neighbours are the contiguous slots [first, first + d)
  // of the graph's edge arrays, so per-edge state is one flat array.
  const int first = static_cast<int>(nb - g.in_neighbours(0).data());
  int received = 0, missed = 0, degree_now = 0;
  if (!present && !omitting && !edge_delay) {
    // The common case (the whole of synchronous DP-MSR on a fixed graph):
    // every neighbour is received, at time k. A loop with nothing but the
    // gather lets the loads of all neighbours be in flight together.
    const double* const x_now = ring + row_now * n;
    for (int q = 0; q < d; ++q) {
      value[q] = x_now[nb[q]];
      slot[q] = first + q;
    }
    received = degree_now = d;
  }
  for (int q = received; q < d; ++q) {
    const int e = first + q;
    const int j = nb[q];
    if (present && !present[e]) {
      status[e] = kAbsent;
      continue;
    }
    ++degree_now;
    if (omitting && omitting[j]) {
      status[e] = kMissed;
      ++missed;
      continue;
    }
    // Ring rows from the step's table row_of_delay_ rather than a modulo
    // per edge (integer division would cost more than the whole gather);
    // escaped delays through DelayAt.
    const int byte = edge_delay ? edge_delay[e] : 0;
    const double* const row = byte != kDelayEscape ? rows[byte] : RowAt(e);
    value[received] = row[j];
    slot[received] = e;
    ++received;
  }
  return {received, missed, degree_now};
}

// Mark and sum (step 2): the trimming kernel's decision on the received
// values for the agent at `own`, `trim` drops per side, into drop[]. On the
// kernel's threshold path (trims up to fast::kMaxThresholdTrim) the same
// pass stores each received
// slot's status and forms the kept count and the masked sum of the kept
// values; Marked::decided says whether those are the decision's.
[[gnu::always_inline]] inline FastEngine::Marked FastEngine::MarkAndSum(
    double own, int trim, int received, const SampleArrays& a) const {
  // kKept = 0 and kIgnored = 1, so a drop flag is the status.
  static_assert(kKept == 0 && kIgnored == 1);
  const double* const v = a.value;
  const int* const slot = a.slot;
  uint8_t* const status = a.status;
  int kept = 0;
  double sum = 0;
  const bool decided = fast::MarkIgnoredByDpMsr(
      std::span<const double>(v, received), own, trim, a.drop,
      {a.scratch->upper.data(), a.scratch->lower.data()}, [&](int q, uint8_t dropped) {
        status[slot[q]] = dropped;
        kept += 1 - dropped;
        sum += Masked(v[q], dropped);
      });
  return {kept, sum, decided};
}

// Weights: the held sums from the decision under the scenario's weight
// policy: explicit a_ij, or the uniform 1/(1 + m) with m the number of kept
// (kKept) or present (kDegree) neighbours. Stores the received slots'
// statuses from drop[] where MarkAndSum's are not the decision's, and with
// explicit weights (whose sums MarkAndSum does not form).
[[gnu::always_inline]] inline FastEngine::HeldSums FastEngine::Weights(
    const Gathered& gathered, const Marked& marked, const SampleArrays& a) const {
  const double* const v = a.value;
  const int* const slot = a.slot;
  const uint8_t* const drop = a.drop;
  uint8_t* const status = a.status;
  const int received = gathered.received;
  if (scenario_.weights == WeightPolicy::kExplicit) {
    double sum = 0, weight_sum = 0;
    const double* const weight = edge_weight_.data();
    for (int q = 0; q < received; ++q) {
      status[slot[q]] = drop[q];
      if (drop[q]) continue;
      sum += weight[slot[q]] * v[q];
      weight_sum += weight[slot[q]];
    }
    return {sum, weight_sum};
  }
  int kept = marked.kept;
  double sum = marked.sum;
  if (!marked.decided) {
    kept = 0;
    sum = 0;
    for (int q = 0; q < received; ++q) {
      status[slot[q]] = drop[q];
      kept += 1 - drop[q];
      sum += Masked(v[q], drop[q]);
    }
  }
  // 1/(1 + m) from a table made once: a division per agent is slower than
  // the rest of the arithmetic, and the table holds the same correctly
  // rounded quotients.
  const double w =
      inverse_[1 + (scenario_.weights == WeightPolicy::kKept ? kept : gathered.degree_now)];
  return {sum * w, kept * w};
}

// Steps 1-2 of (asynchronous) DP-MSR for normal agent i at an update time
// k, as ExactEngine::SampleAndTrim, plus the held sums of the control law,
// in three stages: Gather (step 1), MarkAndSum (step 2, by the trimming
// kernel, optimized/trimming_kernel.h) and Weights.
//
// Every array is read through a local pointer (SampleArrays): the per-edge
// status and the drop flags are bytes, and a store through a byte pointer
// may alias anything, so member vectors would be reloaded after every such
// store.
//
// Forced inline into Step()'s loop, as are its stages and the kernel (the
// compiler keeps it out of line): the call's per-agent setup (a dozen member
// and scenario loads) can then be hoisted and the held sums forwarded to the
// state update; measured about 8% less time per agent-step at n = 10^5 and
// 10^6.
[[gnu::always_inline]] inline void FastEngine::SampleAndTrim(int i, int thread, int64_t row_now) {
  Scratch& sc = scratch_[thread];
  const SampleArrays a = {&sc, sc.value.data(), sc.slot.data(), sc.drop.data(), status_.data()};
  const double own = ring_[row_now * n_ + i];
  const Gathered gathered = Gather(i, row_now, a);
  missed_[i] = gathered.missed;
  // The sampling times need no per-edge store: used() recomputes them from
  // the update time and the delays.
  if (!synchronous_) last_update_[i] = k_;
  const Scenario& s = scenario_;
  const int trim = s.algorithm == Algorithm::kDpMsr ? std::max(0, s.f - gathered.missed) : 0;
  const Marked marked = MarkAndSum(own, trim, gathered.received, a);
  const HeldSums held = Weights(gathered, marked, a);
  held_sum_[i] = held.sum;
  held_weight_[i] = held.weight;
}

// The state update of a normal agent, shared by both paths so that they
// round alike: u_i = sum_kept a_ij (x-hat_j[t_j] - x-hat_i[k]) - alpha v_i
// in the held form, then `eqn: SecondOrderDynamicsDicrete`.
namespace {
struct NextState {
  double x, v;
};
[[gnu::always_inline]] inline NextState UpdateNormal(double x, double v, double held_sum,
                                                     double held_weight, double T, double alpha,
                                                     double half_t2) {
  const double u = held_sum - held_weight * x - alpha * v;
  return {x + T * v + half_t2 * u, v + T * u};
}
}  // namespace

// Update times are 0 (unless at_zero is false) and offset + m * period for
// m >= 0 (0 <= offset < period, Validate): after an update at k the next is
// the offset if k = 0 < offset, else k + period.
[[gnu::always_inline]] inline bool FastEngine::UpdatesNow(int i) {
  if (synchronous_) return true;
  const int32_t period = update_period_[i];
  if (period == 0) return scenario_.updates[i].IsUpdateTime(k_);
  if (next_update_[i] != k_) return false;
  next_update_[i] =
      k_ == 0 && scenario_.updates[i].offset > 0 ? scenario_.updates[i].offset : k_ + period;
  return true;
}

[[gnu::always_inline]] inline void FastEngine::PrefetchSamples(int i, int64_t row_now) const {
  // Neighbours are random, so at large n every gather misses the cache; the
  // trimming work between two agents' gathers is long enough that the
  // processor would not issue the next agent's loads early by itself, and
  // the misses would be paid one agent at a time. A delayed sample's row is
  // the one it will be read from (a constant delay is one byte per edge; an
  // escaped one is prefetched from x-hat[k], as a hint only).
  const Digraph& g = scenario_.graph;
  const auto neighbours = g.in_neighbours(i);
  const int* const nb = neighbours.data();
  const double* const ring = ring_.data();
  const int64_t n = n_;
  if (edge_delay_.empty()) {
    const double* const x_now = ring + row_now * n;
    for (size_t q = 0; q < neighbours.size(); ++q) __builtin_prefetch(x_now + nb[q]);
    return;
  }
  const uint8_t* const delay = edge_delay_.data() + (nb - g.in_neighbours(0).data());
  const double* const* const rows = row_of_delay_.data();
  for (size_t q = 0; q < neighbours.size(); ++q) {
    __builtin_prefetch(rows[delay[q] == kDelayEscape ? 0 : delay[q]] + nb[q]);
  }
}

[[gnu::always_inline]] inline int FastEngine::StepAgent(int i, int thread, int64_t row_now,
                                                        double* x_next) {
  const double x = ring_[row_now * n_ + i];
  const double v = velocity_[i];
  double xn, vn;
  const int m = malicious_index_[i];
  if (m >= 0) {
    // As ExactEngine: the strategy's next position, u from the dynamics.
    const auto& targets = targets_[m];
    xn = targets[static_cast<size_t>(k_) % targets.size()];
    const double u = inv_half_t2_ * (xn - x - T_ * v);
    vn = v + T_ * u;
    updated_[i] = 0;
  } else {
    updated_[i] = UpdatesNow(i);
    if (updated_[i]) SampleAndTrim(i, thread, row_now);
    const NextState next = UpdateNormal(x, v, held_sum_[i], held_weight_[i], T_, alpha_, half_t2_);
    xn = next.x;
    vn = next.v;
  }
  x_next[i] = xn;
  // In place: a step reads only the agent's own velocity.
  velocity_[i] = vn;
  // Bitwise on 0/1 integers: || would branch.
  return static_cast<int>(!std::isfinite(xn)) | static_cast<int>(!std::isfinite(vn));
}

// Steps 1-2 and the update for the group of lanes normal agents from i0, all
// of in-degree d, on the vector path: the values gathered transposed (lane
// l = agent i0 + l), the group kernel, then per lane the statuses, held sums
// and state update by the scalar path's expressions (Weights' uniform
// weights, UpdateNormal). With equal degrees and nothing omitted, every
// neighbour is received and the trim is the same for every lane; the
// group's CSR slots are contiguous, agent i0 + l's being
// first + l * d .. first + l * d + d - 1. Lanes that do not update now
// (asynchronous) are trimmed along with the others, their results unused.
int FastEngine::StepGroup(int i0, int thread, int64_t row_now, double* x_next) {
  const Scenario& s = scenario_;
  const Digraph& g = s.graph;
  const int lanes = group_lanes_;
  const int d = g.in_degree(i0);
  const int* const nb = g.in_neighbours(i0).data();
  const int first = static_cast<int>(nb - g.in_neighbours(0).data());
  const double* const x_now = ring_.data() + row_now * n_;
  Scratch& sc = scratch_[thread];
  double* const value = sc.group_value.data();
  uint8_t* const drop = sc.group_drop.data();
  uint8_t* const status = status_.data();
  uint8_t* const updated = updated_.data();
  double* const held_sum = sc.group_held_sum.data();
  double* const held_weight = sc.group_held_weight.data();
  bool any_update = false;
  for (int l = 0; l < lanes; ++l) {
    const int i = i0 + l;
    if (i + kPrefetchAgents < n_) PrefetchSamples(i + kPrefetchAgents, row_now);
    updated[i] = UpdatesNow(i);
    any_update = any_update || updated[i];
  }
  if (any_update) {
    if (edge_delay_.empty() && synchronous_) {
      for (int l = 0; l < lanes; ++l) {
        for (int q = 0; q < d; ++q) value[q * lanes + l] = x_now[nb[l * d + q]];
      }
    } else {
      // A lane that does not update now reads nothing (its own position
      // stands in: any finite value would do). A constant delay's row comes
      // from the step's table row_of_delay_ (a byte load and a lookup per
      // edge); an escaped one from DelayAt.
      const uint8_t* const delay = edge_delay_.empty() ? nullptr : edge_delay_.data() + first;
      const double* const* const rows = row_of_delay_.data();
      for (int l = 0; l < lanes; ++l) {
        if (!updated[i0 + l]) {
          for (int q = 0; q < d; ++q) value[q * lanes + l] = x_now[i0 + l];
          continue;
        }
        for (int q = 0; q < d; ++q) {
          const int slot = l * d + q;
          const int byte = delay ? delay[slot] : 0;
          const double* const row = byte != kDelayEscape ? rows[byte] : RowAt(first + slot);
          value[q * lanes + l] = row[nb[slot]];
        }
      }
    }
    for (int l = 0; l < lanes; ++l) sc.group_own[l] = x_now[i0 + l];
    fast::TrimGroup group;
    group.lanes = lanes;
    group.received = d;
    group.trim = s.algorithm == Algorithm::kDpMsr ? s.f : 0;
    group.value = value;
    group.own = sc.group_own.data();
    // kKept = 0 and kIgnored = 1, so a drop flag is the status, and the
    // kernel's lane-major decisions are the group's statuses in CSR order:
    // a synchronous step (every lane updates) has them written in place.
    static_assert(kKept == 0 && kIgnored == 1);
    group.drop = synchronous_ ? status + first : drop;
    group.kept = sc.group_kept.data();
    group.sum = sc.group_sum.data();
    group.lane_value = sc.value.data();
    group.scratch = {sc.upper.data(), sc.lower.data()};
    // Lanes that do not update hold their own position d times, a tie the
    // kernel would otherwise redo in scalar.
    group.active = updated + i0;
    path_.trim_group(group);
    const bool kept_weights = s.weights == WeightPolicy::kKept;
    for (int l = 0; l < lanes; ++l) {
      const int i = i0 + l;
      if (!updated[i]) continue;
      if (!synchronous_) std::memcpy(status + first + l * d, drop + l * d, d);
      // missed_[i] stays 0: the vector path runs only without omissions.
      const int kept = sc.group_kept[l];
      const double w = inverse_[1 + (kept_weights ? kept : d)];
      held_sum[l] = sc.group_sum[l] * w;
      held_weight[l] = kept * w;
      // Synchronous steps use the held sums only now: 16 bytes per agent
      // less to store.
      if (!synchronous_) {
        last_update_[i] = k_;
        held_sum_[i] = held_sum[l];
        held_weight_[i] = held_weight[l];
      }
    }
  }
  int bad = 0;
  for (int l = 0; l < lanes; ++l) {
    const int i = i0 + l;
    const bool now = updated[i];
    const NextState next =
        UpdateNormal(x_now[i], velocity_[i], now ? held_sum[l] : held_sum_[i],
                     now ? held_weight[l] : held_weight_[i], T_, alpha_, half_t2_);
    x_next[i] = next.x;
    velocity_[i] = next.v;
    bad |= static_cast<int>(!std::isfinite(next.x)) | static_cast<int>(!std::isfinite(next.v));
  }
  return bad;
}

void FastEngine::Step() {
  const Scenario& s = scenario_;
  for (size_t m = 0; m < s.malicious.size(); ++m)
    omitting_[s.malicious[m].agent] = s.malicious[m].OmitsAt(k_);
  present_now_ = nullptr;
  if (!present_.empty()) {
    const Digraph* now = &GraphAt(s, k_);
    for (size_t p = 0; p < present_.size(); ++p) {
      if (&s.edge_sets[p].graph == now) present_now_ = &present_[p];
    }
  }
  const int64_t row_now = RingIndex(k_);
  for (size_t d = 0; d < row_of_delay_.size(); ++d) {
    row_of_delay_[d] = ring_.data() + RingIndex(k_ - static_cast<int64_t>(d)) * n_;
  }
  // x-hat[k+1] overwrites the slot of x-hat[k-tau-1], which no step reads.
  double* x_next = ring_.data() + RingIndex(k_ + 1) * n_;
  const int lanes = group_lanes_;
  const int groups = (n_ + lanes - 1) / lanes;
  const int vector_groups = static_cast<int>(vector_group_.size());
  int bad = 0;
  // A group of `lanes` agents per iteration (one agent on the scalar path).
  // num_threads: never more threads than scratch buffers, even if the caller
  // raised the OpenMP thread count after construction. One flag per thread
  // rather than a throw inside the loop: exceptions may not leave an OpenMP
  // region.
#pragma omp parallel for schedule(static) reduction(|                                    \
                                                    : bad) if (n_ >= kParallelThreshold) \
    num_threads(static_cast <int>(scratch_.size()))
  for (int b = 0; b < groups; ++b) {
    const int thread = omp_get_thread_num();
    const int i0 = b * lanes;
    if (b < vector_groups && vector_group_[b]) {
      bad |= StepGroup(i0, thread, row_now, x_next);
      continue;
    }
    for (int i = i0; i < std::min(i0 + lanes, n_); ++i) {
      if (i + kPrefetchAgents < n_) PrefetchSamples(i + kPrefetchAgents, row_now);
      bad |= StepAgent(i, thread, row_now, x_next);
    }
  }
  if (bad) ThrowOverflow();
  ++k_;
}

void FastEngine::ThrowOverflow() const {
  const double* x_next = ring_.data() + RingIndex(k_ + 1) * n_;
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(x_next[i]) || !std::isfinite(velocity_[i])) {
      throw std::overflow_error(
          fmt::format("fast engine: the state of {} agent {} at k = {} is not a finite double (x = "
                      "{}, v = {}); "
                      "values this large need the exact engine (--engine exact)",
                      malicious_index_[i] >= 0 ? "malicious" : "normal", i + 1, k_ + 1, x_next[i],
                      velocity_[i]));
    }
  }
}

}  // namespace dpmsr
