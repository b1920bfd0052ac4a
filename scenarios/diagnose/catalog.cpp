// The catalog of candidate model extensions for `golfdrive diagnose`:
// named physical effects, each with bounded parameters (issue 8). The
// ball-flight entries use the extension points ballflight::FlightParams
// already carries; the bounds span what weather, equipment and launch
// monitors plausibly produce, and no more, so a fit cannot wander into
// unphysical models to soak up noise.
#include <mutex>
#include <stdexcept>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/diagnose/diagnose.h"

namespace golfdrive::scenarios {
namespace {

std::vector<Candidate> ballFlightCandidates() {
  std::vector<Candidate> c;
  c.push_back({"wind",
               "a constant wind, + downrange (wind_x) and + right of the target line (wind_z)",
               {{"wind_x_mps", 0.0, -15.0, 15.0, 1e-3}, {"wind_z_mps", 0.0, -15.0, 15.0, 1e-3}},
               [](const double* v, ballflight::FlightParams& f, LaunchConditions&) {
                 f.wind.velocity_mps_InG = {v[0], 0.0, v[1]};
               }});
  // 0.9 .. 1.5 kg/m³ covers 3000 m altitude on a hot day to -30 °C at sea level.
  c.push_back({"air_density", "air density other than the model's (weather, altitude)",
               {{"air_density_kgm3", 1.225, 0.9, 1.5, 1e-4}},
               [](const double* v, ballflight::FlightParams& f, LaunchConditions&) {
                 f.air_density_kgm3 = v[0];
               }});
  c.push_back({"spin_decay", "spin decays at another rate: g in C_M = g·S (Eq. 3.15 has 0.01)",
               {{"spin_decay_coefficient", 0.01, 0.0, 0.1, 1e-5}},
               [](const double* v, ballflight::FlightParams& f, LaunchConditions&) {
                 f.aero.spin_decay_coefficient = v[0];
               }});
  c.push_back({"drag_reynolds",
               "drag depends on Reynolds number: C_D += k·(Re/1.5e5 − 1), Re = |v_r|·d/ν",
               {{"drag_reynolds_slope", 0.0, -0.3, 0.3, 1e-4}},
               [](const double* v, ballflight::FlightParams& f, LaunchConditions&) {
                 f.aero.drag_reynolds_slope = v[0];
               }});
  c.push_back({"lift_scale", "lift differs from Eq. 3.15 by a factor (ball cover, dimples)",
               {{"lift_scale", 1.0, 0.5, 1.5, 1e-4}},
               [](const double* v, ballflight::FlightParams& f, LaunchConditions&) {
                 f.aero.lift_scale = v[0];
               }});
  c.push_back({"spin_bias", "the launch monitor's spin is off by a factor (both components)",
               {{"spin_scale", 1.0, 0.5, 1.5, 1e-4}},
               [](const double* v, ballflight::FlightParams&, LaunchConditions& l) {
                 l.backspin_radps *= v[0];
                 l.sidespin_radps *= v[0];
               }});
  c.push_back({"speed_bias", "the launch monitor's ball speed is off by a factor",
               {{"speed_scale", 1.0, 0.8, 1.2, 1e-5}},
               [](const double* v, ballflight::FlightParams&, LaunchConditions& l) {
                 l.ball_speed_mps *= v[0];
               }});
  return c;
}

// Impact-data candidates: properties of the clubhead that a fitting
// session cannot see but that shape every launch (data.md: COR 0.83 at the
// centre, CG ≈ 35–45 mm behind the face, bulge ≈ 300 mm). The baselines are
// impact::Clubhead's defaults, the model diagnose checks.
std::vector<Candidate> impactCandidates() {
  const impact::Clubhead head;
  std::vector<Candidate> c;
  Candidate cor{"cor", "the face's centre COR differs from the head model's", {{"cor_at_centre", head.cor_at_centre, 0.6, 0.95, 1e-5}}, nullptr};
  cor.kind = DataKind::Impact;
  cor.apply_to_head = [](const double* v, impact::Clubhead& h) { h.cor_at_centre = v[0]; };
  c.push_back(cor);
  // CG position in frame H (x toward the target, so the CG is at x < 0;
  // y up; z toward the toe), mm.
  Candidate cg{"cg_offset", "the head's CG is elsewhere: depth (x), height (y), toe-ward (z), frame H",
               {{"cg_x_mm", units::mToMm(head.p_HCg_InH.x), -60.0, -20.0, 1e-3},
                {"cg_y_mm", units::mToMm(head.p_HCg_InH.y), -10.0, 12.0, 1e-3},
                {"cg_z_mm", units::mToMm(head.p_HCg_InH.z), -12.0, 12.0, 1e-3}},
               nullptr};
  cg.kind = DataKind::Impact;
  cg.apply_to_head = [](const double* v, impact::Clubhead& h) {
    h.p_HCg_InH = {units::mmToM(v[0]), units::mmToM(v[1]), units::mmToM(v[2])};
  };
  c.push_back(cg);
  // 200 mm keeps the 100 mm wide face outline on the torus; beyond 800 mm
  // a face is practically flat heel to toe.
  Candidate bulge{"bulge_radius", "the face's heel-toe curvature differs",
                  {{"bulge_radius_mm", units::mToMm(head.bulge_radius_m), 200.0, 800.0, 1e-2}}, nullptr};
  bulge.kind = DataKind::Impact;
  bulge.apply_to_head = [](const double* v, impact::Clubhead& h) { h.bulge_radius_m = units::mmToM(v[0]); };
  c.push_back(bulge);
  return c;
}

std::vector<Candidate>& catalog() {
  static std::vector<Candidate> all = [] {
    auto list = ballFlightCandidates();
    for (auto& c : impactCandidates()) list.push_back(std::move(c));
    return list;
  }();
  return all;
}

std::mutex& catalogMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void registerCandidate(Candidate candidate) {
  std::lock_guard<std::mutex> lock(catalogMutex());
  for (const auto& c : catalog())
    if (c.name == candidate.name) throw std::logic_error("candidate '" + candidate.name + "' registered twice");
  catalog().push_back(std::move(candidate));
}

const std::vector<Candidate>& candidateCatalog() { return catalog(); }

std::vector<const Candidate*> candidatesFor(DataKind kind) {
  std::vector<const Candidate*> out;
  for (const auto& c : catalog())
    if (c.kind == kind) out.push_back(&c);
  return out;
}

const std::array<std::string, kOutputCount>& outputNames(DataKind kind) {
  static const std::array<std::string, kOutputCount> flight = {"carry_yd", "offline_yd", "apex_yd",
                                                               "flight_time_s", "landing_angle_deg"};
  static const std::array<std::string, kOutputCount> launch = {
      "ball_speed_mph", "launch_angle_deg", "launch_direction_deg", "backspin_rpm", "sidespin_rpm"};
  return kind == DataKind::Impact ? launch : flight;
}

const Candidate& candidateNamed(const std::string& name) {
  return findNamed(catalog(), name, "candidate");
}

}  // namespace golfdrive::scenarios
