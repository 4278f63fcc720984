#include "vision/digitizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <iostream>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/json_file.h"
#include "core/landmarks.h"
#include "core/output_files.h"
#include "vision/landmark_tracker.h"
#include "vision/video_reader.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

const double kNaN = std::nan("");
constexpr int kPanelWidth = 300;
constexpr int kMagnifierSource = 25;  // image px shown in the magnifier
constexpr int kMagnifierZoom = 7;

// BGR colour per landmark (kLandmarkNames order).
const std::array<cv::Scalar, 7> kColours = {cv::Scalar(255, 80, 80),  cv::Scalar(80, 220, 80),  cv::Scalar(60, 160, 255),
                                            cv::Scalar(255, 80, 255), cv::Scalar(40, 230, 230), cv::Scalar(255, 255, 80),
                                            cv::Scalar(150, 150, 255)};

// Set by SIGTERM / SIGINT: the loop ends and the work is flushed as on Esc.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void RequestStop(int) { g_stop_requested = 1; }

bool IsKey(int key, std::initializer_list<int> codes) {
  return std::find(codes.begin(), codes.end(), key) != codes.end();
}

struct Snapshot {
  std::vector<std::vector<Eigen::Vector2d>> points;
  std::vector<std::vector<double>> quality;
  std::vector<std::vector<char>> manual;
};

class Digitizer {
 public:
  explicit Digitizer(const DigitizerOptions& options)
      : options_(options), reader_(options.video, options.fps, VideoReader::Pixels::kColor, size_t(2) << 30) {
    autosave_ = options.out.string() + ".autosave.csv";
    session_ = options.out.string() + ".session.json";
    log_ = std::getenv("SKJUMP_DIGITIZE_LOG") != nullptr;
    std::cerr << "digitize: reading " << options.video.string() << " ...\n";
    frame_count_ = reader_.CountFrames();
    for (const auto& issue : reader_.issues())
      std::cerr << "digitize: warning: " << options.video.string() << ": " << issue.detail << "\n";
    const int w = reader_.info().width, h = reader_.info().height;
    scale_ = options.scale > 0 ? options.scale : std::min({2.0, 1280.0 / w, 960.0 / h});
    view_w_ = static_cast<int>(std::lround(w * scale_));
    view_h_ = static_cast<int>(std::lround(h * scale_));
    std::vector<int> frames(frame_count_);
    for (int i = 0; i < frame_count_; ++i) frames[i] = i;
    data_ = LandmarkSeries::Empty({kLandmarkNames.begin(), kLandmarkNames.end()}, frames, LandmarkUnit::kPixels);
    manual_.assign(7, std::vector<char>(frame_count_, 0));
    LoadStart();
  }

