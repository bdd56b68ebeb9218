// The `robustness` and `graph` subcommands of the built binary: outputs on small
// graphs whose profiles are known by hand (see robustness_test.cc), JSON
// shape, the exports, constructions and conversions checked against the
// paper's lists and hand-encoded graph6/digraph6, and exit status 2 with a
// message naming the culprit for every kind of bad input.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/graph_generator.h"
#include "robustness/graph_io.h"
#include "test_support/child_process.h"

namespace dpmsr {
namespace {

std::string Temp(const std::string& name, const std::string& text) {
  std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Runs `dpmsr command args...` (the built binary) and returns its standard
// output; a run that fails is a test failure.
std::string RunCli(std::vector<std::string> args, const std::string& command = "robustness") {
  args.insert(args.begin(), {DPMSR_BINARY, command});
  const test::ProcessResult result = test::RunProgram(args);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result.out;
}

// The text output without its timings "(0.001 s)", which vary between runs:
// every "(DIGITS.DIGITS s)" becomes "(time)".
std::string WithoutTimes(const std::string& out) {
  std::string result;
  size_t q = 0;
  while (q < out.size()) {
    size_t end = q + 1;
    auto digits = [&] {
      const size_t from = end;
      while (end < out.size() && std::isdigit(static_cast<unsigned char>(out[end]))) ++end;
      return end > from;
    };
    if (out[q] == '(' && digits() && end < out.size() && out[end++] == '.' && digits() &&
        out.compare(end, 3, " s)") == 0) {
      result += "(time)";
      q = end + 3;
    } else {
      result += out[q++];
    }
  }
  return result;
}

// Expects exit status 2 and the message "error: FIELD..." on stderr.
void ExpectError(std::vector<std::string> args, const std::string& field,
                 const std::string& command = "robustness") {
  args.insert(args.begin(), {DPMSR_BINARY, command});
  const test::ProcessResult result = test::RunProgram(args);
  EXPECT_EQ(result.exit_code, 2) << "expected an error about " << field
                                 << "; stderr: " << result.err;
  EXPECT_EQ(result.ErrorLine().rfind("error: " + field, 0), 0u) << result.err;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// K3 in graph6 is "Bw"; the path 1 -> 2 -> 3 as an edge list.
const char kPath[] = "1 2\n2 3\n";

TEST(RobustnessCli, JsonProfileOfTheDirectedPath) {
  std::string out =
      RunCli({Temp("path.txt", kPath), "--format", "edgelist", "--json", "--certificate"});
  nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["agents"], 3);
  EXPECT_EQ(j["edges"], 2);
  EXPECT_EQ(j["max_r"], 1);
  EXPECT_EQ(j["profile"], nlohmann::json({{"1", 1}, {"2", 0}}));
  EXPECT_TRUE(j.contains("seconds"));
  EXPECT_EQ(j["certificates"]["2"]["X1"], nlohmann::json::array());
}

// Profile keys in numeric order, "9" before "10" (string order would put
// "10" right after "1"): K20 has entries r = 1..10, all (r, 20)-robust.
TEST(RobustnessCli, ProfileKeysInNumericOrder) {
  const std::string k20 = RunCli({"--construction", "complete", "--agents", "20"}, "graph");
  const std::string out = RunCli({Temp("k20.txt", k20), "--format", "edgelist", "--json"});
  EXPECT_NE(out.find(R"("profile":{"1":20,"2":20,"3":20,"4":20,"5":20,"6":20,"7":20,"8":20,)"
                     R"("9":20,"10":20})"),
            std::string::npos)
      << out;
}

// --certificate names the sufficient condition that answered: K20's
// in-degree 19 = floor(20/2) + 10 - 1 proves (10, 20).
TEST(RobustnessCli, CertificateShowsTheProofsWithoutSearch) {
  const std::string k20 =
      Temp("k20p.txt", RunCli({"--construction", "complete", "--agents", "20"}, "graph"));
  nlohmann::json j = nlohmann::json::parse(
      RunCli({k20, "--format", "edgelist", "--r", "10", "--s", "20", "--json", "--certificate"}));
  EXPECT_EQ(j["robust"], true);
  EXPECT_EQ(j["proof"], nlohmann::json({{"condition", "minimum in-degree"}, {"r", 10}}));
  const std::string text = RunCli({k20, "--format", "edgelist", "--r", "10", "--certificate"});
  EXPECT_NE(text.find("  proof: (r,s)-robust for r <= 10 and every s"), std::string::npos) << text;
  // A graph grown from K_3 (agents 1-3) by 67 agents with 2 in-neighbours
  // each is 2-robust by that seed; seeds are sought above 64 agents.
  const std::string grown = Temp(
      "pa70.txt", RunCli({"--construction", "attachment", "--agents", "70", "--r", "2"}, "graph"));
  j = nlohmann::json::parse(
      RunCli({grown, "--format", "edgelist", "--json", "--certificate", "--r", "2"}));
  EXPECT_EQ(j["proof"],
            nlohmann::json::parse(R"({"condition":"percolating seed","r":2,"seed":[1,2,3]})"));
  j = nlohmann::json::parse(
      RunCli({Temp("pathp.txt", kPath), "--format", "edgelist", "--json", "--certificate"}));
  EXPECT_EQ(j["proofs"], nlohmann::json::array());  // agent 1 has no in-neighbour
}

TEST(RobustnessCli, ManyGraph6LinesGiveOneLineEach) {
  // K3 ("Bw"), three isolated agents ("B?"), K4 ("C~").
  std::string out = RunCli({Temp("g6.txt", "Bw\nB?\nC~\n"), "--format", "graph6", "--json"});
  std::vector<nlohmann::json> lines;
  size_t start = 0;
  while (start < out.size()) {
    size_t end = out.find('\n', start);
    lines.push_back(nlohmann::json::parse(out.substr(start, end - start)));
    start = end + 1;
  }
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["profile"], nlohmann::json({{"1", 3}, {"2", 3}}));
  EXPECT_EQ(lines[1]["max_r"], 0);
  EXPECT_EQ(lines[2]["profile"], nlohmann::json({{"1", 4}, {"2", 4}}));
}

TEST(RobustnessCli, DecisionWithCertificate) {
  std::string path = Temp("path2.txt", kPath);
  std::string out = RunCli({path, "--format", "edgelist", "--r", "1", "--s", "2", "--json",
                            "--certificate", "--algorithm", "exhaustive"});
  nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["robust"], false);
  EXPECT_EQ(j["certificate"]["S1"], nlohmann::json({1}));
  j = nlohmann::json::parse(RunCli({path, "--format", "edgelist", "--r", "1", "--json"}));
  EXPECT_EQ(j["robust"], true);
}

TEST(RobustnessCli, TimeLimitGivesBoundsNotAnswers) {
  // A dense 60-agent digraph, which takes far longer than a millisecond:
  // the output must say undecided and carry bounds.
  std::string text;
  {
    int n = 60;
    text = "agents 60\n";
    for (int i = 1; i <= n; ++i) {
      for (int j = 1; j <= n; ++j) {
        if (i != j && (i * 7 + j * 3) % 5 != 0) text += fmt::format("{} {}\n", i, j);
      }
    }
  }
  std::string out =
      RunCli({Temp("big.txt", text), "--format", "edgelist", "--json", "--time-limit", "0.001"});
  nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["status"], "undecided within 0.001 s");
  EXPECT_FALSE(j.contains("profile"));
  EXPECT_TRUE(j.contains("profile_bounds"));
}

