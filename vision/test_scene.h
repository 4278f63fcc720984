#pragma once
// A small synthetic scene for the vision tests (header only, used by *_test.cpp and bench/):
// an articulated stick athlete (thick limbs, optional marker discs at the seven landmarks)
// sliding across a textured background with a static "barrier" band, rendered with 4x4
// supersampling so that every drawn shape sits at its exact sub-pixel position.
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

namespace skjump::testing {

struct SceneOptions {
  int width = 640, height = 480;
  bool markers = true;
  double noise = 2.0;            // grey levels
  double speed = 5.0;            // px per frame at 640 px width (scaled with the width)
  bool barrier = false;          // a static band hiding the lower part of the image
  double barrier_top = 0;        // v of the barrier's upper edge (px), when barrier
  double barrier_end_u = 1e9;    // the barrier stops at this u (like the in-run's end)
  double barrier_start_u = -1e9; // ... and starts at this u (points pass behind it and come out)
  double rise = 0.8;             // px per frame upwards at 640 px width
  uint32_t seed = 7;
  int supersample = 4;           // drawing resolution factor (shapes are placed to 1/16 px either way)
};

// The seven landmarks (kLandmarkNames order) of frame n in pixels.
inline std::array<Eigen::Vector2d, 7> ScenePose(const SceneOptions& o, int n) {
  const double s = o.width / 640.0;
  const Eigen::Vector2d base(80 * s + o.speed * s * n, 300 * s - o.rise * s * n);  // ankle
  const double knee_angle = 0.9 + 0.012 * n;   // rad, the leg extends slowly
  const double trunk = 0.35 + 0.004 * n;
  const double L = 26 * s;  // thigh/shank length in px
  std::array<Eigen::Vector2d, 7> p;
  p[3] = base;                                                                        // ankle
  p[2] = base + L * Eigen::Vector2d(std::cos(1.2), -std::sin(1.2));                   // knee
  p[1] = p[2] + L * Eigen::Vector2d(-std::cos(knee_angle - 0.3), -std::sin(knee_angle - 0.3));  // hip
  p[0] = p[1] + 30 * s * Eigen::Vector2d(std::cos(trunk), -std::sin(trunk));          // shoulder
  p[4] = base + 13 * s * Eigen::Vector2d(1, 0.05);                                    // toe
  p[5] = p[4] + 80 * s * Eigen::Vector2d(std::cos(0.08 + 0.002 * n), std::sin(0.08 + 0.002 * n));  // ski tip
  p[6] = p[4] - 60 * s * Eigen::Vector2d(std::cos(0.08 + 0.002 * n), std::sin(0.08 + 0.002 * n));  // ski tail
  return p;
}

inline cv::Point Fixed(const Eigen::Vector2d& p, int factor) {
  // Low-res pixel centre u maps to high-res (u + 0.5) * factor - 0.5; drawing uses 4 fraction bits.
  return cv::Point(static_cast<int>(std::lround(((p.x() + 0.5) * factor - 0.5) * 16)),
                   static_cast<int>(std::lround(((p.y() + 0.5) * factor - 0.5) * 16)));
}

// Frame n, BGR.
inline cv::Mat SceneFrame(const SceneOptions& o, int n) {
  const int f = o.supersample;
  const double s = o.width / 640.0;
  // Background (static, drawn once per size): a smooth gradient with static blobs for texture.
  static thread_local cv::Mat cached;
  if (cached.rows != o.height * f || cached.cols != o.width * f) {
    cv::Mat gradient(o.height, o.width, CV_8UC3);
    for (int y = 0; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x)
        gradient.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(150 + 60.0 * y / o.height),
                                                 static_cast<uchar>(170 + 40.0 * x / o.width), 160);
    cv::resize(gradient, cached, cv::Size(o.width * f, o.height * f), 0, 0, cv::INTER_LINEAR);
    std::mt19937 layout(3);
    for (int i = 0; i < 40; ++i) {
      const Eigen::Vector2d c(layout() % o.width, layout() % o.height);
      cv::circle(cached, Fixed(c, f), static_cast<int>((3 + layout() % 6) * s * f * 16), cv::Scalar(120, 140, 130),
                 cv::FILLED, cv::LINE_AA, 4);
    }
  }
  cv::Mat hi = cached.clone();
  const auto p = ScenePose(o, n);
  const cv::Scalar limb(60, 40, 90), ski(30, 30, 200);
  auto line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width, const cv::Scalar& colour) {
    cv::line(hi, Fixed(a, f), Fixed(b, f), colour, std::max(1, int(std::lround(width * s * f))), cv::LINE_AA, 4);
  };
  line(p[6], p[5], 3, ski);
  line(p[0], p[1], 9, limb);
  line(p[1], p[2], 7, limb);
  line(p[2], p[3], 6, limb);
  line(p[3], p[4], 5, limb);
  cv::circle(hi, Fixed(p[0] + Eigen::Vector2d(4, -8) * s, f), int(6 * s * f * 16), limb, cv::FILLED, cv::LINE_AA, 4);
  if (o.markers) {
    const double r = 2.7 * s;
    for (const auto& point : p) {
      cv::circle(hi, Fixed(point, f), int(std::lround(1.7 * r * f * 16)), cv::Scalar(15, 15, 15), cv::FILLED, cv::LINE_AA, 4);
      cv::circle(hi, Fixed(point, f), int(std::lround(r * f * 16)), cv::Scalar(250, 250, 250), cv::FILLED, cv::LINE_AA, 4);
    }
  }
  if (o.barrier) {
    const int top = static_cast<int>(std::lround((o.barrier_top + 0.5) * f));
    const int end = static_cast<int>(std::lround((o.barrier_end_u + 0.5) * f));
    const int start = std::max(0, static_cast<int>(std::lround((std::max(o.barrier_start_u, -1.0) + 0.5) * f)));
    cv::rectangle(hi, cv::Point(start, top), cv::Point(std::min(end, hi.cols) - 1, hi.rows - 1), cv::Scalar(40, 120, 200), cv::FILLED);
  }
  cv::Mat frame;
  cv::resize(hi, frame, cv::Size(o.width, o.height), 0, 0, cv::INTER_AREA);
  if (o.noise > 0) {
    cv::Mat noise(frame.size(), CV_32FC3);
    cv::theRNG().state = o.seed * 1000003ull + n;
    cv::randn(noise, 0, o.noise);
    cv::Mat f32;
    frame.convertTo(f32, CV_32FC3);
    f32 += noise;
    f32.convertTo(frame, CV_8UC3);
  }
  return frame;
}

}  // namespace skjump::testing
