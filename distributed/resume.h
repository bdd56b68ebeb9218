// The outputs of the streams that `--resume FILE` continues
// (docs/scale-out.md): a run writes each item's record whole and flushed,
// so a run cut at any point (SIGKILL, a lost rank, a job's time limit)
// leaves whole lines, at most the last one cut; the next run reads what is
// held, drops an incomplete last line, checks the records against its own
// items, and appends the rest.
#ifndef DPMSR_DISTRIBUTED_RESUME_H_
#define DPMSR_DISTRIBUTED_RESUME_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dpmsr {

// The earlier output at `path` up to and including its last '\n' (a last
// line without its newline is cut, never trusted), or "" when no file is
// there. Throws InputError(option, ...) when it exists and is not a regular
// file or cannot be read.
std::string ReadHeldOutput(const std::string& path, const std::string& option);

// The lines of `held` (text ending with '\n', or empty), without their
// '\n'.
std::vector<std::string_view> HeldLines(std::string_view held);

// Where the records of a stream go: standard output, or a file continued
// from an earlier run.
class StreamOutput {
 public:
  // Standard output.
  StreamOutput() = default;
  // The file at `path`, created when absent, cut to its first `keep` bytes
  // (what the resumed run trusts of it) and appended to. Throws
  // InputError(option, "cannot write \"PATH\": REASON") when it cannot be
  // opened, std::system_error naming the path when cutting it fails.
  StreamOutput(const std::string& path, int64_t keep, const std::string& option);
  ~StreamOutput();
  StreamOutput(const StreamOutput&) = delete;
  StreamOutput& operator=(const StreamOutput&) = delete;

  // Writes `text` whole and flushes it (to the file, or standard output).
  // Throws std::system_error naming the file or "standard output" when a
  // write fails.
  void Write(std::string_view text);
  // Closes the file; throws std::system_error naming it when that fails.
  // (Nothing for standard output.)
  void Close();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace dpmsr

#endif  // DPMSR_DISTRIBUTED_RESUME_H_
