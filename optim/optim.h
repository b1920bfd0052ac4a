#pragma once
/// @file
/// optim: generic numerical machinery that knows nothing of golf:
/// deterministic parallel evaluation, least-squares fitting and model
/// selection, and the CMA-ES optimiser with checkpoints.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace golfdrive::optim {

/// Calls task(i) for every i in [0, count), on `threads` worker threads
/// (1 = the calling thread only). Each worker takes the next unclaimed
/// index (dynamic scheduling: tasks of uneven cost keep both cores busy),
/// so which thread runs an index depends on timing: a task's result must
/// depend only on its index. If tasks throw, the exception of the lowest
/// failing index is rethrown after all workers stop (indices below a
/// failure still run, those above it may be skipped).
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& task);

/// parallelFor that also passes the worker (0 .. threads−1) running each
/// task, so callers can keep per-worker state (one simulation system per
/// thread). That state must not change a task's result: which worker runs
/// an index depends on timing.
void parallelForWorkers(std::size_t count, int threads,
                        const std::function<void(std::size_t index, int worker)>& task);

/// Number of hardware threads this process may use (at least 1): the
/// machine's, divided among the processes of an MPI run on the same node.
int hardwareThreads();

}  // namespace golfdrive::optim

// ---------------------------------------------------------------------------
// Processes: one run spread over the ranks of an MPI job (docs/cluster.md).
// Every process runs the same program on the same inputs; the loops below
// split their items over the processes and give every process all results,
// so each one goes on identically. Process 0 (the root) alone writes files.

namespace golfdrive::optim {

/// Joins the MPI job for the lifetime of the object when the program was
/// built with MPI and started by a launcher (mpirun, srun --mpi=pmix);
/// otherwise the run is one process. One per program, in main().
class ProcessGroup {
public:
  ProcessGroup(int& argc, char**& argv);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;
};

int processRank();        ///< 0 .. processCount()−1; 0 without MPI
int processCount();       ///< 1 without MPI
bool isRootProcess();     ///< rank 0: the process that writes files and prints
bool builtWithMpi();

/// Ends every process of the run with `exit_code` (MPI_Abort): for a
/// failure that only some processes saw, after which the others would wait
/// for ever. Returns when the run is one process.
void abortAllProcesses(int exit_code);

/// The root's value on every process (a decision the root makes from files
/// only it may trust, e.g. whether a checkpoint exists yet).
bool rootDecides(bool value);
std::string rootDecides(const std::string& value);

/// The text of a file as the root reads it ("" and false when it is absent).
bool readFileOnRoot(const std::string& path, std::string& text);

/// How an item's result travels between processes: `encode` on the
/// process that computed item i, `decode` on every other.
struct ItemTransfer {
  std::function<std::string(std::size_t index)> encode;
  std::function<void(std::size_t index, const std::string& bytes)> decode;
};

/// parallelForWorkers over all processes: each process runs items on its
/// `threads` workers, taking the next unclaimed index from the root as a
/// worker frees up (so which process runs an item depends on timing: its
/// result must depend only on its index), then every process receives the
/// others' results through `transfer`. Every item is attempted; a failure
/// anywhere is the lowest failing index's, rethrown on every process (its
/// own exception where it happened, a std::runtime_error with the same
/// message elsewhere). With one process it is parallelForWorkers, and
/// `transfer` is not used.
void distributedFor(std::size_t count, int threads, const std::function<void(std::size_t, int)>& task,
                    const ItemTransfer& transfer);

/// A little-endian byte record of numbers and texts, for ItemTransfer.
class ByteWriter {
public:
  ByteWriter& real(double v);
  ByteWriter& integer(long long v);
  ByteWriter& text(const std::string& s);
  ByteWriter& reals(const std::vector<double>& v);
  const std::string& bytes() const { return m_bytes; }

private:
  std::string m_bytes;
};

class ByteReader {
public:
  explicit ByteReader(std::string bytes) : m_bytes(std::move(bytes)) {}
  double real();
  long long integer();
  std::string text();
  std::vector<double> reals();

private:
  std::string m_bytes;
  std::size_t m_at = 0;
};

}  // namespace golfdrive::optim

