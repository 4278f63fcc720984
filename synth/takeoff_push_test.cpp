// The take-off push's exact integrals and the posture splines.
#include "synth/takeoff_push.h"

#include <cmath>

#include <gtest/gtest.h>

#include "synth/cubic_spline.h"

namespace skjump {
namespace {

PushParameters Example() {
  PushParameters p;
  p.t_hold = -0.40, p.a1 = -0.4, p.rise1 = 0.04, p.a2 = 11.6, p.t_push = -0.21, p.rise2 = 0.10, p.unload = 0.006;
  p.g_normal = 9.646;
  return p;
}

TEST(TakeoffPush, VelocityAndDisplacementAreTheIntegralsOfTheAcceleration) {
  const TakeoffPush push(Example());
  // Independent fine midpoint integration.
  double v = 0, d = 0, t = -0.40;
  const double h = 1e-6;
  for (int i = 0; i < 400000; ++i) {
    const double a = push.Acceleration(t + h / 2);
    d += v * h + 0.5 * a * h * h;
    v += a * h;
    t += h;
    if (i % 50000 == 49999) {
      EXPECT_NEAR(push.Velocity(t), v, 1e-9) << "t=" << t;
      EXPECT_NEAR(push.Displacement(t), d, 1e-9) << "t=" << t;
    }
  }
}

TEST(TakeoffPush, HoldsThenPushesThenUnloadsToZeroContactForce) {
  const TakeoffPush push(Example());
  EXPECT_EQ(push.Acceleration(-0.5), 0);
  EXPECT_EQ(push.Velocity(-0.45), 0);
  EXPECT_NEAR(push.Acceleration(-0.3), -0.4, 1e-12);  // the curve level
  EXPECT_NEAR(push.Acceleration(-0.1), 11.6, 1e-12);  // the push level
  EXPECT_NEAR(push.Acceleration(0), -9.646, 1e-12);   // no contact force at the edge
  double when = 0;
  const double vmax = push.MaxVelocity(&when);
  EXPECT_GT(when, -0.006);
  EXPECT_LT(when, 0);
  EXPECT_NEAR(push.Acceleration(when), 0, 1e-9);
  EXPECT_GT(vmax, push.Velocity(0));
  EXPECT_GT(vmax, push.Velocity(-0.01));
}

TEST(TakeoffPush, SmoothStepIsC2) {
  EXPECT_EQ(SmoothStep(-1), 0);
  EXPECT_EQ(SmoothStep(2), 1);
  EXPECT_NEAR(SmoothStep(0.5), 0.5, 1e-15);
  const double h = 1e-4;
  for (double x : {0.0, 1.0}) {
    const double slope = (SmoothStep(x + h) - SmoothStep(x - h)) / (2 * h);
    const double curvature = (SmoothStep(x + h) - 2 * SmoothStep(x) + SmoothStep(x - h)) / (h * h);
    EXPECT_NEAR(slope, 0, 1e-6);
    EXPECT_NEAR(curvature, 0, 1e-2);
  }
}

TEST(CubicSpline, InterpolatesAndHonoursEndConditions) {
  const std::vector<double> x = {0, 0.04, 0.09, 0.13, 0.2}, y = {74.3, 67.5, 61.2, 56.0, 49.4};
  const CubicSpline clamped(x, y, -200.0);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(clamped(x[i]), y[i], 1e-12);
  EXPECT_NEAR(clamped.Slope(0), -200, 1e-9);
  EXPECT_NEAR(clamped.Curvature(0.2), 0, 1e-9);  // natural end
  // Reproduces a cubic exactly when clamped with its own end slopes.
  auto f = [](double t) { return 1 + 2 * t - 3 * t * t + 4 * t * t * t; };
  auto df = [](double t) { return 2 - 6 * t + 12 * t * t; };
  std::vector<double> yc;
  for (double t : x) yc.push_back(f(t));
  const CubicSpline exact(x, yc, df(0), df(0.2));
  for (double t = 0; t <= 0.2; t += 0.013) {
    EXPECT_NEAR(exact(t), f(t), 1e-12);
    EXPECT_NEAR(exact.Slope(t), df(t), 1e-10);
  }
  // Straight continuation outside.
  EXPECT_NEAR(exact(0.3), f(0.2) + df(0.2) * 0.1, 1e-10);
  EXPECT_THROW(CubicSpline({0, 0}, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace skjump
