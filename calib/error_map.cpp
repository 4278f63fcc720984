#include "calib/error_map.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/string_printf.h"

namespace skjump {
namespace {

const double kLevelsMm[] = {1, 2, 5, 10, 20, 50, 100};
constexpr double kLowMm = 0.5, kHighMm = 200;  // the colour scale (log)

cv::Point P(const Eigen::Vector2d& p) { return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))}; }

void Label(cv::Mat& canvas, const std::string& text, cv::Point at, double scale = 0.45) {
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

// 0..255 on the log scale.
uchar Level(double mm) {
  if (!std::isfinite(mm)) return 0;
  const double t = std::log(std::clamp(mm, kLowMm, kHighMm) / kLowMm) / std::log(kHighMm / kLowMm);
  return static_cast<uchar>(std::lround(255 * t));
}

std::string Mm(double mm) { return mm < 10 ? StringPrintf("%.1f mm", mm) : StringPrintf("%.0f mm", mm); }

void DrawContours(cv::Mat& canvas, const cv::Mat& mm) {
  for (double level : kLevelsMm) {
    cv::Mat mask = mm > level;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    for (const auto& contour : contours) {
      if (contour.size() < 40) continue;
      cv::polylines(canvas, contour, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
      // The label where the contour is furthest from the image border (not on the border itself).
      cv::Point best = contour.front();
      int best_margin = -1;
      for (size_t i = 0; i < contour.size(); i += 5) {
        const cv::Point& p = contour[i];
        const int margin = std::min({p.x, p.y, canvas.cols - 1 - p.x, canvas.rows - 1 - p.y});
        if (margin > best_margin) best_margin = margin, best = p;
      }
      if (best_margin > 8) Label(canvas, StringPrintf("%g mm", level), best + cv::Point(3, -3), 0.4);
    }
  }
}

void DrawLegend(cv::Mat& canvas) {
  const int x = canvas.cols - 28, top = 30, height = std::min(200, canvas.rows - 60);
  for (int y = 0; y < height; ++y) {
    const double t = 1.0 - static_cast<double>(y) / (height - 1);
    cv::Mat one(1, 1, CV_8UC1, cv::Scalar(static_cast<int>(std::lround(255 * t)))), colour;
    cv::applyColorMap(one, colour, cv::COLORMAP_TURBO);
    cv::line(canvas, {x, top + y}, {x + 14, top + y}, cv::Scalar(colour.at<cv::Vec3b>(0, 0)), 1);
  }
  cv::rectangle(canvas, {x, top}, {x + 14, top + height}, cv::Scalar(255, 255, 255), 1);
  for (double level : kLevelsMm) {
    const int y = top + height - 1 - static_cast<int>(std::lround((height - 1) * Level(level) / 255.0));
    cv::line(canvas, {x - 4, y}, {x, y}, cv::Scalar(255, 255, 255), 1);
    const std::string text = StringPrintf("%g", level);
    int base = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.35, 1, &base);
    Label(canvas, text, {x - 6 - size.width, y + 4}, 0.35);
  }
  Label(canvas, "mm", {x - 4, top + height + 16}, 0.4);
}

}  // namespace

double ErrorField::At(const Eigen::Vector2d& pixel) const {
  if (empty() || !pixel.allFinite() || pixel.x() < -0.5 || pixel.y() < -0.5 || pixel.x() > width - 0.5 || pixel.y() > height - 0.5)
    return NAN;
  const double gx = std::clamp(pixel.x(), 0.0, width - 1.0) * (cols - 1) / std::max(1, width - 1);
  const double gy = std::clamp(pixel.y(), 0.0, height - 1.0) * (rows - 1) / std::max(1, height - 1);
  const int i = std::min(static_cast<int>(gx), cols - 2), j = std::min(static_cast<int>(gy), rows - 2);
  const double fx = gx - i, fy = gy - j;
  auto s = [&](int a, int b) { return sigma_m[static_cast<size_t>(b) * cols + a]; };
  return (1 - fy) * ((1 - fx) * s(i, j) + fx * s(i + 1, j)) + fy * ((1 - fx) * s(i, j + 1) + fx * s(i + 1, j + 1));
}

Json ErrorField::ToJson() const {
  Json grid = Json::array();
  for (int j = 0; j < rows; ++j) {
    Json row = Json::array();
    for (int i = 0; i < cols; ++i) {
      const double v = sigma_m[static_cast<size_t>(j) * cols + i];
      row.push_back(std::isfinite(v) ? Json(std::round(v * 1e7) / 1e4) : Json(nullptr));  // mm, 0.1 um steps
    }
    grid.push_back(row);
  }
  return {{"width", width}, {"height", height}, {"cols", cols}, {"rows", rows}, {"source", source}, {"sigma_mm", grid}};
}

