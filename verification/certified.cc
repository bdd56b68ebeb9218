#include "verification/certified.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "adversaries/adversary.h"
#include "adversaries/attack_run.h"
#include "adversaries/measures.h"
#include "adversaries/sampling.h"
#include "optimized/fast_engine.h"
#include "optimized/forward_error.h"
#include "optimized/naive_engine.h"
#include "reference/exact_engine.h"
#include "reference/safety_interval.h"

namespace dpmsr {
namespace {

// CertainIgnored for Float values (double, long double or WideFloat),
// defined below.
template <typename Float>
std::optional<std::vector<int>> CertainIgnoredOf(
    Float own, double own_error, const std::vector<BasicBoundedSample<Float>>& samples, int trim,
    int own_class);

// Relative slack of the filter's own double arithmetic: a few roundings of
// 2^-53 each, far within it.
constexpr double kRoundUp = 1 + 0x1p-50;
constexpr double kRoundDown = 1 - 0x1p-50;

// Whether every exact a within ea of double a exceeds every exact b within
// eb of double b. With both bounds 0 the doubles are the exact values.
template <typename Float>
bool CertainlyGreater(Float a, double ea, Float b, double eb) {
  if (ea == 0 && eb == 0) return a > b;
  return (a - b) * kRoundDown > (ea + eb) * kRoundUp;
}

// The same for a >= b.
template <typename Float>
bool CertainlyAtLeast(Float a, double ea, Float b, double eb) {
  return ea == 0 && eb == 0 ? a >= b : CertainlyGreater(a, ea, b, eb);
}

// A floating value (double, long double or WideFloat) with a double bound on its
// distance from the exact one. For a
// normal agent's position at k, also what is proven about its exact
// displacement from earlier times: steps[d - 1] for x[k] - x[k-d], kUp
// (>= 0), kDown (<= 0), kStill (= 0) or kUnknown; and `alternating`:
// x[k] - x[k-1] and x[k] - x[k-2] are proven to be of opposite signs or
// one of them 0, so that x[k] lies between x[k-1] and x[k-2].
enum StepSign { kUnknown, kUp, kDown, kStill };
template <typename Float>
struct Bounded {
  Float value = 0;
  double error = 0;
  std::vector<StepSign> steps;
  bool alternating = false;
};

// Float(r), with a double upper bound of |Float(r) - r|.
template <typename Float>
Bounded<Float> BoundedOf(const Rational& r) {
  const Float d = ToFloat<Float>(r);
  const Rational e = FromFloat(d) - r;
  if (e == 0) return {d, 0, {}};
  return {d, ToDouble(e < 0 ? Rational(-e) : e) * kRoundUp + 0x1p-1074, {}};
}

// |x|: std::fabs, and Boost's for WideFloat (found by argument lookup).
template <typename Float>
Float Abs(const Float& x) {
  using std::fabs;
  return fabs(x);
}

// The unit roundoff 2^-p of Float (p = 53 for double).
template <typename Float>
double UnitRoundoff() {
  return std::ldexp(1.0, -std::numeric_limits<Float>::digits);
}

// The ConsensusWatch checks on the floating trajectory, each proven for
// every exact state within the bound (see certified.h).
template <typename Engine>
class CertifiedWatch {
 public:
  using Float = EngineNumber<Engine>;

  // `row`: the normal agents' x-hat[0] (ascending agent order) with their
  // bounds.
  CertifiedWatch(const Engine& engine, const Interval& safe, int window,
                 const std::vector<Bounded<Float>>& row)
      : safe_(safe),
        lo_(BoundedOf<Float>(safe.lo)),
        hi_(BoundedOf<Float>(safe.hi)),
        window_(window) {
    const Rational factor = SpeedBoundFactor(engine.scenario());
    speed_factor_lo_ = ToDouble(factor) * kRoundDown;
    agreement_factor_hi_ = std::max(ToDouble(factor) * kRoundUp, 1.0);
    for (int w = 0; w < window; ++w) history_.push_back(row);
  }

