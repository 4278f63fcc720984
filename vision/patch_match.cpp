#include "vision/patch_match.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace skjump {

cv::Mat GreyRegion(const cv::Mat& image, const cv::Rect& region) {
  const cv::Rect bounds(0, 0, image.cols, image.rows);
  cv::Rect inside = region & bounds;
  if (inside.empty()) {  // entirely outside: replicate the nearest pixel
    const int x = std::clamp(region.x, 0, image.cols - 1), y = std::clamp(region.y, 0, image.rows - 1);
    inside = cv::Rect(x, y, 1, 1);
  }
  cv::Mat grey;
  if (inside == region && image.type() == CV_8UC1) {
    cv::Mat out;
    image(region).convertTo(out, CV_32F);
    return out;
  }
  if (image.channels() == 3)
    cv::cvtColor(image(inside), grey, cv::COLOR_BGR2GRAY);
  else
    grey = image(inside);
  cv::Mat out;
  grey.convertTo(out, CV_32F);
  if (inside != region) {
    const int top = inside.y - region.y, left = inside.x - region.x;
    const int bottom = region.y + region.height - (inside.y + inside.height);
    const int right = region.x + region.width - (inside.x + inside.width);
    cv::copyMakeBorder(out, out, std::max(top, 0), std::max(bottom, 0), std::max(left, 0), std::max(right, 0),
                       cv::BORDER_REPLICATE);
    out = out(cv::Rect(std::max(-left, 0), std::max(-top, 0), region.width, region.height)).clone();
  }
  return out;
}

namespace {

// SamplePatch into `patch`, whose buffer is reused when it has the size already (the tracker
// samples tens of patches per point and frame).
void SamplePatchInto(const cv::Mat& image, const Eigen::Vector2d& centre, int half, cv::Mat& patch) {
  const int size = 2 * half + 1;
  patch.create(size, size, CV_32F);
  const double fx = std::floor(centre.x()), fy = std::floor(centre.y());
  const float ax = static_cast<float>(centre.x() - fx), ay = static_cast<float>(centre.y() - fy);
  const int x0 = static_cast<int>(fx) - half, y0 = static_cast<int>(fy) - half;
  if (image.type() == CV_8UC1 && x0 >= 0 && y0 >= 0 && x0 + size < image.cols && y0 + size < image.rows) {
    // Fast path: bilinear straight from the grey frame.
    const float w00 = (1 - ax) * (1 - ay), w01 = ax * (1 - ay), w10 = (1 - ax) * ay, w11 = ax * ay;
    for (int y = 0; y < size; ++y) {
      const uint8_t* r0 = image.ptr<uint8_t>(y0 + y) + x0;
      const uint8_t* r1 = image.ptr<uint8_t>(y0 + y + 1) + x0;
      float* out = patch.ptr<float>(y);
      for (int x = 0; x < size; ++x) out[x] = w00 * r0[x] + w01 * r0[x + 1] + w10 * r1[x] + w11 * r1[x + 1];
    }
    return;
  }
  const int rx = x0 - 1, ry = y0 - 1, rsize = size + 3;
  const cv::Mat region = GreyRegion(image, cv::Rect(rx, ry, rsize, rsize));
  cv::getRectSubPix(region, cv::Size(size, size),
                    cv::Point2f(static_cast<float>(centre.x() - rx), static_cast<float>(centre.y() - ry)), patch, CV_32F);
}

}  // namespace

cv::Mat SamplePatch(const cv::Mat& image, const Eigen::Vector2d& centre, int half) {
  cv::Mat patch;
  SamplePatchInto(image, centre, half, patch);
  return patch;
}

double Ncc(const cv::Mat& a, const cv::Mat& b) {
  const int n = a.rows * a.cols;
  const float* pa = a.ptr<float>();
  const float* pb = b.ptr<float>();
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (int i = 0; i < n; ++i) {
    sa += pa[i];
    sb += pb[i];
    saa += double(pa[i]) * pa[i];
    sbb += double(pb[i]) * pb[i];
    sab += double(pa[i]) * pb[i];
  }
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  if (va < 1e-6 * n || vb < 1e-6 * n) return 0;
  return (sab - sa * sb / n) / std::sqrt(va * vb);
}

