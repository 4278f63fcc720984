#include "synth/truth_files.h"

#include <cmath>
#include <string>

#include "core/csv.h"
#include "core/landmarks.h"
#include "synth/render_camera.h"

namespace skjump {
namespace {

constexpr double kRateStep = 1e-5;  // s, central differences of the exact angle curves

Json PostureJson(const TruthSample& s) {
  Json out = Json::object();
  out["t"] = s.t;
  out["CGx"] = s.cog.x();
  out["CGy"] = s.cog.y();
  out["Vx"] = s.velocity.x();
  out["Vy"] = s.velocity.y();
  out["V"] = s.velocity.norm();
  const auto& names = TruthPostureNames();
  const auto values = TruthPostureValues(s.posture);
  for (size_t i = 0; i < names.size(); ++i) out[names[i]] = values[i];
  out["kappa_dot"] = s.kappa_dot;
  out["tau_dot"] = s.tau_dot;
  for (size_t i = 0; i < kLandmarkNames.size(); ++i) {
    out[std::string(kLandmarkNames[i]) + "_x"] = s.pose.landmarks[i].x();
    out[std::string(kLandmarkNames[i]) + "_y"] = s.pose.landmarks[i].y();
  }
  return out;
}

}  // namespace

Eigen::Vector2d TruthCamera::Pixel(const Eigen::Vector2d& world, int frame) const {
  const Eigen::Vector2d px = ProjectAthletePoint(camera, world, plane_offset);
  return shake ? Eigen::Vector2d(px + shake(frame)) : px;
}

TruthSample SampleTruth(const SynthMotion& motion, double t) {
  TruthSample s;
  s.t = t;
  s.pose = motion.Pose(t);
  const CogState cog = motion.Cog(t);
  s.cog = cog.position;
  s.velocity = cog.velocity;
  s.posture = ComputeTruthPosture(s.pose.landmarks, s.velocity);
  const TruthPosture before = ComputeTruthPosture(motion.Pose(t - kRateStep).landmarks, s.velocity);
  const TruthPosture after = ComputeTruthPosture(motion.Pose(t + kRateStep).landmarks, s.velocity);
  s.kappa_dot = (after.kappa - before.kappa) / (2 * kRateStep);
  s.tau_dot = (after.tau - before.tau) / (2 * kRateStep);
  return s;
}

std::string TruthFramesCsv(const SynthMotion& motion, const VideoTiming& video, const TruthCamera& camera,
                           const VisibilityFunction& visible) {
  std::vector<std::string> header = {"frame", "t"};
  for (const auto name : kLandmarkNames)
    for (const char* suffix : {"_u", "_v", "_x", "_y", "_visible"}) header.push_back(std::string(name) + suffix);
  for (const char* name : {"CGx", "CGy", "Vx", "Vy", "V"}) header.push_back(name);
  for (const auto& name : TruthPostureNames()) header.push_back(name);
  header.push_back("kappa_dot");
  header.push_back("tau_dot");
  CsvWriter writer(header);
  for (int n = 0; n < video.frames; ++n) {
    const TruthSample s = SampleTruth(motion, video.FrameTime(n));
    const std::array<bool, 7> seen = visible(s.pose);
    std::vector<double> row = {static_cast<double>(n), s.t};
    for (size_t i = 0; i < kLandmarkNames.size(); ++i) {
      const Eigen::Vector2d px = camera.Pixel(s.pose.landmarks[i], n);
      row.insert(row.end(), {px.x(), px.y(), s.pose.landmarks[i].x(), s.pose.landmarks[i].y(), seen[i] ? 1.0 : 0.0});
    }
    row.insert(row.end(), {s.cog.x(), s.cog.y(), s.velocity.x(), s.velocity.y(), s.velocity.norm()});
    for (double value : TruthPostureValues(s.posture)) row.push_back(value);
    row.push_back(s.kappa_dot);
    row.push_back(s.tau_dot);
    writer.AddRow(row);
  }
  return writer.ToString();
}

int FirstFullyVisibleFrame(const SynthMotion& motion, const VideoTiming& video, const VisibilityFunction& visible) {
  for (int n = 0; n < video.frames; ++n) {
    const auto seen = visible(motion.Pose(video.FrameTime(n)));
    bool all = true;
    for (bool b : seen) all = all && b;
    if (all) return n;
  }
  return -1;
}

std::string SeedsCsv(const SynthMotion& motion, const VideoTiming& video, const TruthCamera& camera, int frame) {
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  LandmarkSeries series = LandmarkSeries::Empty(names, {frame}, LandmarkUnit::kPixels);
  const BodyPose pose = motion.Pose(video.FrameTime(frame));
  for (size_t i = 0; i < names.size(); ++i) {
    series.points[i][0] = camera.Pixel(pose.landmarks[i], frame);
    series.quality[i][0] = 1.0;
  }
  return LandmarkCsvText(series);
}

Json TakeoffTruthJson(const TakeoffTruthInputs& in) {
  const SynthMotion& motion = *in.motion;
  const ForceRecording& rec = *in.recording;
  Json out = Json::object();
  // Take-off: the ankle's X crosses 0, which is t = 0 by construction of the trial clock.
  const double t_takeoff = motion.TimeAnkleReachesX(0.0);
  const TruthSample takeoff = SampleTruth(motion, t_takeoff);
  Json takeoff_json = PostureJson(takeoff);
  takeoff_json["frame"] = in.video.FrameOf(t_takeoff);
  out["takeoff"] = takeoff_json;

  double t_pc0 = 0;
  for (const auto& e : rec.photocells)
    if (e.s == 0) t_pc0 = e.cut;
  const TruthSample at_pc0 = SampleTruth(motion, t_pc0);
  out["photocell_0m"] = {{"t", t_pc0}, {"frame", in.video.FrameOf(t_pc0)}, {"knee_0m", at_pc0.posture.knee},
                         {"hip_0m", at_pc0.posture.hip}};

  Json rows = Json::array();
  TruthSample first;
  for (int d = 0; d <= 5; ++d) {
    const double t = motion.TimeAnkleReachesX(d);
    const TruthSample s = SampleTruth(motion, t);
    if (d == 0) first = s;
    Json row = PostureJson(s);
    row["distance"] = d;
    row["frame"] = in.video.FrameOf(t);
    row["dVx"] = s.velocity.x() - first.velocity.x();
    row["dVy"] = s.velocity.y() - first.velocity.y();
    row["DCGy"] = s.cog.y() - first.cog.y();
    rows.push_back(row);
  }
  out["by_distance"] = rows;
  out["delta_kappa"] = rows[5]["kappa"].get<double>() - rows[0]["kappa"].get<double>();
  out["delta_tau"] = rows[5]["tau"].get<double>() - rows[0]["tau"].get<double>();

  Json photocells = Json::object();
  for (const auto& e : rec.photocells) photocells[e.name] = e.cut;
  const ForceMetrics method = MethodForceMetrics(motion, rec, in.method);
  const ForceMetrics physical = PhysicalForceMetrics(motion, rec);
  Json physical_json = ForceMetricsToJson(physical);
  physical_json["V_takeoff"] = motion.NormalVelocity(0);
  out["force"] = {{"method", ForceMetricsToJson(method)},
                  {"physical", physical_json},
                  {"photocells", photocells},
                  {"photocell_release", [&] {
                     Json r = Json::object();
                     for (const auto& e : rec.photocells) r[e.name] = e.release;
                     return r;
                   }()},
                  {"recorder_time_of_pc0", rec.RecorderTime(t_pc0)},
                  {"recorder_start", rec.start},
                  {"sample_rate", rec.sample_rate},
                  {"mass", motion.mass()},
                  {"method_settings",
                   {{"filter", "Butterworth low-pass, zero-lag (forward-backward), scipy filtfilt edges"},
                    {"order", in.method.order},
                    {"cutoff_hz", in.method.cutoff},
                    {"cutoff_hz_experiment1", in.method.cutoff_exp1},
                    {"signal", "noise-free recording (plate share of the contact force, no vibration, no noise)"},
                    {"s_of_t", "true along-track position of the right ankle"},
                    {"v_centrifugal", "photocell speed over the curve, (10 - 6) m / (t_pc6 - t_pc10)"},
                    {"Ts", "zero of the second difference of the filtered force at its steepest rise after pc10"},
                    {"integration", "trapezoids on the samples from Ts (v = 0) to the 0 m photocell"}}}};
  out["sync"] = {{"trigger_photocell", in.trigger_photocell},
                 {"trigger_time", rec.trigger_time},
                 {"latency", in.video.latency},
                 {"fps", in.video.fps},
                 {"frame0_time", in.video.frame0_time},
                 {"frames", in.video.frames}};
  out["synthetic"] = in.generator;
  return out;
}

}  // namespace skjump