  // After each step, with `row` the normal agents' x-hat[k] and their
  // bounds, `known` their exact x-hat[k] where the run knows it (else
  // null; same order), E a bound on every x-hat the window holds and ev on
  // every normal velocity: empty when every check is proven, else why not.
  std::string Observe(const Engine& e, std::vector<Bounded<Float>> row,
                      const std::vector<const Rational*>& known, double E, double ev) {
    const Scenario& s = e.scenario();
    const int64_t k = e.k();
    for (size_t q = 0; q < row.size(); ++q) {
      const Bounded<Float>& x = row[q];
      if (known[q]) {
        // An agent on an end of S (one that kept no neighbour from an end
        // with the extreme velocity lands exactly on it) is decided
        // exactly; the exact path reports one outside.
        if (*known[q] < safe_.lo || safe_.hi < *known[q]) {
          return fmt::format("safety undecided at k = {}", k);
        }
        continue;
      }
      if (!CertainlyAtLeast(x.value, x.error, lo_.value, lo_.error) ||
          !CertainlyAtLeast(hi_.value, hi_.error, x.value, x.error)) {
        return fmt::format("safety undecided at k = {}", k);
      }
    }
    // Monotone: the new x-bar is at most the last one iff every new
    // position is (the rest of the window was in the last one), that is
    // iff each is at most some value of the last window; x-under alike.
    if (k >= 2) {
      for (const Bounded<Float>& x : row) {
        // Between two values of the window, each of its own.
        if (x.alternating && history_.size() >= 2) continue;
        bool below = false, above = false;
        for (size_t r = 0; r < history_.size(); ++r) {
          const std::vector<Bounded<Float>>& old = history_[r];
          // The agent's own displacement from that time, when proven.
          const size_t d = history_.size() - r;
          const StepSign step = d <= x.steps.size() ? x.steps[d - 1] : kUnknown;
          below = below || step == kDown || step == kStill;
          above = above || step == kUp || step == kStill;
          for (const Bounded<Float>& y : old) {
            below = below || CertainlyAtLeast(y.value, y.error, x.value, x.error);
            above = above || CertainlyAtLeast(x.value, x.error, y.value, y.error);
          }
        }
        if (!below || !above) return fmt::format("monotone extremes undecided at k = {}", k);
      }
    }
    history_.push_back(std::move(row));
    if (static_cast<int>(history_.size()) > window_) history_.pop_front();
    const auto [lo, hi] = Extremes();
    // V within [V_d - 2E, V_d + 2E], V_d evaluated with slack.
    const Float v_lo = ((hi - lo) * kRoundDown - 2 * E * kRoundUp) * kRoundDown;
    const Float v_hi = ((hi - lo) * kRoundUp + 2 * E * kRoundUp) * kRoundUp;
    Float speed = 0;
    for (int i = 0; i < s.num_agents(); ++i) {
      if (!s.IsMalicious(i)) speed = std::max(speed, Abs(e.velocity(i)));
    }
    const Float speed_hi = speed == 0 && ev == 0 ? 0 : (speed + ev) * kRoundUp;
    if (speed_hi != 0 && !(speed_hi < speed_factor_lo_ * std::max(v_lo, Float{0}) * kRoundDown)) {
      return fmt::format("speed bound undecided at k = {}", k);
    }
    if (k == 1) eps_lo_ = std::max(v_lo, Float{0}) / 64 * kRoundDown;
    agreed_ = k >= 1 && agreement_factor_hi_ * v_hi * kRoundUp <= eps_lo_;
    return "";
  }
  bool agreed() const { return agreed_; }

 private:
  std::pair<Float, Float> Extremes() const {
    Float lo = history_.front().front().value, hi = lo;
    for (const auto& row : history_) {
      for (const Bounded<Float>& x : row) {
        lo = std::min(lo, x.value);
        hi = std::max(hi, x.value);
      }
    }
    return {lo, hi};
  }

  Interval safe_;
  Bounded<Float> lo_, hi_;
  int window_;
  double speed_factor_lo_ = 0, agreement_factor_hi_ = 0;
  std::deque<std::vector<Bounded<Float>>> history_;
  Float eps_lo_ = 0;
  bool agreed_ = false;
};

bool Adaptive(MaliciousAgent::Strategy strategy) {
  using S = MaliciousAgent::Strategy;
  return strategy == S::kInsideTrim || strategy == S::kTwoFaced || strategy == S::kWorstCase;
}

int64_t DelayOf(const Scenario& s, int j, int i, int64_t k) {
  for (const EdgeDelay& d : s.delays) {
    if (d.edge.from == j && d.edge.to == i) return d.At(k);
  }
  return 0;
}

// The run itself: the floating engine (FastEngine in double,
// LongDoubleEngine in long double, WideEngine in 192 bits) and its bound,
// the adversaries and the engines they read.
template <typename Engine>
class Certifier {
 public:
  using Float = EngineNumber<Engine>;

  explicit Certifier(const Scenario& scenario)
      : s_(scenario),
        scripted_(Scripted(scenario)),
        fast_(scripted_),
        twin_(scripted_),
        twin_bound_(twin_),
        bound_(fast_),
        initial_(scripted_),
        adversaries_(MakeAdversaries(s_)),
        exact_(InitiallyExact()),
        classes_(StartClasses()),
        velocity_error_(s_.num_agents(), bound_.velocity_error()),
        moves_(s_.num_agents()),
        moves_made_(s_.malicious.size()),
        watch_(fast_, s_.tau > 0 ? DelaySafetyInterval(s_) : SafetyInterval(s_),
               static_cast<int>(s_.tau) + 2, Row()) {
    for (const MaliciousAgent& m : s_.malicious) adaptive_ = adaptive_ || Adaptive(m.strategy);
    const Rational damping = 1 - s_.alpha * s_.T;
    damping_ = ToDouble(damping < 0 ? Rational(-damping) : damping) * kRoundUp;
    exact_damping_ = damping;
    exact_gain_ = s_.T - s_.alpha * s_.T * s_.T / 2;
    known_.resize(s_.num_agents());
    for (int i = 0; i < s_.num_agents(); ++i) {
      if (!s_.IsMalicious(i)) known_[i] = Known{s_.x0[i] - s_.delta[i], s_.v0[i]};
    }
    rounding_ = (1 + ToDouble(s_.alpha * s_.T) * kRoundUp) * 16 * UnitRoundoff<Float>();
    alternates_ = s_.alpha * s_.T >= 1 && s_.alpha * s_.T < 2;
    window_ = static_cast<size_t>(s_.tau) + 2;
    exact_rows_ = AllNormalExact() ? window_ : 0;  // the window starts as x-hat[0] repeated
  }

