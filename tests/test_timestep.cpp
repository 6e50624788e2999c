// Time-step control: the seed's fixed step 0.05 is refused with a message naming the limit and
// its value; stable steps run; the limit depends on the kernel's gradient length; adaptive steps
// follow the Courant factor; a fixed step the flow pushes above the limit stops before a blow-up.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "particle_message.hpp"
#include "sph/Simulation.hpp"
#include "sph/time/StabilityLimit.hpp"

using namespace sph;

namespace {

ParamTree sodScene(const std::vector<std::string>& overrides) {
  ParamTree t = ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/cases/sod_cubic_spline.yaml");
  for (const auto& o : overrides) t.applyOverride(o);
  return t;
}

const RunOptions kQuiet{"", false, true};

class SeedStepRefused : public ::testing::TestWithParam<const char*> {};

TEST_P(SeedStepRefused, FixedStepOfTheSeedIsRefused) {
  ParamTree t = sodScene({"time.dt=0.05", std::string("kernel=") + GetParam()});
  try {
    Simulation sim(MPI_COMM_WORLD, t, kQuiet);
    FAIL() << "dt = 0.05 was accepted";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("time.dt"), std::string::npos) << msg;
    EXPECT_NE(msg.find("stability limit"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cfl_"), std::string::npos) << msg;  // names which limit
    EXPECT_NE(msg.find(" s "), std::string::npos) << msg;   // with its unit
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, SeedStepRefused,
                         ::testing::Values("gaussian", "cubic_spline", "quartic", "spiky", "wendland_c2"));

TEST(TimeStep, SeedCavityLennardJonesRangeIsCaughtByTheBodyForceLimit) {
  // docs/scenes.md section 2: with r0 = 2e-5 m the first fluid row (1.25e-5 m from the wall) feels
  // ~2e5 m/s^2, so 0.25 sqrt(h / |a|) ~ 2e-6 s and the seed's fixed 5e-5 s step must be refused.
  ParamTree t = ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/cases/cavity_seed_r0_2e-5.yaml");
  t.applyOverride("time.mode=fixed");
  try {
    Simulation sim(MPI_COMM_WORLD, t, kQuiet);
    FAIL() << "the fixed step 5e-5 s was accepted with r0 = 2e-5 m";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("boundary_force"), std::string::npos) << msg;
    EXPECT_NE(msg.find("5e-05 s"), std::string::npos) << msg;
  }
  // as shipped (adaptive) it starts, at a step below the body-force limit
  ParamTree adaptive = ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/cases/cavity_seed_r0_2e-5.yaml");
  Simulation sim(MPI_COMM_WORLD, adaptive, kQuiet);
  EXPECT_EQ(sim.stabilityLimit().limit, "boundary_force");
  EXPECT_LT(sim.stabilityLimit().dt, 5e-6);
}

TEST(TimeStep, LimitValueInMessageIsTheComputedLimit) {
  ParamTree ok = sodScene({"time.dt=0.001"});
  Simulation sim(MPI_COMM_WORLD, ok, kQuiet);
  const double limit = sim.stabilityLimit().dt;
  // At t = 0 no pair approaches, so the viscous CFL is l h / (c (1 + 0.6 alpha)) on the
  // left state: c = sqrt(1.4), h = 0.015, l = 1 (cubic spline), alpha = 1.
  const double expected = 0.015 / (std::sqrt(1.4) * (1.0 + 0.6));
  EXPECT_NEAR(limit, expected, 1e-12 * expected);
  // A fixed step is checked against the predicted stable step: the measured stable Courant number
  // of the kernel (src/time/StabilityLimit.cpp) times this CFL limit.
  const double stable = stableCourantNumber(sim.scene().kernel) * limit;
  ParamTree above = sodScene({"time.dt=" + std::to_string(1.01 * stable)});
  EXPECT_THROW(Simulation(MPI_COMM_WORLD, above, kQuiet), SceneError);
  ParamTree below = sodScene({"time.dt=" + std::to_string(0.99 * stable)});
  EXPECT_NO_THROW(Simulation(MPI_COMM_WORLD, below, kQuiet));
}

TEST(TimeStep, SeedCorrectedStepIsAcceptedForTheGaussianOnly) {
  // 0.005 s completes the seed Sod with the Gaussian (sod_gaussian.yaml); with the cubic spline and
  // beta = 2 it is stopped at the forming shock (README, 'Time step'), so it is refused at t = 0.
  ParamTree gaussian = sodScene({"time.dt=0.005", "kernel=gaussian"});
  EXPECT_NO_THROW(Simulation(MPI_COMM_WORLD, gaussian, kQuiet));
  ParamTree cubic = sodScene({"time.dt=0.005"});
  EXPECT_THROW(Simulation(MPI_COMM_WORLD, cubic, kQuiet), SceneError);
}

TEST(TimeStep, FixedStepEqualToThePredictionCompletesTheSeedSod) {
  // The prediction is never optimistic: a fixed step equal to it runs the seed Sod (cubic spline,
  // beta = 2) to t = 0.2 s; and it is less than 2x below what works: twice it is stopped (the
  // t = 0 check switched off, so the run itself decides).
  ParamTree probe = sodScene({"time.dt=0.0001"});
  const double predicted = stableCourantNumber(Simulation(MPI_COMM_WORLD, probe, kQuiet).scene().kernel) *
                           Simulation(MPI_COMM_WORLD, probe, kQuiet).stabilityLimit().dt;
  char exact[32];
  // std::to_string keeps 6 decimals only; 1e-12 below: the solver multiplies C into the gradient
  // length before the division, which rounds differently in the last bit
  std::snprintf(exact, sizeof exact, "%.17g", predicted * (1.0 - 1e-12));
  ParamTree atPrediction = sodScene({std::string("time.dt=") + exact, "output.every_time=0"});
  Simulation sim(MPI_COMM_WORLD, atPrediction, kQuiet);
  for (int k = 0; k < 1000 && sim.time() < 0.2; ++k) sim.step();
  EXPECT_DOUBLE_EQ(sim.time(), 0.2);
  ParamTree twice = sodScene({"time.dt=" + std::to_string(2.0 * predicted), "time.stability_check=false"});
  Simulation fast(MPI_COMM_WORLD, twice, kQuiet);
  EXPECT_THROW(
      {
        for (int k = 0; k < 1000 && fast.time() < 0.2; ++k) fast.step();
      },
      CollectiveError);
}

TEST(TimeStep, SpikyKernelLowersTheLimitByItsGradientLength) {
  ParamTree cubic = sodScene({"time.dt=0.0001"});
  ParamTree spiky = sodScene({"time.dt=0.0001", "kernel=spiky"});
  Simulation a(MPI_COMM_WORLD, cubic, kQuiet), b(MPI_COMM_WORLD, spiky, kQuiet);
  const double ratio = b.stabilityLimit().dt / a.stabilityLimit().dt;
  EXPECT_NEAR(ratio, kernelGradientLength(SpikyKernel{}, 1) / kernelGradientLength(CubicSplineKernel{}, 1), 1e-12);
  EXPECT_LT(ratio, 0.7);
}

TEST(TimeStep, AdaptiveStepIsTheCourantFactorTimesTheLimit) {
  ParamTree t = sodScene({"time.mode=adaptive", "time.dt=0", "time.courant=0.25"});
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  for (int k = 0; k < 10; ++k) {
    const double limitBefore = sim.stabilityLimit().dt;
    sim.step();
    EXPECT_NEAR(sim.currentDt(), 0.25 * limitBefore, 1e-14) << "step " << k;
  }
}

TEST(TimeStep, RunEndsExactlyAtTheEndTime) {
  ParamTree t = sodScene({"time.mode=adaptive", "time.dt=0", "time.end=0.0137"});
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  const RunSummary s = sim.run();
  EXPECT_EQ(s.time, 0.0137);
}

TEST(TimeStep, FixedStepPushedAboveTheLimitStopsBeforeBlowingUp) {
  // beta = 2 with dt = 0.005 s: the forming shock brings the limit below the step (README,
  // 'Time step'); the run must stop with StabilityLimitError while every field is still finite.
  ParamTree t = sodScene({"time.dt=0.005", "time.stability_check=false"});  // past the t = 0 check
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  bool stopped = false;
  try {
    for (int k = 0; k < 40; ++k) sim.step();
  } catch (const StabilityLimitError& e) {
    stopped = true;
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos);
  }
  ASSERT_TRUE(stopped);
  const Particles& p = sim.fluid();
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    ASSERT_TRUE(std::isfinite(p.u[i]) && p.u[i] > 0) << sphtest::particle(p.id[i], p.pos[i]);
    ASSERT_TRUE(std::isfinite(p.vel[i].x)) << sphtest::particle(p.id[i], p.pos[i]);
  }
}

TEST(TimeStep, CollapsedStepStopsTheRun) {
  // dt_min below the end time (input rule) and above the first adaptive step, 0.3 x 0.0079 s
  ParamTree t = sodScene({"time.mode=adaptive", "time.dt=0", "time.dt_min=0.1"});
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  EXPECT_THROW(sim.step(), CollectiveError);
}

}  // namespace
