// The timing-noise study (noise_task.h): the noise scenario, the seeded
// offsets, the noisy schedules with their sequencing kept, the nominal and
// noisy drives in parallel, and noise.csv / summary.json.
#include "scenarios/tasks/noise_task.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/units.h"
#include "core/version.h"
#include "optim/optim.h"
#include "scenarios/tasks/simulate_task.h"
#include "scenarios/io/output_folder.h"
#include "scenarios/io/progress_meter.h"
#include "scenarios/io/results_io.h"

namespace golfdrive::scenarios {
namespace fs = std::filesystem;
using nlohmann::json;

// ---- The timings -----------------------------------------------------------

std::vector<Timings> drawTimingOffsets(const NoiseOptions& options) {
  return drawTimingOffsets(options.swings, options.timing_halfwidth_s, options.seed);
}

// ---- Per-swing numbers -----------------------------------------------------

const std::vector<std::string>& noiseNumberKeys() {
  static const std::vector<std::string> keys = {
      "impact_time_s",      "clubhead_speed_mph",   "attack_angle_deg", "club_path_deg",
      "face_angle_deg",     "dynamic_loft_deg",     "toe_mm",           "up_mm",
      "strike_distance_mm", "ball_speed_mph",       "launch_angle_deg", "launch_direction_deg",
      "backspin_rpm",       "sidespin_rpm",         "carry_yd",         "offline_yd",
      "abs_offline_yd",     "apex_yd",              "landing_x_m",      "landing_z_m"};
  return keys;
}

using Numbers = std::vector<std::optional<double>>;

// noiseNumberKeys() of one drive: driveKeyNumbers' values plus the
// thesis's extra figures (Sec. 5.2: distance of the strike from the face
// centre, absolute offline) and the landing point in the global frame.
Numbers noiseNumbers(const DriveResult& r) {
  json j = driveKeyNumbers(r);
  j["impact_time_s"] = r.impact_found ? json(r.impact_time_s) : json(nullptr);
  j["strike_distance_mm"] =
      r.impact_found ? json(units::mToMm(std::hypot(r.impact.toe_m, r.impact.up_m))) : json(nullptr);
  j["abs_offline_yd"] = r.flown ? json(std::fabs(units::mToYd(r.flight.offline_m))) : json(nullptr);
  j["landing_x_m"] = r.flown ? json(r.flight.landing_position_m_InG.x) : json(nullptr);
  j["landing_z_m"] = r.flown ? json(r.flight.landing_position_m_InG.z) : json(nullptr);
  Numbers out;
  for (const auto& key : noiseNumberKeys())
    out.push_back(j.at(key).is_number() ? std::optional<double>(j.at(key).get<double>()) : std::nullopt);
  return out;
}

std::optional<double> NoiseSwing::number(const std::string& key) const {
  const auto& keys = noiseNumberKeys();
  const auto it = std::find(keys.begin(), keys.end(), key);
  if (it == keys.end()) throw std::invalid_argument("NoiseSwing::number: no key " + key);
  const std::size_t k = static_cast<std::size_t>(it - keys.begin());
  return k < numbers.size() ? numbers[k] : std::nullopt;
}

namespace {

std::string strikeOf(const DriveResult& r) { return strikeOutcome(r); }

// The swing's samples and the flight's path are not part of the study's
// files; 100 swings of them would only fill memory.
void dropTimeSeries(DriveResult& r) {
  r.swing.rows = {};
  r.flight.trajectory = {};
}

// A worker's own rig: the same address pose (solved once) with its own club.
DriveAtAddress copyRig(const DriveSetup& setup, const DriveAtAddress& rig) {
  DriveAtAddress copy;
  copy.club = shaft::makeClubModel(setup.club_model, setup.club);
  copy.pose = rig.pose;
  copy.p_GBallCentre_m = rig.p_GBallCentre_m;
  return copy;
}

void runSwing(DriveSetup& setup, const DriveAtAddress& rig, const golfer::ActivationSchedule& nominal, NoiseSwing& swing) {
  const NoisySchedule noisy = noisySchedule(nominal, swing.offsets_s);
  swing.sequencing_clamps = noisy.sequencing_clamps;
  setup.schedule = noisy.schedule;
  try {
    const DriveResult result = simulateDrive(setup, rig);
    swing.strike = strikeOf(result);
    swing.numbers = noiseNumbers(result);
  } catch (const std::exception& e) {
    // A swing a module rejects (e.g. the impact module's contact checks)
    // is one outcome of the study, not the end of the other swings.
    swing.strike = "error";
    swing.error = e.what();
    swing.numbers.assign(noiseNumberKeys().size(), std::nullopt);
  }
}

// A swing's outcome as it travels between the processes of an MPI run (its
// offsets every process drew itself).
std::string encodeSwing(const NoiseSwing& s) {
  optim::ByteWriter w;
  w.integer(s.sequencing_clamps).text(s.strike).text(s.error).integer(static_cast<long long>(s.numbers.size()));
  for (const auto& v : s.numbers) w.integer(v ? 1 : 0).real(v.value_or(0.0));
  return w.bytes();
}

void decodeSwing(const std::string& bytes, NoiseSwing& s) {
  optim::ByteReader r(bytes);
  s.sequencing_clamps = static_cast<int>(r.integer());
  s.strike = r.text();
  s.error = r.text();
  s.numbers.resize(static_cast<std::size_t>(r.integer()));
  for (auto& v : s.numbers) {
    const bool present = r.integer() != 0;
    const double x = r.real();
    v = present ? std::optional<double>(x) : std::nullopt;
  }
}

}  // namespace

// ---- Statistics ------------------------------------------------------------

StrikePattern strikePattern(const std::vector<double>& toe_mm, const std::vector<double>& up_mm) {
  StrikePattern p;
  p.count = static_cast<int>(std::min(toe_mm.size(), up_mm.size()));
  if (p.count == 0) return p;
  for (int i = 0; i < p.count; ++i) p.mean_toe_mm += toe_mm[i] / p.count, p.mean_up_mm += up_mm[i] / p.count;
  double c_tt = 0, c_uu = 0, c_tu = 0;
  for (int i = 0; i < p.count; ++i) {
    const double dt = toe_mm[i] - p.mean_toe_mm, du = up_mm[i] - p.mean_up_mm;
    c_tt += dt * dt, c_uu += du * du, c_tu += dt * du;
  }
  const double dof = std::max(1, p.count - 1);
  c_tt /= dof, c_uu /= dof, c_tu /= dof;
  // Eigen-decomposition of the 2×2 covariance: the major axis's angle.
  double theta = 0.5 * std::atan2(2.0 * c_tu, c_tt - c_uu);
  if (theta <= -units::kPi / 2) theta += units::kPi;
  p.major_axis_deg = units::radToDeg(theta);
  const double mean_var = 0.5 * (c_tt + c_uu), half_diff = std::hypot(0.5 * (c_tt - c_uu), c_tu);
  p.major_sd_mm = std::sqrt(mean_var + half_diff);
  p.minor_sd_mm = std::sqrt(std::max(0.0, mean_var - half_diff));
  double lo_major = INFINITY, hi_major = -INFINITY, lo_minor = INFINITY, hi_minor = -INFINITY;
  for (int i = 0; i < p.count; ++i) {
    const double dt = toe_mm[i] - p.mean_toe_mm, du = up_mm[i] - p.mean_up_mm;
    const double along = dt * std::cos(theta) + du * std::sin(theta);
    const double across = -dt * std::sin(theta) + du * std::cos(theta);
    lo_major = std::min(lo_major, along), hi_major = std::max(hi_major, along);
    lo_minor = std::min(lo_minor, across), hi_minor = std::max(hi_minor, across);
  }
  p.major_extent_mm = hi_major - lo_major;
  p.minor_extent_mm = hi_minor - lo_minor;
  p.toe_up_correlation = c_tt > 0 && c_uu > 0 ? c_tu / std::sqrt(c_tt * c_uu) : 0.0;
  return p;
}

namespace {

struct MeanSd {
  int count = 0;
  double mean = 0, sd = 0;
};

MeanSd meanSd(const std::vector<double>& v) {
  MeanSd m;
  m.count = static_cast<int>(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= m.count;
  double ss = 0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.sd = m.count > 1 ? std::sqrt(ss / (m.count - 1)) : 0.0;
  return m;
}

json patternJson(const StrikePattern& p) {
  const char* direction = p.count < 2 || p.major_sd_mm == p.minor_sd_mm ? "none"
                          : p.major_axis_deg > 0                        ? "high toe to low heel"
                                                                        : "low toe to high heel";
  return {{"contacts", p.count},
          {"mean_toe_mm", p.mean_toe_mm},
          {"mean_up_mm", p.mean_up_mm},
          {"major_axis_deg", p.major_axis_deg},
          {"major_axis_runs", direction},
          {"major_sd_mm", p.major_sd_mm},
          {"minor_sd_mm", p.minor_sd_mm},
          {"major_extent_mm", p.major_extent_mm},
          {"minor_extent_mm", p.minor_extent_mm},
          {"toe_up_correlation", p.toe_up_correlation}};
}

json nominalJson(const DriveResult& r) {
  json j;
  j["strike"] = strikeOf(r);
  const Numbers n = noiseNumbers(r);
  for (std::size_t k = 0; k < n.size(); ++k) j[noiseNumberKeys()[k]] = n[k] ? json(*n[k]) : json(nullptr);
  return j;
}

json summaryJson(const Scenario& sc, const NoiseOptions& noise, const NoiseStudy& study) {
  json j = resultsHeader(sc);
  j["noise"] = {{"swings", noise.swings},
                {"timing_halfwidth_ms", noise.timing_halfwidth_s * 1e3},
                {"seed", noise.seed},
                {"timings", timingNames()},
                {"distribution", "uniform in [-h, +h], independent per timing and swing, std::mt19937_64"},
                {"sequencing", "a violating later time is moved to the earlier one; times below 0 to 0"}};
  j["swing_integrator"] = {{"method", sc.drive.swing.integrator},
                           {"accuracy", sc.drive.swing.accuracy}};
  j["schedule_provenance"] = sc.drive.schedule_provenance;
  j["nominal"] = nominalJson(study.nominal);
  int face = 0, off_face = 0, missed = 0, errors = 0, clamped = 0;
  json error_list = json::array();
  for (std::size_t i = 0; i < study.swings.size(); ++i) {
    const NoiseSwing& s = study.swings[i];
    face += s.strike == "face", off_face += s.strike == "off_face", missed += s.strike == "missed";
    clamped += s.sequencing_clamps > 0;
    if (s.strike == "error") ++errors, error_list.push_back({{"index", i}, {"message", s.error}});
  }
  j["counts"] = {{"swings", study.swings.size()}, {"struck", face},   {"off_face", off_face},
                 {"missed", missed},              {"errors", errors}, {"sequencing_clamped", clamped}};
  j["errors"] = error_list;
  // Table 5.6: means (± SD) over the swings that launched a ball.
  json mean = json::object(), sd = json::object();
  std::vector<std::vector<double>> columns(noiseNumberKeys().size());
  for (const NoiseSwing& s : study.swings) {
    if (!s.struck()) continue;
    const Numbers& n = s.numbers;
    for (std::size_t k = 0; k < n.size(); ++k)
      if (n[k]) columns[k].push_back(*n[k]);
  }
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const MeanSd m = meanSd(columns[k]);
    mean[noiseNumberKeys()[k]] = m.count ? json(m.mean) : json(nullptr);
    sd[noiseNumberKeys()[k]] = m.count > 1 ? json(m.sd) : json(nullptr);
  }
  j["mean"] = mean;
  j["standard_deviation"] = sd;
  j["strike_pattern"] = patternJson(noiseStrikePattern(study.swings));
  j["run"] = {{"threads", study.threads}, {"processes", optim::processCount()}, {"wall_time_s", study.wall_s}};
  return j;
}

std::string cellText(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", *v);
  return buf;
}

std::string fixed(const json& v, const char* format) {
  if (!v.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v.get<double>());
  return buf;
}

void printSummary(std::ostream& out, const NoiseStudy& study) {
  const json& j = study.summary;
  const json& c = j["counts"];
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "Noise    %d swings, timings ±%.1f ms, seed %llu: %d struck, %d off the face, %d missed, "
                "%d failed; %d with sequencing clamped\n",
                c["swings"].get<int>(), j["noise"]["timing_halfwidth_ms"].get<double>(),
                static_cast<unsigned long long>(j["noise"]["seed"].get<std::uint64_t>()), c["struck"].get<int>(),
                c["off_face"].get<int>(), c["missed"].get<int>(), c["errors"].get<int>(),
                c["sequencing_clamped"].get<int>());
  out << buf;
  out << "         key                    nominal      mean ± SD (struck swings)\n";
  for (const auto& key : noiseNumberKeys()) {
    if (key == "landing_x_m" || key == "landing_z_m" || key == "impact_time_s") continue;
    std::snprintf(buf, sizeof buf, "         %-22s %9s %10s ± %s\n", key.c_str(),
                  fixed(j["nominal"][key], "%.1f").c_str(), fixed(j["mean"][key], "%.1f").c_str(),
                  fixed(j["standard_deviation"][key], "%.1f").c_str());
    out << buf;
  }
  const json& p = j["strike_pattern"];
  std::snprintf(buf, sizeof buf,
                "Strikes  %d contacts: major axis %.0f deg from the toe axis (%s), SD %.1f x %.1f mm, "
                "extent %.1f x %.1f mm\n",
                p["contacts"].get<int>(), p["major_axis_deg"].get<double>(),
                p["major_axis_runs"].get<std::string>().c_str(), p["major_sd_mm"].get<double>(),
                p["minor_sd_mm"].get<double>(), p["major_extent_mm"].get<double>(),
                p["minor_extent_mm"].get<double>());
  out << buf;
  std::snprintf(buf, sizeof buf, "Run      %zu + 1 drives on %d process(es) x %d thread(s), %.1f s wall\n",
                study.swings.size(), optim::processCount(), study.threads, study.wall_s);
  out << buf;
}

}  // namespace

