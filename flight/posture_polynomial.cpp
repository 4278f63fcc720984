#include "flight/posture_polynomial.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace skjump::flight {

int PolynomialDegrees::Terms() const {
  int terms = 1;
  for (int d : max) terms *= d + 1;
  return terms;
}

std::string PolynomialDegrees::ToString() const {
  std::string text;
  for (int v = 0; v < 5; ++v) {
    if (v) text += ',';
    text += std::to_string(max[v]);
  }
  return text;
}

PolynomialDegrees ParseDegrees(const std::string& text) {
  PolynomialDegrees degrees;
  std::stringstream in(text);
  std::string item;
  int v = 0;
  while (std::getline(in, item, ',')) {
    if (v >= 5) {
      v = 6;
      break;
    }
    try {
      size_t used = 0;
      const int d = std::stoi(item, &used);
      if (used != item.size() || d < 0 || d > kMaxDegree) throw std::invalid_argument(item);
      degrees.max[v] = d;
    } catch (const std::exception&) {
      throw UsageError("--degrees '" + text + "': '" + item + "' is not a degree 0.." + std::to_string(kMaxDegree));
    }
    ++v;
  }
  if (v != 5)
    throw UsageError("--degrees '" + text + "' needs five comma-separated degrees for alpha,theta,sigma,lambda,phi (e.g. 4,5,5,4,1)");
  int tail = 1;
  for (int w = 1; w < 5; ++w) tail *= degrees.max[w] + 1;
  if (tail > kMaxTailTerms) throw UsageError("--degrees '" + text + "' has too many terms");
  return degrees;
}

PosturePolynomial::PosturePolynomial(PolynomialDegrees degrees, std::vector<double> coefficients)
    : degrees_(degrees), coefficients_(std::move(coefficients)) {
  int tail = 1;
  for (int v = 0; v < 5; ++v) {
    if (degrees_.max[v] < 0 || degrees_.max[v] > kMaxDegree)
      throw std::invalid_argument("PosturePolynomial: degree out of range");
    if (v > 0) tail *= degrees_.max[v] + 1;
  }
  if (tail > kMaxTailTerms) throw std::invalid_argument("PosturePolynomial: too many terms");
  if (static_cast<int>(coefficients_.size()) != degrees_.Terms())
    throw std::invalid_argument("PosturePolynomial: coefficient count does not match the degrees");
  tail_terms_ = tail;
}

PosturePolynomial PosturePolynomial::FromTerms(const PolynomialDegrees& degrees, const std::vector<PolynomialTerm>& terms) {
  PosturePolynomial p(degrees, std::vector<double>(degrees.Terms(), 0.0));
  std::vector<bool> seen(p.coefficients_.size(), false);
  for (const auto& term : terms) {
    const int index = p.TermIndex(term.powers);
    if (seen[index]) throw std::invalid_argument("PosturePolynomial: a term is listed twice");
    seen[index] = true;
    p.coefficients_[index] = term.value;
  }
  return p;
}

int PosturePolynomial::TermIndex(const std::array<int, 5>& powers) const {
  int index = 0;
  for (int v = 0; v < 5; ++v) {
    if (powers[v] < 0 || powers[v] > degrees_.max[v])
      throw std::invalid_argument("PosturePolynomial: power above the degree of its variable");
    index = index * (degrees_.max[v] + 1) + powers[v];
  }
  return index;
}

std::vector<PolynomialTerm> PosturePolynomial::Terms() const {
  std::vector<PolynomialTerm> terms;
  terms.reserve(coefficients_.size());
  std::array<int, 5> p{};
  for (double c : coefficients_) {
    terms.push_back({p, c});
    for (int v = 4; v >= 0; --v) {  // odometer in CSV order
      if (++p[v] <= degrees_.max[v]) break;
      p[v] = 0;
    }
  }
  return terms;
}

PosturePolynomial::PowerTables PosturePolynomial::Powers(const std::array<double, 5>& x) const {
  PowerTables tables;
  for (int v = 0; v < 5; ++v) {
    tables[v][0] = 1.0;
    for (int n = 1; n <= degrees_.max[v]; ++n) tables[v][n] = tables[v][n - 1] * x[v];
  }
  return tables;
}

