#pragma once
// TEST HELPER ONLY (included by calib's *_test.cpp and bench/bench_calib.cpp, not by the library):
// renders the calibration frame's tag36h11 tags as a known CameraModel sees them, area-sampled
// (89 lattice samples per pixel), with optional lens distortion (through the camera model), blur, noise and
// an occluding patch. Truth pixels come from CameraModel::Project of FrameSceneCorner().
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/camera_model.h"
#include "calib/tag_detection.h"


namespace skjump::testing {

struct FrameScene {
  CameraModel camera;
  double tag_size = 0.5, frame_size = 2.0;
  Eigen::Vector2d origin = {-1.0, 0.0};  // world X, Y of tag 0's centre (the frame's bottom-left)
  double rotation_deg = 0;               // frame tilt, counter-clockwise
  std::vector<int> ids = {0, 1, 2, 3};   // tags printed at bottom-left, bottom-right, top-right, top-left
  double blur_sigma = 0, noise_sigma = 0;
  unsigned seed = 1;
  cv::Rect occluder;                     // grey patch painted over the image (empty = none)
};

// World (X, Y) of tag `corner_index`'s corner (0 BL, 1 BR, 2 TR, 3 TL; -1 = its centre) of the
// tag at frame corner `position` (0..3).
inline Eigen::Vector2d FrameSceneCorner(const FrameScene& scene, int position, int corner_index) {
  const double s = scene.frame_size, a = scene.tag_size / 2;
  const Eigen::Vector2d centres[4] = {{0, 0}, {s, 0}, {s, s}, {0, s}};
  const Eigen::Vector2d offsets[4] = {{-a, -a}, {a, -a}, {a, a}, {-a, a}};
  Eigen::Vector2d local = centres[position];
  if (corner_index >= 0) local += offsets[corner_index];
  const double r = scene.rotation_deg * M_PI / 180;
  return scene.origin + Eigen::Vector2d(std::cos(r) * local.x() - std::sin(r) * local.y(),
                                        std::sin(r) * local.x() + std::cos(r) * local.y());
}

inline cv::Mat RenderFrameScene(const FrameScene& scene) {
  const int border = Tag36h11BorderCells();
  std::vector<cv::Mat> bitmaps;
  for (int id : scene.ids) bitmaps.push_back(Tag36h11Bitmap(id));
  const int total = bitmaps.empty() ? 10 : bitmaps[0].cols;
  const double r = scene.rotation_deg * M_PI / 180, c = std::cos(r), s = std::sin(r);
  const double cell = scene.tag_size / border;
  const int width = scene.camera.width, height = scene.camera.height;
  // Frame-local coordinates of the pixel cell corners (u - 0.5, v - 0.5), exact; inside a cell
  // the plane mapping is interpolated bilinearly (smooth to far below 0.001 px).
  std::vector<Eigen::Vector2d> grid((width + 1) * (height + 1));
  for (int v = 0; v <= height; ++v)
    for (int u = 0; u <= width; ++u) {
      const Eigen::Vector3d w = scene.camera.BackProjectToPlane({u - 0.5, v - 0.5}, 0.0);
      const Eigen::Vector2d d(w.x() - scene.origin.x(), w.y() - scene.origin.y());
      grid[v * (width + 1) + u] = Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    }
  const Eigen::Vector2d centres[4] = {{0, 0}, {scene.frame_size, 0}, {scene.frame_size, scene.frame_size}, {0, scene.frame_size}};
  const double half = total / 2.0 * cell;
  auto texture = [&](const Eigen::Vector2d& local) -> float {
    for (size_t t = 0; t < bitmaps.size() && t < 4; ++t) {
      const double cx = (local.x() - centres[t].x()) / cell + total / 2.0;
      const double cy = -(local.y() - centres[t].y()) / cell + total / 2.0;
      if (cx >= 0 && cy >= 0 && cx < total && cy < total)
        return bitmaps[t].at<uint8_t>(static_cast<int>(cy), static_cast<int>(cx)) > 127 ? 230.f : 25.f;
    }
    return 128.f;  // background
  };
  // Samples per pixel on a Fibonacci lattice (89 points, generator 55): every edge direction sees
  // many distinct sample offsets, so edge positions are not quantised the way a regular k x k grid
  // quantises edges parallel to the pixel grid (to 1/2k px).
  const int n_samples = 89, generator = 55;
  cv::Mat image(height, width, CV_32F);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector2d& p00 = grid[v * (width + 1) + u];
      const Eigen::Vector2d& p10 = grid[v * (width + 1) + u + 1];
      const Eigen::Vector2d& p01 = grid[(v + 1) * (width + 1) + u];
      const Eigen::Vector2d& p11 = grid[(v + 1) * (width + 1) + u + 1];
      bool near_tag = false;
      for (const auto& centre : centres)
        for (const auto* p : {&p00, &p10, &p01, &p11})
          if (std::abs(p->x() - centre.x()) < half + 0.05 && std::abs(p->y() - centre.y()) < half + 0.05) near_tag = true;
      if (!near_tag) {
        image.at<float>(v, u) = 128.f;
        continue;
      }
      double sum = 0;
      for (int i = 0; i < n_samples; ++i) {
        const double fx = (i + 0.5) / n_samples;
        const double fy = ((i * generator) % n_samples + 0.5) / n_samples;
        const Eigen::Vector2d local = (1 - fy) * ((1 - fx) * p00 + fx * p10) + fy * ((1 - fx) * p01 + fx * p11);
        sum += texture(local);
      }
      image.at<float>(v, u) = static_cast<float>(sum / n_samples);
    }
  }
  if (scene.blur_sigma > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), scene.blur_sigma);
  if (scene.noise_sigma > 0) {
    cv::Mat noise(image.size(), CV_32F);
    cv::RNG rng(scene.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, scene.noise_sigma);
    image += noise;
  }
  if (!scene.occluder.empty()) image(scene.occluder & cv::Rect(0, 0, image.cols, image.rows)).setTo(128);
  cv::Mat out;
  image.convertTo(out, CV_8U);
  return out;
}

inline FrameScene SceneWith(const CameraModel& camera) {
  FrameScene scene;
  scene.camera = camera;
  return scene;
}

// The study's camera: 640x480, about 10 m from the plane, the 2 m frame about 105 px wide.
inline CameraModel StudyCamera(double k1 = 0) {
  CameraModel camera = CameraModel::LookingAlongMinusZ(525, 525, 640, 480, {-1.0, 1.0, 10.0});
  camera.k1 = k1;
  return camera;
}

}  // namespace skjump::testing
