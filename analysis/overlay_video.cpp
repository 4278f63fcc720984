#include "analysis/overlay_video.h"

#include <cmath>


#include "vision/h264_encoder.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "vision/video_reader.h"

namespace skjump {
namespace {

constexpr double kVelocityArrowSeconds = 0.04;  // the arrow shows where the CoG is 40 ms later

double ValueAt(const KinematicsTable& table, const std::string& name, int row) {
  return row >= 0 && table.Has(name) ? table.Column(name)[row] : NAN;
}

int RowOf(const std::vector<int>& frames, int frame) {
  const auto it = std::lower_bound(frames.begin(), frames.end(), frame);
  return it != frames.end() && *it == frame ? static_cast<int>(it - frames.begin()) : -1;
}

// The drawing inputs in a crop window's pixels (`offset` = the window's top-left corner).
OverlayFrame Shifted(OverlayFrame frame, const Eigen::Vector2d& offset) {
  for (auto& p : frame.landmarks_px) p -= offset;
  frame.cog_px -= offset;
  frame.velocity_tip_px -= offset;
  return frame;
}

OverlayScene Shifted(OverlayScene scene, const Eigen::Vector2d& offset) {
  for (auto& mark : scene.ground_marks_px) mark.second -= offset;
  for (auto& p : scene.cog_path_px) p -= offset;
  return scene;
}

// One frame of overlay_layout.json: every text drawn as [x, y, width, height, role, key, text].
Json LayoutJson(int frame, const OverlayLayout& layout) {
  Json texts = Json::array();
  for (const OverlayText& t : layout.texts) texts.push_back({t.box.x, t.box.y, t.box.width, t.box.height, t.role, t.key, t.text});
  return {{"frame", frame}, {"texts", texts}};
}

}  // namespace

OverlayFrame OverlayFrameAt(int frame, const LandmarkSeries& pixels, const KinematicsResult& kinematics,
                            const PlaneCalibration& calibration) {
  OverlayFrame out;
  out.frame = frame;
  const KinematicsTable& table = kinematics.frames;
  const int row = RowOf(table.frames, frame);
  out.t = row >= 0 ? table.t[row] : kinematics.options.t0 + frame / kinematics.fps;
  if (kinematics.takeoff) out.t_from_takeoff = out.t - kinematics.takeoff->t;
  out.landmarks_px.fill(Eigen::Vector2d::Constant(NAN));
  if (const int pixel_row = RowOf(pixels.frames, frame); pixel_row >= 0)
    for (size_t i = 0; i < kLandmarkNames.size(); ++i)
      if (const int index = pixels.IndexOf(kLandmarkNames[i]); index >= 0) out.landmarks_px[i] = pixels.points[index][pixel_row];
  const Eigen::Vector2d cog(ValueAt(table, "CGx", row), ValueAt(table, "CGy", row));
  const Eigen::Vector2d velocity(ValueAt(table, "Vx", row), ValueAt(table, "Vy", row));
  if (cog.allFinite()) {
    out.cog_px = calibration.ToPixel(cog);
    if (velocity.allFinite()) out.velocity_tip_px = calibration.ToPixel(cog + kVelocityArrowSeconds * velocity);
  }
  for (size_t i = 0; i < kOverlayPostureQuantities.size(); ++i) out.posture[i] = ValueAt(table, kOverlayPostureQuantities[i], row);
  out.speed = ValueAt(table, "V", row);
  out.is_takeoff = kinematics.takeoff && std::lround(kinematics.takeoff->frame) == frame;
  return out;
}

// The take-off instant's values (interpolated between frames), shown from the take-off frame on.
OverlayFrame TakeoffValues(const KinematicsResult& kinematics) {
  OverlayFrame out;
  const EventSample& takeoff = *kinematics.takeoff;
  out.frame = static_cast<int>(std::lround(takeoff.frame));
  out.t = takeoff.t;
  for (size_t i = 0; i < kOverlayPostureQuantities.size(); ++i)
    if (const auto it = takeoff.values.find(kOverlayPostureQuantities[i]); it != takeoff.values.end()) out.posture[i] = it->second;
  if (const auto it = takeoff.values.find("V"); it != takeoff.values.end()) out.speed = it->second;
  return out;
}

OverlayScene MakeOverlayScene(const KinematicsResult& kinematics, const PlaneCalibration& calibration,
                              const std::optional<ForceAnalysis>& force, const std::string& title) {
  OverlayScene scene;
  scene.title = title;
  scene.jump_to_left = calibration.ToPixel(Eigen::Vector2d(1, 0)).x() < calibration.ToPixel(Eigen::Vector2d(0, 0)).x();
  for (int d = 0; d <= 5; ++d)
    scene.ground_marks_px.emplace_back(d == 0 ? "edge" : std::to_string(d) + " m", calibration.ToPixel(Eigen::Vector2d(d, 0)));
  scene.metre_px = (calibration.ToPixel(Eigen::Vector2d(1, 0)) - calibration.ToPixel(Eigen::Vector2d(0, 0))).norm();
  if (kinematics.frames.Has("CGx"))
    for (size_t i = 0; i < kinematics.frames.rows(); ++i) {
      const Eigen::Vector2d cog(kinematics.frames.Column("CGx")[i], kinematics.frames.Column("CGy")[i]);
      if (!cog.allFinite()) continue;
      scene.cog_path_px.push_back(calibration.ToPixel(cog));
      scene.cog_path_frames.push_back(kinematics.frames.frames[i]);
    }
  if (kinematics.takeoff) {
    scene.takeoff = TakeoffValues(kinematics);
    scene.force_t_origin = kinematics.takeoff->t;
  }
  if (force) {
    const ForceCurve& curve = force->curve;
    for (size_t i = 0; i < curve.t.size(); i += 4) {
      scene.force_t.push_back(curve.t[i]);
      scene.force_value.push_back(curve.Fa_filtered[i] / force->mass);
    }
    scene.force_label = "Fa";
    scene.force_unit = "N/kg";
  }
  return scene;
}

int WriteOverlayVideo(const std::filesystem::path& video, double fps, const LandmarkSeries& pixels,
                      const KinematicsResult& kinematics, const PlaneCalibration& calibration,
                      const std::optional<ForceAnalysis>& force, const OverlayVideoOptions& options,
                      const std::filesystem::path& out) {
  // One sequential pass: a small cache (frames are drawn once, in order) spares allocating and
  // faulting in a copy of the whole clip, which cost more CPU than the drawing.
  VideoReader reader(video, fps, VideoReader::Pixels::kColor, size_t(32) << 20, options.source);
  const OverlayScene scene = MakeOverlayScene(kinematics, calibration, force, options.title);
  const cv::Size full(reader.info().width, reader.info().height);
  const cv::Size size = options.crop ? cv::Size(std::min(options.crop->width, full.width), std::min(options.crop->height, full.height)) : full;
  const OverlayStyle style = OverlayStyle::ForImage(size.width, size.height);
  H264Encoder writer(out, reader.info().fps / std::max(1, options.slow_motion), size, options.encoder_preset);
  Eigen::Vector2d centre(full.width / 2.0, full.height / 2.0);
  Json layout_frames = Json::array();
  int frames = 0;
  for (int n = 0; reader.HasFrame(n); ++n, ++frames) {
    OverlayFrame frame = OverlayFrameAt(n, pixels, kinematics, calibration);
    OverlayLayout layout;
    const cv::Mat shown = AdjustDisplay(reader.Frame(n), options.contrast, options.brightness);
    cv::Mat drawn;
    if (options.crop) {
      // Crop first, then draw in the window's pixels: the panel and inset stay inside it.
      if (frame.cog_px.allFinite()) centre = frame.cog_px;
      const int x = std::clamp(static_cast<int>(std::lround(centre.x() - size.width / 2.0)), 0, full.width - size.width);
      const int y = std::clamp(static_cast<int>(std::lround(centre.y() - size.height / 2.0)), 0, full.height - size.height);
      const Eigen::Vector2d offset(x, y);
      drawn = DrawOverlay(shown(cv::Rect(x, y, size.width, size.height)), Shifted(frame, offset), Shifted(scene, offset),
                          style, &layout);
    } else {
      drawn = DrawOverlay(shown, frame, scene, style, &layout);
    }
    if (!options.layout_file.empty()) layout_frames.push_back(LayoutJson(n, layout));
    writer.Write(drawn);
  }
  if (!options.layout_file.empty())
    WriteFileAtomically(options.layout_file,  // compact: about 2 kB per frame
                        Json({{"width", size.width}, {"height", size.height}, {"text_box", "x, y, width, height, role, key, text"},
                              {"frames", layout_frames}}).dump(),
                        true);
  writer.Close();
  return frames;
}

}  // namespace skjump
