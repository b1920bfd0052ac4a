// Measured swing kinematics: the CSV, the OpenSim .mot and a model swing's
// table, all read through one column table so they check and convert alike.
#include "scenarios/io/swing_kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "core/input_error.h"
#include "core/text_file.h"
#include "core/units.h"
#include "core/version.h"
#include "golfer/joints.h"

namespace golfdrive::scenarios {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A table of numbers with their lines, whatever file it came from.
struct NumberTable {
  std::string source;
  std::vector<std::string> columns;
  std::vector<int> lines;
  std::vector<std::vector<double>> cells;   // NaN: empty
  std::vector<std::string> events;          // per row, "" when none or no event column
  bool has_event_column = false;
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

[[noreturn]] void badCell(const NumberTable& t, std::size_t row, const std::string& column, double value,
                          const std::string& range) {
  throw InputError(t.source + ":" + std::to_string(t.lines[row]) + ": column '" + column + "': " + fmt(value) +
                   " is outside " + range);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Where a column goes: a channel's value or SD, with its unit's factor to SI.
struct ChannelColumn {
  std::string channel;
  bool sd = false;
  bool is_length = false;
  double to_si = 1.0;
};

// The golfer's lumbar extension coordinate (golfer/extensions.h): the
// lower back's turn on the pelvis, in series with torso_rotation, which
// then turns the torso on the lumbar segment. Motion capture sees the
// trunk's turn on the pelvis, their sum, as torso_rotation.
constexpr const char* kLumbarColumn = "lumbar_rotation_rad";

std::optional<ChannelColumn> channelColumn(const std::string& column) {
  for (const std::string& name : kinematicChannelNames()) {
    const bool length = name == "pelvis_x";
    const std::vector<std::pair<std::string, double>> units =
        length ? std::vector<std::pair<std::string, double>>{{"m", 1.0}}
               : std::vector<std::pair<std::string, double>>{{"rad", 1.0}, {"deg", units::kRadPerDegree}};
    for (const auto& [unit, factor] : units) {
      if (column == name + "_" + unit) return ChannelColumn{name, false, length, factor};
      if (column == name + "_sd_" + unit) return ChannelColumn{name, true, length, factor};
    }
  }
  return std::nullopt;
}

// A lumbar model's torso_rotation column is the torso on the lumbar
// segment: the trunk's turn on the pelvis, what a measured torso_rotation
// is, adds the lumbar coordinate.
void addLumbarToTorso(const NumberTable& t, int lumbar_col, SwingKinematics& k) {
  if (lumbar_col < 0) return;
  KinematicChannel* torso = nullptr;
  for (auto& ch : k.channels)
    if (ch.name == "torso_rotation") torso = &ch;
  if (!torso) {
    k.ignored_columns.push_back(kLumbarColumn);
    return;
  }
  for (std::size_t r = 0; r < t.cells.size(); ++r) {
    const double v = t.cells[r][std::size_t(lumbar_col)];
    if (!std::isfinite(v)) {
      if (std::isfinite(torso->value[r]))
        throw InputError(t.source + ":" + std::to_string(t.lines[r]) + ": column '" + kLumbarColumn +
                         "': empty where torso_rotation has a value (their sum is the trunk on the pelvis)");
      continue;
    }
    if (std::fabs(v) > kMaxKinematicAngle_rad) badCell(t, r, kLumbarColumn, v, "[-6.28319, 6.28319] rad");
    torso->value[r] += v;
  }
  torso->column += "+" + std::string(kLumbarColumn);
}

SwingKinematics fromNumbers(const NumberTable& t) {
  SwingKinematics k;
  k.source = t.source;
  k.lines = t.lines;
  const int time_col = [&] {
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c] == "time_s") return int(c);
    throw InputError(t.source + ": no 'time_s' column (the sample times, s)");
  }();
  for (std::size_t r = 0; r < t.cells.size(); ++r) {
    const double v = t.cells[r][time_col];
    if (!std::isfinite(v)) throw InputError(t.source + ":" + std::to_string(t.lines[r]) + ": column 'time_s': empty");
    if (r > 0 && !(v > k.time_s.back()))
      throw InputError(t.source + ":" + std::to_string(t.lines[r]) + ": column 'time_s': " + fmt(v) +
                       " s is not after the previous sample's " + fmt(k.time_s.back()) + " s (time must increase)");
    k.time_s.push_back(v);
  }
  if (k.time_s.size() < 10)
    throw InputError(t.source + ": " + std::to_string(k.time_s.size()) +
                     " samples; a swing needs at least 10 (address to impact)");
  std::map<std::string, std::size_t> index;
  auto column = [&](std::size_t c) {
    std::vector<double> v(t.cells.size());
    for (std::size_t r = 0; r < t.cells.size(); ++r) v[r] = t.cells[r][c];
    return v;
  };
  int lumbar_col = -1;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& name = t.columns[c];
    if (int(c) == time_col) continue;
    if (name == kLumbarColumn) {
      lumbar_col = int(c);
      continue;
    }
    if (name == "clubhead_speed_mps" || name == "clubhead_speed_mph") {
      if (!k.clubhead_speed_mps.empty())
        throw InputError(t.source + ": column '" + name + "': the clubhead speed is given twice");
      k.clubhead_speed_mps = column(c);
      for (std::size_t r = 0; r < t.cells.size(); ++r) {
        double& v = k.clubhead_speed_mps[r];
        if (!std::isfinite(v)) continue;
        if (name == "clubhead_speed_mph") v = units::mphToMps(v);
        if (v < 0.0 || v > kMaxClubheadSpeed_mps)
          badCell(t, r, name, t.cells[r][c], name == "clubhead_speed_mph" ? "[0, 224] mph" : "[0, 100] m/s");
      }
      continue;
    }
    if (name == "face_x_m" || name == "face_y_m") {
      (name == "face_x_m" ? k.face_x_m : k.face_y_m) = column(c);
      for (std::size_t r = 0; r < t.cells.size(); ++r)
        if (std::isfinite(t.cells[r][c]) && std::fabs(t.cells[r][c]) > 5.0) badCell(t, r, name, t.cells[r][c], "[-5, 5] m");
      continue;
    }
    const auto target = channelColumn(name);
    if (!target) {
      k.ignored_columns.push_back(name);
      continue;
    }
    auto it = index.find(target->channel);
    if (it == index.end()) {
      KinematicChannel ch;
      ch.name = target->channel;
      ch.is_length = target->is_length;
      it = index.emplace(target->channel, k.channels.size()).first;
      k.channels.push_back(ch);
    }
    KinematicChannel& ch = k.channels[it->second];
    std::vector<double>& dest = target->sd ? ch.sd : ch.value;
    if (!dest.empty())
      throw InputError(t.source + ": column '" + name + "': " + target->channel + (target->sd ? "'s SD" : "") +
                       " is given twice (in two units?)");
    if (!target->sd) ch.column = name;
    dest = column(c);
    const double limit = target->is_length ? kMaxPelvisShift_m : kMaxKinematicAngle_rad;
    const double low = target->sd ? 0.0 : -limit, high = target->sd ? limit / 2 : limit;
    const std::string unit = endsWith(name, "_deg") ? "deg" : endsWith(name, "_m") ? "m" : "rad";
    for (std::size_t r = 0; r < dest.size(); ++r) {
      if (!std::isfinite(dest[r])) continue;
      dest[r] *= target->to_si;
      if (dest[r] < low || dest[r] > high)
        badCell(t, r, name, t.cells[r][c],
                "[" + fmt(low / target->to_si) + ", " + fmt(high / target->to_si) + "] " + unit);
    }
  }
  for (const KinematicChannel& ch : k.channels)
    if (ch.value.empty())
      throw InputError(t.source + ": an SD column for '" + ch.name + "' without its values column");
  addLumbarToTorso(t, lumbar_col, k);
  if (k.channels.empty())
    throw InputError(t.source + ": no kinematic column (e.g. torso_rotation_deg, pelvis_x_m; "
                     "docs/swing_diagnose.md lists them)");
  if (t.has_event_column) {
    SwingEventTimes e;
    e.how = "event column";
    bool seen[3] = {false, false, false};
    for (std::size_t r = 0; r < t.events.size(); ++r) {
      const std::string& s = t.events[r];
      if (s.empty()) continue;
      const char* names[3] = {"address", "top", "impact"};
      double* slots[3] = {&e.address_s, &e.top_s, &e.impact_s};
      bool known = false;
      for (int i = 0; i < 3; ++i)
        if (s == names[i]) {
          if (seen[i])
            throw InputError(t.source + ":" + std::to_string(t.lines[r]) + ": column 'event': a second '" + s + "'");
          seen[i] = known = true;
          *slots[i] = k.time_s[r];
        }
      if (!known)
        throw InputError(t.source + ":" + std::to_string(t.lines[r]) + ": column 'event': '" + echoText(s) +
                         "' (expected address, top, impact or empty)");
    }
    if (!seen[1] || !seen[2])
      throw InputError(t.source + ": column 'event': needs a 'top' and an 'impact' row ('address' defaults to the first sample)");
    if (!seen[0]) e.address_s = k.time_s.front();
    k.file_events = e;
  }
  return k;
}

