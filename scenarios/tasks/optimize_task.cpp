// The swing optimisation task (optimize_task.h): global stage, local
// pattern search, evaluation details for the history, result files.
#include "scenarios/tasks/optimize_task.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/input_error.h"
#include "core/units.h"
#include "core/version.h"
#include "optim/optim.h"
#include "scenarios/config/flight_overrides.h"
#include "scenarios/io/output_folder.h"
#include "scenarios/io/progress_meter.h"
#include "scenarios/io/results_io.h"

namespace golfdrive::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

/// What history.csv and the progress line need of one evaluation.
struct EvaluationDetail {
  double cost = 0;
  int level = 0;
  double carry_yd = 0, offline_yd = 0, speed_mph = 0;
};

/// Details of every evaluation by its exact point, journaled to a file so
/// a resumed run still knows the ones the optimiser's journal replays.
class EvaluationDetailStore {
public:
  explicit EvaluationDetailStore(std::string path) : m_path(std::move(path)) {}

  void load() {
    std::ifstream in(m_path);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ss(line);
      EvaluationDetail d;
      std::vector<double> x;
      if (!(ss >> d.level >> d.cost >> d.carry_yd >> d.offline_yd >> d.speed_mph)) continue;
      double v;
      while (ss >> v) x.push_back(v);
      m_map[x] = d;
    }
  }
  void discard() {
    if (optim::isRootProcess()) std::remove(m_path.c_str());
  }

  void add(const std::vector<double>& x, const EvaluationDetail& d) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_map[x] = d;
    if (!optim::isRootProcess()) return;  // the root keeps the file
    std::ofstream out(m_path, std::ios::app);
    char buf[160];  // five numbers of up to 24 characters
    std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g %.17g", d.level, d.cost, d.carry_yd,
                  d.offline_yd, d.speed_mph);
    out << buf;
    for (double v : x) {
      std::snprintf(buf, sizeof buf, " %.17g", v);
      out << buf;
    }
    out << '\n' << std::flush;
  }

  /// The details of evaluations made on other processes of an MPI run.
  optim::EvaluationRecord transfer() {
    optim::EvaluationRecord r;
    r.encode = [this](const std::vector<double>& x) {
      const EvaluationDetail d = find(x);
      optim::ByteWriter w;
      w.integer(d.level).real(d.cost).real(d.carry_yd).real(d.offline_yd).real(d.speed_mph);
      return w.bytes();
    };
    r.decode = [this](const std::vector<double>& x, const std::string& bytes) {
      optim::ByteReader in(bytes);
      EvaluationDetail d;
      d.level = int(in.integer());
      d.cost = in.real(), d.carry_yd = in.real(), d.offline_yd = in.real(), d.speed_mph = in.real();
      add(x, d);
    };
    return r;
  }

  EvaluationDetail find(const std::vector<double>& x) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto it = m_map.find(x);
    return it == m_map.end() ? EvaluationDetail{} : it->second;
  }

private:
  std::string m_path;
  mutable std::mutex m_mutex;
  std::map<std::vector<double>, EvaluationDetail> m_map;
};

EvaluationDetail detailOf(const SwingEvaluation& e) {
  return {e.cost, int(e.level), e.carry_yd, e.offline_yd,
          units::mpsToMph(e.struck ? e.delivery.clubhead_speed_mps : e.peak_clubhead_speed_mps)};
}

/// A robust evaluation's detail: its robust cost, the nominal swing's level
/// and figures.
EvaluationDetail detailOf(const RobustEvaluation& e) {
  EvaluationDetail d = detailOf(e.nominal);
  d.cost = e.cost;
  return d;
}

nlohmann::json robustnessJson(const RobustnessOptions& r) {
  return {{"draws", r.draws},
          {"timing_noise_ms", 1e3 * r.timing_noise_s},
          {"miss_penalty_yd", r.miss_penalty_yd},
          {"off_face_penalty_yd", r.off_face_penalty_yd},
          {"seed", r.seed}};
}

