// `dpmsr simulate` outputs, running the built binary: the fast engine's CSV
// is its doubles bit for bit (against FastEngine run in-process); the HDF5
// file, read back with the HDF5 C API, holds the CSV's values (bit-equal
// for the fast engine, the exact rationals rounded to nearest for the exact
// one), the written steps and agents of --every and --agents, and its
// attributes; every bad option exits 2 naming it before any work.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "model/rational.h"
#include "model/scenario_json.h"
#include "optimized/fast_engine.h"
#include "reference/safety_interval.h"
#include "test_support/child_process.h"
#include "test_support/examples.h"
#include "trajectory/hdf5_writer.h"

#if DPMSR_TEST_HAVE_HDF5
#include <hdf5.h>
#endif

namespace dpmsr {
namespace {

constexpr int64_t kSteps = 30;

test::ProcessResult Simulate(std::vector<std::string> args) {
  args.insert(args.begin(), {DPMSR_BINARY, "simulate"});
  return test::RunProgram(args);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A CSV row with its values as text.
struct Row {
  int64_t k;
  int agent;
  std::string x, v;
};

std::vector<Row> ReadCsv(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "k,agent,x,v");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    EXPECT_EQ(cells.size(), 4u) << line;
    if (cells.size() != 4) continue;
    rows.push_back({std::stoll(cells[0]), std::stoi(cells[1]), cells[2], cells[3]});
  }
  return rows;
}

// strtod of the whole text; a test failure when some of it is left.
double ReadDouble(const std::string& text) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << text;
  return d;
}

uint64_t Bits(double d) { return std::bit_cast<uint64_t>(d); }

Scenario Example(const std::string& name) {
  Scenario s = test::LoadExample(name);
  s.steps = kSteps;
  return s;
}

// The fast engine's CSV, every step and agent, is FastEngine's position and
// velocity bit for bit; its summary's final spread is the one computed in
// rationals from every normal agent's double (FromDouble), as the summary
// did before it compared doubles.
TEST(SimulateOutputTest, FastCsvIsTheEngineBitForBit) {
  for (const std::string name : {"paper-sync-dpmsr", "paper-async-dpmsr"}) {
    const std::string csv = testing::TempDir() + name + "-fast.csv";
    const test::ProcessResult r = Simulate(
        {"--example", name, "--engine", "fast", "--steps", std::to_string(kSteps), "--csv", csv});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<Row> rows = ReadCsv(csv);
    FastEngine engine(Example(name));
    const int n = engine.scenario().num_agents();
    ASSERT_EQ(rows.size(), static_cast<size_t>((kSteps + 1) * n)) << name;
    size_t q = 0;
    for (;;) {
      for (int i = 0; i < n; ++i, ++q) {
        EXPECT_EQ(rows[q].k, engine.k());
        EXPECT_EQ(rows[q].agent, i + 1);
        EXPECT_EQ(Bits(ReadDouble(rows[q].x)), Bits(engine.position(i)))
            << name << " k = " << engine.k() << " agent " << i + 1 << ": " << rows[q].x;
        EXPECT_EQ(Bits(ReadDouble(rows[q].v)), Bits(engine.velocity(i)))
            << name << " k = " << engine.k() << " agent " << i + 1 << ": " << rows[q].v;
      }
      if (engine.k() == kSteps) break;
      engine.Step();
    }
    std::optional<Rational> lo, hi;
    for (int i = 0; i < n; ++i) {
      if (engine.scenario().IsMalicious(i)) continue;
      const Rational x = FromDouble(engine.position_hat(i, kSteps));
      if (!lo || x < *lo) lo = x;
      if (!hi || x > *hi) hi = x;
    }
    const std::string spread = fmt::format("final spread of normal positions at k = {}: {}\n",
                                           kSteps, FormatSignificant(Rational(*hi - *lo), 10));
    EXPECT_NE(r.err.find(spread), std::string::npos) << spread << r.err;
  }
}