  void Run() {
    g_stop_requested = 0;
    auto previous_term = std::signal(SIGTERM, RequestStop);
    auto previous_int = std::signal(SIGINT, RequestStop);
    cv::namedWindow(options_.window_name, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
    cv::setMouseCallback(options_.window_name, &Digitizer::MouseThunk, this);
    Redraw();
    cv::waitKey(1);
    Log("ready frame " + std::to_string(frame_) + " landmark " + data_.names[selected_]);
    bool running = true;
    std::string why = "Esc";
    while (running) {
      const int key = cv::waitKeyEx(15);
      if (key != -1) {
        running = HandleKey(key);
        dirty_ = true;
        Log("key " + std::to_string(key) + " frame " + std::to_string(frame_) + " landmark " + data_.names[selected_] +
            " zoom " + std::to_string(zoom_));
      }
      if (dirty_) Redraw();
      if (g_stop_requested) {
        running = false;
        why = "signal";
      } else if (running && cv::getWindowProperty(options_.window_name, cv::WND_PROP_VISIBLE) < 1) {
        running = false;
        why = "window closed";
      }
    }
    // Whatever ended the session, the points and the place the user stopped at are on disk
    // before the window goes (a drag in progress is kept where it was).
    dragging_ = -1;
    Autosave();
    Log("quit (" + why + "), autosaved " + std::to_string(PointCount()) + " points, frame " + std::to_string(frame_));
    cv::destroyWindow(options_.window_name);
    cv::waitKey(1);
    std::signal(SIGTERM, previous_term);
    std::signal(SIGINT, previous_int);
  }

 private:
  // With SKJUMP_DIGITIZE_LOG set, every handled event is acknowledged on stderr with a
  // running number, so a script driving the window can wait for each one instead of sleeping.
  void Log(const std::string& text) {
    if (!log_) return;
    std::cerr << "digitize: event " << ++events_ << ": " << text << std::endl;
  }

  int PointCount() const {
    int n = 0;
    for (int l = 0; l < 7; ++l)
      for (int f = 0; f < frame_count_; ++f) n += data_.points[l][f].allFinite();
    return n;
  }

  // ---- coordinates -------------------------------------------------------------------------
  double S() const { return scale_ * zoom_; }
  Eigen::Vector2d ToImage(double x, double y) const {
    return {(x + 0.5) / S() + origin_.x() - 0.5, (y + 0.5) / S() + origin_.y() - 0.5};
  }
  cv::Point2d ToCanvas(const Eigen::Vector2d& p) const {
    return {(p.x() - origin_.x() + 0.5) * S() - 0.5, (p.y() - origin_.y() + 0.5) * S() - 0.5};
  }
  static cv::Point Fixed(const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16)));
  }
  void ClampOrigin() {
    const double w = reader_.info().width, h = reader_.info().height;
    const double vw = view_w_ / S(), vh = view_h_ / S();
    origin_.x() = std::clamp(origin_.x(), 0.0, std::max(0.0, w - vw));
    origin_.y() = std::clamp(origin_.y(), 0.0, std::max(0.0, h - vh));
  }
  void Zoom(double factor) {
    const double new_zoom = std::clamp(zoom_ * factor, 1.0, 16.0);
    const double cx = std::clamp(cursor_.x, 0, view_w_ - 1), cy = std::clamp(cursor_.y, 0, view_h_ - 1);
    const Eigen::Vector2d under = ToImage(cx, cy);  // keep the point under the cursor in place
    zoom_ = new_zoom;
    origin_ = under + Eigen::Vector2d(0.5, 0.5) - Eigen::Vector2d(cx + 0.5, cy + 0.5) / S();
    ClampOrigin();
  }

  // ---- data --------------------------------------------------------------------------------
  void LoadStart() {
    std::error_code ec;
    if (fs::exists(session_, ec) && fs::exists(autosave_, ec)) {
      const Json session = ReadJsonFile(session_);
      const std::string video = session.value("video", "");
      if (!video.empty() && fs::path(video).filename() != options_.video.filename())
        throw InputError(session_.string(), "video", "this session belongs to " + video,
                         "choose another --out, or remove the session files");
      LoadPoints(autosave_, false);
      if (session.contains("manual"))
        for (const auto& entry : session["manual"]) {
          const int l = entry.at(0).get<int>(), f = entry.at(1).get<int>();
          if (l >= 0 && l < 7 && f >= 0 && f < frame_count_) manual_[l][f] = 1;
        }
      frame_ = std::clamp(session.value("frame", 0), 0, frame_count_ - 1);
      const std::string landmark = session.value("landmark", "shoulder");
      selected_ = std::max(0, data_.IndexOf(landmark));
      Status("resumed the session at frame " + std::to_string(frame_));
      std::cerr << "digitize: resuming at frame " << frame_ << " (" << landmark << ")\n";
      return;
    }
    if (!options_.landmarks.empty()) {
      LoadPoints(options_.landmarks, true);
      Status("loaded " + options_.landmarks.string());
    } else if (fs::exists(options_.out, ec) && !options_.force) {
      throw InputError(options_.out.string(), "", "already exists",
                       "pass --landmarks " + options_.out.string() + " to edit it, or --force to start afresh");
    }
  }

  void LoadPoints(const fs::path& path, bool mark_manual) {
    const LandmarkSeries series = ReadLandmarkCsv(path.string(), LandmarkUnit::kPixels);
    for (size_t r = 0; r < series.rows(); ++r) {
      const int f = series.frames[r];
      if (f < 0 || f >= frame_count_) continue;
      for (size_t i = 0; i < series.names.size(); ++i) {
        const int l = data_.IndexOf(series.names[i]);
        if (l < 0 || !series.points[i][r].allFinite()) continue;
        data_.points[l][f] = series.points[i][r];
        data_.quality[l][f] = series.quality[i][r];
        if (mark_manual) manual_[l][f] = std::isnan(series.quality[i][r]) || series.quality[i][r] >= 1;
      }
    }
  }

  std::string CsvText() const {
    // Only frames with at least one point.
    std::vector<int> rows;
    for (int f = 0; f < frame_count_; ++f)
      for (int l = 0; l < 7; ++l)
        if (data_.points[l][f].allFinite()) {
          rows.push_back(f);
          break;
        }
    LandmarkSeries out = LandmarkSeries::Empty(data_.names, {}, LandmarkUnit::kPixels);
    out.frames = rows;
    out.points.assign(7, {});
    out.quality.assign(7, {});
    for (int l = 0; l < 7; ++l)
      for (int f : rows) {
        out.points[l].push_back(data_.points[l][f]);
        out.quality[l].push_back(data_.quality[l][f]);
      }
    return LandmarkCsvText(out);
  }

  void WriteSession() {
    Json manual = Json::array();
    for (int l = 0; l < 7; ++l)
      for (int f = 0; f < frame_count_; ++f)
        if (manual_[l][f]) manual.push_back({l, f});
    const Json session = {{"video", fs::absolute(options_.video).string()}, {"frame", frame_},
                          {"landmark", data_.names[selected_]}, {"out", options_.out.string()}, {"manual", manual}};
    try {
      WriteFileAtomically(session_, DumpJson(session), true);
    } catch (const std::exception& e) {
      std::cerr << "digitize: warning: could not write " << session_ << ": " << e.what() << "\n";
    }
  }

  void Autosave() {
    try {
      WriteFileAtomically(autosave_, CsvText(), true);
    } catch (const std::exception& e) {
      std::cerr << "digitize: warning: autosave failed: " << e.what() << "\n";
    }
    WriteSession();
  }

  void Save() {
    WriteFileAtomically(options_.out, CsvText(), true);
    Autosave();
    Status("saved " + options_.out.string());
    std::cerr << "digitize: saved " << options_.out.string() << "\n";
  }

  void PushUndo() {
    undo_.push_back({data_.points, data_.quality, manual_});
    if (undo_.size() > 200) undo_.pop_front();
  }

  void Undo() {
    if (undo_.empty()) {
      Status("nothing to undo");
      return;
    }
    data_.points = undo_.back().points;
    data_.quality = undo_.back().quality;
    manual_ = undo_.back().manual;
    undo_.pop_back();
    Autosave();
    Status("undone");
  }

  void Place(int landmark, const Eigen::Vector2d& p) {
    data_.points[landmark][frame_] = p;
    data_.quality[landmark][frame_] = 1;
    manual_[landmark][frame_] = 1;
  }

  void Delete(int landmark) {
    if (!data_.points[landmark][frame_].allFinite()) return;
    PushUndo();
    data_.points[landmark][frame_] = Eigen::Vector2d(kNaN, kNaN);
    data_.quality[landmark][frame_] = kNaN;
    manual_[landmark][frame_] = 0;
    Autosave();
    Status("deleted " + data_.names[landmark] + " in frame " + std::to_string(frame_));
  }

  int Nearest(double x, double y, double within) const {
    int best = -1;
    double best_d = within;
    for (int l = 0; l < 7; ++l) {
      const Eigen::Vector2d p = data_.points[l][frame_];
      if (!p.allFinite()) continue;
      const cv::Point2d c = ToCanvas(p);
      const double d = std::hypot(c.x - x, c.y - y);
      if (d <= best_d) {
        best_d = d;
        best = l;
      }
    }
    return best;
  }

  void Track(int direction) {
    std::vector<std::string> names;
    std::vector<Eigen::Vector2d> seeds;
    for (int l = 0; l < 7; ++l)
      if (data_.points[l][frame_].allFinite()) {
        names.push_back(data_.names[l]);
        seeds.push_back(data_.points[l][frame_]);
      }
    if (names.empty()) {
      Status("no points in this frame to track from");
      return;
    }
    if ((direction > 0 && frame_ == frame_count_ - 1) || (direction < 0 && frame_ == 0)) {
      Status("no frames to track into");
      return;
    }
    Status(std::string("tracking ") + (direction > 0 ? "forward" : "backward") + " ...");
    Redraw();
    cv::waitKey(1);
    PushUndo();
    TrackerOptions options;
    options.direction = direction > 0 ? TrackDirection::kForward : TrackDirection::kBackward;
    options.first_frame = direction > 0 ? frame_ : 0;
    options.last_frame = direction > 0 ? frame_count_ - 1 : frame_;
    const FrameSource source = [this](int n) -> const cv::Mat& { return reader_.Frame(n); };
    const TrackResult result = TrackLandmarks(source, frame_count_, frame_, names, seeds, options);
    int written = 0;
    for (size_t r = 0; r < result.series.rows(); ++r) {
      const int f = result.series.frames[r];
      if (f == frame_) continue;
      for (size_t i = 0; i < result.series.names.size(); ++i) {
        const int l = data_.IndexOf(result.series.names[i]);
        if (manual_[l][f]) continue;  // the user's own points stay
        data_.points[l][f] = result.series.points[i][r];
        data_.quality[l][f] = result.series.points[i][r].allFinite() ? result.series.quality[i][r] : kNaN;
        ++written;
      }
    }
    Autosave();
    int flagged = 0;
    for (const auto& p : result.points) flagged += p.frames_flagged + p.frames_lost;
    Status("tracked " + std::to_string(result.series.rows() - 1) + " frames (" + std::to_string(flagged) + " flagged/lost)");
  }

  void Status(const std::string& text) {
    status_ = text;
    dirty_ = true;
  }

  void GoTo(int frame) {
    frame_ = std::clamp(frame, 0, frame_count_ - 1);
    WriteSession();
  }

  // ---- input -------------------------------------------------------------------------------
  bool HandleKey(int key) {
    // Arrow, Home and End codes of the GTK and Win32 backends; OpenCV's Qt window keeps the
    // arrows for itself, hence the letter keys in the help.
    const bool left = IsKey(key, {0xff51, 0x1000012, 2424832, 65361});
    const bool right = IsKey(key, {0xff53, 0x1000014, 2555904, 65363});
    const bool up = IsKey(key, {0xff52, 0x1000013, 2490368, 65362});
    const bool down = IsKey(key, {0xff54, 0x1000015, 2621440, 65364});
    const bool home = IsKey(key, {0xff50, 0x1000010, 2359296});
    const bool end = IsKey(key, {0xff57, 0x1000011, 2293760});
    const bool del = IsKey(key, {0xffff, 0x1000007, 3014656, 127});
    const bool enter = IsKey(key, {10, 13, 0xff0d, 0xff8d, 0x1000004, 0x1000005});
    const bool escape = IsKey(key, {27, 0xff1b, 0x1000000});
    const int c = (key >= 0 && key < 256) ? std::tolower(key) : -1;
    if (jumping_) {
      if (c >= '0' && c <= '9') {
        jump_text_ += static_cast<char>(c);
      } else if (IsKey(key, {8, 0xff08, 0x1000003})) {
        if (!jump_text_.empty()) jump_text_.pop_back();
      } else if (enter) {
        if (!jump_text_.empty()) GoTo(std::stoi(jump_text_));
        jumping_ = false;
      } else if (escape) {
        jumping_ = false;
      }
      return true;
    }
    if (escape) return false;
    if (right || c == 'd') GoTo(frame_ + 1);
    else if (left || c == 'a') GoTo(frame_ - 1);
    else if (up || c == 'e') GoTo(frame_ + 10);
    else if (down || c == 'q') GoTo(frame_ - 10);
    else if (home || c == '[') GoTo(0);
    else if (end || c == ']') GoTo(frame_count_ - 1);
    else if (c == 'g') {
      jumping_ = true;
      jump_text_.clear();
    } else if (c == 'n') {
      for (int f = frame_ + 1; f < frame_count_; ++f)
        if (!data_.points[selected_][f].allFinite()) {
          GoTo(f);
          break;
        }
    } else if (c >= '1' && c <= '7') {
      selected_ = c - '1';
      Status("landmark " + std::to_string(selected_ + 1) + ": " + data_.names[selected_]);
      WriteSession();
    } else if (c == 'x' || del) {
      Delete(selected_);
    } else if (c == 'u') {
      Undo();
    } else if (c == 's') {
      Save();
    } else if (c == 'f') {
      Track(+1);
    } else if (c == 'b') {
      Track(-1);
    } else if (c == 't') {
      trajectories_ = !trajectories_;
    } else if (c == 'h') {
      help_ = !help_;
      Log(std::string("help ") + (help_ ? "shown" : "hidden"));
    } else if (c == '+' || c == '=') {
      Zoom(2);
    } else if (c == '-') {
      Zoom(0.5);
    } else if (c == '0') {
      zoom_ = 1;
      origin_ = Eigen::Vector2d::Zero();
    } else if (c == 'p') {
      const std::string path = options_.out.string() + ".screenshot-" + std::to_string(frame_) + ".png";
      cv::imwrite(path, canvas_);
      Status("screenshot " + path);
      std::cerr << "digitize: screenshot " << path << "\n";
    }
    return true;
  }

  static void MouseThunk(int event, int x, int y, int flags, void* self) {
    static_cast<Digitizer*>(self)->OnMouse(event, x, y, flags);
  }

  void OnMouse(int event, int x, int y, int) {
    cursor_ = cv::Point(x, y);
    dirty_ = true;
    const bool in_view = x >= 0 && y >= 0 && x < view_w_ && y < view_h_;
    if (event == cv::EVENT_LBUTTONDOWN) {
      if (!in_view) {
        // The landmark list in the panel selects.
        const int row = (y - list_top_) / 24;
        if (x >= view_w_ && row >= 0 && row < 7) {
          selected_ = row;
          WriteSession();
        }
        Log("click " + std::to_string(x) + "," + std::to_string(y) + " panel landmark " + data_.names[selected_]);
        return;
      }
      const Eigen::Vector2d p = ToImage(x, y);
      PushUndo();
      const int near = Nearest(x, y, 8);
      if (near >= 0) {
        dragging_ = near;
        selected_ = near;
      } else {
        Place(selected_, p);
        Autosave();
        Status("placed " + data_.names[selected_] + " at " + Text(p));
      }
      Log("click " + std::to_string(x) + "," + std::to_string(y) + " -> " + Text(p) + " frame " + std::to_string(frame_));
    } else if (event == cv::EVENT_MOUSEMOVE) {
      if (dragging_ >= 0 && in_view) Place(dragging_, ToImage(x, y));
      Log("move " + std::to_string(x) + "," + std::to_string(y));
    } else if (event == cv::EVENT_LBUTTONUP && dragging_ >= 0) {
      if (in_view) Place(dragging_, ToImage(x, y));
      Autosave();
      Status("moved " + data_.names[dragging_] + " to " + Text(data_.points[dragging_][frame_]));
      Log("drop " + std::to_string(x) + "," + std::to_string(y) + " -> " + Text(data_.points[dragging_][frame_]));
      dragging_ = -1;
    } else if (event == cv::EVENT_RBUTTONDOWN && in_view) {
      const int near = Nearest(x, y, 10);
      if (near >= 0) Delete(near);
      Log("right click " + std::to_string(x) + "," + std::to_string(y) + (near >= 0 ? " deleted " + data_.names[near] : " nothing"));
    }
  }

  static std::string Text(const Eigen::Vector2d& p) {
    char text[64];
    std::snprintf(text, sizeof text, "(%.2f, %.2f)", p.x(), p.y());
    return text;
  }

  // ---- drawing -----------------------------------------------------------------------------
  void Redraw() {
    dirty_ = false;
    const cv::Mat& frame = reader_.Frame(frame_);
    const int height = std::max(view_h_, 640);
    canvas_.create(height, view_w_ + kPanelWidth, CV_8UC3);
    canvas_.setTo(cv::Scalar(40, 40, 40));
    cv::Mat view = canvas_(cv::Rect(0, 0, view_w_, view_h_));
    const double s = S();
    const cv::Matx23d m(s, 0, (0.5 - origin_.x()) * s - 0.5, 0, s, (0.5 - origin_.y()) * s - 0.5);
    cv::warpAffine(frame, view, m, view.size(), s >= 3 ? cv::INTER_NEAREST : cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    if (trajectories_) DrawTrajectories(view);
    DrawPoints(view);
    DrawPanel();
    if (help_) DrawHelp(view);
    cv::imshow(options_.window_name, canvas_);
  }

  void DrawTrajectories(cv::Mat& view) {
    for (int l = 0; l < 7; ++l) {
      std::vector<cv::Point> run;
      auto flush = [&] {
        if (run.size() > 1) cv::polylines(view, run, false, kColours[l] * 0.7, 1, cv::LINE_AA, 4);
        run.clear();
      };
      for (int f = std::max(0, frame_ - 120); f <= std::min(frame_count_ - 1, frame_ + 120); ++f) {
        const Eigen::Vector2d p = data_.points[l][f];
        if (!p.allFinite()) {
          flush();
          continue;
        }
        run.push_back(Fixed(ToCanvas(p)));
      }
      flush();
    }
  }

  void DrawPoints(cv::Mat& view) {
    for (int l = 0; l < 7; ++l) {
      const Eigen::Vector2d p = data_.points[l][frame_];
      if (!p.allFinite()) continue;
      const cv::Point2d c = ToCanvas(p);
      const double q = data_.quality[l][frame_];
      const bool flagged = std::isfinite(q) && q < kFlaggedQuality;
      const int radius = l == selected_ ? 7 : 5;
      cv::circle(view, Fixed(c), radius * 16, kColours[l], l == selected_ ? 2 : 1, cv::LINE_AA, 4);
      cv::line(view, Fixed(c - cv::Point2d(3, 0)), Fixed(c + cv::Point2d(3, 0)), kColours[l], 1, cv::LINE_AA, 4);
      cv::line(view, Fixed(c - cv::Point2d(0, 3)), Fixed(c + cv::Point2d(0, 3)), kColours[l], 1, cv::LINE_AA, 4);
      std::string label = data_.names[l] + (flagged ? " ?" : "");
      cv::putText(view, label, cv::Point(int(c.x) + 8, int(c.y) - 6), cv::FONT_HERSHEY_SIMPLEX, 0.4, kColours[l], 1, cv::LINE_AA);
    }
  }

  void DrawPanel() {
    const int x0 = view_w_ + 10;
    int y = 24;
    auto text = [&](const std::string& line, const cv::Scalar& colour = cv::Scalar(230, 230, 230), double size = 0.5) {
      cv::putText(canvas_, line, cv::Point(x0, y), cv::FONT_HERSHEY_SIMPLEX, size, colour, 1, cv::LINE_AA);
      y += 22;
    };
    char line[128];
    std::snprintf(line, sizeof line, "frame %d / %d", frame_, frame_count_ - 1);
    text(line, cv::Scalar(255, 255, 255), 0.6);
    std::snprintf(line, sizeof line, "t = %.4f s (%.0f fps)  zoom %gx", frame_ / reader_.info().fps, reader_.info().fps, zoom_);
    text(line, cv::Scalar(200, 200, 200), 0.42);
    y += 6;
    list_top_ = y - 16;
    for (int l = 0; l < 7; ++l) {
      const Eigen::Vector2d p = data_.points[l][frame_];
      const double q = data_.quality[l][frame_];
      std::string state = p.allFinite() ? (manual_[l][frame_] ? "placed" : "tracked") : "-";
      if (p.allFinite() && !manual_[l][frame_] && std::isfinite(q)) {
        std::snprintf(line, sizeof line, "q %.2f", q);
        state += std::string(" ") + line;
      }
      std::snprintf(line, sizeof line, "%s %d %-9s %s", l == selected_ ? ">" : " ", l + 1, data_.names[l].c_str(), state.c_str());
      if (l == selected_) cv::rectangle(canvas_, cv::Rect(view_w_ + 4, y - 16, kPanelWidth - 8, 22), cv::Scalar(90, 90, 90), cv::FILLED);
      cv::putText(canvas_, line, cv::Point(x0, y), cv::FONT_HERSHEY_SIMPLEX, 0.5, kColours[l], 1, cv::LINE_AA);
      y += 24;
    }
    y += 4;
    if (jumping_) text("jump to frame: " + jump_text_ + "_", cv::Scalar(80, 255, 255));
    const Eigen::Vector2d under = ToImage(cursor_.x, cursor_.y);
    if (cursor_.x >= 0 && cursor_.x < view_w_) {
      std::snprintf(line, sizeof line, "cursor u %.2f  v %.2f", under.x(), under.y());
      text(line, cv::Scalar(200, 200, 200), 0.45);
    }
    if (!status_.empty()) text(status_.substr(0, 40), cv::Scalar(120, 255, 120), 0.42);
    text("h: help", cv::Scalar(160, 160, 160), 0.42);
    DrawMagnifier(under);
  }

  void DrawMagnifier(const Eigen::Vector2d& centre) {
    const int size = kMagnifierSource * kMagnifierZoom;
    const int x0 = view_w_ + (kPanelWidth - size) / 2, y0 = canvas_.rows - size - 12;
    cv::Mat box = canvas_(cv::Rect(x0, y0, size, size));
    if (!(cursor_.x >= 0 && cursor_.x < view_w_ && cursor_.y >= 0 && cursor_.y < view_h_)) {
      cv::putText(canvas_, "magnifier", cv::Point(x0, y0 - 6), cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(160, 160, 160), 1, cv::LINE_AA);
      cv::rectangle(canvas_, cv::Rect(x0 - 1, y0 - 1, size + 2, size + 2), cv::Scalar(120, 120, 120), 1);
      return;
    }
    // Image point `centre` sits at the box's centre pixel; each image pixel is a z x z block.
    const double z = kMagnifierZoom, c0 = (size - 1) / 2.0;
    const cv::Matx23d m(z, 0, c0 - z * centre.x(), 0, z, c0 - z * centre.y());
    cv::warpAffine(reader_.Frame(frame_), box, m, box.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
    const cv::Point c(static_cast<int>(c0), static_cast<int>(c0));
    cv::line(box, c - cv::Point(12, 0), c + cv::Point(12, 0), cv::Scalar(0, 255, 255), 1);
    cv::line(box, c - cv::Point(0, 12), c + cv::Point(0, 12), cv::Scalar(0, 255, 255), 1);
    for (int l = 0; l < 7; ++l) {
      const Eigen::Vector2d p = data_.points[l][frame_];
      if (!p.allFinite()) continue;
      const cv::Point2d q((p.x() - centre.x()) * z + c0, (p.y() - centre.y()) * z + c0);
      cv::circle(box, Fixed(q), 4 * 16, kColours[l], 1, cv::LINE_AA, 4);
    }
    cv::rectangle(canvas_, cv::Rect(x0 - 1, y0 - 1, size + 2, size + 2), cv::Scalar(200, 200, 200), 1);
  }

  void DrawHelp(cv::Mat& view) {
    const auto lines = DigitizerKeyHelp();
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

  DigitizerOptions options_;
  VideoReader reader_;
  fs::path autosave_, session_;
  bool log_ = false;
  long events_ = 0;
  int frame_count_ = 0, frame_ = 0, selected_ = 0;
  double scale_ = 1, zoom_ = 1;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int view_w_ = 0, view_h_ = 0, list_top_ = 0;
  LandmarkSeries data_;
  std::vector<std::vector<char>> manual_;
  std::deque<Snapshot> undo_;
  cv::Point cursor_{-1, -1};
  int dragging_ = -1;
  bool help_ = true, trajectories_ = true, dirty_ = true, jumping_ = false;
  std::string jump_text_, status_;
  cv::Mat canvas_;
};

}  // namespace

std::vector<std::string> DigitizerKeyHelp() {
  return {"keys (h hides this help)",
          "1-7        select landmark (list on the right)",
          "left click place it / drag a point to move it",
          "right click or x   delete a point",
          "d a        next / previous frame",
          "e q        10 frames on / back",
          "g <number> Enter   jump to a frame; [ ] first / last",
          "n          next frame missing the selected landmark",
          "f b        track forward / backward from this frame",
          "u          undo     s  save     p  screenshot",
          "+ -  0     zoom around the cursor / reset",
          "t          trajectories on/off",
          "Esc        quit (work is autosaved; restart resumes)"};
}

void RunDigitizer(const DigitizerOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw UsageError("digitize needs a display: set DISPLAY (e.g. run under Xvfb :99 with DISPLAY=:99)");
  if (options.out.empty()) throw UsageError("digitize needs --out FILE");
  CheckWritable(options.out, true);  // the folder must be writable (existing OUT is handled with the session)
  Digitizer digitizer(options);
  digitizer.Run();
}

}  // namespace skjump
