#include "vision/landmark_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vision/background_model.h"
#include "vision/marker_detector.h"
#include "vision/patch_match.h"

namespace skjump {
namespace {

const double kNaN = std::nan("");

// 0 below lo, 1 above hi, linear between.
double Ramp(double x, double lo, double hi) {
  if (!std::isfinite(x)) return 0;
  return std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
}

struct Point {
  int index = 0;               // into names / series
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  // last position (or prediction while lost)
  Eigen::Vector2d v = Eigen::Vector2d::Zero();  // motion per frame step
  bool has_v = false;
  cv::Mat adaptive, reference;
  bool lost = false;
  bool marker = false;         // tracked as a joint marker (seed template = marker look)
  double cap = 1;              // seed quality
  bool hidden_seed = false;    // the seed showed the empty scene (hidden): missing until re-acquired
  // Per-step scratch.
  Eigen::Vector2d candidate = Eigen::Vector2d::Zero();
  double q = 0;
  bool fail = false;
  double ncc_adapt = 0;
};

struct Segment {
  int a = -1, b = -1;  // indices into points
  double length = kNaN;  // reference length (px)
};

class Tracker {
 public:
  Tracker(const FrameSource& frames, int frame_count, int seed_frame, const std::vector<std::string>& names,
          const std::vector<Eigen::Vector2d>& seeds, const TrackerOptions& options, const TrackProgress& progress)
      : frames_(frames), seed_frame_(seed_frame), names_(names), seeds_(seeds), options_(options), progress_(progress) {
    first_ = std::max(0, options.first_frame);
    last_ = options.last_frame < 0 ? frame_count - 1 : std::min(options.last_frame, frame_count - 1);
    if (names.size() != seeds.size()) throw std::invalid_argument("TrackLandmarks: names and seeds differ in size");
    if (seed_frame < first_ || seed_frame > last_) throw std::invalid_argument("TrackLandmarks: seed frame outside the range");
  }

  TrackResult Run() {
    std::vector<int> frame_numbers;
    for (int f = first_; f <= last_; ++f) frame_numbers.push_back(f);
    result_.series = LandmarkSeries::Empty(names_, frame_numbers, LandmarkUnit::kPixels);
    const cv::Mat seed_image = Grey(frames_(seed_frame_)).clone();
    width_ = seed_image.cols;
    height_ = seed_image.rows;
    scale_ = width_ / 640.0;
    half_ = options_.template_half > 0 ? options_.template_half : std::clamp(int(std::lround(6 * scale_)), 5, 14);
    if (options_.use_background && last_ - first_ + 1 >= 9) BuildBackground();
    InitialisePoints(seed_image);
    total_ = last_ - first_;
    if (options_.direction != TrackDirection::kBackward) Sweep(+1);
    if (options_.direction != TrackDirection::kForward) Sweep(-1);
    Summarise();
    return std::move(result_);
  }

 private:
  void BuildBackground() {
    const int count = std::min(25, last_ - first_ + 1);
    std::vector<cv::Mat> samples;
    for (int i = 0; i < count; ++i) {
      const int f = first_ + static_cast<int>(std::lround(double(i) * (last_ - first_) / std::max(1, count - 1)));
      samples.push_back(frames_(f).clone());
    }
    background_ = MedianBackground(samples);
    // Sensor noise from the seed frame's difference to the empty scene (most pixels are scene).
    cv::Mat grey, diff;
    const cv::Mat& seed = frames_(seed_frame_);
    if (seed.channels() == 3)
      cv::cvtColor(seed, grey, cv::COLOR_BGR2GRAY);
    else
      grey = seed;
    cv::absdiff(grey, background_, diff);
    std::vector<uint8_t> values(diff.begin<uint8_t>(), diff.end<uint8_t>());
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    const double sigma = 1.4826 * values[values.size() / 2];
    background_threshold_ = std::max(5.0, 3.5 * sigma);
  }

  // The frame in grey (converted once per frame; grey input is used as it is).
  const cv::Mat& Grey(const cv::Mat& frame) {
    if (frame.type() == CV_8UC1) return frame;
    cv::cvtColor(frame, grey_, cv::COLOR_BGR2GRAY);
    return grey_;
  }