// The first normal agent and step whose double x-hat is outside S in
// rationals (FromDouble against the reference's SafetyInterval), with its
// distance: what the fast engine's summary must name; "" when none is.
std::string FirstExitByRationals(Scenario scenario) {
  const Interval safe = SafetyInterval(scenario);
  FastEngine engine(std::move(scenario));
  for (;;) {
    for (int i = 0; i < engine.scenario().num_agents(); ++i) {
      if (engine.scenario().IsMalicious(i)) continue;
      const Rational x = FromDouble(engine.position_hat(i, engine.k()));
      if (x < safe.lo || x > safe.hi) {
        return fmt::format(
            "NO (agent {} left it at k = {}, {} {} it)", i + 1, engine.k(),
            FormatSignificant(x < safe.lo ? Rational(safe.lo - x) : Rational(x - safe.hi), 10),
            x < safe.lo ? "below" : "above");
      }
    }
    if (engine.k() == engine.scenario().steps) return "";
    engine.Step();
  }
}

// The fast engine's safety verdict is the exact one on its doubles: with
// initial positions 0.1 + 0.6 m / 2^20, not doubles, the agent at the
// lower end of S starts below it by the rounding of its x0 (the exact
// engine stays inside); under the conventional law with a malicious agent
// at 1000, agents leave S for real (70,000 agents: the check's parallel
// pass).
TEST(SimulateOutputTest, FastSafetyVerdictIsExactOnTheDoubles) {
  const std::string rounded = R"({"graph": {"generator": "k-in", "agents": 1000, "k": 4, "seed": 3},
      "T": "1/2", "alpha": 3, "f": 1, "steps": 5, "v0": {"generator": "constant", "value": 0},
      "x0": {"generator": "uniform", "lo": "0.1", "hi": "0.7", "seed": 4}})";
  const std::string pulled = R"({"graph": {"generator": "k-in", "agents": 70000, "k": 4, "seed": 3},
      "T": "1/2", "alpha": 3, "f": 1, "steps": 5, "v0": {"generator": "constant", "value": 0},
      "x0": {"generator": "uniform", "lo": 0, "hi": 1, "seed": 4}, "algorithm": "conventional",
      "malicious": {"1": {"positions": [1000]}}})";
  for (const std::string& json : {rounded, pulled}) {
    const std::string expected = FirstExitByRationals(ParseScenario(json, "test"));
    ASSERT_NE(expected, "") << json;
    const std::string path = testing::TempDir() + "verdict.json";
    std::ofstream(path) << json;
    const test::ProcessResult r = Simulate({path, "--engine", "fast"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("at every step: " + expected + "\n"), std::string::npos)
        << expected << "\n"
        << r.err;
  }
  const std::string path = testing::TempDir() + "verdict.json";
  std::ofstream(path) << rounded;
  const test::ProcessResult exact = Simulate({path, "--engine", "exact"});
  EXPECT_NE(exact.err.find("inside the safety interval at every step k = 0..5: yes"),
            std::string::npos)
      << exact.err;
}

