#pragma once
// Pieces shared by the GUI tools (the landmark digitiser, the seed digitiser and the point
// picker): the zoomable view of an image, the magnifier, the window with its mouse callback,
// the key codes of OpenCV's backends, the side panel's text and the event acknowledgements
// that let a script drive a window without sleeping.
//
// Coordinates: the view maps image pixel centres (integers) to canvas pixel centres by
// X = (u - origin_u + 0.5) * S - 0.5 with S = display scale x zoom; clicks are mapped back by
// the inverse, so a click lands on the sub-pixel point under the mouse (1/S px steps).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace skjump {

// BGR colour of landmark `index` (kLandmarkNames order).
const cv::Scalar& LandmarkColour(int index);

// Throws UsageError(message) when there is no display to open a window on (neither DISPLAY
// nor WAYLAND_DISPLAY is set).
void RequireDisplay(const std::string& message);

// ---- keys (cv::waitKeyEx codes of the GTK, Qt and Win32 backends) ----------------------------
enum class NavigationKey { kNone, kLeft, kRight, kUp, kDown, kHome, kEnd };
NavigationKey Navigation(int key);
bool IsEnterKey(int key);
bool IsEscapeKey(int key);
bool IsBackspaceKey(int key);
bool IsDeleteKey(int key);
// The key as a lower-case ASCII character, or -1.
int KeyChar(int key);

// With SKJUMP_DIGITIZE_LOG set, every handled event is acknowledged on stderr as
// "digitize: event N: TEXT", after its work is done, so a script driving the window can send
// one event, wait for its acknowledgement and send the next (OpenCV's Qt key queue can lose
// keys typed ahead while the program is busy).
class GuiEventLog {
 public:
  GuiEventLog();
  void operator()(const std::string& text);
  bool enabled() const { return enabled_; }

 private:
  bool enabled_ = false;
  long events_ = 0;
};

// The view of an image in a canvas area of view_size(): display scale (fit) times a zoom
// around the cursor, panned so that the image fills the view where it can.
class ZoomView {
 public:
  // `scale` 0 fits the image into about 1280 x 960 (at most 2x).
  ZoomView(cv::Size image, double scale);

  cv::Size view_size() const { return view_; }
  double scale() const { return scale_ * zoom_; }
  double zoom() const { return zoom_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  bool Contains(const cv::Point& canvas) const;
  Eigen::Vector2d ToImage(double x, double y) const;
  cv::Point2d ToCanvas(const Eigen::Vector2d& image_point) const;
  // Multiplies the zoom (1x to 16x), keeping the image point under `cursor` in place.
  void Zoom(double factor, const cv::Point& cursor);
  void Reset();
  // The zoom keys (KeyChar codes): + or = zooms in 2x, - out, 0 resets. False for other keys.
  bool ZoomKey(int c, const cv::Point& cursor);
  // Draws `image` as the view shows it into `view` (of view_size()).
  void Render(const cv::Mat& image, cv::Mat& view) const;

 private:
  void ClampOrigin();

  cv::Size image_, view_;
  double scale_ = 1, zoom_ = 1;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // image point at the view's top-left corner
};

// A point with 4 fractional bits, for OpenCV's sub-pixel drawing (shift = 4).
cv::Point FixedPoint(const cv::Point2d& p);
// A cross-hair marker with a circle at canvas point `c` (sub-pixel).
void DrawMarker(cv::Mat& image, const cv::Point2d& c, const cv::Scalar& colour, int radius, int thickness);

// The magnifier: kMagnifierSource image px around a point, kMagnifierZoom canvas px each, with a
// cross-hair at the exact (sub-pixel) point and circles on the given marks.
inline constexpr int kMagnifierSource = 25;
inline constexpr int kMagnifierZoom = 7;
inline constexpr int kMagnifierSize = kMagnifierSource * kMagnifierZoom;
struct MagnifierMark {
  Eigen::Vector2d point;
  cv::Scalar colour;
};
// Draws the magnifier with its top-left corner at `corner` of `canvas`; without a centre (the
// cursor is off the image) an empty labelled box.
void DrawMagnifier(cv::Mat& canvas, const cv::Point& corner, const cv::Mat& image, const Eigen::Vector2d* centre,
                   const std::vector<MagnifierMark>& marks);

// A help box of `lines` over the top-left of `view` (the view darkened behind white text).
void DrawHelpOverlay(cv::Mat& view, const std::vector<std::string>& lines);

// Lines of text down the side panel, starting at (x, y).
class PanelText {
 public:
  PanelText(cv::Mat& canvas, int x, int y) : canvas_(canvas), x_(x), y_(y) {}
  // Writes a line and moves down by `advance` px.
  void Line(const std::string& text, const cv::Scalar& colour = cv::Scalar(230, 230, 230), double size = 0.5,
            int advance = 22);
  void Skip(int pixels) { y_ += pixels; }
  int y() const { return y_; }

 private:
  cv::Mat& canvas_;
  int x_, y_;
};

// An OpenCV window (autosized, no toolbar) with a mouse callback; destroyed with the object.
class GuiWindow {
 public:
  using MouseHandler = std::function<void(int event, int x, int y, int flags)>;
  GuiWindow(std::string name, MouseHandler on_mouse);
  ~GuiWindow();
  GuiWindow(const GuiWindow&) = delete;
  GuiWindow& operator=(const GuiWindow&) = delete;

  void Show(const cv::Mat& canvas);
  // cv::waitKeyEx: the key pressed within `ms` (mouse events are delivered meanwhile), or -1.
  int WaitKey(int ms);
  // The user closed the window.
  bool Closed() const;

 private:
  static void Thunk(int event, int x, int y, int flags, void* self);
  std::string name_;
  MouseHandler on_mouse_;
};

}  // namespace skjump
