// The exhaustive baseline and every variant of algorithm_variants.h (the
// branch and bound, the SAT search and the portfolio in each of its
// pairings, with threads from the start) must give the same profile on
// every graph nauty-geng produces for n <= 8 (undirected graph6,
// read as symmetric digraphs) and on the 9608 digraphs of
// `nauty-geng 5 | nauty-directg`; every witness must pass the independent
// certificate checker; the Lemma's inequalities between profile entries are
// checked on every graph too. Graph counts: OEIS A000088 and A000273.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "robustness/graph_io.h"
#include "robustness/robustness.h"
#include "tests/robustness/algorithm_variants.h"

namespace dpmsr {
namespace {

std::string Run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"),
                                             pclose);
  if (!pipe) return "";
  std::string out;
  char buf[65536];
  size_t got;
  while ((got = fread(buf, 1, sizeof buf, pipe.get())) > 0) out.append(buf, got);
  return out;
}

// Compares the algorithms on every graph; returns the number of graphs.
int CheckAll(const std::string& command, GraphFormat format) {
  std::string text = Run(command + " 2>/dev/null");
  if (text.empty()) {
    ADD_FAILURE() << "no output from '" << command
                  << "': is Debian's nauty package installed?";
    return 0;
  }
  std::vector<Digraph> graphs = ReadGraphs(text, format, command);
  RobustnessOptions ex;
  ex.algorithm = RobustnessAlgorithm::kExhaustive;
  const std::vector<test::AlgorithmVariant> others =
      test::AlgorithmVariants();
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
          << command << " graph " << index << ", " << o.name
          << ": " << ToEdgeList(g);
      EXPECT_EQ(a.max_r_upper, b.max_r_upper);
    }
    for (const RobustnessProfile& pr : profiles) {
      const RobustnessProfile* p = &pr;
      for (size_t i = 0; i < p->s_upper.size(); ++i) {
        int r = static_cast<int>(i) + 1;
        if (p->s_upper[i] == g.num_agents()) {
          EXPECT_FALSE(p->witness[i].has_value());
          continue;
        }
        EXPECT_TRUE(p->witness[i].has_value());
        if (!p->witness[i]) continue;
        EXPECT_EQ(p->witness[i]->cost(), p->s_upper[i]);
        EXPECT_EQ(CheckCertificate(g, r, p->s_upper[i] + 1, *p->witness[i]), "");
      }
    }
    // Lemma `lemma:robust graphs` on every graph: (i) s_max non-increasing
    // in r, (ii) (r,s) => (r-1,s+1), and (r+s-1)-robust => (r,s)-robust.
    const std::vector<int>& p = profiles.front().s_upper;
    const int n = g.num_agents();
    for (size_t i = 1; i < p.size(); ++i) {
      EXPECT_LE(p[i], p[i - 1]) << "Lemma (i), graph " << index;
      if (p[i] >= 1) {
        EXPECT_GE(p[i - 1], std::min(n, p[i] + 1)) << "Lemma (ii)";
      }
    }
    for (int r = 1; r <= static_cast<int>(p.size()); ++r) {
      for (int s = 1; r + s - 1 <= static_cast<int>(p.size()); ++s) {
        if (p[r + s - 2] >= 1) {
          EXPECT_GE(p[r - 1], s) << "(r+s-1) => (r,s)";
        }
      }
    }
    if (testing::Test::HasFailure()) break;
  }
  return static_cast<int>(graphs.size());
}

TEST(NautyAgreement, AllGraphsUpTo8Agents) {
  const int kGraphs[] = {0, 1, 2, 4, 11, 34, 156, 1044, 12346};
  for (int n = 1; n <= 8; ++n) {
    EXPECT_EQ(CheckAll("nauty-geng -q " + std::to_string(n), GraphFormat::kGraph6),
              kGraphs[n])
        << n;
  }
}

TEST(NautyAgreement, AllDigraphsOn5Agents) {
  EXPECT_EQ(CheckAll("nauty-geng -q 5 | nauty-directg -q", GraphFormat::kDigraph6),
            9608);
}

TEST(NautyAgreement, Connected6AgentGraphs) {
  EXPECT_EQ(CheckAll("nauty-geng -q -c 6", GraphFormat::kGraph6), 112);
}

}  // namespace
}  // namespace dpmsr
