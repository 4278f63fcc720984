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
  // Static edges behind the athlete (part of the empty scene, passed over, never in front):
  // a striped banner of vertical dark and bright bands over [stripes_start_u, stripes_end_u),
  // and a dark table block below table_top whose end (a hard corner) is at table_end_u.
  double stripes_start_u = 0, stripes_end_u = 0;  // no banner when equal
  double stripe_width = 5;       // px at 640 px width, one band
  double table_top = 1e9, table_end_u = -1e9;     // no table by default
  // The markers' look: a bright disc in a dark ring, a white disc alone, black-white concentric
  // rings, or a bright tape band across the limb at the joint.
  enum class MarkerStyle { kDisc, kWhite, kRings, kTape } marker_style = MarkerStyle::kDisc;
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
  static thread_local std::array<double, 5> cached_edges{};
  const std::array<double, 5> edges{o.stripes_start_u, o.stripes_end_u, o.stripe_width, o.table_top, o.table_end_u};
  if (cached.rows != o.height * f || cached.cols != o.width * f || cached_edges != edges) {
    cached_edges = edges;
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
    const double band = o.stripe_width * s;
    for (int k = 0; o.stripes_start_u + k * band < o.stripes_end_u; k += 2) {
      const double u0 = o.stripes_start_u + k * band, u1 = std::min(o.stripes_end_u, u0 + band);
      cv::rectangle(cached, cv::Point(int(std::lround((u0 + 0.5) * f)), 0), cv::Point(int(std::lround((u1 + 0.5) * f)) - 1, cached.rows - 1),
                    cv::Scalar(25, 25, 25), cv::FILLED);
      if (u1 + band <= o.stripes_end_u)
        cv::rectangle(cached, cv::Point(int(std::lround((u1 + 0.5) * f)), 0),
                      cv::Point(int(std::lround((u1 + band + 0.5) * f)) - 1, cached.rows - 1), cv::Scalar(235, 235, 235), cv::FILLED);
    }
    if (o.table_end_u > 0 && o.table_top < o.height) {
      const int top = static_cast<int>(std::lround((o.table_top + 0.5) * f));
      const int end = std::min(cached.cols, static_cast<int>(std::lround((o.table_end_u + 0.5) * f)));
      cv::rectangle(cached, cv::Point(0, top), cv::Point(end - 1, cached.rows - 1), cv::Scalar(20, 20, 20), cv::FILLED);
      cv::rectangle(cached, cv::Point(0, top), cv::Point(end - 1, top + 2 * f - 1), cv::Scalar(240, 240, 240), cv::FILLED);  // lit lip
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
    using Style = SceneOptions::MarkerStyle;
    const double r = 2.7 * s;
    auto disc = [&](const Eigen::Vector2d& c, double radius, double grey) {
      cv::circle(hi, Fixed(c, f), int(std::lround(radius * f * 16)), cv::Scalar(grey, grey, grey), cv::FILLED, cv::LINE_AA, 4);
    };
    for (size_t k = 0; k < p.size(); ++k) {
      const Eigen::Vector2d& point = p[k];
      if (o.marker_style == Style::kDisc) {
        disc(point, 1.7 * r, 15);
        disc(point, r, 250);
      } else if (o.marker_style == Style::kWhite) {
        disc(point, r, 250);
      } else if (o.marker_style == Style::kRings) {
        for (int ring = 0; ring < 4; ++ring) disc(point, 1.8 * r * (1 - 0.2 * ring), ring % 2 ? 250 : 15);
      } else {
        // Across the limb (the segment towards the next landmark up the chain, or the ski).
        const Eigen::Vector2d along = (k == 0 ? p[0] - p[1] : k <= 3 ? p[k - 1] - p[k] : p[5] - p[6]).normalized();
        const Eigen::Vector2d across(-along.y(), along.x());
        std::vector<cv::Point> band;
        for (const auto& [sa, sb] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
          band.push_back(Fixed(point + sa * 0.35 * r * along + sb * 1.3 * r * across, f));
        cv::fillConvexPoly(hi, band, cv::Scalar(250, 250, 250), cv::LINE_AA, 4);
      }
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
