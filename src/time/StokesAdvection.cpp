// StokesAdvection: one step of the Stokes-regime integrator (time.integrator: stokes): the particles
// advect with the Stokes velocity of their positions, which is solved afresh where they land.
#include "sph/Simulation.hpp"
#include "sph/neighbours/PairView.hpp"
#include "sph/time/StokesIntegrator.hpp"

namespace sph {

// Explicit midpoint (default): x* = x_n + dt/2 v(x_n); x_n+1 = x_n + dt v(x*), two solves a step,
// second order in dt, so the blob's shape and area do not drift with the step count at a fixed
// Courant number. Explicit Euler (time.stokes.advection: euler): x_n+1 = x_n + dt v(x_n), one solve.
// In both the step ends with v = v(x_n+1), so a snapshot holds positions and their own Stokes field.
// Boundary particles are not moved (their velocity is the wall's, the solve's Dirichlet value).
//
// With time.stokes.shifting A > 0 each fluid particle's displacement also gets the shift
// dr_i = -A h_i |v_i| dt grad C_i, grad C_i = sum_j V_j grad_i W_ij over every neighbour (fluid and wall;
// Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231:1499, eqs. 7-9), taken at x_n from the lists of
// the solve there: it moves particles from crowded towards sparse places and keeps the arrangement
// near the regular one the SPH divergence is accurate on.
void Simulation::advanceStokes() {
  const std::size_t n = fluid_.nOwned;
  std::vector<Vec3>& shift = stokesShift_;
  shift.assign(n, Vec3{});
  if (stokes_->shifting() > 0.0)
    for (std::size_t i = 0; i < n; ++i) {
      if (fluid_.isBoundary[i]) continue;
      Vec3 gradC{};
      forEachNeighbour(fluid_, neighbours_, i, [&](const PairView& pair) {
        gradC += (fluid_.mass[pair.j] / fluid_.rho[pair.j] * pair.G) * pair.xij;
      });
      shift[i] = (-stokes_->shifting() * fluid_.h[i] * norm(fluid_.vel[i]) * dt_) * gradC;
    }
  auto migrateAndSolve = [this]() {
    exchange_.migrate(fluid_, *decomposition_);
    exchange_.checkCensus(fluid_, census_, "migration", step_ + 1);
    computeDerivatives(true);  // the body forces, then the Stokes solve (the last term)
  };
  if (stokes_->midpoint()) {
    for (std::size_t i = 0; i < n; ++i) {
      if (fluid_.isBoundary[i]) continue;
      fluid_.velPred[i] = fluid_.vel[i];  // v(x_n) travels with the particle through the migration
      fluid_.pos[i] += (0.5 * dt_) * fluid_.vel[i] + shift[i];  // the whole shift: x_n+1 keeps it
    }
    migrateAndSolve();
    for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
      if (fluid_.isBoundary[i]) continue;
      fluid_.pos[i] += dt_ * fluid_.vel[i] - (0.5 * dt_) * fluid_.velPred[i];
    }
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (!fluid_.isBoundary[i]) fluid_.pos[i] += dt_ * fluid_.vel[i] + shift[i];
  }
  migrateAndSolve();
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) fluid_.velPred[i] = fluid_.vel[i];
}

}  // namespace sph
