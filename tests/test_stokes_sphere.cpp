// The Stokes-regime integrator in 3D: the coarse sinking sphere (cases/sphere_stokes_3d_16.yaml) at t = 0
// against the finite-element Stokes solution of the same set-up (python/sph/stokes_sphere_reference.py),
// and 1 rank against 2 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mpi_support.hpp"
#include "sph/Simulation.hpp"

using namespace sph;

namespace {

const RunOptions kQuiet{"", false, true};
const char* kScene = "cases/sphere_stokes_3d_16.yaml";

/// The sphere's mean vertical velocity and the largest fluid speed, m/s; the sphere's particles are those
/// of 1.5 times the fluid's mass (the scene's region).
void sphereSpeeds(const GatheredParticles& g, double& sphereMeanVz, double& largest) {
  const double fluidMass = *std::min_element(g.mass.begin(), g.mass.end());
  double sum = 0.0;
  long count = 0;
  largest = 0.0;
  for (std::size_t i = 0; i < g.id.size(); ++i) {
    largest = std::max(largest, norm(g.vel[i]));
    if (g.mass[i] < 1.25 * fluidMass) continue;
    sum += g.vel[i][2];
    ++count;
  }
  sphereMeanVz = count > 0 ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace

// The t = 0 flow at 16^3 against the FE solve of the same set-up, both at the particles (python3 -m
// sph.stokes_sphere_reference --cells 10 --edge-refine 1 --radius 1.4833e-4 --points SNAPSHOT --out
// FIELD.npz: Taylor-Hood, the sphere's mean speed within 0.9 % over four meshes; the radius that holds
// the 56 sphere particles' volume, 0.967 of the exact sphere's, so both carry the same buoyancy): there
// the FE sphere mean v_z is -1.561314e-5 m/s and the FE largest speed 2.081876e-5 m/s at mu = 1 Pa s.
// At the scene's tolerance 1e-3 (at 1e-4 and 1e-5 the Schur-complement iteration stagnates near 2e-4 in
// 3D) the measured SPH / FE is 1.074 (sphere mean) and 1.053 (largest speed), L2 difference 0.155; 46^3:
// README, 'A sphere sinking in 3D'. The bounds are those measured errors plus 1 %.
TEST(StokesSphere, CoarseSphereSpeedAgainstFiniteElements) {
  ParamTree t = sphtest::sceneFromSource(kScene, {});
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  const GatheredParticles g = sim.gather();
  if (sphtest::worldRank() != 0) return;
  double mean = 0.0, largest = 0.0;
  sphereSpeeds(g, mean, largest);
  const double mu = 5.0e3;
  EXPECT_NEAR(mean / (-1.561314e-5 / mu), 1.0, 0.084);
  EXPECT_NEAR(largest / (2.081876e-5 / mu), 1.0, 0.063);
}

// The t = 0 solve on 2 ranks and on 1, the scene as it is (tolerance 1e-3, wall pressures unknown): every dot
// product of the solve is an exact sum (ExactSum.hpp), so the two take the same iterations and agree bit for
// bit. (Before the exact sums: 2.1e-4 of the largest speed at 1e-3, 3.0e-6 at 1e-5 with extrapolated walls.)
TEST(StokesSphere, OneRankAgreesWithTwo) {
  if (sphtest::worldSize() < 2) GTEST_SKIP() << "needs 2 or more ranks";
  const std::vector<std::string> overrides = {};
  ParamTree t = sphtest::sceneFromSource(kScene, overrides);
  Simulation parallel(MPI_COMM_WORLD, t, kQuiet);
  const GatheredParticles par = parallel.gather();
  if (sphtest::worldRank() != 0) return;
  ParamTree ts = sphtest::sceneFromSource(kScene, overrides);
  Simulation serial(MPI_COMM_SELF, ts, kQuiet);
  const GatheredParticles ser = serial.gather();
  ASSERT_EQ(par.id, ser.id);
  double worstV = 0.0, vmax = 0.0;
  for (std::size_t i = 0; i < ser.id.size(); ++i) vmax = std::max(vmax, norm(ser.vel[i]));
  for (std::size_t i = 0; i < ser.id.size(); ++i) worstV = std::max(worstV, norm(par.vel[i] - ser.vel[i]) / vmax);
  std::printf("1 vs 2 ranks: largest velocity difference %.3e of the largest speed\n", worstV);
  EXPECT_GT(vmax, 0.0);
  EXPECT_EQ(worstV, 0.0);
}

// The flow from rest with a pressure stabilisation (time.stokes.pressure_stabilisation 1e-3, as
// cases/large/sphere_stokes_3d*.yaml): with unknown wall pressures and none, the solve at the perfect
// lattice leaves near-null pressure modes to the iteration's path, and the first solve off the lattice
// (any displacement: 0.008 spacings was enough at 24^3) gives a different flow: at 16^3 the sphere's mean
// speed after one Euler step is 0.398 of its t = 0 value (24^3: 0.127; then 1.0 again at step 2), with
// the fluid pressure shifted by tens of Pa against the walls' (README, 'A sphere sinking in 3D'). With
// beta 1e-3 it changes by 0.05 % in the first step (measured 3.6653, 3.6671e-9 m/s; 3.6645e-9 after a second);
// the bound is 0.5 %, and the same test without the stabilisation fails it (0.398). One step: the solves cost
// about 60 s each under the sanitizers.
TEST(StokesSphere, StabilisedFlowIsContinuousFromTheLattice) {
  const std::vector<std::string> overrides = {"time.stokes.pressure_stabilisation=1e-3", "time.stokes.advection=euler",
                                              "output.initial=false"};
  ParamTree t = sphtest::sceneFromSource(kScene, overrides);
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  double start = 0.0, largest = 0.0;
  {
    const GatheredParticles g = sim.gather();
    if (sphtest::worldRank() == 0) sphereSpeeds(g, start, largest);
  }
  sim.step();
  const GatheredParticles g = sim.gather();
  if (sphtest::worldRank() != 0) return;
  double mean = 0.0;
  sphereSpeeds(g, mean, largest);
  std::printf("after one step: sphere mean v_z %.6e m/s (t = 0: %.6e)\n", mean, start);
  EXPECT_LT(start, 0.0);
  EXPECT_NEAR(mean / start, 1.0, 0.005);
}
