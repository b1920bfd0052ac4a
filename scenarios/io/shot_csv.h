#pragma once
/// @file
/// The measured-shot CSV of conventions.md: a header row, comma-separated
/// cells (double-quoted cells may hold commas), required launch columns
/// `ball_speed_mph, launch_angle_deg, launch_direction_deg, backspin_rpm,
/// sidespin_rpm`, optional outcome columns, and any others carried along.
/// Empty cells are missing values, never zeros; a cell that is not a finite
/// number, or a row with the wrong number of cells, is an InputError that
/// names the file, the line and the column.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/launch.h"

namespace golfdrive::scenarios {

/// A CSV file held in memory; rows refer into its text.
struct CsvTable {
  struct Row {
    int line = 0;                          ///< 1-based line number in the file
    std::string_view raw;                  ///< the row's text, without line ending
    std::vector<std::string_view> cells;   ///< unquoted cell texts
  };
  std::string source;                      ///< file name for messages
  std::string text;
  std::string_view header_raw;
  std::vector<std::string> columns;
  std::vector<Row> rows;

  /// Index of a column, or -1.
  int column(std::string_view name) const;
  /// Throws naming the file and the missing column.
  int requireColumn(std::string_view name) const;
  /// The cell as a number; nullopt for an empty cell; throws for text, NaN
  /// or infinity ("file:line: column 'name': 'x' is not a number").
  std::optional<double> number(const Row& row, int column) const;
  /// "file:line:" for messages about a row.
  std::string where(const Row& row) const;
};

CsvTable readCsvFile(const std::string& path);
CsvTable parseCsv(std::string text, const std::string& source_name);

/// Outcome columns of conventions.md, in this order.
inline constexpr const char* kOutcomeColumns[] = {"carry_yd", "offline_yd", "apex_yd",
                                                  "flight_time_s", "landing_angle_deg"};
inline constexpr int kOutcomeCount = 5;
/// The range a measured outcome may take, in its column's unit: wider than
/// any golf shot (a 600 yd carry, 60 s in the air) so that only a misread
/// or a unit mistake is refused, never a real shot.
struct OutcomeRange {
  double min, max;
};
inline constexpr OutcomeRange kOutcomeRanges[kOutcomeCount] = {
    {-50.0, 600.0}, {-300.0, 300.0}, {-10.0, 200.0}, {0.0, 60.0}, {-90.0, 90.0}};

struct MeasuredShot {
  int line = 0;
  LaunchConditions launch;                          ///< SI
  std::optional<double> outcome[kOutcomeCount];     ///< golf units, as in the file
};

/// Every row as a measured shot; throws for a missing required column, an
/// empty required cell, a non-number or an out-of-range launch value.
std::vector<MeasuredShot> readMeasuredShots(const CsvTable& table);

}  // namespace golfdrive::scenarios
