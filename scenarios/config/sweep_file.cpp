// The sweep file format (sweep_file.h): its keys, variants and the
// thesis's numbers.
#include "scenarios/config/sweep_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "core/input_error.h"
#include "core/text_file.h"

namespace golfdrive::scenarios {
namespace fs = std::filesystem;

const std::vector<std::string>& sweepKeyNames() {
  static const std::vector<std::string> keys = {
      "clubhead_speed_mph", "attack_angle_deg", "club_path_deg",    "face_angle_deg",
      "ball_speed_mph",     "launch_angle_deg", "launch_direction_deg", "backspin_rpm",
      "sidespin_rpm",       "carry_yd",         "offline_yd",       "tee_length_in",
      "ball_x_m",           "ball_z_m",         "cost",             "evaluations"};
  return keys;
}

namespace {

int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 1; }

std::string at(const std::string& source, int line) { return source + ":" + std::to_string(line); }

// ---- The sweep file --------------------------------------------------------

// A variant's name becomes a folder name: a portable, unambiguous one.
void checkVariantName(const std::string& name, const std::string& where) {
  const bool safe = !name.empty() && name.size() <= 64 && std::isalnum(static_cast<unsigned char>(name[0])) &&
                    std::all_of(name.begin(), name.end(), [](char c) {
                      return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
                    });
  if (!safe)
    throw InputError(where + ": key 'variants.name': '" + name +
                     "' cannot name a folder: use 1-64 letters, digits, '.', '_' or '-', "
                     "starting with a letter or digit");
}

std::string lowerCase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void checkKeys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& source,
               const std::string& path) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (!allowed.count(it->first.Scalar()))
      throw InputError(at(source, lineOf(it->first)) + ": unknown key '" + path + "." + it->first.Scalar() + "'");
}

std::vector<std::pair<std::string, double>> readThesisNumbers(const YAML::Node& map, const std::string& source) {
  if (!map.IsMap()) throw InputError(at(source, lineOf(map)) + ": key 'variants.thesis': expected a mapping of keys");
  std::vector<std::pair<std::string, double>> out;
  const auto& known = sweepKeyNames();
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string where = at(source, lineOf(it->first)) + ": key 'variants.thesis." + key + "'";
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw InputError(where + ": not a compared key (one of: " + knownNames(known) + ")");
    }
    const std::string& s = it->second.IsScalar() ? it->second.Scalar() : std::string();
    const std::optional<double> v = parseDecimal(s);
    if (!v) throw InputError(where + ": expected a number, got '" + echoText(s) + "'");
    out.emplace_back(key, *v);
  }
  return out;
}

SweepVariant readVariant(const YAML::Node& node, const std::string& source) {
  if (!node.IsMap()) throw InputError(at(source, lineOf(node)) + ": key 'variants': each variant is a mapping");
  checkKeys(node, {"name", "set", "thesis"}, source, "variants");
  SweepVariant v;
  if (!node["name"] || !node["name"].IsScalar())
    throw InputError(at(source, lineOf(node)) + ": key 'variants.name': required key is missing (a string)");
  v.name = node["name"].Scalar();
  v.line = lineOf(node["name"]);
  checkVariantName(v.name, at(source, v.line));
  if (const YAML::Node set = node["set"]) {
    if (!set.IsMap())
      throw InputError(at(source, lineOf(set)) + ": key 'variants.set': expected a mapping of dotted keys");
    for (auto it = set.begin(); it != set.end(); ++it)
      v.set.push_back({it->first.Scalar(), YAML::Dump(it->second), lineOf(it->first)});
  }
  if (const YAML::Node thesis = node["thesis"]) v.thesis = readThesisNumbers(thesis, source);
  return v;
}

}  // namespace

SweepScenario readSweepScenario(const YamlMap& root, const std::string& sha256, const std::string& base_dir) {
  const std::string& source_name = root.sourceName();
  SweepScenario sweep;
  sweep.source_name = source_name;
  sweep.sha256 = sha256;
  sweep.name = root.text("name", "");
  sweep.description = root.text("description", "");
  sweep.thesis_source = root.text("thesis_source", "");
  fs::path base = root.text("base");
  if (base.is_relative() && !base_dir.empty()) base = fs::path(base_dir) / base;
  sweep.base_path = base.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(sweep.base_path, ec)) root.fail("base", "no such file: " + echoText(sweep.base_path));
  if (!root.has("variants")) root.fail("variants", "required key is missing (a sequence of variants)");
  root.finish();

  sweep.base_text = readInputFile(sweep.base_path, root.where("base") + ": cannot open '" + sweep.base_path + "'");
  const std::string base_task = YamlMap::loadString(sweep.base_text, sweep.base_path).text("task", "flight");
  if (base_task != "simulate" && base_task != "optimize")
    root.fail("base", sweep.base_path + " must be a task simulate or optimize scenario, not task " + base_task);

  const YAML::Node variants = root.node("variants");
  if (!variants.IsSequence() || variants.size() == 0)
    root.fail("variants", "expected a sequence of one or more variants");
  std::set<std::string> names;
  for (const auto& node : variants) {
    SweepVariant v = readVariant(node, source_name);
    // Unique on a case-insensitive file system too.
    if (!names.insert(lowerCase(v.name)).second)
      throw InputError(at(source_name, v.line) + ": key 'variants.name': '" + v.name +
                       "' names two variants (their folders would clash)");
    sweep.variants.push_back(std::move(v));
  }
  return sweep;
}

}  // namespace golfdrive::scenarios
