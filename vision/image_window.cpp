#include "vision/image_window.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <iostream>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace skjump {
namespace {

bool IsKey(int key, std::initializer_list<int> codes) {
  return std::find(codes.begin(), codes.end(), key) != codes.end();
}

}  // namespace

const cv::Scalar& LandmarkColour(int index) {
  static const std::array<cv::Scalar, 7> colours = {
      cv::Scalar(255, 80, 80),  cv::Scalar(80, 220, 80),   cv::Scalar(60, 160, 255), cv::Scalar(255, 80, 255),
      cv::Scalar(40, 230, 230), cv::Scalar(255, 255, 80), cv::Scalar(150, 150, 255)};
  return colours[static_cast<size_t>(index) % colours.size()];
}

void RequireDisplay(const std::string& message) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) throw UsageError(message);
}

// Arrow, Home and End codes of the GTK, Qt and Win32 backends (OpenCV's Qt window keeps the
// arrows for itself, which is why the tools also step with letters).
NavigationKey Navigation(int key) {
  if (IsKey(key, {0xff51, 0x1000012, 2424832, 65361})) return NavigationKey::kLeft;
  if (IsKey(key, {0xff53, 0x1000014, 2555904, 65363})) return NavigationKey::kRight;
  if (IsKey(key, {0xff52, 0x1000013, 2490368, 65362})) return NavigationKey::kUp;
  if (IsKey(key, {0xff54, 0x1000015, 2621440, 65364})) return NavigationKey::kDown;
  if (IsKey(key, {0xff50, 0x1000010, 2359296})) return NavigationKey::kHome;
  if (IsKey(key, {0xff57, 0x1000011, 2293760})) return NavigationKey::kEnd;
  return NavigationKey::kNone;
}
bool IsEnterKey(int key) { return IsKey(key, {10, 13, 0xff0d, 0xff8d, 0x1000004, 0x1000005}); }
bool IsEscapeKey(int key) { return IsKey(key, {27, 0xff1b, 0x1000000}); }
bool IsBackspaceKey(int key) { return IsKey(key, {8, 0xff08, 0x1000003}); }
bool IsDeleteKey(int key) { return IsKey(key, {0xffff, 0x1000007, 3014656, 127}); }
int KeyChar(int key) { return (key >= 0 && key < 256) ? std::tolower(key) : -1; }

GuiEventLog::GuiEventLog() : enabled_(std::getenv("SKJUMP_DIGITIZE_LOG") != nullptr) {}

void GuiEventLog::operator()(const std::string& text) {
  if (!enabled_) return;
  std::cerr << "digitize: event " << ++events_ << ": " << text << std::endl;
}

// ---- view ------------------------------------------------------------------------------------
ZoomView::ZoomView(cv::Size image, double scale) : image_(image) {
  scale_ = scale > 0 ? scale : std::min({2.0, 1280.0 / image.width, 960.0 / image.height});
  view_ = cv::Size(static_cast<int>(std::lround(image.width * scale_)), static_cast<int>(std::lround(image.height * scale_)));
}

bool ZoomView::Contains(const cv::Point& c) const { return c.x >= 0 && c.y >= 0 && c.x < view_.width && c.y < view_.height; }

Eigen::Vector2d ZoomView::ToImage(double x, double y) const {
  return {(x + 0.5) / scale() + origin_.x() - 0.5, (y + 0.5) / scale() + origin_.y() - 0.5};
}

cv::Point2d ZoomView::ToCanvas(const Eigen::Vector2d& p) const {
  return {(p.x() - origin_.x() + 0.5) * scale() - 0.5, (p.y() - origin_.y() + 0.5) * scale() - 0.5};
}

void ZoomView::ClampOrigin() {
  const double vw = view_.width / scale(), vh = view_.height / scale();
  origin_.x() = std::clamp(origin_.x(), 0.0, std::max(0.0, image_.width - vw));
  origin_.y() = std::clamp(origin_.y(), 0.0, std::max(0.0, image_.height - vh));
}

void ZoomView::Zoom(double factor, const cv::Point& cursor) {
  const double new_zoom = std::clamp(zoom_ * factor, 1.0, 16.0);
  const double cx = std::clamp(cursor.x, 0, view_.width - 1), cy = std::clamp(cursor.y, 0, view_.height - 1);
  const Eigen::Vector2d under = ToImage(cx, cy);  // keep the point under the cursor in place
  zoom_ = new_zoom;
  origin_ = under + Eigen::Vector2d(0.5, 0.5) - Eigen::Vector2d(cx + 0.5, cy + 0.5) / scale();
  ClampOrigin();
}

void ZoomView::Reset() {
  zoom_ = 1;
  origin_ = Eigen::Vector2d::Zero();
}

bool ZoomView::ZoomKey(int c, const cv::Point& cursor) {
  if (c == '+' || c == '=') Zoom(2, cursor);
  else if (c == '-') Zoom(0.5, cursor);
  else if (c == '0') Reset();
  else return false;
  return true;
}

