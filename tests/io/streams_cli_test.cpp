// "-" for standard input and output where a CSV, JSON or scenario is read
// or written, and outputs that are not regular files: a device is written
// as it is, a symbolic link stays a link (its target is replaced).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "../common/cli_test_util.h"

namespace golfdrive {
namespace {

namespace fs = std::filesystem;
using testing_util::readText;
using testing_util::scratchDir;
using testing_util::writeText;

// Standard output of a shell command line that starts with golfdrive's
// arguments (standard error dropped), and its exit code.
std::pair<int, std::string> stdoutOf(const std::string& args) {
  FILE* pipe = popen((std::string(GOLFDRIVE_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

const char* kShots =
    "ball_speed_mph,launch_angle_deg,launch_direction_deg,backspin_rpm,sidespin_rpm\n"
    "150,12,0,2500,0\n160,11,1,2300,-200\n";

TEST(Streams, FlightReadsAndWritesTheStandardStreams) {
  const std::string dir = scratchDir("streams_flight");
  writeText(dir + "/in.csv", kShots);
  const auto [code, out] = stdoutOf("flight --csv - --out - < " + dir + "/in.csv");
  ASSERT_EQ(code, 0);
  EXPECT_EQ(out.substr(0, out.find('\n')).find("ball_speed_mph"), 0u) << out;
  EXPECT_NE(out.find("sim_carry_yd"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 3);
  // The same bytes as through a file, and through a device (no rename).
  ASSERT_EQ(stdoutOf("flight --csv " + dir + "/in.csv --out " + dir + "/file.csv").first, 0);
  EXPECT_EQ(readText(dir + "/file.csv"), out);
  EXPECT_EQ(stdoutOf("flight --csv " + dir + "/in.csv --out /dev/stdout").second, out);
}

TEST(Streams, ASymbolicLinkOutputStaysALink) {
  const std::string dir = scratchDir("streams_link");
  writeText(dir + "/in.csv", kShots);
  writeText(dir + "/target.csv", "old\n");
  fs::create_symlink("target.csv", dir + "/link.csv");
  ASSERT_EQ(stdoutOf("flight --csv " + dir + "/in.csv --out " + dir + "/link.csv").first, 0);
  EXPECT_TRUE(fs::is_symlink(dir + "/link.csv"));  // renaming over it made it a file
  EXPECT_NE(readText(dir + "/target.csv").find("sim_carry_yd"), std::string::npos);
}

TEST(Streams, DiagnoseWritesItsJsonToStandardOutput) {
  const std::string dir = scratchDir("streams_diagnose");
  std::string csv = "ball_speed_mph,launch_angle_deg,launch_direction_deg,backspin_rpm,sidespin_rpm,carry_yd\n";
  for (int i = 0; i < 40; ++i)
    csv += std::to_string(140 + i) + "," + std::to_string(10 + i % 5) + ",0," + std::to_string(2200 + 20 * i) +
           ",0," + std::to_string(230 + 2 * i) + "\n";
  writeText(dir + "/shots.csv", csv);
  const auto [code, out] = stdoutOf("diagnose - --json - < " + dir + "/shots.csv");
  ASSERT_EQ(code, 0) << out;
  const auto j = nlohmann::json::parse(out);  // the report went to standard error
  EXPECT_TRUE(j.contains("cause"));
}

TEST(Streams, RunReadsAScenarioFromStandardInput) {
  const std::string dir = scratchDir("streams_run");
  const std::string scenario = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_launch.yaml";
  ASSERT_EQ(stdoutOf("run - --out " + dir + "/out < " + scenario).first, 0);
  const auto j = nlohmann::json::parse(readText(dir + "/out/results.json"));
  EXPECT_GT(j["carry_yd"].get<double>(), 250.0);
  EXPECT_EQ(j["scenario"]["file"], "standard input");
}

}  // namespace
}  // namespace golfdrive

namespace golfdrive {
namespace {

// A pipe that nobody reads: writing it would block for ever. Refused at
// once by name (a fuzz case timed out on it).
TEST(Streams, APipeWithoutAReaderIsRefusedNotWaitedOn) {
  const std::string dir = testing_util::scratchDir("streams_fifo");
  testing_util::writeText(dir + "/in.csv", kShots);
  ASSERT_EQ(mkfifo((dir + "/pipe").c_str(), 0600), 0);
  const auto r = testing_util::runGolfdrive("flight --csv " + dir + "/in.csv --out " + dir + "/pipe");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no process is reading this pipe"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace golfdrive