/// A finished stage's record (optim::resultToJson), read back on resume.
bool loadStage(const std::string& path, optim::MinimizeResult& r) {
  std::string text;  // as the root reads it: every process of a run resumes alike
  if (!optim::readFileOnRoot(path, text)) return false;
  try {
    r = optim::resultFromJson(text);
  } catch (const std::runtime_error& e) {
    throw InputError(path + ": cannot resume: " + e.what());
  }
  return true;
}

std::string historyCsv(const ScheduleSpace& space, const EvaluationDetailStore& details,
                       const std::vector<std::pair<std::string, const optim::MinimizeResult*>>& stages) {
  std::string out = "evaluation,stage,generation,cost,level,carry_yd,offline_yd,clubhead_speed_mph";
  for (const auto& v : space.variables()) out += "," + v.name;
  out += "\n";
  int n = 0;
  char buf[64];
  for (const auto& [stage, result] : stages) {
    for (const auto& e : result->history) {
      const EvaluationDetail d = details.find(e.x);
      std::snprintf(buf, sizeof buf, "%d,%s,%d,%.6f,%d,", ++n, stage.c_str(), e.generation, e.f, d.level);
      out += buf;
      std::snprintf(buf, sizeof buf, "%.3f,%.3f,%.3f", d.carry_yd, d.offline_yd, d.speed_mph);
      out += buf;
      for (double v : e.x) {
        std::snprintf(buf, sizeof buf, ",%.6f", v);
        out += buf;
      }
      out += "\n";
    }
  }
  return out;
}

/// Everything a run's results depend on, by name: the caller's problem
/// identity and each option (not the thread count).
nlohmann::json runIdentity(const OptimizeOptions& o) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& c : o.continuation)
    steps.push_back({c.shoulder_total_torque_Nm, c.share, c.global_share, c.explore_share,
                     c.restarts, c.initial_step, c.search_accuracy});
  nlohmann::json id = {{"problem", o.problem_identity},
          {"seed", o.seed},
          {"max_evaluations", o.max_evaluations},
          {"algorithm", o.algorithm},
          {"population", o.population},
          {"local_stage", o.local_stage},
          {"global_share", o.global_share},
          {"explore_share", o.explore_share},
          {"explore_rounds", o.explore_rounds},
          {"restarts", o.restarts},
          {"initial_step", o.initial_step},
          {"search_accuracy", o.search_accuracy},
          {"local_time_halfwidth_s", o.local_time_halfwidth_s},
          {"local_ratio_halfwidth", o.local_ratio_halfwidth},
          {"local_initial_mesh", o.local_initial_mesh},
          {"local_minimum_mesh", o.local_minimum_mesh},
          {"continuation", steps}};
  // Only a robust run names its robustness: an older run's record stays valid.
  if (o.robustness.enabled) id["robustness"] = robustnessJson(o.robustness);
  return id;
}

/// A fresh run records its identity in out_dir/run_identity.json; a resumed
/// one must find the same, or it would continue a search of another problem
/// (a changed tee, seed or budget) and answer for neither.
void checkRunIdentity(const OptimizeOptions& o, const std::string& out_dir, bool resume) {
  const std::string path = out_dir + "/run_identity.json";
  const nlohmann::json now = runIdentity(o);
  if (!resume) {
    writeFileAtomically(path, jsonText(now, 1) + "\n");
    return;
  }
  std::string text;
  if (!optim::readFileOnRoot(path, text))
    throw InputError(path + ": cannot resume: the folder holds no record of the run it continues "
                     "(run without --resume to start afresh)");
  nlohmann::json then;
  try {
    then = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw InputError(path + ": cannot resume: the run's record is not valid JSON");
  }
  for (const auto& item : now.items()) {
    const std::string key = item.key();
    const std::string was = then.contains(key) ? then[key].dump() : "absent";
    if (was != item.value().dump())
      throw InputError(path + ": cannot resume: '" + key + "' differs (the run in this folder: " +
                       echoText(was) + ", this command: " + echoText(item.value().dump()) +
                       "); resume with the same scenario and options, or use another --out");
  }
}

