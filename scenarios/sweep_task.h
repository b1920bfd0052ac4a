#pragma once
/// @file
/// The sweep task: one what-if experiment (thesis Chapter 5) as a list of
/// variants of one base scenario, each run in its own folder and compared
/// with the thesis's published numbers.
///
///   name, description            free text
///   task: sweep
///   base: FILE                   a task simulate or optimize scenario,
///                                relative to the sweep file's folder
///   thesis_source: text          optional, printed with the table
///   variants:                    a sequence, in the table's order
///     - name: 44in               unique, letters/digits/'.'/'_'/'-': DIR/<name>/
///       set: {club.length_in: 44}    dotted key paths into the base; each
///                                value replaces that node (a new key needs
///                                its parent map to exist in the base)
///       thesis: {carry_yd: 274}  optional: the published numbers (sweepKeyNames)
///
/// Each variant's scenario is the base's YAML with its `set` applied, parsed
/// as any scenario (FILE paths still relative to the base's folder), written
/// to DIR/<variant>/scenario.yaml and run there like `golfdrive run`. The
/// sweep writes DIR/comparison.csv and DIR/comparison.md.

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/optimize_task.h"
#include "scenarios/scenario.h"

namespace golfdrive::scenarios {

/// One `set` entry of a variant.
struct SweepOverride {
  std::string key_path;    ///< dotted, e.g. "club.length_in"
  std::string value_yaml;  ///< the new value as YAML text
  int line = 0;            ///< of the entry in the sweep file
};

struct SweepVariant {
  std::string name;
  int line = 0;  ///< of the variant's `name` in the sweep file
  std::vector<SweepOverride> set;
  /// The thesis's published numbers, in the file's order.
  std::vector<std::pair<std::string, double>> thesis;
};

struct SweepScenario {
  std::string source_name;  ///< the sweep file
  std::string sha256;       ///< of the sweep file's bytes
  std::string name, description, thesis_source;
  std::string base_path;    ///< resolved against the sweep file's folder
  std::string base_text;    ///< the base file's bytes
  std::vector<SweepVariant> variants;
};

/// The numbers a sweep compares, in its table's order: the delivery, launch
/// and flight keys of conventions.md, the tee's length (in, 0.5 in of it in
/// the ground), the teed ball's X and Z (m, global frame), and for task
/// optimize the best cost and the evaluations.
const std::vector<std::string>& sweepKeyNames();

/// Parses a sweep scenario's text; `base_dir` resolves `base`. Reads the
/// base file. Throws InputError naming the file, line and key.
SweepScenario parseSweepScenario(const std::string& text, const std::string& source_name,
                                 const std::string& base_dir);
SweepScenario loadSweepFile(const std::string& path);

/// The variant's whole scenario as YAML text: the base with its overrides,
/// and for an optimize base with `max_evaluations` > 0 that budget as
/// optimize.max_evals. Throws InputError at the sweep file's line for a key
/// path the base cannot take or a value of another kind than the base's.
std::string variantScenarioText(const SweepScenario& sweep, std::size_t variant,
                                int max_evaluations = 0);

/// Parses a variant's text as a scenario named `source_name`, its FILE
/// paths relative to the base's folder. An error about an overridden key is
/// reported at that `set` entry's line in the sweep file.
Scenario parseVariantScenario(const SweepScenario& sweep, std::size_t variant,
                              const std::string& text, const std::string& source_name);

struct SweepRunOptions {
  bool resume = false;      ///< reuse finished variants, resume unfinished optimisations
  int threads = 0;          ///< > 0: every optimize variant's thread count
  int max_evaluations = 0;  ///< > 0: every optimize variant's budget
  OptimizeProgressSink progress;   ///< an optimize variant's progress
  std::ostream* log = nullptr;     ///< per-variant lines and the final table
};

/// One variant's key numbers (sweepKeyNames order); empty where it has none.
struct SweepRow {
  std::string variant;
  std::vector<std::optional<double>> values;
  bool reused = false;  ///< a finished run found by --resume
};

/// Runs every variant into out_dir/<variant>/ and writes the comparison
/// files. Without `resume`, an out_dir that already holds a sweep's results
/// is an InputError.
std::vector<SweepRow> runSweep(const SweepScenario& sweep, const std::string& out_dir,
                               const SweepRunOptions& options);

/// comparison.csv: variant, every key, then thesis_<key> for each key some
/// variant gives (empty cells where a variant gives none or has none).
std::string comparisonCsv(const SweepScenario& sweep, const std::vector<SweepRow>& rows);
/// comparison.md: one row per key, per variant our value, the thesis's and
/// the difference (ours − thesis).
std::string comparisonMarkdown(const SweepScenario& sweep, const std::vector<SweepRow>& rows);

}  // namespace golfdrive::scenarios
