#include "test_support/solvers.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace dpmsr::test {

ProcessResult RunClasp(const std::string& opb, const std::vector<std::string>& options) {
  std::vector<std::string> argv = {"clasp"};
  argv.insert(argv.end(), options.begin(), options.end());
  return RunProgram(argv, opb);
}

ProcessResult RunCbc(const std::string& lp, double seconds) {
  const std::string base = fmt::format("/tmp/dpmsr_cbc.{}", getpid());
  const std::string lp_path = base + ".lp", sol_path = base + ".sol";
  std::ofstream(lp_path) << lp;
  std::remove(sol_path.c_str());
  std::vector<std::string> argv = {"cbc", lp_path};
  if (seconds > 0) argv.insert(argv.end(), {"sec", fmt::format("{}", seconds)});
  argv.insert(argv.end(), {"solve", "solu", sol_path});
  ProcessResult result = RunProgram(argv);
  std::ifstream in(sol_path);
  result.out.assign(std::istreambuf_iterator<char>(in), {});
  std::remove(lp_path.c_str());
  std::remove(sol_path.c_str());
  return result;
}

}  // namespace dpmsr::test
