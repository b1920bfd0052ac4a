#pragma once
/// @file
/// A named model extension's parameters: what a module (ballflight/,
/// impact/) lists beside the models it extends, for a diagnosis to fit
/// (scenarios/diagnose). Each parameter's baseline is the value at which
/// the extension changes nothing; its bounds are what is physically
/// plausible, so a fit cannot wander into an unphysical model.
#include <string>
#include <vector>

namespace golfdrive {

/// One fitted parameter, in the units of its key.
struct ExtensionParameter {
  std::string key;                ///< e.g. "wind_x_mps" (unit in the name)
  double baseline = 0.0;          ///< the value at which the extension has no effect
  double lower = 0.0, upper = 0.0;
  double difference_step = 1e-4;  ///< forward-difference step for the Jacobian
};

}  // namespace golfdrive
