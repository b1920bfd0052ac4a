// Rasteriser behind scenarios/io/plot.h: an RGB canvas, Bresenham lines, a 5×7
// font, "nice" tick steps (1, 2, 5 × 10^k) and libpng output.
#include "scenarios/io/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/input_error.h"
#include "scenarios/io/png_image.h"

namespace golfdrive::scenarios {
namespace {

using Rgb = std::array<std::uint8_t, 3>;

// Columns of each glyph, bit 0 = top row (the classic HD44780-style 5×7 set).
struct Glyph {
  char c;
  std::uint8_t col[5];
};
constexpr Glyph kFont[] = {
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00}}, {'!', {0x00, 0x00, 0x5F, 0x00, 0x00}},
    {'#', {0x14, 0x7F, 0x14, 0x7F, 0x14}}, {'%', {0x23, 0x13, 0x08, 0x64, 0x62}},
    {'\'', {0x00, 0x05, 0x03, 0x00, 0x00}}, {'(', {0x00, 0x1C, 0x22, 0x41, 0x00}},
    {')', {0x00, 0x41, 0x22, 0x1C, 0x00}}, {'*', {0x14, 0x08, 0x3E, 0x08, 0x14}},
    {'+', {0x08, 0x08, 0x3E, 0x08, 0x08}}, {',', {0x00, 0x50, 0x30, 0x00, 0x00}},
    {'-', {0x08, 0x08, 0x08, 0x08, 0x08}}, {'.', {0x00, 0x60, 0x60, 0x00, 0x00}},
    {'/', {0x20, 0x10, 0x08, 0x04, 0x02}}, {'0', {0x3E, 0x51, 0x49, 0x45, 0x3E}},
    {'1', {0x00, 0x42, 0x7F, 0x40, 0x00}}, {'2', {0x42, 0x61, 0x51, 0x49, 0x46}},
    {'3', {0x21, 0x41, 0x45, 0x4B, 0x31}}, {'4', {0x18, 0x14, 0x12, 0x7F, 0x10}},
    {'5', {0x27, 0x45, 0x45, 0x45, 0x39}}, {'6', {0x3C, 0x4A, 0x49, 0x49, 0x30}},
    {'7', {0x01, 0x71, 0x09, 0x05, 0x03}}, {'8', {0x36, 0x49, 0x49, 0x49, 0x36}},
    {'9', {0x06, 0x49, 0x49, 0x29, 0x1E}}, {':', {0x00, 0x36, 0x36, 0x00, 0x00}},
    {'<', {0x08, 0x14, 0x22, 0x41, 0x00}}, {'=', {0x14, 0x14, 0x14, 0x14, 0x14}},
    {'>', {0x00, 0x41, 0x22, 0x14, 0x08}}, {'?', {0x02, 0x01, 0x51, 0x09, 0x06}},
    {'A', {0x7E, 0x11, 0x11, 0x11, 0x7E}}, {'B', {0x7F, 0x49, 0x49, 0x49, 0x36}},
    {'C', {0x3E, 0x41, 0x41, 0x41, 0x22}}, {'D', {0x7F, 0x41, 0x41, 0x22, 0x1C}},
    {'E', {0x7F, 0x49, 0x49, 0x49, 0x41}}, {'F', {0x7F, 0x09, 0x09, 0x09, 0x01}},
    {'G', {0x3E, 0x41, 0x49, 0x49, 0x7A}}, {'H', {0x7F, 0x08, 0x08, 0x08, 0x7F}},
    {'I', {0x00, 0x41, 0x7F, 0x41, 0x00}}, {'J', {0x20, 0x40, 0x41, 0x3F, 0x01}},
    {'K', {0x7F, 0x08, 0x14, 0x22, 0x41}}, {'L', {0x7F, 0x40, 0x40, 0x40, 0x40}},
    {'M', {0x7F, 0x02, 0x0C, 0x02, 0x7F}}, {'N', {0x7F, 0x04, 0x08, 0x10, 0x7F}},
    {'O', {0x3E, 0x41, 0x41, 0x41, 0x3E}}, {'P', {0x7F, 0x09, 0x09, 0x09, 0x06}},
    {'Q', {0x3E, 0x41, 0x51, 0x21, 0x5E}}, {'R', {0x7F, 0x09, 0x19, 0x29, 0x46}},
    {'S', {0x46, 0x49, 0x49, 0x49, 0x31}}, {'T', {0x01, 0x01, 0x7F, 0x01, 0x01}},
    {'U', {0x3F, 0x40, 0x40, 0x40, 0x3F}}, {'V', {0x1F, 0x20, 0x40, 0x20, 0x1F}},
    {'W', {0x3F, 0x40, 0x38, 0x40, 0x3F}}, {'X', {0x63, 0x14, 0x08, 0x14, 0x63}},
    {'Y', {0x07, 0x08, 0x70, 0x08, 0x07}}, {'Z', {0x61, 0x51, 0x49, 0x45, 0x43}},
    {'[', {0x00, 0x7F, 0x41, 0x41, 0x00}}, {']', {0x00, 0x41, 0x41, 0x7F, 0x00}},
    {'^', {0x04, 0x02, 0x01, 0x02, 0x04}}, {'_', {0x40, 0x40, 0x40, 0x40, 0x40}},
};
constexpr int kGlyphW = 5, kGlyphH = 7, kAdvance = 6;

