#include "synth/render_calibration_clip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "synth/render_noise.h"
#include "synth/render_raster.h"
#include "synth/render_scene.h"

namespace skjump {
namespace {

constexpr int kStillSupersampling = 16;  // as calib.png: 4x4 biases tag corners by up to 0.1 px
constexpr int kMovingSupersampling = 4;

Eigen::Matrix3d Tilt(double yaw_deg, double pitch_deg) {
  return (Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// A pose tilted about the frame's centre `centre` (world, m) from facing the camera (`facing`).
CalibClipPose PoseAt(const Eigen::Vector3d& centre, double size, double yaw_deg, double pitch_deg, const Eigen::Matrix3d& facing) {
  CalibClipPose pose;
  pose.yaw_deg = yaw_deg;
  pose.pitch_deg = pitch_deg;
  pose.facing = facing;
  pose.rotation = facing * Tilt(yaw_deg, pitch_deg);
  pose.origin = centre - pose.rotation * Eigen::Vector3d(0.5 * size, 0.5 * size, 0);
  return pose;
}

Eigen::Vector3d CentreOf(const CalibClipPose& pose, double size) {
  return pose.origin + pose.rotation * Eigen::Vector3d(0.5 * size, 0.5 * size, 0);
}

// The pose `f` (0..1, smoothed) of the way from a to b.
CalibClipPose Between(const CalibClipPose& a, const CalibClipPose& b, double f, double size) {
  const double s = f * f * (3 - 2 * f);
  return PoseAt(CentreOf(a, size) + s * (CentreOf(b, size) - CentreOf(a, size)), size,
                a.yaw_deg + s * (b.yaw_deg - a.yaw_deg), a.pitch_deg + s * (b.pitch_deg - a.pitch_deg), a.facing);
}

bool OutlineInside(const CameraModel& camera, const CalibClipPose& pose, const CalibrationTargetOptions& target, double margin) {
  for (const auto& p : CalibrationTargetOutline(CameraInFrameCoordinates(camera, pose.rotation, pose.origin), target))
    if (!(p.x() >= margin && p.y() >= margin && p.x() <= camera.width - 1 - margin && p.y() <= camera.height - 1 - margin))
      return false;
  return true;
}

// The frame averaged over `poses` drawn over the scene (premultiplied float image, no noise).
cv::Mat DrawFrame(const CameraModel& camera, const SceneLayers& layers, const std::vector<CalibClipPose>& poses,
                  const CalibrationTargetOptions& target, int supersampling) {
  std::vector<CameraModel> cameras;
  std::vector<Polygon> outlines;
  for (const auto& pose : poses) {
    cameras.push_back(CameraInFrameCoordinates(camera, pose.rotation, pose.origin));
    outlines.push_back(CalibrationTargetOutline(cameras.back(), target));
  }
  cv::Mat image = layers.background.clone();
  const cv::Rect roi = PixelBounds(outlines, 3) & cv::Rect(0, 0, camera.width, camera.height);
  if (roi.empty()) return image;
  SampleCanvas canvas(roi, supersampling);
  cv::Mat premultiplied, alpha;
  for (const auto& frame_camera : cameras) {
    canvas.Clear();
    DrawCalibrationTarget(canvas, frame_camera, target);
    canvas.Accumulate(premultiplied, alpha, 1.0f / static_cast<float>(cameras.size()));
  }
  cv::Mat region = image(roi);
  CompositeOver(region, premultiplied, alpha);
  return image;
}

Json Matrix(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

}  // namespace

std::vector<CalibClipPose> DefaultCalibClipPoses(const CameraModel& camera, const InrunProfile& hill,
                                                 const CalibrationTargetOptions& target, const RenderOptions& render,
                                                 const CalibrationTargetLayout& placed) {
  const double size = target.frame_size;
  // Centre X (m), height above the automatic placement (m), offset off the plane (m), yaw, pitch (deg):
  // along the in-run, high up, the placed pose, past the edge tilted both ways.
  struct Stop { double x, lift, z, yaw, pitch; };
  const Stop stops[] = {{-6.3, 0.0, 0.04, 0, 0}, {-4.6, 1.1, -0.03, -30, 10}, {0, 0, 0, 0, 0},
                        {1.8, 0.3, -0.05, 30, 0}, {5.0, -1.2, 0.06, 0, -25}};
  std::vector<CalibClipPose> poses;
  for (const Stop& stop : stops) {
    if (stop.x == 0 && stop.lift == 0) {
      CalibClipPose pose;
      pose.origin = Eigen::Vector3d(placed.corners_world[0].x(), placed.corners_world[0].y(), 0);
      pose.facing = pose.rotation = FrameFacing(camera);  // as calib.png's frame
      pose.placed = true;
      poses.push_back(pose);
      continue;
    }
    CalibrationTargetOptions at = target;
    at.bottom_left_x = stop.x - 0.5 * size;
    const CalibrationTargetLayout layout = CalibrationTargetPlacement(camera, hill, at, render);
    // Lowered (never below the automatic height) until the plates are in the picture.
    CalibClipPose pose;
    // Past the edge the frame may be held below the edge's height, above the landing slope.
    double floor = layout.corners_world[0].y() + 0.5 * size;
    if (stop.lift < 0) {
      double ground = -1e9;
      for (double x = stop.x - size; x <= stop.x + size; x += 0.05) ground = std::max(ground, LandingSlopeY(std::max(0.0, x)));
      floor = std::min(floor, ground + 0.5 * size + 0.5 + at.clearance);
    }
    for (double lift = stop.lift;; lift -= 0.1) {
      pose = PoseAt({stop.x, std::max(floor, layout.corners_world[0].y() + 0.5 * size + lift), stop.z}, size, stop.yaw, stop.pitch,
                    FrameFacing(camera));
      if (lift <= -10 || OutlineInside(camera, pose, target, 4)) break;
    }
    if (OutlineInside(camera, pose, target, 4)) poses.push_back(pose);
  }
  return poses;
}

CalibClipTruth RenderCalibrationClip(const CameraModel& camera, const InrunProfile& hill, const CalibrationTargetOptions& target,
                                     const RenderOptions& render, std::vector<CalibClipPose> poses,
                                     const CalibClipOptions& clip, const std::filesystem::path& out) {
  if (poses.empty()) throw std::invalid_argument("calibration clip: no poses");
  const int hold = std::max(1, static_cast<int>(std::lround(clip.hold_s * clip.fps)));
  const int move = std::max(0, static_cast<int>(std::lround(clip.move_s * clip.fps)));
  const int n = static_cast<int>(poses.size()) * hold + (static_cast<int>(poses.size()) - 1) * move;
  for (size_t k = 0; k < poses.size(); ++k) {
    poses[k].first_frame = static_cast<int>(k) * (hold + move);
    poses[k].last_frame = poses[k].first_frame + hold - 1;
  }
  SceneOptions scene;
  scene.barrier = render.barrier;
  scene.barrier_height = render.barrier_height;
  scene.barrier_z = render.barrier_z;
  const SceneLayers layers = RenderScene(camera, hill, scene);
  auto noisy = [&](const cv::Mat& image, int index) {
    cv::Mat copy = image.clone();
    if (render.noise_sigma > 0)
      AddGaussianNoise(copy, render.noise_sigma, SplitMix64(render.seed ^ 0xC11FC11FULL ^ SplitMix64(index + 1)));
    cv::Mat frame;
    copy.convertTo(frame, CV_8UC3);
    return frame;
  };
  std::vector<cv::Mat> still(poses.size());  // each pose's noise-free image with the barrier, drawn once
  for (size_t k = 0; k < poses.size(); ++k) {
    still[k] = DrawFrame(camera, layers, {poses[k]}, target, kStillSupersampling);
    CompositeOver(still[k], layers.barrier_colour, layers.barrier_alpha);
  }
  const double size = target.frame_size;
  auto frame_of = [&](int i) {
    const int k = i / (hold + move), j = i % (hold + move);
    if (j < hold) return noisy(still[k], i);
    // Carried: the pose averaged over the exposure (motion blur), about one sample per 0.5 px.
    const double f = (j - hold + 0.5) / move, df = clip.exposure_s * clip.fps / move;
    const CalibClipPose a = Between(poses[k], poses[k + 1], std::max(0.0, f - 0.5 * df), size);
    const CalibClipPose b = Between(poses[k], poses[k + 1], std::min(1.0, f + 0.5 * df), size);
    const Eigen::Vector2d pa = camera.Project(CentreOf(a, size)), pb = camera.Project(CentreOf(b, size));
    const int samples = std::clamp(static_cast<int>(std::ceil((pa - pb).norm() / 0.5)), 2, 12);
    std::vector<CalibClipPose> blur;
    for (int s = 0; s < samples; ++s)
      blur.push_back(Between(poses[k], poses[k + 1], std::clamp(f + df * ((s + 0.5) / samples - 0.5), 0.0, 1.0), size));
    cv::Mat image = DrawFrame(camera, layers, blur, target, kMovingSupersampling);
    CompositeOver(image, layers.barrier_colour, layers.barrier_alpha);
    return noisy(image, i);
  };
  CameraFileSpec spec;
  spec.format = clip.format;
  spec.fps = clip.fps;
  const VideoReport video = clip.format == "mp4"
                                ? WriteVideoFrames(frame_of, n, clip.fps, cv::Size(camera.width, camera.height), render.fourcc, render.crf, out)
                                : WriteGreyCameraFile(frame_of, n, spec, out);
  CalibClipTruth truth;
  if (clip.format != "mp4") truth.video = CameraFileVideoPath(out.filename(), clip.format).string();
  truth.poses = poses;
  truth.frames = video.frames;
  truth.fps = clip.fps;
  truth.codec = video.codec;
  return truth;
}

Json CalibClipTruth::ToJson(const CameraModel& camera, const CalibrationTargetOptions& target) const {
  Json list = Json::array();
  for (size_t k = 0; k < poses.size(); ++k) {
    const CalibClipPose& p = poses[k];
    Json centres = Json::array();
    for (double y : {0.0, 1.0})
      for (double x : y == 0 ? std::vector<double>{0.0, 1.0} : std::vector<double>{1.0, 0.0}) {
        const Eigen::Vector3d w = p.rotation * Eigen::Vector3d(x * target.frame_size, y * target.frame_size, 0) + p.origin;
        centres.push_back({w.x(), w.y(), w.z()});
      }
    list.push_back({{"index", k}, {"first_frame", p.first_frame}, {"last_frame", p.last_frame}, {"placed", p.placed},
                    {"yaw_deg", p.yaw_deg}, {"pitch_deg", p.pitch_deg}, {"rotation", Matrix(p.rotation)},
                    {"origin_m", {p.origin.x(), p.origin.y(), p.origin.z()}}, {"tag_centres_m", centres}});
  }
  return {{"video", video}, {"fps", fps},          {"frames", frames},
          {"codec", codec},             {"camera", camera.ToJson()}, {"frame_size", target.frame_size},
          {"tag_size", target.tag_size}, {"poses", list}};
}

}  // namespace skjump
