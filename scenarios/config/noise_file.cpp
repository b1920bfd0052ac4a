// The `noise:` section (noise_file.h).
#include "scenarios/config/noise_file.h"

namespace golfdrive::scenarios {

NoiseOptions readNoiseOptions(const YamlMap& n, NoiseOptions o) {
  o.swings = n.integer("swings", {1, 10000}, o.swings);
  // Thesis Sec. 5.2: ±6 ms "was the largest tested that would ensure all
  // swings still made contact"; 50 ms leaves room to look beyond it.
  o.timing_halfwidth_s = n.number("timing_halfwidth_ms", {0, 50}, o.timing_halfwidth_s * 1e3) / 1e3;
  o.seed = static_cast<std::uint64_t>(n.integer("seed", {0, 2147483647.0}, static_cast<int>(o.seed)));
  o.threads = n.integer("threads", {0, 256}, o.threads);
  n.finish();
  return o;
}

}  // namespace golfdrive::scenarios
