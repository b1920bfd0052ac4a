#include "scenarios/config/club_config.h"

#include <filesystem>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/clubhead_config.h"

namespace golfdrive::scenarios {
namespace {

using shaft::Cubic;

// p(x + a): the same physical profile seen from a butt moved a metres
// toward the tip (a shaft cut at the butt).
Cubic shifted(const Cubic& p, double a) {
  return {p.at(a), p.c1 + 2.0 * p.c2 * a + 3.0 * p.c3 * a * a, p.c2 + 3.0 * p.c3 * a, p.c3};
}



// A cubic from 1..4 coefficients in `unit_to_si` units; positive over [0, L].
Cubic readCubic(const YamlMap& m, const std::string& key, const Cubic& si_default, double unit_to_si,
                Range range, double length_m) {
  if (!m.has(key)) return si_default;
  const std::vector<double> c = m.numbers(key, {-1e6, 1e6}, 1, 4);
  Cubic p;
  double* slots[4] = {&p.c0, &p.c1, &p.c2, &p.c3};
  for (size_t i = 0; i < c.size(); ++i) *slots[i] = c[i] * unit_to_si;
  for (int i = 0; i <= 100; ++i) {
    const double x = length_m * i / 100.0;
    const double v = p.at(x) / unit_to_si;
    if (!(v >= range.min && v <= range.max))
      m.fail(key, "the profile is " + std::to_string(v) + " at x = " + std::to_string(x) +
                      " m from the butt; it must stay within [" + std::to_string(range.min) + ", " +
                      std::to_string(range.max) + "] along the shaft");
  }
  return p;
}

void readShaft(const YamlMap& m, shaft::ClubDescription& d) {
  shaft::ShaftProfile& s = d.shaft_profile;
  s.length_m = units::inToM(m.number("length_in", {30.0, 50.0}, units::mToIn(s.length_m)));
  const double trim_m = units::inToM(m.number("butt_trim_in", {0.0, 6.0}, 0.0));
  const double L = s.length_m;
  // Ranges: driver shafts are 40-130 g/m, EI 5-200 N·m², GJ 5-150 N·m²,
  // 6-20 mm diameter; a factor of two beyond is allowed, nothing physical is cut.
  s.mass_per_length_kgpm = readCubic(m, "mass_per_length_gpm", s.mass_per_length_kgpm, 1e-3, {10.0, 300.0}, L);
  s.bending_stiffness_Nm2 = readCubic(m, "ei_nm2", s.bending_stiffness_Nm2, 1.0, {2.0, 400.0}, L);
  s.torsional_stiffness_Nm2 = readCubic(m, "gj_nm2", s.torsional_stiffness_Nm2, 1.0, {2.0, 300.0}, L);
  s.outer_diameter_m = readCubic(m, "outer_diameter_mm", s.outer_diameter_m, 1e-3, {4.0, 30.0}, L);
  d.bending_damping_ratio = m.number("bending_damping_ratio", {0.0, 0.5}, d.bending_damping_ratio);
  d.torsion_damping_ratio = m.number("torsion_damping_ratio", {0.0, 0.5}, d.torsion_damping_ratio);
  m.finish();
  if (trim_m > 0.0) {
    s.mass_per_length_kgpm = shifted(s.mass_per_length_kgpm, trim_m);
    s.bending_stiffness_Nm2 = shifted(s.bending_stiffness_Nm2, trim_m);
    s.torsional_stiffness_Nm2 = shifted(s.torsional_stiffness_Nm2, trim_m);
    s.outer_diameter_m = shifted(s.outer_diameter_m, trim_m);
    s.length_m -= trim_m;
  }
  d.shaft_butt_diameter_m = s.outer_diameter_m.at(0.0);

}

}  // namespace

ClubConfig readClubConfig(const YamlMap& root, const std::string& base_dir) {
  ClubConfig c;
  shaft::ClubDescription& d = c.description;
  c.name = root.text("name", "");
  c.model = root.choice("model", shaft::clubModelNames(), c.model);
  d.length_m = units::inToM(root.number("length_in", clubLengthRange_in(), units::mToIn(d.length_m)));
  d.grip_mass_kg = units::gToKg(root.number("grip_mass_g", {0.0, 150.0}, units::kgToG(d.grip_mass_kg)));
  d.grip_length_m = units::inToM(root.number("grip_length_in", {4.0, 15.0}, units::mToIn(d.grip_length_m)));
  d.butt_counterweight_kg =
      units::gToKg(root.number("butt_counterweight_g", {0.0, 100.0}, units::kgToG(d.butt_counterweight_kg)));
  d.lead_grip_from_butt_m =
      units::inToM(root.number("lead_grip_from_butt_in", {0.0, 6.0}, units::mToIn(d.lead_grip_from_butt_m)));
  d.hand_spacing_m = units::inToM(root.number("hand_spacing_in", {0.0, 5.0}, units::mToIn(d.hand_spacing_m)));
  if (auto s = root.optionalMap("shaft")) readShaft(*s, d);
  if (root.has("head_file") && root.has("head")) root.fail("head", "give head_file or head, not both");
  if (root.has("head_file")) {
    std::filesystem::path file = root.text("head_file");
    if (file.is_relative()) file = std::filesystem::path(base_dir) / file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      root.fail("head_file", "no such file: " + echoText(file.string()));
    d.head = loadClubheadFile(file.string());
  } else if (auto h = root.optionalMap("head")) {
    d.head = readClubhead(*h);
    h->finish();
  }
  root.finish();
  // The assembled club: the installed shaft must fit the profile, and the
  // rigid club's uniform shaft carries the installed part's mass.
  try {
    const double installed_m = shaft::installedShaftLength_m(d);
    if (installed_m > d.shaft_profile.length_m + 0.0254)
      root.fail("length_in", "the installed shaft (" + std::to_string(units::mToIn(installed_m)) +
                                 " in) is longer than the shaft (shaft.length_in less butt_trim_in)");
    d.shaft_mass_kg = shaft::shaftMass_kg(d.shaft_profile, installed_m);
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(root.sourceName(), 0) == 0) throw;
    throw InputError(root.where() + ": " + e.what());
  }
  return c;
}

ClubConfig loadClubFile(const std::string& path) {
  const YamlMap root = YamlMap::loadFile(path);
  return readClubConfig(root, std::filesystem::path(path).parent_path().string());
}

}  // namespace golfdrive::scenarios
