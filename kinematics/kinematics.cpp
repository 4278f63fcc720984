#include "kinematics/kinematics.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/error.h"
#include "kinematics/angles.h"
#include "kinematics/butterworth.h"
#include "kinematics/derivatives.h"
#include "kinematics/events.h"
#include "kinematics/gap_filling.h"

namespace skjump {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Quantities of the per-frame table after the landmark columns, in the order of docs/kinematic_quantities.md §2.
const std::vector<std::string> kQuantityOrder = {"CGx",   "CGy",   "Vx",    "Vy",      "V",     "beta",
                                                 "gamma", "alpha", "tau",   "kappa",   "theta", "epsilon",
                                                 "sigma", "knee",  "hip",   "thigh",   "shank", "foot",
                                                 "kappa_dot", "tau_dot"};

std::string Fmt(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string FrameRange(int first, int last) {
  return first == last ? "frame " + std::to_string(first)
                       : "frames " + std::to_string(first) + "-" + std::to_string(last);
}

void ValidateOptions(double fps, const KinematicsOptions& o) {
  if (!(fps > 0) || !std::isfinite(fps)) throw UsageError("--fps must be a positive number of frames per second");
  if (o.order < 1 || o.order > 8) throw UsageError("--order must be between 1 and 8 (per pass), got " + std::to_string(o.order));
  if (o.max_gap < 0) throw UsageError("--max-gap must be 0 or more frames");
  if (!std::isfinite(o.t0)) throw UsageError("--t0 must be a number of seconds");
  if (o.photocell_time && !std::isfinite(*o.photocell_time)) throw UsageError("--photocell-time must be a number");
  if (!(o.cg_end_fit >= 0 && o.cg_end_fit <= 1)) throw UsageError("--cg-end-fit must be between 0 and 1 s");
  if (!(o.event_reach >= 0 && o.event_reach <= 1)) throw std::invalid_argument("event_reach must be between 0 and 1 sample");
}

// The Butterworth design frequency of each pass for an overall cutoff.
double PerPass(double cutoff, double sample_rate, const KinematicsOptions& o) {
  return o.dual_pass_correction ? DualPassCorrectedCutoff(cutoff, sample_rate, o.order) : cutoff;
}

// Landmark names in kLandmarkNames order first, then any others in file order.
std::vector<int> OrderedLandmarks(const LandmarkSeries& series) {
  std::vector<int> order;
  for (const auto& name : kLandmarkNames)
    if (const int i = series.IndexOf(name); i >= 0) order.push_back(i);
  for (size_t i = 0; i < series.names.size(); ++i)
    if (!IsStandardLandmark(series.names[i])) order.push_back(static_cast<int>(i));
  return order;
}

struct Track {
  std::string name;
  const std::vector<double>* x = nullptr;  // filtered, on the grid (held by the table)
  const std::vector<double>* y = nullptr;
};

// Whether `split` cuts `run` into two sides of at least `min_side` samples. A shorter side (the
// feet come out from behind the barrier about a frame before the take-off) stays joined, else
// it would be dropped as too short to filter and the take-off with it.
bool CutsRun(const SampleRun& run, size_t split, size_t min_side) {
  return run.begin + min_side <= split && split + min_side <= run.end;
}

// A derivative taken on each side of `split` on its own, so that no difference spans it, where
// the split cuts the run of finite samples around it (CutsRun).
template <typename Differentiate>
Derivative SplitDerivative(const std::vector<double>& x, std::optional<size_t> split, size_t min_side,
                           Differentiate differentiate) {
  bool cuts = false;
  if (split)
    for (const SampleRun& run : FiniteRuns(x)) cuts = cuts || CutsRun(run, *split, min_side);
  if (!cuts) return differentiate(x);
  const auto at = x.begin() + static_cast<long>(*split);
  Derivative d = differentiate(std::vector<double>(x.begin(), at));
  const Derivative after = differentiate(std::vector<double>(at, x.end()));
  d.values.insert(d.values.end(), after.values.begin(), after.values.end());
  d.one_sided.insert(d.one_sided.end(), after.one_sided.begin(), after.one_sided.end());
  return d;
}

// The runs with any that `split` cuts (CutsRun) cut into [begin, split) and [split, end).
std::vector<SampleRun> SplitRuns(const std::vector<SampleRun>& runs, size_t split, size_t min_side) {
  std::vector<SampleRun> out;
  for (const SampleRun& run : runs) {
    if (CutsRun(run, split, min_side)) {
      out.push_back({run.begin, split});
      out.push_back({split, run.end});
    } else {
      out.push_back(run);
    }
  }
  return out;
}

}  // namespace

const std::vector<double>& KinematicsTable::Column(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw std::out_of_range("kinematics: no quantity '" + name + "' in this result");
  return it->second;
}

KinematicsResult ComputeKinematics(const LandmarkSeries& world, double fps, const Athlete& athlete,
                                   const KinematicsOptions& options) {
  return ComputeKinematics(world, fps, BuildVideoSegmentModel(AnthropometricTable::Winter1990(), athlete), options);
}

KinematicsResult ComputeKinematics(const LandmarkSeries& observed, double fps, const VideoSegmentModel& model,
                                   const KinematicsOptions& options) {
  ValidateOptions(fps, options);
  // Hidden landmarks of the ski set completed from rigid geometry, before gaps and filtering.
  bool all_seven = true;
  for (const auto& name : kLandmarkNames) all_seven = all_seven && observed.IndexOf(name) >= 0;
  std::optional<LandmarkCompletion> completion;
  if (options.complete_landmarks && all_seven && observed.unit == LandmarkUnit::kMetres)
    completion = CompleteHiddenLandmarks(observed, options.completion);
  const LandmarkSeries& world = completion ? completion->series : observed;
  const std::string& source = options.source;
  if (world.unit != LandmarkUnit::kMetres)
    throw std::invalid_argument("ComputeKinematics needs landmarks in metres (convert pixels with WorldLandmarks)");
  if (world.rows() < 3)
    throw InputError(source, "rows", "has " + std::to_string(world.rows()) + " frames; at least 3 are needed");

  KinematicsResult result;
  result.options = options;
  if (completion) result.completed = completion->completed;
  result.fps = fps;
  // The regular grid the rows lie on (every frame, or every k-th frame when digitised so).
  int step = 0;
  for (size_t r = 1; r < world.rows(); ++r) step = std::gcd(step, world.frames[r] - world.frames[r - 1]);
  step = std::max(step, 1);
  const long span = (static_cast<long>(world.frames.back()) - world.frames.front()) / step + 1;
  if (span > 10'000'000 || span > 1000 * static_cast<long>(world.rows()) + 100000)
    throw InputError(source, "column 'frame'", "frames " + std::to_string(world.frames.front()) + " to " +
                                                   std::to_string(world.frames.back()) + " are too sparse to analyse");
  const size_t n = static_cast<size_t>(span);
  result.frame_step = step;
  result.sample_rate = fps / step;
  const double dt = 1.0 / result.sample_rate;
  const double nyquist = result.sample_rate / 2;
  if (options.cutoff_mode == CutoffMode::kFixed) {
    if (!(options.cutoff_hz > 0 && options.cutoff_hz < nyquist))
      throw UsageError("--cutoff " + Fmt(options.cutoff_hz) + " Hz must lie between 0 and the Nyquist frequency " +
                       Fmt(nyquist) + " Hz of " + Fmt(result.sample_rate) + " samples/s");
    if (options.dual_pass_correction && !(PerPass(options.cutoff_hz, result.sample_rate, options) < nyquist * 0.999))
      throw UsageError("--cutoff with --dual-pass-correction reaches the Nyquist frequency; lower the cutoff");
  }

  KinematicsTable& table = result.frames;
  table.frames.resize(n);
  table.t.resize(n);
  for (size_t i = 0; i < n; ++i) {
    table.frames[i] = world.frames.front() + static_cast<int>(i) * step;
    table.t[i] = options.t0 + table.frames[i] / fps;
  }
  auto frame_of = [&](size_t i) { return table.frames[i]; };

  // --- Landmarks: gaps, then filtering per run -------------------------------------------------
  struct Coordinate {
    std::string landmark, name;
    std::vector<double> values;  // short gaps filled
    std::vector<SampleRun> runs;
  };
  std::vector<Coordinate> coordinates;
  for (const int li : OrderedLandmarks(world)) {
    result.landmarks.push_back(world.names[li]);
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<double> raw(n, kNaN);
      for (size_t r = 0; r < world.rows(); ++r) {
        const double v = world.points[li][r][axis];
        // A flagged sample (the tracker's q < 0.5, a DeepLabCut likelihood below it) is not
        // trusted: it is a gap like a missing one.
        const bool flagged = world.quality[li][r] < options.completion.min_quality;
        raw[(world.frames[r] - world.frames.front()) / step] = std::isfinite(v) && !flagged ? v : kNaN;
      }
      GapFilling filled = FillShortGaps(raw, options.max_gap);
      if (axis == 0)
        for (const SampleGap& gap : filled.gaps)
          result.gaps.push_back({world.names[li], frame_of(gap.begin), frame_of(gap.end - 1),
                                 static_cast<int>(gap.size()) * step, gap.filled});
      Coordinate c{world.names[li], world.names[li] + (axis == 0 ? "_x" : "_y"), std::move(filled.values), {}};
      c.runs = FiniteRuns(c.values);
      coordinates.push_back(std::move(c));
    }
  }
  // split_at_takeoff: the first sample after the (unfiltered) ankle's X crosses 0 starts new runs.
  std::optional<size_t> split;
  if (options.split_at_takeoff)
    for (const Coordinate& c : coordinates)
      if (c.name == "ankle_x")
        if (const LevelCrossing crossing = FirstUpwardCrossing(c.values, 0.0, options.event_reach); crossing.found)
          split = static_cast<size_t>(std::floor(crossing.index)) + 1;
  // The shortest run that is filtered, and so the shortest side of a split.
  const size_t min_side = static_cast<size_t>(MinimumFilterRun(options.order));
  if (split) {
    result.split_frame = frame_of(*split);
    for (Coordinate& c : coordinates) c.runs = SplitRuns(c.runs, *split, min_side);
  }
  auto pieces_of = [](const Coordinate& c, std::vector<std::vector<double>>& pieces) {
    for (const SampleRun& run : c.runs) pieces.emplace_back(c.values.begin() + run.begin, c.values.begin() + run.end);
  };
  auto residual_analysis = [&](const std::vector<std::vector<double>>& pieces, const std::string& what) {
    ResidualAnalysisOptions ro = options.residual;
    ro.order = options.order;
    ro.dual_pass_correction = options.dual_pass_correction;
    ro.edge = options.edge;
    try {
      return WinterResidualAnalysis(pieces, result.sample_rate, ro);
    } catch (const std::invalid_argument& e) {
      // Mostly a landmark the tracker lost or flagged (q < 0.5) nearly everywhere: say so.
      size_t trusted = 0, longest = 0;
      for (const auto& piece : pieces) trusted += piece.size(), longest = std::max(longest, piece.size());
      throw InputError(source, what,
                       std::string("residual analysis failed: ") + e.what() + "; " + std::to_string(trusted) + " of " +
                           std::to_string(n) + " frames trusted (tracked, quality >= 0.5), the longest run " +
                           std::to_string(longest),
                       "check the tracking of " + what + " (its seed point, the tracking report) or give a fixed --cutoff");
    }
  };
  if (options.cutoff_mode == CutoffMode::kAutoPooled) {
    std::vector<std::vector<double>> pieces;
    for (const Coordinate& c : coordinates) pieces_of(c, pieces);
    result.pooled_residual = residual_analysis(pieces, "all landmarks");
  }
  std::vector<Track> tracks;
  for (size_t ci = 0; ci < coordinates.size(); ++ci) {
    const Coordinate& c = coordinates[ci];
    if (ci % 2 == 0) tracks.push_back({c.landmark, nullptr, nullptr});
    CoordinateFilter report{c.name, kNaN, kNaN, std::nullopt};
    std::vector<double> out(n, kNaN);
    if (options.cutoff_mode == CutoffMode::kNone) {
      out = c.values;
    } else {
      double cutoff = options.cutoff_hz;
      if (const auto over = options.cutoff_override.find(c.name); over != options.cutoff_override.end()) {
        cutoff = over->second;
      } else if (options.cutoff_mode == CutoffMode::kAuto) {
        std::vector<std::vector<double>> pieces;
        pieces_of(c, pieces);
        report.residual = residual_analysis(pieces, "landmark '" + c.landmark + "'");
        cutoff = report.residual->cutoff_hz;
      } else if (options.cutoff_mode == CutoffMode::kAutoPooled) {
        cutoff = result.pooled_residual->cutoff_hz;
      }
      report.cutoff_hz = cutoff;
      report.per_pass_hz = PerPass(cutoff, result.sample_rate, options);
      for (const SampleRun& run : c.runs) {
        if (run.size() < min_side) {
          if (ci % 2 == 0)
            result.dropped.push_back({c.landmark, frame_of(run.begin), frame_of(run.end - 1),
                                      "a run of " + std::to_string(run.size()) + " frames is too short to filter (needs " +
                                          std::to_string(min_side) + ")"});
          continue;
        }
        const std::vector<double> piece(c.values.begin() + run.begin, c.values.begin() + run.end);
        const std::vector<double> y = ZeroLagLowPass(piece, options.order, report.per_pass_hz, result.sample_rate, options.edge);
        std::copy(y.begin(), y.end(), out.begin() + run.begin);
      }
    }
    result.filter.push_back(report);
    std::vector<double>& stored = table.values[c.name];
    stored = std::move(out);
    (ci % 2 == 0 ? tracks.back().x : tracks.back().y) = &stored;
    table.columns.push_back(c.name);
  }
  auto find_track = [&](std::string_view name) -> const Track* {
    for (const Track& t : tracks)
      if (t.name == name) return &t;
    return nullptr;
  };
  auto point = [&](const Track* t, size_t i) { return Eigen::Vector2d((*t->x)[i], (*t->y)[i]); };
  table.one_sided.assign(n, false);
  auto mark_one_sided = [&](const Derivative& d) {
    for (size_t i = 0; i < n; ++i)
      if (d.one_sided[i]) table.one_sided[i] = true;
  };

