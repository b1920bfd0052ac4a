// diagnose-swing: the measured swing against the model's (as optimised and
// with its timings re-fitted), the catalog fitted on training blocks and
// scored on held-out ones, the verdict and the extended model
// (docs/swing_diagnose.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "optim/optim.h"
#include "scenarios/drive/schedule_space.h"
#include "scenarios/swing_diagnose/swing_diagnose_internal.h"

namespace golfdrive::scenarios {
namespace {

using swingdiag::Comparison;
using swingdiag::ModelEvaluator;
using swingdiag::ModelSwing;

// A family of model swings: a point x -> its drive.
struct ModelSpace {
  std::string name;
  std::vector<std::string> keys;
  std::vector<double> start, lower, upper, step;
  std::function<ModelSwing(const std::vector<double>& x, int worker)> evaluate;
};

// The residuals a fit sees: every channel's z at the grid points outside
// the held-out fold (−1: all points); a point without a measured value
// counts as 0 (the same for every model).
std::vector<double> trainingResiduals(const Comparison& c, const ModelSwing& m, int held_out) {
  const auto z = swingdiag::zResiduals(c, m);
  std::vector<double> out;
  for (const auto& zc : z)
    for (std::size_t i = 0; i < zc.size(); ++i) {
      if (held_out >= 0 && c.fold_of_block[std::size_t(c.block_of_point[i])] == held_out) continue;
      out.push_back(std::isfinite(zc[i]) ? zc[i] : 0.0);
    }
  return out;
}

optim::LeastSquaresResult fitSpace(const Comparison& c, const ModelSpace& space, int held_out,
                                   const std::vector<double>& start, int iterations, int worker, int jacobian_threads) {
  optim::LeastSquaresProblem p;
  p.residuals = [&](const std::vector<double>& x) { return trainingResiduals(c, space.evaluate(x, worker), held_out); };
  if (jacobian_threads > 1)
    p.batch_residuals = [&](const std::vector<std::vector<double>>& points) {
      std::vector<std::vector<double>> out(points.size());
      optim::parallelForWorkers(points.size(), jacobian_threads, [&](std::size_t i, int w) {
        out[i] = trainingResiduals(c, space.evaluate(points[i], w), held_out);
      });
      return out;
    };
  p.start = start;
  p.lower = space.lower;
  p.upper = space.upper;
  p.step = space.step;
  optim::LeastSquaresSettings s;
  s.max_iterations = iterations;
  // Residuals are in noise (or SD) units: a step that moves the residual
  // vector by less than 0.01 of one unit, or cuts the cost by less than
  // 1e-4 of itself, changes no score.
  s.relative_cost_tolerance = 1e-4;
  s.step_tolerance = 1e-2;
  return optim::levenbergMarquardt(p, s);
}

// A model point's score pieces: the full-data swing, its structure and drive.
void describeSwing(SwingModelScore& s, const Comparison& c, const ModelSwing& m) {
  s.swing = m.swing;
  s.structure = swingdiag::residualStructure(c, m.swing);
  s.drive_struck = m.struck;
  s.clubhead_speed_mph = m.clubhead_speed_mph;
  s.carry_yd = m.carry_yd;
}

// Hessian sd √((JᵀJ)⁻¹_jj s²), s² = 2·cost/(n − p): the residuals are in
// noise (or SD) units, so s² ≈ 1 when the model fits to the noise.
std::vector<double> hessianSd(const optim::LeastSquaresResult& r) {
  const std::size_t p = r.x.size();
  const double dof = std::max(1.0, double(r.residual_count) - double(p));
  const double s2 = 2.0 * r.cost / dof;
  std::vector<double> sd(p);
  for (std::size_t j = 0; j < p; ++j) sd[j] = std::sqrt(std::max(0.0, r.inverse_normal_matrix[j * p + j] * s2));
  return sd;
}

// Fits `space` on all blocks, then on each fold's training blocks (from
// the full fit), the held-out blocks scored by their fold's fit. The
// full fits of all spaces run in parallel, then all fold fits.
std::vector<SwingModelScore> crossValidate(const Comparison& c, const std::vector<ModelSpace>& spaces,
                                           const SwingDiagnoseOptions& o, ModelEvaluator& eval) {
  const std::size_t k = spaces.size();
  std::vector<optim::LeastSquaresResult> full(k);
  int done = 0;
  std::mutex progress_mutex;
  auto tick = [&](const char* stage, int total) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (o.progress) o.progress(stage, done, total);
  };
  optim::parallelForWorkers(k, eval.threads(), [&](std::size_t i, int w) {
    full[i] = fitSpace(c, spaces[i], -1, spaces[i].start, o.candidate_iterations, w, 1);
    tick("candidates", int(k));
  });
  done = 0;
  std::vector<std::vector<optim::LeastSquaresResult>> folds(k, std::vector<optim::LeastSquaresResult>(std::size_t(c.folds)));
  optim::parallelForWorkers(k * std::size_t(c.folds), eval.threads(), [&](std::size_t t, int w) {
    const std::size_t i = t / std::size_t(c.folds);
    const int f = int(t % std::size_t(c.folds));
    folds[i][std::size_t(f)] = fitSpace(c, spaces[i], f, full[i].x, o.fold_iterations, w, 1);
    tick("folds", int(k) * c.folds);
  });
  std::vector<SwingModelScore> out(k);
  for (std::size_t i = 0; i < k; ++i) {
    SwingModelScore& s = out[i];
    s.name = spaces[i].name;
    const std::vector<double> sd_h = hessianSd(full[i]);
    const std::size_t p = spaces[i].keys.size();
    for (std::size_t j = 0; j < p; ++j) {
      double mean = 0, ss = 0;
      for (const auto& f : folds[i]) mean += f.x[j] / c.folds;
      for (const auto& f : folds[i]) ss += (f.x[j] - mean) * (f.x[j] - mean);
      const double jack = std::sqrt((c.folds - 1.0) / c.folds * ss);
      s.parameters[spaces[i].keys[j]] = full[i].x[j];
      s.uncertainty[spaces[i].keys[j]] = std::max(sd_h[j], jack);
    }
    s.block_loss.assign(c.fold_of_block.size(), 0.0);
    for (int f = 0; f < c.folds; ++f) {
      const auto loss = swingdiag::blockLoss(c, swingdiag::zResiduals(c, spaces[i].evaluate(folds[i][std::size_t(f)].x, 0)));
      for (std::size_t b = 0; b < loss.size(); ++b)
        if (c.fold_of_block[b] == f) s.block_loss[b] = loss[b];
    }
    double sum = 0;
    for (double l : s.block_loss) sum += l;
    s.holdout_loss = sum / double(s.block_loss.size());
    const double rss = 2.0 * full[i].cost;
    s.aic = optim::akaikeCriterion(std::max(rss, 1e-300), full[i].residual_count, int(p));
    s.bic = optim::bayesianCriterion(std::max(rss, 1e-300), full[i].residual_count, int(p));
    s.evaluations = full[i].evaluations;
    for (const auto& f : folds[i]) s.evaluations += f.evaluations;
    describeSwing(s, c, spaces[i].evaluate(full[i].x, 0));
  }
  return out;
}

// The model with no fitted parameter: its loss is held-out by nature.
SwingModelScore fixedScore(const std::string& name, const Comparison& c, const ModelSwing& m) {
  SwingModelScore s;
  s.name = name;
  const auto z = swingdiag::zResiduals(c, m);
  s.block_loss = swingdiag::blockLoss(c, z);
  double sum = 0, rss = 0;
  std::size_t n = 0;
  for (double l : s.block_loss) sum += l;
  for (const auto& zc : z)
    for (double v : zc)
      if (std::isfinite(v)) rss += v * v, ++n;
  s.holdout_loss = sum / double(s.block_loss.size());
  s.aic = optim::akaikeCriterion(std::max(rss, 1e-300), n, 0);
  s.bic = optim::bayesianCriterion(std::max(rss, 1e-300), n, 0);
  s.evaluations = 1;
  describeSwing(s, c, m);
  return s;
}

Comparison makeComparison(const NormalisedSwing& measured, const ModelSwing& model, const SwingDiagnoseOptions& o,
                          std::map<std::string, double>& noise) {
  Comparison c;
  c.measured = &measured;
  for (const auto& ch : measured.channels)
    if (model.swing.channel(ch.name)) c.channels.push_back(ch.name);
  for (const std::string& name : c.channels) {
    const NormalisedChannel& m = *measured.channel(name);
    const NormalisedChannel& s = *model.swing.channel(name);
    std::vector<double> r(m.value.size());
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = m.value[i] - s.value[i];
    const double sd = swingdiag::noiseSd(r, m.is_length);
    noise[name] = sd;
    std::vector<double> scale(r.size(), sd);
    const double floor = m.is_length ? swingdiag::kNoiseFloorLength_m : swingdiag::kNoiseFloorAngle_rad;
    if (!m.sd.empty())
      for (std::size_t i = 0; i < r.size(); ++i)
        if (std::isfinite(m.sd[i])) scale[i] = std::max(floor, m.sd[i]);
    c.scale.push_back(std::move(scale));
  }
  for (int i = 0; i < kSwingGridPoints; ++i) c.block_of_point.push_back(std::min(o.blocks - 1, i * o.blocks / kSwingGridPoints));
  c.fold_of_block = optim::kFoldAssignment(std::size_t(o.blocks), o.folds, o.seed);
  c.folds = o.folds;
  return c;
}

void checkOptions(const SwingDiagnoseOptions& o) {
  if (o.blocks < 4 || o.blocks > kSwingGridPoints) throw InputError("blocks: expected 4 to 101 time blocks");
  if (o.folds < 2 || o.folds > o.blocks) throw InputError("folds: expected 2 to the number of blocks");
  if (!(o.family_alpha > 0.0 && o.family_alpha < 0.5)) throw InputError("alpha: expected (0, 0.5)");
  for (const auto& n : o.candidates) swingCandidateNamed(n);
}

// What the extended model leaves: a channel whose held-out mean z² exceeds
// 1 (the noise, or the golfers' SD) by more than the verdict's z, with
// var(z²) = 2 for Gaussian z.
std::vector<std::string> unexplained(const Comparison& c, const SwingModelScore& ext, double critical_z) {
  std::vector<std::string> out;
  for (const auto& ch : ext.structure.channels) {
    const double n = ch.swing.count;
    if (n < 2) continue;
    const double ms = ch.swing.rms_sd * ch.swing.rms_sd;
    const double z = (ms - 1.0) / std::sqrt(2.0 / n);
    if (z > critical_z) {
      char b[256];
      std::snprintf(b, sizeof b, "%s: rms %.2f %s (%.1f SD units), worst in the %s", ch.name.c_str(), ch.swing.rms,
                    ch.unit.c_str(), ch.swing.rms_sd, [&] {
                      const ResidualSummary* w = &ch.phases.front();
                      for (const auto& p : ch.phases)
                        if (p.rms_sd > w->rms_sd) w = &p;
                      return w->phase.c_str();
                    }());
      out.push_back(b);
    }
  }
  (void)c;
  return out;
}

}  // namespace