  CertifiedRun Run(int64_t cap) {
    CertifiedRun out;
    while (fast_.k() < cap) {
      std::string why = Step();
      if (why.empty()) {
        // The bound of the speeds is 0 where every normal agent's v is
        // exact, that of V where every x-hat of the window is.
        const bool exact = AllNormalExact();
        exact_rows_ = exact ? exact_rows_ + 1 : 0;
        why = watch_.Observe(fast_, Row(), KnownRow(),
                             exact_rows_ >= window_ ? 0.0 : bound_.position_hat_error(),
                             exact ? 0.0 : bound_.velocity_error());
      }
      out.steps = fast_.k();
      if (!why.empty()) {
        out.undecided = why;
        out.close = !unfit_;
        return out;
      }
      if (watch_.agreed()) {
        out.decided = true;
        return out;
      }
    }
    out.undecided = fmt::format("no proven agreement within {} steps", cap);
    out.close = true;
    return out;
  }

  // Whether every agent of `frozen` is proven to stay exactly at its value
  // at every step 1..steps (see CertifiedFrozen).
  bool Frozen(int64_t steps, const std::vector<std::pair<int, Rational>>& frozen) {
    while (fast_.k() < steps) {
      if (!Step().empty()) return false;
      for (const std::pair<int, Rational>& entry : frozen) {
        const int i = entry.first;
        if (!exact_[i] ||
            FromFloat(fast_.position_hat(i, fast_.k())) + s_.delta[i] != entry.second) {
          return false;
        }
      }
    }
    return true;
  }

  // The attack alone for `steps` steps, whatever the checks say: the
  // moves as a scripted scenario (see ChosenInDoubles).
  Scenario Attack(int64_t steps) {
    while (fast_.k() < steps) {
      const std::string why = Step();
      if (why.find("is not a ") != std::string::npos) break;
    }
    Scenario out = s_;
    for (size_t m = 0; m < out.malicious.size(); ++m) {
      MaliciousAgent scripted;
      scripted.agent = out.malicious[m].agent;
      scripted.positions = moves_made_[m];
      if (scripted.positions.empty()) scripted.positions.push_back(out.x0[scripted.agent]);
      out.malicious[m] = std::move(scripted);
    }
    out.steps = fast_.k();
    return out;
  }

 private:
  // Per agent: whether its double x-hat (at every time so far) and v are
  // its exact ones. At k = 0 for the normal agents whose inputs convert
  // exactly; it stays so while the agent keeps no neighbour and has v = 0,
  // as then u = 0 and the state does not change in either engine. For a
  // malicious agent: whether its x-hat at times <= 0 (what a step may read
  // before its moves) convert exactly; its moves are exact doubles. These
  // agents are where exact ties last (an agent that trims every
  // neighbour stays where it is), which no error bound decides.
  std::vector<char> InitiallyExact() const {
    std::vector<char> out(s_.num_agents(), 0);
    for (int i = 0; i < s_.num_agents(); ++i) {
      bool exact = s_.IsMalicious(i) || FromFloat(fast_.velocity(i)) == s_.v0[i];
      for (int64_t t = -s_.tau; exact && t <= 0; ++t) {
        const Rational x = t == 0 ? s_.x0[i] : s_.HistoryPosition(-t, i);
        exact = FromFloat(fast_.position_hat(i, t)) == x - s_.delta[i];
      }
      out[i] = exact;
    }
    return out;
  }
  // Per agent at k = 0, its class of the normal agents whose exact x-hat[0]
  // and v[0] are equal, or -1 when it is alone in it; all -1 unless the run
  // is synchronous with the kept or degree weights, where an agent's update
  // is a function of its own state and the multiset of values it keeps (the
  // tie rule picks which of equal values is dropped, not what is kept), so
  // that RefineClasses keeps them a step at a time.
  std::vector<int> StartClasses() const {
    const int n = s_.num_agents();
    std::vector<int> out(n, -1);
    if (s_.tau > 0 || s_.IsAsynchronous() || s_.weights == WeightPolicy::kExplicit) return out;
    std::vector<int> size(n, 0);
    for (int i = 0; i < n; ++i) {
      if (s_.IsMalicious(i)) continue;
      out[i] = i;
      for (int j = 0; j < i; ++j) {
        if (!s_.IsMalicious(j) && s_.x0[j] - s_.delta[j] == s_.x0[i] - s_.delta[i] &&
            s_.v0[j] == s_.v0[i]) {
          out[i] = out[j];
          break;
        }
      }
      ++size[out[i]];
    }
    for (int i = 0; i < n; ++i) {
      if (out[i] >= 0 && size[out[i]] < 2) out[i] = -1;
    }
    return out;
  }

