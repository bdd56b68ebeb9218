// Tests that need a program from outside the build (nauty, clasp, CBC,
// gnuplot): DPMSR_REQUIRE_TOOL(program, package) at the start of a test body
// (or a fixture's SetUp) skips the test with a message naming the Debian
// package when `program` is not on PATH. In CI (the environment variable CI
// set, as CI runs .ci/run) a missing program fails the test instead, so CI
// can never go green by skipping: run.sh installs every such package.
#ifndef DPMSR_TEST_SUPPORT_EXTERNAL_TOOL_H_
#define DPMSR_TEST_SUPPORT_EXTERNAL_TOOL_H_

#include <gtest/gtest.h>

#include "test_support/child_process.h"

#define DPMSR_REQUIRE_TOOL(program, package)                                    \
  do {                                                                          \
    if (!::dpmsr::test::OnPath(program)) {                                      \
      if (::dpmsr::test::InContinuousIntegration()) {                           \
        FAIL() << (program) << " is not on PATH (Debian package " << (package)  \
               << "): CI must run every test; ./run.sh test installs it";       \
      }                                                                         \
      GTEST_SKIP() << "needs " << (program) << " (Debian package " << (package) \
                   << ": apt-get install " << (package) << ")";                 \
    }                                                                           \
  } while (false)

#endif  // DPMSR_TEST_SUPPORT_EXTERNAL_TOOL_H_
