#pragma once
// Control points: pixels with known coordinates on the calibration plane.
//
// Two coordinate systems are used (docs/calibration.md §2):
//  - "frame": the 2 m frame's own axes, metres, origin at the centre of tag 0 (the frame's
//    bottom-left corner), x along the bottom edge towards tag 1, y up towards tag 3. Tag corners
//    and clicked frame corners are known in this system; the world frame is then placed by the
//    take-off edge's pixel (origin) and the frame's tilt (rotation, 0 = bottom edge horizontal).
//  - "world": the take-off frame of docs/frames_and_time.md §2 (origin at the edge, X forward, Y up).
//    Photocell posts at known s, the edge itself, or points surveyed in the world frame.
//
// Points file (CSV, header row, '#' comment lines): `u,v,x,y` in pixels (u right, v down, pixel
// centres at integers) and metres, optional columns `label` (text) and `system` (`world`, the
// default, or `frame`). A file of world points needs no origin; frame points need one (or world
// points in the same calibration, which then fix where the frame stands).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/tag_detection.h"

namespace skjump {

enum class PointSystem { kWorld, kFrame };

struct ControlPoint {
  std::string label;                                   // "tag0_BL", "post_s6", "edge", "row 5", ...
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();     // observed, px
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // known, m, in `system`
  PointSystem system = PointSystem::kWorld;
  int tag_id = -1;                                     // the tag it came from, -1 for file points
};

const char* PointSystemName(PointSystem system);

// Frame position (metres, frame system) of tag `id`'s centre: ids 0 bottom-left, 1 bottom-right,
// 2 top-right, 3 top-left as seen by the camera. Ids outside 0..3 are not frame tags.
Eigen::Vector2d FrameTagCentre(int id, double frame_size);

// The four corners of every frame tag (ids 0-3) as frame-system control points. The tag's
// printed orientation is not assumed: each detected corner is matched to the frame corner
// (bottom-left, bottom-right, top-right, top-left of the tag as mounted) whose direction from the
// tag's centre it points to in the image, given the frame's tilt `rotation_deg`.
std::vector<ControlPoint> FrameTagControlPoints(const std::vector<TagDetection>& tags, double tag_size,
                                                double frame_size, double rotation_deg);

// Reads a points file (format above). Throws InputError naming the file, line and column.
std::vector<ControlPoint> ReadControlPoints(const std::filesystem::path& path);
std::vector<ControlPoint> ParseControlPoints(const std::string& text, const std::string& name);

}  // namespace skjump
