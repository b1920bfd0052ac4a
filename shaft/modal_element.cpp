// The modal shaft element on Simbody (modal_element.h).
//
// Kinematics (shaft-notes, the element that met every linear target): the
// tip frame moves, relative to the clamp frame F (beam axes), by
//   translation (ℓ − ½ qyᵀ G qy − ½ qzᵀ G qz,  δy,  δz)
// -- the axial foreshortening carries the kinematic part of centrifugal
// stiffening -- and by three body-fixed rotations applied bend first, twist
// last: θy about z, −θz about y (a +z slope turns the tangent about −y),
// then φ about the deformed tangent x.
#include "shaft/modal_element.h"

#include <algorithm>
#include <cmath>

namespace golfdrive::shaft {
namespace {

using SimTK::Array_;
using SimTK::Function;
using SimTK::Vec3;
using SimTK::Vector;

// ℓ − ½ (qyᵀ G qy + qzᵀ G qz) of the arguments (δy, θy, δz, θz).
class AxialTipPosition : public Function {
public:
  AxialTipPosition(double length, const ModalShaft::Mat2& G) : m_length(length), m_G(G) {}
  SimTK::Real calcValue(const Vector& q) const override {
    return m_length - 0.5 * (quad(q[0], q[1]) + quad(q[2], q[3]));
  }
  SimTK::Real calcDerivative(const Array_<int>& c, const Vector& q) const override {
    if (c.size() == 1) {
      const int i = c[0];
      const int plane = i / 2, k = i % 2;
      const double a = q[2 * plane], b = q[2 * plane + 1];
      return -(m_G[k][0] * a + m_G[k][1] * b);
    }
    if (c.size() == 2) {
      if (c[0] / 2 != c[1] / 2) return 0.0;  // planes do not mix
      return -m_G[c[0] % 2][c[1] % 2];
    }
    return 0.0;
  }
  int getArgumentSize() const override { return 4; }
  int getMaxDerivativeOrder() const override { return 2; }
  Function* clone() const override { return new AxialTipPosition(*this); }

private:
  double quad(double a, double b) const {
    return m_G[0][0] * a * a + 2.0 * m_G[0][1] * a * b + m_G[1][1] * b * b;
  }
  double m_length;
  ModalShaft::Mat2 m_G;
};

Function* linearIn(double coefficient) {
  Vector c(2);
  c[0] = coefficient;
  c[1] = 0.0;
  return new Function::Linear(c);
}

// Modal stiffness K q and stiffness-proportional damping β K q̇ on the five
// coordinates; the potential energy ½ qᵀ K q makes energy checks possible.
class ModalStiffness : public SimTK::Force::Custom::Implementation {
public:
  ModalStiffness(const SimTK::MobilizedBody& head, const SimTK::Transform& X_ClampF,
                 const ModalElementParams& p, std::shared_ptr<ShaftWorkSlot> work)
      : m_head(head), m_X_PF(X_ClampF), m_geometric(p.geometric_stiffness), m_Kg(p.geometric),
        m_work(std::move(work)) {
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        m_K[i][j] = p.modal.stiffness_y[i][j];
        m_K[2 + i][2 + j] = p.modal.stiffness_z[i][j];
      }
    m_K[4][4] = p.modal.torsion_stiffness_Nmprad;
    m_beta_bending = p.first_bending_rad_s > 0 ? 2.0 * p.bending_damping_ratio / p.first_bending_rad_s : 0.0;
    m_beta_torsion = p.torsion_rad_s > 0 ? 2.0 * p.torsion_damping_ratio / p.torsion_rad_s : 0.0;
  }
  void realizeTopology(SimTK::State& s) const override {
    m_work->first = s.allocateZ(m_work->subsystem, Vector(2, 0.0));
  }

