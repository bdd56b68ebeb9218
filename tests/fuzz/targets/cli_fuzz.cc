// The argument layer of every dpmsr command: argv fuzzed, each command run
// in CommandMode::kCheckOnly (cli/command_mode.h), so that it parses its
// options, reads and checks its input files, and stops where its work
// would begin. The input is split into arguments at newlines and NUL
// bytes (at most 24 arguments); every '/' becomes '_', so that a path can
// only name a file of the target's temporary folder, which holds a few
// inputs (fig1.txt, k5.g6, family.d6, the examples as NAME.json) and is
// emptied and refilled after every run. Standard input is /dev/null.
//
// Asserted: the command exits 0 (input checked, help, version) or 2 (bad
// input: an InputError or an option CLI11 refuses); exit 1, an error that
// is not about the input, is a finding, printed with the command's stderr.
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "claims/embedded_data.h"
#include "cli/run_dpmsr.h"
#include "fuzz_support.h"

namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxArguments = 24;

struct Folder {
  fs::path path;
  int home = -1;  // the working directory to return to
  std::vector<std::pair<std::string, std::string>> files;
};

Folder& TheFolder() {
  static Folder folder;
  return folder;
}

// Empties the folder and writes its inputs, unless it holds exactly them:
// in kCheckOnly mode a command creates or truncates files (an output
// opened before the work) but writes nothing into them, so names and
// sizes tell, and most runs cost no file writes.
void Refill(const Folder& folder) {
  size_t intact = 0, entries = 0;
  for (const auto& entry : fs::directory_iterator(folder.path)) {
    ++entries;
    for (const auto& [name, text] : folder.files) {
      if (entry.path().filename() == name && entry.is_regular_file() &&
          entry.file_size() == text.size()) {
        ++intact;
      }
    }
  }
  if (entries == folder.files.size() && intact == entries) return;
  for (const auto& entry : fs::directory_iterator(folder.path)) fs::remove_all(entry.path());
  for (const auto& [name, text] : folder.files) std::ofstream(folder.path / name) << text;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Folder& folder = TheFolder();
  std::string templ = (fs::temp_directory_path() / "dpmsr-cli-fuzz-XXXXXX").string();
  if (!mkdtemp(templ.data())) dpmsr::fuzz::Fail("cannot create a temporary folder");
  folder.path = templ;
  folder.home = open(".", O_RDONLY | O_DIRECTORY);
  folder.files = {
      {"fig1.txt", "agents 5\n1 2\n1 4\n1 5\n2 1\n2 3\n2 4\n3 1\n3 2\n3 5\n4 3\n4 5\n5 2\n5 3\n"},
      {"k5.g6", "D~{\n"},
      // The complete digraph on 3 agents and the Fig. 1 graph (dpmsr graph
      // --to digraph6).
      {"family.d6", "&B\\o\n&DV[FQ?\n"},
  };
  for (const dpmsr::EmbeddedExample& e : dpmsr::EmbeddedExamples()) {
    folder.files.push_back({std::string(e.name) + ".json", std::string(e.json)});
  }
  Refill(folder);
  // The commands' standard output is not looked at; standard input is
  // empty.
  if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "r", stdin)) {
    dpmsr::fuzz::Fail("cannot redirect standard output and input");
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args = {"dpmsr"};
  std::string current;
  for (size_t q = 0; q <= size && args.size() <= kMaxArguments; ++q) {
    if (q == size || data[q] == '\n' || data[q] == '\0') {
      args.push_back(current);
      current.clear();
    } else {
      current += data[q] == '/' ? '_' : static_cast<char>(data[q]);
    }
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const Folder& folder = TheFolder();
  std::ostringstream err;
  std::streambuf* const saved = std::cerr.rdbuf(err.rdbuf());
  if (chdir(folder.path.c_str()) != 0) dpmsr::fuzz::Fail("cannot enter the temporary folder");
  const int status =
      dpmsr::RunDpmsr(static_cast<int>(args.size()), argv.data(), dpmsr::CommandMode::kCheckOnly);
  if (fchdir(folder.home) != 0) dpmsr::fuzz::Fail("cannot leave the temporary folder");
  std::cerr.rdbuf(saved);
  Refill(folder);
  if (status != 0 && status != 2) {
    std::string command;
    for (size_t a = 1; a < args.size(); ++a) command += " '" + args[a] + "'";
    dpmsr::fuzz::Fail("exit status " + std::to_string(status) + " for dpmsr" + command +
                      "; stderr: " + err.str());
  }
  return 0;
}
