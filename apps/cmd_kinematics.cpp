// skjump kinematics: landmarks (+ calibration) -> every kinematic quantity of the study
// (docs/kinematic_quantities.md): kinematics.csv, by_distance.csv, takeoff_posture.csv and kinematics.json.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>

#include "apps/commands.h"
#include "calib/plane_calibration.h"
#include "core/athlete.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/export_table.h"
#include "core/json_file.h"
#include "core/landmarks.h"
#include "core/output_files.h"
#include "kinematics/kinematics.h"
#include "kinematics/kinematics_output.h"
#include "kinematics/landmark_mapping.h"
#include "calib/world_landmarks.h"
#include "vision/video_reader.h"

namespace skjump::apps {
namespace {

namespace fs = std::filesystem;

struct KinematicsCommandOptions {
  std::string landmarks, calib, athlete, cutoff = "6", edge = "quadratic", out, append_posture, label, mapping,
      image_size, video, csv_dialect = "plain";
  bool world = false, no_complete = false, dual_pass = false, split_at_takeoff = false, json = false, force = false, allow_missing_takeoff = false;
  double fps = 240, cg_end_fit = 0.1;
  int order = 2, max_gap = 5;
  std::optional<double> t0, photocell_time, photocell_frame;
};

// An athlete file, or a trial.json whose "athlete" is inline or names a file.
Athlete LoadAthleteOrTrialAthlete(const std::string& path) {
  const Json json = ReadJsonFile(path);
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (json.is_object() && json.contains("athlete") && !json.contains("body_mass")) {
    const Json& athlete = json.at("athlete");
    if (athlete.is_string()) return LoadAthlete(dir / athlete.get<std::string>());
    return ParseAthlete(athlete, dir, path + " (athlete)");
  }
  return ParseAthlete(json, dir, path);
}

EdgeHandling ParseEdge(const std::string& text) {
  if (text == "scipy") return EdgeHandling::kScipy;
  if (text == "odd") return EdgeHandling::kOdd;
  if (text == "quadratic") return EdgeHandling::kQuadratic;
  throw UsageError("--edge must be scipy, odd or quadratic, not '" + text + "'");
}

void PrintSummary(const KinematicsResult& r) {
  std::printf("%zu frames (%d-%d) at %g samples/s, landmarks:", r.frames.rows(), r.frames.frames.front(),
              r.frames.frames.back(), r.sample_rate);
  for (const auto& name : r.landmarks) std::printf(" %s", name.c_str());
  std::printf("\n");
  if (r.options.cutoff_mode == CutoffMode::kNone) {
    std::printf("filter: none\n");
  } else {
    std::printf("filter: Butterworth order %d forward-backward%s, edges %s, cutoffs (Hz):", r.options.order,
                r.options.dual_pass_correction ? " (dual-pass corrected)" : "", EdgeHandlingName(r.options.edge));
    for (const auto& f : r.filter) std::printf(" %s %.2f", f.coordinate.c_str(), f.cutoff_hz);
    std::printf("\n");
  }
  for (const auto& c : r.completed)
    if (!c.frames.empty())
      std::printf("completed: %s in %zu frames (%d-%d) by %s\n", c.landmark.c_str(), c.frames.size(), c.frames.front(),
                  c.frames.back(), c.method.c_str());
  if (!r.ski_trial) return;
  if (r.takeoff) {
    const auto& v = r.takeoff->values;
    std::printf("take-off (ankle X = 0): t %.4f s, frame %.2f", r.takeoff->t, r.takeoff->frame);
    if (r.takeoff->extrapolated_frames > 0)
      std::printf(" (%.2f frames before the ankle's first sample: extrapolated)", r.takeoff->extrapolated_frames);
    std::printf("\n");
    std::printf("  tau %.2f kappa %.2f epsilon %.2f theta %.2f gamma %.2f alpha %.2f beta %.2f knee %.2f hip %.2f deg\n",
                v.at("tau"), v.at("kappa"), v.at("epsilon"), v.at("theta"), v.at("gamma"), v.at("alpha"), v.at("beta"),
                v.at("knee"), v.at("hip"));
    std::printf("  CGx %.3f CGy %.3f m, Vx %.3f Vy %.3f V %.3f m/s\n", v.at("CGx"), v.at("CGy"), v.at("Vx"), v.at("Vy"),
                v.at("V"));
  }
  if (r.photocell_0m)
    std::printf("0 m photocell: t %.4f s, knee_0m %.2f hip_0m %.2f deg (photocell - video take-off %.2f ms)\n",
                r.photocell_0m->t, r.photocell_0m->knee_0m, r.photocell_0m->hip_0m, r.photocell_0m->minus_takeoff * 1e3);
  std::printf("%8s %8s %8s %8s %8s %8s %8s %8s\n", "distance", "t", "epsilon", "theta", "alpha", "gamma", "dVx", "DCGy");
  for (const auto& d : r.by_distance) {
    if (!d.sample) {
      std::printf("%8.1f  %s\n", d.distance, d.problem.c_str());
      continue;
    }
    const auto& v = d.sample->values;
    std::printf("%8.1f %8.4f %8.2f %8.2f %8.2f %8.2f %8.3f %8.3f\n", d.distance, d.sample->t, v.at("epsilon"),
                v.at("theta"), v.at("alpha"), v.at("gamma"), v.at("dVx"), v.at("DCGy"));
  }
  std::printf("delta_kappa %.2f delta_tau %.2f deg\n", r.delta_kappa, r.delta_tau);
}

void Run(const KinematicsCommandOptions& o) {
  if (o.world == !o.calib.empty()) throw UsageError("give exactly one of --calib calib.json (pixel landmarks) or --world (metres)");
  if (o.photocell_time && o.photocell_frame) throw UsageError("give --photocell-time or --photocell-frame, not both");
  if (!(o.fps > 0)) throw UsageError("--fps must be positive");
  KinematicsOptions k;
  ParseCutoffOption(o.cutoff, k);
  if (o.dual_pass && k.cutoff_mode == CutoffMode::kNone) throw UsageError("--dual-pass-correction needs a cutoff");
  k.dual_pass_correction = o.dual_pass;
  k.order = o.order;
  k.max_gap = o.max_gap;
  k.cg_end_fit = o.cg_end_fit;
  k.split_at_takeoff = o.split_at_takeoff;
  k.edge = ParseEdge(o.edge);
  k.t0 = o.t0.value_or(0.0);
  if (o.photocell_time) k.photocell_time = *o.photocell_time;
  if (o.photocell_frame) k.photocell_time = k.t0 + *o.photocell_frame / o.fps;
  k.source = o.landmarks;
  // A mapped custom landmark set (other markers renamed to the landmark names) is not the ski group
  // the rigid geometry assumes: no completion.
  k.complete_landmarks = !o.no_complete && o.mapping.empty();

  // Every output is checked before the work, so that nothing is written on an error.
  const fs::path out = o.out;
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const fs::path by_distance = dir / "by_distance.csv", posture = dir / "takeoff_posture.csv",
                 summary = dir / "kinematics.json";
  CheckOutputs({out, by_distance, posture, summary}, o.force);
  if (!o.append_posture.empty()) CheckAppendable(o.append_posture);

  const Athlete athlete = LoadAthleteOrTrialAthlete(o.athlete);

  LandmarkSeries series;
  const LandmarkUnit unit = o.world ? LandmarkUnit::kMetres : LandmarkUnit::kPixels;
  if (!o.mapping.empty()) {
    const LandmarkMapping mapping = LoadLandmarkMapping(o.mapping);
    if (mapping.unit != unit)
      throw UsageError(std::string("the mapping file ") + o.mapping + " is in " +
                       (mapping.unit == LandmarkUnit::kMetres ? "metres: use --world" : "pixels: use --calib"));
    series = ReadMappedLandmarks(o.landmarks, mapping);
  } else {
    series = ReadLandmarkCsv(o.landmarks, unit);
  }
  if (!o.world) {
    const PlaneCalibration calibration = PlaneCalibration::Load(o.calib);
    if (!o.image_size.empty()) {
      std::smatch m;
      if (!std::regex_match(o.image_size, m, std::regex(R"((\d{1,6})[xX](\d{1,6}))")))
        throw UsageError("--image-size must be WIDTHxHEIGHT in pixels, e.g. 1920x1080");
      calibration.CheckImageSize(std::stoi(m[1]), std::stoi(m[2]), "--image-size " + o.image_size);
    }
    if (!o.video.empty()) {
      VideoReader reader(o.video, o.fps, VideoReader::Pixels::kGray, size_t(64) << 20);
      calibration.CheckImageSize(reader.info().width, reader.info().height, o.video);
    }
    CheckLandmarksInsideImage(series, calibration, o.landmarks);
    series = WorldLandmarks(series, calibration);
  }

  const KinematicsResult result = ComputeKinematics(series, o.fps, athlete, k);
  if (result.ski_trial && !result.takeoff && !o.allow_missing_takeoff)
    throw InputError(o.landmarks, "take-off", result.takeoff_problem,
                     "digitise or track the missing frames, raise --max-gap, or pass --allow-missing-takeoff to write "
                     "the rest");

  const std::string label = o.label.empty() ? o.landmarks : o.label;
  const CsvStyle style = ParseCsvStyle(o.csv_dialect);
  std::string posture_row;
  if (result.takeoff) posture_row = TakeoffPostureCsvRow(result, label, style);
  if (!o.append_posture.empty() && result.takeoff) {
    // Refuse a file of another format before anything is written.
    std::error_code ec;
    if (fs::exists(o.append_posture, ec) && fs::file_size(o.append_posture, ec) > 0) {
      const CsvTable existing = CsvTable::Read(o.append_posture);
      std::string header;
      for (const auto& c : existing.header()) header += (header.empty() ? "" : ",") + c;
      if (header != TakeoffPostureHeader())
        throw InputError(o.append_posture, "line 1", "is not a takeoff_posture.csv of this version (its header differs)",
                         "append to a file written by skjump kinematics, or start a new one");
      if (existing.dialect().delimiter != (style == CsvStyle::kExcelDe ? ';' : ','))
        throw InputError(o.append_posture, "line 1", "is " + existing.dialect().Describe() + ", not --csv-dialect " + o.csv_dialect,
                         "give the --csv-dialect the file was written with, or start a new file");
    }
  }
  Json json = KinematicsJson(result);
  const CsvDialect dialect = ReadCsvDialect(o.landmarks);
  json["landmarks_file_dialect"] = dialect.Describe();
  OutputFiles outputs(o.force);
  if (style == CsvStyle::kPlain)
    outputs.Add(out, [&result](std::ostream& s) { WriteKinematicsCsv(s, result); });  // streamed: 10^6 frames stay lean
  else
    outputs.Add(out, KinematicsCsvText(result, style));
  if (result.ski_trial) outputs.Add(by_distance, ByDistanceCsvText(result, label, style));
  if (result.takeoff) outputs.Add(posture, ExportCsvText(TakeoffPostureTable(result, label), style));
  outputs.Add(summary, DumpJson(json));
  const std::string line_end = style == CsvStyle::kExcelDe ? "\r\n" : "\n";
  const std::string new_posture_file = (style == CsvStyle::kExcelDe ? "\xEF\xBB\xBF" : "") + TakeoffPostureHeader(style) +
                                       line_end + TakeoffPostureUnits(style) + line_end;
  if (!o.append_posture.empty() && result.takeoff)
    outputs.Add(o.append_posture, AppendedCsvText(o.append_posture, TakeoffPostureHeader(style), posture_row, new_posture_file), true);
  outputs.Commit();

  for (const auto& g : result.gaps)
    if (!g.filled)
      std::cerr << "kinematics: warning: " << o.landmarks << ": '" << g.landmark << "' missing in frames " << g.first_frame
                << "-" << g.last_frame << " (" << g.frames << " frames, longer than --max-gap " << k.max_gap
                << "): left as a gap\n";
  for (const auto& d : result.dropped)
    std::cerr << "kinematics: warning: " << o.landmarks << ": '" << d.landmark << "' frames " << d.first_frame << "-"
              << d.last_frame << " left out: " << d.reason << "\n";
  for (const auto& c : result.completed) {
    if (!c.problem.empty()) {
      std::cerr << "kinematics: note: " << o.landmarks << ": " << c.problem << "\n";
    } else if (!c.frames.empty()) {
      std::cerr << "kinematics: note: " << o.landmarks << ": '" << c.landmark << "' completed in " << c.frames.size()
                << " frames (" << c.frames.front() << "-" << c.frames.back() << ") by " << c.method << " from "
                << c.reference_frames << " reference frames"
                << (c.replaced_flagged.empty() ? std::string()
                                               : ", replacing " + std::to_string(c.replaced_flagged.size()) +
                                                     " flagged tracker samples")
                << " (--no-complete turns this off)\n";
    }
    if (!c.unreachable.empty())
      std::cerr << "kinematics: note: " << o.landmarks << ": '" << c.landmark << "' left missing in "
                << c.unreachable.size() << " frames where the knee-toe circles do not meet\n";
  }
  if (!dialect.IsPlain()) std::cerr << "kinematics: note: " << o.landmarks << " is " << dialect.Describe() << "\n";
  for (const auto& text : result.omitted) std::cerr << "kinematics: note: omitted " << text << "\n";
  if (!result.takeoff_problem.empty()) std::cerr << "kinematics: warning: " << result.takeoff_problem << "\n";
  if (!result.photocell_problem.empty()) std::cerr << "kinematics: warning: " << result.photocell_problem << "\n";
  if (o.json) {
    std::cout << DumpJson(json);
  } else {
    PrintSummary(result);
  }
}

}  // namespace

void AddKinematicsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "kinematics",
      "Filtered world landmarks, centre of gravity, velocities, the study's angles, the take-off event and the\n"
      "by-distance samples (docs/kinematic_quantities.md). Writes --out (kinematics.csv) and, next to it, by_distance.csv,\n"
      "takeoff_posture.csv and kinematics.json.");
  auto o = std::make_shared<KinematicsCommandOptions>();
  cmd->add_option("landmarks", o->landmarks, "Landmark file (frame,<name>_u,<name>_v[,_q] or <name>_x,<name>_y)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--calib", o->calib, "Calibration (calib.json) for pixel landmarks")->check(CLI::ExistingFile);
  cmd->add_flag("--world", o->world, "The landmarks are in metres in the world frame (<name>_x,<name>_y columns)");
  cmd->add_option("--athlete", o->athlete, "Athlete file (trial.json's athlete format) or a trial.json")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--fps", o->fps, "Frame rate of the frame numbers")->capture_default_str();
  cmd->add_option("--cutoff", o->cutoff, "Low-pass cutoff in Hz, 'auto' (Winter's residual analysis per coordinate), 'auto-pooled' (one residual "
                  "analysis over all coordinates) or 'none'")
      ->capture_default_str();
  cmd->add_flag("--dual-pass-correction", o->dual_pass,
                "Raise the per-pass cutoff so that the forward-backward filter's -3 dB point is the cutoff");
  cmd->add_option("--order", o->order, "Butterworth order per pass")->capture_default_str();
  cmd->add_option("--edge", o->edge,
                  "End handling of each run: quadratic (extrapolated), odd (long odd extension) or scipy (filtfilt "
                  "defaults)")
      ->capture_default_str();
  cmd->add_option("--max-gap", o->max_gap, "Longest gap (frames) bridged by cubic interpolation")->capture_default_str();
  cmd->add_flag("--split-at-takeoff", o->split_at_takeoff,
                "Filter and differentiate the in-run and the flight apart, split at the take-off (the study filtered across)");
  cmd->add_option("--cg-end-fit", o->cg_end_fit,
                  "Span (s) of the quadratic whose slope gives the CoG velocity near the ends of its run (0: three-point "
                  "differences)")
      ->capture_default_str();
  cmd->add_option("--t0", o->t0, "Time of video frame 0 in s (default 0: t = frame / fps)");
  cmd->add_option("--photocell-time", o->photocell_time, "The 0 m photocell instant on the same clock as t (s)");
  cmd->add_option("--photocell-frame", o->photocell_frame, "The 0 m photocell instant as a (fractional) video frame");
  cmd->add_option("--mapping", o->mapping, "Mapping file for other landmark column names (kinematics/landmark_mapping.h)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--image-size", o->image_size, "Size of the video the pixel landmarks come from, WxH (checked against the calibration)");
  cmd->add_option("--video", o->video, "The video the landmarks come from (its size is checked against the calibration)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output kinematics.csv (the other files go next to it)")->required();
  cmd->add_option("--append-posture", o->append_posture, "Also append the take-off posture as a row to this CSV");
  cmd->add_option("--label", o->label, "Trial name in every row of takeoff_posture.csv and by_distance.csv (default: the landmark file's path)");
  cmd->add_option("--csv-dialect", o->csv_dialect,
                  "CSV files written: plain (comma, decimal point) or excel-de (semicolon, decimal comma, CRLF, UTF-8 BOM)")
      ->capture_default_str();
  cmd->add_flag("--allow-missing-takeoff", o->allow_missing_takeoff,
                "Write the outputs even when the take-off posture cannot be computed (long gaps)");
  cmd->add_flag("--no-complete", o->no_complete,
                "Do not complete hidden ankle and ski tail from rigid geometry (knee-toe circles, rigid ski group); "
                "completion is on by default for the seven landmarks and off with --mapping");
  cmd->add_flag("--json", o->json, "Print kinematics.json to stdout");
  cmd->add_flag("--force", o->force, "Overwrite existing outputs");
  cmd->callback([o] { Run(*o); });
}

}  // namespace skjump::apps
