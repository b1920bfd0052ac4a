// Reference swings (reference.h).
#include "scenarios/tasks/reference_task.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/units.h"
#include "scenarios/tasks/simulate_task.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::scenarios {
namespace {

using nlohmann::json;

// The swing columns a reference samples (a column the swing does not have
// is left out of the record).
const std::vector<std::string>& seriesColumns() {
  static const std::vector<std::string> c{
      "pelvis_rotation_rad",      "torso_rotation_rad",        "lead_shoulder_flex_ext_rad",
      "lead_shoulder_add_abd_rad", "lead_wrist_deviation_rad",   "trail_elbow_flex_ext_rad",
      "clubhead_speed_mph",       "shaft_lead_mm",             "shaft_toe_down_mm"};
  return c;
}

constexpr double kSeriesInterval_s = 0.01;

json value(bool valid, double v) { return valid && std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

double referenceTolerance(const std::string& name) {
  // The swing integrator (accuracy 1e-4) reproduces the clubhead speed to
  // 0.002 mph against a 1e-8 run (docs/golfer.md); the tolerances are about
  // ten times each quantity's integration error, so that another compiler
  // or libm passes while any change to the model or its inputs (a 1 ms
  // shift of one generator moves the clubhead speed by ~0.1 mph) fails.
  static const std::map<std::string, double> t{
      {"clubhead_speed_mph", 0.02}, {"impact_time_s", 2e-5},  {"attack_angle_deg", 0.02},
      {"club_path_deg", 0.02},      {"face_angle_deg", 0.02}, {"dynamic_loft_deg", 0.02},
      {"toe_mm", 0.1},              {"up_mm", 0.1},           {"ball_speed_mph", 0.05},
      {"launch_angle_deg", 0.02},   {"launch_direction_deg", 0.02},
      // Spin follows the impact's tangential impulse: 0.02 deg of loft or
      // 0.1 mm of strike height move it by a few rpm.
      {"backspin_rpm", 5.0},        {"sidespin_rpm", 5.0},
      // Flight: the launch tolerances above move carry by ~0.2 yd.
      {"carry_yd", 0.3},            {"offline_yd", 0.3},      {"apex_yd", 0.1},
      {"peak_clubhead_speed_mph", 0.02},
      {"max_constraint_error_m", 1e-6},  // the loop tolerance is 1e-7 m
      {"shaft_lead_mm", 0.1},       {"shaft_toe_down_mm", 0.1}, {"time_s", 1e-9}};
  const auto it = t.find(name);
  if (it != t.end()) return it->second;
  // Joint angles (rad): the integrator's position error is ~1e-5 rad.
  if (name.size() > 4 && name.compare(name.size() - 4, 4, "_rad") == 0) return 1e-3;
  return 0.0;  // unknown quantities must match exactly
}

json referenceRecord(const DriveResult& r) {
  json keys = driveKeyNumbers(r);
  keys["impact_time_s"] = value(r.impact_found, r.impact_time_s);
  keys["peak_clubhead_speed_mph"] = units::mpsToMph(r.swing.peak_clubhead_speed_mps);
  keys["max_constraint_error_m"] = r.swing.max_loop_error_m;

  json series = json::object();
  const auto& cols = r.swing.columns;
  std::vector<std::pair<std::string, size_t>> picked{{"time_s", 0}};
  for (const std::string& c : seriesColumns()) {
    const auto it = std::find(cols.begin(), cols.end(), c);
    if (it != cols.end()) picked.push_back({c, size_t(it - cols.begin())});
  }
  for (const auto& [name, index] : picked) series[name] = json::array();
  for (const auto& row : r.swing.rows) {
    const double k = row[0] / kSeriesInterval_s;
    if (std::abs(k - std::round(k)) > 1e-6) continue;  // on the 10 ms grid only
    for (const auto& [name, index] : picked) series[name].push_back(row[index]);
  }
  return {{"key_numbers", keys}, {"series", series}};
}

std::vector<ReferenceDifference> compareReference(const json& expected, const json& actual) {
  std::vector<ReferenceDifference> out;
  const auto compare = [&](const std::string& what, const std::string& name, const json& e,
                           const json& a) {
    ReferenceDifference d;
    d.what = what;
    d.tolerance = referenceTolerance(name);
    if (e.is_null() || a.is_null()) {
      d.within = e.is_null() && a.is_null();
      d.expected = e.is_number() ? e.get<double>() : NAN;
      d.actual = a.is_number() ? a.get<double>() : NAN;
    } else {
      d.expected = e.get<double>();
      d.actual = a.get<double>();
      d.within = std::abs(d.actual - d.expected) <= d.tolerance;
    }
    out.push_back(d);
  };
  for (const auto& [name, e] : expected.at("key_numbers").items()) {
    const json& keys = actual.at("key_numbers");
    compare("key " + name, name, e, keys.contains(name) ? keys.at(name) : json(nullptr));
    if (!keys.contains(name)) out.back().within = false;
  }
  const json& times = expected.at("series").at("time_s");
  for (const auto& [name, e] : expected.at("series").items()) {
    const json& s = actual.at("series");
    if (!s.contains(name) || s.at(name).size() != e.size()) {
      out.push_back({"series " + name + ": sample count or column changed", double(e.size()),
                     s.contains(name) ? double(s.at(name).size()) : 0.0, 0.0, false});
      continue;
    }
    for (size_t i = 0; i < e.size(); ++i) {
      char when[48];
      std::snprintf(when, sizeof when, " at %.3f s", times.at(i).get<double>());
      compare("series " + name + when, name, e.at(i), s.at(name).at(i));
    }
  }
  return out;
}

std::vector<std::string> referenceScenarios(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  files.push_back((std::filesystem::path(dir) / kEmbeddedReference).string());
  return files;
}

Scenario loadReferenceScenario(const std::string& path) {
  if (path.size() >= std::string(kEmbeddedReference).size() &&
      path.compare(path.size() - std::string(kEmbeddedReference).size(), std::string::npos,
                   kEmbeddedReference) == 0)
    return embeddedDefaultScenario();
  return loadScenarioFile(path);
}

std::string expectedPathFor(const std::string& scenario_path) {
  std::filesystem::path p(scenario_path);
  if (p.parent_path().filename() == "<embedded>") p = p.parent_path().parent_path() / p.filename();
  return (p.parent_path() / (p.stem().string() + ".expected.json")).string();
}

}  // namespace golfdrive::scenarios
