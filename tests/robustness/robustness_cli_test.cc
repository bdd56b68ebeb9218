// The `robustness` subcommand in-process: outputs on small graphs whose
// profiles are known by hand (see robustness_test.cc), JSON shape, and an
// InputError naming the culprit for every kind of bad input.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/robustness_command.h"
#include "model/input_error.h"

namespace dpmsr {
namespace {

std::string Temp(const std::string& name, const std::string& text) {
  std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Runs `robustness args...` and returns its standard output.
std::string RunCli(std::vector<std::string> args) {
  CLI::App app;
  AddRobustnessCommand(app);
  args.insert(args.begin(), {"dpmsr", "robustness"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (...) {
    testing::internal::GetCapturedStdout();
    throw;
  }
  return testing::internal::GetCapturedStdout();
}

// Expects an InputError whose message starts with `field`.
void ExpectError(std::vector<std::string> args, const std::string& field) {
  try {
    RunCli(args);
    ADD_FAILURE() << "no error, expected one about " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, field.size()), field) << e.what();
  }
}

// K3 in graph6 is "Bw"; the path 1 -> 2 -> 3 as an edge list.
const char kPath[] = "1 2\n2 3\n";

TEST(RobustnessCli, JsonProfileOfTheDirectedPath) {
  std::string out = RunCli({Temp("path.txt", kPath), "--format", "edgelist", "--json",
                         "--certificate"});
  nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["agents"], 3);
  EXPECT_EQ(j["edges"], 2);
  EXPECT_EQ(j["max_r"], 1);
  EXPECT_EQ(j["profile"], nlohmann::json({{"1", 1}, {"2", 0}}));
  EXPECT_TRUE(j.contains("seconds"));
  EXPECT_EQ(j["certificates"]["2"]["X1"], nlohmann::json::array());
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
  std::string out = RunCli({path, "--format", "edgelist", "--r", "1", "--s", "2",
                         "--json", "--certificate", "--algorithm", "exhaustive"});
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
  std::string out = RunCli({Temp("big.txt", text), "--format", "edgelist", "--json",
                         "--time-limit", "0.001"});
  nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["status"], "undecided within 0.001 s");
  EXPECT_FALSE(j.contains("profile"));
  EXPECT_TRUE(j.contains("profile_bounds"));
}

TEST(RobustnessCli, BadInput) {
  std::string path = Temp("path3.txt", kPath);
  ExpectError({Temp("bad.g6", "B\x01\n"), "--format", "graph6"}, "graph6");
  ExpectError({Temp("short.g6", "C\n"), "--format", "graph6"}, "graph6");
  ExpectError({Temp("unknown.txt", "agents 3\n1 4\n"), "--format", "edgelist"}, "edgelist");
  ExpectError({Temp("zero.txt", "0 1\n"), "--format", "edgelist"}, "edgelist");
  ExpectError({path, "--format", "edgelist", "--r", "0"}, "--r");
  ExpectError({path, "--format", "edgelist", "--r", "1", "--s", "4"}, "--s");
  ExpectError({path, "--format", "edgelist", "--r", "1", "--s", "0"}, "--s");
  ExpectError({path, "--format", "edgelist", "--s", "1"}, "--s");
  ExpectError({path, "--format", "nope"}, "format");
  ExpectError({path, "--format", "edgelist", "--algorithm", "nope"}, "algorithm");
  ExpectError({testing::TempDir() + "does-not-exist", "--format", "edgelist"}, "FILE");
  std::string big = "agents 21\n1 2\n";
  ExpectError({Temp("big21.txt", big), "--format", "edgelist", "--algorithm", "exhaustive"},
              "graph");
  ExpectError({Temp("bad.json", "{\"graph\": 3}"), "--format", "scenario"}, "");
}

}  // namespace
}  // namespace dpmsr
