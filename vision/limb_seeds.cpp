#include "vision/limb_seeds.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace skjump {
namespace {

// Bilinear sample of a CV_32F image; 0 outside.
double Sample(const cv::Mat& image, const Eigen::Vector2d& p) {
  if (!(p.x() >= 0 && p.y() >= 0 && p.x() <= image.cols - 1 && p.y() <= image.rows - 1)) return 0;
  const int ix = std::min(int(p.x()), image.cols - 2), iy = std::min(int(p.y()), image.rows - 2);
  const double fx = p.x() - ix, fy = p.y() - iy;
  const float* r0 = image.ptr<float>(iy) + ix;
  const float* r1 = image.ptr<float>(iy + 1) + ix;
  return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

double Median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// A limb's crossing of one slice across its axis: the middle of the outline (its coverage's
// centroid, offset along the slice's normal, px), the width above the foreground threshold and
// the width at half the crossing's peak (px).
struct Crossing {
  double t = 0, centre = 0, width = 0, width_half = 0;
};

constexpr double kStep = 0.5;  // px between samples across a slice

std::optional<Crossing> CrossLimb(const cv::Mat& distance, double foreground, const Eigen::Vector2d& centre,
                                  const Eigen::Vector2d& normal, double reach) {
  const int m = int(reach / kStep), n = 2 * m + 1;
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = Sample(distance, centre + (i - m) * kStep * normal);
  // The run of foreground nearest the seeded axis.
  int best_b = -1, best_e = -1, best_gap = n;
  for (int i = 0; i < n;) {
    if (v[i] <= foreground) {
      ++i;
      continue;
    }
    int e = i;
    while (e + 1 < n && v[e + 1] > foreground) ++e;
    const int gap = m < i ? i - m : m > e ? m - e : 0;
    if (gap < best_gap) best_gap = gap, best_b = i, best_e = e;
    i = e + 1;
  }
  // None, or one that reaches the slice's end (wider than a limb, or another part joined to it).
  if (best_b <= 0 || best_e >= n - 1) return std::nullopt;
  // The outline's two edges where the crossing is at half its peak (linear between samples):
  // a colour that changes across the limb (an arm over a thigh) does not move its middle.
  double peak = 0;
  for (int i = best_b; i <= best_e; ++i) peak = std::max(peak, v[i]);
  const double level = 0.5 * peak;
  int l = best_b, r = best_e;
  while (v[l] < level) ++l;
  while (v[r] < level) --r;
  const double left = (l - (v[l] - level) / std::max(1e-9, v[l] - v[l - 1]) - m) * kStep;
  const double right = (r + (v[r] - level) / std::max(1e-9, v[r] - v[r + 1]) - m) * kStep;
  Crossing c;
  c.centre = 0.5 * (left + right);
  c.width = (best_e - best_b + 1) * kStep;
  c.width_half = right - left;
  return c;
}

struct Line {
  Eigen::Vector2d point, direction;
  double width_half = 0;  // px, the limb's median width at half contrast
};

// The centre line of the limb seeded from a to b, measured on slices over [t0, t1] of the
// seeded axis: slices as wide as most (not where another part or an arm joins), then a
// straight line through their middles, refitted without the ones far off it.
std::optional<Line> FitAxis(const SceneDifference& diff, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t0,
                            double t1, double reach) {
  const double length = (b - a).norm();
  if (length < 6) return std::nullopt;
  const Eigen::Vector2d u = (b - a) / length, n(-u.y(), u.x());
  std::vector<Crossing> crossings;
  int slices = 0;
  for (double t = t0 * length; t <= t1 * length; t += 1.0, ++slices)
    if (auto c = CrossLimb(diff.distance, diff.foreground, a + t * u, n, reach)) {
      c->t = t;
      crossings.push_back(*c);
    }
  // Another part over the limb (an arm, the trunk's end) only widens it: the limb's own width
  // is that of its narrower slices.
  std::vector<double> widths;
  for (const Crossing& c : crossings) widths.push_back(c.width);
  if (widths.size() < 5) return std::nullopt;
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 4, widths.end());
  const double typical = widths[widths.size() / 4];
  std::vector<Crossing> kept;
  for (const Crossing& c : crossings)
    if (c.width <= 1.2 * typical + 1 && c.width >= 0.8 * typical - 1) kept.push_back(c);
  double alpha = 0, beta = 0;
  for (int pass = 0; pass < 3; ++pass) {
    if (kept.size() < 5) return std::nullopt;
    // Least squares centre = alpha + beta t.
    double st = 0, sc = 0, stt = 0, stc = 0;
    for (const Crossing& c : kept) st += c.t, sc += c.centre, stt += c.t * c.t, stc += c.t * c.centre;
    const double k = double(kept.size()), det = k * stt - st * st;
    if (std::abs(det) < 1e-9) return std::nullopt;
    beta = (k * stc - st * sc) / det;
    alpha = (sc - beta * st) / k;
    std::vector<double> residuals;
    for (const Crossing& c : kept) residuals.push_back(std::abs(c.centre - alpha - beta * c.t));
    const double limit = std::max(0.5, 3 * 1.4826 * Median(residuals));
    std::vector<Crossing> next;
    for (const Crossing& c : kept)
      if (std::abs(c.centre - alpha - beta * c.t) <= limit) next.push_back(c);
    kept.swap(next);
  }
  // A limb seen clearly along most of the measured part, and straight: else (clutter crossing
  // it, a background of its colour) the seed is trusted more than the outline.
  double squares = 0;
  for (const Crossing& c : kept) squares += std::pow(c.centre - alpha - beta * c.t, 2);
  if (kept.size() < 5 || 2 * kept.size() < size_t(slices) || squares > 0.36 * kept.size()) return std::nullopt;
  Line line;
  line.point = a + alpha * n;
  line.direction = (u + beta * n).normalized();
  std::vector<double> half;
  for (const Crossing& c : kept) half.push_back(c.width_half);
  line.width_half = Median(half);
  return line;
}

Eigen::Vector2d OnLine(const Line& line, const Eigen::Vector2d& p) {
  return line.point + (p - line.point).dot(line.direction) * line.direction;
}

// Where two limbs meet: their centre lines' crossing when they meet at 25 deg or more, else
// (nearly straight, the crossing ill-defined) the seed moved onto both lines.
std::optional<Eigen::Vector2d> Joint(const std::optional<Line>& first, const std::optional<Line>& second,
                                     const Eigen::Vector2d& seed) {
  if (first && second) {
    const double sine = Cross2(first->direction, second->direction);
    if (std::abs(sine) >= std::sin(25 * M_PI / 180)) {
      const double s = Cross2(second->point - first->point, second->direction) / sine;
      return first->point + s * first->direction;
    }
    return 0.5 * (OnLine(*first, seed) + OnLine(*second, seed));
  }
  if (first) return OnLine(*first, seed);
  if (second) return OnLine(*second, seed);
  return std::nullopt;
}

// The ski's end beyond `seed` in direction `outward` along its centre line: where the line's
// contrast falls to half of what it was just before, less half the ski's thickness (the end is
// round). None where the empty scene itself has an edge there (a static object, the barrier,
// that the ski passes behind).
std::optional<Eigen::Vector2d> SkiEnd(const SceneDifference& diff, const cv::Mat& scene_grey, const Line& ski,
                                      const Eigen::Vector2d& seed, const Eigen::Vector2d& outward, double search) {
  const Eigen::Vector2d base = OnLine(ski, seed);
  constexpr double kAlong = 0.25;
  const int window = int(std::ceil(std::max(2.0, ski.width_half) / kAlong));
  std::vector<double> values;
  for (double t = -search; t <= search; t += kAlong) values.push_back(Sample(diff.distance, base + t * outward));
  for (size_t i = window; i < values.size(); ++i) {
    const double before = *std::max_element(values.begin() + (i - window), values.begin() + i);
    if (before <= diff.foreground || values[i] >= 0.5 * before) continue;
    const double level = 0.5 * before;
    const double edge = -search + kAlong * (double(i) - (level - values[i]) / std::max(1e-9, values[i - 1] - values[i]));
    const Eigen::Vector2d at = base + edge * outward;
    const double step = Sample(scene_grey, at + 1.5 * outward) - Sample(scene_grey, at - 1.5 * outward);
    if (std::abs(step) > diff.foreground) return std::nullopt;
    return base + (edge - 0.5 * ski.width_half) * outward;
  }
  return std::nullopt;
}

}  // namespace

