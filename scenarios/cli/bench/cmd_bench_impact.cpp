// golfdrive bench impact: clubhead–ball impacts per second on one thread.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <random>
#include <vector>

#include "core/units.h"
#include "impact/impact.h"
#include "scenarios/cli/commands.h"

namespace golfdrive::cli {
namespace {

// A pool of varied impact-event inputs (speed, attack, path, face, loft,
// strike over the face, head spin), prepared before timing and cycled
// through: the figure is the full impact() call -- parameter checks,
// contact on the torus, the 3×3 solve and the launch conditions -- as the
// full drive's impact event calls it, not memory traffic over millions of
// stored inputs.
constexpr int kPoolSize = 4096;

std::vector<impact::ImpactInput> variedImpacts(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> speed(70, 125), angle(-5, 5), loft(7, 15), u(-0.7, 0.7),
      w(-30, 30);
  std::vector<impact::ImpactInput> inputs(static_cast<size_t>(count));
  for (auto& in : inputs) {
    impact::Delivery d;
    d.clubhead_speed_mps = units::mphToMps(speed(rng));
    d.attack_angle_rad = units::degToRad(angle(rng));
    d.path_rad = units::degToRad(angle(rng));
    d.face_angle_rad = units::degToRad(angle(rng));
    d.dynamic_loft_rad = units::degToRad(loft(rng));
    d.toe_m = u(rng) * in.head.face_half_width_m;
    d.up_m = u(rng) * in.head.face_half_height_m;
    d.w_GH_InG = {w(rng), w(rng), w(rng)};
    impact::stateFromDelivery(d, in.head, in.ball, in.head_state, in.p_GBallCentre);
  }
  return inputs;
}

void benchImpact(int count, unsigned seed, const std::string& model_name) {
  const auto inputs = variedImpacts(std::min(count, kPoolSize), seed);
  const impact::ImpactModel model = impact::impactModel(model_name);
  double speed_sum = 0.0;
  int sliding = 0;
  // Wall time is the figure; CPU time is shown too because on a shared
  // machine the two differ when other jobs take the core.
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    const impact::ImpactResult r = impact::impact(inputs[static_cast<size_t>(i % kPoolSize)], model);
    speed_sum += r.launch.ball_speed_mps;
    sliding += r.sliding;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  std::printf("bench impact (%s): %d varied impacts on 1 thread in %.3f s: %.0f impacts/s "
              "(%.3f us/impact; CPU %.3f s, %.0f impacts per CPU-second; mean ball speed "
              "%.1f mph, %d sliding)\n",
              model_name.c_str(), count, wall, count / wall, 1e6 * wall / count, cpu,
              count / std::max(cpu, 1e-9), units::mpsToMph(speed_sum / count), sliding);
}

void addImpactBench(CLI::App& bench, int& exit_code) {
  auto* cmd = bench.add_subcommand("impact", "clubhead-ball impacts per second, 1 thread");
  auto count = std::make_shared<int>(2000000);
  auto seed = std::make_shared<unsigned>(1);
  auto model = std::make_shared<std::string>(impact::kDefaultImpactModel);
  cmd->add_option("--impacts", *count, "number of impacts")->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--seed", *seed, "seed of the varied deliveries")->capture_default_str();
  cmd->add_option("--model", *model, "impact model")
      ->check(CLI::IsMember(impact::impactModelNames()))->capture_default_str();
  cmd->callback([count, seed, model, &exit_code] {
    benchImpact(*count, *seed, *model);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_BENCH(20, addImpactBench);

}  // namespace golfdrive::cli