TEST(RobustnessCli, BadInput) {
  std::string path = Temp("path3.txt", kPath);
  const std::string bad = Temp("bad.g6", "B\x01\n");
  ExpectError({bad, "--format", "graph6"}, bad + ":1");
  const std::string short_graph = Temp("short.g6", "C\n");
  ExpectError({short_graph, "--format", "graph6"}, short_graph + ":1");
  const std::string unknown = Temp("unknown.txt", "agents 3\n1 4\n");
  ExpectError({unknown, "--format", "edgelist"}, unknown + ":2");
  const std::string zero = Temp("zero.txt", "0 1\n");
  ExpectError({zero, "--format", "edgelist"}, zero + ":1");
  ExpectError({path, "--format", "edgelist", "--r", "0"}, "--r");
  ExpectError({path, "--format", "edgelist", "--r", "1", "--s", "4"}, "--s");
  ExpectError({path, "--format", "edgelist", "--r", "1", "--s", "0"}, "--s");
  ExpectError({path, "--format", "edgelist", "--s", "1"}, "--s");
  ExpectError({path, "--format", "nope"}, "format");
  ExpectError({path, "--format", "edgelist", "--algorithm", "nope"},
              "--algorithm: unknown value \"nope\" (known: exhaustive, bnb, sat, portfolio)");
  const std::string missing = testing::TempDir() + "does-not-exist";
  ExpectError({missing, "--format", "edgelist"}, missing);
  std::string big = "agents 21\n1 2\n";
  ExpectError({Temp("big21.txt", big), "--format", "edgelist", "--algorithm", "exhaustive"},
              "graph");
  ExpectError({Temp("bad.json", "{\"graph\": 3}"), "--format", "scenario"}, "");
}

