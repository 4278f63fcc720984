#include "flight/time_function_aero.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skjump::flight {

std::vector<double> KnotsFromPhaseMeans(const std::vector<double>& bounds, const std::vector<double>& means) {
  const size_t N = means.size();
  if (N == 0 || bounds.size() != N + 1) throw std::invalid_argument("KnotsFromPhaseMeans: sizes");
  // v_{i+1} = 2 m_i - v_i, so v_i = a_i + s_i v_0 with s_i = (-1)^i.
  std::vector<double> a(N + 1, 0.0), s(N + 1, 1.0);
  for (size_t i = 0; i < N; ++i) {
    a[i + 1] = 2 * means[i] - a[i];
    s[i + 1] = -s[i];
  }
  // Slopes g_i = b_i + e_i v_0; minimise sum_i (g_i - g_{i-1})^2 over v_0.
  std::vector<double> b(N), e(N);
  for (size_t i = 0; i < N; ++i) {
    const double h = bounds[i + 1] - bounds[i];
    if (!(h > 0)) throw std::invalid_argument("KnotsFromPhaseMeans: bounds must increase");
    b[i] = (a[i + 1] - a[i]) / h;
    e[i] = (s[i + 1] - s[i]) / h;
  }
  double num = 0, den = 0;
  for (size_t i = 1; i < N; ++i) {
    const double db = b[i] - b[i - 1], de = e[i] - e[i - 1];
    num += db * de;
    den += de * de;
  }
  const double v0 = den > 0 ? -num / den : means[0];  // one phase: the constant
  std::vector<double> v(N + 1);
  for (size_t i = 0; i <= N; ++i) v[i] = a[i] + s[i] * v0;
  return v;
}

TimeFunctionAero TimeFunctionAero::Linear(std::vector<double> t, std::vector<double> S_L, std::vector<double> S_D) {
  if (t.empty() || S_L.size() != t.size() || S_D.size() != t.size())
    throw std::invalid_argument("TimeFunctionAero: knots");
  for (size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1])) throw std::invalid_argument("TimeFunctionAero: times must increase");
  TimeFunctionAero f;
  f.kind_ = Kind::kLinear;
  f.t_ = std::move(t);
  f.lift_ = std::move(S_L);
  f.drag_ = std::move(S_D);
  return f;
}

TimeFunctionAero TimeFunctionAero::FromPhases(const std::vector<AreaPhase>& phases, PhaseReading reading) {
  if (phases.empty()) throw std::invalid_argument("TimeFunctionAero: no phases");
  std::vector<double> bounds{phases.front().t_from}, lift, drag;
  for (size_t i = 0; i < phases.size(); ++i) {
    if (!(phases[i].t_to > phases[i].t_from) || std::abs(phases[i].t_from - bounds.back()) > 1e-9)
      throw std::invalid_argument("TimeFunctionAero: phases must be contiguous and increasing");
    bounds.push_back(phases[i].t_to);
    lift.push_back(phases[i].S_L);
    drag.push_back(phases[i].S_D);
  }
  if (reading == PhaseReading::kPhaseMeans)
    return Linear(bounds, KnotsFromPhaseMeans(bounds, lift), KnotsFromPhaseMeans(bounds, drag));
  TimeFunctionAero f;
  f.kind_ = Kind::kSteps;
  bounds.pop_back();  // value i holds from bounds[i]; the last one is held for ever
  f.t_ = bounds;
  f.lift_ = lift;
  f.drag_ = drag;
  return f;
}

double TimeFunctionAero::At(const std::vector<double>& values, double t) const {
  if (t <= t_.front()) return values.front();
  if (t >= t_.back() - (kind_ == Kind::kSteps ? 1e-12 : 0.0)) return values.back();
  if (kind_ == Kind::kSteps) {
    // A step starts at its knot; times within 1e-12 s of a knot (n * h computed in floating
    // point) count as the knot.
    const size_t i = std::upper_bound(t_.begin(), t_.end(), t + 1e-12) - t_.begin() - 1;
    return values[i];
  }
  const size_t i = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1;  // t_i <= t < t_{i+1}
  const double w = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return values[i] + w * (values[i + 1] - values[i]);
}

double TimeFunctionAero::S_L(double t) const { return At(lift_, t); }
double TimeFunctionAero::S_D(double t) const { return At(drag_, t); }

double TimeFunctionAero::Mean(double a, double b, bool drag) const {
  // Integrate exactly piece by piece: breakpoints are the knots.
  const std::vector<double>& values = drag ? drag_ : lift_;
  std::vector<double> cuts{a};
  for (double t : t_)
    if (t > a && t < b) cuts.push_back(t);
  cuts.push_back(b);
  double integral = 0;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = cuts[i], hi = cuts[i + 1];
    if (kind_ == Kind::kSteps)
      integral += At(values, 0.5 * (lo + hi)) * (hi - lo);
    else
      integral += 0.5 * (At(values, lo) + At(values, hi)) * (hi - lo);
  }
  return integral / (b - a);
}

}  // namespace skjump::flight
