// The written steps of --every and the agent lists of --agents, by hand,
// and every refusal naming the option and the offending item.
#include "trajectory/selection.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

TrajectorySelection Steps(int64_t steps, int64_t every) {
  TrajectorySelection s;
  s.steps = steps;
  s.every = every;
  return s;
}

TEST(TrajectorySelectionTest, WrittenStepsAreEveryNthAndTheLast) {
  EXPECT_EQ(Steps(10, 3).WrittenSteps(), (std::vector<int64_t>{0, 3, 6, 9, 10}));
  EXPECT_EQ(Steps(9, 3).WrittenSteps(), (std::vector<int64_t>{0, 3, 6, 9}));
  EXPECT_EQ(Steps(4, 1).WrittenSteps(), (std::vector<int64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(Steps(4, 100).WrittenSteps(), (std::vector<int64_t>{0, 4}));
  EXPECT_EQ(Steps(0, 5).WrittenSteps(), (std::vector<int64_t>{0}));
  for (const auto& [steps, every] : {std::pair{10, 3}, {9, 3}, {4, 1}, {4, 100}, {0, 5}}) {
    const TrajectorySelection s = Steps(steps, every);
    const std::vector<int64_t> written = s.WrittenSteps();
    EXPECT_EQ(s.NumWrittenSteps(), static_cast<int64_t>(written.size())) << steps << " " << every;
    for (int64_t k = 0; k <= steps; ++k) {
      EXPECT_EQ(s.Writes(k), std::find(written.begin(), written.end(), k) != written.end()) << k;
    }
  }
}

TEST(TrajectorySelectionTest, AgentListsAreReadInAnyOrderAndWrittenAscending) {
  EXPECT_EQ(ParseAgentList("1,3,5-7", 9, "--agents"), (std::vector<int>{0, 2, 4, 5, 6}));
  EXPECT_EQ(ParseAgentList("9,1-2", 9, "--agents"), (std::vector<int>{0, 1, 8}));
  EXPECT_EQ(ParseAgentList("4-4", 9, "--agents"), (std::vector<int>{3}));
  EXPECT_EQ(ParseAgentList("1-9", 9, "--agents"), AllAgents(9));
  EXPECT_EQ(AllAgents(3), (std::vector<int>{0, 1, 2}));
}

// Expects InputError on field --agents whose message holds `text`.
void ExpectRefused(const std::string& list, const std::string& text) {
  try {
    ParseAgentList(list, 5, "--agents");
    ADD_FAILURE() << "accepted \"" << list << "\"";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--agents");
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(TrajectorySelectionTest, BadAgentListsAreRefusedNamingTheItem) {
  ExpectRefused("0", "agent 0 (in \"0\") is outside 1..5");
  ExpectRefused("6", "agent 6 (in \"6\") is outside 1..5");
  ExpectRefused("2-6", "agent 6 (in \"2-6\") is outside 1..5");
  ExpectRefused("99999999999999999999", "is outside 1..5");
  ExpectRefused("2,,3", "item 2 of \"2,,3\" is empty");
  ExpectRefused("", "item 1 of \"\" is empty");
  ExpectRefused("1,", "item 2 of \"1,\" is empty");
  ExpectRefused("5-2", "\"5-2\" is an empty range (5 > 2)");
  ExpectRefused("2,2", "agent 2 is listed twice (again in \"2\")");
  ExpectRefused("1-3,2", "agent 2 is listed twice (again in \"2\")");
  ExpectRefused("-1", "\"-1\" is not an agent number or a range A-B");
  ExpectRefused("1-", "\"1-\" is not an agent number or a range A-B");
  ExpectRefused("1-2-3", "\"1-2-3\" is not an agent number or a range A-B");
  ExpectRefused(" 1", "\" 1\" is not an agent number or a range A-B");
  ExpectRefused("a", "\"a\" is not an agent number or a range A-B");
}

}  // namespace
}  // namespace dpmsr
