// Vision throughput and accuracy, baselines in the same run:
//  - Decode/<w>:        decoding the clip alone (VideoReader, every frame);
//  - DecodeTrack/<w>:   the same decoding plus tracking the seven landmarks (what skjump track does:
//                       both decode to grey);
//  - Ratio/<w>:         the two alternated in every iteration, and their ratio;
//  - Track/<w>, Csrt/<w>, Kcf/<w>: tracking only, on the same frames already decoded, by our
//    tracker and by OpenCV's CSRT and KCF trackers (one per landmark, box centred on the seed);
//  - SceneRatio/<w>/<markers>: on a randomised synthetic trial (`skjump synth --scene random
//    --seed 1003`, 240 fps, 640x480 or 1280x1024, with or without joint markers), decode alone and
//    decode + track from its seeds.csv (both directions, as skjump track) alternated in every
//    iteration; counters decode_ms_per_frame, decode_track_ms_per_frame and ratio (issue 15's
//    goal: at most 1.5 with markers, 3 without);
//  - SeedSearch/<w>: the automatic seed frame search (vision/seed_frame_search.h) on the
//    decoded frames, per frame it searched for markers (compare with Decode's ms_per_frame).
//  - CameraFileRatio/<w>: the clip's frames as a 12-bit MRAW (vision/camera_file_writer.h) read
//    through VideoReader (unpacking, contrast window to 8 bits) and the H.264 clip decoded,
//    alternated in every iteration; counters mraw_ms_per_frame, mp4_ms_per_frame, ratio;
//  - MrawRandomAccess: 2000 reads of random frames of a 5000-frame 640x480 12-bit MRAW (2.3 GB)
//    through VideoReader without a cache; counters median_ms, p95_ms and max_ms (wall time, page cache warm).
// Counters: ms_per_frame (process CPU time: every thread), and rms_px / max_px of the tracked
// points against the scene's truth.
// The clip: vision/test_scene.h (moving articulated figure with joint markers, noise 2 grey
// levels), encoded as MPEG-4/H.264 by OpenCV, 240 fps, 5 px/frame at 640 px width.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <unistd.h>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/videoio.hpp>

#include "core/landmarks.h"
#include "vision/camera_file_writer.h"
#include "vision/landmark_tracker.h"
#include "vision/seed_frame_search.h"
#include "vision/test_scene.h"
#include "vision/video_reader.h"
#include "synth/synthetic_trial.h"
#include "vision/seed_points.h"

namespace fs = std::filesystem;
using namespace skjump;

