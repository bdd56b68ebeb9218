#include "model/interrupt.h"

#include <csignal>

#include <fmt/format.h>

namespace dpmsr {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void RecordSignal(int signal) {
  if (received == 0) received = signal;
  std::signal(signal, SIG_DFL);
}

}  // namespace

std::string SignalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return fmt::format("signal {}", signal);
  }
}

void InstallInterruptHandlers() {
  std::signal(SIGINT, RecordSignal);
  std::signal(SIGTERM, RecordSignal);
}

int InterruptSignal() { return received; }

void ClearInterrupt() { received = 0; }

void RecordInterrupt(int signal) {
  if (received == 0) received = signal;
}

Interrupted::Interrupted(int signal, const std::string& where)
    : std::runtime_error(fmt::format("interrupted by {}: {}", SignalName(signal), where)),
      signal_(signal) {}

}  // namespace dpmsr
