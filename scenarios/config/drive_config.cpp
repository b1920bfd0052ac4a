// Reading a simulate scenario's sections (drive_config.h).
#include "scenarios/config/drive_config.h"

#include <filesystem>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/club_config.h"
#include "scenarios/config/golfer_config.h"

namespace golfdrive::scenarios {
namespace {

std::string resolve(const std::string& base_dir, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() || base_dir.empty() ? file : (std::filesystem::path(base_dir) / p).string();
}

// A section given inline or as a file name: the reader runs on whichever.
template <typename Reader>
auto inlineOrFile(const YamlMap& root, const std::string& key, const std::string& base_dir,
                  Reader read) {
  if (root.isMap(key)) return read(root.map(key), base_dir);
  const std::string path = resolve(base_dir, root.text(key));
  std::error_code ec;  // a name too long for the filesystem is "not a file" too
  if (!std::filesystem::exists(path, ec)) root.fail(key, "file '" + echoText(path) + "' does not exist");
  if (!std::filesystem::is_regular_file(path, ec))
    root.fail(key, "'" + echoText(path) + "' is not a file (a directory, device or pipe cannot be read)");
  return read(YamlMap::loadFile(path), std::filesystem::path(path).parent_path().string());
}

void readTee(const YamlMap& t, TeeSetup& tee) {
  tee.length_m = units::inToM(
      t.number("length_in", inchesRange(kMinTeeLength_m, kMaxTeeLength_m), units::mToIn(tee.length_m)));
  // The thesis's ball window (Sec. 3.5.3) reaches 40 cm ahead of address.
  tee.ball_x_offset_m = units::mmToM(t.number("ball_x_offset_mm", {-400, 400}, 0.0));
  tee.ball_z_offset_m = units::mmToM(t.number("ball_z_offset_mm", {-300, 300}, 0.0));
  t.finish();
}

void readSwing(const YamlMap& s, DriveSetup& d) {
  auto& w = d.swing;
  w.duration_s = s.number("duration_s", {0.1, 5}, w.duration_s);
  w.integrator = s.choice("integrator", golfer::integratorNames(), w.integrator);
  w.accuracy = s.number("accuracy", {1e-10, 1e-2}, w.accuracy);
  w.constraint_tolerance = s.number("loop_tolerance_m", {1e-13, 1e-3}, w.constraint_tolerance);
  w.sample_interval_s = s.number("sample_interval_ms", {0.1, 100}, w.sample_interval_s * 1e3) / 1e3;
  d.stop_at_impact = s.boolean("stop_at_impact", d.stop_at_impact);
  s.finish();
}

void readOutputs(const YamlMap& o, DriveOutputs& out) {
  out.swing_csv = o.boolean("swing_csv", out.swing_csv);
  out.flight_csv = o.boolean("flight_csv", out.flight_csv);
  out.replay = o.boolean("replay", out.replay);
  out.plots = o.boolean("plots", out.plots);
  o.finish();
}

}  // namespace

DriveSetup readDriveSetup(const YamlMap& root, const std::string& base_dir,
                          const ballflight::FlightParams& flight) {
  DriveSetup d;
  d.flight = flight;
  const GolferConfig g = inlineOrFile(root, "golfer", base_dir, [](const YamlMap& m, const std::string&) {
    return readGolferConfig(m);
  });
  d.golfer = g.golfer;
  d.address = g.address;
  d.club_model = g.club_model;
  d.club = g.club;
  d.swing = g.swing;
  if (root.has("club")) {
    const ClubConfig c = inlineOrFile(root, "club", base_dir, [](const YamlMap& m, const std::string& dir) {
      return readClubConfig(m, dir);
    });
    d.club_model = c.model;
    d.club = c.description;
    d.club_name = c.name;
  }
  d.schedule = inlineOrFile(root, "schedule", base_dir, [](const YamlMap& m, const std::string&) {
    return readSchedule(m);
  });
  d.schedule_provenance = root.text("schedule_provenance", "");
  if (auto t = root.optionalMap("tee")) readTee(*t, d.tee);
  if (auto i = root.optionalMap("impact")) {
    d.impact_model = i->choice("model", impact::impactModelNames(), d.impact_model);
    i->finish();
  }
  if (auto s = root.optionalMap("swing")) readSwing(*s, d);
  if (auto o = root.optionalMap("outputs")) readOutputs(*o, d.outputs);
  return d;
}

}  // namespace golfdrive::scenarios
