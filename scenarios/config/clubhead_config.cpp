#include "scenarios/config/clubhead_config.h"

#include <cmath>

#include "core/units.h"
#include "scenarios/config/ball_config.h"

namespace golfdrive::scenarios {
namespace {

using units::degToRad;
using units::mmToM;
using units::mToMm;
using units::radToDeg;

Vec3 mmToM(const Vec3& v) { return {units::mmToM(v.x), units::mmToM(v.y), units::mmToM(v.z)}; }
Vec3 mToMm(const Vec3& v) { return {units::mToMm(v.x), units::mToMm(v.y), units::mToMm(v.z)}; }

impact::InertiaTensor readInertia(const YamlMap& m, const impact::InertiaTensor& d) {
  const Range moment{0.0, 1e5}, product{-1e5, 1e5};
  impact::InertiaTensor I;
  I.xx = units::gcm2ToKgm2(m.number("xx", moment, units::kgm2ToGcm2(d.xx)));
  I.yy = units::gcm2ToKgm2(m.number("yy", moment, units::kgm2ToGcm2(d.yy)));
  I.zz = units::gcm2ToKgm2(m.number("zz", moment, units::kgm2ToGcm2(d.zz)));
  I.xy = units::gcm2ToKgm2(m.number("xy", product, 0.0));
  I.xz = units::gcm2ToKgm2(m.number("xz", product, 0.0));
  I.yz = units::gcm2ToKgm2(m.number("yz", product, 0.0));
  m.finish();
  return I;
}

// The YAML key that carries each Clubhead field (for cross-field checks).
std::string keyOf(const std::string& field) {
  static const std::pair<const char*, const char*> keys[] = {
      {"mass_kg", "mass_g"},
      {"p_HCg_InH", "cg_mm"},
      {"inertia_about_cg_InH", "inertia_gcm2"},
      {"loft_rad", "loft_deg"},
      {"lie_rad", "lie_deg"},
      {"face_angle_rad", "face_angle_deg"},
      {"p_HShaftTip_InH", "shaft_tip_mm"},
      {"bulge_radius_m", "bulge_radius_mm"},
      {"roll_radius_m", "roll_radius_mm"},
      {"face_half_width_m", "face_width_mm"},
      {"face_half_height_m", "face_height_mm"},
      {"cor_falloff_toe_per_m2", "cor_falloff_toe_per_mm2"},
      {"cor_falloff_up_per_m2", "cor_falloff_up_per_mm2"},
  };
  for (const auto& [f, k] : keys)
    if (field == f) return k;
  return field;  // cor_at_centre, friction_coefficient: same name
}

}  // namespace

impact::Clubhead readClubhead(const YamlMap& m) {
  impact::Clubhead h;
  m.text("name", "");
  h.mass_kg = units::gToKg(m.number("mass_g", {1.0, 1000.0}, units::kgToG(h.mass_kg)));
  h.p_HCg_InH = mmToM(m.vector3("cg_mm", {-200.0, 200.0}, mToMm(h.p_HCg_InH)));
  if (auto inertia = m.optionalMap("inertia_gcm2"))
    h.inertia_about_cg_InH = readInertia(*inertia, h.inertia_about_cg_InH);
  h.loft_rad = degToRad(m.number("loft_deg", {0.0, 70.0}, radToDeg(h.loft_rad)));
  h.lie_rad = degToRad(m.number("lie_deg", {30.0, 90.0}, radToDeg(h.lie_rad)));
  h.face_angle_rad = degToRad(m.number("face_angle_deg", {-30.0, 30.0}, radToDeg(h.face_angle_rad)));
  h.p_HShaftTip_InH = mmToM(m.vector3("shaft_tip_mm", {-300.0, 300.0}, mToMm(h.p_HShaftTip_InH)));
  h.bulge_radius_m = mmToM(m.number("bulge_radius_mm", {50.0, 1e8}, mToMm(h.bulge_radius_m)));
  h.roll_radius_m = mmToM(m.number("roll_radius_mm", {50.0, 1e8}, mToMm(h.roll_radius_m)));
  h.face_half_width_m = 0.5 * mmToM(m.number("face_width_mm", {10.0, 200.0}, 2.0 * mToMm(h.face_half_width_m)));
  h.face_half_height_m = 0.5 * mmToM(m.number("face_height_mm", {10.0, 120.0}, 2.0 * mToMm(h.face_half_height_m)));
  h.cor_at_centre = m.number("cor_at_centre", {0.0, 1.0}, h.cor_at_centre);
  // per mm² -> per m²: × 1e6.
  h.cor_falloff_toe_per_m2 = 1e6 * m.number("cor_falloff_toe_per_mm2", {0.0, 1e-2}, 1e-6 * h.cor_falloff_toe_per_m2);
  h.cor_falloff_up_per_m2 = 1e6 * m.number("cor_falloff_up_per_mm2", {0.0, 1e-2}, 1e-6 * h.cor_falloff_up_per_m2);
  h.friction_coefficient = m.number("friction_coefficient", {0.0, 2.0}, h.friction_coefficient);
  const impact::ParameterProblem p = impact::findClubheadProblem(h);
  if (!p.field.empty()) {
    const std::string key = keyOf(p.field);
    m.fail(m.has(key) ? key : "", "clubhead " + p.field + " " + p.message);
  }
  return h;
}

impact::Clubhead loadClubheadFile(const std::string& path, impact::Ball* ball) {
  const YamlMap root = YamlMap::loadFile(path);
  impact::Clubhead h = readClubhead(root);
  if (auto section = root.optionalMap("ball")) {
    const Ball b = readBall(*section);
    if (ball) *ball = b;
  }
  root.finish();
  return h;
}

impact::ImpactModel readImpactModel(const YamlMap& m) {
  impact::ImpactModel model =
      impact::impactModel(m.choice("model", impact::impactModelNames(), impact::kDefaultImpactModel));
  impact::ImpactAdjustments& a = model.adjustments;
  // Danaei et al. (2020) moved the ball centre by under a millimetre and
  // added under 3 g: the ranges allow a few times that, no more.
  a.ball_centre_offset_up_m =
      mmToM(m.number("ball_centre_offset_up_mm", {-3.0, 3.0}, mToMm(a.ball_centre_offset_up_m)));
  a.ball_centre_offset_toe_m =
      mmToM(m.number("ball_centre_offset_toe_mm", {-3.0, 3.0}, mToMm(a.ball_centre_offset_toe_m)));
  a.added_head_mass_kg =
      units::gToKg(m.number("added_head_mass_g", {0.0, 20.0}, units::kgToG(a.added_head_mass_kg)));
  return model;
}

}  // namespace golfdrive::scenarios
