#include "core/csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace skjump {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  for (auto& text : cells) {
    const auto first = text.find_first_not_of(" \t");
    const auto last = text.find_last_not_of(" \t");
    text = first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
  }
  return cells;
}

double ParseCsvNumber(const std::string& text, const std::string& file, const std::string& where) {
  if (text.empty() || text == "nan" || text == "NaN" || text == "NAN") return std::nan("");
  double value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    throw InputError(file, where, "'" + text + "' is not a number",
                     "use a plain decimal number, or leave the cell empty for a missing value");
  return value;
}

CsvTable CsvTable::Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file", "check the path");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return Parse(buffer.str(), path);
}

CsvTable CsvTable::Parse(const std::string& text, const std::string& name) {
  CsvTable table;
  table.name_ = name;
  std::istringstream in(text);
  std::string line;
  size_t line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    auto cells = SplitCsvLine(line);
    if (!have_header) {
      table.header_ = cells;
      for (size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].empty())
          throw InputError(name, "line " + std::to_string(line_number),
                           "header column " + std::to_string(i + 1) + " has no name",
                           "every column needs a name in the first row");
        if (!table.index_.emplace(cells[i], i).second)
          throw InputError(name, "line " + std::to_string(line_number),
                           "column '" + cells[i] + "' appears twice in the header");
      }
      have_header = true;
      continue;
    }
    if (cells.size() != table.header_.size())
      throw InputError(name, "line " + std::to_string(line_number),
                       "has " + std::to_string(cells.size()) + " cells but the header has " +
                           std::to_string(table.header_.size()),
                       "the file may be truncated or a value contains a comma");
    table.cells_.push_back(std::move(cells));
    table.lines_.push_back(line_number);
  }
  if (!have_header) throw InputError(name, "", "the file is empty", "expected a header row");
  return table;
}

size_t CsvTable::Column(const std::string& column) const {
  const auto it = index_.find(column);
  if (it == index_.end()) {
    std::string columns;
    for (const auto& h : header_) columns += (columns.empty() ? "" : ",") + h;
    throw InputError(name_, "header", "no column '" + column + "' (columns: " + columns + ")",
                     "rename the column or map it in trial.json");
  }
  return it->second;
}

double CsvTable::Number(size_t row, size_t column) const {
  return ParseCsvNumber(cells_[row][column], name_, "line " + std::to_string(lines_[row]) + ", column '" + header_[column] + "'");
}

std::vector<double> CsvTable::Numbers(const std::string& column) const {
  const size_t c = Column(column);
  std::vector<double> values(rows());
  for (size_t r = 0; r < rows(); ++r) values[r] = Number(r, c);
  return values;
}

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "";
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ptr);
}

CsvWriter::CsvWriter(std::vector<std::string> header) : header_(std::move(header)) {}

void CsvWriter::AddRow(const std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) body_ += ',';
    body_ += FormatNumber(values[i]);
  }
  body_ += '\n';
}

void CsvWriter::AddTextRow(const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) body_ += ',';
    const bool quote = cells[i].find_first_of(",\"") != std::string::npos;
    if (quote) {
      body_ += '"';
      for (char c : cells[i]) body_ += c == '"' ? std::string("\"\"") : std::string(1, c);
      body_ += '"';
    } else {
      body_ += cells[i];
    }
  }
  body_ += '\n';
}

std::string CsvWriter::ToString() const {
  std::string text;
  for (size_t i = 0; i < header_.size(); ++i) text += (i ? "," : "") + header_[i];
  return text + '\n' + body_;
}

}  // namespace skjump