/// The algorithms' default populations as optim uses them: CMA-ES
/// 4 + 3 ln n (Hansen 2016), the GA max(20, 2n).
int defaultPopulation(const std::string& algorithm, std::size_t n) {
  return algorithm == "cmaes" ? 4 + int(3.0 * std::log(double(n))) : std::max(20, 2 * int(n));
}

/// One global round (CMA-ES or the GA) from x0 over the whole box, or the
/// finished round's record when resuming (round files: ROUND_stage.json
/// when done, checkpoint_ROUND.json while running).
optim::MinimizeResult globalRound(const optim::WorkerObjective& f, const optim::EvaluationRecord& record,
                                  const std::vector<double>& x0, const optim::Box& box, const OptimizeOptions& o,
                                  unsigned long long seed, int budget, const std::string& out_dir,
                                  const std::string& round, bool resume,
                                  const optim::ProgressCallback& report) {
  optim::MinimizeResult r;
  const std::string done = out_dir + "/" + round + "_stage.json";
  if (resume && loadStage(done, r)) return r;
  const std::string checkpoint = out_dir + "/checkpoint_" + round + ".json";
  const bool resume_round = optim::rootDecides(resume && std::filesystem::exists(checkpoint));
  // What the two global algorithms' options have in common: this round's
  // population, seed, budget, threads and checkpoint.
  const auto round_settings = [&](auto& options) {
    options.population = o.population;
    options.seed = seed;
    options.max_evaluations = budget;
    options.threads = o.threads;
    options.checkpoint_path = checkpoint;
    options.resume = resume_round;
    options.record = record;
  };
  if (o.algorithm == "cmaes") {
    optim::CmaesOptions c;
    round_settings(c);
    c.initial_step = o.initial_step;
    c.tolerance_f = 1e-3;  // yd: a generation within a thousandth of a yard has converged
    c.tolerance_x = 1e-5;
    r = optim::minimizeCmaes(f, x0, box, c, report);
  } else {
    optim::GeneticOptions g;
    round_settings(g);
    g.mutation_scale = o.initial_step;
    r = optim::minimizeGenetic(f, x0, box, g, report);
  }
  writeFileAtomically(done, optim::resultToJson(r) + "\n");
  return r;
}

}  // namespace