  // --- Centre of gravity and velocity -----------------------------------------------------------
  bool have_cg = !model.segments.empty();
  for (const VideoSegment& s : model.segments)
    for (const int end : {s.proximal, s.distal})
      if (!find_track(kLandmarkNames[end])) {
        if (have_cg)
          result.omitted.push_back("CGx, CGy, Vx, Vy, V, beta, alpha: the segment '" + s.name + "' needs landmark '" +
                                   std::string(kLandmarkNames[end]) + "'");
        have_cg = false;
      }
  if (have_cg) {
    std::vector<double> cgx(n), cgy(n);
    std::array<Eigen::Vector2d, 7> pts;
    std::array<const Track*, 7> by_index;
    for (size_t k = 0; k < kLandmarkNames.size(); ++k) by_index[k] = find_track(kLandmarkNames[k]);
    for (size_t i = 0; i < n; ++i) {
      for (size_t k = 0; k < kLandmarkNames.size(); ++k)
        pts[k] = by_index[k] ? point(by_index[k], i) : Eigen::Vector2d(kNaN, kNaN);
      const Eigen::Vector2d cg = CentreOfGravity(model, pts);
      cgx[i] = cg.x();
      cgy[i] = cg.y();
    }
    const int end_window = 2 * static_cast<int>(std::lround(options.cg_end_fit * result.sample_rate / 2)) + 1;
    auto velocity = [&](const std::vector<double>& x) { return FirstDerivativeQuadraticEnds(x, dt, end_window); };
    auto acceleration = [&](const std::vector<double>& x) { return SecondDerivative(x, dt); };
    Derivative vx = SplitDerivative(cgx, split, min_side, velocity), vy = SplitDerivative(cgy, split, min_side, velocity);
    mark_one_sided(vx);
    std::vector<double> v(n), beta(n);
    for (size_t i = 0; i < n; ++i) {
      v[i] = std::hypot(vx.values[i], vy.values[i]);
      beta[i] = DirectionDeg({vx.values[i], vy.values[i]});
    }
    UnwrapDeg(beta);
    table.values["Ax"] = std::move(SplitDerivative(cgx, split, min_side, acceleration).values);
    table.values["Ay"] = std::move(SplitDerivative(cgy, split, min_side, acceleration).values);
    table.values["CGx"] = std::move(cgx);
    table.values["CGy"] = std::move(cgy);
    table.values["Vx"] = std::move(vx.values);
    table.values["Vy"] = std::move(vy.values);
    table.values["V"] = std::move(v);
    table.values["beta"] = std::move(beta);
  }

