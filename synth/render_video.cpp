#include "synth/render_video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <fcntl.h>
#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "synth/render_athlete.h"
#include "synth/render_camera.h"
#include "synth/render_noise.h"
#include "synth/render_raster.h"
#include "synth/render_scene.h"
#include "vision/h264_encoder.h"

namespace skjump {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// OpenCV's FFmpeg writer prints a warning on stderr when MJPEG goes into MP4 (the mp4 muxer
// knows no 'MJPG' tag and stores it under 'mp4v'; ffprobe and OpenCV still decode it as mjpeg).
// The warning is harmless and would only confuse users, so stderr is muted while opening.
bool OpenWriter(cv::VideoWriter& writer, const std::filesystem::path& path, const std::string& codec, double fps,
                cv::Size size) {
  const int fourcc = cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]);
  if (codec != "MJPG") return writer.open(path.string(), cv::CAP_FFMPEG, fourcc, fps, size, true);
  std::fflush(stderr);
  const int saved = ::dup(2), null = ::open("/dev/null", O_WRONLY);
  if (saved >= 0 && null >= 0) ::dup2(null, 2);
  const bool ok = writer.open(path.string(), cv::CAP_FFMPEG, fourcc, fps, size, true);
  std::fflush(stderr);
  if (saved >= 0 && null >= 0) ::dup2(saved, 2);
  if (saved >= 0) ::close(saved);
  if (null >= 0) ::close(null);
  return ok;
}

}  // namespace

struct FrameRenderer::Impl {
  CameraModel camera;
  RenderOptions options;
  SceneLayers layers;
  cv::Mat with_barrier;  // CV_32FC3: the background with the barrier already over it

  std::vector<Polygon> ProjectedShapes(const BodyPose& pose, std::vector<cv::Vec3b>* colours) const {
    const std::vector<AthleteShape> shapes =
        AthleteShapes(pose, options.markers ? options.marker_radius : 0, options.style.look, options.style.markers);
    std::vector<Polygon> out;
    out.reserve(shapes.size());
    if (colours) colours->clear();
    for (const auto& shape : shapes) {
      out.push_back(ProjectPolygon(camera, shape.world, TowardsCamera(camera, options.plane_offset)));
      if (colours) colours->push_back(shape.colour);
    }
    return out;
  }

  // The athlete averaged over the given instants, composited into a float image.
  cv::Mat Render(const std::vector<BodyPose>& poses, uint64_t noise_stream, bool noise, int frame_index = -1) const {
    std::vector<std::vector<Polygon>> projected;
    std::vector<cv::Vec3b> colours;
    std::vector<Polygon> all;
    for (const auto& pose : poses) {
      projected.push_back(ProjectedShapes(pose, &colours));
      all.insert(all.end(), projected.back().begin(), projected.back().end());
    }
    cv::Mat image = with_barrier.clone();
    const cv::Rect roi = PixelBounds(all, 2) & cv::Rect(0, 0, camera.width, camera.height);
    if (!roi.empty()) {
      SampleCanvas canvas(roi, kSupersampling);
      cv::Mat premultiplied, alpha;
      for (const auto& polygons : projected) {
        canvas.Clear();
        for (size_t i = 0; i < polygons.size(); ++i) canvas.Fill(polygons[i], colours[i]);
        canvas.Accumulate(premultiplied, alpha, 1.0f / static_cast<float>(projected.size()));
      }
      cv::Mat region = layers.background(roi).clone();
      CompositeOver(region, premultiplied, alpha);
      CompositeOver(region, layers.barrier_colour(roi), layers.barrier_alpha(roi));
      region.copyTo(image(roi));
    }
    if (frame_index >= 0) ApplyLightAndShake(image, frame_index);
    if (noise && options.noise_sigma > 0)
      AddGaussianNoise(image, options.noise_sigma, SplitMix64(options.seed ^ SplitMix64(noise_stream)));
    return image;
  }

  void ApplyLightAndShake(cv::Mat& image, int frame_index) const {
    const double fps = options.fps > 0 ? options.fps : 240;
    const double duration = options.clip_frames > 0 ? options.clip_frames / fps : 1.0;
    const double gain = options.style.LightGain(frame_index / fps, duration, options.exposure_s);
    if (gain != 1.0) image *= gain;
    const Eigen::Vector2d d = options.style.Shake(frame_index, fps);
    if (d.isZero()) return;
    // Output pixel p shows the scene at p - d: a point's pixel moves by +d. Bilinear
    // interpolation keeps a blob's centroid moved by exactly d.
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, d.x(), 0, 1, d.y());
    cv::Mat moved;
    cv::warpAffine(image, moved, shift, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    image = moved;
  }

