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

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "adversaries/attack_run.h"
#include "adversaries/attack_setup.h"
#include "adversaries/measures.h"
#include "adversaries/proposition_attack.h"
#include "claims/claim_checks.h"
#include "claims/small_graphs.h"
#include "model/scenario_json.h"
#include "reference/exact_engine.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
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

// Asynchronous, f = 1: every digraph on 4 agents and the 3-robust digraphs
// on 5 agents (quick: K5 alone), tau = 1 (full: 1..3).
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
// the first violation as a counterexample file.
ClaimResult OverClass(ClaimContext& context, const std::vector<FamilyRun>& runs,
                      const std::vector<GraphClass>& classes, const std::string& label,
                      const std::string& what, const std::string& theorem) {
  int graphs = 0, checks = 0;
  double seconds = 0;
  std::vector<std::string> families;
  for (const FamilyRun& run : runs) {
    families.push_back(fmt::format("{} ({} graphs)", run.family, run.graphs.size()));
    seconds += run.seconds;
    for (size_t i = 0; i < run.graphs.size(); ++i) {
      const GraphVerdict& v = run.verdicts[i];
      if (std::find(classes.begin(), classes.end(), v.graph_class) == classes.end()) continue;
      ++graphs;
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
  }
  if (graphs == 0)
    return Result(ClaimStatus::kNotCheckable,
                  fmt::format("No graph of {} meets the condition.", fmt::join(families, ", ")));
  ClaimResult r =
      Result(ClaimStatus::kReproduced,
             fmt::format("{} holds on every one of the {} graphs concerned of {}, f = 1 "
                         "({}; {} runs, {:.0f} s).",
                         what, graphs, fmt::join(families, " and "), theorem, checks, seconds));
  r.values["graphs"] = std::to_string(graphs);
  r.values["runs"] = std::to_string(checks);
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

// Corollary `cor:Synch` as printed: the normal agents of the complete graph
// on 4 agents start at one position with velocities 1, 0, -1, agent 4
// constant at 0: V(0) = 0.
Scenario CorollaryScenario(int64_t steps) {
  Scenario s = AttackScenario(CompleteGraph(4), 1, MaliciousModel::kFTotal, steps, 1);
  s.x0 = {Rational(0), Rational(0), Rational(0), Rational(0)};
  s.v0 = {Rational(1), Rational(0), Rational(-1), Rational(0)};
  MaliciousAgent m;
  m.agent = 3;
  m.strategy = MaliciousAgent::Strategy::kConstant;
  s.malicious = {m};
  return s;
}

ClaimResult CorollaryAsPrinted(ClaimContext& context) {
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
  if (!(v0 == 0 && w.V() > 0))
    return Result(ClaimStatus::kNotCheckable,
                  fmt::format("The counterexample did not apply (V(0) = {}, V(3) = {}); the rate "
                              "from time 0 has no other check.",
                              FormatExact(v0), FormatExact(w.V())));
  r.status = ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "With the normal agents at one position and nonzero velocities (complete graph of 4 "
      "agents, (2,2)-robust, f = 1, agent 4 constant), V(0) = 0 but V(n_N) = V(3) = {}, so "
      "V(3) <= (1 - beta^3 eta) V(0) fails for every beta and eta. The proof assumes the "
      "positions never leave [x-under[0], x-bar[0]], which the velocity term of S contradicts "
      "at k = 1. Counted from time 1 it holds (claim `cor:Synch (from time 1)`).",
      FormatSignificant(w.V(), 6));
  r.files.push_back(
      context.Write("evidence/cor-synch-initial-velocities.json", ToJson(run.Frozen())));
  return r;
}

// V(1 + j n_N) <= (1 - beta^{n_N})^j V(1) with beta of BetaLowerBound, on
// the Fig. 1 graph and every (2,2)-robust digraph on 4 agents, every
// malicious agent, every non-searching adversary (full: the worst-case
// search too), j = 1..4.
ClaimResult CorollaryFromTimeOne(ClaimContext& context) {
  std::vector<Digraph> graphs = {Fig1Graph()};
  for (const Digraph& g : AllDigraphs(4)) {
    if (IsRobust(g, 2, 2)) graphs.push_back(g);
  }
  int runs = 0;
  for (const Digraph& g : graphs) {
    for (int m = 0; m < g.num_agents(); ++m) {
      for (const NamedAdversary& a : Adversaries()) {
        if (a.strategy.strategy == MaliciousAgent::Strategy::kWorstCase && !context.full())
          continue;
        const int n_normal = g.num_agents() - 1;
        Scenario s = AttackScenario(g, 1, MaliciousModel::kFTotal, 1 + 4 * n_normal, 7 + m);
        SetMalicious(s, {m}, a.strategy);
        const Rational beta = BetaLowerBound(s);
        Rational factor = 1;
        for (int i = 0; i < n_normal; ++i) factor *= beta;
        factor = 1 - factor;
        AttackRun run(s);
        ExtremesWindow w(2);
        w.Push(NormalPositions(run.engine()));
        run.Step();
        w.Push(NormalPositions(run.engine()));
        const Rational v1 = w.V();
        Rational bound = v1;
        for (int j = 1; j <= 4; ++j) {
          for (int q = 0; q < n_normal; ++q) {
            run.Step();
            w.Push(NormalPositions(run.engine()));
          }
          bound *= factor;
          if (w.V() > bound) {
            ClaimResult r =
                Result(ClaimStatus::kRefuted,
                       fmt::format("{}, malicious agent {}: V(1 + {} n_N) = {} > {}", a.name, m + 1,
                                   j, FormatSignificant(w.V(), 6), FormatSignificant(bound, 6)));
            r.files.push_back(
                context.Write("evidence/cor-synch-from-time-1.json", ToJson(run.Frozen())));
            return r;
          }
        }
        ++runs;
      }
    }
  }
  return Result(
      ClaimStatus::kReproduced,
      fmt::format("V(1 + j n_N) <= (1 - beta^{{n_N}})^j V(1) (eta = 1, the limit), j = "
                  "1..4, with beta the lower bound over every trimmed graph "
                  "(adversaries/measures.h), on Fig. 1 and the {} (2,2)-robust digraphs "
                  "on 4 agents, every malicious agent and every adversary{} ({} runs).",
                  graphs.size() - 1, context.full() ? "" : " but the worst-case search", runs));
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
  if (!proof_step) {
    r.status = ClaimStatus::kReproduced;
    r.evidence = fmt::format(
        "The proof's attack (G2 malicious at a at even and b at odd times, two-faced through "
        "delays 0/1 and 1/0), run exactly on the literal graph: {}. G3 and G1 never agree, so "
        "the conclusion holds (for another reason than the proof gives: claim "
        "`Prop: Asynch2frobust (proof: G4 stays at b)`).",
        fmt::join(outcomes, "; "));
    return r;
  }
  r.status = g4_moves.empty() ? ClaimStatus::kReproduced : ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "{}. Each G4 agent receives the 4f agents of G1 at c < b and trims only f of them, so it "
      "moves into (c, b); the conclusion still holds because G1 (no in-neighbour outside G1) "
      "stays at c and G3 at a.",
      fmt::join(outcomes, "; "));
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
  ClaimResult r = Result(ClaimStatus::kReproduced,
                         fmt::format("{}: all {} runs stayed in S_tau with the windowed extremes "
                                     "monotone and the speed bound, and agreed to V(1)/64 (the "
                                     "slowest in {} steps).",
                                     what, scenarios.size(), longest));
  r.files.push_back(
      context.Write("evidence/" + Slug(label) + "-example.json", ToJson(scenarios.front().second)));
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
  r.status = ClaimStatus::kRefuted;
  r.evidence = fmt::format(
      "Read as the asynchronous model reads G (at an update time k, agent i uses its "
      "in-neighbours in G0[k]), false: K5's edges dealt into three pieces, G0[k] = piece k mod 3 "
      "(h = 3 = tau; the union of any three consecutive pieces is K5, 3-robust, decided; {} "
      "piece is 3-robust alone), every agent of S1 = {{1, 2}} with at most {} in-neighbour in "
      "S2 = {{3, 4, 5}} per piece and vice versa. With S1 at 0, S2 at 10, zero velocities and no "
      "malicious agent, each agent trims its one outside value and keeps only equal ones, so by "
      "induction nobody ever moves; the exact run confirms it for {} steps, every agent updating "
      "at every step. The proof of Theorem `Theorem: DelaySuf` needs an agent that sees 2f + 1 "
      "values from outside its set at one update; a jointly robust graph does not provide one. "
      "The corollary holds if an agent may use, at each update, the last value received over "
      "every link of the last tau steps: a run of that model is a run of the asynchronous model "
      "on the union graph with delays up to h <= tau, so Theorem `Theorem: DelaySuf` applies; "
      "the engines do not model that reading.",
      pieces_robust ? "a" : "no", max_outside, steps);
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

}  // namespace

