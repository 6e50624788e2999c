// Strong shocks: the first steps of Toro's test 3 (pressure ratio 1e5) drive the first cold
// particle's internal energy negative with the symmetric energy equation and keep it positive with
// the Lagrangian form (HydroTerms.hpp, EnergyEquation); the energy-rate limit votes e / |de/dt|.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sph/Simulation.hpp"

using namespace sph;

namespace {

ParamTree toro3(const std::vector<std::string>& overrides) {
  ParamTree t = ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/cases/toro_3.yaml");
  for (const auto& o : overrides) t.applyOverride(o);
  return t;
}

const RunOptions kQuiet{"", false, true};

double smallestEnergy(const Particles& p) {
  double lowest = INFINITY;
  for (std::size_t i = 0; i < p.nOwned; ++i) lowest = std::min(lowest, p.u[i]);
  double global = lowest;
  MPI_Allreduce(&lowest, &global, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return global;
}

}  // namespace

TEST(StrongShocks, SymmetricEnergyEquationDrivesTheColdSideNegative) {
  ParamTree t = toro3({"physics.energy_equation.form=symmetric"});
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  bool failed = false;
  try {
    for (int s = 0; s < 5; ++s) sim.step();
  } catch (const CollectiveError& e) {
    failed = true;
    EXPECT_NE(std::string(e.what()).find("negative internal energy"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(failed) << "the symmetric form survived the first steps of Toro's test 3";
}

TEST(StrongShocks, LagrangianEnergyEquationKeepsTheColdSidePositive) {
  ParamTree t = toro3({});
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  // the cold state's e = p / ((gamma - 1) rho) = 0.025 m^2/s^2 at t = 0
  EXPECT_NEAR(smallestEnergy(sim.fluid()), 0.025, 1e-12);
  for (int s = 0; s < 60; ++s) sim.step();
  // adiabatic compression and shock heating only raise the cold side's e
  EXPECT_GE(smallestEnergy(sim.fluid()), 0.025 * (1.0 - 1e-3));
}

TEST(StrongShocks, EnergyRateLimitIsTheCoolingTime) {
  // With energy_rate_limit the step limit is at most min e_i / |de_i/dt| over the cooling particles,
  // recomputed here from the state after each step.
  ParamTree t = toro3({});
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  for (int s = 0; s < 20; ++s) {
    sim.step();
    const Particles& p = sim.fluid();
    double cooling = INFINITY;
    for (std::size_t i = 0; i < p.nOwned; ++i)
      if (p.dudt[i] < 0.0) cooling = std::min(cooling, p.u[i] / -p.dudt[i]);
    double global = cooling;
    MPI_Allreduce(&cooling, &global, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    ASSERT_TRUE(std::isfinite(global)) << "no particle cools at step " << s + 1;
    EXPECT_LE(sim.stabilityLimit().dt, global * (1.0 + 1e-12)) << "step " << s + 1;
  }
}