double NccInside(const cv::Mat& a, const cv::Mat& b, const Eigen::Vector2d& centre, const cv::Size& image_size,
                 double radius) {
  const int half = a.cols / 2;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int n = 0;
  for (int y = 0; y < a.rows; ++y) {
    const double v = centre.y() + y - half;
    if (v < 0 || v > image_size.height - 1) continue;
    const float* pa = a.ptr<float>(y);
    const float* pb = b.ptr<float>(y);
    for (int x = 0; x < a.cols; ++x) {
      const double u = centre.x() + x - half;
      if (u < 0 || u > image_size.width - 1) continue;
      if (radius > 0 && (x - half) * (x - half) + (y - half) * (y - half) > radius * radius) continue;
      sa += pa[x];
      sb += pb[x];
      saa += double(pa[x]) * pa[x];
      sbb += double(pb[x]) * pb[x];
      sab += double(pa[x]) * pb[x];
      ++n;
    }
  }
  if (n < 5) return 0;
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  if (va < 1e-6 * n || vb < 1e-6 * n) return 0;
  return (sab - sa * sb / n) / std::sqrt(va * vb);
}

namespace {

// Vertex offset of the parabola through (-1, a), (0, b), (1, c), clamped to [-0.5, 0.5].
double ParabolaPeak(double a, double b, double c) {
  const double denominator = a - 2 * b + c;
  if (denominator >= 0) return 0;  // not a maximum
  return std::clamp(0.5 * (a - c) / denominator, -0.5, 0.5);
}

// NccScores computes the products of a row of positions in chunks of up to four 4-float vectors
// (GCC/Clang vector extension: SSE registers on x86-64) that hold the sums.
constexpr int kVectorLanes = 4;
typedef float Lanes __attribute__((vector_size(kVectorLanes * sizeof(float))));

// Adds the products of one region row (from x0, kVectors vectors wide) with template rows t0 and
// t1 (either may be null) to the sums of two output rows.
template <int kVectors>
inline void AddRowProducts(const float* r, const float* t0, const float* t1, int width, Lanes* acc0, Lanes* acc1) {
  for (int tx = 0; tx < width; ++tx) {
    Lanes values[kVectors];
    for (int v = 0; v < kVectors; ++v) std::memcpy(&values[v], r + tx + v * kVectorLanes, sizeof(Lanes));
    if (t0)
      for (int v = 0; v < kVectors; ++v) acc0[v] += t0[tx] * values[v];
    if (t1)
      for (int v = 0; v < kVectors; ++v) acc1[v] += t1[tx] * values[v];
  }
}

// Rows y and y + 1 (the latter when `pair`) of the products of the zero-mean template with the
// region, positions [0, padded) in chunks of kVectors vectors (padded is a multiple of the
// chunk). Region row y + i serves template row i of output y and row i - 1 of output y + 1,
// so the two rows share its loads.
template <int kVectors>
void TemplateProducts(const cv::Mat& region, const cv::Mat& zero_mean, int y, bool pair, int padded, float* out0,
                      float* out1) {
  constexpr int kChunk = kVectors * kVectorLanes;
  const int th = zero_mean.rows, tw = zero_mean.cols;
  for (int x0 = 0; x0 < padded; x0 += kChunk) {
    Lanes acc0[kVectors] = {}, acc1[kVectors] = {};
    for (int i = 0; i <= th; ++i) {
      const float* t0 = i < th ? zero_mean.ptr<float>(i) : nullptr;
      const float* t1 = pair && i > 0 ? zero_mean.ptr<float>(i - 1) : nullptr;
      if (!t0 && !t1) continue;
      const float* r = region.ptr<float>(y + i) + x0;
      if (t0 && t1)
        AddRowProducts<kVectors>(r, t0, t1, tw, acc0, acc1);
      else if (t0)
        AddRowProducts<kVectors>(r, t0, nullptr, tw, acc0, acc1);
      else
        AddRowProducts<kVectors>(r, nullptr, t1, tw, acc0, acc1);
    }
    std::memcpy(out0 + x0, acc0, sizeof acc0);
    if (pair) std::memcpy(out1 + x0, acc1, sizeof acc1);
  }
}

// Zero-mean normalised cross-correlation (OpenCV's TM_CCOEFF_NORMED) of `templ` placed with its
// top-left corner at every (x, y) of [0, columns) x [0, rows) relative to `corner` in `image`.
// The products of the zero-mean template with every window of the region, two rows of
// positions at a time, `vectors` lanes of positions wide.
void AllProducts(const cv::Mat& region, const cv::Mat& zero_mean, int rows, int padded, int vectors, cv::Mat& scores) {
  for (int y = 0; y < rows; y += 2) {
    const bool pair = y + 1 < rows;
    float* first = scores.ptr<float>(y);
    float* second = pair ? scores.ptr<float>(y + 1) : nullptr;
    switch (vectors) {
      case 1: TemplateProducts<1>(region, zero_mean, y, pair, padded, first, second); break;
      case 2: TemplateProducts<2>(region, zero_mean, y, pair, padded, first, second); break;
      case 3: TemplateProducts<3>(region, zero_mean, y, pair, padded, first, second); break;
      default: TemplateProducts<4>(region, zero_mean, y, pair, padded, first, second); break;
    }
  }
}

// NCC from a window's product with the zero-mean template, its sum and sum of squares over n
// samples. As OpenCV: a flat window or template scores 0; rounding just beyond +-1 is clamped.
float Normalised(double product, double s, double s2, int n, double t_norm) {
  const double norm = std::sqrt(std::max(0.0, s2 - s * s / n)) * t_norm;
  return static_cast<float>(std::abs(product) < norm           ? product / norm
                            : std::abs(product) < 1.125 * norm ? (product > 0 ? 1 : -1)
                                                               : 0);
}

// Computed directly rather than by cv::matchTemplate, whose Fourier transforms and integral
// images cost several times more on the tracker's small windows: the products with the
// zero-mean template, lanes of positions at a time, and the window sums of the region's greys
// (whole numbers: exact in double) column by column.
cv::Mat NccScores(const cv::Mat& image, const cv::Mat& templ, const cv::Point& corner, int columns, int rows) {
  const int th = templ.rows, tw = templ.cols, n = th * tw;
  // As many vectors per chunk as a narrow window needs (up to four).
  const int vectors = std::clamp((columns + kVectorLanes - 1) / kVectorLanes, 1, 4);
  const int chunk = vectors * kVectorLanes;
  const int padded = (columns + chunk - 1) / chunk * chunk;
  const cv::Mat region = GreyRegion(image, cv::Rect(corner.x, corner.y, padded + tw - 1, rows + th - 1));
  double mean = 0;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) mean += templ.at<float>(y, x);
  mean /= n;
  cv::Mat zero_mean(th, tw, CV_32F);
  double t_norm = 0;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) {
      const float t = static_cast<float>(templ.at<float>(y, x) - mean);
      zero_mean.at<float>(y, x) = t;
      t_norm += double(t) * t;
    }
  t_norm = std::sqrt(t_norm);
  cv::Mat scores(rows, padded, CV_32F);
  std::vector<double> sum(region.cols, 0), square(region.cols, 0);  // per column, over the window's rows
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < region.cols; ++x) {
      const double v = region.at<float>(y, x);
      sum[x] += v;
      square[x] += v * v;
    }
  AllProducts(region, zero_mean, rows, padded, vectors, scores);
  for (int y = 0; y < rows; ++y) {
    if (y > 0)
      for (int x = 0; x < region.cols; ++x) {
        const double out = region.at<float>(y - 1, x), in = region.at<float>(y + th - 1, x);
        sum[x] += in - out;
        square[x] += in * in - out * out;
      }
    float* row = scores.ptr<float>(y);
    double s = 0, s2 = 0;
    for (int x = 0; x < tw; ++x) {
      s += sum[x];
      s2 += square[x];
    }
    for (int x = 0; x < columns; ++x) {
      if (x > 0) {
        s += sum[x + tw - 1] - sum[x - 1];
        s2 += square[x + tw - 1] - square[x - 1];
      }
      row[x] = Normalised(row[x], s, s2, n, t_norm);
    }
  }
  return scores.colRange(0, columns);
}

