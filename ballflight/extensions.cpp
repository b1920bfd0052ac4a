// The ball-flight extensions (extensions.h). Adding one is adding an entry
// here; every parameter's baseline must leave the flight unchanged
// (tests/ballflight/extensions_test.cpp).
#include "ballflight/extensions.h"

namespace golfdrive::ballflight {
namespace {

std::vector<FlightExtension> makeExtensions() {
  std::vector<FlightExtension> c;
  c.push_back({"wind",
               "a constant wind, + downrange (wind_x) and + right of the target line (wind_z)",
               {{"wind_x_mps", 0.0, -15.0, 15.0, 1e-3}, {"wind_z_mps", 0.0, -15.0, 15.0, 1e-3}},
               [](const double* v, FlightParams& f, LaunchConditions&) {
                 f.wind.velocity_mps_InG = {v[0], 0.0, v[1]};
               }});
  // 0.9 .. 1.5 kg/m³ covers 3000 m altitude on a hot day to -30 °C at sea level.
  c.push_back({"air_density", "air density other than the model's (weather, altitude)",
               {{"air_density_kgm3", 1.225, 0.9, 1.5, 1e-4}},
               [](const double* v, FlightParams& f, LaunchConditions&) {
                 f.air_density_kgm3 = v[0];
               }});
  c.push_back({"spin_decay", "spin decays at another rate: g in C_M = g·S (Eq. 3.15 has 0.01)",
               {{"spin_decay_coefficient", 0.01, 0.0, 0.1, 1e-5}},
               [](const double* v, FlightParams& f, LaunchConditions&) {
                 f.aero.spin_decay_coefficient = v[0];
               }});
  c.push_back({"drag_reynolds",
               "drag depends on Reynolds number: C_D += k·(Re/1.5e5 − 1), Re = |v_r|·d/ν",
               {{"drag_reynolds_slope", 0.0, -0.3, 0.3, 1e-4}},
               [](const double* v, FlightParams& f, LaunchConditions&) {
                 f.aero.drag_reynolds_slope = v[0];
               }});
  c.push_back({"lift_scale", "lift differs from Eq. 3.15 by a factor (ball cover, dimples)",
               {{"lift_scale", 1.0, 0.5, 1.5, 1e-4}},
               [](const double* v, FlightParams& f, LaunchConditions&) {
                 f.aero.lift_scale = v[0];
               }});
  c.push_back({"spin_bias", "the launch monitor's spin is off by a factor (both components)",
               {{"spin_scale", 1.0, 0.5, 1.5, 1e-4}},
               [](const double* v, FlightParams&, LaunchConditions& l) {
                 l.backspin_radps *= v[0];
                 l.sidespin_radps *= v[0];
               }});
  c.push_back({"speed_bias", "the launch monitor's ball speed is off by a factor",
               {{"speed_scale", 1.0, 0.8, 1.2, 1e-5}},
               [](const double* v, FlightParams&, LaunchConditions& l) {
                 l.ball_speed_mps *= v[0];
               }});
  return c;
}

}  // namespace

const std::vector<FlightExtension>& flightExtensions() {
  static const std::vector<FlightExtension> extensions = makeExtensions();
  return extensions;
}

}  // namespace golfdrive::ballflight