// --decimal N with the fast engine is honoured: N significant digits of
// each double, so within half a unit of the N-th digit (relative 5 10^-N).
TEST(SimulateOutputTest, FastDecimalGivesThatManyDigits) {
  const std::string csv = testing::TempDir() + "decimal.csv";
  const test::ProcessResult r = Simulate({"--example", "paper-sync-dpmsr", "--engine", "fast",
                                          "--steps", "5", "--decimal", "6", "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Row> rows = ReadCsv(csv);
  Scenario s = Example("paper-sync-dpmsr");
  s.steps = 5;
  FastEngine engine(s);
  ASSERT_EQ(rows.size(), 6u * 5u);
  for (size_t q = 0; q < rows.size(); ++q) {
    if (q > 0 && q % 5 == 0) engine.Step();
    const int i = rows[q].agent - 1;
    for (const auto& [text, value] :
         {std::pair{rows[q].x, engine.position(i)}, std::pair{rows[q].v, engine.velocity(i)}}) {
      EXPECT_LE(std::fabs(ReadDouble(text) - value), 5e-6 * std::fabs(value)) << text;
    }
  }
}

// --timing reports the run loop with the counts of the run: K steps of n
// agents, and the rows written (9 written steps of 3 agents).
TEST(SimulateOutputTest, TimingLineCountsTheRun) {
  const test::ProcessResult r =
      Simulate({"--example", "paper-sync-dpmsr", "--engine", "fast", "--steps", "30", "--every",
                "4", "--agents", "2,4-5", "--csv", testing::TempDir() + "timing.csv", "--timing"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const size_t at = r.err.find("run loop: 30 steps of 5 agents in ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
  EXPECT_NE(line.find(" agent-steps/s, 27 rows written: "), std::string::npos) << line;
  EXPECT_EQ(line.substr(line.size() - 7), " rows/s") << line;
  const test::ProcessResult quiet =
      Simulate({"--example", "paper-sync-dpmsr", "--engine", "fast", "--steps", "3"});
  EXPECT_EQ(quiet.err.find("run loop:"), std::string::npos) << quiet.err;
}

// Expects exit 2, an error line "error: OPTION: ..." holding `text`, and
// no run (no summary).
void ExpectRefused(std::vector<std::string> args, const std::string& option,
                   const std::string& text) {
  args.insert(args.begin(), {"--example", "paper-sync-dpmsr", "--steps", "3"});
  const test::ProcessResult r = Simulate(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.ErrorLine().rfind("error: " + option + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.ErrorLine().find(text), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("outcome:"), std::string::npos) << r.err;
}

TEST(SimulateOutputTest, BadOptionsAreRefusedNamingThem) {
  const std::string csv = testing::TempDir() + "refused.csv";
  ExpectRefused({"--csv", csv, "--every", "0"}, "--every",
                "must be in [1, 4611686018427387904], got 0");
  ExpectRefused({"--csv", csv, "--every", "-3"}, "--every",
                "must be in [1, 4611686018427387904], got -3");
  ExpectRefused({"--every", "2"}, "--every", "needs --csv or --hdf5");
  ExpectRefused({"--agents", "2"}, "--agents", "needs --csv or --hdf5");
  ExpectRefused({"--csv", csv, "--agents", "0"}, "--agents", "agent 0 (in \"0\") is outside 1..5");
  ExpectRefused({"--csv", csv, "--agents", "6"}, "--agents", "agent 6 (in \"6\") is outside 1..5");
  ExpectRefused({"--csv", csv, "--agents", "2,,3"}, "--agents", "item 2 of \"2,,3\" is empty");
  ExpectRefused({"--csv", csv, "--agents", "5-2"}, "--agents", "\"5-2\" is an empty range");
  ExpectRefused({"--csv", csv, "--agents", "2,2"}, "--agents", "agent 2 is listed twice");
  ExpectRefused({"--csv", "/nonexistent-dir/x.csv"}, "--csv",
                "cannot write \"/nonexistent-dir/x.csv\": No such file or directory");
  for (const char* engine : {"exact", "fast"}) {
    ExpectRefused({"--engine", engine, "--csv", csv, "--hdf5", "/nonexistent-dir/x.h5"}, "--hdf5",
                  Hdf5Available()
                      ? "cannot write \"/nonexistent-dir/x.h5\": No such file or directory"
                      : "this dpmsr was built without HDF5 (install libhdf5-dev and reconfigure)");
  }
  ExpectRefused({"--csv", csv, "--hdf5", csv}, "--hdf5", "is also the --csv file");
}

#if DPMSR_TEST_HAVE_HDF5

// A dataset read with the C API: its shape, its file type's class, size
// and sign, and its values converted to T.
template <typename T>
struct Dataset {
  std::vector<hsize_t> shape;
  H5T_class_t type_class = H5T_NO_CLASS;
  size_t type_size = 0;
  H5T_sign_t sign = H5T_SGN_ERROR;
  std::vector<T> values;
};

template <typename T>
Dataset<T> ReadDataset(hid_t file, const char* name, hid_t memory_type) {
  Dataset<T> d;
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(set, 0) << name;
  if (set < 0) return d;
  const hid_t type = H5Dget_type(set);
  d.type_class = H5Tget_class(type);
  d.type_size = H5Tget_size(type);
  d.sign = d.type_class == H5T_INTEGER ? H5Tget_sign(type) : H5T_SGN_ERROR;
  const hid_t space = H5Dget_space(set);
  d.shape.resize(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, d.shape.data(), nullptr);
  d.values.resize(H5Sget_simple_extent_npoints(space));
  EXPECT_GE(H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data()), 0) << name;
  H5Sclose(space);
  H5Tclose(type);
  H5Dclose(set);
  return d;
}

// A string attribute of the root group (variable-length).
std::string ReadAttribute(hid_t file, const char* name) {
  const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
  EXPECT_GE(attribute, 0) << name;
  if (attribute < 0) return "";
  const hid_t type = H5Aget_type(attribute);
  EXPECT_EQ(H5Tget_class(type), H5T_STRING) << name;
  EXPECT_GT(H5Tis_variable_str(type), 0) << name;
  char* text = nullptr;
  EXPECT_GE(H5Aread(attribute, type, &text), 0) << name;
  std::string result = text ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attribute);
  return result;
}

// Both engines with --every 4 --agents 5,2,4 on the paper's synchronous
// example, K = 30: the written steps are 0, 4, ..., 28 and the last, 30
// (9 steps), the agents 2, 4, 5 in that order. The HDF5 file holds the CSV's
// values: the fast engine's bit for bit (strtod of the CSV); the exact
// engine's CSV fractions rounded to the nearest double (ToDouble of the
// fraction), which are within 1e-9 of the fast engine's (the forward error
// bound of optimized/forward_error.h for the paper's examples is below
// 1e-9, docs/fast-engine.md).
TEST(SimulateOutputTest, Hdf5HoldsTheCsvValuesWithTheSelection) {
  const std::vector<int64_t> steps = {0, 4, 8, 12, 16, 20, 24, 28, 30};
  const std::vector<int32_t> agents = {2, 4, 5};
  Scenario expected_scenario = Example("paper-sync-dpmsr");
  std::vector<double> fast_x;
  for (const char* engine : {"fast", "exact"}) {
    const std::string csv = testing::TempDir() + engine + "-selected.csv";
    const std::string h5 = testing::TempDir() + engine + "-selected.h5";
    const test::ProcessResult r = Simulate({"--example", "paper-sync-dpmsr", "--engine", engine,
                                            "--steps", std::to_string(kSteps), "--every", "4",
                                            "--agents", "5,2,4", "--csv", csv, "--hdf5", h5});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const bool fast = std::string(engine) == "fast";

    const std::vector<Row> rows = ReadCsv(csv);
    ASSERT_EQ(rows.size(), steps.size() * agents.size()) << engine;
    for (size_t q = 0; q < rows.size(); ++q) {
      EXPECT_EQ(rows[q].k, steps[q / agents.size()]) << engine << " row " << q;
      EXPECT_EQ(rows[q].agent, agents[q % agents.size()]) << engine << " row " << q;
    }

    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0) << h5;
    const Dataset<double> x = ReadDataset<double>(file, "x", H5T_NATIVE_DOUBLE);
    const Dataset<double> v = ReadDataset<double>(file, "v", H5T_NATIVE_DOUBLE);
    const Dataset<int64_t> k = ReadDataset<int64_t>(file, "k", H5T_NATIVE_INT64);
    const Dataset<int32_t> agent = ReadDataset<int32_t>(file, "agent", H5T_NATIVE_INT32);
    const std::vector<hsize_t> shape = {steps.size(), agents.size()};
    for (const Dataset<double>* d : {&x, &v}) {
      EXPECT_EQ(d->shape, shape) << engine;
      EXPECT_EQ(d->type_class, H5T_FLOAT);
      EXPECT_EQ(d->type_size, 8u);
    }
    EXPECT_EQ(k.shape, std::vector<hsize_t>{steps.size()});
    EXPECT_EQ(k.type_class, H5T_INTEGER);
    EXPECT_EQ(k.type_size, 8u);
    EXPECT_EQ(k.sign, H5T_SGN_2);
    EXPECT_EQ(k.values, steps);
    EXPECT_EQ(agent.shape, std::vector<hsize_t>{agents.size()});
    EXPECT_EQ(agent.type_class, H5T_INTEGER);
    EXPECT_EQ(agent.type_size, 4u);
    EXPECT_EQ(agent.values, agents);

    ASSERT_EQ(x.values.size(), rows.size());
    for (size_t q = 0; q < rows.size(); ++q) {
      if (fast) {
        EXPECT_EQ(Bits(x.values[q]), Bits(ReadDouble(rows[q].x))) << "row " << q;
        EXPECT_EQ(Bits(v.values[q]), Bits(ReadDouble(rows[q].v))) << "row " << q;
      } else {
        EXPECT_EQ(Bits(x.values[q]), Bits(ToDouble(ParseRational(rows[q].x)))) << "row " << q;
        EXPECT_EQ(Bits(v.values[q]), Bits(ToDouble(ParseRational(rows[q].v)))) << "row " << q;
        EXPECT_LE(std::fabs(x.values[q] - fast_x[q]), 1e-9) << "row " << q;
      }
    }
    if (fast) fast_x = x.values;

    EXPECT_EQ(ReadAttribute(file, "engine"), fast ? "fast double" : "exact");
    const std::string values = ReadAttribute(file, "values");
    EXPECT_NE(
        values.find(fast ? "the fast engine's doubles"
                         : "the exact engine's rationals, each rounded to the nearest double"),
        std::string::npos)
        << values;
    // The scenario as run reads back to the example with K = 30.
    const std::string scenario = ReadAttribute(file, "scenario");
    EXPECT_EQ(ToJson(ParseScenario(scenario, "scenario attribute")), ToJson(expected_scenario))
        << scenario;
    H5Fclose(file);
  }
}

// An adaptive adversary runs on the exact engine and is frozen before the
// run: the scenario attribute is the frozen, scripted scenario, and rerun
// from it the fast engine writes the same doubles.
TEST(SimulateOutputTest, Hdf5ScenarioOfAFrozenAttackReruns) {
  const std::string adaptive = testing::TempDir() + "constant.json";
  std::ofstream(adaptive) << R"({"agents": 4, "edges": [[1,2],[2,1],[1,3],[3,1],[1,4],[4,1],
                                   [2,3],[3,2],[2,4],[4,2],[3,4],[4,3]],
                                 "T": "1/2", "alpha": 3, "f": 1, "x0": [0, 1, 2, 3],
                                 "v0": [0, 0, 0, 0], "steps": 12,
                                 "malicious": {"1": {"strategy": "constant", "value": 7}}})";
  const std::string first = testing::TempDir() + "frozen-first.h5";
  const test::ProcessResult r = Simulate({adaptive, "--engine", "fast", "--hdf5", first});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("frozen into positions"), std::string::npos) << r.err;
  const hid_t file = H5Fopen(first.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::string frozen = ReadAttribute(file, "scenario");
  const Dataset<double> x = ReadDataset<double>(file, "x", H5T_NATIVE_DOUBLE);
  H5Fclose(file);
  EXPECT_TRUE(ParseScenario(frozen, "scenario attribute").IsScripted()) << frozen;

  const std::string rerun = testing::TempDir() + "frozen.json";
  std::ofstream(rerun) << frozen;
  const std::string second = testing::TempDir() + "frozen-second.h5";
  const test::ProcessResult again = Simulate({rerun, "--engine", "fast", "--hdf5", second});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.err.find("frozen into positions"), std::string::npos) << again.err;
  const hid_t file2 = H5Fopen(second.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file2, 0);
  const Dataset<double> x2 = ReadDataset<double>(file2, "x", H5T_NATIVE_DOUBLE);
  H5Fclose(file2);
  ASSERT_EQ(x.values.size(), 13u * 4u);
  ASSERT_EQ(x2.values.size(), x.values.size());
  for (size_t q = 0; q < x.values.size(); ++q) {
    EXPECT_EQ(Bits(x2.values[q]), Bits(x.values[q])) << q;
  }
  // The malicious agent held 7 from k = 1 on (x[s][0] is agent 1 at k = s).
  for (size_t s = 1; s <= 12; ++s) EXPECT_EQ(x.values[s * 4], 7.0) << s;
}