// The same over the template's disc of `mask_radius` px only (what lies beyond, e.g. the scene
// around a marker, does not count): the products with the zero-mean template set to zero
// beyond the disc (vectorised as above), and the window's sums over the disc from row prefix
// sums, one disc row span at a time.
cv::Mat MaskedNccScores(const cv::Mat& image, const cv::Mat& templ, const cv::Point& corner, int columns, int rows,
                        double mask_radius) {
  const int th = templ.rows, tw = templ.cols, half = tw / 2;
  const int vectors = std::clamp((columns + kVectorLanes - 1) / kVectorLanes, 1, 4);
  const int chunk = vectors * kVectorLanes;
  const int padded = (columns + chunk - 1) / chunk * chunk;
  const cv::Mat region = GreyRegion(image, cv::Rect(corner.x, corner.y, padded + tw - 1, rows + th - 1));
  std::vector<int> span_x0(th, 1), span_x1(th, 0);  // the disc's columns per template row (empty: x0 > x1)
  double mean = 0;
  int n = 0;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x)
      if ((x - half) * (x - half) + (y - half) * (y - half) <= mask_radius * mask_radius) {
        if (span_x0[y] > span_x1[y]) span_x0[y] = x;
        span_x1[y] = x;
        mean += templ.at<float>(y, x);
        ++n;
      }
  mean /= std::max(1, n);
  cv::Mat zero_mean(th, tw, CV_32F, cv::Scalar(0));
  double t_norm = 0;
  for (int y = 0; y < th; ++y)
    for (int x = span_x0[y]; x <= span_x1[y]; ++x) {
      const float t = static_cast<float>(templ.at<float>(y, x) - mean);
      zero_mean.at<float>(y, x) = t;
      t_norm += double(t) * t;
    }
  t_norm = std::sqrt(t_norm);
  cv::Mat scores(rows, padded, CV_32F);
  AllProducts(region, zero_mean, rows, padded, vectors, scores);
  // Row prefix sums of the region's greys and their squares (whole numbers: exact in double).
  const int width = region.cols + 1;
  std::vector<double> sum(size_t(region.rows) * width, 0), square(size_t(region.rows) * width, 0);
  for (int y = 0; y < region.rows; ++y) {
    const float* row = region.ptr<float>(y);
    for (int x = 0; x < region.cols; ++x) {
      sum[size_t(y) * width + x + 1] = sum[size_t(y) * width + x] + row[x];
      square[size_t(y) * width + x + 1] = square[size_t(y) * width + x] + double(row[x]) * row[x];
    }
  }
  for (int y = 0; y < rows; ++y) {
    float* row = scores.ptr<float>(y);
    for (int x = 0; x < columns; ++x) {
      double s = 0, s2 = 0;
      for (int ty = 0; ty < th; ++ty) {
        if (span_x0[ty] > span_x1[ty]) continue;
        const size_t at = size_t(y + ty) * width + x;
        s += sum[at + span_x1[ty] + 1] - sum[at + span_x0[ty]];
        s2 += square[at + span_x1[ty] + 1] - square[at + span_x0[ty]];
      }
      row[x] = Normalised(row[x], s, s2, std::max(1, n), t_norm);
    }
  }
  return scores.colRange(0, columns);
}

