#include "claims/report.h"

#include <chrono>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>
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

// The anchor GitHub gives a heading `label`: letters lowercased, digits,
// '_' and '-' kept, spaces turned into '-', everything else dropped.
std::string Anchor(const std::string& label) {
  std::string a;
  for (char c : label) {
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')
      a += c;
    else if (c >= 'A' && c <= 'Z')
      a += static_cast<char>(c - 'A' + 'a');
    else if (c == ' ' || c == '-')
      a += '-';
  }
  return a;
}

// The control in a table cell: "refuted, as it must be" or the problem.
std::string ControlCell(const ClaimResult& r) {
  if (!r.control) return "none";
  const Control& c = *r.control;
  if (!c.AsExpected())
    return c.refuted ? "**held refuted: check broken**" : "**passed: check broken**";
  return c.expect_refuted ? "refuted, as it must be" : "holds, as it must";
}

std::string Details(const ClaimReport& r) {
  const ClaimResult& x = r.result;
  std::string md = fmt::format("### {}\n\n*{}* ({}; section `{}`)\n\n**{}.** {}\n\n", r.claim.label,
                               r.claim.statement, r.claim.kind, r.claim.section,
                               ClaimStatusName(x.status), x.evidence);
  if (!x.failed_step.empty())
    md += fmt::format("**The proof step that fails.** {}\n\n", x.failed_step);
  if (!x.missing.empty()) md += fmt::format("**What the paper does not give.** {}\n\n", x.missing);
  if (!x.readings.empty()) {
    md += "**Readings** (the one that gives every hypothesis a role first):\n\n";
    for (const Reading& g : x.readings)
      md += fmt::format("- {}: **{}**. {}\n", g.reading, g.holds ? "holds" : "fails", g.outcome);
    md += "\n";
  }
  if (!x.hypotheses.empty()) {
    md += "**Hypotheses, one by one, and how the evidence meets each:**\n\n";
    for (const HypothesisMet& h : x.hypotheses)
      md += fmt::format("- {}: {}\n", h.hypothesis, h.how);
    md += "\n";
  }
  if (!x.conventions.empty()) {
    md += "**Conventions of the scenario format that the paper does not state:**\n\n";
    for (const Convention& c : x.conventions)
      md += fmt::format("- {}. With it: {}. Without it: {}.\n", c.convention, c.with, c.without);
    md += "\n";
  }
  if (!x.margins.empty()) {
    md +=
        "| quantity | bound | measured | tightest statement the evidence supports "
        "|\n|---|---|---|---|\n";
    for (const Margin& m : x.margins)
      md += fmt::format("| {} | {}{} | {} | {} |\n", Cell(m.quantity), Cell(m.bound),
                        m.weak ? " (**weak**)" : "", Cell(m.measured),
                        Cell(m.tightest.empty() ? "the bound" : m.tightest));
    md += "\n";
  }
  if (x.control) {
    const Control& c = *x.control;
    md +=
        fmt::format("**Control** (a nearby {} statement, the same check): *{}* {} {}\n\n",
                    c.expect_refuted ? "false" : "true", c.statement,
                    c.AsExpected() ? (c.refuted ? "Refuted, as it must be." : "Holds, as it must.")
                                   : (c.refuted ? "REFUTED: the check cannot pass."
                                                : "NOT REFUTED: the check cannot fail."),
                    c.evidence);
  } else if (!x.no_control.empty()) {
    md += fmt::format("**Control:** none can be built: {}\n\n", x.no_control);
  }
  if (!x.values.empty()) {
    for (const auto& [name, value] : x.values) md += fmt::format("- {}: `{}`\n", name, value);
    md += "\n";
  }
  if (!x.files.empty()) md += fmt::format("Files: {}\n\n", Links(x.files));
  md += fmt::format("Rerun: `{}`\n\n", r.claim.command);
  return md;
}