StrikePattern noiseStrikePattern(const std::vector<NoiseSwing>& swings) {
  std::vector<double> toe, up;
  for (const NoiseSwing& s : swings)
    if (s.strike == "face" || s.strike == "off_face") toe.push_back(*s.number("toe_mm")), up.push_back(*s.number("up_mm"));
  return strikePattern(toe, up);
}

std::string noiseCsv(const std::vector<NoiseSwing>& swings) {
  std::string out = "index";
  for (const char* name : timingNames()) {
    const std::string n(name);
    out += ",offset_" + n.substr(0, n.size() - 2) + "_ms";  // "pelvis_bs_off_s" -> offset_pelvis_bs_off_ms
  }
  out += ",sequencing_clamps,strike,struck";
  for (const auto& key : noiseNumberKeys()) out += "," + key;
  out += "\n";
  for (std::size_t i = 0; i < swings.size(); ++i) {
    const NoiseSwing& s = swings[i];
    out += std::to_string(i);
    for (double dt : s.offsets_s) out += "," + cellText(dt * 1e3);
    out += "," + std::to_string(s.sequencing_clamps) + "," + s.strike + "," + (s.struck() ? "1" : "0");
    for (const auto& v : s.numbers) out += "," + cellText(v);
    out += "\n";
  }
  return out;
}

