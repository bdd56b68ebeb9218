#include "trajectory/csv_writer.h"

#include <unistd.h>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "model/text_file.h"

namespace dpmsr {

namespace {

// The longest row of doubles: k (20 characters with a sign), agent (11),
// two doubles in shortest form (at most 24 each, -2.2250738585072014e-308),
// three commas and the newline.
constexpr size_t kMaxDoubleRow = 20 + 11 + 2 * 24 + 4;

}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::string& option)
    : path_(path == "-" ? "standard output" : path), option_(option) {
  if (path == "-") {
    fd_ = STDOUT_FILENO;
  } else {
    file_ = std::make_unique<OutputFile>(path, option);
    fd_ = file_->fd();
  }
  // A chunk, plus room for the row that crosses it.
  buffer_.resize(kChunkBytes + kMaxDoubleRow);
  constexpr std::string_view kHeader = "k,agent,x,v\n";
  std::memcpy(Reserve(kHeader.size()), kHeader.data(), kHeader.size());
  used_ += kHeader.size();
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::Row(int64_t k, int agent, double x, double v) {
  char* const begin = Reserve(kMaxDoubleRow);
  // Compiled format: no format string parsed per row; "{}" on a double is
  // the shortest round-trip form (Dragonbox).
  char* const end = fmt::format_to(begin, FMT_COMPILE("{},{},{},{}\n"), k, agent, x, v);
  used_ += end - begin;
  if (used_ >= kChunkBytes) Flush();
}

void CsvWriter::Row(int64_t k, int agent, std::string_view x, std::string_view v) {
  char* const begin = Reserve(kMaxDoubleRow + x.size() + v.size());
  char* end = fmt::format_to(begin, FMT_COMPILE("{},{},"), k, agent);
  end = std::copy(x.begin(), x.end(), end);
  *end++ = ',';
  end = std::copy(v.begin(), v.end(), end);
  *end++ = '\n';
  used_ += end - begin;
  if (used_ >= kChunkBytes) Flush();
}

void CsvWriter::Grow(size_t bytes) {
  // Only a row of long exact values gets here (the buffer holds less than
  // a chunk and room for the longest row of doubles), so it grows to hold
  // the row.
  buffer_.resize(used_ + bytes);
}

void CsvWriter::Flush() {
  // Whatever the program printed to standard output goes first.
  if (fd_ == STDOUT_FILENO) FlushStandardOutput();
  WriteAll(fd_, std::string_view(buffer_.data(), used_), path_);
  used_ = 0;
}

void CsvWriter::Finish() {
  Flush();
  if (file_) file_->Commit();
}

std::string CsvWriter::FinishIncomplete(std::string_view note) {
  const std::string line = fmt::format("# incomplete: {}\n", note);
  std::memcpy(Reserve(line.size()), line.data(), line.size());
  used_ += line.size();
  Flush();
  return file_ ? file_->KeepIncomplete() : path_;
}

}  // namespace dpmsr
