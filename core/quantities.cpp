#include "core/quantities.h"

#include <cmath>

#include "core/string_printf.h"

namespace skjump {
namespace {

// Angles 0.1 deg, angular velocities 1 deg/s, velocities 0.01 m/s, forces 0.01 N/kg,
// positions and displacements mm, times 1 ms (a frame at 240 fps is 4.2 ms).
const std::vector<Quantity> kQuantities = {
    // Time and place.
    {"t", "time on the trial clock", "t", "s", 1, 3, "seconds from the 0 m photocell (without a force recording: from the take-off)"},
    {"time", "time from the take-off", "t", "s", 1, 3, "seconds from the instant the ankle crosses the take-off edge (X = 0)"},
    {"distance", "distance past the edge", "X", "m", 1, 0, "where the ankle is when the values are sampled (0 m = the take-off edge)"},
    {"frame", "video frame", "", "", 1, 2, "frame number in the video (fractional: interpolated between frames)"},
    // Centre of gravity (whole system, body and equipment).
    {"CGx", "horizontal CoG position", "CGx", "mm", 1000, 0, "centre of gravity of body and equipment, forward from the take-off edge"},
    {"CGy", "vertical CoG position", "CGy", "mm", 1000, 0, "centre of gravity of body and equipment, above the take-off edge"},
    {"Vx", "horizontal CoG velocity", "Vx", "m/s", 1, 2, "forward speed of the centre of gravity"},
    {"Vy", "vertical CoG velocity", "Vy", "m/s", 1, 2, "upward speed of the centre of gravity (negative: going down)"},
    {"V", "CoG speed", "V", "m/s", 1, 2, "magnitude of the centre of gravity's velocity"},
    {"dVx", "change of horizontal CoG velocity", "ΔVx", "m/s", 1, 2, "Vx minus its value at 0 m"},
    {"dVy", "change of vertical CoG velocity", "ΔVy", "m/s", 1, 2, "Vy minus its value at 0 m"},
    {"DCGy", "CoG drop since the take-off", "ΔCGy", "mm", 1000, 0, "CGy minus its value at the take-off instant (negative: below)"},
    // Angles (counter-clockwise positive as seen from the right side).
    {"beta", "flight-path angle", "β", "deg", 1, 1, "direction of the CoG velocity to the horizontal (negative: descending)"},
    {"gamma", "ski angle", "γ", "deg", 1, 1, "angle of the skis (tail to tip) to the horizontal"},
    {"alpha", "angle of attack", "α", "deg", 1, 1, "ski angle minus flight-path angle (γ − β)"},
    {"tau", "leg angle", "τ", "deg", 1, 1, "angle of the ankle-to-hip line to the horizontal"},
    {"kappa", "trunk angle", "κ", "deg", 1, 1, "angle of the hip-to-shoulder line to the horizontal"},
    {"theta", "leg-to-ski angle", "θ", "deg", 1, 1, "leg angle minus ski angle (τ − γ)"},
    {"epsilon", "hip angle (trunk to leg)", "ε", "deg", 1, 1, "angle shoulder–hip–ankle: 180° + κ − τ"},
    {"sigma", "hip bending angle", "σ", "deg", 1, 1, "180° − ε, as in the wind-tunnel model"},
    {"knee", "knee joint angle", "", "deg", 1, 1, "interior angle hip–knee–ankle (180°: straight leg)"},
    {"hip", "hip joint angle (trunk to thigh)", "", "deg", 1, 1, "interior angle shoulder–hip–knee"},
    {"thigh", "thigh segment angle", "", "deg", 1, 1, "angle of the knee-to-hip line to the horizontal"},
    {"shank", "shank segment angle", "", "deg", 1, 1, "angle of the ankle-to-knee line to the horizontal"},
    {"foot", "foot segment angle", "", "deg", 1, 1, "angle of the toe-to-ankle line to the horizontal"},
    {"kappa_dot", "trunk angular velocity", "κ̇", "deg/s", 1, 0, "rate of change of the trunk angle κ"},
    {"tau_dot", "leg angular velocity", "τ̇", "deg/s", 1, 0, "rate of change of the leg angle τ"},
    {"delta_kappa", "change of trunk angle, 0 to 5 m", "Δκ", "deg", 1, 1, "κ at 5 m minus κ at 0 m"},
    {"delta_tau", "change of leg angle, 0 to 5 m", "Δτ", "deg", 1, 1, "τ at 5 m minus τ at 0 m"},
    {"knee_0m", "knee joint angle at the 0 m photocell", "", "deg", 1, 1, "interior angle hip–knee–ankle when the 0 m beam is cut"},
    {"hip_0m", "hip joint angle at the 0 m photocell", "", "deg", 1, 1, "interior angle shoulder–hip–knee when the 0 m beam is cut"},
    // Force plate (per kg of body mass) and the normal CoG motion integrated from it.
    {"F", "plate force per body mass", "F", "N/kg", 1, 2, "force normal to the in-run measured by the plate, divided by the body mass"},
    {"v", "normal CoG velocity", "v", "m/s", 1, 2, "CoG velocity normal to the in-run, integrated from the net force from Ts"},
    {"DCG", "normal CoG displacement", "DCG", "mm", 1000, 0, "CoG displacement normal to the in-run, integrated from v from Ts"},
    {"Fmax1", "peak force on the transition curve", "Fmax1", "N/kg", 1, 2, "largest plate force per kg between 10 m and 6.2 m before the edge"},
    {"Fmax2", "peak force on the straight", "Fmax2", "N/kg", 1, 2, "largest plate force per kg between 6.2 m and the edge"},
    {"F2_F1", "force ratio straight to curve", "Fmax2/Fmax1", "", 1, 2, "Fmax2 divided by Fmax1"},
    {"Vmax", "peak normal CoG velocity", "Vmax", "m/s", 1, 2, "largest normal CoG velocity v of the push"},
    {"DCG_min", "lowest normal CoG displacement", "DCGmin", "mm", 1000, 0, "smallest normal CoG displacement (the squat before the push)"},
    {"T1", "time of the lowest CoG displacement", "T1", "s", 1, 3, "time of DCGmin from the 0 m photocell (negative: before the edge)"},
    {"DCG_0m", "normal CoG displacement at 0 m", "DCG0m", "mm", 1000, 0, "normal CoG displacement when the 0 m beam is cut"},
    {"Ts_s", "start of the push, place", "Ts", "m", 1, 2, "distance before the edge of the loading ramp's inflection point Ts"},
    {"Ts_t", "start of the push, time", "t(Ts)", "s", 1, 3, "time of Ts from the 0 m photocell"},
    {"F_mean_6_0", "mean force 6 m to 0 m", "F̄6–0", "N/kg", 1, 2, "mean plate force per kg between the 6 m and the 0 m photocells"},
    {"Fz_peak", "peak force 6 m to 0 m", "Fpeak", "N/kg", 1, 2, "largest plate force per kg between the 6 m and the 0 m photocells"},
    {"I_6_0", "impulse 6 m to 0 m", "I6–0", "N·s/kg", 1, 2, "integral of the plate force less body weight, per kg, from 6 m to 0 m"},
    // Athlete and trial.
    {"height", "body height", "", "m", 1, 2, "standing height of the athlete"},
    {"body_mass", "body mass", "", "kg", 1, 1, "mass of the athlete without equipment"},
    {"total_mass", "mass with equipment", "", "kg", 1, 1, "athlete plus skis, boots, suit and helmet"},
    {"trial.round", "round", "", "", 1, 0, "the competition or training round of the jump"},
    {"trial.distance", "jump distance", "", "m", 1, 1, "official distance of the jump"},
    {"trial.speed", "in-run speed", "", "m/s", 1, 2, "speed at the end of the in-run, as recorded"},
    // Calibration and synchronisation.
    {"points", "control points", "", "", 1, 0, "points of known world position used for the calibration"},
    {"rms_px", "calibration residual (RMS)", "", "px", 1, 2, "root mean square distance between measured and mapped control points, image"},
    {"max_px", "calibration residual (largest)", "", "px", 1, 2, "largest distance between measured and mapped control points, image"},
    {"rms_mm", "calibration residual in the world (RMS)", "", "mm", 1, 1, "root mean square distance between known and mapped control points"},
    {"max_mm", "calibration residual in the world (largest)", "", "mm", 1, 1, "largest distance between known and mapped control points"},
    {"offset_ms", "video minus force clock", "", "ms", 1, 2, "video time of the ankle at the 0 m photocell minus the photocell's time"},
    {"offset_frames", "video minus force clock", "", "frames", 1, 2, "the same in video frames (flagged above 1 frame)"},
};

}  // namespace

const std::vector<Quantity>& AllQuantities() { return kQuantities; }

const Quantity* FindQuantity(std::string_view key) {
  for (const Quantity& q : kQuantities)
    if (q.key == key) return &q;
  return nullptr;
}

std::string QuantityLabel(std::string_view key) {
  const Quantity* q = FindQuantity(key);
  if (!q) return std::string(key);
  std::string label(q->name);
  if (!q->symbol.empty()) label += " " + std::string(q->symbol);
  if (!q->unit.empty()) label += " (" + std::string(q->unit) + ")";
  return label;
}

std::string QuantityShortLabel(std::string_view key) {
  const Quantity* q = FindQuantity(key);
  if (!q) return std::string(key);
  std::string label(q->symbol.empty() ? q->name : q->symbol);
  if (!q->unit.empty()) label += " (" + std::string(q->unit) + ")";
  return label;
}

double ShownValue(std::string_view key, double value) {
  const Quantity* q = FindQuantity(key);
  return q ? value * q->scale : value;
}

std::string FormatQuantity(std::string_view key, double value) {
  if (!std::isfinite(value)) return "–";
  const Quantity* q = FindQuantity(key);
  const int decimals = q ? q->decimals : 3;
  const double shown = ShownValue(key, value);
  std::string text = StringPrintf("%.*f", decimals, shown);
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);  // no "-0.0"
  return text;
}

std::string FormatQuantityWithUnit(std::string_view key, double value) {
  const Quantity* q = FindQuantity(key);
  std::string text = FormatQuantity(key, value);
  if (q && !q->unit.empty() && std::isfinite(value)) text += " " + std::string(q->unit);
  return text;
}

}  // namespace skjump