  // --- Angles -----------------------------------------------------------------------------------
  auto direction = [&](const char* name, const char* to, const char* from) {
    const Track* a = find_track(to);
    const Track* b = find_track(from);
    if (!a || !b) {
      result.omitted.push_back(std::string(name) + ": needs landmarks '" + to + "' and '" + from + "'");
      return;
    }
    std::vector<double> angle(n);
    for (size_t i = 0; i < n; ++i) angle[i] = DirectionDeg(point(a, i) - point(b, i));
    UnwrapDeg(angle);
    table.values[name] = std::move(angle);
  };
  direction("gamma", "ski_tip", "ski_tail");
  direction("tau", "hip", "ankle");
  direction("kappa", "shoulder", "hip");
  direction("thigh", "hip", "knee");
  direction("shank", "knee", "ankle");
  direction("foot", "ankle", "toe");
  auto combine = [&](const char* name, const char* a, const char* b, double sign_b, double offset, double lowest) {
    if (!table.Has(a) || !table.Has(b)) {
      result.omitted.push_back(std::string(name) + ": needs " + a + " and " + b);
      return;
    }
    std::vector<double> out(n);
    const auto& va = table.values.at(a);
    const auto& vb = table.values.at(b);
    for (size_t i = 0; i < n; ++i) out[i] = offset + va[i] + sign_b * vb[i];
    UnwrapDeg(out, lowest);  // only shifts whole runs by 360 into the usual range
    table.values[name] = std::move(out);
  };
  combine("alpha", "gamma", "beta", -1, 0, -180);
  combine("theta", "tau", "gamma", -1, 0, -180);
  combine("epsilon", "kappa", "tau", -1, 180, 0);
  if (table.Has("epsilon")) {
    std::vector<double> sigma = table.values.at("epsilon");
    for (double& s : sigma) s = 180 - s;
    table.values["sigma"] = std::move(sigma);
  } else {
    result.omitted.push_back("sigma: needs epsilon");
  }
  auto interior = [&](const char* name, const char* a, const char* vertex, const char* b) {
    const Track* ta = find_track(a);
    const Track* tv = find_track(vertex);
    const Track* tb = find_track(b);
    if (!ta || !tv || !tb) {
      result.omitted.push_back(std::string(name) + ": needs landmarks '" + a + "', '" + vertex + "' and '" + b + "'");
      return;
    }
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = InteriorAngleDeg(point(ta, i), point(tv, i), point(tb, i));
    table.values[name] = std::move(out);
  };
  interior("knee", "hip", "knee", "ankle");
  interior("hip", "shoulder", "hip", "knee");
  for (const char* name : {"kappa", "tau", "thigh", "shank", "foot"}) {
    if (!table.Has(name)) continue;
    Derivative d = SplitDerivative(table.values.at(name), split, min_side, [&](const std::vector<double>& x) { return FirstDerivative(x, dt); });
    mark_one_sided(d);
    table.values[std::string(name) + "_dot"] = std::move(d.values);
  }
  for (const std::string& q : kQuantityOrder)
    if (table.Has(q)) table.columns.push_back(q);