OptimizeOutcome runOptimization(const SwingOptimizationSetup& setup, const OptimizeOptions& o,
                                const std::string& out_dir, bool resume,
                                const OptimizeProgressSink& progress) {
  if (!o.continuation.empty()) return runContinuation(setup, o, out_dir, resume, progress);
  const auto wall0 = Clock::now();
  createOutputDirectory(out_dir);
  checkRunIdentity(o, out_dir, resume);
  markFolderIncomplete(out_dir, "optimize");
  // The search's swings at the search accuracy; the answer is scored at
  // the scenario's (below).
  SwingOptimizationSetup search_setup = setup;
  search_setup.swing.accuracy = o.searchAccuracyOr(setup.swing.accuracy);
  SwingCost cost(search_setup, o.threads);
  const ScheduleSpace& space = cost.space();
  EvaluationDetailStore details(out_dir + "/evaluation_details.txt");
  if (resume) details.load();
  else details.discard();

  // The pattern search bounds each poll point by its centre's cost: a swing
  // that goes past a range of motion (or into an intersection, or the
  // ground) while the centre is below that level cannot move the search and
  // is stopped there (SwingCost::evaluate, optim::BoundedObjective).
  // With optimize.robustness, the full-cost rounds and the local stage
  // score the expected cost over the timing-noise draws (robust_cost.h).
  std::unique_ptr<RobustSwingCost> robust;
  if (o.robustness.enabled) robust = std::make_unique<RobustSwingCost>(search_setup, o.robustness, o.threads);
  const optim::BoundedObjective f_bounded = [&](const std::vector<double>& x, int worker, double bound) {
    if (robust) {
      const RobustEvaluation e = robust->evaluate(x, worker, bound);
      details.add(x, detailOf(e));
      return e.cost;
    }
    const SwingEvaluation e = cost.evaluate(x, worker, bound);
    details.add(x, detailOf(e));
    return e.cost;
  };
  const optim::WorkerObjective f = [&](const std::vector<double>& x, int worker) {
    return f_bounded(x, worker, std::numeric_limits<double>::infinity());
  };
  int evaluations_before = 0;
  std::string stage_name;
  const auto report = [&](const optim::MinimizeResult& so_far) {
    if (!progress) return;
    OptimizeProgress p;
    p.stage = stage_name;
    p.evaluations = evaluations_before + so_far.evaluations;
    p.max_evaluations = o.max_evaluations;
    p.best_cost = so_far.f_best;
    const EvaluationDetail d = details.find(so_far.x_best);
    p.best.cost = d.cost;
    p.best.level = CostLevel(d.level);
    p.best.carry_yd = d.carry_yd;
    p.best.offline_yd = d.offline_yd;
    p.best.delivery.clubhead_speed_mps = units::mphToMps(d.speed_mph);
    p.elapsed_s = std::chrono::duration<double>(Clock::now() - wall0).count();
    progress(p);
  };

  // Rounds of the global stage (optimize_task.h, OptimizeOptions::explore_share,
  // explore_rounds and restarts): exploration rounds on the cost without the
  // range-of-motion and intersection branches, then restarts on the
  // thesis's cost, each from the best point so far. Only thesis-cost rounds
  // compete for the answer.
  std::vector<double> x_start = space.toVector(
      setup.start, {setup.space.tee_height, setup.address.tee_height_m});
  const int global_budget = o.local_stage ? int(o.max_evaluations * o.global_share) : o.max_evaluations;
  // A round needs a few generations to say anything: an exploration stage
  // below 4n evaluations is skipped, and full-cost rounds get 4n or more.
  const int explore_raw = int(global_budget * o.explore_share);
  const int explore_budget = explore_raw >= 4 * int(space.size()) ? explore_raw : 0;
  std::vector<std::pair<std::string, optim::MinimizeResult>> rounds;
  if (explore_budget > 0) {
    SwingOptimizationSetup explore_setup = search_setup;
    explore_setup.enforce_range_of_motion = false;
    explore_setup.enforce_segment_intersections = false;
    SwingCost explore_cost(explore_setup, o.threads);
    const optim::WorkerObjective fe = [&](const std::vector<double>& x, int worker) {
      const SwingEvaluation e = explore_cost.evaluate(x, worker);
      details.add(x, detailOf(e));
      return e.cost;
    };
    // Independent rounds from the start point, each with another seed and
    // twice the previous population (IPOP-CMA-ES, Auger & Hansen 2005): which
    // basin one search falls into depends on its seed, a larger population
    // smooths the landscape; the best round's point starts the full cost.
    const std::vector<double> x_first = x_start;
    double f_explore = 1e300;
    const int n_explore = std::max(1, o.explore_rounds);
    for (int k = 0; k < n_explore; ++k) {
      const std::string round = k == 0 ? "explore" : "explore" + std::to_string(k + 1);
      stage_name = round;
      OptimizeOptions ok = o;
      ok.population = (o.population > 0 ? o.population : defaultPopulation(o.algorithm, space.size())) << k;
      const int budget = (explore_budget - (evaluations_before)) / (n_explore - k);
      rounds.emplace_back(round, globalRound(fe, details.transfer(), x_first, space.box(), ok, o.seed + 100ull * k, budget,
                                             out_dir, round, resume, report));
      evaluations_before += rounds.back().second.evaluations;
      const optim::MinimizeResult& r = rounds.back().second;
      if (!r.x_best.empty() && r.f_best < f_explore) {
        f_explore = r.f_best;
        x_start = space.repair(r.x_best);
      }
    }
  }
  // The start point of the full-cost rounds is itself scored on the full
  // cost (one evaluation, stage "start"), so the answer is never worse than
  // it: a run started from an earlier run's schedule can only improve it.
  std::vector<double> x_best = space.repair(x_start);
  {
    optim::MinimizeResult start;
    const std::string done = out_dir + "/start_stage.json";
    if (!(resume && loadStage(done, start))) {
      start.x_best = x_best;
      start.f_best = f(x_best, 0);
      start.evaluations = 1;
      start.generations = 1;
      start.stop_reason = "start point";
      start.history.push_back({0, 0, x_best, start.f_best});
      writeFileAtomically(done, optim::resultToJson(start) + "\n");
    }
    rounds.emplace_back("start", start);
    evaluations_before += 1;
  }
  double f_best = rounds.back().second.f_best;
  // As many rounds as get 4n evaluations each (at least one).
  const int restarts = std::clamp((global_budget - evaluations_before) / (4 * int(space.size())), 1,
                                  std::max(1, o.restarts));
  if (const std::string w = budgetWarning(o.max_evaluations, (global_budget - evaluations_before) / restarts,
                                          o.population > 0 ? o.population : defaultPopulation(o.algorithm, space.size()),
                                          o.algorithm);
      !w.empty() && progress) {
    std::fprintf(stderr, "optimize: %s\n", w.c_str());
  }
  for (int k = 0; k < restarts; ++k) {
    const int budget = (global_budget - evaluations_before) / (restarts - k);
    // The first round keeps the stage files of a single-round run.
    const std::string round = k == 0 ? "global" : "global" + std::to_string(k + 1);
    stage_name = round;
    rounds.emplace_back(round, globalRound(f, details.transfer(), x_best, space.box(), o, o.seed + 1000ull * k, budget,
                                           out_dir, round, resume, report));
    evaluations_before += rounds.back().second.evaluations;
    if (rounds.back().second.f_best <= f_best) {
      f_best = rounds.back().second.f_best;
      x_best = space.repair(rounds.back().second.x_best);
    }
  }

  // Local stage: pattern search in the thesis's box around the global best.
  optim::MinimizeResult local;
  if (o.local_stage && o.max_evaluations - evaluations_before > 2 * int(space.size())) {
    const std::string local_done = out_dir + "/local_stage.json";
    stage_name = "local";
    if (!(resume && loadStage(local_done, local))) {
      const std::string checkpoint = out_dir + "/checkpoint_local.json";
      optim::PatternSearchOptions ps;
      ps.initial_mesh = o.local_initial_mesh;
      ps.minimum_mesh = o.local_minimum_mesh;
      ps.max_evaluations = o.max_evaluations - evaluations_before;
      ps.threads = o.threads;
      ps.checkpoint_path = checkpoint;
      ps.resume = optim::rootDecides(resume && std::filesystem::exists(checkpoint));
      ps.record = details.transfer();
      local = optim::minimizePatternSearch(
          f_bounded, x_best, space.localBox(x_best, o.local_time_halfwidth_s, o.local_ratio_halfwidth), ps,
          report);
      writeFileAtomically(local_done, optim::resultToJson(local) + "\n");
    }
    if (local.f_best <= f_best) {
      x_best = space.repair(local.x_best);
      f_best = local.f_best;
    }
  }
  rounds.emplace_back("local", local);
  if (progress) {  // the progress line ends before the run's next message
    stage_name = "done";
    OptimizeProgress last;
    last.finished = true;
    last.max_evaluations = o.max_evaluations;
    last.evaluations = evaluations_before + local.evaluations;
    progress(last);
  }

  OptimizeOutcome out;
  out.x_best = x_best;
  out.schedule = space.toSchedule(x_best);
  // The details of the best swing (a deterministic re-run), at the
  // scenario's accuracy when the search used another.
  out.best = search_setup.swing.accuracy == setup.swing.accuracy
                 ? cost.evaluate(x_best, 0)
                 : SwingCost(setup, 1).evaluate(x_best, 0);
  out.cost = out.best.cost;
  if (robust) {
    out.robust = search_setup.swing.accuracy == setup.swing.accuracy
                     ? robust->evaluate(x_best, 0)
                     : RobustSwingCost(setup, o.robustness, 1).evaluate(x_best, 0);
    out.cost = out.robust.cost;
  }
  for (const auto& [name, r] : rounds) {
    out.evaluations += r.evaluations;
    if (name != "local") out.global_evaluations += r.evaluations;
  }
  for (const auto& [name, r] : rounds)
    if (name.rfind("explore", 0) == 0) out.explore_evaluations += r.evaluations;
  out.cached_evaluations = local.cached_evaluations;
  out.global_stop = rounds.size() > 1 ? rounds[rounds.size() - 2].second.stop_reason : "";
  out.local_stop = local.stop_reason;
  // Evaluations to convergence: the first at which the running best (of
  // the thesis-cost rounds) came within 1 yd of the final best.
  {
    double running = 1e300;
    int n = 0;
    for (const auto& [name, r] : rounds)
      for (const auto& e : r.history) {
        ++n;
        if (name.rfind("explore", 0) == 0) continue;
        running = std::min(running, e.f);
        if (out.evaluations_to_within_1yd == 0 && running <= f_best + 1.0) out.evaluations_to_within_1yd = n;
      }
  }
  out.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();

  std::vector<std::pair<std::string, const optim::MinimizeResult*>> stages;
  for (const auto& [name, r] : rounds) stages.emplace_back(name, &r);
  writeFileAtomically(out_dir + "/history.csv", historyCsv(space, details, stages));
  char header[512];
  std::snprintf(header, sizeof header,
                "Optimised activation schedule (golfdrive optimize, seed %llu, %d evaluations, "
                "%s + %s): cost %.2f, %s,\n# clubhead %.1f mph, carry %.1f yd, offline %.1f yd.",
                o.seed, out.evaluations, o.algorithm.c_str(),
                o.local_stage ? "pattern search" : "no local stage", out.cost,
                costLevelName(out.best.level), units::mpsToMph(out.best.delivery.clubhead_speed_mps),
                out.best.carry_yd, out.best.offline_yd);
  writeFileAtomically(out_dir + "/schedule.yaml", scheduleYaml(out.schedule, header));
  writeFileAtomically(out_dir + "/results.json", optimizeResultsJson(setup, o, out));  // last
  markFolderComplete(out_dir);
  return out;
}

