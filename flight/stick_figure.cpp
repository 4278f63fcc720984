#include "flight/stick_figure.h"

#include <cmath>
#include <numbers>

namespace skjump::flight {
namespace {

// Table 6 (thesis 5.2.3.a): length (m), mass (kg), centre of mass from the proximal end (m).
constexpr double kSkiLength = 2.56, kSkiMass = 6.1, kSkiCom = 1.08;  // proximal end: the tail
constexpr double kFootMass = 4.0;
constexpr double kShank = 0.43, kShankMass = 6.0, kShankCom = 0.19;  // from the knee
constexpr double kThigh = 0.43, kThighMass = 12.6, kThighCom = 0.19; // from the hip
constexpr double kTrunk = 0.50, kTrunkMass = 31.3, kTrunkCom = 0.25; // from the hip
constexpr double kHead = 0.21, kHeadMass = 5.7;
constexpr double kArm = 0.58, kArmMass = 6.4, kArmCom = 0.31;        // from the shoulder
constexpr double kBindingFromTail = 1.08;  // ankle over the ski's centre of mass

Point2 Along(Point2 from, double angle_deg, double length) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  return {from.x + length * std::cos(a), from.y + length * std::sin(a)};
}

Point2 Lerp(Point2 a, Point2 b, double fraction) { return {a.x + (b.x - a.x) * fraction, a.y + (b.y - a.y) * fraction}; }

}  // namespace

StickFigure MakeStickFigure(const Posture& p, double beta_deg, Point2 cog) {
  StickFigure f;
  const double ski = beta_deg + p.alpha;
  const double leg = ski + p.theta;
  const double trunk = leg - p.sigma;
  const double arm = trunk + p.phi;
  f.ankle = {0, 0};
  f.ski_tail = Along(f.ankle, ski + 180.0, kBindingFromTail);
  f.ski_tip = Along(f.ski_tail, ski, kSkiLength);
  f.knee = Along(f.ankle, leg, kShank);
  f.hip = Along(f.knee, leg, kThigh);
  f.shoulder = Along(f.hip, trunk, kTrunk);
  f.head = Along(f.shoulder, trunk, kHead);
  f.hand = Along(f.shoulder, arm, kArm);
  // Centre of mass of the figure (the foot's mass at the ankle, the head's at its middle).
  struct Part {
    Point2 at;
    double mass;
  };
  const Part parts[] = {{Lerp(f.ski_tail, f.ski_tip, kSkiCom / kSkiLength), kSkiMass},
                        {f.ankle, kFootMass},
                        {Lerp(f.knee, f.ankle, kShankCom / kShank), kShankMass},
                        {Lerp(f.hip, f.knee, kThighCom / kThigh), kThighMass},
                        {Lerp(f.hip, f.shoulder, kTrunkCom / kTrunk), kTrunkMass},
                        {Lerp(f.shoulder, f.head, 0.5), kHeadMass},
                        {Lerp(f.shoulder, f.hand, kArmCom / kArm), kArmMass}};
  double mass = 0, x = 0, y = 0;
  for (const auto& part : parts) {
    mass += part.mass;
    x += part.mass * part.at.x;
    y += part.mass * part.at.y;
  }
  const double dx = cog.x - x / mass, dy = cog.y - y / mass;
  for (Point2* point : {&f.ski_tail, &f.ski_tip, &f.ankle, &f.knee, &f.hip, &f.shoulder, &f.head, &f.hand}) {
    point->x += dx;
    point->y += dy;
  }
  f.cog = cog;
  return f;
}

}  // namespace skjump::flight