std::optional<ErrorField> ErrorField::FromJson(const Json& json) {
  if (!json.is_object() || !json.contains("sigma_mm")) return std::nullopt;
  ErrorField field;
  field.width = json.value("width", 0), field.height = json.value("height", 0);
  field.cols = json.value("cols", 0), field.rows = json.value("rows", 0);
  field.source = json.value("source", "");
  const Json& grid = json.at("sigma_mm");
  if (field.cols < 2 || field.rows < 2 || !grid.is_array() || static_cast<int>(grid.size()) != field.rows) return std::nullopt;
  for (const auto& row : grid) {
    if (!row.is_array() || static_cast<int>(row.size()) != field.cols) return std::nullopt;
    for (const auto& v : row) field.sigma_m.push_back(v.is_number() ? v.get<double>() / 1000 : NAN);
  }
  return field;
}

ErrorField SampleErrorField(int width, int height, const std::function<double(const Eigen::Vector2d&)>& sigma_m,
                            const std::string& source, int cols, int rows) {
  ErrorField field{width, height, cols, rows, {}, source};
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      field.sigma_m.push_back(sigma_m({i * (width - 1.0) / (cols - 1), j * (height - 1.0) / (rows - 1)}));
  if (std::none_of(field.sigma_m.begin(), field.sigma_m.end(), [](double v) { return std::isfinite(v); })) field.sigma_m.clear();
  return field;
}

std::vector<AthleteError> AthleteErrors(const ErrorField& field, const PlaneCalibration& calibration,
                                        const std::vector<Eigen::Vector2d>& path, const std::vector<double>& xs, double default_y) {
  std::vector<AthleteError> out;
  for (double x : xs) {
    AthleteError e;
    e.x_m = x;
    e.world = {x, default_y};
    double nearest = 1e300;
    for (const auto& p : path)
      if (p.allFinite() && std::abs(p.x() - x) < nearest) nearest = std::abs(p.x() - x), e.world = p;
    // Only a tracked point within 0.5 m of X counts; else the athlete was not seen there.
    if (!path.empty() && nearest > 0.5) e.world = {x, NAN};
    e.pixel = e.world.allFinite() ? calibration.ToPixel(e.world) : Eigen::Vector2d(NAN, NAN);
    e.sigma_mm = field.At(e.pixel) * 1000;
    out.push_back(e);
  }
  return out;
}

std::string AthleteErrorText(const std::vector<AthleteError>& errors) {
  std::string text;
  for (const auto& e : errors) {
    if (!text.empty()) text += ", ";
    text += (std::isfinite(e.sigma_mm) ? Mm(e.sigma_mm) : std::string("n/a")) + StringPrintf(" at X %+.0f m", e.x_m);
  }
  return "predicted 1-sigma position error at the athlete: " + text;
}

cv::Mat DrawErrorMap(const cv::Mat& picture, const ErrorField& field, const std::vector<ErrorMapPath>& paths,
                     const std::vector<AthleteError>& marks) {
  cv::Mat grey;
  if (picture.empty()) grey = cv::Mat(field.height, field.width, CV_8UC1, cv::Scalar(128));
  else if (picture.channels() == 3) cv::cvtColor(picture, grey, cv::COLOR_BGR2GRAY);
  else grey = picture;
  cv::Mat mm(grey.size(), CV_32FC1), levels(grey.size(), CV_8UC1);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      const double v = field.At({x, y}) * 1000;
      mm.at<float>(y, x) = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
      levels.at<uchar>(y, x) = Level(v);
    }
  cv::Mat colours, base, canvas;
  cv::applyColorMap(levels, colours, cv::COLORMAP_TURBO);
  cv::cvtColor(grey, base, cv::COLOR_GRAY2BGR);
  cv::addWeighted(base, 0.5, colours, 0.5, 0, canvas);
  if (!field.empty()) DrawContours(canvas, mm);
  for (const auto& path : paths) {
    std::vector<cv::Point> points;
    for (const auto& p : path.pixels)
      if (p.allFinite()) points.push_back(P(p));
    if (points.size() < 2) continue;
    cv::polylines(canvas, points, false, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::polylines(canvas, points, false, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    Label(canvas, path.label, points.front() + cv::Point(4, -8));
  }
  for (const auto& m : marks) {
    if (!m.pixel.allFinite()) continue;
    cv::circle(canvas, P(m.pixel), 6, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::circle(canvas, P(m.pixel), 6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    Label(canvas, StringPrintf("X %+.0f m: ", m.x_m) + (std::isfinite(m.sigma_mm) ? Mm(m.sigma_mm) : "n/a"),
          P(m.pixel) + cv::Point(-40, 22));
  }
  DrawLegend(canvas);
  Label(canvas, "predicted 1-sigma world position error (" + (field.empty() ? std::string("not available") : field.source) + ")",
        {8, 18});
  return canvas;
}

ErrorMapPath AthleteBand(const PlaneCalibration& calibration, double y) {
  ErrorMapPath band{StringPrintf("athlete (Y %.1f m)", y), {}};
  for (double x = -7; x <= 5 + 1e-9; x += 0.25) band.pixels.push_back(calibration.ToPixel({x, y}));
  return band;
}

}  // namespace skjump
