#include "kinematics/butterworth.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace skjump {
namespace {

using Complex = std::complex<double>;

// Coefficients of prod (z - r_i), highest power first (numpy.poly).
std::vector<Complex> PolyFromRoots(const std::vector<Complex>& roots) {
  std::vector<Complex> poly{1.0};
  for (const Complex& r : roots) {
    poly.push_back(0.0);
    for (size_t i = poly.size() - 1; i > 0; --i) poly[i] -= r * poly[i - 1];
  }
  return poly;
}

}  // namespace

ButterworthCoefficients ButterworthLowPass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 1) throw std::invalid_argument("Butterworth order must be >= 1, got " + std::to_string(order));
  if (!(sample_rate_hz > 0)) throw std::invalid_argument("sample rate must be positive");
  if (!(cutoff_hz > 0 && cutoff_hz < sample_rate_hz / 2))
    throw std::invalid_argument("Butterworth cutoff " + std::to_string(cutoff_hz) +
                                " Hz must lie strictly between 0 and the Nyquist frequency " +
                                std::to_string(sample_rate_hz / 2) + " Hz");
  const double pi = std::numbers::pi;
  // scipy works on the normalised frequency Wn with fs = 2.
  const double wn = cutoff_hz / (sample_rate_hz / 2);
  const double fs = 2.0;
  const double warped = 2 * fs * std::tan(pi * wn / fs);
  // Analog prototype poles (buttap), scaled to the warped cutoff (lp2lp_zpk); no finite zeros.
  std::vector<Complex> poles;
  for (int m = -order + 1; m < order; m += 2)
    poles.push_back(-std::exp(Complex(0, pi * m / (2.0 * order))) * warped);
  double gain = std::pow(warped, order);
  // Bilinear transform (bilinear_zpk): zeros at z = -1, poles mapped, gain corrected.
  const double fs2 = 2 * fs;
  Complex denominator = 1.0;
  std::vector<Complex> digital_poles;
  for (const Complex& p : poles) {
    digital_poles.push_back((fs2 + p) / (fs2 - p));
    denominator *= fs2 - p;
  }
  gain = (Complex(1.0) / denominator).real() * gain;
  const std::vector<Complex> digital_zeros(order, Complex(-1.0));
  const auto b = PolyFromRoots(digital_zeros);
  const auto a = PolyFromRoots(digital_poles);
  ButterworthCoefficients c;
  for (const Complex& v : b) c.b.push_back(gain * v.real());
  for (const Complex& v : a) c.a.push_back(v.real());
  return c;
}

double DualPassCorrectedCutoff(double cutoff_hz, double sample_rate_hz, int order) {
  if (order < 1) throw std::invalid_argument("Butterworth order must be >= 1");
  if (!(sample_rate_hz > 0) || !(cutoff_hz > 0 && cutoff_hz < sample_rate_hz / 2))
    throw std::invalid_argument("cutoff must lie strictly between 0 and the Nyquist frequency");
  const double pi = std::numbers::pi;
  const double c = std::pow(std::sqrt(2.0) - 1.0, 1.0 / (2.0 * order));
  const double pass = sample_rate_hz / pi * std::atan(std::tan(pi * cutoff_hz / sample_rate_hz) / c);
  if (!(pass < sample_rate_hz / 2))
    throw std::invalid_argument("the dual-pass corrected cutoff reaches the Nyquist frequency");
  return pass;
}

int FiltFiltPadLength(const ButterworthCoefficients& c) {
  return 3 * static_cast<int>(std::max(c.a.size(), c.b.size()));
}

namespace {

// b and a divided by a[0] and padded to the same length (what lfilter and lfilter_zi do).
void Normalised(const ButterworthCoefficients& c, std::vector<double>& b, std::vector<double>& a) {
  if (c.a.empty() || c.b.empty() || c.a[0] == 0) throw std::invalid_argument("filter needs a[0] != 0 and b");
  const size_t n = std::max(c.a.size(), c.b.size());
  b.assign(n, 0.0);
  a.assign(n, 0.0);
  for (size_t i = 0; i < c.b.size(); ++i) b[i] = c.b[i] / c.a[0];
  for (size_t i = 0; i < c.a.size(); ++i) a[i] = c.a[i] / c.a[0];
}

}  // namespace

