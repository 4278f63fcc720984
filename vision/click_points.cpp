#include "vision/click_points.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/image_window.h"

namespace skjump {
namespace {

constexpr int kPanelWidth = 320;

std::string PointText(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x(), p.y());
  return text;
}

// "ski_tip" -> "ski tip", as the prompt says it.
std::string Spoken(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

class ClickSession {
 public:
  explicit ClickSession(const ClickPointsRequest& request)
      : request_(request),
        frame_(std::clamp(request.start_frame, 0, request.frame_count - 1)),
        view_(request.frame(frame_).size(), request.scale) {}

  ClickedPoints Run() {
    GuiWindow window(request_.window_name, [this](int event, int x, int y, int flags) { OnMouse(event, x, y, flags); });
    window_ = &window;
    Redraw();
    window.WaitKey(1);
    log_("ready frame " + std::to_string(frame_) + " " + ViewText() + "; " + Prompt());
    while (true) {
      const int key = window.WaitKey(15);
      if (key != -1) {
        if (IsEscapeKey(key)) Cancel("Esc");
        if (IsEnterKey(key) && Complete()) {
          std::string text = "accepted frame " + std::to_string(frame_) + ":";
          for (size_t i = 0; i < placed_.size(); ++i) {
            if (request_.polylines && i > 0 && line_of_[i] != line_of_[i - 1]) text += " |";
            text += " " + PointText(placed_[i]);
          }
          log_(text);
          return {frame_, placed_, request_.polylines ? line_of_ : std::vector<int>()};
        }
        HandleKey(key);
        std::string of = "/" + std::to_string(request_.names.size());
        if (request_.polylines) of = " line " + std::to_string(line_ + 1);
        log_("key " + std::to_string(key) + " frame " + std::to_string(frame_) + " placed " + std::to_string(placed_.size()) + of + " " +
             ViewText() + "; " + Prompt());
        dirty_ = true;
      }
      if (dirty_) Redraw();
      if (window.Closed()) Cancel("window closed");
    }
  }

 private:
  struct Step {
    int frame;
    std::vector<Eigen::Vector2d> placed;
    std::vector<int> line_of;
    int line;
  };

  [[noreturn]] void Cancel(const std::string& why) {
    log_("cancelled (" + why + ")");
    throw DigitizingCancelled();
  }

  // Polylines: points on the current line.
  int OnLine() const { return static_cast<int>(std::count(line_of_.begin(), line_of_.end(), line_)); }
  std::string LineName(int line) const { return request_.names.front() + " " + std::to_string(line + 1); }
  bool Complete() const {
    if (!request_.polylines) return placed_.size() == request_.names.size();
    return !placed_.empty() && (OnLine() == 0 || OnLine() >= request_.min_line_points);
  }
  std::string Prompt() const {
    if (request_.polylines)
      return "click along " + LineName(line_) + " (" + std::to_string(OnLine()) + " points)" +
             (Complete() ? ": n next line, Enter accepts" : "");
    return Complete() ? "all placed: Enter accepts" : "click the " + Spoken(request_.names[placed_.size()]);
  }
  // n: the current line is done, the next clicks start a new one.
  void NextLine() {
    if (OnLine() < request_.min_line_points)
      return Status(LineName(line_) + " needs " + std::to_string(request_.min_line_points - OnLine()) + " more point(s)");
    Remember();
    ++line_;
    Status("next: " + LineName(line_));
  }
  void Status(const std::string& text) {
    status_ = text;
    dirty_ = true;
  }
  // The view's mapping, for scripts: canvas X = (u - origin_u + 0.5) * scale - 0.5.
  std::string ViewText() const {
    char text[96];
    std::snprintf(text, sizeof text, "view scale %.6g origin %.6f,%.6f", view_.scale(), view_.origin().x(), view_.origin().y());
    return text;
  }
  void Remember() { undo_.push_back({frame_, placed_, line_of_, line_}); }

  void GoTo(int frame) {
    frame = std::clamp(frame, 0, request_.frame_count - 1);
    if (frame == frame_) return;
    Remember();
    frame_ = frame;
    if (!placed_.empty()) Status("frame changed: points cleared (u undoes)");
    placed_.clear();
    line_of_.clear();
    line_ = 0;
  }

  void HandleKey(int key) {
    const NavigationKey nav = Navigation(key);
    const int c = KeyChar(key);
    if (IsEnterKey(key)) {
      Status(request_.polylines ? LineName(line_) + " needs " + std::to_string(request_.min_line_points) + " points before Enter"
                                : std::to_string(request_.names.size() - placed_.size()) + " more to click before Enter");
    } else if (request_.polylines && c == 'n') {
      NextLine();
    } else if (IsBackspaceKey(key) || IsDeleteKey(key) || c == 'u') {
      if (undo_.empty()) return Status("nothing to undo");
      frame_ = undo_.back().frame;
      placed_ = undo_.back().placed;
      line_of_ = undo_.back().line_of;
      line_ = undo_.back().line;
      undo_.pop_back();
      Status("undone");
    } else if (request_.frame_count > 1 && (c == 'd' || nav == NavigationKey::kRight)) {
      GoTo(frame_ + 1);
    } else if (request_.frame_count > 1 && (c == 'a' || nav == NavigationKey::kLeft)) {
      GoTo(frame_ - 1);
    } else if (request_.frame_count > 1 && (c == 'e' || nav == NavigationKey::kUp)) {
      GoTo(frame_ + 10);
    } else if (request_.frame_count > 1 && (c == 'q' || nav == NavigationKey::kDown)) {
      GoTo(frame_ - 10);
    } else {
      view_.ZoomKey(c, cursor_);
    }
  }

  void OnMouse(int event, int x, int y, int) {
    cursor_ = cv::Point(x, y);
    dirty_ = true;
    if (event == cv::EVENT_MOUSEMOVE) {
      log_("move " + std::to_string(x) + "," + std::to_string(y));
    } else if (event == cv::EVENT_LBUTTONDOWN) {
      std::string what = "outside the image";
      if (view_.Contains(cursor_)) {
        const Eigen::Vector2d p = view_.ToImage(x, y);
        if (request_.polylines) {
          Remember();
          placed_.push_back(p);
          line_of_.push_back(line_);
          what = LineName(line_) + " point " + std::to_string(OnLine()) + " " + PointText(p);
          Status("placed " + what);
        } else if (!Complete() || (request_.click_moves_last && placed_.size() == 1)) {
          Remember();
          if (Complete()) placed_.pop_back();
          what = request_.names[placed_.size()];
          placed_.push_back(p);
          Status("placed " + Spoken(what) + " at " + PointText(p));
          what += " " + PointText(p);
        } else {
          what = "refused (all placed)";
          Status("all placed: Enter accepts, u undoes");
        }
      }
      log_("click " + std::to_string(x) + "," + std::to_string(y) + " -> " + what + " frame " + std::to_string(frame_) + "; " +
           Prompt());
    }
  }

  // ---- drawing -----------------------------------------------------------------------------
  void Redraw() {
    dirty_ = false;
    const cv::Mat& image = request_.frame(frame_);
    const cv::Size v = view_.view_size();
    canvas_.create(std::max(v.height, 660), v.width + kPanelWidth, CV_8UC3);
    canvas_.setTo(cv::Scalar(40, 40, 40));
    cv::Mat view = canvas_(cv::Rect(0, 0, v.width, v.height));
    view_.Render(image, view);
    for (size_t i = 0; i < placed_.size(); ++i) {
      const int colour = request_.polylines ? line_of_[i] : static_cast<int>(i);
      const cv::Point2d c = view_.ToCanvas(placed_[i]);
      DrawMarker(view, c, LandmarkColour(colour), 6, 1);
      const bool first_of_line = request_.polylines && (i == 0 || line_of_[i] != line_of_[i - 1]);
      if (request_.polylines && !first_of_line)
        cv::line(view, view_.ToCanvas(placed_[i - 1]), c, LandmarkColour(colour), 1, cv::LINE_AA);
      if (!request_.polylines || first_of_line)
        cv::putText(view, request_.polylines ? LineName(line_of_[i]) : Spoken(request_.names[i]), cv::Point(int(c.x) + 8, int(c.y) - 6),
                    cv::FONT_HERSHEY_SIMPLEX, 0.4, LandmarkColour(colour), 1, cv::LINE_AA);
    }
    DrawPanel(image);
    window_->Show(canvas_);
  }

  void DrawPanel(const cv::Mat& image) {
    const int x0 = view_.view_size().width;
    PanelText text(canvas_, x0 + 10, 24);
    char line[128];
    text.Line(request_.title, cv::Scalar(255, 255, 255), 0.6);
    if (request_.frame_count > 1)
      std::snprintf(line, sizeof line, "frame %d / %d   zoom %gx", frame_, request_.frame_count - 1, view_.zoom());
    else
      std::snprintf(line, sizeof line, "image %d x %d px   zoom %gx", image.cols, image.rows, view_.zoom());
    text.Line(line, cv::Scalar(200, 200, 200), 0.45);
    for (const auto& note : request_.notes) text.Line(note.substr(0, 46), cv::Scalar(170, 170, 170), 0.4);
    text.Skip(8);
    text.Line(Prompt(), cv::Scalar(80, 255, 255), 0.65);
    text.Skip(4);
    for (size_t i = 0; request_.polylines && i <= static_cast<size_t>(line_); ++i) {
      std::snprintf(line, sizeof line, "%s %-9s %d points", static_cast<int>(i) == line_ ? ">" : " ", LineName(static_cast<int>(i)).c_str(),
                    static_cast<int>(std::count(line_of_.begin(), line_of_.end(), static_cast<int>(i))));
      text.Line(line, LandmarkColour(static_cast<int>(i)), 0.48);
    }
    for (size_t i = 0; !request_.polylines && i < request_.names.size(); ++i) {
      const bool next = i == placed_.size();
      const std::string where = i < placed_.size() ? PointText(placed_[i]) : "-";
      std::snprintf(line, sizeof line, "%s %zu %-9s %s", next ? ">" : " ", i + 1, request_.names[i].c_str(), where.c_str());
      if (next) cv::rectangle(canvas_, cv::Rect(x0 + 4, text.y() - 16, kPanelWidth - 8, 22), cv::Scalar(90, 90, 90), cv::FILLED);
      text.Line(line, LandmarkColour(static_cast<int>(i)), 0.48);
    }
    const Eigen::Vector2d under = view_.ToImage(cursor_.x, cursor_.y);
    const bool on_image = view_.Contains(cursor_);
    if (on_image) std::snprintf(line, sizeof line, "cursor u %.2f  v %.2f", under.x(), under.y());
    text.Line(on_image ? line : "", cv::Scalar(200, 200, 200), 0.45);
    text.Line(status_.substr(0, 44), cv::Scalar(120, 255, 120), 0.42);
    for (const auto& help : ClickPointsKeyHelp(request_.frame_count > 1, request_.polylines)) text.Line(help, cv::Scalar(160, 160, 160), 0.38, 17);
    std::vector<MagnifierMark> marks;
    for (size_t i = 0; i < placed_.size(); ++i)
      marks.push_back({placed_[i], LandmarkColour(request_.polylines ? line_of_[i] : static_cast<int>(i))});
    const cv::Point corner(x0 + (kPanelWidth - kMagnifierSize) / 2, canvas_.rows - kMagnifierSize - 12);
    DrawMagnifier(canvas_, corner, image, on_image ? &under : nullptr, marks);
  }

  const ClickPointsRequest& request_;
  int frame_;
  ZoomView view_;
  GuiEventLog log_;
  GuiWindow* window_ = nullptr;
  std::vector<Eigen::Vector2d> placed_;
  std::vector<int> line_of_;  // polylines: each placed point's line
  int line_ = 0;              // polylines: the line being clicked
  std::vector<Step> undo_;
  cv::Point cursor_{-1, -1};
  std::string status_;
  bool dirty_ = true;
  cv::Mat canvas_;
};

}  // namespace

std::vector<std::string> ClickPointsKeyHelp(bool frames, bool polylines) {
  std::vector<std::string> lines = {polylines ? "left click  add a point to the line" : "left click  place the point prompted",
                                    "Backspace/u undo the last step",
                                    polylines ? "Enter       accept (3+ points per line)" : "Enter       accept (all points placed)",
                                    "+ - 0       zoom at the cursor / reset"};
  if (polylines) lines.insert(lines.begin() + 1, "n           end this line, start the next");
  if (frames) lines.push_back("d a / e q   1 / 10 frames on / back");
  lines.push_back("Esc         cancel (nothing is written)");
  return lines;
}

ClickedPoints ClickPoints(const ClickPointsRequest& request) {
  if (request.names.empty() || !request.frame || request.frame_count < 1)
    throw std::invalid_argument("ClickPoints: no points, frames or frame source");
  ClickSession session(request);
  return session.Run();
}

}  // namespace skjump
