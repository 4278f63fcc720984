#include "calib/tag_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

namespace skjump {
namespace {

// libapriltag puts pixel centres at half-integers; skjump at integers.
constexpr double kAprilTagPixelOffset = 0.5;

struct Line {  // n . p = c, |n| = 1
  Eigen::Vector2d n;
  double c = 0;
};

double Median(std::vector<double> values) {
  if (values.empty()) return 0;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

// Total-least-squares line through points; returns the rms distance.
double FitLine(const std::vector<Eigen::Vector2d>& points, Line& line) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  line.n = solver.eigenvectors().col(0);  // smallest eigenvalue: the normal
  line.c = line.n.dot(mean);
  return std::sqrt(std::max(0.0, solver.eigenvalues()(0)) / static_cast<double>(points.size()));
}

bool Intersect(const Line& a, const Line& b, Eigen::Vector2d& point) {
  Eigen::Matrix2d m;
  m << a.n.transpose(), b.n.transpose();
  if (std::abs(m.determinant()) < 1e-9) return false;
  point = m.inverse() * Eigen::Vector2d(a.c, b.c);
  return true;
}

Eigen::Vector2d DiagonalIntersection(const std::array<Eigen::Vector2d, 4>& c) {
  // c0 + s (c2 - c0) = c1 + r (c3 - c1)
  Eigen::Matrix2d m;
  m.col(0) = c[2] - c[0];
  m.col(1) = c[1] - c[3];
  if (std::abs(m.determinant()) < 1e-12) return (c[0] + c[1] + c[2] + c[3]) / 4;
  const Eigen::Vector2d sr = m.inverse() * (c[1] - c[0]);
  return c[0] + sr(0) * (c[2] - c[0]);
}

}  // namespace

double SampleBilinear(const cv::Mat& gray, double u, double v) {
  u = std::clamp(u, 0.0, gray.cols - 1.0);
  v = std::clamp(v, 0.0, gray.rows - 1.0);
  const int u0 = std::min(static_cast<int>(u), gray.cols - 2 < 0 ? 0 : gray.cols - 2);
  const int v0 = std::min(static_cast<int>(v), gray.rows - 2 < 0 ? 0 : gray.rows - 2);
  const int u1 = std::min(u0 + 1, gray.cols - 1), v1 = std::min(v0 + 1, gray.rows - 1);
  const double fu = u - u0, fv = v - v0;
  const uint8_t* r0 = gray.ptr<uint8_t>(v0);
  const uint8_t* r1 = gray.ptr<uint8_t>(v1);
  return (1 - fv) * ((1 - fu) * r0[u0] + fu * r0[u1]) + fv * ((1 - fu) * r1[u0] + fu * r1[u1]);
}

bool RefineTagCorners(const cv::Mat& gray, double cell_px, TagDetection& detection) {
  std::array<Eigen::Vector2d, 4> corners = detection.corners;
  std::array<std::vector<Eigen::Vector2d>, 4> side_points;
  double rms_sum = 0, sharpness_sum = 0;
  int samples_used = 0, sharpness_count = 0;
  const double reach = std::clamp(0.75 * cell_px, 1.0, 4.0);
  const double step = 0.25;
  for (int iteration = 0; iteration < 3; ++iteration) {
    std::array<Line, 4> lines;
    rms_sum = 0;
    sharpness_sum = 0;
    samples_used = 0;
    sharpness_count = 0;
    const Eigen::Vector2d centre = (corners[0] + corners[1] + corners[2] + corners[3]) / 4;
    for (int side = 0; side < 4; ++side) {
      const Eigen::Vector2d a = corners[side], b = corners[(side + 1) % 4];
      const double length = (b - a).norm();
      if (length < 6) return false;
      const Eigen::Vector2d d = (b - a) / length;
      Eigen::Vector2d n(-d.y(), d.x());
      if (n.dot((a + b) / 2 - centre) < 0) n = -n;  // outward: from the black border to the white margin
      const int count = std::max(8, static_cast<int>(0.76 * length));
      std::vector<Eigen::Vector2d> bases(count);
      std::vector<double> inner(count), outer(count);
      for (int k = 0; k < count; ++k) {
        const double t = 0.12 + 0.76 * (k + 0.5) / count;
        bases[k] = a + t * (b - a);
        const Eigen::Vector2d pi = bases[k] - 0.5 * cell_px * n, po = bases[k] + 0.5 * cell_px * n;
        inner[k] = SampleBilinear(gray, pi.x(), pi.y());
        outer[k] = SampleBilinear(gray, po.x(), po.y());
      }
      const double black = Median(inner), white = Median(outer);
      const double contrast = white - black;
      if (contrast < 15) return false;
      std::vector<Eigen::Vector2d> points;
      for (int k = 0; k < count; ++k) {
        // Edge position = start of the profile + its dark extent (area under the normalised
        // darkness): unbiased for area-sampled and symmetrically blurred edges, unlike a
        // level crossing of interpolated samples.
        double area = 0, previous = 0, peak = 0;
        const int n_steps = static_cast<int>(std::round(2 * reach / step));
        for (int j = 0; j <= n_steps; ++j) {
          const double s = -reach + j * step;
          const Eigen::Vector2d p = bases[k] + s * n;
          const double f = SampleBilinear(gray, p.x(), p.y());
          const double darkness = (white - f) / contrast;
          if (j > 0) {
            area += 0.5 * (darkness + previous) * step;
            peak = std::max(peak, std::abs(previous - darkness) / step);
          }
          previous = darkness;
        }
        const double edge = -reach + area;
        if (std::abs(edge) > 0.8 * reach) continue;
        points.push_back(bases[k] + edge * n);
        sharpness_sum += peak;
        ++sharpness_count;
      }
      if (points.size() < 5) return false;
      Line line;
      FitLine(points, line);
      // Drop outliers (a speck of dirt, an occluding bar) and refit.
      std::vector<double> distances;
      for (const auto& p : points) distances.push_back(std::abs(line.n.dot(p) - line.c));
      const double limit = std::max(0.05, 3 * 1.4826 * Median(distances));
      std::vector<Eigen::Vector2d> kept;
      for (size_t i = 0; i < points.size(); ++i)
        if (distances[i] <= limit) kept.push_back(points[i]);
      if (kept.size() < 5) return false;
      rms_sum += std::pow(FitLine(kept, line), 2) * kept.size();
      samples_used += static_cast<int>(kept.size());
      lines[side] = line;
      side_points[side] = kept;
    }
    std::array<Eigen::Vector2d, 4> next;
    for (int i = 0; i < 4; ++i)
      if (!Intersect(lines[(i + 3) % 4], lines[i], next[i])) return false;
    for (int i = 0; i < 4; ++i)
      if ((next[i] - detection.corners[i]).norm() > std::max(2.0, 0.6 * cell_px)) return false;  // the fit ran away
    corners = next;
  }
  detection.corners = corners;
  detection.centre = DiagonalIntersection(corners);
  detection.refined = true;
  detection.edge_rms = std::sqrt(rms_sum / std::max(1, samples_used));
  detection.sharpness = sharpness_count > 0 ? sharpness_sum / sharpness_count : 0;
  detection.edge_samples = samples_used;
  detection.edge_points = side_points;
  return true;
}

bool RecomputeCorners(TagDetection& detection, const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& undistort,
                      const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& distort) {
  std::array<Line, 4> lines;
  for (int side = 0; side < 4; ++side) {
    if (detection.edge_points[side].size() < 5) return false;
    std::vector<Eigen::Vector2d> straight;
    for (const auto& p : detection.edge_points[side]) straight.push_back(undistort(p));
    FitLine(straight, lines[side]);
  }
  std::array<Eigen::Vector2d, 4> corners;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector2d c;
    if (!Intersect(lines[(i + 3) % 4], lines[i], c)) return false;
    corners[i] = distort(c);
  }
  detection.corners = corners;
  std::array<Eigen::Vector2d, 4> straight_corners;
  for (int i = 0; i < 4; ++i) straight_corners[i] = undistort(corners[i]);
  // The centre is the diagonals' intersection where the tag's image is a true projection.
  detection.centre = distort(DiagonalIntersection(straight_corners));
  return true;
}

