// WriteTextFile and WriteAll (model/text_file.h): a written file holds the
// text and no temporary is left; an existing file keeps its mode; a device
// and a symbolic link are written in place; a file that cannot be created
// is an InputError naming the option and the path; a failed write is a
// std::system_error "PATH: REASON"; the temporaries a killed run left are
// removed by the next write of the same target, and only they.
#include "model/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder for one test.
fs::path Folder(const std::string& name) {
  const fs::path folder = fs::path(testing::TempDir()) / ("text_file_test_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string Content(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The names in `folder`, sorted.
std::string Names(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.insert(entry.path().filename().string());
  }
  std::string out;
  for (const std::string& name : names) out += name + " ";
  return out;
}

TEST(WriteTextFileTest, ANewFileHoldsTheTextAndNoTemporaryIsLeft) {
  const fs::path folder = Folder("new");
  WriteTextFile((folder / "out.json").string(), "{}\n", "--out");
  EXPECT_EQ(Content(folder / "out.json"), "{}\n");
  EXPECT_EQ(Names(folder), "out.json ");
}

TEST(WriteTextFileTest, AnExistingFileIsReplacedAndKeepsItsMode) {
  const fs::path folder = Folder("existing");
  const fs::path path = folder / "out.lp";
  std::ofstream(path) << "an older and longer content\n";
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  WriteTextFile(path.string(), "new\n", "--export-lp");
  EXPECT_EQ(Content(path), "new\n");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(Names(folder), "out.lp ");
}

TEST(WriteTextFileTest, ASymbolicLinkIsWrittenThrough) {
  const fs::path folder = Folder("link");
  std::ofstream(folder / "target.txt") << "old\n";
  fs::create_symlink("target.txt", folder / "link.txt");
  WriteTextFile((folder / "link.txt").string(), "new\n", "--out");
  EXPECT_TRUE(fs::is_symlink(folder / "link.txt"));
  EXPECT_EQ(Content(folder / "target.txt"), "new\n");
  EXPECT_EQ(Names(folder), "link.txt target.txt ");
}

TEST(WriteTextFileTest, AMissingFolderIsAnInputErrorNamingTheOptionAndThePath) {
  try {
    WriteTextFile("/nonexistent-dir/x.json", "{}\n", "--out");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--out: cannot write \"/nonexistent-dir/x.json\": No such file or directory");
  }
}

TEST(WriteTextFileTest, AFailedWriteNamesThePathAndTheReason) {
  try {
    WriteTextFile("/dev/full", "{}\n", "--out");
    FAIL() << "no error";
  } catch (const std::system_error& e) {
    EXPECT_STREQ(e.what(), "/dev/full: No space left on device");
  }
}

TEST(WriteAllTest, AFailedWriteNamesTheGivenName) {
  const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  try {
    WriteAll(fd, "text", "standard output");
    FAIL() << "no error";
  } catch (const std::system_error& e) {
    EXPECT_STREQ(e.what(), "standard output: No space left on device");
  }
  ::close(fd);
}

// The ID of a process that has exited and been reaped: no process has it
// (until the system reuses it, which takes a full turn of the PID space).
pid_t DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(RemoveStaleTemporariesTest, TheNextWriteRemovesOnlyTheTargetsTemporariesOfDeadProcesses) {
  const fs::path folder = Folder("stale");
  const std::string target = (folder / "out.csv").string();
  const std::string dead = std::to_string(DeadPid());
  const std::string alive = std::to_string(::getppid());
  // Left by a killed run: two temporaries of the target.
  std::ofstream(folder / ("out.csv.tmp-" + dead + "-0")) << "partial";
  std::ofstream(folder / ("out.csv.tmp-" + dead + "-1")) << "partial";
  // Kept: a live process's temporary, another target's, names of other forms.
  std::ofstream(folder / ("out.csv.tmp-" + alive + "-0")) << "being written";
  std::ofstream(folder / ("other.csv.tmp-" + dead + "-0")) << "another target";
  std::ofstream(folder / ("out.csv.tmp-" + dead)) << "no attempt number";
  std::ofstream(folder / ("out.csv.tmp-" + dead + "-0x")) << "not a number";
  std::ofstream(folder / ("out.csv.tmp-" + dead + "-0.incomplete")) << "kept";
  testing::internal::CaptureStderr();
  WriteTextFile(target, "k,agent,x,v\n", "--csv");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(Content(target), "k,agent,x,v\n");
  EXPECT_EQ(err, "note: removed " + target + ".tmp-" + dead + "-0 left by a killed run\n" +
                     "note: removed " + target + ".tmp-" + dead + "-1 left by a killed run\n")
      << err;
  // In Names' order (sorted as strings: where the live process's name goes
  // depends on the digits of both process IDs).
  std::string kept;
  for (const std::string& name : std::set<std::string>{
           "other.csv.tmp-" + dead + "-0", "out.csv", "out.csv.tmp-" + alive + "-0",
           "out.csv.tmp-" + dead, "out.csv.tmp-" + dead + "-0.incomplete",
           "out.csv.tmp-" + dead + "-0x"}) {
    kept += name + " ";
  }
  EXPECT_EQ(Names(folder), kept);
}

TEST(RemoveStaleTemporariesTest, ATargetInTheWorkingFolderIsNamedAsGiven) {
  const fs::path folder = Folder("stale_relative");
  const fs::path previous = fs::current_path();
  fs::current_path(folder);
  const std::string dead = std::to_string(DeadPid());
  std::ofstream("t.json.tmp-" + dead + "-3") << "partial";
  testing::internal::CaptureStderr();
  const std::vector<std::string> removed = RemoveStaleTemporaries("t.json");
  const std::string err = testing::internal::GetCapturedStderr();
  fs::current_path(previous);
  EXPECT_EQ(removed, std::vector<std::string>{"t.json.tmp-" + dead + "-3"});
  EXPECT_EQ(err, "note: removed t.json.tmp-" + dead + "-3 left by a killed run\n");
  EXPECT_EQ(Names(folder), "");
}

}  // namespace
}  // namespace dpmsr
