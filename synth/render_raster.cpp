#include "synth/render_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skjump {

SampleCanvas::SampleCanvas(cv::Rect roi, int factor)
    : roi_(roi), factor_(factor),
      colour_(roi.height * factor, roi.width * factor, CV_8UC3, cv::Scalar::all(0)),
      cover_(roi.height * factor, roi.width * factor, CV_8UC1, cv::Scalar::all(0)) {}

void SampleCanvas::Clear() {
  colour_.setTo(cv::Scalar::all(0));
  cover_.setTo(cv::Scalar::all(0));
}

void SampleCanvas::Fill(const Polygon& pixels, const cv::Vec3b& bgr) {
  if (pixels.size() < 3 || roi_.empty()) return;
  const double s = factor_;
  // Sample (row r, column c) has its centre at pixel coordinates
  // (roi.x - 0.5 + (c + 0.5) / s, roi.y - 0.5 + (r + 0.5) / s).
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (const auto& p : pixels) {
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  const int rows = colour_.rows, cols = colour_.cols;
  const int r0 = std::max(0, static_cast<int>(std::floor((y_min - roi_.y + 0.5) * s - 0.5)));
  const int r1 = std::min(rows - 1, static_cast<int>(std::ceil((y_max - roi_.y + 0.5) * s - 0.5)));
  std::vector<double> xs;
  const size_t n = pixels.size();
  for (int r = r0; r <= r1; ++r) {
    const double y = roi_.y - 0.5 + (r + 0.5) / s;
    xs.clear();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = pixels[i];
      const Eigen::Vector2d& b = pixels[(i + 1) % n];
      if ((a.y() <= y) != (b.y() <= y)) xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    auto* colour_row = colour_.ptr<cv::Vec3b>(r);
    auto* cover_row = cover_.ptr<uint8_t>(r);
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Columns whose sample centre lies in [xs[k], xs[k+1]).
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - roi_.x + 0.5) * s - 0.5)));
      const int c1 = std::min(cols, static_cast<int>(std::ceil((xs[k + 1] - roi_.x + 0.5) * s - 0.5)));
      for (int c = c0; c < c1; ++c) {
        colour_row[c] = bgr;
        cover_row[c] = 1;
      }
    }
  }
}

void SampleCanvas::Accumulate(cv::Mat& premultiplied, cv::Mat& alpha, float weight) const {
  if (premultiplied.empty()) premultiplied = cv::Mat::zeros(roi_.height, roi_.width, CV_32FC3);
  if (alpha.empty()) alpha = cv::Mat::zeros(roi_.height, roi_.width, CV_32FC1);
  const int s = factor_;
  const float w = weight / static_cast<float>(s * s);
  for (int y = 0; y < roi_.height; ++y) {
    auto* p_row = premultiplied.ptr<cv::Vec3f>(y);
    auto* a_row = alpha.ptr<float>(y);
    for (int sy = 0; sy < s; ++sy) {
      const auto* colour_row = colour_.ptr<cv::Vec3b>(y * s + sy);
      const auto* cover_row = cover_.ptr<uint8_t>(y * s + sy);
      for (int x = 0; x < roi_.width; ++x) {
        int b = 0, g = 0, r = 0, a = 0;
        for (int sx = 0; sx < s; ++sx) {
          const int c = x * s + sx;
          if (!cover_row[c]) continue;
          const cv::Vec3b& v = colour_row[c];
          b += v[0];
          g += v[1];
          r += v[2];
          ++a;
        }
        if (a == 0) continue;
        p_row[x] += cv::Vec3f(b * w, g * w, r * w);
        a_row[x] += a * w;
      }
    }
  }
}

void CompositeOver(cv::Mat& background, const cv::Mat& premultiplied, const cv::Mat& alpha) {
  for (int y = 0; y < background.rows; ++y) {
    auto* bg = background.ptr<cv::Vec3f>(y);
    const auto* p = premultiplied.ptr<cv::Vec3f>(y);
    const auto* a = alpha.ptr<float>(y);
    for (int x = 0; x < background.cols; ++x)
      if (a[x] > 0) bg[x] = bg[x] * (1.0f - a[x]) + p[x];
  }
}

Polygon Densify(const Polygon& world, double max_edge) {
  Polygon out;
  const size_t n = world.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = world[i];
    const Eigen::Vector2d& b = world[(i + 1) % n];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_edge)));
    for (int k = 0; k < pieces; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
  return out;
}

