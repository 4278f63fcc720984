#include "vision/seed_frame_search.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/landmarks.h"
#include "core/string_printf.h"
#include "vision/marker_detector.h"

namespace skjump {
namespace {

struct Candidate {
  int frame = -1;
  MarkerAssignment assignment;
  int blobs = 0;
};

// Why examined frames did not qualify, for the message when none does.
struct Rejections {
  int too_few = 0, most_blobs = 0, cluttered = 0, weak = 0, unordered = 0, at_edge = 0, unstable = 0;

  std::string Text(int examined, int max_blobs) const {
    std::string text = examined == 1 ? std::string("the frame examined does not show")
                                     : StringPrintf("none of the %d frames examined shows", examined);
    text += " the seven joint markers (bright discs in dark rings):";
    auto add = [&text](int count, const std::string& what) {
      if (count > 0) text += StringPrintf(" %d %s;", count, what.c_str());
    };
    add(too_few, StringPrintf("with fewer than seven marker-like blobs (at most %d)", most_blobs));
    add(cluttered, StringPrintf("with more than %d blobs (clutter)", max_blobs));
    add(weak, "where no seven blobs stand out from the rest");
    add(unordered, "without a body-like ordering of the blobs");
    add(at_edge, "with a marker at the image edge");
    add(unstable, "whose markers are not found again on the frames before and after");
    text.pop_back();
    return text;
  }
};

// Marker-like blobs of the static scene (clouds, texture, signs): found at the same place in
// most of the frames sampled over the clip, where the athlete's markers move on.
std::vector<Eigen::Vector2d> StaticBlobs(const std::vector<const std::vector<MarkerFit>*>& samples, double tolerance) {
  std::vector<Eigen::Vector2d> found;
  if (samples.size() < 4) return found;
  for (size_t a = 0; a < samples.size(); ++a)
    for (const MarkerFit& blob : *samples[a]) {
      int seen = 0;
      for (size_t b = 0; b < samples.size(); ++b)
        for (const MarkerFit& other : *samples[b])
          if (b != a && (other.centre - blob.centre).norm() <= tolerance) {
            ++seen;
            break;
          }
      const bool known = std::any_of(found.begin(), found.end(), [&](const auto& p) { return (p - blob.centre).norm() <= tolerance; });
      if (!known && 3 * seen >= static_cast<int>(samples.size() - 1)) found.push_back(blob.centre);
    }
  return found;
}

bool Better(const Candidate& a, const Candidate& b) {
  if (std::abs(a.assignment.cost - b.assignment.cost) > 1e-9) return a.assignment.cost < b.assignment.cost;
  return a.blobs < b.blobs;
}

// The same seven named again one frame away, each within max_step ski lengths.
bool Confirmed(const Candidate& c, const std::optional<Candidate>& next, const SeedSearchOptions& options) {
  if (!next) return false;
  const auto& p = c.assignment.points;
  const double ski = (p[5] - p[6]).norm();
  for (size_t i = 0; i < p.size(); ++i)
    if ((next->assignment.points[i] - p[i]).norm() > options.max_step * ski) return false;
  return true;
}

class Scan {
 public:
  Scan(const FrameSource& frames, int frame_count, const SeedSearchOptions& options, const SeedSearchProgress& progress)
      : frames_(frames), frame_count_(frame_count), options_(options), progress_(progress) {}

  // The static scene's blobs, from frames spread over the whole clip.
  void LearnBackground(int samples) {
    std::vector<const std::vector<MarkerFit>*> lists;
    const int n = std::min(samples, frame_count_);
    Plan(n);
    for (int i = 0; i < n; ++i) lists.push_back(&Blobs(static_cast<int>((i + 0.5) * frame_count_ / n)));
    scale_ = frames_(0).cols / 640.0;
    background_ = StaticBlobs(lists, 2.0 * scale_);
  }

  // Evaluates a frame once; returns its candidate if it qualifies.
  const std::optional<Candidate>& At(int frame) {
    auto found = evaluated_.find(frame);
    if (found != evaluated_.end()) return found->second;
    std::vector<MarkerFit> blobs;
    for (const MarkerFit& blob : Blobs(frame))
      if (std::none_of(background_.begin(), background_.end(), [&](const auto& p) { return (p - blob.centre).norm() <= 2.0 * scale_; }))
        blobs.push_back(blob);
    return evaluated_[frame] = Examine(blobs, frames_(frame).size(), frame);
  }
  void Plan(int more) { planned_ += more; }

  // The best qualifying candidate evaluated so far, skipping `refused` frames.
  std::optional<Candidate> Best(const std::vector<int>& refused) const {
    std::optional<Candidate> best;
    for (const auto& [frame, candidate] : evaluated_)
      if (candidate && std::find(refused.begin(), refused.end(), frame) == refused.end() && (!best || Better(*candidate, *best)))
        best = candidate;
    return best;
  }
  int examined() const { return static_cast<int>(evaluated_.size()); }  // as seed frames
  Rejections& why() { return why_; }

