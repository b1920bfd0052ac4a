// Club files and what a clubmaker measures on them: swingweight on the
// 14 in Lorythmic scale, balance point, MOI about the butt, analyser cpm;
// the thesis's drivers (Table 4.2) and the club YAML reader's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/club_config.h"
#include "scenarios/config/yaml_reader.h"
#include "shaft/shaft.h"

using golfdrive::InputError;
using golfdrive::scenarios::loadClubFile;
using golfdrive::scenarios::readClubConfig;
using golfdrive::scenarios::YamlMap;
using golfdrive::shaft::ClubDescription;
using golfdrive::shaft::ClubProperties;
using golfdrive::shaft::clubProperties;
namespace units = golfdrive::units;

namespace {

std::string clubFile(const std::string& name) {
  return std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/clubs/" + name;
}

ClubProperties propertiesOf(const std::string& name) {
  return clubProperties(loadClubFile(clubFile(name)).description);
}

golfdrive::scenarios::ClubConfig clubFromText(const std::string& text) {
  return readClubConfig(YamlMap::loadString(text, "club.yaml"), ".");
}

std::string messageOf(const std::string& text) {
  try {
    clubFromText(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Thesis Table 4.2: A1 and B1 are D3. Only their head masses were chosen
// (to hit D3); A2 = A1 one inch shorter (cut at the butt) without the 8 g
// butt counterweight must then come out D0 by itself: a prediction of the
// swingweight calculation, not a fit. ±0.5 point: the stated swingweights
// are nominal, given to the point.
TEST(ClubFiles, ThesisDriversHaveTheirStatedSwingweights) {
  EXPECT_NEAR(propertiesOf("A1.yaml").swingweight_points, 33.0, 0.5);
  EXPECT_NEAR(propertiesOf("B1.yaml").swingweight_points, 33.0, 0.5);
  EXPECT_NEAR(propertiesOf("A2.yaml").swingweight_points, 30.0, 0.5);
  EXPECT_EQ(golfdrive::shaft::swingweightLabel(propertiesOf("A1.yaml").swingweight_points), "D3");
  // A2 is the same head, shaft and grip: 8 g lighter, and 1 in of shaft less.
  const auto a1 = loadClubFile(clubFile("A1.yaml")).description;
  const auto a2 = loadClubFile(clubFile("A2.yaml")).description;
  EXPECT_EQ(a1.head.mass_kg, a2.head.mass_kg);
  EXPECT_NEAR(a1.length_m - a2.length_m, units::inToM(1.0), 1e-12);
  EXPECT_NEAR(a1.butt_counterweight_kg, units::gToKg(8.0), 1e-12);
  EXPECT_EQ(a2.butt_counterweight_kg, 0.0);
  // Cutting at the butt leaves the tip section, hence the profile over the
  // installed shaft seen from the tip, unchanged.
  const double la = golfdrive::shaft::installedShaftLength_m(a1);
  const double lb = golfdrive::shaft::installedShaftLength_m(a2);
  EXPECT_NEAR(a1.shaft_profile.bending_stiffness_Nm2.at(la - 0.1),
              a2.shaft_profile.bending_stiffness_Nm2.at(lb - 0.1), 1e-9);
}

// Statics of the scale: a point mass m at the butt changes the moment about
// the 14 in fulcrum by −m·14 in exactly (and the MOI about the butt not at all).
TEST(ClubProperties, ButtCounterweightMovesSwingweightByItsMoment) {
  ClubDescription d;
  const ClubProperties base = clubProperties(d);
  d.butt_counterweight_kg = 0.008;
  const ClubProperties heavy = clubProperties(d);
  const double expected_inoz = -units::kgToOz(0.008) * 14.0;  // −3.95 in·oz = −2.26 points
  EXPECT_NEAR(heavy.swingweight_inoz - base.swingweight_inoz, expected_inoz, 1e-9);
  EXPECT_NEAR(heavy.total_mass_kg - base.total_mass_kg, 0.008, 1e-12);
  EXPECT_NEAR(heavy.moi_about_butt_kgm2, base.moi_about_butt_kgm2, 1e-12);
  // Clubmakers' rule of thumb: 2 g at the head = 1 point (here the head CG
  // sits ~1.15 m from the butt: 2 g × (45.3 − 14) in = 62.6 g·in ≈ 1.26 points).
  ClubDescription h;
  h.head.mass_kg += 0.002;
  const double points = clubProperties(h).swingweight_points - base.swingweight_points;
  EXPECT_GT(points, 1.0);
  EXPECT_LT(points, 1.4);
}

// The properties from the profile equal those of the flexible club's two
// bodies (whose split is exact by construction, flexible_club.cpp), with
// the counterweight included in both.
TEST(ClubProperties, AgreeWithTheFlexibleClubsBodies) {
  const ClubDescription d = loadClubFile(clubFile("A1.yaml")).description;
  const ClubProperties p = clubProperties(d);
  const golfdrive::shaft::FlexibleClub club(d);
  const auto grip = club.gripBodyMassInK();
  const auto head = club.headBodyMassInT();
  const auto g = club.geometry();
  const SimTK::Transform X_KT = g.X_K_H * ~club.X_T_H();
  const double m = grip.getMass() + head.getMass();
  EXPECT_NEAR(m, p.total_mass_kg, 1e-9);
  const SimTK::Vec3 first = grip.getMass() * grip.getMassCenter() + head.getMass() * (X_KT * head.getMassCenter());
  EXPECT_NEAR(g.p_KButt[1] - first[1] / m, p.balance_point_from_butt_m, 1e-6);
  const SimTK::MassProperties head_in_K = head.calcTransformedMassProps(~X_KT);
  const double moi = grip.calcShiftedInertia(g.p_KButt).getMoments()[2] +
                     head_in_K.calcShiftedInertia(g.p_KButt).getMoments()[2];
  // The flexible club's point-mass remainder omits the tube's own section
  // inertia (ρA r²/2 per length, ~1e-6 kg·m²): 1e-5 relative.
  EXPECT_NEAR(moi, p.moi_about_butt_kgm2, 1e-5 * p.moi_about_butt_kgm2);
  // The rigid club carries the counterweight too.
  const golfdrive::shaft::RigidClub rigid(d);
  EXPECT_NEAR(rigid.massPropertiesInK().getMass(), p.total_mass_kg, 1e-9);
}

// The rigid club spreads its shaft mass as the profile's ρA(x) (the club
// files set shaft_mass_kg to its integral), so mass, balance point and MOI
// about the butt are the clubmaker's figures to round-off. (As a uniform
// tube the butt-heavy A1 shaft put the balance point 0.3 in too far toward
// the head and the MOI 1 % high: the tolerances below would fail.)
TEST(ClubProperties, RigidClubCarriesTheProfilesMassDistribution) {
  for (const char* name : {"A1.yaml", "driver_default.yaml", "B1.yaml"}) {
    const ClubDescription d = loadClubFile(clubFile(name)).description;
    const ClubProperties p = clubProperties(d);
    EXPECT_NEAR(d.shaft_mass_kg, p.shaft_mass_kg, 1e-12) << name;
    const golfdrive::shaft::RigidClub rigid(d);
    const SimTK::MassProperties mp = rigid.massPropertiesInK();
    const SimTK::Vec3 p_KButt = rigid.geometry().p_KButt;
    EXPECT_NEAR(mp.getMass(), p.total_mass_kg, 1e-12) << name;
    EXPECT_NEAR(p_KButt[1] - mp.getMassCenter()[1], p.balance_point_from_butt_m, 1e-9) << name;
    const double moi = mp.calcShiftedInertia(p_KButt).getMoments()[2];
    EXPECT_NEAR(moi, p.moi_about_butt_kgm2, 1e-9 * p.moi_about_butt_kgm2) << name;
  }
}

// A driver weighs 300-330 g and balances 33-36 in from the butt; its
// ~60 g shaft matches the profile. On the analyser, the shorter A2 (cut 1 in
// at the butt) is stiffer than A1: a uniform cantilever with a tip mass
// goes as L^-1.5, and the removed butt inch is the stiffest of the shaft,
// so the rise lies between 1 and (L1/L2)^1.5.
TEST(ClubProperties, DriverFiguresAndAnalyserFrequency) {
  const ClubProperties p = propertiesOf("driver_default.yaml");
  EXPECT_NEAR(p.shaft_mass_kg, 0.060, 0.005);
  EXPECT_GT(units::kgToG(p.total_mass_kg), 290.0);
  EXPECT_LT(units::kgToG(p.total_mass_kg), 340.0);
  EXPECT_GT(units::mToIn(p.balance_point_from_butt_m), 32.0);
  EXPECT_LT(units::mToIn(p.balance_point_from_butt_m), 37.0);
  const ClubProperties a1 = propertiesOf("A1.yaml"), a2 = propertiesOf("A2.yaml");
  const double free1 = a1.installed_shaft_length_m - golfdrive::shaft::kAnalyserClampLength_m;
  const double free2 = a2.installed_shaft_length_m - golfdrive::shaft::kAnalyserClampLength_m;
  EXPECT_GT(a2.analyser_cpm / a1.analyser_cpm, 1.0);
  EXPECT_LT(a2.analyser_cpm / a1.analyser_cpm, std::pow(free1 / free2, 1.5));
}

TEST(ClubProperties, SwingweightLabels) {
  EXPECT_EQ(golfdrive::shaft::swingweightLabel(30.0), "D0");
  EXPECT_EQ(golfdrive::shaft::swingweightLabel(33.2), "D3");
  EXPECT_EQ(golfdrive::shaft::swingweightLabel(29.5), "C9.5");
  EXPECT_EQ(golfdrive::shaft::swingweightLabel(0.0), "A0");
}

// driver_default.yaml spells out the code's defaults.
TEST(ClubConfig, DefaultFileIsTheCodeDefault) {
  const auto c = loadClubFile(clubFile("driver_default.yaml"));
  const ClubDescription d;
  const auto& a = c.description;
  EXPECT_EQ(c.model, "flexible");
  EXPECT_NEAR(a.length_m, d.length_m, 1e-9);
  EXPECT_NEAR(a.grip_mass_kg, d.grip_mass_kg, 1e-9);
  EXPECT_NEAR(a.grip_length_m, d.grip_length_m, 1e-4);
  EXPECT_NEAR(a.lead_grip_from_butt_m, d.lead_grip_from_butt_m, 1e-4);
  EXPECT_NEAR(a.hand_spacing_m, d.hand_spacing_m, 1e-4);
  EXPECT_NEAR(a.shaft_profile.length_m, d.shaft_profile.length_m, 1e-4);
  for (double x : {0.0, 0.5, 1.1}) {
    EXPECT_NEAR(a.shaft_profile.bending_stiffness_Nm2.at(x), d.shaft_profile.bending_stiffness_Nm2.at(x), 1e-3);
    EXPECT_NEAR(a.shaft_profile.torsional_stiffness_Nm2.at(x), d.shaft_profile.torsional_stiffness_Nm2.at(x), 1e-3);
    EXPECT_NEAR(a.shaft_profile.massPerLength(x), d.shaft_profile.massPerLength(x), 1e-6);
    EXPECT_NEAR(a.shaft_profile.outer_diameter_m.at(x), d.shaft_profile.outer_diameter_m.at(x), 1e-6);
  }
  EXPECT_EQ(a.head.mass_kg, d.head.mass_kg);
}

TEST(ClubConfig, BadInputNamesFileLineAndKey) {
  // A stiffness that turns negative along the shaft.
  const std::string neg = messageOf("shaft:\n  ei_nm2: [85, -100]\n");
  EXPECT_NE(neg.find("club.yaml:2"), std::string::npos) << neg;
  EXPECT_NE(neg.find("ei_nm2"), std::string::npos) << neg;
  EXPECT_NE(messageOf("lenght_in: 45\n").find("lenght_in"), std::string::npos);
  EXPECT_NE(messageOf("length_in: 52\n").find("length_in"), std::string::npos);
  EXPECT_NE(messageOf("butt_counterweight_g: -1\n").find("butt_counterweight_g"), std::string::npos);
  EXPECT_NE(messageOf("head_file: nowhere.yaml\n").find("head_file"), std::string::npos);
  EXPECT_NE(messageOf("head_file: a.yaml\nhead: {mass_g: 200}\n").find("not both"), std::string::npos);
  EXPECT_NE(messageOf("head: {mass_g: 200, colour: red}\n").find("colour"), std::string::npos);
  // A club longer than its shaft can make.
  EXPECT_NE(messageOf("length_in: 47.5\nshaft: {length_in: 44}\n").find("longer"), std::string::npos);
  EXPECT_NE(messageOf("model: bendy\n").find("model"), std::string::npos);
}
