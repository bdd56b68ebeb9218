// The matrix lemmas: Lemma `lemmapositionupdates` (synchronous) and Lemma
// `Lemma: DelayFinalEqu` (delays), checked step by step by the reference's
// MatrixFormVerifier (reference/matrix_forms.h) on the paper's examples and
// on seeded random scenarios that vary T and alpha over the ends and the
// middle of `eqn:alpha_T`, the graph, f, the malicious motion, the initial
// velocities and (for the delayed lemma) tau, the update times and the
// delays.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "adversaries/attack_setup.h"
#include "claims/claim_checks.h"
#include "model/random.h"
#include "model/scenario_json.h"
#include "proofs/matrix_proofs.h"
#include "reference/matrix_forms.h"
#include "robustness/constructions.h"

namespace dpmsr {
namespace {

// A random scenario of the lemmas' hypotheses: n in 4..7 agents, an
// Erdos-Renyi digraph, f in 1..2 with f malicious agents moving on a dyadic
// grid of [-5, 15], T in {1/4, 1/2, 3/4, 1} with alpha T at the lower end,
// the upper end or the middle of `eqn:alpha_T`, dyadic x0 in [0, 10] and v0
// in [-2, 2]; with tau > 0, staggered updates (even seeds) or updates at
// every step with delays cycling through 0..tau on every edge (odd seeds).
Scenario RandomScenario(uint64_t seed, int64_t tau, int64_t steps) {
  Random random(seed);
  const int n = 4 + static_cast<int>(random.Below(4));
  const int f = 1 + static_cast<int>(random.Below(2));
  const Digraph g = ErdosRenyiDigraph(n, 0.6, random.Next());
  Scenario s = AttackScenario(g, f, MaliciousModel::kFTotal, steps, random.Next());
  const Rational Ts[] = {Rational(1, 4), Rational(1, 2), Rational(3, 4), Rational(1)};
  s.T = Ts[random.Below(4)];
  const Rational low = 1 + s.T * s.T / 2, high = 2 - s.T * s.T / 2;
  const Rational alpha_T[] = {low, high, (low + high) / 2};
  s.alpha = alpha_T[random.Below(3)] / s.T;
  const DyadicUniform velocity(Rational(-2), Rational(2)), motion(Rational(-5), Rational(15));
  for (Rational& v : s.v0) v = velocity(random);
  for (int m = 0; m < f; ++m) {
    MaliciousAgent a;
    a.agent = static_cast<int>(random.Below(n));
    a.strategy = MaliciousAgent::Strategy::kPositions;
    for (int64_t k = 0; k < steps; ++k) a.positions.push_back(motion(random));
    bool taken = false;
    for (const MaliciousAgent& b : s.malicious) taken = taken || b.agent == a.agent;
    if (!taken) s.malicious.push_back(a);
  }
  std::sort(s.malicious.begin(), s.malicious.end(),
            [](const MaliciousAgent& a, const MaliciousAgent& b) { return a.agent < b.agent; });
  if (tau > 0 && seed % 2 == 0) {
    StaggerUpdates(s, tau);
  } else if (tau > 0) {
    s.tau = tau;
    for (const Edge& e : s.graph.edges()) {
      EdgeDelay d{e, {}};
      for (int64_t q = 0; q <= tau; ++q) d.delays.push_back((e.from + e.to + q) % (tau + 1));
      s.delays.push_back(d);
    }
  }
  return s;
}

void Observe(const Scenario& s, const std::string& name, MatrixTally& tally, bool delayed) {
  const MatrixFormRun run = VerifyMatrixForms(s);
  ++tally.scenarios;
  tally.steps += run.steps_checked;
  tally.lemma_checks += delayed ? run.lemma_checks : run.phi_checks;
  tally.printed_mismatches += run.printed_lambda2_mismatches;
  tally.negative_rows += run.negative_malicious_rows;
  if (!run.failures.empty() && tally.first_failure.empty()) {
    tally.first_failure = name + ": " + run.failures.front();
    tally.failing_scenario = ToJson(s);
  }
  if (run.printed_lambda2_mismatches > 0 && tally.printed_scenario.empty())
    tally.printed_scenario = name;
  if (run.negative_malicious_rows > 0 && tally.negative_scenario.empty())
    tally.negative_scenario = name;
}

// The examples of one kind, then `count` random scenarios; computed once
// per context for each kind (two claims use each).
const MatrixTally& Tally(ClaimContext& context, bool delayed) {
  std::optional<MatrixTally>& cached = context.families().matrices[delayed ? 1 : 0];
  if (cached) return *cached;
  MatrixTally tally;  // cached only when complete
  const std::vector<std::string> examples =
      delayed ? std::vector<std::string>{"paper-async-dpmsr", "paper-async-complete"}
              : std::vector<std::string>{"paper-sync-dpmsr", "paper-sync-not-robust"};
  for (const std::string& name : examples)
    Observe(EmbeddedScenario(name), "examples/" + name + ".json", tally, delayed);
  const int count = context.full() ? 200 : 20;
  for (int i = 0; i < count; ++i) {
    const uint64_t seed = 20261217 + i;
    const int64_t tau = delayed ? 1 + static_cast<int64_t>(i % 3) : 0;
    Observe(RandomScenario(seed, tau, 12), fmt::format("random scenario seed {}", seed), tally,
            delayed);
  }
  cached = std::move(tally);
  return *cached;
}

std::string Counts(const MatrixTally& t, const std::string& lemma) {
  return fmt::format(
      "{} scenarios (the paper's examples and seeded random ones varying T, alpha "
      "over `eqn:alpha_T`, graph, f, malicious motion and initial velocities), "
      "{} steps; {} checks of Lemma {}",
      t.scenarios, t.steps, t.lemma_checks, lemma);
}

// The Z3 proofs about the closed-form entries (proofs/matrix_proofs.h), in
// a sentence, and whether each gave its expected answer.
std::string ProofText(const std::vector<ProofResult>& proofs, bool* all_passed) {
  std::vector<std::string> parts;
  *all_passed = true;
  for (const ProofResult& p : proofs) {
    *all_passed = *all_passed && p.passed();
    parts.push_back(fmt::format("{}: {} ({:.0f} ms{})", p.name, p.answer, p.milliseconds,
                                p.passed() ? "" : ", expected " + p.expected));
  }
  return fmt::format("{}", fmt::join(parts, "; "));
}

// The symbolic proofs for all parameters, then the runs showing that the
// matrices the code builds have those closed-form entries and reproduce
// the direct step.
ClaimResult Holds(ClaimContext& context, bool delayed) {
  std::vector<ProofResult> proofs = PositionUpdatesProofs();
  if (delayed) {
    for (ProofResult& p : DelayFinalEquProofs()) proofs.push_back(std::move(p));
  }
  bool proved = true;
  const std::string proof_text = ProofText(proofs, &proved);
  const MatrixTally& t = Tally(context, delayed);
  const std::string lemma =
      delayed ? "`Lemma: DelayFinalEqu` (with L_tau^N[k-1])" : "`lemmapositionupdates`";
  if (!t.first_failure.empty()) {
    ClaimResult r = Result(ClaimStatus::kRefuted,
                           fmt::format("{}. First failure: {}", Counts(t, lemma), t.first_failure));
    r.files.push_back(context.Write(
        fmt::format("evidence/{}-failure.json", delayed ? "delay-final-equ" : "position-updates"),
        t.failing_scenario));
    return r;
  }
  ClaimResult r;
  r.values["lemma checks"] = std::to_string(t.lemma_checks);
  r.values["Z3 proofs"] = fmt::format("{}", proofs.size());
  if (!proved) {
    r.status = ClaimStatus::kNotCheckable;
    r.evidence = fmt::format("A symbolic proof did not give its expected answer: {}", proof_text);
    return r;
  }
  // Control: the hypothesis `eqn:alpha_T` dropped (alpha T one above its
  // upper end 2 - T^2/2 on the paper's example, 20 steps): the same
  // verifier must find a negative entry in a normal row.
  Scenario weaker = EmbeddedScenario(delayed ? "paper-async-dpmsr" : "paper-sync-dpmsr");
  weaker.alpha = (2 - weaker.T * weaker.T / 2 + 1) / weaker.T;
  weaker.allow_alpha_T_violation = true;
  weaker.steps = 20;
  const MatrixFormRun control = VerifyMatrixForms(weaker);
  r.control = Control{
      fmt::format("Lemma {} without `eqn:alpha_T` (alpha T = 3 - T^2/2, above its upper end)",
                  delayed ? "`Lemma: DelayFinalEqu`" : "`lemmapositionupdates`"),
      true, control.negative_normal_rows > 0,
      fmt::format(
          "On the paper's example with alpha = {}, 20 steps: a normal row with a "
          "negative entry at {} steps{}.",
          FormatSignificant(weaker.alpha, 6), control.negative_normal_rows,
          control.failures.empty() ? "" : fmt::format(" (and {})", control.failures.front()))};
  r.status = ClaimStatus::kReproduced;
  r.evidence = fmt::format(
      "Proved for all T > 0 and alpha under `eqn:alpha_T`, all weight sums in [0, 1] and "
      "weights >= 0, about the closed-form entries of reference/matrix_entries.h (Z3, "
      "docs/proofs.md): {}. Tied to the code on {}: at every step the matrices built by the "
      "paper's products have exactly those entries, equal the engine's step, and their first n_N "
      "rows are nonnegative with unit sums.",
      proof_text, Counts(t, lemma));
  return r;
}

ClaimResult EveryRow(ClaimContext& context) {
  const MatrixTally& t = Tally(context, false);
  ClaimResult r;
  r.values["malicious rows with negative entries"] = std::to_string(t.negative_rows);
  if (t.negative_rows == 0)
    return Result(ClaimStatus::kReproduced, fmt::format("{}: no row has a negative entry.",
                                                        Counts(t, "lemmapositionupdates")));
  r.status = ClaimStatus::kDiffers;
  r.evidence = fmt::format(
      "{}: the rows of the malicious agents contain -1 at {} steps (first in {}), so [Phi_1k "
      "Phi_2k] as a whole is not nonnegative: by the lemma's own definitions (Phi_2k = -R - ..., "
      "R of `eqn: MatrixNotation` with the malicious agents' block I), a printed statement that "
      "the paper's definitions contradict. The first n_N rows are nonnegative, and the proofs use "
      "only those (claim `lemmapositionupdates`). Rerun: `dpmsr simulate "
      "examples/paper-sync-dpmsr.json --verify-matrices`.",
      Counts(t, "lemmapositionupdates"), t.negative_rows, t.negative_scenario);
  r.readings = {
      {"\"nonnegative\" said of the first n_N rows, like the unit row sums that follow it (what "
       "Remark `remark1` and the proofs use)",
       t.first_failure.empty(), "claim `lemmapositionupdates`: nonnegative at every step"},
      {"every row of [Phi_1k Phi_2k], as printed", false,
       fmt::format("-1 in the malicious rows at {} steps", t.negative_rows)}};
  r.control = Control{
      "The first n_N rows of [Phi_1k Phi_2k] are nonnegative (the same verifier, "
      "the same runs)",
      false, !t.first_failure.empty(),
      t.first_failure.empty() ? "Nonnegative at every step of every run." : t.first_failure};
  r.files.push_back(context.Write("evidence/paper-sync-dpmsr.json",
                                  ToJson(EmbeddedScenario("paper-sync-dpmsr"))));
  return r;
}

ClaimResult PrintedIndex(ClaimContext& context) {
  const MatrixTally& t = Tally(context, true);
  ClaimResult r;
  r.values["steps where the printed Lambda_2k differs"] = std::to_string(t.printed_mismatches);
  if (t.printed_mismatches == 0)
    return Result(ClaimStatus::kReproduced,
                  "The printed Lambda_2k agreed with the direct step at every step.");
  bool as_expected = true;
  const std::string proof_text = ProofText(PrintedIndexProofs(), &as_expected);
  r.status = ClaimStatus::kDiffers;
  r.evidence = fmt::format(
      "{}: Lambda_2k built from L_tau^N[k], as printed, differs from the direct step at {} "
      "steps (first in {}); built from L_tau^N[k-1] it equals it at every step (claim "
      "`Lemma: DelayFinalEqu`). An index typo: the theorems are unaffected (docs/matrix-forms.md). "
      "Z3 on the printed entries for all parameters under `eqn:alpha_T` ({}): {}. Rerun: `dpmsr "
      "simulate examples/paper-async-dpmsr.json --verify-matrices`.",
      Counts(t, "`Lemma: DelayFinalEqu`"), t.printed_mismatches, t.printed_scenario,
      as_expected ? "they differ from the derived ones, are never negative, and their rows sum "
                    "to one: the typo breaks the equation, not the lemma's conclusions"
                  : "not every answer was the expected one",
      proof_text);
  r.files.push_back(context.Write("evidence/paper-async-dpmsr.json",
                                  ToJson(EmbeddedScenario("paper-async-dpmsr"))));
  r.control = Control{
      "Lambda_2k built from L_tau^N[k-1] equals the direct step (the same "
      "verifier, the same runs)",
      false, !t.first_failure.empty(),
      t.first_failure.empty() ? "Equal at every step of every run." : t.first_failure};
  return r;
}

}  // namespace

void AddMatrixChecks(CheckTable& t) {
  t["lemmapositionupdates"] = [](ClaimContext& c) { return Holds(c, false); };
  t["lemmapositionupdates (every row)"] = EveryRow;
  t["Lemma: DelayFinalEqu"] = [](ClaimContext& c) { return Holds(c, true); };
  t["Lemma: DelayFinalEqu (printed index)"] = PrintedIndex;
}

}  // namespace dpmsr
