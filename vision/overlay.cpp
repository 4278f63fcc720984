#include "vision/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace skjump {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kSubPixel = 1 << kShift;
const std::string kDegree = "\xC2\xB0";  // UTF-8 degree sign: Hershey fonts lack it, drawn as a ring

enum Landmark { kShoulder, kHip, kKnee, kAnkle, kToe, kSkiTip, kSkiTail };

// Panel rows: the quantity, its short plain name and the colour of its drawing in the figure.
struct PanelRow {
  const char* key;
  const char* name;
  cv::Scalar colour;
};
const std::array<PanelRow, kOverlayPostureQuantities.size()> kPanelRows = {{
    {"epsilon", "epsilon S-H-A", cv::Scalar(60, 200, 255)},
    {"hip", "hip S-H-K", cv::Scalar(255, 120, 255)},
    {"knee", "knee H-K-A", cv::Scalar(120, 255, 120)},
    {"tau", "tau leg", cv::Scalar(220, 220, 220)},
    {"kappa", "kappa trunk", cv::Scalar(255, 255, 0)},
    {"theta", "theta leg-ski", cv::Scalar(255, 200, 120)},
    {"gamma", "gamma ski", cv::Scalar(0, 140, 255)},
    {"alpha", "alpha attack", cv::Scalar(180, 180, 255)},
    {"beta", "beta path", cv::Scalar(0, 255, 0)},
    {"sigma", "sigma hip bend", cv::Scalar(200, 255, 255)},
}};

cv::Scalar Colour(const char* key) {
  for (const PanelRow& row : kPanelRows)
    if (std::string(row.key) == key) return row.colour;
  return cv::Scalar(255, 255, 255);
}

bool Valid(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

cv::Point Fixed(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x() * kSubPixel)), static_cast<int>(std::lround(p.y() * kSubPixel))};
}

void Line(cv::Mat& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& colour, int width) {
  if (Valid(a) && Valid(b)) cv::line(image, Fixed(a), Fixed(b), colour, width, cv::LINE_AA, kShift);
}

// ---- Text with an outline and a drawn degree sign -------------------------------------------

struct Font {
  double size;  // OpenCV font scale
  int thickness;
};

Font FontOf(const OverlayStyle& style, double relative = 1.0) {
  return {0.4 * style.scale * relative, std::max(1, static_cast<int>(std::lround(style.scale * relative)))};
}

// The parts of a text around its degree signs.
std::vector<std::string> Parts(const std::string& text) {
  std::vector<std::string> parts;
  size_t from = 0;
  for (size_t at; (at = text.find(kDegree, from)) != std::string::npos; from = at + kDegree.size()) parts.push_back(text.substr(from, at - from));
  parts.push_back(text.substr(from));
  return parts;
}

int DegreeWidth(const cv::Size& letter) { return std::max(4, static_cast<int>(std::lround(0.6 * letter.height))); }

// Width and height above the baseline of `text` as drawn; `below` receives the descent.
cv::Size Measure(const std::string& text, const Font& font, int* below = nullptr) {
  int baseline = 0;
  const cv::Size letter = cv::getTextSize("0", cv::FONT_HERSHEY_SIMPLEX, font.size, font.thickness, &baseline);
  const std::vector<std::string> parts = Parts(text);
  int width = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    int b = 0;
    if (!parts[i].empty()) width += cv::getTextSize(parts[i], cv::FONT_HERSHEY_SIMPLEX, font.size, font.thickness, &b).width;
    if (i + 1 < parts.size()) width += DegreeWidth(letter);
  }
  if (below) *below = baseline;
  return {width, letter.height};
}

// The box a text covers with its outline when drawn with its baseline starting at `origin`.
cv::Rect TextBox(const std::string& text, const cv::Point& origin, const Font& font) {
  int below = 0;
  const cv::Size size = Measure(text, font, &below);
  const int pad = font.thickness + 1;
  return {origin.x - pad, origin.y - size.height - pad, size.width + 2 * pad, size.height + below + 2 * pad};
}