// Rows are written in groups of 2^22 bytes per dataset: with one agent
// selected, 524288 rows. 600001 written steps cross a group's end; every
// value is checked against the CSV.
TEST(SimulateOutputTest, Hdf5ManyStepsAcrossGroups) {
  const std::string scenario = testing::TempDir() + "two.json";
  std::ofstream(scenario) << R"({"agents": 2, "edges": [[1,2],[2,1]], "T": "1/2", "alpha": 3,
                                 "f": 0, "x0": [0, 1], "v0": [0, 0], "steps": 600000})";
  const std::string csv = testing::TempDir() + "two.csv";
  const std::string h5 = testing::TempDir() + "two.h5";
  const test::ProcessResult r =
      test::RunProgram({DPMSR_BINARY, "simulate", scenario, "--engine", "fast", "--agents", "2",
                        "--every", "1", "--csv", csv, "--hdf5", h5});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Row> rows = ReadCsv(csv);
  ASSERT_EQ(rows.size(), 600001u);
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const Dataset<double> x = ReadDataset<double>(file, "x", H5T_NATIVE_DOUBLE);
  const Dataset<int64_t> k = ReadDataset<int64_t>(file, "k", H5T_NATIVE_INT64);
  H5Fclose(file);
  ASSERT_EQ(x.values.size(), rows.size());
  for (size_t q = 0; q < rows.size(); ++q) {
    ASSERT_EQ(k.values[q], static_cast<int64_t>(q));
    ASSERT_EQ(Bits(x.values[q]), Bits(ReadDouble(rows[q].x))) << "row " << q;
  }
}