SwingDiagnoseReport diagnoseSwing(const SwingKinematics& measured, const DriveSetup& setup,
                                  const SwingDiagnoseOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  checkOptions(o);
  SwingDiagnoseReport r;
  r.options = o;
  r.source = measured.source;
  r.sha256 = measured.sha256;
  r.format = measured.format;
  r.ignored_columns = measured.ignored_columns;
  const SwingEventTimes events = swingEvents(measured, o.events);
  r.measured = normaliseSwing(measured, events);
  ModelEvaluator eval(setup, std::max(1, o.threads), events.how == "clubhead speed");

  const ScheduleSpace space;
  const std::vector<double> scenario_timings = space.toVector(setup.schedule);
  auto timingKey = [](const std::vector<double>& t) {
    std::vector<double> key{-1.0};
    key.insert(key.end(), t.begin(), t.end());
    return key;
  };
  const ModelSwing as_optimised = eval.evaluate(setup.golfer, setup.schedule, timingKey(scenario_timings), 0);
  if (!as_optimised.ok)
    throw InputError("the scenario's own swing cannot be compared: " + as_optimised.failure);
  const Comparison c = makeComparison(r.measured, as_optimised, o, r.noise_sd);
  if (c.channels.empty())
    throw InputError(measured.source + ": no channel the model has (docs/swing_diagnose.md lists them)");
  r.channels = c.channels;
  r.as_optimised = fixedScore("as_optimised", c, as_optimised);

  // Best timings: the 25 timings re-fitted by Levenberg–Marquardt inside
  // the thesis's local box (± 75 ms, ± 0.1 on the ratios, Sec. 3.5.4),
  // repaired onto the sequencing constraints, Jacobians on all workers.
  std::vector<double> timings = scenario_timings;
  if (o.fit_timings) {
    ModelSpace ts;
    ts.name = "best_timings";
    const optim::Box box = space.localBox(scenario_timings);
    for (const auto& v : space.variables()) {
      ts.keys.push_back(v.name);
      ts.step.push_back(v.is_time ? 1e-3 : 1e-3);
    }
    ts.start = scenario_timings;
    ts.lower = box.lower;
    ts.upper = box.upper;
    ts.evaluate = [&](const std::vector<double>& x, int w) {
      const std::vector<double> fixed = space.repair(x);
      return eval.evaluate(setup.golfer, space.toSchedule(fixed), timingKey(fixed), w);
    };
    if (o.progress) o.progress("timings", 0, 1);
    const optim::LeastSquaresResult fit = fitSpace(c, ts, -1, ts.start, o.timing_iterations, 0, eval.threads());
    if (o.progress) o.progress("timings", 1, 1);
    timings = space.repair(fit.x);
    r.best_timings = fixedScore("best_timings", c, ts.evaluate(fit.x, 0));
    const std::vector<double> sd = hessianSd(fit);
    for (std::size_t j = 0; j < ts.keys.size(); ++j) {
      r.best_timings.parameters[ts.keys[j]] = timings[j];
      r.best_timings.uncertainty[ts.keys[j]] = sd[j];
    }
    r.best_timings.evaluations = fit.evaluations;
    r.has_best_timings = true;
  }
  const golfer::ActivationSchedule schedule = space.toSchedule(timings);

  // The catalog, each candidate on the baseline's timings.
  std::vector<const SwingCandidate*> catalog;
  for (const auto& cand : swingCandidateCatalog()) {
    const bool named = std::find(o.candidates.begin(), o.candidates.end(), cand.name) != o.candidates.end();
    if ((o.fit_catalog && o.candidates.empty()) || named) catalog.push_back(&cand);
  }
  std::vector<ModelSpace> spaces;
  for (std::size_t k = 0; k < catalog.size(); ++k) {
    const SwingCandidate& cand = *catalog[k];
    ModelSpace s;
    s.name = cand.name;
    for (const auto& p : cand.parameters) {
      s.keys.push_back(p.key);
      s.start.push_back(p.baseline);
      s.lower.push_back(p.lower);
      s.upper.push_back(p.upper);
      s.step.push_back(p.difference_step);
    }
    const std::vector<double> baselines = s.start;
    if (!cand.start.empty()) s.start = cand.start;
    s.evaluate = [&, k, baselines](const std::vector<double>& x, int w) {
      // At its baseline values a candidate is the baseline: one cache entry.
      std::vector<double> key = x == baselines ? timingKey(timings) : std::vector<double>{double(k)};
      if (x != baselines) {
        key.insert(key.end(), x.begin(), x.end());
        key.insert(key.end(), timings.begin(), timings.end());
      }
      return eval.evaluate(swingdiag::candidateGolfer(setup.golfer, *catalog[k], x), schedule, key, w);
    };
    spaces.push_back(std::move(s));
  }
  if (!spaces.empty()) r.candidates = crossValidate(c, spaces, o, eval);

  // Verdict: the ball-flight diagnose's (docs/diagnose.md): one-sided
  // paired z of the held-out block losses against the baseline's,
  // Bonferroni over the catalog; the cause is the significant candidate
  // with the lowest held-out loss, compared with the runner-up.
  const SwingModelScore& base = r.baseline();
  std::vector<std::vector<double>> losses;
  for (const auto& s : r.candidates) losses.push_back(s.block_loss);
  const optim::CatalogVerdict v = optim::catalogVerdict(base.block_loss, losses, o.family_alpha);
  r.critical_z = v.critical_z;
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    r.candidates[k].z_vs_baseline = v.z[k];
    r.candidates[k].significant = v.significant[k];
  }
  r.extended = base;
  if (v.cause >= 0) {
    r.cause = r.candidates[std::size_t(v.cause)].name;
    r.extended = r.candidates[std::size_t(v.cause)];
    if (v.runner_up >= 0) r.runner_up = r.candidates[std::size_t(v.runner_up)].name;
    r.z_vs_runner_up = v.z_vs_runner_up;
    r.distinct_from_runner_up = v.distinct_from_runner_up;
  }
  r.unexplained = unexplained(c, r.extended, r.critical_z);
  r.fully_explained = r.unexplained.empty();
  r.simulations = eval.simulations();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace golfdrive::scenarios
