// Interrupts: a long run that is sent SIGINT (Ctrl-C) or SIGTERM (a job's
// time limit, kill) stops at its next step boundary, says where it stopped
// and leaves its outputs complete or visibly incomplete, instead of dying
// in the middle of a write.
//
// InstallInterruptHandlers() sets handlers that only record the signal
// (async-signal-safe) and restore the default action, so a second signal
// ends the process at once. Work loops poll InterruptSignal() between steps
// and throw Interrupted; the CLI turns it into "error: interrupted by
// SIGINT: WHERE" and the exit status 128 + the signal's number (130 for
// SIGINT, 143 for SIGTERM), as a shell reports a job ended by the signal.
#ifndef DPMSR_MODEL_INTERRUPT_H_
#define DPMSR_MODEL_INTERRUPT_H_

#include <stdexcept>
#include <string>

namespace dpmsr {

// Installs the handlers of SIGINT and SIGTERM (the dpmsr binary calls it
// once, before any work; library users and tests need not).
void InstallInterruptHandlers();

// The number of the first signal received since the handlers were
// installed, 0 when none was.
int InterruptSignal();

// Forgets a received signal (for tests that raise one, and for a caller
// that has reported it, such as the Python module).
void ClearInterrupt();

// Records `signal` as received, as the handlers do (async-signal-safe): for
// a handler of the embedding program's own, such as the Python module's,
// which chains to the interpreter's.
void RecordInterrupt(int signal);

// "SIGINT", "SIGTERM", or "signal N" for any other.
std::string SignalName(int signal);

// Thrown by a work loop that stopped because of an interrupt. what() is
// "interrupted by SIGINT: WHERE".
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& where);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted(signal, where()) when a signal was received; `where`
// is called only then ("at k = 120 of 400; the CSV holds k = 0..120").
template <typename Where>
void StopIfInterrupted(const Where& where) {
  if (const int signal = InterruptSignal(); signal != 0) throw Interrupted(signal, where());
}

}  // namespace dpmsr

#endif  // DPMSR_MODEL_INTERRUPT_H_