void DrawParts(cv::Mat& image, const std::vector<std::string>& parts, cv::Point at, const Font& font, const cv::Scalar& colour,
               int extra) {
  int baseline = 0;
  const cv::Size letter = cv::getTextSize("0", cv::FONT_HERSHEY_SIMPLEX, font.size, font.thickness, &baseline);
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].empty()) {
      cv::putText(image, parts[i], at, cv::FONT_HERSHEY_SIMPLEX, font.size, colour, font.thickness + extra, cv::LINE_AA);
      at.x += cv::getTextSize(parts[i], cv::FONT_HERSHEY_SIMPLEX, font.size, font.thickness, &baseline).width;
    }
    if (i + 1 < parts.size()) {
      const double radius = std::max(1.5, 0.2 * letter.height);
      const Eigen::Vector2d centre(at.x + radius + 1, at.y - letter.height + radius);
      cv::circle(image, Fixed(centre), static_cast<int>(radius * kSubPixel), colour,
                 std::max(1, font.thickness / 2 + 1) + extra, cv::LINE_AA, kShift);
      at.x += DegreeWidth(letter);
    }
  }
}

// Draws `text` (black outline, then the colour) and records it in `layout`.
void Text(cv::Mat& image, const std::string& text, const cv::Point& origin, const Font& font, const cv::Scalar& colour,
          OverlayLayout* layout, const std::string& role, const std::string& key = "") {
  const std::vector<std::string> parts = Parts(text);
  DrawParts(image, parts, origin, font, cv::Scalar(0, 0, 0), 2);
  DrawParts(image, parts, origin, font, colour, 0);
  if (layout) layout->texts.push_back({text, role, key, TextBox(text, origin, font) & cv::Rect(0, 0, image.cols, image.rows)});
}

void Shade(cv::Mat& image, const cv::Rect& box, double opacity) {
  const cv::Rect inside = box & cv::Rect(0, 0, image.cols, image.rows);
  if (inside.empty()) return;
  cv::Mat roi = image(inside);
  roi.convertTo(roi, -1, 1 - opacity, 20 * opacity);
}

// ---- Layout: boxes kept apart, away from the athlete where possible ---------------------------

struct Placed {
  std::vector<cv::Rect> boxes;
  bool Free(const cv::Rect& box) const {
    return std::none_of(boxes.begin(), boxes.end(), [&](const cv::Rect& b) { return (b & box).area() > 0; });
  }
};

// How much of the athlete's path (CoG of every frame, widened by a body's size) a box covers.
double PathCover(const cv::Rect& box, const OverlayScene& scene, double body_px) {
  double cover = 0;
  const cv::Rect2d wide(box.x - body_px, box.y - body_px, box.width + 2 * body_px, box.height + 2 * body_px);
  for (const Eigen::Vector2d& p : scene.cog_path_px)
    if (Valid(p) && wide.contains(cv::Point2d(p.x(), p.y()))) cover += 1;
  return cover;
}

// The place for a box of `size` inside `area`: free of the boxes placed, then covering the least
// of the athlete's path. The corners come first (in `order`, kept on a tie); then places along
// the left and right edges, and along the top and bottom, at a small penalty.
std::optional<cv::Rect> PlaceBox(const cv::Size& size, const cv::Rect& area, const Placed& placed, const OverlayScene& scene,
                                 double body_px, const std::vector<int>& order) {
  const int right = area.x + area.width - size.width, bottom = area.y + area.height - size.height;
  if (right < area.x || bottom < area.y) return std::nullopt;
  const cv::Point corners[4] = {{area.x, area.y}, {right, area.y}, {area.x, bottom}, {right, bottom}};
  std::vector<std::pair<cv::Point, double>> candidates;  // place, penalty
  for (int k : order) candidates.push_back({corners[k], 0.0});
  for (int i = 1; i < 12; ++i) {
    const int y = area.y + (bottom - area.y) * i / 12, x = area.x + (right - area.x) * i / 12;
    for (const cv::Point& p : {cv::Point(right, y), cv::Point(area.x, y), cv::Point(x, area.y), cv::Point(x, bottom)})
      candidates.push_back({p, 0.5});
  }
  std::optional<cv::Rect> best;
  double best_cost = 0;
  for (const auto& [at, penalty] : candidates) {
    const cv::Rect box(at, size);
    if (!placed.Free(box)) continue;
    const double cost = PathCover(box, scene, body_px) + penalty;
    if (!best || cost < best_cost) best = box, best_cost = cost;
  }
  return best;
}

