// The registry of named aerodynamic models (ballflight.h). Adding a model is
// adding an entry here; a scenario picks it by name.
#include <utility>

#include "ballflight/ballflight.h"
#include "core/input_error.h"

namespace golfdrive::ballflight {
namespace {

struct NamedModel {
  const char* name;
  AeroModel model;
};

AeroModel vacuum() {
  AeroModel m;
  m.drag[0] = m.drag[1] = m.drag[2] = 0.0;
  m.lift[0] = m.lift[1] = m.lift[2] = 0.0;
  m.spin_decay_coefficient = 0.0;
  return m;
}

const std::vector<NamedModel>& registry() {
  static const std::vector<NamedModel> models = {
      // Thesis Eq. 3.15: fitted to 832 GCQuad/FlightScope shots (Pro V1 2021).
      {"thesis", AeroModel{}},
      // No aerodynamic loads at all: the vacuum parabola (checks, teaching).
      {"vacuum", vacuum()},
  };
  return models;
}

}  // namespace

const std::vector<std::string>& aeroModelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& m : registry()) n.emplace_back(m.name);
    return n;
  }();
  return names;
}

AeroModel aeroModel(std::string_view name) {
  for (const auto& m : registry())
    if (name == m.name) return m.model;
  throw InputError("unknown aerodynamic model '" + std::string(name) + "' (known: " + knownNames(aeroModelNames()) + ")");
}

}  // namespace golfdrive::ballflight
