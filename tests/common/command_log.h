#pragma once
// Shared by the command-line tests that keep each run's output in a log
// file: a fresh per-process scratch folder, one `golfdrive <command> ...`
// run with its output captured, and reading a file whole.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace golfdrive::test_support {

/// <tmp>/golfdrive_<prefix>_<name>_<pid>, emptied.
inline std::filesystem::path freshTempDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("golfdrive_" + prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// Runs `golfdrive <command> <args>` with stdout and stderr into `log`;
/// returns the exit code (-1 if it did not exit normally).
inline int runCommandToLog(const std::string& command, const std::string& args,
                           const std::filesystem::path& log) {
  const std::string cmd =
      std::string(GOLFDRIVE_BINARY) + " " + command + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string slurpFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace golfdrive::test_support
