// The fitting core of the diagnosis: model outputs for a candidate
// extension, the measurement-noise estimate, and the cross-validated fit
// and score of one extension.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/units.h"
#include "core/input_error.h"
#include "optim/optim.h"
#include "scenarios/diagnose/diagnose_internal.h"

namespace golfdrive::scenarios::diagnosis {

std::size_t Extension::size() const {
  std::size_t n = 0;
  for (const auto* c : parts) n += c->parameters.size();
  return n;
}
std::string Extension::name() const {
  if (parts.empty()) return "baseline";
  std::string s;
  for (const auto* c : parts) s += (s.empty() ? "" : "+") + c->name;
  return s;
}
namespace {
// One field of every parameter of every part, in order.
template <class Field>
auto gather(const std::vector<const Candidate*>& parts, Field field) {
  std::vector<std::decay_t<decltype(field(std::declval<const CandidateParameter&>()))>> v;
  for (const auto* c : parts)
    for (const auto& p : c->parameters) v.push_back(field(p));
  return v;
}
}  // namespace
std::vector<std::string> Extension::keys() const { return gather(parts, [](const auto& p) { return p.key; }); }
std::vector<double> Extension::baseline() const { return gather(parts, [](const auto& p) { return p.baseline; }); }
std::vector<double> Extension::lower() const { return gather(parts, [](const auto& p) { return p.lower; }); }
std::vector<double> Extension::upper() const { return gather(parts, [](const auto& p) { return p.upper; }); }
std::vector<double> Extension::steps() const {
  return gather(parts, [](const auto& p) { return p.difference_step; });
}

namespace {

Outputs predictFlight(const MeasuredShot& shot, const Extension& ext, const double* x,
                      const ballflight::FlightParams& base) {
  ballflight::FlightParams p = base;
  LaunchConditions launch = shot.launch;
  for (const auto* c : ext.parts) {
    c->apply(x, p, launch);
    x += c->parameters.size();
  }
  ballflight::FlightResult r;
  try {
    r = ballflight::fly(p, ballflight::standAloneStart(launch, p.ball));
  } catch (const InputError&) {
    // The candidate's parameters took the flight outside what it accepts
    // (a spin past its limit, a drag that turns the ball around): the
    // shot is predicted not to fly at all, a residual as large as the shot
    // itself, so the fit moves away and a candidate that needs it loses.
    // The measured shot is not at fault, and the run goes on.
    return {0.0, 0.0, 0.0, 0.0, 0.0};
  }
  // A ball not landed within max_flight_time_s keeps its last position:
  // its residuals are then huge and the fit moves away from it.
  return {units::mToYd(r.carry_m), units::mToYd(r.offline_m), units::mToYd(r.apex_m), r.flight_time_s,
          units::radToDeg(r.landing_angle_rad)};
}

Outputs predictLaunch(const impact::Delivery& delivery, const Extension& ext, const double* x,
                      const DiagnoseOptions& opt, const impact::ImpactModel& model) {
  impact::Clubhead head = opt.head;
  for (const auto* c : ext.parts) {
    c->apply_to_head(x, head);
    x += c->parameters.size();
  }
  const auto r = impact::impactFromDelivery(delivery, head, opt.ball, model);
  const auto& l = r.launch;
  return {units::mpsToMph(l.ball_speed_mps), units::radToDeg(l.launch_angle_rad),
          units::radToDeg(l.launch_direction_rad), units::radpsToRpm(l.backspin_radps),
          units::radpsToRpm(l.sidespin_radps)};
}

// Normalised residual vector (measured − model)/σ over the measured outputs
// of the shots `indices`.
std::vector<double> normalisedResiduals(const ShotData& d, const std::vector<std::size_t>& indices,
                                        const std::vector<Outputs>& pred,
                                        const std::array<double, kOutputCount>& sd) {
  std::vector<double> r;
  r.reserve(indices.size() * kOutputCount);
  for (std::size_t k = 0; k < indices.size(); ++k)
    for (int o = 0; o < kOutputCount; ++o) {
      const double m = d.measured[indices[k]][o];
      if (std::isfinite(m)) r.push_back((m - pred[k][o]) / sd[o]);
    }
  return r;
}

optim::LeastSquaresResult fit(const ShotData& d, const std::vector<std::size_t>& train, const Extension& ext,
                              const std::array<double, kOutputCount>& sd, const DiagnoseOptions& opt,
                              const std::vector<double>& start) {
  optim::LeastSquaresProblem problem;
  problem.start = start;
  problem.lower = ext.lower();
  problem.upper = ext.upper();
  problem.step = ext.steps();
  problem.residuals = [&](const std::vector<double>& x) {
    return normalisedResiduals(d, train, predict(d, train, ext, x, opt), sd);
  };
  optim::LeastSquaresSettings settings;
  settings.max_iterations = 30;
  // Model outputs carry integrator noise of order 1e-6 of their size, so a
  // relative cost change below 1e-7 is no real progress.
  settings.relative_cost_tolerance = 1e-7;
  return optim::levenbergMarquardt(problem, settings);
}

}  // namespace

std::vector<Outputs> predict(const ShotData& d, const std::vector<std::size_t>& indices, const Extension& ext,
                             const std::vector<double>& x, const DiagnoseOptions& opt) {
  std::vector<Outputs> out(indices.size());
  if (d.kind == DataKind::Impact) {
    const impact::ImpactModel model = impact::impactModel(opt.impact_model);
    optim::parallelFor(indices.size(), opt.threads, [&](std::size_t k) {
      out[k] = predictLaunch(d.deliveries[indices[k]], ext, x.data(), opt, model);
    });
  } else {
    optim::parallelFor(indices.size(), opt.threads, [&](std::size_t k) {
      out[k] = predictFlight(d.shots[indices[k]], ext, x.data(), opt.flight);
    });
  }
  return out;
}

std::array<double, kOutputCount> estimateNoise(const ShotData& d, const std::vector<Outputs>& residual) {
  // Difference-based variance estimator (Rice 1984; Gasser, Sroka &
  // Jennen-Steinmetz 1986): a shot and its nearest neighbour in launch space
  // share nearly the same systematic model error, so half the mean squared
  // difference of their residuals estimates the noise variance whatever
  // the (smooth) model error is. Launch features standardised by their sd.
  const std::size_t n = d.measured.size();
  const int nf = d.similarity_features;
  std::vector<std::vector<double>> z(n, std::vector<double>(static_cast<size_t>(nf)));
  for (int f = 0; f < nf; ++f) {
    const auto& v = d.numeric[static_cast<size_t>(f)].values;
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
    double var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    const double s = std::sqrt(var / n) > 0.0 ? std::sqrt(var / n) : 1.0;
    for (std::size_t i = 0; i < n; ++i) z[i][f] = (v[i] - mean) / s;
  }
  std::array<double, kOutputCount> sd{};
  for (int o = 0; o < kOutputCount; ++o) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(residual[i][o])) continue;
      double best = INFINITY;
      std::size_t nn = i;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || !std::isfinite(residual[j][o])) continue;
        double dist = 0.0;
        for (int f = 0; f < nf; ++f) dist += (z[i][f] - z[j][f]) * (z[i][f] - z[j][f]);
        if (dist < best) best = dist, nn = j;
      }
      if (nn == i) continue;
      const double diff = residual[i][o] - residual[nn][o];
      sum += 0.5 * diff * diff;
      ++count;
    }
    // Floor: a perfectly reproduced output still gets a finite weight.
    sd[o] = count > 0 ? std::max(std::sqrt(sum / count), 1e-6) : 1.0;
  }
  return sd;
}

