#include "scenarios/io/shot_csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/text_file.h"
#include "scenarios/config/flight_config.h"

namespace golfdrive::scenarios {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Splits one line into cells; a cell in double quotes may contain commas
// (a doubled quote inside stands for one quote and is kept as two here:
// cells are only compared or parsed as numbers, never rewritten).
bool splitCells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  size_t i = 0;
  while (true) {
    if (i < line.size() && line[i] == '"') {
      size_t j = i + 1;
      while (true) {
        j = line.find('"', j);
        if (j == std::string_view::npos) return false;  // unterminated quote
        if (j + 1 < line.size() && line[j + 1] == '"') { j += 2; continue; }
        break;
      }
      cells.push_back(line.substr(i + 1, j - i - 1));
      i = j + 1;
      while (i < line.size() && line[i] != ',') ++i;
    } else {
      const size_t j = std::min(line.find(',', i), line.size());
      cells.push_back(trim(line.substr(i, j - i)));
      i = j;
    }
    if (i >= line.size()) return true;
    ++i;  // past the comma
  }
}

}  // namespace

int CsvTable::column(std::string_view name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvTable::requireColumn(std::string_view name) const {
  const int c = column(name);
  if (c < 0) throw InputError(source + ":1: required column '" + std::string(name) + "' is missing");
  return c;
}

std::string CsvTable::where(const Row& row) const {
  return source + ":" + std::to_string(row.line) + ":";
}

std::optional<double> CsvTable::number(const Row& row, int c) const {
  const std::string_view cell = trim(row.cells[static_cast<size_t>(c)]);
  if (cell.empty()) return std::nullopt;
  double v = 0.0;
  const char* first = cell.data();
  if (*first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, cell.data() + cell.size(), v);
  if (ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v))
    throw InputError(where(row) + " column '" + columns[static_cast<size_t>(c)] + "': '" +
                     echoText(std::string(cell)) + "' is not a finite number");
  return v;
}

CsvTable parseCsv(std::string text, const std::string& source_name) {
  CsvTable t;
  t.source = source_name;
  t.text = std::move(text);
  // Text cells (a shot's label) reach results.json, which must be UTF-8.
  // An export saved in a Windows code page is refused with its row; the
  // formats read here are documented as UTF-8.
  requireUtf8(t.text, source_name,
              "re-save the file as UTF-8 (an export in Latin-1 or Windows-1252 is not read)");
  std::string_view all(t.text);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);  // UTF-8 byte-order mark
  int line_no = 0;
  bool have_header = false;
  std::vector<std::string_view> cells;
  while (!all.empty()) {
    const size_t nl = all.find('\n');
    std::string_view line = all.substr(0, nl);
    all.remove_prefix(nl == std::string_view::npos ? all.size() : nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;  // a blank line holds no shot
    if (!splitCells(line, cells))
      throw InputError(source_name + ":" + std::to_string(line_no) + ": unterminated quoted cell");
    if (!have_header) {
      have_header = true;
      t.header_raw = line;
      for (auto c : cells) {
        const std::string name(trim(c));
        if (name.empty())
          throw InputError(source_name + ":" + std::to_string(line_no) + ": empty column name");
        if (t.column(name) >= 0)
          throw InputError(source_name + ":" + std::to_string(line_no) + ": column '" + name +
                           "' appears twice");
        t.columns.push_back(name);
      }
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(source_name + ":" + std::to_string(line_no) + ": " +
                       std::to_string(cells.size()) + " cells where the header has " +
                       std::to_string(t.columns.size()));
    t.rows.push_back({line_no, line, cells});
  }
  if (!have_header) throw InputError(source_name + ": empty file (no header row)");
  return t;
}

CsvTable readCsvFile(const std::string& path) {
  return parseCsv(readInputFile(path, path + ": cannot open file"), inputName(path));
}

std::vector<MeasuredShot> readMeasuredShots(const CsvTable& t) {
  static const char* kRequired[] = {"ball_speed_mph", "launch_angle_deg", "launch_direction_deg",
                                    "backspin_rpm", "sidespin_rpm"};
  int req[5];
  for (int i = 0; i < 5; ++i) req[i] = t.requireColumn(kRequired[i]);
  int out[kOutcomeCount];
  for (int i = 0; i < kOutcomeCount; ++i) out[i] = t.column(kOutcomeColumns[i]);

  std::vector<MeasuredShot> shots;
  shots.reserve(t.rows.size());
  for (const auto& row : t.rows) {
    double v[5];
    for (int i = 0; i < 5; ++i) {
      const auto x = t.number(row, req[i]);
      if (!x)
        throw InputError(t.where(row) + " column '" + kRequired[i] +
                         "': empty cell (a required launch value)");
      v[i] = *x;
    }
    MeasuredShot s;
    s.line = row.line;
    try {
      s.launch = launchFromGolfUnits(v[0], v[1], v[2], v[3], v[4]);
    } catch (const InputError& e) {
      throw InputError(t.where(row) + " " + e.what());
    }
    for (int i = 0; i < kOutcomeCount; ++i) {
      if (out[i] < 0) continue;
      s.outcome[i] = t.number(row, out[i]);
      const OutcomeRange r = kOutcomeRanges[i];
      if (s.outcome[i] && !(*s.outcome[i] >= r.min && *s.outcome[i] <= r.max)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, " column '%s': %g is out of range: expected [%g, %g]",
                      kOutcomeColumns[i], *s.outcome[i], r.min, r.max);
        throw InputError(t.where(row) + buf);
      }
    }
    shots.push_back(s);
  }
  return shots;
}

}  // namespace golfdrive::scenarios
