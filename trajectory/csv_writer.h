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
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/text_file.h"

namespace dpmsr {

class CsvWriter {
 public:
  // Chunks written to the file: large enough that a write(2) per chunk
  // costs nothing per row.
  static constexpr size_t kChunkBytes = size_t{1} << 22;

  // Opens the output for `path` ("-": standard output) and buffers the
  // header. A file is written under a temporary name beside `path`
  // (OutputFile, model/text_file.h) and appears as `path` only when
  // Finish succeeds. Throws InputError(option, ...) when the file cannot be
  // created, so that a bad path fails before any work.
  CsvWriter(const std::string& path, const std::string& option);
  // Removes the temporary unless Finish or FinishIncomplete kept it; what
  // was buffered is dropped (a run that failed or only checked its input
  // leaves no file).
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
  // Ends the rows so far with the comment line "# incomplete: NOTE", writes
  // them and keeps the file as PATH.incomplete (standard output and a file
  // written in place end with the same line); returns the name it is kept
  // under ("standard output" for "-"). Throws std::system_error as Finish.
  std::string FinishIncomplete(std::string_view note);

 private:
  // Writes the whole buffer to the file and empties it.
  void Flush();
  // Makes room for `bytes` more at the end of the buffer.
  char* Reserve(size_t bytes) {
    if (used_ + bytes > buffer_.size()) Grow(bytes);
    return buffer_.data() + used_;
  }
  void Grow(size_t bytes);

  std::string path_;                  // as named in messages
  std::string option_;                // the option that named the file, e.g. --csv
  std::unique_ptr<OutputFile> file_;  // null for standard output
  int fd_ = -1;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

}  // namespace dpmsr

#endif  // DPMSR_TRAJECTORY_CSV_WRITER_H_
