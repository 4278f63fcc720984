#pragma once
// The synthetic video: the static scene (sky, snow, in-run, take-off edge, landing slope, the
// 20 cm side barrier) and the athlete drawn as filled limbs with optional joint markers, seen by
// a CameraModel, with motion blur and sensor noise, encoded as video.mp4.
//
// Geometric faithfulness is the point: every polygon vertex is projected with
// CameraModel::Project (edges densified, so radial distortion bends them) and filled with 4x4
// supersampling at exact sample positions, so a marker's rendered centroid is its projected
// landmark (measured in render_video_test.cpp). Pixel centres are at integer coordinates.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/camera_model.h"
#include "core/inrun_profile.h"
#include "synth/body_pose.h"
#include "synth/scene_style.h"
#include "vision/camera_file_writer.h"

namespace skjump {

struct RenderOptions {
  int width = 640, height = 480;  // px; must equal the camera's image size
  double fps = 240;               // frames per second written into the video
  double noise_sigma = 2.0;       // grey levels, Gaussian sensor noise per pixel and channel (0 = off)
  double exposure_s = 1.0 / 1000; // s, shutter open time centred on the frame time (0 = no motion blur)
  int blur_samples = 0;           // sub-frames averaged over the exposure; 0 = automatic (about
                                  // one per 0.5 px of landmark motion, 2..16)
  bool barrier = true;            // the 20 cm side barrier along the in-run, in front of the feet
  double barrier_height = 0.20;   // m above the in-run surface
  double barrier_z = 0.6;         // m, the barrier's plane (nearer the camera than the athlete)
  bool markers = true;            // high-contrast joint markers at the seven landmarks
  double marker_radius = 0.065;   // m, bright disc; the dark ring around it reaches 1.8x this
  double plane_offset = 0;        // m, the athlete's landmarks lie this much nearer the camera (TowardsCamera)
  uint64_t seed = 1;              // noise seed; frame n uses a stream derived from (seed, n)
  // Looks of the scene: clutter, light over the clip, camera shake, athlete colours, marker style
  // (style.markers, drawn when `markers`). Its noise/exposure/fps/size fields are not read (the
  // fields above are).
  SceneStyle style;
  int clip_frames = 0;            // frames of the clip (the light's time scale); 0 = 1 s
  int crf = 28;                   // x264 constant rate factor for fourcc "h264"
  // Video codec (fourcc); "h264" = libx264 at `crf` through vision/h264_encoder.h; empty = automatic: 'MJPG' (MJPEG), else 'avc1' (H.264), else 'mp4v'.
  // MJPEG is the default because it keeps the markers: over 170 frames at 640x480 the decoded
  // marker centroids stayed within 0.22 px of the truth (raw frames 0.20 px, mp4v 0.23 px)
  // against 0.37 px for OpenCV's H.264 (its FFmpeg writer fixes libx264 at crf 23), at about
  // 22 kB per 640x480 frame. render_video_test.cpp measures all three.
  std::string fourcc;
};

// Video container/codec result of RenderVideo.
struct VideoReport {
  std::string codec;         // fourcc actually used: "MJPG", "avc1" (H.264) or "mp4v" (MPEG-4 part 2)
  int frames = 0;
  double render_seconds = 0;  // drawing time (without encoding)
  double total_seconds = 0;   // drawing + encoding
};

// Called after each frame with (frames done, frames total), e.g. for progress on stderr.
using RenderProgress = std::function<void(int done, int total)>;

// Renders frames of one scene. Construction draws the static scene once (about 0.2 s of CPU at
// 640x480); each frame then redraws only the athlete's neighbourhood (about 5 ms of CPU with
// blur and noise). Thread-compatible (const methods).
class FrameRenderer {
 public:
  FrameRenderer(const CameraModel& camera, const InrunProfile& hill, const RenderOptions& options);
  ~FrameRenderer();
  FrameRenderer(FrameRenderer&&) noexcept;

  // The athlete at one instant: no motion blur, no noise (CV_8UC3, BGR). For tests.
  cv::Mat RenderSharp(const BodyPose& pose) const;
  // Frame `frame_index` at time t: the pose averaged over the exposure [t - e/2, t + e/2], the
  // style's light gain and camera shake of that frame (the whole picture moved by
  // ShakeOffset(frame_index), bilinear), plus the noise stream of (seed, frame_index). CV_8UC3, BGR.
  cv::Mat RenderFrame(const PoseFunction& pose, double t, int frame_index) const;
  // The static scene without the athlete (CV_8UC3, no noise).
  cv::Mat Background() const;

  // True when the landmark at world (x, y) (athlete's plane) can be seen: the disc of radius
  // margin_px around its pixel lies inside the image and clear of the barrier. The default
  // (margin_px < 0) is the marker disc's radius + 1 px, so a visible landmark's marker is whole
  // and its thresholded centroid unbiased (a marker half behind the barrier's end is "hidden").
  // margin_px = 0 tests the point alone.
  bool LandmarkVisible(const Eigen::Vector2d& world, double margin_px = -1) const;
  std::array<bool, 7> VisibleLandmarks(const BodyPose& pose, double margin_px = -1) const;
  // The camera shake of a frame (px): truth pixels of that frame are Project(...) + this.
  Eigen::Vector2d ShakeOffset(int frame_index) const;
  // Pixel of an athlete point (ProjectAthletePoint with the options' plane_offset), without shake.
  Eigen::Vector2d Project(const Eigen::Vector2d& world) const;
  // Marker disc radius in px at a landmark (the dark ring reaches kMarkerRingFactor times it).
  double MarkerRadiusPx(const Eigen::Vector2d& world) const;

  const CameraModel& camera() const;
  const RenderOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Renders frame n at frame_times[n] (trial clock, s) and writes `out` (e.g. DIR/video.mp4) at
// options.fps with OpenCV's FFmpeg backend, codec as options.fourcc says. The file
// is written to a temporary sibling and renamed into place (an existing `out` is replaced).
// Throws std::runtime_error when no codec works or the written file does not decode with the
// expected frame count and fps.
VideoReport RenderVideo(const PoseFunction& pose, const std::vector<double>& frame_times, const CameraModel& camera,
                        const InrunProfile& hill, const RenderOptions& options, const std::filesystem::path& out,
                        const RenderProgress& progress = {});
// The same with a renderer already built (saves drawing the static scene twice).
VideoReport RenderVideo(const FrameRenderer& renderer, const PoseFunction& pose, const std::vector<double>& frame_times,
                        const std::filesystem::path& out, const RenderProgress& progress = {});

// Writes `count` frames (CV_8UC3, BGR, `size`) from `frame(index)` as `out` at `fps` the same way
// (codec `fourcc`, empty = automatic, "h264" = libx264 at `crf`; temporary sibling renamed into
// place; decode check).
VideoReport WriteVideoFrames(const std::function<cv::Mat(int index)>& frame, int count, double fps, cv::Size size,
                             const std::string& fourcc, int crf, const std::filesystem::path& out,
                             const RenderProgress& progress = {});

// Writes the `count` BGR frames as the camera file of `stem` (vision/camera_file_writer.h): in grey
// (a monochrome high-speed camera), widened to the format's bits (docs/camera_files.md).
VideoReport WriteGreyCameraFile(const std::function<cv::Mat(int index)>& frame, int count, const CameraFileSpec& spec,
                                const std::filesystem::path& stem, const RenderProgress& progress = {});

}  // namespace skjump
