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
#include <vector>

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

// Removes the temporaries of `path` (PATH.tmp-PID-N beside it) whose
// process PID is no longer alive on this host (kill(PID, 0) fails with
// ESRCH): the remains of a run killed by SIGKILL. A temporary of a live
// process (this one, another run writing the same target, or one of
// another user) is kept, as is every other file. Writes "note: removed
// NAME left by a killed run" to standard error for each one removed and
// returns their names, in sorted order. A temporary in a folder shared across hosts or PID
// namespaces belongs to a process this one cannot see: it counts as dead.
// Failures to list the folder or remove a file are ignored (the temporary
// then stays, as before).
std::vector<std::string> RemoveStaleTemporaries(const std::string& path);

// An output file that appears under its name only once complete: a new
// file, or an existing regular one, is written under a temporary name
// beside it (PATH.tmp-PID-N, created exclusively, with the existing file's
// permission bits, else 0666 less the umask) and renamed onto PATH by
// Commit, or onto PATH.incomplete by KeepIncomplete; an existing file of
// another kind (a device such as /dev/null, a pipe, a symbolic link) is
// written in place. Destroyed before either, it removes its temporary, so
// a failed run leaves PATH as it was and no temporary. A run killed by
// SIGKILL (or a crash) cannot remove it: the next OutputFile of the same
// PATH removes it (RemoveStaleTemporaries).
class OutputFile {
 public:
  // Creates the file that stands for `path`, open for writing. Throws
  // InputError(option, "cannot write \"PATH\": REASON") when it cannot be
  // created (a missing folder, no permission).
  OutputFile(const std::string& path, const std::string& option);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // The target's path, as messages name it.
  const std::string& path() const { return path_; }
  // The name the bytes are written under now: the temporary, or the path
  // itself when written in place.
  const std::string& written_name() const { return written_name_; }
  // The open descriptor, -1 after Close.
  int fd() const { return fd_; }
  // Closes the descriptor (for a writer that reopens written_name() by
  // name, such as HDF5). Throws std::system_error naming path() when the
  // close fails.
  void Close();
  // Closes, renames the temporary onto path() and removes a
  // PATH.incomplete left by an earlier run. Throws std::system_error naming
  // path() when the close or the rename fails.
  void Commit();
  // Closes and renames the temporary onto PATH.incomplete; returns the
  // name the file is kept under (path() itself when written in place).
  // Throws std::system_error naming path() when the close or the rename
  // fails.
  std::string KeepIncomplete();

 private:
  void Rename(const std::string& name);

  std::string path_;
  std::string written_name_;
  int fd_ = -1;
  bool in_place_ = false;
  bool done_ = false;
};

// Whether `a` and `b` name the same file once links and spellings are
// resolved (same.out, ./same.out, a hard or symbolic link to it): the same
// device and inode when both exist, else the same folder and name. "-"
// (standard input or output) is the same as nothing.
bool SameFile(const std::string& a, const std::string& b);

// Flushes standard output (C's stdout, which fmt::print writes to, and
// std::cout). Throws std::system_error naming "standard output" when this
// flush, or any earlier write to standard output, failed.
void FlushStandardOutput();

}  // namespace dpmsr

#endif  // DPMSR_MODEL_TEXT_FILE_H_
