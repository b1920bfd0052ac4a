// Checks every model extension's parameter list must pass
// (core/extension.h): keys unique across the module, the baseline strictly
// inside the bounds, a positive difference step.
#pragma once
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/extension.h"

namespace golfdrive::test_support {

/// The names and keys a module's extensions have used so far.
struct SeenNames {
  std::set<std::string> names, keys;
};

inline void expectWellFormed(const std::string& name, const std::vector<ExtensionParameter>& parameters,
                             SeenNames& seen) {
  EXPECT_TRUE(seen.names.insert(name).second) << name << " used twice";
  EXPECT_FALSE(parameters.empty()) << name;
  std::set<std::string>& keys = seen.keys;
  for (const ExtensionParameter& q : parameters) {
    EXPECT_TRUE(keys.insert(q.key).second) << q.key << " used twice";
    EXPECT_LT(q.lower, q.baseline) << q.key;
    EXPECT_GT(q.upper, q.baseline) << q.key;
    EXPECT_GT(q.difference_step, 0.0) << q.key;
  }
}

/// The parameters at their baselines (the extension switched off).
inline std::vector<double> baselineValues(const std::vector<ExtensionParameter>& parameters) {
  std::vector<double> v;
  for (const ExtensionParameter& q : parameters) v.push_back(q.baseline);
  return v;
}

/// The baselines with parameter k moved half-way to its upper bound.
inline std::vector<double> halfwayToUpper(const std::vector<ExtensionParameter>& parameters, std::size_t k) {
  std::vector<double> v = baselineValues(parameters);
  v[k] = 0.5 * (parameters[k].baseline + parameters[k].upper);
  return v;
}

}  // namespace golfdrive::test_support
