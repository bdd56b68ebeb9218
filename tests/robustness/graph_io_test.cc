// Graph formats against hand-decoded strings (nauty's format description)
// and round trips; constructions against their definitions; the one error
// vocabulary of every input reader.
#include "robustness/graph_io.h"

#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/graph_generator.h"
#include "model/input_error.h"
#include "model/scenario_json.h"
#include "robustness/constructions.h"
#include "robustness/robustness.h"

namespace dpmsr {
namespace {

// "Bw": 'B' - 63 = 3 agents, 'w' - 63 = 56 = 111000b: x01 = x02 = x12 = 1.
TEST(Graph6, DecodesK3) {
  Digraph g = ParseGraph6("Bw", "test");
  EXPECT_EQ(g.num_agents(), 3);
  EXPECT_EQ(g.num_edges(), 6);
  EXPECT_EQ(ToGraph6(g), "Bw");
  EXPECT_EQ(ParseGraph6(">>graph6<<Bw\r", "test").num_edges(), 6);
}

// "Bg": 'g' - 63 = 40 = 101000b: x01 = 1, x02 = 0, x12 = 1: the path 1-2-3.
TEST(Graph6, DecodesPath) {
  Digraph g = ParseGraph6("Bg", "test");
  EXPECT_TRUE(g.HasEdge(0, 1) && g.HasEdge(1, 0) && g.HasEdge(1, 2));
  EXPECT_FALSE(g.HasEdge(0, 2));
}

// "&BG?" (from nauty-directg, `nauty-showg -a` prints row 0 as 001): 'G' -
// 63 = 8 = 001000b: only x(0,2), the arc 1 -> 3, so agent 3 receives 1.
TEST(Digraph6, DecodesArcDirection) {
  Digraph g = ParseDigraph6("&BG?", "test");
  ASSERT_EQ(g.num_edges(), 1);
  EXPECT_EQ(g.edges()[0], (Edge{0, 2}));
  EXPECT_EQ(ToDigraph6(g), "&BG?");
}

TEST(Formats, RoundTrips) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Digraph d = ErdosRenyiDigraph(static_cast<int>(seed * 4), 0.3, seed);
    EXPECT_EQ(ParseDigraph6(ToDigraph6(d), "t").edges(), d.edges());
    EXPECT_EQ(ParseEdgeList(ToEdgeList(d), "t").edges(), d.edges());
    Digraph u = d.Symmetrized();
    EXPECT_EQ(ParseGraph6(ToGraph6(u), "t").edges(), u.edges());
  }
  // 63 or more agents use the 4-byte size field.
  Digraph big = CirculantGraph(70, 3);
  EXPECT_EQ(ToGraph6(big)[0], '~');
  EXPECT_EQ(ParseGraph6(ToGraph6(big), "t").edges(), big.edges());
  EXPECT_THROW(ToGraph6(Digraph(2, {{0, 1}})), std::invalid_argument);
}

TEST(Formats, EdgeListDetails) {
  Digraph g = ParseEdgeList("# comment\nagents 4\n1 2 # trailing\n\n3 1\n", "t");
  EXPECT_EQ(g.num_agents(), 4);
  EXPECT_TRUE(g.HasEdge(0, 1) && g.HasEdge(2, 0));
  EXPECT_EQ(ParseEdgeList("2 5\n", "t").num_agents(), 5);
  EXPECT_THROW(ParseEdgeList("1 2 3\n", "t"), InputError);
  EXPECT_THROW(ParseEdgeList("1 x\n", "t"), InputError);
  EXPECT_THROW(ParseEdgeList("1 1\n", "t"), InputError);       // self-loop
  EXPECT_THROW(ParseEdgeList("1 2\n1 2\n", "t"), InputError);  // duplicate
  EXPECT_THROW(ParseEdgeList("", "t"), InputError);
  EXPECT_THROW(ParseEdgeList("agents 2\n1 3\n", "t"), InputError);
}

TEST(Formats, UndirectedEdgeLists) {
  const GraphReadOptions undirected{.undirected = true};
  const Digraph path = ParseEdgeList("1 2\n2 3\n", "t", undirected);
  EXPECT_EQ(path.num_edges(), 4);
  EXPECT_EQ(ToGraph6(path), "Bg");  // bits 01, 02, 12 = 1 0 1: 101000 + 63 = 'g'
  try {
    ParseEdgeList("1 2\n2 1\n", "t", undirected);
    ADD_FAILURE() << "the reverse of an undirected edge was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("repeats line 1"), std::string::npos) << e.what();
  }
}

