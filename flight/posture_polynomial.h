// posture_polynomial.h — a polynomial in the five posture variables of the study's form
// (equations 7-9, thesis 5.2.2):
//
//   P(x0..x4) = sum_{i<=d0} sum_{j<=d1} sum_{k<=d2} sum_{l<=d3} sum_{m<=d4} c_ijklm x0^i x1^j x2^k x3^l x4^m
//
// with (x0..x4) = (alpha, theta, sigma, lambda, phi). The study used degrees (4, 5, 5, 4, 1):
// 1800 terms. Coefficients are stored densely in the order of the CSV files (i slowest, m fastest).
//
// Evaluation uses power tables (x^n built by repeated multiplication, never pow()) and the
// outer product of the tables of x1..x4, so one evaluation costs about one multiply-add per term.
// The sum is not reordered beyond that, and the error is bounded by a few units of rounding of
// the sum of |terms| (which matters: the study's raw-degree terms reach 1e7 and cancel to ~0.5).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace skjump::flight {

/// Highest power of each variable (alpha, theta, sigma, lambda, phi).
struct PolynomialDegrees {
  std::array<int, 5> max{4, 5, 5, 4, 1};
  /// Number of terms: prod (max[v] + 1). 1800 for the study's degrees.
  int Terms() const;
  /// "4,5,5,4,1"
  std::string ToString() const;
  bool operator==(const PolynomialDegrees&) const = default;
};

/// Parses "4,5,5,4,1"; throws skjump::UsageError on anything else.
PolynomialDegrees ParseDegrees(const std::string& text);

/// The largest supported degree per variable and product of the degrees of x1..x4 (+1 each):
/// enough for the study's form and well beyond what 5000 postures can determine.
inline constexpr int kMaxDegree = 12;
inline constexpr int kMaxTailTerms = 4096;

/// One term c * x0^p0 * ... * x4^p4.
struct PolynomialTerm {
  std::array<int, 5> powers{};
  double value = 0.0;
};

class PosturePolynomial {
 public:
  PosturePolynomial() = default;
  /// Dense coefficients in CSV order (size degrees.Terms()); throws std::invalid_argument on a
  /// size mismatch or unsupported degrees.
  PosturePolynomial(PolynomialDegrees degrees, std::vector<double> coefficients);
  /// Terms not listed are zero. Throws std::invalid_argument for a power above its degree or a
  /// term listed twice.
  static PosturePolynomial FromTerms(const PolynomialDegrees& degrees, const std::vector<PolynomialTerm>& terms);

  const PolynomialDegrees& degrees() const { return degrees_; }
  const std::vector<double>& coefficients() const { return coefficients_; }
  /// Position of a term in coefficients().
  int TermIndex(const std::array<int, 5>& powers) const;
  double Coefficient(const std::array<int, 5>& powers) const { return coefficients_[TermIndex(powers)]; }
  /// All terms in CSV order (including zero ones).
  std::vector<PolynomialTerm> Terms() const;
  bool empty() const { return coefficients_.empty(); }

  /// P(x). No domain check here (see PostureAeroModel).
  double Evaluate(const std::array<double, 5>& x) const;
  /// out[n] = polys[n]->Evaluate(x) for `count` polynomials; the power tables are shared when
  /// the degrees are equal (the S_L, S_D, Q_M of one model), which saves a fifth of the work.
  static void EvaluateMany(const PosturePolynomial* const* polys, int count, const std::array<double, 5>& x, double* out);
  /// dP/dx_v for v = 0..4, exact (the derivative polynomial evaluated the same way).
  std::array<double, 5> Gradient(const std::array<double, 5>& x) const;
  /// Sum of |c * x^p| over the terms: the scale against which rounding errors are measured.
  double AbsoluteTermSum(const std::array<double, 5>& x) const;
  /// The straightforward sum with std::pow for every term: the baseline of the benchmark and an
  /// independent check in tests. Slow; do not use it for work.
  double EvaluateNaive(const std::array<double, 5>& x) const;

 private:
  // tables[v][n] holds x_v^n (or its derivative) for n = 0..degree.
  using PowerTables = std::array<std::array<double, kMaxDegree + 1>, 5>;
  double EvaluateTables(const PowerTables& tables) const;
  int BuildTail(const PowerTables& tables, double* tail) const;  // returns its size
  double DotWithTail(const PowerTables& tables, const double* tail, int size) const;
  PowerTables Powers(const std::array<double, 5>& x) const;

  PolynomialDegrees degrees_{};
  std::vector<double> coefficients_;
  int tail_terms_ = 0;  // terms per power of x0
};

}  // namespace skjump::flight