  // Mean grey difference from the empty scene around p (infinite without a scene model).
  double BackgroundDifference(const cv::Mat& image, const Eigen::Vector2d& p) const {
    if (background_.empty()) return std::numeric_limits<double>::infinity();
    return DifferenceFromBackground(image, background_, p, std::max(1.5, 0.35 * half_));
  }
  bool ShowsBackground(const cv::Mat& image, const Eigen::Vector2d& p) const {
    return BackgroundDifference(image, p) < background_threshold_;
  }

  // How much the neighbourhood of p looks like a whole marker (disc and ring), in NCC: a marker
  // half behind the barrier or another limb scores low; one cut by the image border is judged
  // on its part inside the image.
  double MarkerVisibility(const cv::Mat& image, const Eigen::Vector2d& p) const {
    if (generic_marker_.empty()) return 1;
    return NccInside(SamplePatch(image, p, half_), generic_marker_, p, image.size(),
                     std::min<double>(half_, 1.8 * marker_radius_ + 0.5));
  }

  bool Inside(const Eigen::Vector2d& p) const {
    // Up to a pixel beyond the border still counts: a marker whose centre is on the last
    // pixel column is still seen, and its estimate may land just outside.
    return p.allFinite() && p.x() >= -1.5 && p.y() >= -1.5 && p.x() <= width_ + 0.5 && p.y() <= height_ + 0.5;
  }

  void InitialisePoints(const cv::Mat& image) {
    const double min_r = 1.0 * scale_, max_r = 12 * scale_;
    std::vector<MarkerFit> fits(names_.size());
    int on_marker = 0, seeded = 0;
    for (size_t i = 0; i < names_.size(); ++i) {
      if (!seeds_[i].allFinite()) continue;
      if (!Inside(seeds_[i])) throw std::invalid_argument("TrackLandmarks: seed outside the image");
      ++seeded;
      fits[i] = FitMarker(image, seeds_[i], std::max(1.0, min_r), max_r, 50);
      if (fits[i].is_marker) ++on_marker;
    }
    result_.marked = options_.markers == MarkerMode::kOn || (options_.markers == MarkerMode::kAuto && on_marker >= 4 &&
                                                              on_marker * 2 > seeded);
    // The generic marker look: average of the seeds that are on markers.
    cv::Mat generic;
    if (result_.marked) {
      int n = 0;
      for (size_t i = 0; i < names_.size(); ++i)
        if (fits[i].is_marker) {
          const cv::Mat patch = SamplePatch(image, fits[i].centre, half_);
          generic = generic.empty() ? patch.clone() : generic + patch;
          ++n;
        }
      if (n > 0) generic /= n;
      generic_marker_ = generic;
      std::vector<double> radii;
      for (size_t i = 0; i < names_.size(); ++i)
        if (fits[i].is_marker) radii.push_back(fits[i].radius);
      if (!radii.empty()) {
        std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
        marker_radius_ = radii[radii.size() / 2];
      }
    }
    const int row = seed_frame_ - first_;
    for (size_t i = 0; i < names_.size(); ++i) {
      if (!seeds_[i].allFinite()) continue;
      Point point;
      point.index = static_cast<int>(i);
      PointTrackReport report;
      report.name = names_[i];
      report.seed = seeds_[i];
      report.used = seeds_[i];
      const bool hidden = ShowsBackground(image, seeds_[i]);
      if (result_.marked && fits[i].is_marker) {
        point.marker = true;
        report.on_marker = true;
        if ((fits[i].centre - seeds_[i]).norm() > 0.75) {
          report.used = fits[i].centre;
          result_.warnings.push_back("seed of " + names_[i] + " moved " + Fixed((fits[i].centre - seeds_[i]).norm()) +
                                     " px onto its marker's centre");
        }
      } else if (hidden) {
        // Not visible on the seed frame: missing there, looked for (with the markers' common
        // look when the clip is marked) where its neighbours carry it.
        report.seed_quality = 0;
        report.seed_problem = "the seed looks like the empty scene (hidden, e.g. behind the barrier, or off the body)";
        point.lost = true;
        point.marker = result_.marked;
        point.hidden_seed = true;
      } else if (result_.marked) {
        report.seed_quality = 0.3;
        report.seed_problem = "no marker at the seed although the clip has markers (nearest marker-like blob " +
                              Fixed((fits[i].centre - seeds_[i]).norm()) + " px away)";
      }
      point.cap = point.hidden_seed ? 1.0 : report.seed_quality;
      point.p = report.used;
      point.reference = point.marker && (point.lost || !fits[i].is_marker) && !generic.empty()
                            ? generic.clone()
                            : SamplePatch(image, point.p, half_);
      point.adaptive = point.reference.clone();
      if (!point.lost) {
        result_.series.points[i][row] = point.p;
        result_.series.quality[i][row] = point.cap;
      } else {
        result_.series.quality[i][row] = 0;
      }
      if (!report.seed_problem.empty()) result_.warnings.push_back("seed of " + names_[i] + ": " + report.seed_problem);
      result_.points.push_back(report);
      seed_points_.push_back(point);
    }
    // Segments and their reference lengths from the seed frame (only trusted seeds).
    for (const auto& [a_name, b_name] : options_.segments) {
      Segment segment;
      for (size_t k = 0; k < seed_points_.size(); ++k) {
        if (names_[seed_points_[k].index] == a_name) segment.a = static_cast<int>(k);
        if (names_[seed_points_[k].index] == b_name) segment.b = static_cast<int>(k);
      }
      if (segment.a < 0 || segment.b < 0) continue;
      const Point& a = seed_points_[segment.a];
      const Point& b = seed_points_[segment.b];
      if (a.cap >= 1 && b.cap >= 1 && !a.lost && !b.lost) segment.length = (a.p - b.p).norm();
      seed_segments_.push_back(segment);
    }
  }

