// The synthetic force plate: the recording agrees with the motion, the photocells switch where
// the ankle passes, and the truth force metrics are self-consistent.
#include "synth/force_truth.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "synth/synth_test_support.h"

namespace skjump {
namespace {

using synth_test::Hill;
using synth_test::Motion;

ForceRecording Record(const SynthMotion& m, double rate = 2000, uint64_t seed = 7, double pc_noise = 0.02) {
  ForceRecordingSettings settings;
  settings.sample_rate = rate;
  settings.seed = seed;
  settings.photocell_noise = pc_noise;
  return RecordForce(m, settings);
}

// Mid-level crossing of a photocell channel, linearly interpolated (the sync module's rule).
double MidCrossing(const ForceRecording& rec, size_t channel, bool falling, double after) {
  const std::vector<double>& v = rec.volts[channel];
  const double mid = 0.5 * (5.0 + 0.05);
  for (size_t i = 1; i < v.size(); ++i) {
    if (rec.t[i] <= after) continue;
    const bool crossed = falling ? (v[i - 1] > mid && v[i] <= mid) : (v[i - 1] < mid && v[i] >= mid);
    if (crossed) return rec.t[i - 1] + (v[i - 1] - mid) / (v[i - 1] - v[i]) * (rec.t[i] - rec.t[i - 1]);
  }
  return NAN;
}

TEST(SynthForce, PhotocellsSwitchWhenTheAnkleReachesThem) {
  const SynthMotion& m = Motion("hip_large");
  for (double rate : {1000.0, 2000.0}) {
    const ForceRecording rec = Record(m, rate, 3, 0.0);
    ASSERT_EQ(rec.photocells.size(), 4u);
    EXPECT_EQ(rec.photocells[0].name, "pc12");
    EXPECT_EQ(rec.photocells[3].name, "pc0");
    for (size_t k = 0; k < rec.photocells.size(); ++k) {
      const PhotocellEvent& e = rec.photocells[k];
      EXPECT_NEAR(m.AnkleX(e.cut), Hill().SurfacePoint(e.s).x(), 1e-9) << e.name;
      EXPECT_NEAR(m.AnkleX(e.release), Hill().SurfacePoint(e.s).x() + 0.25, 1e-9) << e.name;
      EXPECT_NEAR(MidCrossing(rec, k, true, e.cut - 0.01), e.cut, 1e-9) << e.name << " at " << rate << " Hz";
      EXPECT_NEAR(MidCrossing(rec, k, false, e.cut), e.release, 1e-9) << e.name << " at " << rate << " Hz";
    }
    EXPECT_EQ(rec.photocells[3].cut, 0.0);
    // The recorder starts about 0.2 s before the trigger photocell (12 m).
    EXPECT_NEAR(rec.trigger_time - rec.start, 0.2, 1e-12);
    EXPECT_EQ(rec.trigger_time, rec.photocells[0].cut);
  }
}

TEST(SynthForce, ForceIsZeroOffThePlateAndRampsOn) {
  const SynthMotion& m = Motion("hip_large");
  const ForceRecording rec = Record(m);
  const double ramp = m.settings().load_ramp;
  for (size_t i = 0; i < rec.t.size(); ++i) {
    const double t = rec.t[i];
    if (t <= m.LoadArrival() || t >= 0) {
      EXPECT_EQ(rec.Fa_clean[i], 0) << "t=" << t;
    }
    // At least the weight's normal part less what a sinking jumper lets go on the table.
    if (t > m.LoadArrival() + ramp && t < -0.01) {
      EXPECT_GT(rec.Fa_clean[i], 8.5 * m.mass()) << "t=" << t;
    }
  }
  // The plate starts at s = 10: the load arrives after the 10 m photocell.
  EXPECT_GT(m.LoadArrival(), rec.photocells[1].cut);
}

TEST(SynthForce, ContactForceIsTheSpecModelOfTheMotion) {
  // N = m (h'' + g cos(slope(s_c)) + v^2/r(s_c)), checked against finite differences of h.
  const SynthMotion& m = Motion("hip_small");
  for (double t : {-0.5, -0.35, -0.3, -0.2, -0.1, -0.03}) {
    const double h = 1e-4;
    const double accel = (m.NormalHeight(t + h) - 2 * m.NormalHeight(t) + m.NormalHeight(t - h)) / (h * h);
    const double s = m.CogAlongTrack(t);
    const double r = Hill().Radius(s);
    const double v = (m.CogAlongTrack(t - h) - m.CogAlongTrack(t + h)) / (2 * h);
    const double expected = m.mass() * (accel + 9.81 * std::cos(Hill().SlopeDeg(s) * std::numbers::pi / 180) +
                                        (std::isfinite(r) ? v * v / r : 0.0));
    EXPECT_NEAR(m.ContactForce(t), expected, 0.05) << "t=" << t;
  }
}

TEST(SynthForce, IntegratingTheTruthNetForceGivesTheTruthNormalVelocity) {
  for (const std::string name : {"hip_large", "hip_small", "mh"}) {
    const SynthMotion& m = Motion(name);
    for (double rate : {1000.0, 2000.0}) {
      const ForceRecording rec = Record(m, rate);
      const ForceMetrics physical = PhysicalForceMetrics(m, rec);
      const std::vector<double> v = IntegratedTruthNetForce(m, rec, physical.Ts_t);
      int checked = 0;
      for (size_t i = 0; i < v.size(); ++i) {
        if (std::isnan(v[i])) continue;
        EXPECT_NEAR(v[i], m.NormalVelocity(rec.t[i]), 0.01) << name << " t=" << rec.t[i] << " at " << rate << " Hz";
        ++checked;
      }
      EXPECT_GT(checked, 300) << name;
    }
  }
}

TEST(SynthForce, PhysicalMetricsMatchTheRequestedStyle) {
  for (const std::string name : {"hip_large", "hip_small", "mh"}) {
    const SynthMotion& m = Motion(name);
    const ForceMetrics f = PhysicalForceMetrics(m, Record(m));
    EXPECT_NEAR(f.F2_F1, m.settings().preset.f2_f1, 0.002) << name;
    EXPECT_NEAR(f.Vmax, m.settings().preset.vmax, 1e-6) << name;
    EXPECT_NEAR(f.DCG_0m, m.NormalHeight(0) - m.HoldHeight(), 1e-12) << name;
    // The study: Ts at 9.53-9.40 m, DCG_0m 0.18-0.30 m, T1 between -0.40 and -0.15 s.
    EXPECT_GT(f.Ts_s, 9.35) << name;
    EXPECT_LT(f.Ts_s, 9.6) << name;
    EXPECT_GT(f.DCG_0m, 0.15) << name;
    EXPECT_LT(f.DCG_0m, 0.33) << name;
    EXPECT_LE(f.DCG_min, 0) << name;
    EXPECT_GT(f.DCG_min, -0.04) << name;
    EXPECT_LT(f.T1, -0.15) << name;
    EXPECT_GT(f.T1, -0.42) << name;
    EXPECT_GT(f.Fmax1, 15) << name;
    EXPECT_LT(f.Fmax2, 25) << name;
  }
}

TEST(SynthForce, MethodValuesDifferFromPhysicalByTheMethodsKnownBiases) {
  const SynthMotion& m = Motion("hip_large");
  const ForceRecording rec = Record(m);
  const ForceMetrics physical = PhysicalForceMetrics(m, rec), method = MethodForceMetrics(m, rec);
  // Ts from the filtered ramp lies within a few ms of the raw ramp's inflection.
  EXPECT_NEAR(method.Ts_t, physical.Ts_t, 0.004);
  // Vmax: the method misses part of the ramp's deficit, subtracts the centrifugal load until the
  // ankle (not the CoG) leaves the curve and sees the take-off unloading smoothed: it reads low.
  EXPECT_LT(method.Vmax, physical.Vmax);
  EXPECT_GT(method.Vmax, physical.Vmax - 0.25);
  EXPECT_NEAR(method.DCG_0m, physical.DCG_0m, 0.05);
  // Filtered maxima and window means stay close.
  EXPECT_NEAR(method.Fmax1, physical.Fmax1, 1.0);
  EXPECT_NEAR(method.Fmax2, physical.Fmax2, 1.0);
  EXPECT_NEAR(method.F_mean_6_0, physical.F_mean_6_0, 0.1);
  EXPECT_NEAR(method.I_6_0, physical.I_6_0, 0.02);
}

TEST(SynthForce, ExperimentOneWindowMetrics) {
  // I_6_0 = int (Fa - m g) dt / m between the 6 m and 0 m photocells; with the exact force it
  // equals the change of the normal velocity plus the weight and centrifugal parts.
  const SynthMotion& m = Motion("hip_large");
  const ForceRecording rec = Record(m, 2000, 7, 0.02);
  const ForceMetrics f = PhysicalForceMetrics(m, rec);
  const double t6 = rec.photocells[2].cut;
  double expected = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {  // midpoint rule on the continuous model
    const double t = t6 + (0 - t6) * (i + 0.5) / n;
    expected += (m.PlateFraction(t) * m.ContactForce(t) / m.mass() - 9.81) * (0 - t6) / n;
  }
  EXPECT_NEAR(f.I_6_0, expected, 0.005);
  EXPECT_GT(f.Fz_peak, f.F_mean_6_0);
}

TEST(SynthForce, RecordingIsDeterministicForASeed) {
  const SynthMotion& m = Motion("hip_large");
  const ForceRecording a = Record(m, 2000, 11), b = Record(m, 2000, 11), c = Record(m, 2000, 12);
  EXPECT_EQ(a.Fa, b.Fa);
  EXPECT_EQ(a.volts, b.volts);
  EXPECT_NE(a.Fa, c.Fa);
  EXPECT_EQ(a.Fa_clean, c.Fa_clean);
  // Noise and vibration are there, and mostly above the 20 Hz cutoff.
  double sum = 0;
  for (size_t i = 0; i < a.Fa.size(); ++i) sum += (a.Fa[i] - a.Fa_clean[i]) * (a.Fa[i] - a.Fa_clean[i]);
  EXPECT_GT(std::sqrt(sum / a.Fa.size()), 3.0);
}

TEST(SynthForce, CsvHasTheSharedColumns) {
  const SynthMotion& m = Motion("hip_large");
  const ForceRecording rec = Record(m, 1000);
  const std::string text = rec.CsvText();
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,Fa,pc12,pc10,pc6,pc0");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), static_cast<long>(rec.t.size()) + 1);
}

}  // namespace
}  // namespace skjump
