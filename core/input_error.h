#pragma once
/// @file
/// The one exception type for bad user input (a YAML key, a CSV row, a CLI
/// option, a physically impossible parameter). The CLI turns it into a
/// message on stderr and exit code 2; anything else is a bug (exit 1).
#include <cstdio>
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

/// `text` as a message quotes it: whole when short, else its first 60 bytes
/// (cut at a character boundary) and its length, so that a 1 MiB cell or
/// option does not fill the terminal.
inline std::string echoText(const std::string& text, std::size_t max_bytes = 60) {
  if (text.size() <= max_bytes) return text;
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "... (" + std::to_string(text.size()) + " bytes)";
}

/// A number as a message quotes it: %g (6 significant digits), so that
/// 1e308 reads "1e+308", not a 309-digit std::to_string.
inline std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// Exit code for bad input, shared by every command.
inline constexpr int kExitBadInput = 2;

}  // namespace golfdrive
