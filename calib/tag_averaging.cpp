#include "calib/tag_averaging.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace skjump {
namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return NAN;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

const TagDetection* Find(const std::vector<TagDetection>& tags, int id) {
  for (const auto& tag : tags)
    if (tag.id == id) return &tag;
  return nullptr;
}

}  // namespace

AveragedTags AverageTags(const std::vector<std::vector<TagDetection>>& per_frame, const std::vector<int>& frame_numbers,
                         double min_sharpness_ratio, double max_shift_px) {
  AveragedTags result;
  result.frames_read = static_cast<int>(per_frame.size());
  if (per_frame.empty()) return result;
  // The frame tags the clip shows: those found in at least half of the frames.
  std::map<int, int> seen;
  for (const auto& tags : per_frame)
    for (const auto& tag : tags)
      if (tag.id >= 0 && tag.id <= 3) ++seen[tag.id];
  std::vector<int> expected;
  for (const auto& [id, count] : seen)
    if (2 * count >= static_cast<int>(per_frame.size())) expected.push_back(id);
  // Median sharpness and centre of each expected tag over the frames that have it.
  std::map<int, double> sharpness, centre_u, centre_v;
  for (int id : expected) {
    std::vector<double> s, u, v;
    for (const auto& tags : per_frame)
      if (const TagDetection* tag = Find(tags, id); tag && tag->refined) {
        s.push_back(tag->sharpness);
        u.push_back(tag->centre.x());
        v.push_back(tag->centre.y());
      }
    sharpness[id] = Median(s);
    centre_u[id] = Median(u);
    centre_v[id] = Median(v);
  }
  const bool single = per_frame.size() == 1;
  std::map<int, std::vector<TagDetection>> accepted;
  size_t best_frame = 0, best_count = 0;
  for (size_t i = 0; i < per_frame.size(); ++i) {
    const std::vector<TagDetection>& tags = per_frame[i];
    if (tags.size() > best_count) best_count = tags.size(), best_frame = i;
    std::string reason;
    char buffer[160];
    for (int id : expected) {
      const TagDetection* tag = Find(tags, id);
      if (!tag) {
        std::snprintf(buffer, sizeof buffer, "tag %d not found (hidden or blurred)", id);
      } else if (!single && !tag->refined) {
        std::snprintf(buffer, sizeof buffer, "tag %d: its edges could not be fitted (partly hidden?)", id);
      } else if (!single && tag->sharpness < min_sharpness_ratio * sharpness[id]) {
        std::snprintf(buffer, sizeof buffer, "tag %d blurred (sharpness %.2f, clip median %.2f)", id, tag->sharpness, sharpness[id]);
      } else if (!single && std::hypot(tag->centre.x() - centre_u[id], tag->centre.y() - centre_v[id]) > max_shift_px) {
        std::snprintf(buffer, sizeof buffer, "tag %d is %.2f px from its median position (moved or occluded)", id,
                      std::hypot(tag->centre.x() - centre_u[id], tag->centre.y() - centre_v[id]));
      } else {
        continue;
      }
      reason = buffer;
      break;
    }
    if (!reason.empty()) {
      result.skipped.push_back("frame " + std::to_string(frame_numbers[i]) + ": " + reason);
      continue;
    }
    for (int id : expected) accepted[id].push_back(*Find(tags, id));
    result.used_frames.push_back(frame_numbers[i]);
  }
  result.frames_used = static_cast<int>(result.used_frames.size());
  for (const auto& tag : per_frame[best_frame])
    if (tag.id < 0 || tag.id > 3) result.others.push_back(tag);
  if (result.frames_used == 0) return result;
  for (int id : expected) {
    const auto& list = accepted[id];
    TagDetection mean = list.front();
    for (int c = 0; c < 4; ++c) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (const auto& tag : list) sum += tag.corners[c];
      mean.corners[c] = sum / static_cast<double>(list.size());
    }
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double s = 0, rms = 0, margin = 0;
    for (const auto& tag : list) {
      centre += tag.centre;
      s += tag.sharpness;
      rms += tag.edge_rms * tag.edge_rms;
      margin += tag.decision_margin;
    }
    const double n = static_cast<double>(list.size());
    mean.centre = centre / n;
    mean.sharpness = s / n;
    mean.edge_rms = std::sqrt(rms / n);
    mean.decision_margin = margin / n;
    // Edge points of every used frame: the corners can be recomputed from all of them.
    for (int side = 0; side < 4; ++side) {
      mean.edge_points[side].clear();
      for (const auto& tag : list)
        mean.edge_points[side].insert(mean.edge_points[side].end(), tag.edge_points[side].begin(), tag.edge_points[side].end());
    }
    result.tags.push_back(mean);
  }
  return result;
}

}  // namespace skjump
