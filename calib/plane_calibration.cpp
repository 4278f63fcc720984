#include "calib/plane_calibration.h"

#include <Eigen/LU>

#include "core/error.h"

namespace skjump {
namespace {

Eigen::Vector2d Apply(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return q.head<2>() / q.z();
}

Json MatrixToJson(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

}  // namespace

Eigen::Vector2d PixelDistortion::Distort(const Eigen::Vector2d& undistorted) const {
  const Eigen::Vector2d d = (undistorted - centre) / scale;
  const double r2 = d.squaredNorm();
  return centre + (undistorted - centre) * (1 + k1 * r2 + k2 * r2 * r2);
}

Eigen::Vector2d PixelDistortion::Undistort(const Eigen::Vector2d& distorted) const {
  if (IsIdentity()) return distorted;
  Eigen::Vector2d p = distorted;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d d = (p - centre) / scale;
    const double r2 = d.squaredNorm();
    const Eigen::Vector2d next = centre + (distorted - centre) / (1 + k1 * r2 + k2 * r2 * r2);
    if ((next - p).norm() < 1e-12) return next;
    p = next;
  }
  return p;
}

PlaneCalibration::PlaneCalibration(const Eigen::Matrix3d& world_to_pixel, PixelDistortion distortion, int width, int height)
    : world_to_pixel_(world_to_pixel),
      pixel_to_world_(world_to_pixel.inverse()),
      distortion_(distortion),
      width_(width),
      height_(height) {}

Eigen::Vector2d PlaneCalibration::ToWorld(const Eigen::Vector2d& pixel) const {
  if (camera_) return camera_->BackProjectToPlane(pixel, plane_offset_).head<2>();
  return Apply(pixel_to_world_, distortion_.Undistort(pixel));
}

Eigen::Vector2d PlaneCalibration::ToPixel(const Eigen::Vector2d& world) const {
  if (camera_) return camera_->Project(Eigen::Vector3d(world.x(), world.y(), plane_offset_));
  return distortion_.Distort(Apply(world_to_pixel_, world));
}

void PlaneCalibration::SetCamera(const CameraModel& camera, double plane_offset) {
  camera_ = camera;
  plane_offset_ = plane_offset;
}

Json PlaneCalibration::ToJson() const {
  Json json = {{"image_size", {width_, height_}},
               {"homography_world_to_pixel", MatrixToJson(world_to_pixel_)},
               {"distortion", {{"k1", distortion_.k1}, {"k2", distortion_.k2},
                               {"centre", {distortion_.centre.x(), distortion_.centre.y()}},
                               {"scale", distortion_.scale}}},
               {"plane_offset", plane_offset_}};
  if (camera_) json["camera"] = camera_->ToJson();
  return json;
}

PlaneCalibration PlaneCalibration::FromJson(const Json& json, const std::string& file) {
  if (!json.contains("homography_world_to_pixel") || !json.contains("image_size"))
    throw InputError(file, "", "is not a calibration (no homography_world_to_pixel / image_size)",
                     "make one with 'skjump calibrate'");
  Eigen::Matrix3d h;
  WithJsonFileContext(file, "field 'homography_world_to_pixel'", [&] {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) h(r, c) = json.at("homography_world_to_pixel").at(r).at(c).get<double>();
  });
  if (!h.allFinite()) throw InputError(file, "field 'homography_world_to_pixel'", "has a number that is not finite");
  PixelDistortion distortion;
  if (json.contains("distortion")) {
    const Json& d = json.at("distortion");
    distortion.k1 = OptionalNumber(d, "k1", 0, file);
    distortion.k2 = OptionalNumber(d, "k2", 0, file);
    distortion.scale = OptionalNumber(d, "scale", 1, file);
    if (d.contains("centre")) distortion.centre = {d.at("centre").at(0).get<double>(), d.at("centre").at(1).get<double>()};
  }
  PlaneCalibration calibration(h, distortion, json.at("image_size").at(0).get<int>(), json.at("image_size").at(1).get<int>());
  if (json.contains("camera"))
    calibration.SetCamera(CameraModel::FromJson(json.at("camera"), file), OptionalNumber(json, "plane_offset", 0, file));
  return calibration;
}

PlaneCalibration PlaneCalibration::Load(const std::filesystem::path& path) {
  const Json json = ReadJsonFile(path);
  return WithJsonFileContext(path.string(), "", [&] { return FromJson(json, path.string()); });
}

void PlaneCalibration::CheckImageSize(int width, int height, const std::string& source) const {
  if (width != width_ || height != height_)
    throw InputError(source, "", "is " + std::to_string(width) + "x" + std::to_string(height) + " pixels but the calibration is for " +
                                     std::to_string(width_) + "x" + std::to_string(height_),
                     "calibrate with an image from the same camera setting");
}

}  // namespace skjump
