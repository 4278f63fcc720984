// skjump calibrate: the image <-> athlete-plane calibration from the 2 m frame's AprilTags (still
// image or clip), clicked corners and extra control points (docs/calibration.md); writes calib.json.
#include <cstdio>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "apps/calibrate_field.h"
#include "apps/commands.h"
#include "apps/option_parsing.h"
#include "calib/calibrate.h"
#include "calib/pixel_lines.h"
#include "calib/debug_image.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "core/trial.h"
#include "vision/point_picker.h"

namespace skjump::apps {
namespace {

Eigen::Vector2d ParsePair(const std::string& text, char separator, const std::string& option) {
  return ParseNumberPair(text, separator, option + " must be given as A" + std::string(1, separator) + "B (finite numbers), not '" + text + "'");
}

// --pick-origin: the take-off edge clicked on the calibration image (IMAGE or the trial's).
Eigen::Vector2d PickedOrigin(const std::string& origin, const std::string& input, const std::optional<Trial>& trial) {
  if (!origin.empty()) throw UsageError("give either --origin U,V or --pick-origin, not both");
  PickPointOptions pick;
  if (!input.empty()) pick.image = input;
  else if (trial && trial->calibration.image) pick.image = *trial->calibration.image;
  else throw UsageError("--pick-origin needs the calibration IMAGE (or --trial with calibration.image) to click on");
  return PickPoint(pick);
}

// --pick-lines FILE: polylines clicked on IMAGE (a clip's first frame), written to FILE in the
// --lines format before the fit (the clicks are kept even if the calibration then fails).
void PickLinesInto(const std::string& file, const std::string& input, bool force) {
  if (input.empty()) throw UsageError("--pick-lines needs the calibration IMAGE or CLIP to click on");
  PickPointOptions pick;
  pick.image = input;
  pick.window_name = "skjump pick lines";
  WriteFileAtomically(file, PixelLinesCsv(PickLines(pick)), force);
  std::cerr << "calibrate: wrote the picked lines to " << file << "\n";
}

}  // namespace

void AddCalibrateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate the athlete's plane from the 2 m frame (AprilTags in an image or clip) and/or control points; writes calib.json");
  cmd->footer(
      "Inputs: IMAGE or CLIP of the frame (tag36h11 ids 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left; a tag's centre\n"
      "marks a frame corner), or --trial TRIAL.json (takes image, points, origin_px or frame_position [+ frame_position_tag],\n"
      "rotation_deg, tag_size, frame_size, plane_offset, intrinsics, distortion from its 'calibration'), or --points FILE\n"
      "--image-size WxH.\n"
      "World origin (the take-off edge): --origin U,V (its pixel) or --frame-position X,Y (where the frame stands relative\n"
      "to it: the world X, Y in m of the centre of tag --frame-position-tag, X forward along the jump, Y up), one of the two.\n"
      "Lens distortion: --distortion auto (default) fits k1, and k1k2, only when an F-test of the control points' residuals\n"
      "finds the term significant (p < 0.001); the test and what the term changes in mm are printed and stored in calib.json.\n"
      "Points file: CSV u,v,x,y[,label][,system]: pixels and metres; system 'world' (default: the take-off frame, origin at\n"
      "the edge, X forward, Y up; no --origin needed) or 'frame' (the frame's own axes: tag 0's centre at (0,0), x along the\n"
      "bottom edge, y up; placed in the world by --origin and --rotation). Extra points (photocell posts, the edge) extend the\n"
      "calibration across the field of view.\n"
      "Whole field: a CLIP of the frame carried through the field and held still a moment at three or more places (along the\n"
      "in-run and past the edge, some tilted): every still pose is found and one lens distortion, mapping and each pose's offset\n"
      "from the athlete's plane are fitted jointly; --pose N says which pose stands in the athlete's plane (default: nearest\n"
      "--origin; needed with --frame-position). A clip where the frame never stops, or stops at one place only, falls back to\n"
      "the single-image calibration of its best frame, with a warning. --lines FILE (CSV label,u,v: pixels along lines straight\n"
      "in the world) or --lines auto adds straight edges to the fit, also for a still IMAGE; --pick-lines FILE clicks them in\n"
      "a window and saves them. World --points (4 or more: posts, the edge) join the tags in the same fit. --error-map FILE\n"
      "draws the predicted 1-sigma position error over the picture.");
  struct Options {
    std::string input, trial, points, image_size, origin, frame_position, intrinsics, out, debug_image, distortion = "auto",
                perspective = "auto", lines, error_map, jump_direction;
    int pose = 0;
    int frame_position_tag = 0;
    std::vector<std::string> views;
    double rotation = 0, tag_size = 0.5, frame_size = 2.0, plane_offset = 0, camera_distance = 10;
    std::string pick_lines;
    bool json = false, force = false, pick_origin = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("input", o->input, "Still image or clip of the calibration frame (a container, or a camera file: NAME.mraw/.cih/.cihx, .cine, a folder or pattern of numbered images)");
  cmd->add_option("--trial", o->trial, "trial.json: take everything from its 'calibration'");
  cmd->add_option("--points", o->points, "Control points CSV u,v,x,y[,label][,system] (clicked corners, posts, the edge)");
  cmd->add_option("--image-size", o->image_size, "WxH in pixels, for --points without an image");
  cmd->add_option("--origin", o->origin, "U,V: pixel of the take-off edge (the world origin)");
  cmd->add_flag("--pick-origin", o->pick_origin,
                "Click the take-off edge in a window on IMAGE (zoom with + -, Enter confirms, Esc cancels; needs a display)");
  cmd->add_option("--frame-position", o->frame_position,
                  "X,Y in m: world position of a frame tag's centre relative to the take-off edge (X forward, Y up), instead of --origin");
  auto* frame_tag = cmd->add_option("--frame-position-tag", o->frame_position_tag,
                                    "The tag --frame-position gives: 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left")
                        ->capture_default_str();
  auto* rotation = cmd->add_option("--rotation", o->rotation, "Frame tilt in degrees, counter-clockwise (0: bottom edge horizontal)");
  cmd->add_option("--jump-direction", o->jump_direction,
                  "Where the jump goes in the image, world X: auto (default: the take-off edge's side of the frame), right or left "
                  "(camera on the in-run's left side)");
  auto* tag_size = cmd->add_option("--tag-size", o->tag_size, "Tag size in m (black border edge)")->capture_default_str();
  auto* frame_size = cmd->add_option("--frame-size", o->frame_size, "Frame size in m (tag centre to tag centre)")->capture_default_str();
  auto* distortion = cmd->add_option("--distortion", o->distortion,
                                     "Radial lens distortion: auto (fitted when the control points show it, F-test), none, k1 or k1k2")
                         ->capture_default_str();
  cmd->add_option("--perspective", o->perspective,
                  "Perspective terms of the mapping: auto (kept when an F-test finds them significant), on or off")
      ->capture_default_str();
  cmd->add_option("--intrinsics", o->intrinsics, "Camera intrinsics (OpenCV calibrateCamera FileStorage YAML/JSON): camera model path");
  cmd->add_option("--intrinsics-views", o->views, "Images of the frame in several tilted poses: estimate the intrinsics from them");
  auto* plane_offset = cmd->add_option("--plane-offset", o->plane_offset,
                                       "m, the athlete's plane this much nearer the camera than the frame (mapped exactly with intrinsics)");
  auto* camera_distance = cmd->add_option("--camera-distance", o->camera_distance,
                                          "m, camera-to-plane distance assumed for the scale-error estimate when not measurable (default 10)");
  cmd->add_option("--out", o->out, "Output calib.json (default: calib.json, beside the trial with --trial)");
  cmd->add_option("--debug-image", o->debug_image,
                  "PNG with tags, control points, residual vectors, the world origin and X/Y axes (1 m) drawn");
  cmd->add_option("--lines", o->lines,
                  "Lines straight in the world (in-run edges, rails, horizon): CSV label,u,v of pixels along each, or 'auto' "
                  "(long straight edges found in the picture); fitted jointly with the tags");
  cmd->add_option("--pick-lines", o->pick_lines,
                  "Click lines straight in the world on IMAGE (a CLIP's first frame) in a window, 3+ points along each (n next "
                  "line, Enter accepts); saved to this CSV in the --lines format and fitted jointly with the tags");
  auto* pose = cmd->add_option("--pose", o->pose, "CLIP: the still pose (1-based, in the clip's order) that stands in the athlete's "
                                                  "plane (default: the one nearest --origin)");
  cmd->add_option("--error-map", o->error_map, "PNG of the predicted 1-sigma world position error over the picture (mm contours, "
                                               "the athlete's band)");
  cmd->add_flag("--json", o->json, "Print calib.json (mapping and report) as JSON");
  cmd->add_flag("--force", o->force, "Replace existing outputs");
  cmd->callback([o, rotation, tag_size, frame_size, plane_offset, camera_distance, frame_tag, distortion, pose] {
    CalibrateOptions options;
    if (!o->origin.empty()) options.origin_px = ParsePair(o->origin, ',', "--origin");
    if (!o->frame_position.empty()) options.frame_position = ParsePair(o->frame_position, ',', "--frame-position");
    if (options.origin_px && options.frame_position)
      throw UsageError("give either --origin U,V (the take-off edge's pixel) or --frame-position X,Y (the frame's position "
                       "relative to the edge), not both");
    if (frame_tag->count() && !options.frame_position) throw UsageError("--frame-position-tag needs --frame-position X,Y");
    options.frame_position_tag = o->frame_position_tag;
    if (rotation->count()) options.rotation_deg = o->rotation;
    if (!o->jump_direction.empty()) options.jump_direction = ParseJumpDirection(o->jump_direction, "--jump-direction");
    if (tag_size->count()) options.tag_size = o->tag_size;
    if (frame_size->count()) options.frame_size = o->frame_size;
    if (plane_offset->count()) options.plane_offset = o->plane_offset;
    if (camera_distance->count()) options.camera_distance = o->camera_distance;
    // Given on the command line it overrides the trial's calibration.distortion; else auto unless the trial says.
    if (distortion->count() || o->trial.empty()) options.distortion = ParseDistortionModel(o->distortion);
    options.perspective = ParsePerspectiveMode(o->perspective);
    if (!o->intrinsics.empty()) options.intrinsics = o->intrinsics;
    for (const auto& v : o->views) options.intrinsics_views.emplace_back(v);
    if (options.intrinsics && !options.intrinsics_views.empty())
      throw UsageError("give either --intrinsics or --intrinsics-views, not both");

    std::filesystem::path out = o->out;
    std::optional<Trial> trial;
    if (!o->trial.empty()) {
      trial = LoadTrial(o->trial);
      if (out.empty()) out = trial->dir / "calib.json";
    }
    if (out.empty()) out = "calib.json";
    // Refuse before working: nothing is written on error, nothing replaced without --force.
    CheckOutputs({out, o->debug_image}, o->force);
    if (o->pick_origin && options.frame_position) throw UsageError("give either --frame-position X,Y or --pick-origin, not both");
    if (!o->pick_lines.empty()) {
      if (!o->lines.empty()) throw UsageError("give either --lines FILE|auto or --pick-lines FILE, not both");
      if (trial) throw UsageError("--pick-lines needs the calibration IMAGE or CLIP, not --trial");
      CheckOutputs({o->pick_lines}, o->force);
    }
    if (o->pick_origin) options.origin_px = PickedOrigin(o->origin, o->input, trial);
    if (!o->pick_lines.empty()) {
      PickLinesInto(o->pick_lines, o->input, o->force);
      o->lines = o->pick_lines;
    }
    if (!o->error_map.empty()) CheckWritable(o->error_map, o->force);
    if (!trial && UsesFieldCalibration(o->input, o->lines)) {
      if (!o->debug_image.empty()) throw UsageError("--debug-image applies to a still image without --lines; use --error-map");
      FieldCalibrateCli cli{o->input, out, o->lines, o->points, std::nullopt, o->error_map, {}, o->json, o->force};
      if (pose->count()) cli.pose = o->pose;
      RunFieldCalibration(cli, options);
      return;
    }
    if (pose->count()) throw UsageError("--pose N applies to a calibration CLIP (several still poses of the frame)");
    if (!o->lines.empty()) throw UsageError("--lines needs the calibration IMAGE or CLIP (not --trial or --points alone)");

    CalibrationResult result;
    if (trial) {
      if (!o->input.empty() || !o->points.empty())
        throw UsageError("with --trial the image and points come from trial.json; edit it instead of giving IMAGE or --points");
      result = CalibrateFromTrial(*trial, options);
    } else {
      CalibrationSources sources;
      if (!o->input.empty()) sources.image = o->input;
      if (!o->points.empty()) sources.points = o->points;
      if (!o->image_size.empty()) {
        const Eigen::Vector2d size = ParsePair(o->image_size, 'x', "--image-size");
        if (!(size.x() >= 1 && size.y() >= 1 && size.x() == std::floor(size.x()) && size.y() == std::floor(size.y())))
          throw UsageError("--image-size must be positive whole pixels WxH, e.g. 640x480");
        sources.image_size = Eigen::Vector2i(static_cast<int>(size.x()), static_cast<int>(size.y()));
      }
      if (!sources.image && !sources.points) throw UsageError("give IMAGE (or CLIP), --trial TRIAL.json, or --points FILE --image-size WxH");
      result = Calibrate(sources, options);
    }
    const Json json = result.ToJson();
    std::string png;
    if (!o->debug_image.empty()) {
      std::vector<uchar> buffer;
      cv::imencode(".png", DrawCalibrationDebugImage(result.image, result), buffer);
      png.assign(buffer.begin(), buffer.end());
    }
    // The debug image first: if calib.json then fails, the image is removed again, so an error
    // never leaves a calib.json (or a stray image) behind.
    if (!png.empty()) WriteFileAtomically(o->debug_image, png, o->force);
    try {
      if (!o->error_map.empty()) WriteErrorMapOfResult(result, o->error_map, o->force);
      WriteFileAtomically(out, DumpJson(json), o->force);
    } catch (...) {
      std::error_code ec;
      if (!png.empty()) std::filesystem::remove(o->debug_image, ec);
      if (!o->error_map.empty()) std::filesystem::remove(o->error_map, ec);
      throw;
    }
    if (!o->points.empty()) {
      const CsvDialect dialect = ReadCsvDialect(o->points);
      if (!dialect.IsPlain()) std::cerr << "calibrate: note: " << o->points << " is " << dialect.Describe() << "\n";
    }
    if (o->json) {
      Json printed = json;
      printed["out"] = out.string();
      std::cout << DumpJson(printed);
    } else {
      const std::string athlete = AthleteErrorLine(result);
      std::cout << result.report.ToText() << (athlete.empty() ? "" : "  " + athlete + "\n") << "wrote " << out.string() << "\n";
      if (!o->debug_image.empty()) std::cout << "wrote " << o->debug_image << "\n";
      if (!o->error_map.empty()) std::cout << "wrote " << o->error_map << "\n";
    }
  });
}

}  // namespace skjump::apps
