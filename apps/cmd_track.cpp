// skjump track: the seven landmarks through a clip, from seed points on one frame (docs/landmarks.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "calib/plane_calibration.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/landmarks.h"
#include "core/output_files.h"
#include "core/string_printf.h"
#include "vision/landmark_file.h"
#include "vision/image_window.h"
#include "vision/landmark_tracker.h"
#include "vision/marker_detector.h"
#include "vision/seed_digitizer.h"
#include "vision/seed_frame_search.h"
#include "vision/seed_points.h"
#include "vision/seed_sensitivity.h"
#include "vision/video_reader.h"

namespace skjump::apps {
namespace {

struct TrackOptions {
  std::string video, seeds, out, calib, direction = "both", markers = "auto", seeds_out;
  double fps = 0;
  int seed_frame = -1, first = 0, last = -1;
  bool auto_seed = false, digitize = false, allow_truncated = false, json = false, force = false, quiet = false;
  bool allow_gaps = false;
  double length_tolerance = 0.12;
};

Json VideoJson(VideoReader& reader) {
  Json issues = Json::array();
  for (const auto& issue : reader.issues()) issues.push_back({{"frame", issue.frame}, {"kind", issue.kind}, {"detail", issue.detail}});
  const auto& info = reader.info();
  return {{"file", info.path.string()}, {"width", info.width}, {"height", info.height}, {"fps", info.fps},
          {"container_fps", info.container_fps}, {"container_frames", info.container_frames},
          {"frames", reader.FramesKnown()}, {"codec", info.codec}, {"truncated", reader.truncated()}, {"issues", issues},
          {"format", info.format}, {"bit_depth", info.bit_depth}, {"from_header", info.from_header},
          {"trigger_frame", info.TriggerFrame() ? Json(*info.TriggerFrame()) : Json(nullptr)},
          {"contrast_window", info.contrast ? Json::array({info.contrast->lo, info.contrast->hi}) : Json(nullptr)}};
}

// --digitize: the seeds clicked in a window (vision/seed_digitizer.h); --seed-frame opens it on
// that frame instead of the one chosen automatically.
SeedPoints DigitizedSeeds(const TrackOptions& o) {
  SeedDigitizerOptions options;
  options.video = o.video;
  options.fps = o.fps;
  options.frame = o.seed_frame;
  return DigitizeSeeds(options);
}

// The seven joint markers found on a frame: --seed-frame, else the best frame of --first..--last.
AutoSeeds AutoSeedsOf(VideoReader& reader, int frames, int seed_frame, const TrackOptions& o) {
  const FrameSource source = [&reader](int n) -> const cv::Mat& { return reader.Frame(n); };
  int reported = -1;
  const auto progress = [&](int done, int planned) {
    if (!o.quiet && done / 10 != reported) {
      reported = done / 10;
      std::cerr << "track: looking for the seed frame: " << done << " of about " << planned << " frames examined\n";
    }
  };
  const int first = seed_frame >= 0 ? seed_frame : o.first;
  const int last = seed_frame >= 0 ? seed_frame : o.last;
  const SeedFrameSearch search = FindSeedFrame(source, frames, {}, progress, first, last);
  if (!search.seeds)
    throw InputError(o.video, seed_frame >= 0 ? "frame " + std::to_string(seed_frame) : "", search.problem,
                     seed_frame >= 0 ? "choose a frame where all seven markers are visible with --seed-frame, or give --seeds"
                                     : "give the seed points with --seeds (e.g. clicked with skjump digitize)");
  return *search.seeds;
}

void Run(const TrackOptions& o) {
  if (o.seeds.empty() && !o.auto_seed && !o.digitize)
    throw UsageError("give the seed points with --seeds FILE, or use --auto-seed or --digitize");
  if (o.digitize && (!o.seeds.empty() || o.auto_seed)) throw UsageError("--digitize clicks the seeds: give it without --seeds or --auto-seed");
  if (!o.seeds_out.empty() && !o.digitize) throw UsageError("--seeds-out writes the clicked seeds: it needs --digitize");
  if (o.digitize) RequireDisplay(kNoDisplayForDigitize);  // before the long decoding
  if (o.length_tolerance <= 0 || o.length_tolerance > 1) throw UsageError("--length-tolerance must be in (0, 1]");
  CheckOutputs({o.out, o.seeds_out}, o.force);  // fail before the long work, and write nothing on error
  std::optional<PlaneCalibration> calibration;
  if (!o.calib.empty()) calibration = PlaneCalibration::Load(o.calib);

  CameraFileOptions camera_file;
  camera_file.allow_gaps = o.allow_gaps;
  VideoReader reader(o.video, o.fps, VideoReader::Pixels::kGray, size_t(3) << 30, camera_file);
  if (!o.quiet) std::cerr << "track: decoding " << o.video << " ...\n";
  if (!o.quiet && reader.info().format != "container")
    std::cerr << "track: " << reader.info().format << " " << reader.info().bit_depth << "-bit, " << reader.info().fps << " fps"
              << (reader.info().FpsFromHeader() && o.fps == 0 ? " (from the header)" : "")
              << (reader.info().contrast ? ", 8-bit through the contrast window " + std::to_string(int(reader.info().contrast->lo)) + "-" +
                                               std::to_string(int(reader.info().contrast->hi))
                                         : std::string())
              << "\n";
  const int frames = reader.CountFrames();
  if (reader.truncated() && !o.allow_truncated)
    throw InputError(o.video, "", "the video is truncated: " + std::to_string(frames) + " readable frames, its container states " +
                                      std::to_string(reader.info().container_frames),
                     "pass --allow-truncated to track the readable frames");
  for (const auto& issue : reader.issues())
    if (!o.quiet) std::cerr << "track: warning: " << o.video << ": " << issue.detail << "\n";
  if (calibration) calibration->CheckImageSize(reader.info().width, reader.info().height, o.video);

  std::vector<std::string> names;
  std::vector<Eigen::Vector2d> seeds;
  std::string seeds_csv;  // --seeds-out
  int seed_frame = o.seed_frame;
  if (o.auto_seed) {
    if (seed_frame >= frames)
      throw UsageError("--seed-frame " + std::to_string(seed_frame) + " is beyond the video's " + std::to_string(frames) + " frames");
    const AutoSeeds found = AutoSeedsOf(reader, frames, seed_frame, o);
    seed_frame = found.frame;
    names = found.names;
    seeds = found.points;
    if (!o.quiet) std::cerr << "track: seeds from the joint markers on frame " << seed_frame << "\n";
  } else {
    const SeedPoints seed_points =
        o.digitize ? DigitizedSeeds(o) : ReadSeedPoints(o.seeds, seed_frame, reader.info().width, reader.info().height, frames);
    if (!o.seeds_out.empty()) seeds_csv = SeedPointsCsv(seed_points);
    seed_frame = seed_points.frame;
    names = seed_points.names;
    seeds = seed_points.points;
  }
  TrackerOptions tracker;
  tracker.direction = o.direction == "forward" ? TrackDirection::kForward
                      : o.direction == "backward" ? TrackDirection::kBackward : TrackDirection::kBoth;
  tracker.markers = o.markers == "on" ? MarkerMode::kOn : o.markers == "off" ? MarkerMode::kOff : MarkerMode::kAuto;
  tracker.first_frame = o.first;
  tracker.last_frame = o.last;
  tracker.length_tolerance = o.length_tolerance;
  if (o.first < 0 || o.first >= frames) throw UsageError("--first must be a frame of the video (0.." + std::to_string(frames - 1) + ")");
  const int last = o.last < 0 ? frames - 1 : std::min(o.last, frames - 1);
  if (seed_frame < o.first || seed_frame > last)
    throw UsageError("the seed frame " + std::to_string(seed_frame) + " is outside --first/--last");
  int reported = -1;
  const auto progress = [&](int done, int total) {
    const int percent = total ? 100 * done / total : 100;
    if (!o.quiet && percent / 10 != reported) {
      reported = percent / 10;
      std::cerr << "track: " << percent << " % (" << done << "/" << total << " frames)\n";
    }
  };
  const FrameSource source = [&reader](int n) -> const cv::Mat& { return reader.Frame(n); };
  const auto track_start = std::chrono::steady_clock::now();
  const TrackResult result = TrackLandmarks(source, frames, seed_frame, names, seeds, tracker, progress);
  const double track_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - track_start).count();
  if (!o.quiet) std::cerr << "track: seed sensitivity: the seeds moved by 2 px, re-tracked around the seed frame\n";
  const SeedSensitivity sensitivity = MeasureSeedSensitivity(source, frames, seed_frame, names, seeds, tracker, result);
  OutputFiles outputs(o.force);
  outputs.Add(o.out, LandmarkFileText(result.series, calibration ? &*calibration : nullptr));
  if (!o.seeds_out.empty()) outputs.Add(o.seeds_out, seeds_csv);
  outputs.Commit();

