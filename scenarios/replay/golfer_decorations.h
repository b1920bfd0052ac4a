#pragma once
/// @file
/// Replay geometry for the golfer's club, which the club models do not
/// decorate: pass it among ReplayRecorder::addFrame's extras, with the ball
/// and the tee, so the club is drawn as a shaft and a head rather than as
/// its inertia ellipsoid.

#include <vector>

namespace SimTK {
class State;
class DecorativeGeometry;
}  // namespace SimTK

namespace golfdrive::golfer {
class GolferSystem;
}

namespace golfdrive::scenarios {

/// The shaft, a 7 mm-radius cylinder (and a 2-pixel line) from the lead
/// grip point to the hosel (as bent at `state`), on the grip body, and a 460 cm^3-sized head
/// (ellipsoid 110 x 60 x 116 mm behind the face centre) on the head body.
/// `state` realized to Position.
std::vector<SimTK::DecorativeGeometry> clubReplayGeometry(const golfer::GolferSystem& golfer,
                                                          const SimTK::State& state);

}  // namespace golfdrive::scenarios
