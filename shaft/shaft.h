#pragma once
/// @file
/// The shaft module (thesis Sections 3.1, 3.2 and 4.2): how a golf club joins
/// a Simbody golfer, as a rigid body or a flexible shaft on modal
/// coordinates, and what is measured of it. The parts:
///   shaft/club_description.h  a club as a buyer describes it (SI, no Simbody)
///   shaft/club_model.h        the ClubModel interface, RigidClub, FlexibleClub,
///                             the models by name
///   shaft/club_properties.h   mass, balance, swingweight, frequency
///   shaft/deflection.h        deflection, the element's valid range, rest
///   shaft/prescribed_grip.h   a club driven by a measured grip motion
///   shaft/tuning.h            EI, GJ and damping fitted to measured swings
///   shaft/beam.h              the shaft as a beam (profiles, FE, modes)

#include "shaft/beam.h"
#include "shaft/club_description.h"
#include "shaft/club_model.h"
#include "shaft/club_properties.h"
#include "shaft/deflection.h"
#include "shaft/prescribed_grip.h"
#include "shaft/tuning.h"
