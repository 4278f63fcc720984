#include "vision/limb_model_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include "vision/background_model.h"
#include "vision/limb_seeds.h"

namespace skjump {
namespace {

constexpr int kP = LimbPose::kParameters;
// Evaluations per level: the fit converges linearly (robust weights), to steps of 0.02 px by then.
constexpr int kEvaluations = 9;
// Share of the model's telling pixels showing the empty scene above which the fit is taken to
// sit on the background, not on the athlete (a part behind the barrier is a small share).
constexpr double kOffAthleteShare = 0.5;
using Vector = Eigen::Matrix<double, kP, 1>;
using Matrix = Eigen::Matrix<double, kP, kP>;

// 0 below lo, 1 above hi, linear between.
double Ramp(double x, double lo, double hi) { return std::clamp((x - lo) / (hi - lo), 0.0, 1.0); }

// How far (px) a turn of each segment by one radian moves the model: its length (the ski's
// half: it turns about the toe near its middle).
std::array<double, kLimbSegments> Swing(const LimbModel& m) { return {m.trunk, m.thigh, m.shank, m.foot, 0.5 * m.ski}; }

cv::Mat Region(const cv::Mat& frame, const cv::Rect& region, double sigma) {
  cv::Mat out;
  frame(region).convertTo(out, CV_32FC3);
  if (sigma > 0) cv::GaussianBlur(out, out, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}

// Geman-McClure: squared colour distance e2 costs e2 / (1 + e2 / c2), and pulls with weight
// 1 / (1 + e2 / c2)^2 (what the frame shows far from the model pulls hardly at all).
double Robust(double e2, double c2) { return e2 / (1 + e2 / c2); }
double RobustWeight(double e2, double c2) {
  const double d = 1 + e2 / c2;
  return 1 / (d * d);
}

double Distance(const cv::Vec3f& a, const cv::Vec3f& b) { return cv::norm(a - b); }

bool Inside(const Eigen::Vector2d& p, const cv::Size& size) {
  return p.x() >= 0 && p.y() >= 0 && p.x() <= size.width - 1 && p.y() <= size.height - 1;
}

// Quality of each landmark of `fit` (its pose set): how well the model fits at all (the share
// of its telling pixels the frame shows, among those where the frame shows it or something
// other than the empty scene), how much of the model's look around the landmark the frame
// really shows, and whether the frame shows more of the athlete there than the model explains.
// A pixel of the model tells when the model there differs clearly from the empty scene; it is
// seen when the frame is nearer to the model than to the empty scene (beyond the border: not
// seen). A pixel of the frame is unexplained when the athlete is clearly there but the model,
// even grown by a pixel (the outline's blur), is not: e.g. the end of a ski the fit fell short of.
void Assess(const LimbModel& m, const cv::Mat& scene, const cv::Mat& frame, LimbFit& fit) {
  const cv::Rect whole(0, 0, frame.cols, frame.rows);
  const cv::Rect drawn = m.Extent(fit.pose, 3, frame.size());
  const cv::Mat rendered = drawn.area() > 0 ? RenderLimbs(m, fit.pose, scene, drawn) : cv::Mat();
  auto model_look = [&](const cv::Point& at) {
    return drawn.contains(at) ? rendered.at<cv::Vec3f>(at - drawn.tl()) : scene.at<cv::Vec3f>(at);
  };
  auto seen_look = [&](const cv::Point& at) {
    const cv::Vec3b pixel = frame.at<cv::Vec3b>(at);
    return cv::Vec3f(pixel[0], pixel[1], pixel[2]);
  };
  // The joint's neighbourhood: a quarter of the thigh's length.
  const double radius = 0.25 * m.thigh;
  int telling_all = 0, seen_all = 0, telling_inside = 0, scene_inside = 0;
  std::array<int, 7> telling{}, seen{}, hidden{};
  for (int s = 0; s < kLimbSegments; ++s) {
    const LimbSprite& sprite = m.sprites[s];
    for (int y = 0; y < sprite.look.rows; ++y)
      for (int x = 0; x < sprite.look.cols; ++x) {
        if (sprite.look.at<cv::Vec4f>(y, x)[3] < 0.5f) continue;
        const Eigen::Vector2d seed_point(sprite.box.x + x, sprite.box.y + y);
        const Eigen::Vector2d p = m.Map(fit.pose, s, seed_point);
        const cv::Point at(int(std::lround(p.x())), int(std::lround(p.y())));
        const bool inside = whole.contains(at);
        bool tells = true, shown = false, scene_shown = true;
        if (inside) {
          const cv::Vec3f look = model_look(at), empty = scene.at<cv::Vec3f>(at), pixel = seen_look(at);
          tells = Distance(look, empty) > m.foreground;
          shown = Distance(pixel, look) < Distance(pixel, empty);
          scene_shown = Distance(pixel, empty) <= m.foreground;
        }
        if (!tells) continue;
        if (inside) {
          ++telling_inside;
          scene_inside += !shown && scene_shown;
        }
        // How well the model fits: what the frame shows of it against where it shows something
        // else (hidden parts, behind the scene or beyond the border, say nothing about that).
        if (shown || !scene_shown) {
          ++telling_all;
          seen_all += shown;
        }
        for (int k = 0; k < 7; ++k) {
          if ((p - fit.landmarks[k]).norm() > radius) continue;
          ++telling[k];
          seen[k] += shown;
          hidden[k] += !shown && scene_shown;
        }
      }
  }
  cv::Mat covered = cv::Mat::zeros(drawn.size(), CV_8UC1);
  for (int y = 0; y < drawn.height; ++y)
    for (int x = 0; x < drawn.width; ++x) {
      const cv::Point at(drawn.x + x, drawn.y + y);
      covered.at<uint8_t>(y, x) =
          Distance(rendered.at<cv::Vec3f>(y, x), scene.at<cv::Vec3f>(at)) > m.foreground ? 255 : 0;
    }
  if (!covered.empty()) cv::dilate(covered, covered, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  const double explained = telling_all ? double(seen_all) / telling_all : 0;
  fit.scene_share = telling_inside ? double(scene_inside) / telling_inside : 1;
  for (int k = 0; k < 7; ++k) {
    const Eigen::Vector2d& p = fit.landmarks[k];
    int unexplained = 0;
    const int r = int(std::ceil(radius));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const cv::Point at(int(std::lround(p.x())) + dx, int(std::lround(p.y())) + dy);
        if (!whole.contains(at) || std::hypot(at.x - p.x(), at.y - p.y()) > radius) continue;
        if (drawn.contains(at) && covered.at<uint8_t>(at - drawn.tl())) continue;
        unexplained += Distance(seen_look(at), scene.at<cv::Vec3f>(at)) > 3 * m.foreground;
      }
    // Its whole neighbourhood seen, as the study required of a marker: a couple of hidden
    // (the scene shown where the model is) or unexplained pixels (more than chance) flag it, so
    // does the border cutting into it.
    const double share = telling[k] >= 3 ? double(seen[k]) / telling[k] : 0;
    fit.quality[k] = std::min(Ramp(share, 0.8, 0.97), Ramp(explained, 0.5, 0.8));
    const bool cut =
        p.x() < radius || p.y() < radius || p.x() > frame.cols - 1 - radius || p.y() > frame.rows - 1 - radius;
    const double chance = std::max(2.0, 0.05 * telling[k]);
    if (cut || hidden[k] >= chance || unexplained >= chance) fit.quality[k] = std::min(fit.quality[k], 0.3);
    if (!Inside(p, frame.size())) fit.quality[k] = 0;
  }
}

}  // namespace

LimbFitter::LimbFitter(LimbModel model, const cv::Mat& background) : model_(std::move(model)) {
  robust_ = std::max(20.0, 8 * model_.noise);
  background.convertTo(background_, CV_32FC3);
  // The finest level keeps a pixel of blur: the looks are resampled pixels of one frame, and
  // at full sharpness their bilinear outlines make the fit crawl.
  for (double sigma : {2.0, 1.0}) {
    Level level;
    level.sigma = sigma;
    level.model = BlurredLimbModel(model_, sigma);
    cv::GaussianBlur(background_, level.background, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
    levels_.push_back(std::move(level));
  }
}

std::array<double, kP> LimbFitter::HoldPrecision() const {
  // About a thousandth of what one sharp outline pixel tells: nothing where the frame shows
  // the part, everything where it does not. Angles by the length they swing.
  const double per_px2 = 20;
  const auto swing = Swing(model());
  std::array<double, kP> precision{per_px2, per_px2};
  for (int s = 0; s < kLimbSegments; ++s) precision[2 + s] = per_px2 * swing[s] * swing[s];
  return precision;
}

double LimbFitter::Cost(const Level& level, const cv::Mat& image, const cv::Rect& region, const LimbPose& pose,
                        const LimbPose& hold, Matrix* normal, Vector* gradient) const {
  std::vector<LimbPixelJacobian> jacobian;
  const cv::Mat rendered = RenderLimbs(level.model, pose, level.background, region, normal ? &jacobian : nullptr);
  const double c2 = robust_ * robust_;
  double cost = 0;
  Matrix H = Matrix::Zero();
  Vector g = Vector::Zero();
  for (int y = 0; y < region.height; ++y) {
    const cv::Vec3f* a = image.ptr<cv::Vec3f>(y);
    const cv::Vec3f* b = rendered.ptr<cv::Vec3f>(y);
    for (int x = 0; x < region.width; ++x) {
      const cv::Vec3f r = a[x] - b[x];
      const double e2 = r.dot(r);
      cost += Robust(e2, c2);
      if (!normal) continue;
      const LimbPixelJacobian& J = jacobian[y * region.width + x];
      if (J.isZero()) continue;
      const double w = RobustWeight(e2, c2);
      const Eigen::Matrix<double, 3, kP> Jd = J.cast<double>();
      H.noalias() += w * Jd.transpose() * Jd;
      g.noalias() += w * Jd.transpose() * Eigen::Vector3d(r[0], r[1], r[2]);
    }
  }
  const auto precision = HoldPrecision();
  const Vector offset = pose.Vector() - hold.Vector();
  for (int j = 0; j < kP; ++j) {
    H(j, j) += precision[j];
    g(j) -= precision[j] * offset(j);
    cost += precision[j] * offset(j) * offset(j);
  }
  if (normal) *normal = H;
  if (gradient) *gradient = g;
  return cost;
}

LimbFit LimbFitter::Fit(const cv::Mat& frame, const LimbPose& start, const LimbPose& hold) const {
  LimbFit fit;
  Vector theta = start.Vector();
  const double margin = 6 + 3 * levels_.front().sigma;
  const cv::Rect region = model().Extent(start, margin, frame.size());
  if (region.area() > 0) {
    for (const Level& level : levels_) {
      const cv::Mat image = Region(frame, region, level.sigma);
      // Levenberg-Marquardt, each step judged by the next evaluation (which also gives the next
      // normal equations): a step that made the cost worse is taken back and damped more.
      double lambda = 1e-3, best_cost = std::numeric_limits<double>::infinity();
      Vector best = theta;
      Matrix H, best_H;
      Vector g, best_g;
      for (int iteration = 0; iteration < kEvaluations; ++iteration) {
        const double cost = Cost(level, image, region, LimbPose::FromVector(theta), hold, &H, &g);
        if (cost < best_cost) {
          if (std::isfinite(best_cost)) lambda = std::max(1e-6, lambda * 0.3);
          best_cost = cost;
          best = theta;
          best_H = H;
          best_g = g;
        } else {
          lambda *= 10;
        }
        Matrix A = best_H;
        A.diagonal() *= 1 + lambda;
        const Vector step = A.ldlt().solve(best_g);
        // Largest displacement the step causes anywhere on the model, in px.
        double moved = step.head<2>().norm();
        const auto swing = Swing(model());
        for (int s = 0; s < kLimbSegments; ++s) moved = std::max(moved, std::abs(step(2 + s)) * swing[s]);
        theta = best + step;
        if (moved < 0.02 || iteration + 1 == kEvaluations) {
          if (Cost(level, image, region, LimbPose::FromVector(theta), hold) >= best_cost) theta = best;
          break;
        }
      }
    }
  }
  fit.pose = LimbPose::FromVector(theta);
  fit.landmarks = model().Landmarks(fit.pose);

  Assess(model(), background_, frame, fit);
  return fit;
}

LimbPose LimbFitter::SearchTranslation(const cv::Mat& frame, const LimbPose& pose, double radius) const {
  const Level& level = levels_.front();
  const double step = std::max(1.0, 2 * level.sigma);  // the fit that follows reaches that far
  const int n = int(std::ceil(radius / step));
  const double margin = 6 + 3 * level.sigma + radius;
  const cv::Rect region = model().Extent(pose, margin, frame.size());
  if (region.area() == 0) return pose;
  const cv::Mat image = Region(frame, region, level.sigma);
  LimbPose best = pose;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int iy = -n; iy <= n; ++iy)
    for (int ix = -n; ix <= n; ++ix) {
      LimbPose moved = pose;
      moved.hip += Eigen::Vector2d(ix * step, iy * step);
      const double cost = Cost(level, image, region, moved, moved);
      if (cost < best_cost) {
        best_cost = cost;
        best = moved;
      }
    }
  return best;
}

bool TrackWithLimbModel(const FrameSource& frames, int first, int last, int seed_frame, TrackDirection direction,
                        const std::array<int, 7>& landmark_index, const LimbLandmarks& seeds, LandmarkSeries& series,
                        const std::function<void()>& step_done, RefinedSeeds* refined_seeds) {
  if (last - first + 1 < 9) return false;
  // Colour frames are shared as they are (a source does not write into a frame it returned).
  auto colour = [](const cv::Mat& frame) {
    if (frame.channels() != 1) return frame;
    cv::Mat bgr;
    cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
  };
  std::vector<cv::Mat> samples;
  for (int f : BackgroundSampleFrames(first, last)) samples.push_back(colour(frames(f)));
  const cv::Mat background = MedianBackgroundColour(samples);
  const cv::Mat seed_image = colour(frames(seed_frame));
  // The model keeps each joint where its seed lies in the limb: seeds moved onto the limbs'
  // centre lines first (vision/limb_seeds.h).
  const RefinedSeeds refined = RefineLimbSeeds(seed_image, background, seeds);
  const std::optional<LimbModel> built = BuildLimbModel(seed_image, background, refined.points);
  if (!built) return false;
  if (refined_seeds) *refined_seeds = refined;
  const LimbFitter fitter(*built, background);
  const LimbModel& model = fitter.model();
  // The seed frame's row: the refined seeds, with what the model's look there says of them.
  const LimbFit at_seed = fitter.Fit(seed_image, model.seed_pose, model.seed_pose);
  for (int k = 0; k < 7; ++k) {
    series.points[landmark_index[k]][seed_frame - first] = refined.points[k];
    series.quality[landmark_index[k]][seed_frame - first] = at_seed.quality[k];
  }
  for (int step : {+1, -1}) {
    if ((step > 0 && direction == TrackDirection::kBackward) || (step < 0 && direction == TrackDirection::kForward))
      continue;
    LimbPose previous = model.seed_pose;
    Eigen::Vector2d motion = Eigen::Vector2d::Zero();
    bool first_step = true;
    int off_frames = 0;  // consecutive frames where the model sat on the empty scene
    for (int f = seed_frame + step; f >= first && f <= last; f += step) {
      const cv::Mat frame = colour(frames(f));
      LimbPose predicted = previous;
      predicted.hip += motion;
      // The athlete moves several pixels per frame: the first step finds how far. After frames
      // off the athlete, the fit starts where its last trusted travel carries it.
      if (first_step) predicted = fitter.SearchTranslation(frame, previous, 0.04 * frame.cols + 4);
      first_step = false;
      const LimbFit fit = fitter.Fit(frame, predicted, predicted);
      const int row = f - first;
      // Sitting on the background (the frame there shows the empty scene), the fit is not the
      // athlete: nothing is written (missing, not guessed), and the pose is carried on by the
      // athlete's travel rather than left on the scene's clutter.
      if (fit.scene_share > kOffAthleteShare) {
        ++off_frames;
        previous = predicted;
        for (int k = 0; k < 7; ++k) series.quality[landmark_index[k]][row] = 0;
        if (step_done) step_done();
        if (model.Extent(predicted, 0, frame.size()).area() == 0) break;
        continue;
      }
      off_frames = 0;
      // Only the athlete's travel is carried on: the segments turn by a fraction of a degree per
      // frame, and carrying on their turns would carry a hidden part's misfit ever further.
      motion = fit.pose.hip - previous.hip;
      for (int k = 0; k < 7; ++k) {
        if (Inside(fit.landmarks[k], frame.size())) series.points[landmark_index[k]][row] = fit.landmarks[k];
        series.quality[landmark_index[k]][row] = fit.quality[k];
      }
      previous = fit.pose;
      if (step_done) step_done();
      // Gone from the view: nothing more to fit.
      if (model.Extent(fit.pose, 0, frame.size()).area() == 0) break;
    }
  }
  return true;
}

}  // namespace skjump
