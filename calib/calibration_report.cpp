#include "calib/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "core/string_printf.h"

namespace skjump {
namespace {

// Plane point of a pixel through the plane mapping itself (Z = 0), whatever camera is attached.
Eigen::Vector2d PlanePoint(const PlaneCalibration& calibration, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d undistorted = calibration.distortion().Undistort(pixel);
  const Eigen::Vector3d q = calibration.homography().inverse() * Eigen::Vector3d(undistorted.x(), undistorted.y(), 1.0);
  return q.head<2>() / q.z();
}

Eigen::Vector2d PlanePixel(const PlaneCalibration& calibration, const Eigen::Vector2d& world) {
  const Eigen::Vector3d q = calibration.homography() * Eigen::Vector3d(world.x(), world.y(), 1.0);
  return calibration.distortion().Distort(q.head<2>() / q.z());
}

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json DistortionTestJson(const DistortionChoice& c) {
  return {{"rule", StringPrintf("each added term (k1, then k2) kept when an F-test of the residuals gives p < %g", kDistortionAlpha)},
          {"chosen", DistortionModelName(c.chosen)},
          {"points", c.points},
          {"rms_none_px", NumberOrNull(c.rms_none_px)},
          {"k1", NumberOrNull(c.k1)},
          {"k1_sigma", NumberOrNull(c.k1_sigma)},
          {"k1_significance", NumberOrNull(c.significance())},
          {"f_k1", NumberOrNull(c.f_k1)},
          {"p_k1", NumberOrNull(c.p_k1)},
          {"dof_k1", c.dof_k1},
          {"rms_k1_px", NumberOrNull(c.rms_k1_px)},
          {"k1_field_difference_mm", NumberOrNull(c.k1_field_difference_m * 1000)},
          {"k2", NumberOrNull(c.k2)},
          {"k2_sigma", NumberOrNull(c.k2_sigma)},
          {"f_k2", NumberOrNull(c.f_k2)},
          {"p_k2", NumberOrNull(c.p_k2)},
          {"dof_k1k2", c.dof_k1k2},
          {"rms_k1k2_px", NumberOrNull(c.rms_k1k2_px)},
          {"k1k2_field_difference_mm", NumberOrNull(c.k1k2_field_difference_m * 1000)}};
}

// One line on how the model was chosen: the test statistics, the residuals with and without, and
// what the term changes in world positions.
std::string DistortionTestText(const DistortionChoice& c, const std::string& requested) {
  if (!std::isfinite(c.p_k1)) return "  (too few control points to test for distortion)\n";
  const bool k1 = c.p_k1 < kDistortionAlpha;
  std::string text = requested == "auto" ? "  --distortion auto: " : "  --distortion " + requested + ", checked: ";
  text += StringPrintf("k1 %s (k1 %.4f +- %.4f, |k1|/sigma %.1f, F-test p = %.2g; residual RMS %.3f px without, %.3f px with); ",
                       k1 ? "significant" : "not significant", c.k1, c.k1_sigma, c.significance(), c.p_k1, c.rms_none_px, c.rms_k1_px);
  text += StringPrintf("fitting k1 %s world positions by up to %.1f mm across the image", k1 ? "moves" : "would move",
                       c.k1_field_difference_m * 1000);
  if (std::isfinite(c.p_k2))
    text += StringPrintf("; k2 %s (F-test p = %.2g, RMS %.3f px with, moves positions by up to %.1f mm more)",
                         c.p_k2 < kDistortionAlpha ? "significant" : "not significant", c.p_k2, c.rms_k1k2_px,
                         c.k1k2_field_difference_m * 1000);
  return text + "\n";
}

// The field fit's parameters: value +- standard error, or why fixed, and the sources that
// determined each (largest share first); then the poses' places.
std::string ParameterTableText(const std::vector<ParameterEstimate>& parameters, const std::vector<PoseEstimate>& poses) {
  std::string text = "parameters (joint fit):\n";
  for (const auto& p : parameters) {
    text += StringPrintf("  %-18s %12.5g", p.name.c_str(), p.value);
    text += p.determined && std::isfinite(p.sigma) ? StringPrintf(" +- %-10.3g", p.sigma) : std::string(" (fixed)     ");
    std::string sources;
    for (const auto& [source, share] : p.share)
      if (share >= 0.01) sources += (sources.empty() ? "" : ", ") + source + StringPrintf(" %.0f %%", share * 100);
    text += p.determined ? (sources.empty() ? "" : " from " + sources) + (p.note.empty() ? "" : "; " + p.note) : " " + p.note;
    text += "\n";
  }
  for (const auto& p : poses)
    text += StringPrintf("  %-24s X %6.2f m, Y %6.2f m, %+.3f m off the plane, tilted %.1f deg, RMS %.3f px\n", p.label.c_str(), p.dx, p.dy,
                         p.dz, p.tilt_deg, p.rms_px);
  return text;
}

}  // namespace

ScaleErrorReport ComputeScaleError(const CameraModel& camera, const Eigen::Vector2d& centre, double length, double offset,
                                   const std::string& distance_source) {
  ScaleErrorReport report;
  report.offset_m = offset;
  report.length_m = length;
  report.distance_source = distance_source;
  report.camera_distance_m = std::abs(camera.Centre().z());
  auto measured = [&](const Eigen::Vector2d& direction) {
    const Eigen::Vector2d a = centre - direction * length / 2, b = centre + direction * length / 2;
    // The segment stands `offset` nearer the camera (towards the camera's side of the plane).
    const double z = camera.Centre().z() >= 0 ? offset : -offset;
    const Eigen::Vector3d pa = camera.BackProjectToPlane(camera.Project({a.x(), a.y(), z}), 0.0);
    const Eigen::Vector3d pb = camera.BackProjectToPlane(camera.Project({b.x(), b.y(), z}), 0.0);
    return (pb - pa).head<2>().norm();
  };
  const double h = measured({1, 0}), v = measured({0, 1});
  report.horizontal_mm = (h - length) * 1000;
  report.vertical_mm = (v - length) * 1000;
  report.horizontal_pct = (h - length) / length * 100;
  report.vertical_pct = (v - length) / length * 100;
  return report;
}

std::vector<Eigen::Vector2d> ImageBorderPixels(int width, int height, int steps) {
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i <= steps; ++i) {
    const double f = static_cast<double>(i) / steps;
    pixels.insert(pixels.end(), {Eigen::Vector2d(f * (width - 1), 0), Eigen::Vector2d(f * (width - 1), height - 1),
                                 Eigen::Vector2d(0, f * (height - 1)), Eigen::Vector2d(width - 1, f * (height - 1))});
  }
  return pixels;
}

