#include "simulation/progress_line.h"

#include <iostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace dpmsr {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled), start_(Clock::now()), last_(start_) {}

bool ProgressLine::Due() {
  if (!enabled_) return false;
  const Clock::time_point now = Clock::now();
  if (now - last_ < std::chrono::seconds(1)) return false;
  last_ = now;
  seconds_ = std::chrono::duration<double>(now - start_).count();
  return true;
}

void ProgressLine::Draw(std::string_view text) {
  fmt::print(std::cerr, "\r{}   ", text);
  drawn_ = true;
}

void ProgressLine::Finish() {
  if (drawn_) fmt::print(std::cerr, "\n");
  drawn_ = false;
}

}  // namespace dpmsr
