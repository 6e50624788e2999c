// SmoothingLength: the update of the variable smoothing lengths (equation in SmoothingLength.hpp).
#include "sph/physics/SmoothingLength.hpp"

#include <cmath>

namespace sph {

void VariableSmoothingLength::compute(PhysicsContext& ctx) {
  Particles& p = ctx.fluid;
  const double invD = 1.0 / ctx.scene.dimension;
  for (std::size_t i = 0; i < p.nOwned; ++i)
    if (!p.isBoundary[i]) p.h[i] = eta_ * std::pow(p.mass[i] / p.rho[i], invD);
}

}  // namespace sph
