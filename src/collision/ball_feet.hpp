#pragma once
// Private: the ball feet a robot's collision geometry shows (docs/robots.md, "Ball feet").

#include <vector>

#include "collision/robot_geometry.hpp"
#include "nspg/collision/robot.hpp"

namespace nspg {

/// Every frame on a foot (the link of a Foot contact candidate at the default posture) whose
/// link's geometry ends in a ball around it: the geometry's support
/// h(d) = max_x d·x, over directions d within 45° of the way from the frame's joint to the
/// frame, is that of a ball, h(d) = d·c + r, to 0.5 mm (a sphere primitive exactly, a
/// tessellated ball end of a mesh to its facets; a round end that is not a sphere to a tenth of
/// its radius), 2 mm ≤ r ≤ 5 cm, and the frame lies inside it, more than 5 mm in (|o − c| ≤ r − 5
/// mm: a frame nearer its surface, a ground frame, is a contact point as it is). `placed`: the
/// robot at its default posture; `model`'s own ball feet (its source's) are not used.
std::vector<BallFoot> findBallFeet(const Robot& model, PlacedGeometry& placed);

/// Per frame of `model`: how deep its origin lies inside its link's geometry (the largest
/// penetration of a point at the origin into one of the link's shapes, Coal's signed
/// distance), 0 outside it or on a link without geometry; any posture `placed` is at.
std::vector<double> frameDepths(const Robot& model, PlacedGeometry& placed);

}  // namespace nspg
