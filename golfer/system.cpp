// The golfer as a Simbody system: the tree of skeleton.h on mobilizers,
// the club through its ClubModel, the trail hand welded to the grip (the
// closed loop, 13 - 6 = 7 degrees of freedom), gravity, and one custom force
// carrying every muscle generator and passive torque. The force also
// integrates the active and passive work as two Z states, so the power
// balance is exact to integrator accuracy rather than to output sampling.
#include "golfer/system_impl.h"

#include "core/input_error.h"

namespace golfdrive::golfer {
namespace {

using SimTK::MobilizedBody;
using SimTK::Transform;
using SimTK::Vec3;

class MuscleForce : public SimTK::Force::Custom::Implementation {
public:
  explicit MuscleForce(GolferSystem::Impl& g) : m_g(g) {}

  void realizeTopology(SimTK::State& s) const override {
    m_g.work_z = s.allocateZ(m_g.forces.getMySubsystemIndex(), SimTK::Vector(2, 0.0));
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<Vec3>&, SimTK::Vector& mobility_forces) const override {
    const SimTK::Vector& Q = s.getQ();
    const SimTK::Vector& U = s.getU();
    std::array<double, kNumCoords> q, u;
    for (int c = 0; c < kNumCoords; ++c) {
      q[c] = Q[m_g.q_index[c]];
      u[c] = U[m_g.u_index[c]];
    }
    GeneratorOutput out;
    addOutputs(m_g.muscles, m_g.schedule, m_g.gens, s.getTime(), q, u, out);
    double p_active = 0.0, p_passive = 0.0;
    for (int c = 0; c < kNumCoords; ++c) {
      mobility_forces[m_g.u_index[c]] += out.active[c] + out.passive[c];
      p_active += out.active[c] * u[c];
      p_passive += out.passive[c] * u[c];
    }
    if (!m_g.ext_coords.empty()) addExtensionForces(m_g, s, mobility_forces, p_active, p_passive);
    SimTK::Vector& zdot = s.updZDot(m_g.forces.getMySubsystemIndex());
    zdot[m_g.work_z] = p_active;
    zdot[m_g.work_z + 1] = p_passive;
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

private:
  GolferSystem::Impl& m_g;
};

// The generators of the current schedule (and the lumbar extension's pair).
void setGenerators(GolferSystem::Impl& g) {
  g.gens = generators(g.muscles, g.schedule);
  if (g.params.extensions.lumbar.enabled)
    g.lumbar_gen = lumbarGenerator(g.muscles, g.params.extensions.lumbar, g.gens);
}

void build(GolferSystem& golfer, GolferSystem::Impl& g, const shaft::ClubModel& club,
           const AddressPose& pose) {
  Adjustments adj;
  adj.pelvis_height_fraction = pose.pelvis_height_fraction;
  adj.lead_shoulder_offset = toSimTK(pose.lead_shoulder_offset_InTorso_m);
  adj.trail_shoulder_offset = toSimTK(pose.trail_shoulder_offset_InTorso_m);
  g.skeleton = buildSkeleton(g.params.body, adj);
  setGenerators(g);

  const GolferExtensions& ext = g.params.extensions;
  for (int i = 0; i < kNumBodies; ++i) {
    const SkeletonBody& sb = g.skeleton.bodies[i];
    const SkeletonJoint& j = sb.joint;
    MobilizedBody* parent = j.parent < 0 ? &g.matter.updGround() : &g.bodies[j.parent];
    Transform X_PF = j.X_PF;
    if (i == kTorso && ext.lumbar.enabled) {
      g.bodies[i] = addTorso(g, *parent, sb);
      g.slots[j.first_coord] = {i, 0};
      continue;
    }
    if ((i == kLeadUpperArm || i == kTrailUpperArm) && ext.shoulder_girdle.enabled)
      parent = &shoulderParent(g, *parent, BodyIndex(i), X_PF);
    const SimTK::Body body =
        sb.massless ? SimTK::Body(SimTK::Body::Massless())
                    : SimTK::Body(SimTK::Body::Rigid(i == kPelvis ? pelvisMass(g, sb) : sb.mass));
    switch (j.type) {
      case JointType::Slider:
        g.bodies[i] = MobilizedBody::Slider(*parent, X_PF, body, j.X_BM);
        break;
      case JointType::Pin: g.bodies[i] = MobilizedBody::Pin(*parent, X_PF, body, j.X_BM); break;
      case JointType::Universal:
        g.bodies[i] = MobilizedBody::Universal(*parent, X_PF, body, j.X_BM);
        g.slots[j.first_coord + 1] = {i, 1};
        break;
    }
    g.slots[j.first_coord] = {i, 0};
  }
  g.club = club.addTo(g.matter, g.forces, g.bodies[kLeadHand], toSimTK(pose.X_LeadHand_K));
  g.X_TrailHand_T = toSimTK(pose.X_TrailHand_T);
  if (g.settings.close_loop)
    SimTK::Constraint::Weld(g.bodies[kTrailHand], g.X_TrailHand_T, g.club.grip,
                            g.club.X_GripBody_TrailGrip);
  if (g.settings.gravity)
    SimTK::Force::UniformGravity(g.forces, g.matter, Vec3(0, -9.81, 0));
  SimTK::Force::Custom(g.forces, new MuscleForce(g));
  addEventHandlers(golfer, g);

  g.system.realizeTopology();
  g.state = g.system.getDefaultState();
  // The force reads q and u by their system index: mobilizer slots are
  // assigned at Model stage and never change afterwards (locking does not).
  g.system.realizeModel(g.state);
  for (int c = 0; c < kNumCoords; ++c) {
    const MobilizedBody& b = g.bodies[g.slots[c].body];
    g.q_index[c] = int(b.getFirstQIndex(g.state)) + g.slots[c].mobility;
    g.u_index[c] = int(b.getFirstUIndex(g.state)) + g.slots[c].mobility;
  }
  indexExtensionCoords(g, g.state);
  for (int c = 0; c < kNumCoords; ++c)
    g.bodies[g.slots[c].body].setOneQ(g.state, g.slots[c].mobility, pose.q[c]);
  // The pelvis stays on its slider through the backswing (Sec. 3.1.3).
  g.slider().lockAt(g.state, 0.0);
  g.system.realize(g.state, SimTK::Stage::Position);
  // The address solve closes the loop to its tolerance; tighten to round-off.
  if (g.settings.close_loop) g.system.project(g.state, 1e-13);
  // A flexible shaft starts at its static droop under gravity, not
  // undeformed: released straight it would ring at its first bending
  // frequency through the backswing (docs/shaft.md). No-op when rigid.
  shaft::settleShaftAtRest(g.club, g.state);
  g.system.realize(g.state, SimTK::Stage::Acceleration);
}

}  // namespace

std::array<double, kNumCoords> GolferSystem::Impl::q(const SimTK::State& s) const {
  std::array<double, kNumCoords> v;
  for (int c = 0; c < kNumCoords; ++c) v[c] = bodies[slots[c].body].getOneQ(s, slots[c].mobility);
  return v;
}
std::array<double, kNumCoords> GolferSystem::Impl::u(const SimTK::State& s) const {
  std::array<double, kNumCoords> v;
  for (int c = 0; c < kNumCoords; ++c) v[c] = bodies[slots[c].body].getOneU(s, slots[c].mobility);
  return v;
}
double GolferSystem::Impl::activeWork(const SimTK::State& s) const {
  return s.getZ(forces.getMySubsystemIndex())[work_z];
}
double GolferSystem::Impl::passiveWork(const SimTK::State& s) const {
  return s.getZ(forces.getMySubsystemIndex())[work_z + 1];
}
double GolferSystem::Impl::loopError(const SimTK::State& s) const {
  if (!settings.close_loop) return 0.0;
  const Vec3 a = bodies[kTrailHand].findStationLocationInGround(s, X_TrailHand_T.p());
  const Vec3 b = club.grip.findStationLocationInGround(s, club.X_GripBody_TrailGrip.p());
  return (a - b).norm();
}
Vec3 GolferSystem::Impl::faceCentreInGround(const SimTK::State& s) const {
  return club.head.findStationLocationInGround(s, club.X_HeadBody_H.p());
}
Vec3 GolferSystem::Impl::faceVelocityInGround(const SimTK::State& s) const {
  return club.head.findStationVelocityInGround(s, club.X_HeadBody_H.p());
}
Vec3 GolferSystem::Impl::gripPointInGround(const SimTK::State& s) const {
  return club.grip.findStationLocationInGround(s, club.X_GripBody_LeadGrip.p());
}
Vec3 GolferSystem::Impl::gripVelocityInGround(const SimTK::State& s) const {
  return club.grip.findStationVelocityInGround(s, club.X_GripBody_LeadGrip.p());
}

GolferSystem::GolferSystem(const GolferParams& g, const shaft::ClubModel& club,
                           const AddressPose& pose, const ActivationSchedule& schedule,
                           const SwingSettings& settings, const std::vector<SwingEvent>& events)
    : m_impl(std::make_unique<Impl>()) {
  validateGolfer(g);
  m_impl->params = g;
  m_impl->muscles = effectiveMuscles(g);
  m_impl->schedule = schedule;
  m_impl->settings = settings;
  m_impl->pose = pose;
  m_impl->club_model = &club;
  m_impl->events = events;
  build(*this, *m_impl, club, pose);
}
GolferSystem::~GolferSystem() = default;

const SimTK::MultibodySystem& GolferSystem::system() const { return m_impl->system; }
SimTK::State& GolferSystem::state() { return m_impl->state; }
const shaft::ClubBodies& GolferSystem::club() const { return m_impl->club; }
const SimTK::MobilizedBody& GolferSystem::coordinateBody(Coord c) const {
  return m_impl->bodies[m_impl->slots[c].body];
}
std::array<double, kNumCoords> GolferSystem::q() const { return m_impl->q(m_impl->state); }
double GolferSystem::loopError() const { return m_impl->loopError(m_impl->state); }

void GolferSystem::setSchedule(const ActivationSchedule& schedule) {
  m_impl->schedule = schedule;
  setGenerators(*m_impl);
}
const ActivationSchedule& GolferSystem::schedule() const { return m_impl->schedule; }
const GolferParams& GolferSystem::params() const { return m_impl->params; }
const AddressPose& GolferSystem::pose() const { return m_impl->pose; }
const SwingSettings& GolferSystem::settings() const { return m_impl->settings; }
const shaft::ClubModel& GolferSystem::clubModel() const { return *m_impl->club_model; }

::golfdrive::Vec3 GolferSystem::faceCentreInGround(const SimTK::State& s) const {
  const Vec3 p = m_impl->faceCentreInGround(s);
  return {p[0], p[1], p[2]};
}
::golfdrive::Vec3 GolferSystem::faceVelocityInGround(const SimTK::State& s) const {
  const Vec3 v = m_impl->faceVelocityInGround(s);
  return {v[0], v[1], v[2]};
}

impact::Rotation GolferSystem::headRotation(const SimTK::State& s) const {
  const shaft::ClubBodies& c = m_impl->club;
  const SimTK::Rotation R_GH = c.head.getBodyRotation(s) * c.X_HeadBody_H.R();
  impact::Rotation R;
  R.x = {R_GH.x()[0], R_GH.x()[1], R_GH.x()[2]};
  R.y = {R_GH.y()[0], R_GH.y()[1], R_GH.y()[2]};
  R.z = {R_GH.z()[0], R_GH.z()[1], R_GH.z()[2]};
  return R;
}

impact::HeadState GolferSystem::headState(const SimTK::State& s,
                                          const ::golfdrive::Vec3& p_HCg_InH) const {
  const shaft::ClubBodies& c = m_impl->club;
  const auto plain = [](const Vec3& v) { return ::golfdrive::Vec3{v[0], v[1], v[2]}; };
  impact::HeadState h;
  h.R_GH = headRotation(s);
  const Vec3 p_BCg = c.X_HeadBody_H * toSimTK(p_HCg_InH);  // station on the head body
  h.p_GCg = plain(c.head.findStationLocationInGround(s, p_BCg));
  h.v_GCg_InG = plain(c.head.findStationVelocityInGround(s, p_BCg));
  h.w_GH_InG = plain(c.head.getBodyAngularVelocity(s));
  return h;
}

double GolferSystem::mechanicalEnergy(const SimTK::State& s) const {
  return m_impl->system.calcKineticEnergy(s) + m_impl->system.calcPotentialEnergy(s);
}

std::array<double, kNumCoords> GolferSystem::accelerations(double t,
                                                           const std::array<double, kNumCoords>& q,
                                                           const std::array<double, kNumCoords>& u) {
  Impl& g = *m_impl;
  SimTK::State s = g.state;
  if (t >= g.schedule.pelvis_mfg_on_s) g.slider().unlock(s);
  g.system.realize(s, SimTK::Stage::Model);
  s.setTime(t);
  for (int c = 0; c < kNumCoords; ++c) {
    g.bodies[g.slots[c].body].setOneQ(s, g.slots[c].mobility, q[c]);
    g.bodies[g.slots[c].body].setOneU(s, g.slots[c].mobility, u[c]);
  }
  g.system.realize(s, SimTK::Stage::Acceleration);
  std::array<double, kNumCoords> a;
  for (int c = 0; c < kNumCoords; ++c)
    a[c] = g.bodies[g.slots[c].body].getOneUDot(s, g.slots[c].mobility);
  return a;
}

}  // namespace golfdrive::golfer
