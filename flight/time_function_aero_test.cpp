#include "flight/time_function_aero.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "flight/time_function_aero_io.h"

namespace skjump::flight {
namespace {

TEST(TimeFunctionAero, PhaseMeansReadingKeepsEveryPhaseMean) {
  for (const char* model : {"Hip_Large", "Hip_Small", "MH", "MH_case_study"}) {
    const auto phases = ReadImpliedAreaPhases(ThesisImpliedAreasPath(), model);
    ASSERT_EQ(phases.size(), 3u);
    const TimeFunctionAero f = TimeFunctionAero::FromPhases(phases, PhaseReading::kPhaseMeans);
    EXPECT_EQ(f.kind(), TimeFunctionAero::Kind::kLinear);
    for (const auto& p : phases) {
      EXPECT_NEAR(f.Mean(p.t_from, p.t_to, false), p.S_L, 1e-12) << model;
      EXPECT_NEAR(f.Mean(p.t_from, p.t_to, true), p.S_D, 1e-12) << model;
    }
    // Continuous at the inner phase boundaries and held after 1.0 s.
    EXPECT_NEAR(f.S_L(0.2 - 1e-9), f.S_L(0.2 + 1e-9), 1e-6);
    EXPECT_DOUBLE_EQ(f.S_L(3.0), f.S_L(1.0));
  }
}

TEST(TimeFunctionAero, StepsReadingIsConstantPerPhase) {
  const std::vector<AreaPhase> phases{{0, 0.2, 0.3, 0.4}, {0.2, 0.6, 0.6, 0.5}, {0.6, 1.0, 0.75, 0.67}};
  const TimeFunctionAero f = TimeFunctionAero::FromPhases(phases, PhaseReading::kSteps);
  EXPECT_DOUBLE_EQ(f.S_L(0.1), 0.3);
  EXPECT_DOUBLE_EQ(f.S_L(0.2), 0.6);  // a phase starts at its t_from
  EXPECT_DOUBLE_EQ(f.S_D(0.59), 0.5);
  EXPECT_DOUBLE_EQ(f.S_D(2.0), 0.67);
  EXPECT_NEAR(f.Mean(0.0, 1.0, false), 0.2 * 0.3 + 0.4 * 0.6 + 0.4 * 0.75, 1e-12);
}

TEST(TimeFunctionAero, KnotsFromPhaseMeansMinimiseTheSlopeChanges) {
  // Means of a straight line are met by that line itself (zero slope change).
  const std::vector<double> bounds{0, 1, 3, 4};
  const std::vector<double> means{0.5, 2.0, 3.5};  // of y = t
  const auto v = KnotsFromPhaseMeans(bounds, means);
  for (size_t i = 0; i < bounds.size(); ++i) EXPECT_NEAR(v[i], bounds[i], 1e-12);
  EXPECT_NEAR(KnotsFromPhaseMeans({0, 1}, {0.7})[1], 0.7, 1e-12);
}

TEST(TimeFunctionAero, UnknownModelNamesTheKnownOnes) {
  try {
    ReadImpliedAreaPhases(ThesisImpliedAreasPath(), "Nobody");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Hip_Large"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skjump::flight
