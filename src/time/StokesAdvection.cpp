// StokesAdvection: one step of the Stokes-regime integrator (time.integrator: stokes): the particles
// advect with the Stokes velocity of their positions, which is solved afresh where they land.
#include "sph/Simulation.hpp"
#include "sph/time/StokesIntegrator.hpp"

namespace sph {

// Explicit midpoint (default): x* = x_n + dt/2 v(x_n); x_n+1 = x_n + dt v(x*), two solves a step,
// second order in dt, so the blob's shape and area do not drift with the step count at a fixed
// Courant number. Explicit Euler (time.stokes.advection: euler): x_n+1 = x_n + dt v(x_n), one solve.
// In both the step ends with v = v(x_n+1), so a snapshot holds positions and their own Stokes field.
// Boundary particles are not moved (their velocity is the wall's, the solve's Dirichlet value).
void Simulation::advanceStokes() {
  const std::size_t n = fluid_.nOwned;
  auto migrateAndSolve = [this]() {
    exchange_.migrate(fluid_, *decomposition_);
    exchange_.checkCensus(fluid_, census_, "migration", step_ + 1);
    computeDerivatives(true);  // the body forces, then the Stokes solve (the last term)
  };
  if (stokes_->midpoint()) {
    for (std::size_t i = 0; i < n; ++i) {
      if (fluid_.isBoundary[i]) continue;
      fluid_.velPred[i] = fluid_.vel[i];  // v(x_n) travels with the particle through the migration
      fluid_.pos[i] += (0.5 * dt_) * fluid_.vel[i];
    }
    migrateAndSolve();
    for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
      if (fluid_.isBoundary[i]) continue;
      fluid_.pos[i] += dt_ * fluid_.vel[i] - (0.5 * dt_) * fluid_.velPred[i];
    }
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (!fluid_.isBoundary[i]) fluid_.pos[i] += dt_ * fluid_.vel[i];
  }
  migrateAndSolve();
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) fluid_.velPred[i] = fluid_.vel[i];
}

}  // namespace sph