int PosturePolynomial::BuildTail(const PowerTables& tables, double* tail) const {
  // Outer product of the tables of x1..x4 in CSV order (m fastest): tail[t] = x1^j x2^k x3^l x4^m.
  int size = degrees_.max[4] + 1;
  for (int n = 0; n < size; ++n) tail[n] = tables[4][n];
  for (int v = 3; v >= 1; --v) {
    const int count = degrees_.max[v] + 1;
    // Expand in place from the back so that the block for power a lands at a * size.
    for (int a = count - 1; a >= 0; --a) {
      const double f = tables[v][a];
      double* out = tail + a * size;
      for (int r = size - 1; r >= 0; --r) out[r] = f * tail[r];
    }
    size *= count;
  }
  return size;
}

double PosturePolynomial::DotWithTail(const PowerTables& tables, const double* tail, int size) const {
  // sum_i x0^i * <c_i, tail>, each dot product with four independent accumulators.
  double total = 0.0;
  const double* c = coefficients_.data();
  for (int i = 0; i <= degrees_.max[0]; ++i, c += size) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int r = 0;
    for (; r + 4 <= size; r += 4) {
      s0 += c[r] * tail[r];
      s1 += c[r + 1] * tail[r + 1];
      s2 += c[r + 2] * tail[r + 2];
      s3 += c[r + 3] * tail[r + 3];
    }
    for (; r < size; ++r) s0 += c[r] * tail[r];
    total += tables[0][i] * ((s0 + s1) + (s2 + s3));
  }
  return total;
}

double PosturePolynomial::EvaluateTables(const PowerTables& tables) const {
  alignas(64) double tail[kMaxTailTerms];
  const int size = BuildTail(tables, tail);
  return DotWithTail(tables, tail, size);
}

void PosturePolynomial::EvaluateMany(const PosturePolynomial* const* polys, int count, const std::array<double, 5>& x,
                                     double* out) {
  alignas(64) double tail[kMaxTailTerms];
  const PosturePolynomial* shared = nullptr;  // the polynomial whose tables are in `tail`
  PowerTables tables;
  int size = 0;
  for (int n = 0; n < count; ++n) {
    const PosturePolynomial& p = *polys[n];
    if (p.coefficients_.empty()) {
      out[n] = 0.0;
      continue;
    }
    if (!shared || !(shared->degrees_ == p.degrees_)) {
      tables = p.Powers(x);
      size = p.BuildTail(tables, tail);
      shared = &p;
    }
    out[n] = p.DotWithTail(tables, tail, size);
  }
}

double PosturePolynomial::Evaluate(const std::array<double, 5>& x) const {
  if (coefficients_.empty()) return 0.0;
  return EvaluateTables(Powers(x));
}

std::array<double, 5> PosturePolynomial::Gradient(const std::array<double, 5>& x) const {
  std::array<double, 5> gradient{};
  if (coefficients_.empty()) return gradient;
  const PowerTables powers = Powers(x);
  for (int v = 0; v < 5; ++v) {
    PowerTables tables = powers;
    // d/dx x^n = n x^(n-1)
    tables[v][0] = 0.0;
    for (int n = 1; n <= degrees_.max[v]; ++n) tables[v][n] = n * powers[v][n - 1];
    gradient[v] = EvaluateTables(tables);
  }
  return gradient;
}

double PosturePolynomial::AbsoluteTermSum(const std::array<double, 5>& x) const {
  if (coefficients_.empty()) return 0.0;
  PowerTables tables = Powers(x);
  for (auto& table : tables)
    for (double& value : table) value = std::abs(value);
  PosturePolynomial absolute = *this;
  for (double& c : absolute.coefficients_) c = std::abs(c);
  return absolute.EvaluateTables(tables);
}

double PosturePolynomial::EvaluateNaive(const std::array<double, 5>& x) const {
  double total = 0.0;
  std::array<int, 5> p{};
  for (double c : coefficients_) {
    total += c * std::pow(x[0], p[0]) * std::pow(x[1], p[1]) * std::pow(x[2], p[2]) * std::pow(x[3], p[3]) *
             std::pow(x[4], p[4]);
    for (int v = 4; v >= 0; --v) {
      if (++p[v] <= degrees_.max[v]) break;
      p[v] = 0;
    }
  }
  return total;
}

}  // namespace skjump::flight