void FillResiduals(const PlaneCalibration& calibration, const std::vector<ControlPoint>& world_points, CalibrationReport& report) {
  report.residuals.clear();
  double sum_px = 0, sum_mm = 0;
  report.max_px = report.max_mm = 0;
  for (const auto& point : world_points) {
    PointResidualReport r;
    r.label = point.label;
    r.system = PointSystemName(point.system);
    r.pixel = point.pixel;
    r.world = point.position;
    r.residual_px = PlanePixel(calibration, point.position) - point.pixel;
    r.residual_mm = (PlanePoint(calibration, point.pixel) - point.position) * 1000;
    sum_px += r.residual_px.squaredNorm();
    sum_mm += r.residual_mm.squaredNorm();
    report.max_px = std::max(report.max_px, r.residual_px.norm());
    report.max_mm = std::max(report.max_mm, r.residual_mm.norm());
    report.residuals.push_back(r);
  }
  const double n = std::max<size_t>(1, world_points.size());
  report.control_points = static_cast<int>(world_points.size());
  report.rms_px = std::sqrt(sum_px / n);
  report.rms_mm = std::sqrt(sum_mm / n);
}

void FillCoverage(const PlaneCalibration& calibration, const PlaneFit& fit, const std::vector<ControlPoint>& world_points,
                  CalibrationReport& report) {
  CoverageReport& c = report.coverage;
  c.control_world = {1e18, -1e18, 1e18, -1e18};
  std::vector<cv::Point2f> hull_input;
  for (const auto& p : world_points) {
    c.control_world(0) = std::min(c.control_world(0), p.position.x());
    c.control_world(1) = std::max(c.control_world(1), p.position.x());
    c.control_world(2) = std::min(c.control_world(2), p.position.y());
    c.control_world(3) = std::max(c.control_world(3), p.position.y());
    hull_input.emplace_back(static_cast<float>(p.pixel.x()), static_cast<float>(p.pixel.y()));
  }
  const int w = calibration.width(), h = calibration.height();
  std::vector<cv::Point2f> hull;
  cv::convexHull(hull_input, hull);
  c.control_area_fraction = hull.size() >= 3 ? cv::contourArea(hull) / (static_cast<double>(w) * h) : 0;
  // The image border mapped to the plane (the field of view), and the predicted error there.
  c.field_world = {1e18, -1e18, 1e18, -1e18};
  double worst_sigma = 0;
  bool have_sigma = false;
  for (const Eigen::Vector2d& pixel : ImageBorderPixels(w, h)) {
    const Eigen::Vector2d world = PlanePoint(calibration, pixel);
    if (!world.allFinite()) continue;
    c.field_world(0) = std::min(c.field_world(0), world.x());
    c.field_world(1) = std::max(c.field_world(1), world.x());
    c.field_world(2) = std::min(c.field_world(2), world.y());
    c.field_world(3) = std::max(c.field_world(3), world.y());
    const double sigma = PlaneFitWorldSigma(fit, pixel);
    if (std::isfinite(sigma)) {
      worst_sigma = std::max(worst_sigma, sigma);
      have_sigma = true;
    }
  }
  c.predicted_edge_error_mm = have_sigma ? worst_sigma * 1000 : NAN;
  c.beyond_left_m = std::max(0.0, c.control_world(0) - c.field_world(0));
  c.beyond_right_m = std::max(0.0, c.field_world(1) - c.control_world(1));
  c.beyond_below_m = std::max(0.0, c.control_world(2) - c.field_world(2));
  c.beyond_above_m = std::max(0.0, c.field_world(3) - c.control_world(3));
  const double span_x = c.control_world(1) - c.control_world(0), span_y = c.control_world(3) - c.control_world(2);
  const double beyond_x = std::max(c.beyond_left_m, c.beyond_right_m), beyond_y = std::max(c.beyond_below_m, c.beyond_above_m);
  if (beyond_x > span_x || beyond_y > span_y || c.control_area_fraction < 0.1) {
    std::string warning = StringPrintf(
        "the field of view extends far beyond the control points (they cover X %.2f..%.2f m, Y %.2f..%.2f m",
        c.control_world(0), c.control_world(1), c.control_world(2), c.control_world(3));
    warning += StringPrintf("; the image reaches X %.2f..%.2f m, Y %.2f..%.2f m", c.field_world(0), c.field_world(1),
                      c.field_world(2), c.field_world(3));
    warning += StringPrintf("; %.0f %% of the image is inside them)", c.control_area_fraction * 100);
    warning += ": positions out there are extrapolated";
    if (std::isfinite(c.predicted_edge_error_mm))
      warning += StringPrintf(" (predicted 1-sigma error at the image border %.1f mm from the fit alone%s)", c.predicted_edge_error_mm,
                              calibration.distortion().IsIdentity() ? "; lens distortion not modelled adds to it" : "");
    warning += "; add control points across the field (photocell posts, the edge) with --points";
    report.warnings.push_back(warning);
  }
}