void ZoomView::Render(const cv::Mat& image, cv::Mat& view) const {
  const double s = scale();
  const cv::Matx23d m(s, 0, (0.5 - origin_.x()) * s - 0.5, 0, s, (0.5 - origin_.y()) * s - 0.5);
  cv::Mat colour = image;
  if (image.channels() == 1) cv::cvtColor(image, colour, cv::COLOR_GRAY2BGR);
  cv::warpAffine(colour, view, m, view.size(), s >= 3 ? cv::INTER_NEAREST : cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

// ---- drawing ---------------------------------------------------------------------------------
cv::Point FixedPoint(const cv::Point2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16)));
}

void DrawMarker(cv::Mat& image, const cv::Point2d& c, const cv::Scalar& colour, int radius, int thickness) {
  cv::circle(image, FixedPoint(c), radius * 16, colour, thickness, cv::LINE_AA, 4);
  cv::line(image, FixedPoint(c - cv::Point2d(3, 0)), FixedPoint(c + cv::Point2d(3, 0)), colour, 1, cv::LINE_AA, 4);
  cv::line(image, FixedPoint(c - cv::Point2d(0, 3)), FixedPoint(c + cv::Point2d(0, 3)), colour, 1, cv::LINE_AA, 4);
}

void DrawMagnifier(cv::Mat& canvas, const cv::Point& corner, const cv::Mat& image, const Eigen::Vector2d* centre,
                   const std::vector<MagnifierMark>& marks) {
  const int size = kMagnifierSize;
  const cv::Rect frame(corner.x - 1, corner.y - 1, size + 2, size + 2);
  if (!centre) {
    cv::putText(canvas, "magnifier", cv::Point(corner.x, corner.y - 6), cv::FONT_HERSHEY_SIMPLEX, 0.42,
                cv::Scalar(160, 160, 160), 1, cv::LINE_AA);
    cv::rectangle(canvas, frame, cv::Scalar(120, 120, 120), 1);
    return;
  }
  cv::Mat box = canvas(cv::Rect(corner.x, corner.y, size, size));
  // Image point `centre` sits at the box's centre pixel; each image pixel is a z x z block.
  const double z = kMagnifierZoom, c0 = (size - 1) / 2.0;
  const cv::Matx23d m(z, 0, c0 - z * centre->x(), 0, z, c0 - z * centre->y());
  cv::Mat colour = image;
  if (image.channels() == 1) cv::cvtColor(image, colour, cv::COLOR_GRAY2BGR);
  cv::warpAffine(colour, box, m, box.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
  const cv::Point c(static_cast<int>(c0), static_cast<int>(c0));
  cv::line(box, c - cv::Point(12, 0), c + cv::Point(12, 0), cv::Scalar(0, 255, 255), 1);
  cv::line(box, c - cv::Point(0, 12), c + cv::Point(0, 12), cv::Scalar(0, 255, 255), 1);
  for (const auto& mark : marks) {
    if (!mark.point.allFinite()) continue;
    const cv::Point2d q((mark.point.x() - centre->x()) * z + c0, (mark.point.y() - centre->y()) * z + c0);
    cv::circle(box, FixedPoint(q), 4 * 16, mark.colour, 1, cv::LINE_AA, 4);
  }
  cv::rectangle(canvas, frame, cv::Scalar(200, 200, 200), 1);
}

void DrawHelpOverlay(cv::Mat& view, const std::vector<std::string>& lines) {
  const int h = 20 * static_cast<int>(lines.size()) + 20, w = std::min(view.cols - 20, 470);
  cv::Mat area = view(cv::Rect(10, 10, w, std::min(h, view.rows - 20)));
  cv::Mat shade(area.size(), area.type(), cv::Scalar(20, 20, 20));
  cv::addWeighted(area, 0.3, shade, 0.7, 0, area);
  int y = 30;
  for (const auto& line : lines) {
    cv::putText(view, line, cv::Point(20, y), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    y += 20;
  }
}

void PanelText::Line(const std::string& text, const cv::Scalar& colour, double size, int advance) {
  cv::putText(canvas_, text, cv::Point(x_, y_), cv::FONT_HERSHEY_SIMPLEX, size, colour, 1, cv::LINE_AA);
  y_ += advance;
}

// ---- window ----------------------------------------------------------------------------------
GuiWindow::GuiWindow(std::string name, MouseHandler on_mouse) : name_(std::move(name)), on_mouse_(std::move(on_mouse)) {
  cv::namedWindow(name_, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  cv::setMouseCallback(name_, &GuiWindow::Thunk, this);
}

GuiWindow::~GuiWindow() {
  try {
    cv::destroyWindow(name_);
    cv::waitKey(1);
  } catch (...) {  // a destructor must not throw; the window goes with the process anyway
  }
}

void GuiWindow::Show(const cv::Mat& canvas) { cv::imshow(name_, canvas); }
int GuiWindow::WaitKey(int ms) { return cv::waitKeyEx(ms); }
bool GuiWindow::Closed() const { return cv::getWindowProperty(name_, cv::WND_PROP_VISIBLE) < 1; }

void GuiWindow::Thunk(int event, int x, int y, int flags, void* self) {
  auto* window = static_cast<GuiWindow*>(self);
  if (window->on_mouse_) window->on_mouse_(event, x, y, flags);
}

}  // namespace skjump