  // What a kept sample is known to equal exactly, for RefineClasses: its
  // exact value (bound 0: a malicious move, an exact input), else its
  // sender's class at k, else its sender.
  std::pair<int, Float> KeptKey(const BasicBoundedSample<Float>& sample) const {
    const int n = s_.num_agents();
    if (sample.error == 0) return {2 * n, sample.value};
    if (sample.equal_class >= 0) return {sample.equal_class, Float{0}};
    return {n + sample.agent, Float{0}};
  }

  // The classes at k + 1 from those at k (classes_) and each normal agent's
  // kept samples at k as KeptKey values, sorted (and its in-degree under the
  // degree weights): agents of one class whose kept values are exactly the
  // same multiset have the same u, so the same x-hat and v at k + 1; the
  // others leave it. (Classes that colour refinement of the graph proves
  // stay, as long as their senders' values are known the same way (exact
  // doubles or classes), and so do classes of agents whose neighbourhoods
  // differ while they keep the same values: two agents of one cluster, one
  // keeping a malicious value at 0, the other a normal one at 0.)
  void RefineClasses(const std::vector<std::vector<std::pair<int, Float>>>& kept) {
    const int n = s_.num_agents();
    if (std::all_of(classes_.begin(), classes_.end(), [](int c) { return c < 0; })) return;
    std::map<std::pair<int, std::vector<std::pair<int, Float>>>, int> ids;
    std::vector<int> next(n, -1), size(n, 0);
    for (int i = 0; i < n; ++i) {
      if (classes_[i] < 0) continue;
      next[i] = ids.emplace(std::pair(classes_[i], kept[i]), i).first->second;
      ++size[next[i]];
    }
    for (int i = 0; i < n; ++i) {
      if (next[i] >= 0 && size[next[i]] < 2) next[i] = -1;
    }
    classes_ = std::move(next);
  }

  double ErrorOf(int i) const { return exact_[i] ? 0.0 : bound_.position_hat_error(); }
  bool AllNormalExact() const {
    for (int i = 0; i < s_.num_agents(); ++i) {
      if (!s_.IsMalicious(i) && !exact_[i]) return false;
    }
    return true;
  }
  // The exact x-hat[k] of the normal agents where known_ holds it, else
  // null, in the order of Row().
  std::vector<const Rational*> KnownRow() const {
    std::vector<const Rational*> out;
    for (int i = 0; i < s_.num_agents(); ++i) {
      if (!s_.IsMalicious(i)) out.push_back(known_[i] ? &known_[i]->x : nullptr);
    }
    return out;
  }

  // Keeps agent i's exact state across a step in which it was decoupled
  // (u = -alpha v in the exact engine: it kept no neighbour, or only exact
  // values level with its exact position), where eqn: SecondOrderDynamicsDicrete
  // gives exactly x' = x + (T - alpha T^2/2) v and v' = (1 - alpha T) v;
  // forgets it at the first step it was not, or when its numbers grow past
  // kKnownBits (each step adds a few bits).
  void FollowKnown(int i, bool decoupled) {
    if (!known_[i]) return;
    Known& state = *known_[i];
    if (!decoupled || BitLength(state.x) + BitLength(state.v) > kKnownBits) {
      known_[i].reset();
      return;
    }
    state.x += exact_gain_ * state.v;
    state.v *= exact_damping_;
  }

  // The normal agents' x-hat[k] with their bounds, ascending agent order.
  std::vector<Bounded<Float>> Row() const {
    std::vector<Bounded<Float>> out;
    for (int i = 0; i < s_.num_agents(); ++i) {
      if (!s_.IsMalicious(i)) {
        out.push_back(
            {fast_.position_hat(i, fast_.k()), ErrorOf(i), Displacements(i), Alternating(i)});
      }
    }
    return out;
  }

