#include "flight/integrity_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/string_printf.h"

namespace skjump::flight {
namespace {

// Collects findings of one criterion, keeping the worst few per scope.
class Collector {
 public:
  Collector(std::string id, std::string description, int keep) : keep_(keep) {
    c_.id = std::move(id);
    c_.description = std::move(description);
  }
  void Checked() { ++c_.checked; }
  void Fail(bool grid, IntegrityFinding finding) {
    auto& list = grid ? c_.worst_grid : c_.worst_typical;
    (grid ? c_.failed_grid : c_.failed_typical)++;
    list.push_back(std::move(finding));
    std::stable_sort(list.begin(), list.end(),
                     [](const IntegrityFinding& a, const IntegrityFinding& b) { return a.severity > b.severity; });
    if (static_cast<int>(list.size()) > keep_) list.pop_back();
  }
  IntegrityCriterion Take() { return std::move(c_); }

 private:
  IntegrityCriterion c_;
  int keep_;
};

bool Inside(const Posture& p, const PostureDomain& domain) { return DomainViolations(p, domain).empty(); }

std::vector<double> Range(double from, double to, double step) {
  std::vector<double> values;
  for (int n = 0;; ++n) {
    const double v = from + n * step;
    if (v > to + 1e-9) break;
    values.push_back(v);
  }
  if (values.empty() || values.back() < to - 1e-9) values.push_back(to);
  return values;
}

}  // namespace

std::vector<NamedPosture> TypicalFlightPostures() {
  std::vector<NamedPosture> postures;
  // Take-off (0 m), chapter 4 group means: theta 83.4 / 88.7, eps 126.0 / 113.7 -> sigma 54.0 / 66.3;
  // alpha = ski angle gamma (-9.1) - beta (-5.3) = -3.8.
  postures.push_back({"take-off Hip_Large (ch. 4, 0 m)", {-3.8, 83.4, 54.0, 0.0, 170.0}});
  postures.push_back({"take-off Hip_Small (ch. 4, 0 m)", {-3.8, 88.7, 66.3, 0.0, 170.0}});
  // The study's flight-model knots (5.4.3.a): theta, lambda, alpha shared, sigma per model.
  const double t_knots[] = {0.10, 0.15, 0.20};
  const double theta[] = {66.7, 60.4, 53.2}, lambda[] = {0.1, 2.8, 6.4}, alpha[] = {-2.2, 2.9, 9.5};
  const std::map<std::string, std::array<double, 3>> sigma = {
      {"Hip_Large", {37.3, 35.8, 34.5}}, {"Hip_Small", {43.8, 37.3, 33.2}}, {"M.H.", {29.7, 32.8, 36.3}},
      {"M.H._case_study", {29.6, 29.6, 29.6}}};
  for (const auto& [model, s] : sigma)
    for (int n = 0; n < 3; ++n)
      postures.push_back({model + " t " + StringPrintf("%.2f", t_knots[n]) + " s (5.4.3.a)", {alpha[n], theta[n], s[n], lambda[n], 170.0}});
  postures.push_back({"M.H. t 0.30 s (5.4.3.a)", {15.8, 45.6, 36.2, 9.0, 170.0}});
  postures.push_back({"M.H._case_study t 0.30 s (5.4.3.a)", {15.8, 45.6, 29.4, 9.0, 170.0}});
  // Stable flight (Schmoelzer 2005 as quoted in 4.4.1.a: eps 160, theta 20, alpha 40), V-style.
  postures.push_back({"stable flight (4.4.1.a)", {40.0, 20.0, 20.0, 15.0, 170.0}});
  postures.push_back({"stable flight, arms at 185 deg", {35.0, 20.0, 20.0, 15.0, 185.0}});
  // Fig. 49's wind-tunnel conditions (theta 70 and 50, lambda 0).
  for (double s : {30.0, 40.0, 60.0}) {
    postures.push_back({"Fig. 49a theta 70 sigma " + StringPrintf("%.0f", s), {5.0, 70.0, s, 0.0, 170.0}});
    postures.push_back({"Fig. 49b theta 50 sigma " + StringPrintf("%.0f", s), {10.0, 50.0, s, 0.0, 170.0}});
  }
  // Fig. 37's posture.
  postures.push_back({"Fig. 37 (theta 75, sigma 70, lambda 0, phi 170)", {10.0, 75.0, 70.0, 0.0, 170.0}});
  return postures;
}

std::vector<Posture> Figure37Sweep() {
  std::vector<Posture> sweep;
  for (double a = -5.0; a <= 45.0 + 1e-9; a += 5.0) sweep.push_back({a, 75.0, 70.0, 0.0, 170.0});
  return sweep;
}

std::string IntegrityReport::Summary() const {
  if (passed) return "PASSED";
  std::string text = "FAILED:";
  bool first = true;
  for (const auto& c : criteria) {
    if (c.passed()) continue;
    text += first ? " " : "; ";
    first = false;
    text += c.id + " at " + std::to_string(c.failed_grid) + " grid and " + std::to_string(c.failed_typical) +
            " typical postures";
    const auto& list = !c.worst_typical.empty() ? c.worst_typical : c.worst_grid;
    if (!list.empty()) text += " (e.g. " + list.front().detail + " at " + DescribePosture(list.front().posture) + ")";
  }
  // The study's own figure for comparison: Fig. 37 shows S_D rising and positive at this posture.
  const std::pair<Posture, AeroCoefficients>* lowest = nullptr;
  for (const auto& entry : figure37)
    if (!lowest || entry.second.S_D < lowest->second.S_D) lowest = &entry;
  if (lowest && lowest->second.S_D < 0)
    text += "; at Fig. 37's posture (theta 75, sigma 70, lambda 0, phi 170) S_D = " + StringPrintf("%.3f", lowest->second.S_D) +
            " m^2 at alpha " + StringPrintf("%g", lowest->first.alpha);
  for (const auto& entry : figure37)
    if (entry.first.alpha == 10.0 && lowest && lowest->first.alpha != 10.0 && entry.second.S_D < 0)
      text += " (" + StringPrintf("%.3f", entry.second.S_D) + " m^2 at alpha 10)";
  return text;
}

IntegrityReport CheckIntegrity(const PostureAeroModel& model, const IntegrityLimits& limits) {
  const int keep = limits.worst_listed;
  Collector negative("negative_drag", "drag area S_D below " + StringPrintf("%g", limits.min_drag) + " m^2", keep);
  Collector area("area_bound", "|S_L| or |S_D| above " + StringPrintf("%g", limits.max_abs_area) + " m^2", keep);
  Collector moment("moment_bound", "|Q_M| above " + StringPrintf("%g", limits.max_abs_moment) + " m^3", keep);
  Collector typical_range("typical_range",
                          "at a typical posture S_D outside " + StringPrintf("%g", limits.typical_drag_min) + ".." +
                              StringPrintf("%g", limits.typical_drag_max) + " m^2 or S_L outside " +
                              StringPrintf("%g", limits.typical_lift_min) + ".." + StringPrintf("%g", limits.typical_lift_max) + " m^2",
                          keep);
  Collector falling("drag_falls_with_alpha",
                    "at a typical posture S_D drops by more than " + StringPrintf("%g", limits.max_drag_drop) +
                        " m^2 over a " + StringPrintf("%g", limits.alpha_sweep_step) + " deg increase of alpha (" +
                        StringPrintf("%g", limits.alpha_sweep_from) + ".." + StringPrintf("%g", limits.alpha_sweep_to) + " deg)",
                    keep);
  Collector finite("not_finite", "a value is not finite", keep);

  IntegrityReport report;
  auto check_point = [&](const Posture& p, const AeroCoefficients& v, bool grid, const std::string& where) {
    negative.Checked();
    area.Checked();
    finite.Checked();
    if (!std::isfinite(v.S_L) || !std::isfinite(v.S_D) || (model.has_moment() && !std::isfinite(v.Q_M))) {
      finite.Fail(grid, {where, p, v, 1e300, "a non-finite value"});
      return;
    }
    if (v.S_D < limits.min_drag)
      negative.Fail(grid, {where, p, v, limits.min_drag - v.S_D, "S_D = " + StringPrintf("%.4g", v.S_D) + " m^2"});
    const double worst_area = std::max(std::abs(v.S_L), std::abs(v.S_D));
    if (worst_area > limits.max_abs_area)
      area.Fail(grid, {where, p, v, worst_area - limits.max_abs_area,
                       "S_L = " + StringPrintf("%.4g", v.S_L) + " m^2, S_D = " + StringPrintf("%.4g", v.S_D) + " m^2"});
    if (model.has_moment()) {
      moment.Checked();
      if (std::abs(v.Q_M) > limits.max_abs_moment)
        moment.Fail(grid, {where, p, v, std::abs(v.Q_M) - limits.max_abs_moment, "Q_M = " + StringPrintf("%.4g", v.Q_M) + " m^3"});
    }
  };

  // The grid over the model's domain.
  const PostureDomain& d = model.domain;
  const auto alphas = Range(d.min[0], d.max[0], 5.0);
  const auto thetas = Range(d.min[1], d.max[1], 10.0);
  const auto sigmas = Range(d.min[2], d.max[2], 10.0);
  const auto lambdas = Range(d.min[3], d.max[3], 5.0);
  const std::vector<double> phis = {d.min[4], 0.5 * (d.min[4] + d.max[4]), d.max[4]};
  for (double a : alphas)
    for (double t : thetas)
      for (double s : sigmas)
        for (double l : lambdas)
          for (double f : phis) {
            const Posture p{a, t, s, l, f};
            check_point(p, model.EvaluateInsideDomain(p), true, "grid");
            ++report.grid_points;
          }

  // Typical postures, their alpha sweeps and Fig. 37.
  for (const auto& named : TypicalFlightPostures()) {
    if (!Inside(named.posture, d)) continue;
    const AeroCoefficients v = model.EvaluateInsideDomain(named.posture);
    report.typical.push_back({named, v});
    ++report.typical_points;
    check_point(named.posture, v, false, named.name);
    typical_range.Checked();
    if (std::isfinite(v.S_D) && std::isfinite(v.S_L) &&
        (v.S_D < limits.typical_drag_min || v.S_D > limits.typical_drag_max || v.S_L < limits.typical_lift_min ||
         v.S_L > limits.typical_lift_max)) {
      const double severity = std::max({limits.typical_drag_min - v.S_D, v.S_D - limits.typical_drag_max,
                                        limits.typical_lift_min - v.S_L, v.S_L - limits.typical_lift_max});
      typical_range.Fail(false, {named.name, named.posture, v, severity,
                                 "S_L = " + StringPrintf("%.4g", v.S_L) + " m^2, S_D = " + StringPrintf("%.4g", v.S_D) + " m^2"});
    }
    // Drag along alpha at this posture's other angles.
    Posture previous = named.posture;
    AeroCoefficients previous_value{};
    bool have_previous = false;
    for (double a : Range(limits.alpha_sweep_from, limits.alpha_sweep_to, limits.alpha_sweep_step)) {
      Posture p = named.posture;
      p.alpha = a;
      if (!Inside(p, d)) continue;
      const AeroCoefficients value = model.EvaluateInsideDomain(p);
      if (!(a == named.posture.alpha)) {
        check_point(p, value, false, named.name + ", alpha " + StringPrintf("%g", a));
        ++report.typical_points;
      }
      if (have_previous) {
        falling.Checked();
        const double drop = previous_value.S_D - value.S_D;
        if (std::isfinite(drop) && drop > limits.max_drag_drop)
          falling.Fail(false, {named.name, p, value, drop - limits.max_drag_drop,
                               "S_D falls from " + StringPrintf("%.4g", previous_value.S_D) + " m^2 at alpha " +
                                   StringPrintf("%g", previous.alpha) + " to " + StringPrintf("%.4g", value.S_D) + " m^2 at alpha " +
                                   StringPrintf("%g", a)});
      }
      previous = p;
      previous_value = value;
      have_previous = true;
    }
  }
  for (const Posture& p : Figure37Sweep()) {
    if (!Inside(p, d)) continue;
    const AeroCoefficients v = model.EvaluateInsideDomain(p);
    report.figure37.push_back({p, v});
    check_point(p, v, false, "Fig. 37 sweep");
    ++report.typical_points;
  }

  report.criteria = {negative.Take(), area.Take(), moment.Take(), typical_range.Take(), falling.Take(), finite.Take()};
  report.passed = std::all_of(report.criteria.begin(), report.criteria.end(),
                              [](const IntegrityCriterion& c) { return c.passed(); });
  return report;
}

}  // namespace skjump::flight
