// The extensions' bodies, coordinates and forces in the Simbody system
// (golfer/extensions.h). Each extension coordinate is zero at address, where
// the geometry is the plain model's, so the address pose is unchanged.
//
// Lumbar segment: the model's pelvis is de Leva's lower trunk (OMPH-MIDH,
// navel to hip centres), which holds the lumbosacral joint (L5/S1) and the
// lower lumbar spine above it. The lumbar joint sits at L5/S1 and the
// lumbar segment is the part of the lower trunk above it: the L4 and L5
// vertebrae with their discs, about 9 cm of the 14.6 cm span (vertebral
// heights, White & Panjabi 1990), so kLumbarShareOfLowerTrunk = 0.6 of the
// lower trunk's mass properties (its centre of mass and radii of gyration,
// uniform density; that centre lies 43 mm off the tilted axis). The torso (torso_rotation, the Table 3.2 curve and the
// torso generators) turns on the lumbar segment at the torso base as before.
// Locked, the lumbar segment and the pelvis are exactly the plain model's
// pelvis: the stiff-joint limit is the plain model. (Taking the segment
// from the torso instead would leave de Leva's middle trunk riding on the
// pelvis when the joint is stiff: a different model, 1.4 % slower peak
// clubhead speed for Table 4.4.) The lumbar pin's axis is the torso's tilted
// long axis; that line runs down through L5/S1, and a pin's point along its
// own axis does not matter.
//
// Shoulder girdle: a massless slider at each shoulder centre along the
// torso's +z; the upper arm's universal joint rides on it.
#include "golfer/system_impl.h"

namespace golfdrive::golfer {
namespace {

using SimTK::MobilizedBody;
using SimTK::Transform;
using SimTK::Vec3;

constexpr double kLumbarShareOfLowerTrunk = 0.6;

// A share of a body's mass properties, with its centre of mass and radii of gyration.
SimTK::MassProperties share(const SimTK::MassProperties& m, double fraction) {
  return SimTK::MassProperties(fraction * m.getMass(), m.getMassCenter(), m.getUnitInertia());
}

}  // namespace

SimTK::MassProperties pelvisMass(const GolferSystem::Impl& g, const SkeletonBody& pelvis) {
  if (!g.params.extensions.lumbar.enabled) return pelvis.mass;
  return share(pelvis.mass, 1.0 - kLumbarShareOfLowerTrunk);
}

MobilizedBody addTorso(GolferSystem::Impl& g, MobilizedBody& pelvis, const SkeletonBody& torso) {
  const SkeletonJoint& j = torso.joint;
  // The lumbar segment's frame is the torso's at zero; its share of the
  // pelvis's mass properties, given in the pelvis frame, moved into it.
  const SkeletonBody& pel = g.skeleton.bodies[kPelvis];
  const SimTK::Transform X_PelvisLumbar = j.X_PF * ~j.X_BM;  // lumbar angle zero
  const SimTK::MassProperties lumbar =
      share(pel.mass, kLumbarShareOfLowerTrunk).calcTransformedMassProps(X_PelvisLumbar);
  g.ext_bodies.reserve(3);
  g.ext_bodies.push_back(MobilizedBody::Pin(pelvis, j.X_PF, SimTK::Body::Rigid(lumbar), j.X_BM));
  g.ext_coords.push_back({ExtensionCoord::Kind::Lumbar, "lumbar_rotation_rad",
                          int(g.ext_bodies.size()) - 1});
  // The lumbar segment's frame is the torso's at zero: the torso pin joins
  // them with the torso joint's own axis frame on both sides.
  return MobilizedBody::Pin(g.ext_bodies.back(), j.X_BM, SimTK::Body::Rigid(torso.mass), j.X_BM);
}

MobilizedBody& shoulderParent(GolferSystem::Impl& g, MobilizedBody& torso, BodyIndex upper_arm,
                              Transform& X_PF) {
  // A slider translates along its frames' common x axis: turn x onto torso +z.
  const SimTK::Rotation R_XtoZ(SimTK::UnitVec3(0, 0, 1), SimTK::XAxis);
  g.ext_bodies.reserve(3);
  g.ext_bodies.push_back(MobilizedBody::Slider(torso, Transform(R_XtoZ, X_PF.p()),
                                               SimTK::Body::Massless(),
                                               Transform(R_XtoZ, Vec3(0))));
  const bool lead = upper_arm == kLeadUpperArm;
  g.ext_coords.push_back({lead ? ExtensionCoord::Kind::LeadGirdle : ExtensionCoord::Kind::TrailGirdle,
                          lead ? "lead_shoulder_protraction_m" : "trail_shoulder_protraction_m",
                          int(g.ext_bodies.size()) - 1});
  X_PF = Transform(X_PF.R(), Vec3(0));  // the girdle's frame sits at the shoulder centre
  return g.ext_bodies.back();
}

void indexExtensionCoords(GolferSystem::Impl& g, const SimTK::State& s) {
  for (ExtensionCoord& c : g.ext_coords) {
    const MobilizedBody& b = g.ext_bodies[c.body];
    c.q_index = int(b.getFirstQIndex(s));
    c.u_index = int(b.getFirstUIndex(s));
  }
}

void addExtensionForces(const GolferSystem::Impl& g, const SimTK::State& s,
                        SimTK::Vector& mobility_forces, double& p_active, double& p_passive) {
  const SimTK::Vector& Q = s.getQ();
  const SimTK::Vector& U = s.getU();
  const GolferExtensions& e = g.params.extensions;
  for (const ExtensionCoord& c : g.ext_coords) {
    const double q = Q[c.q_index], u = U[c.u_index];
    double active = 0.0, passive = 0.0;
    if (c.kind == ExtensionCoord::Kind::Lumbar) {
      active = generatorTorque(g.muscles, g.lumbar_gen, s.getTime(), u);
      passive = -e.lumbar.stiffness_Nm_per_rad * q - e.lumbar.damping_Nms_per_rad * u;
    } else {
      passive = -e.shoulder_girdle.stiffness_N_per_m * q - e.shoulder_girdle.damping_Ns_per_m * u;
    }
    mobility_forces[c.u_index] += active + passive;
    p_active += active * u;
    p_passive += passive * u;
  }
}

std::vector<double> extensionValues(const GolferSystem::Impl& g, const SimTK::State& s) {
  std::vector<double> v;
  for (const ExtensionCoord& c : g.ext_coords) v.push_back(g.ext_bodies[c.body].getOneQ(s, 0));
  return v;
}

}  // namespace golfdrive::golfer
