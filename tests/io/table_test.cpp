// Table readers and writers: round trips are exact, hand-written files of every header
// flavour read as written, and every malformed file is refused naming file, line and column.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "sinew/error.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/io/write_table.hpp"

namespace sinew {
namespace {

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("sinew_io_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

Table random_table(int rows, int cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Table t;
  t.name = "random";
  for (int c = 0; c < cols; ++c) t.columns.push_back("col" + std::to_string(c) + (c % 2 ? ".x" : "_moment"));
  double time = u(rng);
  for (int r = 0; r < rows; ++r) {
    time += 1e-3 * (1.0 + u(rng));  // strictly increasing, irregular steps
    t.time.push_back(time);
    // Values over many magnitudes, including exact zero and subnormal-adjacent ones.
    for (int c = 0; c < cols; ++c) t.values.push_back(c == 0 && r % 7 == 0 ? 0.0 : u(rng) * std::pow(10.0, (c * 37 + r) % 40 - 20));
  }
  return t;
}

void expect_same(const Table& a, const Table& b) {
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows(), b.rows());
  for (int r = 0; r < a.rows(); ++r) EXPECT_EQ(a.time[r], b.time[r]) << "row " << r;
  for (size_t i = 0; i < a.values.size(); ++i) ASSERT_EQ(a.values[i], b.values[i]) << "value " << i;  // bit for bit
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, WrittenThenReadIsIdentical) {
  const std::string path = temp_dir() + "/round_trip." + GetParam();
  Table t = random_table(200, 9, 7);
  t.in_degrees = true;
  write_table(path, t);
  const Table back = read_table(path);
  expect_same(t, back);
  if (std::string(GetParam()) != "csv") {
    EXPECT_EQ(back.name, "random");
    ASSERT_TRUE(back.in_degrees.has_value());
    EXPECT_TRUE(*back.in_degrees);
  } else {
    EXPECT_FALSE(back.in_degrees.has_value());
  }
  EXPECT_EQ(back.lines.front(), std::string(GetParam()) == "csv" ? 2 : 8);  // header lines counted
}
INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values("sto", "mot", "csv"));

// A UTF-8 byte-order mark before any table (written by some Windows editors and spreadsheet
// exports) reads as the same table, with the same line numbers.
TEST_P(RoundTrip, ByteOrderMarkChangesNothing) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const std::string plain_path = temp_dir() + "/plain." + GetParam(), marked_path = temp_dir() + "/marked." + GetParam();
    Table t = random_table(1 + static_cast<int>(seed * 7 % 40), 1 + static_cast<int>(seed % 6), seed);
    write_table(plain_path, t);
    std::ifstream in(plain_path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    write_text(marked_path, "\xEF\xBB\xBF" + text);
    const Table plain = read_table(plain_path), marked = read_table(marked_path);
    expect_same(plain, marked);
    EXPECT_EQ(plain.lines, marked.lines);
    EXPECT_EQ(plain.name, marked.name);
  }
}

TEST(ReadTable, StorageVersion1AsWritten) {
  const Table t = parse_table(
      "walk\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
      "time\tGH.z\tUH\n0\t10\t-2.5\n0.01\t+11\t1e-3\n",
      "walk.mot", TableFormat::storage);
  EXPECT_EQ(t.name, "walk");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"GH.z", "UH"}));
  EXPECT_EQ(t.at(0, 1), -2.5);
  EXPECT_EQ(t.at(1, 0), 11.0);
  EXPECT_EQ(t.at(1, 1), 1e-3);
  EXPECT_EQ(t.lines, (std::vector<int>{8, 9}));
  EXPECT_TRUE(*t.in_degrees);
}

TEST(ReadTable, OpenSim4StyleWithoutCountsAndCrLf) {
  // OpenSim 4 writes version=2 tables with metadata and no nRows; Windows line ends.
  const Table t = parse_table(
      "inverse_dynamics\r\nversion=2\r\nOpenSimVersion=4.1\r\nDataType=double\r\ninDegrees=no\r\nendheader\r\n"
      "time\tGH_z_moment\tUH_moment\r\n0.5\t1.25\t-3\r\n0.6\t1.5\t-3.5\r\n",
      "id.sto", TableFormat::storage);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"GH_z_moment", "UH_moment"}));
  EXPECT_EQ(t.rows(), 2);
  EXPECT_EQ(t.at(1, 1), -3.5);
  EXPECT_FALSE(*t.in_degrees);
}

TEST(ReadTable, SimmStyleHeaderAndSpaceSeparated) {
  const Table t = parse_table("old motion\ndatacolumns 2\ndatarows 2\nrange 0 1\nendheader\ntime  UH\n0   5\n1  6\n",
                              "old.mot", TableFormat::storage);
  EXPECT_EQ(t.columns, std::vector<std::string>{"UH"});
  EXPECT_EQ(t.at(1, 0), 6.0);
  EXPECT_FALSE(t.in_degrees.has_value());
}

