// Interrupts (model/interrupt.h): a signal is recorded, not acted on, until
// a work loop asks; the default action comes back for a second signal.
#include "model/interrupt.h"

#include <csignal>

#include <gtest/gtest.h>

namespace dpmsr {
namespace {

TEST(InterruptTest, ASignalIsRecordedAndStopsTheNextPoll) {
  ClearInterrupt();
  InstallInterruptHandlers();
  int polls = 0;
  EXPECT_NO_THROW(StopIfInterrupted([&] {
    ++polls;
    return std::string("unused");
  }));
  EXPECT_EQ(polls, 0);  // `where` is built only when stopping
  ASSERT_EQ(std::raise(SIGTERM), 0);
  EXPECT_EQ(InterruptSignal(), SIGTERM);
  try {
    StopIfInterrupted([] { return std::string("at k = 7 of 10"); });
    FAIL() << "no Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_STREQ(e.what(), "interrupted by SIGTERM: at k = 7 of 10");
  }
  // The handler restored the default action: a second SIGTERM would end
  // the process, so the test puts its handlers back before raising again.
  InstallInterruptHandlers();
  ASSERT_EQ(std::raise(SIGINT), 0);
  EXPECT_EQ(InterruptSignal(), SIGTERM);  // the first signal is the one kept
  ClearInterrupt();
  EXPECT_EQ(InterruptSignal(), 0);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace dpmsr
