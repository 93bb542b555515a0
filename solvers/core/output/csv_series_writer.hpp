#pragma once
// A CSV time series streamed to "<path>.part" and renamed to <path> by close(): a killed run
// leaves only the .part file, which no reader takes for a finished one. Rows are flushed to the
// file at least once a second of wall time, and by flush().
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace tf {

class CsvSeriesWriter {
public:
  // Writes the header line. Column names must be non-empty, distinct and free of commas,
  // quotes and line breaks (std::invalid_argument otherwise). A <path> left by an earlier run is
  // removed, since this series replaces it. Throws std::runtime_error when the file cannot be
  // created.
  CsvSeriesWriter(std::filesystem::path path, std::vector<std::string> columns);
  // Resumes a series a killed or paused run left as "<path>.part": cuts it back to `bytes` (its
  // size at the restart, bytes_written()) and appends from there. Throws std::runtime_error
  // naming the file when it is missing or shorter, or its header is not these columns.
  CsvSeriesWriter(std::filesystem::path path, std::vector<std::string> columns, std::uintmax_t bytes);
  ~CsvSeriesWriter();  // closes (renames) if still open
  CsvSeriesWriter(const CsvSeriesWriter&) = delete;
  CsvSeriesWriter& operator=(const CsvSeriesWriter&) = delete;

  // values.size() must equal the number of columns (throws std::invalid_argument otherwise).
  // Values are printed with 10 significant digits (%.10g); NaN and infinities as nan / inf.
  // Throws std::logic_error after close.
  void write_row(std::span<const double> values);
  void flush();
  // The size of the .part file after a flush(): the position a resumed run cuts back to.
  std::uintmax_t bytes_written();
  // Closes the file and renames "<path>.part" to <path>; does nothing when already closed.
  void close();
  // Closes the file but leaves it as "<path>.part" (a run that failed); nothing when closed.
  void close_incomplete();
  bool is_open() const { return out_ != nullptr; }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path part_path() const;
  const std::vector<std::string>& columns() const { return columns_; }

private:
  void close_file();

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::FILE* out_ = nullptr;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace tf
