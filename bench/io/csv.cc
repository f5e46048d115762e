#include "bench/io/csv.h"

#include <charconv>
#include <cmath>

#include "bench/io/files.h"
#include "bench/io/input_error.h"

namespace eodbench {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

CsvTable CsvTable::Parse(std::string_view text, const std::string& file) {
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  CsvTable table;
  table.file_ = file;
  size_t line_number = 0;
  size_t position = 0;
  bool have_header = false;
  while (position < text.size()) {
    size_t end = text.find('\n', position);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = Trim(text.substr(position, end - position));
    position = end + 1;
    ++line_number;
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> cells = SplitCells(line);
    if (!have_header) {
      for (const std::string_view cell : cells) {
        if (cell.empty()) {
          throw InputError(file, "line " + std::to_string(line_number),
                           "expected a header row of non-empty column names");
        }
        for (const std::string& seen : table.header_) {
          if (seen == cell) {
            throw InputError(file, "line " + std::to_string(line_number),
                             "column '" + std::string(cell) + "' appears twice in the header");
          }
        }
        table.header_.emplace_back(cell);
      }
      table.columns_.resize(table.header_.size());
      have_header = true;
      continue;
    }
    if (cells.size() != table.header_.size()) {
      throw InputError(file, "line " + std::to_string(line_number),
                       "expected " + std::to_string(table.header_.size()) + " cells, got " +
                           std::to_string(cells.size()));
    }
    for (size_t c = 0; c < cells.size(); ++c) {
      double value = 0.0;
      const std::string_view cell = cells[c];
      const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      if (cell.empty() || result.ec != std::errc() || result.ptr != cell.data() + cell.size() ||
          !std::isfinite(value)) {
        throw InputError(
            file, "line " + std::to_string(line_number) + ", column '" + table.header_[c] + "'",
            "expected a finite number, got '" + std::string(cell) + "'");
      }
      table.columns_[c].push_back(value);
    }
    ++table.rows_;
  }
  if (!have_header) throw InputError(file, "", "expected a header row, the file has none");
  if (table.rows_ == 0)
    throw InputError(file, "", "expected at least one data row after the header");
  return table;
}

CsvTable CsvTable::Read(const std::filesystem::path& path) {
  return Parse(ReadTextFile(path, kMaxTraceBytes), path.string());
}

bool CsvTable::Has(std::string_view name) const {
  for (const std::string& h : header_) {
    if (h == name) return true;
  }
  return false;
}

const std::vector<double>& CsvTable::Column(std::string_view name) const {
  for (size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] == name) return columns_[c];
  }
  throw InputError(file_, "column '" + std::string(name) + "'",
                   "expected a column with that header name, it is missing");
}

}  // namespace eodbench