  // --- Events -----------------------------------------------------------------------------------
  result.ski_trial = true;
  for (const auto& name : kLandmarkNames) result.ski_trial = result.ski_trial && find_track(name);
  if (!result.ski_trial || !table.Has("CGx")) {
    result.ski_trial = false;
    return result;
  }
  const std::vector<double>& ankle_x = table.values.at("ankle_x");
  auto sample = [&](double index) {
    EventSample s;
    s.frame = table.frames.front() + index * step;
    s.t = options.t0 + s.frame / fps;
    for (const auto& [name, series] : table.values) s.values[name] = SampleAt(series, index, options.event_reach);
    return s;
  };
  // Landmarks missing at a grid index: the unfilled gaps and dropped runs that cover it.
  auto missing_at = [&](size_t i) {
    // Landmarks sharing the same gap are named together.
    struct Reason {
      std::string what, names;
      int count = 0;
    };
    std::vector<Reason> reasons;
    auto add = [&](const std::string& what, const std::string& landmark) {
      for (Reason& r : reasons)
        if (r.what == what) {
          r.names += ", '" + landmark + "'";
          ++r.count;
          return;
        }
      reasons.push_back({what, "'" + landmark + "'", 1});
    };
    const int f = frame_of(i);
    for (const LandmarkGap& g : result.gaps)
      if (!g.filled && f >= g.first_frame && f <= g.last_frame)
        add(" missing in " + FrameRange(g.first_frame, g.last_frame) + " (" + std::to_string(g.frames) +
                " frames, longer than --max-gap " + std::to_string(options.max_gap) + ")",
            g.landmark);
    for (const DroppedRun& d : result.dropped)
      if (f >= d.first_frame && f <= d.last_frame)
        add(" unusable in " + FrameRange(d.first_frame, d.last_frame) + " (" + d.reason + ")", d.landmark);
    // Not seen yet or any more (e.g. out of the picture): neither a gap nor a dropped run.
    if (reasons.empty())
      for (const Track& t : tracks) {
        const std::vector<double>& x = *t.x;
        if (std::isfinite(x[i])) continue;
        const auto seen = [](double v) { return std::isfinite(v); };
        const auto before = std::find_if(x.rbegin() + static_cast<long>(x.size() - i), x.rend(), seen);
        const auto after = std::find_if(x.begin() + static_cast<long>(i), x.end(), seen);
        if (after == x.end() && before != x.rend())
          add(" not seen after frame " + std::to_string(frame_of(static_cast<size_t>(x.rend() - before) - 1)), t.name);
        else if (before == x.rend() && after != x.end())
          add(" not seen before frame " + std::to_string(frame_of(static_cast<size_t>(after - x.begin()))), t.name);
      }
    std::string text;
    for (const Reason& r : reasons) text += (text.empty() ? "" : "; ") + r.names + (r.count > 1 ? " are" : " is") + r.what;
    return text.empty() ? std::string("a landmark is missing there") : text;
  };
  // The first crossing of ankle X = level, or a reason why there is none.
  auto crossing_at = [&](double level, std::string& problem) -> std::optional<EventSample> {
    const LevelCrossing c = FirstUpwardCrossing(ankle_x, level, options.event_reach);
    char where[64];
    std::snprintf(where, sizeof where, "%g m", level);
    if (c.in_gap) {
      problem = std::string("the ankle's X crosses ") + where + " between frames " +
                std::to_string(frame_of(c.gap_last_before)) + " and " + std::to_string(frame_of(c.gap_first_after)) +
                ", where " + missing_at(c.gap_last_before + 1);
      return std::nullopt;
    }
    if (!c.found) {
      double first = kNaN, last = kNaN;
      for (double v : ankle_x)
        if (std::isfinite(v)) {
          if (std::isnan(first)) first = v;
          last = v;
        }
      char text[160];
      if (std::isnan(first))
        std::snprintf(text, sizeof text, "the ankle is never seen");
      else if (first >= level)
        std::snprintf(text, sizeof text, "the ankle's X is already %.3f m (>= %s) in the first frame", first, where);
      else
        std::snprintf(text, sizeof text, "the ankle's X never reaches %s (last value %.3f m)", where, last);
      problem = text;
      return std::nullopt;
    }
    EventSample s = sample(c.index);
    s.extrapolated_frames = c.extrapolated * step;
    std::string missing;
    for (const std::string& q : kQuantityOrder)
      if (table.Has(q) && !std::isfinite(s.values.at(q))) missing += (missing.empty() ? "" : ", ") + q;
    if (!missing.empty()) {
      const size_t near = static_cast<size_t>(std::lround(c.index));
      problem = std::string("at ") + where + " (frame " + std::to_string(s.frame) + ") " + missing + " are undefined: " +
                missing_at(near);
      return std::nullopt;
    }
    return s;
  };

