#include "sync/force_report.h"

#include <cmath>

#include "core/csv.h"
#include "core/error.h"
#include "core/quantity_columns.h"

namespace skjump {
namespace {

// NaN as null (not a number in JSON).
Json Value(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

Json ForceAnalysisToJson(const ForceAnalysis& a, const AnalogRecording& recording, const ForceOptions& options) {
  Json json;
  json["source"] = recording.source;
  json["file_dialect"] = recording.dialect.Describe();
  json["samples"] = recording.size();
  json["sample_rate"] = recording.sample_rate;
  json["duration"] = recording.t.back() - recording.t.front();
  json["protocol"] = ToString(a.protocol);
  json["mass"] = a.mass;
  json["recorder_time_of_pc0"] = a.recorder_time_of_pc0;
  Json photocells = Json::object(), passes = Json::object();
  for (const auto& cell : a.photocells) photocells[cell.name] = cell.t;
  for (const auto& channel : a.channels) {
    Json detail = {{"s", channel.s},
                   {"idle_level", channel.idle_level},
                   {"cut_level", channel.cut_level},
                   {"noise", channel.noise},
                   {"passes", channel.passes.size()},
                   {"cut", channel.passes.front().cut - a.recorder_time_of_pc0},
                   {"release", Value(channel.passes.front().release - a.recorder_time_of_pc0)}};
    passes[channel.name] = detail;
  }
  json["photocells"] = photocells;
  json["photocell_edges"] = passes;
  json["photocell_edge"] = ToString(options.photocells.edge);
  Json speeds = Json::object();
  for (const auto& speed : a.speeds) speeds[speed.name] = speed.v;
  json["speeds"] = speeds;
  if (a.exp1) {
    const auto& e = *a.exp1;
    json["F_mean_6_0"] = e.F_mean_6_0;
    json["Fz_peak"] = e.Fz_peak;
    json["Fz_peak_t"] = e.Fz_peak_t;
    json["I_6_0"] = e.I_6_0;
  }
  if (a.exp2) {
    const auto& e = *a.exp2;
    json["Fmax1"] = Value(e.Fmax1);
    json["Fmax1_t"] = Value(e.Fmax1_t);
    json["Fmax1_s"] = Value(e.Fmax1_s);
    json["Fmax2"] = Value(e.Fmax2);
    json["Fmax2_t"] = Value(e.Fmax2_t);
    json["Fmax2_s"] = Value(e.Fmax2_s);
    json["F2_F1"] = Value(e.F2_F1);
    json["Vmax"] = e.Vmax;
    json["Vmax_t"] = e.Vmax_t;
    json["DCG_min"] = e.DCG_min;
    json["T1"] = e.T1;
    json["DCG_0m"] = e.DCG_0m;
    json["Ts_s"] = e.Ts_s;
    json["Ts_t"] = e.Ts_t;
    json["centrifugal_reference"] = e.centrifugal_reference;
    json["takeoff_start_t"] = Value(e.takeoff_start_t);
    json["takeoff_end_t"] = Value(e.takeoff_end_t);
    json["takeoff_duration"] = Value(e.takeoff_end_t - e.takeoff_start_t);
    json["plate_parts"] = {{"curve", {Value(e.curve_from), Value(e.curve_to)}},
                           {"straight", {Value(e.straight_from), Value(e.straight_to)}}};
  }
  json["filters"] = {{"order", options.filter_order},
                     {"dual_pass_correction", options.dual_pass_correction},
                     {"exp1_cutoff", options.cutoff_exp1},
                     {"exp2_cutoff", options.cutoff_exp2},
                     {"curve_cutoff", a.curve.cutoff}};
  Json gaps = Json::array();
  for (const auto& gap : recording.rate.gaps)
    gaps.push_back({{"t_before", gap.t_before}, {"t_after", gap.t_after}, {"missing", gap.missing}, {"line", gap.line}});
  json["rate_check"] = {{"sample_rate_from_t", recording.rate.sample_rate},
                        {"max_jitter", recording.rate.max_jitter},
                        {"rms_jitter", recording.rate.rms_jitter},
                        {"gaps", gaps},
                        {"gaps_filled", recording.rate.filled}};
  json["units"] = {{"F_mean_6_0", "N/kg"}, {"Fz_peak", "N/kg"}, {"I_6_0", "N s/kg"}, {"Fmax1", "N/kg"},
                   {"Fmax2", "N/kg"},      {"Vmax", "m/s"},      {"DCG_min", "m"},      {"T1", "s"},
                   {"DCG_0m", "m"},        {"Ts_s", "m"},        {"Ts_t", "s"},         {"t", "s, 0 at the 0 m photocell"}};
  json["warnings"] = a.warnings;
  return json;
}

Json SyncCheckToJson(const SyncCheck& check, bool latency_estimated) {
  Json json = {{"trigger_time", check.clock.trigger_time},
               {"latency", check.clock.latency},
               {"fps", check.clock.fps},
               {"frame0_time", check.clock.FrameTime(0)},
               {"tolerance_frames", check.tolerance_frames},
               {"disagreement_ms", check.disagreement_ms},
               {"disagreement_frames", check.disagreement_frames},
               {"flagged", check.flagged}};
  Json crossings = Json::array();
  for (const auto& c : check.crossings)
    crossings.push_back({{"photocell", c.crossing.photocell},
                         {"photocell_time", c.crossing.photocell_time},
                         {"video_frame", c.crossing.video_frame},
                         {"video_time", c.video_time},
                         {"disagreement_ms", c.disagreement_ms},
                         {"disagreement_frames", c.disagreement_frames},
                         {"latency_estimate", c.latency_estimate}});
  json["crossings"] = crossings;
  if (latency_estimated) {
    json["latency_estimate"] = check.latency_estimate;
    json["latency_estimate_spread"] = check.latency_estimate_spread;
  }
  return json;
}

ExportTable ForceMetricsTable(const ForceAnalysis& a, const std::string& label) {
  const double none = std::nan("");
  const auto& e1 = a.exp1;
  const auto& e2 = a.exp2;
  const std::vector<std::pair<const char*, double>> metrics = {
      {"F_mean_6_0", e1 ? e1->F_mean_6_0 : none}, {"Fz_peak", e1 ? e1->Fz_peak : none}, {"I_6_0", e1 ? e1->I_6_0 : none},
      {"Fmax1", e2 ? e2->Fmax1 : none},           {"Fmax2", e2 ? e2->Fmax2 : none},     {"F2_F1", e2 ? e2->F2_F1 : none},
      {"Vmax", e2 ? e2->Vmax : none},             {"DCG_min", e2 ? e2->DCG_min : none}, {"T1", e2 ? e2->T1 : none},
      {"DCG_0m", e2 ? e2->DCG_0m : none},         {"Ts_s", e2 ? e2->Ts_s : none}};
  ExportTable table;
  table.name = "force_metrics";
  table.columns = {{"trial", "", -1}};
  std::vector<ExportCell> row = {label};
  for (const auto& [name, value] : metrics) {
    table.columns.push_back(QuantityColumn(name));
    row.emplace_back(value);
  }
  table.rows.push_back(std::move(row));
  return table;
}

std::string ForceCurveCsv(const ForceAnalysis& a) {
  const ForceCurve& c = a.curve;
  CsvWriter writer({"t", "t_recorder", "s", "speed", "Fa", "Fa_filtered", "F", "F_rel", "centrifugal", "v", "DCG", "takeoff_pct"});
  for (size_t k = 0; k < c.t.size(); ++k)
    writer.AddRow({c.t[k], c.t[k] + a.recorder_time_of_pc0, c.s[k], c.speed[k], c.Fa[k], c.Fa_filtered[k], c.F[k], c.F_rel[k],
                   c.centrifugal[k], c.v[k], c.DCG[k], c.takeoff_pct[k]});
  return writer.ToString();
}

AnalogImport ImportSettingsOf(const Trial& trial) {
  AnalogImport import;
  import.settings_source = trial.path.string();
  if (!trial.force) return import;
  import.columns = trial.force->columns;
  import.factors = trial.force->factors;
  import.declared_rate = trial.force->sample_rate;
  const Json& raw = trial.raw;
  if (raw.contains("force") && raw.at("force").is_object() && raw.at("force").contains("units")) {
    const Json& units = raw.at("force").at("units");
    if (!units.is_object())
      throw InputError(trial.path.string(), "field 'force.units'", "must be an object, e.g. {\"Fa\": \"V\"}");
    for (const auto& [name, value] : units.items()) {
      if (!value.is_string())
        throw InputError(trial.path.string(), "field 'force.units." + name + "'", "must be a unit name such as \"N\" or \"V\"");
      import.units[name] = value.get<std::string>();
    }
  }
  return import;
}

std::string TriggerPhotocellName(const Trial& trial, const InrunProfile& profile) {
  double s = profile.trigger_photocell();
  if (trial.raw.contains("force") && trial.raw.at("force").is_object())
    s = OptionalNumber(trial.raw.at("force"), "trigger_photocell", s, trial.path.string());
  return PhotocellName(s);
}

}  // namespace skjump
