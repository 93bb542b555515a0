#include "core/output/csv_series_writer.hpp"

#include <cerrno>
#include <cstring>
#include <set>
#include <system_error>
#include <stdexcept>
#include <utility>

namespace tf {
namespace {

constexpr auto kFlushInterval = std::chrono::seconds(1);

void check_columns(const std::vector<std::string>& columns) {
  if (columns.empty()) throw std::invalid_argument("a CSV series needs at least one column");
  std::set<std::string> seen;
  for (const auto& c : columns) {
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument("CSV column name '" + c +
                                  "' is empty or holds a comma, quote or line break");
    if (!seen.insert(c).second) throw std::invalid_argument("CSV column '" + c + "' appears twice");
  }
}

std::string header_of(const std::vector<std::string>& columns) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  return header + "\n";
}

}  // namespace

CsvSeriesWriter::CsvSeriesWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  check_columns(columns_);
  std::filesystem::remove(path_);
  const auto part = part_path();
  out_ = std::fopen(part.c_str(), "w");
  if (!out_) throw std::runtime_error("cannot create " + part.string() + ": " + std::strerror(errno));
  std::fputs(header_of(columns_).c_str(), out_);
  flush();
}

CsvSeriesWriter::CsvSeriesWriter(std::filesystem::path path, std::vector<std::string> columns,
                                 std::uintmax_t bytes)
    : path_(std::move(path)), columns_(std::move(columns)) {
  check_columns(columns_);
  const auto part = part_path();
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(part, error);
  if (error || size < bytes)
    throw std::runtime_error("cannot resume " + part.string() + ": " +
                             (error ? "it is missing" : "it is shorter than at the restart (" +
                                                            std::to_string(size) + " < " +
                                                            std::to_string(bytes) + " bytes)"));
  std::filesystem::resize_file(part, bytes);
  out_ = std::fopen(part.c_str(), "r+");
  if (!out_) throw std::runtime_error("cannot open " + part.string() + ": " + std::strerror(errno));
  const std::string header = header_of(columns_);
  std::string first(header.size(), '\0');
  const bool same = std::fread(first.data(), 1, first.size(), out_) == first.size() && first == header;
  if (!same || std::fseek(out_, 0, SEEK_END) != 0) {
    std::fclose(std::exchange(out_, nullptr));
    throw std::runtime_error("cannot resume " + part.string() + ": its header is not " + header);
  }
  last_flush_ = std::chrono::steady_clock::now();
}

CsvSeriesWriter::~CsvSeriesWriter() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; the .part file stays for inspection
  }
}

std::filesystem::path CsvSeriesWriter::part_path() const {
  auto part = path_;
  part += ".part";
  return part;
}

void CsvSeriesWriter::write_row(std::span<const double> values) {
  if (!out_) throw std::logic_error("write_row on the closed CSV series " + path_.string());
  if (values.size() != columns_.size())
    throw std::invalid_argument("CSV row of " + std::to_string(values.size()) + " values for the " +
                                std::to_string(columns_.size()) + " columns of " + path_.string());
  for (std::size_t i = 0; i < values.size(); ++i)
    std::fprintf(out_, "%s%.10g", i ? "," : "", values[i]);
  std::fputc('\n', out_);
  if (std::chrono::steady_clock::now() - last_flush_ >= kFlushInterval) flush();
}

void CsvSeriesWriter::flush() {
  if (!out_) return;
  if (std::fflush(out_) != 0 || std::ferror(out_))
    throw std::runtime_error("cannot write " + part_path().string() + ": " + std::strerror(errno));
  last_flush_ = std::chrono::steady_clock::now();
}

std::uintmax_t CsvSeriesWriter::bytes_written() {
  flush();
  return std::filesystem::file_size(part_path());
}

void CsvSeriesWriter::close_file() {
  std::FILE* f = std::exchange(out_, nullptr);
  const bool ok = !std::ferror(f);
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("cannot write " + part_path().string() + ": " + std::strerror(errno));
}

void CsvSeriesWriter::close() {
  if (!out_) return;
  close_file();
  std::filesystem::rename(part_path(), path_);
}

void CsvSeriesWriter::close_incomplete() {
  if (out_) close_file();
}

}  // namespace tf
