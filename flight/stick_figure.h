// stick_figure.h — the jumper-ski system drawn as a stick figure from its posture and CoG, for
// the study's Fig. 47 (stick pictures of the simulated flight every 0.1 s).
//
// Side view, X forward, Y up. The ski axis is at beta + alpha to the horizontal (alpha is the
// angle of the skis to the CoG velocity), the straight leg (ankle -> hip) at theta above the
// skis, the trunk (hip -> shoulder) bent by sigma = 180 - epsilon towards the skis, the head
// continuing the trunk, the arms at phi from the trunk. Segment lengths and masses are the
// study's Table 6 (thesis 5.2.3.a); the figure is placed so that its own centre of mass is the
// simulated CoG.
#pragma once

#include "flight/posture.h"

namespace skjump::flight {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

struct StickFigure {
  Point2 ski_tail, ski_tip, ankle, knee, hip, shoulder, head, hand, cog;
};

/// The figure for a posture, the velocity angle beta (deg) and the CoG position (m).
StickFigure MakeStickFigure(const Posture& posture, double beta_deg, Point2 cog);

}  // namespace skjump::flight
