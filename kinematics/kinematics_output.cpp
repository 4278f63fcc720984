#include "kinematics/kinematics_output.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/csv.h"
#include "core/quantity_columns.h"

namespace skjump {
namespace {

const std::vector<std::string> kSampleQuantities = {"CGx",  "CGy",   "Vx",    "Vy",        "V",      "beta",  "gamma",
                                                    "alpha", "tau",  "kappa", "theta",     "epsilon", "sigma", "knee",
                                                    "hip",  "thigh", "shank", "foot",      "kappa_dot", "tau_dot"};

const ExportCell kNoValue = std::nan("");

Json Number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json SampleJson(const EventSample& s, const std::vector<std::string>& extra = {}) {
  Json out = {{"t", Number(s.t)}, {"frame", Number(s.frame)}};
  for (const std::string& q : kSampleQuantities)
    if (const auto it = s.values.find(q); it != s.values.end()) out[q] = Number(it->second);
  for (const std::string& q : extra)
    if (const auto it = s.values.find(q); it != s.values.end()) out[q] = Number(it->second);
  return out;
}

constexpr size_t kStreamRows = 4096;

}  // namespace

void WriteKinematicsCsv(std::ostream& out, const KinematicsResult& result) {
  const KinematicsTable& table = result.frames;
  std::vector<std::string> header = {"frame", "t"};
  header.insert(header.end(), table.columns.begin(), table.columns.end());
  std::vector<const std::vector<double>*> columns;
  for (const std::string& c : table.columns) columns.push_back(&table.Column(c));
  std::vector<double> row(header.size());
  for (size_t i = 0; i < table.rows(); i += kStreamRows) {  // a block of rows at a time: memory flat
    CsvWriter writer(i == 0 ? header : std::vector<std::string>{});
    for (size_t k = i; k < std::min(table.rows(), i + kStreamRows); ++k) {
      row[0] = table.frames[k];
      row[1] = table.t[k];
      for (size_t c = 0; c < columns.size(); ++c) row[c + 2] = (*columns[c])[k];
      writer.AddRow(row);
    }
    out << (i == 0 ? writer.ToString() : writer.Body());
  }
  if (table.rows() == 0) out << CsvWriter(header).ToString();
}

std::string KinematicsCsvText(const KinematicsResult& result, CsvStyle style) {
  std::ostringstream out;
  WriteKinematicsCsv(out, result);
  return ConvertCsvText(out.str(), style);
}

ExportTable ByDistanceTable(const KinematicsResult& result, const std::string& label) {
  std::vector<std::string> quantities;
  for (const std::string& q : kSampleQuantities)
    if (result.frames.Has(q)) quantities.push_back(q);
  quantities.insert(quantities.end(), {"dVx", "dVy", "DCGy"});
  ExportTable table;
  table.name = "by_distance";
  table.columns = {{"trial", "", -1}, QuantityColumn("distance"), QuantityColumn("frame"), QuantityColumn("t")};
  for (const std::string& q : quantities) table.columns.push_back(QuantityColumn(q));
  for (const DistanceSample& d : result.by_distance) {
    std::vector<ExportCell> row(table.columns.size(), kNoValue);
    row[0] = label;
    row[1] = d.distance;
    if (d.sample) {
      row[2] = d.sample->frame;
      row[3] = d.sample->t;
      for (size_t q = 0; q < quantities.size(); ++q)
        if (const auto it = d.sample->values.find(quantities[q]); it != d.sample->values.end()) row[q + 4] = it->second;
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string ByDistanceCsvText(const KinematicsResult& result, const std::string& label, CsvStyle style) {
  return ExportCsvText(ByDistanceTable(result, label), style);
}

ExportTable TakeoffPostureTable(const KinematicsResult& result, const std::string& label) {
  ExportTable table;
  table.name = "posture";
  table.columns = {{"trial", "", -1}};
  for (const std::string& c : TakeoffPostureColumns()) table.columns.push_back(QuantityColumn(c));
  if (!result.takeoff) return table;
  std::vector<ExportCell> row = {label};
  for (const double v : TakeoffPostureRow(result)) row.emplace_back(v);
  table.rows.push_back(std::move(row));
  return table;
}

std::string TakeoffPostureHeader(CsvStyle style) { return ExportHeaderLine(TakeoffPostureTable(KinematicsResult{}, ""), style); }

std::string TakeoffPostureUnits(CsvStyle style) { return ExportUnitsLine(TakeoffPostureTable(KinematicsResult{}, ""), style); }

std::string TakeoffPostureCsvRow(const KinematicsResult& result, const std::string& label, CsvStyle style) {
  TakeoffPostureRow(result);  // throws the reason when there is no take-off
  return ExportRowsText(TakeoffPostureTable(result, label), style);
}

Json KinematicsJson(const KinematicsResult& r) {
  Json out;
  out["landmarks"] = r.landmarks;
  out["fps"] = r.fps;
  out["frame_step"] = r.frame_step;
  out["sample_rate"] = r.sample_rate;
  out["frames"] = {{"first", r.frames.frames.empty() ? 0 : r.frames.frames.front()},
                   {"last", r.frames.frames.empty() ? 0 : r.frames.frames.back()},
                   {"count", r.frames.rows()}};
  out["t0"] = r.options.t0;
  const char* mode = r.options.cutoff_mode == CutoffMode::kAuto         ? "auto"
                     : r.options.cutoff_mode == CutoffMode::kAutoPooled ? "auto-pooled"
                     : r.options.cutoff_mode == CutoffMode::kNone       ? "none"
                                                                        : "fixed";
  Json filter = {{"type", "butterworth"}, {"mode", mode}, {"order", r.options.order}, {"passes", 2},
                 {"dual_pass_correction", r.options.dual_pass_correction}, {"edge", EdgeHandlingName(r.options.edge)},
                 {"max_gap", r.options.max_gap}, {"cg_end_fit_s", r.options.cg_end_fit}};
  filter["split_at_takeoff_frame"] = r.split_frame ? Json(*r.split_frame) : Json(nullptr);
  if (r.options.cutoff_mode == CutoffMode::kFixed) filter["cutoff"] = r.options.cutoff_hz;
  if (r.pooled_residual) {
    filter["cutoff"] = r.pooled_residual->cutoff_hz;
    filter["noise_rms"] = r.pooled_residual->noise_rms;
  }
  if (r.options.cutoff_mode == CutoffMode::kAuto) {
    std::vector<double> cutoffs;
    for (const CoordinateFilter& c : r.filter) cutoffs.push_back(c.cutoff_hz);
    std::sort(cutoffs.begin(), cutoffs.end());
    if (!cutoffs.empty())
      filter["median_cutoff"] = cutoffs.size() % 2 ? cutoffs[cutoffs.size() / 2]
                                                   : 0.5 * (cutoffs[cutoffs.size() / 2 - 1] + cutoffs[cutoffs.size() / 2]);
  }
  Json coords = Json::object();
  for (const CoordinateFilter& c : r.filter) {
    if (r.options.cutoff_mode == CutoffMode::kNone) break;
    Json entry = {{"cutoff", Number(c.cutoff_hz)}, {"per_pass", Number(c.per_pass_hz)}};
    if (c.residual) {
      entry["noise_rms"] = c.residual->noise_rms;
      entry["residual_reached_noise"] = c.residual->reached;
    }
    coords[c.coordinate] = entry;
  }
  if (r.options.cutoff_mode != CutoffMode::kNone) filter["coordinates"] = coords;
  out["filter"] = filter;
  if (r.options.complete_landmarks) {
    // Hidden landmarks placed from rigid geometry (landmark_completion.h): per landmark the
    // count, the first and last completed frame and the runs of consecutive completed frames.
    Json completed = Json::object();
    for (const CompletedLandmark& c : r.completed) {
      Json entry = {{"frames", c.frames.size()}, {"method", c.method}, {"reference_frames", c.reference_frames}};
      entry["first"] = c.frames.empty() ? Json(nullptr) : Json(c.frames.front());
      entry["last"] = c.frames.empty() ? Json(nullptr) : Json(c.frames.back());
      Json runs = Json::array();
      for (size_t i = 0; i < c.frames.size();) {
        size_t j = i;
        while (j + 1 < c.frames.size() && c.frames[j + 1] - c.frames[j] == r.frame_step) ++j;
        runs.push_back({c.frames[i], c.frames[j]});
        i = j + 1;
      }
      entry["runs"] = runs;
      if ((c.landmark == "ski_tail" || c.landmark == "ski_tip") && c.geometry.size() == 2)
        entry["geometry"] = {{"along", c.geometry[0]}, {"across", c.geometry[1]}};
      if (c.landmark == "ankle" && c.geometry.size() == 3)
        entry["geometry"] = {{"shank", c.geometry[0]}, {"foot", c.geometry[1]}, {"side", c.geometry[2]}};
      entry["replaced_flagged"] = c.replaced_flagged;  // completed frames where a flagged (q < 0.5) sample was
      if (!c.unreachable.empty()) entry["unreachable_frames"] = c.unreachable;
      if (!c.problem.empty()) entry["problem"] = c.problem;
      completed[c.landmark] = entry;
    }
    out["completed"] = completed;
  } else {
    out["completed"] = nullptr;
  }
  out["gaps"] = Json::array();
  for (const LandmarkGap& g : r.gaps)
    out["gaps"].push_back({{"landmark", g.landmark}, {"first_frame", g.first_frame}, {"last_frame", g.last_frame},
                           {"frames", g.frames}, {"filled", g.filled}});
  out["dropped"] = Json::array();
  for (const DroppedRun& d : r.dropped)
    out["dropped"].push_back({{"landmark", d.landmark}, {"first_frame", d.first_frame}, {"last_frame", d.last_frame},
                              {"reason", d.reason}});
  out["omitted"] = r.omitted;
  Json one_sided = Json::array();
  for (size_t i = 0; i < r.frames.rows(); ++i)
    if (r.frames.one_sided[i]) one_sided.push_back(r.frames.frames[i]);
  out["one_sided_derivative_frames"] = one_sided;
  out["ski_trial"] = r.ski_trial;
  if (!r.ski_trial) return out;
  out["takeoff"] = r.takeoff ? SampleJson(*r.takeoff) : Json(nullptr);
  if (r.takeoff) out["takeoff"]["extrapolated_frames"] = r.takeoff->extrapolated_frames;
  if (!r.takeoff_problem.empty()) out["takeoff_problem"] = r.takeoff_problem;
  if (r.options.photocell_time) {
    if (r.photocell_0m) {
      const PhotocellSample& p = *r.photocell_0m;
      out["photocell_0m"] = {{"t", p.t},
                             {"frame", p.frame},
                             {"knee_0m", p.knee_0m},
                             {"hip_0m", p.hip_0m},
                             {"minus_takeoff_ms", Number(p.minus_takeoff * 1000)},
                             {"minus_takeoff_frames", Number(p.minus_takeoff * r.fps)}};
    } else {
      out["photocell_0m"] = nullptr;
      out["photocell_problem"] = r.photocell_problem;
    }
  }
  out["by_distance"] = Json::array();
  for (const DistanceSample& d : r.by_distance) {
    Json row = d.sample ? SampleJson(*d.sample, {"dVx", "dVy", "DCGy"}) : Json::object();
    row["distance"] = d.distance;
    if (!d.sample) row["problem"] = d.problem;
    out["by_distance"].push_back(row);
  }
  out["delta_kappa"] = Number(r.delta_kappa);
  out["delta_tau"] = Number(r.delta_tau);
  return out;
}

}  // namespace skjump
