// The CSV writer: every double read back by strtod is the same double
// (bit for bit), over chunk boundaries; text rows as given; an unwritable
// path refused naming the option.
#include "trajectory/csv_writer.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/input_error.h"

namespace dpmsr {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Doubles from every part of the range: specials of the format, values
// that are not short decimals, and raw bit patterns (splitmix64, finite
// ones kept).
std::vector<double> TestDoubles() {
  std::vector<double> values = {0.0,
                                -0.0,
                                0.1,
                                -0.1,
                                1.0 / 3,
                                2.0 / 3,
                                1e300,
                                -1e-300,
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                -2.2250738585072014e-308,
                                123456789012345678.0,
                                1.0 + 0x1p-52};
  uint64_t state = 20261218;
  while (values.size() < 100000) {
    uint64_t z = (state += 0x9e3779b97f4a7c15);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9;
    z = (z ^ (z >> 27)) * 0x94d049bb133111eb;
    z ^= z >> 31;
    const double d = std::bit_cast<double>(z);
    if (std::isfinite(d)) values.push_back(d);
  }
  return values;
}

TEST(CsvWriterTest, DoublesReadBackBitIdentical) {
  const std::string path = testing::TempDir() + "doubles.csv";
  const std::vector<double> values = TestDoubles();
  // Written three times over, so that the file (about 13 MB) crosses the
  // writer's chunks of 4 MiB several times.
  constexpr int kRounds = 3;
  {
    CsvWriter csv(path, "--csv");
    for (int round = 0; round < kRounds; ++round) {
      for (size_t q = 0; q + 1 < values.size(); ++q) {
        csv.Row(round * 1000000000000LL + static_cast<int64_t>(q), static_cast<int>(q) + 1,
                values[q], values[q + 1]);
      }
    }
    csv.Finish();
  }
  std::istringstream in(ReadFile(path));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "k,agent,x,v");
  size_t rows = 0;
  for (int round = 0; round < kRounds; ++round) {
    for (size_t q = 0; q + 1 < values.size(); ++q, ++rows) {
      ASSERT_TRUE(std::getline(in, line)) << "row " << rows;
      const char* p = line.c_str();
      char* end = nullptr;
      EXPECT_EQ(std::strtoll(p, &end, 10), round * 1000000000000LL + static_cast<int64_t>(q));
      ASSERT_EQ(*end, ',') << line;
      EXPECT_EQ(std::strtol(end + 1, &end, 10), static_cast<long>(q) + 1);
      ASSERT_EQ(*end, ',') << line;
      const double x = std::strtod(end + 1, &end);
      ASSERT_EQ(*end, ',') << line;
      const double v = std::strtod(end + 1, &end);
      ASSERT_EQ(*end, '\0') << line;
      // Bit for bit: -0.0 stays -0.0.
      ASSERT_EQ(std::bit_cast<uint64_t>(x), std::bit_cast<uint64_t>(values[q])) << line;
      ASSERT_EQ(std::bit_cast<uint64_t>(v), std::bit_cast<uint64_t>(values[q + 1])) << line;
    }
  }
  EXPECT_FALSE(std::getline(in, line)) << line;
  EXPECT_EQ(rows, kRounds * (values.size() - 1));
}

// Shortest form, by hand: the fewest digits that read back.
TEST(CsvWriterTest, ShortestForms) {
  const std::string path = testing::TempDir() + "short.csv";
  {
    CsvWriter csv(path, "--csv");
    csv.Row(0, 1, 0.1, -0.0);
    csv.Row(7, 12, 1.0 / 3, 2.5e-7);
    csv.Row(-1, 3, 1e300, 5.0);
    csv.Finish();
  }
  EXPECT_EQ(ReadFile(path),
            "k,agent,x,v\n0,1,0.1,-0\n7,12,0.3333333333333333,2.5e-07\n-1,3,1e+300,5\n");
}

// Text rows, one longer than a chunk (an exact fraction can be).
TEST(CsvWriterTest, TextRowsAsGiven) {
  const std::string path = testing::TempDir() + "text.csv";
  const std::string long_value(CsvWriter::kChunkBytes + 10, '7');
  {
    CsvWriter csv(path, "--csv");
    csv.Row(0, 1, "5/2", "-1/3");
    csv.Row(1, 2, long_value, "0");
    csv.Row(2, 3, 0.5, 0.25);
    csv.Finish();
  }
  EXPECT_EQ(ReadFile(path), "k,agent,x,v\n0,1,5/2,-1/3\n1,2," + long_value + ",0\n2,3,0.5,0.25\n");
}

TEST(CsvWriterTest, UnwritablePathIsRefusedNamingTheOption) {
  try {
    CsvWriter csv("/nonexistent-dir/x.csv", "--csv");
    FAIL() << "opened /nonexistent-dir/x.csv";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--csv");
    EXPECT_EQ(std::string(e.what()),
              "--csv: cannot write \"/nonexistent-dir/x.csv\": No such file or directory");
  }
}

// A writer destroyed without Finish (a failed run, or a check-only run)
// leaves the file created and empty.
TEST(CsvWriterTest, WithoutFinishNothingIsWritten) {
  const std::string path = testing::TempDir() + "unfinished.csv";
  {
    CsvWriter csv(path, "--csv");
    csv.Row(0, 1, 1.0, 2.0);
  }
  std::ifstream in(path);
  EXPECT_TRUE(in.good());
  EXPECT_EQ(ReadFile(path), "");
}

}  // namespace
}  // namespace dpmsr
