#pragma once
// The synthetic force-plate recording (force.csv: t,Fa,pc12,pc10,pc6,pc0) of a SynthMotion:
// the plate's share of the normal contact force, plus load-cell noise and ski vibration, and the
// photocell voltages, sampled on the recorder's own clock, which starts `pre_trigger` seconds
// before the trigger photocell.
//
// Photocells: 5 V idle, about 0 V while cut. A beam is cut when the right ankle's X reaches the
// photocell's X (InrunProfile::SurfacePoint(s).x) and released when it is `hold_distance`
// further on; the voltage moves linearly over `edge_time` centred on those instants, so the
// mid-level crossing interpolated between samples is the exact event (for edge_time >= 2
// sample intervals).
#include <cstdint>
#include <string>
#include <vector>

#include "synth/motion_model.h"

namespace skjump {

struct ForceRecordingSettings {
  double sample_rate = 2000;      // Hz
  double pre_trigger = 0.2;       // s, recorder start before the trigger photocell's cut
  double post_edge = 0.3;         // s, recording continues after the edge
  double trigger_photocell = 12;  // m, the photocell that triggers the camera
  double load_cell_noise = 4.0;   // N, Gaussian sigma per sample
  bool vibration = true;          // ski vibration on the plate
  double photocell_idle = 5.0, photocell_cut = 0.05, photocell_noise = 0.02;  // V
  double edge_time = 0.002;       // s
  double hold_distance = 0.25;    // m
  uint64_t seed = 1;
};

struct PhotocellEvent {
  std::string name;  // pc12, pc10, pc6, pc0
  double s = 0;      // m before the edge
  double cut = 0, release = 0;  // trial clock (s)
};

struct ForceRecording {
  double sample_rate = 0;
  double start = 0;  // trial time of sample 0 (the recorder's t = 0)
  std::vector<double> t;         // trial clock of each sample
  std::vector<double> Fa;        // N, as recorded
  std::vector<double> Fa_clean;  // N, the plate's share of the contact force without noise or vibration
  std::vector<PhotocellEvent> photocells;  // decreasing s (pc12 first), the force.csv order
  std::vector<std::vector<double>> volts;  // per photocell, V
  double trigger_time = 0;                 // trial clock of the trigger photocell's cut

  double RecorderTime(double trial_time) const { return trial_time - start; }
  // force.csv text: t (recorder clock), Fa, then the photocells.
  std::string CsvText() const;
};

ForceRecording RecordForce(const SynthMotion& motion, const ForceRecordingSettings& settings);

}  // namespace skjump