std::string scheduleYaml(const golfer::ActivationSchedule& s, const std::string& header_comment) {
  const ScheduleSpace space;
  const std::vector<double> x = space.toVector(s);
  std::string out;
  std::istringstream lines(header_comment);
  for (std::string line; std::getline(lines, line);)
    out += (line.rfind("#", 0) == 0 ? "" : "# ") + line + "\n";
  char buf[96];
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s: %.6f\n", space.variables()[i].name.c_str(), x[i]);
    out += buf;
  }
  return out;
}

namespace {

/// The integrator accuracy the answer was searched at: a continuation's
/// last step's, else the run's (0 in the options: the scenario's).
double searchAccuracy(const SwingOptimizationSetup& setup, const OptimizeOptions& o) {
  const SearchOptions& searched =
      o.continuation.empty() ? static_cast<const SearchOptions&>(o) : o.continuation.back();
  return searched.searchAccuracyOr(setup.swing.accuracy);
}

}  // namespace

std::string optimizeResultsJson(const SwingOptimizationSetup& setup, const OptimizeOptions& o,
                                const OptimizeOutcome& out) {
  const SwingEvaluation& b = out.best;
  nlohmann::json j;
  j["golfdrive_version"] = versionString();
  j["task"] = "optimize";
  j["problem"] = o.problem_identity;   // the scenario's hash and any command-line air and wind
  j["flight_conditions"] = flightConditionsJson(setup.flight);
  j["seed"] = o.seed;
  j["threads"] = o.threads;
  j["processes"] = optim::processCount();  // MPI ranks (docs/cluster.md); the results do not depend on it
  j["algorithm"] = o.algorithm + (o.local_stage ? "+pattern_search" : "");
  j["swing_integrator"] = {{"method", setup.swing.integrator}, {"accuracy", setup.swing.accuracy},
                           {"loop_tolerance_m", setup.swing.constraint_tolerance},
                           {"search_accuracy", searchAccuracy(setup, o)}};
  j["cost"] = out.cost;
  j["cost_level"] = costLevelName(b.level);
  // false only for the diagnostic --ignore-range-of-motion (not the thesis's cost).
  j["range_of_motion_enforced"] = setup.enforce_range_of_motion;
  j["segment_intersections_enforced"] = setup.enforce_segment_intersections;
  j["follow_through_checked"] = setup.check_follow_through;
  j["feasible"] = b.level == CostLevel::Feasible;
  j["evaluations"] = out.evaluations;
  j["global_evaluations"] = out.global_evaluations;
  j["explore_share"] = o.explore_share;
  j["explore_evaluations"] = out.explore_evaluations;
  j["cached_evaluations"] = out.cached_evaluations;
  j["restarts"] = o.restarts;
  j["explore_rounds"] = o.explore_rounds;
  j["evaluations_to_within_1yd"] = out.evaluations_to_within_1yd;
  j["global_stop_reason"] = out.global_stop;
  j["local_stop_reason"] = out.local_stop;
  const impact::Delivery& d = b.delivery;
  addDeliveryKeys(j, d, b.impact);
  addLaunchKeys(j, b.impact.launch);
  addFlightKeys(j, b.flight);
  j["smash_factor"] = d.clubhead_speed_mps > 0 ? b.impact.launch.ball_speed_mps / d.clubhead_speed_mps : 0.0;
  j["impact_time_s"] = b.impact_time_s;
  j["ball_position_m"] = {b.p_GBallCentre_m.x, b.p_GBallCentre_m.y, b.p_GBallCentre_m.z};
  j["tee_length_in"] = units::mToIn(TeeSetup::lengthForBallBottomHeight_m(b.tee_height_m));
  j["peak_clubhead_speed_mph"] = units::mpsToMph(b.peak_clubhead_speed_mps);
  j["max_constraint_error_m"] = b.max_loop_error_m;
  j["simulated_time_s"] = b.simulated_time_s;
  j["wall_time_s"] = out.wall_s;
  j["best_swing_wall_s"] = b.wall_s;
  nlohmann::json feas;
  nlohmann::json rom = nlohmann::json::object();
  for (int c = 0; c < golfer::kNumCoords; ++c)
    if (b.rom_excess[std::size_t(c)] > 0)
      rom[std::string(golfer::jointTable()[std::size_t(c)].name) + "_" +
          golfer::jointTable()[std::size_t(c)].unit] = b.rom_excess[std::size_t(c)];
  feas["rom_excess"] = rom;
  feas["intersecting_pairs"] = b.intersecting_pairs;
  feas["intersection_time_s"] = b.intersection_time_s;
  feas["max_ground_penetration_m"] = b.max_ground_penetration_m;
  feas["hip_raise_m"] = b.hip_raise_m;   // Sec. 3.5.3 item 3: the posture the swing was judged from
  feas["min_window_distance_m"] = b.min_window_distance_m;
  feas["max_shaft_range_fraction"] = b.max_shaft_range_fraction;
  feas["window_points"] = b.window_points;
  j["feasibility"] = feas;
  nlohmann::json sched;
  const ScheduleSpace space;
  const auto x = space.toVector(out.schedule);
  for (std::size_t i = 0; i < x.size(); ++i) sched[space.variables()[i].name] = x[i];
  j["schedule"] = sched;
  if (o.robustness.enabled) {
    // The answer's draws (robust_cost.h): the cost above is their mean.
    const RobustEvaluation& r = out.robust;
    nlohmann::json rj = robustnessJson(o.robustness);
    rj["scored"] = r.scored;
    rj["nominal_cost"] = b.cost;
    rj["mean_draw_cost_yd"] = r.mean_draw_cost_yd;
    rj["counts"] = {{"struck", r.struck}, {"off_face", r.off_face}, {"missed", r.missed}, {"errors", r.errors}};
    rj["struck_mean_carry_yd"] = r.struck_mean_carry_yd;
    rj["struck_carry_sd_yd"] = r.struck_carry_sd_yd;
    nlohmann::json draws = nlohmann::json::array();
    for (const RobustDraw& d : r.draws)
      draws.push_back({{"strike", d.strike}, {"cost_yd", d.cost_yd}, {"carry_yd", d.carry_yd},
                       {"offline_yd", d.offline_yd}, {"clubhead_speed_mph", d.clubhead_speed_mph},
                       {"sequencing_clamps", d.sequencing_clamps}});
    rj["draws"] = draws;
    j["robustness"] = rj;
  }
  if (!out.steps.empty()) {
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t i = 0; i < out.steps.size(); ++i) {
      const OptimizeOutcome::Step& st = out.steps[i];
      const ContinuationStep& c = o.continuation.at(i);  // the options the step ran with
      steps.push_back({{"shoulder_total_Nm", st.shoulder_total_torque_Nm},
                       {"share", c.share},
                       {"global_share", c.global_share},
                       {"initial_step", c.initial_step},
                       {"explore_share", c.explore_share},
                       {"restarts", c.restarts},
                       {"search_accuracy", c.searchAccuracyOr(setup.swing.accuracy)},
                       {"evaluations", st.evaluations},
                       {"cached_evaluations", st.cached_evaluations},
                       {"wall_time_s", st.wall_s},
                       {"cost", st.cost},
                       {"cost_level", costLevelName(st.best.level)},
                       {"clubhead_speed_mph", units::mpsToMph(st.best.delivery.clubhead_speed_mps)},
                       {"carry_yd", st.best.carry_yd},
                       {"offline_yd", st.best.offline_yd}});
    }
    j["continuation"] = steps;
  }
  return jsonText(j, 2) + "\n";
}

