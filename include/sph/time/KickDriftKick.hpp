// KickDriftKick: the leap-frog time integrator. It advances the velocities, the positions and
// every variable the terms declared as evolved (StateLayout::evolved), drifts with the declared
// drift corrections, and calls the implicit half steps it is given; it knows stages, never terms.
#pragma once
#include <functional>

#include "sph/core/Particles.hpp"

namespace sph {

/// Kick-drift-kick leap-frog (velocity Verlet; e.g. Springel 2005, MNRAS 364:1105, eqs. 21-23).
/// Terms integrated implicitly (e.g. viscosity by backward Euler) take a half step after each half
/// kick (symmetric splitting), so the drift and the predicted velocity see the damped velocity: at
/// a steady state the two half steps then return it unchanged. Boundary particles are never moved
/// and keep their prescribed velocity.
class KickDriftKick {
 public:
  /// Advances the implicitly integrated terms by a half step (collective); empty when none.
  using ImplicitHalfStep = std::function<void(double halfStep)>;

  explicit KickDriftKick(ImplicitHalfStep implicitHalfStep = {}) : implicit_(std::move(implicitHalfStep)) {}
  bool hasImplicitTerms() const { return static_cast<bool>(implicit_); }

  /// From the full step t to the force time t + dt: half kick, implicit half step, drift, and the
  /// predictions of the velocity and of every evolved variable to t + dt.
  void beginStep(Particles& p, double dt) const;
  /// After the forces at t + dt: the second half kick of the velocity and of every evolved
  /// variable, then the implicit half step.
  void endStep(Particles& p, double dt) const;

 private:
  ImplicitHalfStep implicit_;
};

}  // namespace sph
