#pragma once
// Internal to the drive (drive.cpp and friends): the per-run state the
// impact event works on, the shaft-deflection sampler and small helpers.
#include <Simbody.h>

#include <vector>

#include "scenarios/drive/drive.h"

namespace golfdrive::scenarios {

/// One drive in progress: the teed ball, the clubhead, and what the impact
/// event has found so far.
struct DriveInProgress {
  DriveInProgress(const DriveSetup& s, const DriveAtAddress& r)
      : setup(s), rig(r), head(s.club.head), ball(s.flight.ball),
        p_GBall(r.p_GBallCentre_m) {}
  const DriveSetup& setup;
  const DriveAtAddress& rig;
  impact::Clubhead head;
  impact::Ball ball;
  Vec3 p_GBall;
  bool impact_done = false;
  DriveResult result;

  /// The impact event's witness (Position stage): gap ball-face, m.
  double witness(const golfer::GolferSystem& g, const SimTK::State& s) const;
  /// The impact event's handler: impact, then the flight at once (so the
  /// follow-through's samples can show the ball); true ends the swing.
  bool onContact(const golfer::GolferSystem& g, SimTK::State& s);
  /// The ball's centre at time t of the swing's clock.
  Vec3 ballCentreAt(double t_s) const;
};

/// The ball's centre when it touches the face at the face centre: one
/// radius along the face-centre normal (G). Where the optimiser imposes its
/// impacts and where the drive's window points tee the ball.
inline Vec3 ballCentreAtFaceCentre(const golfer::GolferSystem& g, const SimTK::State& s,
                                   const impact::Clubhead& head, double ball_radius_m) {
  return g.faceCentreInGround(s) + impact::faceCentreNormal(head, g.headRotation(s)) * ball_radius_m;
}

/// Thesis Sec. 3.5.3's window around the teed ball for this rig.
golfer::BallWindow ballWindow(const DriveSetup& setup, const DriveAtAddress& rig);

/// Applies the ball's reaction −J at the contact point to the clubhead
/// body as an impulse: Δu = M⁻¹(Jᵀ(−J) − Gᵀλ) with G Δu = 0, so the
/// closed loop stays closed and momentum is exchanged exactly.
void applyImpulseToHead(const golfer::GolferSystem& g, SimTK::State& s,
                        const impact::ImpactResult& impact);

/// Shaft deflections (thesis Sec. 4.1.5) at every output sample.
class ShaftSampler {
public:
  ShaftSampler(const golfer::GolferSystem& g, const impact::Clubhead& head);
  void sample(const SimTK::State& s);
  /// Every integrator step: the element's valid range (shaft.h).
  void observeStep(const SimTK::State& s);
  /// Adds shaft_lead_mm, shaft_toe_down_mm, shaft_twist_deg and
  /// shaft_within_valid_range (1/0) to the rows.
  void appendColumns(golfer::SwingResult& swing) const;
  /// The largest tip slope, deflection and range fraction seen, and
  /// whether both stayed in range.
  const shaft::ShaftRange& worstRange() const { return m_worst; }
  /// The extremes of the samples, and the first step or sample out of range.
  DriveResult::ShaftExtremes extremes() const;

private:
  void record(const shaft::ShaftRange& r, double time_s);

  const golfer::GolferSystem& m_golfer;
  shaft::ClubGeometry m_geometry;
  SimTK::Vec3 m_p_HTip;
  std::vector<shaft::ShaftDeflection> m_samples;
  std::vector<double> m_sample_times_s;
  std::vector<bool> m_in_range;
  shaft::ShaftRange m_worst;
  double m_left_range_at_s = -1.0;
};

}  // namespace golfdrive::scenarios
