#include "core/csv.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/string_printf.h"

namespace skjump {

namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

const char* DelimiterName(char delimiter) {
  return delimiter == ';' ? "semicolon" : delimiter == '\t' ? "tab" : "comma";
}

std::string DelimiterText(char delimiter) { return delimiter == '\t' ? "tab" : std::string{'\'', delimiter, '\''}; }

// The decimal separator of a cell that is a number with a fraction ("1.5", "-0,25e3"); 0 for
// anything else (integers, text, empty cells).
char DecimalSeparatorOf(std::string_view cell) {
  size_t i = 0;
  if (i < cell.size() && (cell[i] == '+' || cell[i] == '-')) ++i;
  auto digits = [&] {
    const size_t start = i;
    while (i < cell.size() && std::isdigit(static_cast<unsigned char>(cell[i]))) ++i;
    return i - start;
  };
  const size_t before = digits();
  if (i >= cell.size() || (cell[i] != '.' && cell[i] != ',')) return 0;
  const char separator = cell[i++];
  if (before + digits() == 0) return 0;
  if (i < cell.size() && (cell[i] == 'e' || cell[i] == 'E')) {
    ++i;
    if (i < cell.size() && (cell[i] == '+' || cell[i] == '-')) ++i;
    if (digits() == 0) return 0;
  }
  return i == cell.size() ? separator : 0;
}

bool IsContentLine(std::string_view line) { return !line.empty() && line[0] != '#'; }

// BOM, line ends and the delimiter (from the header line, the first content line).
CsvDialect DetectLayout(std::string_view text, const std::vector<std::string_view>& lines, const std::string& name) {
  CsvDialect dialect;
  dialect.bom = text.substr(0, kBom.size()) == kBom;
  const size_t newline = text.find('\n');
  dialect.crlf = newline != std::string_view::npos && newline > 0 && text[newline - 1] == '\r';
  for (size_t k = 0; k < lines.size(); ++k) {
    if (!IsContentLine(lines[k])) continue;
    std::map<char, size_t> counts;
    bool quoted = false;
    for (char c : lines[k]) {
      if (c == '"') quoted = !quoted;
      else if (!quoted && (c == ',' || c == ';' || c == '\t')) ++counts[c];
    }
    if (counts.size() > 1) {
      std::string found;
      for (const auto& [c, n] : counts) found += (found.empty() ? "" : " and ") + std::to_string(n) + " x " + DelimiterText(c);
      throw InputError(name, "line " + std::to_string(k + 1) + " (the header)",
                       "mixes delimiters (" + found + " outside quotes): cannot tell which separates the columns",
                       "export with one delimiter (',', ';' or tab) and quote column names that contain another");
    }
    if (!counts.empty()) dialect.delimiter = counts.begin()->first;
    break;
  }
  return dialect;
}

// Decimal commas: only a ';' or tab file can hold them; every fractional number must then use
// the same separator. `rows` are the split data rows, `lines` their file lines.
// `cells(r)` gives the cells of row r.
template <typename RowCells>
bool DetectDecimalComma(const CsvDialect& dialect, size_t rows, const RowCells& cells,
                        const std::vector<size_t>& lines, const std::string& name) {
  if (dialect.delimiter == ',') return false;
  size_t point_row = rows, comma_row = rows;
  std::string point_cell, comma_cell;
  for (size_t r = 0; r < rows && (point_row == rows || comma_row == rows); ++r) {
    for (const std::string_view cell : cells(r)) {
      const char separator = DecimalSeparatorOf(cell);
      if (separator == '.' && point_row == rows) point_row = r, point_cell = cell;
      if (separator == ',' && comma_row == rows) comma_row = r, comma_cell = cell;
    }
  }
  if (point_row < rows && comma_row < rows)
    throw InputError(name, "line " + std::to_string(lines[std::max(point_row, comma_row)]),
                     "mixes decimal commas (line " + std::to_string(lines[comma_row]) + ": '" + VisibleText(comma_cell) +
                         "') and decimal points (line " + std::to_string(lines[point_row]) + ": '" + VisibleText(point_cell) + "')",
                     "export every number with the same decimal separator");
  return comma_row < rows;
}

// The text's lines as views into it (SplitCsvText without a copy of each line: large files).
std::vector<std::string_view> LineViews(std::string_view text) {
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

// A plain decimal number (the common case, without building a message); false for anything
// ParseCsvNumber must look at (empty, nan, '+', decimal comma, text, out of range).
bool PlainNumber(std::string_view cell, double& value) {
  if (cell.empty() || cell.front() == '+') return false;
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return ec == std::errc() && ptr == cell.data() + cell.size() && std::isfinite(value);
}

}  // namespace

std::string CsvDialect::Describe() const {
  std::string text = std::string(DelimiterName(delimiter)) + "-separated";
  if (decimal_comma) text += ", decimal comma";
  if (bom) text += ", UTF-8 BOM";
  if (crlf) text += ", CRLF";
  return text;
}

std::vector<std::string> SplitCsvText(std::string_view text) {
  const std::vector<std::string_view> views = LineViews(text);
  return std::vector<std::string>(views.begin(), views.end());
}

CsvDialect DetectCsvDialect(std::string_view text, const std::string& name) {
  const std::vector<std::string_view> lines = LineViews(text);
  CsvDialect dialect = DetectLayout(text, lines, name);
  if (dialect.delimiter == ',') return dialect;  // no decimal commas: no need to split the rows
  std::vector<size_t> numbers;  // the data rows' file lines; each row split only when looked at
  bool header = true;
  for (size_t k = 0; k < lines.size(); ++k) {
    if (!IsContentLine(lines[k])) continue;
    if (!header) numbers.push_back(k + 1);
    header = false;
  }
  const auto row_cells = [&](size_t r) { return SplitCsvLine(std::string(lines[numbers[r] - 1]), dialect.delimiter); };
  dialect.decimal_comma = DetectDecimalComma(dialect, numbers.size(), row_cells, numbers, name);
  return dialect;
}

std::string VisibleText(std::string_view text) {
  static const std::pair<std::string_view, const char*> kInvisible[] = {
      {kBom, "\\u{FEFF}"}, {"\xC2\xA0", "\\u{00A0}"}, {"\xE2\x80\x8B", "\\u{200B}"}};
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    bool replaced = false;
    for (const auto& [bytes, shown] : kInvisible) {
      if (text.substr(i, bytes.size()) != bytes) continue;
      out += shown;
      i += bytes.size() - 1;
      replaced = true;
      break;
    }
    if (replaced) continue;
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\r') out += "\\r";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) out += StringPrintf("\\x%02X", c);
    else out += text[i];
  }
  return out;
}