  float BarrierAlpha(const Eigen::Vector2d& pixel) const {
    const int x0 = static_cast<int>(std::floor(pixel.x())), y0 = static_cast<int>(std::floor(pixel.y()));
    float a = 0;
    for (int y = y0; y <= y0 + 1; ++y)
      for (int x = x0; x <= x0 + 1; ++x)
        if (x >= 0 && y >= 0 && x < camera.width && y < camera.height) a = std::max(a, layers.barrier_alpha.at<float>(y, x));
    return a;
  }
};

FrameRenderer::FrameRenderer(const CameraModel& camera, const InrunProfile& hill, const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (camera.width != options.width || camera.height != options.height)
    throw std::invalid_argument("FrameRenderer: the render options' image size differs from the camera's");
  impl_->camera = camera;
  impl_->options = options;
  SceneOptions scene;
  scene.barrier = options.barrier;
  scene.barrier_height = options.barrier_height;
  scene.barrier_z = options.barrier_z;
  scene.style = options.style;
  impl_->layers = RenderScene(camera, hill, scene);
  impl_->with_barrier = impl_->layers.background.clone();
  CompositeOver(impl_->with_barrier, impl_->layers.barrier_colour, impl_->layers.barrier_alpha);
}

FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;

cv::Mat FrameRenderer::RenderSharp(const BodyPose& pose) const {
  cv::Mat out;
  impl_->Render({pose}, 0, false).convertTo(out, CV_8UC3);
  return out;
}

cv::Mat FrameRenderer::RenderFrame(const PoseFunction& pose, double t, int frame_index) const {
  const RenderOptions& o = impl_->options;
  std::vector<BodyPose> poses;
  if (o.exposure_s > 0) {
    int n = o.blur_samples;
    if (n <= 0) {  // about one sub-frame per 0.5 px of motion
      const BodyPose a = pose(t - 0.5 * o.exposure_s), b = pose(t + 0.5 * o.exposure_s);
      double moved = 0;
      for (size_t i = 0; i < a.landmarks.size(); ++i)
        moved = std::max(moved, (Project(a.landmarks[i]) - Project(b.landmarks[i])).norm());
      n = std::clamp(static_cast<int>(std::ceil(moved / 0.5)), 2, 16);
    }
    for (int k = 0; k < n; ++k) poses.push_back(pose(t + o.exposure_s * ((k + 0.5) / n - 0.5)));
  } else {
    poses.push_back(pose(t));
  }
  cv::Mat out;
  impl_->Render(poses, static_cast<uint64_t>(frame_index) + 1, true, frame_index).convertTo(out, CV_8UC3);
  return out;
}

cv::Mat FrameRenderer::Background() const {
  cv::Mat out;
  impl_->with_barrier.convertTo(out, CV_8UC3);
  return out;
}

