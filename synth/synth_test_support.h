#pragma once
// Shared fixtures of the synth/ unit tests: the default athlete, the hill and one motion per
// posture preset (built once per test binary; building takes about a second).
#include <map>
#include <memory>
#include <string>

#include "core/athlete.h"
#include "core/data_path.h"
#include "core/inrun_profile.h"
#include "core/json_file.h"
#include "kinematics/segment_model.h"
#include "synth/body_geometry.h"
#include "synth/implied_areas.h"
#include "synth/motion_model.h"

namespace skjump::synth_test {

inline Athlete Table6Athlete() {
  Json json = {{"name", "test"}, {"height", 1.75}, {"body_mass", 61.6}};
  json["equipment"] = ReadJsonFile(DataDirectory() / "equipment" / "thesis_table6.json");
  return ParseAthlete(json, ".", "test");
}

inline const InrunProfile& Hill() {
  static const InrunProfile hill = InrunProfile::Load(DataDirectory() / "hills" / "hakuba_k90_takeoff.json");
  return hill;
}

inline const BodyGeometry& Body() {
  static const BodyGeometry body = BodyGeometry::ForAthlete(AnthropometricTable::Winter1990(), Table6Athlete());
  return body;
}

inline SynthMotionSettings SettingsFor(const std::string& preset) {
  SynthMotionSettings settings;
  settings.preset = PosturePresetByName(preset);
  return settings;
}

inline std::unique_ptr<SynthMotion> MakeMotion(const SynthMotionSettings& settings) {
  const ImpliedAreas aero =
      ImpliedAreas::Load(DataDirectory() / "aero" / "thesis_implied_areas.json", settings.preset.aero_model);
  return std::make_unique<SynthMotion>(Hill(), Body(), aero, settings);
}

// One motion per preset name, cached.
inline const SynthMotion& Motion(const std::string& preset) {
  static std::map<std::string, std::unique_ptr<SynthMotion>> cache;
  auto& slot = cache[preset];
  if (!slot) slot = MakeMotion(SettingsFor(preset));
  return *slot;
}

}  // namespace skjump::synth_test
