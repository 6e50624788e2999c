// GatheredParticles: the fluid particles of every rank collected on rank 0, sorted by id (for
// tests, errors against exact solutions, and figures).
#pragma once
#include <cstdint>
#include <vector>

#include "sph/core/Vec3.hpp"

namespace sph {

/// Fields the run does not hold (e.g. the internal energy of a barotropic fluid) are zero.
struct GatheredParticles {
  std::vector<std::uint64_t> id;
  std::vector<Vec3> pos, vel;
  std::vector<double> mass, rho, pressure, u, h;
};

}  // namespace sph