cv::Mat Tag36h11Bitmap(int id) {
  apriltag_family_t* family = tag36h11_create();
  if (id < 0 || id >= static_cast<int>(family->ncodes)) {
    tag36h11_destroy(family);
    throw std::out_of_range("tag36h11 has no tag id " + std::to_string(id));
  }
  image_u8_t* tag = apriltag_to_image(family, id);
  cv::Mat bitmap(tag->height, tag->width, CV_8U);
  for (int y = 0; y < tag->height; ++y)
    for (int x = 0; x < tag->width; ++x) bitmap.at<uint8_t>(y, x) = tag->buf[y * tag->stride + x];
  // image_u8_destroy lives in libapriltag-utils, which is not linked; it is these two frees.
  std::free(tag->buf);
  std::free(tag);
  tag36h11_destroy(family);
  return bitmap;
}

int Tag36h11BorderCells() { return 8; }

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
};

TagDetector::TagDetector(TagDetectorOptions options) : impl_(std::make_unique<Impl>()), options_(options) {
  impl_->family = tag36h11_create();
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family, 2);
  impl_->detector->quad_decimate = options.quad_decimate;
  impl_->detector->quad_sigma = options.quad_sigma;
  impl_->detector->nthreads = options.threads;
  impl_->detector->refine_edges = true;
}

TagDetector::~TagDetector() {
  apriltag_detector_destroy(impl_->detector);
  tag36h11_destroy(impl_->family);
}

std::vector<TagDetection> TagDetector::Detect(const cv::Mat& image) const {
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else
    gray = image;
  if (gray.depth() != CV_8U) gray.convertTo(gray, CV_8U);
  if (!gray.isContinuous()) gray = gray.clone();
  image_u8_t frame{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]), gray.data};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &frame);
  std::map<int, TagDetection> by_id;
  const int border_cells = impl_->family->width_at_border;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->hamming > options_.max_hamming) continue;
    TagDetection tag;
    tag.id = det->id;
    tag.hamming = det->hamming;
    tag.decision_margin = det->decision_margin;
    for (int k = 0; k < 4; ++k)
      tag.corners[k] = Eigen::Vector2d(det->p[k][0] - kAprilTagPixelOffset, det->p[k][1] - kAprilTagPixelOffset);
    tag.centre = DiagonalIntersection(tag.corners);
    double perimeter = 0;
    for (int k = 0; k < 4; ++k) perimeter += (tag.corners[(k + 1) % 4] - tag.corners[k]).norm();
    if (options_.refine) RefineTagCorners(gray, perimeter / 4 / border_cells, tag);
    auto it = by_id.find(tag.id);
    if (it == by_id.end() || it->second.decision_margin < tag.decision_margin) by_id[tag.id] = tag;
  }
  apriltag_detections_destroy(found);
  std::vector<TagDetection> tags;
  for (auto& [id, tag] : by_id) tags.push_back(tag);
  return tags;
}

}  // namespace skjump
