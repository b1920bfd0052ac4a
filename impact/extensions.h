#pragma once
/// @file
/// The impact model's named extensions: properties of the clubhead that a
/// fitting session cannot see but that shape every launch (COR, CG
/// position, bulge). Baselines are impact::Clubhead's defaults.

#include <string>
#include <vector>

#include "core/extension.h"
#include "impact/impact.h"

namespace golfdrive::impact {

struct HeadExtension {
  std::string name;
  std::string description;
  std::vector<ExtensionParameter> parameters;
  /// Applies `values` (in the order of `parameters`) to a clubhead.
  void (*apply)(const double* values, Clubhead& head);
};

/// Every extension, in a fixed order (a diagnosis reports them so).
const std::vector<HeadExtension>& headExtensions();

}  // namespace golfdrive::impact
