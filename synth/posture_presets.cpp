#include "synth/posture_presets.h"

#include "core/error.h"

namespace skjump {
namespace {

PostureKnot Knot(double at) { return PostureKnot{at, {}, {}, {}, {}, {}, {}}; }

// Chapter 4, Hip_Large group (n = 6), by the ankle's X (thesis 4.3.1, 4.3.2, 4.4.1.a).
PosturePreset HipLarge() {
  PosturePreset p;
  p.name = "hip_large";
  p.description = "thesis chapter 4 group Hip_Large (epsilon 126.0 deg at take-off), Figs. 18-24";
  p.aero_model = "Hip_Large";
  PostureKnot k0 = Knot(0);
  k0.epsilon = 126.0, k0.theta = 83.4, k0.tau = 74.3, k0.kappa = 20.3, k0.gamma = -9.1;
  PostureKnot k1 = Knot(1);
  k1.epsilon = 135.3, k1.tau = 67.5, k1.kappa = 22.8, k1.alpha = -6.4;
  PostureKnot k2 = Knot(2);
  k2.epsilon = 142.1, k2.kappa = 23.3;
  PostureKnot k3 = Knot(3);
  k3.alpha = -1.2, k3.kappa = 21.5;
  PostureKnot k4 = Knot(4);
  k4.kappa = 18.9;
  PostureKnot k5 = Knot(5);
  k5.epsilon = 147.8, k5.theta = 49.8, k5.alpha = 8.7, k5.gamma = -0.4;
  p.knots = {k0, k1, k2, k3, k4, k5};
  p.knee_0 = 116;
  p.edge_speed = 23.5;
  p.vmax = 2.38;
  p.f2_f1 = 1.32;
  p.notes = {
      "kappa at 3 and 4 m (21.5, 18.9 deg) integrated from the trunk angular velocities of Fig. 19d "
      "(-17.9, -64.8, -58.4 deg/s at 2, 3, 4 m); the thesis prints no kappa there",
      "epsilon, theta, alpha, gamma at 5 m are the means of all 12 jumpers (thesis 4.4.1.a)",
      "knee 116 deg at the 0 m photocell so that the chapter-3 hip angle stays below 95 deg",
      "F2/F1 1.32 and Vmax 2.38 m/s: large hip angles go with a late force (Hip-0m vs F2/F1, r = 0.60) "
      "and the group's high take-off (Vy -1.88 m/s at 1 m)"};
  return p;
}

// Chapter 4, Hip_Small group (n = 6).
PosturePreset HipSmall() {
  PosturePreset p;
  p.name = "hip_small";
  p.description = "thesis chapter 4 group Hip_Small (epsilon 113.7 deg at take-off), Figs. 18-24";
  p.aero_model = "Hip_Small";
  PostureKnot k0 = Knot(0);
  k0.epsilon = 113.7, k0.theta = 88.7, k0.tau = 79.6, k0.kappa = 13.3, k0.gamma = -9.1;
  PostureKnot k1 = Knot(1);
  k1.epsilon = 123.4, k1.tau = 72.0, k1.kappa = 15.5, k1.alpha = -4.7;
  PostureKnot k2 = Knot(2);
  k2.epsilon = 134.4, k2.kappa = 18.0;
  PostureKnot k3 = Knot(3);
  k3.alpha = 3.3, k3.kappa = 19.0;
  PostureKnot k4 = Knot(4);
  k4.kappa = 18.7;
  PostureKnot k5 = Knot(5);
  k5.epsilon = 147.8, k5.theta = 49.8, k5.alpha = 8.7, k5.gamma = -0.4;
  p.knots = {k0, k1, k2, k3, k4, k5};
  p.knee_0 = 120;
  p.edge_speed = 23.7;
  p.vmax = 2.25;
  p.f2_f1 = 1.18;
  p.notes = {
      "gamma at take-off -9.1 deg: the thesis gives only the mean of all 12 jumpers (about -9 for the group)",
      "kappa at 3 and 4 m (19.0, 18.7 deg) integrated from Fig. 19d (43.8, 2.1, -15.3 deg/s at 2, 3, 4 m)",
      "epsilon, theta, alpha, gamma at 5 m are the means of all 12 jumpers (thesis 4.4.1.a)",
      "edge speed 23.7 m/s: the group was faster (Vx 23.84 vs 23.49 m/s at 4 m)",
      "F2/F1 1.18 and Vmax 2.25 m/s: small hip angles go with an early force (Hip-0m vs F2/F1, r = 0.60)"};
  return p;
}

// Chapter 5, flight model of subject M.H. (the largest take-off hip angle of the 12), by time.
PosturePreset MH() {
  PosturePreset p;
  p.name = "mh";
  p.description = "thesis chapter 5 flight model of subject M.H. (epsilon 133 deg at take-off, hip flexion after 0.09 s)";
  p.aero_model = "MH";
  p.knots_by_time = true;
  PostureKnot k0 = Knot(0);
  k0.epsilon = 133.0, k0.theta = 83.4, k0.gamma = -9.1;
  PostureKnot k09 = Knot(0.09);
  k09.epsilon = 150.4;  // maximum hip extension (sigma 29.6 deg, the case-study limit)
  PostureKnot k10 = Knot(0.10);
  k10.epsilon = 150.3, k10.theta = 66.7, k10.alpha = -2.2;  // sigma 29.7
  PostureKnot k15 = Knot(0.15);
  k15.epsilon = 147.2, k15.theta = 60.4, k15.alpha = 2.9;  // sigma 32.8
  PostureKnot k20 = Knot(0.20);
  k20.epsilon = 143.7, k20.theta = 53.2, k20.alpha = 9.5;  // sigma 36.3
  PostureKnot k30 = Knot(0.30);
  k30.epsilon = 143.8, k30.theta = 45.6, k30.alpha = 15.8;  // sigma 36.2
  p.knots = {k0, k09, k10, k15, k20, k30};
  p.knee_0 = 121.1;
  p.edge_speed = 23.31;
  p.vmax = 2.37;
  p.f2_f1 = 1.28;
  p.notes = {
      "epsilon 133.0 deg at take-off (thesis 6.1) and sigma 29.7/32.8/36.3/36.2 deg at 0.10/0.15/0.20/0.30 s, "
      "theta 66.7/60.4/53.2/45.6 and alpha -2.2/2.9/9.5/15.8 deg (thesis 5.4.3.a, shared by all chapter-5 models)",
      "maximum hip extension at 0.09 s (thesis 5.2.3.c) with sigma 29.6 deg (the case study's limit)",
      "theta 83.4 and gamma -9.1 deg at take-off: the thesis is silent for M.H.; the Hip_Large mean and the "
      "all-12 mean are used",
      "knee 121.1 deg, Vmax 2.37 m/s, F2/F1 1.28, 23.31 m/s from chapter 3 (thesis 3.3.5, Fig. 15); with "
      "epsilon 133 the chapter-3 hip angle comes out near 103 deg, not the 91.3 deg of Fig. 15d: the thesis's "
      "chapters 3 and 4 disagree for M.H. and the chapter 4/5 hip angle is kept"};
  return p;
}

}  // namespace

std::vector<std::string> PosturePresetNames() { return {"hip_large", "hip_small", "mh"}; }

PosturePreset PosturePresetByName(const std::string& name) {
  if (name == "hip_large") return HipLarge();
  if (name == "hip_small") return HipSmall();
  if (name == "mh") return MH();
  throw UsageError("--posture '" + name + "' is not known; use hip_large, hip_small or mh");
}

}  // namespace skjump
