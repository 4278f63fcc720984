#include "synth/render_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <opencv2/imgcodecs.hpp>

#include "core/output_files.h"
#include "synth/render_camera.h"
#include "synth/render_noise.h"
#include "synth/render_raster.h"
#include "synth/render_scene.h"

namespace skjump {
namespace {

constexpr double kPlateMargin = 0.04;  // m of white plate beyond the tag's own white border
constexpr double kBarWidth = 0.05;     // m
const cv::Vec3b kBar(0, 140, 255);
const cv::Vec3b kPlate(250, 250, 250);
const cv::Vec3b kInk(10, 10, 10);

// A tag's bitmap: total_width x total_width cells (with its white outer ring), true = black.
struct TagBitmap {
  int total_width = 0, width_at_border = 0;
  std::vector<std::vector<bool>> black;  // [row from the top][column from the left]
};

TagBitmap Tag36h11(int id) {
  apriltag_family_t* family = tag36h11_create();
  image_u8_t* image = apriltag_to_image(family, id);
  TagBitmap tag;
  tag.total_width = family->total_width;
  tag.width_at_border = family->width_at_border;
  tag.black.assign(image->height, std::vector<bool>(image->width));
  for (int r = 0; r < image->height; ++r)
    for (int c = 0; c < image->width; ++c) tag.black[r][c] = image->buf[r * image->stride + c] < 128;
  // Debian's libapriltag does not export image_u8_destroy; it is these two frees.
  free(image->buf);
  free(image);
  tag36h11_destroy(family);
  return tag;
}

Polygon Rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

double PlateHalfSize(const CalibrationTargetOptions& target) {
  const TagBitmap tag = Tag36h11(0);
  return 0.5 * target.tag_size * tag.total_width / tag.width_at_border + kPlateMargin;
}

// The frame's legs down to the in-run under the bottom corners (the still image's stand).
void DrawLegs(SampleCanvas& canvas, const CameraModel& camera, const InrunProfile& hill,
              const CalibrationTargetLayout& layout) {
  const auto& c = layout.corners_world;
  const double hw = 0.5 * kBarWidth;
  for (int i : {0, 1}) {
    const double floor_y = InrunSurfaceY(hill, std::min(0.0, c[i].x())) - 0.05;
    canvas.Fill(ProjectPolygon(camera, Rectangle(c[i].x() - hw, floor_y, c[i].x() + hw, c[i].y()), 0), kBar);
  }
}

}  // namespace

Eigen::Matrix3d FrameFacing(const CameraModel& camera) {
  if (SideOf(camera) == CameraSide::kRight) return Eigen::Matrix3d::Identity();
  return Eigen::Vector3d(-1, 1, -1).asDiagonal();  // half a turn about the vertical: x along world -X, z towards -Z
}

CameraModel CameraInFrameCoordinates(const CameraModel& camera, const Eigen::Matrix3d& frame_to_world,
                                     const Eigen::Vector3d& frame_origin) {
  CameraModel c = camera;
  c.R = camera.R * frame_to_world;
  c.t = camera.R * frame_origin + camera.t;
  return c;
}

void DrawCalibrationTarget(SampleCanvas& canvas, const CameraModel& frame_camera, const CalibrationTargetOptions& target) {
  auto fill = [&](const Polygon& frame_xy, const cv::Vec3b& colour) { canvas.Fill(ProjectPolygon(frame_camera, frame_xy, 0), colour); };
  const double hw = 0.5 * kBarWidth, s = target.frame_size;
  const std::array<Eigen::Vector2d, 4> c = {Eigen::Vector2d(0, 0), Eigen::Vector2d(s, 0), Eigen::Vector2d(s, s),
                                            Eigen::Vector2d(0, s)};
  // The four bars (centre lines through the corners).
  fill(Rectangle(c[0].x(), c[0].y() - hw, c[1].x(), c[0].y() + hw), kBar);
  fill(Rectangle(c[3].x(), c[3].y() - hw, c[2].x(), c[3].y() + hw), kBar);
  fill(Rectangle(c[0].x() - hw, c[0].y(), c[0].x() + hw, c[3].y()), kBar);
  fill(Rectangle(c[1].x() - hw, c[1].y(), c[1].x() + hw, c[2].y()), kBar);

  for (int id = 0; id < 4; ++id) {
    const Eigen::Vector2d& centre = c[id];
    if (!target.tags) {  // a clickable corner point: white disc in a dark ring
      fill(CirclePolygon(centre, 0.09, 64), kInk);
      fill(CirclePolygon(centre, 0.05, 64), kPlate);
      continue;
    }
    const TagBitmap tag = Tag36h11(id);
    const double cell = target.tag_size / tag.width_at_border;
    const double half = 0.5 * cell * tag.total_width;
    fill(Rectangle(centre.x() - half - kPlateMargin, centre.y() - half - kPlateMargin, centre.x() + half + kPlateMargin,
                   centre.y() + half + kPlateMargin),
         kPlate);
    for (int r = 0; r < tag.total_width; ++r)
      for (int col = 0; col < tag.total_width; ++col)
        if (tag.black[r][col]) {
          const double x0 = centre.x() - half + col * cell, y1 = centre.y() + half - r * cell;
          fill(Rectangle(x0, y1 - cell, x0 + cell, y1), kInk);
        }
  }
}

std::vector<Eigen::Vector2d> CalibrationTargetOutline(const CameraModel& frame_camera, const CalibrationTargetOptions& target) {
  const double half = PlateHalfSize(target), s = target.frame_size;
  std::vector<Eigen::Vector2d> out;
  for (double x : {-half, s + half})
    for (double y : {-half, s + half}) out.push_back(frame_camera.Project({x, y, 0}));
  return out;
}

CalibrationTargetLayout CalibrationTargetPlacement(const CameraModel& camera, const InrunProfile& hill,
                                                   const CalibrationTargetOptions& target,
                                                   const RenderOptions& render) {
  if (!(target.frame_size > 0) || !(target.tag_size > 0) || target.tag_size >= target.frame_size)
    throw std::invalid_argument("calibration target: need 0 < tag_size < frame_size");
  CalibrationTargetLayout layout;
  layout.frame_size = target.frame_size;
  layout.tag_size = target.tag_size;
  const double x0 = target.bottom_left_x, size = target.frame_size;
  double y0 = target.bottom_left_y;
  if (std::isnan(y0)) {
    // Lowest height at which the bottom plates clear the in-run (and the barrier's image).
    const double half = PlateHalfSize(target);
    double floor_y = -1e9;
    for (double x = x0 - half; x <= x0 + size + half + 1e-9; x += 0.02) {
      const double surface = InrunSurfaceY(hill, std::min(0.0, x));
      floor_y = std::max(floor_y, surface);
      if (render.barrier) {
        const Eigen::Vector2d px =
            camera.Project({x, surface + render.barrier_height, TowardsCamera(camera, render.barrier_z)});
        floor_y = std::max(floor_y, camera.BackProjectToPlane(px, 0).y());
      }
    }
    y0 = floor_y + half + target.clearance;
  }
  // Tag ids run bottom-left, bottom-right, top-right, top-left as the camera sees them; seen from
  // the left side the image's left is the frame's far (+X) side.
  const double left_x = SideOf(camera) == CameraSide::kLeft ? x0 + size : x0;
  const double right_x = SideOf(camera) == CameraSide::kLeft ? x0 : x0 + size;
  layout.corners_world = {Eigen::Vector2d(left_x, y0), Eigen::Vector2d(right_x, y0), Eigen::Vector2d(right_x, y0 + size),
                          Eigen::Vector2d(left_x, y0 + size)};
  for (int i = 0; i < 4; ++i)
    layout.corners_px[i] = camera.Project({layout.corners_world[i].x(), layout.corners_world[i].y(), 0});
  layout.origin_px = camera.Project({0, 0, 0});
  return layout;
}

cv::Mat RenderCalibrationFrame(const CameraModel& camera, const InrunProfile& hill,
                               const CalibrationTargetOptions& target, const RenderOptions& render,
                               CalibrationTargetLayout* layout_out) {
  const CalibrationTargetLayout layout = CalibrationTargetPlacement(camera, hill, target, render);
  SceneOptions scene;
  scene.barrier = render.barrier;
  scene.barrier_height = render.barrier_height;
  scene.barrier_z = render.barrier_z;
  scene.style = render.style;
  scene.extra_supersampling = 16;
  const CameraModel frame_camera = CameraInFrameCoordinates(
      camera, FrameFacing(camera), Eigen::Vector3d(layout.corners_world[0].x(), layout.corners_world[0].y(), 0));
  SceneLayers layers = RenderScene(camera, hill, scene, [&](SampleCanvas& canvas) {
    DrawLegs(canvas, camera, hill, layout);
    DrawCalibrationTarget(canvas, frame_camera, target);
  });
  cv::Mat image = layers.background;
  CompositeOver(image, layers.barrier_colour, layers.barrier_alpha);
  if (render.noise_sigma > 0) AddGaussianNoise(image, render.noise_sigma, SplitMix64(render.seed ^ 0xCA11B0A7ULL));
  cv::Mat out;
  image.convertTo(out, CV_8UC3);
  if (layout_out) *layout_out = layout;
  return out;
}

CalibrationTargetLayout RenderCalibrationImage(const CameraModel& camera, const InrunProfile& hill,
                                               const CalibrationTargetOptions& target,
                                               const RenderOptions& render, const std::filesystem::path& out) {
  CalibrationTargetLayout layout;
  const cv::Mat image = RenderCalibrationFrame(camera, hill, target, render, &layout);
  std::vector<uchar> png;
  if (!cv::imencode(".png", image, png)) throw std::runtime_error("calibration image: PNG encoding failed");
  WriteFileAtomically(out, std::string(png.begin(), png.end()), true);
  return layout;
}

}  // namespace skjump
