#pragma once
/// @file
/// A small PNG plotting helper: scatter and line series on linear axes with
/// tick labels, axis labels, a title and a legend, drawn with a built-in
/// 5×7 bitmap font (ASCII; lower case is drawn as upper case). No
/// dependency beyond libpng.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace golfdrive::scenarios {

struct PlotSeries {
  enum class Style { Points, Line };
  std::string label;              ///< legend text; empty: not in the legend
  std::vector<double> x, y;       ///< same length; non-finite points are skipped
  Style style = Style::Points;
  std::array<std::uint8_t, 3> rgb{31, 119, 180};
};

struct Plot {
  std::string title, x_label, y_label;
  int width_px = 800, height_px = 560;
  std::vector<PlotSeries> series;

  void addPoints(std::string label, std::vector<double> x, std::vector<double> y,
                 std::array<std::uint8_t, 3> rgb = {31, 119, 180});
  void addLine(std::string label, std::vector<double> x, std::vector<double> y,
               std::array<std::uint8_t, 3> rgb = {214, 39, 40});
  /// Renders and writes an 8-bit RGB PNG; throws InputError when the file
  /// cannot be written or the plot has no finite point.
  void writePng(const std::string& path) const;
};

}  // namespace golfdrive::scenarios
