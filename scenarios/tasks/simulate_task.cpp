// `golfdrive run` for a simulate scenario: the drive, then its files --
// results.json (conventions.md keys), swing.csv, flight.csv, the replay
// and the plots -- and the summary a club fitter reads.
#include "scenarios/tasks/simulate_task.h"

#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/input_error.h"
#include "core/units.h"
#include "core/version.h"
#include "scenarios/drive/schedule_space.h"
#include "scenarios/io/club_path_plot.h"
#include "scenarios/io/drive_plots.h"
#include "scenarios/replay/capture.h"
#include "scenarios/replay/golfer_decorations.h"
#include "scenarios/io/output_folder.h"
#include "scenarios/io/results_io.h"

namespace golfdrive::scenarios {
namespace {

using nlohmann::json;

// Golfer, club, tee, ball and (after impact) the ball's whole flight path;
// the renderer draws the ground and the target line.
std::vector<SimTK::DecorativeGeometry> sceneGeometry(const DriveSetup& d, const DriveAtAddress& rig,
                                                     const golfer::GolferSystem& golfer,
                                                     const SimTK::State& state, const Vec3& p_GBall,
                                                     const ballflight::FlightResult* flight) {
  std::vector<SimTK::DecorativeGeometry> g = golferReplayGeometry(golfer, state);
  const double tee_top_m = d.tee.ballBottomHeight_m();
  const Vec3 p_tee = rig.p_GBallCentre_m;
  // A tee: a 6 mm shank and a 12 mm cup under the ball, in a bright orange
  // that stands out from the grass.
  const SimTK::Vec3 tee_rgb(1.0, 0.55, 0.1);
  g.push_back(SimTK::DecorativeCylinder(0.003, 0.5 * tee_top_m)
                  .setTransform(SimTK::Vec3(p_tee.x, 0.5 * tee_top_m, p_tee.z))
                  .setColor(tee_rgb));
  g.push_back(SimTK::DecorativeCylinder(0.006, 0.003)
                  .setTransform(SimTK::Vec3(p_tee.x, tee_top_m - 0.003, p_tee.z))
                  .setColor(tee_rgb));
  g.push_back(SimTK::DecorativeSphere(d.flight.ball.radius_m())
                  .setTransform(shaft::toSimTK(p_GBall))
                  .setColor(SimTK::Vec3(1, 1, 1))
                  .setResolution(2));
  if (flight) {
    const auto& path = flight->trajectory;
    const size_t step = std::max<size_t>(1, path.size() / 60);
    for (size_t i = step; i < path.size(); i += step)
      g.push_back(SimTK::DecorativeLine(shaft::toSimTK(path[i - step].position_m_InG),
                                        shaft::toSimTK(path[i].position_m_InG))
                      .setColor(SimTK::Vec3(1, 0.85, 0.1))
                      .setLineThickness(2));
  }
  return g;
}

json nullable(bool valid, double v) { return valid && std::isfinite(v) ? json(v) : json(nullptr); }

std::string strikeName(const DriveResult& r) {
  if (r.impact_found) return r.strike_on_face ? "face" : "off_face";
  return "missed";
}

// The shaft's valid range and the extremes of its deflection history
// (thesis Sec. 4.1.5 quantities; all zero for a rigid club).
json shaftJson(const DriveResult& r) {
  const DriveResult::ShaftExtremes& e = r.shaft_extremes;
  const auto at = [](double value_mm, double t) { return json{{"mm", value_mm}, {"time_s", t}}; };
  json j = {{"within_valid_range", r.shaft_range.within_valid_range},
          {"fraction_of_valid_range", r.shaft_range.fraction_of_range},
          {"max_tip_deflection_mm", units::mToMm(r.shaft_range.tip_deflection_m)},
          {"max_bending_slope_deg", units::radToDeg(r.shaft_range.bending_slope_rad)},
          {"max_lag", at(units::mToMm(e.max_lag_m), e.max_lag_time_s)},
          {"max_lead", at(units::mToMm(e.max_lead_m), e.max_lead_time_s)},
          {"max_toe_down", at(units::mToMm(e.max_toe_down_m), e.max_toe_down_time_s)},
          {"max_toe_up", at(units::mToMm(e.max_toe_up_m), e.max_toe_up_time_s)},
          {"max_twist", {{"deg", units::radToDeg(e.max_twist_rad)}, {"time_s", e.max_twist_time_s}}}};
  // Only a swing that left the range has a time it left it.
  if (e.left_range_at_s >= 0.0) j["left_valid_range_at_s"] = e.left_range_at_s;
  return j;
}

json feasibilityJson(const golfer::FeasibilityReport& f) {
  json rom = json::object();
  for (int c = 0; c < golfer::kNumCoords; ++c) {
    const auto& info = golfer::jointTable()[c];
    rom[std::string(info.name) + "_" + info.unit] = f.rom_excess[c];
  }
  return {{"feasible", f.feasible()},
          {"range_of_motion_excess", rom},
          {"joints_beyond_range", f.joints_beyond_rom},
          {"segment_intersections", f.segment_intersections},
          {"intersection_time_s", f.intersection_time_s},
          {"intersecting_pairs", f.intersecting_pairs},
          {"max_ground_penetration_mm", units::mToMm(f.max_ground_penetration_m)},
          {"ground_allowance_mm", units::mToMm(f.ground_allowance_m)},
          {"ground_contact", f.ground_contact},
          {"min_ball_window_distance_mm", units::mToMm(f.min_window_distance_m)},
          {"checks_ended_s", f.checks_ended_s}};
}

json scheduleJson(const golfer::ActivationSchedule& s, const std::string& provenance) {
  json j;  // keys sorted, as every results object
  for (const ScheduleKey& k : scheduleKeys()) j[k.name] = s.*(k.member);
  j["provenance"] = provenance;
  return j;
}

}  // namespace

json driveKeyNumbers(const DriveResult& r) {
  const bool flown = r.flown;
  const auto& l = r.impact.launch;
  json j = {{"ball_speed_mph", nullable(flown, units::mpsToMph(l.ball_speed_mps))},
            {"launch_angle_deg", nullable(flown, units::radToDeg(l.launch_angle_rad))},
            {"launch_direction_deg", nullable(flown, units::radToDeg(l.launch_direction_rad))},
            {"backspin_rpm", nullable(flown, units::radpsToRpm(l.backspin_radps))},
            {"sidespin_rpm", nullable(flown, units::radpsToRpm(l.sidespin_radps))},
            {"carry_yd", nullable(flown, units::mToYd(r.flight.carry_m))},
            {"offline_yd", nullable(flown, units::mToYd(r.flight.offline_m))},
            {"apex_yd", nullable(flown, units::mToYd(r.flight.apex_m))}};
  if (r.impact_found)
    addDeliveryKeys(j, r.delivery, r.impact);
  else
    addNullDeliveryKeys(j);
  return j;
}

namespace {

std::string printed(const char* format, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// plots/strike.png (where this drive met the face), plots/club_path.png
// (the face centre's path through impact) and, when the ball flew,
// plots/shot_summary.png and .pdf: the delivery, launch and flight numbers
// beside the side and top views, the club path from above and the strike.
void writeStrikeAndSummary(OutputFolder& folder, const impact::Clubhead& head, double ball_radius_m,
                           const DriveResult& r) {
  const ClubDeliveryDeg delivery{units::mpsToMph(r.delivery.clubhead_speed_mps), units::radToDeg(r.delivery.path_rad),
                                 units::radToDeg(r.delivery.attack_angle_rad),
                                 units::radToDeg(r.delivery.face_angle_rad),
                                 units::radToDeg(r.delivery.dynamic_loft_rad)};
  // The face centre's path through impact, when the swing was sampled
  // (swing.csv rows; time_s is the first column) before the impact.
  const auto before = std::count_if(r.swing.rows.begin(), r.swing.rows.end(),
                                    [&](const std::vector<double>& row) { return row[0] <= r.impact_time_s; });
  const bool path_sampled = before >= 3;
  if (path_sampled)
    clubPathPage(r.swing.columns, r.swing.rows, r.impact_time_s, delivery, ball_radius_m)
        .write(folder.path("plots/club_path.png"));
  const double half_w = units::mToMm(head.face_half_width_m), half_h = units::mToMm(head.face_half_height_m);
  const Plot strike = strikePlot(half_w, half_h, units::mToMm(r.impact.toe_m), units::mToMm(r.impact.up_m));
  strike.write(folder.path("plots/strike.png"));
  if (!r.flown) return;
  const impact::Delivery& d = r.delivery;
  const auto& l = r.impact.launch;
  const auto side = [](double v, const char* neg, const char* pos) { return v < 0 ? neg : pos; };
  PlotPage page;
  page.title = "shot summary";
  page.caption = std::string("golfdrive ") + versionString() + "; angles in deg, + up / + right (docs/conventions.md)";
  page.texts.push_back({"delivery (first contact)",
                        {printed("clubhead speed  %.1f mph", units::mpsToMph(d.clubhead_speed_mps)),
                         printed("attack angle  %+.1f deg", units::radToDeg(d.attack_angle_rad)),
                         printed("club path  %+.1f deg", units::radToDeg(d.path_rad)),
                         printed("face angle  %+.1f deg", units::radToDeg(d.face_angle_rad)),
                         printed("dynamic loft  %.1f deg", units::radToDeg(d.dynamic_loft_rad)),
                         printed("strike  %.1f mm ", std::fabs(units::mToMm(r.impact.toe_m))) +
                             side(r.impact.toe_m, "heel", "toe") +
                             printed(", %.1f mm ", std::fabs(units::mToMm(r.impact.up_m))) +
                             side(r.impact.up_m, "low", "high")},
                        0.025, 0.08});
  page.texts.push_back({"launch",
                        {printed("ball speed  %.1f mph", units::mpsToMph(l.ball_speed_mps)),
                         printed("smash factor  %.2f", l.ball_speed_mps / d.clubhead_speed_mps),
                         printed("launch angle  %.1f deg", units::radToDeg(l.launch_angle_rad)),
                         printed("launch direction  %+.1f deg", units::radToDeg(l.launch_direction_rad)),
                         printed("backspin  %.0f rpm", units::radpsToRpm(l.backspin_radps)),
                         printed("sidespin  %+.0f rpm", units::radpsToRpm(l.sidespin_radps))},
                        0.025, 0.38});
  page.texts.push_back({"flight",
                        {printed("carry  %.1f yd", units::mToYd(r.flight.carry_m)),
                         printed("offline  %.1f yd ", std::fabs(units::mToYd(r.flight.offline_m))) +
                             side(r.flight.offline_m, "left", "right"),
                         printed("apex  %.1f yd", units::mToYd(r.flight.apex_m)),
                         printed("flight time  %.2f s", r.flight.flight_time_s),
                         printed("landing angle  %.1f deg (descending)", units::radToDeg(r.flight.landing_angle_rad)),
                         printed("total  %.1f yd (roll %+.1f yd)", units::mToYd(r.runout.total_m),
                                 units::mToYd(r.runout.roll_m))},
                        0.025, 0.66});
  if (path_sampled) {
    page.panels.push_back({flightSidePlot(r.flight.trajectory, &r.runout), 0.30, 0.05, 0.42, 0.46});
    page.panels.push_back(
        {clubPathTopPlot(r.swing.columns, r.swing.rows, r.impact_time_s, delivery, ball_radius_m), 0.72, 0.05, 0.28, 0.46});
  } else {
    page.panels.push_back({flightSidePlot(r.flight.trajectory, &r.runout), 0.30, 0.05, 0.70, 0.46});
  }
  page.panels.push_back({flightTopPlot(r.flight.trajectory, &r.runout), 0.30, 0.52, 0.36, 0.45});
  page.panels.push_back({strike, 0.66, 0.52, 0.34, 0.45});
  page.write(folder.path("plots/shot_summary.png"));
  page.write(folder.path("plots/shot_summary.pdf"));
}

}  // namespace

json driveResultsJson(const Scenario& s, const DriveAtAddress& rig, const DriveResult& r) {
  const DriveSetup& d = s.drive;
  json j = resultsHeader(s);
  j["swing_integrator"] = {{"method", d.swing.integrator},
                           {"accuracy", d.swing.accuracy},
                           {"loop_tolerance_m", d.swing.constraint_tolerance},
                           {"impact_event_window_s", 1e-6}};
  j["strike"] = strikeName(r);
  j.update(driveKeyNumbers(r));
  if (r.impact_found)
    addDeliveryAngleKeys(j, r.delivery);
  else
    addNullDeliveryAngleKeys(j);
  if (r.flown) {
    addLaunchKeys(j, r.impact.launch);  // the same values, plus spin axis and landing
    addFlightKeys(j, r.flight);
    if (r.flight.landed) addRunoutKeys(j, r.runout, r.flight);
    j["smash_factor"] = r.impact.launch.ball_speed_mps / r.delivery.clubhead_speed_mps;
  }
  j["max_constraint_error_m"] = r.swing.max_loop_error_m;
  j["simulated_time_s"] = r.simulated_time_s;
  j["wall_time_s"] = r.wall_s;
  j["impact"] = {{"time_s", nullable(r.impact_found, r.impact_time_s)},
                 {"witness_gap_mm", units::mToMm(r.impact_gap_m)},
                 {"model", d.impact_model},
                 {"sliding", r.impact.sliding},
                 {"cor", r.impact.cor},
                 {"effective_head_mass_g", units::kgToG(r.impact.effective_head_mass_kg)},
                 {"shaft_lead_mm", units::mToMm(r.shaft_at_impact.lead_m)},
                 {"shaft_toe_down_mm", units::mToMm(r.shaft_at_impact.toe_down_m)},
                 {"shaft_twist_deg", units::radToDeg(r.shaft_at_impact.twist_rad)}};
  j["feasibility"] = feasibilityJson(r.feasibility);
  j["shaft"] = shaftJson(r);
  j["ball_centre_m"] = {rig.p_GBallCentre_m.x, rig.p_GBallCentre_m.y, rig.p_GBallCentre_m.z};
  j["tee_length_in"] = units::mToIn(d.tee.length_m);
  j["club"] = {{"name", d.club_name}, {"model", d.club_model},
               {"length_in", units::mToIn(d.club.length_m)}};
  j["address"] = {{"converged", rig.pose.converged}, {"iterations", rig.pose.iterations},
                  {"closure_error_m", rig.pose.closure_error_m},
                  {"solve_time_s", rig.pose.solve_time_s}};
  j["swing"] = {{"integrator_steps", r.swing.steps},
                {"rejected_steps", r.swing.rejected_steps},
                {"peak_clubhead_speed_mph", units::mpsToMph(r.swing.peak_clubhead_speed_mps)},
                {"power_balance_relative_error", r.swing.powerBalanceError()},
                {"cpu_s", r.swing.cpu_s}};
  j["schedule"] = scheduleJson(d.schedule, d.schedule_provenance);
  return j;
}

void printDriveSummary(std::ostream& out, const DriveResult& r) {
  char buf[320];
  if (!r.impact_found) {
    std::snprintf(buf, sizeof buf,
                  "Strike   none: the clubface never reached the ball (closest approach of the "
                  "ball window %.0f mm); nothing flown\n",
                  units::mToMm(r.feasibility.min_window_distance_m));
    out << buf;
    return;
  }
  const impact::Delivery& d = r.delivery;
  std::snprintf(buf, sizeof buf,
                "Delivery %.1f mph at %.3f s; attack %+.1f deg, path %+.1f deg, face %+.1f deg, "
                "dynamic loft %.1f deg\n",
                units::mpsToMph(d.clubhead_speed_mps), r.impact_time_s,
                units::radToDeg(d.attack_angle_rad), units::radToDeg(d.path_rad),
                units::radToDeg(d.face_angle_rad), units::radToDeg(d.dynamic_loft_rad));
  out << buf;
  std::snprintf(buf, sizeof buf, "Strike   %.1f mm %s, %.1f mm %s of the face centre%s\n",
                std::fabs(units::mToMm(r.impact.toe_m)), r.impact.toe_m >= 0 ? "toward the toe" : "toward the heel",
                std::fabs(units::mToMm(r.impact.up_m)), r.impact.up_m >= 0 ? "high" : "low",
                r.strike_on_face ? "" : " -- OFF THE FACE, nothing flown");
  out << buf;
  if (!r.flown) return;
  printLaunchSummary(out, r.impact.launch);
  printFlightSummary(out, r.flight);
  if (r.flight.landed) printRunoutSummary(out, r.runout);
  std::snprintf(buf, sizeof buf, "Smash    %.2f (ball speed / clubhead speed)\n",
                r.impact.launch.ball_speed_mps / d.clubhead_speed_mps);
  out << buf;
}

DriveResult runDriveScenario(const Scenario& s, const std::string& out_dir) {
  const auto wall0 = std::chrono::steady_clock::now();
  const DriveSetup& d = s.drive;
  const DriveAtAddress rig = prepareDrive(d);
  ReplayRecorder recorder;
  DriveObservers observers;
  if (d.outputs.replay)
    observers.on_swing_sample = [&](const golfer::GolferSystem& g, const SimTK::State& st,
                                    const Vec3& p_GBall, const ballflight::FlightResult* flight) {
      recorder.addFrame(g.system(), st, sceneGeometry(d, rig, g, st, p_GBall, flight),
                        replayMarkers(g, st, p_GBall));
    };
  // The folder as a set (output_folder.h): the earlier run's files go
  // first, results.json comes last, and INCOMPLETE stays until the end.
  OutputFolder folder(out_dir, "run");
  DriveResult r;
  try {
    r = simulateDrive(d, rig, observers);
  } catch (DriveFailure& failure) {
    // The swing up to the failure is kept, and results.json says what
    // happened and when; the command then fails as for bad input (exit 2):
    // the scenario asks for a swing the integrator cannot follow.
    nlohmann::json j = driveResultsJson(s, rig, failure.partial);
    j["status"] = "integrator_failure";
    j["failure_time_s"] = failure.time_s;
    j["failure"] = failure.what();
    if (d.outputs.swing_csv) folder.write("swing.csv", swingCsv(failure.partial.swing));
    folder.write("results.json", jsonText(j, 2) + "\n");
    folder.finish();
    throw InputError(s.source_name + ": " + failure.what() + "; the swing up to then is in " +
                     out_dir + "/ (results.json has status integrator_failure)");
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  if (d.outputs.swing_csv) folder.write("swing.csv", swingCsv(r.swing));
  if (d.outputs.flight_csv && r.flown) folder.write("flight.csv", trajectoryCsv(r.flight.trajectory, &r.runout));
  if (d.outputs.replay) {
    if (r.impact_found) recorder.setEventTime(r.impact_time_s);
    recorder.write(folder.path(kReplayFileName));
  }
  if (d.outputs.plots) {
    folder.record(writeDrivePlots(folder.path("plots"), r.swing.columns, r.swing.rows, r.flight.trajectory,
                                  r.impact_found ? r.impact_time_s : std::nan(""), &r.runout)
                      .written);
    if (r.impact_found) writeStrikeAndSummary(folder, d.club.head, d.flight.ball.radius_m(), r);
  }
  nlohmann::json results = driveResultsJson(s, rig, r);
  results["status"] = "completed";
  folder.write("results.json", jsonText(results, 2) + "\n");
  folder.finish();
  printDriveSummary(std::cout, r);
  if (!r.shaft_range.within_valid_range)
    std::cout << "Warning  the shaft left the modal element's valid range at "
              << r.shaft_extremes.left_range_at_s << " s (tip slope up to "
              << units::radToDeg(r.shaft_range.bending_slope_rad) << " deg, deflection up to "
              << units::mToMm(r.shaft_range.tip_deflection_m) << " mm, "
              << r.shaft_range.fraction_of_range
              << " of the range): its deflections are outside the linear shapes' accuracy\n";
  std::cout << "Run      " << r.swing.steps << " swing steps, loop error "
            << r.swing.max_loop_error_m << " m, " << r.wall_s << " s wall\nResults  " << out_dir
            << "/ (results.json" << (d.outputs.swing_csv ? ", swing.csv" : "")
            << (d.outputs.flight_csv && r.flown ? ", flight.csv" : "")
            << (d.outputs.replay ? ", replay.gdr" : "") << (d.outputs.plots ? ", plots/" : "")
            << ")\n";
  return r;
}

std::string swingCsv(const golfer::SwingResult& r) {
  std::string out;
  for (size_t i = 0; i < r.columns.size(); ++i) out += (i ? "," : "") + r.columns[i];
  out += "\n";
  char buf[32];
  for (const auto& row : r.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.9g", i ? "," : "", row[i]);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace golfdrive::scenarios
