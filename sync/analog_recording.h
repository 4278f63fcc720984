#pragma once
// Analog recordings of the force plate and its photocells (docs/force_metrics.md, docs/file_formats.md §6): force.csv
// with a header `t,Fa,pc12,pc10,pc6,pc0` (s, N, V) at any constant rate, other column names
// mapped, per-channel units and calibration factors (volts to newtons).
//
// Channel names are the documented ones: `t`, `Fa` and `pc<s>` for the photocell at s metres before the
// edge (pc12, pc10, pc6, pc0; pc13 in experiment 1). A file column is found by the mapping
// (channel name -> file column) or else by the channel name itself; every header column named
// `pc<number>` is read as a photocell.
#include <map>
#include <string>
#include <vector>

#include "core/csv.h"

namespace skjump {

// How a file's columns become SI channels; filled from trial.json's "force" object or options.
//   columns: channel name -> file column (e.g. {"Fa": "Fz_total", "pc0": "cell_edge"})
//   units:   channel name -> unit of the file column: Fa in "N" (default), "kN", "V" or "mV";
//            photocells in "V" (default) or "mV"; t in "s" (default) or "ms"
//   factors: channel name -> calibration factor applied after the unit: N per V for a force
//            recorded in volts (required then), a gain correction otherwise (default 1)
struct AnalogImport {
  std::map<std::string, std::string> columns;
  std::map<std::string, std::string> units;
  std::map<std::string, double> factors;
  double declared_rate = 0;  // Hz (trial.json force.sample_rate); 0 = take it from t
  bool fill_gaps = false;    // interpolate linearly across missing samples instead of refusing
  std::string settings_source = "trial.json";  // where columns/units/factors came from, for messages
};

// A run of missing samples: t jumps from `t_before` to `t_after` (recorder clock).
struct SampleGap {
  double t_before = 0, t_after = 0;
  long missing = 0;  // samples missing
  size_t line = 0;   // file line of the sample after the gap
};

// The constant-rate check of the t column.
struct RateCheck {
  double sample_rate = 0;  // Hz, from the mean step of the uniform parts
  double max_jitter = 0;   // s, largest |step - nominal step| outside gaps
  double rms_jitter = 0;   // s
  std::vector<SampleGap> gaps;
  bool filled = false;     // gaps were interpolated (AnalogImport::fill_gaps)
};

struct AnalogRecording {
  std::string source;          // the file, for messages
  CsvDialect dialect;          // how the file was written (delimiter, decimal comma, BOM, CRLF)
  double sample_rate = 0;      // Hz; samples are uniform at this rate after import
  std::vector<double> t;       // s, the recorder's own clock
  std::vector<double> Fa;      // N, sum of all load cells, normal to the in-run
  std::vector<std::string> photocell_names;     // "pc12", "pc10", ... in file order
  std::vector<double> photocell_s;              // m before the edge, from the names
  std::vector<std::vector<double>> photocells;  // V, one series per photocell
  RateCheck rate;
  std::vector<std::string> warnings;  // e.g. jitter in t

  size_t size() const { return t.size(); }
  // Index of a photocell channel by name ("pc0") or -1.
  int PhotocellIndex(const std::string& name) const;
};

// The channel name of the photocell at `s` m before the edge: "pc" + s ("pc0", "pc12", "pc6.2").
std::string PhotocellName(double s);

// Builds a recording from a parsed table. Throws InputError naming the file and line for
// missing columns, empty or non-numeric cells (an incomplete last line is reported as a
// truncated file), t not increasing, a gap in t (unless fill_gaps), a rate that disagrees with
// `declared_rate` by more than 1 %, a unit that is not known, or a force in volts without a
// factor.
AnalogRecording ParseAnalogRecording(const CsvTable& table, const AnalogImport& import);

// Reads force.csv in any dialect CsvTable reads (then ParseAnalogRecording).
AnalogRecording ReadAnalogRecording(const std::string& path, const AnalogImport& import);

// The constant-rate check on a time column (strictly increasing, checked by the caller).
// A step longer than 1.5 nominal steps is a gap.
RateCheck CheckRate(const std::vector<double>& t);

}  // namespace skjump