  static std::string Fixed(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", value);
    return text;
  }

  int Radius(const Point& point) const {
    if (options_.search_radius > 0) return options_.search_radius;
    return static_cast<int>(std::lround(3 + 2 * scale_ + 0.4 * point.v.norm()));
  }

  // The first step of a sweep: the athlete's common motion from a wide search of every point.
  void InitialiseMotion(std::vector<Point>& points, const cv::Mat& image) {
    const int wide = static_cast<int>(std::lround(0.04 * width_)) + 4;
    std::vector<double> du, dv;
    for (const Point& point : points) {
      if (point.lost) continue;
      const NccMatch match = SearchNcc(image, point.adaptive, point.p, wide);
      if (match.found && match.score >= 0.7 && match.score - match.second_score > 0.05) {
        du.push_back(match.position.x() - point.p.x());
        dv.push_back(match.position.y() - point.p.y());
      }
    }
    Eigen::Vector2d common = Eigen::Vector2d::Zero();
    if (!du.empty()) {
      std::nth_element(du.begin(), du.begin() + du.size() / 2, du.end());
      std::nth_element(dv.begin(), dv.begin() + dv.size() / 2, dv.end());
      common = Eigen::Vector2d(du[du.size() / 2], dv[dv.size() / 2]);
    }
    for (Point& point : points) {
      point.v = common;
      point.has_v = true;
    }
  }

  void Sweep(int step) {
    std::vector<Point> points = seed_points_;
    std::vector<Segment> segments = seed_segments_;
    cv::Mat previous = Grey(frames_(seed_frame_)).clone();
    bool first_step = true;
    for (int f = seed_frame_ + step; f >= first_ && f <= last_; f += step) {
      const cv::Mat& image = Grey(frames_(f));
      if (first_step) InitialiseMotion(points, image);
      first_step = false;
      Step(points, segments, previous, image);
      const int row = f - first_;
      for (const Point& point : points) {
        if (point.lost) {
          result_.series.quality[point.index][row] = 0;
          continue;
        }
        result_.series.points[point.index][row] = point.p;
        result_.series.quality[point.index][row] = point.q;
      }
      previous = image.clone();
      ++done_;
      if (progress_) progress_(done_, total_);
    }
  }

