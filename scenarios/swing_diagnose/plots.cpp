// Plots of a swing diagnosis: each channel measured (± SD) against the
// baseline and extended model swings on the normalised clock, and the
// residuals in SD units.
#include <cmath>
#include <filesystem>

#include "core/input_error.h"
#include "core/units.h"
#include "optim/optim.h"
#include "scenarios/io/plot.h"
#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::scenarios {
namespace {

std::vector<double> display(const std::vector<double>& v, bool is_length) {
  std::vector<double> out;
  for (double x : v) out.push_back(is_length ? units::mToMm(x) : units::radToDeg(x));
  return out;
}

}  // namespace

std::vector<std::string> writeSwingDiagnosePlots(const SwingDiagnoseReport& r, const std::string& dir) {
  std::error_code ec;
  if (optim::isRootProcess()) std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--report: cannot create directory '" + dir + "': " + ec.message());
  std::vector<std::string> written;
  PlotPage page;
  page.title = "measured swing (± SD) against the model: " + r.source;
  page.caption = "swing progression: address 0 %, top 75 %, impact 100 %; signs of golfer/joints.cpp";
  const std::size_t n = r.channels.size();
  const std::size_t cols = n <= 4 ? 2 : 3, rows = (n + cols - 1) / cols;
  page.height_px = int(300 * rows + 100);
  for (std::size_t k = 0; k < n; ++k) {
    const NormalisedChannel& m = *r.measured.channel(r.channels[k]);
    Plot p;
    p.title = m.name;
    p.x_label = "swing %";
    p.y_label = m.is_length ? "mm" : "deg";
    const auto mv = display(m.value, m.is_length);
    if (!m.sd.empty()) {
      const auto sd = display(m.sd, m.is_length);
      std::vector<double> lo, hi;
      for (std::size_t i = 0; i < mv.size(); ++i) lo.push_back(mv[i] - sd[i]), hi.push_back(mv[i] + sd[i]);
      p.addDashedLine("measured ± SD", r.measured.percent, lo);
      p.addDashedLine("", r.measured.percent, hi);
    }
    p.addLine("measured", r.measured.percent, mv, {0, 0, 0});
    if (const auto* b = r.baseline().swing.channel(m.name))
      p.addLine(r.baseline().name, r.measured.percent, display(b->value, b->is_length), {31, 119, 180});
    if (r.cause != "none")
      if (const auto* e = r.extended.swing.channel(m.name))
        p.addLine(r.extended.name, r.measured.percent, display(e->value, e->is_length), {214, 39, 40});
    const double w = 1.0 / double(cols), h = 0.9 / double(rows);
    page.panels.push_back({p, double(k % cols) * w, 0.06 + double(k / cols) * h, w, h});
  }
  const std::string path = (std::filesystem::path(dir) / "channels.png").string();
  page.write(path);
  written.push_back(path);

  Plot res;
  res.title = "measured - model in SD units (" + r.baseline().name + " solid, " + r.extended.name + " dashed)";
  res.x_label = "swing %";
  res.y_label = "SD units";
  const std::array<std::array<std::uint8_t, 3>, 6> colours{{{31, 119, 180}, {214, 39, 40}, {44, 160, 44},
                                                            {148, 103, 189}, {255, 127, 14}, {140, 86, 75}}};
  for (std::size_t k = 0; k < n; ++k) {
    const NormalisedChannel& m = *r.measured.channel(r.channels[k]);
    const double sd = r.noise_sd.at(m.name);
    auto z = [&](const SwingModelScore& s) {
      std::vector<double> out;
      const NormalisedChannel* c = s.swing.channel(m.name);
      for (std::size_t i = 0; i < m.value.size(); ++i) {
        const double scale = !m.sd.empty() && std::isfinite(m.sd[i]) ? std::max(m.sd[i], 1e-9) : sd;
        out.push_back(c ? (m.value[i] - c->value[i]) / scale : NAN);
      }
      return out;
    };
    res.addLine(m.name, r.measured.percent, z(r.baseline()), colours[k % colours.size()]);
    if (r.cause != "none") res.addDashedLine("", r.measured.percent, z(r.extended), colours[k % colours.size()]);
  }
  const std::string rpath = (std::filesystem::path(dir) / "residuals.png").string();
  res.write(rpath);
  written.push_back(rpath);
  return written;
}

}  // namespace golfdrive::scenarios
