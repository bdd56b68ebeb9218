// The robustness claims of the registry, against hand calculation and an
// independent enumeration (nauty's).
#include <filesystem>

#include <gtest/gtest.h>

#include "claims/checks.h"
#include "claims/registry.h"
#include "claims_fixture.h"
#include "robustness/constructions.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"
#include "test_support/child_process.h"

namespace dpmsr {
namespace {

class RobustnessClaimsTest : public ClaimsTest {};

TEST_F(RobustnessClaimsTest, Fig1) {
  const ClaimResult r = Check("fig:robustgraph");
  EXPECT_EQ(r.status, ClaimStatus::kReproduced);
  EXPECT_EQ(r.values.at("(2,2)-robust"), "yes");
  EXPECT_EQ(r.values.at("3-robust"), "no");
  EXPECT_EQ(r.values.at("edges whose removal destroys (2,2)"), "12 of 12");
}

// "The complete graph ... is the only 3-robust graph with 5 nodes": five
// are, counted independently over nauty's 9608 digraphs on 5 agents.
TEST_F(RobustnessClaimsTest, K5IsNotTheOnly3RobustGraph) {
  const ClaimResult r = Check("sect: simulations (only 3-robust)");
  EXPECT_EQ(r.status, ClaimStatus::kRefuted);
  EXPECT_EQ(r.values.at("their edges"), "17, 18, 18, 19, 20");
  EXPECT_EQ(r.values.at("(3,2)-robust"), "1");
  const std::string text = test::RunShell("nauty-geng -q 5 | nauty-directg -q").out;
  ASSERT_FALSE(text.empty()) << "needs nauty-geng and nauty-directg";
  const std::vector<Digraph> all = ReadGraphs(text, GraphFormat::kDigraph6, "directg");
  ASSERT_EQ(all.size(), 9608u);
  int robust = 0;
  for (const Digraph& g : all) robust += IsRobust(g, 3, 1);
  EXPECT_EQ(r.values.at("3-robust digraphs on 5 agents"), std::to_string(robust));
  // By hand, K5 without edge (5,4): a set S with X^3_S empty needs every
  // agent of S to have <= 2 in-neighbours outside S; an agent other than 4
  // has 5 - |S|, so |S| >= 3 unless S = {4, x}, where x has 3 outside; two
  // disjoint sets of size >= 3 do not fit in 5 agents.
  const Digraph k5 = CompleteGraph(5);
  std::vector<Edge> edges;
  for (const Edge& e : k5.edges()) {
    if (!(e == Edge{4, 3})) edges.push_back(e);
  }
  EXPECT_TRUE(IsRobust(Digraph(5, edges), 3, 1));
}

TEST_F(RobustnessClaimsTest, PropositionGraph) {
  EXPECT_EQ(Check("Prop: Asynch2frobust (2f-robust)").status, ClaimStatus::kReproduced);
  EXPECT_EQ(Check("Prop: Asynch2frobust ((f+1,f+1)-robust)").status, ClaimStatus::kRefuted);
  // G2 agents receive 2f (G1) + f - 1 (G2) = 2 < 3 = 2f + 1 for f = 1.
  EXPECT_EQ(Check("Prop: Asynch2frobust (minimum degree)").status, ClaimStatus::kRefuted);
}

TEST_F(RobustnessClaimsTest, LemmaItems) {
  for (const char* label :
       {"(def:robustgraph)", "lemma:robust graphs (i)", "lemma:robust graphs (ii)",
        "lemma:robust graphs (iv)", "lemma:robust graphs (v) bound",
        "lemma:robust graphs (v) complete", "lemma:robust graphs (moreover)",
        "lemma:robust graphs (iii) not conversely", "remark: added links"}) {
    EXPECT_EQ(Check(label).status, ClaimStatus::kReproduced) << label;
  }
  // The single edge 1 -> 2 is 1-robust (a spanning tree) and not strongly
  // connected: the smallest counterexample.
  const ClaimResult r = Check("lemma:robust graphs (iii) r-connected");
  EXPECT_EQ(r.status, ClaimStatus::kRefuted);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_NE(r.evidence.find("on 2 agents with 1 edge(s)"), std::string::npos);
}

}  // namespace
}  // namespace dpmsr
