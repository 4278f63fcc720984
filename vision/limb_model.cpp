#include "vision/limb_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace skjump {
namespace {

Eigen::Vector2d Unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

double AngleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

Eigen::Vector2d Rotate(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// The two ends of each segment's axis on the seed frame (landmark indices).
constexpr std::array<std::array<int, 2>, kLimbSegments> kAxis = {{{1, 0}, {1, 2}, {2, 3}, {3, 4}, {6, 5}}};

}  // namespace

Eigen::Matrix<double, LimbPose::kParameters, 1> LimbPose::Vector() const {
  Eigen::Matrix<double, kParameters, 1> v;
  v << hip.x(), hip.y(), angle[0], angle[1], angle[2], angle[3], angle[4];
  return v;
}

LimbPose LimbPose::FromVector(const Eigen::Matrix<double, kParameters, 1>& v) {
  LimbPose pose;
  pose.hip = v.head<2>();
  for (int s = 0; s < kLimbSegments; ++s) pose.angle[s] = v(2 + s);
  return pose;
}

LimbLandmarks LimbModel::Landmarks(const LimbPose& pose) const {
  LimbLandmarks p;
  p[1] = pose.hip;
  p[0] = p[1] + trunk * Unit(pose.angle[kLimbTrunk]);
  p[2] = p[1] + thigh * Unit(pose.angle[kLimbThigh]);
  p[3] = p[2] + shank * Unit(pose.angle[kLimbShank]);
  p[4] = p[3] + foot * Unit(pose.angle[kLimbFoot]);
  const Eigen::Vector2d along = Unit(pose.angle[kLimbSki]), across(-along.y(), along.x());
  p[6] = p[4] - toe_on_ski.x() * along - toe_on_ski.y() * across;
  p[5] = p[6] + ski * along;
  return p;
}

Eigen::Vector2d LimbModel::Joint(const LimbPose& pose, int segment) const {
  static constexpr std::array<int, kLimbSegments> kProximal = {1, 1, 2, 3, 4};
  return Landmarks(pose)[kProximal[segment]];
}

Eigen::Vector2d LimbModel::Map(const LimbPose& pose, int segment, const Eigen::Vector2d& seed_point) const {
  return Joint(pose, segment) +
         Rotate(seed_point - Joint(seed_pose, segment), pose.angle[segment] - seed_pose.angle[segment]);
}

cv::Rect2d LimbModel::Footprint(const LimbPose& pose, int segment) const {
  const cv::Rect& box = sprites[segment].box;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(box.x, box.y), Eigen::Vector2d(box.br().x, box.y),
                                        Eigen::Vector2d(box.x, box.br().y), Eigen::Vector2d(box.br().x, box.br().y)}) {
    const Eigen::Vector2d p = Map(pose, segment, corner);
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Rect LimbModel::Extent(const LimbPose& pose, double margin, const cv::Size& size) const {
  cv::Rect2d all = Footprint(pose, 0);
  for (int s = 1; s < kLimbSegments; ++s) all |= Footprint(pose, s);
  const int left = std::max(0, int(std::floor(all.x - margin))), top = std::max(0, int(std::floor(all.y - margin)));
  const int right = std::min(size.width, int(std::ceil(all.br().x + margin)) + 1);
  const int bottom = std::min(size.height, int(std::ceil(all.br().y + margin)) + 1);
  if (right <= left || bottom <= top) return {};
  return {left, top, right - left, bottom - top};
}

SceneDifference DifferenceFromScene(const cv::Mat& frame, const cv::Mat& background) {
  // Colour distance from the empty scene; its median over the frame (mostly scene) gives the
  // noise (the distance of three channels of Gaussian noise has its median at 1.54 sigma).
  SceneDifference out;
  cv::Mat frame_f, scene_f, diff;
  frame.convertTo(frame_f, CV_32FC3);
  background.convertTo(scene_f, CV_32FC3);
  cv::subtract(frame_f, scene_f, diff);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  cv::magnitude(channels[0], channels[1], out.distance);
  cv::magnitude(out.distance, channels[2], out.distance);
  std::vector<float> values(out.distance.begin<float>(), out.distance.end<float>());
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  out.noise = std::max(0.5, values[values.size() / 2] / 1.54);
  out.foreground = std::max(12.0, 6 * out.noise);
  return out;
}

std::optional<LimbModel> BuildLimbModel(const cv::Mat& seed_frame, const cv::Mat& background,
                                        const LimbLandmarks& seeds) {
  LimbModel model;
  model.trunk = (seeds[0] - seeds[1]).norm();
  model.thigh = (seeds[2] - seeds[1]).norm();
  model.shank = (seeds[3] - seeds[2]).norm();
  model.foot = (seeds[4] - seeds[3]).norm();
  model.ski = (seeds[5] - seeds[6]).norm();
  for (double length : {model.trunk, model.thigh, model.shank, model.foot, model.ski})
    if (!(length >= 2)) return std::nullopt;
  const Eigen::Vector2d along = (seeds[5] - seeds[6]) / model.ski, across(-along.y(), along.x());
  model.toe_on_ski = {(seeds[4] - seeds[6]).dot(along), (seeds[4] - seeds[6]).dot(across)};
  model.seed_pose.hip = seeds[1];
  for (int s = 0; s < kLimbSegments; ++s) model.seed_pose.angle[s] = AngleOf(seeds[kAxis[s][1]] - seeds[kAxis[s][0]]);

  const SceneDifference difference = DifferenceFromScene(seed_frame, background);
  const cv::Mat& distance = difference.distance;
  model.noise = difference.noise;
  model.foreground = difference.foreground;
  cv::Mat frame_f, scene_f;
  seed_frame.convertTo(frame_f, CV_32FC3);
  background.convertTo(scene_f, CV_32FC3);

  // The athlete's region: the seeds' box grown by the trunk length (the head, the arms).
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const auto& p : seeds) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const double grow = model.trunk + 4;
  const cv::Rect region =
      cv::Rect(cv::Point(int(x0 - grow), int(y0 - grow)), cv::Point(int(x1 + grow) + 1, int(y1 + grow) + 1)) &
      cv::Rect(0, 0, seed_frame.cols, seed_frame.rows);
  if (region.empty()) return std::nullopt;
  const cv::Mat d = distance(region);
  cv::Mat mask = d > model.foreground;
  // Only the pieces of foreground that the seed axes run through (not a stray change of the scene).
  cv::Mat labels;
  const int count = cv::connectedComponents(mask, labels, 8, CV_32S);
  std::vector<bool> keep(count, false);
  for (int s = 0; s < kLimbSegments; ++s) {
    const Eigen::Vector2d a = seeds[kAxis[s][0]], b = seeds[kAxis[s][1]];
    const int steps = int(std::ceil((b - a).norm())) + 1;
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (double(k) / steps);
      const int x = int(std::lround(p.x())) - region.x, y = int(std::lround(p.y())) - region.y;
      if (x >= 0 && y >= 0 && x < labels.cols && y < labels.rows) keep[labels.at<int>(y, x)] = labels.at<int>(y, x) > 0;
    }
  }
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) mask.at<uint8_t>(y, x) = keep[labels.at<int>(y, x)] ? 255 : 0;
  // Fully covered pixels: clearly off the scene and on the plateau of their neighbourhood (not
  // an outline pixel mixing limb and scene). Every other pixel takes the colour of the nearest
  // of them, and its coverage from where its colour lies between that and the scene's.
  cv::Mat local_max;
  cv::dilate(d, local_max, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  cv::Mat core = (mask > 0) & (d > 2 * model.foreground) & (d >= 0.85 * local_max);
  if (cv::countNonZero(core) == 0) return std::nullopt;
  cv::Mat not_core = core == 0, dist, nearest;
  cv::distanceTransform(not_core, dist, nearest, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  std::vector<cv::Vec3f> label_colour(region.area() + 1);
  for (int y = 0; y < core.rows; ++y)
    for (int x = 0; x < core.cols; ++x)
      if (core.at<uint8_t>(y, x)) label_colour[nearest.at<int>(y, x)] = frame_f(region).at<cv::Vec3f>(y, x);
  cv::Mat near_body;
  cv::dilate(mask, near_body, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));

  struct Pixel {
    cv::Point at;
    cv::Vec3f colour;
    float alpha;
  };
  std::array<std::vector<Pixel>, kLimbSegments> assigned;
  for (int y = 0; y < near_body.rows; ++y)
    for (int x = 0; x < near_body.cols; ++x) {
      if (!near_body.at<uint8_t>(y, x)) continue;
      const cv::Vec3f seen = frame_f(region).at<cv::Vec3f>(y, x), empty = scene_f(region).at<cv::Vec3f>(y, x);
      const cv::Vec3f full = label_colour[nearest.at<int>(y, x)];
      const cv::Vec3f contrast = full - empty;
      const double c2 = contrast.dot(contrast);
      double alpha = mask.at<uint8_t>(y, x) ? 1.0 : 0.0;
      if (c2 > model.foreground * model.foreground) alpha = std::clamp((seen - empty).dot(contrast) / c2, 0.0, 1.0);
      if (alpha < 0.02) continue;
      const cv::Vec3f colour = core.at<uint8_t>(y, x) ? seen : full;
      const Eigen::Vector2d p(x + region.x, y + region.y);
      std::array<double, kLimbSegments> to_axis;
      for (int s = 0; s < kLimbSegments; ++s) to_axis[s] = DistanceToSegment(p, seeds[kAxis[s][0]], seeds[kAxis[s][1]]);
      const double nearest_axis = *std::min_element(to_axis.begin(), to_axis.end());
      // Near-ties go to both segments, so that no gap opens at a joint when it bends.
      for (int s = 0; s < kLimbSegments; ++s)
        if (to_axis[s] <= nearest_axis + 1.0)
          assigned[s].push_back({{x + region.x, y + region.y}, colour, float(alpha)});
    }
  for (int s = 0; s < kLimbSegments; ++s) {
    if (assigned[s].empty()) return std::nullopt;
    cv::Rect box(assigned[s][0].at, cv::Size(1, 1));
    for (const Pixel& p : assigned[s]) box |= cv::Rect(p.at, cv::Size(1, 1));
    // A pixel of zero coverage all round, so that sampling beyond the look fades to nothing.
    box = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2);
    LimbSprite& sprite = model.sprites[s];
    sprite.box = box;
    sprite.look = cv::Mat::zeros(box.size(), CV_32FC4);
    for (const Pixel& p : assigned[s]) {
      const cv::Point local = p.at - box.tl();
      const cv::Vec3f c = p.colour;
      sprite.look.at<cv::Vec4f>(local) = cv::Vec4f(p.alpha * c[0], p.alpha * c[1], p.alpha * c[2], p.alpha);
    }
  }
  return model;
}

