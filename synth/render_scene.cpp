#include "synth/render_scene.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "synth/render_clutter.h"

namespace skjump {
namespace {

constexpr double kTreeDepth = -30;  // m, plane of the distant tree line (behind the hill)
constexpr double kGroundY = -1.6;   // m, foot of the take-off table's front face

const cv::Vec3b kLandingSnow(236, 238, 240);
const cv::Vec3b kTrees(40, 70, 45);
const cv::Vec3b kWall(95, 110, 125);
const cv::Vec3b kFrontWall(70, 80, 90);
const cv::Vec3b kInrunSnow(245, 240, 232);
const cv::Vec3b kEdgeMarker(30, 30, 210);
const cv::Vec3b kBarrier(170, 100, 35);
const cv::Vec3b kBarrierTop(40, 40, 200);

// A smooth random field of unit standard deviation (deterministic: the scene never changes).
cv::Mat SmoothNoise(cv::Size size, int cell, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat coarse(std::max(2, size.height / cell + 2), std::max(2, size.width / cell + 2), CV_32FC1);
  rng.fill(coarse, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat fine;
  cv::resize(coarse, fine, size, 0, 0, cv::INTER_CUBIC);
  return fine;
}

}  // namespace

double InrunSurfaceY(const InrunProfile& hill, double x) {
  // X decreases monotonically with s: bisection on s.
  double lo = 0, hi = 1;
  while (hill.SurfacePoint(hi).x() > x && hi < 1e4) hi *= 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (hill.SurfacePoint(mid).x() > x ? lo : hi) = mid;
  }
  return hill.SurfacePoint(0.5 * (lo + hi)).y();
}

double LandingSlopeY(double x) {
  x = std::max(0.0, x);
  return kGroundY - 0.10 * x - 0.025 * x * x;  // steepening like a knoll (about 20 deg at 5 m)
}

Polygon BarrierPolygon(const InrunProfile& hill, const SceneOptions& options) {
  Polygon top, bottom;
  for (double s = kInrunDrawnLength; s >= -1e-9; s -= 0.25) {
    const Eigen::Vector2d p = hill.SurfacePoint(std::max(0.0, s));
    top.push_back(p + Eigen::Vector2d(0, options.barrier_height));
    bottom.push_back(p + Eigen::Vector2d(0, -0.05));
  }
  Polygon polygon = top;
  polygon.insert(polygon.end(), bottom.rbegin(), bottom.rend());
  return polygon;
}

SceneLayers RenderScene(const CameraModel& camera, const InrunProfile& hill, const SceneOptions& options,
                        const std::function<void(SampleCanvas&)>& extra) {
  const int w = camera.width, h = camera.height;
  const cv::Rect full(0, 0, w, h);
  SceneLayers layers;

  // Sky: deep blue at the top to pale near the horizon, with soft clouds.
  layers.background.create(h, w, CV_32FC3);
  const cv::Mat clouds = SmoothNoise({w, h}, std::max(8, w / 12), 7);
  for (int y = 0; y < h; ++y) {
    const float f = static_cast<float>(y) / h;
    const cv::Vec3f sky = options.style.custom_sky ? options.style.sky_top * (1 - f) + options.style.sky_bottom * f
                                                   : cv::Vec3f(205, 150, 95) * (1 - f) + cv::Vec3f(240, 222, 200) * f;
    auto* row = layers.background.ptr<cv::Vec3f>(y);
    const auto* c = clouds.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const float cloud = std::clamp(0.6f * (c[x] - 0.3f), 0.0f, 0.8f);
      row[x] = sky * (1 - cloud) + cv::Vec3f(245, 245, 245) * cloud;
    }
  }