nlohmann::json ResultJson(const ClaimResult& x) {
  nlohmann::json j = nlohmann::json::object();
  j["failed_step"] = x.failed_step;
  j["missing"] = x.missing;
  j["hypotheses"] = nlohmann::json::array();
  for (const HypothesisMet& h : x.hypotheses)
    j["hypotheses"].push_back({{"hypothesis", h.hypothesis}, {"how", h.how}});
  j["readings"] = nlohmann::json::array();
  for (const Reading& g : x.readings)
    j["readings"].push_back({{"reading", g.reading}, {"holds", g.holds}, {"outcome", g.outcome}});
  j["conventions"] = nlohmann::json::array();
  for (const Convention& c : x.conventions)
    j["conventions"].push_back(
        {{"convention", c.convention}, {"with", c.with}, {"without", c.without}});
  j["control"] = nullptr;
  if (x.control)
    j["control"] = {{"statement", x.control->statement},
                    {"expect_refuted", x.control->expect_refuted},
                    {"refuted", x.control->refuted},
                    {"as_expected", x.control->AsExpected()},
                    {"evidence", x.control->evidence}};
  j["no_control"] = x.no_control;
  j["margins"] = nlohmann::json::array();
  for (const Margin& m : x.margins)
    j["margins"].push_back({{"quantity", m.quantity},
                            {"bound", m.bound},
                            {"measured", m.measured},
                            {"weak", m.weak},
                            {"tightest", m.tightest}});
  return j;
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

std::string Headline(const std::vector<ClaimReport>& reports) {
  std::vector<std::string> parts;
  for (ClaimStatus status : AllClaimStatuses()) {
    int count = 0;
    for (const ClaimReport& r : reports) count += r.result.status == status;
    parts.push_back(fmt::format("{} {}", count, ClaimStatusName(status)));
  }
  int controls = 0, broken = 0;
  for (const ClaimReport& r : reports) {
    controls += r.result.control.has_value();
    broken += r.result.control && !r.result.control->AsExpected();
  }
  return fmt::format("{} claims: {}. Controls: {} run, {} as they must come out", reports.size(),
                     fmt::join(parts, ", "), controls, controls - broken);
}

void WriteReport(const ClaimContext& context, const std::vector<ClaimReport>& reports,
                 const std::string& producer) {
  nlohmann::json claims = nlohmann::json::array();
  for (const ClaimReport& r : reports) {
    nlohmann::json entry = {
        {"label", r.claim.label},        {"statement", r.claim.statement},
        {"kind", r.claim.kind},          {"status", ClaimStatusName(r.result.status)},
        {"evidence", r.result.evidence}, {"command", r.claim.command},
        {"seconds", r.seconds},          {"files", r.result.files},
        {"values", r.result.values}};
    entry.update(ResultJson(r.result));
    claims.push_back(std::move(entry));
  }
  const nlohmann::json doc = {{"producer", producer},
                              {"budget", BudgetName(context.budget())},
                              {"headline", Headline(reports)},
                              {"claims", claims}};
  context.Write("report.json", doc.dump(1) + "\n");

  std::string md = fmt::format(
      "# Reproduction of Dibaji & Ishii (2017)\n\n"
      "Budget `{}`, {}. Written by {}.\n\n"
      "| claim | statement | kind | status | control | evidence | rerun |\n"
      "|---|---|---|---|---|---|---|\n",
      BudgetName(context.budget()), Headline(reports), producer);
  for (const ClaimReport& r : reports) {
    md += fmt::format(
        "| `{}` | {} | {} | {} | {} | [details](#{}){} | `{}` |\n", Cell(r.claim.label),
        Cell(r.claim.statement), r.claim.kind, ClaimStatusName(r.result.status),
        ControlCell(r.result), Anchor(r.claim.label),
        r.result.files.empty() ? "" : ", " + Cell(Links(r.result.files)), Cell(r.claim.command));
  }
  md +=
      "\n## Findings\n\nThe claims whose status is not `reproduced`, each with the hypotheses "
      "its evidence meets, the readings checked and the step or data concerned.\n\n";
  for (const ClaimReport& r : reports) {
    if (r.result.status != ClaimStatus::kReproduced) md += Details(r);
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
