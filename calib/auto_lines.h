#pragma once
// Straight edges found automatically in the empty scene (the calibration image, or a clip's first
// frame, without the athlete): the in-run's edges, fence rails, the horizon. OpenCV's line
// segment detector finds candidates; only long ones are kept (at least `min_length_fraction` of
// the image width), and each is refined to sub-pixel edge points: the gradient peak along the
// segment's normal every `step_px`, so the points follow the edge's curvature under lens
// distortion. Segments on the calibration frame itself are left out (its tags are a separate source).
// The lines are only straight in the world where the scene's edge is: a user should look at the
// reported list (and the debug image) before trusting them; `--lines auto` is never implied.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/field_fit.h"
#include "calib/tag_detection.h"

namespace skjump {

struct AutoLineOptions {
  double min_length_fraction = 0.2;  // of the image width
  double step_px = 4;                // spacing of the refined edge points
  double search_px = 3;              // half-width of the normal search
  double min_contrast = 20;          // grey levels across the edge
  int max_lines = 12;                // the longest ones
};

// Lines of `grey` (8-bit), labelled "auto N" with source "auto", longest first. `exclude`
// (pixel polygons, e.g. the frame's tags) masks regions whose segments are dropped.
std::vector<PixelPolyline> FindStraightEdges(const cv::Mat& grey, const AutoLineOptions& options = {},
                                             const std::vector<std::vector<cv::Point>>& exclude = {});

// The calibration frame's region in `grey` (the hull of its tags, grown by half), to exclude.
std::vector<std::vector<cv::Point>> TagRegions(const cv::Mat& grey, const TagDetectorOptions& detector);

// The first frame of a video as 8-bit grey; InputError when it does not decode.
cv::Mat FirstVideoFrameGrey(const std::filesystem::path& clip);

}  // namespace skjump
