#pragma once
// Detection of the calibration frame's AprilTags (family tag36h11, docs/calibration.md §1) with
// libapriltag, and sub-pixel refinement of each tag's outer corners by fitting straight lines to
// its four black-border edges.
//
// Pixel convention of skjump: u right, v down, pixel centres at integer coordinates.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace skjump {

struct TagDetection {
  int id = -1;
  // Outer corners of the black border in the tag's own orientation: bottom-left, bottom-right,
  // top-right, top-left of the tag as printed (libapriltag's order).
  std::array<Eigen::Vector2d, 4> corners;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // intersection of the diagonals
  int hamming = 0;               // bits corrected by the decoder
  double decision_margin = 0;    // libapriltag's confidence of the decoding
  bool refined = false;          // corners come from the edge-line fit (else libapriltag's)
  double edge_rms = 0;           // px, scatter of the edge samples about the fitted lines
  // Peak gradient of the border edges divided by their contrast (1/px): about 1 for a sharp
  // edge, 1/(2.5 sigma) for a Gaussian blur of sigma px. Used to skip blurred clip frames.
  double sharpness = 0;
  int edge_samples = 0;          // edge points used by the line fit
  // The sub-pixel edge points of each side (side i runs from corner i to corner i+1), kept so
  // that the corners can be recomputed where lens distortion bends the edges.
  std::array<std::vector<Eigen::Vector2d>, 4> edge_points;
};

struct TagDetectorOptions {
  float quad_decimate = 1.0f;  // 1 = full resolution: the frame's tags may be only ~25 px wide
  float quad_sigma = 0.0f;
  int threads = 1;
  bool refine = true;          // sub-pixel edge-line refinement of the corners
  int max_hamming = 1;         // detections with more corrected bits are dropped
};

// Finds tag36h11 tags in an 8-bit grey image. Not thread-safe; one detector per thread.
class TagDetector {
 public:
  explicit TagDetector(TagDetectorOptions options = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  // All tags found, sorted by id (a tag id seen twice is kept once, the more confident).
  std::vector<TagDetection> Detect(const cv::Mat& gray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TagDetectorOptions options_;
};

// Sub-pixel refinement of a quad's corners (order as libapriltag gives them, dark inside):
// each side's edge is located along its normal by the area under the intensity profile, a line
// is fitted to the edge points, and adjacent lines are intersected. `cell_px` is the size of one
// code cell in pixels (the black border's width), which bounds the profiles. Returns false (and
// leaves `detection` unchanged) when an edge has too few usable samples.
bool RefineTagCorners(const cv::Mat& gray, double cell_px, TagDetection& detection);

// The printed pattern of tag36h11 tag `id`: total_width x total_width cells (10 x 10: the black
// border is the inner 8 x 8, with one white cell of margin), 0 black / 255 white, one pixel per cell.
cv::Mat Tag36h11Bitmap(int id);
// Cells across the black border of a tag36h11 tag (8): tag_size spans this many cells.
int Tag36h11BorderCells();

// Corners recomputed from the stored edge points after mapping them through `undistort` (where
// the edges are straight) and the intersections back through `distort`. Returns false if the
// detection has no edge points.
bool RecomputeCorners(TagDetection& detection, const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& undistort,
                      const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& distort);

// Bilinear sample of an 8-bit grey image at (u, v), pixel centres at integers; clamps at borders.
double SampleBilinear(const cv::Mat& gray, double u, double v);

}  // namespace skjump
