#include "bench/tracking_validation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/csv.h"
#include "core/landmarks.h"
#include "core/output_files.h"
#include "core/string_printf.h"
#include "synth/synthetic_trial.h"
#include "vision/landmark_tracker.h"
#include "vision/seed_points.h"
#include "vision/video_reader.h"

namespace skjump::validation {
namespace {

namespace fs = std::filesystem;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double k = p * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(k));
  if (i + 1 >= v.size() || k == i) return v[i];
  return std::isfinite(v[i + 1]) ? v[i] + (k - i) * (v[i + 1] - v[i]) : v[i + 1];  // a failed scene counts as infinite
}

double Rms(const std::vector<double>& v) {
  double s = 0;
  for (double e : v) s += e * e;
  return v.empty() ? NAN : std::sqrt(s / v.size());
}

std::string SceneDir(const HarnessOptions& o, uint64_t seed, bool markers) {
  return (o.out / "scenes" / (std::to_string(seed) + (markers ? "_markers" : "_markerless"))).string();
}

SynthOptions SceneOptions(const HarnessOptions& o, uint64_t seed, bool markers) {
  SynthOptions s;
  s.seed = seed;
  s.scene = SceneStyleFor(o.scene, seed);
  s.markers = markers;
  std::set<std::string> given = {"--markers"};
  if (o.max_width > 0 && s.scene.width > o.max_width) {
    s.scene.height = s.scene.height * o.max_width / s.scene.width;
    s.scene.width = o.max_width;
  }
  if (o.max_fps > 0 && s.scene.fps > o.max_fps) s.scene.fps = o.max_fps;
  if (o.width > 0) s.width = o.width, given.insert("--width");
  if (o.height > 0) s.height = o.height, given.insert("--height");
  if (o.fps > 0) s.fps = o.fps, given.insert("--fps");
  ApplySceneStyle(s, given);
  return s;
}

TrackResult Track(const std::string& dir, int* frames_out) {
  VideoReader reader(fs::path(dir) / "video.mp4", 0, VideoReader::Pixels::kGray, size_t(2) << 30);
  const int frames = reader.CountFrames();
  const SeedPoints seeds = ReadSeedPoints(fs::path(dir) / "seeds.csv", -1, reader.info().width, reader.info().height, frames);
  const FrameSource source = [&reader](int n) -> const cv::Mat& { return reader.Frame(n); };
  *frames_out = frames;
  return TrackLandmarks(source, frames, seeds.frame, seeds.names, seeds.points, TrackerOptions{});
}

// Per-landmark errors of the tracked series against truth/frames.csv.
void Measure(const std::string& dir, const TrackResult& track, SceneResult& r) {
  const CsvTable truth = CsvTable::Read((fs::path(dir) / "truth" / "frames.csv").string());
  const LandmarkSeries& s = track.series;
  std::map<int, size_t> row_of;
  for (size_t k = 0; k < s.rows(); ++k) row_of[s.frames[k]] = k;
  std::vector<double> all;
  int tracked = 0, unflagged = 0, visible = 0, lost = 0;
  double worst = -1;
  for (const auto name : kLandmarkNames) {
    LandmarkErrors e;
    e.name = std::string(name);
    const int li = s.IndexOf(e.name);
    const size_t cu = truth.Column(e.name + "_u"), cv = truth.Column(e.name + "_v"), cs = truth.Column(e.name + "_visible");
    std::vector<double> errors;
    for (size_t row = 0; row < truth.rows(); ++row) {
      const int frame = static_cast<int>(truth.Number(row, truth.Column("frame")));
      const bool seen = truth.Number(row, cs) > 0.5;
      const Eigen::Vector2d t(truth.Number(row, cu), truth.Number(row, cv));
      const auto it = row_of.find(frame);
      const bool has = li >= 0 && it != row_of.end() && std::isfinite(s.points[li][it->second].x());
      e.visible += seen;
      if (!has) continue;
      const double err = (s.points[li][it->second] - t).norm();
      const double q = s.quality[li][it->second];
      ++e.tracked;
      if (err > 3 && !(q < kFlaggedQuality)) ++e.unflagged_over_3px;
      if (!seen) continue;
      ++e.tracked_visible;
      errors.push_back(err);
      if (err > e.max) e.max = err, e.worst_frame = frame;
      if (err > worst) worst = err, r.worst_frame = frame, r.worst_landmark = e.name;
    }
    e.rms = Rms(errors);
    e.p95 = Percentile(errors, 0.95);
    all.insert(all.end(), errors.begin(), errors.end());
    tracked += e.tracked;
    unflagged += e.unflagged_over_3px;
    visible += e.visible;
    lost += e.visible - e.tracked_visible;
    r.landmarks.push_back(e);
  }
  r.rms = Rms(all);
  r.p95 = Percentile(all, 0.95);
  r.max = all.empty() ? NAN : *std::max_element(all.begin(), all.end());
  r.unflagged_share = tracked ? static_cast<double>(unflagged) / tracked : 0;
  r.lost_share = visible ? static_cast<double>(lost) / visible : 1;
}

