#include "scenarios/tasks/shaft_task.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/io/results_io.h"
#include "scenarios/io/shot_csv.h"

namespace golfdrive::scenarios {

namespace {

// A required, finite cell within [lo, hi] (the message names the range).
double cell(const CsvTable& t, const CsvTable::Row& row, int col, double lo, double hi) {
  const auto x = t.number(row, col);
  const std::string name = t.columns[static_cast<size_t>(col)];
  if (!x) throw InputError(t.where(row) + " column '" + name + "' is empty (every cell is required)");
  if (!(*x >= lo && *x <= hi))
    throw InputError(t.where(row) + " column '" + name + "': " + std::to_string(*x) + " is outside [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return *x;
}

// The grip columns of every row (angles in _deg or _rad columns).
shaft::GripMotion gripFromTable(const CsvTable& t) {
  const char* xyz[4] = {"time_s", "x_m", "y_m", "z_m"};
  const char* angle[3] = {"euler_y", "euler_x", "euler_z"};
  int col[7];
  double to_rad[3];
  for (int k = 0; k < 4; ++k) col[k] = t.requireColumn(xyz[k]);
  for (int k = 0; k < 3; ++k) {
    const std::string deg = std::string(angle[k]) + "_deg", rad = std::string(angle[k]) + "_rad";
    col[4 + k] = t.column(rad) >= 0 ? t.column(rad) : t.requireColumn(deg);
    to_rad[k] = t.column(rad) >= 0 ? 1.0 : units::degToRad(1.0);
  }
  shaft::GripMotion m;
  for (const auto& row : t.rows) {
    double v[7];
    // Positions within 10 m of the origin; angles within ±100 turns (unwrapped records).
    v[0] = cell(t, row, col[0], -1e6, 1e6);
    for (int k = 1; k < 4; ++k) v[k] = cell(t, row, col[k], -10.0, 10.0);
    for (int k = 0; k < 3; ++k) {
      const double limit = 200.0 * SimTK::Pi / to_rad[k];  // ±100 turns, in the column's unit
      v[4 + k] = to_rad[k] * cell(t, row, col[4 + k], -limit, limit);
    }
    if (!m.time_s.empty() && !(v[0] > m.time_s.back()))
      throw InputError(t.where(row) + " column 'time_s': " + std::to_string(v[0]) +
                       " s does not follow the previous time (times must increase strictly)");
    m.time_s.push_back(v[0]);
    m.p_GK.push_back(SimTK::Vec3(v[1], v[2], v[3]));
    m.yxz_rad.push_back(SimTK::Vec3(v[4], v[5], v[6]));
  }
  if (m.time_s.size() < 4)
    throw InputError(t.source + ": at least 4 grip samples are needed, got " + std::to_string(m.time_s.size()));
  return m;
}

// One measured swing file: grip and deflection columns on every row.
shaft::MeasuredSwing measuredSwingFromTable(const CsvTable& t) {
  shaft::MeasuredSwing s;
  s.grip = gripFromTable(t);
  s.time_s = s.grip.time_s;
  const int lead = t.requireColumn("lead_mm"), toe = t.requireColumn("toe_down_mm"), twist = t.column("twist_deg");
  s.has_twist = twist >= 0;
  // A driver's deflections stay within ~±0.2 m (thesis Fig. 4.5: tens of mm);
  // 500 mm or 90 deg means a unit or sign mistake.
  for (const auto& row : t.rows)
    s.deflection.push_back({units::mmToM(cell(t, row, toe, -500.0, 500.0)), units::mmToM(cell(t, row, lead, -500.0, 500.0)),
                            s.has_twist ? units::degToRad(cell(t, row, twist, -90.0, 90.0)) : 0.0});
  return s;
}

}  // namespace

shaft::GripMotion loadGripMotionCsv(const std::string& path) { return gripFromTable(readCsvFile(path)); }

std::string deflectionCsv(const shaft::PrescribedGripResult& r) {
  std::string out = "time_s,toe_down_mm,lead_mm,twist_deg,tip_speed_mps\n";
  char buf[160];
  for (size_t i = 0; i < r.time_s.size(); ++i) {
    const auto& d = r.deflection[i];
    std::snprintf(buf, sizeof buf, "%.6f,%.4f,%.4f,%.4f,%.4f\n", r.time_s[i], units::mToMm(d.toe_down_m),
                  units::mToMm(d.lead_m), units::radToDeg(d.twist_rad), r.p_GTip_speed_mps[i]);
    out += buf;
  }
  return out;
}

shaft::GripMotion syntheticDownswing(double T, double backswing_scale, double tilt_rad, double run_past) {
  const double theta_a0 = -2.2 * backswing_scale, theta_c0 = -3.8 * backswing_scale, arm_m = 0.6;
  const SimTK::Rotation R_GS(tilt_rad, SimTK::XAxis);
  const SimTK::Vec3 p_GHub(0.0, 1.5, 0.0);
  shaft::GripMotion m;
  const double dt = 1e-3;
  for (int i = 0; i * dt <= run_past * T + 1e-12; ++i) {
    const double t = i * dt, u = std::min(t / T, 1.0) + std::max(t / T - 1.0, 0.0);
    // Arm: smoothstep to straight down (the hands slow into impact); club:
    // f = 2u³ − u⁴, at full speed with zero angular acceleration at impact.
    const double ta = theta_a0 * (1.0 - u * u * (3.0 - 2.0 * u));
    const double tc = theta_c0 * (1.0 - u * u * u * (2.0 - u));
    // In the swing plane S: the arm at angle ta from straight down, the
    // club's butt-to-tip direction at tc; K's z is the plane's normal.
    const SimTK::Vec3 u_arm(std::sin(ta), -std::cos(ta), 0.0);
    const SimTK::Rotation R_GK = R_GS * SimTK::Rotation(tc, SimTK::ZAxis);
    m.time_s.push_back(t);
    m.p_GK.push_back(p_GHub + R_GS * (arm_m * u_arm));
    m.yxz_rad.push_back(R_GK.convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::YAxis,
                                                                    SimTK::XAxis, SimTK::ZAxis));
  }
  return m;
}

std::vector<SwingShape> randomSwingShapes(int count, std::uint64_t seed) {
  // splitmix64: a fixed, portable sequence (std:: distributions are not).
  std::uint64_t z = seed;
  auto uniform = [&z] {
    std::uint64_t x = (z += 0x9E3779B97F4A7C15ull);
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((x ^ (x >> 31)) >> 11) * 0x1.0p-53;
  };
  std::vector<SwingShape> shapes(static_cast<size_t>(std::max(count, 0)));
  for (auto& s : shapes) {
    s.downswing_s = 0.27 + 0.06 * uniform();
    s.backswing_scale = 0.9 + 0.2 * uniform();
    s.tilt_rad = 0.7 + 0.2 * uniform();
  }
  return shapes;
}

shaft::MeasuredSwing syntheticMeasuredSwing(const shaft::ClubDescription& club, const SwingShape& shape,
                                            const shaft::PrescribedGripOptions& options) {
  shaft::MeasuredSwing s;
  s.grip = syntheticDownswing(shape.downswing_s, shape.backswing_scale, shape.tilt_rad);
  s.impact_time_s = shape.downswing_s;
  shaft::PrescribedGripOptions o = options;
  o.accuracy = 1e-7;
  o.sample_interval_s = 1e-3;
  const auto r = shaft::simulatePrescribedGrip(club, "flexible", s.grip, o);
  // The output samples fall on the grip's 1 ms clock; take the nearest.
  size_t j = 0;
  for (double t : s.grip.time_s) {
    while (j + 1 < r.time_s.size() && std::fabs(r.time_s[j + 1] - t) <= std::fabs(r.time_s[j] - t)) ++j;
    s.time_s.push_back(t);
    s.deflection.push_back(r.deflection[j]);
  }
  return s;
}

std::string measuredSwingCsv(const shaft::MeasuredSwing& s) {
  std::string out = "time_s,x_m,y_m,z_m,euler_y_rad,euler_x_rad,euler_z_rad,lead_mm,toe_down_mm";
  out += s.has_twist ? ",twist_deg\n" : "\n";
  char buf[320];
  for (size_t i = 0; i < s.time_s.size(); ++i) {
    const SimTK::Vec3& p = s.grip.p_GK[i];
    const SimTK::Vec3& a = s.grip.yxz_rad[i];
    const shaft::ShaftDeflection& d = s.deflection[i];
    std::snprintf(buf, sizeof buf, "%.6f,%.9f,%.9f,%.9f,%.10f,%.10f,%.10f,%.5f,%.5f", s.time_s[i], p[0], p[1], p[2],
                  a[0], a[1], a[2], units::mToMm(d.lead_m), units::mToMm(d.toe_down_m));
    out += buf;
    if (s.has_twist) {
      std::snprintf(buf, sizeof buf, ",%.5f", units::radToDeg(d.twist_rad));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

void writeMeasuredSwings(const std::string& dir, const std::vector<shaft::MeasuredSwing>& swings) {
  createOutputDirectory(dir);
  std::string index = "file,impact_time_s\n";
  char name[64], row[128];
  for (size_t k = 0; k < swings.size(); ++k) {
    std::snprintf(name, sizeof name, "swing_%02zu.csv", k + 1);
    writeFileAtomically(dir + "/" + name, measuredSwingCsv(swings[k]));
    std::snprintf(row, sizeof row, "%s,%.6f\n", name, swings[k].impact_time_s);
    index += row;
  }
  writeFileAtomically(dir + "/swings.csv", index);
}

std::vector<shaft::MeasuredSwing> loadMeasuredSwings(const std::string& dir, std::vector<std::string>* files) {
  const std::string index_path = (std::filesystem::path(dir) / "swings.csv").string();
  if (!std::filesystem::exists(index_path))
    throw InputError(index_path + ": no such file (the swing index: file, impact_time_s)");
  const CsvTable index = readCsvFile(index_path);
  const int file_col = index.requireColumn("file"), impact_col = index.requireColumn("impact_time_s");
  std::vector<shaft::MeasuredSwing> swings;
  for (const auto& row : index.rows) {
    const std::string name(row.cells[static_cast<size_t>(file_col)]);
    const std::string path = (std::filesystem::path(dir) / name).string();
    if (name.empty() || !std::filesystem::is_regular_file(path))
      throw InputError(index.where(row) + " column 'file': no such file '" + path + "'");
    shaft::MeasuredSwing s = measuredSwingFromTable(readCsvFile(path));
    s.impact_time_s = cell(index, row, impact_col, s.time_s.front(), s.time_s.back());
    if (files) files->push_back(path);
    swings.push_back(std::move(s));
  }
  if (swings.size() < 2)
    throw InputError(index_path + ": " + std::to_string(swings.size()) +
                     " swings listed; at least 2 are needed (train and test)");
  return swings;
}

namespace {

std::string cubicText(const shaft::Cubic& c, double si_to_unit) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%.10g, %.10g, %.10g, %.10g]", c.c0 * si_to_unit, c.c1 * si_to_unit,
                c.c2 * si_to_unit, c.c3 * si_to_unit);
  return buf;
}

std::string vecMm(const Vec3& v) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g, %.6g]", units::mToMm(v.x), units::mToMm(v.y), units::mToMm(v.z));
  return buf;
}

}  // namespace

