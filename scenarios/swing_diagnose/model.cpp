// Model swings for diagnose-swing: a drive per point, read as kinematics
// the way a measured swing.csv is read, its events found the same way.
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/swing_diagnose/swing_diagnose_internal.h"

namespace golfdrive::scenarios::swingdiag {

// The model's swing table is read as its swing.csv would be: its global
// segment angles (pelvis_rotation_global_rad, thorax_rotation_global_rad,
// x_factor_rad: the pelvis's lead-hip direction and the shoulder line about
// Ground's +Y, + toward the target, golfer/swing.cpp) are the channels a
// measured file gives, and a lumbar model's torso_rotation is read as the
// trunk's turn on the pelvis (lumbar + torso, swing_kinematics.cpp).

ModelEvaluator::ModelEvaluator(const DriveSetup& setup, int threads, bool events_by_speed)
    : m_setup(setup), m_events_by_speed(events_by_speed) {
  // The CSV's sample rate whatever the scenario says: the grid needs samples.
  if (!(m_setup.swing.sample_interval_s > 0.0)) m_setup.swing.sample_interval_s = 0.002;
  m_rigs.push_back(prepareDrive(m_setup));
  for (int w = 1; w < std::max(1, threads); ++w) {
    DriveAtAddress copy;
    copy.club = shaft::makeClubModel(m_setup.club_model, m_setup.club);
    copy.pose = m_rigs[0].pose;
    copy.p_GBallCentre_m = m_rigs[0].p_GBallCentre_m;
    m_rigs.push_back(std::move(copy));
  }
  m_setups.assign(m_rigs.size(), m_setup);
}

int ModelEvaluator::simulations() const {
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_simulations;
}

ModelSwing ModelEvaluator::evaluate(const golfer::GolferParams& golfer, const golfer::ActivationSchedule& schedule,
                                    const std::vector<double>& key, int worker) {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto it = m_cache.find(key);
    if (it != m_cache.end()) return it->second;
    ++m_simulations;
  }
  DriveSetup& setup = m_setups[std::size_t(worker)];
  setup.golfer = golfer;
  setup.schedule = schedule;
  ModelSwing out;
  try {
    const DriveResult r = simulateDrive(setup, m_rigs[std::size_t(worker)]);
    SwingKinematics k = kinematicsFromColumns(r.swing.columns, r.swing.rows, "model swing");
    if (m_events_by_speed) {
      k.face_x_m.clear();
      k.face_y_m.clear();
    }
    const SwingEventTimes events = swingEvents(k, std::nullopt);
    out.swing = normaliseSwing(k, events);
    out.ok = true;
    out.struck = r.flown && r.impact_found && r.strike_on_face;
    // At the crossing of the address face plane (the measured swing's
    // impact event alike), struck or not.
    out.clubhead_speed_mph = units::mpsToMph(r.swing.crossing.speed_mps);
    out.carry_yd = r.flown ? units::mToYd(r.flight.carry_m) : 0.0;
  } catch (const DriveFailure& e) {
    out.failure = e.what();
  } catch (const InputError& e) {
    out.failure = e.what();
  }
  std::lock_guard<std::mutex> lock(m_mutex);
  m_cache.emplace(key, out);
  return out;
}

golfer::GolferParams candidateGolfer(const golfer::GolferParams& base, const SwingCandidate& cand,
                                     const std::vector<double>& values) {
  golfer::GolferParams g = base;
  if (!values.empty()) cand.apply(values.data(), g);
  return g;
}

}  // namespace golfdrive::scenarios::swingdiag