cv::Mat Scores(const cv::Mat& image, const cv::Mat& templ, const cv::Point& corner, int columns, int rows,
               double mask_radius) {
  if (mask_radius > 0 && mask_radius < templ.cols / 2)
    return MaskedNccScores(image, templ, corner, columns, rows, mask_radius);
  return NccScores(image, templ, corner, columns, rows);
}

}  // namespace

NccMatch SearchNcc(const cv::Mat& image, const cv::Mat& templ, const Eigen::Vector2d& predicted, int radius,
                   double mask_radius) {
  NccMatch match;
  const int half = templ.cols / 2;
  const int cx = static_cast<int>(std::lround(predicted.x())), cy = static_cast<int>(std::lround(predicted.y()));
  const cv::Rect region_rect(cx - radius - half, cy - radius - half, 2 * (radius + half) + 1, 2 * (radius + half) + 1);
  const cv::Mat scores = Scores(image, templ, region_rect.tl(), 2 * radius + 1, 2 * radius + 1, mask_radius);
  double best = -2;
  cv::Point at;
  cv::minMaxLoc(scores, nullptr, &best, nullptr, &at);
  if (best <= -1) return match;
  match.found = true;
  match.score = best;
  double dx = 0, dy = 0;
  if (at.x > 0 && at.x < scores.cols - 1)
    dx = ParabolaPeak(scores.at<float>(at.y, at.x - 1), best, scores.at<float>(at.y, at.x + 1));
  if (at.y > 0 && at.y < scores.rows - 1)
    dy = ParabolaPeak(scores.at<float>(at.y - 1, at.x), best, scores.at<float>(at.y + 1, at.x));
  match.position = Eigen::Vector2d(region_rect.x + at.x + half + dx, region_rect.y + at.y + half + dy);
  double second = -1;
  for (int y = 0; y < scores.rows; ++y)
    for (int x = 0; x < scores.cols; ++x)
      if (std::abs(x - at.x) >= 3 || std::abs(y - at.y) >= 3) second = std::max(second, double(scores.at<float>(y, x)));
  match.second_score = second;
  return match;
}