// Runs dpmsr simulate ARGS (stderr discarded) and sends it `signal` after
// `delay`; returns its exit status (128 + the signal when killed by one,
// 137 when it had not stopped 30 s later and was killed).
int SimulateSignalled(std::vector<std::string> args, int signal, std::chrono::milliseconds delay) {
  args.insert(args.begin(), {DPMSR_BINARY, "simulate"});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(delay);
  kill(pid, signal);
  // A run that has not stopped 30 s after the signal is killed.
  int status = 0;
  for (int waited = 0; waitpid(pid, &status, WNOHANG) == 0; ++waited) {
    if (waited == 300) kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A fast run of 4 * 10^9 steps interrupted by SIGINT after 0.8 s keeps
// PATH.incomplete, an HDF5 file that reads back: k holds the written steps
// 0, 99991, 2 * 99991, ... and nothing beyond them, x and v as many rows
// of the agents 2 and 5, the engine's doubles bit for bit (FastEngine run
// here), and the attribute `incomplete` says where the run stopped. No
// file is left under the target's name.
TEST(SimulateOutputTest, Hdf5OfAnInterruptedRunIsKeptIncompleteAndReadable) {
  constexpr int64_t kEvery = 99991;
  const std::string h5 = testing::TempDir() + "interrupted.h5";
  std::remove(h5.c_str());
  std::remove((h5 + ".incomplete").c_str());
  ASSERT_EQ(SimulateSignalled(
                {"--example", "paper-sync-dpmsr", "--engine", "fast", "--steps", "4000000000",
                 "--every", std::to_string(kEvery), "--agents", "5,2", "--hdf5", h5},
                SIGINT, std::chrono::milliseconds(800)),
            130);
  EXPECT_NE(access(h5.c_str(), F_OK), 0) << h5 << " exists";
  const std::string kept = h5 + ".incomplete";
  const hid_t file = H5Fopen(kept.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0) << kept;
  const Dataset<double> x = ReadDataset<double>(file, "x", H5T_NATIVE_DOUBLE);
  const Dataset<double> v = ReadDataset<double>(file, "v", H5T_NATIVE_DOUBLE);
  const Dataset<int64_t> k = ReadDataset<int64_t>(file, "k", H5T_NATIVE_INT64);
  const std::string incomplete = ReadAttribute(file, "incomplete");
  H5Fclose(file);
  const size_t rows = k.values.size();
  ASSERT_GE(rows, 1u);
  EXPECT_LT(rows, 4000000000 / kEvery);
  EXPECT_EQ(x.shape, (std::vector<hsize_t>{rows, 2}));
  EXPECT_EQ(v.shape, (std::vector<hsize_t>{rows, 2}));
  const int64_t last = static_cast<int64_t>(rows - 1) * kEvery;
  EXPECT_EQ(incomplete.rfind("stopped at k = ", 0), 0u) << incomplete;
  EXPECT_NE(incomplete.find(
                fmt::format("of 4000000000; the rows hold the written steps k = 0..{}", last)),
            std::string::npos)
      << incomplete;
  Scenario scenario = Example("paper-sync-dpmsr");
  scenario.steps = 4000000000;
  FastEngine engine(std::move(scenario));
  for (size_t row = 0; row < rows; ++row) {
    ASSERT_EQ(k.values[row], static_cast<int64_t>(row) * kEvery);
    while (engine.k() < k.values[row]) engine.Step();
    for (int a = 0; a < 2; ++a) {
      const int agent = a == 0 ? 1 : 4;  // agents 2 and 5, in that order
      ASSERT_EQ(Bits(x.values[row * 2 + a]), Bits(engine.position(agent))) << "row " << row;
      ASSERT_EQ(Bits(v.values[row * 2 + a]), Bits(engine.velocity(agent))) << "row " << row;
    }
  }
}

#else

TEST(SimulateOutputTest, Hdf5IsRefusedInABuildWithoutIt) {
  const test::ProcessResult r =
      Simulate({"--example", "paper-sync-dpmsr", "--hdf5", testing::TempDir() + "x.h5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.ErrorLine(),
            "error: --hdf5: this dpmsr was built without HDF5 (install libhdf5-dev and "
            "reconfigure)");
}

#endif

}  // namespace
}  // namespace dpmsr
