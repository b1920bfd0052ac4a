// Levenberg–Marquardt for small bounded least-squares problems (a handful of
// parameters, thousands of residuals): forward-difference Jacobian, normal
// equations solved with Eigen's LDLT, steps projected onto the bounds.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optim/optim.h"

namespace golfdrive::optim {
namespace {

double halfSumOfSquares(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return 0.5 * s;
}

std::vector<double> clampToBounds(std::vector<double> x, const LeastSquaresProblem& p) {
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], p.lower[i], p.upper[i]);
  return x;
}

void checkProblem(const LeastSquaresProblem& p) {
  const std::size_t n = p.start.size();
  if (n == 0 || p.lower.size() != n || p.upper.size() != n || (!p.step.empty() && p.step.size() != n))
    throw std::invalid_argument("levenbergMarquardt: start, lower, upper and step sizes differ");
  for (std::size_t i = 0; i < n; ++i)
    if (!(p.lower[i] <= p.start[i] && p.start[i] <= p.upper[i]))
      throw std::invalid_argument("levenbergMarquardt: start outside the bounds at parameter " +
                                  std::to_string(i));
}

// Forward differences; the step goes toward the interior when a bound is near.
Eigen::MatrixXd jacobian(const LeastSquaresProblem& p, const std::vector<double>& x,
                         const std::vector<double>& r, int& evaluations) {
  Eigen::MatrixXd J(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(x.size()));
  std::vector<std::vector<double>> points(x.size(), x);
  std::vector<double> steps(x.size());
  for (std::size_t j = 0; j < x.size(); ++j) {
    double h = (!p.step.empty() && p.step[j] > 0.0) ? p.step[j] : 1e-6 * std::max(1.0, std::fabs(x[j]));
    if (x[j] + h > p.upper[j]) h = -h;
    points[j][j] += h;
    steps[j] = h;
  }
  std::vector<std::vector<double>> batch;
  if (p.batch_residuals) {
    batch = p.batch_residuals(points);
    if (batch.size() != points.size()) throw std::invalid_argument("levenbergMarquardt: batch size changed");
  }
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double h = steps[j];
    const std::vector<double> rh = p.batch_residuals ? std::move(batch[j]) : p.residuals(points[j]);
    ++evaluations;
    if (rh.size() != r.size()) throw std::invalid_argument("levenbergMarquardt: residual count changed");
    for (std::size_t i = 0; i < r.size(); ++i)
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (rh[i] - r[i]) / h;
  }
  return J;
}

}  // namespace

LeastSquaresResult levenbergMarquardt(const LeastSquaresProblem& p, const LeastSquaresSettings& s) {
  checkProblem(p);
  const auto n = static_cast<Eigen::Index>(p.start.size());
  LeastSquaresResult out;
  out.x = p.start;
  std::vector<double> r = p.residuals(out.x);
  out.evaluations = 1;
  out.residual_count = r.size();
  out.cost = halfSumOfSquares(r);
  double lambda = 1e-3;
  Eigen::MatrixXd J;
  bool need_jacobian = true;
  for (out.iterations = 0; out.iterations < s.max_iterations; ++out.iterations) {
    if (need_jacobian) J = jacobian(p, out.x, r, out.evaluations);
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<Eigen::Index>(r.size()));
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * rv;
    Eigen::VectorXd diag = A.diagonal().cwiseMax(1e-12);
    Eigen::MatrixXd damped = A;
    damped.diagonal() += lambda * diag;
    const Eigen::VectorXd dx = damped.ldlt().solve(-g);
    std::vector<double> trial(out.x);
    for (Eigen::Index j = 0; j < n; ++j) trial[static_cast<size_t>(j)] += dx(j);
    trial = clampToBounds(trial, p);
    double scaled_step = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = trial[static_cast<size_t>(j)] - out.x[static_cast<size_t>(j)];
      scaled_step = std::max(scaled_step, std::fabs(d) * std::sqrt(diag(j)));
    }
    const std::vector<double> r_trial = p.residuals(trial);
    ++out.evaluations;
    const double cost_trial = halfSumOfSquares(r_trial);
    if (std::isfinite(cost_trial) && cost_trial <= out.cost) {
      const double drop = out.cost - cost_trial;
      out.x = trial;
      r = r_trial;
      out.cost = cost_trial;
      lambda = std::max(lambda / 10.0, 1e-12);
      need_jacobian = true;
      if (drop <= s.relative_cost_tolerance * std::max(out.cost, 1e-300) ||
          scaled_step <= s.step_tolerance) {
        out.converged = true;
        break;
      }
    } else {
      lambda *= 10.0;
      need_jacobian = false;
      if (lambda > 1e12 || scaled_step <= s.step_tolerance) {
        out.converged = true;  // no descent left at this point: a (bounded) minimum
        break;
      }
    }
  }
  // Covariance factor at the solution.
  J = jacobian(p, out.x, r, out.evaluations);
  const Eigen::MatrixXd A = J.transpose() * J;
  Eigen::MatrixXd inv = A.completeOrthogonalDecomposition().pseudoInverse();
  out.inverse_normal_matrix.assign(static_cast<size_t>(n * n), 0.0);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) out.inverse_normal_matrix[static_cast<size_t>(i * n + j)] = inv(i, j);
  return out;
}

}  // namespace golfdrive::optim
