// CMA-ES: convergence on standard test functions, bounds, determinism for
// any thread count, and resumption from a checkpoint without repeating or
// losing an evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "optim/optim.h"
#include "../common/optimizer_test_support.h"

using namespace golfdrive::optim;

namespace {

double rosenbrock(const std::vector<double>& x, int) {
  double s = 0;
  for (size_t i = 0; i + 1 < x.size(); ++i)
    s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return s;
}

using test_support::cube;

std::string scratch(const std::string& name) {
  return test_support::freshCheckpointPath("golfdrive_cmaes_test", name);
}

}  // namespace

// Rosenbrock's valley in 10 dimensions: the global minimum f = 0 at
// x = 1; CMA-ES with default population needs about 6000-7000
// evaluations (Hansen & Ostermeier 2001 report ~6500).
TEST(Cmaes, SolvesRosenbrock10) {
  CmaesOptions o;
  o.max_evaluations = 20000;
  const auto r = minimizeCmaes(rosenbrock, std::vector<double>(10, -1.0), cube(10, -3, 3), o);
  EXPECT_LT(r.f_best, 1e-8);
  for (double xi : r.x_best) EXPECT_NEAR(xi, 1.0, 1e-4);
  EXPECT_LT(r.evaluations, 12000);
  EXPECT_EQ(r.stop_reason, "tolerance_f");
}

// A minimum outside the box: the answer is on the bound, never outside.
TEST(Cmaes, RespectsBounds) {
  auto shifted = [](const std::vector<double>& x, int) {
    double s = 0;
    for (double xi : x) s += (xi - 5.0) * (xi - 5.0);
    return s;
  };
  CmaesOptions o;
  o.max_evaluations = 5000;
  const auto r = minimizeCmaes(shifted, std::vector<double>(4, 0.0), cube(4, -1, 2), o);
  for (double xi : r.x_best) {
    EXPECT_LE(xi, 2.0);
    EXPECT_NEAR(xi, 2.0, 1e-3);
  }
  for (const auto& e : r.history)
    for (double xi : e.x) EXPECT_TRUE(xi >= -1.0 && xi <= 2.0);
}

// The same seed gives the same answer whatever the thread count; another
// seed a different path.
TEST(Cmaes, DeterministicForAnyThreadCount) {
  CmaesOptions o;
  o.max_evaluations = 3000;
  o.seed = 11;
  const auto one = minimizeCmaes(rosenbrock, std::vector<double>(6, 0.0), cube(6, -3, 3), o);
  o.threads = 3;
  const auto three = minimizeCmaes(rosenbrock, std::vector<double>(6, 0.0), cube(6, -3, 3), o);
  ASSERT_EQ(one.history.size(), three.history.size());
  for (size_t i = 0; i < one.history.size(); ++i) EXPECT_EQ(one.history[i].f, three.history[i].f);
  EXPECT_EQ(one.x_best, three.x_best);
  o.seed = 12;
  const auto other = minimizeCmaes(rosenbrock, std::vector<double>(6, 0.0), cube(6, -3, 3), o);
  EXPECT_NE(other.history[0].f, one.history[0].f);
}

// A run stopped after some generations and resumed from its checkpoint
// ends exactly where an uninterrupted run ends.
TEST(Cmaes, ResumesFromCheckpointExactly) {
  const int n = 5;
  CmaesOptions full;
  full.max_evaluations = 1600;
  const auto reference = minimizeCmaes(rosenbrock, std::vector<double>(n, 0.0), cube(n, -3, 3), full);

  CmaesOptions part = full;
  part.checkpoint_path = scratch("resume.json");
  part.max_evaluations = 400;
  minimizeCmaes(rosenbrock, std::vector<double>(n, 0.0), cube(n, -3, 3), part);
  part.max_evaluations = 1600;
  part.resume = true;
  const auto resumed = minimizeCmaes(rosenbrock, std::vector<double>(n, 0.0), cube(n, -3, 3), part);
  EXPECT_EQ(resumed.evaluations, reference.evaluations);
  EXPECT_EQ(resumed.f_best, reference.f_best);
  EXPECT_EQ(resumed.x_best, reference.x_best);
  EXPECT_EQ(resumed.history.size(), reference.history.size());
}