  // The elastic part is a potential force (calcPotentialEnergy); the
  // damping and tension-correction parts are not: their power integrates
  // into the work ledger's z (shaftWork()).
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<Vec3>&,
                 Vector& mobility_forces) const override {
    const Vector& q_mob = m_head.getQAsVector(s);
    const Vector& u_mob = m_head.getUAsVector(s);
    double q[kModalCoordinates], u[kModalCoordinates];
    for (int i = 0; i < kModalCoordinates; ++i) {
      q[i] = q_mob[kModalMobility[i]];
      u[i] = u_mob[kModalMobility[i]];
    }
    double Kg[2][2] = {};
    if (m_geometric) tensionStiffness(s, Kg);
    double p_damping = 0.0, p_tension = 0.0;
    for (int i = 0; i < kModalCoordinates; ++i) {
      const double beta = i < 4 ? m_beta_bending : m_beta_torsion;
      double f_elastic = 0.0, f_damping = 0.0, f_tension = 0.0;
      for (int j = 0; j < kModalCoordinates; ++j) {
        f_elastic -= m_K[i][j] * q[j];
        f_damping -= m_K[i][j] * beta * u[j];
      }
      if (i < 4) {  // the same tension stiffens both bending planes
        const int plane = i / 2, k = i % 2;
        f_tension = -(Kg[k][0] * q[2 * plane] + Kg[k][1] * q[2 * plane + 1]);
      }
      p_damping += f_damping * u[i];
      p_tension += f_tension * u[i];
      m_head.applyOneMobilityForce(s, kModalMobility[i], f_elastic + f_damping + f_tension, mobility_forces);
    }
    Vector& zdot = s.updZDot(m_work->subsystem);
    zdot[m_work->first] = p_damping;
    zdot[m_work->first + 1] = p_tension;
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    const Vector& q_mob = m_head.getQAsVector(s);
    double e = 0.0;
    for (int i = 0; i < kModalCoordinates; ++i)
      for (int j = 0; j < kModalCoordinates; ++j)
        e += 0.5 * q_mob[kModalMobility[i]] * m_K[i][j] * q_mob[kModalMobility[j]];
    return e;
  }

private:
  // K_g = a·A + Ω⊥²·S (geometric_stiffness.h) from the clamp's velocity
  // state: axis x of the clamp frame F, spin normal to it, and the
  // steady-rotation estimate −(ω × v)·x of the outward axial acceleration.
  void tensionStiffness(const SimTK::State& s, double Kg[2][2]) const {
    const SimTK::MobilizedBody& clamp = m_head.getParentMobilizedBody();
    const SimTK::UnitVec3 x_G = clamp.getBodyRotation(s) * m_X_PF.R().x();
    const Vec3& w_G = clamp.getBodyAngularVelocity(s);
    const Vec3 v_G = clamp.findStationVelocityInGround(s, m_X_PF.p());
    const double w_axial = SimTK::dot(w_G, x_G);
    const double spin2 = SimTK::dot(w_G, w_G) - w_axial * w_axial;
    // Tension only: a compressive estimate is not trusted (geometric_stiffness.cpp).
    const double outward = std::max(0.0, -SimTK::dot(SimTK::cross(w_G, v_G), x_G));
    const double head_tension_N = m_Kg.head_mass_kg * (outward + spin2 * m_Kg.head_arm_m);
    const ModalShaft::Mat2 basis = m_Kg.basisCorrectionAt(head_tension_N);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        Kg[i][j] = outward * m_Kg.per_axial_field[i][j] + spin2 * m_Kg.per_spin_squared[i][j] +
                   basis[i][j];
  }

  SimTK::MobilizedBody m_head;
  SimTK::Transform m_X_PF;
  bool m_geometric;
  GeometricStiffness m_Kg;
  double m_K[kModalCoordinates][kModalCoordinates] = {};
  double m_beta_bending = 0.0, m_beta_torsion = 0.0;
  std::shared_ptr<ShaftWorkSlot> m_work;
};

}  // namespace

