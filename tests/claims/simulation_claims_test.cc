// The checks of Section `sect: simulations` and of the corollaries' worked
// counterexamples, against the numbers the paper prints and hand
// calculation: T - alpha T^2/2 = 0.3 - 3.67 * 0.09 / 2 = 0.13485.
#include <filesystem>

#include <gtest/gtest.h>

#include "claims/checks.h"
#include "claims/registry.h"
#include "claims_fixture.h"
#include "test_support/external_tool.h"

namespace dpmsr {
namespace {

// The checks draw their figures with gnuplot.
class SimulationClaimsTest : public ClaimsTest {
 protected:
  void SetUp() override { DPMSR_REQUIRE_TOOL("gnuplot", "gnuplot-nox"); }
};

TEST_F(SimulationClaimsTest, SynchronousSafetyIntervalIsThePrintedOne) {
  // Normal agents 2-5: x = 4, 2.5, 1, 8; v = -6, -5, 1, 4:
  // S = [1 - 6 * 0.13485, 8 + 4 * 0.13485] = [0.1909, 8.5394].
  const ClaimResult r = Check("sect: simulations (sync S)");
  EXPECT_EQ(r.status, ClaimStatus::kReproduced);
  EXPECT_EQ(r.values.at("S exact"), "[1909/10000, 42697/5000] = [0.1909, 8.5394]");
}

TEST_F(SimulationClaimsTest, ConventionalLawFollowsTheMaliciousAgent) {
  const ClaimResult r = Check("fig:syncposconventional");
  EXPECT_EQ(r.status, ClaimStatus::kReproduced);
  EXPECT_EQ(r.values.at("stayed inside"), "no");
  EXPECT_TRUE(Wrote(r, "figures/fig-syncposconventional.png"));
  EXPECT_TRUE(Wrote(r, "figures/fig-syncposconventional.svg"));
}

TEST_F(SimulationClaimsTest, SynchronousDpMsrAgreesInsideS) {
  const ClaimResult r = Check("fig:syncposrobust");
  EXPECT_EQ(r.status, ClaimStatus::kReproduced);
  EXPECT_EQ(r.values.at("stayed inside"), "yes");
  EXPECT_LT(std::stod(r.values.at("spread")), 1e-6);
  EXPECT_TRUE(Wrote(r, "figures/fig-syncposrobust.png"));
}

TEST_F(SimulationClaimsTest, WithoutEdge25AgentFiveCannotUpdate) {
  const ClaimResult r = Check("fig:syncposnotrobust");
  EXPECT_EQ(r.status, ClaimStatus::kReproduced);
  EXPECT_EQ(r.values.at("(2,2)-robust"), "no");
  EXPECT_EQ(r.values.at("in-degree of agent 5"), "2");  // "it has only two neighbors"
  EXPECT_GT(std::stod(r.values.at("spread")), 1);
}

TEST_F(SimulationClaimsTest, AsynchronousSafetyIntervalDiffersAtTheUpperEnd) {
  // Normal agents 1, 2, 3, 5: x = 4, 10, 8, 1; v = 0, -1, -1, 3:
  // S_tau = [1 - 0.13485, 10 + 3 * 0.13485] = [0.86515, 10.40455]; the
  // printed 10.54 is 10 + 4 * 0.13485 = 10.5394 (v = 4 of malicious agent 4).
  const ClaimResult r = Check("sect: simulations (async S_tau)");
  EXPECT_EQ(r.status, ClaimStatus::kDiffers);
  EXPECT_EQ(r.values.at("S_tau exact"), "[17303/20000, 208091/20000] = [0.86515, 10.40455]");
  EXPECT_EQ(r.values.at("10 + 4 (T - alpha T^2/2)"), "10.5394");
}

TEST_F(SimulationClaimsTest, UpdatePeriodTwelveGivesTauEleven) {
  const ClaimResult r = Check("sect: simulations (tau = 11)");
  EXPECT_EQ(r.status, ClaimStatus::kReproduced);
  EXPECT_EQ(r.values.at("least tau"), "11");
}

TEST_F(SimulationClaimsTest, TheInputOfAgentFourDoesNotGiveTheOscillation) {
  // x_4[1] = 9 + 0.3 * 4 + (0.09 / 2) (1 / 0.09)(-12 + 14) = 11.2.
  const ClaimResult r = Check("sect: simulations (u_4)");
  EXPECT_EQ(r.status, ClaimStatus::kDiffers);
  EXPECT_EQ(r.values.at("x_4[1] by the formula"), "56/5");
}

TEST_F(SimulationClaimsTest, AsynchronousOverFig1SplitsAndOverK5Agrees) {
  const ClaimResult split = Check("fig:asyncposnotrobust");
  EXPECT_EQ(split.status, ClaimStatus::kReproduced);
  EXPECT_GT(std::stod(split.values.at("spread")), 1);
  const ClaimResult groups = Check("fig:asyncposnotrobust (3.7)");
  EXPECT_EQ(groups.status, ClaimStatus::kUnderdetermined);
  EXPECT_FALSE(groups.missing.empty());
  EXPECT_EQ(groups.readings.size(), 6u);  // three motions of agent 4, with and without k = 0
  EXPECT_GT(std::stod(groups.values.at("agent 1 at the end")), 5);
  // Without the update at k = 0 agent 1 (x = 4, v = 0, in-neighbours 2 and
  // 4) first updates at k = 6 and then at even times only, when agent 4 is
  // at 2 < 4 and agent 2 above 4: it trims both, u = -alpha v = 0, and it
  // never moves.
  EXPECT_EQ(groups.values.at("agent 1 at the end, no update at k = 0"), "4.00000");
  ASSERT_EQ(groups.conventions.size(), 1u);
  EXPECT_TRUE(Wrote(groups, "figures/fig-asyncposnotrobust-agent4-formula.png"));
  EXPECT_TRUE(Wrote(groups, "evidence/paper-async-dpmsr-no-update-at-0.json"));
  const ClaimResult complete = Check("fig:asyncposrobust");
  EXPECT_EQ(complete.status, ClaimStatus::kReproduced);
  EXPECT_LT(std::stod(complete.values.at("spread")), 1e-6);
}

TEST_F(SimulationClaimsTest, CorollarySynchHoldsButItsProofFailsFromTimeZero) {
  const ClaimResult r = Check("cor:Synch");
  EXPECT_EQ(r.status, ClaimStatus::kProofStepFails);
  EXPECT_NE(r.failed_step.find("V(0)"), std::string::npos);
  ASSERT_EQ(r.readings.size(), 2u);
  EXPECT_TRUE(r.readings[0].holds);  // from time 1
  EXPECT_FALSE(r.readings[1].holds);
  EXPECT_FALSE(r.hypotheses.empty());
  EXPECT_EQ(r.values.at("V(0)"), "0");
  EXPECT_NE(r.values.at("V(n_N)"), "0");
  EXPECT_TRUE(Wrote(r, "evidence/cor-synch-initial-velocities.json"));
}

TEST_F(SimulationClaimsTest, TimeVaryingCorollaryHoldsOnlyWhenValuesPersistOverTheLinks) {
  const ClaimResult r = Check("Cor: Time-varying");
  EXPECT_EQ(r.status, ClaimStatus::kReadingDependent);
  ASSERT_EQ(r.readings.size(), 2u);
  EXPECT_TRUE(r.readings[0].holds);   // the last value over each link within tau steps
  EXPECT_FALSE(r.readings[1].holds);  // G0[k] alone at the update time
  ASSERT_TRUE(r.control.has_value());
  EXPECT_TRUE(r.control->AsExpected());
  EXPECT_EQ(r.values.at("outside in-neighbours per piece, at most"), "1");
  EXPECT_EQ(r.values.at("union 3-robust"), "yes");
  EXPECT_TRUE(Wrote(r, "evidence/cor-time-varying-frozen.json"));
}

TEST_F(SimulationClaimsTest, PropositionConclusionHoldsButNotItsProofStep) {
  EXPECT_EQ(Check("Prop: Asynch2frobust").status, ClaimStatus::kReproduced);
  const ClaimResult step = Check("Prop: Asynch2frobust (proof: G4 stays at b)");
  EXPECT_EQ(step.status, ClaimStatus::kProofStepFails);
  EXPECT_NE(step.failed_step.find("G4"), std::string::npos);
}

}  // namespace
}  // namespace dpmsr
