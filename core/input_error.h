#pragma once
/// @file
/// The one exception type for bad user input (a YAML key, a CSV row, a CLI
/// option, a physically impossible parameter). The CLI turns it into a
/// message on stderr and exit code 2; anything else is a bug (exit 1).
#include <stdexcept>
#include <string>
#include <vector>

namespace golfdrive {

class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// "a, b, c": the known names a message about an unknown one lists.
inline std::string knownNames(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

/// The entry of `entries` (each with a `name`) called `name`; InputError
/// "unknown <what> 'name' (known: ...)" otherwise.
template <class Entries>
const auto& findNamed(const Entries& entries, const std::string& name, const std::string& what) {
  std::vector<std::string> known;
  for (const auto& e : entries) {
    if (e.name == name) return e;
    known.emplace_back(e.name);
  }
  throw InputError("unknown " + what + " '" + name + "' (known: " + knownNames(known) + ")");
}

/// Exit code for bad input, shared by every command.
inline constexpr int kExitBadInput = 2;

}  // namespace golfdrive