  for (const auto& warning : result.warnings)
    if (!o.quiet) std::cerr << "track: warning: " << warning << "\n";
  if (o.json) {
    Json points = Json::array();
    for (const auto& p : result.points)
      points.push_back({{"name", p.name}, {"seed", {p.seed.x(), p.seed.y()}}, {"used", {p.used.x(), p.used.y()}},
                        {"on_marker", p.on_marker}, {"seed_quality", p.seed_quality}, {"seed_problem", p.seed_problem},
                        {"frames_tracked", p.frames_tracked}, {"frames_flagged", p.frames_flagged},
                        {"frames_lost", p.frames_lost}, {"mean_quality", p.mean_quality}});
    Json out = {{"video", VideoJson(reader)}, {"seed_frame", seed_frame}, {"marked", result.marked},
                {"rows", result.series.rows()}, {"flag_threshold", kFlaggedQuality}, {"points", points},
                {"warnings", result.warnings}, {"out", o.out}, {"units", calibration ? "px+m" : "px"},
                {"seed_sensitivity", SeedSensitivityJson(sensitivity)}, {"track_seconds", track_seconds}};
    std::cout << DumpJson(out);
    return;
  }
  std::printf("tracked %zu frames of %s (seed frame %d, %s markers)\n", result.series.rows(), o.video.c_str(), seed_frame,
              result.marked ? "with" : "without");
  std::printf("%-9s %8s %8s %8s %8s %12s  %s\n", "landmark", "tracked", "flagged", "lost", "mean_q", "seed_sens_px", "seed");
  for (size_t i = 0; i < result.points.size(); ++i) {
    const auto& p = result.points[i];
    const LandmarkSensitivity& s = sensitivity.points[i];
    std::printf("%-9s %8d %8d %8d %8.3f %12s  %s\n", p.name.c_str(), p.frames_tracked, p.frames_flagged, p.frames_lost,
                p.mean_quality, s.samples ? StringPrintf("%.2f%s", s.rms_px, s.rms_px > kSeedSensitivityWarnPx ? " !" : "").c_str() : "-",
                p.seed_problem.empty() ? "ok" : p.seed_problem.c_str());
  }
  std::printf("seed_sens_px: RMS movement of the track (frames %d-%d) when the seeds move by %.0f px, %d draws, %.2f s "
              "(%.0f %% of the tracking); ! above %.1f px: the track depends on where the seed was put\n",
              sensitivity.first_frame, sensitivity.last_frame, sensitivity.shift_px, sensitivity.draws, sensitivity.seconds,
              100 * sensitivity.seconds / std::max(1e-9, track_seconds), kSeedSensitivityWarnPx);
  std::printf("written %s\n", o.out.c_str());
}

}  // namespace

void AddTrackCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("track", "Track the seven landmarks through a video from seed points on one frame");
  auto o = std::make_shared<TrackOptions>();
  cmd->add_option("video", o->video, "Video: a container (video.mp4) or a camera file: NAME.mraw (+ .cih/.cihx), NAME.cine, a folder of numbered images or a pattern like frames/img_%05d.tif (docs/camera_files.md)")->required();
  cmd->add_option("--seeds", o->seeds, "Landmark file (frame,<name>_u,<name>_v) with the seed points on one frame");
  cmd->add_option("--out", o->out, "Output landmark file (frame,<name>_u,_v,_q[,_x,_y])")->required();
  cmd->add_option("--direction", o->direction, "Track forward, backward or both ways from the seed frame")
      ->check(CLI::IsMember({"forward", "backward", "both"}))->capture_default_str();
  cmd->add_option("--fps", o->fps, "Frame rate of the camera, overriding the container's")->check(CLI::PositiveNumber);
  cmd->add_option("--calib", o->calib, "calib.json: also write <name>_x,<name>_y in metres");
  cmd->add_option("--seed-frame", o->seed_frame, "Use the seeds of this frame (default: the first row with seeds)");
  cmd->add_flag("--auto-seed", o->auto_seed, "Seeds from the seven joint markers: the frame where all are seen is found automatically (--seed-frame restricts it to one frame)");
  cmd->add_flag("--digitize", o->digitize,
                "Click the seven seeds in a window (needs a display), on a frame chosen automatically (or --seed-frame); "
                "Esc cancels and writes nothing");
  cmd->add_option("--seeds-out", o->seeds_out, "With --digitize: also write the clicked seeds as a landmark file (for --seeds)");
  cmd->add_option("--markers", o->markers, "Joint markers in the video: auto (detect), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}))->capture_default_str();
  cmd->add_option("--first", o->first, "First frame to track")->capture_default_str();
  cmd->add_option("--last", o->last, "Last frame to track (-1 = the video's last)")->capture_default_str();
  cmd->add_option("--length-tolerance", o->length_tolerance,
                  "Relative change of a segment's pixel length still accepted as plausible")->capture_default_str();
  cmd->add_flag("--allow-truncated", o->allow_truncated, "Track the readable frames of a truncated video (with a warning)");
  cmd->add_flag("--allow-gaps", o->allow_gaps,
                "An image-sequence video with missing frame numbers: repeat the image before each gap (reported) instead of refusing it");
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->add_flag("--force", o->force, "Replace an existing output file");
  cmd->add_flag("--quiet", o->quiet, "No progress or warnings on stderr");
  cmd->callback([o] { Run(*o); });
}

}  // namespace skjump::apps
