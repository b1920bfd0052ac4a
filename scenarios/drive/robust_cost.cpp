// The robust swing cost (robust_cost.h): the nominal swing's level and tee,
// then N common-random-number timing-noise drives on that tee, scored by
// their mean drive cost.
#include "scenarios/drive/robust_cost.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/input_error.h"
#include "core/units.h"

namespace golfdrive::scenarios {

namespace {

void checkRange(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw InputError("robustness: " + std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " + std::to_string(value));
}

// The drive of a draw: the optimisation's golfer, club, impact model, ball
// and flight, and its swing settings (the search's accuracy). No samples
// are kept and the swing stops at impact: only the strike and the flight
// are scored.
DriveSetup drawDriveSetup(const SwingOptimizationSetup& s) {
  DriveSetup d;
  d.golfer = s.golfer;
  d.address = s.address;
  d.club_model = s.club_model;
  d.club = s.club;
  d.schedule = s.start;
  d.tee.length_m = TeeSetup::lengthForBallBottomHeight_m(s.address.tee_height_m);
  d.impact_model = s.impact_model;
  d.swing = s.swing;
  d.swing.sample_interval_s = -1.0;
  d.stop_at_impact = true;
  d.flight = s.flight;
  d.outputs = {false, false, false, false};
  return d;
}

}  // namespace

// A worker's rig for the draws: its own club model (Simbody systems are
// not shared between threads), the optimisation's address pose, and the
// drive setup whose schedule, ball and ground each draw sets.
struct RobustSwingCost::DrawWorker {
  DriveSetup setup;
  DriveAtAddress rig;
};

RobustSwingCost::RobustSwingCost(const SwingOptimizationSetup& setup, const RobustnessOptions& options,
                                 int workers)
    : m_cost(setup, workers), m_options(options) {
  if (!(options.draws >= 1 && options.draws <= 256))
    throw InputError("robustness: draws must be in [1, 256], got " + std::to_string(options.draws));
  checkRange("timing_noise_ms", 1e3 * options.timing_noise_s, 0.1, 50.0);
  checkRange("miss_penalty_yd", options.miss_penalty_yd, 0.0, kFeasibleCap);
  checkRange("off_face_penalty_yd", options.off_face_penalty_yd, 0.0, kFeasibleCap);
  m_offsets = drawTimingOffsets(options.draws, options.timing_noise_s, options.seed);
  for (int k = 0; k < workers; ++k) {
    auto w = std::make_unique<DrawWorker>();
    w->setup = drawDriveSetup(m_cost.setup());
    w->rig.club = shaft::makeClubModel(w->setup.club_model, w->setup.club);
    w->rig.pose = m_cost.pose();
    m_draw_workers.push_back(std::move(w));
  }
}

RobustSwingCost::~RobustSwingCost() = default;

RobustDraw RobustSwingCost::runDraw(DrawWorker& w, const Timings& offsets_s) const {
  const golfer::ActivationSchedule nominal = w.setup.schedule;
  const NoisySchedule noisy = noisySchedule(nominal, offsets_s);
  RobustDraw d;
  d.sequencing_clamps = noisy.sequencing_clamps;
  w.setup.schedule = noisy.schedule;
  try {
    const DriveResult r = simulateDrive(w.setup, w.rig);
    d.strike = strikeOutcome(r);
    if (r.impact_found) d.clubhead_speed_mph = units::mpsToMph(r.delivery.clubhead_speed_mps);
    if (d.strike == std::string("face")) {
      d.carry_yd = units::mToYd(r.flight.carry_m);
      d.offline_yd = units::mToYd(r.flight.offline_m);
      d.cost_yd = std::min(driveCost_yd(d.carry_yd, d.offline_yd), kFeasibleCap);
    } else {
      d.cost_yd = d.strike == std::string("off_face") ? m_options.off_face_penalty_yd : m_options.miss_penalty_yd;
    }
  } catch (const std::exception&) {
    // A drive a module rejects (an integration failure, a contact check)
    // is a draw that sent no ball away: scored as a miss.
    d.strike = "error";
    d.cost_yd = m_options.miss_penalty_yd;
  }
  w.setup.schedule = nominal;
  return d;
}

RobustEvaluation RobustSwingCost::evaluate(const std::vector<double>& x, int worker, double abandon_above) {
  RobustEvaluation out;
  out.nominal = m_cost.evaluate(x, worker, abandon_above);
  out.cost = out.nominal.cost;
  const SwingEvaluation& n = out.nominal;
  const bool strike = n.struck && (n.level == CostLevel::Feasible || n.level == CostLevel::ShaftOutOfRange);
  if (!strike) return out;

  DrawWorker& w = *m_draw_workers.at(std::size_t(worker));
  const ScheduleSpace& space = m_cost.space();
  w.setup.schedule = space.toSchedule(space.repair(x));
  // The nominal's tee, from its posture: a raise of the hips is modelled
  // as SwingCost does, in the golfer's frame (the ball and the ground
  // lowered by it).
  w.rig.p_GBallCentre_m = n.p_GBallCentre_m - Vec3{0.0, n.hip_raise_m, 0.0};
  w.setup.flight = m_cost.setup().flight;
  w.setup.flight.ground_height_m -= n.hip_raise_m;

  double sum = 0.0, carry_sum = 0.0, carry_sq = 0.0;
  for (const Timings& offsets : m_offsets) {
    RobustDraw d = runDraw(w, offsets);
    sum += d.cost_yd;
    if (d.strike == "face") ++out.struck, carry_sum += d.carry_yd, carry_sq += d.carry_yd * d.carry_yd;
    else if (d.strike == "off_face") ++out.off_face;
    else if (d.strike == "missed") ++out.missed;
    else ++out.errors;
    out.draws.push_back(std::move(d));
  }
  out.scored = true;
  out.mean_draw_cost_yd = sum / double(m_offsets.size());
  if (out.struck > 0) {
    out.struck_mean_carry_yd = carry_sum / out.struck;
    if (out.struck > 1)
      out.struck_carry_sd_yd = std::sqrt(std::max(
          0.0, (carry_sq - out.struck * out.struck_mean_carry_yd * out.struck_mean_carry_yd) / (out.struck - 1)));
  }
  double cost = n.level == CostLevel::ShaftOutOfRange
                    ? shaftRangeCost_yd(out.mean_draw_cost_yd, n.max_shaft_range_fraction)
                    : std::min(out.mean_draw_cost_yd, kFeasibleCap);
  // SwingCost's repair factor (swing_cost.h), on the robust cost.
  const double d2 = n.repair_distance * n.repair_distance;
  cost += kRepairWeight * d2 * (1.0 + std::fabs(cost));
  out.cost = cost;
  return out;
}

}  // namespace golfdrive::scenarios
