// `dpmsr attack` end to end through the built binary: the necessity attack
// from the graph alone on Fig. 1 without edge (2,5), the frozen attacks
// rerun by `dpmsr simulate` on both engines with the same outcome, the
// choice of the malicious set, and exit status 2 naming the option for
// every kind of bad input.
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support/child_process.h"
#include "test_support/examples.h"

namespace dpmsr {
namespace {

std::string Temp(const std::string& name, const std::string& text) {
  std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Fig. 1 without edge (2,5) as an edge list (Section `sect: simulations`).
std::string NotRobustGraph() {
  return Temp("fig1-minus-25.txt",
              "# Fig. 1 without (2,5)\nagents 5\n1 2\n1 4\n1 5\n2 1\n2 3\n2 4\n4 1\n4 2\n4 3\n"
              "4 5\n5 3\n");
}

std::string K(int n) {
  std::string text = fmt::format("agents {}\n", n);
  for (int i = 1; i <= n; ++i) {
    for (int j = 1; j <= n; ++j) {
      if (i != j) text += fmt::format("{} {}\n", j, i);
    }
  }
  return Temp(fmt::format("k{}.txt", n), text);
}

nlohmann::json Attack(std::vector<std::string> args) {
  args.insert(args.begin(), {DPMSR_BINARY, "attack"});
  args.push_back("--json");
  const test::ProcessResult r = test::RunProgram(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

// `dpmsr simulate FILE --engine ENGINE`: its stderr summary.
std::string Simulate(const std::string& path, const std::string& engine) {
  const test::ProcessResult r =
      test::RunProgram({DPMSR_BINARY, "simulate", path, "--engine", engine});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.err;
}

void ExpectError(std::vector<std::string> args, const std::string& field) {
  args.insert(args.begin(), {DPMSR_BINARY, "attack"});
  const test::ProcessResult r = test::RunProgram(args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.ErrorLine().rfind("error: " + field + ":", 0), 0u) << r.err;
}

TEST(AttackCliTest, NecessityReproducesTheNonAgreementWithoutEdge25FromTheGraphAlone) {
  const std::string out = testing::TempDir() + "necessity.json";
  const nlohmann::json j = Attack({NotRobustGraph(), "--format", "edgelist", "--f", "1",
                                   "--strategy", "necessity", "--steps", "200", "--out", out});
  EXPECT_EQ(j["strategy"], "necessity");
  EXPECT_EQ(j["agents"], 5);
  EXPECT_EQ(j["agreed"], false);
  EXPECT_EQ(j["groups_frozen_exactly"], true);
  EXPECT_EQ(j["inside_safety_interval"], true);
  EXPECT_LE(j["malicious"].size(), 1u);
  EXPECT_EQ(j["certificate"]["r"], 2);
  EXPECT_GT(j["final_spread"].get<double>(), 1.0);
  for (const char* engine : {"exact", "fast"}) {
    EXPECT_NE(Simulate(out, engine).find("do not agree"), std::string::npos) << engine;
  }
}

TEST(AttackCliTest, NecessityOnARobustGraphSaysNoCertificateExists) {
  ExpectError({test::ExamplePath("paper-sync-dpmsr"), "--f", "1", "--strategy", "necessity"},
              "graph");
}

// The frozen worst-case attack reruns on both engines to the spread the
// attack reported.
TEST(AttackCliTest, FrozenWorstCaseAttackRerunsOnBothEngines) {
  const std::string out = testing::TempDir() + "worst.json";
  const nlohmann::json j =
      Attack({K(7), "--format", "edgelist", "--f", "2", "--strategy", "worst-case", "--horizon",
              "2", "--malicious", "1,2", "--steps", "15", "--out", out});
  EXPECT_EQ(j["malicious"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(j["chosen_by"], "given");
  const std::string spread = fmt::format("{:.6e}", j["final_spread"].get<double>());
  for (const char* engine : {"exact", "fast"}) {
    const std::string summary = Simulate(out, engine);
    const size_t at = summary.find("final spread of normal positions at k = 15: ");
    ASSERT_NE(at, std::string::npos) << summary;
    const double rerun = std::stod(summary.substr(at + 44));
    EXPECT_EQ(fmt::format("{:.6e}", rerun), spread) << engine << "\n" << summary;
  }
}

// With --timing adversarial the frozen file carries the chosen update
// times and delays, and reruns on both engines to the reported spread.
TEST(AttackCliTest, FrozenAttackWithAdversarialTimingRerunsOnBothEngines) {
  const std::string out = testing::TempDir() + "timing.json";
  const nlohmann::json j = Attack({K(5), "--format", "edgelist", "--f", "1", "--strategy",
                                   "worst-case", "--malicious", "1", "--async", "--tau", "2",
                                   "--timing", "adversarial", "--steps", "15", "--out", out});
  EXPECT_EQ(j["timing"], "adversarial");
  std::ifstream file(out);
  const nlohmann::json frozen = nlohmann::json::parse(file);
  EXPECT_EQ(frozen["tau"], 2);
  EXPECT_TRUE(frozen.contains("updates"));
  const std::string spread = fmt::format("{:.6e}", j["final_spread"].get<double>());
  for (const char* engine : {"exact", "fast"}) {
    const std::string summary = Simulate(out, engine);
    const size_t at = summary.find("final spread of normal positions at k = 15: ");
    ASSERT_NE(at, std::string::npos) << summary;
    EXPECT_EQ(fmt::format("{:.6e}", std::stod(summary.substr(at + 44))), spread) << engine;
  }
}

TEST(AttackCliTest, WithoutMaliciousTheWorstRatedSetIsChosenAndNamed) {
  const nlohmann::json j =
      Attack({K(5), "--format", "edgelist", "--f", "1", "--strategy", "inside-trim"});
  EXPECT_EQ(j["malicious"].size(), 1u);
  EXPECT_EQ(j["chosen_by"].get<std::string>().rfind("rated worst of 5 sets", 0), 0u) << j;
  EXPECT_EQ(j["steps"], 100);
}

TEST(AttackCliTest, AsynchronousTwoFacedAttackOnAScenario) {
  const nlohmann::json j = Attack({test::ExamplePath("paper-async-dpmsr"), "--f", "1", "--strategy",
                                   "two-faced", "--malicious", "4", "--steps", "60"});
  EXPECT_EQ(j["malicious"], nlohmann::json::array({4}));
  EXPECT_EQ(j["inside_safety_interval"], true);
}

// --malicious reads the agent lists of `simulate --agents`: numbers and
// ranges, in any order.
TEST(AttackCliTest, MaliciousTakesRanges) {
  const nlohmann::json j = Attack({K(7), "--format", "edgelist", "--f", "3", "--strategy",
                                   "constant", "--malicious", "6,1-2", "--steps", "3"});
  EXPECT_EQ(j["malicious"], nlohmann::json::array({1, 2, 6}));
  EXPECT_EQ(j["chosen_by"], "given");
}

TEST(AttackCliTest, BadInputNamesTheOption) {
  const std::string k5 = K(5);
  ExpectError({k5, "--format", "edgelist", "--f", "1", "--strategy", "sneaky"}, "--strategy");
  ExpectError(
      {k5, "--format", "edgelist", "--f", "1", "--strategy", "worst-case", "--objective", "chaos"},
      "--objective");
  ExpectError(
      {k5, "--format", "edgelist", "--f", "1", "--strategy", "constant", "--malicious", "9"},
      "--malicious");
  ExpectError(
      {k5, "--format", "edgelist", "--f", "1", "--strategy", "constant", "--malicious", "1,2"},
      "--malicious");
  ExpectError(
      {k5, "--format", "edgelist", "--f", "2", "--strategy", "constant", "--malicious", "1-2,2"},
      "--malicious");
  ExpectError(
      {k5, "--format", "edgelist", "--f", "1", "--strategy", "worst-case", "--horizon", "17"},
      "--horizon");
  ExpectError({k5, "--format", "edgelist", "--f", "1", "--strategy", "constant", "--tau", "2"},
              "--tau");
  ExpectError({k5, "--format", "edgelist", "--f", "1", "--strategy", "worst-case", "--timing",
               "adversarial"},
              "--timing");
  ExpectError({k5, "--format", "edgelist", "--f", "1", "--strategy", "constant", "--async", "--tau",
               "1", "--timing", "adversarial"},
              "--timing");
  ExpectError(
      {k5, "--format", "edgelist", "--f", "1", "--strategy", "worst-case", "--timing", "often"},
      "--timing");
  ExpectError({k5, "--format", "edgelist", "--f", "5", "--strategy", "constant"}, "--f");
  ExpectError({k5, "--format", "edgelist", "--strategy", "constant"}, "--f");
  ExpectError(
      {k5, "--format", "edgelist", "--f", "1", "--strategy", "necessity", "--malicious", "1"},
      "--malicious");
}

}  // namespace
}  // namespace dpmsr
