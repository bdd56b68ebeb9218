#include "adversaries/sampling.h"

#include <algorithm>
#include <span>
#include <utility>

#include "model/scenario.h"
#include "reference/trimming.h"

namespace dpmsr {
namespace {

// An open end of the kept range is approached to within this fraction of
// the gap to the next value.
constexpr int kOpenEndFraction = 1024;

// The sampling by normal agent i, at the engine's current time t, of its
// in-neighbour m's value taken at time t - tau_mi[t], with everything else
// it receives then.
template <typename Engine>
SampleEventOf<EngineNumber<Engine>> EventAt(const Engine& engine, int i, int m) {
  const Scenario& s = engine.scenario();
  const int64_t t = engine.k();
  SampleEventOf<EngineNumber<Engine>> e;
  e.target = i;
  e.time = t;
  e.own = engine.position_hat(i, t);
  int missed = 0;
  for (int j : GraphAt(s, t).in_neighbours(i)) {
    const int index = s.MaliciousIndex(j);
    if (index >= 0 && s.malicious[index].OmitsAt(t)) {
      ++missed;
      continue;
    }
    if (j == m) continue;
    if (index >= 0) {
      e.colluders.push_back(j);
      continue;
    }
    e.other_agents.push_back(j);
    e.others.push_back(engine.position_hat(j, t - engine.delay(j, i, t)));
  }
  e.trim = s.algorithm == Algorithm::kDpMsr ? std::max(0, s.f - missed) : 0;
  return e;
}

}  // namespace

template <typename Engine>
std::vector<std::vector<SampleEventOf<EngineNumber<Engine>>>> PredictSamples(const Engine& engine) {
  using Number = EngineNumber<Engine>;
  const Scenario& s = engine.scenario();
  const int64_t sample_time = engine.k() + 1;
  std::vector<std::vector<SampleEventOf<Number>>> out(s.malicious.size());
  std::vector<Number> hold;
  for (const MaliciousAgent& m : s.malicious) hold.push_back(engine.position(m.agent));
  Engine ahead = engine;
  for (int64_t d = 0; d <= s.tau; ++d) {
    ahead.Step(hold);  // now at time t = k + 1 + d
    const int64_t t = ahead.k();
    const Digraph& graph = GraphAt(s, t);
    for (size_t index = 0; index < s.malicious.size(); ++index) {
      const MaliciousAgent& m = s.malicious[index];
      if (m.OmitsAt(t)) continue;
      for (int i = 0; i < s.num_agents(); ++i) {
        if (s.IsMalicious(i) || !graph.HasEdge(m.agent, i) || !s.updates[i].IsUpdateTime(t)) {
          continue;
        }
        if (t - ahead.delay(m.agent, i, t) != sample_time) continue;
        out[index].push_back(EventAt(ahead, i, m.agent));
      }
    }
  }
  return out;
}

template <typename Number>
bool Kept(const SampleEventOf<Number>& event, int m, const Number& value) {
  // The list the target trims, in ascending agent order, relative to its
  // own position: the normal values, m and the colluders at `value`.
  std::vector<std::pair<int, Number>> received;
  for (size_t q = 0; q < event.others.size(); ++q) {
    received.emplace_back(event.other_agents[q], event.others[q] - event.own);
  }
  received.emplace_back(m, value - event.own);
  for (int c : event.colluders) received.emplace_back(c, value - event.own);
  std::sort(received.begin(), received.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Number> relative;
  std::vector<size_t> stack;  // m and the colluders
  for (size_t q = 0; q < received.size(); ++q) {
    const int j = received[q].first;
    if (j == m || std::count(event.colluders.begin(), event.colluders.end(), j)) stack.push_back(q);
    relative.push_back(received[q].second);
  }
  const std::vector<bool> ignored =
      IgnoredByDpMsr<Number>(std::span<const Number>(relative), event.trim);
  return std::none_of(stack.begin(), stack.end(), [&](size_t q) { return ignored[q]; });
}

template <typename Number>
std::optional<Number> KeptEnd(const SampleEventOf<Number>& event, int m, int side) {
  std::vector<Number> points = event.others;
  points.push_back(event.own);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  // Beyond every other value (kept only when nothing is trimmed): one span out.
  const Number span = std::max(Number(1), Number(points.back() - points.front()));
  std::vector<Number> candidates = {points.front() - span};
  for (size_t q = 0; q < points.size(); ++q) {
    candidates.push_back(points[q]);
    if (q + 1 < points.size()) {
      const Number gap = (points[q + 1] - points[q]) / kOpenEndFraction;
      candidates.push_back(points[q] + gap);
      candidates.push_back(points[q + 1] - gap);
    }
  }
  candidates.push_back(points.back() + span);
  // Extreme first in the direction of `side`.
  if (side > 0) std::reverse(candidates.begin(), candidates.end());
  for (const Number& c : candidates) {
    if (Kept(event, m, c)) return c;
  }
  return std::nullopt;
}

template std::vector<std::vector<SampleEventOf<Rational>>> PredictSamples(const ExactEngine&);
template std::vector<std::vector<SampleEventOf<double>>> PredictSamples(const NaiveEngine&);
template bool Kept(const SampleEventOf<Rational>&, int, const Rational&);
template bool Kept(const SampleEventOf<double>&, int, const double&);
template std::optional<Rational> KeptEnd(const SampleEventOf<Rational>&, int, int);
template std::optional<double> KeptEnd(const SampleEventOf<double>&, int, int);

}  // namespace dpmsr