bool FrameRenderer::LandmarkVisible(const Eigen::Vector2d& world, double margin_px) const {
  const Eigen::Vector2d p = Project(world);
  const int w = impl_->camera.width, h = impl_->camera.height;
  if (margin_px < 0) margin_px = MarkerRadiusPx(world) + 1;
  if (margin_px == 0) {
    if (!(p.x() >= -0.5 && p.y() >= -0.5 && p.x() < w - 0.5 && p.y() < h - 0.5)) return false;
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    return impl_->layers.barrier_alpha.at<float>(std::min(y, h - 1), std::min(x, w - 1)) < 0.5f;
  }
  if (p.x() - margin_px < 0 || p.y() - margin_px < 0 || p.x() + margin_px > w - 1 || p.y() + margin_px > h - 1)
    return false;
  for (int k = 0; k <= 32; ++k) {
    const double phi = 2 * M_PI * k / 32;
    const Eigen::Vector2d q = k == 32 ? p : Eigen::Vector2d(p + margin_px * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
    if (impl_->BarrierAlpha(q) > 0.0f) return false;
  }
  return true;
}

std::array<bool, 7> FrameRenderer::VisibleLandmarks(const BodyPose& pose, double margin_px) const {
  std::array<bool, 7> visible{};
  for (size_t i = 0; i < visible.size(); ++i) visible[i] = LandmarkVisible(pose.landmarks[i], margin_px);
  return visible;
}

Eigen::Vector2d FrameRenderer::ShakeOffset(int frame_index) const {
  return impl_->options.style.Shake(frame_index, impl_->options.fps > 0 ? impl_->options.fps : 240);
}

Eigen::Vector2d FrameRenderer::Project(const Eigen::Vector2d& world) const {
  return ProjectAthletePoint(impl_->camera, world, impl_->options.plane_offset);
}

double FrameRenderer::MarkerRadiusPx(const Eigen::Vector2d& world) const {
  return (Project(world + Eigen::Vector2d(impl_->options.marker_radius, 0)) - Project(world)).norm();
}

const CameraModel& FrameRenderer::camera() const { return impl_->camera; }
const RenderOptions& FrameRenderer::options() const { return impl_->options; }

VideoReport RenderVideo(const PoseFunction& pose, const std::vector<double>& frame_times, const CameraModel& camera,
                        const InrunProfile& hill, const RenderOptions& options, const std::filesystem::path& out,
                        const RenderProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  VideoReport report = RenderVideo(FrameRenderer(camera, hill, options), pose, frame_times, out, progress);
  report.total_seconds = Seconds(start);
  return report;
}

VideoReport RenderVideo(const FrameRenderer& renderer, const PoseFunction& pose, const std::vector<double>& frame_times,
                        const std::filesystem::path& out, const RenderProgress& progress) {
  const RenderOptions& options = renderer.options();
  const CameraModel& camera = renderer.camera();
  if (frame_times.empty()) throw std::invalid_argument("RenderVideo: no frames to render");
  double render_seconds = 0;
  VideoReport report = WriteVideoFrames(
      [&](int i) {
        const auto t0 = std::chrono::steady_clock::now();
        cv::Mat frame = renderer.RenderFrame(pose, frame_times[i], i);
        render_seconds += Seconds(t0);
        return frame;
      },
      static_cast<int>(frame_times.size()), options.fps, cv::Size(camera.width, camera.height), options.fourcc,
      options.crf, out, progress);
  report.render_seconds = render_seconds;
  return report;
}

VideoReport WriteVideoFrames(const std::function<cv::Mat(int index)>& frame, int count, double fps, cv::Size size,
                             const std::string& fourcc, int crf, const std::filesystem::path& out,
                             const RenderProgress& progress) {
  if (count <= 0) throw std::invalid_argument("RenderVideo: no frames to render");
  if (!(fps > 0)) throw std::invalid_argument("RenderVideo: fps must be positive");
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path tmp =
      out.parent_path() / (std::string(".").append(out.stem().string()) + ".tmp-" + std::to_string(::getpid()) + ".mp4");
  VideoReport report;
  cv::VideoWriter writer;
  std::unique_ptr<H264Encoder> h264;
  if (fourcc == "h264") {
    h264 = std::make_unique<H264Encoder>(tmp, fps, size, "veryfast", crf);
    report.codec = "h264 crf " + std::to_string(crf);
  } else {
    const std::vector<std::string> codecs =
        fourcc.empty() ? std::vector<std::string>{"MJPG", "avc1", "mp4v"} : std::vector<std::string>{fourcc};
    for (const std::string& codec : codecs) {
      if (codec.size() != 4) throw std::invalid_argument("RenderVideo: a fourcc has 4 characters, not '" + codec + "'");
      if (OpenWriter(writer, tmp, codec, fps, size)) {
        report.codec = codec;
        break;
      }
    }
    if (!writer.isOpened())
      throw std::runtime_error("RenderVideo: OpenCV's FFmpeg backend cannot encode " +
                               (fourcc.empty() ? std::string("MJPEG, H.264 or MPEG-4") : fourcc) + " here");
  }
  try {
    for (int i = 0; i < count; ++i) {
      const cv::Mat image = frame(i);
      if (h264) h264->Write(image);
      else writer.write(image);
      if (progress) progress(i + 1, count);
    }
    if (h264) h264->Close();
    else writer.release();
    cv::VideoCapture check(tmp.string(), cv::CAP_FFMPEG);
    const double frames = check.get(cv::CAP_PROP_FRAME_COUNT), written_fps = check.get(cv::CAP_PROP_FPS);
    if (!check.isOpened() || std::lround(frames) != count || std::abs(written_fps - fps) > 1e-3 * fps)
      throw std::runtime_error("RenderVideo: the written video does not decode with " + std::to_string(count) +
                               " frames at the requested fps (got " + std::to_string(frames) + " frames, " +
                               std::to_string(written_fps) + " fps)");
    report.frames = count;
    std::filesystem::rename(tmp, out);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  report.total_seconds = Seconds(start);
  return report;
}

VideoReport WriteGreyCameraFile(const std::function<cv::Mat(int index)>& frame, int count, const CameraFileSpec& spec,
                                const std::filesystem::path& stem, const RenderProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const int bits = CameraFileBits(spec.format);
  WriteCameraFile(
      [&](int n) {
        cv::Mat grey;
        cv::cvtColor(frame(n), grey, cv::COLOR_BGR2GRAY);
        if (progress) progress(n + 1, count);
        return Widen8Bit(grey, bits);
      },
      count, spec, stem);
  VideoReport report;
  report.codec = spec.format;
  report.frames = count;
  report.total_seconds = report.render_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace skjump
