#include "claims/recorded_runs.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "claims/embedded_data.h"

namespace dpmsr {

std::vector<RecordedRun> ParseRecordedRuns(std::string_view json) {
  const nlohmann::json doc = nlohmann::json::parse(json);
  std::vector<RecordedRun> runs;
  for (const nlohmann::json& entry : doc.at("runs")) {
    const auto fault = [&](const std::string& field, const std::string& what) {
      return std::logic_error(
          fmt::format("claims/recorded_runs.json: runs[{}].{}: {}", runs.size(), field, what));
    };
    const auto text = [&](const char* name) {
      if (!entry.contains(name) || !entry[name].is_string() ||
          entry[name].get<std::string>().empty())
        throw fault(name, "expected a nonempty string");
      return entry[name].get<std::string>();
    };
    const auto count = [&](const nlohmann::json& at, const std::string& field) {
      if (!at.is_number_integer() || at.get<int64_t>() < 0) throw fault(field, "expected a count");
      return at.get<int64_t>();
    };
    RecordedRun r;
    const std::string theorem = text("theorem");
    if (theorem != "sync" && theorem != "async")
      throw fault("theorem", fmt::format("'{}' is neither sync nor async", theorem));
    r.asynchronous = theorem == "async";
    if (!entry.contains("f") || count(entry["f"], "f") < 1) throw fault("f", "expected f >= 1");
    r.f = static_cast<int>(entry["f"].get<int64_t>());
    r.family = text("family");
    r.arithmetic = text("arithmetic");
    r.date = text("date");
    r.build = text("build");
    r.command = text("command");
    if (!entry.contains("graphs") || !entry.contains("runs") || !entry.contains("classes") ||
        !entry["classes"].is_object() || !entry.contains("violations") ||
        !entry["violations"].is_array())
      throw fault("graphs", "graphs, runs, classes and violations are required");
    r.graphs = count(entry["graphs"], "graphs");
    r.runs = count(entry["runs"], "runs");
    int64_t sum = 0;
    for (const auto& [name, n] : entry["classes"].items())
      sum += r.classes[name] = count(n, "classes." + name);
    if (sum != r.graphs)
      throw fault("classes", fmt::format("add up to {}, not graphs = {}", sum, r.graphs));
    for (const nlohmann::json& v : entry["violations"])
      r.violations.push_back(RecordedViolation{v.at("graph").get<std::string>(),
                                               v.at("class").get<std::string>(),
                                               v.at("violation").get<std::string>()});
    runs.push_back(std::move(r));
  }
  return runs;
}

const std::vector<RecordedRun>& RecordedRuns() {
  static const std::vector<RecordedRun> runs = ParseRecordedRuns(EmbeddedRecordedRuns());
  return runs;
}

RecordedPart OverRecorded(const std::vector<RecordedRun>& runs, bool asynchronous,
                          const std::vector<GraphClass>& classes) {
  RecordedPart part;
  for (const RecordedRun& run : runs) {
    if (run.asynchronous != asynchronous) continue;
    std::vector<std::string> names;
    for (GraphClass c : classes) names.push_back(GraphClassName(c, run.f));
    const auto concerned = [&](const std::string& name) {
      return std::find(names.begin(), names.end(), name) != names.end();
    };
    for (const RecordedViolation& v : run.violations) {
      if (concerned(v.graph_class) && !part.violation)
        part.violation =
            fmt::format("{} (f = {}, recorded run of build {}), graph {} ({}): {}", run.family,
                        run.f, run.build, v.graph, v.graph_class, v.violation);
    }
    int64_t n = 0;
    for (const auto& [name, count] : run.classes)
      if (concerned(name)) n += count;
    if (n == 0) continue;
    part.graphs += n;
    part.families.push_back(fmt::format("{} ({} of {} graphs, f = {}, {}, build {})", run.family, n,
                                        run.graphs, run.f, run.arithmetic, run.build));
  }
  return part;
}

}  // namespace dpmsr
