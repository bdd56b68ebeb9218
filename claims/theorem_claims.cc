// The theorems and corollaries: Theorems `NecSufSynch` and
// `Theorem: DelaySuf` verified over whole graph families by the
// verification library (every graph's class decided exactly, every malicious
// set against every adversary; docs/verification.md), the safety intervals
// from the same runs, Corollary `cor:Synch` as printed and from time 1,
// Proposition `Prop: Asynch2frobust` run as its proof describes, and the
// f-local, time-varying and omissive variants run to agreement
// (RunToAgreement) against the adversary library.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/measures.h"
#include "adversaries/proposition_attack.h"
#include "claims/claim_checks.h"
#include "claims/recorded_runs.h"
#include "claims/small_graphs.h"
#include "model/random.h"
#include "model/scenario_json.h"
#include "reference/exact_engine.h"
#include "reference/safety_interval.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/removal.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

FamilyRun Verify(std::string family, std::vector<Digraph> graphs, bool asynchronous,
                 const VerifyOptions& options) {
  FamilyRun run;
  run.family = std::move(family);
  run.graphs = std::move(graphs);
  const auto start = std::chrono::steady_clock::now();
  for (const Digraph& g : run.graphs)
    run.verdicts.push_back(asynchronous ? VerifyAsynchronous(g, options)
                                        : VerifySynchronous(g, options));
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// Synchronous, f = 1: every digraph on 4 agents; full: and every graph on 5
// agents.
const std::vector<FamilyRun>& SynchronousRuns(ClaimContext& context) {
  auto& runs = context.families().synchronous;
  if (!runs) {
    runs.emplace();
    const VerifyOptions o;
    runs->push_back(Verify("every digraph on 4 agents", AllDigraphs(4), false, o));
    if (context.full()) runs->push_back(Verify("every graph on 5 agents", AllGraphs(5), false, o));
  }
  return *runs;
}

// Asynchronous, f = 1: every digraph on 4 agents (none is 3-robust) and the
// 3-robust digraphs on 5 agents (quick: K5 alone), tau = 1 (full: 1..3).
const std::vector<FamilyRun>& AsynchronousRuns(ClaimContext& context) {
  auto& runs = context.families().asynchronous;
  if (!runs) {
    runs.emplace();
    VerifyOptions o;
    o.tau_max = context.full() ? 3 : 1;
    runs->push_back(Verify("every digraph on 4 agents", AllDigraphs(4), true, o));
    if (context.full()) {
      runs->push_back(
          Verify("every 3-robust digraph on 5 agents", ThreeRobustDigraphsOnFive(), true, o));
    } else {
      runs->push_back(Verify("the complete graph on 5 agents", {CompleteGraph(5)}, true, o));
    }
  }
  return *runs;
}

// The verdicts of one class over the runs: how many graphs and runs, and
// the first violation as a counterexample file; then the recorded runs of
// the same theorem (claims/recorded_runs.h) over the class, whose first
// violation refutes as well.
ClaimResult OverClass(ClaimContext& context, const std::vector<FamilyRun>& runs,
                      const std::vector<GraphClass>& classes, const std::string& label,
                      const std::string& what, const std::string& theorem, bool asynchronous) {
  int graphs = 0, checks = 0;
  double seconds = 0;
  std::vector<std::string> families, without;
  for (const FamilyRun& run : runs) {
    seconds += run.seconds;
    int concerned = 0;
    for (size_t i = 0; i < run.graphs.size(); ++i) {
      const GraphVerdict& v = run.verdicts[i];
      if (std::find(classes.begin(), classes.end(), v.graph_class) == classes.end()) continue;
      ++graphs;
      ++concerned;
      checks += v.checks;
      if (!v.holds) {
        ClaimResult r = Result(ClaimStatus::kRefuted, fmt::format("{} fails on a graph of {}: {}.",
                                                                  what, run.family, v.violation));
        r.files.push_back(context.Write("evidence/" + Slug(label) + "-graph.edgelist",
                                        ToEdgeList(run.graphs[i])));
        if (v.counterexample)
          r.files.push_back(
              context.Write("evidence/" + Slug(label) + ".json", ToJson(*v.counterexample)));
        return r;
      }
    }
    if (concerned > 0) {
      families.push_back(
          fmt::format("{} ({} of its {} graphs)", run.family, concerned, run.graphs.size()));
    } else {
      without.push_back(fmt::format("{} ({} graphs)", run.family, run.graphs.size()));
    }
  }
  if (graphs == 0)
    return Result(ClaimStatus::kNotCheckable,
                  fmt::format("No graph of {} meets the condition.", fmt::join(without, ", ")));
  const RecordedPart recorded = OverRecorded(RecordedRuns(), asynchronous, classes);
  if (recorded.violation)
    return Result(ClaimStatus::kRefuted,
                  fmt::format("{} fails in a recorded run of `dpmsr verify` on {}.", what,
                              *recorded.violation));
  ClaimResult r = Result(
      ClaimStatus::kReproduced,
      fmt::format("{} holds on every one of the {} graphs that meet the condition, of {}, f = 1 "
                  "({}; {} runs, {:.0f} s){}.",
                  what, graphs, fmt::join(families, " and "), theorem, checks, seconds,
                  without.empty()
                      ? ""
                      : fmt::format("; no graph of {} meets it", fmt::join(without, " or "))));
  if (recorded.graphs > 0)
    r.evidence += fmt::format(
        " The recorded runs of `dpmsr verify` (not rerun here; their checks in "
        "docs/verification.md, \"Results\", their outputs' SHA-256 in "
        "claims/recorded_runs.json) check it on {} more graphs (a graph counted once per f), "
        "with no violation: {}.",
        recorded.graphs, fmt::join(recorded.families, "; "));
  r.values["graphs"] = std::to_string(graphs);
  r.values["runs"] = std::to_string(checks);
  r.values["recorded graphs"] = std::to_string(recorded.graphs);
  return r;
}

const std::string kSyncRuns =
    "every malicious set of one agent against every adversary of the library (constant 0 and "
    "10, random, inside-trim up and down, two-faced, worst-case spread), S, the monotone "
    "extremes, the speed bound and agreement to V(1)/64 within 3000 steps checked at every "
    "step; graphs not (2,2)-robust: the necessity attack of the proof kept its two groups at a "
    "and b exactly for 400 steps";

std::string AsyncRuns(const ClaimContext& context) {
  return fmt::format(
      "tau = {}; 3-robust graphs: every malicious set against every adversary under a "
      "staggered and a delayed schedule plus the worst-case search choosing update times and "
      "delays, S_tau, the windowed monotone extremes, the speed bound and agreement checked; "
      "graphs not (2,2)-robust: the necessity attack",
      context.full() ? "1..3" : "1");
}

// "(1,2), (2,3), ..." one-based.
std::string EdgeText(const Digraph& g) {
  std::vector<std::string> parts;
  for (const Edge& e : g.edges()) parts.push_back(fmt::format("({},{})", e.from + 1, e.to + 1));
  return fmt::format("{}", fmt::join(parts, ", "));
}

// The first graph of the runs whose verdict `pick` accepts, with its
// family's name; nullptr when none does.
const Digraph* FindGraph(const std::vector<FamilyRun>& runs,
                         const std::function<bool(const Digraph&, const GraphVerdict&)>& pick,
                         std::string* family) {
  for (const FamilyRun& run : runs) {
    for (size_t i = 0; i < run.graphs.size(); ++i) {
      if (pick(run.graphs[i], run.verdicts[i])) {
        *family = run.family;
        return &run.graphs[i];
      }
    }
  }
  return nullptr;
}

// A control over the verdicts of the family runs: refuted when `pick` finds
// a graph, whose description `found` gives.
Control VerdictControl(const std::vector<FamilyRun>& runs, std::string statement,
                       const std::function<bool(const Digraph&, const GraphVerdict&)>& pick,
                       const std::string& found, const std::string& none) {
  std::string family;
  const Digraph* g = FindGraph(runs, pick, &family);
  Control c{std::move(statement), true, g != nullptr, ""};
  c.evidence = g ? fmt::format("A graph of {} (edges {}) {}.", family, EdgeText(*g), found)
                 : fmt::format("No graph of the runs {}.", none);
  return c;
}

// Corollary `cor:Synch`'s scenario: the normal agents of the complete graph
// on 4 agents start at one position with velocities 1, 0, -1, agent 4
// constant at 0: V(0) = 0 read as the spread of x-hat^N[0].
Scenario CorollaryScenario(int64_t steps) {
  Scenario s = AttackScenario(CompleteGraph(4), 1, MaliciousModel::kFTotal, steps, 1);
  s.x0 = {Rational(0), Rational(0), Rational(0), Rational(0)};
  s.v0 = {Rational(1), Rational(0), Rational(-1), Rational(0)};
  MaliciousAgent m;
  m.agent = 3;
  m.strategy = MaliciousAgent::Strategy::kPositions;
  m.positions = {Rational(0)};
  s.malicious = {m};
  return s;
}

// The control and the margin of a safety interval, on the corollary's
// scenario (staggered with tau = 1 when `delayed`): the interval without its
// velocity term, [min x-hat^N[0], max x-hat^N[0]] = [0, 0], is left at k = 1,
// while S (or S_tau) = [-c, c], c = T - alpha T^2/2, holds; how close the
// normal agents come to its ends in 40 steps is the margin.
void SafetyControlAndMargin(bool delayed, ClaimResult& r) {
  Scenario s = CorollaryScenario(40);
  if (delayed) StaggerUpdates(s, 1);
  const Interval safe = delayed ? DelaySafetyInterval(s) : SafetyInterval(s);
  ExactEngine e(s);
  std::string left;
  Rational lo = 0, hi = 0;
  bool inside = true;
  while (e.k() < s.steps) {
    e.Step();
    for (int i = 0; i < 3; ++i) {
      const Rational x = e.position_hat(i, e.k());
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      inside = inside && safe.Contains(x);
      if (left.empty() && x != 0)
        left = fmt::format("agent {} is at {} at k = {}", i + 1, FormatSignificant(x, 6), e.k());
    }
  }
  const std::string name = delayed ? "S_tau" : "S";
  r.control = Control{
      fmt::format("The normal agents stay in [min x-hat^N[0], max x-hat^N[0]] ({} without its "
                  "velocity term)",
                  name),
      true, !left.empty(),
      fmt::format("K4, f = 1, agent 4 constant{}, the normal agents at 0 with velocities 1, 0, "
                  "-1: the interval is [0, 0] and {}; {} = [{}, {}] {}.",
                  delayed ? ", staggered updates with tau = 1" : "",
                  left.empty() ? "nobody leaves it" : left, name, FormatSignificant(safe.lo, 6),
                  FormatSignificant(safe.hi, 6), inside ? "holds" : "is left too")};
  const bool attained = hi == safe.hi && lo == safe.lo;
  r.margins.push_back(
      {fmt::format("the normal positions over 40 steps of that run (the velocity term's "
                   "tightness)"),
       fmt::format("{} = [{}, {}]", name, FormatSignificant(safe.lo, 6),
                   FormatSignificant(safe.hi, 6)),
       fmt::format("[{}, {}]{}", FormatSignificant(lo, 6), FormatSignificant(hi, 6),
                   attained ? ": both ends attained exactly" : ""),
       false, attained ? "the bound, attained" : ""});
}

// The runs of Corollary `cor:Synch` from time 1, once per context: Fig. 1
// and every (2,2)-robust digraph on 4 agents, every malicious agent, every
// adversary (quick: but the worst-case search), 1 + 4 n_N steps.
const RateTally& Rates(ClaimContext& context) {
  std::optional<RateTally>& cached = context.families().rates;
  if (cached) return *cached;
  RateTally t;
  std::vector<Digraph> graphs = {Fig1Graph()};
  for (const Digraph& g : AllDigraphs(4)) {
    if (IsRobust(g, 2, 2)) graphs.push_back(g);
  }
  t.graphs = static_cast<int>(graphs.size());
  for (size_t gi = 0; gi < graphs.size(); ++gi) {
    const Digraph& g = graphs[gi];
    for (int m = 0; m < g.num_agents(); ++m) {
      for (const NamedAdversary& a : Adversaries()) {
        if (a.strategy.strategy == MaliciousAgent::Strategy::kWorstCase && !context.full())
          continue;
        const int n_normal = g.num_agents() - 1;
        Scenario s = AttackScenario(g, 1, MaliciousModel::kFTotal, 1 + 4 * n_normal, 7 + m);
        SetMalicious(s, {m}, a.strategy);
        const Rational beta = BetaLowerBound(s);
        Rational power = 1;
        for (int i = 0; i < n_normal; ++i) power *= beta;
        AttackRun run(s);
        ExtremesWindow w(2);
        w.Push(NormalPositions(run.engine()));
        run.Step();
        w.Push(NormalPositions(run.engine()));
        std::vector<Rational> v = {w.V()};
        for (int j = 1; j <= 4; ++j) {
          for (int q = 0; q < n_normal; ++q) {
            run.Step();
            w.Push(NormalPositions(run.engine()));
          }
          v.push_back(w.V());
        }
        t.names.push_back(fmt::format("{}{}, malicious agent {}", gi == 0 ? "Fig. 1" : "graph ",
                                      gi == 0 ? "" : std::to_string(gi), m + 1));
        t.factor.push_back(1 - power);
        t.v.push_back(std::move(v));
        t.frozen.push_back(run.Frozen());
      }
    }
  }
  cached = std::move(t);
  return *cached;
}

// The first run of the tally where V(1 + j n_N) > factor(run)^j V(1), as
// "NAME: V(1 + j n_N) = A > B", and its index; empty when none.
std::string FirstAbove(const RateTally& t, const std::function<Rational(size_t)>& factor,
                       size_t* index) {
  for (size_t r = 0; r < t.v.size(); ++r) {
    Rational bound = t.v[r][0];
    for (size_t j = 1; j < t.v[r].size(); ++j) {
      bound *= factor(r);
      if (t.v[r][j] > bound) {
        *index = r;
        return fmt::format("{}: V(1 + {} n_N) = {} > {}", t.names[r], j,
                           FormatSignificant(t.v[r][j], 6), FormatSignificant(bound, 6));
      }
    }
  }
  return "";
}

// The contractions V(1 + j n_N) / V(1 + (j-1) n_N) observed over the tally
// (blocks that start at V = 0 have none), sorted.
std::vector<Rational> Contractions(const RateTally& t) {
  std::vector<Rational> out;
  for (const std::vector<Rational>& v : t.v) {
    for (size_t j = 1; j < v.size(); ++j) {
      if (v[j - 1] > 0) out.push_back(v[j] / v[j - 1]);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The margin of the rate: the worst observed contraction per block against
// 1 - beta^{n_N}, weak when the bound's exponent ln(1/factor) is more than
// 1000 times smaller than the observed one; and the control, the rate at the
// median observed contraction, which the slower runs refute.
void RateMarginAndControl(const RateTally& t, ClaimResult& r) {
  const std::vector<Rational> c = Contractions(t);
  Rational loosest = t.factor.front(), tightest = t.factor.front();
  for (const Rational& f : t.factor) {
    loosest = std::max(loosest, f);
    tightest = std::min(tightest, f);
  }
  if (c.empty()) {
    r.no_control = "every run agreed exactly within one block, so no contraction was observed";
    return;
  }
  const Rational worst = c.back(), median = c[c.size() / 2];
  const double exponent_bound = -std::log(ToDouble(tightest));
  const double exponent_seen = worst > 0 ? -std::log(ToDouble(worst)) : INFINITY;
  const bool weak = exponent_seen > 1000 * exponent_bound;
  r.margins.push_back(
      {"contraction of V per block of n_N steps, from time 1",
       fmt::format("1 - beta^{{n_N}} in [{}, {}] (beta the proof's lower bound per run)",
                   FormatSignificant(tightest, 8), FormatSignificant(loosest, 8)),
       fmt::format("worst {}, median {}, best {} over {} blocks of {} runs",
                   FormatSignificant(worst, 4), FormatSignificant(median, 4),
                   FormatSignificant(c.front(), 4), c.size(), t.v.size()),
       weak,
       fmt::format("V(1 + j n_N) <= {}^j V(1) on every run (ln of the bound's factor {:.3g}, of "
                   "the worst observed {:.3g})",
                   FormatSignificant(worst, 4), -exponent_bound, -exponent_seen)});
  size_t index = 0;
  const std::string above = FirstAbove(
      t, [&](size_t) { return median; }, &index);
  r.control = Control{fmt::format("V(1 + j n_N) <= rho^j V(1) with rho = {}, the median observed "
                                  "contraction",
                                  FormatSignificant(median, 4)),
                      true, !above.empty(),
                      above.empty() ? "Every run contracts at least that fast." : above + "."};
}

// Corollary `cor:Synch` (exponential convergence): its statement checked by
// the rate from time 1 and by the theorem's runs; the proof's inequality
// from time 0 fails.
ClaimResult Corollary(ClaimContext& context) {
  const RateTally& t = Rates(context);
  size_t index = 0;
  const std::string above = FirstAbove(
      t, [&](size_t r) { return t.factor[r]; }, &index);
  const Scenario s = CorollaryScenario(3);
  AttackRun run(s);
  ExtremesWindow w(2);
  w.Push(NormalPositions(run.engine()));
  const Rational v0 = w.V();
  while (run.engine().k() < 3) {
    run.Step();
    w.Push(NormalPositions(run.engine()));
  }
  ClaimResult r;
  r.values["V(0)"] = FormatExact(v0);
  r.values["V(n_N)"] = FormatExact(w.V());
  r.files.push_back(
      context.Write("evidence/cor-synch-initial-velocities.json", ToJson(run.Frozen())));
  if (!above.empty()) {
    r.status = ClaimStatus::kRefuted;
    r.evidence = fmt::format("The rate from time 1 fails: {}.", above);
    r.files.push_back(
        context.Write("evidence/cor-synch-from-time-1.json", ToJson(t.frozen[index])));
    return r;
  }
  const bool step_fails = v0 == 0 && w.V() > 0;
  r.status = step_fails ? ClaimStatus::kProofStepFails : ClaimStatus::kReproduced;
  r.evidence = fmt::format(
      "The statement, resilient consensus with an exponential convergence rate under the "
      "assumptions of Theorem `NecSufSynch`, holds on every check: the theorem's runs agree "
      "(claim `NecSufSynch (sufficiency)`), and V(1 + j n_N) <= (1 - beta^{{n_N}})^j V(1) holds "
      "on {} runs (Fig. 1 and the (2,2)-robust digraphs on 4 agents, every malicious agent and "
      "adversary{}; claim `cor:Synch (from time 1)`), an exponential rate.{}",
      t.v.size(), context.full() ? "" : " but the worst-case search",
      step_fails ? " What fails is an inequality of the proof, counted from time 0." : "");
  if (step_fails) {
    r.failed_step = fmt::format(
        "\"we have V(n_N) <= (1 - beta^{{n_N}} eta) V(0). By repeating this argument, ... "
        "V(k n_N) <= (1 - beta^{{n_N}} eta)^k V(0)\". x-bar[k] and x-under[k] "
        "(`eqn: SecondOrderVariables`) need x-hat^N[k-1] and are defined for k >= 1; read at 0 "
        "as the extremes of x-hat^N[0], the inequality fails: with the normal agents at one "
        "position and nonzero velocities (K4, agent 4 constant), V(0) = 0 but V(n_N) = V(3) = "
        "{}, whatever beta and eta. The proof assumes the positions stay in [x-under[0], "
        "x-bar[0]], which the velocity term of S contradicts at k = 1. Counted from time 1 the "
        "step holds on every run (claim `cor:Synch (from time 1)`).",
        FormatSignificant(w.V(), 6));
    r.readings = {
        {"the step counted from time 1, where `eqn: SecondOrderVariables` defines V", true,
         fmt::format("V(1 + j n_N) <= (1 - beta^{{n_N}})^j V(1) on all {} runs", t.v.size())},
        {"the step from time 0, x-bar[0] and x-under[0] read as the extremes of x-hat^N[0]", false,
         fmt::format("V(0) = 0 < V(3) = {} (file cor-synch-initial-velocities.json)",
                     FormatSignificant(w.V(), 6))}};
    r.hypotheses = {
        {"the graph is (f+1,f+1)-robust", "K4 is (2,2)-robust (Lemma (v), decided exactly)"},
        {"f-total malicious model", "f = 1, one malicious agent (agent 4, constant at 0)"},
        {"T and alpha satisfy `eqn:alpha_T`",
         "T = 0.3, alpha = 3.67, those of the paper's example"},
        {"the control law and DP-MSR",
         "the exact engine's step (Lemma `lemmapositionupdates` "
         "checked on it)"},
        {"initial states",
         "arbitrary in the theorem; here x-hat^N[0] = (0, 0, 0), "
         "v^N[0] = (1, 0, -1)"}};
  }
  RateMarginAndControl(t, r);
  return r;
}

ClaimResult CorollaryFromTimeOne(ClaimContext& context) {
  const RateTally& t = Rates(context);
  size_t index = 0;
  const std::string above = FirstAbove(
      t, [&](size_t r) { return t.factor[r]; }, &index);
  if (!above.empty()) {
    ClaimResult r = Result(ClaimStatus::kRefuted, above);
    r.files.push_back(
        context.Write("evidence/cor-synch-from-time-1.json", ToJson(t.frozen[index])));
    return r;
  }
  ClaimResult r = Result(
      ClaimStatus::kReproduced,
      fmt::format("V(1 + j n_N) <= (1 - beta^{{n_N}})^j V(1) (eta = 1, the limit), j = "
                  "1..4, with beta the lower bound over every trimmed graph "
                  "(adversaries/measures.h), on Fig. 1 and the {} (2,2)-robust digraphs "
                  "on 4 agents, every malicious agent and every adversary{} ({} runs).",
                  t.graphs - 1, context.full() ? "" : " but the worst-case search", t.v.size()));
  RateMarginAndControl(t, r);
  return r;
}

ClaimResult Proposition(ClaimContext& context, bool proof_step) {
  const int largest = context.full() ? 3 : 2;
  std::vector<std::string> outcomes;
  std::string g4_moves;
  Scenario first;
  for (int f = 1; f <= largest; ++f) {
    const int64_t steps = 40;
    const Scenario s = PropositionAttackScenario(f, steps);
    if (f == 1) first = s;
    ExactEngine e(s);
    bool g3_at_a = true, g1_at_c = true;
    std::string moved;
    while (e.k() < steps) {
      e.Step();
      for (int i = 0; i < 4 * f; ++i) g1_at_c = g1_at_c && e.position(i) == 5;  // G1, c = 5
      for (int i = 0; i < f; ++i) {
        g3_at_a = g3_at_a && e.position(5 * f + i) == 0;
        if (moved.empty() && e.position(6 * f + i) != 10)
          moved = fmt::format("agent {} of G4 at {} at k = {}", 6 * f + i + 1,
                              FormatSignificant(e.position(6 * f + i), 6), e.k());
      }
    }
    outcomes.push_back(fmt::format("f = {}: G3 {} at a = 0, G1 {} at c = 5 for all {} steps{}", f,
                                   g3_at_a ? "stays exactly" : "does NOT stay",
                                   g1_at_c ? "stays exactly" : "does NOT stay", steps,
                                   moved.empty() ? ", G4 stays at b" : "; " + moved));
    if (!(g3_at_a && g1_at_c))
      return Result(ClaimStatus::kRefuted,
                    fmt::format("The proof's attack: {}", fmt::join(outcomes, "; ")));
    if (!moved.empty() && g4_moves.empty()) g4_moves = moved;
  }
  ClaimResult r;
  r.files.push_back(context.Write("evidence/proposition-attack-f1.json", ToJson(first)));
  // Control: the same attack (agents, values, delays) over the complete
  // graph on 7 agents, which is (2f+1)-robust: Theorem `Theorem: DelaySuf`
  // says it cannot keep G1 and G3 apart, and the run must show them moving.
  Scenario complete = first;
  complete.graph = CompleteGraph(7);
  ExactEngine e(complete);
  std::string moved;
  while (e.k() < complete.steps && moved.empty()) {
    e.Step();
    if (e.position(0) != 5 || e.position(5) != 0)
      moved = fmt::format("at k = {} G1's agent 1 is at {} and G3's agent 6 at {}", e.k(),
                          FormatSignificant(e.position(0), 6), FormatSignificant(e.position(5), 6));
  }
  r.control = Control{
      "The proof's attack also keeps G1 at c and G3 at a over the complete graph "
      "on 7f agents (f = 1)",
      true, !moved.empty(), moved.empty() ? "They stayed for all 40 steps." : moved + "."};
  if (!proof_step) {
    r.status = ClaimStatus::kReproduced;
    r.evidence = fmt::format(
        "The proof's attack (G2 malicious at a at even and b at odd times, two-faced through "
        "delays 0/1 and 1/0), run exactly on the literal graph: {}. G3 and G1 never agree, so "
        "the conclusion holds (for another reason than the proof gives: claim "
        "`Prop: Asynch2frobust (proof: G4 stays at b)`). The network does not show what the "
        "proposition is offered for, a gap between the two conditions of Theorem "
        "`Theorem: DelaySuf`: it is not (f+1,f+1)-robust (claim `Prop: Asynch2frobust "
        "((f+1,f+1)-robust)`), so it fails the necessary condition too, and Theorem "
        "`NecSufSynch`'s "
        "necessity attack splits it even synchronously. Graphs that do show the gap: Fig. 1 "
        "((2,2)-robust, split in the paper's asynchronous example, claim `fig:asyncposnotrobust`) "
        "and the gap digraphs on 5 agents that the gap attack splits at tau = 1 "
        "(docs/verification.md).",
        fmt::join(outcomes, "; "));
    return r;
  }
  r.status = g4_moves.empty() ? ClaimStatus::kReproduced : ClaimStatus::kProofStepFails;
  r.evidence = fmt::format(
      "{}. The proposition's conclusion holds (claim `Prop: Asynch2frobust`); the step of its "
      "proof does not: each G4 agent receives the 4f agents of G1 at c < b and trims only f of "
      "them, so it moves into (c, b). The conclusion still holds because G1 (no in-neighbour "
      "outside G1) stays at c and G3 at a.",
      fmt::join(outcomes, "; "));
  if (!g4_moves.empty()) {
    r.failed_step = "\"x-hat_j[k] = b for j in G4, for all k\": the G4 agents do not stay at b (" +
                    g4_moves + "), since only f of the 4f values of G1 at c are trimmed.";
    r.hypotheses = {
        {"the network of Fig. `fig: AsyncProp` with G1..G4 of 4f, f, f, f agents",
         fmt::format("the literal wiring, f = 1..{} (robustness/constructions.h)", largest)},
        {"the proof's malicious G2, at a at even and b at odd times, seen through delays 0/1 "
         "and 1/0",
         "adversaries/proposition_attack.h, tau = 1"},
        {"initial positions a < c < b, zero velocities", "a = 0, c = 5, b = 10"},
        {"asynchronous DP-MSR with delays bounded by tau",
         "every normal agent updating at every "
         "step, delays within tau = 1"}};
  }
  return r;
}

// The runs of a variant: each scenario run to agreement within 3000 steps.
ClaimResult RunAll(ClaimContext& context, const std::string& label, const std::string& what,
                   const std::vector<std::pair<std::string, Scenario>>& scenarios) {
  int64_t longest = 0;
  for (const auto& [name, s] : scenarios) {
    const AgreementRun run = RunToAgreement(s, 3000);
    if (!run.failure.empty()) {
      ClaimResult r =
          Result(ClaimStatus::kRefuted, fmt::format("{}, {}: {}.", what, name, run.failure));
      if (run.counterexample)
        r.files.push_back(
            context.Write("evidence/" + Slug(label) + ".json", ToJson(*run.counterexample)));
      return r;
    }
    longest = std::max(longest, run.steps);
  }
  // Control: the same runs held to agreement within 5 steps.
  const AgreementRun quick = RunToAgreement(scenarios.front().second, 5);
  const Control control{
      "The same runs agree to V(1)/64 within 5 steps", true, !quick.failure.empty(),
      quick.failure.empty() ? "The first run agreed within 5 steps."
                            : fmt::format("{}: {}.", scenarios.front().first, quick.failure)};
  ClaimResult r = Result(ClaimStatus::kReproduced,
                         fmt::format("{}: all {} runs stayed in S_tau with the windowed extremes "
                                     "monotone and the speed bound, and agreed to V(1)/64 (the "
                                     "slowest in {} steps).",
                                     what, scenarios.size(), longest));
  r.files.push_back(
      context.Write("evidence/" + Slug(label) + "-example.json", ToJson(scenarios.front().second)));
  r.control = control;
  return r;
}

// The adversaries of the variant runs: the library's, without the
// worst-case search in the quick budget.
std::vector<NamedAdversary> VariantAdversaries(const ClaimContext& context) {
  std::vector<NamedAdversary> out;
  for (const NamedAdversary& a : Adversaries()) {
    if (context.full() || a.strategy.strategy != MaliciousAgent::Strategy::kWorstCase)
      out.push_back(a);
  }
  return out;
}

ClaimResult FLocal(ClaimContext& context) {
  // C(14, 3) is 3-robust; agents 1 and 8 are 7 apart, so no agent has both
  // among its in-neighbours (i - 3 .. i + 3): two malicious agents, f = 1
  // per neighbourhood, more than the f-total model allows.
  const Digraph g = CirculantGraph(14, 3);
  if (!IsRobust(g, 3, 1)) return Result(ClaimStatus::kNotCheckable, "C(14, 3) is not 3-robust");
  std::vector<std::pair<std::string, Scenario>> scenarios;
  for (int64_t tau = 1; tau <= (context.full() ? 3 : 1); ++tau) {
    for (const NamedAdversary& a : VariantAdversaries(context)) {
      Scenario s = AttackScenario(g, 1, MaliciousModel::kFLocal, 3000, 14 + tau);
      StaggerUpdates(s, tau);
      SetMalicious(s, {0, 7}, a.strategy);
      CheckMaliciousModel(s, "malicious");
      scenarios.push_back({fmt::format("{}, tau = {}", a.name, tau), s});
    }
  }
  return RunAll(context, "Corollory: f-localAsycnronousSecond-Order",
                "The circulant C(14, 3) (3-robust, decided exactly), f = 1 local, agents 1 and 8 "
                "malicious together, staggered updates",
                scenarios);
}

// Corollary `Cor: Time-varying` read as the asynchronous model reads G:
// at an update time k, agent i uses its in-neighbours of G0[k]. Then a
// jointly 3-robust graph need not give consensus, with no malicious agent
// at all: K5's edges in three pieces (h = 3 = tau) such that in each piece
// every agent of S1 = {1, 2} has at most one in-neighbour in S2 = {3, 4, 5}
// and vice versa (every union of three consecutive pieces is K5, 3-robust).
// With S1 at a = 0, S2 at b = 10 and zero velocities, each agent's one
// outside value is the largest (or smallest) relative value and is
// trimmed, the others are equal to its own: by induction u = 0 and nobody
// moves, for ever.
Scenario TimeVaryingCounterexample(int64_t steps) {
  const Digraph k5 = CompleteGraph(5);
  const auto in_s1 = [](int a) { return a < 2; };
  std::vector<Edge> pieces[3];
  int next_piece[5] = {0, 0, 0, 1, 2};  // where agent i's next outside edge goes
  for (const Edge& e : k5.edges()) {
    if (in_s1(e.from) == in_s1(e.to)) {
      for (auto& piece : pieces) piece.push_back(e);
    } else {
      pieces[next_piece[e.to] % 3].push_back(e);
      ++next_piece[e.to];
    }
  }
  Scenario s = AttackScenario(k5, 1, MaliciousModel::kFTotal, steps, 1);
  s.x0 = {Rational(0), Rational(0), Rational(10), Rational(10), Rational(10)};
  s.tau = 3;
  for (int p = 0; p < 3; ++p) s.edge_sets.push_back({p, Digraph(5, pieces[p])});
  s.edge_set_period = 3;
  return s;
}

// The charitable reading of Corollary `Cor: Time-varying` on a periodic
// time-varying graph (G0[k] = pieces[k mod h]): at each update an agent
// uses, over every link of the union graph, the last value received over it
// (sent at the last time t <= k the link was in G0[t]; before time 0, the
// initial state). That is a run of the asynchronous model on the union graph
// whose delay on edge (j, i) at time k is k - t, periodic in k with period
// h: the scenario returned, with tau = max(tau, h - 1).
Scenario LastValueReading(const Scenario& s) {
  const int64_t h = s.edge_set_period;
  Scenario t = s;
  t.edge_sets.clear();
  t.edge_set_period = 0;
  t.delays.clear();
  int64_t longest = 0;
  for (const Edge& e : s.graph.edges()) {
    EdgeDelay d{e, {}};
    bool delayed = false;
    for (int64_t r = 0; r < h; ++r) {
      int64_t back = 0;
      while (back < h &&
             !s.edge_sets[static_cast<size_t>((r - back + h) % h)].graph.HasEdge(e.from, e.to))
        ++back;
      d.delays.push_back(back);
      delayed = delayed || back > 0;
      longest = std::max(longest, back);
    }
    if (delayed) t.delays.push_back(std::move(d));
  }
  t.tau = std::max(t.tau, longest);
  return t;
}

// K5 (or another 3-robust union) dealt into h pieces at random: each edge
// in one piece, drawn by `seed`, so the union of any h consecutive pieces is
// the whole graph and no piece need be robust.
Scenario RandomPieces(const Digraph& g, int64_t h, uint64_t seed, int64_t steps) {
  Scenario s = AttackScenario(g, 1, MaliciousModel::kFTotal, steps, seed);
  Random random(seed);
  std::vector<std::vector<Edge>> pieces(static_cast<size_t>(h));
  for (const Edge& e : g.edges()) pieces[random.Below(static_cast<uint64_t>(h))].push_back(e);
  for (int64_t p = 0; p < h; ++p)
    s.edge_sets.push_back({p, Digraph(g.num_agents(), pieces[static_cast<size_t>(p)])});
  s.edge_set_period = h;
  s.tau = h;
  return s;
}

ClaimResult TimeVarying(ClaimContext& context) {
  const int64_t steps = 400;
  const Scenario s = TimeVaryingCounterexample(steps);
  int max_outside = 0;
  for (const EdgeSetPiece& p : s.edge_sets) {
    for (int i = 0; i < 5; ++i) {
      int outside = 0;
      for (int j : p.graph.in_neighbours(i)) outside += (j < 2) != (i < 2);
      max_outside = std::max(max_outside, outside);
    }
  }
  bool pieces_robust = false;
  for (const EdgeSetPiece& p : s.edge_sets)
    pieces_robust = pieces_robust || IsRobust(p.graph, 3, 1);
  const bool union_robust = IsRobust(s.graph, 3, 1);
  ExactEngine e(s);
  std::string moved;
  while (e.k() < steps && moved.empty()) {
    e.Step();
    for (int i = 0; i < 5; ++i) {
      if (e.position(i) != s.x0[i]) moved = fmt::format("agent {} moves at k = {}", i + 1, e.k());
    }
  }
  ClaimResult r;
  r.values["outside in-neighbours per piece, at most"] = std::to_string(max_outside);
  r.values["union 3-robust"] = union_robust ? "yes" : "no";
  r.files.push_back(context.Write("evidence/cor-time-varying-frozen.json", ToJson(s)));
  if (!moved.empty() || !union_robust || max_outside > 1) {
    r.status = ClaimStatus::kNotCheckable;
    r.evidence = fmt::format(
        "The frozen construction did not apply ({}); the corollary has no other check here.",
        moved.empty() ? "its graph" : moved);
    return r;
  }
  // The charitable reading as a property: jointly 3-robust periodic graphs
  // (the construction above and random deals of K5 and of K5 without the
  // edge (5,4)), without and with a malicious agent, each run to agreement.
  const Digraph k5 = CompleteGraph(5);
  std::vector<Edge> sparse;
  for (const Edge& x : k5.edges()) {
    if (!(x.from == 4 && x.to == 3)) sparse.push_back(x);
  }
  std::vector<std::pair<std::string, Scenario>> deals = {
      {"the construction (K5 in 3 pieces, S1 at 0, S2 at 10)", TimeVaryingCounterexample(3000)}};
  const int random_deals = context.full() ? 6 : 1;
  for (int d = 0; d < random_deals; ++d) {
    const int64_t h = 2 + d % 2;
    const bool complete = d % 4 < 2;
    deals.push_back({fmt::format("{} dealt at random into {} pieces (seed {})",
                                 complete ? "K5" : "K5 without (5,4)", h, 300 + d),
                     RandomPieces(complete ? k5 : Digraph(5, sparse), h,
                                  static_cast<uint64_t>(300 + d), 3000)});
  }
  std::vector<std::pair<std::string, Scenario>> runs;
  for (const auto& [name, deal] : deals) {
    runs.push_back({name + ", no malicious agent", LastValueReading(deal)});
    for (const NamedAdversary& a : VariantAdversaries(context)) {
      if (!context.full() && a.name.find("two-faced") == std::string::npos) continue;
      Scenario m = deal;
      SetMalicious(m, {4}, a.strategy);
      runs.push_back(
          {fmt::format("{}, agent 5 malicious ({})", name, a.name), LastValueReading(m)});
    }
  }
  std::string failure;
  int64_t slowest = 0;
  for (const auto& [name, run_scenario] : runs) {
    const AgreementRun run = RunToAgreement(run_scenario, 3000);
    if (!run.failure.empty() && failure.empty()) {
      failure = fmt::format("{}: {}", name, run.failure);
      if (run.counterexample)
        r.files.push_back(context.Write("evidence/cor-time-varying-last-value.json",
                                        ToJson(*run.counterexample)));
    }
    slowest = std::max(slowest, run.steps);
  }
  r.files.push_back(
      context.Write("evidence/cor-time-varying-last-value-example.json", ToJson(runs[0].second)));
  const bool charitable_holds = failure.empty();
  r.readings = {
      {"an agent uses, at each update, the last value received over each link within the last "
       "tau steps (the reading that gives h <= tau its role: a value sent over a link of G0[t] "
       "is still usable h - 1 <= tau steps later)",
       charitable_holds,
       charitable_holds
           ? fmt::format("checked as a property: {} runs ({} jointly 3-robust periodic graphs, "
                         "without and with a malicious agent) stayed in S_tau with the windowed "
                         "extremes monotone and the speed bound, and agreed to V(1)/64 (the "
                         "slowest in {} steps); each run is one of the asynchronous model on the "
                         "union graph with delays k - t <= h - 1, which Theorem "
                         "`Theorem: DelaySuf` covers",
                         runs.size(), deals.size(), slowest)
           : failure},
      {"at an update time k agent i uses its in-neighbours in G0[k] only (as the asynchronous "
       "DP-MSR reads G; h <= tau then plays no role: the construction works for every tau)",
       false,
       fmt::format("K5 dealt into three pieces, no malicious agent, S1 = {{1, 2}} at 0 and "
                   "S2 = {{3, 4, 5}} at 10: nobody ever moves ({} steps, exact; file "
                   "cor-time-varying-frozen.json)",
                   steps)}};
  r.status = charitable_holds ? ClaimStatus::kReadingDependent : ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "Under the reading that gives every hypothesis a role the corollary holds on every run; "
      "under the reading of G0[k] at the update time alone it is false. The latter's "
      "counterexample: K5's edges dealt into three pieces, G0[k] = piece k mod 3 (h = 3 = tau; "
      "the union of any three consecutive pieces is K5, 3-robust, decided; {} piece is 3-robust "
      "alone), every agent of S1 = {{1, 2}} with at most {} in-neighbour in S2 = {{3, 4, 5}} per "
      "piece and vice versa; each agent trims its one outside value and keeps only equal ones, "
      "so by induction nobody ever moves. The proof of Theorem `Theorem: DelaySuf` needs an "
      "agent that sees 2f + 1 values from outside its set at one update, which a jointly robust "
      "graph gives only if values persist over the links for up to tau steps.",
      pieces_robust ? "a" : "no", max_outside);
  r.hypotheses = {
      {"the time-varying graph is jointly (2f+1)-robust with horizon h",
       "the union of any 3 consecutive pieces is K5, 3-robust (decided exactly), h = 3"},
      {"h <= tau", "h = 3 = tau"},
      {"f-total model with f = 1", "no malicious agent at all (0 <= f)"},
      {"asynchronous DP-MSR with delays bounded by tau",
       "every agent updating at every step, no delay: the synchronous special case"}};
  // Control: the same property check on a deal whose union is not
  // (2,2)-robust (K5 without the edges into agent 5 but one), which the
  // necessary condition says cannot be guaranteed: a run must fail.
  std::vector<Edge> weak;
  for (const Edge& x : k5.edges()) {
    if (x.to != 4 || x.from == 0) weak.push_back(x);
  }
  Scenario bad = RandomPieces(Digraph(5, weak), 2, 300, 3000);
  bad.x0 = {Rational(0), Rational(0), Rational(0), Rational(0), Rational(10)};
  // Nobody moves, so by induction never; 400 steps show it as the frozen
  // runs of the necessity attack do.
  const AgreementRun control = RunToAgreement(LastValueReading(bad), 400);
  r.control = Control{
      "Under the last-value reading a time-varying graph whose union is only 1-robust (agent 5 "
      "with one in-neighbour) also gives consensus",
      true, !control.failure.empty(),
      control.failure.empty()
          ? "The run agreed."
          : fmt::format("Agents 1-4 at 0, agent 5 at 10, no malicious agent: {}.",
                        control.failure)};
  return r;
}

ClaimResult Omissions(ClaimContext& context) {
  // K5, f = 1, staggered updates with tau = 1, the malicious agent omitting
  // its transmissions at every third time.
  std::vector<std::pair<std::string, Scenario>> scenarios;
  for (int m = 0; m < 5; ++m) {
    for (const NamedAdversary& a : VariantAdversaries(context)) {
      Scenario s = AttackScenario(CompleteGraph(5), 1, MaliciousModel::kFTotal, 3000, 50 + m);
      StaggerUpdates(s, 1);
      SetMalicious(s, {m}, a.strategy);
      for (int64_t k = 0; k < 3000; k += 3) s.malicious[0].omit_times.push_back(k);
      scenarios.push_back({fmt::format("{}, malicious agent {}", a.name, m + 1), s});
    }
  }
  return RunAll(context, "remark: omissive faults",
                "K5 (3-robust), f = 1, staggered updates with tau = 1, the malicious agent "
                "omitting at every third time (the agents missing its value trim f - m_i = 0)",
                scenarios);
}

// The paper's remark after Theorem `Theorem: DelaySuf` ("there is a gap
// between the sufficient condition and the necessary condition. However,
// this gap may be essential to the problem"), checked against the condition
// of robustness/removal.h, C: G - F is (f+1)-robust for every F of at most f
// agents. The graph implications (2f+1)-robust => C => (f+1,f+1)-robust are
// checked on every graph of the families; on the asynchronous runs of every
// digraph on 4 agents, the graphs of the gap split exactly where C fails
// (the gap attack's proof) and the search found nothing wherever it holds;
// docs/verification.md has the proof sketch that C is also sufficient.
ClaimResult Gap(ClaimContext& c) {
  struct Family {
    std::string name;
    std::vector<Digraph> graphs;
  };
  std::vector<Family> families = {{"every digraph on 4 agents", AllDigraphs(4)},
                                  {"every graph on 5 agents", AllGraphs(5)}};
  if (c.full()) families.push_back({"every graph on 6 agents", AllGraphs(6)});
  int graphs = 0, robust3 = 0, between = 0, fails = 0;
  std::vector<std::string> names;
  for (const Family& family : families) {
    names.push_back(fmt::format("{} ({})", family.name, family.graphs.size()));
    for (const Digraph& g : family.graphs) {
      ++graphs;
      const bool condition = !FindNonRobustRemoval(g, 1, 2).has_value();
      const bool r3 = IsRobust(g, 3, 1);
      const bool r22 = IsRobust(g, 2, 2);
      if ((r3 && !condition) || (condition && !r22)) {
        ClaimResult r = Result(
            ClaimStatus::kRefuted,
            fmt::format("A graph of {} (edges {}) is {}3-robust, {}meets C and is {}(2,2)-robust: "
                        "(2f+1)-robust => C => (f+1,f+1)-robust fails, so C does not sit in the "
                        "gap.",
                        family.name, EdgeText(g), r3 ? "" : "not ", condition ? "" : "fails, ",
                        r22 ? "" : "not "));
        r.files.push_back(c.Write("evidence/gap-condition-graph.edgelist", ToEdgeList(g)));
        return r;
      }
      robust3 += r3;
      between += condition && !r3;
      fails += r22 && !condition;
    }
  }
  // The asynchronous verdicts: on a graph of the gap, split <=> C fails.
  int split = 0, nothing = 0;
  for (const FamilyRun& run : AsynchronousRuns(c)) {
    for (size_t i = 0; i < run.graphs.size(); ++i) {
      const GraphVerdict& v = run.verdicts[i];
      if (v.graph_class != GraphClass::kSyncRobustOnly) continue;
      const bool condition = !FindNonRobustRemoval(run.graphs[i], 1, 2).has_value();
      const bool as_c_says =
          condition ? v.gap.outcome == GapOutcome::kNothing : v.gap.outcome == GapOutcome::kSplit;
      if (!as_c_says) {
        ClaimResult r = Result(
            ClaimStatus::kRefuted,
            fmt::format("A graph of {} (edges {}) of the gap {} C, yet its search came out `{}`.",
                        run.family, EdgeText(run.graphs[i]), condition ? "meets" : "fails",
                        GapOutcomeName(v.gap.outcome)));
        if (v.gap.counterexample)
          r.files.push_back(c.Write("evidence/gap-condition.json", ToJson(*v.gap.counterexample)));
        return r;
      }
      ++(condition ? nothing : split);
    }
  }
  ClaimResult r = Result(
      ClaimStatus::kReproduced,
      fmt::format(
          "The gap is real on both sides, and the condition C (G - F is (f+1)-robust for every "
          "set F of at most f agents) lies inside it. Over {} graphs ({}), f = 1: every 3-robust "
          "graph meets C ({} graphs) and every graph meeting C is (2,2)-robust; graphs meeting C "
          "without being 3-robust: {}; (2,2)-robust but failing C: {}. On the asynchronous runs "
          "of the (2,2)-robust, not 3-robust digraphs on 4 agents (tau = {}), the {} that fail C "
          "are split by the gap attack at tau = 1 (a proof of non-consensus at every tau >= 1, so "
          "(f+1,f+1)-robustness does not suffice) and on the {} that meet C the worst-case "
          "search with adversarial timing found nothing. C is the exact condition: necessary by "
          "the gap attack, and sufficient by the proof of Theorem `Theorem: DelaySuf`, whose one "
          "use of (2f+1)-robustness (an agent of X_1tau or X_2tau with f + 1 normal "
          "in-neighbours outside its set) C gives directly (docs/verification.md, \"The gap's "
          "characterisation\": a proof sketch beyond the paper, checked here on the small "
          "families).",
          graphs, fmt::join(names, ", "), robust3, between, fails, c.full() ? "1..3" : "1", split,
          nothing));
  r.values["graphs"] = std::to_string(graphs);
  r.values["C without 3-robust"] = std::to_string(between);
  r.values["(2,2)-robust failing C"] = std::to_string(fails);
  r.hypotheses = {{"the f-total model, f = 1", "one malicious agent, every choice of it"},
                  {"partial asynchrony with delays bounded by tau",
                   "tau = 1 for the splits (valid for every "
                   "tau >= 1); the search at the runs' taus"},
                  {"the graph (f+1,f+1)-robust and not (2f+1)-robust (the gap)",
                   "decided exactly for every graph of the families"}};
  r.readings = {
      {"(f+1,f+1)-robustness, the necessary condition, does not suffice under asynchrony", true,
       fmt::format("{} (2,2)-robust graphs fail C; those among the asynchronous runs are split by "
                   "the gap attack",
                   fails)},
      {"(2f+1)-robustness cannot be weakened to 2f-robustness", true,
       "Fig. 1 is 2-robust and (2,2)-robust and split at tau = 1 (claim `fig:asyncposnotrobust`)"},
      {"neither condition is the exact one: the answer lies strictly between", true,
       fmt::format("C is weaker than 3-robustness on {} graphs and stronger than (2,2) on {}",
                   between, fails)}};
  // Control: C with f-robustness in place of (f+1) is too weak to
  // characterise: a graph meeting it that the gap attack splits.
  r.control = VerdictControl(
      AsynchronousRuns(c), "It suffices that G - F is f-robust for every F of at most f agents",
      [](const Digraph& g, const GraphVerdict& v) {
        return v.gap.outcome == GapOutcome::kSplit && !FindNonRobustRemoval(g, 1, 1).has_value();
      },
      "has G - F 1-robust for every F of at most one agent, yet the gap attack split it at tau = 1",
      "meets the weaker condition and was split");
  return r;
}

}  // namespace

void AddTheoremChecks(CheckTable& t) {
  t["NecSufSynch (sufficiency)"] = [](ClaimContext& c) {
    ClaimResult r =
        OverClass(c, SynchronousRuns(c), {GraphClass::kAsyncRobust, GraphClass::kSyncRobustOnly},
                  "NecSufSynch (sufficiency)", "Resilient consensus on (2,2)-robust graphs",
                  kSyncRuns, false);
    r.control = VerdictControl(
        SynchronousRuns(c),
        "Synchronous DP-MSR reaches resilient consensus if the graph is (f+1,f)-robust",
        [](const Digraph& g, const GraphVerdict& v) {
          return v.graph_class == GraphClass::kNeither && v.holds && IsRobust(g, 2, 1);
        },
        "is 2-robust (decided) but not (2,2)-robust, and the necessity attack kept its two "
        "groups apart for 400 steps: no consensus",
        "is 2-robust without being (2,2)-robust and split by the necessity attack");
    return r;
  };
  t["NecSufSynch (necessity)"] = [](ClaimContext& c) {
    ClaimResult r = OverClass(
        c, SynchronousRuns(c), {GraphClass::kNeither}, "NecSufSynch (necessity)",
        "No consensus under the proof's attack on graphs not (2,2)-robust", kSyncRuns, false);
    r.control = VerdictControl(
        SynchronousRuns(c),
        "Synchronous DP-MSR reaches resilient consensus only if the graph is (f+1,f+2)-robust",
        [](const Digraph& g, const GraphVerdict& v) {
          return v.graph_class != GraphClass::kNeither && v.holds && !IsRobust(g, 2, 3);
        },
        "is (2,2)-robust but not (2,3)-robust (decided), and every run agreed",
        "is (2,2)-robust without being (2,3)-robust and agreeing");
    return r;
  };
  t["eqn:  SafetyInterval"] = [](ClaimContext& c) {
    ClaimResult r =
        OverClass(c, SynchronousRuns(c), {GraphClass::kAsyncRobust, GraphClass::kSyncRobustOnly},
                  "eqn:  SafetyInterval", "The normal agents in S at every step", kSyncRuns, false);
    SafetyControlAndMargin(false, r);
    return r;
  };
  t["Theorem: DelaySuf (sufficiency)"] = [](ClaimContext& c) {
    ClaimResult r = OverClass(c, AsynchronousRuns(c), {GraphClass::kAsyncRobust},
                              "Theorem: DelaySuf (sufficiency)",
                              "Resilient consensus on 3-robust graphs", AsyncRuns(c), true);
    // The proof's attack of Proposition `Prop: Asynch2frobust` on its
    // 2-robust graph, f = 1: G1 stays at c and G3 at a.
    const Scenario s = PropositionAttackScenario(1, 40);
    ExactEngine e(s);
    bool apart = true;
    while (e.k() < s.steps) {
      e.Step();
      apart = apart && e.position(0) == 5 && e.position(5) == 0;
    }
    const bool robust2 = IsRobust(s.graph, 2, 1);
    r.control = Control{
        "Asynchronous DP-MSR with delays reaches resilient consensus if the graph is 2f-robust",
        true, apart && robust2,
        fmt::format("The graph of Fig. `fig: AsyncProp`, f = 1, is {}2-robust (decided), and "
                    "under the proof's attack (delays 0 and 1, tau = 1) G1 {} at 5 and G3 at 0 "
                    "for 40 steps, exactly.",
                    robust2 ? "" : "NOT ", apart ? "stays" : "does NOT stay")};
    return r;
  };
  t["Theorem: DelaySuf (necessity)"] = [](ClaimContext& c) {
    ClaimResult r = OverClass(
        c, AsynchronousRuns(c), {GraphClass::kNeither}, "Theorem: DelaySuf (necessity)",
        "No consensus under the necessity attack on graphs not (2,2)-robust", AsyncRuns(c), true);
    r.control = VerdictControl(
        AsynchronousRuns(c),
        "(f+1,f+1)-robustness is also sufficient under asynchrony and delays (necessary and "
        "sufficient, as in the synchronous case)",
        [](const Digraph&, const GraphVerdict& v) {
          return v.graph_class == GraphClass::kSyncRobustOnly &&
                 v.gap.outcome == GapOutcome::kSplit;
        },
        "is (2,2)-robust, and the gap attack split its normal agents at tau = 1 (a proof of "
        "non-consensus)",
        "is (2,2)-robust and split by the gap attack");
    return r;
  };
  t["Theorem: DelaySuf (gap)"] = Gap;
  t["eqn:  DelaySafetyInterval"] = [](ClaimContext& c) {
    ClaimResult r =
        OverClass(c, AsynchronousRuns(c), {GraphClass::kAsyncRobust}, "eqn:  DelaySafetyInterval",
                  "The normal agents in S_tau at every step", AsyncRuns(c), true);
    SafetyControlAndMargin(true, r);
    return r;
  };
  t["cor:Synch"] = Corollary;
  t["cor:Synch (from time 1)"] = CorollaryFromTimeOne;
  t["Prop: Asynch2frobust"] = [](ClaimContext& c) { return Proposition(c, false); };
  t["Prop: Asynch2frobust (proof: G4 stays at b)"] = [](ClaimContext& c) {
    return Proposition(c, true);
  };
  t["Corollory: f-localAsycnronousSecond-Order"] = FLocal;
  t["Cor: Time-varying"] = TimeVarying;
  t["remark: omissive faults"] = Omissions;
}

}  // namespace dpmsr