namespace {

constexpr int kFrames = 120;

testing::SceneOptions SceneFor(int width) {
  testing::SceneOptions o;
  o.width = width;
  o.height = width == 640 ? 480 : 1024;
  o.supersample = width == 640 ? 4 : 2;
  return o;
}

// The clip of a size, written once per process into a temporary folder.
const fs::path& ClipPath(int width) {
  static std::map<int, fs::path> paths;
  auto it = paths.find(width);
  if (it != paths.end()) return it->second;
  const fs::path dir = fs::temp_directory_path() / ("skjump_bench_vision_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / ("clip_" + std::to_string(width) + ".mp4");
  const auto o = SceneFor(width);
  cv::VideoWriter writer;
  for (const char* codec : {"avc1", "mp4v"}) {
    if (writer.open(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), 240,
                    cv::Size(o.width, o.height)))
      break;
  }
  if (!writer.isOpened()) throw std::runtime_error("no video encoder");
  for (int n = 0; n < kFrames; ++n) writer.write(testing::SceneFrame(o, n));
  writer.release();
  return paths[width] = path;
}

const std::vector<cv::Mat>& DecodedFrames(int width) {
  static std::map<int, std::vector<cv::Mat>> frames;
  auto& f = frames[width];
  if (f.empty()) {
    cv::VideoCapture capture(ClipPath(width).string(), cv::CAP_FFMPEG);
    cv::Mat frame;
    while (capture.read(frame)) f.push_back(frame.clone());
  }
  return f;
}

std::vector<std::string> Names() { return {kLandmarkNames.begin(), kLandmarkNames.end()}; }

std::vector<Eigen::Vector2d> Seeds(int width) {
  const auto pose = testing::ScenePose(SceneFor(width), 0);
  return {pose.begin(), pose.end()};
}

void ErrorCounters(benchmark::State& state, int width, const std::vector<std::vector<Eigen::Vector2d>>& tracks) {
  double sum = 0, max = 0;
  int n = 0, missing = 0;
  for (size_t f = 0; f < tracks.size(); ++f) {
    const auto truth = testing::ScenePose(SceneFor(width), static_cast<int>(f));
    for (int i = 0; i < 7; ++i) {
      if (!tracks[f][i].allFinite()) {
        ++missing;
        continue;
      }
      const double d = (tracks[f][i] - truth[i]).norm();
      sum += d * d;
      max = std::max(max, d);
      ++n;
    }
  }
  state.counters["rms_px"] = n ? std::sqrt(sum / n) : NAN;
  state.counters["max_px"] = max;
  state.counters["missing"] = missing;
}

std::vector<std::vector<Eigen::Vector2d>> Tracks(const TrackResult& result) {
  std::vector<std::vector<Eigen::Vector2d>> tracks(result.series.rows(), std::vector<Eigen::Vector2d>(7));
  for (size_t r = 0; r < result.series.rows(); ++r)
    for (int i = 0; i < 7; ++i)
      tracks[r][i] = result.series.quality[i][r] >= kFlaggedQuality ? result.series.points[i][r]
                                                                       : Eigen::Vector2d(NAN, NAN);
  return tracks;
}

void PerFrame(benchmark::State& state, int frames) {
  state.SetItemsProcessed(state.iterations() * frames);
  state.counters["ms_per_frame"] =
      benchmark::Counter(double(frames) / 1000.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void Decode(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const fs::path& path = ClipPath(width);
  int frames = 0;
  for (auto _ : state) {
    VideoReader reader(path, 0, VideoReader::Pixels::kGray, size_t(4) << 30);
    frames = reader.CountFrames();
    benchmark::DoNotOptimize(frames);
  }
  PerFrame(state, frames);
}

void DecodeTrack(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const fs::path& path = ClipPath(width);
  TrackResult result;
  int frames = 0;
  for (auto _ : state) {
    VideoReader reader(path, 0, VideoReader::Pixels::kGray, size_t(4) << 30);
    frames = reader.CountFrames();
    const FrameSource source = [&reader](int n) -> const cv::Mat& { return reader.Frame(n); };
    TrackerOptions options;
    options.direction = TrackDirection::kForward;
    result = TrackLandmarks(source, frames, 0, Names(), Seeds(width), options);
  }
  PerFrame(state, frames);
  ErrorCounters(state, width, Tracks(result));
}

// CPU time of the process (every decoder thread) in ms.
double ProcessCpuMs() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Decode and DecodeTrack alternated within each iteration, so that both see the same machine
// (on a shared machine the decoder's CPU time per frame varies several-fold between runs
// seconds apart): the ratio, decode + track over decode alone.
// Tracks the decoded clip (called with the reader and the frame count).
using TrackClip = std::function<void(VideoReader& reader, int frames)>;

void AlternateDecodeAndTrack(benchmark::State& state, const fs::path& path, const TrackClip& track) {
  double decode_ms = 0, both_ms = 0;
  int frames = 0;
  for (auto _ : state) {
    const double t0 = ProcessCpuMs();
    {
      VideoReader reader(path, 0, VideoReader::Pixels::kGray, size_t(4) << 30);
      frames = reader.CountFrames();
    }
    const double t1 = ProcessCpuMs();
    {
      VideoReader reader(path, 0, VideoReader::Pixels::kGray, size_t(4) << 30);
      frames = reader.CountFrames();
      track(reader, frames);
    }
    const double t2 = ProcessCpuMs();
    decode_ms += t1 - t0;
    both_ms += t2 - t1;
  }
  const double per_frame = 1.0 / (double(state.iterations()) * frames);
  state.counters["decode_ms_per_frame"] = decode_ms * per_frame;
  state.counters["decode_track_ms_per_frame"] = both_ms * per_frame;
  state.counters["ratio"] = both_ms / decode_ms;
}

void Ratio(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  AlternateDecodeAndTrack(state, ClipPath(width), [width](VideoReader& reader, int frames) {
    const FrameSource source = [&reader](int n) -> const cv::Mat& { return reader.Frame(n); };
    TrackerOptions options;
    options.direction = TrackDirection::kForward;
    benchmark::DoNotOptimize(TrackLandmarks(source, frames, 0, Names(), Seeds(width), options));
  });
}

void Track(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const auto& frames = DecodedFrames(width);
  TrackResult result;
  for (auto _ : state) {
    const FrameSource source = [&frames](int n) -> const cv::Mat& { return frames[n]; };
    TrackerOptions options;
    options.direction = TrackDirection::kForward;
    result = TrackLandmarks(source, static_cast<int>(frames.size()), 0, Names(), Seeds(width), options);
  }
  PerFrame(state, static_cast<int>(frames.size()));
  ErrorCounters(state, width, Tracks(result));
}

template <typename MakeTracker>
void PeerTracker(benchmark::State& state, MakeTracker make) {
  const int width = static_cast<int>(state.range(0));
  const auto& frames = DecodedFrames(width);
  const auto seeds = Seeds(width);
  const int box = static_cast<int>(std::lround(24 * width / 640.0)) | 1;
  std::vector<std::vector<Eigen::Vector2d>> tracks;
  for (auto _ : state) {
    tracks.assign(frames.size(), std::vector<Eigen::Vector2d>(7, Eigen::Vector2d(NAN, NAN)));
    std::vector<cv::Ptr<cv::Tracker>> trackers;
    std::vector<Eigen::Vector2d> offset;
    for (int i = 0; i < 7; ++i) {
      const cv::Rect rect(static_cast<int>(std::lround(seeds[i].x())) - box / 2,
                          static_cast<int>(std::lround(seeds[i].y())) - box / 2, box, box);
      auto tracker = make();
      tracker->init(frames[0], rect);
      trackers.push_back(tracker);
      offset.push_back(seeds[i] - Eigen::Vector2d(rect.x + (rect.width - 1) / 2.0, rect.y + (rect.height - 1) / 2.0));
      tracks[0][i] = seeds[i];
    }
    for (size_t f = 1; f < frames.size(); ++f)
      for (int i = 0; i < 7; ++i) {
        cv::Rect rect;
        if (trackers[i]->update(frames[f], rect))
          tracks[f][i] = Eigen::Vector2d(rect.x + (rect.width - 1) / 2.0, rect.y + (rect.height - 1) / 2.0) + offset[i];
      }
  }
  PerFrame(state, static_cast<int>(frames.size()));
  ErrorCounters(state, width, tracks);
}

void Csrt(benchmark::State& state) {
  PeerTracker(state, [] { return cv::TrackerCSRT::create(); });
}
void Kcf(benchmark::State& state) {
  PeerTracker(state, [] { return cv::TrackerKCF::create(); });
}

void SeedSearch(benchmark::State& state) {
  const auto& frames = DecodedFrames(static_cast<int>(state.range(0)));
  std::vector<cv::Mat> grey(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) cv::cvtColor(frames[i], grey[i], cv::COLOR_BGR2GRAY);
  const FrameSource source = [&grey](int n) -> const cv::Mat& { return grey.at(n); };
  int searched = 0;
  bool found = false;
  for (auto _ : state) {
    searched = 0;
    const auto result = FindSeedFrame(source, static_cast<int>(grey.size()), {}, [&searched](int done, int) { searched = done; });
    found = result.seeds.has_value();
  }
  PerFrame(state, searched);
  state.counters["frames_searched"] = searched;
  state.counters["found"] = found;
}

// A randomised scene's trial folder of a size, with or without markers (written once per process).
const fs::path& SceneTrial(int width, bool markers) {
  static std::map<std::pair<int, bool>, fs::path> dirs;
  auto it = dirs.find({width, markers});
  if (it != dirs.end()) return it->second;
  const fs::path dir = fs::temp_directory_path() / ("skjump_bench_scene_" + std::to_string(::getpid())) /
                       (std::to_string(width) + (markers ? "_markers" : "_markerless"));
  fs::create_directories(dir.parent_path());
  SynthOptions o;
  o.seed = 1003;
  o.scene = SceneStyleFor("random", o.seed);
  o.width = width;
  o.height = width == 640 ? 480 : 1024;
  o.fps = 240;
  o.markers = markers;
  ApplySceneStyle(o, {"--width", "--height", "--fps", "--markers"});
  WriteSyntheticTrial(o, dir, true);
  return dirs[{width, markers}] = dir;
}

void SceneRatio(benchmark::State& state) {
  const fs::path& dir = SceneTrial(static_cast<int>(state.range(0)), state.range(1) != 0);
  AlternateDecodeAndTrack(state, dir / "video.mp4", [&dir](VideoReader& reader, int frames) {
    const SeedPoints seeds = ReadSeedPoints(dir / "seeds.csv", -1, reader.info().width, reader.info().height, frames);
    const FrameSource source = [&reader](int n) -> const cv::Mat& { return reader.Frame(n); };
    benchmark::DoNotOptimize(TrackLandmarks(source, frames, seeds.frame, seeds.names, seeds.points, TrackerOptions{}));
  });
}

// The clip of a width as a 12-bit MRAW (the decoded grey frames widened x16), once per process.
fs::path MrawOf(int width, int frames) {
  static std::map<std::pair<int, int>, fs::path> paths;
  const auto key = std::make_pair(width, frames);
  if (paths.count(key)) return paths[key];
  const fs::path stem = ClipPath(width).parent_path() / ("clip_" + std::to_string(width) + "_" + std::to_string(frames));
  const auto& decoded = DecodedFrames(width);
  CameraFileSpec spec;
  spec.format = "mraw12";
  WriteCameraFile(
      [&](int n) {
        cv::Mat grey;
        cv::cvtColor(decoded[n % decoded.size()], grey, cv::COLOR_BGR2GRAY);
        return Widen8Bit(grey, 12);
      },
      frames, spec, stem);
  return paths[key] = fs::path(stem).replace_extension(".mraw");
}

void CameraFileRatio(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const fs::path mraw = MrawOf(width, kFrames);
  double mraw_ms = 0, mp4_ms = 0;
  int frames = 0;
  for (auto _ : state) {
    double t0 = ProcessCpuMs();
    {
      VideoReader reader(mraw, 0, VideoReader::Pixels::kGray, 0);
      for (frames = 0; reader.HasFrame(frames); ++frames) benchmark::DoNotOptimize(reader.Frame(frames).data);
    }
    mraw_ms += ProcessCpuMs() - t0;
    t0 = ProcessCpuMs();
    {
      VideoReader reader(ClipPath(width), 0, VideoReader::Pixels::kGray, size_t(64) << 20);
      for (int n = 0; reader.HasFrame(n); ++n) benchmark::DoNotOptimize(reader.Frame(n).data);
    }
    mp4_ms += ProcessCpuMs() - t0;
  }
  const double per = double(state.iterations()) * frames;
  state.counters["mraw_ms_per_frame"] = mraw_ms / per;
  state.counters["mp4_ms_per_frame"] = mp4_ms / per;
  state.counters["ratio"] = mraw_ms / mp4_ms;
}

void MrawRandomAccess(benchmark::State& state) {
  const fs::path mraw = MrawOf(640, 5000);
  VideoReader reader(mraw, 0, VideoReader::Pixels::kGray, 0);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> frame(0, reader.CountFrames() - 1);
  for (int k = 0; k < 200; ++k) benchmark::DoNotOptimize(reader.Frame(frame(rng)).data);  // page cache warm
  std::vector<double> ms;
  for (auto _ : state) {
    for (int k = 0; k < 2000; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(reader.Frame(frame(rng)).data);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p95_ms"] = ms[ms.size() * 95 / 100];
  state.counters["max_ms"] = ms.back();
}

}  // namespace

// CPU time of the whole process: FFmpeg decodes in worker threads (the calling thread's own CPU
// time, the library's default, leaves most of the decoding out and varies with how the work
// happens to be shared), and OpenCV's trackers may run in its thread pool.
BENCHMARK(Decode)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime();
BENCHMARK(DecodeTrack)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime();
BENCHMARK(Ratio)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->MinTime(4.0)->MeasureProcessCPUTime();
BENCHMARK(Track)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->MinTime(1.0)->MeasureProcessCPUTime();
BENCHMARK(Csrt)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->Iterations(1)->MeasureProcessCPUTime();
BENCHMARK(Kcf)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->Iterations(1)->MeasureProcessCPUTime();
BENCHMARK(SceneRatio)->ArgsProduct({{640, 1280}, {1, 0}})->ArgNames({"w", "markers"})->Unit(benchmark::kMillisecond)
    ->Iterations(2)->MeasureProcessCPUTime();
BENCHMARK(CameraFileRatio)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->MinTime(2.0)->MeasureProcessCPUTime();
BENCHMARK(MrawRandomAccess)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(SeedSearch)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond)->MinTime(1.0)->MeasureProcessCPUTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(fs::temp_directory_path() / ("skjump_bench_vision_" + std::to_string(::getpid())), ec);
  return 0;
}