std::vector<double> LFilterZi(const ButterworthCoefficients& c) {
  std::vector<double> b, a;
  Normalised(c, b, a);
  const size_t n = a.size() - 1;
  if (n == 0) return {};
  // scipy solves (I - companion(a)^T) zi = b[1:] - a[1:] b[0]. The solution is the state of the
  // transposed direct form in steady state under a unit step: output y = sum(b) / sum(a), and
  // z[n-1] = b[n] - a[n] y, z[i] = b[i+1] - a[i+1] y + z[i+1]. sum(a) cancels badly for low
  // cutoffs (1.4e-5 for order 4 at 20 Hz / 2000 Hz), so the recursion runs in long double; it is
  // then exact to ~1e-15, where LAPACK's solve in scipy is off by up to ~2e-11 (checked with
  // rational arithmetic in tests/data/kinematics/make_filter_vectors.py).
  long double sum_a = 0, sum_b = 0;
  for (size_t i = 0; i <= n; ++i) {
    sum_a += a[i];
    sum_b += b[i];
  }
  if (sum_a == 0) throw std::invalid_argument("lfilter_zi: the filter has a pole at z = 1 (no steady state)");
  const long double y = sum_b / sum_a;
  std::vector<double> zi(n);
  long double z = 0;
  for (size_t i = n; i >= 1; --i) {
    z += static_cast<long double>(b[i]) - static_cast<long double>(a[i]) * y;
    zi[i - 1] = static_cast<double>(z);
  }
  return zi;
}

std::vector<double> LFilter(const ButterworthCoefficients& c, const std::vector<double>& x, std::vector<double>& zi) {
  std::vector<double> b, a;
  Normalised(c, b, a);
  const size_t n = a.size() - 1;
  if (zi.size() != n) throw std::invalid_argument("LFilter: zi has the wrong length");
  std::vector<double> y(x.size());
  for (size_t k = 0; k < x.size(); ++k) {
    const double xk = x[k];
    const double yk = n > 0 ? b[0] * xk + zi[0] : b[0] * xk;
    for (size_t i = 0; i + 1 < n; ++i) zi[i] = b[i + 1] * xk + zi[i + 1] - a[i + 1] * yk;
    if (n > 0) zi[n - 1] = b[n] * xk - a[n] * yk;
    y[k] = yk;
  }
  return y;
}

std::vector<double> FiltFilt(const ButterworthCoefficients& c, const std::vector<double>& x) {
  const int pad = FiltFiltPadLength(c);
  if (static_cast<int>(x.size()) <= pad)
    throw std::invalid_argument("filtfilt needs more than " + std::to_string(pad) + " samples (padlen = 3 x " +
                                std::to_string(pad / 3) + " coefficients), got " + std::to_string(x.size()));
  return FiltFilt(c, x, pad);
}

std::vector<double> FiltFilt(const ButterworthCoefficients& c, const std::vector<double>& x, int pad) {
  const int len = static_cast<int>(x.size());
  if (pad < 0 || pad >= len)
    throw std::invalid_argument("filtfilt: padlen " + std::to_string(pad) + " must be less than the " +
                                std::to_string(len) + " samples");
  // Odd extension: 2 x[0] - x[pad..1], x, 2 x[-1] - x[-2..-pad-1].
  std::vector<double> ext;
  ext.reserve(len + 2 * pad);
  for (int i = pad; i >= 1; --i) ext.push_back(2 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (int i = len - 2; i >= len - 1 - pad; --i) ext.push_back(2 * x[len - 1] - x[i]);
  return FiltFiltExtended(c, std::move(ext), pad);
}

namespace {

// One transposed-direct-form pass in place over y, forward or backward, starting from zi * y[first].
void PassInPlace(const std::vector<double>& b, const std::vector<double>& a, const std::vector<double>& zi,
                 std::vector<double>& y, bool backward) {
  const size_t n = a.size() - 1;
  const long len = static_cast<long>(y.size());
  double z[16];
  const double first = backward ? y[len - 1] : y[0];
  for (size_t i = 0; i < n; ++i) z[i] = zi[i] * first;
  for (long k = 0; k < len; ++k) {
    double& v = y[backward ? len - 1 - k : k];
    const double xk = v;
    const double yk = b[0] * xk + (n > 0 ? z[0] : 0.0);
    for (size_t i = 0; i + 1 < n; ++i) z[i] = b[i + 1] * xk + z[i + 1] - a[i + 1] * yk;
    if (n > 0) z[n - 1] = b[n] * xk - a[n] * yk;
    v = yk;
  }
}

}  // namespace

std::vector<double> FiltFiltExtended(const ButterworthCoefficients& c, std::vector<double> y, int pad) {
  if (pad < 0 || y.size() <= 2 * static_cast<size_t>(pad)) throw std::invalid_argument("filtfilt: nothing inside the padding");
  std::vector<double> b, a;
  Normalised(c, b, a);
  if (a.size() > 16) throw std::invalid_argument("filtfilt: filters above order 15 are not supported");
  const std::vector<double> zi = LFilterZi(c);
  // Same arithmetic as lfilter forward, then lfilter on the reversed result (scipy's filtfilt).
  PassInPlace(b, a, zi, y, false);
  PassInPlace(b, a, zi, y, true);
  return std::vector<double>(y.begin() + pad, y.end() - pad);
}

}  // namespace skjump
