// Pattern search: convergence on smooth problems, bounds, determinism and
// exact resumption.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "optim/optim.h"

using namespace golfdrive::optim;

namespace {

double quadratic(const std::vector<double>& x, int) {
  // Ill-conditioned (1:100) but separable bowl with its minimum at 0.3.
  double s = 0;
  for (size_t i = 0; i < x.size(); ++i) s += (1.0 + 99.0 * i / std::max<size_t>(1, x.size() - 1)) * std::pow(x[i] - 0.3, 2);
  return s;
}

Box cube(int n, double lo, double hi) { return {std::vector<double>(n, lo), std::vector<double>(n, hi)}; }

}  // namespace

// Compass search converges on a smooth bowl to the mesh tolerance.
TEST(PatternSearch, ConvergesOnIllConditionedBowl) {
  PatternSearchOptions o;
  o.max_evaluations = 20000;
  o.minimum_mesh = 1e-7;
  const auto r = minimizePatternSearch(quadratic, std::vector<double>(6, -0.8), cube(6, -1, 1), o);
  EXPECT_EQ(r.stop_reason, "minimum_mesh");
  for (double xi : r.x_best) EXPECT_NEAR(xi, 0.3, 1e-5);
  EXPECT_LT(r.f_best, 1e-8);
}

// The minimum beyond a bound is found on the bound.
TEST(PatternSearch, StopsOnTheBound) {
  auto beyond = [](const std::vector<double>& x, int) { return std::pow(x[0] - 3.0, 2) + std::pow(x[1], 2); };
  PatternSearchOptions o;
  const auto r = minimizePatternSearch(beyond, {0.0, 0.5}, cube(2, -1, 1), o);
  EXPECT_DOUBLE_EQ(r.x_best[0], 1.0);
  EXPECT_NEAR(r.x_best[1], 0.0, 1e-5);
}

TEST(PatternSearch, ThreadCountDoesNotChangeThePath) {
  PatternSearchOptions o;
  o.max_evaluations = 600;
  const auto one = minimizePatternSearch(quadratic, std::vector<double>(5, 0.9), cube(5, -1, 1), o);
  o.threads = 2;
  const auto two = minimizePatternSearch(quadratic, std::vector<double>(5, 0.9), cube(5, -1, 1), o);
  ASSERT_EQ(one.history.size(), two.history.size());
  for (size_t i = 0; i < one.history.size(); ++i) EXPECT_EQ(one.history[i].f, two.history[i].f);
}

TEST(PatternSearch, ResumesExactly) {
  const auto dir = std::filesystem::temp_directory_path() / "golfdrive_pattern_test";
  std::filesystem::create_directories(dir);
  PatternSearchOptions full;
  full.max_evaluations = 500;
  const auto reference = minimizePatternSearch(quadratic, std::vector<double>(4, 0.9), cube(4, -1, 1), full);
  PatternSearchOptions part = full;
  part.checkpoint_path = (dir / "ps.json").string();
  part.max_evaluations = 120;
  minimizePatternSearch(quadratic, std::vector<double>(4, 0.9), cube(4, -1, 1), part);
  part.max_evaluations = 500;
  part.resume = true;
  const auto resumed = minimizePatternSearch(quadratic, std::vector<double>(4, 0.9), cube(4, -1, 1), part);
  EXPECT_EQ(resumed.evaluations, reference.evaluations);
  EXPECT_EQ(resumed.x_best, reference.x_best);
  EXPECT_EQ(resumed.f_best, reference.f_best);
}

// The cache takes a revisited poll point's value from the history: the
// path (every x and f, in order) is the uncached search's, and f is called
// once per distinct point. On the bowl a contraction followed by an
// expansion revisits points, so the cache must save some calls here.
TEST(PatternSearch, CacheChangesTheCostNotThePath) {
  std::atomic<int> calls{0};
  const WorkerObjective counted = [&calls](const std::vector<double>& x, int w) {
    ++calls;
    return quadratic(x, w);
  };
  PatternSearchOptions o;
  o.max_evaluations = 3000;
  o.threads = 2;
  o.cache = false;
  const auto plain = minimizePatternSearch(counted, std::vector<double>(5, 0.9), cube(5, -1, 1), o);
  const int plain_calls = calls.exchange(0);
  o.cache = true;
  const auto cached = minimizePatternSearch(counted, std::vector<double>(5, 0.9), cube(5, -1, 1), o);
  EXPECT_EQ(plain_calls, plain.evaluations);
  EXPECT_EQ(plain.cached_evaluations, 0);
  ASSERT_EQ(cached.history.size(), plain.history.size());
  for (size_t i = 0; i < plain.history.size(); ++i) {
    EXPECT_EQ(cached.history[i].x, plain.history[i].x);
    EXPECT_EQ(cached.history[i].f, plain.history[i].f);
  }
  EXPECT_EQ(cached.x_best, plain.x_best);
  EXPECT_GT(cached.cached_evaluations, 0);
  EXPECT_EQ(calls.load(), cached.evaluations - cached.cached_evaluations);
  std::set<std::vector<double>> distinct;
  for (const auto& e : cached.history) distinct.insert(e.x);
  EXPECT_EQ(calls.load(), int(distinct.size()));
}

// An objective that stops early may return any value between the bound (the
// poll centre's value) and its true value once it has proved the true value
// is above the bound. Such a point cannot move the search: every point
// visited, and the answer, are those of the exact objective.
TEST(PatternSearch, EarlyStoppedPointsDoNotChangeThePath) {
  std::atomic<int> stopped{0};
  const BoundedObjective early = [&stopped](const std::vector<double>& x, int w, double bound) {
    const double f = quadratic(x, w);
    if (!(f > bound)) return f;
    ++stopped;
    return bound + 0.01 * (f - bound);  // the least it has to say: above the bound
  };
  PatternSearchOptions o;
  o.max_evaluations = 2000;
  o.threads = 2;
  const auto exact = minimizePatternSearch(quadratic, std::vector<double>(5, 0.9), cube(5, -1, 1), o);
  const auto bounded = minimizePatternSearch(early, std::vector<double>(5, 0.9), cube(5, -1, 1), o);
  ASSERT_EQ(bounded.history.size(), exact.history.size());
  int differing = 0;
  for (size_t i = 0; i < exact.history.size(); ++i) {
    EXPECT_EQ(bounded.history[i].x, exact.history[i].x);
    EXPECT_LE(bounded.history[i].f, exact.history[i].f);
    differing += bounded.history[i].f != exact.history[i].f;
  }
  EXPECT_EQ(bounded.x_best, exact.x_best);
  EXPECT_EQ(bounded.f_best, exact.f_best);
  EXPECT_GT(stopped.load(), 0);
  EXPECT_GT(differing, 0);  // the recorded values of the stopped points are not f's
}
