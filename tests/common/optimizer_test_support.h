#pragma once
// Shared by the optimiser tests: a box of equal bounds, and a checkpoint
// path whose file and journal are removed before the test uses it.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "optim/optim.h"

namespace golfdrive::optim::test_support {

inline Box cube(int n, double lo, double hi) {
  return {std::vector<double>(n, lo), std::vector<double>(n, hi)};
}

/// <tmp>/<folder>/<name>, with no checkpoint or ".evaluations" journal left.
inline std::string freshCheckpointPath(const std::string& folder, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::remove(path.c_str());
  std::remove((path + ".evaluations").c_str());
  return path;
}

}  // namespace golfdrive::optim::test_support
