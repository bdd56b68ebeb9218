// The recorded runs: the record parses and refuses malformed entries, and
// OverRecorded counts the graphs of a claim's classes by theorem and f and
// finds a violation only on a graph of those classes (a hand-written record;
// tests/claims/recorded_outputs_test.py checks the real one against its
// outputs).
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "claims/recorded_runs.h"

namespace dpmsr {
namespace {

std::string RunEntry(const std::string& theorem, int f, const std::string& classes,
                     const std::string& graphs, const std::string& violations) {
  return "{\"theorem\": \"" + theorem + "\", \"f\": " + std::to_string(f) +
         ", \"family\": \"family " + theorem + std::to_string(f) +
         "\", \"arithmetic\": \"exact\", \"date\": \"2026-12-24\", \"build\": \"b\", "
         "\"command\": \"c\", \"graphs\": " +
         graphs + ", \"classes\": {" + classes + "}, \"runs\": 7, \"violations\": [" + violations +
         "]}";
}

// Sync f = 1: 2 + 3 robust graphs and a violation on a graph of class
// neither; sync f = 2: 1 robust; async f = 1: 1 three-robust graph with a
// violation.
const std::string kRecord =
    "{\"runs\": [" +
    RunEntry("sync", 1, "\"3-robust\": 2, \"(2,2)-robust only\": 3, \"neither\": 5", "10",
             "{\"graph\": \"G1\", \"class\": \"neither\", \"violation\": \"groups met\"}") +
    ", " + RunEntry("sync", 2, "\"(3,3)-robust only\": 1, \"neither\": 4", "5", "") + ", " +
    RunEntry("async", 1, "\"3-robust\": 1, \"neither\": 1", "2",
             "{\"graph\": \"A1\", \"class\": \"3-robust\", \"violation\": \"left S_tau\"}") +
    "]}";

TEST(RecordedRunsTest, CountsTheGraphsOfTheClassesByTheoremAndF) {
  const std::vector<RecordedRun> runs = ParseRecordedRuns(kRecord);
  ASSERT_EQ(runs.size(), 3u);
  const RecordedPart robust =
      OverRecorded(runs, false, {GraphClass::kAsyncRobust, GraphClass::kSyncRobustOnly});
  EXPECT_EQ(robust.graphs, 2 + 3 + 1);
  ASSERT_EQ(robust.families.size(), 2u);
  EXPECT_EQ(robust.families[0], "family sync1 (5 of 10 graphs, f = 1, exact, build b)");
  EXPECT_EQ(robust.families[1], "family sync2 (1 of 5 graphs, f = 2, exact, build b)");
  EXPECT_FALSE(robust.violation) << *robust.violation;

  const RecordedPart neither = OverRecorded(runs, false, {GraphClass::kNeither});
  EXPECT_EQ(neither.graphs, 5 + 4);
  ASSERT_TRUE(neither.violation);
  EXPECT_NE(neither.violation->find("graph G1 (neither): groups met"), std::string::npos)
      << *neither.violation;

  const RecordedPart async = OverRecorded(runs, true, {GraphClass::kAsyncRobust});
  EXPECT_EQ(async.graphs, 1);
  ASSERT_TRUE(async.violation);
  EXPECT_NE(async.violation->find("graph A1"), std::string::npos) << *async.violation;
  // No (2,2)-robust-only graph was recorded asynchronously.
  const RecordedPart none = OverRecorded(runs, true, {GraphClass::kSyncRobustOnly});
  EXPECT_EQ(none.graphs, 0);
  EXPECT_TRUE(none.families.empty());
  EXPECT_FALSE(none.violation);
}

TEST(RecordedRunsTest, RefusesAMalformedRecordNamingTheField) {
  const auto fails_with = [](const std::string& record, const std::string& field) {
    try {
      ParseRecordedRuns(record);
    } catch (const std::logic_error& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(fails_with("{\"runs\": [" + RunEntry("sync", 1, "\"neither\": 4", "5", "") + "]}",
                         "runs[0].classes: add up to 4, not graphs = 5"));
  EXPECT_TRUE(fails_with("{\"runs\": [" + RunEntry("both", 1, "\"neither\": 5", "5", "") + "]}",
                         "runs[0].theorem"));
  EXPECT_TRUE(fails_with("{\"runs\": [" + RunEntry("sync", 0, "\"neither\": 5", "5", "") + "]}",
                         "runs[0].f"));
  EXPECT_TRUE(fails_with("{\"runs\": [" + RunEntry("sync", 1, "\"neither\": -1", "5", "") + "]}",
                         "runs[0].classes.neither"));
}

// The compiled-in record: every run's classes add up (ParseRecordedRuns
// checks it) and both theorems are there.
TEST(RecordedRunsTest, TheCompiledInRecordHasBothTheorems) {
  bool sync = false, async = false;
  for (const RecordedRun& r : RecordedRuns()) (r.asynchronous ? async : sync) = true;
  EXPECT_TRUE(sync);
  EXPECT_TRUE(async);
}

}  // namespace
}  // namespace dpmsr
