// The fixture of the claims tests: a quick-budget context writing into a
// temporary folder, one claim checked by label, and whether a check wrote
// a file it lists.
#ifndef DPMSR_TESTS_CLAIMS_CLAIMS_FIXTURE_H_
#define DPMSR_TESTS_CLAIMS_CLAIMS_FIXTURE_H_

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "claims/checks.h"
#include "claims/registry.h"

namespace dpmsr {

class ClaimsTest : public ::testing::Test {
 protected:
  ClaimResult Check(const std::string& label) { return CheckClaim(FindClaim(label), context_); }
  bool Wrote(const ClaimResult& r, const std::string& file) {
    for (const std::string& f : r.files) {
      if (f == file) return std::filesystem::exists(context_.out() / f);
    }
    return false;
  }
  ClaimContext context_{Budget::kQuick,
                        std::filesystem::temp_directory_path() / "dpmsr-claims-test"};
};

}  // namespace dpmsr

#endif  // DPMSR_TESTS_CLAIMS_CLAIMS_FIXTURE_H_