const Glyph* glyphFor(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  for (const auto& g : kFont)
    if (g.c == c) return &g;
  return &kFont[27];   // '?'
}

class Canvas {
public:
  Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<size_t>(w * h * 3), 255) {}
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    auto* p = &px_[static_cast<size_t>((y * w_ + x) * 3)];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  void line(int x0, int y0, int x1, int y1, Rgb c, int thick = 1) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (;;) {
      for (int t = 0; t < thick; ++t) set(x0 + (dy == 0 ? 0 : t), y0 + (dy == 0 ? t : 0), c);
      if (x0 == x1 && y0 == y1) break;
      const int e2 = 2 * err;
      if (e2 >= dy) err += dy, x0 += sx;
      if (e2 <= dx) err += dx, y0 += sy;
    }
  }
  void fill(int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, c);
  }
  // Text at scale s; vertical text reads bottom to top, (x, y) its bottom-left.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 2, bool vertical = false) {
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Glyph* g = glyphFor(s[k]);
      for (int col = 0; col < kGlyphW; ++col)
        for (int row = 0; row < kGlyphH; ++row) {
          if (!((g->col[col] >> row) & 1)) continue;
          const int u = static_cast<int>(k) * kAdvance * scale + col * scale, v = row * scale;
          for (int a = 0; a < scale; ++a)
            for (int b = 0; b < scale; ++b)
              vertical ? set(x + v + b, y - u - a, c) : set(x + u + a, y + v + b, c);
        }
    }
  }
  static int textWidth(const std::string& s, int scale = 2) {
    return s.empty() ? 0 : (static_cast<int>(s.size()) * kAdvance - 1) * scale;
  }
  const std::vector<std::uint8_t>& pixels() const { return px_; }
  int width() const { return w_; }
  int height() const { return h_; }

private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

struct Axis {
  double lo, hi;
  double step;
};

// Range padded by 5 % and a 1-2-5 tick step giving about 6 ticks.
Axis niceAxis(double lo, double hi) {
  if (hi <= lo) {
    const double pad = std::max(1.0, std::fabs(lo)) * 0.5;
    lo -= pad, hi += pad;
  }
  const double pad = 0.05 * (hi - lo);
  lo -= pad, hi += pad;
  const double raw = (hi - lo) / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
  return {lo, hi, step};
}

std::string tickLabel(double v, double step) {
  char buf[32];
  if (std::fabs(v) < 1e-9 * step) v = 0.0;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(v) >= 1e5 || (std::fabs(v) > 0 && std::fabs(v) < 1e-3))
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