// Without --format the content decides, and the guess is announced; an
// undirected edge list with --undirected reads as the same graph as its
// graph6 (the path 1 - 2 - 3 is "Bg", encoded by hand in graph_io_test.cc);
// the directed path draws the two warnings.
TEST(RobustnessCli, GuessedFormatsUndirectedEdgeListsAndWarnings) {
  const std::string path = Temp("path3-guess.txt", kPath);
  const test::ProcessResult guessed = test::RunProgram({DPMSR_BINARY, "robustness", path});
  EXPECT_EQ(guessed.exit_code, 0) << guessed.err;
  EXPECT_EQ(WithoutTimes(guessed.out), WithoutTimes(RunCli({path, "--format", "edgelist"})));
  EXPECT_NE(guessed.err.find("note: " + path + " read as edgelist"), std::string::npos)
      << guessed.err;
  EXPECT_NE(guessed.err.find("warning: " + path + ": no edge has its reverse"), std::string::npos)
      << guessed.err;
  EXPECT_NE(guessed.err.find("agents are 1..3"), std::string::npos) << guessed.err;
  const std::string g6 = Temp("path3.g6", "Bg\n");
  const test::ProcessResult undirected =
      test::RunProgram({DPMSR_BINARY, "robustness", path, "--undirected", "--format", "edgelist"});
  EXPECT_EQ(undirected.exit_code, 0) << undirected.err;
  EXPECT_EQ(WithoutTimes(undirected.out), WithoutTimes(RunCli({g6, "--format", "graph6"})));
  EXPECT_EQ(undirected.err.find("no edge has its reverse"), std::string::npos) << undirected.err;
  EXPECT_EQ(RunCli({path, "--undirected", "--to", "graph6"}, "graph"), "Bg\n");
  ExpectError({g6, "--undirected"}, "--undirected");
  ExpectError({Temp("odd.txt", "hello world\n")}, "--format");
  const std::string twice = Temp("twice.txt", "1 2\n2 1\n");
  ExpectError({twice, "--undirected"}, twice + ":2");
}

// The path 1 -> 2 -> 3, r = 1: 3 disjointness rows, closed rows for agents 2
// and 3 (q = 1; agent 1 has q = 0 and none), 2 nonempty rows, 3 symmetry rows.
TEST(RobustnessCli, ExportsTheClosedPairFormula) {
  std::string path = Temp("path-opb.txt", kPath);
  std::string opb = testing::TempDir() + "path.opb";
  EXPECT_EQ(RunCli({path, "--format", "edgelist", "--r", "1", "--export-opb", opb}), "");
  std::string text = ReadFile(opb);
  EXPECT_EQ(text.substr(0, text.find('\n')), "* #variable= 6 #constraint= 12");
  ExpectError({path, "--format", "edgelist", "--export-opb", opb}, "--export-opb");
  ExpectError({path, "--format", "edgelist", "--r", "1", "--s", "2", "--export-opb", opb}, "--s");
  ExpectError({path, "--format", "edgelist", "--r", "1", "--export-opb", opb, "--export-lp", opb},
              "--export-opb");
  ExpectError({path, "--format", "edgelist", "--r", "1", "--export-opb",
               testing::TempDir() + "no-such-dir/x.opb"},
              "--export-opb");
}

// In-neighbour lists (1-based) of an edge list.
std::vector<std::vector<int>> InNeighbours(const std::string& edge_list) {
  Digraph g = ParseEdgeList(edge_list, "output");
  std::vector<std::vector<int>> in(g.num_agents());
  for (int v = 0; v < g.num_agents(); ++v) {
    for (int u : g.in_neighbours(v)) in[v].push_back(u + 1);
    std::sort(in[v].begin(), in[v].end());
  }
  return in;
}

