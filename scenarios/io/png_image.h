#pragma once
/// @file
/// 8-bit RGB images and their PNG files (libpng): the one PNG writer for
/// plots and replay frames.

#include <cstdint>
#include <string>
#include <vector>

namespace golfdrive::scenarios {

/// 8-bit RGB pixels, top row first.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

/// Writes an RGB image as PNG; throws InputError when it cannot.
void writePng(const std::string& path, const RgbImage& image);

}  // namespace golfdrive::scenarios
