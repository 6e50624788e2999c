// StokesIntegrator: the Stokes-regime time integrator (time.integrator: stokes), as the term that
// solves the coupled Stokes system at each step's positions and votes the flow-speed step, and the
// reading of its scene keys.
#pragma once
#include <memory>
#include <string>

#include "sph/time/StokesSolver.hpp"

namespace sph {

/// The Stokes flow of the current positions: after the scene's force terms (body forces only) it
/// replaces the velocities of the fluid particles by the solution of the inertia-free momentum
/// balance with div v = 0 (solveStokes, StokesSolver.hpp), and the pressures by its pressure. The
/// particles then advect with it (Simulation::advanceStokes, src/time/StokesAdvection.cpp). Added by
/// the Simulation itself (not a `physics` entry) when the scene says time.integrator: stokes.
class StokesFlow final : public PhysicsTerm {
 public:
  StokesFlow(StokesSettings settings, bool midpoint, double courantScale, double shifting = 0.0)
      : settings_(settings), midpoint_(midpoint), courantScale_(courantScale), shifting_(shifting) {}
  std::string name() const override { return "stokes_flow"; }
  Stage stage() const override { return Stage::Update; }
  void declareState(StateDeclaration& state, const SceneConfig&) override { state.uses(Field::Pressure); }
  void compute(PhysicsContext& ctx) override { solveStokes(ctx, settings_, work_, stats_); }
  /// The solve's wall and Shepard sums read W_ij (StokesSolver.cpp).
  KernelValues kernelValuesRead() const override { return KernelValues::PerPair; }
  /// The advection limit dt <= s min_i h_i / |v_i| over the owned fluid particles (s = 0.25 / 0.3
  /// when the scene leaves time.courant at its default 0.3, so the effective Courant number is 0.25;
  /// else 1). In Stokes runs this is the only vote (the body-force limits of inertial runs do not apply).
  void voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const override;
  std::string runReport() const override;
  /// Explicit midpoint advection (two solves a step) rather than explicit Euler (one).
  bool midpoint() const { return midpoint_; }
  /// A of the particle shift dr_i = -A h_i |v_i| dt grad C_i added to each step's displacement (Lind et al.
  /// 2012; time.stokes.shifting, 0: none).
  double shifting() const { return shifting_; }
  const StokesStats& stats() const { return stats_; }

 private:
  StokesSettings settings_;
  bool midpoint_;
  double courantScale_;
  double shifting_;
  StokesWorkspace work_;
  StokesStats stats_;
};

/// time.integrator (kick_drift_kick, the default, or stokes). For stokes: the term built from the
/// keys of time.stokes (tolerance, max_iterations, max_inner_iterations, advection), after checking
/// that the `physics` section holds only body forces (gravity, buoyancy) and that the smoothing
/// length is constant (SceneError naming the key otherwise); nullptr for kick_drift_kick.
std::unique_ptr<StokesFlow> makeStokesFlow(const ParamNode& root, const SceneConfig& scene);

}  // namespace sph
