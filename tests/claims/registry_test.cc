// The registry is complete (every claim has a check and every check a
// claim), names the paper's labels, and refuses bad input; the small-graph
// families have the known counts.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "claims/checks.h"
#include "claims/registry.h"
#include "claims/report.h"
#include "claims/small_graphs.h"
#include "model/input_error.h"

namespace dpmsr {
namespace {

TEST(RegistryTest, EveryClaimHasACheckAndEveryCheckAClaim) {
  std::set<std::string> registry, checked;
  for (const Claim& c : Registry()) registry.insert(c.label);
  for (const std::string& label : CheckedLabels()) checked.insert(label);
  EXPECT_EQ(registry, checked);
  EXPECT_GE(registry.size(), 40u);
}

// The registry covers what the reproduction promises: the definition, every
// item of the robustness lemma, both lemmas, both directions of both
// theorems, the corollaries, the proposition, the remarks, the safety
// intervals and the figures of Section `sect: simulations`.
TEST(RegistryTest, CoversTheRequiredClaims) {
  std::set<std::string> labels;
  for (const Claim& c : Registry()) labels.insert(c.label);
  for (const char* required : {"(def:robustgraph)",
                               "lemma:robust graphs (i)",
                               "lemma:robust graphs (ii)",
                               "lemma:robust graphs (iii) r-connected",
                               "lemma:robust graphs (iv)",
                               "lemma:robust graphs (v) bound",
                               "lemma:robust graphs (v) complete",
                               "fig:robustgraph",
                               "lemmapositionupdates",
                               "Lemma: DelayFinalEqu",
                               "NecSufSynch (sufficiency)",
                               "NecSufSynch (necessity)",
                               "cor:Synch",
                               "Theorem: DelaySuf (sufficiency)",
                               "Prop: Asynch2frobust",
                               "Prop: Asynch2frobust (2f-robust)",
                               "Corollory: f-localAsycnronousSecond-Order",
                               "Cor: Time-varying",
                               "remark: omissive faults",
                               "remark: added links",
                               "eqn:  SafetyInterval",
                               "eqn:  DelaySafetyInterval",
                               "fig:syncposconventional",
                               "fig:syncposrobust",
                               "fig:syncposnotrobust",
                               "fig:asyncposnotrobust",
                               "fig:asyncposrobust"}) {
    EXPECT_TRUE(labels.count(required)) << required;
  }
}

#ifdef DPMSR_PAPER_TEX
// Every label is a \label of the paper (the part before " (" when the label
// covers several statements), except the remarks of the unlabelled
// subsection "Further Results and Discussions", whose title must be there.
TEST(RegistryTest, LabelsAreThePapersLabels) {
  std::ifstream file(DPMSR_PAPER_TEX);
  ASSERT_TRUE(file) << DPMSR_PAPER_TEX;
  std::stringstream text;
  text << file.rdbuf();
  const std::string tex = text.str();
  for (const Claim& c : Registry()) {
    std::string base = c.label;
    if (base.starts_with("remark: ")) {
      EXPECT_EQ(c.section, "Further Results and Discussions") << c.label;
    } else {
      const size_t cut = base.find(" (");
      if (cut != std::string::npos && base != "(def:robustgraph)") base = base.substr(0, cut);
      EXPECT_NE(tex.find("\\label{" + base + "}"), std::string::npos) << c.label;
    }
    if (c.section != "Further Results and Discussions") {
      EXPECT_NE(tex.find("\\label{" + c.section + "}"), std::string::npos) << c.section;
    } else {
      EXPECT_NE(tex.find("\\subsection{Further Results and Discussions}"), std::string::npos);
    }
  }
}
#endif

TEST(RegistryTest, UnknownLabelAndBudgetAreInputErrors) {
  try {
    FindClaim("fig:nothing");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--claim");
    EXPECT_NE(std::string(e.what()).find("fig:nothing"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fig:syncposrobust"), std::string::npos);
  }
  EXPECT_EQ(ParseBudget("quick"), Budget::kQuick);
  EXPECT_EQ(ParseBudget("full"), Budget::kFull);
  try {
    ParseBudget("huge");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--budget");
  }
}

TEST(RegistryTest, UnwritableOutputFolderIsAnInputError) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "dpmsr-claims-file";
  std::ofstream(file) << "x";
  try {
    ClaimContext context(Budget::kQuick, file / "out");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--out");
  }
  std::filesystem::remove(file);
}

TEST(RegistryTest, StatusNamesAreDistinctAndKnown) {
  std::set<std::string> names;
  for (ClaimStatus status : AllClaimStatuses()) names.insert(ClaimStatusName(status));
  EXPECT_EQ(names,
            (std::set<std::string>{"reproduced", "refuted", "proof step fails", "reading-dependent",
                                   "differs", "underdetermined", "not checkable"}));
}

// A control that comes out the wrong way is shown as a broken check, in the
// table, the details and the headline's count.
TEST(ReportTest, AControlThatPassesIsShownAsABrokenCheck) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "dpmsr-report-test";
  std::filesystem::remove_all(out);
  ClaimContext context(Budget::kQuick, out);
  ClaimReport good{Registry()[0], {}, 0.5, true}, broken{Registry()[1], {}, 0.5, true};
  good.result.status = ClaimStatus::kReproduced;
  good.result.evidence = "checked";
  good.result.control = Control{"a nearby false statement", true, true, "refuted by G"};
  broken.result.status = ClaimStatus::kReproduced;
  broken.result.evidence = "checked";
  broken.result.control = Control{"another false statement", true, false, "nothing found"};
  WriteReport(context, {good, broken}, "test");
  std::ifstream file(out / "report.md");
  std::stringstream text;
  text << file.rdbuf();
  const std::string md = text.str();
  EXPECT_NE(md.find("2 claims: 2 reproduced, 0 refuted, 0 proof step fails, 0 reading-dependent, "
                    "0 differs, 0 underdetermined, 0 not checkable. Controls: 2 run, 1 as they "
                    "must come out"),
            std::string::npos)
      << md.substr(0, 400);
  EXPECT_NE(md.find("| refuted, as it must be |"), std::string::npos);
  EXPECT_NE(md.find("| **passed: check broken** |"), std::string::npos);
  EXPECT_NE(md.find("NOT REFUTED: the check cannot fail"), std::string::npos);
  std::filesystem::remove_all(out);
}

// A folder holding an earlier run's report loses its evidence and figures
// when a new run starts there; other files stay.
TEST(RegistryTest, AnEarlierRunsEvidenceIsRemoved) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "dpmsr-stale-test";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out / "evidence");
  std::ofstream(out / "report.json") << "{}";
  std::ofstream(out / "evidence" / "stale.json") << "{}";
  std::ofstream(out / "notes.txt") << "mine";
  ClaimContext context(Budget::kQuick, out);
  EXPECT_FALSE(std::filesystem::exists(out / "evidence" / "stale.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "report.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "notes.txt"));
  EXPECT_EQ(context.Write("evidence/new.txt", "x"), "evidence/new.txt");
  EXPECT_TRUE(std::filesystem::exists(out / "evidence" / "new.txt"));
  std::filesystem::remove_all(out);
}

// OEIS A000273 (digraphs) and A000088 (graphs) on 1..4 and 1..6 agents.
TEST(SmallGraphsTest, FamiliesHaveTheKnownCounts) {
  const size_t digraphs[] = {1, 3, 16, 218};
  for (int n = 1; n <= 4; ++n) EXPECT_EQ(AllDigraphs(n).size(), digraphs[n - 1]) << n;
  const size_t graphs[] = {1, 2, 4, 11, 34, 156};
  for (int n = 1; n <= 6; ++n) EXPECT_EQ(AllGraphs(n).size(), graphs[n - 1]) << n;
}

TEST(SmallGraphsTest, CanonicalFormIdentifiesIsomorphicGraphsOnly) {
  const Digraph path(3, {{0, 1}, {1, 2}}), relabelled(3, {{2, 0}, {0, 1}}),
      star(3, {{0, 1}, {0, 2}});
  EXPECT_EQ(CanonicalForm(path), CanonicalForm(relabelled));
  EXPECT_NE(CanonicalForm(path), CanonicalForm(star));
  EXPECT_THROW(CanonicalForm(Digraph(7, {})), std::invalid_argument);
}

}  // namespace
}  // namespace dpmsr
