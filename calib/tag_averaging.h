#pragma once
// Tags of a calibration clip: detections of many frames combined into one set. A frame is used
// only when every frame tag seen in most frames is found in it, edge-refined, sharp (no motion or
// focus blur) and where the other frames put it (nobody walked in front, the frame did not move);
// the used frames' corners are averaged.
#include <string>
#include <vector>

#include "calib/tag_detection.h"

namespace skjump {

struct AveragedTags {
  std::vector<TagDetection> tags;   // averaged corners, ids 0..3 that passed, sorted by id
  std::vector<TagDetection> others; // tags with other ids (not frame tags), from the best frame
  int frames_read = 0;
  int frames_used = 0;
  std::vector<int> used_frames;
  std::vector<std::string> skipped;  // "frame N: reason"
};

// `per_frame[i]` are the detections of frame `frame_numbers[i]`. `min_sharpness_ratio`: a tag
// sharper than this fraction of its median sharpness over the clip counts as sharp;
// `max_shift_px`: allowed distance of a tag's centre from its median position.
AveragedTags AverageTags(const std::vector<std::vector<TagDetection>>& per_frame, const std::vector<int>& frame_numbers,
                         double min_sharpness_ratio = 0.8, double max_shift_px = 0.5);

}  // namespace skjump
