// Section `sect: simulations`: the paper's numerical example, run with the
// exact engine on the scenario files of examples/, each number of the text
// compared with the exact value by its own definition, and the figures
// drawn from the exact trajectories (claims/figures.h). The paper does not
// give the weights a_ij: every run is repeated under both weight policies
// of the scenario format ("kept": 1/(1 + kept neighbours), the examples';
// "degree": 1/(1 + in-degree)), and the evidence says whether the
// statement depends on the choice.
#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "claims/claim_checks.h"
#include "claims/figures.h"
#include "model/input_error.h"
#include "model/scenario_json.h"
#include "reference/exact_engine.h"
#include "reference/safety_interval.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

// The text prints intervals with two decimals (three significant digits
// above 1).
std::string AsPrinted(const Rational& r) { return FormatSignificant(r, r < 1 ? 2 : 3); }

// Eight significant digits without trailing zeros (0.1909, 10.40455).
std::string Decimal(const Rational& r) {
  std::string text = FormatSignificant(r, 8);
  if (text.find('.') != std::string::npos && text.find('e') == std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

std::string IntervalText(const Interval& s) {
  return fmt::format("[{}, {}] = [{}, {}]", FormatExact(s.lo), FormatExact(s.hi), Decimal(s.lo),
                     Decimal(s.hi));
}

// One exact run of an example to its last step.
struct SimRun {
  Scenario scenario;
  Interval safe;
  std::vector<std::vector<Rational>> positions;  // x-hat_i[k], k = 0..K
  bool stayed = true;                            // every normal agent in `safe` at every k
  bool agent5_updated = false;                   // agent 5 used a neighbour at some step
  Rational initial_spread, spread;               // of the normal agents at 0 and at K
  Rational lowest, highest;                      // of the normal positions over the run
};

SimRun Run(Scenario s) {
  SimRun run;
  run.safe = s.IsAsynchronous() ? DelaySafetyInterval(s) : SafetyInterval(s);
  ExactEngine e(s);
  run.scenario = std::move(s);
  const int n = run.scenario.num_agents();
  const auto record = [&] {
    std::vector<Rational> x;
    for (int i = 0; i < n; ++i) {
      x.push_back(e.position_hat(i, e.k()));
      if (!run.scenario.IsMalicious(i) && !run.safe.Contains(x.back())) run.stayed = false;
    }
    run.positions.push_back(std::move(x));
  };
  record();
  while (e.k() < run.scenario.steps) {
    e.Step();
    if (n >= 5 && !e.used(4).empty()) run.agent5_updated = true;
    record();
  }
  const auto spread = [&](const std::vector<Rational>& x) {
    std::vector<Rational> normal;
    for (int i = 0; i < n; ++i) {
      if (!run.scenario.IsMalicious(i)) normal.push_back(x[i]);
    }
    return *std::max_element(normal.begin(), normal.end()) -
           *std::min_element(normal.begin(), normal.end());
  };
  run.initial_spread = spread(run.positions.front());
  run.spread = spread(run.positions.back());
  bool first = true;
  for (const std::vector<Rational>& x : run.positions) {
    for (int i = 0; i < n; ++i) {
      if (run.scenario.IsMalicious(i)) continue;
      if (first || x[i] < run.lowest) run.lowest = x[i];
      if (first || x[i] > run.highest) run.highest = x[i];
      first = false;
    }
  }
  return run;
}

// The scenario with the format's k = 0 convention dropped: no normal agent
// with a schedule updates at k = 0 unless its schedule says so.
Scenario WithoutUpdateAtZero(Scenario s) {
  for (UpdateSchedule& u : s.updates) u.at_zero = false;
  return s;
}

// Whether the convention matters: some normal agent's schedule does not
// itself include k = 0.
bool UsesUpdateAtZero(const Scenario& s) {
  const Scenario w = WithoutUpdateAtZero(s);
  for (int i = 0; i < s.num_agents(); ++i) {
    if (!s.IsMalicious(i) && !w.updates[i].IsUpdateTime(0)) return true;
  }
  return false;
}

// Consensus, as far as a finite run shows it: at the last step the normal
// agents' spread is below 1/1000 of the initial one (the runs that agree
// do so geometrically; those that do not keep a spread of the order of the
// initial one).
bool Agreed(const SimRun& r) { return r.spread * 1000 < r.initial_spread; }

std::string Final(const SimRun& r) {
  std::vector<std::string> parts;
  for (int i = 0; i < r.scenario.num_agents(); ++i) {
    if (!r.scenario.IsMalicious(i))
      parts.push_back(fmt::format("x{} = {}", i + 1, FormatSignificant(r.positions.back()[i], 6)));
  }
  return fmt::format("at k = {}: {}", r.positions.size() - 1, fmt::join(parts, ", "));
}

std::string Outcome(const SimRun& r) {
  return fmt::format("{} the safety interval, {} (spread {} from {}), {}",
                     r.stayed ? "stayed inside" : "left", Agreed(r) ? "consensus" : "no consensus",
                     FormatSignificant(r.spread, 3), FormatSignificant(r.initial_spread, 3),
                     Final(r));
}

// Run(s), once per context.
const SimRun& Cached(ClaimContext& context, const Scenario& s) {
  std::any& slot = context.families().simulations[ToJson(s)];
  if (!slot.has_value()) slot = Run(s);
  return *std::any_cast<SimRun>(&slot);
}

// The example under the other weight policy.
const SimRun& WithDegreeWeights(ClaimContext& context, const Scenario& s) {
  Scenario d = s;
  d.weights = WeightPolicy::kDegree;
  return Cached(context, d);
}

struct FigureClaim {
  std::string example, caption;
  std::string printed_safe;  // as the text prints it, or empty
  // The example of the figure paired with this one (the other algorithm or
  // the other graph), whose run the statement must not describe: the control.
  std::string paired;
};

// A figure claim: the run of the example (its own weights) and under the
// degree weights, the figure, and the statement's test on a run.
ClaimResult FigureRun(ClaimContext& context, const std::string& label, const FigureClaim& fc,
                      const std::function<bool(const SimRun&)>& statement,
                      const std::string& what) {
  const SimRun& kept = Cached(context, EmbeddedScenario(fc.example));
  const SimRun& degree = WithDegreeWeights(context, kept.scenario);
  const bool holds_kept = statement(kept), holds_degree = statement(degree);
  ClaimResult r;
  r.status = holds_kept ? ClaimStatus::kReproduced : ClaimStatus::kRefuted;
  const std::string safe_name = kept.scenario.IsAsynchronous() ? "S_tau" : "S";
  r.values[safe_name + " exact"] = IntervalText(kept.safe);
  if (!fc.printed_safe.empty()) r.values[safe_name + " printed"] = fc.printed_safe;
  r.values["stayed inside"] = kept.stayed ? "yes" : "no";
  r.values["final"] = Final(kept);
  r.values["spread"] = FormatSignificant(kept.spread, 6);
  r.evidence = fmt::format(
      "examples/{}.json, exact, {} steps. {}. {} = {}{}. Weights \"kept\" (the file's): {}. "
      "Weights \"degree\": {}. The statement {}.",
      fc.example, kept.scenario.steps, what, safe_name, IntervalText(kept.safe),
      fc.printed_safe.empty() ? "" : fmt::format(" (printed {})", fc.printed_safe), Outcome(kept),
      Outcome(degree),
      holds_kept == holds_degree ? "holds the same under both weight policies"
                                 : fmt::format("depends on the weights: it {} under \"degree\"",
                                               holds_degree ? "holds" : "fails"));
  const bool attained = kept.lowest == kept.safe.lo || kept.highest == kept.safe.hi;
  r.margins.push_back(
      {"the normal positions over the run (weights \"kept\")",
       fmt::format("{} = [{}, {}]", safe_name, Decimal(kept.safe.lo), Decimal(kept.safe.hi)),
       fmt::format("[{}, {}]", FormatSignificant(kept.lowest, 6),
                   FormatSignificant(kept.highest, 6)),
       false, attained ? "the bound, attained" : ""});
  const SimRun& paired = Cached(context, EmbeddedScenario(fc.paired));
  r.control = Control{
      fmt::format("The statement holds of the paired figure's run (examples/{}.json)", fc.paired),
      true, !statement(paired), fmt::format("There: {}.", Outcome(paired))};
  if (UsesUpdateAtZero(kept.scenario)) {
    const SimRun& without = Cached(context, WithoutUpdateAtZero(kept.scenario));
    if (statement(without) != holds_kept || Final(without) != Final(kept))
      r.conventions.push_back(
          {"every normal agent updates at k = 0 (the paper gives only the periods and offsets)",
           fmt::format("{}; the statement {}", Outcome(kept), holds_kept ? "holds" : "fails"),
           fmt::format("{}; the statement {}", Outcome(without),
                       statement(without) ? "holds" : "fails")});
  }
  Figure figure{Slug(label), fc.caption, &kept.scenario, &kept.positions, kept.safe, safe_name};
  r.files = DrawFigure(context, figure);
  r.files.push_back(context.Write("evidence/" + fc.example + ".json", ToJson(kept.scenario)));
  return r;
}

ClaimResult SyncSafety(ClaimContext& context) {
  const Scenario s = EmbeddedScenario("paper-sync-dpmsr");
  const Interval safe = SafetyInterval(s);
  ClaimResult r;
  r.values["S exact"] = IntervalText(safe);
  r.values["S printed"] = "[0.19, 8.54]";
  const bool same = AsPrinted(safe.lo) == "0.19" && AsPrinted(safe.hi) == "8.54";
  r.status = same ? ClaimStatus::kReproduced : ClaimStatus::kDiffers;
  r.evidence = fmt::format(
      "By `eqn:  SafetyInterval` over the normal agents 2-5 (x = 4, 2.5, 1, 8; v = -6, -5, 1, 4; "
      "T - alpha T^2/2 = 0.13485): S = {}, printed [0.19, 8.54]; rounded as printed: [{}, {}].",
      IntervalText(safe), AsPrinted(safe.lo), AsPrinted(safe.hi));
  // Control: the interval over every agent, malicious agent 1 (x = 10)
  // included, which the definition excludes.
  Scenario all = s;
  all.malicious.clear();
  const Interval every = SafetyInterval(all);
  r.control = Control{
      "S taken over every agent, the malicious agent 1 included, is the printed [0.19, 8.54]", true,
      !(AsPrinted(every.lo) == "0.19" && AsPrinted(every.hi) == "8.54"),
      fmt::format("Over every agent S = {}, rounded [{}, {}].", IntervalText(every),
                  AsPrinted(every.lo), AsPrinted(every.hi))};
  r.files.push_back(context.Write("evidence/paper-sync-dpmsr.json", ToJson(s)));
  return r;
}

ClaimResult AsyncSafety(ClaimContext& context) {
  const Scenario s = EmbeddedScenario("paper-async-dpmsr");
  const Interval safe = DelaySafetyInterval(s);
  const Rational c = s.T - s.alpha * s.T * s.T / 2;
  const Rational with_malicious = Rational(10) + Rational(4) * c;
  ClaimResult r;
  r.values["S_tau exact"] = IntervalText(safe);
  r.values["S_tau printed"] = "[0.865, 10.54]";
  r.values["10 + 4 (T - alpha T^2/2)"] = Decimal(with_malicious);
  const bool same = AsPrinted(safe.lo) == "0.87" && AsPrinted(safe.hi) == "10.5" &&
                    FormatSignificant(safe.hi, 4) == "10.54";
  r.status = same ? ClaimStatus::kReproduced : ClaimStatus::kDiffers;
  r.evidence = fmt::format(
      "By `eqn:  DelaySafetyInterval` over the normal agents 1, 2, 3, 5 (x = 4, 10, 8, 1; v = 0, "
      "-1, -1, 3; T - alpha T^2/2 = {}): S_tau = {}; printed [0.865, 10.54]. The lower end "
      "matches; the printed upper end is 10 + 4 (T - alpha T^2/2) = {}, which uses v = 4, the "
      "initial velocity of the malicious agent 4, excluded by the definition.",
      FormatSignificant(c, 6), IntervalText(safe), FormatSignificant(with_malicious, 6));
  // Control (a nearby true statement): the same arithmetic with the
  // malicious agent's velocity v_4[0] = 4 let into the maximum gives the
  // printed upper end.
  Scenario all = s;
  all.malicious.clear();
  const Interval with_4 = DelaySafetyInterval(all);
  r.control = Control{"With v_4[0] = 4 let into the maximum, the upper end is the printed 10.54",
                      false, FormatSignificant(with_4.hi, 4) != "10.54",
                      fmt::format("Over agents 1-5: S_tau = {}.", IntervalText(with_4))};
  r.files.push_back(context.Write("evidence/paper-async-dpmsr.json", ToJson(s)));
  return r;
}

ClaimResult Tau(ClaimContext& context) {
  // The least tau the engine accepts for these update times: it refuses a
  // scenario whose held samples would be older than tau (`eqn:delay_tau`).
  Scenario s = EmbeddedScenario("paper-async-dpmsr");
  int64_t least = -1;
  for (int64_t tau = 0; tau <= 12 && least < 0; ++tau) {
    Scenario t = s;
    t.tau = tau;
    t.history.clear();
    try {
      ExactEngine e(t);
      while (e.k() < 48) e.Step();
      least = tau;
    } catch (const InputError&) {
    } catch (const std::invalid_argument&) {
    }
  }
  ClaimResult r;
  r.values["least tau"] = std::to_string(least);
  r.status = least == 11 ? ClaimStatus::kReproduced : ClaimStatus::kDiffers;
  r.evidence = fmt::format(
      "With updates every 12 steps (offsets 6, 9, 11, 4) and no delay at update times, an agent "
      "holds its samples for up to 11 steps: the least tau the engine accepts for the run "
      "(it refuses held samples older than tau, `eqn:delay_tau`) is {}.",
      least);
  Scenario ten = s;
  ten.tau = 10;
  ten.history.clear();
  std::string refusal;
  try {
    ExactEngine e(ten);
    while (e.k() < 48) e.Step();
  } catch (const InputError& error) {
    refusal = error.what();
  } catch (const std::invalid_argument& error) {
    refusal = error.what();
  }
  r.control = Control{"The run keeps its delays within tau = 10", true, !refusal.empty(),
                      refusal.empty() ? "The engine accepted it." : "Refused: " + refusal};
  r.files.push_back(context.Write("evidence/paper-async-dpmsr.json", ToJson(s)));
  return r;
}

// Agent 4's positions by the text's input u_4[k] = ((-1)^k / T^2)(-40T +
// 14(2k + 1)) from x_4[0] = 9, v_4[0] = 4, exactly.
std::vector<Rational> FormulaPositions(const Scenario& s, int64_t steps) {
  Rational x = s.x0[3], v = s.v0[3];
  std::vector<Rational> out;
  for (int64_t k = 0; k < steps; ++k) {
    const Rational u = Rational(k % 2 == 0 ? 1 : -1) / (s.T * s.T) *
                       (Rational(-40) * s.T + Rational(14) * Rational(2 * k + 1));
    x = x + s.T * v + s.T * s.T / 2 * u;
    v = v + s.T * u;
    out.push_back(x);
  }
  return out;
}

ClaimResult U4(ClaimContext& context) {
  const Scenario s = EmbeddedScenario("paper-async-dpmsr");
  const std::vector<Rational> x = FormulaPositions(s, 4);
  ClaimResult r;
  for (int k = 0; k < 4; ++k)
    r.values[fmt::format("x_4[{}] by the formula", k + 1)] = FormatExact(x[k]);
  const bool oscillates = x[0] == 9 && x[1] == 2 && x[2] == 9 && x[3] == 2;
  r.status = oscillates ? ClaimStatus::kReproduced : ClaimStatus::kDiffers;
  r.evidence = fmt::format(
      "From x_4[0] = 9, v_4[0] = 4, T = 0.3 the input gives x_4[1..4] = {}, {}, {}, {} (exact), "
      "not the oscillation 9, 2, 9, 2 the text describes (x_4[1] = 9 + 0.3 * 4 + 0.045 (-12 + "
      "14) / 0.09 = 11.2): the formula and the stated initial state disagree. The examples give "
      "the oscillation directly as positions (x_4[2k+1] = 9, x_4[2k] = 2 for k >= 1); claim "
      "`fig:asyncposnotrobust (3.7)` shows the runs under each reading.",
      FormatSignificant(x[0], 6), FormatSignificant(x[1], 6), FormatSignificant(x[2], 6),
      FormatSignificant(x[3], 6));
  // Control (a nearby true statement): the integration against the hand
  // calculation of x_4[1] = 9 + 0.3 * 4 + (0.09 / 2) (2 / 0.09) = 11.2.
  r.control = Control{"The integration gives x_4[1] = 11.2, as by hand", false,
                      x[0] != Rational(56, 5), fmt::format("x_4[1] = {}.", FormatExact(x[0]))};
  r.files.push_back(context.Write("evidence/paper-async-dpmsr.json", ToJson(s)));
  return r;
}

// The asynchronous example under each choice of what the text leaves open:
// agent 4's motion (the described oscillation, the example; the same with
// the phases exchanged; the text's formula for u_4 literally) and whether
// every normal agent updates at k = 0 (the scenario format's convention).
ClaimResult ThreePointSeven(ClaimContext& context) {
  const Scenario base = EmbeddedScenario("paper-async-dpmsr");
  struct Motion {
    std::string name, why;
    Scenario s;
  };
  std::vector<Motion> motions;
  motions.push_back({"oscillation 9, 2 (the example)",
                     "what the text says agent 4 does, x_4[2k+1] = 9 and x_4[2k] = 2", base});
  Scenario swapped = base;
  swapped.malicious[0].positions = {Rational(2), Rational(9)};
  motions.push_back(
      {"phases exchanged (2, 9)", "the text's parity with x_4[0] = 9 unused", swapped});
  Scenario formula = base;
  formula.malicious[0].positions = FormulaPositions(base, base.steps);
  motions.push_back(
      {"the text's u_4 literally", "the printed formula from the printed initial state", formula});
  ClaimResult r;
  std::vector<std::string> outcomes, split, agreed, near;
  bool near_37 = false;
  const auto is_near = [](const SimRun& run) {
    const Rational x1 = run.positions.back()[0], x5 = run.positions.back()[4];
    return abs(x1 - Rational(37, 10)) < Rational(1, 10) &&
           abs(x5 - Rational(37, 10)) < Rational(1, 10);
  };
  for (size_t i = 0; i < motions.size(); ++i) {
    for (const bool at_zero : {true, false}) {
      const Scenario scenario = at_zero ? motions[i].s : WithoutUpdateAtZero(motions[i].s);
      const SimRun& run = Cached(context, scenario);
      const bool close = is_near(run);
      const std::string name =
          fmt::format("{}, {}", motions[i].name,
                      at_zero ? "every agent updating at k = 0" : "no update at k = 0");
      if (i == 0 && at_zero) {
        near_37 = close;
        r.values["agent 1 at the end"] = FormatSignificant(run.positions.back()[0], 6);
        r.values["agent 5 at the end"] = FormatSignificant(run.positions.back()[4], 6);
      }
      if (i == 0 && !at_zero) {
        r.values["agent 1 at the end, no update at k = 0"] =
            FormatSignificant(run.positions.back()[0], 6);
        r.values["agent 5 at the end, no update at k = 0"] =
            FormatSignificant(run.positions.back()[4], 6);
      }
      outcomes.push_back(fmt::format("{} ({}): {}", name, motions[i].why, Outcome(run)));
      r.readings.push_back(
          {name, close,
           fmt::format("{}; agents 1 and 5 {} 3.7", Outcome(run), close ? "near" : "not near")});
      (Agreed(run) ? agreed : split).push_back(name);
      if (close) near.push_back(name);
      const std::string stem =
          fmt::format("paper-async-dpmsr{}{}",
                      i == 0 ? "" : fmt::format("-agent4-{}", i == 1 ? "swapped" : "formula"),
                      at_zero ? "" : "-no-update-at-0");
      r.files.push_back(context.Write("evidence/" + stem + ".json", ToJson(scenario)));
      if (i > 0 && at_zero) {
        Figure figure{"fig-asyncposnotrobust-agent4-" + std::string(i == 1 ? "swapped" : "formula"),
                      "Asynchronous DP-MSR over Fig. 1, agent 4 " + motions[i].name,
                      &run.scenario,
                      &run.positions,
                      run.safe,
                      "S_tau"};
        for (const std::string& f : DrawFigure(context, figure)) r.files.push_back(f);
      }
      if (i == 0 && !at_zero)
        r.conventions.push_back(
            {"every normal agent updates at k = 0",
             fmt::format("agents 1 and 5 end at {} and {}", r.values["agent 1 at the end"],
                         r.values["agent 5 at the end"]),
             fmt::format("{} (file {}.json)", Outcome(run), stem)});
    }
  }
  r.status = near_37 ? ClaimStatus::kReproduced : ClaimStatus::kUnderdetermined;
  if (!near_37)
    r.missing =
        "agent 4's positions before its oscillation (the printed u_4 contradicts the printed "
        "x_4[0], v_4[0]: claim `sect: simulations (u_4)`), whether the normal agents update at "
        "k = 0 (only the periods and offsets are given) and the weights a_ij (runs of both "
        "policies in claim `fig:asyncposnotrobust`).";
  r.evidence = fmt::format(
      "The text reports agents 1 and 5 around 3.7. Runs exactly, 400 steps, weights \"kept\", "
      "under each choice of the data the text leaves open: {}. Agents 1 and 5 near 3.7 under: "
      "{}. Two groups, no consensus, under: {}; consensus under: {}. So whether the attack "
      "succeeds at all depends on the phase of agent 4's motion relative to the update times, "
      "which the text fixes only by x_4[2k] = 2, x_4[2k+1] = 9.",
      fmt::join(outcomes, "; "), near.empty() ? "none" : fmt::format("{}", fmt::join(near, ", ")),
      split.empty() ? "none" : fmt::format("{}", fmt::join(split, ", ")),
      agreed.empty() ? "none" : fmt::format("{}", fmt::join(agreed, ", ")));
  // Control (a nearby true statement, the same test of the final positions):
  // agents 2 and 3 end near 9 in the example's run.
  const SimRun& example = Cached(context, base);
  const Rational x2 = example.positions.back()[1], x3 = example.positions.back()[2];
  const bool near_9 = abs(x2 - 9) < Rational(1, 10) && abs(x3 - 9) < Rational(1, 10);
  r.control = Control{"Agents 2 and 3 remain around 9 (the same test of the final positions)",
                      false, !near_9,
                      fmt::format("x2 = {}, x3 = {} at k = 400.", FormatSignificant(x2, 6),
                                  FormatSignificant(x3, 6))};
  return r;
}

}  // namespace

void AddSimulationChecks(CheckTable& t) {
  t["sect: simulations (sync S)"] = SyncSafety;
  t["sect: simulations (async S_tau)"] = AsyncSafety;
  t["sect: simulations (tau = 11)"] = Tau;
  t["sect: simulations (u_4)"] = U4;
  t["fig:asyncposnotrobust (3.7)"] = ThreePointSeven;
  t["fig:syncposconventional"] = [](ClaimContext& c) {
    return FigureRun(
        c, "fig:syncposconventional",
        {"paper-sync-conventional", "Conventional algorithm over a (2,2)-robust graph",
         "[0.19, 8.54]", "paper-sync-dpmsr"},
        [](const SimRun& r) {
          bool near_10 = true;
          for (int i = 1; i < 5; ++i)
            near_10 = near_10 && abs(r.positions.back()[i] - 10) < Rational(1, 100);
          return !r.stayed && near_10;
        },
        "Statement: the normal agents agree by following the malicious agent 1 (at 10) and leave "
        "S");
  };
  t["fig:syncposrobust"] = [](ClaimContext& c) {
    return FigureRun(
        c, "fig:syncposrobust",
        {"paper-sync-dpmsr", "Synchronous DP-MSR over a (2,2)-robust graph", "[0.19, 8.54]",
         "paper-sync-conventional"},
        [](const SimRun& r) { return r.stayed && Agreed(r); },
        "Statement: consensus inside S, unaffected by agent 1");
  };
  t["fig:syncposnotrobust"] = [](ClaimContext& c) {
    const Scenario s = EmbeddedScenario("paper-sync-not-robust");
    const bool robust = IsRobust(s.graph, 2, 2);
    const int degree = s.graph.in_degree(4);
    ClaimResult r = FigureRun(
        c, "fig:syncposnotrobust",
        {"paper-sync-not-robust", "Synchronous DP-MSR over a non-robust graph", "[0.19, 8.54]",
         "paper-sync-dpmsr"},
        [robust, degree](const SimRun& run) {
          return !robust && degree == 2 && !run.agent5_updated && !Agreed(run);
        },
        fmt::format("Statement: without edge (2,5) the graph is not (2,2)-robust (decided: {}), "
                    "agent 5 has two neighbours ({}) and never updates, and there is no consensus",
                    robust ? "robust" : "not robust", degree));
    r.values["(2,2)-robust"] = robust ? "yes" : "no";
    r.values["in-degree of agent 5"] = std::to_string(degree);
    return r;
  };
  t["fig:asyncposnotrobust"] = [](ClaimContext& c) {
    return FigureRun(
        c, "fig:asyncposnotrobust",
        {"paper-async-dpmsr", "Asynchronous DP-MSR over a (2,2)-robust graph", "[0.865, 10.54]",
         "paper-async-complete"},
        [](const SimRun& r) {
          return !Agreed(r) && abs(r.positions.back()[1] - 9) < Rational(1, 100) &&
                 abs(r.positions.back()[2] - 9) < Rational(1, 100);
        },
        "Statement: no consensus; agents 2 and 3 stay around 9 (agent 4 oscillating 9, 2)");
  };
  t["fig:asyncposrobust"] = [](ClaimContext& c) {
    return FigureRun(
        c, "fig:asyncposrobust",
        {"paper-async-complete", "Asynchronous DP-MSR over a 3-robust graph", "[0.865, 10.54]",
         "paper-async-dpmsr"},
        [](const SimRun& r) { return r.stayed && Agreed(r); },
        "Statement: consensus (inside S_tau) over the complete graph");
  };
}

}  // namespace dpmsr
