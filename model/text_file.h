// Reading an input file whole, and writing output: the one way the model,
// the trajectory writers and the CLI read scenario and graph files and
// write files and standard output, so that every read and every write is
// checked.
//
// A failed write, close or rename throws std::system_error, whose what()
// is "NAME: REASON" (NAME the file's path, or "standard output"; REASON the
// system's, "No space left on device"): the world misbehaved, not the
// input, so the CLI exits 1 with "error: NAME: REASON".
#ifndef DPMSR_MODEL_TEXT_FILE_H_
#define DPMSR_MODEL_TEXT_FILE_H_

#include <string>
#include <string_view>

namespace dpmsr {

// The text of the file at `path`, or of standard input for "-". Throws
// InputError naming `path` as the field, with the system's reason ("cannot
// read: No such file or directory"), when it cannot be opened or read.
std::string ReadTextFile(const std::string& path);

// Writes all of `bytes` to the open file descriptor `fd` (retrying short
// and interrupted writes). Throws std::system_error naming `name` when a
// write fails.
void WriteAll(int fd, std::string_view bytes, const std::string& name);

// Makes `text` the whole content of the file at `path`. A new file, or an
// existing regular one, is written under a temporary name beside it
// (PATH.tmp-PID-N) that is renamed onto `path` once every byte is written
// and the file closed, so a failed write leaves `path` as it was (absent,
// or its old content) and no temporary; an existing file of another kind
// (a device such as /dev/null, a pipe, a symbolic link) is written in
// place. An existing file keeps its permission bits; a new one gets 0666
// less the umask. Throws InputError(option, "cannot write \"PATH\":
// REASON") when the file cannot be created (a missing folder, no
// permission), and std::system_error naming `path` when a write, the
// close or the rename fails.
void WriteTextFile(const std::string& path, std::string_view text, const std::string& option);

// Flushes standard output (C's stdout, which fmt::print writes to, and
// std::cout). Throws std::system_error naming "standard output" when this
// flush, or any earlier write to standard output, failed.
void FlushStandardOutput();

}  // namespace dpmsr

#endif  // DPMSR_MODEL_TEXT_FILE_H_
