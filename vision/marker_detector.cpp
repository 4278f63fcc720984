#include "vision/marker_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "vision/patch_match.h"

namespace skjump {
namespace {

struct DiscRing {
  double disc = 0, ring = 0;
};

DiscRing MeansAround(const cv::Mat& region, const Eigen::Vector2d& centre, double r) {
  double disc_sum = 0, ring_sum = 0;
  int disc_n = 0, ring_n = 0;
  const double inner = 1.2 * r, outer = 1.6 * r;
  const int x0 = std::max(0, int(std::floor(centre.x() - outer))), x1 = std::min(region.cols - 1, int(std::ceil(centre.x() + outer)));
  const int y0 = std::max(0, int(std::floor(centre.y() - outer))), y1 = std::min(region.rows - 1, int(std::ceil(centre.y() + outer)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      // Squared distances (a square root per pixel would cost more than the sums).
      const double d2 = (x - centre.x()) * (x - centre.x()) + (y - centre.y()) * (y - centre.y());
      const float value = region.at<float>(y, x);
      if (d2 <= r * r) {
        disc_sum += value;
        ++disc_n;
      } else if (d2 >= inner * inner && d2 <= outer * outer) {
        ring_sum += value;
        ++ring_n;
      }
    }
  DiscRing means;
  if (disc_n > 0 && ring_n > 0) {
    means.disc = disc_sum / disc_n;
    means.ring = ring_sum / ring_n;
  }
  return means;
}

// Best radius and contrast for a disc centred at `centre` (region coordinates).
std::pair<double, double> BestRadius(const cv::Mat& region, const Eigen::Vector2d& centre, double min_radius, double max_radius) {
  double best_contrast = -1e9, best_radius = min_radius;
  for (double r = min_radius; r <= max_radius + 1e-9; r += 0.5) {
    const DiscRing means = MeansAround(region, centre, r);
    // Prefer the largest radius of nearly the best contrast (a blurred disc's edge).
    const double contrast = means.disc - means.ring;
    if (contrast > best_contrast) {
      best_contrast = contrast;
      best_radius = r;
    }
  }
  return {best_radius, best_contrast};
}

Eigen::Vector2d Centroid(const cv::Mat& region, const Eigen::Vector2d& centre, double r, double floor_level) {
  double sw = 0, sx = 0, sy = 0;
  const double reach = 1.3 * r;
  const int x0 = std::max(0, int(std::floor(centre.x() - reach))), x1 = std::min(region.cols - 1, int(std::ceil(centre.x() + reach)));
  const int y0 = std::max(0, int(std::floor(centre.y() - reach))), y1 = std::min(region.rows - 1, int(std::ceil(centre.y() + reach)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      if ((x - centre.x()) * (x - centre.x()) + (y - centre.y()) * (y - centre.y()) > reach * reach) continue;
      const double w = std::max(0.0, region.at<float>(y, x) - floor_level);
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  if (sw <= 0) return centre;
  return {sx / sw, sy / sw};
}

}  // namespace

MarkerFit FitMarker(const cv::Mat& image, const Eigen::Vector2d& near, double min_radius, double max_radius,
                    double min_contrast) {
  MarkerFit fit;
  const int half = static_cast<int>(std::ceil(2.2 * max_radius)) + 2;
  const int x0 = static_cast<int>(std::lround(near.x())) - half, y0 = static_cast<int>(std::lround(near.y())) - half;
  const cv::Mat region = GreyRegion(image, cv::Rect(x0, y0, 2 * half + 1, 2 * half + 1));
  Eigen::Vector2d centre = near - Eigen::Vector2d(x0, y0);
  auto [radius, contrast] = BestRadius(region, centre, min_radius, max_radius);
  // Re-centre on the disc's intensity centroid, twice (a clicked seed may be a pixel or two off).
  for (int pass = 0; pass < 3; ++pass) {
    const DiscRing means = MeansAround(region, centre, radius);
    const Eigen::Vector2d moved = Centroid(region, centre, radius, means.ring);
    if ((moved - (near - Eigen::Vector2d(x0, y0))).norm() > 2 * max_radius) break;
    centre = moved;
    std::tie(radius, contrast) = BestRadius(region, centre, min_radius, max_radius);
  }
  fit.radius = radius;
  fit.contrast = contrast;
  fit.centre = centre + Eigen::Vector2d(x0, y0);
  fit.is_marker = contrast >= min_contrast && (fit.centre - near).norm() <= std::max(1.5, radius);
  return fit;
}

std::vector<MarkerFit> FindMarkers(const cv::Mat& image, double min_radius, double max_radius, double min_contrast,
                                   int max_count) {
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  cv::Mat f;
  grey.convertTo(f, CV_32F);
  cv::Mat best = cv::Mat::zeros(f.size(), CV_32F);
  for (double r = std::max(1.0, min_radius); r <= max_radius; r *= 1.4) {
    const int d = 2 * static_cast<int>(std::round(r)) + 1;
    const int i = 2 * static_cast<int>(std::round(1.2 * r)) + 1;
    const int o = 2 * static_cast<int>(std::round(1.6 * r)) + 1;
    cv::Mat disc, inner, outer;
    cv::boxFilter(f, disc, CV_32F, cv::Size(d, d));
    cv::boxFilter(f, inner, CV_32F, cv::Size(i, i), cv::Point(-1, -1), false);
    cv::boxFilter(f, outer, CV_32F, cv::Size(o, o), cv::Point(-1, -1), false);
    const cv::Mat ring = (outer - inner) / double(o * o - i * i);
    best = cv::max(best, disc - ring);
  }
  cv::Mat dilated;
  cv::dilate(best, dilated, cv::Mat::ones(5, 5, CV_8U));
  std::vector<std::pair<float, cv::Point>> peaks;
  for (int y = 0; y < best.rows; ++y)
    for (int x = 0; x < best.cols; ++x) {
      const float v = best.at<float>(y, x);
      if (v >= min_contrast * 0.7 && v >= dilated.at<float>(y, x)) peaks.push_back({v, {x, y}});
    }
  std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<MarkerFit> found;
  for (const auto& [value, at] : peaks) {
    if (static_cast<int>(found.size()) >= max_count) break;
    const MarkerFit fit = FitMarker(image, Eigen::Vector2d(at.x, at.y), min_radius, max_radius, min_contrast);
    if (!fit.is_marker) continue;
    bool duplicate = false;
    for (const auto& other : found)
      if ((other.centre - fit.centre).norm() < 2 * std::max(other.radius, fit.radius)) duplicate = true;
    if (!duplicate) found.push_back(fit);
  }
  std::sort(found.begin(), found.end(), [](const MarkerFit& a, const MarkerFit& b) { return a.contrast > b.contrast; });
  return found;
}

std::optional<std::vector<Eigen::Vector2d>> AssignMarkers(const std::vector<MarkerFit>& blobs, JumpSide side) {
  const auto assignment = AssignMarkersWithCost(blobs, side);
  if (!assignment) return std::nullopt;
  return assignment->points;
}

namespace {

// The right-side view's assignment of the seven points p (mirrored ones for a left-side view).
std::optional<MarkerAssignment> AssignRightSide(const std::vector<Eigen::Vector2d>& p);

}  // namespace

constexpr double kMirroredMargin = 0.5;  // cost units (one broken anatomy check is 1)

std::optional<MarkerAssignment> AssignMarkersWithCost(const std::vector<MarkerFit>& blobs, JumpSide side) {
  if (blobs.size() < 7) return std::nullopt;
  // Use the seven strongest blobs.
  std::vector<Eigen::Vector2d> p;
  for (size_t i = 0; i < 7; ++i) p.push_back(blobs[i].centre);
  std::optional<MarkerAssignment> right, left;
  if (side != JumpSide::kLeft) right = AssignRightSide(p);
  if (side != JumpSide::kRight) {
    // A left-side view is a right-side one mirrored: assign the mirrored points, mirror back.
    std::vector<Eigen::Vector2d> mirrored = p;
    for (auto& q : mirrored) q.x() = -q.x();
    left = AssignRightSide(mirrored);
    if (left) {
      for (auto& q : left->points) q.x() = -q.x();
      left->side = JumpSide::kLeft;
    }
  }
  // Auto keeps the right-side view unless the mirrored one fits clearly better: a true view's
  // mirror breaks at least one anatomy check (+1), while near-straight postures can tie.
  if (right && (!left || right->cost <= left->cost + kMirroredMargin)) return right;
  return left;
}

namespace {

std::optional<MarkerAssignment> AssignRightSide(const std::vector<Eigen::Vector2d>& p) {
  int tip = 0, tail = 1;
  double longest = 0;
  for (int a = 0; a < 7; ++a)
    for (int b = a + 1; b < 7; ++b)
      if ((p[a] - p[b]).norm() > longest) {
        longest = (p[a] - p[b]).norm();
        tip = a;
        tail = b;
      }
  if (p[tip].x() < p[tail].x()) std::swap(tip, tail);
  const double height = longest / 1.46;  // ski length = 1.46 x height (thesis Table 6)
  // Winter's segment lengths as fractions of height: trunk (hip-shoulder) 0.288, thigh 0.245,
  // shank 0.246, foot (ankle-toe) about 0.11.
  const std::array<double, 4> expected = {0.288, 0.245, 0.246, 0.11};
  std::vector<int> rest;
  for (int i = 0; i < 7; ++i)
    if (i != tip && i != tail) rest.push_back(i);
  std::sort(rest.begin(), rest.end());
  double best_cost = 1e18;
  std::vector<int> best_order;
  do {
    double cost = 0;
    for (int s = 0; s < 4; ++s) {
      const double length = (p[rest[s]] - p[rest[s + 1]]).norm() / height;
      cost += std::pow((length - expected[s]) / expected[s], 2);
    }
    // The toe sits on the ski: distance to the ski's line, relative to the height.
    const Eigen::Vector2d axis = (p[tip] - p[tail]).normalized();
    const Eigen::Vector2d rel = p[rest[4]] - p[tail];
    cost += std::pow(std::abs(axis.x() * rel.y() - axis.y() * rel.x()) / (0.05 * height), 2) * 0.1;
    // Anatomy settles what lengths alone leave open in a crouch (shoulder-hip and ankle-toe
    // swaps): the toe is ahead of the ankle along the ski, and the knee bends forward, ahead of
    // the hip-ankle line (to the right, the jump direction; a straight leg is allowed) ...
    const Eigen::Vector2d& hip = p[rest[1]], & knee = p[rest[2]], & ankle = p[rest[3]], & toe = p[rest[4]];
    if ((toe - ankle).dot(axis) <= 0) cost += 1;
    const Eigen::Vector2d leg = ankle - hip;
    const double behind = (leg.x() * (knee.y() - hip.y()) - leg.y() * (knee.x() - hip.x())) / std::max(1e-9, leg.norm());
    if (behind > 0.03 * height) cost += 1;
    // ... and the trunk leans forward at the hip: the hip behind the shoulder-knee line.
    const Eigen::Vector2d& shoulder = p[rest[0]];
    const Eigen::Vector2d upper = knee - shoulder;
    const double hip_bend = (upper.x() * (hip.y() - shoulder.y()) - upper.y() * (hip.x() - shoulder.x())) / std::max(1e-9, upper.norm());
    if (hip_bend < -0.03 * height) cost += 1;
    if (cost < best_cost) {
      best_cost = cost;
      best_order = rest;
    }
  } while (std::next_permutation(rest.begin(), rest.end()));
  if (best_cost > 1.5) return std::nullopt;  // no ordering near the body's proportions
  MarkerAssignment named{std::vector<Eigen::Vector2d>(7), best_cost};
  for (int s = 0; s < 5; ++s) named.points[s] = p[best_order[s]];
  named.points[5] = p[tip];
  named.points[6] = p[tail];
  return named;
}

}  // namespace

}  // namespace skjump
