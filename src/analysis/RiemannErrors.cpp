// RiemannErrors: the gathered particles against the exact Riemann solution (RiemannErrors.hpp).
#include "sph/analysis/RiemannErrors.hpp"

namespace sph {

L1Errors riemannL1Errors(const GatheredParticles& g, const RiemannAnalysisConfig& r, double t) {
  const ExactRiemannSolver exact(GasState{r.rhoL, r.uL, r.pL}, GasState{r.rhoR, r.uR, r.pR}, r.gamma, r.x0);
  std::vector<double> x(g.id.size()), v(g.id.size());
  for (std::size_t i = 0; i < g.id.size(); ++i) {
    x[i] = g.pos[i].x;
    v[i] = g.vel[i].x;
  }
  return sodL1Errors(x, g.mass, g.rho, v, g.pressure, g.u, exact, t, r.windowMin, r.windowMax);
}

}  // namespace sph