void AddTheoremChecks(CheckTable& t) {
  t["NecSufSynch (sufficiency)"] = [](ClaimContext& c) {
    return OverClass(c, SynchronousRuns(c), {GraphClass::kAsyncRobust, GraphClass::kSyncRobustOnly},
                     "NecSufSynch (sufficiency)", "Resilient consensus on (2,2)-robust graphs",
                     kSyncRuns);
  };
  t["NecSufSynch (necessity)"] = [](ClaimContext& c) {
    return OverClass(c, SynchronousRuns(c), {GraphClass::kNeither}, "NecSufSynch (necessity)",
                     "No consensus under the proof's attack on graphs not (2,2)-robust", kSyncRuns);
  };
  t["eqn:  SafetyInterval"] = [](ClaimContext& c) {
    return OverClass(c, SynchronousRuns(c), {GraphClass::kAsyncRobust, GraphClass::kSyncRobustOnly},
                     "eqn:  SafetyInterval", "The normal agents in S at every step", kSyncRuns);
  };
  t["Theorem: DelaySuf (sufficiency)"] = [](ClaimContext& c) {
    return OverClass(c, AsynchronousRuns(c), {GraphClass::kAsyncRobust},
                     "Theorem: DelaySuf (sufficiency)", "Resilient consensus on 3-robust graphs",
                     AsyncRuns(c));
  };
  t["Theorem: DelaySuf (necessity)"] = [](ClaimContext& c) {
    return OverClass(
        c, AsynchronousRuns(c), {GraphClass::kNeither}, "Theorem: DelaySuf (necessity)",
        "No consensus under the necessity attack on graphs not (2,2)-robust", AsyncRuns(c));
  };
  t["eqn:  DelaySafetyInterval"] = [](ClaimContext& c) {
    return OverClass(c, AsynchronousRuns(c), {GraphClass::kAsyncRobust},
                     "eqn:  DelaySafetyInterval", "The normal agents in S_tau at every step",
                     AsyncRuns(c));
  };
  t["cor:Synch"] = CorollaryAsPrinted;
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