// The box around this frame's athlete (landmarks, CoG, velocity arrow), `pad` px wider.
cv::Rect FigureBox(const OverlayFrame& frame, double pad) {
  std::vector<cv::Point2f> points;
  for (const Eigen::Vector2d& p : frame.landmarks_px)
    if (Valid(p)) points.emplace_back(p.x(), p.y());
  for (const Eigen::Vector2d& p : {frame.cog_px, frame.velocity_tip_px})
    if (Valid(p)) points.emplace_back(p.x(), p.y());
  if (points.empty()) return {};
  const cv::Rect box = cv::boundingRect(points);
  const int d = static_cast<int>(std::lround(pad));
  return {box.x - d, box.y - d, box.width + 2 * d, box.height + 2 * d};
}

// ---- Figure ---------------------------------------------------------------------------------

// An arc at `centre` between the directions to `a` and `b` (the interior angle); no text: the
// value is in the panel, in the arc's colour.
void AngleArc(cv::Mat& image, const Eigen::Vector2d& centre, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double value,
              double radius, const cv::Scalar& colour, int width) {
  if (!Valid(centre) || !Valid(a) || !Valid(b) || !std::isfinite(value)) return;
  const Eigen::Vector2d da = a - centre, db = b - centre;
  double start = std::atan2(da.y(), da.x()) * 180 / M_PI;
  double end = std::atan2(db.y(), db.x()) * 180 / M_PI;
  if (end < start) std::swap(start, end);
  if (end - start > 180) {
    std::swap(start, end);
    end += 360;
  }
  const int r = static_cast<int>(radius * kSubPixel);
  cv::ellipse(image, Fixed(centre), cv::Size(r, r), 0, start, end, cv::Scalar(0, 0, 0), width + 2, cv::LINE_AA, kShift);
  cv::ellipse(image, Fixed(centre), cv::Size(r, r), 0, start, end, colour, width, cv::LINE_AA, kShift);
}

// A dashed horizontal reference from `base`, forward (+1 right, -1 left), for a segment's angle
// to the horizontal.
void HorizontalReference(cv::Mat& image, const Eigen::Vector2d& base, double length, double value, const cv::Scalar& colour,
                         double forward, const OverlayStyle& style) {
  if (!Valid(base) || !std::isfinite(value)) return;
  const int width = std::max(1, static_cast<int>(std::lround(style.scale)));
  for (double x = 0; x < length; x += 6 * style.scale)
    Line(image, base + Eigen::Vector2d(forward * x, 0), base + Eigen::Vector2d(forward * std::min(x + 3 * style.scale, length), 0),
         colour, width);
}

