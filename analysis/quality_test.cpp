#include "analysis/quality.h"

#include <gtest/gtest.h>

#include "analysis/analyze_trial.h"
#include "analysis/report_html.h"

namespace skjump {
namespace {

// A clean analysis: equipment carried, a take-off inside the data, every row sampled, force and
// a sync check that agrees.
TrialAnalysis CleanAnalysis() {
  TrialAnalysis a;
  a.trial.athlete.name = "A";
  a.trial.athlete.equipment.push_back({"skis", "skis", 4.0, 0.0, 0.0, "ski_tail"});
  a.landmark_source = "landmarks file";
  a.pixels = LandmarkSeries::Empty({"hip"}, {0, 1, 2}, LandmarkUnit::kPixels);
  for (auto& p : a.pixels.points[0]) p = Eigen::Vector2d(1, 2);
  a.kinematics.takeoff = EventSample{};
  a.kinematics.photocell_0m = PhotocellSample{};
  DistanceSample row;
  row.distance = 1;
  row.sample = EventSample{};
  a.kinematics.by_distance.push_back(row);
  a.recording = AnalogRecording{};
  a.force = ForceAnalysis{};
  a.sync = SyncCheck{};
  return a;
}

std::vector<std::string> Codes(const std::vector<QualityItem>& items) {
  std::vector<std::string> codes;
  for (const auto& item : items) codes.push_back(item.code);
  return codes;
}

const QualityItem* Find(const std::vector<QualityItem>& items, const std::string& code) {
  for (const auto& item : items)
    if (item.code == code) return &item;
  return nullptr;
}

TEST(Quality, CleanAnalysisHasNoItems) {
  const auto items = QualityOf(CleanAnalysis());
  EXPECT_TRUE(items.empty()) << ::testing::PrintToString(Codes(items));
  EXPECT_EQ(QualityHeadline(QualityJson(items)), "Quality: 0 warnings, 0 notes");
}

TEST(Quality, EveryCalibrationWarningBecomesAnItemWithItsKind) {
  TrialAnalysis a = CleanAnalysis();
  a.calibration.report.warnings = {
      "the field of view extends far beyond the control points (they cover X -1..1 m): positions out there are extrapolated",
      "the control points show lens distortion (k1 -0.08 +- 0.001): without it fitted, ...; use --distortion k1",
      "control-point residuals reach 2.5 px: a misplaced point, or lens distortion (try --distortion k1)",
      "only tags 0, 1, 2 of the frame's four were found",
      "the refinement did not converge; the result may be inaccurate",
      "something new the calibration says"};
  a.calibration.report.clip_skipped = {"frame 3: blurred"};
  a.calibration.report.clip_frames_read = 10;
  const auto items = QualityOf(a);
  EXPECT_EQ(Codes(items), (std::vector<std::string>{"calibration_extrapolation", "lens_distortion", "calibration_residuals",
                                                    "calibration_tags_missing", "calibration_not_converged",
                                                    "calibration_warning", "calibration_frames_skipped"}));
  EXPECT_EQ(items[1].message, a.calibration.report.warnings[1]);
  EXPECT_EQ(items[1].stage, "calibration");
  EXPECT_EQ(items[1].severity, "warning");
  EXPECT_EQ(items.back().severity, "note");
}

TEST(Quality, TrackingLossesAndFlagsPerLandmark) {
  TrialAnalysis a = CleanAnalysis();
  TrackResult tracking;
  tracking.series = LandmarkSeries::Empty({"ski_tip", "hip"}, {0, 1, 2, 3}, LandmarkUnit::kPixels);
  PointTrackReport tip;
  tip.name = "ski_tip";
  tip.frames_tracked = 3;
  tip.frames_lost = 1;
  tip.frames_flagged = 2;
  PointTrackReport hip;
  hip.name = "hip";
  hip.frames_tracked = 4;
  hip.seed_problem = "the seed is not on the athlete";
  tracking.points = {tip, hip};
  tracking.warnings = {"no joint markers found"};
  a.tracking = tracking;
  a.pixels.points[0][1] = Eigen::Vector2d(NAN, NAN);  // tracked: the tracker's counts are used, not these
  const auto items = QualityOf(a);
  EXPECT_EQ(Codes(items), (std::vector<std::string>{"tracking_lost", "tracking_flagged", "tracking_seed", "tracking_warning"}));
  EXPECT_EQ(items[0].landmark, "ski_tip");
  EXPECT_EQ(items[0].frames, 1);
  EXPECT_NE(items[0].message.find("ski_tip lost in 1 of 4 frames (frames 0-3)"), std::string::npos) << items[0].message;
  EXPECT_EQ(items[0].severity, "note") << "every row missing counts as the clip's ends";
  EXPECT_EQ(items[1].frames, 2);
  EXPECT_EQ(items[1].severity, "warning") << "2 of 3 tracked frames flagged";
  EXPECT_EQ(items[2].landmark, "hip");
}

TEST(Quality, AFewFlaggedFramesAreANoteManyAWarning) {
  const std::vector<std::pair<int, std::string>> cases = {{1, "note"}, {3, "note"}, {4, "warning"}, {40, "warning"}};
  for (const auto& [flagged, severity] : cases) {
    TrialAnalysis a = CleanAnalysis();
    TrackResult tracking;
    tracking.series = LandmarkSeries::Empty({"knee"}, {0, 1}, LandmarkUnit::kPixels);
    PointTrackReport knee;
    knee.name = "knee";
    knee.frames_tracked = 157;
    knee.frames_flagged = flagged;
    tracking.points = {knee};
    a.tracking = tracking;
    const auto items = QualityOf(a);
    ASSERT_EQ(Codes(items), std::vector<std::string>{"tracking_flagged"});
    EXPECT_EQ(items[0].severity, severity) << flagged << " of 157 frames flagged";
  }
}

TEST(Quality, TrackingLossBetweenTrackedFramesIsAWarningAtTheEndsANote) {
  TrialAnalysis a = CleanAnalysis();
  TrackResult tracking;
  tracking.series = LandmarkSeries::Empty({"knee", "toe"}, {0, 1, 2, 3, 4}, LandmarkUnit::kPixels);
  for (size_t i = 0; i < 5; ++i) tracking.series.points[0][i] = tracking.series.points[1][i] = Eigen::Vector2d(10, 20);
  tracking.series.points[0][2] = Eigen::Vector2d(NAN, NAN);  // knee: lost between tracked frames
  tracking.series.points[1][0] = tracking.series.points[1][4] = Eigen::Vector2d(NAN, NAN);  // toe: the ends
  PointTrackReport knee, toe;
  knee.name = "knee", toe.name = "toe";
  knee.frames_lost = 1, toe.frames_lost = 2;
  tracking.points = {knee, toe};
  a.tracking = tracking;
  const auto items = QualityOf(a);
  ASSERT_EQ(Codes(items), (std::vector<std::string>{"tracking_lost", "tracking_lost"}));
  EXPECT_EQ(items[0].severity, "warning");
  EXPECT_EQ(items[1].severity, "note");
  EXPECT_NE(items[1].message.find("at the clip's start or end only"), std::string::npos) << items[1].message;
}

TEST(Quality, FramesMissingInALandmarkFile) {
  TrialAnalysis a = CleanAnalysis();
  a.pixels.points[0][1] = Eigen::Vector2d(NAN, NAN);
  const auto items = QualityOf(a);
  ASSERT_EQ(Codes(items), std::vector<std::string>{"landmark_missing"});
  EXPECT_EQ(items[0].landmark, "hip");
  EXPECT_EQ(items[0].frames, 1);
  EXPECT_EQ(items[0].stage, "landmarks");
  EXPECT_NE(items[0].message.find("hip missing in 1 of 3 frames of the landmarks file (frames 1)"), std::string::npos)
      << items[0].message;
}

TEST(Quality, KinematicsCompletionGapsAndOmissions) {
  TrialAnalysis a = CleanAnalysis();
  CompletedLandmark tail;
  tail.landmark = "ski_tail";
  tail.method = "rigid ski group (toe, ski_tip)";
  tail.frames = {10, 11, 12};
  CompletedLandmark ankle;
  ankle.landmark = "ankle";
  ankle.problem = "only 4 frames with knee, ankle and toe seen";
  a.kinematics.completed = {tail, ankle};
  a.kinematics.gaps = {{"knee", 5, 7, 3, true}, {"toe", 20, 40, 21, false}};
  a.kinematics.dropped = {{"shoulder", 50, 52, "too short to filter"}};
  a.kinematics.omitted = {"sigma: needs epsilon"};
  const auto items = QualityOf(a);
  EXPECT_EQ(Codes(items), (std::vector<std::string>{"landmark_completed", "landmark_completion_failed", "landmark_gap",
                                                    "landmark_gap", "landmark_run_dropped", "quantity_omitted"}));
  EXPECT_EQ(items[0].severity, "note");
  EXPECT_EQ(items[0].frames, 3);
  EXPECT_EQ(items[0].landmark, "ski_tail");
  EXPECT_EQ(items[2].severity, "note");     // filled
  EXPECT_EQ(items[3].severity, "warning");  // not filled
  EXPECT_EQ(items[3].frames, 21);
  EXPECT_EQ(items[4].frames, 3);
}

TEST(Quality, EventsMissingOrExtrapolated) {
  TrialAnalysis a = CleanAnalysis();
  a.kinematics.takeoff->extrapolated_frames = 0.6;
  a.kinematics.by_distance[0].sample->extrapolated_frames = 0.2;
  DistanceSample missing;
  missing.distance = 4;
  missing.problem = "the ankle's X crosses 4 m between frames 180 and 184, where shoulder is not seen after frame 179";
  a.kinematics.by_distance.push_back(missing);
  a.kinematics.photocell_0m.reset();
  a.kinematics.photocell_problem = "knee or hip undefined at the 0 m photocell instant (frame 3)";
  const auto items = QualityOf(a);
  EXPECT_EQ(Codes(items), (std::vector<std::string>{"event_extrapolated", "event_extrapolated", "by_distance_missing",
                                                    "photocell_posture_missing"}));
  EXPECT_EQ(items[0].frames, 1);
  EXPECT_EQ(items[2].landmark, "shoulder");
  EXPECT_NE(items[2].message.find("no values at 4 m"), std::string::npos) << items[2].message;
  DistanceSample beyond;
  beyond.distance = 5;
  beyond.problem = "the ankle's X never reaches 5 m (last value 4.841 m)";
  DistanceSample undefined;
  undefined.distance = 3;
  undefined.problem = "at 3 m (frame 160.2) knee, hip are undefined: 'toe' is not seen after frame 159";
  a.kinematics.by_distance = {beyond, undefined};
  const auto rows = QualityOf(a);
  EXPECT_EQ(Find(rows, "by_distance_missing")->landmark, "ankle");
  EXPECT_EQ(rows[rows.size() - 2].landmark, "toe");

  a.kinematics.takeoff.reset();
  a.kinematics.takeoff_problem = "the take-off posture cannot be computed: the ankle is never seen";
  const auto without = QualityOf(a);
  ASSERT_NE(Find(without, "takeoff_missing"), nullptr);
  EXPECT_EQ(Find(without, "takeoff_missing")->message, a.kinematics.takeoff_problem);
  EXPECT_EQ(Find(without, "takeoff_missing")->landmark, "ankle");
}

TEST(Quality, ForceSyncAndEquipment) {
  TrialAnalysis a = CleanAnalysis();
  a.recording->warnings = {"t has 3 gaps; interpolated linearly"};
  a.force->warnings = {"the force never falls back to body weight: no 100 % of the take-off time"};
  a.sync->flagged = true;
  a.sync->disagreement_ms = 6.2;
  a.trial.athlete.equipment.clear();
  auto items = QualityOf(a);
  EXPECT_EQ(Codes(items), (std::vector<std::string>{"force_warning", "force_warning", "sync_flagged", "no_equipment"}));
  EXPECT_NE(items[2].message.find("+6.20 ms"), std::string::npos) << items[2].message;

  a.sync.reset();
  a.sync_problem = "no video take-off instant to compare with the 0 m photocell";
  EXPECT_NE(Find(QualityOf(a), "sync_missing"), nullptr);

  a.force.reset();
  a.recording.reset();
  items = QualityOf(a);
  ASSERT_NE(Find(items, "force_missing"), nullptr);
  EXPECT_EQ(Find(items, "force_missing")->severity, "note");
  EXPECT_EQ(Find(items, "sync_missing"), nullptr);  // nothing to check without a force recording
}

TEST(Quality, JsonAndHeadline) {
  TrialAnalysis a = CleanAnalysis();
  a.pixels.points[0][0] = Eigen::Vector2d(NAN, NAN);
  a.kinematics.omitted = {"sigma: needs epsilon"};
  const Json json = QualityJson(QualityOf(a));
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[0].at("code"), "landmark_missing");
  EXPECT_EQ(json[0].at("landmark"), "hip");
  EXPECT_EQ(json[0].at("frames"), 1);
  EXPECT_FALSE(json[1].contains("landmark"));
  EXPECT_FALSE(json[1].contains("frames"));
  EXPECT_EQ(QualityHeadline(json), "Quality: 1 warning, 1 note");
}

TEST(Quality, ReportShowsTheBoxAtTheTopEscaped) {
  TrialReportInput input;
  input.results = {{"trial", {{"athlete", {{"name", "A"}}}}},
                   {"quality", Json::array({{{"code", "lens_distortion"}, {"stage", "calibration"}, {"severity", "warning"},
                                             {"message", "k1 <-0.08>"}}})}};
  input.series = Json::object();
  const std::string html = RenderTrialReport(input);
  const size_t box = html.find("id=\"quality\"");
  ASSERT_NE(box, std::string::npos);
  EXPECT_LT(box, html.find("<h2>Athlete and trial</h2>"));
  EXPECT_NE(html.find("Quality: 1 warning, 0 notes"), std::string::npos);
  EXPECT_NE(html.find("data-code=\"lens_distortion\""), std::string::npos);
  EXPECT_NE(html.find("k1 &lt;-0.08&gt;"), std::string::npos);
}

}  // namespace
}  // namespace skjump
