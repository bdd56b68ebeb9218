// The symbolic proofs of docs/proofs.md (proofs/matrix_proofs.h): every
// proof must come back with its expected answer ("unsat" for a proof, "sat"
// where a counterexample must exist); "unknown" fails with Z3's reason.
// The necessity witnesses are confirmed on the exact engine.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "proofs/matrix_proofs.h"

namespace dpmsr {
namespace {

void ExpectPassed(const std::vector<ProofResult>& proofs, size_t count) {
  EXPECT_EQ(proofs.size(), count);
  for (const ProofResult& p : proofs) {
    fmt::print("proof {}: Z3 says {} in {:.1f} ms (expected {})\n", p.name, p.answer,
               p.milliseconds, p.expected);
    EXPECT_TRUE(p.passed()) << p.name << ": Z3 says " << p.answer << ", expected " << p.expected
                            << (p.model.empty() ? "" : "; model " + p.model);
  }
}

TEST(MatrixProofs, PositionUpdates) { ExpectPassed(PositionUpdatesProofs(), 8); }

TEST(MatrixProofs, DelayFinalEqu) { ExpectPassed(DelayFinalEquProofs(), 2); }

TEST(MatrixProofs, DelayFinalEquPrintedIndex) { ExpectPassed(PrintedIndexProofs(), 3); }

TEST(MatrixProofs, SafetyStep) { ExpectPassed(SafetyStepProofs(3), 4); }

class NecessityTest : public ::testing::TestWithParam<bool> {};

TEST_P(NecessityTest, Z3FindsANegativeEntryAndTheEngineBuildsIt) {
  const bool below = GetParam();
  const NecessityWitness w = AlphaTNecessity(below);
  ExpectPassed({w.proof}, 1);
  ASSERT_TRUE(w.proof.passed());
  fmt::print("  T = {}, alpha = {}, a = {}: entry {}\n", FormatExact(w.T), FormatExact(w.alpha),
             FormatExact(w.weight), FormatExact(w.entry));
  // Outside eqn:alpha_T on the side asked, and the entry negative.
  const Rational alpha_T = w.alpha * w.T, half_T2 = w.T * w.T / 2;
  if (below) {
    EXPECT_LT(alpha_T, 1 + half_T2);
  } else {
    EXPECT_GT(alpha_T, 2 - half_T2);
  }
  EXPECT_LT(w.entry, 0);
  const EngineEntry built = BuildOnEngine(w, below);
  EXPECT_TRUE(built.failures.empty()) << built.failures.front();
  EXPECT_EQ(built.entry, w.entry);
}

INSTANTIATE_TEST_SUITE_P(BothSidesOfAlphaT, NecessityTest, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return std::string(info.param ? "Below" : "Above");
                         });

}  // namespace
}  // namespace dpmsr
