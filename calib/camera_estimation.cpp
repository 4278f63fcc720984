#include "calib/camera_estimation.h"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/core/persistence.hpp>

#include "core/error.h"

namespace skjump {
namespace {

Eigen::Matrix3d ShiftToCentre(const Eigen::Matrix3d& h, double cx, double cy) {
  Eigen::Matrix3d t;
  t << 1, 0, -cx, 0, 1, -cy, 0, 0, 1;
  return t * h;
}

}  // namespace

CameraModel PoseFromHomography(CameraModel camera, const Eigen::Matrix3d& h) {
  Eigen::Matrix3d k;
  k << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
  Eigen::Matrix3d m = k.inverse() * h;
  double lambda = 2.0 / (m.col(0).norm() + m.col(1).norm());
  if (m(2, 2) * lambda < 0) lambda = -lambda;  // the plane's origin in front of the camera (z > 0)
  m *= lambda;
  Eigen::Matrix3d r;
  r.col(0) = m.col(0);
  r.col(1) = m.col(1);
  r.col(2) = m.col(0).cross(m.col(1));
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) r.col(2) = -r.col(2);
  camera.R = r;
  camera.t = m.col(2);
  return camera;
}

CameraModel LoadOpenCvIntrinsics(const std::filesystem::path& path, int width, int height) {
  const std::string file = path.string();
  cv::FileStorage storage;
  try {
    if (!storage.open(file, cv::FileStorage::READ)) throw InputError(file, "", "cannot be read", "check the path of the intrinsics file");
  } catch (const cv::Exception& e) {
    throw InputError(file, "", "is not an OpenCV FileStorage file (" + std::string(e.err) + ")",
                     "give calibrateCamera's output with camera_matrix and distortion_coefficients");
  }
  cv::Mat k, d;
  storage["camera_matrix"] >> k;
  storage["distortion_coefficients"] >> d;
  if (k.empty() || k.rows != 3 || k.cols != 3)
    throw InputError(file, "field 'camera_matrix'", "is missing or not 3x3", "give calibrateCamera's camera matrix");
  k.convertTo(k, CV_64F);
  if (!d.empty()) d.convertTo(d, CV_64F);
  CameraModel camera;
  camera.fx = k.at<double>(0, 0);
  camera.fy = k.at<double>(1, 1);
  camera.cx = k.at<double>(0, 2);
  camera.cy = k.at<double>(1, 2);
  if (!(camera.fx > 0 && camera.fy > 0))
    throw InputError(file, "field 'camera_matrix'", "has non-positive focal lengths", "check the file");
  const int nd = d.empty() ? 0 : static_cast<int>(d.total());
  if (nd > 5)
    throw InputError(file, "field 'distortion_coefficients'", "has " + std::to_string(nd) + " terms; only k1, k2, p1, p2, k3 are supported",
                     "calibrate without the rational/thin-prism models");
  const double* v = nd > 0 ? d.ptr<double>() : nullptr;
  if (nd > 0) camera.k1 = v[0];
  if (nd > 1) camera.k2 = v[1];
  if (nd > 3) camera.p1 = v[2], camera.p2 = v[3];
  if (nd > 4) camera.k3 = v[4];
  int file_width = 0, file_height = 0;
  if (!storage["image_width"].empty()) storage["image_width"] >> file_width;
  if (!storage["image_height"].empty()) storage["image_height"] >> file_height;
  if (file_width > 0 && file_height > 0 && (file_width != width || file_height != height))
    throw InputError(file, "fields 'image_width', 'image_height'",
                     "are " + std::to_string(file_width) + "x" + std::to_string(file_height) + " but the calibration image is " +
                         std::to_string(width) + "x" + std::to_string(height),
                     "use intrinsics of the same camera setting");
  camera.width = width;
  camera.height = height;
  return camera;
}

