// Club geometry for replays (golfer_decorations.h), in the clubhead frame H of
// impact/impact.h: x out of the face toward the target, y up, z toward the toe.
#include "scenarios/replay/golfer_decorations.h"

#include <Simbody.h>

#include "golfer/golfer.h"
#include "impact/impact.h"
#include "shaft/shaft.h"

namespace golfdrive::scenarios {

std::vector<SimTK::DecorativeGeometry> clubReplayGeometry(const golfer::GolferSystem& golfer,
                                                          const SimTK::State& state) {
  const shaft::ClubBodies& club = golfer.club();
  const SimTK::Transform X_GGrip = club.grip.getBodyTransform(state);
  const SimTK::Transform X_GH = club.head.getBodyTransform(state) * club.X_HeadBody_H;
  // The representative head's hosel (impact::Clubhead's shaft tip).
  const impact::Clubhead head;
  const Vec3& t = head.p_HShaftTip_InH;
  const SimTK::Vec3 p_GripHosel = ~X_GGrip * (X_GH * SimTK::Vec3(t.x, t.y, t.z));
  const SimTK::Vec3 p_GripK = club.X_GripBody_LeadGrip.p();
  const SimTK::Vec3 d = p_GripHosel - p_GripK;
  std::vector<SimTK::DecorativeGeometry> out;
  if (d.norm() > 0)
    out.push_back(SimTK::DecorativeCylinder(0.007, 0.5 * d.norm())
                      .setBodyId(club.grip.getMobilizedBodyIndex())
                      .setTransform(SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(d), SimTK::YAxis),
                                                     0.5 * (p_GripK + p_GripHosel)))
                      .setColor(SimTK::Vec3(0.25)));
  // The same axis as a 2-pixel line, so the shaft shows in small frames
  // where the 14 mm tube is under a pixel wide.
  out.push_back(SimTK::DecorativeLine(p_GripK, p_GripHosel)
                    .setBodyId(club.grip.getMobilizedBodyIndex())
                    .setLineThickness(2)
                    .setColor(SimTK::Vec3(0.25)));
  // A 460 cm^3 driver head is about 110 mm face to back, 60 mm high and
  // 116 mm heel to toe (the face: 100 x 56 mm, impact::Clubhead); its
  // ellipsoid's front touches the face centre.
  out.push_back(SimTK::DecorativeEllipsoid(SimTK::Vec3(0.055, 0.030, 0.058))
                    .setBodyId(club.head.getMobilizedBodyIndex())
                    .setTransform(club.X_HeadBody_H * SimTK::Transform(SimTK::Vec3(-0.055, 0, 0)))
                    .setColor(SimTK::Vec3(0.15)));
  return out;
}

}  // namespace golfdrive::scenarios