// Median / 95th / worst of a list, "n/a" when empty.
std::string Mpw(const std::vector<double>& v, const char* format = "%.2f") {
  if (v.empty()) return "n/a | n/a | n/a";
  const std::string f = std::string(format) + " | " + format + " | " + format;
  return StringPrintf(f.c_str(), Percentile(v, 0.5), Percentile(v, 0.95), *std::max_element(v.begin(), v.end()));
}

std::vector<const SceneResult*> Group(const std::vector<SceneResult>& results, bool markers) {
  std::vector<const SceneResult*> out;
  for (const auto& r : results)
    if (r.markers == markers) out.push_back(&r);
  return out;
}

double Value(const SceneResult& r, double v) { return r.error.empty() && std::isfinite(v) ? v : INFINITY; }

std::string SceneName(const SceneResult& r) {
  return StringPrintf("seed %llu %s", static_cast<unsigned long long>(r.seed), r.markers ? "markers" : "markerless");
}

const std::vector<std::string>& FamilyKeys() {
  static const std::vector<std::string> keys = {"background", "light", "blur", "fps", "size", "side",
                                                "markers", "suit", "codec", "shake"};
  return keys;
}

std::string FamilyTable(const std::vector<const SceneResult*>& group) {
  std::string out = "| family | value | scenes | RMS px median | 95th | worst | unflagged >3 px % median | 95th | worst "
                    "| lost while visible % median | 95th | worst |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : FamilyKeys()) {
    std::map<std::string, std::vector<const SceneResult*>> by;
    for (const auto* r : group)
      by[r->scene.contains("family") ? r->scene["family"].value(key, std::string("?")) : std::string("?")].push_back(r);
    for (const auto& [value, members] : by) {
      std::vector<double> rms, unflagged, lost;
      for (const auto* r : members) {
        rms.push_back(Value(*r, r->rms));
        unflagged.push_back(Value(*r, 100 * r->unflagged_share));
        lost.push_back(Value(*r, 100 * r->lost_share));
      }
      out += "| " + key + " | " + value + " | " + std::to_string(members.size()) + " | " + Mpw(rms) + " | " +
             Mpw(unflagged, "%.2f") + " | " + Mpw(lost, "%.2f") + " |\n";
    }
  }
  return out;
}

}  // namespace

