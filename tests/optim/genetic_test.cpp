// The real-coded genetic algorithm of optim.h: convergence on standard
// functions, bounds, determinism for any thread count, exact resumption.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "optim/optim.h"
#include "../common/optimizer_test_support.h"

using namespace golfdrive::optim;

namespace {

double sphere(const std::vector<double>& x, int) {
  double s = 0;
  for (double xi : x) s += (xi - 0.3) * (xi - 0.3);
  return s;
}

// Rastrigin: many local minima (a grid of them 1 apart); the global one is
// f = 0 at the origin.
double rastrigin(const std::vector<double>& x, int) {
  double s = 10.0 * double(x.size());
  for (double xi : x) s += xi * xi - 10.0 * std::cos(2 * M_PI * xi);
  return s;
}

using test_support::cube;

std::string scratch(const std::string& name) {
  return test_support::freshCheckpointPath("golfdrive_genetic_test", name);
}

}  // namespace

// A 6-D sphere from a far start: the GA must close in on the minimum. BLX-α
// with a shrinking mutation converges geometrically but slowly; 1e-3 in f
// (about 0.013 per coordinate) within 6000 evaluations is the check.
TEST(Genetic, ConvergesOnASphere) {
  GeneticOptions o;
  o.max_evaluations = 6000;
  o.stall_generations = 1000;
  const auto r = minimizeGenetic(sphere, std::vector<double>(6, -4.0), cube(6, -5, 5), o);
  EXPECT_LT(r.f_best, 1e-3);
  EXPECT_LE(r.evaluations, 6000);
}

// Rastrigin in 4-D: a local search from x0 = 3.1 stays in the local minimum
// near 3 (f ≈ 9 per coordinate); the population must find the global basin.
TEST(Genetic, EscapesLocalMinimaOnRastrigin) {
  GeneticOptions o;
  o.max_evaluations = 8000;
  o.population = 60;
  o.stall_generations = 1000;
  const auto r = minimizeGenetic(rastrigin, std::vector<double>(4, 3.1), cube(4, -5.12, 5.12), o);
  EXPECT_LT(r.f_best, 1.0);  // below the nearest local minimum (≈ 1 at one coordinate off by 1)
}

TEST(Genetic, StaysInsideTheBox) {
  auto outside = [](const std::vector<double>& x, int) {
    double s = 0;
    for (double xi : x) s += (xi - 5.0) * (xi - 5.0);
    return s;
  };
  GeneticOptions o;
  o.max_evaluations = 2000;
  const auto r = minimizeGenetic(outside, std::vector<double>(3, 0.0), cube(3, -1, 2), o);
  for (const auto& e : r.history)
    for (double xi : e.x) {
      ASSERT_GE(xi, -1.0);
      ASSERT_LE(xi, 2.0);
    }
  for (double xi : r.x_best) EXPECT_NEAR(xi, 2.0, 0.05);
}

TEST(Genetic, SameSeedSameAnswerForAnyThreadCount) {
  GeneticOptions o;
  o.max_evaluations = 600;
  o.seed = 42;
  const auto a = minimizeGenetic(rastrigin, std::vector<double>(5, 1.0), cube(5, -5, 5), o);
  o.threads = 3;
  const auto b = minimizeGenetic(rastrigin, std::vector<double>(5, 1.0), cube(5, -5, 5), o);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].x, b.history[k].x);
    EXPECT_EQ(a.history[k].f, b.history[k].f);
  }
  o.seed = 43;
  const auto c = minimizeGenetic(rastrigin, std::vector<double>(5, 1.0), cube(5, -5, 5), o);
  EXPECT_NE(a.history.back().x, c.history.back().x);  // the seed matters
}

// A run killed in the middle of a generation resumes from the checkpoint and
// the journal: the evaluations done before the kill are not repeated, and
// the answer equals the uninterrupted run's.
TEST(Genetic, ResumesAKilledRunWithoutRepeatingEvaluations) {
  GeneticOptions o;
  o.max_evaluations = 400;
  o.population = 20;
  o.seed = 5;
  const auto full = minimizeGenetic(sphere, std::vector<double>(3, 2.0), cube(3, -5, 5), o);

  o.checkpoint_path = scratch("ga.json");
  int calls = 0;
  const int kill_at = 137;  // inside generation 7 (20 + 19·6 = 134 done before it)
  auto dying = [&](const std::vector<double>& x, int w) {
    if (++calls == kill_at) throw std::runtime_error("killed");
    return sphere(x, w);
  };
  EXPECT_THROW(minimizeGenetic(dying, std::vector<double>(3, 2.0), cube(3, -5, 5), o), std::runtime_error);
  int resumed_calls = 0;
  auto counting = [&](const std::vector<double>& x, int w) {
    ++resumed_calls;
    return sphere(x, w);
  };
  o.resume = true;
  const auto resumed = minimizeGenetic(counting, std::vector<double>(3, 2.0), cube(3, -5, 5), o);
  EXPECT_EQ(resumed.f_best, full.f_best);
  EXPECT_EQ(resumed.x_best, full.x_best);
  EXPECT_EQ(resumed.evaluations, full.evaluations);
  EXPECT_EQ(resumed_calls + (kill_at - 1), full.evaluations);  // nothing evaluated twice
}
