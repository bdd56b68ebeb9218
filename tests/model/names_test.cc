// The name tables of the scenario format's enums (model/names.h): each
// holds the names docs/scenario-format.md spells, every name reads back
// to its value and every value writes back to its name.
#include "model/names.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace dpmsr {
namespace {

template <typename E, size_t N>
std::vector<std::string> Names(const NameTable<E, N>& table) {
  std::vector<std::string> out;
  for (const NamedValue<E>& entry : table) out.emplace_back(entry.name);
  return out;
}

template <typename E, size_t N>
void ExpectRoundTrips(const NameTable<E, N>& table) {
  for (const NamedValue<E>& entry : table) {
    EXPECT_EQ(FindNamed(table, entry.name), entry.value) << entry.name;
    EXPECT_EQ(NameOf(table, entry.value), entry.name);
  }
  EXPECT_EQ(FindNamed(table, "no-such-name"), std::nullopt);
}

TEST(NamesTest, TablesHoldTheFormatsNames) {
  using V = std::vector<std::string>;
  EXPECT_EQ(Names(kMaliciousModelNames), (V{"f-total", "f-local"}));
  EXPECT_EQ(Names(kAlgorithmNames), (V{"dp-msr", "conventional"}));
  EXPECT_EQ(Names(kStrategyNames), (V{"positions", "constant", "random", "necessity", "inside-trim",
                                      "two-faced", "worst-case"}));
  EXPECT_EQ(Names(kObjectiveNames), (V{"spread", "bias", "rate"}));
  EXPECT_EQ(Names(kSideNames), (V{"up", "down"}));
  EXPECT_EQ(Names(kTimingNames), (V{"scenario", "adversarial"}));
}

TEST(NamesTest, EveryNameReadsBackAndEveryValueWritesBack) {
  ExpectRoundTrips(kMaliciousModelNames);
  ExpectRoundTrips(kAlgorithmNames);
  ExpectRoundTrips(kStrategyNames);
  ExpectRoundTrips(kObjectiveNames);
  ExpectRoundTrips(kSideNames);
  ExpectRoundTrips(kTimingNames);
  EXPECT_EQ(FindNamed(kSideNames, "down"), -1);
  EXPECT_EQ(FindNamed(kTimingNames, "adversarial"), true);
}

TEST(NamesTest, NamesListJoinsAndQuotes) {
  EXPECT_EQ(NamesList(kObjectiveNames, ", "), "spread, bias, rate");
  EXPECT_EQ(NamesList(kMaliciousModelNames, " or ", "\""), "\"f-total\" or \"f-local\"");
}

}  // namespace
}  // namespace dpmsr
