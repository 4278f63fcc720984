#pragma once
// The renderer's rasteriser: opaque polygons filled on a supersampled canvas, reduced to
// anti-aliased pixels with exact coverage weights. Samples sit at the centres of an S x S grid
// inside each pixel (pixel centres at integer coordinates, a pixel spans +-0.5), and a sample is
// inside when its centre is (even-odd rule, half-open spans), so adjacent polygons tile without
// gaps and a shape's rendered centroid equals its geometric centroid to about 1/(S*S) px.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/camera_model.h"

namespace skjump {

using Polygon = std::vector<Eigen::Vector2d>;

class SampleCanvas {
 public:
  // `roi`: the pixel rectangle covered; `factor`: samples per pixel along each axis.
  SampleCanvas(cv::Rect roi, int factor);

  const cv::Rect& roi() const { return roi_; }
  void Clear();
  // Fills a polygon given in full-image pixel coordinates with an opaque BGR colour (painter's
  // order: later fills cover earlier ones).
  void Fill(const Polygon& pixels, const cv::Vec3b& bgr);
  // Adds weight * (premultiplied colour, coverage) of each pixel of the roi into roi-sized
  // CV_32FC3 / CV_32FC1 accumulators (created zero when empty).
  void Accumulate(cv::Mat& premultiplied, cv::Mat& alpha, float weight) const;

 private:
  cv::Rect roi_;
  int factor_;
  cv::Mat colour_;  // CV_8UC3 samples
  cv::Mat cover_;   // CV_8UC1, 1 where drawn
};

// Result over background: out = background * (1 - alpha) + premultiplied (all CV_32F, same size).
void CompositeOver(cv::Mat& background, const cv::Mat& premultiplied, const cv::Mat& alpha);

// Shapes in a world plane (metres). Densify splits edges longer than `max_edge`.
Polygon Densify(const Polygon& world, double max_edge);
Polygon CirclePolygon(const Eigen::Vector2d& centre, double radius, int points);
// The convex hull of two discs (a limb tapering from radius r0 at a to r1 at b).
Polygon TaperedCapsule(const Eigen::Vector2d& a, double r0, const Eigen::Vector2d& b, double r1, int points_per_circle = 32);
Polygon ConvexHull(Polygon points);
// Projects a polygon of the world plane Z = z into pixels: clipped to a window slightly larger
// than the image, edges densified to about 1 px so that radial distortion bends them. Every
// vertex goes through the same equations as CameraModel::Project. Points must be in front of
// the camera.
Polygon ProjectPolygon(const CameraModel& camera, const Polygon& world, double z);
// Integer pixel bounding box of polygons, grown by `margin` px (not clipped).
cv::Rect PixelBounds(const std::vector<Polygon>& polygons, int margin);

}  // namespace skjump