TEST(ReadTable, CsvWithQuotesCommentsAndSpaces) {
  const Table t = parse_table("# made by hand\n\"time\", GH_z ,\"UH\"\n0, 1, 2\n0.1,3 ,4\n", "m.csv", TableFormat::csv);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"GH_z", "UH"}));
  EXPECT_EQ(t.at(1, 0), 3.0);
  EXPECT_EQ(t.label_line, 2);
}

struct Bad {
  const char* what;
  TableFormat format;
  std::string text;
  int line;
  std::string field;
  std::string message;  // a part of the message
};

const std::string kHead = "m\nversion=1\ninDegrees=no\nendheader\ntime\tGH.z\tUH\n";  // labels on line 5

class Refused : public ::testing::TestWithParam<Bad> {};

TEST_P(Refused, NamesFileLineAndField) {
  const Bad& b = GetParam();
  const std::string source = b.format == TableFormat::csv ? "bad.csv" : "bad.sto";
  try {
    parse_table(b.text, source, b.format);
    FAIL() << b.what << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), source) << b.what;
    EXPECT_EQ(e.line(), b.line) << b.what << ": " << e.what();
    EXPECT_EQ(e.field(), b.field) << b.what << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << b.what << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(source + ":"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Refused,
    ::testing::Values(
        Bad{"malformed number", TableFormat::storage, kHead + "0\t1\t2\n0.1\t1.2.3\t2\n", 7, "GH.z", "'1.2.3' is not a number"},
        Bad{"text in a number", TableFormat::storage, kHead + "0\t1\tabc\n", 6, "UH", "not a number"},
        Bad{"NaN", TableFormat::storage, kHead + "0\t1\t2\n0.1\tNaN\t2\n", 7, "GH.z", "finite"},
        Bad{"infinity", TableFormat::csv, "time,GH.z\n0,inf\n", 2, "GH.z", "finite"},
        Bad{"short row", TableFormat::storage, kHead + "0\t1\n", 6, "UH", "row has 2 values"},
        Bad{"long row", TableFormat::storage, kHead + "0\t1\t2\t3\n", 6, "column 4", "row has 4 values"},
        Bad{"empty CSV cell", TableFormat::csv, "time,GH.z,UH\n0,,2\n", 2, "GH.z", "empty value"},
        Bad{"time goes back", TableFormat::storage, kHead + "0\t1\t2\n0.2\t1\t2\n0.1\t1\t2\n", 8, "time", "must increase"},
        Bad{"time repeats", TableFormat::csv, "time,UH\n0,1\n0,2\n", 3, "time", "must increase"},
        Bad{"no endheader", TableFormat::storage, "m\nversion=1\ntime\tUH\n0\t1\n", 4, "endheader", "no 'endheader'"},
        Bad{"first column not time", TableFormat::csv, "t,UH\n0,1\n", 1, "t", "first column must be 'time'"},
        Bad{"label twice", TableFormat::storage, "m\nendheader\ntime\tUH\tUH\n0\t1\t2\n", 3, "UH", "appears twice"},
        Bad{"nRows disagrees", TableFormat::storage, "m\nnRows=3\nendheader\ntime\tUH\n0\t1\n1\t2\n", 2, "nRows",
            "has 2"},
        Bad{"nColumns disagrees", TableFormat::storage, "m\nnColumns=2\nendheader\ntime\tUH\tGH.z\n0\t1\t2\n", 2,
            "nColumns", "labels 3"},
        Bad{"bad inDegrees", TableFormat::storage, "m\ninDegrees=maybe\nendheader\ntime\tUH\n0\t1\n", 2, "inDegrees",
            "'yes' or 'no'"},
        Bad{"bad version", TableFormat::storage, "m\nversion=7\nendheader\ntime\tUH\n0\t1\n", 2, "version",
            "unsupported"},
        Bad{"vector data", TableFormat::storage, "m\nDataType=Vec3\nendheader\ntime\tUH\n0\t1\n", 2, "DataType",
            "plain numbers"},
        Bad{"no rows", TableFormat::csv, "time,UH\n\n", 2, "", "no rows"}));

TEST(ReadTable, FormatByExtensionAndMissingFile) {
  EXPECT_EQ(table_format_for_path("a/b.MOT", "x"), TableFormat::storage);
  EXPECT_EQ(table_format_for_path("b.csv", "x"), TableFormat::csv);
  try {
    table_format_for_path("results.txt", "--out");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--out");
    EXPECT_NE(std::string(e.what()).find(".sto"), std::string::npos);
  }
  EXPECT_THROW(read_table(temp_dir() + "/absent.sto"), InputError);
}

TEST(ReadTable, AFolderIsNamedAsOneWhateverItsName) {
  for (const std::string name : {"motion_folder", "motion_folder.mot", "motion_folder.csv"}) {
    const std::string folder = temp_dir() + "/" + name;
    std::filesystem::create_directories(folder);
    try {
      read_table(folder, "--motion");
      FAIL() << folder;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--motion");
      EXPECT_NE(std::string(e.what()).find("is a folder, not a file"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sinew
