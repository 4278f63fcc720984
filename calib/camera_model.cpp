#include "calib/camera_model.h"

#include "core/error.h"

namespace skjump {

Eigen::Vector2d CameraModel::Project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d p = R * world + t;
  const double x = p.x() / p.z(), y = p.y() / p.z();
  const double r2 = x * x + y * y;
  const double d = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
  const double xd = x * d + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * d + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  return {fx * xd + cx, fy * yd + cy};
}

Eigen::Vector2d CameraModel::Undistort(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d distorted((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  Eigen::Vector2d undistorted = distorted;
  for (int i = 0; i < 50; ++i) {  // fixed point: converges fast for the mild distortion of real lenses
    const double r2 = undistorted.squaredNorm();
    const double x = undistorted.x(), y = undistorted.y();
    const Eigen::Vector2d tangential(2 * p1 * x * y + p2 * (r2 + 2 * x * x), p1 * (r2 + 2 * y * y) + 2 * p2 * x * y);
    const Eigen::Vector2d next = (distorted - tangential) / (1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2);
    if ((next - undistorted).norm() < 1e-15) return next;
    undistorted = next;
  }
  return undistorted;
}

Eigen::Vector3d CameraModel::BackProjectToPlane(const Eigen::Vector2d& pixel, double z) const {
  const Eigen::Vector2d n = Undistort(pixel);
  const Eigen::Vector3d ray = R.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0);
  const Eigen::Vector3d origin = Centre();
  const double lambda = (z - origin.z()) / ray.z();
  return origin + lambda * ray;
}

CameraModel CameraModel::LookingAlongMinusZ(double fx, double fy, int width, int height, const Eigen::Vector3d& centre) {
  CameraModel camera;
  camera.fx = fx;
  camera.fy = fy;
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  camera.width = width;
  camera.height = height;
  camera.R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  camera.t = -camera.R * centre;
  return camera;
}

Json CameraModel::ToJson() const {
  Json rotation = Json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back({R(r, 0), R(r, 1), R(r, 2)});
  Json json = {{"fx", fx}, {"fy", fy}, {"cx", cx}, {"cy", cy}, {"k1", k1}, {"k2", k2},
               {"rotation", rotation}, {"translation", {t.x(), t.y(), t.z()}},
               {"image_size", {width, height}}};
  // Written only when used, so files of the plain model stay as they were.
  if (k3 != 0) json["k3"] = k3;
  if (p1 != 0) json["p1"] = p1;
  if (p2 != 0) json["p2"] = p2;
  return json;
}

CameraModel CameraModel::FromJson(const Json& json, const std::string& file) {
  CameraModel camera;
  camera.fx = RequireNumber(json, "fx", file);
  camera.fy = RequireNumber(json, "fy", file);
  camera.cx = RequireNumber(json, "cx", file);
  camera.cy = RequireNumber(json, "cy", file);
  camera.k1 = OptionalNumber(json, "k1", 0, file);
  camera.k2 = OptionalNumber(json, "k2", 0, file);
  camera.k3 = OptionalNumber(json, "k3", 0, file);
  camera.p1 = OptionalNumber(json, "p1", 0, file);
  camera.p2 = OptionalNumber(json, "p2", 0, file);
  if (json.contains("rotation"))
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) camera.R(r, c) = json.at("rotation").at(r).at(c).get<double>();
  if (json.contains("translation"))
    for (int r = 0; r < 3; ++r) camera.t(r) = json.at("translation").at(r).get<double>();
  if (!json.contains("image_size") || json.at("image_size").size() != 2)
    throw InputError(file, "field 'image_size'", "is missing", "give [width, height] in pixels");
  camera.width = json.at("image_size").at(0).get<int>();
  camera.height = json.at("image_size").at(1).get<int>();
  return camera;
}

}  // namespace skjump
