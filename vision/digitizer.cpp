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
#include "vision/contrast_window.h"
#include "vision/image_window.h"
#include "vision/landmark_tracker.h"
#include "vision/video_reader.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

const double kNaN = std::nan("");
constexpr int kPanelWidth = 300;

// Set by SIGTERM / SIGINT: the loop ends and the work is flushed as on Esc.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void RequestStop(int) { g_stop_requested = 1; }

struct Snapshot {
  std::vector<std::vector<Eigen::Vector2d>> points;
  std::vector<std::vector<double>> quality;
  std::vector<std::vector<char>> manual;
};

class Digitizer {
 public:
  explicit Digitizer(const DigitizerOptions& options)
      : options_(options),
        reader_(options.video, options.fps, VideoReader::Pixels::kColor, size_t(2) << 30, CameraFileOptions{options.allow_gaps}),
        view_(cv::Size(reader_.info().width, reader_.info().height), options.scale) {
    autosave_ = options.out.string() + ".autosave.csv";
    session_ = options.out.string() + ".session.json";
    std::cerr << "digitize: reading " << options.video.string() << " ...\n";
    frame_count_ = reader_.CountFrames();
    for (const auto& issue : reader_.issues())
      std::cerr << "digitize: warning: " << options.video.string() << ": " << issue.detail << "\n";
    view_w_ = view_.view_size().width;
    view_h_ = view_.view_size().height;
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
    GuiWindow window(options_.window_name, [this](int event, int x, int y, int flags) { OnMouse(event, x, y, flags); });
    window_ = &window;
    Redraw();
    cv::waitKey(1);
    Log("ready frame " + std::to_string(frame_) + " landmark " + data_.names[selected_]);
    bool running = true;
    std::string why = "Esc";
    while (running) {
      const int key = window.WaitKey(15);
      if (key != -1) {
        running = HandleKey(key);
        dirty_ = true;
        Log("key " + std::to_string(key) + " frame " + std::to_string(frame_) + " landmark " + data_.names[selected_] +
            " zoom " + std::to_string(view_.zoom()));
      }
      if (dirty_) Redraw();
      if (g_stop_requested) {
        running = false;
        why = "signal";
      } else if (running && window.Closed()) {
        running = false;
        why = "window closed";
      }
    }
    // Whatever ended the session, the points and the place the user stopped at are on disk
    // before the window goes (a drag in progress is kept where it was).
    dragging_ = -1;
    Autosave();
    Log("quit (" + why + "), autosaved " + std::to_string(PointCount()) + " points, frame " + std::to_string(frame_));
    window_ = nullptr;
    std::signal(SIGTERM, previous_term);
    std::signal(SIGINT, previous_int);
  }

 private:
  void Log(const std::string& text) { log_(text); }

  int PointCount() const {
    int n = 0;
    for (int l = 0; l < 7; ++l)
      for (int f = 0; f < frame_count_; ++f) n += data_.points[l][f].allFinite();
    return n;
  }

  // ---- coordinates -------------------------------------------------------------------------
  Eigen::Vector2d ToImage(double x, double y) const { return view_.ToImage(x, y); }
  cv::Point2d ToCanvas(const Eigen::Vector2d& p) const { return view_.ToCanvas(p); }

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
    window_->WaitKey(1);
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
    // OpenCV's Qt window keeps the arrows for itself, hence the letter keys in the help.
    const NavigationKey nav = Navigation(key);
    const bool left = nav == NavigationKey::kLeft, right = nav == NavigationKey::kRight;
    const bool up = nav == NavigationKey::kUp, down = nav == NavigationKey::kDown;
    const bool home = nav == NavigationKey::kHome, end = nav == NavigationKey::kEnd;
    const bool del = IsDeleteKey(key), enter = IsEnterKey(key), escape = IsEscapeKey(key);
    const int c = KeyChar(key);
    if (jumping_) {
      if (c >= '0' && c <= '9') {
        jump_text_ += static_cast<char>(c);
      } else if (IsBackspaceKey(key)) {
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
    } else if (c == 'i' || c == 'k' || c == 'l' || c == 'j' || c == 'r') {
      AdjustWindow(c);
    } else if (c == 't') {
      trajectories_ = !trajectories_;
    } else if (c == 'h') {
      help_ = !help_;
      Log(std::string("help ") + (help_ ? "shown" : "hidden"));
    } else if (c == 'p') {
      const std::string path = options_.out.string() + ".screenshot-" + std::to_string(frame_) + ".png";
      cv::imwrite(path, canvas_);
      Status("screenshot " + path);
      std::cerr << "digitize: screenshot " << path << "\n";
    } else {
      view_.ZoomKey(c, cursor_);
    }
    return true;
  }

  // Brightness (i k: +-16 grey levels) and contrast (l j: x1.25) of the display, r resets.
  void AdjustWindow(int c) {
    if (c == 'i') brightness_ = std::min(255.0, brightness_ + 16);
    if (c == 'k') brightness_ = std::max(-255.0, brightness_ - 16);
    if (c == 'l') contrast_ = std::min(16.0, contrast_ * 1.25);
    if (c == 'j') contrast_ = std::max(1.0 / 16, contrast_ / 1.25);
    if (c == 'r') contrast_ = 1, brightness_ = 0;
    char text[96];
    std::snprintf(text, sizeof text, "display contrast %.2f, brightness %+.0f", contrast_, brightness_);
    Status(text);
    Log(text);
    dirty_ = true;
  }

