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
#include "test_support/external_tool.h"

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
  EXPECT_EQ(r.values.at("3-robust undirected graphs on 5 agents"), "2");
  ASSERT_EQ(r.readings.size(), 2u);
  for (const Reading& reading : r.readings) EXPECT_FALSE(reading.holds) << reading.reading;
  EXPECT_TRUE(Wrote(r, "evidence/k5-without-5-4.edgelist"));
  EXPECT_TRUE(Wrote(r, "evidence/k5-without-4-5-undirected.edgelist"));
  DPMSR_REQUIRE_TOOL("nauty-directg", "nauty");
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
  const ClaimResult robust = Check("Prop: Asynch2frobust ((f+1,f+1)-robust)");
  EXPECT_EQ(robust.status, ClaimStatus::kRefuted);
  for (const Reading& reading : robust.readings) EXPECT_FALSE(reading.holds) << reading.reading;
  // G2 agents receive 2f (G1) + f - 1 (G2) = 2 < 3 = 2f + 1 for f = 1: the
  // printed bound differs from the paper's own degree d_i = |N_i|, and holds
  // only for f >= 2 or with the agent itself counted.
  const ClaimResult degree = Check("Prop: Asynch2frobust (minimum degree)");
  EXPECT_EQ(degree.status, ClaimStatus::kDiffers);
  EXPECT_EQ(degree.values.at("minimum in-degree, f = 1"), "2");
  EXPECT_EQ(degree.values.at("minimum in-degree, f = 2"), "5");
  ASSERT_EQ(degree.readings.size(), 4u);
  EXPECT_FALSE(degree.readings[0].holds);
  EXPECT_TRUE(degree.readings[1].holds);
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
  // connected: the smallest counterexample to the strong reading, while the
  // spanning-tree and undirected readings hold.
  const ClaimResult r = Check("lemma:robust graphs (iii) r-connected");
  EXPECT_EQ(r.status, ClaimStatus::kReadingDependent);
  ASSERT_EQ(r.readings.size(), 3u);
  EXPECT_TRUE(r.readings[0].holds);
  EXPECT_TRUE(r.readings[1].holds);
  EXPECT_FALSE(r.readings[2].holds);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_NE(r.readings[2].outcome.find("the digraph on 2 agents with edge 1->2"),
            std::string::npos);
}

// Every check of the file runs a control that comes out as a sound check
// must decide it, and every claim not reproduced names how its
// counterexample meets each hypothesis.
TEST_F(RobustnessClaimsTest, ControlsAndHypotheses) {
  for (const char* label :
       {"(def:robustgraph)", "lemma:robust graphs (i)", "lemma:robust graphs (ii)",
        "lemma:robust graphs (iii) r-connected", "lemma:robust graphs (iii) not conversely",
        "lemma:robust graphs (iv)", "lemma:robust graphs (v) bound",
        "lemma:robust graphs (v) complete", "lemma:robust graphs (moreover)", "fig:robustgraph",
        "sect: simulations (only 3-robust)", "Prop: Asynch2frobust (2f-robust)",
        "Prop: Asynch2frobust ((f+1,f+1)-robust)", "Prop: Asynch2frobust (minimum degree)",
        "remark: added links"}) {
    const ClaimResult r = Check(label);
    ASSERT_TRUE(r.control.has_value()) << label;
    EXPECT_TRUE(r.control->AsExpected()) << label << ": " << r.control->evidence;
    // A reading-dependent claim holds under its first reading, and its
    // control is a nearby false statement of that reading.
    const bool holds =
        r.status == ClaimStatus::kReproduced || r.status == ClaimStatus::kReadingDependent;
    EXPECT_EQ(r.control->expect_refuted, holds) << label;
    if (r.status != ClaimStatus::kReproduced) {
      EXPECT_FALSE(r.hypotheses.empty()) << label;
    }
  }
}

}  // namespace
}  // namespace dpmsr
