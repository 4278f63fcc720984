#include "flight/aero_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <Eigen/Dense>

#include "core/error.h"

namespace skjump::flight {
namespace {

// Coefficients (in u) of the Legendre polynomials P_0..P_d: L[n][q] multiplies u^q.
std::vector<std::vector<double>> LegendreMonomials(int d) {
  std::vector<std::vector<double>> L(d + 1, std::vector<double>(d + 1, 0.0));
  L[0][0] = 1.0;
  if (d >= 1) L[1][1] = 1.0;
  for (int n = 1; n < d; ++n)  // (n+1) P_{n+1} = (2n+1) u P_n - n P_{n-1}
    for (int q = 0; q <= d; ++q) {
      double value = -n * L[n - 1][q];
      if (q > 0) value += (2 * n + 1) * L[n][q - 1];
      L[n + 1][q] = value / (n + 1);
    }
  return L;
}

// P_0(u)..P_d(u) by the recurrence.
void LegendreValues(double u, int d, double* out) {
  out[0] = 1.0;
  if (d >= 1) out[1] = u;
  for (int n = 1; n < d; ++n) out[n + 1] = ((2 * n + 1) * u * out[n] - n * out[n - 1]) / (n + 1);
}

// M[n][r]: P_n((x - c) / h) = sum_r M[n][r] x^r.
std::vector<std::vector<double>> ExpansionMatrix(int d, double c, double h) {
  const auto L = LegendreMonomials(d);
  std::vector<std::vector<double>> binom(d + 1, std::vector<double>(d + 1, 0.0));
  for (int q = 0; q <= d; ++q) {
    binom[q][0] = 1.0;
    for (int r = 1; r <= q; ++r) binom[q][r] = binom[q][r - 1] * (q - r + 1) / r;
  }
  std::vector<std::vector<double>> M(d + 1, std::vector<double>(d + 1, 0.0));
  for (int n = 0; n <= d; ++n)
    for (int q = 0; q <= n; ++q) {
      if (L[n][q] == 0.0) continue;
      // u^q = sum_r binom(q, r) x^r (-c)^(q-r) / h^q
      for (int r = 0; r <= q; ++r) M[n][r] += L[n][q] * binom[q][r] * std::pow(-c, q - r) / std::pow(h, q);
    }
  return M;
}

// Applies M_v along every axis of the dense coefficient tensor (CSV order, m fastest).
std::vector<double> ExpandToMonomials(const std::vector<double>& legendre, const PolynomialDegrees& degrees,
                                      const std::array<std::vector<std::vector<double>>, 5>& M) {
  std::vector<double> current = legendre;
  std::array<int, 5> size{};
  for (int v = 0; v < 5; ++v) size[v] = degrees.max[v] + 1;
  for (int v = 0; v < 5; ++v) {
    int inner = 1;
    for (int w = v + 1; w < 5; ++w) inner *= size[w];
    int outer = 1;
    for (int w = 0; w < v; ++w) outer *= size[w];
    std::vector<double> next(current.size(), 0.0);
    for (int o = 0; o < outer; ++o)
      for (int n = 0; n < size[v]; ++n)
        for (int r = 0; r < size[v]; ++r) {
          const double f = M[v][n][r];
          if (f == 0.0) continue;
          const double* src = &current[(o * size[v] + n) * inner];
          double* dst = &next[(o * size[v] + r) * inner];
          for (int i = 0; i < inner; ++i) dst[i] += f * src[i];
        }
    current.swap(next);
  }
  return current;
}

}  // namespace

AeroFitResult FitAeroModel(const WindTunnelTable& table, const FitOptions& options) {
  const PolynomialDegrees& degrees = options.degrees;
  const int n = static_cast<int>(table.rows.size());
  const int p = degrees.Terms();
  if (n < p)
    throw InputError(table.name, "", "has " + std::to_string(n) + " postures but the polynomial of degrees " +
                                         degrees.ToString() + " has " + std::to_string(p) + " terms",
                     "a least-squares fit needs more postures than terms: add postures (e.g. --densify) or lower --degrees");
  const double to_unit = options.angle_unit == AngleUnit::kRadians ? std::numbers::pi / 180.0 : 1.0;

  AeroFitResult result;
  PostureDomain domain;
  // Scaling of each variable and the check that it varies enough for its degree.
  for (int v = 0; v < 5; ++v) {
    std::set<double> distinct;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& row : table.rows) {
      const double x = PostureValue(row.posture, v);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      distinct.insert(std::round(x * 1e6) / 1e6);
    }
    domain.min[v] = lo;
    domain.max[v] = hi;
    if (static_cast<int>(distinct.size()) < degrees.max[v] + 1)
      throw InputError(table.name, PostureVariableNames()[v],
                       "takes " + std::to_string(distinct.size()) + " distinct values but degree " +
                           std::to_string(degrees.max[v]) + " needs at least " + std::to_string(degrees.max[v] + 1),
                       "lower its degree with --degrees (e.g. " + PostureVariableNames()[v] + " degree " +
                           std::to_string(std::max<int>(0, int(distinct.size()) - 1)) + ") or add postures");
    result.centre[v] = 0.5 * (lo + hi) * to_unit;
    result.half_range[v] = hi > lo ? 0.5 * (hi - lo) * to_unit : 1.0;
  }