  void Step(std::vector<Point>& points, std::vector<Segment>& segments, const cv::Mat& previous, const cv::Mat& image) {
    // 1-3: search and refine every tracked point.
    for (Point& point : points) {
      point.fail = false;
      if (point.lost) continue;
      const Eigen::Vector2d predicted = point.p + point.v;
      const NccMatch match = SearchNcc(image, point.adaptive, predicted, Radius(point));
      if (!match.found || match.score < 0.3) {
        point.fail = true;
        continue;
      }
      Eigen::Vector2d position = match.position;
      const LkResult lk = RefineLucasKanade(image, point.adaptive, position, 10, 1.5);
      if (lk.converged) position = lk.position;
      const LkResult drift = RefineLucasKanade(image, point.reference, position, 10, 1.5);
      const double accept = point.marker ? 0.6 : 0.85;
      if (drift.converged && drift.ncc >= accept && (drift.position - position).norm() <= 1.0) position = drift.position;
      const cv::Mat look = SamplePatch(image, position, half_);
      point.ncc_adapt = NccInside(look, point.adaptive, position, image.size());
      const double marker_look = point.marker ? MarkerVisibility(image, position) : 1.0;
      // 4: forward-backward: the new look, searched for in the previous frame.
      const NccMatch back = SearchNcc(previous, look, point.p, 2);
      double fb = 1e9;
      if (back.found) {
        const LkResult back_lk = RefineLucasKanade(previous, look, back.position, 10, 1.5);
        fb = ((back_lk.converged ? back_lk.position : back.position) - point.p).norm();
      }
      double q = std::min(Ramp(point.ncc_adapt, 0.5, 0.8), 1 - Ramp(fb, 0.4, 1.5));
      const double background = BackgroundDifference(image, position);
      q = std::min(q, Ramp(background, background_threshold_, 1.6 * background_threshold_));
      if (point.marker) q = std::min(q, Ramp(marker_look, 0.6, 0.85));
      // Beyond the pixel area: kept (it may be the last glimpse) but not trusted.
      if (position.x() < -0.75 || position.y() < -0.75 || position.x() > width_ - 0.25 || position.y() > height_ - 0.25)
        q = std::min(q, 0.3);
      point.candidate = position;
      point.q = q;
      point.fail = point.ncc_adapt < 0.4 || fb > 2.5 || background < background_threshold_ ||
                   marker_look < 0.4 || !Inside(position);
    }
    // Plausibility of segment lengths among the points that were found.
    std::vector<double> plausible(points.size(), -1);  // best segment term per point, -1 = none evaluated
    for (Segment& segment : segments) {
      Point& a = points[segment.a];
      Point& b = points[segment.b];
      if (a.lost || b.lost || a.fail || b.fail) continue;
      const double length = (a.candidate - b.candidate).norm();
      if (!std::isfinite(segment.length)) {
        if (a.q >= kFlaggedQuality && b.q >= kFlaggedQuality && a.cap >= 1 && b.cap >= 1) segment.length = length;
        continue;
      }
      const double slack = 1.0 * scale_;
      const double deviation = std::max(0.0, std::abs(length - segment.length) - slack) / segment.length;
      const double tol = options_.length_tolerance;
      const double term = 1 - Ramp(deviation, tol, 2 * tol);
      plausible[segment.a] = std::max(plausible[segment.a], term);
      plausible[segment.b] = std::max(plausible[segment.b], term);
    }
    // Commit the tracked points.
    std::vector<Eigen::Vector2d> moved(points.size(), Eigen::Vector2d(kNaN, kNaN));
    for (size_t k = 0; k < points.size(); ++k) {
      Point& point = points[k];
      if (point.lost) continue;
      if (plausible[k] >= 0) {
        point.q = std::min(point.q, plausible[k]);
        if (plausible[k] <= 0) point.fail = true;
      }
      if (point.fail) {
        point.lost = true;
        point.q = 0;
        continue;
      }
      const Eigen::Vector2d motion = point.candidate - point.p;
      moved[k] = motion;
      point.v = point.has_v ? 0.6 * motion + 0.4 * point.v : motion;
      point.has_v = true;
      point.p = point.candidate;
      point.q = std::min(point.q, point.cap);
      if (point.ncc_adapt >= 0.6) point.adaptive = SamplePatch(image, point.p, half_);
    }
    // Lost points: follow their neighbours, and look for them again.
    Eigen::Vector2d mean_motion = Eigen::Vector2d::Zero();
    int moving = 0;
    for (const auto& m : moved)
      if (m.allFinite()) {
        mean_motion += m;
        ++moving;
      }
    if (moving) mean_motion /= moving;
    for (size_t k = 0; k < points.size(); ++k) {
      Point& point = points[k];
      if (!point.lost || moved[k].allFinite()) continue;
      Eigen::Vector2d motion = Eigen::Vector2d::Zero();
      int n = 0;
      for (const Segment& segment : segments) {
        const int other = segment.a == int(k) ? segment.b : segment.b == int(k) ? segment.a : -1;
        if (other >= 0 && moved[other].allFinite()) {
          motion += moved[other];
          ++n;
        }
      }
      motion = n ? Eigen::Vector2d(motion / n) : moving ? mean_motion : point.v;
      point.v = motion;
      point.p += motion;  // where it should be now
      Reacquire(point, static_cast<int>(k), points, segments, image);
    }
  }