Json CalibrationReport::ToJson() const {
  Json residual_rows = Json::array();
  for (const auto& r : residuals)
    residual_rows.push_back({{"label", r.label}, {"system", r.system}, {"u", r.pixel.x()}, {"v", r.pixel.y()},
                             {"x", r.world.x()}, {"y", r.world.y()}, {"du_px", r.residual_px.x()}, {"dv_px", r.residual_px.y()},
                             {"dx_mm", r.residual_mm.x()}, {"dy_mm", r.residual_mm.y()}});
  Json json = {
      {"control_points", control_points},
      {"tag_ids", tag_ids},
      {"other_tag_ids", other_tag_ids},
      {"reprojection_rms_px", rms_px},
      {"reprojection_max_px", max_px},
      {"reprojection_rms_mm", rms_mm},
      {"reprojection_max_mm", max_mm},
      {"residual_sigma_px", sigma_px},
      {"residuals", residual_rows},
      {"scale_error", {{"offset_m", scale_error.offset_m}, {"length_m", scale_error.length_m},
                       {"horizontal_mm", scale_error.horizontal_mm}, {"horizontal_pct", scale_error.horizontal_pct},
                       {"vertical_mm", scale_error.vertical_mm}, {"vertical_pct", scale_error.vertical_pct},
                       {"camera_distance_m", scale_error.camera_distance_m},
                       {"camera_distance_source", scale_error.distance_source},
                       {"study", {{"horizontal_mm", 33.42}, {"horizontal_pct", 1.7}, {"vertical_mm", 23.59}, {"vertical_pct", 1.2}}}}},
      {"plane_offset_m", plane_offset_m},
      {"plane_offset_scale_error_pct", plane_offset_scale_pct},
      {"camera_model", camera_model},
      {"camera_source", camera_source},
      {"distortion", {{"model", distortion}, {"requested", distortion_requested}, {"k1", k1}, {"k2", k2},
                      {"centre_fitted", centre_fitted},
                      {"test", distortion_test ? DistortionTestJson(*distortion_test) : Json(nullptr)}}},
      {"perspective", {{"fitted", perspective_fitted},
                       {"p_value", std::isfinite(perspective_p) ? Json(perspective_p) : Json(nullptr)}}},
      {"coverage", {{"control_x_m", {coverage.control_world(0), coverage.control_world(1)}},
                    {"control_y_m", {coverage.control_world(2), coverage.control_world(3)}},
                    {"field_x_m", {coverage.field_world(0), coverage.field_world(1)}},
                    {"field_y_m", {coverage.field_world(2), coverage.field_world(3)}},
                    {"beyond_left_m", coverage.beyond_left_m}, {"beyond_right_m", coverage.beyond_right_m},
                    {"beyond_below_m", coverage.beyond_below_m}, {"beyond_above_m", coverage.beyond_above_m},
                    {"control_area_fraction", coverage.control_area_fraction},
                    {"predicted_edge_error_mm", std::isfinite(coverage.predicted_edge_error_mm) ? Json(coverage.predicted_edge_error_mm) : Json()}}},
      {"warnings", warnings}};
  if (!parameters.empty()) {
    json["parameters"] = ParameterTableJson(parameters);
    json["poses"] = PoseTableJson(poses);
  }
  if (clip_frames_read > 0)
    json["clip"] = {{"frames_read", clip_frames_read}, {"frames_used", clip_frames_used}, {"skipped", clip_skipped}};
  for (auto it = extra.begin(); it != extra.end(); ++it) json[it.key()] = it.value();
  return json;
}