std::vector<std::string> SplitCsvLine(const std::string& line, char delimiter) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == delimiter && !quoted) {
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

double ParseCsvNumber(const std::string& text, const std::string& file, const std::string& where, bool decimal_comma) {
  if (text.empty() || text == "nan" || text == "NaN" || text == "NAN") return std::nan("");
  const char separator = DecimalSeparatorOf(text);
  if (decimal_comma && separator == '.')
    throw InputError(file, where, "'" + VisibleText(text) + "' has a decimal point, but the file's numbers use decimal commas",
                     "export every number with the same decimal separator");
  if (!decimal_comma && separator == ',')
    throw InputError(file, where, "'" + VisibleText(text) + "' has a decimal comma, but the file's numbers use decimal points",
                     "export every number with the same decimal separator");
  std::string number = text;
  if (decimal_comma) std::replace(number.begin(), number.end(), ',', '.');
  double value = 0;
  const char* begin = number.data();
  const char* end = begin + number.size();
  if (*begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    throw InputError(file, where, "'" + VisibleText(text) + "' is not a number",
                     "use a plain decimal number, or leave the cell empty for a missing value");
  return value;
}

std::string ReadCsvText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file", "check the path");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a file", "give the CSV file in it");
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {  // one read of the known size: no second copy of a large file
    text.resize(static_cast<size_t>(size));
    in.read(text.data(), size);
    text.resize(static_cast<size_t>(in.gcount()));
  } else {  // not seekable (a pipe)
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  return text;
}

CsvDialect ReadCsvDialect(const std::string& path) { return DetectCsvDialect(ReadCsvText(path), path); }

CsvTable CsvTable::Read(const std::string& path) { return Parse(ReadCsvText(path), path); }

CsvTable CsvTable::Parse(const std::string& text, const std::string& name) {
  CsvTable table;
  table.name_ = name;
  const std::vector<std::string_view> lines = LineViews(text);
  table.dialect_ = DetectLayout(text, lines, name);
  table.text_.reserve(text.size());  // the cells are a part of the text
  bool have_header = false;
  for (size_t k = 0; k < lines.size(); ++k) {
    const size_t line_number = k + 1;
    if (!IsContentLine(lines[k])) continue;
    auto cells = SplitCsvLine(std::string(lines[k]), table.dialect_.delimiter);
    if (!have_header) {
      table.header_ = cells;
      for (size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].empty())
          throw InputError(name, "line " + std::to_string(line_number),
                           "header column " + std::to_string(i + 1) + " has no name",
                           "every column needs a name in the first row");
        if (!table.index_.emplace(cells[i], i).second)
          throw InputError(name, "line " + std::to_string(line_number),
                           "column '" + VisibleText(cells[i]) + "' appears twice in the header",
                           "rename or remove one of them");
      }
      have_header = true;
      continue;
    }
    if (cells.size() != table.header_.size())
      throw InputError(name, "line " + std::to_string(line_number),
                       "has " + std::to_string(cells.size()) + " cells but the header has " +
                           std::to_string(table.header_.size()) + " (" + table.dialect_.Describe() + ")",
                       "the file may be truncated or a value contains the delimiter");
    for (const std::string& cell : cells) {
      table.text_ += cell;
      table.ends_.push_back(table.text_.size());
    }
    table.lines_.push_back(line_number);
  }
  if (!have_header) throw InputError(name, "", "the file is empty", "expected a header row");
  const auto row_cells = [&table](size_t r) {
    std::vector<std::string_view> cells(table.header_.size());
    for (size_t c = 0; c < cells.size(); ++c) cells[c] = table.CellView(r, c);
    return cells;
  };
  table.dialect_.decimal_comma = DetectDecimalComma(table.dialect_, table.rows(), row_cells, table.lines_, name);
  return table;
}

std::string CsvTable::HeaderList() const {
  std::string columns;
  for (const auto& h : header_) columns.append(columns.empty() ? "" : ",").append(VisibleText(h));
  return columns;
}

size_t CsvTable::Column(const std::string& column) const {
  const auto it = index_.find(column);
  if (it == index_.end()) {
    throw InputError(name_, "header", "no column '" + VisibleText(column) + "' (columns: " + HeaderList() + ")",
                     "rename the column or map it in trial.json");
  }
  return it->second;
}

std::string_view CsvTable::CellView(size_t row, size_t column) const {
  const size_t k = row * header_.size() + column;
  const size_t begin = k == 0 ? 0 : ends_[k - 1];
  return std::string_view(text_).substr(begin, ends_[k] - begin);
}

double CsvTable::Number(size_t row, size_t column) const {
  double value = 0;
  if (!dialect_.decimal_comma && PlainNumber(CellView(row, column), value)) return value;
  return ParseCsvNumber(Cell(row, column), name_, "line " + std::to_string(lines_[row]) + ", column '" + VisibleText(header_[column]) + "'",
                        dialect_.decimal_comma);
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