NumberTable numbersOfCsv(const CsvTable& table) {
  NumberTable t;
  t.source = table.source;
  t.columns = table.columns;
  const int event = table.column("event");
  t.has_event_column = event >= 0;
  for (const auto& row : table.rows) {
    t.lines.push_back(row.line);
    std::vector<double> cells(table.columns.size(), kNaN);
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      if (int(c) == event) continue;
      if (!channelColumn(table.columns[c]) && table.columns[c] != "time_s" && table.columns[c] != kLumbarColumn &&
          table.columns[c].rfind("clubhead_speed_m", 0) != 0 && table.columns[c] != "face_x_m" &&
          table.columns[c] != "face_y_m")
        continue;   // carried along unread
      const auto v = table.number(row, int(c));
      if (v) cells[c] = *v;
    }
    t.cells.push_back(std::move(cells));
    t.events.push_back(event >= 0 && std::size_t(event) < row.cells.size() ? std::string(trimCell(row.cells[event])) : "");
  }
  return t;
}

// OpenSim coordinate -> (our channel, sign), right-handed golfer (left arm
// leads). OpenSim's arm_flex and elbow_flex are + in flexion and arm_add
// + in adduction, the opposite of golfer/joints.cpp's conventions.
struct MotMapping {
  const char* opensim;
  const char* ours;
  double sign;
};
constexpr MotMapping kMotMappings[] = {
    {"pelvis_tx", "pelvis_x", 1.0},
    {"pelvis_rotation", "pelvis_rotation", 1.0},
    {"lumbar_rotation", "torso_rotation", 1.0},
    {"arm_flex_l", "lead_shoulder_flex_ext", -1.0},
    {"arm_add_l", "lead_shoulder_add_abd", -1.0},
    {"arm_flex_r", "trail_shoulder_flex_ext", -1.0},
    {"arm_add_r", "trail_shoulder_add_abd", -1.0},
    {"elbow_flex_r", "trail_elbow_flex_ext", -1.0},
};

