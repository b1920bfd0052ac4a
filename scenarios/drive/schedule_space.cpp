// The optimisation's search space (schedule_space.h): Table 3.4's variables
// and bounds, the sequencing pairs, the repair projection.
#include "scenarios/drive/schedule_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace golfdrive::scenarios {
namespace {

using golfer::ActivationSchedule;

struct Field {
  const char* name;
  double ActivationSchedule::*member;
  double lower_tsim, upper_tsim;  // multiples of t_sim (ratios: absolute)
  bool is_time;
};

// Table 3.4 in the order of the table (ActivationSchedule documents the
// couplings that leave these 25).
const Field kFields[] = {
    {"pelvis_bs_off_s", &ActivationSchedule::pelvis_bs_off_s, 0.2, 0.8, true},
    {"pelvis_ds_off_s", &ActivationSchedule::pelvis_ds_off_s, 0.4, 1.1, true},
    {"torso_bs_off_s", &ActivationSchedule::torso_bs_off_s, 0.2, 0.8, true},
    {"torso_ds_off_s", &ActivationSchedule::torso_ds_off_s, 0.4, 1.1, true},
    {"shoulder_bs_off_s", &ActivationSchedule::shoulder_bs_off_s, 0.2, 0.8, true},
    {"shoulder_ds_on_s", &ActivationSchedule::shoulder_ds_on_s, 0.4, 1.1, true},
    {"shoulder_ds_off_s", &ActivationSchedule::shoulder_ds_off_s, 0.4, 1.1, true},
    {"elbow_bs_on_s", &ActivationSchedule::elbow_bs_on_s, 0.0, 0.8, true},
    {"elbow_bs_off_s", &ActivationSchedule::elbow_bs_off_s, 0.0, 0.8, true},
    {"elbow_ds_on_s", &ActivationSchedule::elbow_ds_on_s, 0.4, 1.1, true},
    {"elbow_ds_off_s", &ActivationSchedule::elbow_ds_off_s, 0.4, 1.1, true},
    {"forearm_bs_on_s", &ActivationSchedule::forearm_bs_on_s, 0.0, 0.2, true},
    {"forearm_bs_off_s", &ActivationSchedule::forearm_bs_off_s, 0.0, 0.8, true},
    {"forearm_ds_on_s", &ActivationSchedule::forearm_ds_on_s, 0.4, 1.1, true},
    {"forearm_ds_off_s", &ActivationSchedule::forearm_ds_off_s, 0.4, 1.1, true},
    {"wrist_bs_on_s", &ActivationSchedule::wrist_bs_on_s, 0.0, 0.2, true},
    {"wrist_bs_off_s", &ActivationSchedule::wrist_bs_off_s, 0.0, 0.8, true},
    {"wrist_ds_on_s", &ActivationSchedule::wrist_ds_on_s, 0.4, 1.1, true},
    {"wrist_ds_off_s", &ActivationSchedule::wrist_ds_off_s, 0.4, 1.1, true},
    {"lead_ratio_bs", &ActivationSchedule::lead_ratio_bs, 0.3, 1.2, false},
    {"lead_ratio_ds", &ActivationSchedule::lead_ratio_ds, 0.3, 1.2, false},
    {"trail_ratio_bs", &ActivationSchedule::trail_ratio_bs, 0.3, 1.2, false},
    {"trail_ratio_ds", &ActivationSchedule::trail_ratio_ds, 0.3, 1.2, false},
    {"pelvis_mfg_on_s", &ActivationSchedule::pelvis_mfg_on_s, 0.2, 0.8, true},
    {"pelvis_mfg_off_s", &ActivationSchedule::pelvis_mfg_off_s, 0.4, 1.1, true},
};
constexpr int kNumFields = int(sizeof(kFields) / sizeof(kFields[0]));
static_assert(kNumFields == 25, "Table 3.4 has 25 variables");

// (earlier, later) by name; the list order is the repair order (each
// chain front to back).
const char* const kPairs[][2] = {
    {"pelvis_bs_off_s", "pelvis_ds_off_s"},
    {"torso_bs_off_s", "torso_ds_off_s"},
    {"shoulder_bs_off_s", "shoulder_ds_on_s"},
    {"shoulder_ds_on_s", "shoulder_ds_off_s"},
    {"elbow_bs_on_s", "elbow_bs_off_s"},
    {"elbow_bs_on_s", "elbow_ds_on_s"},
    {"elbow_ds_on_s", "elbow_ds_off_s"},
    {"forearm_bs_on_s", "forearm_bs_off_s"},
    {"forearm_bs_on_s", "forearm_ds_on_s"},
    {"forearm_ds_on_s", "forearm_ds_off_s"},
    {"wrist_bs_on_s", "wrist_bs_off_s"},
    {"wrist_bs_on_s", "wrist_ds_on_s"},
    {"wrist_ds_on_s", "wrist_ds_off_s"},
    {"pelvis_mfg_on_s", "pelvis_mfg_off_s"},
};

}  // namespace

