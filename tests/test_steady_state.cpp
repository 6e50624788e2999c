// Steady-state detection (1 and 2 ranks) on start-up plane Poiseuille flow, whose steady profile and
// decay rate are known exactly: the run stops by itself once the window-mean velocity field stops
// changing, not before the start-up transient has decayed, and the profile it stops at is the exact one.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "sph/Simulation.hpp"

using namespace sph;

namespace {

// tests/scenes/poiseuille_2d.yaml: walls at y = 0 and L = 1 m, nu = 1 m^2/s, g = 1 m/s^2 along x.
constexpr double kWidth = 1.0, kNu = 1.0, kG = 1.0;
constexpr double kUmax = kG * kWidth * kWidth / (8.0 * kNu);  // 0.125 m/s

ParamTree poiseuille() { return ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/tests/scenes/poiseuille_2d.yaml"); }

TEST(SteadyState, StopsAtTheExactPoiseuilleProfile) {
  ParamTree t = poiseuille();
  Simulation sim(MPI_COMM_WORLD, t, RunOptions{"", false, true});
  const RunSummary s = sim.run();
  ASSERT_TRUE(s.steadyReached);
  EXPECT_LT(s.steadyChange, 1e-3);
  // The slowest start-up mode decays as exp(-pi^2 nu t / L^2) (e-folding 0.101 s) from an amplitude
  // of order 1: a relative window change of 1e-3 cannot be reached before ~5 e-folding times, and
  // must be reached well before the end time of 3 s.
  EXPECT_GT(s.time, 0.5);
  EXPECT_LT(s.time, 1.5);
  const Particles& p = sim.fluid();
  double worst = 0.0, worstCross = 0.0;
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    if (p.isBoundary[i]) continue;
    const double y = p.pos[i].y;
    const double exact = kG * y * (kWidth - y) / (2.0 * kNu);  // Morris et al. 1997, eq. 22, t -> infinity
    worst = std::max(worst, std::abs(p.vel[i].x - exact) / kUmax);
    worstCross = std::max(worstCross, std::abs(p.vel[i].y) / kUmax);
  }
  double worstAll = 0.0, crossAll = 0.0;
  MPI_Allreduce(&worst, &worstAll, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&worstCross, &crossAll, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  // measured 0.020 (20 particles across, h = 2 dx; 0.012 of it is the 1.2 % lattice density excess
  // of rho_0, which lowers nu = mu / rho)
  EXPECT_LT(worstAll, 0.03);
  EXPECT_LT(crossAll, 1e-3);
}

TEST(SteadyState, InstantaneousComparisonAlsoStops) {
  // sample_every: 0 compares instantaneous fields; this flow has no particle noise, so it stops too.
  ParamTree t = poiseuille();
  t.applyOverride("time.steady_state.sample_every=0");
  Simulation sim(MPI_COMM_WORLD, t, RunOptions{"", false, true});
  const RunSummary s = sim.run();
  EXPECT_TRUE(s.steadyReached);
  EXPECT_GT(s.time, 0.5);
  EXPECT_LT(s.time, 1.5);
}

TEST(SteadyState, AToleranceTooTightRunsToTheEnd) {
  ParamTree t = poiseuille();
  t.applyOverride("time.steady_state.tolerance=1e-30");
  t.applyOverride("time.end=0.3");
  Simulation sim(MPI_COMM_WORLD, t, RunOptions{"", false, true});
  const RunSummary s = sim.run();
  EXPECT_FALSE(s.steadyReached);
  EXPECT_NEAR(s.time, 0.3, 1e-9);
}

}  // namespace