std::vector<std::string> splitBlanks(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string cell;
  while (in >> cell) out.push_back(cell);
  return out;
}

}  // namespace

const std::vector<std::string>& kinematicChannelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& j : golfer::jointTable()) n.push_back(j.name);
    for (const char* g : {"pelvis_rotation_global", "thorax_rotation_global", "x_factor"}) n.push_back(g);
    return n;
  }();
  return names;
}

const KinematicChannel* SwingKinematics::channel(const std::string& name) const {
  for (const auto& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

SwingKinematics readKinematicsCsv(const CsvTable& table) {
  SwingKinematics k = fromNumbers(numbersOfCsv(table));
  k.format = "csv";
  k.sha256 = sha256Hex(table.text);
  return k;
}

SwingKinematics parseKinematicsMot(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool degrees = true, ended = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string s(trimCell(line));
    if (s == "endheader") {
      ended = true;
      break;
    }
    const auto eq = s.find('=');
    if (eq != std::string::npos && s.substr(0, eq) == "inDegrees") {
      const std::string v = s.substr(eq + 1);
      if (v != "yes" && v != "no")
        throw InputError(source + ":" + std::to_string(number) + ": inDegrees='" + echoText(v) + "' (expected yes or no)");
      degrees = v == "yes";
    }
  }
  if (!ended) throw InputError(source + ": no 'endheader' line (an OpenSim .mot file has a header block ending in it)");
  NumberTable t;
  t.source = source;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++number;
    header = splitBlanks(line);
  }
  if (header.empty()) throw InputError(source + ": no column header after 'endheader'");
  // Each .mot column: where it goes (index into t.columns) and its factor.
  std::vector<int> target(header.size(), -1);
  std::vector<double> factor(header.size(), 1.0);
  std::vector<std::string> ignored;
  for (std::size_t c = 0; c < header.size(); ++c) {
    std::string ours;
    double sign = 1.0;
    if (header[c] == "time") ours = "time_s";
    for (const auto& m : kMotMappings)
      if (header[c] == m.opensim) ours = m.ours, sign = m.sign;
    if (ours.empty())
      for (const auto& n : kinematicChannelNames())
        if (header[c] == n) ours = n;
    if (ours.empty()) {
      ignored.push_back(header[c]);
      continue;
    }
    if (ours != "time_s") {
      const bool length = ours == "pelvis_x";
      ours += length ? "_m" : "_rad";
      factor[c] = sign * (length || !degrees ? 1.0 : units::kRadPerDegree);
    }
    if (std::find(t.columns.begin(), t.columns.end(), ours) != t.columns.end())
      throw InputError(source + ":" + std::to_string(number) + ": column '" + header[c] + "' maps to '" + ours +
                       "', which another column already gives");
    target[c] = int(t.columns.size());
    t.columns.push_back(ours);
  }
  if (std::find(t.columns.begin(), t.columns.end(), "time_s") == t.columns.end())
    throw InputError(source + ":" + std::to_string(number) + ": no 'time' column");
  while (std::getline(in, line)) {
    ++number;
    const auto cells = splitBlanks(line);
    if (cells.empty()) continue;
    if (cells.size() != header.size())
      throw InputError(source + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                       " cells; the header has " + std::to_string(header.size()));
    std::vector<double> row(t.columns.size(), kNaN);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (target[c] < 0) continue;
      const auto v = parseDecimal(cells[c]);
      if (!v || !std::isfinite(*v))
        throw InputError(source + ":" + std::to_string(number) + ": column '" + header[c] + "': '" +
                         echoText(cells[c]) + "' is not a number");
      row[target[c]] = *v * factor[c];
    }
    t.lines.push_back(number);
    t.cells.push_back(std::move(row));
  }
  SwingKinematics k = fromNumbers(t);
  k.format = "mot";
  k.sha256 = sha256Hex(text);
  k.ignored_columns.insert(k.ignored_columns.end(), ignored.begin(), ignored.end());
  return k;
}

