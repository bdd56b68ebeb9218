#include "cli/reproduce_command.h"

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include "claims/checks.h"
#include "claims/registry.h"
#include "claims/report.h"
#include "cli/version.h"
#include "model/interrupt.h"
#include "model/out_of_memory.h"

namespace dpmsr {
namespace {

struct ReproduceCommandOptions {
  std::string out = "reproduction";
  std::string budget = "quick";
  std::string claim;
  CommandMode mode = CommandMode::kRun;
};

// Throws std::runtime_error (exit 1) when some check did not complete or some
// control did not come out as it must, after writing the report. On SIGINT
// or SIGTERM it stops between claims and throws Interrupted without writing
// a report: a report always covers every claim asked for.
void RunReproduceCommand(const ReproduceCommandOptions& o) {
  const Budget budget = ParseBudget(o.budget);
  std::vector<Claim> claims;
  if (o.claim.empty()) {
    claims = Registry();
  } else {
    claims.push_back(FindClaim(o.claim));
  }
  ClaimContext context(budget, o.out);
  BeginWork(o.mode);
  // The activity an out-of-memory error names: the claim being checked.
  Activity activity("checking the claims");
  const std::vector<ClaimReport> reports = RunClaims(
      claims, context,
      [&](size_t i, const Claim& c) {
        StopIfInterrupted([&] {
          return fmt::format(
              "stopped before claim {} of {} ({}): {} claims checked, no report written to {}",
              i + 1, claims.size(), c.label, i, o.out);
        });
        activity.Update(fmt::format("checking claim {}", c.label));
        fmt::print(std::cerr, "[{}/{}] {} ...\n", i + 1, claims.size(), c.label);
      },
      [](const ClaimReport& r) {
        fmt::print(std::cerr, "        {} ({:.1f} s){}\n", ClaimStatusName(r.result.status),
                   r.seconds, r.completed ? "" : ": " + r.result.evidence);
      });
  activity.Update(fmt::format("writing the report to {}", o.out));
  WriteReport(context, reports, fmt::format("dpmsr {} (git {})", kVersion, kRevision));
  int incomplete = 0;
  std::vector<std::string> broken;
  for (const ClaimReport& r : reports) {
    incomplete += !r.completed;
    if (r.result.control && !r.result.control->AsExpected()) broken.push_back(r.claim.label);
  }
  fmt::print(std::cerr, "report: {}/report.md and {}/report.json; figures in {}/figures/\n", o.out,
             o.out, o.out);
  if (incomplete > 0)
    throw std::runtime_error(
        fmt::format("{} of {} checks did not complete", incomplete, reports.size()));
  if (!broken.empty())
    throw std::runtime_error(fmt::format(
        "the control of {} did not come out as it must: the check cannot decide the other way",
        fmt::join(broken, ", ")));
}

}  // namespace

void AddReproduceCommand(CLI::App& app, CommandMode mode) {
  auto o = std::make_shared<ReproduceCommandOptions>();
  o->mode = mode;
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Check every claim of the paper (the registry) and write the report with figures");
  cmd->add_option("--out", o->out, "output folder (default: reproduction)");
  cmd->add_option("--budget", o->budget,
                  "quick (small families, under 5 minutes) or full (the exhaustive checks)");
  cmd->add_option("--claim", o->claim, "check only the claim with this label");
  cmd->callback([o] { RunReproduceCommand(*o); });
}

}  // namespace dpmsr
