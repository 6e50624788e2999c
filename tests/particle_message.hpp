// Failure messages of assertions inside loops over particles: which particle failed, and where.
#pragma once
#include <cstdint>
#include <sstream>
#include <string>

#include "sph/core/Vec3.hpp"

namespace sphtest {

/// "particle id 17 at x = (0.1, 0.2, 0)": streamed into an assertion in a loop over particles,
///   EXPECT_NEAR(p.rho[i], rho0, tol) << sphtest::particle(p.id[i], p.pos[i]);
inline std::string particle(std::uint64_t id, const sph::Vec3& x) {
  std::ostringstream s;
  s << "particle id " << id << " at x = (" << x.x << ", " << x.y << ", " << x.z << ")";
  return s.str();
}

}  // namespace sphtest