std::string CalibrationReport::ToText() const {
  std::string text;
  text += "control points: " + std::to_string(control_points);
  if (!tag_ids.empty()) {
    text += " (tags";
    for (int id : tag_ids) text += " " + std::to_string(id);
    text += ")";
  }
  text += "\n";
  if (clip_frames_read > 0)
    text += "clip: " + std::to_string(clip_frames_used) + " of " + std::to_string(clip_frames_read) + " frames used\n";
  text += "distortion: " + distortion;
  if (distortion != "none") text += StringPrintf(" (k1 %.5f, k2 %.5f%s)", k1, k2, centre_fitted ? ", centre fitted" : "");
  text += "\n";
  if (distortion_test) text += DistortionTestText(*distortion_test, distortion_requested);
  // Without a p-value the choice was the user's (--perspective on|off), not the F-test's.
  if (std::isfinite(perspective_p))
    text += StringPrintf("mapping: %s (perspective terms %s, F-test p = %.3g)\n", perspective_fitted ? "homography" : "affine",
                         perspective_fitted ? "significant" : "not significant", perspective_p);
  else
    text += perspective_fitted ? "mapping: homography (perspective terms on)\n" : "mapping: affine (perspective terms off)\n";
  text += StringPrintf("reprojection: RMS %.3f px, max %.3f px; in the plane: RMS %.2f mm, max %.2f mm\n", rms_px, max_px, rms_mm, max_mm);
  text += "  point              u         v         x (m)     y (m)    du (px)  dv (px)  dx (mm)  dy (mm)\n";
  for (const auto& r : residuals) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-14s %9.3f %9.3f %9.4f %9.4f %8.3f %8.3f %8.2f %8.2f\n", r.label.c_str(), r.pixel.x(),
                  r.pixel.y(), r.world.x(), r.world.y(), r.residual_px.x(), r.residual_px.y(), r.residual_mm.x(), r.residual_mm.y());
    text += line;
  }
  text += StringPrintf("scale error %.2f m in front of the plane (%.1f m segment): horizontal %.2f mm (%.2f %%), ", scale_error.offset_m,
                 scale_error.length_m, scale_error.horizontal_mm, scale_error.horizontal_pct);
  text += StringPrintf("vertical %.2f mm (%.2f %%), camera %.2f m from the plane", scale_error.vertical_mm, scale_error.vertical_pct,
                 scale_error.camera_distance_m) +
          " (" + scale_error.distance_source + "); the study: 33.42 mm (1.7 %) and 23.59 mm (1.2 %)\n";
  if (plane_offset_m != 0)
    text += camera_model ? StringPrintf("athlete's plane %.3f m nearer the camera: mapped by the camera model\n", plane_offset_m)
                         : StringPrintf("athlete's plane %.3f m nearer the camera: NOT corrected, scale error about %.2f %%\n", plane_offset_m,
                                  plane_offset_scale_pct);
  text += StringPrintf("field of view: X %.2f..%.2f m, Y %.2f..%.2f m; ", coverage.field_world(0), coverage.field_world(1),
                 coverage.field_world(2), coverage.field_world(3));
  text += StringPrintf("control points: X %.2f..%.2f m, Y %.2f..%.2f m\n", coverage.control_world(0), coverage.control_world(1),
                 coverage.control_world(2), coverage.control_world(3));
  if (!parameters.empty()) text += ParameterTableText(parameters, poses);
  for (const auto& s : clip_skipped) text += "skipped " + s + "\n";
  for (const auto& w : warnings) text += "warning: " + w + "\n";
  return text;
}

}  // namespace skjump
