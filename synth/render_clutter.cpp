#include "synth/render_clutter.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "synth/render_scene.h"

namespace skjump {
namespace {

constexpr double kFenceZ = -3, kBoardZ = -6, kSpectatorZ = -11, kTreeZ = -20;

// Ground height behind the hill: flat under the in-run, the landing slope's profile after the edge.
double GroundY(double x) { return x < 0 ? LandingSlopeY(0) : LandingSlopeY(x); }

// Ground of the plane Z = z from x0 to x1 down to far below (covers what stands behind it).
Polygon Ground(double x0, double x1) {
  Polygon p;
  for (double x = x0; x <= x1; x += 0.5) p.push_back({x, GroundY(x)});
  p.push_back({x1, -200});
  p.push_back({x0, -200});
  return p;
}

Polygon Rect(double x0, double y0, double x1, double y1) {
  return Densify({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 0.25);
}

cv::Vec3b RandomColour(std::mt19937_64& rng, int lo = 20, int hi = 240) {
  std::uniform_int_distribution<int> d(lo, hi);
  return cv::Vec3b(static_cast<uchar>(d(rng)), static_cast<uchar>(d(rng)), static_cast<uchar>(d(rng)));
}

double Uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

void Trees(SampleCanvas& canvas, const CameraModel& camera, std::mt19937_64& rng) {
  auto fill = [&](const Polygon& world, const cv::Vec3b& c) { canvas.Fill(ProjectPolygon(camera, world, kTreeZ), c); };
  fill(Ground(-60, 60), cv::Vec3b(225, 228, 230));
  for (double x = -40; x <= 40; x += Uniform(rng, 0.8, 2.2)) {
    const double h = Uniform(rng, 4, 11), half = Uniform(rng, 0.8, 1.6), base = GroundY(x);
    const cv::Vec3b green(static_cast<uchar>(Uniform(rng, 25, 60)), static_cast<uchar>(Uniform(rng, 55, 100)),
                          static_cast<uchar>(Uniform(rng, 25, 55)));
    fill(Rect(x - 0.12, base, x + 0.12, base + 1.0), cv::Vec3b(40, 55, 75));
    // Three tiers of a conifer, each a triangle with snow on its lower edge.
    for (int k = 0; k < 3; ++k) {
      const double y0 = base + 0.6 + k * h / 4, y1 = y0 + h / 2, w = half * (1 - 0.25 * k);
      fill({{x - w, y0}, {x + w, y0}, {x, y1}}, green);
      fill({{x - w, y0}, {x + w, y0}, {x + 0.8 * w, y0 + 0.12}, {x - 0.8 * w, y0 + 0.12}}, cv::Vec3b(215, 220, 225));
    }
  }
}

void Spectators(SampleCanvas& canvas, const CameraModel& camera, int n, std::mt19937_64& rng) {
  auto fill = [&](const Polygon& world, const cv::Vec3b& c) { canvas.Fill(ProjectPolygon(camera, world, kSpectatorZ), c); };
  fill(Ground(-60, 60), cv::Vec3b(230, 232, 236));
  for (int i = 0; i < n; ++i) {
    const double x = Uniform(rng, -14, 14), base = GroundY(x), h = Uniform(rng, 1.55, 1.95);
    const Eigen::Vector2d feet(x, base), hips(x, base + 0.5 * h), neck(x + Uniform(rng, -0.05, 0.05), base + 0.82 * h);
    fill(TaperedCapsule(feet, 0.12, hips, 0.17, 16), RandomColour(rng, 20, 120));
    fill(TaperedCapsule(hips, 0.18, neck, 0.2, 16), RandomColour(rng));
    fill(CirclePolygon({neck.x(), base + 0.93 * h}, 0.11, 20), RandomColour(rng, 40, 200));
  }
}

void Fence(SampleCanvas& canvas, const CameraModel& camera, int posts) {
  auto fill = [&](const Polygon& world, const cv::Vec3b& c) { canvas.Fill(ProjectPolygon(camera, world, kFenceZ), c); };
  fill(Ground(-60, 60), cv::Vec3b(232, 234, 238));
  const double x0 = -12, x1 = 12, step = (x1 - x0) / std::max(1, posts - 1);
  for (int i = 0; i < posts; ++i) {
    const double x = x0 + i * step, base = GroundY(x);
    fill(Rect(x - 0.05, base - 0.3, x + 0.05, base + 1.3), cv::Vec3b(30, 45, 70));
  }
  for (double h : {0.55, 1.15}) {
    Polygon rail, lower;
    for (double x = x0; x <= x1 + 1e-9; x += 0.25) {
      rail.push_back({x, GroundY(x) + h + 0.04});
      lower.push_back({x, GroundY(x) + h - 0.04});
    }
    rail.insert(rail.end(), lower.rbegin(), lower.rend());
    fill(rail, cv::Vec3b(25, 110, 215));
  }
}

// Boards with vertical stripes of saturated colours and a white band of dark blocks ("letters").
void Boards(SampleCanvas& canvas, const CameraModel& camera, int n, std::mt19937_64& rng) {
  auto fill = [&](const Polygon& world, const cv::Vec3b& c) { canvas.Fill(ProjectPolygon(camera, world, kBoardZ), c); };
  fill(Ground(-60, 60), cv::Vec3b(228, 230, 234));
  for (int i = 0; i < n; ++i) {
    const double w = Uniform(rng, 2.0, 3.5), h = Uniform(rng, 0.8, 1.3), x = Uniform(rng, -13, 13 - w);
    const double base = std::max(GroundY(x), GroundY(x + w)) + Uniform(rng, 0.0, 0.6);
    fill(Rect(x, base - 3, x + w, base + h), RandomColour(rng));
    const int stripes = static_cast<int>(Uniform(rng, 2, 6));
    const cv::Vec3b stripe = RandomColour(rng);
    for (int k = 0; k < stripes; k += 2)
      fill(Rect(x + k * w / stripes, base, x + (k + 1) * w / stripes, base + h), stripe);
    fill(Rect(x + 0.1 * w, base + 0.35 * h, x + 0.9 * w, base + 0.65 * h), cv::Vec3b(245, 245, 245));
    for (double lx = x + 0.13 * w; lx < x + 0.85 * w; lx += Uniform(rng, 0.12, 0.3))
      fill(Rect(lx, base + 0.4 * h, lx + 0.08, base + 0.6 * h), cv::Vec3b(20, 20, 20));
  }
}

}  // namespace

void DrawFarClutter(SampleCanvas& canvas, const CameraModel& camera, const SceneStyle& style) {
  std::mt19937_64 rng(style.layout_seed * 0xA24BAED4963EE407ULL + 17);
  if (style.tree_texture) Trees(canvas, camera, rng);
  if (style.spectators > 0) Spectators(canvas, camera, style.spectators, rng);
  if (style.boards > 0) Boards(canvas, camera, style.boards, rng);
  if (style.fence_posts > 0) Fence(canvas, camera, style.fence_posts);
}

void DrawInrunClutter(SampleCanvas& canvas, const CameraModel& camera, const InrunProfile& hill, const SceneStyle& style) {
  auto along = [&](double below0, double below1) {  // a strip parallel to the surface
    Polygon top, bottom;
    for (double s = kInrunDrawnLength; s >= -1e-9; s -= 0.25) {
      const double si = std::max(0.0, s);
      top.push_back(hill.SurfacePoint(si) - below0 * hill.Normal(si));
      bottom.push_back(hill.SurfacePoint(si) - below1 * hill.Normal(si));
    }
    top.insert(top.end(), bottom.rbegin(), bottom.rend());
    return top;
  };
  if (style.grooves) {
    canvas.Fill(ProjectPolygon(camera, along(0.02, 0.035), 0), cv::Vec3b(150, 150, 158));
    canvas.Fill(ProjectPolygon(camera, along(0.075, 0.09), 0), cv::Vec3b(165, 165, 172));
  }
  if (style.lip) {
    // A dark lip board raised 2.5 cm over the table's end, and a white corner stripe under it.
    canvas.Fill(ProjectPolygon(camera, Rect(-0.35, -0.05, 0.0, 0.025), 0), cv::Vec3b(35, 35, 35));
    canvas.Fill(ProjectPolygon(camera, Rect(-0.04, -0.6, 0.02, -0.05), 0), cv::Vec3b(245, 245, 245));
  }
}

void ApplyShadows(cv::Mat& background, const CameraModel& camera, const InrunProfile& hill, const SceneStyle& style) {
  if (!style.shadows) return;
  std::mt19937_64 rng(style.layout_seed * 0x9FB21C651E98DF25ULL + 29);
  SampleCanvas canvas(cv::Rect(0, 0, camera.width, camera.height), 2);
  // Slanted bands across the in-run and the landing slope (a tree's or a tower's shadow).
  for (int i = 0; i < 3; ++i) {
    const double x = Uniform(rng, -7, 6), w = Uniform(rng, 0.4, 1.5), lean = Uniform(rng, -0.6, 0.6);
    const double top = x < 0 ? InrunSurfaceY(hill, x) + 0.01 : LandingSlopeY(x);
    canvas.Fill(ProjectPolygon(camera, {{x, top}, {x + w, top}, {x + w + lean * 3, top - 3}, {x + lean * 3, top - 3}}, 0),
                cv::Vec3b(255, 255, 255));
  }
  cv::Mat premultiplied, alpha;
  canvas.Accumulate(premultiplied, alpha, 1.0f);
  for (int y = 0; y < background.rows; ++y) {
    auto* row = background.ptr<cv::Vec3f>(y);
    const auto* a = alpha.ptr<float>(y);
    for (int x = 0; x < background.cols; ++x) row[x] *= 1.0f - 0.35f * a[x];
  }
}

}  // namespace skjump
