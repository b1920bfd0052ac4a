#pragma once
/// @file
/// A sweep's variant as a scenario: the base file's YAML with the variant's
/// `set` overrides applied (config/sweep_file.h), parsed as any scenario
/// with FILE paths still relative to the base's folder.

#include <cstddef>
#include <string>

#include "scenarios/config/scenario.h"
#include "scenarios/config/sweep_file.h"

namespace golfdrive::scenarios {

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

}  // namespace golfdrive::scenarios