  // What is proven about x_i[k] - x_i[k-d], d = 1, 2, ...: while agent i
  // kept no neighbour over the steps from k-d, the exact displacement is
  // (T - alpha T^2/2) times the sum of its exact velocities, whose sign the
  // velocities' bounds may decide.
  std::vector<StepSign> Displacements(int i) const {
    std::vector<StepSign> out;
    Float sum = 0, magnitude = 0;
    double error = 0;
    bool still = true;
    for (auto move = moves_[i].rbegin(); move != moves_[i].rend(); ++move) {
      if (!move->decoupled) break;
      still = still && move->still;
      sum += move->v;
      error += move->error;
      magnitude += Abs(move->v);
      // (Read as a double, rounded to nearest, then raised by kRoundUp.)
      const double slack =
          static_cast<double>(error + magnitude * 0x1p-50 * static_cast<double>(out.size() + 1));
      out.push_back(still                                                    ? kStill
                    : CertainlyGreater(sum, slack * kRoundUp, Float{0}, 0.0) ? kUp
                    : CertainlyGreater(Float{0}, 0.0, sum, slack * kRoundUp) ? kDown
                                                                             : kUnknown);
    }
    return out;
  }

  // Whether agent i kept no neighbour in its last two steps (u = -alpha v
  // in both) under 1 <= alpha T < 2, which eqn:alpha_T implies. Then
  // exactly v[k-1] = (1 - alpha T) v[k-2] and x[k] - x[k-1] = a v[k-1],
  // x[k] - x[k-2] = a (2 - alpha T) v[k-2], a = T - alpha T^2/2 > 0: the
  // factors 1 - alpha T <= 0 < 2 - alpha T give the two displacements
  // opposite signs (or the first 0), whatever the sign of v[k-2]. Such an
  // agent's velocity decays by |1 - alpha T| a step until no double or
  // error bound tells its sign (it underflows after about 330 steps at the
  // paper's gains), while its place between its last two positions, all
  // that the monotone extremes need of it, stays proven.
  bool Alternating(int i) const {
    const std::deque<Move>& m = moves_[i];
    return alternates_ && m.size() >= 2 && m[m.size() - 1].decoupled && m[m.size() - 2].decoupled;
  }

  // An adaptive adversary often moves onto a value it will be compared
  // with (a kept-range end at a normal agent's position, the normal
  // extremes), a tie in the engine it reads but, against positions known
  // only within the bound, a near tie no filter decides. Such a move
  // of an adaptive agent is moved off by a margin far above the bound
  // (8 E + 2^-40 (1 + |x|), about 1e-12, E the twin's bound, so that every
  // precision moves alike), to the side that keeps it at the same
  // predicted samplings (adversaries/sampling.h), else at as many, when a
  // side does; the attack then differs from the chosen one by that margin.
  void MoveOffTies(std::vector<Rational>& next) const {
    const std::vector<std::vector<SampleEventOf<double>>> events = PredictSamples(twin_);
    const double E = twin_bound_.position_hat_error();
    for (size_t m = 0; m < next.size(); ++m) {
      const MaliciousAgent& agent = s_.malicious[m];
      if (!Adaptive(agent.strategy) || events[m].empty()) continue;
      const double x = ToDouble(next[m] - s_.delta[agent.agent]);
      const double margin = 8 * E + 0x1p-40 * (1 + std::fabs(x));
      // Whether a value is within `reach` of a value it will be compared with.
      auto near = [&](double value, double reach) {
        for (const SampleEventOf<double>& e : events[m]) {
          if (std::fabs(e.own - value) <= reach) return true;
          for (double y : e.others) {
            if (std::fabs(y - value) <= reach) return true;
          }
        }
        return false;
      };
      if (!near(x, 2 * margin)) continue;
      auto kept = [&](double value) {
        std::vector<bool> out;
        for (const SampleEventOf<double>& e : events[m]) out.push_back(Kept(e, agent.agent, value));
        return out;
      };
      // Kept by the same targets, else by as many.
      const std::vector<bool> wanted = kept(x);
      std::optional<double> best;
      for (double side : {-1.0, 1.0}) {
        const double moved = x + side * 4 * margin;
        const std::vector<bool> now = kept(moved);
        if (near(moved, 2 * margin) || std::count(now.begin(), now.end(), true) <
                                           std::count(wanted.begin(), wanted.end(), true)) {
          continue;
        }
        if (now == wanted) {
          best = moved;
          break;
        }
        if (!best) best = moved;
      }
      if (best) next[m] = FromDouble(*best) + s_.delta[agent.agent];
    }
  }

