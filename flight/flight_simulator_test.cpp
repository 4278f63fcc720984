#include "flight/flight_simulator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/csv.h"

#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"
#include "flight/flight_model.h"
#include "flight/hill_profile_io.h"
#include "flight/time_function_aero_io.h"

namespace skjump::flight {
namespace {

HillProfile Line(double slope, double x0 = 0.0, double y0 = -3.0, double x1 = 200.0) {
  HillPiece p;
  p.type = HillPiece::Type::kLine;
  p.x_min = x0;
  p.x_max = x1;
  p.slope = slope;
  p.x_ref = x0;
  p.y_ref = y0;
  return HillProfile("test line", {p});
}

AeroAtTime NoAir() {
  return [](double) { return AeroSample{}; };
}

TEST(FlightEquations, RightHandSideOfEquations10To15) {
  const FlightState s{1, 2, 20, -5};
  const double V = std::hypot(20.0, -5.0), beta = std::atan2(-5.0, 20.0);
  const double L = 0.5 * 1.225 * V * V * 0.6, D = 0.5 * 1.225 * V * V * 0.5;
  const FlightStateRate r = FlightDerivative(s, 0.6, 0.5, 72.1, 1.225, 9.81);
  EXPECT_DOUBLE_EQ(r.dx, 20);
  EXPECT_DOUBLE_EQ(r.dy, -5);
  EXPECT_NEAR(r.dVx, (-D * std::cos(beta) - L * std::sin(beta)) / 72.1, 1e-12);
  EXPECT_NEAR(r.dVy, (-D * std::sin(beta) + L * std::cos(beta)) / 72.1 - 9.81, 1e-12);
}

TEST(FlightSimulator, WithoutAirItIsTheExactParabolaAndLandingOnALine) {
  const FlightState start{0.4, 0.7, 25.0, -2.0};
  const HillProfile hill = Line(-0.6);
  const Trajectory tr = SimulateFlight(start, NoAir(), hill);
  for (double t : {0.2, 0.6, 1.0, 2.0}) {
    const TrajectoryPoint& p = tr.At(t);
    EXPECT_NEAR(p.CGx, 0.4 + 25 * t, 1e-10);  // RK4 is exact for polynomials of degree <= 4
    EXPECT_NEAR(p.CGy, 0.7 - 2 * t - 0.5 * 9.81 * t * t, 1e-10);
    EXPECT_NEAR(p.Vy, -2 - 9.81 * t, 1e-10);
  }
  // Landing: 0.7 - 2t - 4.905 t^2 = -3 - 0.6 (0.4 + 25 t)
  const double a = 4.905, b = 2 - 15, c = -(0.7 + 3 + 0.24);
  const double t_land = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  EXPECT_NEAR(tr.landing.t, t_land, 1e-9);
  EXPECT_NEAR(tr.landing.x, 0.4 + 25 * t_land, 1e-8);
  EXPECT_NEAR(tr.landing.distance, tr.landing.x * std::sqrt(1 + 0.36), 1e-8);
  EXPECT_DOUBLE_EQ(tr.landing.distance_rounded, RoundDownToStep(tr.landing.distance));
  EXPECT_NEAR(tr.points.back().t, t_land, 1e-9);
}

TEST(FlightSimulator, TheHillNeverMetIsAnInputError) {
  const FlightState start{0.4, 0.7, 25.0, -2.0};
  EXPECT_THROW(SimulateFlight(start, NoAir(), Line(-0.6, 0.0, -3.0, 20.0)), InputError);  // profile ends at 20 m
  // Lift above the weight: never comes down within max_time.
  AeroAtTime lift = [](double) { return AeroSample{5.0, 0.0, 0.0, false, {}}; };
  SimulationOptions o;
  o.max_time = 3.0;
  EXPECT_THROW(SimulateFlight({0.4, 0.7, 25.0, 0.0}, lift, Line(-0.6), o), InputError);
  // Start below the profile.
  EXPECT_THROW(SimulateFlight({0.4, -5.0, 25.0, -2.0}, NoAir(), Line(-0.6)), InputError);
}

struct Reference {
  double DCGx, DCGy, Vx, Vy;
};

Reference ThesisAt(const Json& results, const std::string& time_key, const std::string& model) {
  const Json& r = results.at(time_key);
  return {r.at("DCGx").at(model).at("value").get<double>(), r.at("DCGy").at(model).at("value").get<double>(),
          r.at("Vx").at(model).at("value").get<double>(), r.at("Vy").at(model).at("value").get<double>()};
}

TEST(FlightSimulator, TheFourFlightModelsReproduceTheStudyWithTheTimeFunctionModel) {
  const Json reference = ReadJsonFile(DataDirectory() / "thesis_reference.json").at("experiment4_chapter5");
  const HillProfile hill = LoadHillProfile("okurayama_k120");
  double worst_position = 0, worst_velocity = 0;
  for (const auto& id : StudyFlightModelIds()) {
    const FlightModelSpec spec = LoadFlightModel(id);
    const TimeFunctionAero aero = TimeFunctionAero::FromPhases(
        ReadImpliedAreaPhases(ThesisImpliedAreasPath(), spec.implied_areas_model), PhaseReading::kPhaseMeans);
    const Trajectory tr = SimulateFlight(spec.initial, TimeFunctionAeroAt(aero), hill);
    for (const auto& [t, key] : std::vector<std::pair<double, std::string>>{{0.2, "t0.2_s"}, {0.6, "t0.6_s"}, {1.0, "t1.0_s"}}) {
      const Reference ref = ThesisAt(reference.at("simulation_results"), key, spec.thesis_reference_name);
      const TrajectoryPoint& p = tr.At(t);
      EXPECT_NEAR(p.DCGx, ref.DCGx, 0.03) << id << " t " << t;
      EXPECT_NEAR(p.DCGy, ref.DCGy, 0.03) << id << " t " << t;
      EXPECT_NEAR(p.Vx, ref.Vx, 0.03) << id << " t " << t;
      EXPECT_NEAR(p.Vy, ref.Vy, 0.03) << id << " t " << t;
      worst_position = std::max({worst_position, std::abs(p.DCGx - ref.DCGx), std::abs(p.DCGy - ref.DCGy)});
      worst_velocity = std::max({worst_velocity, std::abs(p.Vx - ref.Vx), std::abs(p.Vy - ref.Vy)});
    }
    RecordProperty("distance_" + id, FormatNumber(tr.landing.distance));
    EXPECT_GT(tr.landing.distance, 80.0);
    EXPECT_LT(tr.landing.distance, 100.0);
  }
  RecordProperty("worst_DCG_error_m", FormatNumber(worst_position));
  RecordProperty("worst_V_error_m_s", FormatNumber(worst_velocity));
}

TEST(FlightSimulator, StepOf0p01AgreesWith0p001WithinAMillimetreAtTheLanding) {
  const HillProfile hill = LoadHillProfile("okurayama_k120");
  for (const auto& id : StudyFlightModelIds()) {
    const FlightModelSpec spec = LoadFlightModel(id);
    const AeroAtTime aero = TimeFunctionAeroAt(TimeFunctionAero::FromPhases(
        ReadImpliedAreaPhases(ThesisImpliedAreasPath(), spec.implied_areas_model), PhaseReading::kPhaseMeans));
    SimulationOptions fine;
    fine.step = 0.001;
    const Trajectory a = SimulateFlight(spec.initial, aero, hill), b = SimulateFlight(spec.initial, aero, hill, fine);
    const double difference = std::hypot(a.landing.x - b.landing.x, a.landing.y - b.landing.y);
    EXPECT_LT(difference, 0.001) << id;
    EXPECT_LT(std::abs(a.landing.distance - b.landing.distance), 0.001) << id;
    EXPECT_NEAR(a.At(1.0).CGx, b.At(1.0).CGx, 1e-6);
    // Also with the areas read as steps that jump at 0.2 and 0.6 s (step boundaries).
    const AeroAtTime steps = TimeFunctionAeroAt(TimeFunctionAero::FromPhases(
        ReadImpliedAreaPhases(ThesisImpliedAreasPath(), spec.implied_areas_model), PhaseReading::kSteps));
    const Trajectory c = SimulateFlight(spec.initial, steps, hill), d = SimulateFlight(spec.initial, steps, hill, fine);
    EXPECT_LT(std::hypot(c.landing.x - d.landing.x, c.landing.y - d.landing.y), 0.001) << id << " (steps)";
  }
}

TEST(FlightSimulator, PostureModelOutsideItsDomainNamesTheTime) {
  const PolynomialDegrees d{{1, 0, 0, 0, 0}};
  PostureAeroModel model;
  model.S_L = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.5}});
  model.S_D = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.5}});
  PostureSeries series;
  series.variables = {CubicSpline({0.0, 0.5}, {10, 75}), CubicSpline({0.0}, {50}), CubicSpline({0.0}, {30}),
                      CubicSpline({0.0}, {5}), CubicSpline({0.0}, {170})};
  try {
    SimulateFlight({0.4, 0.7, 25, -2.3}, PostureAeroAt(model, series), LoadHillProfile("okurayama_k120"));
    FAIL();
  } catch (const OutsideDomainError& e) {
    EXPECT_NE(std::string(e.what()).find("posture at t = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skjump::flight
