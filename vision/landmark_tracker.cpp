#include "vision/landmark_tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vision/background_model.h"
#include "vision/limb_model_fit.h"
#include "vision/marker_detector.h"
#include "vision/patch_match.h"
#include "vision/reacquisition.h"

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
  double own_mask = 0;         // px, its own marker's extent on the seed frame (a band's half-length)
  double cap = 1;              // seed quality
  bool hidden_seed = false;    // the seed showed the empty scene (hidden): missing until re-acquired
  Eigen::Vector2d seed_p = Eigen::Vector2d(kNaN, kNaN);  // position on the seed frame (NaN if hidden)
  // Re-acquired in this frame and not yet confirmed: its row is written only when the next
  // frame tracks it cleanly (the forward-backward check between the two frames).
  bool probation = false;
  int pending_row = -1;
  double pending_q = 0;
  Eigen::Vector2d pending_p = Eigen::Vector2d::Zero();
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
    const cv::Mat seed_image = Grey(frames_(seed_frame_));
    width_ = seed_image.cols;
    height_ = seed_image.rows;
    scale_ = ImageScale();
    half_ = options_.template_half > 0 ? options_.template_half : std::clamp(int(std::ceil(6 * scale_ - 1e-9)), 5, 14);
    if (options_.use_background && last_ - first_ + 1 >= 9) BuildBackground();
    InitialisePoints(seed_image);
    total_ = last_ - first_;
    if (result_.marked || !TrackByLimbModel()) {
      if (options_.direction != TrackDirection::kBackward) Sweep(+1);
      if (options_.direction != TrackDirection::kForward) Sweep(-1);
    }
    Summarise();
    return std::move(result_);
  }

 private:
  // Without markers the limbs have no texture to follow: when all seven points are seeded on
  // the body, they come from fitting the articulated limb model instead (vision/limb_model_fit.h),
  // which needs the empty scene.
  bool TrackByLimbModel() {
    if (!options_.use_background) return false;
    std::array<int, 7> index{};
    LimbLandmarks seeds;
    for (size_t k = 0; k < kLandmarkNames.size(); ++k) {
      const auto at = std::find(names_.begin(), names_.end(), kLandmarkNames[k]);
      if (at == names_.end() || !seeds_[at - names_.begin()].allFinite()) return false;
      index[k] = static_cast<int>(at - names_.begin());
      seeds[k] = seeds_[index[k]];
    }
    const auto step_done = [this] {
      ++done_;
      if (progress_) progress_(done_, total_);
    };
    RefinedSeeds refined;
    if (!TrackWithLimbModel(frames_, first_, last_, seed_frame_, options_.direction, index, seeds, result_.series,
                            step_done, &refined))
      return false;
    // The fit moved the seeds onto the limbs' centre lines: reported like a seed snapped to its
    // marker. A thin part (the ski) may have looked like the empty scene to the patch test: when
    // the outline placed it and the model's look at the seed frame shows it, it is on the body.
    // When the model's look shows it but the outline did not place it on the athlete, it is off
    // the body: every frame of it is capped, as a bad seed is. (Hidden there, e.g. at the
    // barrier's end, the model flags it itself until it is seen.)
    const int row = seed_frame_ - first_;
    for (PointTrackReport& report : result_.points) {
      const int i = result_.series.IndexOf(report.name);
      const int k = int(std::find(index.begin(), index.end(), i) - index.begin());
      report.used = result_.series.points[i][row];
      const bool shown = result_.series.quality[i][row] >= kFlaggedQuality;
      const bool confirmed = k < 7 && refined.measured[k] && shown;
      // (Body joints only: the ski's thin ends and the toe fool the patch test near the barrier.)
      if (!report.seed_problem.empty() && !confirmed && shown && k < 4)
        for (double& q : result_.series.quality[i]) q = std::min(q, report.seed_quality);
      if (!report.seed_problem.empty() && confirmed) {
        const std::string old_warning = "seed of " + report.name + ": " + report.seed_problem;
        std::erase(result_.warnings, old_warning);
        report.seed_problem.clear();
        report.seed_quality = 1;
      }
      if ((report.used - report.seed).norm() > 1.5)
        result_.warnings.push_back("seed of " + report.name + " moved " + Fixed((report.used - report.seed).norm()) +
                                   " px onto the limb's centre line");
    }
    return true;
  }

  void BuildBackground() {
    std::vector<cv::Mat> samples;
    for (int f : BackgroundSampleFrames(first_, last_)) samples.push_back(Grey(frames_(f)));
    background_ = MedianBackground(samples);
    // Sensor noise from the seed frame's difference to the empty scene (most pixels are scene):
    // the median absolute difference, from its histogram.
    const cv::Mat seed_image = Grey(frames_(seed_frame_));
    gain_ = SceneGain(seed_image, background_);
    cv::Mat lit, diff;
    background_.convertTo(lit, CV_8U, gain_);
    cv::absdiff(seed_image, lit, diff);
    std::array<size_t, 256> histogram{};
    for (int y = 0; y < diff.rows; ++y) {
      const uint8_t* row = diff.ptr<uint8_t>(y);
      for (int x = 0; x < diff.cols; ++x) ++histogram[row[x]];
    }
    const size_t middle = diff.total() / 2;
    int median = 0;
    for (size_t below = 0; below + histogram[median] <= middle; ++median) below += histogram[median];
    const double sigma = 1.4826 * median;
    background_threshold_ = std::max(5.0, 3.5 * sigma);
  }

  // The frame in grey: grey input shared as it is (the source does not write into a frame it
  // returned), colour converted into a new image.
  static cv::Mat Grey(const cv::Mat& frame) {
    if (frame.type() == CV_8UC1) return frame;
    cv::Mat grey;
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    return grey;
  }

  // Mean grey difference from the empty scene around p (infinite without a scene model).
  // Over a marker, its whole extent: a marker shows something of itself that differs from the
  // scene behind (its ring, or the limb around a white disc), even where its disc has the
  // scene's grey (a white disc before a banner's white stripe); a piece of the scene that merely
  // resembles it (the stripe itself) does not.
  double BackgroundDifference(const cv::Mat& image, const Eigen::Vector2d& p, bool marker = false) const {
    if (background_.empty()) return std::numeric_limits<double>::infinity();
    const double radius = marker && marker_radius_ > 0 ? MarkerMask() : std::max(1.5, 0.35 * half_);
    return DifferenceFromBackground(image, background_, p, radius, gain_);
  }
  bool ShowsBackground(const cv::Mat& image, const Eigen::Vector2d& p) const {
    return BackgroundDifference(image, p) < background_threshold_;
  }

  // How much the neighbourhood of p looks like a whole marker (disc and ring), in NCC: a marker
  // half behind the barrier or another limb scores low; one cut by the image border is judged
  // on its part inside the image.
  // Its own seed look counts as well as the common one: a marker without a ring (a white disc,
  // a tape band across the limb) is seen with what surrounds it at that joint, which the other
  // joints' markers do not share.
  double MarkerVisibility(const cv::Mat& image, const Eigen::Vector2d& p, const cv::Mat& own = {}) const {
    if (generic_marker_.empty()) return 1;
    const cv::Mat patch = SamplePatch(image, p, half_);
    const double common = NccInside(patch, generic_marker_, p, image.size(), MarkerMask());
    if (own.empty() || own.size() != patch.size()) return common;
    return std::max(common, NccInside(patch, own, p, image.size(), MarkerMask()));
  }
  // px, the disc of a marker point's templates that is compared (the marker itself: disc and
  // ring); what lies beyond is the scene passing behind it (a banner's stripes, the table's end)
  // and must not pull the match. 0 = the whole template (points not on markers).
  double MarkerMask() const { return marker_mask_ > 0 ? marker_mask_ : std::min<double>(half_, 1.8 * marker_radius_ + 0.5); }
  double Mask(const Point& point) const {
    return point.marker && marker_radius_ > 0 ? std::max(MarkerMask(), point.own_mask) : 0.0;
  }

  // px, how far the marker seen in `patch` (sampled on its centre) reaches: the bright region
  // connected to the centre (above midway between the centre's grey and the patch's median),
  // plus a pixel. A disc gives its radius; a tape band its half-length, so that matching it on
  // the common extent alone (its width) does not let it slide along the band.
  static double OwnMarkerExtent(const cv::Mat& patch) {
    const int size = patch.cols, h = size / 2;
    std::vector<float> values(patch.begin<float>(), patch.end<float>());
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    const double level = 0.5 * (patch.at<float>(h, h) + values[values.size() / 2]);
    if (patch.at<float>(h, h) <= level) return 0;
    std::vector<uint8_t> seen(size_t(size) * size, 0);
    std::vector<cv::Point> stack = {{h, h}};
    seen[size_t(h) * size + h] = 1;
    double reach = 0;
    while (!stack.empty()) {
      const cv::Point at = stack.back();
      stack.pop_back();
      reach = std::max(reach, std::hypot(at.x - h, at.y - h));
      for (const cv::Point d : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
        const cv::Point next = at + d;
        if (next.x < 0 || next.y < 0 || next.x >= size || next.y >= size || seen[size_t(next.y) * size + next.x]) continue;
        seen[size_t(next.y) * size + next.x] = 1;
        if (patch.at<float>(next) > level) stack.push_back(next);
      }
    }
    return reach + 1;
  }

  bool Inside(const Eigen::Vector2d& p) const {
    // Up to a pixel beyond the border still counts: a marker whose centre is on the last
    // pixel column is still seen, and its estimate may land just outside.
    return p.allFinite() && p.x() >= -1.5 && p.y() >= -1.5 && p.x() <= width_ + 0.5 && p.y() <= height_ + 0.5;
  }

  // Sizes (templates, searches, marker radii) are tuned for an athlete 2.55 m of skis = 136 px
  // long (53 px per metre, the former 640 px synthetic view); the seeds' ski length gives the
  // video's scale, so a wider view at a larger image tracks alike. Without both ski seeds:
  // the image width relative to 640 px.
  double ImageScale() const {
    constexpr double kReferenceSkiPx = 136.3;
    Eigen::Vector2d tip(kNaN, kNaN), tail(kNaN, kNaN);
    for (size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == "ski_tip") tip = seeds_[i];
      if (names_[i] == "ski_tail") tail = seeds_[i];
    }
    const double ski = (tip - tail).norm();
    if (std::isfinite(ski) && ski > 20) return std::clamp(ski / kReferenceSkiPx, 0.3, 6.0);
    return width_ / 640.0;
  }

  // When most seeds sit on markers, the others may sit on fainter ones of the same kind (a tape
  // band on a lighter part of the suit, a marker on the ski's edge): each is fitted again within
  // the common marker size, and accepted at half the markers' typical contrast when centred on
  // its seed (within half a pixel, or 0.15 of a marker radius: a faint blob a pixel off may be
  // a lit patch of a light suit).
  void RefitFaintMarkers(const cv::Mat& image, double common, std::vector<MarkerFit>& fits) const {
    std::vector<double> contrasts;
    int seeded = 0;
    for (size_t i = 0; i < fits.size(); ++i) {
      seeded += seeds_[i].allFinite();
      if (fits[i].is_marker) contrasts.push_back(fits[i].contrast);
    }
    if (contrasts.size() < 4 || 2 * contrasts.size() <= size_t(seeded)) return;
    std::nth_element(contrasts.begin(), contrasts.begin() + contrasts.size() / 2, contrasts.end());
    const double faint = std::max(20.0, 0.5 * contrasts[contrasts.size() / 2]);
    for (size_t i = 0; i < fits.size(); ++i) {
      if (fits[i].is_marker || !seeds_[i].allFinite()) continue;
      const MarkerFit refit = FitMarker(image, seeds_[i], std::max(1.0, common / 1.5), 1.5 * common, faint);
      if (refit.is_marker && (refit.centre - seeds_[i]).norm() <= std::max(0.5, 0.15 * common)) fits[i] = refit;
    }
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
    }
    // The joint markers are of one size in one plane: a bright blob of another size (a lit
    // patch of the suit near a misplaced seed) is not one of them.
    std::vector<double> sizes;
    for (const MarkerFit& fit : fits)
      if (fit.is_marker) sizes.push_back(fit.radius);
    if (!sizes.empty()) {
      std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
      const double common = sizes[sizes.size() / 2];
      for (MarkerFit& fit : fits)
        if (fit.is_marker && (fit.radius > 1.5 * common || fit.radius < common / 1.5)) fit.is_marker = false;
      RefitFaintMarkers(image, common, fits);
    }
    for (const MarkerFit& fit : fits)
      if (fit.is_marker) ++on_marker;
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
      // Where the seeds' looks agree is the marker itself; where they differ, what lies around
      // it (limb, suit, scene): the per-pixel spread tells them apart for every marker style.
      if (n > 0) {
        marker_spread_ = cv::Mat::zeros(generic.size(), CV_32F);
        for (size_t i = 0; i < names_.size(); ++i)
          if (fits[i].is_marker) {
            cv::Mat d;
            cv::absdiff(SamplePatch(image, fits[i].centre, half_), generic, d);
            marker_spread_ = cv::max(marker_spread_, d);
          }
      }
      std::vector<double> radii;
      for (size_t i = 0; i < names_.size(); ++i)
        if (fits[i].is_marker) radii.push_back(fits[i].radius);
      if (!radii.empty()) {
        std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
        marker_radius_ = radii[radii.size() / 2];
      }
      // The fit's radius is that of the best contrast, inside the blurred edge; the disc's own
      // radius (what "the whole marker is seen" refers to) is the area above the level midway
      // between the disc and its dark ring, within the ring.
      if (!generic_marker_.empty() && marker_radius_ > 0) {
        const int h = generic_marker_.cols / 2;
        const double within = std::min<double>(h, 1.5 * marker_radius_ + 1);
        double top = -1e9, bottom = 1e9;
        for (int y = 0; y < generic_marker_.rows; ++y)
          for (int x = 0; x < generic_marker_.cols; ++x)
            if ((x - h) * (x - h) + (y - h) * (y - h) <= within * within) {
              top = std::max(top, double(generic_marker_.at<float>(y, x)));
              bottom = std::min(bottom, double(generic_marker_.at<float>(y, x)));
            }
        double area = 0;
        for (int y = 0; y < generic_marker_.rows; ++y)
          for (int x = 0; x < generic_marker_.cols; ++x)
            if ((x - h) * (x - h) + (y - h) * (y - h) <= within * within) {
              // Linear coverage of a pixel between the two levels (anti-aliased edge).
              area += std::clamp((generic_marker_.at<float>(y, x) - bottom) / std::max(1.0, top - bottom) * 2 - 0.5, 0.0, 1.0);
            }
        disc_radius_ = std::sqrt(area / M_PI);
      }
      if (!generic_marker_.empty()) {
        double top = 0, bottom = 0;
        cv::minMaxLoc(generic_marker_, &bottom, &top);
        marker_far_ = std::max(3 * background_threshold_, 0.25 * (top - bottom));
        marker_mask_ = MarkerExtent();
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
        // On a marked clip the landmark is the marker's centre, found to a few hundredths of a
        // pixel; a clicked seed is a few tenths off, and that offset would stay in every frame
        // (0.25 px moves the knee angle by about 1.5 deg at 50 px of athlete height).
        report.used = fits[i].centre;
        if ((fits[i].centre - seeds_[i]).norm() > 0.75) {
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
      if (point.marker && !point.lost && fits[i].is_marker)
        point.own_mask = std::min<double>(half_, OwnMarkerExtent(point.reference));
      if (!point.lost) point.seed_p = point.p;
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
    // The ski, the boot's toe on it and the ski's ends are one rigid body in the plane: links
    // used only to predict where a lost one of them is.
    auto find = [&](const char* name) {
      for (size_t k = 0; k < seed_points_.size(); ++k)
        if (names_[seed_points_[k].index] == name) return static_cast<int>(k);
      return -1;
    };
    for (const char* name : {"toe", "ski_tip", "ski_tail"})
      if (find(name) >= 0) rigid_group_.push_back(find(name));
    for (size_t i = 0; i < rigid_group_.size(); ++i)
      for (size_t j = i + 1; j < rigid_group_.size(); ++j) {
        const Point& a = seed_points_[rigid_group_[i]];
        const Point& b = seed_points_[rigid_group_[j]];
        if (a.cap < 1 || b.cap < 1 || a.lost || b.lost) continue;
        bool known = false;
        for (const Segment& s : seed_segments_)
          if ((s.a == rigid_group_[i] && s.b == rigid_group_[j]) || (s.a == rigid_group_[j] && s.b == rigid_group_[i]))
            known = true;
        if (!known) rigid_links_.push_back({rigid_group_[i], rigid_group_[j], (a.p - b.p).norm()});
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

  // Matched on its own disc, one marker looks much like another: the search stays within about
  // half the way to the nearest other landmark (the athlete moves as a whole, so the offsets
  // between landmarks change little from frame to frame), and of the peaks about as good as
  // the best, the nearest to the prediction is taken.
  NccMatch NearestMarkerMatch(const Point& point, const std::vector<Point>& points, const cv::Mat& image,
                              const Eigen::Vector2d& predicted) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Point& other : points)
      if (&other != &point && !other.lost) nearest = std::min(nearest, (other.p - point.p).norm());
    const int radius = std::max(2, std::min(Radius(point), int(std::floor(0.6 * nearest))));
    const std::vector<NccMatch> peaks = NccPeaks(image, point.adaptive, predicted, radius, 0.3, 6, Mask(point));
    if (peaks.empty()) return {};
    const NccMatch* chosen = &peaks.front();
    for (const NccMatch& peak : peaks)
      if (peak.score >= peaks.front().score - 0.15 &&
          (peak.position - predicted).norm() < (chosen->position - predicted).norm())
        chosen = &peak;
    return *chosen;
  }

  // The first step of a sweep: the athlete's common motion from a wide search of every point.
  // Markers look alike, so one point's best peak may be its neighbour's marker: the motion is
  // the one most points agree on (each point's peaks voting, weighted by their NCC), the
  // constellation being unique where its members are not.
  void InitialiseMotion(std::vector<Point>& points, const cv::Mat& image) {
    const int wide = static_cast<int>(std::lround(0.04 * width_)) + 4;
    std::vector<std::pair<Eigen::Vector2d, double>> offsets;  // (motion, score) of every peak
    std::vector<size_t> owner;
    for (size_t k = 0; k < points.size(); ++k) {
      const Point& point = points[k];
      if (point.lost) continue;
      for (const NccMatch& peak : NccPeaks(image, point.adaptive, point.p, wide, 0.7, 8, Mask(point))) {
        offsets.emplace_back(peak.position - point.p, peak.score);
        owner.push_back(k);
      }
    }
    const double agree = 1.5 * scale_ + 0.5;  // px, peaks of one motion
    double best_support = 0;
    Eigen::Vector2d common = Eigen::Vector2d::Zero();
    for (const auto& offset : offsets) {
      const Eigen::Vector2d& motion = offset.first;
      // Each point counts once, with its best peak near this motion.
      std::vector<double> best(points.size(), 0);
      for (size_t j = 0; j < offsets.size(); ++j)
        if ((offsets[j].first - motion).norm() <= agree) best[owner[j]] = std::max(best[owner[j]], offsets[j].second);
      double support = 0;
      for (double b : best) support += b;
      if (support > best_support + 1e-9 || (support > best_support - 1e-9 && motion.norm() < common.norm())) {
        best_support = support;
        common = motion;
      }
    }
    // The agreeing peaks' median motion.
    std::vector<double> du, dv;
    for (const auto& offset : offsets)
      if ((offset.first - common).norm() <= agree) {
        du.push_back(offset.first.x());
        dv.push_back(offset.first.y());
      }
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
    // Last seen offsets between landmarks (from the seed frame on), for predicting a lost one.
    const size_t n = points.size();
    relation_.assign(n * n, Eigen::Vector2d(kNaN, kNaN));
    UpdateRelations(points);
    cv::Mat previous = Grey(frames_(seed_frame_));
    bool first_step = true;
    for (int f = seed_frame_ + step; f >= first_ && f <= last_; f += step) {
      const cv::Mat image = Grey(frames_(f));
      if (!background_.empty()) gain_ = SceneGain(image, background_);
      if (first_step) InitialiseMotion(points, image);
      first_step = false;
      row_ = f - first_;
      Step(points, segments, previous, image);
      const int row = row_;
      for (Point& point : points) {
        if (point.probation && point.pending_row != row) {
          // Re-acquired in the previous frame: confirmed when tracked cleanly into this one.
          if (!point.lost && point.q >= kFlaggedQuality) {
            result_.series.points[point.index][point.pending_row] = point.pending_p;
            result_.series.quality[point.index][point.pending_row] = point.pending_q;
          } else {
            point.lost = true;
          }
          point.probation = false;
          point.pending_row = -1;
        }
        if (point.lost || point.probation) {
          result_.series.quality[point.index][row] = 0;
          continue;
        }
        result_.series.points[point.index][row] = point.p;
        result_.series.quality[point.index][row] = point.q;
      }
      UpdateRelations(points);
      previous = image;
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
      const double mask = Mask(point);
      const NccMatch match = point.marker ? NearestMarkerMatch(point, points, image, predicted)
                                          : SearchNcc(image, point.adaptive, predicted, Radius(point), mask);
      if (!match.found || match.score < 0.3) {
        point.fail = true;
        continue;
      }
      Eigen::Vector2d position = match.position;
      const LkResult lk = RefineLucasKanade(image, point.adaptive, position, 10, 1.5, mask);
      if (lk.converged) position = lk.position;
      const LkResult drift = RefineLucasKanade(image, point.reference, position, 10, 1.5, mask);
      const double accept = point.marker ? 0.6 : 0.85;
      if (drift.converged && drift.ncc >= accept && (drift.position - position).norm() <= 1.0) position = drift.position;
      const cv::Mat look = SamplePatch(image, position, half_);
      point.ncc_adapt = NccInside(look, point.adaptive, position, image.size(), mask);
      const double marker_look = point.marker ? MarkerVisibility(image, position, point.reference) : 1.0;
      // 4: forward-backward: the new look, searched for in the previous frame.
      const NccMatch back = SearchNcc(previous, look, point.p, 2, mask);
      double fb = 1e9;
      if (back.found) {
        const LkResult back_lk = RefineLucasKanade(previous, look, back.position, 10, 1.5, mask);
        fb = ((back_lk.converged ? back_lk.position : back.position) - point.p).norm();
      }
      double q = std::min(Ramp(point.ncc_adapt, 0.5, 0.8), 1 - Ramp(fb, 0.4, 1.5));
      // A neighbourhood like the empty scene is not the athlete (a marker: its whole extent).
      const double background = BackgroundDifference(image, position, point.marker);
      q = std::min(q, Ramp(background, background_threshold_, 1.6 * background_threshold_));
      if (point.marker) q = std::min(q, Ramp(marker_look, 0.6, 0.85));
      // A marker partly behind a static object (the barrier's end) is not trusted: its centre
      // is biased, and the study counts it as hidden.
      const double occluded = point.marker ? OccludedFraction(image, position) : 0.0;
      if (occluded > 0) q = std::min(q, 0.3);
      // Likewise a marker whose disc (plus a pixel) is cut by the image border.
      if (point.marker && disc_radius_ > 0) {
        const double m = disc_radius_ + 0.5;  // half a pixel of slack for the estimated radius
        if (position.x() - m < 0 || position.y() - m < 0 || position.x() + m > width_ - 1 || position.y() + m > height_ - 1)
          q = std::min(q, 0.3);
      }
      // Beyond the pixel area: kept (it may be the last glimpse) but not trusted.
      if (position.x() < -0.75 || position.y() < -0.75 || position.x() > width_ - 0.25 || position.y() > height_ - 0.25)
        q = std::min(q, 0.3);
      point.candidate = position;
      point.q = q;
      point.fail = point.ncc_adapt < 0.4 || fb > 2.5 || background < background_threshold_ ||
                   marker_look < 0.4 || occluded > 0.4 || !Inside(position);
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

  // The offsets between landmarks tracked in this frame (kept from the last frame both were).
  void UpdateRelations(const std::vector<Point>& points) {
    const size_t n = points.size();
    for (size_t a = 0; a < n; ++a)
      for (size_t b = 0; b < n; ++b)
        if (a != b && !points[a].lost && !points[b].lost && !points[a].probation && !points[b].probation)
          relation_[a * n + b] = points[a].p - points[b].p;
  }

  // Fraction of the pixels within the marker's visibility margin (disc radius + 1 px, as the
  // study's "whole marker seen") where a marker would differ clearly from the empty scene but
  // the image shows the empty scene: the part of the marker hidden by something static in
  // front of it (the barrier). 0 without a scene model or markers.
  double OccludedFraction(const cv::Mat& image, const Eigen::Vector2d& p) const {
    if (background_.empty() || generic_marker_.empty() || disc_radius_ <= 0 || !p.allFinite()) return 0;
    const double reach = disc_radius_ + 1.0;
    const int h = generic_marker_.cols / 2;
    // Whole image pixels (a bilinear sample would mix a covered pixel with its neighbour),
    // over the marker's look (its ring reaches beyond the margin).
    const int x0 = std::max(0, int(std::ceil(p.x() - h))), x1 = std::min(width_ - 1, int(std::floor(p.x() + h)));
    const int y0 = std::max(0, int(std::ceil(p.y() - h))), y1 = std::min(height_ - 1, int(std::floor(p.y() + h)));
    if (x0 > x1 || y0 > y1) return 0;
    const int columns = x1 - x0 + 1;
    enum Look { kUntested, kMarker, kScene, kCovered, kPartly };
    std::vector<Look> looks(size_t(columns) * (y1 - y0 + 1), kUntested);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double dx = x - p.x(), dy = y - p.y();
        const double d = std::sqrt(dx * dx + dy * dy);
        // Not on the disc's edge, where a pixel's grey depends on the sub-pixel position.
        if (d > h || std::abs(d - disc_radius_) < 0.5) continue;
        // The marker's expected grey there: its common look, bilinear at the offset.
        const double tx = std::clamp(h + dx, 0.0, 2.0 * h), ty = std::clamp(h + dy, 0.0, 2.0 * h);
        const int ix = std::min(int(tx), 2 * h - 1), iy = std::min(int(ty), 2 * h - 1);
        const double fx = tx - ix, fy = ty - iy;
        const double expected = (1 - fx) * (1 - fy) * generic_marker_.at<float>(iy, ix) +
                                fx * (1 - fy) * generic_marker_.at<float>(iy, ix + 1) +
                                (1 - fx) * fy * generic_marker_.at<float>(iy + 1, ix) +
                                fx * fy * generic_marker_.at<float>(iy + 1, ix + 1);
        const double empty = gain_ * background_.at<uint8_t>(y, x);
        if (std::abs(expected - empty) < 3 * background_threshold_) continue;
        // Only the marker's own pixels have an expected grey: the disc, and beyond it where the
        // seeds agree (a ring; not the surroundings of a white disc).
        if (!marker_spread_.empty() && d > disc_radius_ + 0.5 && marker_spread_.at<float>(std::min(2 * h, int(std::lround(ty))),
                                                                std::min(2 * h, int(std::lround(tx)))) > marker_far_)
          continue;
        // Hidden: the scene is seen where the marker should be (a marker pixel that happens to
        // match the scene also matches the marker's look, and does not count). Where the
        // static object's edge runs through the pixel (the empty scene changes across it), the
        // object may cover only a fraction c of it, which then shows the mix c * scene +
        // (1 - c) * marker: covered at least half, and far from the marker's grey.
        const double seen = Grey(image, x, y);
        const double covered = (expected - seen) / (expected - empty);
        Look& look = looks[size_t(y - y0) * columns + (x - x0)];
        if (std::abs(seen - empty) < background_threshold_)
          look = std::abs(seen - expected) > marker_far_ ? kCovered : kScene;
        else if (std::abs(seen - expected) > marker_far_ && covered >= 0.5 && covered <= 1 && OnSceneEdge(x, y))
          look = kPartly;
        else
          look = kMarker;
      }
    int testable = 0, hidden = 0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double dx = x - p.x(), dy = y - p.y();
        const Look look = looks[size_t(y - y0) * columns + (x - x0)];
        if (dx * dx + dy * dy > reach * reach || look == kUntested) continue;
        ++testable;
        if (look == kCovered) ++hidden;
        if (look != kPartly) continue;
        // A marker's grey between its own and the scene's may be its edge (the look is an
        // average, and the lens bends it): partly covered only beside the covering object
        // itself, seen within 2 px over the inner ring (within the margin: the ring's outer edge
        // and the disc's blend into their surroundings).
        bool beside = false;
        for (int v = std::max(y0, y - 2); v <= std::min(y1, y + 2) && !beside; ++v)
          for (int u = std::max(x0, x - 2); u <= std::min(x1, x + 2) && !beside; ++u) {
            const Look other = looks[size_t(v - y0) * columns + (u - x0)];
            const double d = std::hypot(u - p.x(), v - p.y());
            beside = (other == kScene || other == kCovered) && d > disc_radius_ && d <= reach;
          }
        if (beside) ++hidden;
      }
    // One pixel may match the scene by chance (noise); two or more (and not a tiny share of a
    // large marker) is occlusion.
    if (testable < 6 || hidden < 2 || hidden < 0.05 * testable) return 0;
    return double(hidden) / testable;
  }

  // Whether the empty scene changes by more than the noise threshold across pixel (x, y),
  // horizontally or vertically: an edge of a static object runs through it.
  bool OnSceneEdge(int x, int y) const {
    auto at = [&](int u, int v) {
      return double(background_.at<uint8_t>(std::clamp(v, 0, height_ - 1), std::clamp(u, 0, width_ - 1)));
    };
    return std::max(std::abs(at(x + 1, y) - at(x - 1, y)), std::abs(at(x, y + 1) - at(x, y - 1))) > background_threshold_;
  }

  static double Grey(const cv::Mat& image, int x, int y) {
    if (image.type() == CV_8UC1) return image.at<uint8_t>(y, x);
    const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
    return 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
  }

  // px, how far from its centre a marker is itself: the radius out to which the seeds' looks
  // agree (a disc and its ring, concentric rings, a disc alone), beyond which their
  // surroundings differ. At least a pixel and a half beyond the bright disc (a match needs the
  // disc's edge and some of what surrounds it), at most the template.
  double MarkerExtent() const {
    if (marker_spread_.empty() || marker_radius_ <= 0) return 0;
    const int h = marker_spread_.cols / 2;
    std::vector<double> sum(h + 2, 0);
    std::vector<int> count(h + 2, 0);
    for (int y = 0; y < marker_spread_.rows; ++y)
      for (int x = 0; x < marker_spread_.cols; ++x) {
        const int k = static_cast<int>(std::lround(std::hypot(x - h, y - h)));
        if (k > h) continue;
        sum[k] += marker_spread_.at<float>(y, x);
        ++count[k];
      }
    int agree = 0;
    while (agree + 1 <= h && sum[agree + 1] <= marker_far_ * count[agree + 1]) ++agree;
    return std::clamp(agree + 0.5, marker_radius_ + 1.5, double(h));
  }

  // Where lost point k should be now, and how far to look: from the rigid ski group when two
  // of its members are tracked, else from a tracked neighbour (its segment length and the
  // direction last seen between them), else where the neighbours' motion carried it.
  struct Prediction {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double radius = 0;
  };
  Prediction Predict(const Point& point, int k, const std::vector<Point>& points, const std::vector<Segment>& segments) const {
    const size_t n = points.size();
    auto tracked = [&](int j) { return j != k && !points[j].lost && !points[j].probation; };
    Prediction prediction;
    prediction.position = point.p;
    prediction.radius = (point.marker ? 4 : 3) * scale_ + 2;
    if (point.seed_p.allFinite() &&
        std::find(rigid_group_.begin(), rigid_group_.end(), k) != rigid_group_.end()) {
      std::vector<Eigen::Vector2d> from, to;
      for (int j : rigid_group_)
        if (tracked(j) && points[j].seed_p.allFinite()) {
          from.push_back(points[j].seed_p);
          to.push_back(points[j].p);
        }
      if (const auto rigid = from.size() >= 2 ? FitRigid(from, to) : std::nullopt) {
        prediction.position = (*rigid)(point.seed_p);
        prediction.radius = 3 * scale_ + 2;
        return prediction;
      }
    }
    // The tracked neighbour with a known length whose offset was seen most recently is not
    // known; take the one with the shortest link (its direction is the best constrained).
    double best_length = std::numeric_limits<double>::infinity();
    auto consider = [&](const Segment& s) {
      const int other = s.a == k ? s.b : s.b == k ? s.a : -1;
      if (other < 0 || !tracked(other) || !std::isfinite(s.length)) return;
      const Eigen::Vector2d offset = relation_[k * n + other];
      if (!offset.allFinite() || offset.norm() < 1e-6 || s.length >= best_length) return;
      best_length = s.length;
      prediction.position = points[other].p + s.length * offset.normalized();
      // The segment may have turned while hidden: about 25 degrees either way.
      prediction.radius = std::max(prediction.radius, 0.45 * s.length);
    };
    for (const Segment& s : segments) consider(s);
    for (const Segment& s : rigid_links_) consider(s);
    return prediction;
  }

  void Reacquire(Point& point, int k, const std::vector<Point>& points, const std::vector<Segment>& segments,
                 const cv::Mat& image) {
    const Prediction prediction = Predict(point, k, points, segments);
    if (!Inside(prediction.position) && prediction.radius < 3 * half_) return;
    const int radius = static_cast<int>(std::ceil(prediction.radius));
    const cv::Mat& templ = point.reference;
    const double min_peak = point.marker ? 0.7 : 0.85;
    const std::vector<NccMatch> peaks = NccPeaks(image, templ, prediction.position, radius, min_peak, 8, Mask(point));
    std::vector<ReacquireCandidate> candidates;
    std::vector<double> looks;
    for (const NccMatch& peak : peaks) {
      ReacquireCandidate c;
      c.position = Eigen::Vector2d(kNaN, kNaN);
      if (Inside(peak.position)) {
        const LkResult lk = RefineLucasKanade(image, templ, peak.position, 10, 1.5, Mask(point));
        const Eigen::Vector2d position = lk.converged ? lk.position : peak.position;
        const double look = point.marker
                                ? MarkerVisibility(image, position, templ)
                                : NccInside(SamplePatch(image, position, half_), templ, position, image.size());
        const bool whole = point.marker ? OccludedFraction(image, position) == 0 : true;
        if (look >= (point.marker ? 0.85 : 0.9) && whole &&
            BackgroundDifference(image, position, point.marker) >= background_threshold_ &&
            position.x() >= 0 && position.y() >= 0 && position.x() <= width_ - 1 && position.y() <= height_ - 1) {
          c.position = position;
          c.score = look;
        }
      }
      candidates.push_back(c);
      looks.push_back(c.score);
    }
    std::vector<LengthConstraint> constraints;
    auto constrain = [&](const Segment& s) {
      const int other = s.a == k ? s.b : s.b == k ? s.a : -1;
      if (other < 0 || points[other].lost || points[other].probation || !std::isfinite(s.length)) return;
      constraints.push_back({points[other].p, s.length, options_.length_tolerance * s.length + scale_});
    };
    for (const Segment& s : segments) constrain(s);
    for (const Segment& s : rigid_links_) constrain(s);
    std::vector<Eigen::Vector2d> occupied;
    for (size_t other = 0; other < points.size(); ++other)
      if (int(other) != k && !points[other].lost) occupied.push_back(points[other].p);
    const double separation = std::max(0.7 * half_, 2.5 * marker_radius_);
    const CandidateChoice choice = ChooseCandidate(candidates, prediction.position, prediction.radius * 1.5, constraints,
                                                   occupied, separation, std::max(3.0, 0.25 * prediction.radius));
    if (choice.index < 0) return;
    const ReacquireCandidate& chosen = candidates[choice.index];
    point.lost = false;
    point.probation = true;
    point.pending_row = row_;
    point.p = chosen.position;
    point.v = Eigen::Vector2d::Zero();
    for (const Point& other : points)
      if (!other.lost && &other != &point && !other.probation) {
        point.v = other.v;  // the body's motion (a freshly seen point has no history)
        break;
      }
    point.q = std::min(point.marker ? Ramp(chosen.score, 0.6, 0.85) : Ramp(chosen.score, 0.5, 0.8), point.cap);
    point.pending_p = point.p;
    point.pending_q = point.q;
    point.adaptive = SamplePatch(image, point.p, half_);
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
  cv::Mat generic_marker_;     // the markers' common look (average of the seeds on markers)
  cv::Mat marker_spread_;      // per pixel of that look, the largest deviation of a seed's look from it
  double marker_mask_ = 0;     // px, radius of a marker's own look (MarkerExtent)
  double marker_radius_ = 0;   // px, disc radius of the markers (median over the seeds' best-contrast fits)
  double disc_radius_ = 0;     // px, the markers' disc radius to its edge (from their common look)
  double background_threshold_ = 8;
  double gain_ = 1;            // the light of the frame being tracked relative to the empty scene (SceneGain)
  // Grey difference from the markers' common look that no whole marker shows (the look is an
  // average over the seeds, and the compression blurs it): a quarter of its disc-to-ring
  // contrast, at least 3 noise thresholds.
  double marker_far_ = 0;
  std::vector<Point> seed_points_;
  std::vector<Segment> seed_segments_;
  std::vector<Segment> rigid_links_;     // toe / ski tip / ski tail pairs (not segments)
  std::vector<int> rigid_group_;         // indices into points of toe, ski tip, ski tail
  std::vector<Eigen::Vector2d> relation_;  // n x n, last seen p_a - p_b in this sweep
  int row_ = 0;                          // row of the frame being tracked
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