ErrorTable errorTable(const std::vector<std::array<double, kOutputCount>>& residual) {
  ErrorTable t;
  for (int o = 0; o < kOutputCount; ++o) {
    double abs_sum = 0.0, sum = 0.0, sq = 0.0;
    int n = 0;
    for (const auto& r : residual)
      if (std::isfinite(r[o])) abs_sum += std::fabs(r[o]), sum += r[o], sq += r[o] * r[o], ++n;
    if (n == 0) continue;
    t[o] = {true, abs_sum / n, sum / n, std::sqrt(sq / n), n};
  }
  return t;
}

CandidateScore crossValidate(const ShotData& d, const Extension& ext, const std::vector<int>& fold, int folds,
                             const std::array<double, kOutputCount>& sd, const DiagnoseOptions& opt) {
  const std::size_t n = d.measured.size();
  CandidateScore s;
  s.name = ext.name();
  for (const auto* c : ext.parts) s.parts.push_back(c->name);
  s.residual.assign(n, {});
  s.predicted.assign(n, {});
  auto store = [&](const std::vector<std::size_t>& idx, const std::vector<Outputs>& pred) {
    for (std::size_t k = 0; k < idx.size(); ++k)
      for (int o = 0; o < kOutputCount; ++o) {
        s.predicted[idx[k]][o] = pred[k][o];
        s.residual[idx[k]][o] = d.measured[idx[k]][o] - pred[k][o];   // NaN where not measured
      }
  };
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  const std::vector<std::string> keys = ext.keys();
  if (ext.size() == 0) {
    store(all, predict(d, all, ext, {}, opt));
  } else {
    // The full-data fit first: it starts each fold's fit near that fold's
    // minimum, which then takes a few iterations instead of many. Each fold
    // fit still converges to its own training minimum.
    const auto full = fit(d, all, ext, sd, opt, ext.baseline());
    std::vector<std::vector<double>> fold_x;
    for (int f = 0; f < folds; ++f) {
      std::vector<std::size_t> train, test;
      for (std::size_t i = 0; i < n; ++i) (fold[i] == f ? test : train).push_back(i);
      const auto fitted = fit(d, train, ext, sd, opt, full.x);
      fold_x.push_back(fitted.x);
      store(test, predict(d, test, ext, fitted.x, opt));
    }
    const double dof = std::max(1.0, double(full.residual_count) - double(keys.size()));
    const double variance = 2.0 * full.cost / dof;
    for (std::size_t j = 0; j < keys.size(); ++j) {
      s.parameters[keys[j]] = full.x[j];
      // Gauss–Newton: (JᵀJ)⁻¹ s². It trusts the residual model (independent,
      // equal-variance outcome noise); noisy recorded inputs and noise that
      // differs between clubs break that, so the grouped (delete-n/k)
      // jackknife over the fold fits, var = (k−1)/k Σ (θ_f − θ̄)², which
      // assumes neither, is computed too and the larger sd reported.
      const double hessian_sd = std::sqrt(std::max(0.0, full.inverse_normal_matrix[j * keys.size() + j] * variance));
      double mean = 0.0, ss = 0.0;
      for (const auto& x : fold_x) mean += x[j] / folds;
      for (const auto& x : fold_x) ss += (x[j] - mean) * (x[j] - mean);
      const double jackknife_sd = std::sqrt((folds - 1.0) / folds * ss);
      s.uncertainty_hessian[keys[j]] = hessian_sd;
      s.uncertainty_jackknife[keys[j]] = jackknife_sd;
      s.uncertainty[keys[j]] = std::max(hessian_sd, jackknife_sd);
    }
    s.aic = optim::akaikeCriterion(2.0 * full.cost, full.residual_count, static_cast<int>(keys.size()));
    s.bic = optim::bayesianCriterion(2.0 * full.cost, full.residual_count, static_cast<int>(keys.size()));
  }
  s.holdout = errorTable(s.residual);
  scoreLoss(s, sd, ext.size() == 0);
  return s;
}

void scoreLoss(CandidateScore& s, const std::array<double, kOutputCount>& sd, bool baseline) {
  const std::size_t n = s.residual.size();
  s.shot_loss.assign(n, 0.0);
  double total = 0.0;
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int o = 0; o < kOutputCount; ++o)
      if (std::isfinite(s.residual[i][o])) s.shot_loss[i] += std::pow(s.residual[i][o] / sd[o], 2), ++m;
    total += s.shot_loss[i];
  }
  s.holdout_loss = total / n;
  // The baseline has no fit: its criteria come from these residuals (k = 0,
  // so AIC and BIC coincide).
  if (baseline) s.aic = s.bic = optim::akaikeCriterion(total, m, 0);
}

}  // namespace golfdrive::scenarios::diagnosis