void DrawFigure(cv::Mat& out, const OverlayFrame& frame, const OverlayScene& scene, const OverlayStyle& style) {
  const int line = std::max(2, static_cast<int>(std::lround(1.5 * style.scale)));
  const auto& p = frame.landmarks_px;
  // The CoG path up to this frame (not the frames still to come).
  const int path_width = std::max(2, static_cast<int>(std::lround(2 * style.scale)));
  for (size_t i = 1; i < scene.cog_path_px.size(); ++i)
    if (i >= scene.cog_path_frames.size() || scene.cog_path_frames[i] <= frame.frame) {
      Line(out, scene.cog_path_px[i - 1], scene.cog_path_px[i], cv::Scalar(0, 0, 0), path_width + 2);
      Line(out, scene.cog_path_px[i - 1], scene.cog_path_px[i], cv::Scalar(0, 220, 0), path_width);
    }
  const cv::Scalar stick(255, 255, 0);
  const std::pair<int, int> segments[] = {{kShoulder, kHip}, {kHip, kKnee}, {kKnee, kAnkle}, {kAnkle, kToe}};
  for (const auto& [a, b] : segments) Line(out, p[a], p[b], stick, line);
  Line(out, p[kSkiTail], p[kSkiTip], Colour("gamma"), line);
  Line(out, p[kAnkle], p[kHip], Colour("tau"), 1);  // the leg line of tau
  for (size_t i = 0; i < p.size(); ++i)
    if (Valid(p[i]) && i != kHip)
      cv::circle(out, Fixed(p[i]), static_cast<int>(2.5 * style.scale * kSubPixel), cv::Scalar(0, 255, 255), -1, cv::LINE_AA, kShift);
  const int arc = std::max(1, static_cast<int>(std::lround(style.scale)));
  AngleArc(out, p[kHip], p[kShoulder], p[kKnee], frame.Posture("hip"), 14 * style.scale, Colour("hip"), arc);
  AngleArc(out, p[kHip], p[kShoulder], p[kAnkle], frame.Posture("epsilon"), 22 * style.scale, Colour("epsilon"), arc);
  AngleArc(out, p[kKnee], p[kHip], p[kAnkle], frame.Posture("knee"), 14 * style.scale, Colour("knee"), arc);
  AngleArc(out, p[kAnkle], p[kHip], p[kSkiTip], frame.Posture("theta"), 14 * style.scale, Colour("theta"), arc);
  const double reference = 40 * style.scale, forward = scene.jump_to_left ? -1 : 1;
  HorizontalReference(out, p[kAnkle], reference, frame.Posture("tau"), Colour("tau"), forward, style);
  HorizontalReference(out, p[kHip], reference, frame.Posture("kappa"), Colour("kappa"), forward, style);
  HorizontalReference(out, p[kSkiTail], reference, frame.Posture("gamma"), Colour("gamma"), forward, style);
  if (Valid(frame.cog_px)) {
    cv::circle(out, Fixed(frame.cog_px), static_cast<int>(4 * style.scale * kSubPixel), cv::Scalar(0, 0, 0), -1, cv::LINE_AA, kShift);
    cv::circle(out, Fixed(frame.cog_px), static_cast<int>(3 * style.scale * kSubPixel), cv::Scalar(0, 255, 0), -1, cv::LINE_AA, kShift);
    if (Valid(frame.velocity_tip_px))
      cv::arrowedLine(out, Fixed(frame.cog_px), Fixed(frame.velocity_tip_px), Colour("beta"), line, cv::LINE_AA, kShift, 0.15);
  }
  if (Valid(p[kHip]))  // drawn last so nothing covers it
    cv::circle(out, Fixed(p[kHip]), static_cast<int>(3 * style.scale * kSubPixel), HipMarkerColour(), -1, cv::LINE_AA, kShift);
}

// ---- Boxes of text ----------------------------------------------------------------------------

std::string Fixed1(double value, int decimals, const char* unit = "") {
  if (!std::isfinite(value)) return "-";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f%s", decimals, value, unit);
  return text;
}

