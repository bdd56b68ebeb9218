// `dpmsr verify` end to end through the built binary, on every undirected
// graph on 4 agents (tests/verification/geng4.g6, `nauty-geng -q 4`): each
// graph's class as the exhaustive robustness search (an algorithm the
// verification does not use) decides it, no violation, the summary of three
// concatenated shards equal to that of one run, a violation's frozen attack
// rerunning with `dpmsr simulate` on both engines, and exit status 2 naming
// the option or line for every kind of bad input.
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/text_file.h"
#include "robustness/graph_io.h"
#include "robustness/robustness.h"
#include "test_support/child_process.h"

namespace dpmsr {
namespace {

std::vector<nlohmann::json> JsonLines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

// `dpmsr verify ARGS` as given: its standard output, exit status 0.
std::string VerifyAsGiven(std::vector<std::string> args) {
  args.insert(args.begin(), {DPMSR_BINARY, "verify"});
  const test::ProcessResult r = test::RunProgram(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

// The same with the checks of the recorded runs (one uniform initial
// state, look-ahead 1, one step cap for every tau) unless ARGS choose
// states or only summarize: the counts these tests compare were made so.
std::string Verify(std::vector<std::string> args) {
  const auto given = [&](const char* option) {
    return std::find(args.begin(), args.end(), option) != args.end();
  };
  if (!given("--summarize") && !given("--initial-states")) {
    args.insert(args.end(),
                {"--initial-states", "uniform", "--look-ahead", "1", "--steps-per-tau", "0"});
  }
  return VerifyAsGiven(std::move(args));
}

void ExpectError(std::vector<std::string> args, const std::string& field) {
  args.insert(args.begin(), {DPMSR_BINARY, "verify"});
  const test::ProcessResult r = test::RunProgram(args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.ErrorLine().rfind("error: " + field + ":", 0), 0u) << r.err;
}

bool Exhaustive(const Digraph& g, int r, int s) {
  RobustnessOptions options;
  options.algorithm = RobustnessAlgorithm::kExhaustive;
  return DecideRobustness(g, r, s, options).verdict == Verdict::kRobust;
}

// The summary without its wall time and the split of its runs by
// arithmetic.
nlohmann::json Counts(nlohmann::json summary) {
  for (const char* key : {"seconds", "runs_in_doubles", "runs_in_long_double", "runs_in_192_bits",
                          "runs_exact", "tried"})
    summary["summary"].erase(key);
  return summary;
}

// A per-graph line without what differs between the arithmetics.
nlohmann::json Verdict(nlohmann::json line) {
  for (const char* key :
       {"seconds", "runs_in_doubles", "runs_in_long_double", "runs_in_192_bits", "runs_exact"})
    line.erase(key);
  return line;
}

TEST(VerifyCliTest, EveryGraphOnFourAgentsClassifiedAsTheExhaustiveSearchSaysWithoutViolation) {
  const std::vector<nlohmann::json> lines =
      JsonLines(Verify({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--json"}));
  ASSERT_EQ(lines.size(), 12u);
  const std::vector<Digraph> graphs =
      ReadGraphs(ReadTextFile(DPMSR_GENG4), GraphFormat::kGraph6, "geng4");
  for (size_t q = 0; q < graphs.size(); ++q) {
    const char* expected = Exhaustive(graphs[q], 3, 1)   ? "3-robust"
                           : Exhaustive(graphs[q], 2, 2) ? "(2,2)-robust only"
                                                         : "neither";
    EXPECT_EQ(lines[q]["class"], expected) << lines[q];
    EXPECT_EQ(lines[q]["holds"], true) << lines[q];
    EXPECT_EQ(lines[q]["line"], q + 1);
  }
  const nlohmann::json& summary = lines.back()["summary"];
  EXPECT_EQ(summary["graphs"], 11);
  EXPECT_EQ(summary["violations"], 0);
}

// The --summarize line of the outputs of `args` run as shards 0/N .. N-1/N,
// concatenated into one file named `name`.
nlohmann::json SummaryOfShards(const std::vector<std::string>& args, int shards,
                               const std::string& name) {
  const std::string concatenated = testing::TempDir() + name;
  {
    std::ofstream out(concatenated);
    for (int i = 0; i < shards; ++i) {
      std::vector<std::string> shard = args;
      shard.insert(shard.end(), {"--shard", fmt::format("{}/{}", i, shards)});
      out << Verify(shard);
    }
  }
  const std::vector<nlohmann::json> summarized =
      JsonLines(Verify({"--summarize", concatenated, "--json"}));
  EXPECT_EQ(summarized.size(), 1u);
  return summarized.empty() ? nlohmann::json() : summarized[0];
}

TEST(VerifyCliTest, ConcatenatedShardsSummarizeLikeOneRun) {
  const std::vector<std::string> args = {DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--json"};
  const std::vector<nlohmann::json> one = JsonLines(Verify(args));
  EXPECT_EQ(Counts(SummaryOfShards(args, 3, "shards.jsonl")), Counts(one.back()));
}

// nauty's -h puts the header in front of the first graph, on its line: that
// graph is read, not skipped.
TEST(VerifyCliTest, AHeaderLineStillHoldsTheFirstGraph) {
  const std::string headed = testing::TempDir() + "headed.g6";
  std::ofstream(headed) << ">>graph6<<C^\nC~\n";
  const std::vector<nlohmann::json> lines =
      JsonLines(Verify({headed, "--theorem", "sync", "--f", "1", "--json"}));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["graph"], ">>graph6<<C^");
  EXPECT_EQ(lines[0]["class"], "(2,2)-robust only");
  EXPECT_EQ(lines[2]["summary"]["graphs"], 2);
}

// A step cap too short for agreement: the violation's file reruns.
TEST(VerifyCliTest, AViolationsCounterexampleRerunsOnBothEngines) {
  const std::string graph = testing::TempDir() + "k4.txt";
  std::ofstream(graph) << "1 2\n1 3\n1 4\n2 1\n2 3\n2 4\n3 1\n3 2\n3 4\n4 1\n4 2\n4 3\n";
  const std::vector<nlohmann::json> lines =
      JsonLines(Verify({graph, "--format", "edgelist", "--theorem", "sync", "--f", "1", "--steps",
                        "2", "--counterexamples", testing::TempDir(), "--json"}));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["holds"], false);
  EXPECT_EQ(lines[1]["summary"]["violations"], 1);
  const std::string file = lines[0]["counterexample"];
  for (const char* engine : {"exact", "fast"}) {
    const test::ProcessResult r =
        test::RunProgram({DPMSR_BINARY, "simulate", file, "--engine", engine});
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
}

// Asynchronous on every graph on 4 agents: none is 3-robust (that needs
// 5 agents), the gap graphs are searched, and the shards still summarize
// like one run, gap outcomes included.
TEST(VerifyCliTest, AsynchronousShardsSummarizeLikeOneRunGapOutcomesIncluded) {
  const std::vector<std::string> args = {
      DPMSR_GENG4, "--theorem",         "async",           "--f", "1", "--tau-max", "1",
      "--json",    "--counterexamples", testing::TempDir()};
  const std::vector<nlohmann::json> one = JsonLines(Verify(args));
  ASSERT_EQ(one.size(), 12u);
  long gap_graphs = 0;
  for (size_t q = 0; q + 1 < one.size(); ++q) {
    EXPECT_EQ(one[q]["holds"], true) << one[q];
    EXPECT_NE(one[q]["class"], "3-robust");
    const bool gap = one[q]["class"] == "(2,2)-robust only";
    EXPECT_EQ(one[q].contains("gap"), gap) << one[q];
    gap_graphs += gap;
  }
  long outcomes = 0;
  for (const auto& [name, count] : one.back()["summary"]["gap"].items())
    outcomes += count.get<long>();
  EXPECT_EQ(outcomes, gap_graphs);
  EXPECT_EQ(one.back()["summary"]["classes"]["(2,2)-robust only"], gap_graphs);
  EXPECT_EQ(Counts(SummaryOfShards(args, 2, "async-shards.jsonl")), Counts(one.back()));
}

// Fig. 1 of the paper as an edge list (in-neighbours N1 = {2, 4},
// N2 = {1, 4}, N3 = {2, 4, 5}, N4 = {1, 2}, N5 = {1, 2, 4}): the gap attack
// splits it at tau = 1, and its file reruns on both engines without
// agreement.
TEST(VerifyCliTest, Fig1SplitsAsynchronouslyAndTheFileRerunsOnBothEngines) {
  const std::string graph = testing::TempDir() + "fig1.txt";
  std::ofstream(graph) << "2 1\n4 1\n1 2\n4 2\n2 3\n4 3\n5 3\n1 4\n2 4\n1 5\n2 5\n4 5\n";
  const std::string folder = testing::TempDir();
  const std::vector<nlohmann::json> lines =
      JsonLines(Verify({graph, "--format", "edgelist", "--theorem", "async", "--f", "1",
                        "--counterexamples", folder, "--json"}));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["class"], "(2,2)-robust only");
  EXPECT_EQ(lines[0]["holds"], true);
  EXPECT_EQ(lines[0]["gap"]["outcome"], "split");
  EXPECT_EQ(lines[0]["gap"]["tau"], 1);
  EXPECT_EQ(lines[1]["summary"]["gap"]["split"], 1);
  const std::string file = lines[0]["counterexample"];
  EXPECT_EQ(file, folder + "/gap-1.json");
  for (const char* engine : {"exact", "fast"}) {
    const test::ProcessResult r =
        test::RunProgram({DPMSR_BINARY, "simulate", file, "--engine", engine});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("do not agree at k = 400 (spread 10.0"), std::string::npos) << r.err;
  }
}

// Every 64th digraph on 5 agents (tests/verification/digraphs5.d6,
// `nauty-geng -q 5 | nauty-directg -q`, shard 0/64: 151 graphs), both
// theorems: the counts per class, of runs, of gap outcomes and violations
// equal those of the family's recorded runs (docs/verification.md; the
// file holds the counts of their lines of this shard).
TEST(VerifyFamilyTest, FiveAgentDigraphShardMatchesTheRecordedCounts) {
  const nlohmann::json recorded = nlohmann::json::parse(ReadTextFile(DPMSR_DIGRAPHS5_COUNTS));
  for (const char* theorem : {"sync", "async"}) {
    const std::vector<nlohmann::json> lines =
        JsonLines(Verify({DPMSR_DIGRAPHS5, "--format", "digraph6", "--theorem", theorem, "--f", "1",
                          "--shard", "0/64", "--json", "--counterexamples", testing::TempDir()}));
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(Counts(lines.back()), recorded.at(theorem)) << theorem;
  }
}

// The same shard, synchronously, with both arithmetics: every graph's line
// is the same but for the times and the split of the runs, and the
// certified runs decide most runs in doubles.
TEST(VerifyFamilyTest, CertifiedAndExactVerdictsAgreeLineForLine) {
  std::vector<std::vector<nlohmann::json>> lines;
  for (const char* arithmetic : {"certified", "exact"}) {
    lines.push_back(JsonLines(Verify({DPMSR_DIGRAPHS5, "--format", "digraph6", "--theorem", "sync",
                                      "--f", "1", "--shard", "0/64", "--json", "--arithmetic",
                                      arithmetic, "--counterexamples", testing::TempDir()})));
  }
  ASSERT_EQ(lines[0].size(), lines[1].size());
  ASSERT_EQ(lines[0].size(), 152u);
  for (size_t q = 0; q + 1 < lines[0].size(); ++q) {
    EXPECT_EQ(Verdict(lines[0][q]), Verdict(lines[1][q])) << "line " << q + 1;
  }
  const nlohmann::json& certified = lines[0].back()["summary"];
  const nlohmann::json& exact = lines[1].back()["summary"];
  EXPECT_EQ(Counts(lines[0].back()), Counts(lines[1].back()));
  EXPECT_EQ(exact["runs_in_doubles"], 0);
  EXPECT_EQ(exact["runs_in_long_double"], 0);
  EXPECT_EQ(exact["runs_in_192_bits"], 0);
  EXPECT_EQ(exact["runs_exact"], exact["runs"]);
  EXPECT_EQ(certified["runs_in_doubles"].get<long>() +
                certified["runs_in_long_double"].get<long>() +
                certified["runs_in_192_bits"].get<long>() + certified["runs_exact"].get<long>(),
            certified["runs"].get<long>());
  // The 141 non-robust graphs' necessity runs are exact; of the 350 runs
  // on the 10 robust ones most are decided in doubles.
  EXPECT_GT(certified["runs_in_doubles"].get<long>(), 300) << certified.dump();
}

// The defaults: the initial states uniform, clusters, agent 1 apart,
// velocities and two random ones, look-ahead 2; on K4 (f = 1, (2,2)-robust
// only) every one of the 4 malicious sets against the 7 adversaries from
// each state, 6 * 4 * 7 = 168 runs, and the line and the summary say what
// was tried.
TEST(VerifyCliTest, TheDefaultsTryEveryInitialStateWithLookAheadTwo) {
  const std::string k4 = testing::TempDir() + "k4.g6";
  std::ofstream(k4) << "C~\n";
  const std::vector<nlohmann::json> lines =
      JsonLines(VerifyAsGiven({k4, "--theorem", "sync", "--f", "1", "--json"}));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["runs"], 168) << lines[0];
  EXPECT_EQ(lines[0]["holds"], true) << lines[0];
  const nlohmann::json tried = {
      {"initial_states",
       {"uniform", "clusters", "apart 1", "velocities", "random seed 2", "random seed 3"}},
      {"look_ahead", 2},
      {"step_cap", 3000},
      {"steps_per_tau", nullptr}};
  EXPECT_EQ(lines[0]["tried"], tried);
  EXPECT_EQ(lines[1]["summary"]["tried"],
            nlohmann::json::parse(R"({"graphs": 1, "initial_states": 6, "look_ahead": {"2": 1}})"));
  // --summarize counts the same from the line.
  const std::string out = testing::TempDir() + "k4.jsonl";
  std::ofstream(out) << lines[0].dump() << "\n";
  EXPECT_EQ(JsonLines(Verify({"--summarize", out, "--json"}))[0]["summary"]["tried"],
            lines[1]["summary"]["tried"]);
}

TEST(VerifyCliTest, BadInputNamesTheOptionOrTheLine) {
  const std::string bad = testing::TempDir() + "bad.g6";
  std::ofstream(bad) << "C~\nC!!\n";
  ExpectError({bad, "--theorem", "sync", "--f", "1"}, bad + ":2");
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--shard", "3/3"}, "--shard");
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--shard", "x"}, "--shard");
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "4"}, "--f");
  ExpectError({DPMSR_GENG4, "--theorem", "sometimes", "--f", "1"}, "--theorem");
  ExpectError({DPMSR_GENG4, "--f", "1"}, "--theorem");
  ExpectError({DPMSR_GENG4, "--theorem", "sync"}, "--f");
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--format", "scenario"}, "--format");
  ExpectError({DPMSR_GENG4, "--theorem", "async", "--f", "1", "--tau-max", "0"}, "--tau-max");
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--freeze-steps", "0"},
              "--freeze-steps");
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--arithmetic", "float"},
              "--arithmetic");
  for (const char* states : {"nope", "uniform,uniform", "", "uniform,", "apart,one-apart"}) {
    ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--initial-states", states},
                "--initial-states");
  }
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--look-ahead", "0"}, "--look-ahead");
  ExpectError({DPMSR_GENG4, "--theorem", "sync", "--f", "1", "--random-states", "-1"},
              "--random-states");
  ExpectError({DPMSR_GENG4, "--theorem", "async", "--f", "1", "--steps-per-tau", "-1"},
              "--steps-per-tau");
}

}  // namespace
}  // namespace dpmsr
