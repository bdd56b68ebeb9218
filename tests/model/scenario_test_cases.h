// What the scenario format tests share: valid base scenarios, inputs made
// by changing a base in one place, and the table rows of bad and accepted
// inputs. A bad input is refused by ParseScenario (Stage::kParse) or,
// parsed, by Validate (Stage::kValidate), with an InputError naming the
// field, its message containing a fragment; one parameterised test,
// BadScenarioTest.RefusedNamingTheField, runs every row.
#ifndef DPMSR_TESTS_MODEL_SCENARIO_TEST_CASES_H_
#define DPMSR_TESTS_MODEL_SCENARIO_TEST_CASES_H_

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace dpmsr::test {

using json = nlohmann::json;

// A scenario using every key of the format (asynchronous, with a delay and
// a malicious agent), in the paper's five-agent graph.
inline constexpr char kEveryKeyExample[] = R"({"agents": 5,
 "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
 "undirected": false,
 "T": "0.3", "alpha": "3.67", "f": 1,
 "algorithm": "dp-msr",
 "weights": "kept",
 "x0": ["10","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
 "delta": [0,0,0,0,0],
 "malicious": {"1": {"positions": ["10"]}},
 "updates": {"2": {"period": 12, "offset": 9}, "3": {"times": [0, 5, 11, 17, 23]}},
 "delays": [{"edge": [4, 2], "delay": 3}],
 "tau": 14,
 "steps": 24})";

inline json EveryKey() { return json::parse(kEveryKeyExample); }

// The paper's synchronous example for 10 steps: valid, and the starting
// point most bad inputs change in one place.
inline json Base() {
  return json::parse(R"({"agents": 5,
    "edges": [[1,2],[1,4],[1,5],[2,1],[2,3],[2,4],[2,5],[4,1],[4,2],[4,3],[4,5],[5,3]],
    "T": "0.3", "alpha": "3.67", "f": 1,
    "x0": ["10","4","2.5","1","8"], "v0": ["0","-6","-5","1","4"],
    "malicious": {"1": {"positions": ["10"]}},
    "steps": 10})");
}

inline json BaseWithoutMalicious() {
  json j = Base();
  j.erase("malicious");
  return j;
}

// Three agents: N1 = {2,3}, N2 = {1}, N3 = {1}; for explicit weights.
inline json Small() {
  return json::parse(R"({"agents": 3, "edges": [[2,1],[3,1],[1,2],[1,3]],
    "T": "0.3", "alpha": "3.67", "f": 0,
    "x0": ["0","1","2"], "v0": ["0","0","0"], "steps": 5})");
}

// A generated graph and generated initial states.
inline json Generated() {
  return json::parse(R"({"graph": {"generator": "k-in", "agents": 50, "k": 4, "seed": 3},
    "T": "1/4", "alpha": 5, "f": 1,
    "x0": {"generator": "uniform", "lo": -2, "hi": 6, "seed": 9},
    "v0": {"generator": "constant", "value": "1/2"}, "steps": 3})");
}

// The text of a scenario file, made when the test runs.
using Input = std::function<std::string()>;
using BaseScenario = json (*)();

// The text as given.
inline Input Text(std::string text) {
  return [text = std::move(text)] { return text; };
}

// `base` with `edit` applied.
inline Input Edit(BaseScenario base, std::function<void(json&)> edit) {
  return [base, edit = std::move(edit)] {
    json j = base();
    edit(j);
    return j.dump();
  };
}

// `base` with the value at each JSON pointer ("/delays", "/x0/1") set to
// the JSON text paired with it.
inline Input Set(BaseScenario base, std::vector<std::pair<std::string, std::string>> values) {
  return Edit(base, [values = std::move(values)](json& j) {
    for (const auto& [pointer, value] : values) j[json::json_pointer(pointer)] = json::parse(value);
  });
}
inline Input Set(BaseScenario base, std::string pointer, std::string value) {
  return Set(base, {{std::move(pointer), std::move(value)}});
}

// `base` without the entry at the JSON pointer.
inline Input Erase(BaseScenario base, std::string pointer) {
  return Edit(base, [pointer = std::move(pointer)](json& j) {
    const json::json_pointer at(pointer);
    json& parent = j[at.parent_pointer()];
    if (parent.is_array()) {
      parent.erase(std::stoul(at.back()));
    } else {
      parent.erase(at.back());
    }
  });
}

// Small() with the explicit weights of its edges (2,1) (3,1) (1,2) (1,3).
inline Input SmallWithWeights(std::string w21, std::string w31, std::string w12, std::string w13) {
  return Edit(Small, [w21, w31, w12, w13](json& j) {
    j["weights"] = {{{"edge", {2, 1}}, {"weight", w21}},
                    {{"edge", {3, 1}}, {"weight", w31}},
                    {{"edge", {1, 2}}, {"weight", w12}},
                    {{"edge", {1, 3}}, {"weight", w13}}};
  });
}

// `text` inserted as the first keys of `base`, for what a json value cannot
// hold (duplicate keys, numbers beyond the double range).
inline Input Prepend(BaseScenario base, std::string text) {
  return [base, text = std::move(text)] { return "{" + text + base().dump().substr(1); };
}

enum class Stage { kParse, kValidate };

struct BadScenario {
  const char* name;
  Input input;
  const char* field;
  const char* fragment;
  Stage stage = Stage::kParse;
};

// Failures name the row.
inline void PrintTo(const BadScenario& row, std::ostream* os) { *os << row.name; }

// The rows of `table`, each to be refused at `stage`.
template <size_t N>
std::vector<BadScenario> AtStage(Stage stage, const BadScenario (&table)[N]) {
  std::vector<BadScenario> rows(std::begin(table), std::end(table));
  for (BadScenario& row : rows) row.stage = stage;
  return rows;
}

class BadScenarioTest : public testing::TestWithParam<BadScenario> {};

// The row's name as the test's name.
template <typename Row>
std::string RowName(const testing::TestParamInfo<Row>& info) {
  return info.param.name;
}

}  // namespace dpmsr::test

#endif  // DPMSR_TESTS_MODEL_SCENARIO_TEST_CASES_H_
