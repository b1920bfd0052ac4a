// optim's fitting and model-selection pieces on problems with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "optim/optim.h"

namespace golfdrive {
namespace {

TEST(LeastSquares, RecoversAnExponentialAndItsUncertainty) {
  // y = a exp(b t) + noise σ: the fit must find (a, b) within a few sd, and
  // the reported sd must match the scatter over repeated noise draws.
  const double a = 2.0, b = -0.7, sigma = 0.01;
  std::vector<double> t;
  for (int i = 0; i < 50; ++i) t.push_back(0.1 * i);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, sigma);
  double sum_b = 0.0, sum_b2 = 0.0, reported_sd = 0.0;
  const int repeats = 40;
  for (int k = 0; k < repeats; ++k) {
    std::vector<double> y;
    for (double ti : t) y.push_back(a * std::exp(b * ti) + noise(rng));
    optim::LeastSquaresProblem p;
    p.residuals = [&](const std::vector<double>& x) {
      std::vector<double> r;
      for (std::size_t i = 0; i < t.size(); ++i) r.push_back((y[i] - x[0] * std::exp(x[1] * t[i])) / sigma);
      return r;
    };
    p.start = {1.0, 0.0};
    p.lower = {0.0, -5.0};
    p.upper = {10.0, 5.0};
    const auto fit = optim::levenbergMarquardt(p);
    ASSERT_TRUE(fit.converged);
    EXPECT_NEAR(fit.x[0], a, 0.05);
    EXPECT_NEAR(fit.x[1], b, 0.05);
    sum_b += fit.x[1], sum_b2 += fit.x[1] * fit.x[1];
    reported_sd += std::sqrt(fit.inverse_normal_matrix[3]) / repeats;   // residuals are in units of σ
  }
  const double mean = sum_b / repeats, sd = std::sqrt(sum_b2 / repeats - mean * mean);
  // 40 repeats estimate an sd to about ±11 % (1 sd); allow 35 %.
  EXPECT_NEAR(sd / reported_sd, 1.0, 0.35) << "scatter " << sd << " vs reported " << reported_sd;
}

TEST(LeastSquares, BatchJacobianGivesTheSameFit) {
  // The batch hook only changes how the Jacobian's points are evaluated:
  // the path, the solution and the covariance are bit-identical.
  const std::vector<double> t{0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  const std::vector<double> y{2.1, 1.4, 1.0, 0.72, 0.48, 0.36, 0.24};
  optim::LeastSquaresProblem p;
  p.residuals = [&](const std::vector<double>& x) {
    std::vector<double> r;
    for (std::size_t i = 0; i < t.size(); ++i) r.push_back(y[i] - x[0] * std::exp(x[1] * t[i]));
    return r;
  };
  p.start = {1.0, 0.0};
  p.lower = {0.0, -5.0};
  p.upper = {10.0, 5.0};
  const auto plain = optim::levenbergMarquardt(p);
  int batches = 0;
  p.batch_residuals = [&](const std::vector<std::vector<double>>& points) {
    ++batches;
    std::vector<std::vector<double>> out(points.size());
    optim::parallelFor(points.size(), 2, [&](std::size_t i) { out[i] = p.residuals(points[i]); });
    return out;
  };
  const auto batched = optim::levenbergMarquardt(p);
  EXPECT_GT(batches, 1);
  EXPECT_EQ(plain.x, batched.x);
  EXPECT_EQ(plain.iterations, batched.iterations);
  EXPECT_EQ(plain.evaluations, batched.evaluations);
  EXPECT_EQ(plain.inverse_normal_matrix, batched.inverse_normal_matrix);
}

TEST(ModelSelection, CatalogVerdictNamesTheSignificantBestAndItsRunnerUp) {
  // 20 items; the baseline's loss 10 ± noise. Candidate 0 gains 0.1 (no
  // more than chance), 1 gains 3 and 2 gains 5 on every item with the same
  // small spread: 2 is the cause, 1 the runner-up, distinguishable.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<double> base;
  std::vector<std::vector<double>> cand(3);
  for (int i = 0; i < 20; ++i) {
    base.push_back(10.0 + noise(rng));
    cand[0].push_back(base.back() - 0.1 + noise(rng));
    cand[1].push_back(base.back() - 3.0 + noise(rng));
    cand[2].push_back(base.back() - 5.0 + noise(rng));
  }
  const auto v = optim::catalogVerdict(base, cand, 0.01);
  EXPECT_NEAR(v.critical_z, optim::bonferroniCriticalZ(0.01, 3), 1e-12);
  EXPECT_FALSE(v.significant[0]);
  EXPECT_TRUE(v.significant[1]);
  EXPECT_TRUE(v.significant[2]);
  EXPECT_EQ(v.cause, 2);
  EXPECT_EQ(v.runner_up, 1);
  EXPECT_TRUE(v.distinct_from_runner_up);
  // Nothing gains: no cause, no runner-up.
  const auto none = optim::catalogVerdict(base, {cand[0]}, 0.01);
  EXPECT_EQ(none.cause, -1);
  EXPECT_EQ(none.runner_up, -1);
}

TEST(LeastSquares, StopsAtAnActiveBound) {
  optim::LeastSquaresProblem p;
  p.residuals = [](const std::vector<double>& x) { return std::vector<double>{x[0] - 3.0}; };
  p.start = {0.0};
  p.lower = {-1.0};
  p.upper = {2.0};
  EXPECT_DOUBLE_EQ(optim::levenbergMarquardt(p).x[0], 2.0);
  p.start = {5.0};
  EXPECT_THROW(optim::levenbergMarquardt(p), std::invalid_argument);
}

TEST(ModelSelection, NormalQuantileMatchesTables) {
  EXPECT_NEAR(optim::normalQuantile(0.975), 1.959963984540054, 1e-10);
  EXPECT_NEAR(optim::normalQuantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(optim::normalQuantile(1e-6), -4.753424308822899, 1e-9);
  EXPECT_NEAR(optim::normalQuantile(0.3) + optim::normalQuantile(0.7), 0.0, 1e-12);
  EXPECT_NEAR(optim::bonferroniCriticalZ(0.01, 7), optim::normalQuantile(1.0 - 0.01 / 7.0), 1e-15);
  EXPECT_THROW(optim::normalQuantile(1.0), std::invalid_argument);
}

TEST(ModelSelection, FoldsAreBalancedAndSeeded) {
  const auto f = optim::kFoldAssignment(103, 5, 42);
  std::vector<int> size(5, 0);
  for (int k : f) ++size[static_cast<size_t>(k)];
  for (int s : size) EXPECT_TRUE(s == 20 || s == 21) << s;
  EXPECT_EQ(f, optim::kFoldAssignment(103, 5, 42));
  EXPECT_NE(f, optim::kFoldAssignment(103, 5, 43));
}

TEST(ModelSelection, PairedZAndCriteria) {
  std::vector<double> a, b;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 400; ++i) {
    const double common = 10.0 + n(rng);
    a.push_back(common + 0.3 + 0.1 * n(rng));   // a is worse by 0.3
    b.push_back(common + 0.1 * n(rng));
  }
  // mean difference 0.3, sd √2·0.1: z ≈ 0.3/(0.1414/20) ≈ 42.
  EXPECT_NEAR(optim::pairedZ(a, b), 42.4, 4.0);
  EXPECT_LT(optim::pairedZ(b, a), 0.0);
  // BIC penalises a parameter by ln n, AIC by 2.
  EXPECT_NEAR(optim::bayesianCriterion(100.0, 100, 1) - optim::bayesianCriterion(100.0, 100, 0), std::log(100.0), 1e-12);
  EXPECT_NEAR(optim::akaikeCriterion(100.0, 100, 1) - optim::akaikeCriterion(100.0, 100, 0), 2.0, 1e-12);
  EXPECT_NEAR(optim::correlation({1, 2, 3}, {2, 4, 6}), 1.0, 1e-12);
  EXPECT_EQ(optim::correlation({1, 1, 1}, {2, 4, 6}), 0.0);
}

}  // namespace
}  // namespace golfdrive
