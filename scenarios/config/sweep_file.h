#pragma once
/// @file
/// The sweep file format (task sweep): one what-if experiment (thesis
/// Chapter 5) as a list of variants of one base scenario.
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
/// A variant's scenario is made by config/sweep_variant.h; tasks/sweep_task.h
/// runs them.

#include <string>
#include <utility>
#include <vector>

#include "scenarios/config/yaml_reader.h"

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

/// Reads a sweep scenario's keys from its loaded top level (`root`, whose
/// task config/scenario.cpp has read as sweep; `sha256` of the file's bytes); `base_dir` resolves `base`.
/// Reads the base file. Throws InputError naming the file, line and key.
SweepScenario readSweepScenario(const YamlMap& root, const std::string& sha256, const std::string& base_dir);

}  // namespace golfdrive::scenarios
