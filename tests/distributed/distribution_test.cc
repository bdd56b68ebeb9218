// The single-process distribution and the resumable outputs
// (distributed/distribution.h, distributed/resume.h).
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "distributed/distribution.h"
#include "distributed/resume.h"
#include "model/input_error.h"
#include "model/interrupt.h"

namespace dpmsr {
namespace {

std::string Temporary(const std::string& name) {
  return ::testing::TempDir() + "/distribution_test-" + std::to_string(getpid()) + "-" + name;
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

WorkStream Doubling(std::vector<std::string> payloads, std::vector<std::string>* emitted) {
  WorkStream stream;
  stream.payloads = std::move(payloads);
  stream.work = [](const std::string& p) { return p + p; };
  stream.emit = [emitted](int64_t i, const std::string& r) {
    emitted->push_back(std::to_string(i) + ":" + r);
  };
  stream.interrupted_where = [](int64_t emitted) { return "after " + std::to_string(emitted); };
  return stream;
}

TEST(LocalDistribution, EmitsEveryResultInOrder) {
  std::vector<std::string> emitted;
  LocalDistribution local;
  local.Run(Doubling({"a", "b", "c"}, &emitted));
  EXPECT_EQ(emitted, (std::vector<std::string>{"0:aa", "1:bb", "2:cc"}));
  EXPECT_EQ(local.size(), 1);
  EXPECT_TRUE(local.is_root());
}

TEST(LocalDistribution, ASignalStopsBeforeTheNextItem) {
  InstallInterruptHandlers();
  ClearInterrupt();
  std::vector<std::string> emitted;
  WorkStream stream = Doubling({"a", "b", "c"}, &emitted);
  stream.work = [](const std::string& p) {
    if (p == "b") std::raise(SIGTERM);
    return p;
  };
  LocalDistribution local;
  try {
    local.Run(stream);
    FAIL() << "no Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_EQ(std::string(e.what()), "interrupted by SIGTERM: after 2");
  }
  EXPECT_EQ(emitted, (std::vector<std::string>{"0:a", "1:b"}));
  ClearInterrupt();
}

TEST(ReadHeldOutput, DropsALastLineWithoutItsNewline) {
  const std::string path = Temporary("held");
  WriteFile(path, "one\ntwo\nthr");
  EXPECT_EQ(ReadHeldOutput(path, "--resume"), "one\ntwo\n");
  WriteFile(path, "partial");
  EXPECT_EQ(ReadHeldOutput(path, "--resume"), "");
  WriteFile(path, "one\n");
  EXPECT_EQ(ReadHeldOutput(path, "--resume"), "one\n");
  std::remove(path.c_str());
  EXPECT_EQ(ReadHeldOutput(path, "--resume"), "");  // absent: nothing held
}

TEST(ReadHeldOutput, AFolderIsRefusedNamingTheOption) {
  try {
    ReadHeldOutput(::testing::TempDir(), "--resume");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--resume");
  }
}

// A device has no earlier output: /dev/zero would be read for ever.
TEST(ReadHeldOutput, ADeviceIsRefusedNamingTheOption) {
  for (const char* device : {"/dev/null", "/dev/zero"}) {
    try {
      ReadHeldOutput(device, "--resume");
      FAIL() << device << ": no InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--resume");
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
}

TEST(HeldLines, SplitsAtNewlines) {
  EXPECT_EQ(HeldLines("a\n\nbc\n"), (std::vector<std::string_view>{"a", "", "bc"}));
  EXPECT_TRUE(HeldLines("").empty());
}

TEST(StreamOutput, CutsTheFileToWhatIsKeptThenAppends) {
  const std::string path = Temporary("out");
  WriteFile(path, "kept\ncut line");
  {
    StreamOutput out(path, 5, "--resume");
    out.Write("new\n");
    out.Close();
  }
  EXPECT_EQ(FileText(path), "kept\nnew\n");
  std::remove(path.c_str());
  {
    StreamOutput out(path, 0, "--resume");  // created when absent
    out.Write("first\n");
  }
  EXPECT_EQ(FileText(path), "first\n");
  std::remove(path.c_str());
}

TEST(StreamOutput, AMissingFolderIsRefusedNamingTheOption) {
  try {
    StreamOutput out(::testing::TempDir() + "/no-such-folder/out", 0, "--resume");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--resume");
  }
}

}  // namespace
}  // namespace dpmsr
