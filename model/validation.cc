#include "model/validation.h"

#include <algorithm>
#include <functional>
#include <utility>

#include <fmt/format.h>

#include "model/input_error.h"
#include "model/interrupt.h"
#include "model/resource_limits.h"

namespace dpmsr {
namespace {

// T > 0, alpha > 0 and condition `eqn:alpha_T` unless overridden.
void ValidateGains(const Scenario& s) {
  if (s.T <= 0) {
    throw InputError("T", fmt::format("must be > 0, got {}", Excerpt(FormatExact(s.T))));
  }
  if (s.alpha <= 0) {
    throw InputError("alpha", fmt::format("must be > 0, got {}", Excerpt(FormatExact(s.alpha))));
  }
  // Condition `eqn:alpha_T`: 1 + T^2/2 <= alpha T <= 2 - T^2/2.
  const Rational half_t2 = s.T * s.T / 2;
  const Rational alpha_t = s.alpha * s.T;
  if (!s.allow_alpha_T_violation && (alpha_t < 1 + half_t2 || alpha_t > 2 - half_t2)) {
    throw InputError(
        "alpha",
        fmt::format(
            "condition eqn:alpha_T fails: need 1 + T^2/2 <= alpha*T <= 2 - T^2/2, "
            "i.e. {} <= {} <= {} (T = {}, alpha = {}); the lemmas then fail. "
            "Set \"allow_alpha_T_violation\": true or pass --allow-alpha-T-violation to run "
            "anyway",
            FormatSignificant(1 + half_t2, 6), FormatSignificant(alpha_t, 6),
            FormatSignificant(2 - half_t2, 6), Excerpt(FormatExact(s.T)),
            Excerpt(FormatExact(s.alpha))));
  }
}

// f, tau and steps, and the lengths of the per-agent lists.
void ValidateCounts(const Scenario& s) {
  const int n = s.num_agents();
  if (s.f < 0) throw InputError("f", fmt::format("must be >= 0, got {}", s.f));
  if (s.f > n) {
    throw OutOfRange("f", s.f, 0, n, "the agents: no agent trims more values than there are");
  }
  if (s.tau < 0) throw InputError("tau", fmt::format("must be >= 0, got {}", s.tau));
  if (s.tau > kMaxTau) {
    throw OutOfRange("tau", s.tau, 0, kMaxTau, "the history ring holds tau + 1 steps");
  }
  if (s.steps < 0) {
    throw InputError("steps", s.steps == kStepsNotGiven
                                  ? "missing: give \"steps\" in the scenario or --steps"
                                  : fmt::format("must be >= 0, got {}", s.steps));
  }
  if (s.steps > kMaxAgentSteps / n) {
    throw OutOfRange("steps", s.steps, 0, kMaxAgentSteps / n,
                     fmt::format("2^62 agent-steps over {} agents", n));
  }
  RequireMemory(s.tau > 0 ? "tau" : "agents",
                fmt::format("{} agents, {} edges and tau = {} (the fast engine's estimate)", n,
                            s.graph.num_edges(), s.tau),
                EstimatedRunBytes(n, s.graph.num_edges(), s.tau, EngineKind::kFast));
  for (const auto& [name, values] :
       {std::pair{"x0", &s.x0}, std::pair{"v0", &s.v0}, std::pair{"delta", &s.delta}}) {
    if (static_cast<int>(values->size()) != n) {
      throw InputError(
          name, fmt::format("has {} entries, expected one per agent ({})", values->size(), n));
    }
  }
  if (!s.history.empty() && static_cast<int64_t>(s.history.size()) != s.tau) {
    throw InputError("history",
                     fmt::format("has {} rows, expected tau = {} rows (x[-1] .. x[-tau])",
                                 s.history.size(), s.tau));
  }
  for (size_t l = 0; l < s.history.size(); ++l) {
    if (static_cast<int>(s.history[l].size()) != n) {
      throw InputError(fmt::format("history[{}]", l),
                       fmt::format("has {} entries, expected {}", s.history[l].size(), n));
    }
  }
  if (static_cast<int>(s.updates.size()) != n) {
    throw InputError("updates", fmt::format("{} schedules for {} agents", s.updates.size(), n));
  }
}

// Distinct malicious agents with their strategies' parameters and no update
// schedule.
void ValidateMalicious(const Scenario& s) {
  const int n = s.num_agents();
  for (size_t m = 0; m < s.malicious.size(); ++m) {
    const MaliciousAgent& agent = s.malicious[m];
    const std::string field = fmt::format("malicious.{}", agent.agent + 1);
    if (agent.agent < 0 || agent.agent >= n || (m > 0 && agent.agent <= s.malicious[m - 1].agent)) {
      throw InputError(field, "malicious agents must be distinct agents 1..n");
    }
    if (agent.IsScripted() && agent.positions.empty()) {
      throw InputError(field + ".positions", "the list is empty");
    }
    for (const auto& [name, list] :
         {std::pair{"targets", &agent.targets}, std::pair{"up", &agent.up_targets},
          std::pair{"down", &agent.down_targets}}) {
      for (int t : *list) {
        if (t < 0 || t >= n || s.IsMalicious(t)) {
          throw InputError(field + "." + name,
                           fmt::format("agent {} is not a normal agent of the scenario", t + 1));
        }
      }
    }
    for (int t : agent.up_targets) {
      if (std::binary_search(agent.down_targets.begin(), agent.down_targets.end(), t)) {
        throw InputError(field + ".down", fmt::format("agent {} is also in \"up\"", t + 1));
      }
    }
    if (s.updates[agent.agent].kind != UpdateSchedule::Kind::kEveryStep) {
      throw InputError(fmt::format("updates.{}", agent.agent + 1),
                       "agent is malicious: its motion is given by its strategy, not a schedule");
    }
  }
}

// Periodic schedules with 0 <= offset < period; strictly increasing times.
void ValidateSchedules(const Scenario& s) {
  const int n = s.num_agents();
  for (int i = 0; i < n; ++i) {
    const UpdateSchedule& u = s.updates[i];
    const std::string field = fmt::format("updates.{}", i + 1);
    if (u.kind == UpdateSchedule::Kind::kPeriodic &&
        (u.period < 1 || u.offset < 0 || u.offset >= u.period)) {
      throw InputError(
          field, fmt::format("need period >= 1 and 0 <= offset < period, got {} and {}", u.period,
                             u.offset));
    }
    if (u.kind == UpdateSchedule::Kind::kTimes &&
        !std::is_sorted(u.times.begin(), u.times.end(), std::less_equal<>())) {
      throw InputError(field + ".times", "times must be strictly increasing");
    }
  }
}

// Delays on edges of the graph, each in [0, tau].
void ValidateDelays(const Scenario& s) {
  for (const EdgeDelay& d : s.delays) {
    const std::string field = "delays " + EdgeName(d.edge);
    if (!s.graph.HasEdge(d.edge.from, d.edge.to))
      throw InputError(field, "not an edge of the graph");
    if (d.delays.empty()) throw InputError(field, "the list of delays is empty");
    for (int64_t value : d.delays) {
      if (value < 0 || value > s.tau) {
        throw InputError(field, fmt::format("delay {} is outside [0, tau = {}]", value, s.tau));
      }
    }
  }
}

// Explicit weights: one per edge, each in (0, 1), row sums <= 1.
void ValidateWeights(const Scenario& s) {
  if (s.weights != WeightPolicy::kExplicit) return;
  const int n = s.num_agents();
  if (static_cast<int>(s.edge_weights.size()) != s.graph.num_edges()) {
    throw InputError("weights", "need one weight per edge");
  }
  std::vector<Rational> row_sum(n, Rational(0));
  for (int e = 0; e < s.graph.num_edges(); ++e) {
    const Rational& w = s.edge_weights[e];
    if (w <= 0 || w >= 1) {
      throw InputError("weights",
                       fmt::format("a_ij for edge {} is {}, outside (0, 1)",
                                   EdgeName(s.graph.edges()[e]), Excerpt(FormatExact(w))));
    }
    row_sum[s.graph.edges()[e].to] += w;
  }
  for (int i = 0; i < n; ++i) {
    if (row_sum[i] > 1) {
      throw InputError("weights", fmt::format("the weights into agent {} sum to {} > 1", i + 1,
                                              Excerpt(FormatExact(row_sum[i]))));
    }
  }
}

// Time-varying edge sets: pieces from 0 on, strictly increasing, within
// the period, subgraphs of the graph.
void ValidateEdgeSets(const Scenario& s) {
  for (size_t p = 0; p < s.edge_sets.size(); ++p) {
    const std::string field = fmt::format("edge_sets[{}]", p);
    if (p == 0 && s.edge_sets[0].from != 0)
      throw InputError(field + ".from", "the first piece must start at 0");
    if (p > 0 && s.edge_sets[p].from <= s.edge_sets[p - 1].from) {
      throw InputError(field + ".from", "pieces must start at strictly increasing times");
    }
    if (s.edge_set_period > 0 && s.edge_sets[p].from >= s.edge_set_period) {
      throw InputError(field + ".from",
                       fmt::format("starts at or after edge_set_period = {}", s.edge_set_period));
    }
    for (const Edge& e : s.edge_sets[p].graph.edges()) {
      if (!s.graph.HasEdge(e.from, e.to)) {
        throw InputError(field + ".edges",
                         EdgeName(e) + " is not an edge of \"edges\" (the union graph)");
      }
    }
  }
  if (s.edge_set_period > 0 && s.edge_sets.empty()) {
    throw InputError("edge_set_period", "given without \"edge_sets\"");
  }
}

// Effective delays (Section `Subsec: AsynchFormulation`): between updates a
// normal agent holds the positions it sampled, so at time k the value of
// neighbour j it uses is k - s old, s the sampling time; it must be <= tau.
void ValidateEffectiveDelays(const Scenario& s) {
  const int n = s.num_agents();
  std::vector<int64_t> delay_of_edge(s.graph.num_edges(), -1);
  for (size_t d = 0; d < s.delays.size(); ++d) {
    delay_of_edge[s.graph.EdgeIndex(s.delays[d].edge.from, s.delays[d].edge.to)] =
        static_cast<int64_t>(d);
  }
  for (int i = 0; i < n; ++i) {
    // An agent updating at every step holds nothing: its effective delays
    // are the tau_ij[k] that ValidateDelays checked against tau.
    if (s.IsMalicious(i) || s.updates[i].kind == UpdateSchedule::Kind::kEveryStep) continue;
    int64_t oldest_sample = 0;
    int oldest_from = -1;
    bool holds = false;  // before its first update an agent holds no sample
    for (int64_t k = 0; k < s.steps; ++k) {
      // The check walks every step: a long run's is interruptible too.
      StopIfInterrupted([&] {
        return fmt::format("validating the effective delays of agent {} at k = {} of {}", i + 1, k,
                           s.steps);
      });
      if (s.updates[i].IsUpdateTime(k)) {
        holds = true;
        oldest_sample = k;
        oldest_from = -1;
        for (int j : GraphAt(s, k).in_neighbours(i)) {
          const int64_t d = delay_of_edge[s.graph.EdgeIndex(j, i)];
          const int64_t sample = k - (d < 0 ? 0 : s.delays[d].At(k));
          if (sample < oldest_sample) {
            oldest_sample = sample;
            oldest_from = j;
          }
        }
      }
      if (holds && k - oldest_sample > s.tau) {
        throw InputError(
            "tau",
            fmt::format("agent {} at time {} uses a position sampled at time {}{}: effective delay "
                        "{} exceeds "
                        "tau = {}; declare \"tau\": {} or more, or update more often",
                        i + 1, k, oldest_sample,
                        oldest_from >= 0 ? fmt::format(" (from agent {})", oldest_from + 1) : "",
                        k - oldest_sample, s.tau, k - oldest_sample));
      }
    }
  }
}

}  // namespace

void Validate(const Scenario& s) {
  const int n = s.num_agents();
  if (n < 2) throw InputError("agents", fmt::format("need at least 2 agents, got {}", n));
  ValidateGains(s);
  ValidateCounts(s);
  ValidateMalicious(s);
  ValidateSchedules(s);
  ValidateDelays(s);
  ValidateWeights(s);
  ValidateEdgeSets(s);
  ValidateEffectiveDelays(s);
}

std::vector<std::string> ModelWarnings(const Scenario& s) {
  std::vector<std::string> warnings;
  const int n_m = static_cast<int>(s.malicious.size());
  if (s.model == MaliciousModel::kFTotal && n_m > s.f) {
    warnings.push_back(fmt::format(
        "{} malicious agents exceed f = {} of the f-total model: the theorems make no promise", n_m,
        s.f));
  }
  if (s.model == MaliciousModel::kFLocal) {
    for (int i = 0; i < s.num_agents(); ++i) {
      if (s.IsMalicious(i)) continue;
      int count = 0;
      for (int j : s.graph.in_neighbours(i)) count += s.IsMalicious(j) ? 1 : 0;
      if (count > s.f) {
        warnings.push_back(
            fmt::format("normal agent {} has {} malicious in-neighbours, more than f = {} of the "
                        "f-local model: "
                        "the theorems make no promise",
                        i + 1, count, s.f));
      }
    }
  }
  return warnings;
}

std::vector<std::string> UselessValueWarnings(const Scenario& s) {
  std::vector<std::string> warnings;
  if (s.steps == 0) warnings.push_back("steps: 0: no step is run, only the initial state");
  if (s.algorithm == Algorithm::kDpMsr && s.f > 0) {
    int max_degree = -1;  // over the normal agents
    for (int i = 0; i < s.num_agents(); ++i) {
      if (!s.IsMalicious(i)) max_degree = std::max(max_degree, s.graph.in_degree(i));
    }
    if (max_degree >= 0 && s.f >= max_degree) {
      warnings.push_back(fmt::format(
          "f: f = {} is at least the in-degree of every normal agent (at most {}): each trims "
          "every neighbour's value and moves on its own, never using a neighbour",
          s.f, max_degree));
    }
  }
  return warnings;
}

void RequireScripted(const Scenario& s) {
  for (const MaliciousAgent& agent : s.malicious) {
    if (agent.IsScripted()) continue;
    throw InputError(fmt::format("malicious.{}.strategy", agent.agent + 1),
                     "an adaptive strategy chooses its positions as the run goes: run the "
                     "scenario with dpmsr simulate or dpmsr attack, which run it on the exact "
                     "engine and freeze it into positions, not on an engine directly");
  }
}

}  // namespace dpmsr
