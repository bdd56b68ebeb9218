// A program outside the project, built against the installed dpmsr package
// (tests/consumer/CMakeLists.txt). It runs the paper's synchronous example
// (Section `sect: simulations`, the embedded examples/paper-sync-dpmsr.json)
// on the exact engine and decides the robustness of the Fig. 1 graph, and
// checks both against the paper and hand calculation: the safety interval,
// the first step, the normal agents inside S and agreeing, the double
// engine within 1e-9 of the exact one, (2,2)-robust but neither 3-robust nor
// (2,3)-robust with a certificate checked here. Exits 0 when every check
// holds, else 1 after printing each failed one.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "claims/embedded_data.h"
#include "model/rational.h"
#include "model/scenario.h"
#include "model/scenario_json.h"
#include "optimized/fast_engine.h"
#include "reference/exact_engine.h"
#include "reference/safety_interval.h"
#include "robustness/constructions.h"
#include "robustness/robustness.h"

namespace {

int failures = 0;

void Expect(bool holds, const std::string& what) {
  if (!holds) {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

dpmsr::Rational Q(const char* text) { return dpmsr::ParseRational(text); }

// The in-neighbour lists of Fig. 1 (0-based): N1 = {2,4}, N2 = {1,4},
// N3 = {2,4,5}, N4 = {1,2}, N5 = {1,2,4} in the paper's 1-based numbering.
const std::vector<std::vector<int>> kFig1InNeighbours = {
    {1, 3}, {0, 3}, {1, 3, 4}, {0, 1}, {0, 1, 3}};

bool HasFig1InNeighbours(const dpmsr::Digraph& g) {
  if (g.num_agents() != 5) return false;
  for (int i = 0; i < 5; ++i) {
    const auto in = g.in_neighbours(i);
    if (std::vector<int>(in.begin(), in.end()) != kFig1InNeighbours[i]) return false;
  }
  return true;
}

// X^r_S by the definition, from the in-neighbour lists of Fig. 1: the agents
// of S with at least r in-neighbours outside S.
std::vector<int> ReachableByHand(const std::vector<int>& s, int r) {
  const std::set<int> in_s(s.begin(), s.end());
  std::vector<int> x;
  for (int i : s) {
    int outside = 0;
    for (int j : kFig1InNeighbours[i]) outside += in_s.count(j) ? 0 : 1;
    if (outside >= r) x.push_back(i);
  }
  std::sort(x.begin(), x.end());
  return x;
}

void CheckExample() {
  const dpmsr::EmbeddedExample* example = nullptr;
  for (const dpmsr::EmbeddedExample& e : dpmsr::EmbeddedExamples()) {
    if (e.name == "paper-sync-dpmsr") example = &e;
  }
  Expect(example != nullptr, "the embedded example paper-sync-dpmsr exists");
  if (example == nullptr) return;
  const dpmsr::Scenario scenario = dpmsr::ParseScenario(example->json, "paper-sync-dpmsr");
  Expect(HasFig1InNeighbours(scenario.graph), "the example's graph is Fig. 1");
  Expect(scenario.steps == 400, "the example runs 400 steps");

  // eqn: SafetyInterval over agents 2..5: T - alpha T^2/2 = 0.3 - 3.67 *
  // 0.09 / 2 = 0.13485; times v = (-6, -5, 1, 4): min -0.8091, max 0.5394;
  // positions in [1, 8]: S = [0.1909, 8.5394] (printed [0.19, 8.54]).
  const dpmsr::Interval s = dpmsr::SafetyInterval(scenario);
  Expect(s.lo == Q("1909/10000"), "S.lo = 1909/10000, got " + dpmsr::FormatExact(s.lo));
  Expect(s.hi == Q("42697/5000"), "S.hi = 42697/5000, got " + dpmsr::FormatExact(s.hi));

  dpmsr::ExactEngine exact(scenario);
  dpmsr::FastEngine fast(scenario);
  exact.Step();
  fast.Step();
  // The first step by hand (T^2/2 = 0.045, f = 1, a = 1/(1 + kept)):
  // agent 2 (x 4, v -6) drops both neighbours 1 and 4: u = 22.02,
  // x = 4 - 1.8 + 0.99090 = 3.1909, v = -6 + 6.606 = 0.606; agent 3 keeps 2
  // only: u = 0.75 + 18.35 = 19.1, x = 1 + 0.8595; agent 4 keeps 2:
  // u = 1.5 - 3.67, x = 1.3 - 0.09765; agent 5 keeps 2: u = -2 - 14.68,
  // x = 9.2 - 0.7506; agent 1 stays at 10.
  const char* first[][2] = {{"10", "0"},
                            {"3.1909", "0.606"},
                            {"1.8595", "0.73"},
                            {"1.20235", "0.349"},
                            {"8.4494", "-1.004"}};
  for (int i = 0; i < 5; ++i) {
    const std::string agent = "agent " + std::to_string(i + 1);
    Expect(exact.position(i) == Q(first[i][0]), agent + " at k = 1: x = " + first[i][0] + ", got " +
                                                    dpmsr::FormatExact(exact.position(i)));
    Expect(exact.velocity(i) == Q(first[i][1]), agent + " at k = 1: v = " + first[i][1] + ", got " +
                                                    dpmsr::FormatExact(exact.velocity(i)));
  }
  // Theorem NecSufSynch: the normal agents stay in S at every step and
  // agree, unaffected by agent 1 at 10 (Fig. `fig:syncposrobust`).
  bool inside = true;
  double largest_gap = 0;
  for (int64_t k = 1; k <= scenario.steps; ++k) {
    if (k > 1) {
      exact.Step();
      fast.Step();
    }
    for (int i = 1; i < 5; ++i) inside = inside && s.Contains(exact.position(i));
    for (int i = 0; i < 5; ++i) {
      largest_gap =
          std::max(largest_gap, std::abs(fast.position(i) - dpmsr::ToDouble(exact.position(i))));
    }
  }
  Expect(inside, "every normal agent inside S at every step");
  Expect(exact.position(0) == 10, "agent 1 at 10 at k = 400");
  dpmsr::Rational lo = exact.position(1), hi = exact.position(1);
  for (int i = 2; i < 5; ++i) {
    lo = std::min(lo, exact.position(i));
    hi = std::max(hi, exact.position(i));
  }
  Expect(hi - lo < Q("1/1000"),
         "the normal agents agree at k = 400: spread " + dpmsr::FormatSignificant(hi - lo, 3));
  Expect(largest_gap < 1e-9, "the double engine within 1e-9 of the exact one");
}

void CheckFig1Robustness() {
  const dpmsr::Digraph g = dpmsr::Fig1Graph();
  Expect(HasFig1InNeighbours(g), "Fig1Graph() has the in-neighbours of Fig. 1");
  // `fig:robustgraph`: (2,2)-robust, not 3-robust.
  Expect(dpmsr::DecideRobustness(g, 2, 2).verdict == dpmsr::Verdict::kRobust,
         "Fig. 1 is (2,2)-robust");
  Expect(dpmsr::DecideRobustness(g, 3, 1).verdict == dpmsr::Verdict::kNotRobust,
         "Fig. 1 is not 3-robust");
  const dpmsr::MaxRResult max_r = dpmsr::MaxRobustness(g);
  Expect(max_r.lower == 2 && max_r.upper == 2, "the largest r with Fig. 1 r-robust is 2");
  // Not (2,3)-robust: the certificate found must hold by the definition.
  const dpmsr::RobustnessDecision d = dpmsr::DecideRobustness(g, 2, 3);
  Expect(d.verdict == dpmsr::Verdict::kNotRobust && d.certificate.has_value(),
         "Fig. 1 is not (2,3)-robust, with a certificate");
  if (d.certificate) {
    const dpmsr::RobustnessPair& p = *d.certificate;
    std::set<int> both(p.s1.begin(), p.s1.end());
    both.insert(p.s2.begin(), p.s2.end());
    Expect(!p.s1.empty() && !p.s2.empty() && both.size() == p.s1.size() + p.s2.size(),
           "the certificate's S1 and S2 are nonempty and disjoint");
    const std::vector<int> x1 = ReachableByHand(p.s1, 2), x2 = ReachableByHand(p.s2, 2);
    Expect(x1 == p.x1 && x2 == p.x2, "the certificate's X sets are those of the definition");
    Expect(x1.size() < p.s1.size() && x2.size() < p.s2.size() && x1.size() + x2.size() < 3,
           "the certificate refutes (2,3)-robustness");
  }
  // The certificate worked by hand: S1 = {2,3,5}, S2 = {1,4}: agents 2 and
  // 5 have 2 in-neighbours outside S1 (1 and 4), agent 3 one (4); agents 1
  // and 4 one each outside S2 (2): X1 = {2,5}, X2 = {}, cost 2 < 3.
  dpmsr::RobustnessPair hand{2, {1, 2, 4}, {0, 3}, {1, 4}, {}};
  Expect(dpmsr::ReachableSet(g, hand.s1, 2) == hand.x1, "X^2 of {2,3,5} is {2,5}");
  Expect(dpmsr::ReachableSet(g, hand.s2, 2).empty(), "X^2 of {1,4} is empty");
  Expect(dpmsr::CheckCertificate(g, 2, 3, hand).empty(), "the hand certificate refutes (2,3)");
  Expect(!dpmsr::CheckCertificate(g, 2, 2, hand).empty(),
         "the hand certificate does not refute (2,2)");
}

}  // namespace

int main() {
  CheckExample();
  CheckFig1Robustness();
  if (failures > 0) {
    std::cerr << "consumer: " << failures << " checks failed\n";
    return 1;
  }
  std::cout << "consumer: the paper's synchronous example and the Fig. 1 robustness checked\n";
  return 0;
}
