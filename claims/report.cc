#include "claims/report.h"

#include <chrono>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace dpmsr {
namespace {

// A table cell: no line breaks, pipes escaped.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string Links(const std::vector<std::string>& files) {
  std::string out;
  for (const std::string& f : files) {
    if (f.ends_with(".dat") || f.ends_with(".gp") || f.ends_with(".svg")) continue;
    out += fmt::format("{}[{}]({})", out.empty() ? "" : ", ", f.substr(f.rfind('/') + 1), f);
  }
  return out;
}

std::string Anchor(const std::string& label) {
  std::string a;
  for (char c : label) {
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))
      a += c;
    else if (c >= 'A' && c <= 'Z')
      a += static_cast<char>(c - 'A' + 'a');
    else if (c == ' ' || c == '-')
      a += '-';
  }
  return a;
}

std::string Details(const ClaimReport& r) {
  std::string md = fmt::format("### {}\n\n*{}* ({}; section `{}`)\n\n**{}.** {}\n\n", r.claim.label,
                               r.claim.statement, r.claim.kind, r.claim.section,
                               ClaimStatusName(r.result.status), r.result.evidence);
  if (!r.result.values.empty()) {
    for (const auto& [name, value] : r.result.values)
      md += fmt::format("- {}: `{}`\n", name, value);
    md += "\n";
  }
  if (!r.result.files.empty()) md += fmt::format("Files: {}\n\n", Links(r.result.files));
  md += fmt::format("Rerun: `{}`\n\n", r.claim.command);
  return md;
}

}  // namespace

std::vector<ClaimReport> RunClaims(const std::vector<Claim>& claims, ClaimContext& context,
                                   const std::function<void(size_t, const Claim&)>& progress,
                                   const std::function<void(const ClaimReport&)>& done) {
  std::vector<ClaimReport> reports;
  for (size_t i = 0; i < claims.size(); ++i) {
    progress(i, claims[i]);
    ClaimReport report{claims[i], {}, 0, true};
    const auto start = std::chrono::steady_clock::now();
    try {
      report.result = CheckClaim(claims[i], context);
    } catch (const std::exception& e) {
      report.completed = false;
      report.result = ClaimResult{};
      report.result.status = ClaimStatus::kNotCheckable;
      report.result.evidence = fmt::format("The check did not complete: {}", e.what());
    }
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    done(report);
    reports.push_back(std::move(report));
  }
  return reports;
}

void WriteReport(const ClaimContext& context, const std::vector<ClaimReport>& reports,
                 const std::string& producer) {
  nlohmann::json claims = nlohmann::json::array();
  std::map<std::string, int> counts;
  for (const ClaimReport& r : reports) {
    ++counts[ClaimStatusName(r.result.status)];
    claims.push_back({{"label", r.claim.label},
                      {"statement", r.claim.statement},
                      {"kind", r.claim.kind},
                      {"status", ClaimStatusName(r.result.status)},
                      {"evidence", r.result.evidence},
                      {"command", r.claim.command},
                      {"seconds", r.seconds},
                      {"files", r.result.files},
                      {"values", r.result.values}});
  }
  const nlohmann::json doc = {
      {"producer", producer}, {"budget", BudgetName(context.budget())}, {"claims", claims}};
  context.Write("report.json", doc.dump(1) + "\n");

  std::string md = fmt::format(
      "# Reproduction of Dibaji & Ishii (2017)\n\n"
      "Budget `{}`, {} claims: {} reproduced, {} refuted, {} differ, {} not checkable. "
      "Written by {}.\n\n"
      "| claim | statement | kind | status | evidence | rerun |\n|---|---|---|---|---|---|\n",
      BudgetName(context.budget()), reports.size(), counts["reproduced"], counts["refuted"],
      counts["differs"], counts["not checkable"], producer);
  for (const ClaimReport& r : reports) {
    md += fmt::format("| `{}` | {} | {} | {} | [details](#{}){} | `{}` |\n", Cell(r.claim.label),
                      Cell(r.claim.statement), r.claim.kind, ClaimStatusName(r.result.status),
                      Anchor(r.claim.label),
                      r.result.files.empty() ? "" : ", " + Cell(Links(r.result.files)),
                      Cell(r.claim.command));
  }
  md +=
      "\n## Findings\n\nThe claims the exact computation refutes or where the text differs from "
      "it.\n\n";
  for (const ClaimReport& r : reports) {
    if (r.result.status == ClaimStatus::kRefuted || r.result.status == ClaimStatus::kDiffers)
      md += Details(r);
  }
  md +=
      "## Figures\n\nDrawn by gnuplot from the exact trajectories (malicious agents dashed, the "
      "safety interval dotted); `gnuplot NAME.gp` in figures/ redraws one.\n\n";
  for (const ClaimReport& r : reports) {
    for (const std::string& f : r.result.files) {
      if (f.ends_with(".png"))
        md += fmt::format("![{}]({})\n\n*{}* ({})\n\n", r.claim.label, f, r.claim.label, f);
    }
  }
  md += "## Every claim\n\n";
  for (const ClaimReport& r : reports) md += Details(r);
  context.Write("report.md", md);
}

}  // namespace dpmsr
