#pragma once
// The segment model of docs/segment_model.md: Winter's (1990) segment table plus the equipment.
// The flight model's Table 6 (skis, foot, shank, thigh, trunk, head_neck, arms) and the video
// model of chapter 4 (five rigid segments HAT, thigh, shank, foot, skis between the seven
// landmarks) come from the same table, so both agree on the masses.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/athlete.h"

namespace skjump {

struct SegmentParameters {
  std::string name;
  double mass_fraction = 0;      // of body mass, per side for bilateral segments
  double com_from_proximal = 0;  // fraction of the segment length
  double length_per_height = 0;
  bool bilateral = false;
  std::string proximal, distal;  // end points (landmark names where the video model has them)
};

struct AnthropometricTable {
  std::vector<SegmentParameters> segments;  // foot, shank, thigh, trunk, head_neck, arms
  SegmentParameters hat;                    // trunk + head_neck + arms as one segment
  std::vector<std::string> hat_parts;

  // data/anthropometry/winter1990.json unless another file is given.
  static AnthropometricTable Load(const std::filesystem::path& path);
  static AnthropometricTable Winter1990();
  const SegmentParameters& Find(const std::string& name) const;
};

// One row of Table 6: a segment of the athlete with its equipment.
struct SegmentRow {
  std::string segment;
  double length = 0;             // m
  double mass = 0;               // kg, body part (both sides) + equipment
  double equipment_mass = 0;     // kg, of which equipment
  double com_from_proximal = 0;  // m
};

// Table 6 for an athlete: skis (when equipped), foot, shank, thigh, trunk, head_neck, arms,
// then HAT = trunk + head_neck + arms. Throws InputError for equipment on an unknown segment.
std::vector<SegmentRow> SegmentTable(const AnthropometricTable& table, const Athlete& athlete);

// The five-segment video model: a segment runs from one landmark to another and has its
// centre of mass at `com_fraction` of the way.
struct VideoSegment {
  std::string name;
  int proximal = 0, distal = 0;  // indices into kLandmarkNames
  double mass = 0;               // kg, body + equipment
  double com_fraction = 0;
};

struct VideoSegmentModel {
  std::vector<VideoSegment> segments;  // HAT, thigh, shank, foot, skis
  double total_mass = 0;               // sum of the segment masses
};

VideoSegmentModel BuildVideoSegmentModel(const AnthropometricTable& table, const Athlete& athlete);

// Whole-system centre of gravity from the seven landmarks (order of kLandmarkNames, metres).
// NaN when a landmark a segment needs is missing.
Eigen::Vector2d CentreOfGravity(const VideoSegmentModel& model, const std::array<Eigen::Vector2d, 7>& landmarks);

}  // namespace skjump