  // The adversaries' moves for the step from k, rounded to doubles and set
  // as the malicious targets; then the step, and the check of every
  // trimming decision it made. Returns why the step is undecided, or empty.
  std::string Step() {
    const int64_t k = fast_.k();
    std::vector<Rational> next;
    for (const MaliciousAgent& m : s_.malicious) {
      next.push_back(FromFloat(fast_.position_hat(m.agent, k)) + s_.delta[m.agent]);
    }
    for (const auto& adversary : adversaries_) {
      if (!adaptive_) {
        adversary->Choose(initial_, next);
        continue;
      }
      // The adaptive ones choose in doubles from the twin; the others'
      // moves (which read nothing of the state) stay exact.
      std::vector<double> in_doubles;
      for (const Rational& x : next) in_doubles.push_back(ToDouble(x));
      if (!adversary->ChooseInDoubles(twin_, in_doubles)) {
        adversary->Choose(initial_, next);
        continue;
      }
      for (size_t m = 0; m < next.size(); ++m) {
        if (Adaptive(s_.malicious[m].strategy)) next[m] = FromDouble(in_doubles[m]);
      }
    }
    if (adaptive_) MoveOffTies(next);
    for (size_t m = 0; m < next.size(); ++m) {
      const int agent = s_.malicious[m].agent;
      if (!Adaptive(s_.malicious[m].strategy) && FromDouble(ToDouble(next[m])) != next[m]) {
        unfit_ = true;
        return fmt::format("malicious agent {}'s move at k = {} is not a double", agent + 1, k);
      }
      // x-hat_m as a double, for the twin and (exactly) the engine.
      const Rational hat = FromDouble(ToDouble(next[m])) - s_.delta[agent];
      const double target = ToDouble(hat);
      if (FromDouble(target) != hat) {
        unfit_ = true;
        return fmt::format("malicious agent {}'s move at k = {} is not a double", agent + 1, k);
      }
      fast_.SetMaliciousTarget(static_cast<int>(m), static_cast<Float>(target));
      if (adaptive_) twin_.SetMaliciousTarget(static_cast<int>(m), target);
      moves_made_[m].push_back(hat + s_.delta[agent]);
    }
    const int n = s_.num_agents();
    std::vector<double> error(n);
    std::vector<Float> own(n), speed(n);
    for (int j = 0; j < n; ++j) {
      error[j] = s_.IsMalicious(j) ? bound_.sample_error(j) : ErrorOf(j);
      own[j] = fast_.position_hat(j, k);
      speed[j] = fast_.velocity(j);
    }
    try {
      bound_.Step(fast_);
      if (adaptive_) twin_bound_.Step(twin_);
    } catch (const std::overflow_error& e) {
      unfit_ = true;
      return e.what();
    }
    const int trim = s_.f;
    std::vector<BasicBoundedSample<Float>> samples;
    // Per agent: whether it updated and every sample it kept is exact and
    // equal to its own exact position, so that its neighbour term is exactly
    // 0 in both engines.
    std::vector<char> level(n, 0);
    std::vector<std::vector<std::pair<int, Float>>> kept_keys(n);
    for (int i = 0; i < n; ++i) {
      if (s_.IsMalicious(i) || !fast_.updated_last_step(i)) continue;
      samples.clear();
      for (int j : s_.graph.in_neighbours(i)) {
        const int64_t t = k - DelayOf(s_, j, i, k);
        // A malicious value read from k >= 1 on is a move, an exact double.
        const double e = s_.IsMalicious(j) && (t >= 1 || exact_[j]) ? 0.0 : error[j];
        samples.push_back({j, fast_.position_hat(j, t), e, t == k ? classes_[j] : -1});
      }
      const std::optional<std::vector<int>> ignored =
          CertainIgnoredOf(own[i], error[i], samples, trim, classes_[i]);
      if (!ignored) return fmt::format("agent {}'s trimming at k = {} is a near tie", i + 1, k);
      if (*ignored != fast_.ignored(i)) {
        return fmt::format("agent {}'s trimming at k = {} is not the exact one", i + 1, k);
      }
      level[i] = error[i] == 0;
      for (const BasicBoundedSample<Float>& sample : samples) {
        const bool kept = !std::binary_search(ignored->begin(), ignored->end(), sample.agent);
        if (kept && (sample.error != 0 || sample.value != own[i])) level[i] = 0;
        if (kept) kept_keys[i].push_back(KeptKey(sample));
      }
      if (s_.weights == WeightPolicy::kDegree) {
        kept_keys[i].push_back({-1, static_cast<Float>(s_.graph.in_degree(i))});
      }
      std::sort(kept_keys[i].begin(), kept_keys[i].end());
    }
    RefineClasses(kept_keys);
    // An agent that kept no neighbour, or only exact values equal to its
    // own exact position, moved by u = -alpha v in both engines: exactly x' - x = (T - alpha T^2/2)
    // v and v' = (1 - alpha T) v, so the sign of its exact step is that of v (T - alpha T^2/2 > 0
    // under eqn:alpha_T), and the error of v contracts by |1 - alpha T| plus the step's rounding
    // (four operations on v, each within 2^-53, and the conversions of T and alpha).
    for (int i = 0; i < n; ++i) {
      if (s_.IsMalicious(i)) continue;
      // An exact agent at rest that kept only exact samples level with it
      // stays where it is in the exact engine (u = 0); when the double
      // engine kept it there too, both agree exactly, as if it kept none.
      const bool unmoved = exact_[i] && speed[i] == 0 && fast_.velocity(i) == 0 &&
                           fast_.position_hat(i, k + 1) == own[i];
      const bool decoupled = fast_.used(i).empty() || (unmoved && level[i]);
      // Kept nothing, or only exact values level with its exact position:
      // the neighbour term is exactly 0, u = -alpha v, whatever v.
      FollowKnown(i, fast_.used(i).empty() || level[i]);
      exact_[i] = unmoved && decoupled;
      const double ev = velocity_error_[i];
      moves_[i].push_back({speed[i], ev, decoupled, static_cast<bool>(exact_[i])});
      if (moves_[i].size() > window_) moves_[i].pop_front();
      velocity_error_[i] = bound_.velocity_error();
      if (decoupled) {
        // (+ 2^-1072: below the normal range each rounding is up to
        // 2^-1075 absolute, not relative.)
        // (Read as a double, rounded to nearest, then raised by kRoundUp.)
        const double recurrence = static_cast<double>(damping_ * ev + Abs(speed[i]) * rounding_);
        velocity_error_[i] = std::min(velocity_error_[i], recurrence * kRoundUp + 0x1p-1072);
      }
    }
    return "";
  }