  result.takeoff = crossing_at(0.0, result.takeoff_problem);
  if (!result.takeoff)
    result.takeoff_problem = "the take-off posture cannot be computed: " + result.takeoff_problem;

  std::optional<double> kappa0, tau0, kappa5, tau5;
  for (const double d : options.distances) {
    DistanceSample row;
    row.distance = d;
    row.sample = crossing_at(d, row.problem);
    if (row.sample) {
      auto& v = row.sample->values;
      if (result.takeoff) {
        const auto& t0v = result.takeoff->values;
        v["dVx"] = v.at("Vx") - t0v.at("Vx");
        v["dVy"] = v.at("Vy") - t0v.at("Vy");
        v["DCGy"] = v.at("CGy") - t0v.at("CGy");
      } else {
        v["dVx"] = v["dVy"] = v["DCGy"] = kNaN;
      }
      if (d == 0) kappa0 = v.at("kappa"), tau0 = v.at("tau");
      if (d == 5) kappa5 = v.at("kappa"), tau5 = v.at("tau");
    }
    result.by_distance.push_back(std::move(row));
  }
  if (kappa0 && kappa5) {
    result.delta_kappa = *kappa5 - *kappa0;
    result.delta_tau = *tau5 - *tau0;
  }

  if (options.photocell_time) {
    const double frame = (*options.photocell_time - options.t0) * fps;
    const double index = (frame - table.frames.front()) / step;
    PhotocellSample pc;
    pc.t = *options.photocell_time;
    pc.frame = frame;
    pc.knee_0m = SampleAt(table.values.at("knee"), index, options.event_reach);
    pc.hip_0m = SampleAt(table.values.at("hip"), index, options.event_reach);
    pc.minus_takeoff = result.takeoff ? pc.t - result.takeoff->t : kNaN;
    if (std::isfinite(pc.knee_0m) && std::isfinite(pc.hip_0m)) {
      result.photocell_0m = pc;
    } else if (index < 0 || index > static_cast<double>(n - 1)) {
      result.photocell_problem = "the 0 m photocell instant (frame " + std::to_string(frame) + ") is outside the video";
    } else {
      result.photocell_problem = "knee or hip undefined at the 0 m photocell instant (frame " + std::to_string(frame) +
                                 "): " + missing_at(static_cast<size_t>(std::lround(index)));
    }
  }
  return result;
}

std::vector<std::string> TakeoffPostureColumns() {
  std::vector<std::string> columns = {"t", "frame"};
  for (const std::string& q : kQuantityOrder) columns.push_back(q);
  for (const char* extra : {"knee_0m", "hip_0m", "delta_kappa", "delta_tau"}) columns.push_back(extra);
  return columns;
}

std::vector<double> TakeoffPostureRow(const KinematicsResult& result) {
  if (!result.takeoff) throw InputError("take-off posture", "", result.takeoff_problem.empty()
                                                                    ? "there is no take-off in this trial"
                                                                    : result.takeoff_problem);
  std::vector<double> row = {result.takeoff->t, result.takeoff->frame};
  for (const std::string& q : kQuantityOrder) {
    const auto it = result.takeoff->values.find(q);
    row.push_back(it == result.takeoff->values.end() ? kNaN : it->second);
  }
  row.push_back(result.photocell_0m ? result.photocell_0m->knee_0m : kNaN);
  row.push_back(result.photocell_0m ? result.photocell_0m->hip_0m : kNaN);
  row.push_back(result.delta_kappa);
  row.push_back(result.delta_tau);
  return row;
}

}  // namespace skjump
