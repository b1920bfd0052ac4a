#pragma once
/// @file
/// The two-armed golfer of thesis Section 3.1 on Simbody: 8 rigid segments
/// (de Leva), 13 joint coordinates, the closed loop through both hands and
/// the club, muscle torque generators (Eq. 3.1-3.4), passive joint torques
/// (Eq. 3.5), the pelvis muscle force generator (Sec. 3.1.3), the address
/// pose (Sec. 3.1.4, Eq. 3.6, solved with Ipopt) and the swing simulation.
///
/// SI only, frames of conventions.md (right-handed golfer: +X target, +Y up,
/// +Z from the golfer toward the ball). The joint conventions are the table
/// returned by jointTable() (also docs/golfer.md). The club is used only
/// through shaft::ClubModel. Simbody types stay out of this header.
///
/// The parts, each in its own header:
///   golfer/joints.h         the 13 coordinates, their conventions and ranges
///   golfer/anatomy.h        segments from de Leva (1996)
///   golfer/muscles.h        torque generators, passive torques, the schedule
///   golfer/address.h        the address pose and the golfer's parameters
///   golfer/golfer_system.h  the Simbody system and the swing
///   golfer/extensions.h     the catalog of model extensions (lumbar joint, ...)
///   golfer/feasibility.h    the ball window and the feasibility monitor

#include "golfer/address.h"
#include "golfer/anatomy.h"
#include "golfer/extensions.h"
#include "golfer/feasibility.h"
#include "golfer/golfer_system.h"
#include "golfer/joints.h"
#include "golfer/muscles.h"