std::vector<NccMatch> NccPeaks(const cv::Mat& image, const cv::Mat& templ, const Eigen::Vector2d& centre, int radius,
                               double min_score, int max_count, double mask_radius) {
  std::vector<NccMatch> peaks;
  const int half = templ.cols / 2;
  const int cx = static_cast<int>(std::lround(centre.x())), cy = static_cast<int>(std::lround(centre.y()));
  const cv::Rect region_rect(cx - radius - half, cy - radius - half, 2 * (radius + half) + 1, 2 * (radius + half) + 1);
  const cv::Mat scores = Scores(image, templ, region_rect.tl(), 2 * radius + 1, 2 * radius + 1, mask_radius);
  for (int y = 0; y < scores.rows; ++y)
    for (int x = 0; x < scores.cols; ++x) {
      const float s = scores.at<float>(y, x);
      if (s < min_score) continue;
      bool maximum = true;
      for (int dy = -1; dy <= 1 && maximum; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= scores.cols || yy >= scores.rows) continue;
          const float o = scores.at<float>(yy, xx);
          // Ties go to the first in scan order.
          if (o > s || (o == s && (dy < 0 || (dy == 0 && dx < 0)))) {
            maximum = false;
            break;
          }
        }
      if (!maximum) continue;
      NccMatch m;
      m.found = true;
      m.score = s;
      double ox = 0, oy = 0;
      if (x > 0 && x < scores.cols - 1) ox = ParabolaPeak(scores.at<float>(y, x - 1), s, scores.at<float>(y, x + 1));
      if (y > 0 && y < scores.rows - 1) oy = ParabolaPeak(scores.at<float>(y - 1, x), s, scores.at<float>(y + 1, x));
      m.position = Eigen::Vector2d(region_rect.x + x + half + ox, region_rect.y + y + half + oy);
      peaks.push_back(m);
    }
  std::sort(peaks.begin(), peaks.end(), [](const NccMatch& a, const NccMatch& b) { return a.score > b.score; });
  if (static_cast<int>(peaks.size()) > max_count) peaks.resize(max_count);
  // The runner-up of each peak (ambiguity), as SearchNcc reports it.
  for (auto& p : peaks) {
    p.second_score = -1;
    for (const auto& o : peaks)
      if (&o != &p && (o.position - p.position).lpNorm<Eigen::Infinity>() >= 3) p.second_score = std::max(p.second_score, o.score);
  }
  return peaks;
}