std::string OpenCvIntrinsicsYaml(const CameraModel& camera) {
  cv::FileStorage storage(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  storage << "image_width" << camera.width << "image_height" << camera.height;
  cv::Mat k = (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat d = (cv::Mat_<double>(1, 5) << camera.k1, camera.k2, camera.p1, camera.p2, camera.k3);
  storage << "camera_matrix" << k << "distortion_coefficients" << d;
  return storage.releaseAndGetString();
}

CameraModel SolvePlanePose(const CameraModel& intrinsics, const std::vector<Eigen::Vector2d>& plane,
                           const std::vector<Eigen::Vector2d>& pixels, const std::string& source) {
  if (plane.size() < 4) throw InputError(source, "", "needs at least 4 control points for the plane's pose");
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (size_t i = 0; i < plane.size(); ++i) {
    object.emplace_back(plane[i].x(), plane[i].y(), 0.0);
    image.emplace_back(pixels[i].x(), pixels[i].y());
  }
  cv::Mat k = (cv::Mat_<double>(3, 3) << intrinsics.fx, 0, intrinsics.cx, 0, intrinsics.fy, intrinsics.cy, 0, 0, 1);
  cv::Mat d = (cv::Mat_<double>(1, 5) << intrinsics.k1, intrinsics.k2, intrinsics.p1, intrinsics.p2, intrinsics.k3);
  cv::Mat rvec, tvec;
  bool ok = cv::solvePnP(object, image, k, d, rvec, tvec, false, cv::SOLVEPNP_IPPE);
  if (ok) ok = cv::solvePnP(object, image, k, d, rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
  if (!ok) throw InputError(source, "", "the plane's pose could not be solved from the control points and the intrinsics",
                            "check that the intrinsics belong to this camera");
  cv::Mat rmat;
  cv::Rodrigues(rvec, rmat);
  CameraModel camera = intrinsics;
  cv::cv2eigen(rmat, camera.R);
  camera.t = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return camera;
}

CameraModel EstimateIntrinsicsFromViews(const std::vector<ViewPoints>& views, int width, int height, double* rms_px) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& view : views) {
    if (view.plane.size() < 8) continue;  // at least two tags
    object.emplace_back();
    image.emplace_back();
    for (size_t i = 0; i < view.plane.size(); ++i) {
      object.back().emplace_back(static_cast<float>(view.plane[i].x()), static_cast<float>(view.plane[i].y()), 0.f);
      image.back().emplace_back(static_cast<float>(view.pixels[i].x()), static_cast<float>(view.pixels[i].y()));
    }
  }
  if (object.size() < 3)
    throw InputError(views.empty() ? "--intrinsics-views" : views.front().source, "",
                     "only " + std::to_string(object.size()) + " view(s) with at least two frame tags; estimating intrinsics needs 3 or more",
                     "film the frame in several tilted poses, or give --intrinsics");
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d;
  std::vector<cv::Mat> rvecs, tvecs;
  const double rms = cv::calibrateCamera(object, image, cv::Size(width, height), k, d, rvecs, tvecs,
                                         cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST);
  if (rms_px) *rms_px = rms;
  CameraModel camera;
  camera.fx = k.at<double>(0, 0);
  camera.fy = k.at<double>(1, 1);
  camera.cx = k.at<double>(0, 2);
  camera.cy = k.at<double>(1, 2);
  camera.k1 = d.at<double>(0);
  camera.k2 = d.at<double>(1);
  camera.width = width;
  camera.height = height;
  return camera;
}

std::optional<CameraModel> CameraFromHomography(const Eigen::Matrix3d& world_to_pixel, int width, int height,
                                                double min_tilt_deg) {
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  const Eigen::Matrix3d h = ShiftToCentre(world_to_pixel, cx, cy);
  // With K = diag(f, f, 1): h1' w h2 = 0 and h1' w h1 = h2' w h2 for w = diag(1/f^2, 1/f^2, 1),
  // two linear equations a_i / f^2 + b_i = 0, solved together.
  const Eigen::Vector3d h1 = h.col(0) / h.col(0).head<2>().norm(), h2 = h.col(1) / h.col(0).head<2>().norm();
  const double a1 = h1.x() * h2.x() + h1.y() * h2.y(), b1 = h1.z() * h2.z();
  const double a2 = h1.head<2>().squaredNorm() - h2.head<2>().squaredNorm(), b2 = h1.z() * h1.z() - h2.z() * h2.z();
  const double denominator = a1 * a1 + a2 * a2;
  if (denominator <= 0) return std::nullopt;
  const double inverse_f2 = -(a1 * b1 + a2 * b2) / denominator;
  if (!(inverse_f2 > 0)) return std::nullopt;
  CameraModel camera;
  camera.fx = camera.fy = 1 / std::sqrt(inverse_f2);
  camera.cx = cx;
  camera.cy = cy;
  camera.width = width;
  camera.height = height;
  camera = PoseFromHomography(camera, world_to_pixel);
  if (CameraTiltDeg(camera) < min_tilt_deg) return std::nullopt;
  return camera;
}

CameraModel CameraAtDistance(const Eigen::Matrix3d& world_to_pixel, int width, int height, double distance) {
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
  const Eigen::Matrix3d h = ShiftToCentre(world_to_pixel, cx, cy);
  // Pixels per metre at the plane's point seen at the image centre.
  const Eigen::Vector3d centre_world = h.inverse() * Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector2d c = centre_world.head<2>() / centre_world.z();
  auto pixel = [&](const Eigen::Vector2d& w) {
    const Eigen::Vector3d q = h * Eigen::Vector3d(w.x(), w.y(), 1);
    return Eigen::Vector2d(q.head<2>() / q.z());
  };
  const double ppm = std::sqrt(std::abs((pixel(c + Eigen::Vector2d(0.5, 0)) - pixel(c - Eigen::Vector2d(0.5, 0))).x() *
                                        (pixel(c + Eigen::Vector2d(0, 0.5)) - pixel(c - Eigen::Vector2d(0, 0.5))).y()));
  CameraModel camera;
  camera.fx = camera.fy = distance * ppm;
  camera.cx = cx;
  camera.cy = cy;
  camera.width = width;
  camera.height = height;
  return PoseFromHomography(camera, world_to_pixel);
}

double CameraTiltDeg(const CameraModel& camera) {
  // Optical axis in world coordinates is the third row of R; the plane's normal is Z.
  const double c = std::abs(camera.R(2, 2));
  return std::acos(std::min(1.0, c)) * 180 / M_PI;
}

}  // namespace skjump
