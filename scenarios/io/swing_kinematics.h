#pragma once
/// @file
/// Measured swing kinematics (docs/swing_diagnose.md): joint or segment
/// angles over time from a CSV (golfdrive's own swing.csv is one) or an
/// OpenSim motion file (.mot), read into SI channels, with the swing's
/// events (address, top of the backswing, impact) given or detected.
///
/// CSV: a header row, `time_s` and any of the channels below as
/// `<name>_rad` or `<name>_deg` (`pelvis_x_m` for the slider), each with an
/// optional `<name>_sd_<unit>` (mean ± SD data), optional
/// `clubhead_speed_mps` or `clubhead_speed_mph`, optional clubhead position
/// `face_x_m`, `face_y_m`, and an optional text column `event` whose cells
/// read `address`, `top` or `impact` on the rows where they happen. Other
/// columns are carried along unread and listed. A cell that is not a
/// finite number, a value out of its range, or time not increasing is an
/// InputError naming the file, the line, the column and the range.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/io/shot_csv.h"

namespace golfdrive::scenarios {

/// One kinematic quantity over time, SI (rad; m for pelvis_x).
struct KinematicChannel {
  std::string name;            ///< joint-table stem or a global angle (kinematicChannelNames())
  bool is_length = false;      ///< metres (pelvis_x) instead of radians
  std::vector<double> value;   ///< per sample
  std::vector<double> sd;      ///< per sample, or empty (no SD column)
  std::string column;          ///< the file's column it came from
};

/// The channels a file may hold: golfer::jointTable()'s 13 names, then the
/// global segment angles pelvis_rotation_global, thorax_rotation_global and
/// x_factor (thorax minus pelvis in the horizontal plane).
const std::vector<std::string>& kinematicChannelNames();

/// The times of a swing's events, s, and how they were found.
struct SwingEventTimes {
  double address_s = 0.0, top_s = 0.0, impact_s = 0.0;
  std::string how;   ///< "event column", "given", "clubhead path", "clubhead speed", "model"
};

struct SwingKinematics {
  std::string source;              ///< file name for messages
  std::string format = "csv";      ///< "csv" or "mot"
  std::string sha256;              ///< of the file's bytes
  std::vector<double> time_s;
  std::vector<int> lines;          ///< 1-based file line of each sample
  std::vector<KinematicChannel> channels;
  std::vector<double> clubhead_speed_mps;   ///< empty: not measured
  std::vector<double> face_x_m, face_y_m;   ///< clubhead face centre; empty: not measured
  /// Events from the file (event column), nullopt when it has none.
  std::optional<SwingEventTimes> file_events;
  std::vector<std::string> ignored_columns; ///< read past (another quantity, or an unmapped .mot column)

  /// The channel named `name`, or null.
  const KinematicChannel* channel(const std::string& name) const;
};

/// Range a measured value may take (SI): beyond it, a unit mistake.
inline constexpr double kMaxKinematicAngle_rad = 6.2831853071795862;   ///< one turn either way
inline constexpr double kMaxPelvisShift_m = 1.0;
inline constexpr double kMaxClubheadSpeed_mps = 100.0;                 ///< 224 mph

/// The CSV format above.
SwingKinematics readKinematicsCsv(const CsvTable& table);

/// OpenSim's motion file: a header block ending in a line `endheader`
/// (with `inDegrees=yes|no`, default yes), then a tab- or blank-separated
/// table with a `time` column. Columns named as kinematicChannelNames(), or
/// OpenSim's model coordinates mapped to ours (right-handed golfer: left
/// arm = lead; docs/swing_diagnose.md gives the table and its signs).
SwingKinematics parseKinematicsMot(const std::string& text, const std::string& source);

/// A file by `format` ("csv", "mot"; empty: by its extension, .mot or else CSV).
SwingKinematics readKinematicsFile(const std::string& path, const std::string& format);

/// A table of columns and rows already in memory (a model swing's
/// SwingResult): read as the CSV is, so a model swing and its swing.csv
/// give the same kinematics.
SwingKinematics kinematicsFromColumns(const std::vector<std::string>& columns,
                                      const std::vector<std::vector<double>>& rows, const std::string& source);

/// The swing's events: `given` (address, top, impact, s) when set, else the
/// file's event column, else detected (docs/swing_diagnose.md): from the
/// clubhead path when face_x_m and face_y_m are there (top = the face
/// centre highest before impact; impact = it crossing its address X plane
/// toward the target after being up past the top), else from the clubhead
/// speed (impact = its peak; top = its slowest in the 0.6 s before the peak);
/// address is the first sample unless given. Throws InputError when none
/// of these is available or the events are out of order or outside the data.
SwingEventTimes swingEvents(const SwingKinematics& k, const std::optional<std::array<double, 3>>& given);

}  // namespace golfdrive::scenarios