std::string clubYaml(const ClubConfig& c) {
  const shaft::ClubDescription& d = c.description;
  const shaft::ShaftProfile& s = d.shaft_profile;
  const impact::Clubhead& h = d.head;
  std::string o;
  char buf[256];
  auto line = [&](const char* fmt, auto... v) {
    std::snprintf(buf, sizeof buf, fmt, v...);
    o += buf;
    o += "\n";
  };
  std::string name;  // double-quoted YAML scalar
  for (char ch : c.name.empty() ? std::string("club") : c.name) {
    if (ch == '"' || ch == '\\') name += '\\';
    name += ch;
  }
  line("name: \"%s\"", name.c_str());
  line("model: %s", c.model.c_str());
  line("length_in: %.8g", units::mToIn(d.length_m));
  line("grip_mass_g: %.8g", units::kgToG(d.grip_mass_kg));
  line("grip_length_in: %.8g", units::mToIn(d.grip_length_m));
  line("butt_counterweight_g: %.8g", units::kgToG(d.butt_counterweight_kg));
  line("lead_grip_from_butt_in: %.8g", units::mToIn(d.lead_grip_from_butt_m));
  line("hand_spacing_in: %.8g", units::mToIn(d.hand_spacing_m));
  o += "shaft:\n";
  line("  length_in: %.10g", units::mToIn(s.length_m));
  o += "  butt_trim_in: 0\n";
  line("  mass_per_length_gpm: %s", cubicText(s.mass_per_length_kgpm, 1e3).c_str());
  line("  ei_nm2: %s", cubicText(s.bending_stiffness_Nm2, 1.0).c_str());
  line("  gj_nm2: %s", cubicText(s.torsional_stiffness_Nm2, 1.0).c_str());
  line("  outer_diameter_mm: %s", cubicText(s.outer_diameter_m, 1e3).c_str());
  line("  bending_damping_ratio: %.8g", d.bending_damping_ratio);
  line("  torsion_damping_ratio: %.8g", d.torsion_damping_ratio);
  o += "head:\n";
  line("  mass_g: %.10g", units::kgToG(h.mass_kg));
  line("  cg_mm: %s", vecMm(h.p_HCg_InH).c_str());
  const auto& I = h.inertia_about_cg_InH;
  line("  inertia_gcm2: {xx: %.8g, yy: %.8g, zz: %.8g, xy: %.8g, xz: %.8g, yz: %.8g}", units::kgm2ToGcm2(I.xx),
       units::kgm2ToGcm2(I.yy), units::kgm2ToGcm2(I.zz), units::kgm2ToGcm2(I.xy), units::kgm2ToGcm2(I.xz),
       units::kgm2ToGcm2(I.yz));
  line("  loft_deg: %.10g", units::radToDeg(h.loft_rad));
  line("  lie_deg: %.10g", units::radToDeg(h.lie_rad));
  line("  face_angle_deg: %.10g", units::radToDeg(h.face_angle_rad));
  line("  shaft_tip_mm: %s", vecMm(h.p_HShaftTip_InH).c_str());
  line("  bulge_radius_mm: %.10g", units::mToMm(h.bulge_radius_m));
  line("  roll_radius_mm: %.10g", units::mToMm(h.roll_radius_m));
  line("  face_width_mm: %.10g", 2.0 * units::mToMm(h.face_half_width_m));
  line("  face_height_mm: %.10g", 2.0 * units::mToMm(h.face_half_height_m));
  line("  cor_at_centre: %.10g", h.cor_at_centre);
  line("  cor_falloff_toe_per_mm2: %.10g", 1e-6 * h.cor_falloff_toe_per_m2);
  line("  cor_falloff_up_per_mm2: %.10g", 1e-6 * h.cor_falloff_up_per_m2);
  line("  friction_coefficient: %.10g", h.friction_coefficient);
  return o;
}

}  // namespace golfdrive::scenarios
