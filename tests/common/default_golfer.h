#pragma once
// Shared by the golfer-level tests: the default golfer's rigid default
// driver and its address pose (solved once per test program).
#include "golfer/golfer.h"
#include "shaft/shaft.h"

namespace golfdrive::golfer::test_support {

inline const shaft::RigidClub& defaultRigidClub() {
  static const shaft::RigidClub c{shaft::ClubDescription{}};
  return c;
}

inline const AddressPose& defaultAddress() {
  static const AddressPose p = solveAddress(GolferParams{}, defaultRigidClub(), AddressOptions{});
  return p;
}

}  // namespace golfdrive::golfer::test_support