LkResult RefineLucasKanade(const cv::Mat& image, const cv::Mat& templ, const Eigen::Vector2d& start, int max_iterations,
                           double max_travel, double mask_radius) {
  LkResult result;
  result.position = start;
  const int size = templ.cols, half = size / 2, n = size * size;
  // The Gaussian weights depend on the size and mask only (the border gets none): computed
  // once per both. Masked, the weights are flat over the disc with a one-pixel soft edge (the
  // part of the template that is the target, e.g. a marker, counts alike).
  thread_local int weights_size = -1;
  thread_local double weights_mask = -1;
  thread_local std::vector<float> w;
  const bool masked = mask_radius > 0 && mask_radius < half;
  if (weights_size != size || weights_mask != (masked ? mask_radius : 0)) {
    const double sigma = 0.6 * half;
    w.assign(n, 0.f);
    for (int y = 1; y < size - 1; ++y)
      for (int x = 1; x < size - 1; ++x) {
        const double r2 = (x - half) * (x - half) + (y - half) * (y - half);
        w[y * size + x] = masked ? static_cast<float>(std::clamp(mask_radius + 0.5 - std::sqrt(r2), 0.0, 1.0))
                                 : static_cast<float>(std::exp(-0.5 * r2 / (sigma * sigma)));
      }
    weights_size = size;
    weights_mask = masked ? mask_radius : 0;
  }
  // Weighted template statistics and gradients (central differences).
  thread_local std::vector<float> gx, gy, t0;
  gx.assign(n, 0.f);
  gy.assign(n, 0.f);
  t0.assign(n, 0.f);
  double wsum = 0, t_mean = 0;
  for (int y = 1; y < size - 1; ++y) {
    const float* row = templ.ptr<float>(y);
    const float* up = templ.ptr<float>(y - 1);
    const float* down = templ.ptr<float>(y + 1);
    for (int x = 1; x < size - 1; ++x) {
      const int k = y * size + x;
      gx[k] = 0.5f * (row[x + 1] - row[x - 1]);
      gy[k] = 0.5f * (down[x] - up[x]);
      wsum += w[k];
      t_mean += w[k] * row[x];
    }
  }
  t_mean /= wsum;
  double t_var = 0, hxx = 0, hxy = 0, hyy = 0;
  const float* tp = templ.ptr<float>();
  for (int k = 0; k < n; ++k) {
    t0[k] = static_cast<float>(tp[k] - t_mean);
    t_var += w[k] * t0[k] * t0[k];
    hxx += w[k] * gx[k] * gx[k];
    hxy += w[k] * gx[k] * gy[k];
    hyy += w[k] * gy[k] * gy[k];
  }
  const double t_std = std::sqrt(t_var / wsum);
  const double trace = hxx + hyy, det = hxx * hyy - hxy * hxy;
  result.min_eigen = 0.5 * (trace - std::sqrt(std::max(0.0, trace * trace - 4 * det))) / wsum;
  thread_local cv::Mat patch;
  const auto score = [&](const Eigen::Vector2d& at) {
    return masked ? NccInside(patch, templ, at, image.size(), mask_radius) : Ncc(patch, templ);
  };
  if (det <= 1e-9 * trace * trace || t_std < 1e-6) {
    SamplePatchInto(image, start, half, patch);
    result.ncc = score(start);
    return result;
  }
  Eigen::Vector2d p = start;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    SamplePatchInto(image, p, half, patch);
    const float* ip = patch.ptr<float>();
    double i_mean = 0;
    for (int k = 0; k < n; ++k) i_mean += w[k] * ip[k];
    i_mean /= wsum;
    double i_var = 0;
    for (int k = 0; k < n; ++k) i_var += w[k] * (ip[k] - i_mean) * (ip[k] - i_mean);
    const double i_std = std::sqrt(i_var / wsum);
    if (i_std < 1e-6) break;
    const double gain = t_std / i_std;
    double bx = 0, by = 0;
    for (int k = 0; k < n; ++k) {
      const double error = (ip[k] - i_mean) * gain - t0[k];
      bx += w[k] * gx[k] * error;
      by += w[k] * gy[k] * error;
    }
    const Eigen::Vector2d delta((hyy * bx - hxy * by) / det, (hxx * by - hxy * bx) / det);
    p -= delta;
    if ((p - start).norm() > max_travel) {
      result.position = p;
      SamplePatchInto(image, p, half, patch);
      result.ncc = score(p);
      return result;
    }
    if (delta.norm() < 0.01) {
      result.converged = true;
      break;
    }
  }
  result.position = p;
  SamplePatchInto(image, p, half, patch);
  result.ncc = score(p);
  return result;
}

}  // namespace skjump
