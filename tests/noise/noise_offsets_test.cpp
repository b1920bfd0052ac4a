// The timing-noise study's inputs (scenarios/tasks/noise_task.h): the 21 timings
// of the schedule, the seeded uniform offsets, the noisy schedules'
// sequencing, the strike pattern's axes and the noise: section's keys.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/golfer_config.h"
#include "scenarios/tasks/noise_task.h"
#include "scenarios/config/yaml_reader.h"

namespace golfdrive::scenarios {
namespace {

using ::testing::HasSubstr;

const std::string kNominal = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_drive.yaml";

std::string nominalText() {
  std::ifstream in(kNominal);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The nominal drive as a noise scenario with `noise_section` appended;
// `line` gets the line number of the section's first key.
std::string noiseText(const std::string& noise_section, int* line = nullptr) {
  std::string text = nominalText();
  const auto at = text.find("task: simulate");
  text.replace(at, std::string("task: simulate").size(), "task: noise");
  if (line) *line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
  return text + "noise:\n" + noise_section;
}

TEST(NoiseTimings, NamesAreTheScheduleKeysOfTheirMembers) {
  // A schedule file built from the names, each timing a distinct value,
  // must read back into the same members.
  std::ostringstream yaml;
  yaml.precision(17);
  Timings t{};
  for (int i = 0; i < kNumTimings; ++i) t[i] = 0.01 * (i + 1);
  // Distinct values that keep Table 3.4's sequencing (each later key larger).
  for (int i = 0; i < kNumTimings; ++i) yaml << timingNames()[i] << ": " << t[i] << "\n";
  yaml << "lead_ratio_bs: 1\nlead_ratio_ds: 1\ntrail_ratio_bs: 1\ntrail_ratio_ds: 1\n";
  const golfer::ActivationSchedule s = readSchedule(YamlMap::loadString(yaml.str(), "t.yaml"));
  EXPECT_EQ(timingsOf(s), t);
  golfer::ActivationSchedule back;
  setTimings(back, t);
  EXPECT_EQ(timingsOf(back), t);
}

TEST(NoiseOffsets, LieWithinTheHalfWidthAndAreUniform) {
  NoiseOptions o;
  o.swings = 200;
  o.timing_halfwidth_s = 0.006;
  o.seed = 7;
  const auto offsets = drawTimingOffsets(o);
  ASSERT_EQ(offsets.size(), 200u);
  double sum = 0, sum_sq = 0;
  int n = 0, below_half = 0;
  for (const auto& swing : offsets)
    for (double dt : swing) {
      EXPECT_LE(std::fabs(dt), o.timing_halfwidth_s);
      sum += dt, sum_sq += dt * dt, ++n;
      below_half += std::fabs(dt) < 0.5 * o.timing_halfwidth_s;
    }
  // U(-h, h): mean 0, SD h/√3; the mean of n draws within 3 SD/√n of 0.
  const double sd_uniform = o.timing_halfwidth_s / std::sqrt(3.0);
  EXPECT_LT(std::fabs(sum / n), 3.0 * sd_uniform / std::sqrt(double(n)));
  // The sample SD's relative standard error is ≈ 0.7 % at n = 4200
  // (uniform kurtosis 1.8); 5 % is far outside it.
  EXPECT_NEAR(std::sqrt(sum_sq / n), sd_uniform, 0.05 * sd_uniform);
  // Half the draws fall within h/2 of zero (binomial SD 0.8 % of n).
  EXPECT_NEAR(double(below_half) / n, 0.5, 0.04);
}

TEST(NoiseOffsets, SameSeedSameOffsetsAnyLengthDifferentSeedDiffers) {
  NoiseOptions o;
  o.swings = 10;
  o.seed = 3;
  const auto ten = drawTimingOffsets(o);
  o.swings = 20;
  const auto twenty = drawTimingOffsets(o);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(ten[i], twenty[i]) << "swing " << i;
  o.seed = 4;
  const auto other = drawTimingOffsets(o);
  for (int i = 0; i < 10; ++i) EXPECT_NE(other[i], twenty[i]) << "swing " << i;
  o.timing_halfwidth_s = 0.0;
  for (const auto& swing : drawTimingOffsets(o))
    for (double dt : swing) EXPECT_EQ(dt, 0.0);
}

TEST(NoisySchedules, ZeroOffsetsGiveTheNominalAndRatiosStay) {
  const golfer::ActivationSchedule nominal;
  const NoisySchedule same = noisySchedule(nominal, Timings{});
  EXPECT_EQ(timingsOf(same.schedule), timingsOf(nominal));
  EXPECT_EQ(same.sequencing_clamps, 0);

  Timings offsets;
  offsets.fill(0.004);
  const NoisySchedule shifted = noisySchedule(nominal, offsets);
  for (int i = 0; i < kNumTimings; ++i)
    EXPECT_DOUBLE_EQ(timingsOf(shifted.schedule)[i], timingsOf(nominal)[i] + 0.004) << timingNames()[i];
  EXPECT_EQ(shifted.schedule.lead_ratio_bs, nominal.lead_ratio_bs);
  EXPECT_EQ(shifted.schedule.lead_ratio_ds, nominal.lead_ratio_ds);
  EXPECT_EQ(shifted.schedule.trail_ratio_bs, nominal.trail_ratio_bs);
  EXPECT_EQ(shifted.schedule.trail_ratio_ds, nominal.trail_ratio_ds);
  EXPECT_EQ(shifted.sequencing_clamps, 0);
}

TEST(NoisySchedules, BrokenSequencingMovesTheLaterTimeToTheEarlierOne) {
  golfer::ActivationSchedule nominal;
  nominal.elbow_bs_on_s = 0.455, nominal.elbow_bs_off_s = 0.462;  // 7 ms apart
  nominal.shoulder_bs_off_s = 0.827, nominal.shoulder_ds_on_s = 0.830, nominal.shoulder_ds_off_s = 0.832;
  nominal.forearm_bs_on_s = 0.003;
  Timings offsets{};
  const auto index = [](const char* name) {
    for (int i = 0; i < kNumTimings; ++i)
      if (std::string(timingNames()[i]) == name) return i;
    ADD_FAILURE() << name;
    return 0;
  };
  offsets[index("elbow_bs_on_s")] = +0.006, offsets[index("elbow_bs_off_s")] = -0.006;
  offsets[index("shoulder_bs_off_s")] = +0.006;  // past both later shoulder times
  offsets[index("forearm_bs_on_s")] = -0.006;    // before the swing starts
  const NoisySchedule s = noisySchedule(nominal, offsets);
  EXPECT_DOUBLE_EQ(s.schedule.elbow_bs_off_s, 0.461);  // = the noisy on time
  EXPECT_DOUBLE_EQ(s.schedule.elbow_bs_on_s, 0.461);
  EXPECT_DOUBLE_EQ(s.schedule.shoulder_ds_on_s, 0.833);   // carried down the chain
  EXPECT_DOUBLE_EQ(s.schedule.shoulder_ds_off_s, 0.833);
  EXPECT_EQ(s.schedule.forearm_bs_on_s, 0.0);
  EXPECT_EQ(s.sequencing_clamps, 4);
  // The result is a schedule the reader accepts.
  std::ostringstream yaml;
  yaml.precision(17);
  const Timings t = timingsOf(s.schedule);
  for (int i = 0; i < kNumTimings; ++i) yaml << timingNames()[i] << ": " << t[i] << "\n";
  yaml << "lead_ratio_bs: 1\nlead_ratio_ds: 1\ntrail_ratio_bs: 1\ntrail_ratio_ds: 1\n";
  EXPECT_NO_THROW(readSchedule(YamlMap::loadString(yaml.str(), "noisy.yaml")));
}

TEST(StrikePatterns, AxisOfAHighToeToLowHeelScatter) {
  // Points along up = 0.5 toe with a small spread across it.
  std::vector<double> toe, up;
  for (int i = -10; i <= 10; ++i) toe.push_back(2.0 * i), up.push_back(1.0 * i + (i % 2 ? 0.5 : -0.5));
  const StrikePattern p = strikePattern(toe, up);
  EXPECT_EQ(p.count, 21);
  EXPECT_NEAR(p.major_axis_deg, units::radToDeg(std::atan(0.5)), 1.0);
  EXPECT_GT(p.major_sd_mm, 5.0 * p.minor_sd_mm);
  EXPECT_NEAR(p.major_extent_mm, std::hypot(40.0, 20.0), 1.0);
  EXPECT_GT(p.toe_up_correlation, 0.9);
  // Mirrored in toe: low toe to high heel, a negative angle.
  for (double& t : toe) t = -t;
  EXPECT_NEAR(strikePattern(toe, up).major_axis_deg, -units::radToDeg(std::atan(0.5)), 1.0);
}

TEST(NoiseScenarioFile, DefaultsAndKeys) {
  const Scenario d = parseNoiseScenario(noiseText("  {}\n"), "n.yaml", std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios");
  EXPECT_EQ(d.noise.swings, 100);
  EXPECT_DOUBLE_EQ(d.noise.timing_halfwidth_s, 0.006);
  EXPECT_EQ(d.noise.seed, 1u);  // the top-level seed
  EXPECT_EQ(d.task, "noise");
  const Scenario s = parseNoiseScenario(
      noiseText("  swings: 12\n  timing_halfwidth_ms: 2.5\n  seed: 99\n  threads: 2\n"), "n.yaml", "");
  EXPECT_EQ(s.noise.swings, 12);
  EXPECT_DOUBLE_EQ(s.noise.timing_halfwidth_s, 0.0025);
  EXPECT_EQ(s.noise.seed, 99u);
  EXPECT_EQ(s.noise.threads, 2);
  EXPECT_EQ(s.seed, 99);
  // The drive's own sections: the nominal drive's tee offsets.
  const Scenario nominal = parseScenario(nominalText(), "nominal.yaml");
  EXPECT_DOUBLE_EQ(s.drive.tee.ball_x_offset_m, nominal.drive.tee.ball_x_offset_m);
}

TEST(NoiseScenarioFile, BadNoiseKeysNameTheFileLineAndKey) {
  int line = 0;
  const struct {
    const char* section;
    const char* key;
  } cases[] = {{"  swings: 0\n", "noise.swings"},
               {"  swings: 2.5\n", "noise.swings"},
               {"  timing_halfwidth_ms: 60\n", "noise.timing_halfwidth_ms"},
               {"  timing_halfwidth_ms: -1\n", "noise.timing_halfwidth_ms"},
               {"  seed: -3\n", "noise.seed"},
               {"  swing: 10\n", "noise.swing"}};
  for (const auto& c : cases) {
    const std::string text = noiseText(c.section, &line);
    try {
      parseNoiseScenario(text, "noisy.yaml", "");
      ADD_FAILURE() << "accepted: " << c.section;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("noisy.yaml:" + std::to_string(line))) << c.section;
      EXPECT_THAT(e.what(), HasSubstr(std::string("'") + c.key + "'")) << c.section;
    }
  }
  EXPECT_THROW(parseNoiseScenario(nominalText(), "simulate.yaml", ""), InputError);  // task simulate
}

TEST(NoiseScenarioFile, TheThesisExperimentsReadTheirClubsScheduleAndTee) {
  const std::string dir = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/";
  const Scenario a1 = loadNoiseFile(dir + "experiments/timing_noise_A1.yaml");
  const Scenario a2 = loadNoiseFile(dir + "experiments/timing_noise_A2.yaml");
  // Each driver swings its own optimum (thesis Table 5.5).
  EXPECT_EQ(timingsOf(a1.drive.schedule), timingsOf(loadScheduleFile(dir + "schedules/optimised_A1.yaml")));
  EXPECT_EQ(timingsOf(a2.drive.schedule), timingsOf(loadScheduleFile(dir + "schedules/optimised_A2.yaml")));
  EXPECT_NE(timingsOf(a1.drive.schedule), timingsOf(a2.drive.schedule));
  for (const Scenario* s : {&a1, &a2}) {
    EXPECT_EQ(s->noise.swings, 100);  // thesis Sec. 5.2
    EXPECT_DOUBLE_EQ(s->noise.timing_halfwidth_s, 0.006);
    EXPECT_NEAR(s->drive.tee.length_m, 0.1016, 1e-12);
  }
  // Table 4.2: A2 is A1 one inch shorter.
  EXPECT_NEAR(a1.drive.club.length_m - a2.drive.club.length_m, 0.0254, 1e-9);
}

}  // namespace
}  // namespace golfdrive::scenarios
