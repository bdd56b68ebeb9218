// The CSV trajectory of `dpmsr simulate`: the header `k,agent,x,v`, then
// one row per written step and agent.
//
// Rows are formatted into a large memory buffer that goes to the file in
// chunks of about kChunkBytes by write(2): no stream call per row. A double is
// written in fmt's shortest round-trip form ("{}": the fewest digits that
// strtod reads back as the same double, e.g. 0.1, -2.5e-07, 1e+300), at
// about 10^7 rows per second; an exact value is written as given text.
#ifndef DPMSR_TRAJECTORY_CSV_WRITER_H_
#define DPMSR_TRAJECTORY_CSV_WRITER_H_

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace dpmsr {

class CsvWriter {
 public:
  // Chunks written to the file: large enough that a write(2) per chunk
  // costs nothing per row.
  static constexpr size_t kChunkBytes = size_t{1} << 22;

  // Opens `path` for writing, truncating it ("-": standard output) and
  // buffers the header. Throws InputError(option, ...) when the file
  // cannot be opened, so that a bad path fails before any work.
  CsvWriter(const std::string& path, const std::string& option);
  // Closes the file. What was buffered but not yet written by Finish() is
  // dropped (a run that failed or only checked its input writes no more).
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // A row k,agent,x,v of doubles (shortest round-trip form); agent 1-based.
  void Row(int64_t k, int agent, double x, double v);
  // A row whose values are already text (exact fractions, --decimal N).
  void Row(int64_t k, int agent, std::string_view x, std::string_view v);

  // Writes the rest of the buffer and closes the file (flushes standard
  // output). Throws std::system_error whose what() is "PATH: REASON" (or
  // "standard output: REASON") when a write or the close fails (a full
  // disk, a closed pipe).
  void Finish();

 private:
  // Writes the whole buffer to the file and empties it.
  void Flush();
  // Makes room for `bytes` more at the end of the buffer.
  char* Reserve(size_t bytes) {
    if (used_ + bytes > buffer_.size()) Grow(bytes);
    return buffer_.data() + used_;
  }
  void Grow(size_t bytes);

  std::string path_;    // as named in messages
  std::string option_;  // the option that named the file, e.g. --csv
  int fd_ = -1;
  bool owns_fd_ = false;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

}  // namespace dpmsr

#endif  // DPMSR_TRAJECTORY_CSV_WRITER_H_