// ---------------------------------------------------------------------------
// Fitting and model selection over generic residual problems.

namespace golfdrive::optim {

/// Residuals of a least-squares problem at parameter vector x (fixed length
/// across calls). Must be deterministic; may be called from one thread only.
using ResidualFunction = std::function<std::vector<double>(const std::vector<double>& x)>;

/// A bounded least-squares problem: minimise ½ Σ r_i(x)² with lower <= x <= upper.
struct LeastSquaresProblem {
  ResidualFunction residuals;
  std::vector<double> start;
  std::vector<double> lower;
  std::vector<double> upper;
  /// Forward-difference step of each parameter (absolute); <= 0 picks
  /// 1e-6·max(1, |x|).
  std::vector<double> step;
  /// Optional: the residuals of several points at once (the Jacobian's
  /// forward-difference points, one per parameter), so a caller can
  /// evaluate them in parallel (parallelForWorkers). Must equal calling
  /// `residuals` on each point; empty: `residuals` one point at a time.
  std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>& points)> batch_residuals;
};

struct LeastSquaresSettings {
  int max_iterations = 40;
  double relative_cost_tolerance = 1e-9;   ///< stop when the cost falls by less
  double step_tolerance = 1e-10;           ///< stop when the scaled step is smaller
};

struct LeastSquaresResult {
  std::vector<double> x;
  double cost = 0.0;                   ///< ½ Σ r²
  std::size_t residual_count = 0;
  int iterations = 0;
  int evaluations = 0;
  /// (JᵀJ)⁻¹ at the solution, row-major p×p: times the residual variance it
  /// is the Gauss–Newton (Hessian) covariance of x. Bound-active parameters
  /// keep their row and column.
  std::vector<double> inverse_normal_matrix;
  bool converged = false;
};

/// Levenberg–Marquardt (Marquardt 1963 diagonal scaling) with forward-
/// difference Jacobians, projected onto the bounds. Throws std::invalid_argument
/// for inconsistent sizes or start outside the bounds.
LeastSquaresResult levenbergMarquardt(const LeastSquaresProblem& problem,
                                      const LeastSquaresSettings& settings = {});

/// Fold of each of `count` items for k-fold cross-validation: a seeded
/// permutation split into k nearly equal folds (values 0..k-1).
std::vector<int> kFoldAssignment(std::size_t count, int folds, std::uint64_t seed);

/// Paired comparison of per-item losses a_i and b_i (same items): the
/// z statistic of mean(a − b) / (sd(a − b)/√n). Positive when b is lower.
double pairedZ(const std::vector<double>& a, const std::vector<double>& b);

/// Standard normal quantile Φ⁻¹(p), 0 < p < 1 (Acklam's rational
/// approximation refined by one Halley step; |error| < 1e-12).
double normalQuantile(double p);

/// One-sided critical z for a family of `comparisons` tests at family-wise
/// level `alpha` (Bonferroni): Φ⁻¹(1 − alpha/comparisons).
double bonferroniCriticalZ(double alpha, int comparisons);

/// The verdict of a catalog of candidate models scored against a baseline
/// on the same held-out items (per-item losses, lower is better): each
/// candidate's one-sided paired z against the baseline, significant above
/// bonferroniCriticalZ(alpha, K); the cause is the significant candidate
/// with the lowest mean loss (−1: none), compared with the runner-up (the
/// lowest mean loss among the others) by the same test.
struct CatalogVerdict {
  double critical_z = 0.0;
  std::vector<double> z;
  std::vector<bool> significant;
  int cause = -1;
  int runner_up = -1;
  double z_vs_runner_up = 0.0;
  bool distinct_from_runner_up = false;
};
CatalogVerdict catalogVerdict(const std::vector<double>& baseline_loss,
                              const std::vector<std::vector<double>>& candidate_loss, double family_alpha);

