// A progress line on stderr, redrawn in place: "\rTEXT   " at most about
// once a second, ended by a newline once the work is done if it was ever
// drawn. `dpmsr simulate` and `dpmsr verify` draw it when stderr is a
// terminal.
#ifndef DPMSR_SIMULATION_PROGRESS_LINE_H_
#define DPMSR_SIMULATION_PROGRESS_LINE_H_

#include <chrono>
#include <string_view>

namespace dpmsr {

class ProgressLine {
 public:
  // Draws nothing unless `enabled`; the clock starts now.
  explicit ProgressLine(bool enabled);

  bool enabled() const { return enabled_; }
  // Whether enabled and a second has passed since the last draw (or the
  // start); reads the clock, so callers in a fast loop call it sparingly.
  bool Due();
  // Seconds since the start, as of the last Due() that returned true.
  double seconds() const { return seconds_; }
  // Redraws the line as `text`.
  void Draw(std::string_view text);
  // Ends a drawn line with a newline (once); later draws start a new line.
  void Finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_;
  Clock::time_point last_;
  double seconds_ = 0;
};

}  // namespace dpmsr

#endif  // DPMSR_SIMULATION_PROGRESS_LINE_H_
