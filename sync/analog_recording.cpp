#include "sync/analog_recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.h"
#include "core/string_printf.h"

namespace skjump {
namespace {

// "pc<number>" -> number; false for other names.
bool ParsePhotocellName(const std::string& name, double& s) {
  if (name.size() < 3 || name.compare(0, 2, "pc") != 0) return false;
  const std::string number = name.substr(2);
  if (number.find_first_not_of("0123456789.") != std::string::npos) return false;
  try {
    size_t used = 0;
    s = std::stod(number, &used);
    return used == number.size();
  } catch (...) {
    return false;
  }
}

// Unit scale of a channel to SI, and whether a calibration factor is required.
struct UnitScale {
  double scale = 1;
  bool needs_factor = false;
};

UnitScale ScaleOf(const std::string& channel, const std::string& unit, const AnalogImport& import) {
  const std::string where = "force.units." + channel;
  if (channel == "t") {
    if (unit == "s") return {1, false};
    if (unit == "ms") return {1e-3, false};
    throw InputError(import.settings_source, where, "unknown time unit '" + unit + "'", "use s or ms");
  }
  if (channel == "Fa") {
    if (unit == "N") return {1, false};
    if (unit == "kN") return {1e3, false};
    if (unit == "V") return {1, true};
    if (unit == "mV") return {1e-3, true};
    throw InputError(import.settings_source, where, "unknown force unit '" + unit + "'", "use N, kN, V or mV");
  }
  if (unit == "V") return {1, false};
  if (unit == "mV") return {1e-3, false};
  throw InputError(import.settings_source, where, "unknown photocell unit '" + unit + "'", "use V or mV");
}

// A take-off force plate measures at most a few kN (thesis: peaks about 2-3 times body weight);
// a sample beyond 100 kN is a unit or export mistake, not a force.
void CheckForceMagnitude(const CsvTable& table, const std::vector<double>& force, size_t column) {
  constexpr double kMaxForce = 1e5;  // N
  for (size_t r = 0; r < force.size(); ++r)
    if (!(std::abs(force[r]) <= kMaxForce))
      throw InputError(table.name(), "line " + std::to_string(table.LineOf(r)) + ", column '" + VisibleText(table.header()[column]) + "'",
                       "the force " + FormatNumber(force[r]) + " N is beyond 100 kN",
                       "check the unit of the column (N, kN, V with its factor) and the export");
}

// Reads one column as SI values; every cell must hold a number.
std::vector<double> ReadChannel(const CsvTable& table, size_t column, double scale) {
  std::vector<double> values(table.rows());
  for (size_t r = 0; r < table.rows(); ++r) {
    const double v = table.Number(r, column);
    if (std::isnan(v)) {
      const bool last = r + 1 == table.rows();
      throw InputError(table.name(), "line " + std::to_string(table.LineOf(r)) + ", column '" + VisibleText(table.header()[column]) + "'",
                       last ? "the last line is incomplete: the file looks truncated"
                            : "is empty: a recording cannot have missing samples",
                       last ? "re-export the recording, or delete the incomplete last line"
                            : "re-export the recording; every sample needs every channel");
    }
    values[r] = v * scale;
  }
  return values;
}

// Linear interpolation of `y` (sampled at increasing `t`) at `tq`.
double Interpolate(const std::vector<double>& t, const std::vector<double>& y, double tq) {
  const auto upper = std::upper_bound(t.begin(), t.end(), tq);
  if (upper == t.begin()) return y.front();
  if (upper == t.end()) return y.back();
  const size_t k = static_cast<size_t>(upper - t.begin());
  const double f = (tq - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + f * (y[k] - y[k - 1]);
}

void ResampleUniform(AnalogRecording& recording) {
  const double step = 1.0 / recording.sample_rate;
  const size_t n = static_cast<size_t>(std::llround((recording.t.back() - recording.t.front()) / step)) + 1;
  std::vector<double> t(n);
  for (size_t k = 0; k < n; ++k) t[k] = recording.t.front() + static_cast<double>(k) * step;
  auto resample = [&](const std::vector<double>& y) {
    std::vector<double> out(n);
    for (size_t k = 0; k < n; ++k) out[k] = Interpolate(recording.t, y, t[k]);
    return out;
  };
  recording.Fa = resample(recording.Fa);
  for (auto& channel : recording.photocells) channel = resample(channel);
  recording.t = std::move(t);
}

}  // namespace

int AnalogRecording::PhotocellIndex(const std::string& name) const {
  for (size_t i = 0; i < photocell_names.size(); ++i)
    if (photocell_names[i] == name) return static_cast<int>(i);
  return -1;
}

std::string PhotocellName(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", s);
  return std::string("pc") + buffer;
}

RateCheck CheckRate(const std::vector<double>& t) {
  RateCheck check;
  if (t.size() < 2) return check;
  std::vector<double> steps(t.size() - 1);
  for (size_t k = 0; k + 1 < t.size(); ++k) steps[k] = t[k + 1] - t[k];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  double sum = 0;
  size_t count = 0;
  for (size_t k = 0; k < steps.size(); ++k) {
    if (steps[k] > 1.5 * median) {
      SampleGap gap;
      gap.t_before = t[k];
      gap.t_after = t[k + 1];
      gap.missing = std::lround(steps[k] / median) - 1;
      check.gaps.push_back(gap);
    } else {
      sum += steps[k];
      ++count;
    }
  }
  const double nominal = count ? sum / static_cast<double>(count) : median;
  check.sample_rate = 1.0 / nominal;
  double sum_squares = 0;
  for (double step : steps) {
    if (step > 1.5 * median) continue;
    const double jitter = std::abs(step - nominal);
    check.max_jitter = std::max(check.max_jitter, jitter);
    sum_squares += jitter * jitter;
  }
  check.rms_jitter = count ? std::sqrt(sum_squares / static_cast<double>(count)) : 0;
  return check;
}

AnalogRecording ParseAnalogRecording(const CsvTable& table, const AnalogImport& import) {
  AnalogRecording recording;
  recording.source = table.name();
  recording.dialect = table.dialect();
  if (table.rows() < 2)
    throw InputError(table.name(), "", "has " + std::to_string(table.rows()) + " data rows", "a recording needs many samples");

  // Every channel named in the settings must be one we know.
  auto check_names = [&](const auto& map, const std::string& field) {
    for (const auto& [name, value] : map) {
      double s = 0;
      if (name != "t" && name != "Fa" && !ParsePhotocellName(name, s))
        throw InputError(import.settings_source, field + "." + name, "'" + name + "' is not a channel",
                         "channels are t, Fa and pc<s> (pc12, pc10, pc6, pc0)");
    }
  };
  check_names(import.columns, "force.columns");
  check_names(import.units, "force.units");
  check_names(import.factors, "force.factors");

  auto column_of = [&](const std::string& channel) -> std::string {
    const auto it = import.columns.find(channel);
    return it == import.columns.end() ? channel : it->second;
  };
  auto require_column = [&](const std::string& channel) -> size_t {
    const std::string column = column_of(channel);
    if (!table.HasColumn(column)) {
      if (import.columns.count(channel))
        throw InputError(import.settings_source, "force.columns." + channel,
                         "names column '" + column + "', which " + table.name() + " does not have (columns: " + table.HeaderList() + ")",
                         "fix the column name");
      throw InputError(table.name(), "header", "no column '" + column + "' (columns: " + table.HeaderList() + ")",
                       "rename the column, or map it in trial.json's force.columns (e.g. \"" + channel + "\": \"<column>\")");
    }
    return table.Column(column);
  };
  auto unit_of = [&](const std::string& channel, const std::string& fallback) {
    const auto it = import.units.find(channel);
    return it == import.units.end() ? fallback : it->second;
  };
  auto factor_of = [&](const std::string& channel, bool required, const std::string& unit) {
    const auto it = import.factors.find(channel);
    if (it == import.factors.end()) {
      if (required)
        throw InputError(import.settings_source, "force.factors." + channel,
                         channel + " is recorded in " + unit + " but no calibration factor (N per V) is given",
                         "add \"factors\": {\"" + channel + "\": <N per V>} to the force object of trial.json, or --factor " + channel + "=<N per V>");
      return 1.0;
    }
    if (!std::isfinite(it->second) || it->second == 0)
      throw InputError(import.settings_source, "force.factors." + channel, "must be a non-zero number");
    return it->second;
  };

  // t, or a time axis from the declared rate when the file has none.
  const std::string t_column = column_of("t");
  if (table.HasColumn(t_column)) {
    const UnitScale unit = ScaleOf("t", unit_of("t", "s"), import);
    recording.t = ReadChannel(table, table.Column(t_column), unit.scale);
    for (size_t k = 1; k < recording.t.size(); ++k)
      if (!(recording.t[k] > recording.t[k - 1]))
        throw InputError(table.name(), "line " + std::to_string(table.LineOf(k)) + ", column '" + t_column + "'",
                         "t does not increase (" + FormatNumber(recording.t[k - 1]) + " then " + FormatNumber(recording.t[k]) + ")",
                         "rows must be in time order, one sample per row");
  } else if (import.declared_rate > 0 && !import.columns.count("t")) {
    recording.t.resize(table.rows());
    for (size_t k = 0; k < table.rows(); ++k) recording.t[k] = static_cast<double>(k) / import.declared_rate;
  } else {
    require_column("t");  // throws with the list of columns
  }

  {
    const std::string unit_name = unit_of("Fa", "N");
    const UnitScale unit = ScaleOf("Fa", unit_name, import);
    const double factor = factor_of("Fa", unit.needs_factor, unit_name);
    recording.Fa = ReadChannel(table, require_column("Fa"), unit.scale * factor);
    CheckForceMagnitude(table, recording.Fa, require_column("Fa"));
  }

  // Photocells: mapped ones, then every other header column named pc<number>.
  std::set<std::string> used_columns = {column_of("t"), column_of("Fa")};
  std::vector<std::string> names;
  for (const auto& [channel, column] : import.columns) {
    double s = 0;
    if (ParsePhotocellName(channel, s)) names.push_back(channel), used_columns.insert(column);
  }
  for (const auto& column : table.header()) {
    double s = 0;
    if (ParsePhotocellName(column, s) && !used_columns.count(column) &&
        std::find(names.begin(), names.end(), column) == names.end())
      names.push_back(column);
  }
  for (const auto& name : names) {
    double s = 0;
    ParsePhotocellName(name, s);
    const UnitScale unit = ScaleOf(name, unit_of(name, "V"), import);
    recording.photocell_names.push_back(name);
    recording.photocell_s.push_back(s);
    recording.photocells.push_back(ReadChannel(table, require_column(name), unit.scale * factor_of(name, false, "V")));
  }

  // Constant rate.
  recording.rate = CheckRate(recording.t);
  recording.sample_rate = recording.rate.sample_rate;
  for (auto& gap : recording.rate.gaps) {
    const auto it = std::upper_bound(recording.t.begin(), recording.t.end(), gap.t_before);
    gap.line = table.LineOf(static_cast<size_t>(it - recording.t.begin()));
  }
  if (!recording.rate.gaps.empty()) {
    const SampleGap& gap = recording.rate.gaps.front();
    const std::string summary = std::to_string(recording.rate.gaps.size()) + " gap(s) in t; the first: t jumps from " +
                                FormatNumber(gap.t_before) + " to " + FormatNumber(gap.t_after) + " s (" +
                                std::to_string(gap.missing) + " samples missing at " +
                                StringPrintf("%.6g", recording.sample_rate) + " Hz)";
    if (!import.fill_gaps)
      throw InputError(table.name(), "line " + std::to_string(gap.line), summary,
                       "the analysis needs a constant rate: re-export the recording, or use --fill-gaps to interpolate across gaps");
    recording.warnings.push_back(summary + "; interpolated linearly");
    recording.rate.filled = true;
  }
  if (import.declared_rate > 0) {
    if (std::abs(recording.sample_rate - import.declared_rate) > 0.01 * import.declared_rate)
      throw InputError(import.settings_source, "force.sample_rate",
                       "says " + StringPrintf("%g", import.declared_rate) + " Hz but " + table.name() + "'s t column advances at " +
                           StringPrintf("%.6g", recording.sample_rate) + " Hz",
                       "correct force.sample_rate (or leave it out to use the file's t), or check that the right file is named");
    recording.sample_rate = import.declared_rate;
  }
  if (recording.rate.filled) ResampleUniform(recording);
  const double step = 1.0 / recording.sample_rate;
  if (recording.rate.max_jitter > 0.05 * step)
    recording.warnings.push_back("t jitters by up to " + StringPrintf("%.3g", recording.rate.max_jitter * 1e6) + " us (" +
                                 StringPrintf("%.1f", 100 * recording.rate.max_jitter / step) +
                                 " % of the sample interval); the filters assume the nominal rate");
  return recording;
}

AnalogRecording ReadAnalogRecording(const std::string& path, const AnalogImport& import) {
  const std::string text = ReadCsvText(path);
  // A recording cut short usually ends inside a line: name that before the generic cell count.
  {
    const char delimiter = DetectCsvDialect(text, path).delimiter;
    const std::vector<std::string> lines = SplitCsvText(text);
    size_t header_line = 0, last_line = 0;
    for (size_t k = 0; k < lines.size(); ++k) {
      if (lines[k].empty() || lines[k][0] == '#') continue;
      (header_line == 0 ? header_line : last_line) = k + 1;
    }
    if (last_line != 0) {
      const size_t header_cells = SplitCsvLine(lines[header_line - 1], delimiter).size();
      const size_t last_cells = SplitCsvLine(lines[last_line - 1], delimiter).size();
      if (last_cells < header_cells)
        throw InputError(path, "line " + std::to_string(last_line) + " (the last)",
                         "has " + std::to_string(last_cells) + " of the header's " + std::to_string(header_cells) +
                             " cells: the file is truncated",
                         "re-export the recording, or delete the incomplete last line");
    }
  }
  return ParseAnalogRecording(CsvTable::Parse(text, path), import);
}

}  // namespace skjump
