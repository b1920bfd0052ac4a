#pragma once
// Reads a PNG back (libpng's simplified API) to check what was written.
#include <png.h>

#include <stdexcept>
#include <string>

#include "scenarios/io/png_image.h"

namespace golfdrive::scenarios {

inline RgbImage readPngForTest(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) throw std::runtime_error(path + ": not a PNG");
  image.format = PNG_FORMAT_RGB;
  RgbImage out{int(image.width), int(image.height), std::vector<std::uint8_t>(PNG_IMAGE_SIZE(image))};
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr))
    throw std::runtime_error(path + ": unreadable PNG");
  return out;
}

// Variance of the 8-bit luminance (Rec. 601 weights) over all pixels.
inline double luminanceVariance(const RgbImage& im) {
  double sum = 0, sum2 = 0;
  const size_t n = size_t(im.width) * im.height;
  for (size_t i = 0; i < n; ++i) {
    const double y = 0.299 * im.rgb[3 * i] + 0.587 * im.rgb[3 * i + 1] + 0.114 * im.rgb[3 * i + 2];
    sum += y, sum2 += y * y;
  }
  return sum2 / n - (sum / n) * (sum / n);
}

}  // namespace golfdrive::scenarios