std::string stopReasonText(const std::string& code) {
  if (code == "max_evaluations") return "the evaluation budget was spent";
  if (code == "tolerance_f") return "converged (a generation's costs within 0.001)";
  if (code == "tolerance_x") return "converged (the search's spread below 1e-5 of the box)";
  if (code == "stall_generations") return "no improvement for the stall generations";
  if (code == "minimum_mesh") return "converged (the poll step below the minimum mesh)";
  if (code == "start point") return "only the start point was scored";
  if (code.empty()) return "not run (no budget left)";
  return code;
}

std::string budgetWarning(int budget, int round_budget, int population, const std::string& algorithm) {
  if (round_budget >= population) return "";
  return "warning: a budget of " + std::to_string(budget) + " evaluations leaves each full-cost round " +
         std::to_string(std::max(0, round_budget)) + ", less than one " + (algorithm == "cmaes" ? "CMA-ES" : "GA") +
         " generation (" + std::to_string(population) +
         "): the search cannot move from its start point; raise --max-evals (or optimize.max_evals)";
}

OptimizeProgressSink consoleProgress() {
  // One meter a run; a sweep's next variant starts a new one.
  auto meter = std::make_shared<std::unique_ptr<ProgressMeter>>();
  return [meter](const OptimizeProgress& p) {
    if (p.finished) {
      if (*meter) (*meter)->finish();
      meter->reset();
      return;
    }
    if (!*meter) *meter = std::make_unique<ProgressMeter>("optimize", "evals");
    char detail[200];
    std::snprintf(detail, sizeof detail, "%s  best %.2f (%s)  carry %.1f yd  offline %.1f yd  clubhead %.1f mph",
                  p.stage.c_str(), p.best_cost, costLevelName(p.best.level), p.best.carry_yd, p.best.offline_yd,
                  units::mpsToMph(p.best.delivery.clubhead_speed_mps));
    (*meter)->update(p.evaluations, p.max_evaluations, detail);
  };
}

}  // namespace golfdrive::scenarios