void ModalRangeMonitor::check(const SimTK::State& state) {
  ++m_steps;
  if (m_head.getNumQ(state) != kModalCoordinates) return;
  const Vector& q = m_head.getQAsVector(state);
  const double tip_m = std::hypot(q[kModalMobility[0]], q[kModalMobility[2]]);
  m_max_m = std::max(m_max_m, tip_m);
  if (tip_m > m_valid_m) {
    if (m_steps_out++ == 0) m_first_out_s = state.getTime();
  }
}

SimTK::MassProperties modalHeadBodyMass(const ModalElementParams& p) {
  const TipBody& t = p.tip;
  const auto& J = t.inertia_about_cg_InB;
  const Vec3 p_cg(t.p_TipCg_InB.x, t.p_TipCg_InB.y, t.p_TipCg_InB.z);
  const SimTK::Inertia head_about_tip =
      SimTK::Inertia(J.xx, J.yy, J.zz, J.xy, J.xz, J.yz).shiftFromMassCenter(p_cg, t.mass_kg);
  const double ma = p.modal.addon_mass_kg;
  const Vec3 p_addon(-p.modal.addon_inboard_m, 0.0, 0.0);
  const SimTK::Inertia addon_about_tip =
      SimTK::Inertia(p.modal.addon_polar_inertia_kgm2, p.modal.addon_inertia_kgm2,
                     p.modal.addon_inertia_kgm2)
          .shiftFromMassCenter(p_addon, ma);
  const double m = t.mass_kg + ma;
  const Vec3 com = (t.mass_kg * p_cg + ma * p_addon) / m;
  return SimTK::MassProperties(m, com, head_about_tip + addon_about_tip);
}

SimTK::MobilizedBody::FunctionBased addModalHead(SimTK::SimbodyMatterSubsystem& /*matter*/,
                                                 SimTK::GeneralForceSubsystem& forces,
                                                 SimTK::MobilizedBody& clamp_body,
                                                 const SimTK::Transform& X_ClampF,
                                                 const ModalElementParams& p,
                                                 std::shared_ptr<ShaftWorkSlot> work) {
  // Spatial coordinates in the order FunctionBased takes them: three
  // rotations (about the axes given, body-fixed, in order), then three
  // translations along x, y, z of F.
  // Mobilities in kModalMobility's order: θy, θz, φ, δy, δz.
  constexpr int kThetaY = kModalMobility[1], kThetaZ = kModalMobility[3], kPhi = kModalMobility[4],
                kDeltaY = kModalMobility[0], kDeltaZ = kModalMobility[2];
  Array_<const Function*> functions;
  Array_<Array_<int>> args;
  functions.push_back(linearIn(1.0));   // θy about z
  args.push_back({kThetaY});
  functions.push_back(linearIn(-1.0));  // −θz about y
  args.push_back({kThetaZ});
  functions.push_back(linearIn(1.0));   // φ about x (the deformed tangent)
  args.push_back({kPhi});
  functions.push_back(new AxialTipPosition(p.modal.flexible_length_m, p.modal.foreshortening));
  args.push_back({kDeltaY, kThetaY, kDeltaZ, kThetaZ});  // its arguments in modal order
  functions.push_back(linearIn(1.0));   // δy
  args.push_back({kDeltaY});
  functions.push_back(linearIn(1.0));   // δz
  args.push_back({kDeltaZ});
  const Array_<Vec3> axes = {Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(1, 0, 0),
                             Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  SimTK::MobilizedBody::FunctionBased head(clamp_body, X_ClampF, SimTK::Body::Rigid(modalHeadBodyMass(p)),
                                           SimTK::Transform(), kModalCoordinates, functions, args,
                                           axes);
  work->subsystem = forces.getMySubsystemIndex();
  SimTK::Force::Custom(forces, new ModalStiffness(head, X_ClampF, p, std::move(work)));
  return head;
}

}  // namespace golfdrive::shaft