  void OnMouse(int event, int x, int y, int) {
    cursor_ = cv::Point(x, y);
    dirty_ = true;
    const bool in_view = view_.Contains(cursor_);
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
    view_.Render(AdjustDisplay(frame, contrast_, brightness_), view);
    if (trajectories_) DrawTrajectories(view);
    DrawPoints(view);
    DrawPanel();
    if (help_) DrawHelpOverlay(view, DigitizerKeyHelp());
    window_->Show(canvas_);
  }

  void DrawTrajectories(cv::Mat& view) {
    for (int l = 0; l < 7; ++l) {
      std::vector<cv::Point> run;
      auto flush = [&] {
        if (run.size() > 1) cv::polylines(view, run, false, LandmarkColour(l) * 0.7, 1, cv::LINE_AA, 4);
        run.clear();
      };
      for (int f = std::max(0, frame_ - 120); f <= std::min(frame_count_ - 1, frame_ + 120); ++f) {
        const Eigen::Vector2d p = data_.points[l][f];
        if (!p.allFinite()) {
          flush();
          continue;
        }
        run.push_back(FixedPoint(ToCanvas(p)));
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
      DrawMarker(view, c, LandmarkColour(l), l == selected_ ? 7 : 5, l == selected_ ? 2 : 1);
      std::string label = data_.names[l] + (flagged ? " ?" : "");
      cv::putText(view, label, cv::Point(int(c.x) + 8, int(c.y) - 6), cv::FONT_HERSHEY_SIMPLEX, 0.4, LandmarkColour(l), 1, cv::LINE_AA);
    }
  }

  void DrawPanel() {
    PanelText text(canvas_, view_w_ + 10, 24);
    char line[128];
    std::snprintf(line, sizeof line, "frame %d / %d", frame_, frame_count_ - 1);
    text.Line(line, cv::Scalar(255, 255, 255), 0.6);
    std::snprintf(line, sizeof line, "t = %.4f s (%.0f fps)  zoom %gx", frame_ / reader_.info().fps, reader_.info().fps, view_.zoom());
    text.Line(line, cv::Scalar(200, 200, 200), 0.42);
    text.Skip(6);
    list_top_ = text.y() - 16;
    for (int l = 0; l < 7; ++l) {
      const Eigen::Vector2d p = data_.points[l][frame_];
      const double q = data_.quality[l][frame_];
      std::string state = p.allFinite() ? (manual_[l][frame_] ? "placed" : "tracked") : "-";
      if (p.allFinite() && !manual_[l][frame_] && std::isfinite(q)) {
        std::snprintf(line, sizeof line, "q %.2f", q);
        state += std::string(" ") + line;
      }
      std::snprintf(line, sizeof line, "%s %d %-9s %s", l == selected_ ? ">" : " ", l + 1, data_.names[l].c_str(), state.c_str());
      if (l == selected_) cv::rectangle(canvas_, cv::Rect(view_w_ + 4, text.y() - 16, kPanelWidth - 8, 22), cv::Scalar(90, 90, 90), cv::FILLED);
      text.Line(line, LandmarkColour(l));
      text.Skip(2);
    }
    text.Skip(4);
    if (jumping_) text.Line("jump to frame: " + jump_text_ + "_", cv::Scalar(80, 255, 255));
    const Eigen::Vector2d under = ToImage(cursor_.x, cursor_.y);
    if (cursor_.x >= 0 && cursor_.x < view_w_) {
      std::snprintf(line, sizeof line, "cursor u %.2f  v %.2f", under.x(), under.y());
      text.Line(line, cv::Scalar(200, 200, 200), 0.45);
    }
    if (!status_.empty()) text.Line(status_.substr(0, 40), cv::Scalar(120, 255, 120), 0.42);
    text.Line("h: help", cv::Scalar(160, 160, 160), 0.42);
    std::vector<MagnifierMark> marks;
    for (int l = 0; l < 7; ++l) marks.push_back({data_.points[l][frame_], LandmarkColour(l)});
    const cv::Point corner(view_w_ + (kPanelWidth - kMagnifierSize) / 2, canvas_.rows - kMagnifierSize - 12);
    DrawMagnifier(canvas_, corner, reader_.Frame(frame_), view_.Contains(cursor_) ? &under : nullptr, marks);
  }

  DigitizerOptions options_;
  VideoReader reader_;
  fs::path autosave_, session_;
  GuiEventLog log_;
  ZoomView view_;
  GuiWindow* window_ = nullptr;  // while Run() shows it
  int frame_count_ = 0, frame_ = 0, selected_ = 0;
  int view_w_ = 0, view_h_ = 0, list_top_ = 0;
  LandmarkSeries data_;
  std::vector<std::vector<char>> manual_;
  std::deque<Snapshot> undo_;
  cv::Point cursor_{-1, -1};
  int dragging_ = -1;
  bool help_ = true, trajectories_ = true, dirty_ = true, jumping_ = false;
  double contrast_ = 1, brightness_ = 0;  // display window (AdjustWindow)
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
          "i k  l j  r  brightness / contrast up, down; reset",
          "Esc        quit (work is autosaved; restart resumes)"};
}

void RunDigitizer(const DigitizerOptions& options) {
  RequireDisplay("digitize needs a display: set DISPLAY (e.g. run under Xvfb :99 with DISPLAY=:99)");
  if (options.out.empty()) throw UsageError("digitize needs --out FILE");
  CheckWritable(options.out, true);  // the folder must be writable (existing OUT is handled with the session)
  Digitizer digitizer(options);
  digitizer.Run();
}

}  // namespace skjump