/// Gaussian-likelihood information criteria of a least-squares fit with
/// n residuals, k free parameters and residual sum of squares rss:
/// AIC = n ln(rss/n) + 2k, BIC = n ln(rss/n) + k ln n.
double akaikeCriterion(double rss, std::size_t n, int k);
double bayesianCriterion(double rss, std::size_t n, int k);

/// Pearson correlation of x and y (0 when either is constant).
double correlation(const std::vector<double>& x, const std::vector<double>& y);

// ---------------------------------------------------------------- CMA-ES
/// Objective of a minimisation: f(x) for a candidate x, evaluated on worker
/// `worker` (0 .. threads−1), so a caller can keep one simulation system
/// per worker. Must return a finite number (a penalty for infeasible x).
using WorkerObjective = std::function<double(const std::vector<double>& x, int worker)>;

/// What a caller keeps of an evaluation besides its value (a simulation's
/// outputs for its own history), carried to the other processes of an MPI
/// run: `encode(x)` on the process that evaluated x, `decode(x, bytes)` on
/// every other. Empty: nothing to carry.
struct EvaluationRecord {
  std::function<std::string(const std::vector<double>& x)> encode;
  std::function<void(const std::vector<double>& x, const std::string& bytes)> decode;
};

/// Box bounds, lower[i] < upper[i].
struct Box {
  std::vector<double> lower, upper;
};

struct CmaesOptions {
  int population = 0;              ///< λ; 0: 4 + ⌊3 ln n⌋ (Hansen 2016)
  double initial_step = 0.3;       ///< σ0 as a fraction of each variable's range
  unsigned long long seed = 1;
  int max_evaluations = 2000;
  double tolerance_f = 1e-10;      ///< stop when the generation's f range falls below it
  double tolerance_x = 1e-9;       ///< stop when σ·max√C_ii (range-normalised) falls below it
  int threads = 1;
  /// Checkpoint file ("" = none): the full state after every generation
  /// plus every evaluation as it finishes, so a killed run resumes without
  /// repeating an evaluation.
  std::string checkpoint_path;
  bool resume = false;             ///< continue from checkpoint_path
  EvaluationRecord record;
};

struct Evaluation {
  int generation;
  int index;                       ///< within its generation
  std::vector<double> x;
  double f;
};

struct MinimizeResult {
  std::vector<double> x_best;
  double f_best = 0.0;
  int evaluations = 0;
  int generations = 0;
  /// Of `evaluations`, those whose value was taken from the search's own
  /// history instead of calling f (the pattern search's cache); they are
  /// counted as evaluations, so the cache changes the cost, never the path.
  int cached_evaluations = 0;
  std::string stop_reason;
  std::vector<Evaluation> history;  ///< every evaluation, in order
};

/// A result as JSON text (a finished stage's record, format
/// "golfdrive-optimize-stage-1"), and back. Non-finite values (f_best is
/// +inf when nothing was evaluated) are the strings "inf", "-inf", "nan":
/// JSON has no infinity and a null would not read back as a number.
/// resultFromJson throws std::runtime_error for text that is not one.
std::string resultToJson(const MinimizeResult& r);
MinimizeResult resultFromJson(const std::string& text);

/// Called after each generation with the evaluations so far and the best.
using ProgressCallback = std::function<void(const MinimizeResult& so_far)>;

/// CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016) with
/// (μ/μ_w, λ) recombination, cumulative step-size adaptation and rank-one
/// plus rank-μ covariance updates, in range-normalised coordinates. Bounds:
/// a candidate outside the box is evaluated at its projection onto the box
/// plus a quadratic penalty on the distance (so the search is pushed back
/// inside). Candidates are drawn from one seeded generator before a
/// generation is evaluated in parallel: the result depends on the seed,
/// never on the thread count.
MinimizeResult minimizeCmaes(const WorkerObjective& f, const std::vector<double>& x0, const Box& box,
                             const CmaesOptions& options, const ProgressCallback& progress = {});

// ---------------------------------------------------------------- pattern search