// ---- Running ---------------------------------------------------------------

NoiseStudy runNoiseStudy(const Scenario& sc, const std::string& out_dir, const NoiseRunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  NoiseOptions noise = sc.noise;
  if (options.swings > 0) noise.swings = options.swings;
  if (options.threads > 0) noise.threads = options.threads;
  NoiseStudy study;
  study.threads = std::clamp(noise.threads > 0 ? noise.threads : optim::hardwareThreads(), 1, noise.swings);

  const DriveSetup& setup = sc.drive;
  std::vector<DriveAtAddress> rigs;
  rigs.push_back(prepareDrive(setup));
  study.nominal = simulateDrive(setup, rigs[0]);
  dropTimeSeries(study.nominal);

  const std::vector<Timings> offsets = drawTimingOffsets(noise);
  study.swings.resize(offsets.size());
  for (std::size_t i = 0; i < offsets.size(); ++i) study.swings[i].offsets_s = offsets[i];
  // One rig, one setup and (inside simulateDrive) one golfer system per
  // worker: Simbody systems are not shared between threads.
  while (static_cast<int>(rigs.size()) < study.threads) rigs.push_back(copyRig(setup, rigs[0]));
  std::vector<DriveSetup> setups(static_cast<std::size_t>(study.threads), setup);
  optim::ItemTransfer transfer;
  transfer.encode = [&](std::size_t i) { return encodeSwing(study.swings[i]); };
  transfer.decode = [&](std::size_t i, const std::string& bytes) { decodeSwing(bytes, study.swings[i]); };
  // Progress on the command's terminal; an MPI run's root sees only its own
  // swings finish, so it says how many processes share them instead.
  std::unique_ptr<ProgressMeter> meter;
  std::atomic<long> finished{0};
  if (options.log && optim::processCount() == 1)
    meter = std::make_unique<ProgressMeter>("noise", "swings");
  else if (options.log)
    *options.log << "noise: " << study.swings.size() << " swings on " << optim::processCount() << " processes x "
                 << study.threads << " thread(s)\n";
  optim::distributedFor(study.swings.size(), study.threads, [&](std::size_t i, int worker) {
    runSwing(setups[worker], rigs[worker], setup.schedule, study.swings[i]);
    if (meter) meter->update(++finished, long(study.swings.size()));
  }, transfer);
  if (meter) meter->finish();
  study.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  study.summary = summaryJson(sc, noise, study);

  OutputFolder folder(out_dir, "noise");
  folder.write("noise.csv", noiseCsv(study.swings));
  if (setup.outputs.plots) writeNoisePlots(folder.path("plots"), sc, study);
  folder.write("summary.json", jsonText(study.summary, 2) + "\n");  // last: the study is done
  folder.finish();
  if (options.log) {
    printSummary(*options.log, study);
    *options.log << "Results  " << out_dir << "/ (noise.csv, summary.json"
                 << (setup.outputs.plots ? ", plots/" : "") << ")\n";
  }
  return study;
}

}  // namespace golfdrive::scenarios