void Plot::addPoints(std::string label, std::vector<double> x, std::vector<double> y, std::array<std::uint8_t, 3> rgb) {
  series.push_back({std::move(label), std::move(x), std::move(y), PlotSeries::Style::Points, rgb});
}
void Plot::addLine(std::string label, std::vector<double> x, std::vector<double> y, std::array<std::uint8_t, 3> rgb) {
  series.push_back({std::move(label), std::move(x), std::move(y), PlotSeries::Style::Line, rgb});
}

void Plot::writePng(const std::string& path) const {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const auto& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x_lo = std::min(x_lo, s.x[i]), x_hi = std::max(x_hi, s.x[i]);
        y_lo = std::min(y_lo, s.y[i]), y_hi = std::max(y_hi, s.y[i]);
      }
  if (!std::isfinite(x_lo)) throw InputError("plot '" + title + "': no finite point to draw");
  const Axis ax = niceAxis(x_lo, x_hi), ay = niceAxis(y_lo, y_hi);
  Canvas c(std::max(200, width_px), std::max(150, height_px));
  const int left = 90, right = c.width() - 20, top = 44, bottom = c.height() - 62;
  auto X = [&](double v) { return left + static_cast<int>(std::lround((v - ax.lo) / (ax.hi - ax.lo) * (right - left))); };
  auto Y = [&](double v) { return bottom - static_cast<int>(std::lround((v - ay.lo) / (ay.hi - ay.lo) * (bottom - top))); };
  const Rgb black{0, 0, 0}, grid{225, 225, 225};
  for (double t = std::ceil(ax.lo / ax.step) * ax.step; t <= ax.hi; t += ax.step) {
    c.line(X(t), top, X(t), bottom, grid);
    c.line(X(t), bottom, X(t), bottom + 5, black);
    const std::string s = tickLabel(t, ax.step);
    c.text(X(t) - Canvas::textWidth(s) / 2, bottom + 9, s, black);
  }
  for (double t = std::ceil(ay.lo / ay.step) * ay.step; t <= ay.hi; t += ay.step) {
    c.line(left, Y(t), right, Y(t), grid);
    c.line(left - 5, Y(t), left, Y(t), black);
    const std::string s = tickLabel(t, ay.step);
    c.text(left - 8 - Canvas::textWidth(s), Y(t) - kGlyphH, s, black);
  }
  if (ay.lo < 0.0 && ay.hi > 0.0) c.line(left, Y(0.0), right, Y(0.0), {150, 150, 150});
  for (const auto& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    bool have_prev = false;
    int px = 0, py = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        have_prev = false;
        continue;
      }
      const int x = X(s.x[i]), y = Y(s.y[i]);
      if (s.style == PlotSeries::Style::Points) {
        c.fill(x - 1, y - 1, x + 1, y + 1, s.rgb);
      } else {
        if (have_prev) c.line(px, py, x, y, s.rgb, 2);
        px = x, py = y, have_prev = true;
      }
    }
  }
  c.line(left, top, right, top, black), c.line(left, bottom, right, bottom, black);
  c.line(left, top, left, bottom, black), c.line(right, top, right, bottom, black);
  c.text((c.width() - Canvas::textWidth(title)) / 2, 12, title, black);
  c.text((left + right - Canvas::textWidth(x_label)) / 2, c.height() - 26, x_label, black);
  c.text(14, (top + bottom + Canvas::textWidth(y_label)) / 2, y_label, black, 2, true);
  int legend_y = top + 8;
  for (const auto& s : series) {
    if (s.label.empty()) continue;
    const int x0 = right - 16 - Canvas::textWidth(s.label) - 24;
    c.fill(x0, legend_y + 3, x0 + 14, legend_y + 9, s.rgb);
    c.text(x0 + 22, legend_y, s.label, black);
    legend_y += 20;
  }
  scenarios::writePng(path, RgbImage{c.width(), c.height(), c.pixels()});
}

}  // namespace golfdrive::scenarios