 private:
  const std::vector<MarkerFit>& Blobs(int frame) {
    auto found = blobs_.find(frame);
    if (found != blobs_.end()) return found->second;
    const cv::Mat& image = frames_(frame);
    const double scale = image.cols / 640.0;  // the marker sizes of the default 640x480 view
    auto& blobs = blobs_[frame] = FindMarkers(image, 1.0 * scale, 12 * scale, options_.min_contrast, 40);
    if (progress_) progress_(static_cast<int>(blobs_.size()), planned_);
    return blobs;
  }

  std::optional<Candidate> Examine(const std::vector<MarkerFit>& blobs, const cv::Size& size, int frame) {
    const int count = static_cast<int>(blobs.size());
    if (count < 7) {
      ++why_.too_few;
      why_.most_blobs = std::max(why_.most_blobs, count);
      return std::nullopt;
    }
    if (count > options_.max_blobs) {
      ++why_.cluttered;
      return std::nullopt;
    }
    // Painted markers are far brighter in their rings than anything else marker-like (a limb's
    // edge, snow glint): the seven strongest must stand out from the eighth.
    if (count > 7 && blobs[6].contrast < options_.stand_out * blobs[7].contrast) {
      ++why_.weak;
      return std::nullopt;
    }
    std::optional<MarkerAssignment> assignment = AssignMarkersWithCost(blobs, options_.jump_side);
    if (!assignment) {
      ++why_.unordered;
      return std::nullopt;
    }
    const double margin = options_.border * scale_;
    for (const Eigen::Vector2d& p : assignment->points)
      if (p.x() < margin || p.y() < margin || p.x() > size.width - 1 - margin || p.y() > size.height - 1 - margin) {
        ++why_.at_edge;
        return std::nullopt;
      }
    return Candidate{frame, std::move(*assignment), count};
  }

  const FrameSource& frames_;
  int frame_count_;
  const SeedSearchOptions& options_;
  const SeedSearchProgress& progress_;
  std::map<int, std::vector<MarkerFit>> blobs_;
  std::map<int, std::optional<Candidate>> evaluated_;
  std::vector<Eigen::Vector2d> background_;
  double scale_ = 1;
  Rejections why_;
  int planned_ = 0;
};

// Grids of falling step over [first, last] until some frame qualifies or the finest grid is
// done. A seed frame needs its two neighbours to qualify too (three frames in a row), and a grid
// of step 2 lands in any such run, so the finest grid has step 2 (1 for a range of 3 or less).
void CoarsePasses(Scan& scan, int first, int last, int coarse_frames) {
  const int range = last - first + 1;
  const int finest = range > 3 ? 2 : 1;
  int step = std::max(finest, range / std::max(1, coarse_frames));
  for (;;) {
    scan.Plan(range / step);
    for (int frame = first + step / 2; frame <= last; frame += step) scan.At(frame);
    if (scan.Best({}) || step == finest) return;
    step = std::max(finest, step / 4);
  }
}

// Halving steps around the best frame: a neighbour with a better fit replaces it.
void Refine(Scan& scan, int first, int last, int step) {
  std::optional<Candidate> best = scan.Best({});
  for (int s = std::max(1, step / 2); best && s >= 1; s /= 2) {
    const int centre = best->frame;
    scan.Plan(2);
    for (int frame : {centre - s, centre + s})
      if (frame >= first && frame <= last) scan.At(frame);
    best = scan.Best({});
    if (s == 1) break;
  }
}

}  // namespace

SeedFrameSearch FindSeedFrame(const FrameSource& frames, int frame_count, const SeedSearchOptions& options,
                              const SeedSearchProgress& progress, int first, int last) {
  SeedFrameSearch result;
  first = std::clamp(first < 0 ? 0 : first, 0, std::max(0, frame_count - 1));
  last = std::clamp(last < 0 ? frame_count - 1 : last, first, std::max(0, frame_count - 1));
  if (frame_count <= 0) {
    result.problem = "the clip has no frames";
    return result;
  }
  Scan scan(frames, frame_count, options, progress);
  scan.LearnBackground(options.background_frames);
  CoarsePasses(scan, first, last, options.coarse_frames);
  Refine(scan, first, last, std::max(1, (last - first + 1) / std::max(1, options.coarse_frames)));
  std::vector<int> refused;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const std::optional<Candidate> best = scan.Best(refused);
    if (!best) break;
    bool confirmed = true;  // by the frames before and after, where the clip has them
    for (const int neighbour : {best->frame - 1, best->frame + 1})
      if (neighbour >= 0 && neighbour < frame_count && confirmed) confirmed = Confirmed(*best, scan.At(neighbour), options);
    if (confirmed) {
      AutoSeeds seeds;
      seeds.frame = best->frame;
      seeds.names.assign(kLandmarkNames.begin(), kLandmarkNames.end());
      seeds.points = best->assignment.points;
      seeds.cost = best->assignment.cost;
      seeds.side = best->assignment.side;
      seeds.blobs = best->blobs;
      result.seeds = seeds;
      break;
    }
    ++scan.why().unstable;
    refused.push_back(best->frame);
  }
  result.frames_examined = scan.examined();
  if (!result.seeds) result.problem = scan.why().Text(scan.examined(), options.max_blobs);
  return result;
}

}  // namespace skjump