std::vector<ScheduleKey> scheduleKeys() {
  std::vector<ScheduleKey> keys;
  for (const Field& f : kFields) keys.push_back({f.name, f.member, f.is_time});
  return keys;
}

std::vector<std::pair<const char*, const char*>> sequencingPairs() {
  std::vector<std::pair<const char*, const char*>> pairs;
  for (const auto& p : kPairs) pairs.emplace_back(p[0], p[1]);
  return pairs;
}

ScheduleSpace::ScheduleSpace(const ScheduleSpaceOptions& options) : m_options(options) {
  if (!(options.t_sim_s > 0.0)) throw std::invalid_argument("ScheduleSpace: t_sim must be positive");
  for (const Field& f : kFields) {
    const double scale = f.is_time ? options.t_sim_s : 1.0;
    m_vars.push_back({f.name, f.lower_tsim * scale, f.upper_tsim * scale, f.is_time});
  }
  if (options.tee_height) {
    if (!(options.tee_height_min_m < options.tee_height_max_m))
      throw std::invalid_argument("ScheduleSpace: tee height bounds must be increasing");
    m_vars.push_back({"tee_height_m", options.tee_height_min_m, options.tee_height_max_m, false});
  }
  for (const auto& p : kPairs) m_pairs.push_back({index(p[0]), index(p[1])});
}

int ScheduleSpace::index(const std::string& name) const {
  for (std::size_t i = 0; i < m_vars.size(); ++i)
    if (m_vars[i].name == name) return int(i);
  return -1;
}

optim::Box ScheduleSpace::box() const {
  optim::Box b;
  for (const auto& v : m_vars) {
    b.lower.push_back(v.lower);
    b.upper.push_back(v.upper);
  }
  return b;
}

optim::Box ScheduleSpace::localBox(const std::vector<double>& centre, double dt_s, double dr,
                                   double dtee_m) const {
  if (centre.size() != size()) throw std::invalid_argument("ScheduleSpace::localBox: wrong size");
  optim::Box b;
  for (std::size_t i = 0; i < size(); ++i) {
    const SpaceVariable& v = m_vars[i];
    const double half = v.is_time ? dt_s : (v.name == "tee_height_m" ? dtee_m : dr);
    b.lower.push_back(std::max(v.lower, centre[i] - half));
    b.upper.push_back(std::min(v.upper, centre[i] + half));
    if (!(b.lower.back() < b.upper.back())) {  // centre on a bound: keep a sliver
      b.lower.back() = std::max(v.lower, b.upper.back() - half);
      b.upper.back() = std::min(v.upper, b.lower.back() + half);
    }
  }
  return b;
}

std::vector<double> ScheduleSpace::toVector(const ActivationSchedule& s,
                                            const ExtraVariableValues& extras) const {
  std::vector<double> x;
  for (const Field& f : kFields) x.push_back(s.*(f.member));
  if (m_options.tee_height) {
    if (!extras.has_tee_height)
      throw std::invalid_argument("ScheduleSpace::toVector: the space needs a tee height");
    x.push_back(extras.tee_height_m);
  }
  return x;
}

ActivationSchedule ScheduleSpace::toSchedule(const std::vector<double>& x) const {
  if (x.size() != size()) throw std::invalid_argument("ScheduleSpace::toSchedule: wrong size");
  ActivationSchedule s;
  for (int i = 0; i < kNumFields; ++i) s.*(kFields[i].member) = x[std::size_t(i)];
  return s;
}

ExtraVariableValues ScheduleSpace::extras(const std::vector<double>& x) const {
  ExtraVariableValues e;
  if (m_options.tee_height) {
    e.has_tee_height = true;
    e.tee_height_m = x.at(std::size_t(index("tee_height_m")));
  }
  return e;
}

double ScheduleSpace::violation(const std::vector<double>& x) const {
  double worst = 0.0;
  for (const Pair& p : m_pairs) worst = std::max(worst, x.at(p.earlier) - x.at(p.later));
  return worst;
}

std::vector<double> ScheduleSpace::repair(const std::vector<double>& x_in) const {
  if (x_in.size() != size()) throw std::invalid_argument("ScheduleSpace::repair: wrong size");
  std::vector<double> x = x_in;
  for (std::size_t i = 0; i < size(); ++i) x[i] = std::clamp(x[i], m_vars[i].lower, m_vars[i].upper);
  for (const Pair& p : m_pairs)
    if (x[p.earlier] > x[p.later]) x[p.earlier] = x[p.later] = 0.5 * (x[p.earlier] + x[p.later]);
  for (const Pair& p : m_pairs) x[p.later] = std::max(x[p.later], x[p.earlier]);
  return x;
}

}  // namespace golfdrive::scenarios