SceneResult RunScene(const HarnessOptions& options, uint64_t seed, bool markers) {
  SceneResult r;
  r.seed = seed;
  r.markers = markers;
  r.dir = SceneDir(options, seed, markers);
  try {
    fs::create_directories(fs::path(r.dir).parent_path());
    const auto t0 = std::chrono::steady_clock::now();
    WriteSyntheticTrial(SceneOptions(options, seed, markers), r.dir, true);
    r.synth_seconds = Seconds(t0);
    r.scene = ReadJsonFile(fs::path(r.dir) / "truth" / "scene.json");
    const auto t1 = std::chrono::steady_clock::now();
    int frames = 0;
    const TrackResult track = Track(r.dir, &frames);
    r.track_seconds = Seconds(t1);
    Measure(r.dir, track, r);
    WriteFileAtomically(fs::path(r.dir) / "tracked.csv", LandmarkCsvText(track.series), true);
    if (!options.keep_videos) fs::remove(fs::path(r.dir) / "video.mp4");
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

std::vector<SceneResult> RunHarness(const HarnessOptions& options, const HarnessProgress& progress) {
  std::vector<uint64_t> seeds = options.seeds;
  if (seeds.empty())
    for (int i = 0; i < options.scenes; ++i) seeds.push_back(options.first_seed + i);
  std::vector<std::pair<uint64_t, bool>> tasks;
  for (uint64_t seed : seeds) {
    if (options.with_markers) tasks.emplace_back(seed, true);
    if (options.without_markers) tasks.emplace_back(seed, false);
  }
  std::vector<SceneResult> results(tasks.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  auto worker = [&] {
    for (size_t k; (k = next++) < tasks.size();) {
      if (progress) {
        std::lock_guard<std::mutex> lock(mutex);
        progress(StringPrintf("generating and tracking seed %llu %s ...", static_cast<unsigned long long>(tasks[k].first),
                              tasks[k].second ? "markers" : "markerless"));
      }
      results[k] = RunScene(options, tasks[k].first, tasks[k].second);
      const SceneResult& r = results[k];
      const std::string family = r.scene.contains("family") ? r.scene["family"].dump() : "";
      const std::string line =
          r.error.empty()
              ? StringPrintf("%d/%zu %s: RMS %.2f px, max %.1f px, unflagged >3 px %.2f %%, lost %.2f %% (synth %.0f s, "
                             "track %.0f s) %s",
                             done + 1, tasks.size(), SceneName(r).c_str(), r.rms, r.max, 100 * r.unflagged_share,
                             100 * r.lost_share, r.synth_seconds, r.track_seconds, family.c_str())
              : StringPrintf("%d/%zu %s: FAILED: %s", done + 1, tasks.size(), SceneName(r).c_str(), r.error.c_str());
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(line);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, options.jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  return results;
}

std::vector<GoalResult> EvaluateGoals(const std::vector<SceneResult>& results) {
  std::vector<GoalResult> goals;
  const auto marked = Group(results, true), unmarked = Group(results, false);
  if (!marked.empty()) {
    double worst_rms = 0, worst_lost = 0;
    long unflagged = 0;
    for (const auto* r : marked) {
      worst_rms = std::max(worst_rms, Value(*r, r->rms));
      worst_lost = std::max(worst_lost, Value(*r, r->lost_share));
      for (const auto& l : r->landmarks) unflagged += l.unflagged_over_3px;
      if (!r->error.empty()) unflagged += 1;
    }
    goals.push_back({"markers: RMS <= 0.3 px on every scene", worst_rms <= 0.3, StringPrintf("worst %.2f px", worst_rms)});
    goals.push_back({"markers: no unflagged point over 3 px", unflagged == 0, StringPrintf("%ld point-frames", unflagged)});
    goals.push_back({"markers: lost while visible < 1 % (every scene)", worst_lost < 0.01,
                     StringPrintf("worst %.2f %%", 100 * worst_lost)});
  }
  if (!unmarked.empty()) {
    int within = 0;
    long unflagged = 0, tracked = 0;
    for (const auto* r : unmarked) {
      within += Value(*r, r->rms) <= 2.0;
      for (const auto& l : r->landmarks) unflagged += l.unflagged_over_3px, tracked += l.tracked;
    }
    const double share = static_cast<double>(within) / unmarked.size();
    const double u = tracked ? static_cast<double>(unflagged) / tracked : 1;
    goals.push_back({"markerless: RMS <= 2 px on 90 % of scenes", share >= 0.9,
                     StringPrintf("%d of %zu scenes (%.0f %%)", within, unmarked.size(), 100 * share)});
    goals.push_back({"markerless: unflagged over 3 px < 0.5 %", u < 0.005, StringPrintf("%.2f %% of tracked point-frames", 100 * u)});
  }
  return goals;
}

std::string MarkdownReport(const std::vector<SceneResult>& results, const HarnessOptions& options) {
  std::string out = StringPrintf("# Tracking validation: %d scenes (--scene %s, seeds %llu..%llu)\n\n", options.scenes,
                                 options.scene.c_str(), static_cast<unsigned long long>(options.first_seed),
                                 static_cast<unsigned long long>(options.first_seed + options.scenes - 1));
  out += "| goal | result | measured |\n|---|---|---|\n";
  for (const auto& g : EvaluateGoals(results))
    out += "| " + g.goal + " | " + (g.pass ? "pass" : "FAIL") + " | " + g.measured + " |\n";
  for (bool markers : {true, false}) {
    const auto group = Group(results, markers);
    if (group.empty()) continue;
    out += std::string("\n## ") + (markers ? "With markers" : "Without markers") + "\n\n";
    std::vector<double> rms;
    const SceneResult* worst = nullptr;
    int failed = 0;
    for (const auto* r : group) {
      rms.push_back(Value(*r, r->rms));
      failed += !r->error.empty();
      if (!worst || Value(*r, r->rms) > Value(*worst, worst->rms)) worst = r;
    }
    out += "All scenes: RMS px median | 95th | worst = " + Mpw(rms) + StringPrintf(" (%d failed to run)\n\n", failed);
    if (worst)
      out += "Worst scene: " + SceneName(*worst) + " (" + worst->dir + "), " +
             (worst->error.empty() ? StringPrintf("RMS %.2f px, largest error %.1f px at frame %d (%s)", worst->rms,
                                                  worst->max, worst->worst_frame, worst->worst_landmark.c_str())
                                   : "failed: " + worst->error) +
             ", scene " + (worst->scene.contains("family") ? worst->scene["family"].dump() : "?") + "\n\n";
    out += FamilyTable(group);
    // Per landmark over the group.
    out += "\n| landmark | RMS px median | 95th | worst | max px median | 95th | worst |\n|---|---|---|---|---|---|---|\n";
    for (size_t i = 0; i < kLandmarkNames.size(); ++i) {
      std::vector<double> lr, lm;
      for (const auto* r : group)
        if (r->landmarks.size() > i) lr.push_back(Value(*r, r->landmarks[i].rms)), lm.push_back(Value(*r, r->landmarks[i].max));
      out += "| " + std::string(kLandmarkNames[i]) + " | " + Mpw(lr) + " | " + Mpw(lm) + " |\n";
    }
  }
  return out;
}

Json ResultsJson(const std::vector<SceneResult>& results, const HarnessOptions& options) {
  Json scenes = Json::array();
  for (const auto& r : results) {
    Json landmarks = Json::array();
    for (const auto& l : r.landmarks)
      landmarks.push_back({{"name", l.name}, {"rms_px", l.rms}, {"p95_px", l.p95}, {"max_px", l.max},
                           {"visible", l.visible}, {"tracked_visible", l.tracked_visible}, {"tracked", l.tracked},
                           {"unflagged_over_3px", l.unflagged_over_3px}, {"worst_frame", l.worst_frame}});
    scenes.push_back({{"seed", r.seed}, {"markers", r.markers}, {"dir", r.dir}, {"scene", r.scene},
                      {"rms_px", r.rms}, {"p95_px", r.p95}, {"max_px", r.max},
                      {"unflagged_over_3px_share", r.unflagged_share}, {"lost_while_visible_share", r.lost_share},
                      {"worst_frame", r.worst_frame}, {"worst_landmark", r.worst_landmark},
                      {"synth_seconds", r.synth_seconds}, {"track_seconds", r.track_seconds},
                      {"error", r.error}, {"landmarks", landmarks}});
  }
  Json goals = Json::array();
  for (const auto& g : EvaluateGoals(results)) goals.push_back({{"goal", g.goal}, {"pass", g.pass}, {"measured", g.measured}});
  return {{"scene", options.scene}, {"scenes", options.scenes}, {"first_seed", options.first_seed},
          {"goals", goals}, {"results", scenes}};
}

std::vector<SceneResult> ResultsFromJson(const Json& json) {
  auto number = [](const Json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN; };
  std::vector<SceneResult> out;
  for (const auto& j : json.at("results")) {
    SceneResult r;
    r.seed = j.at("seed").get<uint64_t>();
    r.markers = j.at("markers").get<bool>();
    r.dir = j.at("dir").get<std::string>();
    r.scene = j.at("scene");
    r.rms = number(j, "rms_px");
    r.p95 = number(j, "p95_px");
    r.max = number(j, "max_px");
    r.unflagged_share = number(j, "unflagged_over_3px_share");
    r.lost_share = number(j, "lost_while_visible_share");
    r.worst_frame = j.value("worst_frame", -1);
    r.worst_landmark = j.value("worst_landmark", std::string());
    r.synth_seconds = number(j, "synth_seconds");
    r.track_seconds = number(j, "track_seconds");
    r.error = j.value("error", std::string());
    for (const auto& l : j.at("landmarks")) {
      LandmarkErrors e;
      e.name = l.at("name").get<std::string>();
      e.rms = number(l, "rms_px");
      e.p95 = number(l, "p95_px");
      e.max = number(l, "max_px");
      e.visible = l.value("visible", 0);
      e.tracked_visible = l.value("tracked_visible", 0);
      e.tracked = l.value("tracked", 0);
      e.unflagged_over_3px = l.value("unflagged_over_3px", 0);
      e.worst_frame = l.value("worst_frame", -1);
      r.landmarks.push_back(e);
    }
    out.push_back(r);
  }
  return out;
}

bool WriteWorstPicture(const SceneResult& r, const fs::path& png) {
  if (!r.error.empty() || r.worst_frame < 0 || !fs::exists(fs::path(r.dir) / "video.mp4")) return false;
  VideoReader reader(fs::path(r.dir) / "video.mp4");
  cv::Mat image = reader.Frame(r.worst_frame).clone();
  const CsvTable truth = CsvTable::Read((fs::path(r.dir) / "truth" / "frames.csv").string());
  const LandmarkSeries tracked = ReadLandmarkCsv((fs::path(r.dir) / "tracked.csv").string(), LandmarkUnit::kPixels);
  const auto row = std::find(tracked.frames.begin(), tracked.frames.end(), r.worst_frame) - tracked.frames.begin();
  for (const auto name : kLandmarkNames) {
    const std::string n(name);
    const cv::Point2d t(truth.Number(r.worst_frame, truth.Column(n + "_u")), truth.Number(r.worst_frame, truth.Column(n + "_v")));
    cv::circle(image, t, 6, cv::Scalar(0, 220, 0), 1, cv::LINE_AA);
    const int li = tracked.IndexOf(n);
    if (li >= 0 && row < static_cast<long>(tracked.rows()) && std::isfinite(tracked.points[li][row].x())) {
      const cv::Point2d p(tracked.points[li][row].x(), tracked.points[li][row].y());
      cv::drawMarker(image, p, cv::Scalar(0, 0, 255), cv::MARKER_CROSS, 10, 1, cv::LINE_AA);
      cv::line(image, t, p, cv::Scalar(0, 200, 255), 1, cv::LINE_AA);
    }
  }
  const std::string label = SceneName(r) + StringPrintf(", frame %d: %s off by %.1f px (green truth, red tracked)",
                                                        r.worst_frame, r.worst_landmark.c_str(), r.max);
  cv::putText(image, label, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, label, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return cv::imwrite(png.string(), image);
}

}  // namespace skjump::validation
