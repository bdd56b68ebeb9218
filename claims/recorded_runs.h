// The recorded runs of `dpmsr verify` over graph families larger than the
// claims' own (docs/verification.md, "Results"), as claims/recorded_runs.json
// lists them (compiled in): what each run verified and found, counted from
// its committed outputs (tests/claims/recorded_outputs_test.py recomputes every
// count from them). The theorem claims cite them beside their own runs, and
// a recorded violation on a graph of a claim's condition refutes the claim.
#ifndef DPMSR_CLAIMS_RECORDED_RUNS_H_
#define DPMSR_CLAIMS_RECORDED_RUNS_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "verification/verify.h"

namespace dpmsr {

struct RecordedViolation {
  std::string graph;        // as read (graph6 / digraph6)
  std::string graph_class;  // as `dpmsr verify` names it: "3-robust"
  std::string violation;
};

struct RecordedRun {
  bool asynchronous = false;  // Theorem `Theorem: DelaySuf`; else `NecSufSynch`
  int f = 1;
  std::string family;      // "every digraph on 5 agents"
  std::string arithmetic;  // "exact" or "certified"
  std::string date, build, command;
  int64_t graphs = 0, runs = 0;
  // Graphs by class, as `dpmsr verify` names them (GraphClassName).
  std::map<std::string, int64_t> classes;
  std::vector<RecordedViolation> violations;
};

// Parses the text of claims/recorded_runs.json. std::logic_error naming
// the run and field when it is malformed (it is compiled-in data), or when
// a run's classes do not add up to its graphs.
std::vector<RecordedRun> ParseRecordedRuns(std::string_view json);

// The compiled-in record.
const std::vector<RecordedRun>& RecordedRuns();

// What the recorded runs of one theorem say about the graphs of `classes`.
struct RecordedPart {
  int64_t graphs = 0;  // graphs of the classes over the runs
  // "every digraph on 5 agents (506 of 9608 graphs, f = 1, exact, build
  // 73a7501)" for each run with a graph of the classes.
  std::vector<std::string> families;
  // The first violation on a graph of the classes, with its run.
  std::optional<std::string> violation;
};
RecordedPart OverRecorded(const std::vector<RecordedRun>& runs, bool asynchronous,
                          const std::vector<GraphClass>& classes);

}  // namespace dpmsr

#endif  // DPMSR_CLAIMS_RECORDED_RUNS_H_