  const Scenario& s_;
  Scenario scripted_;
  Engine fast_;
  // The adaptive adversaries' view: the naive double engine stepped with
  // the same moves (synchronous only, see Certifiable), each of its
  // positions within its own forward error bound of the exact one, as the
  // fast engine's are. The same in every precision, with its own bound
  // for MoveOffTies, so that the finer runs certify the attack the double
  // run chose.
  NaiveEngine twin_;
  BasicForwardErrorBound<NaiveEngine> twin_bound_;
  BasicForwardErrorBound<Engine> bound_;
  ExactEngine initial_;
  std::vector<std::unique_ptr<Adversary>> adversaries_;
  std::vector<char> exact_;
  std::vector<int> classes_;  // per agent at k (StartClasses, RefineClasses)
  // Per normal agent at k: a bound on |v - exact v| (at most the global
  // one), and what is proven about its last step.
  std::vector<double> velocity_error_;
  // Per normal agent, its last tau + 2 steps, oldest first: v and its bound
  // at the start, whether it kept no neighbour, whether it stayed exactly.
  struct Move {
    Float v = 0;
    double error = 0;
    bool decoupled = false, still = false;
  };
  std::vector<std::deque<Move>> moves_;
  std::vector<std::vector<Rational>> moves_made_;  // per malicious index, x_m[1..k]
  size_t window_ = 0;
  size_t exact_rows_ = 0;              // the last rows of the window with every normal agent exact
  double damping_ = 0, rounding_ = 0;  // |1 - alpha T| and the rounding of v' per |v|, bounds
  // Per normal agent, its exact x-hat and v while every step since k = 0
  // was decoupled (FollowKnown); what the safety check reads first.
  struct Known {
    Rational x, v;
  };
  static constexpr size_t kKnownBits = 4096;
  std::vector<std::optional<Known>> known_;
  Rational exact_gain_, exact_damping_;  // T - alpha T^2/2, 1 - alpha T
  bool adaptive_ = false;
  bool alternates_ = false;  // 1 <= alpha T < 2 (see Alternating)
  bool unfit_ = false;       // undecided for a reason no precision removes
  CertifiedWatch<Engine> watch_;
};

}  // namespace

namespace {

template <typename Float>
std::optional<std::vector<int>> CertainIgnoredOf(
    Float own, double own_error, const std::vector<BasicBoundedSample<Float>>& samples, int trim,
    int own_class) {
  const size_t t = static_cast<size_t>(std::max(trim, 0));
  // Each sample's side: r > 0 (upper), r < 0 (lower), r = 0 (both), each
  // proven; a sample whose sign the bounds leave open is tried on each
  // (kOpenSides of them at most), and the decision stands only when every
  // try gives it.
  enum Side { kUpper, kLower, kBoth };
  constexpr size_t kOpenSides = 3;
  std::vector<Side> side_of(samples.size());
  std::vector<size_t> open;
  for (size_t q = 0; q < samples.size(); ++q) {
    const BasicBoundedSample<Float>& x = samples[q];
    const bool exact_tie = (x.error == 0 && own_error == 0 && x.value == own) ||
                           (x.equal_class >= 0 && x.equal_class == own_class);
    if (exact_tie) {
      side_of[q] = kBoth;
    } else if (CertainlyGreater(x.value, x.error, own, own_error)) {
      side_of[q] = kUpper;
    } else if (CertainlyGreater(own, own_error, x.value, x.error)) {
      side_of[q] = kLower;
    } else {
      if (open.size() == kOpenSides) return std::nullopt;
      open.push_back(q);
    }
  }
  // Whether sample a goes before sample b on a side (the larger first on the
  // upper side, the smaller on the lower; equal values in list order), for
  // every exact value within the bounds.
  auto before = [&](size_t a, size_t b, int side) {
    const BasicBoundedSample<Float>&x = samples[a], &y = samples[b];
    if ((x.error == 0 && y.error == 0 && x.value == y.value) ||
        (x.equal_class >= 0 && x.equal_class == y.equal_class)) {
      return a < b;
    }
    return side > 0 ? CertainlyGreater(x.value, x.error, y.value, y.error)
                    : CertainlyGreater(y.value, y.error, x.value, x.error);
  };
  // The dropped samples for the sides in side_of, if the bounds decide them.
  auto dropped_for_sides = [&]() -> std::optional<std::vector<bool>> {
    std::vector<size_t> upper, lower;
    for (size_t q = 0; q < samples.size(); ++q) {
      if (side_of[q] != kLower) upper.push_back(q);
      if (side_of[q] != kUpper) lower.push_back(q);
    }
    std::vector<bool> ignored(samples.size(), false);
    // (Named copies, not structured bindings: the sort's lambda captures
    // the side, which clang 14 refuses for a binding.)
    for (const auto& entry : {std::pair{1, &upper}, std::pair{-1, &lower}}) {
      const int side = entry.first;
      std::vector<size_t>& l = *entry.second;
      std::stable_sort(l.begin(), l.end(), [&](size_t a, size_t b) {
        return side > 0 ? samples[a].value > samples[b].value : samples[a].value < samples[b].value;
      });
      const size_t dropped = std::min(t, l.size());
      for (size_t a = 0; a < dropped; ++a) {
        for (size_t b = dropped; b < l.size(); ++b) {
          if (!before(l[a], l[b], side)) return std::nullopt;
        }
        ignored[l[a]] = true;
      }
    }
    return ignored;
  };
  std::optional<std::vector<bool>> ignored;
  size_t tries = 1;
  for (size_t q = 0; q < open.size(); ++q) tries *= 3;
  for (size_t code = 0; code < tries; ++code) {
    for (size_t q = 0, rest = code; q < open.size(); ++q, rest /= 3) {
      side_of[open[q]] = static_cast<Side>(rest % 3);
    }
    const std::optional<std::vector<bool>> here = dropped_for_sides();
    if (!here || (ignored && *here != *ignored)) return std::nullopt;
    ignored = here;
  }
  std::vector<int> out;
  for (size_t q = 0; q < samples.size(); ++q) {
    if ((*ignored)[q]) out.push_back(samples[q].agent);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::optional<std::vector<int>> CertainIgnored(double own, double own_error,
                                               const std::vector<BoundedSample>& samples, int trim,
                                               int own_class) {
  return CertainIgnoredOf(own, own_error, samples, trim, own_class);
}

bool Certifiable(const Scenario& s) {
  using S = MaliciousAgent::Strategy;
  if (s.algorithm != Algorithm::kDpMsr || !s.edge_sets.empty()) return false;
  const bool asynchronous = s.IsAsynchronous() || s.tau > 0;
  for (const MaliciousAgent& m : s.malicious) {
    if (!m.omit_times.empty() || m.adversarial_timing) return false;
    if (m.strategy != S::kConstant && m.strategy != S::kNecessity && m.strategy != S::kRandom &&
        !Adaptive(m.strategy)) {
      return false;
    }
    if (asynchronous && Adaptive(m.strategy)) return false;
  }
  return true;
}

namespace {

// f(certifier) on the Certifier of `scenario` in `precision`.
template <typename F>
auto WithCertifier(const Scenario& scenario, Precision precision, F f) {
  switch (precision) {
    case Precision::kLongDouble: {
      Certifier<LongDoubleEngine> certifier(scenario);
      return f(certifier);
    }
    case Precision::kWide: {
      Certifier<WideEngine> certifier(scenario);
      return f(certifier);
    }
    case Precision::kDouble:
      break;
  }
  Certifier<FastEngine> certifier(scenario);
  return f(certifier);
}

}  // namespace

CertifiedRun RunCertified(const Scenario& scenario, int64_t cap, Precision precision) {
  if (!Certifiable(scenario)) return {.decided = false, .steps = 0, .undecided = "not handled"};
  try {
    return WithCertifier(scenario, precision, [&](auto& certifier) { return certifier.Run(cap); });
  } catch (const std::invalid_argument& e) {
    // No forward error bound (eqn:alpha_T violated) or no speed bound.
    return {.decided = false, .steps = 0, .undecided = e.what()};
  }
}

bool CertifiedFrozen(const Scenario& scenario, int64_t steps,
                     const std::vector<std::pair<int, Rational>>& frozen) {
  if (!Certifiable(scenario)) return false;
  try {
    Certifier<FastEngine> certifier(scenario);
    return certifier.Frozen(steps, frozen);
  } catch (const std::invalid_argument&) {
    return false;
  }
}

Scenario ChosenInDoubles(const Scenario& scenario, int64_t steps, Precision precision) {
  if (!Certifiable(scenario)) throw std::invalid_argument("ChosenInDoubles: not handled");
  return WithCertifier(scenario, precision,
                       [&](auto& certifier) { return certifier.Attack(steps); });
}

}  // namespace dpmsr