TEST(GraphCli, WritesConstructions) {
  // Fig. 1 (`fig:robustgraph`): N1={2,4}, N2={1,4}, N3={2,4,5},
  // N4={1,2}, N5={1,2,4}.
  EXPECT_EQ(InNeighbours(RunCli({"--construction", "fig1"}, "graph")),
            (std::vector<std::vector<int>>{{2, 4}, {1, 4}, {2, 4, 5}, {1, 2}, {1, 2, 4}}));
  // K4: n = 4 is 'C' (63 + 4), the six upper-triangle bits all set are '~'.
  EXPECT_EQ(RunCli({"--construction", "complete", "--agents", "4", "--to", "graph6"}, "graph"),
            "C~\n");
  std::string dot = RunCli({"--construction", "fig1", "--to", "dot"}, "graph");
  EXPECT_NE(dot.find("  2 -> 1;\n"), std::string::npos);
  EXPECT_EQ(std::count(dot.begin(), dot.end(), '>'), 12);
  const std::vector<std::string> kin = {"--construction", "kin", "--agents", "30", "--k", "4"};
  auto with_seed = [&](const char* seed) {
    std::vector<std::string> args = kin;
    args.insert(args.end(), {"--seed", seed});
    return RunCli(args, "graph");
  };
  std::vector<std::vector<int>> in = InNeighbours(with_seed("7"));
  ASSERT_EQ(in.size(), 30u);
  for (int v = 0; v < 30; ++v) {
    EXPECT_EQ(in[v].size(), 4u);
    EXPECT_EQ(std::count(in[v].begin(), in[v].end(), v + 1), 0);
  }
  EXPECT_EQ(with_seed("7"), with_seed("7"));
  EXPECT_NE(with_seed("7"), with_seed("8"));
  EXPECT_EQ(RunCli(kin, "graph"), with_seed("1"));
  // One k-in generator: the graph a scenario file generates with the same
  // (agents, k, seed).
  const Digraph generated = GenerateGraph(ParseGraphGenerator(
      nlohmann::json::parse(R"({"generator": "k-in", "agents": 30, "k": 4, "seed": 7})")));
  EXPECT_EQ(ParseEdgeList(with_seed("7"), "graph").edges(), generated.edges());
}

TEST(GraphCli, ConvertsFiles) {
  // K3 ("Bw") to digraph6: '&', n = 3 is 'B', the adjacency bits 011 101 110
  // padded to 011101 110000 are 63 + 29 = '\\' and 63 + 48 = 'o'.
  EXPECT_EQ(RunCli({Temp("k3.g6", "Bw\n"), "--format", "graph6", "--to", "digraph6"}, "graph"),
            "&B\\o\n");
  EXPECT_EQ(InNeighbours(RunCli({Temp("path-g.txt", kPath), "--format", "edgelist"}, "graph")),
            (std::vector<std::vector<int>>{{}, {1}, {2}}));
}

TEST(GraphCli, BadInput) {
  ExpectError({}, "--construction", "graph");
  ExpectError({Temp("p.txt", kPath), "--construction", "fig1"}, "--construction", "graph");
  ExpectError({"--construction", "nope"}, "--construction", "graph");
  ExpectError({"--construction", "kin", "--agents", "5", "--k", "5"}, "--k", "graph");
  ExpectError({"--construction", "kin", "--agents", "5"}, "--k", "graph");
  ExpectError({"--construction", "kin", "--agents", "5", "--k", "2", "--p", "0.5"}, "--p", "graph");
  ExpectError({"--construction", "er", "--agents", "5", "--p", "1.5"}, "--p", "graph");
  ExpectError({"--construction", "complete", "--agents", "0"}, "--agents", "graph");
  ExpectError({"--construction", "complete", "--agents", "10001"}, "--agents", "graph");
  ExpectError({"--construction", "circulant", "--agents", "5", "--k", "3"}, "--k", "graph");
  ExpectError({"--construction", "attachment", "--agents", "3", "--r", "3"}, "--r", "graph");
  ExpectError({"--construction", "proposition", "--f", "0"}, "--f", "graph");
  ExpectError({"--construction", "fig1", "--format", "graph6"}, "--format", "graph");
  ExpectError({"--construction", "fig1", "--to", "graph6"}, "--to", "graph");
  ExpectError({"--construction", "fig1", "--to", "nope"}, "--to", "graph");
  ExpectError({Temp("two.g6", "Bw\nBw\n"), "--format", "graph6"}, "--to", "graph");
  const std::string missing = testing::TempDir() + "does-not-exist";
  ExpectError({missing}, missing, "graph");
}

}  // namespace
}  // namespace dpmsr
