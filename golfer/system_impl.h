#pragma once
// Internal to golfer/: the Simbody system behind GolferSystem.
#include <Simbody.h>

#include <array>
#include <string>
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

/// A coordinate an extension adds (golfer/extensions.h), outside the 13.
struct ExtensionCoord {
  enum class Kind { Lumbar, LeadGirdle, TrailGirdle };
  Kind kind;
  std::string column;  ///< its swing column
  int body;            ///< index into GolferSystem::Impl::ext_bodies (one mobility)
  int q_index = 0, u_index = 0;
};

struct GolferSystem::Impl {
  GolferParams params;
  MuscleParams muscles;  ///< effectiveMuscles(params): what the generators use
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
  // Extensions: their mobilized bodies (at most three), coordinates and
  // the lumbar generator pair (empty / unused with every extension off).
  std::vector<SimTK::MobilizedBody> ext_bodies;
  std::vector<ExtensionCoord> ext_coords;
  Generator lumbar_gen{};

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

// The extensions' part of the system (extension_system.cpp).
/// The pelvis's mass properties: less the lumbar segment's share when the
/// lumbar extension is on.
SimTK::MassProperties pelvisMass(const GolferSystem::Impl& g, const SkeletonBody& pelvis);
/// The torso on the pelvis: one pin, or with the lumbar extension the
/// lumbar segment's pin and then the torso's, about the same axis.
SimTK::MobilizedBody addTorso(GolferSystem::Impl& g, SimTK::MobilizedBody& pelvis,
                              const SkeletonBody& torso);
/// The body an upper arm hangs from: the torso, or the girdle slider on it.
/// `X_PF` (the shoulder frame on the torso) is changed to the girdle's.
SimTK::MobilizedBody& shoulderParent(GolferSystem::Impl& g, SimTK::MobilizedBody& torso,
                                     BodyIndex upper_arm, SimTK::Transform& X_PF);
/// System q and u indices of the extension coordinates (from Model stage).
void indexExtensionCoords(GolferSystem::Impl& g, const SimTK::State& s);
/// Adds the extensions' generalised forces; their powers to p_active, p_passive.
void addExtensionForces(const GolferSystem::Impl& g, const SimTK::State& s,
                        SimTK::Vector& mobility_forces, double& p_active, double& p_passive);
/// Each extension coordinate's value, in ext_coords order.
std::vector<double> extensionValues(const GolferSystem::Impl& g, const SimTK::State& s);

/// Adds one TriggeredEventHandler per event to `g.system` (before topology).
void addEventHandlers(GolferSystem& golfer, GolferSystem::Impl& g);

}  // namespace golfdrive::golfer
