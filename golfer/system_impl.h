#pragma once
// Internal to golfer/: the Simbody system behind GolferSystem.
#include <Simbody.h>

#include <array>
#include <vector>

#include "golfer/golfer_internal.h"
#include "golfer/skeleton.h"
#include "shaft/shaft.h"

namespace golfdrive::golfer {

/// Where coordinate c lives: its mobilized body and mobility index there.
struct CoordSlot {
  int body;
  int mobility;
};

struct GolferSystem::Impl {
  GolferParams params;
  ActivationSchedule schedule;
  SwingSettings settings;
  Skeleton skeleton;
  std::vector<Generator> gens;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::array<SimTK::MobilizedBody, kNumBodies> bodies;
  std::array<CoordSlot, kNumCoords> slots;
  shaft::ClubBodies club;
  SimTK::Transform X_TrailHand_T;  ///< weld frame on the trail hand
  SimTK::ZIndex work_z;            ///< [active work, passive work] in the force subsystem
  /// System-wide q and u index of each coordinate (fixed from Model stage):
  /// the force reads and writes them directly, the hot path of a swing.
  std::array<int, kNumCoords> q_index{}, u_index{};
  SimTK::State state;
  AddressPose pose;
  const shaft::ClubModel* club_model = nullptr;
  std::vector<SwingEvent> events;  ///< as added to the system, in order

  std::array<double, kNumCoords> q(const SimTK::State& s) const;
  std::array<double, kNumCoords> u(const SimTK::State& s) const;
  double activeWork(const SimTK::State& s) const;
  double passiveWork(const SimTK::State& s) const;
  /// Trail-hand weld separation at Position stage, m.
  double loopError(const SimTK::State& s) const;
  SimTK::Vec3 faceCentreInGround(const SimTK::State& s) const;
  SimTK::Vec3 faceVelocityInGround(const SimTK::State& s) const;
  SimTK::Vec3 gripPointInGround(const SimTK::State& s) const;
  SimTK::Vec3 gripVelocityInGround(const SimTK::State& s) const;
  const SimTK::MobilizedBody& slider() const { return bodies[kPelvisCarrier]; }
};

/// The module's own access to a GolferSystem's Simbody system (friend of
/// GolferSystem): swing.cpp integrates it, feasibility.cpp reads it.
struct SystemInternals {
  static GolferSystem::Impl& of(GolferSystem& golfer) { return *golfer.m_impl; }
  static const GolferSystem::Impl& of(const GolferSystem& golfer) { return *golfer.m_impl; }
};

/// Adds one TriggeredEventHandler per event to `g.system` (before topology).
void addEventHandlers(GolferSystem& golfer, GolferSystem::Impl& g);

}  // namespace golfdrive::golfer
