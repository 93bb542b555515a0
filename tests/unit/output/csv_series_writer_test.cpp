#include "core/output/csv_series_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "../reference/temp_dir.hpp"
#include "read_text.hpp"

namespace tf {
namespace {

using testing::read_lines;
using testing::TempDir;

std::vector<double> parse_row(const std::string& line) {
  std::vector<double> values;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) values.push_back(std::stod(cell));
  return values;
}

TEST(CsvSeriesWriter, StreamsToPartAndRenamesOnClose) {
  TempDir tmp;
  const auto file = tmp.path() / "gauges.csv";
  CsvSeriesWriter csv(file, {"time_s", "G1", "G2"});
  const std::vector<double> row1{0.0, 0.125, -0.5};
  const std::vector<double> row2{0.02, 1.0 / 3.0, 2.5e-7};
  csv.write_row(row1);
  csv.write_row(row2);
  csv.flush();

  EXPECT_FALSE(std::filesystem::exists(file));
  ASSERT_TRUE(std::filesystem::exists(csv.part_path()));
  EXPECT_EQ(csv.part_path(), tmp.path() / "gauges.csv.part");
  EXPECT_EQ(read_lines(csv.part_path()).size(), 3u);  // flushed rows are on disk while open

  csv.close();
  EXPECT_FALSE(std::filesystem::exists(csv.part_path()));
  ASSERT_TRUE(std::filesystem::exists(file));
  const auto lines = read_lines(file);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "time_s,G1,G2");
  for (std::size_t r = 0; r < 2; ++r) {
    const auto values = parse_row(lines[r + 1]);
    const auto& expected = r == 0 ? row1 : row2;
    ASSERT_EQ(values.size(), 3u);
    // %.10g rounds to 10 significant digits: relative error at most 0.5e-9.
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(values[c], expected[c], 5e-10 * std::abs(expected[c])) << "row " << r << " col " << c;
  }
}

TEST(CsvSeriesWriter, DestructorClosesAndRenames) {
  TempDir tmp;
  const auto file = tmp.path() / "series.csv";
  {
    CsvSeriesWriter csv(file, {"time_s"});
    csv.write_row(std::vector<double>{1.5});
  }
  EXPECT_EQ(read_lines(file), (std::vector<std::string>{"time_s", "1.5"}));
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "series.csv.part"));
}

TEST(CsvSeriesWriter, CloseIncompleteKeepsThePartFile) {
  TempDir tmp;
  const auto file = tmp.path() / "probes.csv";
  CsvSeriesWriter csv(file, {"time_s", "P1"});
  csv.write_row(std::vector<double>{0.5, 1200.0});
  csv.close_incomplete();
  EXPECT_FALSE(csv.is_open());
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_EQ(read_lines(csv.part_path()), (std::vector<std::string>{"time_s,P1", "0.5,1200"}));
  csv.close();  // already closed: nothing to rename
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(CsvSeriesWriter, RowSizeMismatchThrows) {
  TempDir tmp;
  CsvSeriesWriter csv(tmp.path() / "a.csv", {"time_s", "G1"});
  EXPECT_THROW(csv.write_row(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(csv.write_row(std::vector<double>{1.0, 2.0, 3.0}), std::invalid_argument);
  csv.close();
  EXPECT_EQ(read_lines(tmp.path() / "a.csv"), (std::vector<std::string>{"time_s,G1"}));
  EXPECT_THROW(csv.write_row(std::vector<double>{1.0, 2.0}), std::logic_error);
}

TEST(CsvSeriesWriter, BadColumnNamesThrow) {
  TempDir tmp;
  const auto file = tmp.path() / "a.csv";
  EXPECT_THROW(CsvSeriesWriter(file, {}), std::invalid_argument);
  EXPECT_THROW(CsvSeriesWriter(file, {"time_s", "G1", "G1"}), std::invalid_argument);
  EXPECT_THROW(CsvSeriesWriter(file, {"time_s", "a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvSeriesWriter(file, {"time_s", ""}), std::invalid_argument);
}

TEST(CsvSeriesWriter, ReplacesAFinishedFileOfAnEarlierRun) {
  TempDir tmp;
  const auto old = tmp.write("gauges.csv", "time_s\n1\n");
  CsvSeriesWriter csv(old, {"time_s"});
  EXPECT_FALSE(std::filesystem::exists(old));  // a new run never leaves an old complete file
}

TEST(CsvSeriesWriter, ResumesAtTheRestartsSize) {
  TempDir tmp;
  const auto file = tmp.path() / "gauges.csv";
  std::uintmax_t at_restart = 0;
  {
    CsvSeriesWriter csv(file, {"time_s", "G1"});
    csv.write_row(std::vector<double>{0.0, 1.0});
    at_restart = csv.bytes_written();
    csv.write_row(std::vector<double>{0.1, 2.0});  // after the restart: cut away on resume
    csv.close_incomplete();
  }
  CsvSeriesWriter resumed(file, {"time_s", "G1"}, at_restart);
  resumed.write_row(std::vector<double>{0.1, 3.0});
  resumed.close();
  const auto lines = read_lines(file);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "time_s,G1");
  EXPECT_EQ(lines[1], "0,1");
  EXPECT_EQ(lines[2], "0.1,3");
}

TEST(CsvSeriesWriter, ResumingAMissingShortOrOtherSeriesThrows) {
  TempDir tmp;
  const auto file = tmp.path() / "gauges.csv";
  const auto error_of = [&](std::vector<std::string> columns, std::uintmax_t bytes) -> std::string {
    try {
      CsvSeriesWriter csv(file, std::move(columns), bytes);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of({"time_s", "G1"}, 10).find("missing"), std::string::npos);
  tmp.write("gauges.csv.part", "time_s,G1\n0,1\n");
  EXPECT_NE(error_of({"time_s", "G1"}, 100).find("shorter"), std::string::npos);
  const std::string other = error_of({"time_s", "G2"}, 14);
  EXPECT_NE(other.find("gauges.csv.part"), std::string::npos) << other;
  EXPECT_NE(other.find("header"), std::string::npos) << other;
}

TEST(CsvSeriesWriter, UnwritableFolderThrows) {
  TempDir tmp;
  EXPECT_THROW(CsvSeriesWriter(tmp.path() / "missing" / "a.csv", {"time_s"}), std::runtime_error);
}

}  // namespace
}  // namespace tf