RefinedSeeds RefineLimbSeeds(const cv::Mat& frame, const cv::Mat& background, const LimbLandmarks& seeds) {
  RefinedSeeds out;
  out.points = seeds;
  const SceneDifference diff = DifferenceFromScene(frame, background);
  cv::Mat scene_grey;
  cv::cvtColor(background, scene_grey, cv::COLOR_BGR2GRAY);
  scene_grey.convertTo(scene_grey, CV_32F);
  const double thigh_length = (seeds[2] - seeds[1]).norm();
  // Slices reach past any limb's half width plus a seed's error; a seed further off than a
  // fifth of the thigh is not corrected by this (another part would be as near).
  const double reach = 0.5 * thigh_length + 4, limit = std::max(5.0, 0.2 * thigh_length);
  const auto trunk = FitAxis(diff, seeds[1], seeds[0], 0.25, 0.75, reach);
  // The thigh's lower part: the trunk's round end and the hand cover its upper end.
  const auto thigh = FitAxis(diff, seeds[1], seeds[2], 0.4, 0.8, reach);
  // The shank's upper part: the boot's cuff covers its lower end.
  const auto shank = FitAxis(diff, seeds[2], seeds[3], 0.2, 0.6, reach);
  const auto ski = FitAxis(diff, seeds[6], seeds[5], 0.03, 0.97, reach);
  auto place = [&](int k, const std::optional<Eigen::Vector2d>& p) {
    // On the athlete (not beyond a limb's end, along which the outline says nothing).
    if (!p || !p->allFinite() || (*p - seeds[k]).norm() > limit || Sample(diff.distance, *p) <= diff.foreground)
      return;
    out.points[k] = *p;
    out.measured[k] = true;
  };
  place(1, Joint(trunk, thigh, seeds[1]));
  place(2, Joint(thigh, shank, seeds[2]));
  if (trunk) place(0, OnLine(*trunk, seeds[0]));
  if (shank) place(3, OnLine(*shank, seeds[3]));
  if (ski) {
    const double search = std::max(8.0, 0.05 * (seeds[5] - seeds[6]).norm());
    // An end the outline does not show (at the barrier's edge): onto the centre line at least.
    place(5, SkiEnd(diff, scene_grey, *ski, seeds[5], ski->direction, search).value_or(OnLine(*ski, seeds[5])));
    place(6, SkiEnd(diff, scene_grey, *ski, seeds[6], -ski->direction, search).value_or(OnLine(*ski, seeds[6])));
  }
  for (int k = 0; k < 7; ++k) out.moved[k] = (out.points[k] - seeds[k]).norm();
  return out;
}

}  // namespace skjump
