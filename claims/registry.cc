#include "claims/registry.h"

#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "claims/embedded_data.h"
#include "model/input_error.h"

namespace dpmsr {
namespace {

std::vector<Claim> ParseRegistry(std::string_view text) {
  const nlohmann::json doc = nlohmann::json::parse(text);
  std::vector<Claim> claims;
  std::set<std::string> labels;
  for (const nlohmann::json& entry : doc.at("claims")) {
    const auto field = [&](const char* name) {
      if (!entry.contains(name) || !entry[name].is_string() ||
          entry[name].get<std::string>().empty())
        throw std::logic_error(fmt::format("claims/registry.json: entry {} has no string \"{}\"",
                                           claims.size() + 1, name));
      return entry[name].get<std::string>();
    };
    Claim c{field("label"), field("section"), field("statement"), field("kind"), field("command")};
    if (!labels.insert(c.label).second)
      throw std::logic_error(fmt::format("claims/registry.json: label '{}' twice", c.label));
    bool known = false;
    for (const std::string& k : ClaimKinds()) known = known || k == c.kind;
    if (!known)
      throw std::logic_error(
          fmt::format("claims/registry.json: '{}': unknown kind '{}'", c.label, c.kind));
    if (c.command != fmt::format("dpmsr reproduce --claim '{}'", c.label))
      throw std::logic_error(
          fmt::format("claims/registry.json: '{}': command '{}'", c.label, c.command));
    claims.push_back(std::move(c));
  }
  return claims;
}

}  // namespace

const std::vector<std::string>& ClaimKinds() {
  static const std::vector<std::string> kinds = {"exact computation", "exhaustive enumeration",
                                                 "property", "symbolic proof"};
  return kinds;
}

const std::vector<Claim>& Registry() {
  static const std::vector<Claim> claims = ParseRegistry(EmbeddedRegistry());
  return claims;
}

const Claim& FindClaim(std::string_view label) {
  std::string known;
  for (const Claim& c : Registry()) {
    if (c.label == label) return c;
    known += fmt::format("{}'{}'", known.empty() ? "" : ", ", c.label);
  }
  throw InputError("--claim",
                   fmt::format("no claim labelled '{}'; the registry has {}", label, known));
}

std::string ClaimStatusName(ClaimStatus status) {
  switch (status) {
    case ClaimStatus::kReproduced:
      return "reproduced";
    case ClaimStatus::kRefuted:
      return "refuted";
    case ClaimStatus::kProofStepFails:
      return "proof step fails";
    case ClaimStatus::kReadingDependent:
      return "reading-dependent";
    case ClaimStatus::kDiffers:
      return "differs";
    case ClaimStatus::kUnderdetermined:
      return "underdetermined";
    case ClaimStatus::kNotCheckable:
      return "not checkable";
  }
  return "?";
}

const std::vector<ClaimStatus>& AllClaimStatuses() {
  static const std::vector<ClaimStatus> all = {
      ClaimStatus::kReproduced,       ClaimStatus::kRefuted, ClaimStatus::kProofStepFails,
      ClaimStatus::kReadingDependent, ClaimStatus::kDiffers, ClaimStatus::kUnderdetermined,
      ClaimStatus::kNotCheckable};
  return all;
}

Budget ParseBudget(std::string_view name) {
  if (name == "quick") return Budget::kQuick;
  if (name == "full") return Budget::kFull;
  throw InputError("--budget", fmt::format("'{}' is not a budget; use quick or full", name));
}

std::string BudgetName(Budget budget) { return budget == Budget::kQuick ? "quick" : "full"; }

}  // namespace dpmsr