LimbModel BlurredLimbModel(const LimbModel& model, double sigma) {
  LimbModel blurred = model;
  if (sigma <= 0) return blurred;
  const int pad = int(std::ceil(3 * sigma));
  for (LimbSprite& sprite : blurred.sprites) {
    cv::Mat padded;
    cv::copyMakeBorder(sprite.look, padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    cv::GaussianBlur(padded, sprite.look, cv::Size(), sigma, sigma, cv::BORDER_CONSTANT);
    sprite.box =
        cv::Rect(sprite.box.x - pad, sprite.box.y - pad, sprite.box.width + 2 * pad, sprite.box.height + 2 * pad);
  }
  return blurred;
}

cv::Mat RenderLimbs(const LimbModel& model, const LimbPose& pose, const cv::Mat& background, const cv::Rect& region,
                    std::vector<LimbPixelJacobian>* jacobian) {
  cv::Mat out;
  background(region).convertTo(out, CV_32FC3);
  constexpr int kP = LimbPose::kParameters;
  if (jacobian) jacobian->assign(region.area(), LimbPixelJacobian::Zero());
  const Eigen::Matrix<double, kP, 1> theta = pose.Vector();
  for (int s : {kLimbSki, kLimbTrunk, kLimbThigh, kLimbShank, kLimbFoot}) {
    const LimbSprite& sprite = model.sprites[s];
    const double turn = pose.angle[s] - model.seed_pose.angle[s];
    const double c = std::cos(turn), sn = std::sin(turn);
    const Eigen::Vector2d joint = model.Joint(pose, s), seed_joint = model.Joint(model.seed_pose, s);
    // How the joint moves with the pose (the chain above it), for the derivatives.
    Eigen::Matrix<double, 2, kP> joint_d = Eigen::Matrix<double, 2, kP>::Zero();
    if (jacobian)
      for (int j = 0; j < kP; ++j) {
        const double h = 1e-5;
        Eigen::Matrix<double, kP, 1> plus = theta, minus = theta;
        plus(j) += h;
        minus(j) -= h;
        joint_d.col(j) =
            (model.Joint(LimbPose::FromVector(plus), s) - model.Joint(LimbPose::FromVector(minus), s)) / (2 * h);
      }
    const cv::Rect2d footprint = model.Footprint(pose, s);
    const int xa = std::max(region.x, int(std::floor(footprint.x)));
    const int xb = std::min(region.br().x - 1, int(std::ceil(footprint.br().x)));
    const int ya = std::max(region.y, int(std::floor(footprint.y)));
    const int yb = std::min(region.br().y - 1, int(std::ceil(footprint.br().y)));
    // Image pixel x shows seed pixel seed_joint + R(-turn) (x - joint), here relative to the look's box.
    const double ox = seed_joint.x() - sprite.box.x, oy = seed_joint.y() - sprite.box.y;
    const int w = sprite.look.cols, h = sprite.look.rows;
    for (int y = ya; y <= yb; ++y) {
      cv::Vec3f* row = out.ptr<cv::Vec3f>(y - region.y);
      const double dy = y - joint.y();
      for (int x = xa; x <= xb; ++x) {
        const double dx = x - joint.x();
        const double sx = ox + c * dx + sn * dy, sy = oy - sn * dx + c * dy;
        if (sx < 0 || sy < 0 || sx >= w - 1 || sy >= h - 1) continue;
        const int ix = int(sx), iy = int(sy);
        const float fx = float(sx - ix), fy = float(sy - iy);
        const cv::Vec4f* r0 = sprite.look.ptr<cv::Vec4f>(iy) + ix;
        const cv::Vec4f* r1 = sprite.look.ptr<cv::Vec4f>(iy + 1) + ix;
        const cv::Vec4f v = (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
        if (v[3] <= 0 && !(jacobian && (r0[0][3] > 0 || r0[1][3] > 0 || r1[0][3] > 0 || r1[1][3] > 0))) continue;
        cv::Vec3f& o = row[x - region.x];
        const float keep = 1 - v[3];
        if (jacobian) {
          // d(look)/d(seed position), bilinear; d(seed position)/d(pose).
          const cv::Vec4f gx = (1 - fy) * (r0[1] - r0[0]) + fy * (r1[1] - r1[0]);
          const cv::Vec4f gy = (1 - fx) * (r1[0] - r0[0]) + fx * (r1[1] - r0[1]);
          Eigen::Matrix<double, 2, kP> seed_d;
          seed_d.row(0) = -(c * joint_d.row(0) + sn * joint_d.row(1));
          seed_d.row(1) = -(-sn * joint_d.row(0) + c * joint_d.row(1));
          seed_d(0, 2 + s) += -sn * dx + c * dy;
          seed_d(1, 2 + s) += -c * dx - sn * dy;
          const Eigen::Matrix<float, 1, kP> da = (gx[3] * seed_d.row(0) + gy[3] * seed_d.row(1)).cast<float>();
          LimbPixelJacobian& J = (*jacobian)[(y - region.y) * region.width + (x - region.x)];
          for (int ch = 0; ch < 3; ++ch)
            J.row(ch) = (gx[ch] * seed_d.row(0) + gy[ch] * seed_d.row(1)).cast<float>() - o[ch] * da + keep * J.row(ch);
        }
        o = cv::Vec3f(v[0] + keep * o[0], v[1] + keep * o[1], v[2] + keep * o[2]);
      }
    }
  }
  return out;
}

}  // namespace skjump
