#include "claims/checks.h"

#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "claims/claim_checks.h"
#include "claims/embedded_data.h"
#include "model/input_error.h"
#include "model/scenario_json.h"
#include "model/text_file.h"

namespace dpmsr {
namespace {

const CheckTable& Table() {
  static const CheckTable table = [] {
    CheckTable t;
    AddRobustnessChecks(t);
    AddExampleGraphChecks(t);
    AddPropositionChecks(t);
    AddMatrixChecks(t);
    AddTheoremChecks(t);
    AddSimulationChecks(t);
    return t;
  }();
  return table;
}

}  // namespace

ClaimContext::ClaimContext(Budget budget, std::filesystem::path out)
    : budget_(budget), out_(std::move(out)), families_(std::make_unique<FamilyRuns>()) {
  std::error_code error;
  std::filesystem::create_directories(out_, error);
  if (error)
    throw InputError("--out",
                     fmt::format("cannot create '{}': {}", out_.string(), error.message()));
  // An earlier run's report: its evidence and figures go, so that the folder
  // holds this run's files only and no stale counterexample sits beside the
  // new report.
  if (std::filesystem::exists(out_ / "report.json")) {
    for (const char* part : {"evidence", "figures", "report.md", "report.json"}) {
      std::filesystem::remove_all(out_ / part, error);
      if (error)
        throw InputError("--out", fmt::format("cannot remove the earlier run's '{}': {}",
                                              (out_ / part).string(), error.message()));
    }
  }
  const std::filesystem::path probe = out_ / ".dpmsr-write-test";
  WriteTextFile(probe.string(), "ok", "--out");
  std::filesystem::remove(probe, error);
}

ClaimContext::~ClaimContext() = default;

FamilyRuns& ClaimContext::families() { return *families_; }

std::string ClaimContext::Write(const std::string& relative, const std::string& text) const {
  const std::filesystem::path path = out_ / relative;
  std::filesystem::create_directories(path.parent_path());
  WriteTextFile(path.string(), text, "--out");
  return relative;
}

ClaimResult CheckClaim(const Claim& claim, ClaimContext& context) {
  const auto it = Table().find(claim.label);
  if (it == Table().end())
    throw std::logic_error(fmt::format("claim '{}' of the registry has no check", claim.label));
  return it->second(context);
}

std::vector<std::string> CheckedLabels() {
  std::vector<std::string> labels;
  for (const auto& [label, check] : Table()) labels.push_back(label);
  return labels;
}

Scenario EmbeddedScenario(const std::string& name) {
  for (const EmbeddedExample& e : EmbeddedExamples()) {
    if (e.name == name) return ParseScenario(e.json, "examples/" + name + ".json");
  }
  throw std::logic_error("no example named " + name);
}

ClaimResult Result(ClaimStatus status, std::string evidence) {
  ClaimResult r;
  r.status = status;
  r.evidence = std::move(evidence);
  return r;
}

std::string Slug(const std::string& label) {
  std::string slug;
  for (char c : label) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (keep) {
      slug += c;
    } else if (!slug.empty() && slug.back() != '-') {
      slug += '-';
    }
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return slug;
}

}  // namespace dpmsr
