// Reading golfer and schedule YAML (golfer_config.h).
#include "scenarios/config/golfer_config.h"

#include <cstring>
#include <stdexcept>

#include "core/input_error.h"
#include "core/units.h"
#include "golfer/extensions.h"
#include "scenarios/config/club_config.h"
#include "scenarios/drive/schedule_space.h"

namespace golfdrive::scenarios {

using namespace units;

GolferConfig readGolferConfig(const YamlMap& root) {
  GolferConfig c;
  auto& b = c.golfer.body;
  auto& m = c.golfer.muscles;
  b.height_m = root.number("height_cm", {120, 230}, b.height_m * 100) / 100;
  b.mass_kg = root.number("mass_kg", {35, 160}, b.mass_kg);
  b.head_neck_on_torso = root.boolean("head_neck_on_torso", b.head_neck_on_torso);
  b.torso_forward_tilt_rad =
      degToRad(root.number("torso_forward_tilt_deg", {0, 70}, radToDeg(b.torso_forward_tilt_rad)));
  b.torso_side_tilt_rad =
      degToRad(root.number("torso_side_tilt_deg", {-30, 30}, radToDeg(b.torso_side_tilt_rad)));
  m.pelvis_stiffness_N_per_m =
      root.number("pelvis_stiffness_N_per_m", {0, 1e6}, m.pelvis_stiffness_N_per_m);
  m.pelvis_damping_Ns_per_m =
      root.number("pelvis_damping_Ns_per_m", {0, 1e5}, m.pelvis_damping_Ns_per_m);
  m.pelvis_force_N = root.number("pelvis_force_N", {0, 5000}, m.pelvis_force_N);
  // Table 3.1's downswing isometric torques (the backswing generators take
  // their 65 %): a stronger or weaker golfer, or a step of a continuation.
  if (auto t = root.optionalMap("isometric_torques_Nm")) {
    m.pelvis_torque_Nm = t->number("pelvis_rotation", {0, 1000}, m.pelvis_torque_Nm);
    m.torso_torque_Nm = t->number("torso_rotation", {0, 1000}, m.torso_torque_Nm);
    m.shoulder_total_torque_Nm = t->number("shoulder_total", {0, 1000}, m.shoulder_total_torque_Nm);
    m.elbow_torque_Nm = t->number("trail_elbow", {0, 1000}, m.elbow_torque_Nm);
    m.forearm_torque_Nm = t->number("lead_forearm", {0, 1000}, m.forearm_torque_Nm);
    m.wrist_torque_Nm = t->number("wrists", {0, 1000}, m.wrist_torque_Nm);
  }
  // A golfer's own ranges of motion (the feasibility test, thesis Sec.
  // 3.5.3 item 1), per rotational joint by its joint-table name, [min, max]
  // in degrees; joints not named keep golfer/feasibility.cpp's defaults.
  if (auto r = root.optionalMap("range_of_motion_deg")) {
    for (int j = golfer::kPelvisRotation; j < golfer::kNumCoords; ++j) {
      const std::string name = golfer::jointTable()[j].name;
      if (!r->has(name)) continue;
      const std::vector<double> v = r->numbers(name, {-360, 360}, 2, 2);
      if (!(v[0] < v[1])) r->fail(name, "expected [min, max] with min < max (degrees)");
      c.golfer.range_of_motion[j] = {degToRad(v[0]), degToRad(v[1])};
    }
    r->finish();
  }
  // Golfer-model extensions (golfer/extensions.h), each switched on by
  // naming it, its parameters in the golfer catalog's names and ranges;
  // a parameter not given keeps the catalog's default.
  if (auto e = root.optionalMap("extensions")) {
    for (const golfer::ExtensionInfo& info : golfer::extensionCatalog()) {
      if (!e->has(info.name)) continue;
      const YamlMap x = e->map(info.name);
      golfer::GolferExtensions& ext = c.golfer.extensions;
      golfer::enableExtension(ext, info.name);
      for (const golfer::ExtensionParameter& p : info.parameters)
        golfer::setExtensionParameter(
            ext, info.name, p.name,
            x.number(p.name, {p.min, p.max}, golfer::extensionParameter(ext, info.name, p.name)));
      x.finish();
    }
    e->finish();
  }
  {
    using Split = golfer::MuscleParams::ShoulderSplit;
    const std::string split = root.choice("shoulder_torque_split", {"sum", "vector"},
                                          m.shoulder_split == Split::kSum ? "sum" : "vector");
    m.shoulder_split = split == "vector" ? Split::kVector : Split::kSum;
  }

  if (auto a = root.optionalMap("address")) {
    auto& o = c.address;
    if (a->has("tee_height_in"))
      a->fail("tee_height_in",
              "a golfer file does not tee the ball: give the scenario's tee.length_in (a whole tee, "
              "0.5 in of it in the ground), or golfdrive swing --tee-length-in");
    o.ball_x_m = mmToM(a->number("ball_x_mm", {-300, 400}, mToMm(o.ball_x_m)));
    o.elbow_target_rad =
        degToRad(a->number("elbow_target_deg", {-90, 0}, radToDeg(o.elbow_target_rad)));
    o.max_shoulder_adjust_m =
        mmToM(a->number("max_shoulder_adjust_mm", {0, 60}, mToMm(o.max_shoulder_adjust_m)));
    o.pelvis_height_min = a->number("pelvis_height_min", {0.3, 0.6}, o.pelvis_height_min);
    o.pelvis_height_max = a->number("pelvis_height_max", {0.3, 0.6}, o.pelvis_height_max);
    o.lie_weight = a->number("lie_weight", {0, 100}, o.lie_weight);
    o.grip_line_weight = a->number("grip_line_weight", {0, 100}, o.grip_line_weight);
    o.table33_weight = a->number("table33_weight", {0, 100}, o.table33_weight);
    if (o.pelvis_height_min > o.pelvis_height_max)
      a->fail("pelvis_height_min", "must not exceed pelvis_height_max");
    a->finish();
  }
  if (auto k = root.optionalMap("club")) {
    c.club_model = k->choice("model", shaft::clubModelNames(), c.club_model);
    auto& d = c.club;
    d.length_m = inToM(k->number("length_in", clubLengthRange_in(), mToIn(d.length_m)));
    d.shaft_mass_kg = gToKg(k->number("shaft_mass_g", {30, 150}, kgToG(d.shaft_mass_kg)));
    d.grip_mass_kg = gToKg(k->number("grip_mass_g", {0, 120}, kgToG(d.grip_mass_kg)));
    d.hand_spacing_m = mmToM(k->number("hand_spacing_mm", {0, 120}, mToMm(d.hand_spacing_m)));
    k->finish();
  }
  if (auto s = root.optionalMap("swing")) {
    auto& w = c.swing;
    w.duration_s = s->number("duration_s", {0.1, 5}, w.duration_s);
    w.integrator = s->choice("integrator", golfer::integratorNames(), w.integrator);
    w.accuracy = s->number("accuracy", {1e-10, 1e-2}, w.accuracy);
    w.constraint_tolerance = s->number("loop_tolerance_m", {1e-13, 1e-3}, w.constraint_tolerance);
    w.sample_interval_s = s->number("sample_interval_ms", {0, 100}, w.sample_interval_s * 1e3) / 1e3;
    s->finish();
  }
  root.finish();
  return c;
}

GolferConfig loadGolferFile(const std::string& path) {
  return readGolferConfig(YamlMap::loadFile(path));
}

golfer::ActivationSchedule readSchedule(const YamlMap& r) {
  // Table 3.4's keys and sequencing come from the schedule space, the one
  // list of them; a file's times may be anywhere in [0, 5] s (the
  // optimisation's bounds are the space's own).
  golfer::ActivationSchedule s;
  const Range t{0.0, 5.0}, ratio{0.05, 20.0};
  const std::vector<ScheduleKey> keys = scheduleKeys();
  for (const ScheduleKey& k : keys) s.*(k.member) = r.number(k.name, k.is_time ? t : ratio);
  // Each generator switches on before it switches off, and no downswing
  // generator starts before its backswing one.
  const auto valueOf = [&](const char* name) {
    for (const ScheduleKey& k : keys)
      if (std::strcmp(k.name, name) == 0) return s.*(k.member);
    throw std::logic_error(std::string("sequencing pair names no schedule key: ") + name);
  };
  for (const auto& [earlier, later] : sequencingPairs())
    if (valueOf(earlier) > valueOf(later)) r.fail(later, std::string("must not be earlier than ") + earlier);
  r.finish();
  return s;
}

golfer::ActivationSchedule loadScheduleFile(const std::string& path) {
  return readSchedule(YamlMap::loadFile(path));
}

}  // namespace golfdrive::scenarios
