#include <string>

#include "core/error.h"
#include "kinematics/kinematics.h"

namespace skjump {

void ParseCutoffOption(const std::string& text, KinematicsOptions& k) {
  if (text == "auto") {
    k.cutoff_mode = CutoffMode::kAuto;
  } else if (text == "auto-pooled") {
    k.cutoff_mode = CutoffMode::kAutoPooled;
  } else if (text == "none") {
    k.cutoff_mode = CutoffMode::kNone;
  } else {
    size_t used = 0;
    double hz = 0;
    try {
      hz = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !(hz > 0)) throw UsageError("--cutoff must be a frequency in Hz, 'auto', 'auto-pooled' or 'none', not '" + text + "'");
    k.cutoff_mode = CutoffMode::kFixed;
    k.cutoff_hz = hz;
  }
}

}  // namespace skjump
