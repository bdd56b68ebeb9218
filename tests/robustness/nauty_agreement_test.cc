// The exhaustive baseline and every variant of algorithm_variants.h (the
// branch and bound, the SAT search and the portfolio in each of its
// pairings, with threads from the start) must give the same profile on
// every graph nauty-geng produces for n <= 8 (undirected graph6,
// read as symmetric digraphs) and on the 9608 digraphs of
// `nauty-geng 5 | nauty-directg`; every witness must pass the independent
// certificate checker; the Lemma's inequalities between profile entries are
// checked on every graph too. So are the sufficient conditions
// (sufficient_conditions.h): every proof passes its checker and claims no
// entry above the exhaustive profile, and the seed condition at r = 1 holds
// exactly on the 1-robust graphs. Graph counts: OEIS A000088 and A000273.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "robustness/graph_io.h"
#include "robustness/profile_lemmas.h"
#include "robustness/robustness.h"
#include "robustness/sufficient_conditions.h"
#include "test_support/algorithm_variants.h"
#include "test_support/child_process.h"
#include "test_support/external_tool.h"
#include "test_support/robustness_checks.h"

namespace dpmsr {
namespace {

// Compares the algorithms on every graph; returns the number of graphs.
int CheckAll(const std::string& command, GraphFormat format) {
  const std::string text = test::RunShell(command).out;
  if (text.empty()) {
    ADD_FAILURE() << "no output from '" << command << "': is Debian's nauty package installed?";
    return 0;
  }
  std::vector<Digraph> graphs = ReadGraphs(text, format, command);
  RobustnessOptions ex;
  ex.algorithm = RobustnessAlgorithm::kExhaustive;
  const std::vector<test::AlgorithmVariant> others = test::AlgorithmVariants();
  int index = 0;
  for (const Digraph& g : graphs) {
    ++index;
    std::vector<RobustnessProfile> profiles = {ComputeProfile(g, ex)};
    for (const test::AlgorithmVariant& o : others) {
      profiles.push_back(ComputeProfile(g, o.options));
      const RobustnessProfile& a = profiles.front();
      const RobustnessProfile& b = profiles.back();
      EXPECT_TRUE(a.complete() && b.complete());
      EXPECT_EQ(a.s_upper, b.s_upper)
          << command << " graph " << index << ", " << o.name << ": " << ToEdgeList(g);
      EXPECT_EQ(a.max_r_upper, b.max_r_upper);
    }
    for (const RobustnessProfile& p : profiles) {
      EXPECT_EQ(test::CheckProfileWitnesses(g, p), "") << command << " graph " << index;
    }
    for (const RobustnessProof& proof : ProveRobustness(g, int64_t{1} << 40)) {
      EXPECT_EQ(CheckRobustnessProof(g, proof), "") << command << " graph " << index;
      for (int r = 1; r <= static_cast<int>(profiles.front().s_upper.size()); ++r) {
        EXPECT_LE(ProvenS(proof, r, g.num_agents()), profiles.front().s_upper[r - 1])
            << command << " graph " << index << ", r = " << r << ", " << ProofKindName(proof.kind)
            << " proof of r = " << proof.r << ": " << ToEdgeList(g);
      }
    }
    EXPECT_EQ(FindPercolatingSeed(g, 1, int64_t{1} << 40).has_value(),
              profiles.front().s_upper[0] >= 1)
        << command << " graph " << index;
    // Lemma `lemma:robust graphs` on every graph.
    const std::vector<int>& p = profiles.front().s_upper;
    EXPECT_EQ(CheckLemmaIMonotone(p), "") << command << " graph " << index;
    EXPECT_EQ(CheckLemmaIITradeRForS(p, g.num_agents()), "") << command << " graph " << index;
    EXPECT_EQ(CheckRPlusSMinusOneImpliesRS(p), "") << command << " graph " << index;
    if (testing::Test::HasFailure()) break;
  }
  return static_cast<int>(graphs.size());
}

TEST(NautyAgreement, AllGraphsUpTo7Agents) {
  DPMSR_REQUIRE_TOOL("nauty-geng", "nauty");
  const int kGraphs[] = {0, 1, 2, 4, 11, 34, 156, 1044};
  for (int n = 1; n <= 7; ++n) {
    EXPECT_EQ(CheckAll("nauty-geng -q " + std::to_string(n), GraphFormat::kGraph6), kGraphs[n])
        << n;
  }
}

// The largest family (most of the test's time): the Release stage only.
TEST(NautyAgreement, AllGraphsOn8Agents) {
  DPMSR_REQUIRE_TOOL("nauty-geng", "nauty");
  EXPECT_EQ(CheckAll("nauty-geng -q 8", GraphFormat::kGraph6), 12346);
}

TEST(NautyAgreement, AllDigraphsOn5Agents) {
  DPMSR_REQUIRE_TOOL("nauty-geng", "nauty");
  EXPECT_EQ(CheckAll("nauty-geng -q 5 | nauty-directg -q", GraphFormat::kDigraph6), 9608);
}

TEST(NautyAgreement, Connected6AgentGraphs) {
  DPMSR_REQUIRE_TOOL("nauty-geng", "nauty");
  EXPECT_EQ(CheckAll("nauty-geng -q -c 6", GraphFormat::kGraph6), 112);
}

}  // namespace
}  // namespace dpmsr
