// The season's individuals: the presets at the groups' means, the drawn relation recovered from
// the plan over many athletes, and "off" leaving no linear trend in the season.
#include "synth/season.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/data_path.h"
#include "core/error.h"

namespace skjump {
namespace {

Json Reference() { return ReadJsonFile(DataDirectory() / "thesis_reference.json"); }

double Tau(const PostureKnot& k) { return k.tau ? *k.tau : *k.theta + *k.gamma; }

struct Line {
  double slope, r;
};
Line Fit(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / x.size();
  double sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i)
    sxx += (x[i] - mx) * (x[i] - mx), syy += (y[i] - my) * (y[i] - my), sxy += (x[i] - mx) * (y[i] - my);
  return {sxy / sxx, sxy / std::sqrt(sxx * syy)};
}

TEST(Season, IndividualAtAGroupMeanIsThatGroupsPreset) {
  const PosturePreset large = PosturePresetByName("hip_large");
  const PosturePreset p = IndividualPosture(126.0, 0, NAN, NAN);
  ASSERT_EQ(p.knots.size(), large.knots.size());
  EXPECT_NEAR(*p.knots[0].epsilon, 126.0, 1e-12);
  EXPECT_NEAR(*p.knots[0].tau, 74.3, 1e-12);
  EXPECT_NEAR(*p.knots[1].kappa, *large.knots[1].kappa, 1e-12);
  EXPECT_NEAR(*p.knots.back().tau, 49.8 - 0.4, 1e-12);  // theta + gamma at 5 m (all 12)
  EXPECT_EQ(p.aero_model, "Hip_Large");
}

TEST(Season, IndividualHasTheRequestedChanges) {
  const PosturePreset p = IndividualPosture(120.0, 1.0, -27.0, 2.5);
  const PostureKnot &k0 = p.knots.front(), &k5 = p.knots.back();
  EXPECT_NEAR(*k0.epsilon, 120.0, 1e-12);
  EXPECT_NEAR(*k5.tau - *k0.tau, -27.0, 1e-12);
  EXPECT_NEAR(*k5.kappa - *k0.kappa, 2.5, 1e-12);
  EXPECT_NEAR(*k0.kappa, *k0.epsilon - 180 + *k0.tau, 1e-12);
  EXPECT_NEAR(*k5.epsilon, 180 + *k5.kappa - *k5.tau, 1e-12);
  EXPECT_FALSE(k5.alpha.has_value());
  EXPECT_NEAR(Tau(k5), *k5.tau, 1e-12);
}

TEST(Season, TheRelationIsTheRequestedOneOverManyAthletes) {
  SeasonOptions o;
  o.athletes = 200;
  o.jumps = 1;
  const SeasonPlan plan = PlanSeason(o, Reference());
  std::vector<double> eps, dtau, dkappa;
  for (const auto& a : plan.athletes) eps.push_back(a.epsilon_0m), dtau.push_back(a.delta_tau), dkappa.push_back(a.delta_kappa);
  const Line tau = Fit(eps, dtau), kappa = Fit(eps, dkappa);
  std::printf("[ season ] 200 athletes: delta_tau slope %.3f r %.3f, delta_kappa slope %.3f r %.3f\n", tau.slope, tau.r,
              kappa.slope, kappa.r);
  EXPECT_NEAR(tau.slope, 0.5, 0.06);
  EXPECT_NEAR(tau.r, 0.85, 0.05);
  EXPECT_NEAR(kappa.slope, -0.6, 0.06);
  EXPECT_NEAR(kappa.r, -0.91, 0.04);
  // Same options, same plan.
  EXPECT_EQ(PlanSeason(o, Reference()).athletes[7].delta_tau, plan.athletes[7].delta_tau);
  EXPECT_EQ(plan.jumps.size(), 200u);
}

TEST(Season, OffLeavesNoLinearTrendInTheSeason) {
  SeasonOptions o;
  o.athletes = 12;
  o.relation.on = false;
  const SeasonPlan plan = PlanSeason(o, Reference());
  std::vector<double> eps, dtau, dkappa;
  for (const auto& a : plan.athletes) eps.push_back(a.epsilon_0m), dtau.push_back(a.delta_tau), dkappa.push_back(a.delta_kappa);
  EXPECT_NEAR(Fit(eps, dtau).r, 0, 1e-9);
  EXPECT_NEAR(Fit(eps, dkappa).r, 0, 1e-9);
  double sd = 0, mean = 0;
  for (double v : dtau) mean += v / dtau.size();
  for (double v : dtau) sd += (v - mean) * (v - mean) / (dtau.size() - 1);
  EXPECT_GT(std::sqrt(sd), 1.5);  // still spread: about 4.8 deg in the population
}

TEST(Season, BadOptionsAreRefused) {
  SeasonOptions o;
  o.athletes = 1;
  EXPECT_THROW(PlanSeason(o, Reference()), UsageError);
  o.athletes = 12;
  o.relation.tau_r = -0.5;  // sign differs from the slope's
  EXPECT_THROW(PlanSeason(o, Reference()), UsageError);
}

}  // namespace
}  // namespace skjump
