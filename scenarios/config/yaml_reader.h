#pragma once
/// @file
/// Strict reading of YAML parameter files. Every key carries its unit in its
/// name (`ball_speed_mph`, `tee_length_in`); a reader asks for each key with
/// the range it accepts, and any problem -- an unknown key, a missing
/// required key, a wrong type, a value out of range -- throws InputError
/// whose message names the file, the line, the key path and the expected
/// range. Nothing is clamped or silently replaced.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace YAML {
class Node;
}

namespace golfdrive::scenarios {

/// Closed range [min, max] with the unit shown in messages.
struct Range {
  double min;
  double max;
};
/// An SI range [min_m, max_m] in inches, for a key in inches: rounded to
/// 1e-9 in so that a limit defined as inToM(48) reads back as 48, not
/// 47.99999999999999.
Range inchesRange(double min_m, double max_m);

/// A YAML mapping being read. Keys that are read are marked; finish()
/// rejects those that were never asked for (typos, unsupported options).
class YamlMap {
public:
  /// Parses a file; throws InputError with the file name and line on a
  /// syntax error, or when the top level is not a mapping.
  static YamlMap loadFile(const std::string& path);
  /// Parses text; `source_name` is what messages call it (a file name).
  static YamlMap loadString(const std::string& text, const std::string& source_name);

  ~YamlMap();
  YamlMap(YamlMap&&) noexcept;
  YamlMap& operator=(YamlMap&&) noexcept;

  bool has(const std::string& key) const;
  /// True when `key` is present and holds a mapping (a section inline),
  /// false for a scalar (e.g. a file name) or when absent.
  bool isMap(const std::string& key) const;

  double number(const std::string& key, Range range) const;
  double number(const std::string& key, Range range, double default_value) const;
  int integer(const std::string& key, Range range, int default_value) const;
  bool boolean(const std::string& key, bool default_value) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& default_value) const;
  /// A string that must be one of `allowed`.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& default_value) const;
  /// A sequence of three numbers, each within `range`.
  Vec3 vector3(const std::string& key, Range range, Vec3 default_value) const;
  /// A sequence of numbers, each within `range`; its length within [min, max].
  std::vector<double> numbers(const std::string& key, Range range, size_t min_count,
                              size_t max_count) const;

  YamlMap map(const std::string& key) const;
  std::optional<YamlMap> optionalMap(const std::string& key) const;
  /// A sequence of mappings, its length within [min, max]; messages call
  /// the i-th (1-based) `key[i]`.
  std::vector<YamlMap> maps(const std::string& key, size_t min_count, size_t max_count) const;

  /// The raw node at `key` (marked read; a null node when absent), for a
  /// format whose structure the typed readers above do not cover (a sweep's
  /// variants and their `set` overrides, config/sweep_file.h).
  YAML::Node node(const std::string& key) const;

  /// Throws for the first key present in this map that nothing asked for.
  void finish() const;

  /// "file:line: key 'a.b'" prefix for a message about `key` (or the map).
  std::string where(const std::string& key = "") const;
  /// Throws InputError "where(key): message".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const std::string& sourceName() const;

private:
  struct Impl;
  explicit YamlMap(std::shared_ptr<Impl> impl);
  /// A section of this map at key path `path` (line `line` in messages).
  YamlMap child(const std::string& path, int line, const YAML::Node& node) const;
  static void finishImpl(const Impl& impl);
  std::shared_ptr<Impl> m_impl;
};

}  // namespace golfdrive::scenarios
