// Parts of the drive that are plain mechanics: the ball window, the impact
// impulse on the club, the shaft-deflection sampler (drive_internal.h).
#include <Simbody.h>

#include <algorithm>

#include "core/units.h"
#include "scenarios/drive/drive_internal.h"

namespace golfdrive::scenarios {

golfer::BallWindow ballWindow(const DriveSetup& setup, const DriveAtAddress& rig) {
  golfer::BallWindow w;
  w.p_GFaceAtAddress_m = rig.pose.p_GFaceCentre_m;
  w.ball_centre_height_m = rig.p_GBallCentre_m.y;
  (void)setup;
  return w;
}

void applyImpulseToHead(const golfer::GolferSystem& g, SimTK::State& s,
                        const impact::ImpactResult& impact) {
  const SimTK::SimbodyMatterSubsystem& matter = g.system().getMatterSubsystem();
  const SimTK::MobilizedBody& head = g.club().head;
  g.system().realize(s, SimTK::Stage::Velocity);
  // The head receives −J at the contact point (impact.h), as a spatial
  // impulse about the head body's origin, in Ground.
  const SimTK::Vec3 J_on_head = -shaft::toSimTK(impact.impulse_on_ball_InG);
  const SimTK::Vec3 r = shaft::toSimTK(impact.p_GContact) - head.getBodyOriginLocation(s);
  SimTK::Vector_<SimTK::SpatialVec> body_impulses(matter.getNumBodies(),
                                                  SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  body_impulses[head.getMobilizedBodyIndex()] = SimTK::SpatialVec(r % J_on_head, J_on_head);
  SimTK::Vector f, du0;
  matter.multiplyBySystemJacobianTranspose(s, body_impulses, f);
  matter.multiplyByMInv(s, f, du0);
  // Constraint impulses keep the loop closed: G (du0 − M⁻¹Gᵀλ) = 0.
  SimTK::Matrix G;
  matter.calcG(s, G);
  const int m = G.nrow(), n = G.ncol();
  SimTK::Matrix MinvGt(n, m);
  for (int k = 0; k < m; ++k) {
    SimTK::Vector col = ~G[k];
    SimTK::Vector out;
    matter.multiplyByMInv(s, col, out);
    MinvGt(k) = out;
  }
  SimTK::Vector du = du0;
  if (m > 0) {
    const SimTK::Matrix A = G * MinvGt;
    const SimTK::Vector b = G * du0;
    SimTK::Vector lambda;
    SimTK::FactorQTZ(A).solve(b, lambda);  // rank-revealing: tolerates redundant rows
    du -= MinvGt * lambda;
  }
  s.updU() += du;
  g.system().realize(s, SimTK::Stage::Velocity);
}

ShaftSampler::ShaftSampler(const golfer::GolferSystem& g, const impact::Clubhead& head)
    : m_golfer(g), m_geometry(g.clubModel().geometry()), m_p_HTip(shaft::toSimTK(head.p_HShaftTip_InH)) {}

// Steps and samples both count: an interpolated sample may see what the
// steps on either side of it did not, and the flag, the worst figures and
// the first time out of range must agree.
void ShaftSampler::record(const shaft::ShaftRange& r, double time_s) {
  m_worst.tip_deflection_m = std::max(m_worst.tip_deflection_m, r.tip_deflection_m);
  m_worst.bending_slope_rad = std::max(m_worst.bending_slope_rad, r.bending_slope_rad);
  m_worst.fraction_of_range = std::max(m_worst.fraction_of_range, r.fraction_of_range);
  if (!r.within_valid_range && (m_left_range_at_s < 0.0 || time_s < m_left_range_at_s))
    m_left_range_at_s = time_s;
  m_worst.within_valid_range = m_worst.within_valid_range && r.within_valid_range;
}

void ShaftSampler::observeStep(const SimTK::State& s) {
  record(shaft::shaftRange(m_golfer.club(), s), s.getTime());
}

void ShaftSampler::sample(const SimTK::State& s) {
  m_samples.push_back(shaft::shaftDeflection(m_golfer.club(), m_geometry, m_p_HTip, s));
  m_sample_times_s.push_back(s.getTime());
  const shaft::ShaftRange r = shaft::shaftRange(m_golfer.club(), s);
  m_in_range.push_back(r.within_valid_range);
  record(r, s.getTime());
}

void swingTableInGolfUnits(golfer::SwingResult& swing) {
  // The golfer writes SI; conventions.md gives clubhead speed in mph.
  const auto it = std::find(swing.columns.begin(), swing.columns.end(), "clubhead_speed_mps");
  if (it == swing.columns.end()) return;
  *it = "clubhead_speed_mph";
  const auto c = static_cast<std::size_t>(it - swing.columns.begin());
  for (auto& row : swing.rows) row[c] = units::mpsToMph(row[c]);
}

DriveResult::ShaftExtremes ShaftSampler::extremes() const {
  DriveResult::ShaftExtremes e;
  const auto keep = [](double value, double t, double& best, double& best_t) {
    if (value > best) {
      best = value;
      best_t = t;
    }
  };
  for (std::size_t i = 0; i < m_samples.size(); ++i) {
    const shaft::ShaftDeflection& d = m_samples[i];
    const double t = m_sample_times_s[i];
    keep(-d.lead_m, t, e.max_lag_m, e.max_lag_time_s);
    keep(d.lead_m, t, e.max_lead_m, e.max_lead_time_s);
    keep(d.toe_down_m, t, e.max_toe_down_m, e.max_toe_down_time_s);
    keep(-d.toe_down_m, t, e.max_toe_up_m, e.max_toe_up_time_s);
    keep(std::fabs(d.twist_rad), t, e.max_twist_rad, e.max_twist_time_s);
  }
  e.left_range_at_s = m_left_range_at_s;
  return e;
}

void ShaftSampler::appendColumns(golfer::SwingResult& swing) const {
  if (swing.columns.empty()) return;  // the swing kept no samples
  if (swing.rows.size() != m_samples.size())
    throw std::logic_error("shaft samples and swing rows are out of step");
  swing.columns.insert(swing.columns.end(), {"shaft_lead_mm", "shaft_toe_down_mm", "shaft_twist_deg",
                                             "shaft_within_valid_range"});
  for (size_t i = 0; i < m_samples.size(); ++i) {
    const shaft::ShaftDeflection& d = m_samples[i];
    swing.rows[i].insert(swing.rows[i].end(), {units::mToMm(d.lead_m), units::mToMm(d.toe_down_m),
                                               units::radToDeg(d.twist_rad),
                                               m_in_range[i] ? 1.0 : 0.0});
  }
}

}  // namespace golfdrive::scenarios

namespace golfdrive::scenarios {

std::vector<WindowPoint> findWindowPoints(const DriveSetup& setup, const DriveAtAddress& rig) {
  const golfer::BallWindow window = ballWindow(setup, rig);
  const impact::Clubhead head = setup.club.head;
  const double r = setup.flight.ball.radius_m();
  std::vector<WindowPoint> points;
  golfer::SwingEvent crossing;
  crossing.name = "ball window plane";
  crossing.direction = golfer::SwingEvent::Direction::Both;
  crossing.earliest_s = golfer::downswingStart_s(setup.schedule);
  // The optimiser's window event (swing_cost.cpp): the ball centre one
  // radius along the face normal from the face centre reaches its teed
  // height, so the offsets below tee the ball where the cost imposed its
  // centre-face impact (the face centre itself is then r sin(loft) lower).
  crossing.witness = [&](const golfer::GolferSystem& g, const SimTK::State& s) {
    return ballCentreAtFaceCentre(g, s, head, r).y - window.ball_centre_height_m;
  };
  crossing.on_event = [&](const golfer::GolferSystem& g, SimTK::State& s) {
    const Vec3 p = g.faceCentreInGround(s);
    if (!window.contains_xz(p)) return false;
    WindowPoint w;
    w.time_s = s.getTime();
    w.p_GFaceCentre_m = p;
    w.v_GFaceCentre_mps = g.faceVelocityInGround(s);
    w.n_face_InG = impact::faceCentreNormal(head, g.headRotation(s));
    const Vec3 ball = p + w.n_face_InG * r;
    w.ball_x_offset_m = ball.x - rig.p_GBallCentre_m.x + setup.tee.ball_x_offset_m;
    w.ball_z_offset_m = ball.z - rig.p_GBallCentre_m.z + setup.tee.ball_z_offset_m;
    w.ball_height_error_m = ball.y - window.ball_centre_height_m;
    points.push_back(w);
    return false;
  };
  golfer::SwingSettings quiet = setup.swing;
  quiet.sample_interval_s = -1;
  golfer::simulateSwing(setup.golfer, *rig.club, rig.pose, setup.schedule, quiet, {}, {crossing});
  return points;
}

}  // namespace golfdrive::scenarios
