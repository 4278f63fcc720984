#include "flight/densify.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace skjump::flight {
namespace {

// End slope of MATLAB's pchip (a three-point formula kept shape-preserving).
double EndSlope(double h0, double h1, double d0, double d1) {
  double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  if (s * d0 <= 0)
    s = 0;
  else if (d0 * d1 < 0 && std::abs(s) > std::abs(3 * d0))
    s = 3 * d0;
  return s;
}

}  // namespace

std::vector<double> Pchip(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& xq) {
  const size_t n = x.size();
  if (n < 2 || y.size() != n) throw std::invalid_argument("Pchip: needs at least two points");
  for (size_t i = 1; i < n; ++i)
    if (!(x[i] > x[i - 1])) throw std::invalid_argument("Pchip: x must increase strictly");
  std::vector<double> h(n - 1), delta(n - 1), slope(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    delta[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) {
    slope[0] = slope[1] = delta[0];
  } else {
    // Interior: weighted harmonic mean of the neighbouring secants (Fritsch-Butland), zero at extrema.
    for (size_t i = 1; i + 1 < n; ++i) {
      if (delta[i - 1] * delta[i] <= 0) continue;
      const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
      slope[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
    slope[0] = EndSlope(h[0], h[1], delta[0], delta[1]);
    slope[n - 1] = EndSlope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  }
  std::vector<double> out;
  out.reserve(xq.size());
  for (double q : xq) {
    if (!(q >= x.front() - 1e-12 && q <= x.back() + 1e-12)) throw std::invalid_argument("Pchip: no extrapolation");
    size_t i = std::upper_bound(x.begin(), x.end(), q) - x.begin();
    i = std::clamp<size_t>(i, 1, n - 1) - 1;
    const double t = (q - x[i]) / h[i];
    const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
    const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
    out.push_back(h00 * y[i] + h10 * h[i] * slope[i] + h01 * y[i + 1] + h11 * h[i] * slope[i + 1]);
  }
  return out;
}

WindTunnelTable DensifyAlong(const WindTunnelTable& table, int variable, double step) {
  if (!(step > 0)) throw std::invalid_argument("DensifyAlong: step must be positive");
  auto key_of = [variable](const Posture& p) {
    std::array<long long, 4> key{};
    int n = 0;
    for (int v = 0; v < 5; ++v)
      if (v != variable) key[n++] = std::llround(PostureValue(p, v) * 1e6);
    return key;
  };
  std::map<std::array<long long, 4>, std::vector<size_t>> groups;
  for (size_t r = 0; r < table.rows.size(); ++r) groups[key_of(table.rows[r].posture)].push_back(r);

  WindTunnelTable out = table;
  const std::string& name = PostureVariableNames()[variable];
  for (const auto& [key, members] : groups) {
    // One value per distinct x (repeated measurements are averaged).
    std::map<long long, std::vector<size_t>> by_x;
    for (size_t r : members) by_x[std::llround(PostureValue(table.rows[r].posture, variable) * 1e6)].push_back(r);
    if (by_x.size() < 2) continue;
    std::vector<double> x, sl, sd, qm;
    bool moment = true;
    for (const auto& [xkey, rows] : by_x) {
      double a = 0, b = 0, c = 0;
      for (size_t r : rows) {
        a += table.rows[r].S_L;
        b += table.rows[r].S_D;
        c += table.rows[r].Q_M;
        moment = moment && std::isfinite(table.rows[r].Q_M);
      }
      x.push_back(xkey * 1e-6);
      sl.push_back(a / rows.size());
      sd.push_back(b / rows.size());
      qm.push_back(c / rows.size());
    }
    std::vector<double> xq;
    for (long long k = static_cast<long long>(std::ceil(x.front() / step - 1e-9));; ++k) {
      const double q = k * step;
      if (q >= x.back() - 1e-9) break;
      if (q <= x.front() + 1e-9) continue;
      const bool measured = std::any_of(x.begin(), x.end(), [q](double v) { return std::abs(v - q) < 1e-6; });
      if (!measured) xq.push_back(q);
    }
    if (xq.empty()) continue;
    const auto new_sl = Pchip(x, sl, xq), new_sd = Pchip(x, sd, xq);
    const auto new_qm = moment ? Pchip(x, qm, xq) : std::vector<double>(xq.size(), std::nan(""));
    const Posture base = table.rows[members.front()].posture;
    const std::string how = "interpolated (" + name + (x.size() == 2 ? " linear)" : " PCHIP)");
    for (size_t q = 0; q < xq.size(); ++q) {
      WindTunnelRow row;
      row.posture = base;
      SetPostureValue(row.posture, variable, xq[q]);
      row.S_L = new_sl[q];
      row.S_D = new_sd[q];
      row.Q_M = new_qm[q];
      row.origin = how;
      out.rows.push_back(row);
    }
  }
  return out;
}

}  // namespace skjump::flight