// Runs CMA-ES with a checkpoint, kills it (the objective throws) at call
// `kill_at`, resumes it, and checks that the result equals an uninterrupted
// run and that no finished evaluation was computed twice.
static void expectKilledRunLosesNoEvaluation(int kill_at, int max_evaluations, const std::string& name) {
  const int n = 5;
  CmaesOptions o;
  o.max_evaluations = max_evaluations;
  const auto reference = minimizeCmaes(rosenbrock, std::vector<double>(n, 0.0), cube(n, -3, 3), o);

  o.checkpoint_path = scratch(name);
  int calls = 0;
  auto failing = [&](const std::vector<double>& x, int w) {
    if (++calls == kill_at) throw std::runtime_error("killed");
    return rosenbrock(x, w);
  };
  EXPECT_THROW(minimizeCmaes(failing, std::vector<double>(n, 0.0), cube(n, -3, 3), o), std::runtime_error);
  int resumed_calls = 0;
  auto counting = [&](const std::vector<double>& x, int w) {
    ++resumed_calls;
    return rosenbrock(x, w);
  };
  o.resume = true;
  const auto resumed = minimizeCmaes(counting, std::vector<double>(n, 0.0), cube(n, -3, 3), o);
  EXPECT_EQ(resumed.f_best, reference.f_best);
  EXPECT_EQ(kill_at - 1 + resumed_calls, reference.evaluations);  // nothing evaluated twice
}

// Killed in the middle of a later generation (call 50 of 800).
TEST(Cmaes, KilledMidGenerationLosesNoEvaluation) { expectKilledRunLosesNoEvaluation(50, 800, "killed.json"); }

// Killed in its first generation, before any end-of-generation checkpoint:
// the run's start is a checkpoint of its own, so the journal's evaluations
// are reused (43 of 594 evaluations were repeated without it).
TEST(Cmaes, KilledInTheFirstGenerationLosesNoEvaluation) {
  expectKilledRunLosesNoEvaluation(4, 200, "killed_first.json");
}

// A round whose budget is below one generation evaluates nothing; its best
// value is still +infinity, which JSON cannot hold as a number. The
// checkpoint must read back (it was written as null and failed to load).
TEST(Cmaes, ACheckpointWithoutAnyEvaluationResumes) {
  const int n = 5;
  CmaesOptions o;
  o.max_evaluations = 3;  // below λ = 8
  o.checkpoint_path = scratch("empty.json");
  const auto first = minimizeCmaes(rosenbrock, std::vector<double>(n, 0.0), cube(n, -3, 3), o);
  EXPECT_EQ(first.evaluations, 0);
  EXPECT_TRUE(std::isinf(first.f_best));
  o.resume = true;
  MinimizeResult resumed;
  EXPECT_NO_THROW(resumed = minimizeCmaes(rosenbrock, std::vector<double>(n, 0.0), cube(n, -3, 3), o));
  EXPECT_EQ(resumed.evaluations, 0);
  EXPECT_TRUE(std::isinf(resumed.f_best));
}

// A finished stage's record keeps an infinite best value (no evaluation)
// as such, and everything else exactly.
TEST(StageRecord, RoundTripsNonFiniteValues) {
  MinimizeResult r;
  r.x_best = {0.25, -1.0 / 3.0};
  r.f_best = std::numeric_limits<double>::infinity();
  r.evaluations = 2;
  r.stop_reason = "max_evaluations";
  r.history = {{0, 0, {1.0, 2.0}, std::numeric_limits<double>::infinity()}, {0, 1, {0.1, 0.2}, 3.5}};
  const MinimizeResult back = resultFromJson(resultToJson(r));
  EXPECT_TRUE(std::isinf(back.f_best) && back.f_best > 0);
  EXPECT_EQ(back.x_best, r.x_best);
  EXPECT_TRUE(std::isinf(back.history[0].f));
  EXPECT_EQ(back.history[1].f, 3.5);
  EXPECT_EQ(back.stop_reason, r.stop_reason);
  EXPECT_THROW(resultFromJson("{\"format\": \"other\"}"), std::runtime_error);
}