double Interpolated(const std::vector<double>& t, const std::vector<double>& v, double at) {
  if (t.size() < 2 || !(at >= t.front() && at <= t.back())) return NAN;
  const size_t i = std::min<size_t>(t.size() - 1, std::max<size_t>(1, std::lower_bound(t.begin(), t.end(), at) - t.begin()));
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

struct PanelLine {
  std::string name, now, takeoff, key;
  cv::Scalar colour;
};

std::vector<PanelLine> PanelLines(const OverlayFrame& frame, const OverlayScene& scene, bool with_takeoff) {
  std::vector<PanelLine> lines;
  for (const PanelRow& row : kPanelRows)
    lines.push_back({row.name, OverlayDegrees(frame.Posture(row.key)),
                     with_takeoff ? OverlayDegrees(scene.takeoff->Posture(row.key)) : "", row.key, row.colour});
  lines.push_back({"V (m/s)", Fixed1(frame.speed, 2), with_takeoff ? Fixed1(scene.takeoff->speed, 2) : "", "V",
                   cv::Scalar(0, 255, 0)});
  if (scene.force_t.size() >= 2)
    lines.push_back({scene.force_label + " (" + scene.force_unit + ")",
                     Fixed1(Interpolated(scene.force_t, scene.force_value, frame.t), 2), "", scene.force_label,
                     cv::Scalar(80, 220, 255)});
  return lines;
}

cv::Size PanelSize(const std::vector<PanelLine>& lines, const Font& font, bool with_takeoff, int* name_w, int* value_w, int* row_h) {
  *name_w = Measure("take-off", font).width;
  for (const PanelLine& l : lines) *name_w = std::max(*name_w, Measure(l.name, font).width);
  *value_w = std::max(Measure("-000.0" + kDegree, font).width, Measure("take-off", font).width);
  int below = 0;
  *row_h = Measure("0", font, &below).height + below + 2 * font.thickness + 4;
  const int pad = 2 * font.thickness + 4;
  const int swatch = *row_h / 2 + pad;
  return {swatch + *name_w + pad + (*value_w + pad) * (with_takeoff ? 2 : 1) + pad, *row_h * static_cast<int>(lines.size() + 1) + pad};
}

void DrawPanel(cv::Mat& out, const cv::Rect& box, const std::vector<PanelLine>& lines, const Font& font, bool with_takeoff,
               int name_w, int value_w, int row_h, OverlayLayout* layout) {
  Shade(out, box, 0.7);
  const int pad = 2 * font.thickness + 4, swatch = row_h / 2;
  const int name_x = box.x + pad + swatch + pad, now_x = name_x + name_w + pad, takeoff_x = now_x + value_w + pad;
  int y = box.y + row_h;
  const cv::Scalar white(255, 255, 255), heading(200, 200, 200);
  Text(out, "now", {now_x, y - font.thickness - 3}, font, heading, layout, "panel");
  if (with_takeoff) Text(out, "take-off", {takeoff_x, y - font.thickness - 3}, font, cv::Scalar(120, 120, 255), layout, "panel");
  for (const PanelLine& l : lines) {
    y += row_h;
    const int base = y - font.thickness - 3;
    cv::rectangle(out, cv::Rect(box.x + pad, base - swatch, swatch, swatch), l.colour, -1);
    Text(out, l.name, {name_x, base}, font, white, layout, "panel");
    const int now_w = Measure(l.now, font).width;  // values right-aligned
    Text(out, l.now, {now_x + value_w - now_w, base}, font, white, layout, "panel", l.key);
    if (with_takeoff && !l.takeoff.empty())
      Text(out, l.takeoff, {takeoff_x + value_w - Measure(l.takeoff, font).width, base}, font, cv::Scalar(170, 170, 255), layout,
           "takeoff", l.key + "@takeoff");
  }
}

// A round step for about `count` ticks over `span`.
double NiceStep(double span, int count) {
  const double raw = span / std::max(1, count), power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

std::string TickText(double value, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return Fixed1(std::abs(value) < step * 1e-6 ? 0.0 : value, decimals);
}

// The force curve with a time axis (s from the take-off), a force axis with values and a cursor.
void DrawForceInset(cv::Mat& out, const cv::Rect& box, const OverlayScene& scene, double t, const Font& font, OverlayLayout* layout) {
  Shade(out, box, 0.75);
  int below = 0;
  const int text_h = Measure("0", font, &below).height + below + 2 * font.thickness + 2;
  const std::string title = scene.force_label + " (" + scene.force_unit + "), t (s) from take-off";
  Text(out, title, {box.x + 4, box.y + text_h - below - font.thickness}, font, cv::Scalar(230, 230, 230), layout, "force");
  const auto t_range = std::minmax_element(scene.force_t.begin(), scene.force_t.end());
  const double t_lo = *t_range.first - scene.force_t_origin, t_hi = *t_range.second - scene.force_t_origin;
  double f_hi = 1;
  for (double f : scene.force_value)
    if (std::isfinite(f)) f_hi = std::max(f_hi, f);
  const double f_step = NiceStep(f_hi, 2);
  f_hi = std::ceil(f_hi / f_step) * f_step;
  const int axis_w = Measure(TickText(f_hi, f_step), font).width + 2 * font.thickness + 6;
  // The force ticks' values sit centred on their ticks: half a line of room under the title.
  const cv::Rect plot(box.x + axis_w, box.y + text_h + text_h / 2 + 2, box.width - axis_w - 8,
                      box.height - 2 * text_h - text_h / 2 - 6);
  auto to_px = [&](double tt, double f) {
    return Eigen::Vector2d(plot.x + (tt - t_lo) / (t_hi - t_lo) * plot.width, plot.y + plot.height - f / f_hi * plot.height);
  };
  const cv::Scalar axis(200, 200, 200);
  Line(out, to_px(t_lo, 0), to_px(t_hi, 0), axis, 1);
  Line(out, to_px(t_lo, 0), to_px(t_lo, f_hi), axis, 1);
  Placed labels;  // tick values kept apart
  for (double f = 0; f <= f_hi + 1e-9; f += f_step) {
    const Eigen::Vector2d at = to_px(t_lo, f);
    Line(out, at, at + Eigen::Vector2d(-3, 0), axis, 1);
    const std::string label = TickText(f, f_step);
    const int w = Measure(label, font).width;
    const cv::Point origin(static_cast<int>(at.x()) - w - font.thickness - 4, static_cast<int>(at.y()) + text_h / 2 - below);
    Text(out, label, origin, font, axis, layout, "force");
    labels.boxes.push_back(TextBox(label, origin, font));
  }
  const double t_step = NiceStep(t_hi - t_lo, 4);
  for (double tt = std::ceil(t_lo / t_step) * t_step; tt <= t_hi + 1e-9; tt += t_step) {
    const Eigen::Vector2d at = to_px(tt, 0);
    Line(out, at, at + Eigen::Vector2d(0, 3), axis, 1);
    const std::string label = TickText(tt, t_step);
    const cv::Point origin(static_cast<int>(at.x()) - Measure(label, font).width / 2, plot.y + plot.height + text_h);
    const cv::Rect label_box = TextBox(label, origin, font);
    if (!labels.Free(label_box) || label_box.x + label_box.width > box.x + box.width) continue;  // no crowded ticks
    Text(out, label, origin, font, axis, layout, "force");
    labels.boxes.push_back(label_box);
  }
  for (size_t i = 1; i < scene.force_t.size(); ++i)
    Line(out, to_px(scene.force_t[i - 1] - scene.force_t_origin, scene.force_value[i - 1]),
         to_px(scene.force_t[i] - scene.force_t_origin, scene.force_value[i]), cv::Scalar(80, 220, 255), 1);
  if (t - scene.force_t_origin >= t_lo && t - scene.force_t_origin <= t_hi)
    Line(out, to_px(t - scene.force_t_origin, 0), to_px(t - scene.force_t_origin, f_hi), cv::Scalar(255, 255, 255), 1);
}

// A bar of a round length in metres (at the take-off plane), its length written above it.
cv::Rect DrawScaleBar(cv::Mat& out, const cv::Point& left_bottom, const OverlayScene& scene, const Font& font, const OverlayStyle& style,
                      OverlayLayout* layout) {
  double metres = 1;
  for (double m : {0.5, 1.0, 2.0, 5.0})
    if (m * scene.metre_px <= 0.25 * out.cols) metres = m;
  const int length = static_cast<int>(std::lround(metres * scene.metre_px));
  const int width = std::max(2, static_cast<int>(std::lround(2 * style.scale)));
  const cv::Point a(left_bottom.x, left_bottom.y - 4), b(left_bottom.x + length, left_bottom.y - 4);
  for (const auto& [colour, extra] : {std::pair(cv::Scalar(0, 0, 0), 2), std::pair(cv::Scalar(255, 255, 255), 0)}) {
    cv::line(out, a, b, colour, width + extra);
    cv::line(out, a, a + cv::Point(0, -6 * static_cast<int>(style.scale) - 2), colour, width + extra);
    cv::line(out, b, b + cv::Point(0, -6 * static_cast<int>(style.scale) - 2), colour, width + extra);
  }
  const std::string label = Fixed1(metres, metres < 1 ? 1 : 0, " m");
  const cv::Point origin(a.x + length / 2 - Measure(label, font).width / 2, a.y - width - 4);
  Text(out, label, origin, font, cv::Scalar(255, 255, 255), layout, "scale");
  return cv::Rect(a.x - 4, TextBox(label, origin, font).y, length + 8, a.y + width + 4 - TextBox(label, origin, font).y);
}

// Ground marks (edge, 1..5 m): ticks always, their names where they fit without touching
// another text.
void DrawGroundMarks(cv::Mat& out, const OverlayScene& scene, const Font& font, const OverlayStyle& style, Placed& placed,
                     OverlayLayout* layout) {
  const int line = std::max(2, static_cast<int>(std::lround(1.5 * style.scale)));
  const cv::Scalar colour(0, 200, 255);
  for (const auto& [name, at] : scene.ground_marks_px) {
    if (!Valid(at)) continue;
    Line(out, at + Eigen::Vector2d(0, -6 * style.scale), at + Eigen::Vector2d(0, 6 * style.scale), cv::Scalar(0, 0, 0), line + 2);
    Line(out, at + Eigen::Vector2d(0, -6 * style.scale), at + Eigen::Vector2d(0, 6 * style.scale), colour, line);
    const int w = Measure(name, font).width;
    for (const double dy : {20.0, -12.0}) {  // below the tick, else above it
      const cv::Point origin(static_cast<int>(at.x()) - w / 2, static_cast<int>(at.y() + dy * style.scale));
      const cv::Rect box = TextBox(name, origin, font);
      if (box.x < 0 || box.y < 0 || box.x + box.width > out.cols || box.y + box.height > out.rows || !placed.Free(box)) continue;
      Text(out, name, origin, font, colour, layout, "mark");
      placed.boxes.push_back(box);
      break;
    }
  }
}

}  // namespace

double OverlayFrame::Posture(const std::string& name) const {
  for (size_t i = 0; i < kOverlayPostureQuantities.size(); ++i)
    if (name == kOverlayPostureQuantities[i]) return posture[i];
  return NAN;
}

std::string OverlayDegrees(double value) { return std::isfinite(value) ? Fixed1(value, 1) + kDegree : "-"; }

OverlayStyle OverlayStyle::ForImage(int width, int height) {
  OverlayStyle style;
  style.scale = std::max(1.0, std::min(width / 640.0, height / 480.0));
  return style;
}

cv::Scalar HipMarkerColour() { return cv::Scalar(255, 0, 255); }

cv::Mat DrawOverlay(const cv::Mat& image, const OverlayFrame& frame, const OverlayScene& scene, const OverlayStyle& style,
                    OverlayLayout* layout) {
  cv::Mat out = image.clone();
  DrawFigure(out, frame, scene, style);
  const Font font = FontOf(style);
  const int margin = static_cast<int>(std::lround(6 * style.scale));
  Placed placed;
  // Header (top-left) and the take-off banner's place (bottom-left, kept free on every frame).
  char header[128];
  if (std::isfinite(frame.t_from_takeoff))
    std::snprintf(header, sizeof header, "frame %d   t = %+.3f s from take-off", frame.frame, frame.t_from_takeoff);
  else
    std::snprintf(header, sizeof header, "frame %d   t = %.3f s", frame.frame, frame.t);
  int below = 0;
  const int line_h = Measure("0", font, &below).height + below + 2 * font.thickness + 4;
  int y = margin + line_h - below;
  for (const std::string& text : {std::string(header), scene.title}) {
    if (text.empty()) continue;
    Text(out, text, {margin, y}, font, cv::Scalar(255, 255, 255), layout, "header");
    placed.boxes.push_back(TextBox(text, {margin, y}, font));
    y += line_h;
  }
  const Font banner_font = FontOf(style, 1.25);
  const std::string banner = "TAKE-OFF (ankle at the edge)";
  const cv::Point banner_at(margin, out.rows - margin - below);
  const cv::Rect banner_box = TextBox(banner, banner_at, banner_font);
  placed.boxes.push_back(banner_box);
  if (frame.is_takeoff) {
    cv::rectangle(out, cv::Rect(1, 1, out.cols - 2, out.rows - 2), cv::Scalar(0, 0, 255), std::max(2, static_cast<int>(2 * style.scale)));
    Text(out, banner, banner_at, banner_font, cv::Scalar(80, 80, 255), layout, "banner");
  }
  if (std::isfinite(scene.metre_px) && scene.metre_px > 4) {
    const cv::Point at = Valid(scene.scale_bar_at) ? cv::Point(static_cast<int>(scene.scale_bar_at.x()), static_cast<int>(scene.scale_bar_at.y()))
                                                   : cv::Point(margin, banner_box.y - margin);
    placed.boxes.push_back(DrawScaleBar(out, at, scene, font, style, layout));
  }
  // The value panel and the force inset: corners free of the rest, away from the athlete's path
  // and never over the athlete of this frame.
  const cv::Rect area(margin, margin, out.cols - 2 * margin, out.rows - 2 * margin);
  const size_t figure = placed.boxes.size();
  placed.boxes.push_back(FigureBox(frame, 12 * style.scale));
  const double body_px = std::isfinite(scene.metre_px) ? 0.8 * scene.metre_px : 40 * style.scale;
  const bool with_takeoff = scene.takeoff && frame.frame >= scene.takeoff->frame;
  const std::vector<PanelLine> lines = PanelLines(frame, scene, with_takeoff);
  // Sized for the take-off column on every frame, so that the panel does not move at the take-off;
  // in a small frame (a crop) with smaller text when it does not fit otherwise.
  for (const double relative : {1.0, 0.85, 0.7}) {
    const Font panel_font = FontOf(style, relative);
    int name_w = 0, value_w = 0, row_h = 0;
    const cv::Size panel_size = PanelSize(lines, panel_font, scene.takeoff.has_value(), &name_w, &value_w, &row_h);
    if (const auto box = PlaceBox(panel_size, area, placed, scene, body_px, {1, 0, 3, 2})) {
      DrawPanel(out, *box, lines, panel_font, with_takeoff, name_w, value_w, row_h, layout);
      placed.boxes.push_back(*box);
      break;
    }
  }
  if (scene.force_t.size() >= 2) {
    const cv::Size inset(std::max(static_cast<int>(190 * style.scale), Measure(scene.force_label + " (" + scene.force_unit +
                                                                                   "), t (s) from take-off", font).width + 12),
                         static_cast<int>(95 * style.scale));
    if (const auto box = PlaceBox(inset, area, placed, scene, body_px, {1, 0, 3, 2})) {
      DrawForceInset(out, *box, scene, frame.t, font, layout);
      placed.boxes.push_back(*box);
    }
  }
  placed.boxes.erase(placed.boxes.begin() + static_cast<long>(figure));  // the marks' names may sit under the athlete
  DrawGroundMarks(out, scene, font, style, placed, layout);
  return out;
}

}  // namespace skjump
