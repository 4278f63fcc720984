#include "analysis/overlay_video.h"

#include <cmath>


#include "vision/h264_encoder.h"
#include "core/error.h"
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

}  // namespace

OverlayFrame OverlayFrameAt(int frame, const LandmarkSeries& pixels, const KinematicsResult& kinematics,
                            const PlaneCalibration& calibration) {
  OverlayFrame out;
  out.frame = frame;
  const KinematicsTable& table = kinematics.frames;
  const int row = RowOf(table.frames, frame);
  out.t = row >= 0 ? table.t[row] : kinematics.options.t0 + frame / kinematics.fps;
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
  out.hip = ValueAt(table, "hip", row);
  out.knee = ValueAt(table, "knee", row);
  out.tau = ValueAt(table, "tau", row);
  out.kappa = ValueAt(table, "kappa", row);
  out.theta = ValueAt(table, "theta", row);
  out.gamma = ValueAt(table, "gamma", row);
  out.is_takeoff = kinematics.takeoff && std::lround(kinematics.takeoff->frame) == frame;
  return out;
}

OverlayScene MakeOverlayScene(const KinematicsResult& kinematics, const PlaneCalibration& calibration,
                              const std::optional<ForceAnalysis>& force, const std::string& title) {
  OverlayScene scene;
  scene.title = title;
  scene.jump_to_left = calibration.ToPixel(Eigen::Vector2d(1, 0)).x() < calibration.ToPixel(Eigen::Vector2d(0, 0)).x();
  for (int d = 0; d <= 5; ++d)
    scene.ground_marks_px.emplace_back(d == 0 ? "edge" : std::to_string(d) + " m", calibration.ToPixel(Eigen::Vector2d(d, 0)));
  if (kinematics.frames.Has("CGx"))
    for (size_t i = 0; i < kinematics.frames.rows(); ++i) {
      const Eigen::Vector2d cog(kinematics.frames.Column("CGx")[i], kinematics.frames.Column("CGy")[i]);
      if (cog.allFinite()) scene.cog_path_px.push_back(calibration.ToPixel(cog));
    }
  if (force) {
    const ForceCurve& curve = force->curve;
    for (size_t i = 0; i < curve.t.size(); i += 4) {
      scene.force_t.push_back(curve.t[i]);
      scene.force_value.push_back(curve.Fa_filtered[i] / force->mass);
    }
    scene.force_label = "Fa (N/kg)";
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
  int frames = 0;
  for (int n = 0; reader.HasFrame(n); ++n, ++frames) {
    const OverlayFrame frame = OverlayFrameAt(n, pixels, kinematics, calibration);
    cv::Mat drawn = DrawOverlay(AdjustDisplay(reader.Frame(n), options.contrast, options.brightness), frame, scene, style);
    if (options.crop) {
      if (frame.cog_px.allFinite()) centre = frame.cog_px;
      const int x = std::clamp(static_cast<int>(std::lround(centre.x() - size.width / 2.0)), 0, full.width - size.width);
      const int y = std::clamp(static_cast<int>(std::lround(centre.y() - size.height / 2.0)), 0, full.height - size.height);
      drawn = drawn(cv::Rect(x, y, size.width, size.height)).clone();
    }
    writer.Write(drawn);
  }
  writer.Close();
  return frames;
}

}  // namespace skjump