Polygon CirclePolygon(const Eigen::Vector2d& centre, double radius, int points) {
  Polygon out;
  out.reserve(points);
  for (int k = 0; k < points; ++k) {
    const double phi = 2 * M_PI * k / points;
    out.push_back(centre + radius * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
  }
  return out;
}

Polygon ConvexHull(Polygon points) {
  // Andrew's monotone chain.
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  Polygon hull(2 * points.size());
  size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

Polygon TaperedCapsule(const Eigen::Vector2d& a, double r0, const Eigen::Vector2d& b, double r1, int points_per_circle) {
  Polygon points = CirclePolygon(a, r0, points_per_circle);
  const Polygon other = CirclePolygon(b, r1, points_per_circle);
  points.insert(points.end(), other.begin(), other.end());
  return ConvexHull(points);
}

namespace {

// Sutherland-Hodgman clipping against one half plane: keep points with sign * p[axis] <= limit.
Polygon ClipHalfPlane(const Polygon& in, int axis, double sign, double limit) {
  Polygon out;
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = in[i];
    const Eigen::Vector2d& b = in[(i + 1) % n];
    const double da = sign * a[axis] - limit, db = sign * b[axis] - limit;
    if (da <= 0) out.push_back(a);
    if ((da <= 0) != (db <= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

}  // namespace

Polygon ProjectPolygon(const CameraModel& camera, const Polygon& world, double z) {
  // Work in undistorted normalised coordinates, where the plane's straight edges stay straight:
  // clip to a window a little larger than the image (points far outside would fold back under
  // strong barrel distortion), then densify so that the distortion bends the edges.
  Polygon normalised;
  normalised.reserve(world.size());
  for (const auto& p : world) {
    const Eigen::Vector3d c = camera.R * Eigen::Vector3d(p.x(), p.y(), z) + camera.t;
    normalised.push_back({c.x() / c.z(), c.y() / c.z()});
  }
  double lx = 0, ly = 0;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(camera.width - 0.5, -0.5),
                                       Eigen::Vector2d(-0.5, camera.height - 0.5),
                                       Eigen::Vector2d(camera.width - 0.5, camera.height - 0.5)}) {
    const Eigen::Vector2d n = camera.Undistort(corner);
    lx = std::max(lx, std::abs(n.x()));
    ly = std::max(ly, std::abs(n.y()));
  }
  lx *= 1.08;
  ly *= 1.08;
  if (camera.k1 < 0 || camera.k2 < 0) {  // stay inside the radius where r (1 + k1 r^2 + k2 r^4) still grows
    double r_fold = 10;
    for (double r = 0.01; r < 10; r += 0.01) {
      const double r2 = r * r;
      if (1 + 3 * camera.k1 * r2 + 5 * camera.k2 * r2 * r2 <= 0) {
        r_fold = r;
        break;
      }
    }
    const double scale = std::min(1.0, 0.95 * r_fold / std::hypot(lx, ly));
    lx *= scale;
    ly *= scale;
  }
  for (int axis = 0; axis < 2; ++axis)
    for (double sign : {1.0, -1.0}) normalised = ClipHalfPlane(normalised, axis, sign, axis == 0 ? lx : ly);
  if (normalised.size() < 3) return {};
  const Polygon dense = Densify(normalised, 1.0 / camera.fx);  // at most 1 px per edge
  Polygon out;
  out.reserve(dense.size());
  for (const auto& n : dense) {
    const double r2 = n.squaredNorm();
    const double d = 1 + camera.k1 * r2 + camera.k2 * r2 * r2;
    out.push_back({camera.fx * n.x() * d + camera.cx, camera.fy * n.y() * d + camera.cy});
  }
  return out;
}

cv::Rect PixelBounds(const std::vector<Polygon>& polygons, int margin) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& polygon : polygons)
    for (const auto& p : polygon) {
      x0 = std::min(x0, p.x());
      y0 = std::min(y0, p.y());
      x1 = std::max(x1, p.x());
      y1 = std::max(y1, p.y());
    }
  if (!(x0 <= x1) || !(y0 <= y1)) return {};
  const double limit = 1e6;  // points behind the camera or absurdly far: keep the rect sane
  x0 = std::clamp(x0, -limit, limit), x1 = std::clamp(x1, -limit, limit);
  y0 = std::clamp(y0, -limit, limit), y1 = std::clamp(y1, -limit, limit);
  const int ix0 = static_cast<int>(std::floor(x0)) - margin, iy0 = static_cast<int>(std::floor(y0)) - margin;
  const int ix1 = static_cast<int>(std::ceil(x1)) + margin, iy1 = static_cast<int>(std::ceil(y1)) + margin;
  return {ix0, iy0, ix1 - ix0 + 1, iy1 - iy0 + 1};
}

}  // namespace skjump
