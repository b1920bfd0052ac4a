// The registry of named impact models (impact.h). Adding a model is adding
// an entry here; a scenario or the CLI picks it by name.
#include "core/input_error.h"
#include "core/units.h"
#include "impact/impact.h"
#include "impact/solver.h"

namespace golfdrive::impact {
namespace {

const std::vector<ImpactModel>& registry() {
  static const std::vector<ImpactModel> models = {
      // Danaei et al. (2020), the thesis's impact model (Section 3.3): the
      // ball's centre of mass moved about 0.5 mm toward the sole and
      // 0.07 mm toward the heel of the contact point (cut backspin and
      // sidespin errors by about 85 %), and "less than 3 g" added to the
      // head for the shaft's share of the impact; 2.5 g is taken here
      // (the paper correlates it with shaft mass and gives no single value).
      {"petersen_mcphee_adjusted", &detail::solveImpulseMomentum,
       ImpactAdjustments{units::mmToM(-0.5), units::mmToM(-0.07), units::gToKg(2.5)}},
      // Petersen & McPhee (2009) as published: no adjustments.
      {"petersen_mcphee", &detail::solveImpulseMomentum, ImpactAdjustments{}},
  };
  return models;
}

}  // namespace

const std::vector<std::string>& impactModelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& m : registry()) n.push_back(m.name);
    return n;
  }();
  return names;
}

ImpactModel impactModel(const std::string& name) {
  for (const auto& m : registry())
    if (m.name == name) return m;
  throw InputError("unknown impact model '" + name + "' (known: " + knownNames(impactModelNames()) + ")");
}

}  // namespace golfdrive::impact
