// The force analysis against tests/data/sync/reference.json, made by make_force_reference.py
// (an independent Python + scipy implementation of the method on generated recordings whose
// physical truth is known).
#include "sync/force_analysis.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/json_file.h"
#include "sync/force_report.h"

namespace skjump {
namespace {

const std::string kData = std::string(SKJUMP_TEST_DATA_DIR) + "/sync/";

const Json& Reference() {
  static const Json json = ReadJsonFile(kData + "reference.json");
  return json;
}

const InrunProfile& Hakuba() {
  static const InrunProfile profile = InrunProfile::Load(std::string(SKJUMP_SOURCE_DIR) + "/data/hills/hakuba_k90_takeoff.json");
  return profile;
}

Athlete Jumper() {
  Athlete a;
  a.name = "reference";
  a.height = 1.75;
  a.body_mass = 61.6;
  a.total_mass = Reference().at("mass").get<double>();
  return a;
}

ForceAnalysis Analyze(const std::string& file, ForceOptions options = {}) {
  return AnalyzeForce(ReadAnalogRecording(kData + file, {}), Jumper(), Hakuba(), options);
}

// Tolerances: `tight` for the noise-free recording (the same method in two implementations),
// the issue's bounds for the noisy one.
// Fz_peak (not in the issue's list) is the maximum of a 50 Hz-filtered force, which keeps 60 %
// of the 45 Hz ski vibration of the noisy recordings (25 N): 0.4 N/kg there.
struct Bounds {
  double force, ratio, velocity, displacement, time, position, impulse, peak50;
};
constexpr Bounds kTight{1e-6, 1e-7, 1e-6, 1e-7, 1e-6, 1e-6, 1e-6, 1e-6};
constexpr Bounds kIssue{0.2, 0.01, 0.03, 0.005, 0.005, 0.05, 0.02, 0.4};

void ExpectMethod(const ForceAnalysis& a, const Json& ref, const Bounds& b, double sample) {
  ASSERT_TRUE(a.exp1 && a.exp2);
  const auto& e1 = *a.exp1;
  const auto& e2 = *a.exp2;
  EXPECT_NEAR(e1.F_mean_6_0, ref.at("F_mean_6_0").get<double>(), b.force);
  EXPECT_NEAR(e1.Fz_peak, ref.at("Fz_peak").get<double>(), b.peak50);
  EXPECT_NEAR(e1.I_6_0, ref.at("I_6_0").get<double>(), b.impulse);
  EXPECT_NEAR(e2.Fmax1, ref.at("Fmax1").get<double>(), b.force);
  EXPECT_NEAR(e2.Fmax2, ref.at("Fmax2").get<double>(), b.force);
  EXPECT_NEAR(e2.F2_F1, ref.at("F2_F1").get<double>(), b.ratio);
  EXPECT_NEAR(e2.Vmax, ref.at("Vmax").get<double>(), b.velocity);
  EXPECT_NEAR(e2.DCG_min, ref.at("DCG_min").get<double>(), b.displacement);
  EXPECT_NEAR(e2.DCG_0m, ref.at("DCG_0m").get<double>(), b.displacement);
  EXPECT_NEAR(e2.T1, ref.at("T1").get<double>(), b.time);
  EXPECT_NEAR(e2.Ts_s, ref.at("Ts_s").get<double>(), b.position);
  EXPECT_NEAR(e2.Ts_t, ref.at("Ts_t").get<double>(), b.position / 23.5);
  EXPECT_NEAR(e2.takeoff_start_t, ref.at("takeoff_start_t").get<double>(), std::max(b.time, 1e-6));
  EXPECT_NEAR(e2.takeoff_end_t, ref.at("takeoff_end_t").get<double>(), std::max(b.time, 1e-6));
  EXPECT_NEAR(e2.centrifugal_reference, ref.at("centrifugal_reference").get<double>(), 0.05);
  for (const auto& [name, t] : ref.at("photocells").items())
    EXPECT_NEAR(a.PhotocellTimeOf(name), t.get<double>(), std::max(sample, 1e-9)) << name;
}

TEST(ForceAnalysis, MatchesTheReferenceMethodOnTheNoiseFreeRecording) {
  for (const std::string rate : {"2000", "1000"}) {
    SCOPED_TRACE(rate);
    const ForceAnalysis a = Analyze("force_" + rate + ".csv");
    const Json& ref = Reference().at(rate).at("method");
    ExpectMethod(a, ref, kTight, 0);
    EXPECT_NEAR(a.recorder_time_of_pc0, ref.at("recorder_time_of_pc0").get<double>(), 1e-9);
    for (const auto& speed : a.speeds) EXPECT_NEAR(speed.v, ref.at("speeds").at(speed.name).get<double>(), 1e-9);
    EXPECT_TRUE(a.warnings.empty());
  }
}

TEST(ForceAnalysis, NoisyRecordingsStayWithinTheIssueBounds) {
  for (const std::string rate : {"2000", "1000"}) {
    SCOPED_TRACE(rate);
    const ForceAnalysis a = Analyze("force_" + rate + "_noisy.csv");
    const double sample = 1.0 / std::stod(rate);
    ExpectMethod(a, Reference().at(rate).at("method"), kIssue, sample);
  }
}

TEST(ForceAnalysis, PhotocellTimesWithinOneSampleOfTheExactInstants) {
  for (const std::string file : {"force_2000.csv", "force_2000_noisy.csv", "force_1000.csv", "force_1000_noisy.csv"}) {
    SCOPED_TRACE(file);
    const ForceAnalysis a = Analyze(file);
    const double sample = 1.0 / a.sample_rate;
    const double exact_pc0 = Reference().at("recorder_time_of_pc0").get<double>();
    EXPECT_NEAR(a.recorder_time_of_pc0, exact_pc0, sample);
    for (const auto& [name, t] : Reference().at("photocells_exact").items())
      EXPECT_NEAR(a.PhotocellTimeOf(name), t.get<double>(), sample) << name;
  }
}

// The method against the physics it measures: its biases, stated (docs/force_metrics.md §8) and bounded here.
TEST(ForceAnalysis, MethodBiasesAgainstThePhysicalTruth) {
  const ForceAnalysis a = Analyze("force_2000.csv");
  const Json& phys = Reference().at("physical");
  const auto& e2 = *a.exp2;
  EXPECT_NEAR(e2.Fmax2, phys.at("Fmax2").get<double>(), 0.6);   // filter overshoot at the release
  EXPECT_NEAR(e2.Fmax1, phys.at("Fmax1").get<double>(), 0.8);   // the smoothed centrifugal step
  EXPECT_LT(e2.Fmax1, phys.at("Fmax1").get<double>());
  EXPECT_NEAR(e2.Vmax, phys.at("Vmax").get<double>(), 0.08);    // the ramp deficit after Ts
  EXPECT_LT(e2.Vmax, phys.at("Vmax").get<double>());
  EXPECT_NEAR(e2.DCG_min, phys.at("DCG_min").get<double>(), 0.012);
  EXPECT_NEAR(e2.T1, phys.at("T1").get<double>(), 0.015);
  EXPECT_NEAR(a.exp1->I_6_0, phys.at("I_6_0").get<double>(), 0.01);
  EXPECT_NEAR(a.exp1->F_mean_6_0, phys.at("F_mean_6_0").get<double>(), 0.05);
  // Ts sits in the loading ramp, as in the study (9.53 to 9.40 m).
  EXPECT_GT(e2.Ts_s, 9.40);
  EXPECT_LT(e2.Ts_s, 9.53);
}

TEST(ForceAnalysis, TheCurveHoldsTheNetForceAndTheNormalisedTime) {
  const ForceAnalysis a = Analyze("force_2000.csv");
  const ForceCurve& c = a.curve;
  const auto& e2 = *a.exp2;
  ASSERT_EQ(c.t.size(), 3000u);
  for (size_t k = 0; k < c.t.size(); ++k) {
    EXPECT_NEAR(c.F_rel[k], (c.Fa_filtered[k] - a.weight) / a.mass, 1e-9);
    if (c.t[k] > e2.takeoff_start_t && c.t[k] < e2.takeoff_end_t) {
      EXPECT_GT(c.takeoff_pct[k], 0);
      EXPECT_LT(c.takeoff_pct[k], 100);
    }
    if (c.s[k] < 6.2 && c.s[k] > 0) {
      EXPECT_EQ(c.centrifugal[k], 0.0);
    }
    if (c.s[k] > 6.3 && c.s[k] < 10) {
      EXPECT_NEAR(c.centrifugal[k], e2.centrifugal_reference, 0.1);
    }
  }
  const std::string csv = ForceCurveCsv(a);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,t_recorder,s,speed,Fa,Fa_filtered,F,F_rel,centrifugal,v,DCG,takeoff_pct");
}

// A dip below body weight where the curve's centrifugal load ends is not the end of the take-off.
TEST(ForceAnalysis, TheTakeoffEndsAtTheLastFallThroughBodyWeight) {
  AnalogRecording r = ReadAnalogRecording(kData + "force_2000.csv", {});
  const ForceAnalysis clean = AnalyzeForce(r, Jumper(), Hakuba(), {});
  const double t0 = clean.recorder_time_of_pc0;
  for (size_t k = 0; k < r.size(); ++k)
    if (r.t[k] - t0 > -0.27 && r.t[k] - t0 < -0.23) r.Fa[k] = 0.8 * clean.weight;
  const ForceAnalysis dip = AnalyzeForce(r, Jumper(), Hakuba(), {});
  EXPECT_NEAR(dip.exp2->takeoff_end_t, clean.exp2->takeoff_end_t, 1e-6);
  EXPECT_GT(dip.exp2->takeoff_end_t, -0.05);
  EXPECT_NEAR(dip.exp2->takeoff_start_t, clean.exp2->takeoff_start_t, 1e-6);
}

TEST(ForceAnalysis, OneProtocolOnly) {
  ForceOptions options;
  options.protocol = ForceProtocol::kExperiment1;
  const ForceAnalysis a1 = Analyze("force_2000.csv", options);
  EXPECT_TRUE(a1.exp1.has_value());
  EXPECT_FALSE(a1.exp2.has_value());
  EXPECT_EQ(a1.curve.cutoff, 50);
  options.protocol = ForceProtocol::kExperiment2;
  const ForceAnalysis a2 = Analyze("force_2000.csv", options);
  EXPECT_FALSE(a2.exp1.has_value());
  EXPECT_TRUE(a2.exp2.has_value());
  EXPECT_EQ(ParseForceProtocol("experiment_1"), ForceProtocol::kExperiment1);
  EXPECT_THROW(ParseForceProtocol("exp3"), UsageError);
}

TEST(ForceAnalysis, TheFilterCutoffIsAnOption) {
  ForceOptions options;
  options.cutoff_exp2 = 40;
  const ForceAnalysis a = Analyze("force_2000.csv", options);
  // A wider filter keeps more of the centrifugal step: Fmax1 comes nearer the physical value.
  const ForceAnalysis standard = Analyze("force_2000.csv");
  EXPECT_GT(a.exp2->Fmax1, standard.exp2->Fmax1);
  options.cutoff_exp2 = 1500;  // above Nyquist
  EXPECT_THROW(Analyze("force_2000.csv", options), UsageError);
}

// Bad recordings made from the reference by small edits.
AnalogRecording Base() { return ReadAnalogRecording(kData + "force_2000.csv", {}); }

std::string ErrorOf(const AnalogRecording& r) {
  try {
    AnalyzeForce(r, Jumper(), Hakuba(), {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ForceAnalysis, RefusesImplausibleRecordings) {
  {
    AnalogRecording r = Base();
    auto& pc0 = r.photocells[static_cast<size_t>(r.PhotocellIndex("pc0"))];
    std::fill(pc0.begin(), pc0.end(), 5.0);
    const std::string m = ErrorOf(r);
    EXPECT_NE(m.find("pc0"), std::string::npos) << m;
    EXPECT_NE(m.find("never switches"), std::string::npos) << m;
  }
  {
    AnalogRecording r = Base();
    const int i = r.PhotocellIndex("pc0");
    r.photocells.erase(r.photocells.begin() + i);
    r.photocell_names.erase(r.photocell_names.begin() + i);
    r.photocell_s.erase(r.photocell_s.begin() + i);
    EXPECT_NE(ErrorOf(r).find("no 0 m photocell"), std::string::npos);
  }
  {
    AnalogRecording r = Base();
    for (double& f : r.Fa) f /= 250.0;  // volts
    const std::string m = ErrorOf(r);
    EXPECT_NE(m.find("volts"), std::string::npos) << m;
  }
  {
    AnalogRecording r = Base();
    for (size_t k = 100; k < 140; ++k) r.Fa[k] = -200;  // a tare error
    EXPECT_NE(ErrorOf(r).find("negative beyond the noise"), std::string::npos);
  }
  {
    AnalogRecording r = Base();
    std::swap(r.photocells[0], r.photocells[1]);  // pc12 and pc10 swapped
    EXPECT_NE(ErrorOf(r).find("swapped"), std::string::npos);
  }
}

TEST(ForceAnalysis, JsonUsesTheSpecNames) {
  const AnalogRecording r = Base();
  const ForceOptions options;
  const ForceAnalysis a = AnalyzeForce(r, Jumper(), Hakuba(), options);
  const Json json = ForceAnalysisToJson(a, r, options);
  for (const char* key : {"F_mean_6_0", "Fz_peak", "I_6_0", "Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m",
                          "Ts_s", "Ts_t", "photocells", "speeds", "recorder_time_of_pc0", "mass"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_DOUBLE_EQ(json.at("Vmax").get<double>(), a.exp2->Vmax);
  EXPECT_DOUBLE_EQ(json.at("photocells").at("pc0").get<double>(), 0.0);
}

}  // namespace
}  // namespace skjump