struct PatternSearchOptions {
  double initial_mesh = 0.05;      ///< poll step as a fraction of each variable's range
  double minimum_mesh = 1e-6;      ///< stop when the mesh falls below it
  double expansion = 2.0;          ///< mesh growth after a successful poll
  double contraction = 0.5;        ///< mesh shrink after a failed poll
  int max_evaluations = 2000;
  int threads = 1;
  std::string checkpoint_path;     ///< as CmaesOptions: state per poll plus an evaluation journal
  bool resume = false;
  EvaluationRecord record;
  /// A poll point already evaluated (exactly the same x) takes its value
  /// from the history instead of calling f again (MATLAB patternsearch's
  /// Cache option). f must be a function of x alone.
  bool cache = true;
};

/// Generalised pattern search (compass search, Torczon 1997; Kolda, Lewis &
/// Torczon 2003): polls the 2n points x ± Δ e_i (range-normalised, inside
/// the box), all of them, in parallel; moves to the best improving point
/// and expands Δ, or contracts Δ when none improves. A complete poll makes
/// the path independent of the thread count. After a contraction and an
/// expansion a poll revisits the point behind its new centre, and a
/// variable on a bound repeats its cut step: the cache evaluates such a
/// point once.
MinimizeResult minimizePatternSearch(const WorkerObjective& f, const std::vector<double>& x0,
                                     const Box& box, const PatternSearchOptions& options,
                                     const ProgressCallback& progress = {});

/// An objective that may stop early: called with `bound`, once it has
/// proved f(x) > bound it may return any v with bound < v ≤ f(x) instead of
/// f(x) (an expensive simulation that has gone infeasible need not run on).
using BoundedObjective =
    std::function<double(const std::vector<double>& x, int worker, double bound)>;

/// The pattern search with an early-stopping objective: each poll point is
/// bounded by the poll centre's value. A point that cannot beat the centre
/// cannot move the search, so the path (every point, and every accepted
/// value) is the one f's exact values would give; only the recorded values
/// of the points stopped early differ.
MinimizeResult minimizePatternSearch(const BoundedObjective& f, const std::vector<double>& x0,
                                     const Box& box, const PatternSearchOptions& options,
                                     const ProgressCallback& progress = {});

// ---------------------------------------------------------------- genetic algorithm

struct GeneticOptions {
  int population = 0;              ///< 0: max(20, 2n)
  int elite = 0;                   ///< survivors copied unchanged; 0: ⌈0.05·population⌉ (MATLAB ga's default)
  int tournament_size = 2;
  double crossover_fraction = 0.8; ///< children by crossover; the rest by mutation only (MATLAB ga's default)
  double blend_alpha = 0.5;        ///< BLX-α crossover (Eshelman & Schaffer 1993)
  double mutation_scale = 0.1;     ///< Gaussian σ as a fraction of each range, at generation 0
  double mutation_shrink = 1.0;    ///< σ falls linearly to (1 − shrink)·σ0 over the budget (MATLAB's mutationgaussian)
  unsigned long long seed = 1;
  int max_evaluations = 2000;
  /// Stop when the best value improved by less than stall_tolerance·(1 + |f|)
  /// over the last stall_generations generations.
  int stall_generations = 50;
  double stall_tolerance = 1e-6;
  int threads = 1;
  std::string checkpoint_path;     ///< as CmaesOptions
  bool resume = false;
  EvaluationRecord record;
};

/// Real-coded generational genetic algorithm: tournament selection, blend
/// (BLX-α) crossover, Gaussian mutation, elitism; genes stay inside the box
/// (children are clipped to it). The first population is x0 plus uniform
/// draws in the box. As minimizeCmaes, a generation is drawn from one
/// seeded generator before it is evaluated in parallel: the result depends
/// on the seed, never on the thread count; checkpoints per generation plus
/// the evaluation journal make a killed run resume without repeating work.
MinimizeResult minimizeGenetic(const WorkerObjective& f, const std::vector<double>& x0, const Box& box,
                               const GeneticOptions& options, const ProgressCallback& progress = {});

}  // namespace golfdrive::optim