  // Design matrix in the scaled Legendre basis, CSV term order.
  Eigen::MatrixXd A(n, p);
  for (int r = 0; r < n; ++r) {
    std::array<std::array<double, kMaxDegree + 1>, 5> P{};
    for (int v = 0; v < 5; ++v) {
      const double u = (PostureValue(table.rows[r].posture, v) * to_unit - result.centre[v]) / result.half_range[v];
      LegendreValues(u, degrees.max[v], P[v].data());
    }
    int column = 0;
    for (int i = 0; i <= degrees.max[0]; ++i)
      for (int j = 0; j <= degrees.max[1]; ++j)
        for (int k = 0; k <= degrees.max[2]; ++k)
          for (int l = 0; l <= degrees.max[3]; ++l)
            for (int m = 0; m <= degrees.max[4]; ++m)
              A(r, column++) = P[0][i] * P[1][j] * P[2][k] * P[3][l] * P[4][m];
  }
  Eigen::VectorXd norms = A.colwise().norm().transpose();
  for (int c = 0; c < p; ++c) {
    if (!(norms[c] > 0)) norms[c] = 1.0;
    A.col(c) /= norms[c];
  }
  const bool moment = table.has_moment;
  const int outputs = moment ? 3 : 2;
  Eigen::MatrixXd Y(n, outputs);
  for (int r = 0; r < n; ++r) {
    Y(r, 0) = table.rows[r].S_L;
    Y(r, 1) = table.rows[r].S_D;
    if (moment) Y(r, 2) = table.rows[r].Q_M;
  }
  const Eigen::MatrixXd A_copy = A;  // QR works in place
  Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(A);
  const Eigen::VectorXd diagonal = qr.matrixQR().diagonal().cwiseAbs();
  result.diagonal_ratio = diagonal.minCoeff() / diagonal.maxCoeff();
  if (!(result.diagonal_ratio > 1e-10))
    throw InputError(table.name, "", "the postures do not determine all " + std::to_string(p) +
                                         " terms (the least-squares problem is rank deficient)",
                     "the postures must vary jointly enough for the degrees: lower --degrees or add postures");
  const Eigen::MatrixXd solution = qr.solve(Y);  // coefficients of the normalised columns
  const Eigen::MatrixXd fitted = A_copy * solution;

  // Expansion into raw monomials.
  std::array<std::vector<std::vector<double>>, 5> M;
  for (int v = 0; v < 5; ++v) M[v] = ExpansionMatrix(degrees.max[v], result.centre[v], result.half_range[v]);
  PostureAeroModel& model = result.model;
  model.name = options.name;
  model.source = "least-squares fit of " + table.name;
  model.angle_unit = options.angle_unit;
  model.domain = domain;
  std::array<PosturePolynomial, 3> polynomials;
  for (int o = 0; o < outputs; ++o) {
    std::vector<double> legendre(p);
    for (int c = 0; c < p; ++c) legendre[c] = solution(c, o) / norms[c];
    polynomials[o] = PosturePolynomial(degrees, ExpandToMonomials(legendre, degrees, M));
  }
  model.S_L = polynomials[0];
  model.S_D = polynomials[1];
  if (moment) model.Q_M = polynomials[2];

  static const char* kNames[] = {"S_L", "S_D", "Q_M"};
  result.fitted.resize(n);
  for (int r = 0; r < n; ++r)
    result.fitted[r] = {fitted(r, 0), fitted(r, 1), moment ? fitted(r, 2) : std::nan("")};
  for (int o = 0; o < outputs; ++o) {
    OutputFitStats s;
    s.output = kNames[o];
    s.n = n;
    s.p = p;
    const Eigen::VectorXd y = Y.col(o), f = fitted.col(o);
    const Eigen::VectorXd e = y - f;
    const double ss_res = e.squaredNorm();
    const double ss_tot = (y.array() - y.mean()).square().sum();
    s.R2 = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 1.0;
    s.standard_error = n > p ? std::sqrt(ss_res / (n - p)) : NAN;
    s.rmse = std::sqrt(ss_res / n);
    s.max_abs_residual = e.cwiseAbs().maxCoeff();
    const double f_mean = f.mean();
    const double var_f = (f.array() - f_mean).square().sum();
    s.slope = var_f > 0 ? ((f.array() - f_mean) * (y.array() - y.mean())).sum() / var_f : NAN;
    for (int r = 0; r < n; ++r) {
      const double raw = polynomials[o].Evaluate(model.Variables(table.rows[r].posture));
      s.expansion_error = std::max(s.expansion_error, std::abs(raw - f[r]));
    }
    result.stats.push_back(s);
  }
  return result;
}

}  // namespace skjump::flight