SwingKinematics readKinematicsFile(const std::string& path, const std::string& format) {
  std::string f = format;
  if (f.empty()) f = endsWith(path, ".mot") ? "mot" : "csv";
  if (f == "mot") return parseKinematicsMot(readInputFile(path, path + ": cannot open the kinematics file"), inputName(path));
  if (f == "csv") return readKinematicsCsv(readCsvFile(path));
  throw InputError("--format: '" + echoText(format) + "' (expected csv or mot)");
}

SwingKinematics kinematicsFromColumns(const std::vector<std::string>& columns,
                                      const std::vector<std::vector<double>>& rows, const std::string& source) {
  NumberTable t;
  t.source = source;
  t.columns = columns;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    t.lines.push_back(int(r) + 2);   // as the swing.csv it would be written to
    std::vector<double> cells = rows[r];
    cells.resize(columns.size(), kNaN);
    t.cells.push_back(std::move(cells));
  }
  return fromNumbers(t);
}

}  // namespace golfdrive::scenarios

namespace golfdrive::scenarios {
namespace {

// The clubhead-path events, as golfer/swing.cpp's crossing tracker finds
// them in a simulation: the face centre goes back and up past 0.6 m above
// its address height, comes down again behind its address X, and impact is
// where it crosses that X toward the target (linear between samples); the
// top is its highest point before that.
std::optional<SwingEventTimes> pathEvents(const SwingKinematics& k) {
  const auto& x = k.face_x_m;
  const auto& y = k.face_y_m;
  if (x.empty() || y.empty() || !std::isfinite(x[0]) || !std::isfinite(y[0])) return std::nullopt;
  const double x0 = x[0], y0 = y[0];
  bool was_up = false, armed = false;
  std::size_t top = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    if (!armed && y[i] > y[top]) top = i;
    if (y[i] > y0 + 0.6) was_up = true;
    if (was_up && x[i] < x0 - 0.05 && y[i] < y0 + 0.6) armed = true;
    if (armed && std::isfinite(x[i - 1]) && x[i - 1] < x0 && x[i] >= x0) {
      const double f = (x0 - x[i - 1]) / (x[i] - x[i - 1]);
      SwingEventTimes e;
      e.address_s = k.time_s.front();
      e.top_s = k.time_s[top];
      e.impact_s = k.time_s[i - 1] + f * (k.time_s[i] - k.time_s[i - 1]);
      e.how = "clubhead path";
      return e;
    }
  }
  return std::nullopt;
}

// Clubhead speed alone: impact at its peak, the top at its slowest in the
// 0.6 s before (a downswing takes 0.25-0.35 s, a backswing longer: the
// window holds the top and not address).
std::optional<SwingEventTimes> speedEvents(const SwingKinematics& k) {
  const auto& v = k.clubhead_speed_mps;
  if (v.empty()) return std::nullopt;
  std::size_t peak = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::isfinite(v[i]) && (!std::isfinite(v[peak]) || v[i] > v[peak])) peak = i;
  if (!std::isfinite(v[peak]) || peak == 0) return std::nullopt;
  std::size_t top = peak;
  for (std::size_t i = peak; i-- > 0 && k.time_s[i] >= k.time_s[peak] - 0.6;)
    if (std::isfinite(v[i]) && v[i] < v[top]) top = i;
  if (top == peak) return std::nullopt;
  SwingEventTimes e;
  e.address_s = k.time_s.front();
  e.top_s = k.time_s[top];
  e.impact_s = k.time_s[peak];
  e.how = "clubhead speed";
  return e;
}

}  // namespace

SwingEventTimes swingEvents(const SwingKinematics& k, const std::optional<std::array<double, 3>>& given) {
  std::optional<SwingEventTimes> e;
  if (given) e = SwingEventTimes{(*given)[0], (*given)[1], (*given)[2], "given"};
  if (!e) e = k.file_events;
  if (!e) e = pathEvents(k);
  if (!e) e = speedEvents(k);
  if (!e)
    throw InputError(k.source + ": cannot find the swing's events: give an 'event' column (address, top, impact), "
                     "--events ADDRESS,TOP,IMPACT, the clubhead path (face_x_m, face_y_m) or its speed "
                     "(clubhead_speed_mps or _mph)");
  const double t0 = k.time_s.front(), t1 = k.time_s.back();
  if (!(e->address_s >= t0 && e->address_s < e->top_s && e->top_s < e->impact_s && e->impact_s <= t1))
    throw InputError(k.source + ": events (" + e->how + ") address " + fmt(e->address_s) + " s, top " +
                     fmt(e->top_s) + " s, impact " + fmt(e->impact_s) + " s: they must be in this order within the data's " +
                     fmt(t0) + " to " + fmt(t1) + " s");
  return *e;
}

}  // namespace golfdrive::scenarios
