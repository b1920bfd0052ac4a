// A sweep's variant as a scenario (sweep_variant.h): the overrides applied
// to the base's YAML tree, and errors reported at the sweep file's lines.
#include "scenarios/config/sweep_variant.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <utility>

#include "core/input_error.h"

namespace golfdrive::scenarios {
namespace fs = std::filesystem;
namespace {

std::string at(const std::string& source, int line) { return source + ":" + std::to_string(line); }

std::vector<std::string> splitKeyPath(const std::string& path, const std::string& where) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (path.empty() || path.back() == '.' ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw InputError(where + ": '" + path + "' is not a dotted key path (e.g. club.length_in)");
  return parts;
}

const char* kindName(const YAML::Node& n) {
  return n.IsSequence() ? "a sequence" : n.IsMap() ? "a mapping" : "a value";
}

// Applies one override to `root` (the base's parsed YAML). yaml-cpp nodes
// are handles: reset() moves the handle, assignment writes into the tree.
void applyOverride(YAML::Node& root, const SweepOverride& o, const std::string& where,
                   const std::string& base_name) {
  const std::vector<std::string> parts = splitKeyPath(o.key_path, where);
  YAML::Node parent;
  parent.reset(root);
  std::string prefix;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    prefix += (i ? "." : "") + parts[i];
    const YAML::Node child = std::as_const(parent)[parts[i]];
    if (!child)
      throw InputError(where + ": '" + prefix + "' is not in the base scenario " + base_name +
                       " (a new key needs its parent map to exist)");
    if (!child.IsMap())
      throw InputError(where + ": '" + prefix + "' is " + kindName(child) + " in the base scenario " +
                       base_name + ", not a mapping of keys");
    parent.reset(child);
  }
  const YAML::Node value = YAML::Load(o.value_yaml);
  if (value.IsNull()) throw InputError(where + ": a value is required");
  const YAML::Node existing = std::as_const(parent)[parts.back()];
  // A sequence stays a sequence; a mapping and a value may replace each
  // other, as the scenario's FILE | {section} keys allow.
  if (existing && existing.IsSequence() != value.IsSequence())
    throw InputError(where + ": expected " + std::string(kindName(existing)) + " as in the base scenario " +
                     base_name + ", got " + kindName(value));
  parent[parts.back()] = value;
}

std::string baseDir(const SweepScenario& sweep) { return fs::path(sweep.base_path).parent_path().string(); }

// The scenario loader's parse with the base's folder for the FILE paths;
// a sweep's variants are drives (task simulate or optimize).
Scenario parseScenarioText(const std::string& text, const std::string& source_name,
                           const std::string& base_dir) {
  Scenario s = parseScenario(text, source_name, base_dir);
  if (s.task != "simulate" && s.task != "optimize")
    throw InputError(source_name + ": key 'task': a sweep's base must be a drive (task simulate or "
                     "optimize), not '" + s.task + "'");
  return s;
}

}  // namespace

std::string variantScenarioText(const SweepScenario& sweep, std::size_t variant, int max_evaluations) {
  const SweepVariant& v = sweep.variants.at(variant);
  YAML::Node root = YAML::Load(sweep.base_text);
  for (const auto& o : v.set)
    applyOverride(root, o, at(sweep.source_name, o.line) + ": variant '" + v.name + "', set '" + o.key_path + "'",
                  sweep.base_path);
  // The run's budget is part of the variant's text, so its hash (resume)
  // tells a 100-evaluation run from a full one.
  if (max_evaluations > 0 && root["task"] && root["task"].Scalar() == "optimize")
    root["optimize"]["max_evals"] = max_evaluations;
  YAML::Emitter out;
  out << YAML::Comment("sweep " + sweep.name + ", variant " + v.name + ": " + sweep.base_path +
                       " with the variant's set") << YAML::Newline << root;
  return std::string(out.c_str()) + "\n";
}

Scenario parseVariantScenario(const SweepScenario& sweep, std::size_t variant, const std::string& text,
                              const std::string& source_name) {
  const SweepVariant& v = sweep.variants.at(variant);
  try {
    return parseScenarioText(text, source_name, baseDir(sweep));
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const auto& o : v.set)
      if (message.find("key '" + o.key_path + "'") != std::string::npos ||
          message.find("key '" + o.key_path + ".") != std::string::npos)
        throw InputError(at(sweep.source_name, o.line) + ": variant '" + v.name + "', set '" + o.key_path +
                         "': " + message);
    throw InputError(at(sweep.source_name, v.line) + ": variant '" + v.name + "' (base " + sweep.base_path +
                     "): " + message);
  }
}

}  // namespace golfdrive::scenarios
