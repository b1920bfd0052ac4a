#pragma once
// The message of the InputError that `f` throws, or "no InputError": for
// tests that check what a bad input is told.
#include <functional>
#include <string>

#include "core/input_error.h"

namespace golfdrive::testing_util {

inline std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

}  // namespace golfdrive::testing_util
