// What a run leaves behind: an output folder as one set of files, JSON
// that never fails on a file name or hides a NaN as null, and a replay
// reader that a corrupt count cannot make allocate hundreds of megabytes.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "../common/cli_test_util.h"
#include "../common/input_error_of.h"
#include "scenarios/io/output_folder.h"
#include "scenarios/io/results_io.h"
#include "scenarios/replay/replay.h"

namespace golfdrive {
namespace {

namespace fs = std::filesystem;
using scenarios::OutputFolder;
using testing_util::inputErrorOf;
using testing_util::readText;
using testing_util::scratchDir;
using testing_util::writeText;

TEST(OutputFolderSet, ARunRemovesTheEarlierRunsFilesAndOnlyThose) {
  const std::string dir = scratchDir("output_folder");
  writeText(dir + "/notes.txt", "the user's own file");
  {
    OutputFolder first(dir, "run");
    first.write("results.json", "{}");
    first.write("flight.csv", "t\n");
    EXPECT_TRUE(fs::exists(dir + "/INCOMPLETE"));  // until finish()
    first.finish();
  }
  EXPECT_FALSE(fs::exists(dir + "/INCOMPLETE"));
  OutputFolder second(dir, "run");
  EXPECT_FALSE(fs::exists(dir + "/flight.csv"));  // gone before the new run writes
  EXPECT_FALSE(fs::exists(dir + "/results.json"));
  EXPECT_TRUE(fs::exists(dir + "/notes.txt"));     // never listed, never touched
  EXPECT_TRUE(fs::exists(dir + "/INCOMPLETE"));     // a run killed now says so
}

TEST(OutputFolderSet, AnEditedFileListCannotReachOutsideTheFolder) {
  const std::string dir = scratchDir("output_folder_escape");
  const std::string outside = scratchDir("output_folder_outside") + "/keep.txt";
  writeText(outside, "x");
  fs::create_directories(dir + "/run");
  writeText(dir + "/run/.golfdrive_files", "../../golfdrive_test_output_folder_outside/keep.txt\n" + outside + "\n");
  OutputFolder folder(dir + "/run", "run");
  EXPECT_TRUE(fs::exists(outside));
}

TEST(ResultsJson, ANameThatIsNotUtf8IsWrittenReplaced) {
  nlohmann::json j;
  j["file"] = std::string("out_\xe9/results.json");
  const std::string text = scenarios::jsonText(j);  // threw type_error 316 after the work was done
  EXPECT_NE(text.find("\xef\xbf\xbd"), std::string::npos) << text;  // U+FFFD
  EXPECT_NO_THROW(nlohmann::json::parse(text));
}

TEST(ResultsJson, ANonFiniteNumberIsABugNotANull) {
  nlohmann::json j;
  j["flight"]["carry_yd"] = std::nan("");
  try {
    scenarios::jsonText(j);
    FAIL() << "a NaN was written";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("flight.carry_yd"), std::string::npos) << e.what();
  }
}

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// 41 bytes (uncompressed; the reader takes both): a header that promises a
// million frames, one of which promises a million shapes, then nothing.
TEST(ReplayReader, ACorruptCountFailsWithoutAllocatingForIt) {
  const std::string path = scratchDir("replay_counts") + "/tiny.gdr";
  {
    std::ofstream f(path, std::ios::binary);
    const std::uint32_t version = 1, frames = 1'000'000, shapes = 1'000'000;
    const double t = 0.0;
    f.write("GDREPLAY", 8);
    f.write(reinterpret_cast<const char*>(&version), 4);
    f.write(reinterpret_cast<const char*>(&t), 8);
    f.write(reinterpret_cast<const char*>(&frames), 4);
    f.write(reinterpret_cast<const char*>(&t), 8);
    f.write(reinterpret_cast<const char*>(&shapes), 4);
  }
  const long before_kb = peakRssKb();
  const std::string e = inputErrorOf([&] { scenarios::readReplay(path); });
  EXPECT_NE(e.find("tiny.gdr"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_LT(peakRssKb() - before_kb, 20'000);  // it took about 270 MB before
}

// A replay whose one cylinder has a negative radius: Simbody's decoration
// asserts a positive one, so drawing it aborted the process (exit 134).
TEST(ReplayReader, AShapeWithANegativeSizeIsRefused) {
  const std::string path = scratchDir("replay_sizes") + "/negative.gdr";
  {
    std::ofstream f(path, std::ios::binary);
    const auto put = [&](const auto& v) { f.write(reinterpret_cast<const char*>(&v), sizeof v); };
    f.write("GDREPLAY", 8);
    put(std::uint32_t{1});
    put(0.0);
    put(std::uint32_t{1});  // frames
    put(0.0);
    put(std::uint32_t{1});  // shapes
    const std::uint8_t cylinder = 3, surface = 2, grey = 128, opaque = 255;
    for (std::uint8_t b : {cylinder, surface, grey, grey, grey, opaque}) put(b);
    put(1.0f);  // line width
    const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    for (float v : identity) put(v);
    for (int k = 0; k < 3; ++k) put(1.0f);  // scale
    put(-3e38f);  // radius
    put(0.5f);    // half height
  }
  const std::string e = inputErrorOf([&] { scenarios::readReplay(path); });
  EXPECT_NE(e.find("negative.gdr"), std::string::npos) << e;
  EXPECT_NE(e.find("not positive"), std::string::npos) << e;
}

}  // namespace
}  // namespace golfdrive