// Every refusal names its line: a duplicate edge both lines, a self-loop its own.
TEST(Formats, EdgeListErrorsNameTheirLines) {
  auto message = [](const char* text) {
    try {
      ParseEdgeList(text, "t");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string duplicate = message("1 2\n3 1\n1 2\n");
  EXPECT_EQ(duplicate.substr(0, 4), "t:3:") << duplicate;
  EXPECT_NE(duplicate.find("repeats line 1"), std::string::npos) << duplicate;
  const std::string loop = message("1 2\n2 2\n");
  EXPECT_EQ(loop.substr(0, 4), "t:2:") << loop;
  EXPECT_NE(loop.find("self-loop"), std::string::npos) << loop;
}

// A line is refused at its third word, and an agent number of more than
// 19 digits without reading it, whatever the line's length; the message
// quotes the first 60 bytes of a word.
TEST(Formats, EdgeListLongLinesRefusedAtOnce) {
  auto message = [](const std::string& text) {
    try {
      ParseEdgeList(text, "t");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("1 2\n1 2 3\n"), "t:2: expected two agents 'j i', got more than two words");
  EXPECT_EQ(message("1 2\n3\n"), "t:2: expected two agents 'j i', got one word");
  std::string words = "1 2\n";
  for (int k = 0; k < 10'000'000; ++k) words += "3 ";
  EXPECT_EQ(message(words), "t:2: expected two agents 'j i', got more than two words");
  const std::string digits(10'000'000, '9');
  EXPECT_EQ(message("1 " + digits + "\n"),
            "t:1: agent " + std::string(60, '9') + "... (10000000 bytes) is outside [1, 1000000]");
  EXPECT_EQ(message("1 " + std::string(70, 'x') + "\n"),
            "t:1: expected an agent number, got '" + std::string(60, 'x') + "... (70 bytes)'");
}

TEST(Formats, EdgeListWarnings) {
  auto warnings = [](const char* text, bool undirected = false) {
    std::vector<std::string> out;
    ParseEdgeList(text, "t", {undirected, &out});
    return out;
  };
  // A path written once: no edge has its reverse, and the count is inferred.
  const std::vector<std::string> path = warnings("1 2\n2 3\n");
  ASSERT_EQ(path.size(), 2u);
  EXPECT_NE(path[0].find("no edge has its reverse"), std::string::npos) << path[0];
  EXPECT_NE(path[0].find("--undirected"), std::string::npos) << path[0];
  EXPECT_NE(path[1].find("agents are 1..3"), std::string::npos) << path[1];
  // Declared and symmetric: nothing to say; one edge alone is no pattern.
  EXPECT_TRUE(warnings("agents 3\n1 2\n2 1\n").empty());
  EXPECT_TRUE(warnings("agents 2\n1 2\n").empty());
  EXPECT_TRUE(warnings("agents 3\n1 2\n2 3\n", true).empty());
  // Agents that no edge names, below the highest one.
  const std::vector<std::string> gaps = warnings("1 2\n2 1\n5 1\n1 5\n");
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_NE(gaps[0].find("no edge names agents 3, 4"), std::string::npos) << gaps[0];
}

TEST(Formats, GuessesTheFormatFromTheContent) {
  EXPECT_EQ(GuessGraphFormat("  {\"agents\": 2}", "t"), GraphFormat::kScenario);
  EXPECT_EQ(GuessGraphFormat("# a comment\n1 2\n", "t"), GraphFormat::kEdgeList);
  EXPECT_EQ(GuessGraphFormat("\nagents 3\n", "t"), GraphFormat::kEdgeList);
  EXPECT_EQ(GuessGraphFormat("12 3\n", "t"), GraphFormat::kEdgeList);
  EXPECT_EQ(GuessGraphFormat("Bw\nBg\n", "t"), GraphFormat::kGraph6);
  EXPECT_EQ(GuessGraphFormat(">>graph6<<Bw\n", "t"), GraphFormat::kGraph6);
  EXPECT_EQ(GuessGraphFormat(":Fa@x^\n", "t"), GraphFormat::kGraph6);  // sparse6: refused later
  EXPECT_EQ(GuessGraphFormat("&B?\n", "t"), GraphFormat::kDigraph6);
  EXPECT_EQ(GuessGraphFormat(">>digraph6<<&B?\n", "t"), GraphFormat::kDigraph6);
  for (const char* text : {"", "\n\n", "hello world\n", "digraph G { 1 -> 2; }\n"}) {
    try {
      GuessGraphFormat(text, "t");
      ADD_FAILURE() << "guessed a format for '" << text << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).substr(0, 8), "--format") << e.what();
      EXPECT_NE(std::string(e.what()).find("edgelist, graph6 or digraph6"), std::string::npos);
    }
  }
}

TEST(Formats, MalformedNautyStrings) {
  EXPECT_THROW(ParseGraph6("B", "t"), InputError);    // no data byte
  EXPECT_THROW(ParseGraph6("Bww", "t"), InputError);  // one too many
  // '>' (62) is below the range: refused for the byte, not for the length.
  try {
    ParseGraph6("B>", "t");
    ADD_FAILURE() << "'>' accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("byte 62 is outside [63, 126]"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ParseGraph6(":Bw", "t"), InputError);     // sparse6
  EXPECT_THROW(ParseGraph6("?", "t"), InputError);       // zero agents
  EXPECT_THROW(ParseDigraph6("BG?", "t"), InputError);   // no '&'
  EXPECT_THROW(ParseDigraph6("&B~?", "t"), InputError);  // self-loops
  EXPECT_THROW(ReadGraphs("\n\n", GraphFormat::kGraph6, "t"), InputError);
  EXPECT_EQ(ReadGraphs("Bw\n\nBg\n", GraphFormat::kGraph6, "t").size(), 2u);
}

// The four common faults read alike in every reader (model/input_error.h):
// the scenario reader, the graph generator reader, and the edge list,
// graph6 and digraph6 readers (which have no keys, so no missing or unknown
// key). Each row names the reader, the fault, the field and the whole
// message.
enum class Fault { kMissingKey, kWrongType, kUnknownKey, kOutOfRange };

struct VocabularyCase {
  const char* name;
  Fault fault;
  std::function<void()> read;  // throws the InputError
  const char* field;
  const char* message;
};

// A two-agent scenario with `extra` keys added to agents, edges, T, alpha,
// x0 and v0.
std::function<void()> ReadScenario(const std::string& extra) {
  return [extra] {
    ParseScenario(R"({"agents": 2, "edges": [[1,2],[2,1]], "T": "0.3", "alpha": "3.67", )" + extra +
                      R"(, "x0": [0, 1], "v0": [0, 0]})",
                  "s.json");
  };
}

// A graph generator spec, read and generated.
std::function<void()> ReadGenerator(const char* spec) {
  return [spec] { GenerateGraph(ParseGraphGenerator(nlohmann::json::parse(spec))); };
}

// Line-based text in `format`, from the file g.txt.
std::function<void()> ReadText(GraphFormat format, const char* text) {
  return [format, text] { ReadGraphs(text, format, "g.txt"); };
}

const VocabularyCase kVocabulary[] = {
    {"ScenarioMissingKey", Fault::kMissingKey, ReadScenario(R"("tau": 0)"), "f",
     "missing (required)"},
    {"ScenarioMissingNestedKey", Fault::kMissingKey,
     ReadScenario(R"("f": 0, "delays": [{"edge": [1, 2]}])"), "delays[0].delay",
     "missing (required)"},
    {"ScenarioWrongType", Fault::kWrongType, ReadScenario(R"("f": "1")"), "f",
     R"(expected an integer, got "1")"},
    {"ScenarioWrongChoice", Fault::kWrongType, ReadScenario(R"("f": 0, "model": "f-global")"),
     "model", R"(expected "f-total" or "f-local", got "f-global")"},
    {"ScenarioUnknownKey", Fault::kUnknownKey,
     ReadScenario(R"("f": 0, "malicious": {"1": {"positions": [0], "bogus": 1}})"),
     "malicious.1.bogus", "unknown key (known keys: strategy, positions, omit)"},
    {"ScenarioOutOfRange", Fault::kOutOfRange,
     ReadScenario(R"("f": 0, "updates": {"2": {"period": 0}})"), "updates.2.period",
     "0 is outside [1, 9223372036854775807]"},
    {"GeneratorMissingKey", Fault::kMissingKey,
     ReadGenerator(R"({"generator": "k-in", "agents": 10})"), "graph.k", "missing (required)"},
    {"GeneratorWrongType", Fault::kWrongType,
     ReadGenerator(R"({"generator": "k-in", "agents": 1.5, "k": 2})"), "graph.agents",
     "expected an integer, got 1.5"},
    {"GeneratorUnknownKey", Fault::kUnknownKey,
     ReadGenerator(R"({"generator": "k-in", "agents": 10, "k": 2, "colour": 1})"), "graph.colour",
     "unknown key (known keys: generator, agents, k, seed)"},
    {"GeneratorOutOfRange", Fault::kOutOfRange,
     ReadGenerator(R"({"generator": "k-in", "agents": 10, "k": 10})"), "graph.k",
     "10 is outside [0, 9] (agents - 1: an agent cannot receive itself)"},
    {"EdgeListWrongType", Fault::kWrongType, ReadText(GraphFormat::kEdgeList, "1 2\n1 x\n"),
     "g.txt:2", "expected an agent number, got 'x'"},
    {"EdgeListOutOfRange", Fault::kOutOfRange, ReadText(GraphFormat::kEdgeList, "agents 3\n1 4\n"),
     "g.txt:2", "agent 4 is outside [1, 3] (the line 'agents 3')"},
    {"Graph6OutOfRange", Fault::kOutOfRange, ReadText(GraphFormat::kGraph6, "Bw\nB!\n"), "g.txt:2",
     "byte 33 is outside [63, 126] (graph6 is printable ASCII)"},
    {"Digraph6OutOfRange", Fault::kOutOfRange, ReadText(GraphFormat::kDigraph6, "&?\n"), "g.txt:1",
     "0 agents is outside [1, 100000]"},
};

class InputVocabularyTest : public testing::TestWithParam<VocabularyCase> {};

TEST_P(InputVocabularyTest, SameWordsInEveryReader) {
  const VocabularyCase& c = GetParam();
  try {
    c.read();
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), c.field);
    EXPECT_EQ(std::string(e.what()), std::string(c.field) + ": " + c.message);
  }
  const std::string message = c.message;
  switch (c.fault) {
    case Fault::kMissingKey:
      EXPECT_EQ(message, "missing (required)");
      break;
    case Fault::kWrongType:
      EXPECT_EQ(message.rfind("expected ", 0), 0u) << message;
      EXPECT_NE(message.find(", got "), std::string::npos) << message;
      break;
    case Fault::kUnknownKey:
      EXPECT_EQ(message.rfind("unknown key (known keys: ", 0), 0u) << message;
      break;
    case Fault::kOutOfRange:
      EXPECT_NE(message.find(" is outside ["), std::string::npos) << message;
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(AllReaders, InputVocabularyTest, testing::ValuesIn(kVocabulary),
                         [](const testing::TestParamInfo<VocabularyCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(Formats, Dot) {
  EXPECT_EQ(ToDot(Digraph(2, {{0, 1}})), "digraph G {\n  1;\n  2;\n  1 -> 2;\n}\n");
}

// Fig. 1 (`fig:robustgraph`) by its in-neighbour lists: N1={2,4}, N2={1,4}, N3={2,4,5},
// N4={1,2}, N5={1,2,4}.
TEST(Constructions, Fig1) {
  Digraph g = Fig1Graph();
  const std::vector<std::vector<int>> n = {{2, 4}, {1, 4}, {2, 4, 5}, {1, 2}, {1, 2, 4}};
  ASSERT_EQ(g.num_agents(), 5);
  for (int i = 0; i < 5; ++i) {
    std::vector<int> got;
    for (int j : g.in_neighbours(i)) got.push_back(j + 1);
    EXPECT_EQ(got, n[i]) << i + 1;
  }
}

// In-degrees by the text: G1 4f-1, G2 (f-1) + 2f, G3 (f-1) + f + f, G4
// (f-1) + 4f + f.
TEST(Constructions, PropositionDegrees) {
  for (int f = 1; f <= 3; ++f) {
    Digraph g = PropositionGraph(f, LiteralPropositionWiring(f));
    ASSERT_EQ(g.num_agents(), 7 * f);
    for (int i = 0; i < 7 * f; ++i) {
      int expected = i < 4 * f   ? 4 * f - 1
                     : i < 5 * f ? 3 * f - 1
                     : i < 6 * f ? 3 * f - 1
                                 : 6 * f - 1;
      EXPECT_EQ(g.in_degree(i), expected) << f << " " << i;
    }
  }
  PropositionWiring bad = LiteralPropositionWiring(2);
  bad.g2_from_g1[0][1] = bad.g2_from_g1[0][0];
  EXPECT_THROW(PropositionGraph(2, bad), std::invalid_argument);
}

TEST(Constructions, RandomFamilies) {
  Digraph k = KInDigraph(30, 4, 7);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(k.in_degree(i), 4);
  EXPECT_EQ(KInDigraph(30, 4, 7).edges(), k.edges());
  EXPECT_NE(KInDigraph(30, 4, 8).edges(), k.edges());
  EXPECT_EQ(ErdosRenyiDigraph(10, 1.0, 1).num_edges(), 90);
  EXPECT_EQ(ErdosRenyiDigraph(10, 0.0, 1).num_edges(), 0);
  Digraph c = CirculantGraph(9, 2);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(c.in_degree(i), 4);
  EXPECT_THROW(CirculantGraph(4, 2), std::invalid_argument);
}

// LeBlanc: growing an r-robust graph by agents with r in-edges keeps it
// r-robust; K_{2r-1} is r-robust (Lemma (v)).
TEST(Constructions, PreferentialAttachmentIsRRobust) {
  for (int r = 1; r <= 3; ++r) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      Digraph g = PreferentialAttachmentGraph(14, r, seed);
      RobustnessOptions ex;
      ex.algorithm = RobustnessAlgorithm::kExhaustive;
      EXPECT_EQ(DecideRobustness(g, r, 1, ex).verdict, Verdict::kRobust) << r << " " << seed;
    }
  }
}

}  // namespace
}  // namespace dpmsr