  void Reacquire(Point& point, int k, const std::vector<Point>& points, const std::vector<Segment>& segments,
                 const cv::Mat& image) {
    const Eigen::Vector2d predicted = point.p;
    const int radius = static_cast<int>(std::lround((point.marker ? 4 : 3) * scale_ + 2));
    const NccMatch match = SearchNcc(image, point.reference, predicted, radius);
    if (!match.found || !Inside(match.position)) return;
    const LkResult lk = RefineLucasKanade(image, point.reference, match.position, 10, 1.5);
    const Eigen::Vector2d position = lk.converged ? lk.position : match.position;
    const double ncc = point.marker ? MarkerVisibility(image, position)
                                    : NccInside(SamplePatch(image, position, half_), point.reference, position, image.size());
    if (ncc < (point.marker ? 0.85 : 0.9) || ShowsBackground(image, position)) return;
    // Not another landmark's marker.
    for (size_t other = 0; other < points.size(); ++other)
      if (int(other) != k && !points[other].lost && (points[other].p - position).norm() < 0.7 * half_) return;
    // Plausible with respect to its tracked neighbours.
    for (const Segment& segment : segments) {
      const int other = segment.a == k ? segment.b : segment.b == k ? segment.a : -1;
      if (other < 0 || points[other].lost || !std::isfinite(segment.length)) continue;
      const double length = (position - points[other].p).norm();
      if (std::abs(length - segment.length) > options_.length_tolerance * segment.length + scale_) return;
    }
    point.lost = false;
    point.p = position;
    point.q = std::min(point.marker ? Ramp(ncc, 0.6, 0.85) : Ramp(ncc, 0.5, 0.8), point.cap);
    point.adaptive = SamplePatch(image, position, half_);
  }

  void Summarise() {
    for (PointTrackReport& report : result_.points) {
      const int i = result_.series.IndexOf(report.name);
      double sum = 0;
      for (size_t r = 0; r < result_.series.rows(); ++r) {
        if (result_.series.points[i][r].allFinite()) {
          ++report.frames_tracked;
          const double q = result_.series.quality[i][r];
          sum += q;
          if (q < kFlaggedQuality) ++report.frames_flagged;
        } else {
          ++report.frames_lost;
        }
      }
      report.mean_quality = report.frames_tracked ? sum / report.frames_tracked : 0;
    }
  }

  const FrameSource& frames_;
  int seed_frame_;
  std::vector<std::string> names_;
  std::vector<Eigen::Vector2d> seeds_;
  TrackerOptions options_;
  TrackProgress progress_;
  int first_ = 0, last_ = 0, total_ = 0, done_ = 0;
  int width_ = 0, height_ = 0, half_ = 6;
  double scale_ = 1;
  cv::Mat background_;
  cv::Mat grey_;
  cv::Mat generic_marker_;     // the markers' common look (average of the seeds on markers)
  double marker_radius_ = 0;   // px, disc radius of the markers (median over the seeds)
  double background_threshold_ = 8;
  std::vector<Point> seed_points_;
  std::vector<Segment> seed_segments_;
  TrackResult result_;
};

}  // namespace

TrackResult TrackLandmarks(const FrameSource& frames, int frame_count, int seed_frame, const std::vector<std::string>& names,
                           const std::vector<Eigen::Vector2d>& seeds, const TrackerOptions& options,
                           const TrackProgress& progress) {
  Tracker tracker(frames, frame_count, seed_frame, names, seeds, options, progress);
  return tracker.Run();
}

}  // namespace skjump