  auto fill_world = [&](SampleCanvas& canvas, const Polygon& world, double z, const cv::Vec3b& colour) {
    canvas.Fill(ProjectPolygon(camera, world, z), colour);
  };
  {
    SampleCanvas canvas(full, kSupersampling);
    // Distant tree line: a jagged band far behind the hill.
    Polygon trees;
    cv::RNG rng(11);
    for (double x = -60; x <= 60; x += 1.5) {
      trees.push_back({x, -3.0 + rng.uniform(0.0, 1.2)});
      trees.push_back({x + 0.75, -1.2 + rng.uniform(0.0, 2.5)});
    }
    trees.push_back({60, -80});
    trees.push_back({-60, -80});
    fill_world(canvas, trees, kTreeDepth, kTrees);
    DrawFarClutter(canvas, camera, options.style);

    // Landing slope after the edge, continued flat under the table.
    Polygon landing;
    for (double x = 0; x <= 40; x += 0.5) landing.push_back({x, LandingSlopeY(x)});
    landing.push_back({40, -200});
    landing.push_back({-40, -200});
    landing.push_back({-40, kGroundY});
    fill_world(canvas, landing, 0, kLandingSnow);

    // The in-run: side wall under the surface, front face under the edge, snow band on top.
    Polygon wall, band_top, band_bottom;
    for (double s = kInrunDrawnLength; s >= -1e-9; s -= 0.25) {
      const double si = std::max(0.0, s);
      const Eigen::Vector2d p = hill.SurfacePoint(si);
      wall.push_back(p);
      band_top.push_back(p);
      band_bottom.push_back(p - 0.15 * hill.Normal(si));
    }
    const double x_back = hill.SurfacePoint(kInrunDrawnLength).x();
    wall.push_back({0, kGroundY - 0.3});
    wall.push_back({x_back, kGroundY - 0.3});
    fill_world(canvas, wall, 0, kWall);
    fill_world(canvas, {{-0.25, 0}, {0, 0}, {0, kGroundY - 0.3}, {-0.25, kGroundY - 0.3}}, 0, kFrontWall);
    Polygon band = band_top;
    band.insert(band.end(), band_bottom.rbegin(), band_bottom.rend());
    fill_world(canvas, band, 0, kInrunSnow);
    // The edge marker: a red stripe down the front face starting just under the edge.
    fill_world(canvas, {{-0.06, -0.15}, {0, -0.15}, {0, -0.65}, {-0.06, -0.65}}, 0, kEdgeMarker);
    DrawInrunClutter(canvas, camera, hill, options.style);

    cv::Mat premultiplied, alpha;
    canvas.Accumulate(premultiplied, alpha, 1.0f);
    CompositeOver(layers.background, premultiplied, alpha);
  }
  ApplyShadows(layers.background, camera, hill, options.style);

  // Texture: low-frequency shading and fine grain, strongest on the snow.
  const cv::Mat shading = SmoothNoise({w, h}, std::max(4, w / 40), 21);
  cv::Mat grain(h, w, CV_32FC1);
  cv::RNG(33).fill(grain, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(grain, grain, {0, 0}, 0.8);
  for (int y = 0; y < h; ++y) {
    auto* row = layers.background.ptr<cv::Vec3f>(y);
    const auto* s = shading.ptr<float>(y);
    const auto* g = grain.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const float brightness = (row[x][0] + row[x][1] + row[x][2]) / (3 * 255.0f);
      const float d = brightness * (5.0f * s[x] + 6.0f * g[x]);
      row[x] += cv::Vec3f(d, d, d);
    }
  }

  if (extra) {
    SampleCanvas canvas(full, options.extra_supersampling);
    extra(canvas);
    cv::Mat premultiplied, alpha;
    canvas.Accumulate(premultiplied, alpha, 1.0f);
    CompositeOver(layers.background, premultiplied, alpha);
  }

  layers.barrier_colour = cv::Mat::zeros(h, w, CV_32FC3);
  layers.barrier_alpha = cv::Mat::zeros(h, w, CV_32FC1);
  if (options.barrier) {
    SampleCanvas canvas(full, kSupersampling);
    fill_world(canvas, BarrierPolygon(hill, options), options.barrier_z, kBarrier);
    // A red top rail, 3 cm.
    Polygon rail;
    for (double s = kInrunDrawnLength; s >= -1e-9; s -= 0.25)
      rail.push_back(hill.SurfacePoint(std::max(0.0, s)) + Eigen::Vector2d(0, options.barrier_height));
    for (double s = 0; s <= kInrunDrawnLength + 1e-9; s += 0.25)
      rail.push_back(hill.SurfacePoint(s) + Eigen::Vector2d(0, options.barrier_height - 0.03));
    fill_world(canvas, rail, options.barrier_z, kBarrierTop);
    canvas.Accumulate(layers.barrier_colour, layers.barrier_alpha, 1.0f);
  }
  return layers;
}

}  // namespace skjump
