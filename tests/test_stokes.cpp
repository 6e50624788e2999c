// The Stokes-regime integrator (time.integrator: stokes) against independent truths: the discrete
// momentum balance and div v = 0 of its coupled solve recomputed by brute force over all pairs with
// the kernel formula itself; 1 rank against 2 ranks; the t = 0 speed of the coarse sinking blob
// against the finite-element Stokes solution (python/sph/stokes_reference.py).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "mpi_support.hpp"
#include "sph/Simulation.hpp"
#include "sph/kernels/Kernels.hpp"

using namespace sph;

namespace {

const RunOptions kQuiet{"", false, true};

/// A unit box of n x n fluid particles (dx = 1/n m, h = 1.2 dx) with three rows of wall particles at
/// rest, mu = 1 Pa s, and a blob of radius 0.25 m at (0.5, 0.6) m of rest density 1.5 kg/m^2 in fluid
/// of 1 kg/m^2 under g = 1 m/s^2 (buoyancy).
std::string stokesBox(int n, double tolerance, const std::string& advection = "euler",
                      const std::string& wallPressure = "unknown", const std::string& moreStokesKeys = "") {
  const double dx = 1.0 / n, w = 3 * dx;
  std::ostringstream s;
  s.precision(17);
  s << "scene: stokes_box\ndimension: 2\nunits: {length: m, mass: kg, time: s}\n"
    << "domain: {min: [" << -w << ", " << -w << "], max: [" << 1 + w << ", " << 1 + w << "]}\n"
    << "materials:\n"
    << "  - {name: fluid, rest_density: 1.0, viscosity: 1.0, eos: {type: tait, sound_speed: 1.0, gamma: 1.0}}\n"
    << "  - {name: blob, rest_density: 1.5, viscosity: 1.0, eos: {type: tait, sound_speed: 1.0, gamma: 1.0}}\n"
    << "  - {name: wall, rest_density: 1.0, viscosity: 1.0, eos: {type: tait, sound_speed: 1.0, gamma: 1.0}}\n"
    << "initial_conditions:\n  lattices:\n"
    << "    - {material: fluid, min: [0.0, 0.0], max: [1.0, 1.0], spacing: " << dx << ", density: 1.0}\n"
    << "    - {material: wall, boundary: true, min: [" << -w << ", 1.0], max: [" << 1 + w << ", " << 1 + w
    << "], spacing: " << dx << ", density: 1.0}\n"
    << "    - {material: wall, boundary: true, min: [" << -w << ", " << -w << "], max: [" << 1 + w
    << ", 0.0], spacing: " << dx << ", density: 1.0}\n"
    << "    - {material: wall, boundary: true, min: [" << -w << ", 0.0], max: [0.0, 1.0], spacing: " << dx
    << ", density: 1.0}\n"
    << "    - {material: wall, boundary: true, min: [1.0, 0.0], max: [" << 1 + w << ", 1.0], spacing: " << dx
    << ", density: 1.0}\n"
    << "  regions:\n    - {material: blob, shape: circle, center: [0.5, 0.6], radius: 0.25, density: 1.5, mass: "
    << 1.5 * dx * dx << "}\n"
    << "kernel: wendland_c2\nsmoothing_length: {mode: constant, value: " << 1.2 * dx << "}\n"
    << "physics:\n  buoyancy: {g: [0.0, -1.0], ambient_density: 1.0, materials: [blob]}\n"
    << "time: {integrator: stokes, stokes: {tolerance: " << tolerance << ", advection: " << advection
    << ", wall_pressure: " << wallPressure << moreStokesKeys << "}, end: 1.0e3, progress_every: 100000}\n";
  return s.str();
}

/// The centroid height, m, of the blob of the blob_stokes scenes (its particles: density 1500 kg/m^2, the
/// rest 1000) in a gathered state (meaningful on rank 0).
double blobCentroidHeight(const GatheredParticles& g) {
  double mass = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < g.pos.size(); ++i)
    if (g.rho[i] > 1250.0) {
      mass += g.mass[i];
      moment += g.mass[i] * g.pos[i][1];
    }
  return mass > 0.0 ? moment / mass : 0.0;
}

/// The largest speed of the t = 0 solve of `scene` (relative to the source tree) with `overrides` applied,
/// m/s, on rank 0 (0 elsewhere).
double largestSpeedAtStart(const std::string& scene, const std::vector<std::string>& overrides) {
  ParamTree t = ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/" + scene);
  for (const std::string& o : overrides) t.applyOverride(o);
  Simulation sim(MPI_COMM_WORLD, t, kQuiet);
  const GatheredParticles g = sim.gather();
  double vmax = 0.0;
  for (const Vec3& v : g.vel) vmax = std::max(vmax, norm(v));
  return vmax;
}

/// grad_i W_ij of the Wendland C2 kernel in 2D, written out (not through the neighbour list).
Vec3 gradW(const Vec3& xij, double h) {
  const double r = norm(xij);
  if (r <= 0.0 || r >= 2.0 * h) return Vec3{};
  const double dWdr = WendlandC2Kernel::sigma(2) / (h * h) * WendlandC2Kernel::dfdq(r / h, 2) / h;
  return (dWdr / r) * xij;
}

}  // namespace

// The solve's v and p satisfy the discrete equations of StokesSolver.hpp, each recomputed here by
// brute force over every pair: the momentum balance
//   -sum_j V_i V_j (p_i + p_j) grad_i W_ij + sum_j w_ij (v_j - v_i) + m_i a_i = 0
// (w_ij the Morris weight) at every fluid particle, and sum_j V_j (v_j - v_i) . grad_i W_ij = 0 at every
// particle with a pressure; the flow is not trivially zero.
TEST(StokesSolve, SatisfiesTheDiscreteMomentumBalanceAndDivergence) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) return;
  ParamTree t = ParamTree::fromString(stokesBox(12, 1e-10), "stokes_box.yaml");
  Simulation sim(MPI_COMM_SELF, t, kQuiet);  // the constructor solves at t = 0
  const Particles& p = sim.fluid();
  const std::size_t n = p.nOwned;
  const double h = p.h[0];
  double forceScale = 0.0, speed = 0.0, worstMomentum = 0.0, worstDivergence = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (!p.isBoundary[i]) {
      forceScale = std::max(forceScale, p.mass[i] * norm(p.accel[i]));
      speed = std::max(speed, norm(p.vel[i]));
    }
  for (std::size_t i = 0; i < n; ++i) {
    const double Vi = p.mass[i] / p.rho[i];
    Vec3 residual = p.mass[i] * p.accel[i];
    double divergence = 0.0;
    bool fluidNeighbour = false;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec3 xij = p.pos[i] - p.pos[j];
      const double r2 = norm2(xij);
      if (r2 >= 4.0 * h * h) continue;
      const Vec3 g = gradW(xij, h);
      const double Vj = p.mass[j] / p.rho[j];
      fluidNeighbour = fluidNeighbour || !p.isBoundary[j];
      divergence += Vj * dot(p.vel[j] - p.vel[i], g);
      if (p.isBoundary[i]) continue;
      residual -= (Vi * Vj * (p.pressure[i] + p.pressure[j])) * g;
      const double w = -Vi * Vj * 2.0 * dot(xij, g) / (r2 + 0.01 * h * h);  // mu_i + mu_j = 2 Pa s
      residual += w * (p.vel[j] - p.vel[i]);
    }
    if (!p.isBoundary[i]) worstMomentum = std::max(worstMomentum, norm(residual) / forceScale);
    if (!p.isBoundary[i] || fluidNeighbour)
      worstDivergence = std::max(worstDivergence, std::fabs(divergence) * h / speed);
  }
  // a flow, not v = 0: the Stokes scale drho g R^2 / mu is 0.03125 m/s (the blob fills half the box, so
  // the walls slow it to 0.077 of that here)
  EXPECT_GT(speed, 0.03 * 0.03125);
  EXPECT_LT(worstMomentum, 1e-8);
  EXPECT_LT(worstDivergence, 1e-6);
}

namespace {

/// The scene `text` run `steps` steps on 2 ranks and on 1: velocities within `bound` of the largest speed
/// and positions within `bound` m (every dot product of the solve is an exact sum, ExactSum.hpp, so the
/// two take the same iterations and agree bit for bit: bound 0).
void expectOneRankAgreesWithTwo(const std::string& text, int steps = 2, double bound = 0.0) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  ParamTree t = ParamTree::fromString(text, "stokes_box.yaml");
  Simulation parallel(MPI_COMM_WORLD, t, kQuiet);
  for (int k = 0; k < steps; ++k) parallel.step();
  const GatheredParticles par = parallel.gather();
  if (rank != 0) return;
  ParamTree ts = ParamTree::fromString(text, "stokes_box.yaml");
  Simulation serial(MPI_COMM_SELF, ts, kQuiet);
  for (int k = 0; k < steps; ++k) serial.step();
  const GatheredParticles ser = serial.gather();
  ASSERT_EQ(par.id, ser.id);
  double worstV = 0.0, worstX = 0.0, vmax = 0.0;
  for (std::size_t i = 0; i < ser.id.size(); ++i) vmax = std::max(vmax, norm(ser.vel[i]));
  for (std::size_t i = 0; i < ser.id.size(); ++i) {
    worstV = std::max(worstV, norm(par.vel[i] - ser.vel[i]) / vmax);
    worstX = std::max(worstX, norm(par.pos[i] - ser.pos[i]));
  }
  EXPECT_GT(vmax, 0.0);
  EXPECT_LE(worstV, bound);
  EXPECT_LE(worstX, bound * 1.0);  // metres, in a 1 m box
}

}  // namespace

// The same flow and two midpoint steps of advection on 2 ranks and on 1, bit for bit.
TEST(StokesSolve, OneRankAgreesWithTwo) {
  if (sphtest::worldSize() < 2) GTEST_SKIP() << "needs 2 or more ranks";
  // extrapolated wall pressures: the Schur complement stays well conditioned once the lattice is disturbed
  expectOneRankAgreesWithTwo(stokesBox(12, 1e-11, "midpoint", "extrapolated"));
}

// The gradient correction and the shift on 2 ranks and on 1, two midpoint steps at the blob scene's
// tolerance 1e-3: L_j of the halo particles crosses the rank boundary (without its halo refresh the 2-rank
// solve does not converge), and the shift is taken from the halo's volumes too.
TEST(StokesSolve, CorrectedGradientsOneRankAgreesWithTwo) {
  if (sphtest::worldSize() < 2) GTEST_SKIP() << "needs 2 or more ranks";
  expectOneRankAgreesWithTwo(
      stokesBox(12, 1e-3, "midpoint", "unknown", ", gradient_correction: true, shifting: 2.0, max_iterations: 5000"));
}

// The seed's blob (cases/blob_stokes_20.yaml: 20 x 20, mu = 5e3 Pa s) at t = 0 against the FE Stokes
// solution (python3 -m sph.stokes_reference --grid 20: Taylor-Hood, converged to 0.05 %), both taken
// at the particles (the 20 x 20 cell centres): the FE maximum there is 1.943023e-5 m/s at mu = 1 Pa s.
// Measured ratios SPH / FE at the same points: 1.050 (20 x 20), 1.015 (40 x 40), 1.030 (80 x 80), L2
// differences 0.153, 0.061, 0.036 (README, 'Stokes regime'): the max speed is not converging
// monotonically, so the bound is the coarse grid's measured error, 5.0 %, plus 1 % (6 %).
TEST(StokesSolve, CoarseBlobSpeedAgainstFiniteElements) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const double vmax = largestSpeedAtStart("cases/blob_stokes_20.yaml", {"time.stokes.tolerance=1e-5"});
  if (rank != 0) return;
  const double fe = 1.943023e-5 / 5.0e3;
  EXPECT_NEAR(vmax / fe, 1.0, 0.06);
}

// The 40 x 40 blob (cases/blob_stokes.yaml) with h = 1.5 spacings: 2h is then 3 spacings, the distance from
// the first fluid row to the outer wall row, so whether that pair is in the list is decided by round-off, and
// its kernel weight is ~1e-60. Such a wall row must not carry a pressure unknown (its Schur diagonal would be
// round-off, and its preconditioned residual would hide every other row's: the solve used to stop after one
// iteration with the blob 4.7 x too fast). Against the FE maximum at the 40 x 40 cell centres
// (python3 -m sph.stokes_reference --grid 40: 1.9780039e-5 m/s at mu = 1 Pa s) the measured ratio is 1.018
// (L2 of the field 0.030); the bound is the 3 %.
TEST(StokesSolve, WallRowAtTheSupportEdgeCarriesNoPressure) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const double vmax =
      largestSpeedAtStart("cases/blob_stokes.yaml", {"smoothing_length.value=3.75e-5", "time.stokes.tolerance=1e-3"});
  if (rank != 0) return;
  EXPECT_NEAR(vmax / (1.9780039e-5 / 5.0e3), 1.0, 0.03);
}

// The 20 x 20 blob sinking from rest to t = 6e4 s against the quasi-steady FE track (python3 -m
// sph.blob_track_reference: Taylor-Hood solves with the circle at 12 heights, 1/U splined and integrated):
// the centroid sinks 1.256 R (from 4.667 R to 3.411 R above the floor). Once the particles leave the lattice
// the uncorrected SPH divergence is not exact for linear fields, its div v = 0 rows forbid part of the
// divergence-free motions, and the blob sinks only 0.772 R (39 % short; 40 x 40: 0.45 R, 64 % short); with
// time.stokes.gradient_correction (Bonet & Lok) it sinks 1.375 R (9.5 % ahead; 40 x 40: 1.384 R). The bound
// is that error plus 5 % (15 %).
TEST(StokesSolve, CorrectedGradientsKeepTheSinkingTrackOfFiniteElements) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  double sunk[2] = {0.0, 0.0};
  for (int corrected = 0; corrected < 2; ++corrected) {
    ParamTree t = ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/cases/blob_stokes_20.yaml");
    t.applyOverride("time.end=6.0e4");
    t.applyOverride("output.directory=" +
                    sphtest::sharedDirectory(MPI_COMM_WORLD, "stokes_track", std::to_string(corrected)));
    t.applyOverride(std::string("time.stokes.gradient_correction=") + (corrected ? "true" : "false"));
    Simulation sim(MPI_COMM_WORLD, t, kQuiet);
    const double start = blobCentroidHeight(sim.gather());
    sim.run();
    const double end = blobCentroidHeight(sim.gather());
    sunk[corrected] = (start - end) / 1.5e-4;
    if (rank == 0)
      std::printf("20 x 20 blob to 6e4 s, correction %d: sank %.4f R (FE 1.256 R)\n", corrected, sunk[corrected]);
  }
  if (rank != 0) return;
  EXPECT_NEAR(sunk[1] / 1.256, 1.0, 0.15);
  EXPECT_LT(sunk[0] / 1.256, 0.85);  // the uncorrected operators: too slow
}

// Mirrored wall velocities in the constraint (time.stokes.wall_velocity: mirrored, with extrapolated wall
// pressures) on the same 20 x 20 blob against the same FE maximum: measured 1.063 of the FE's (L2 of the
// field 0.183), against 1.219 (L2 0.317) with extrapolated wall pressures alone, the walls' constraint
// rows then under-constraining the near-wall flow (README, 'Stokes regime'). The bound is the measured
// error plus 1 % (7.3 %); without the extension the same check fails by 15 %.
TEST(StokesSolve, CoarseBlobWithMirroredWallVelocityAgainstFiniteElements) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const double vmax = largestSpeedAtStart(
      "cases/blob_stokes_20.yaml",
      {"time.stokes.tolerance=1e-5", "time.stokes.wall_pressure=extrapolated",
       "time.stokes.wall_box={min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}", "time.stokes.wall_velocity=mirrored"});
  if (rank != 0) return;
  const double fe = 1.943023e-5 / 5.0e3;
  EXPECT_NEAR(vmax / fe, 1.0, 0.073);
}

// Mirrored wall velocities on 2 ranks and on 1 (two midpoint steps, as OneRankAgreesWithTwo): the
// extension and its transpose cross the rank boundary through the halo.
TEST(StokesSolve, MirroredWallVelocityOneRankAgreesWithTwo) {
  if (sphtest::worldSize() < 2) GTEST_SKIP() << "needs 2 or more ranks";
  expectOneRankAgreesWithTwo(stokesBox(12, 1e-11, "midpoint", "extrapolated",
                                       ", wall_box: {min: [0.0, 0.0], max: [1.0, 1.0]}, wall_velocity: mirrored"));
}

// wall_velocity: mirrored without a wall box has no faces to mirror across: refused, naming the key.
TEST(StokesSolve, MirroredWallVelocityNeedsAWallBox) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) return;
  ParamTree t = ParamTree::fromString(stokesBox(12, 1e-6, "euler", "extrapolated", ", wall_velocity: mirrored"),
                                      "stokes_box.yaml");
  try {
    Simulation sim(MPI_COMM_SELF, t, kQuiet);
    FAIL() << "a mirrored wall velocity without time.stokes.wall_box was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("wall_velocity"), std::string::npos) << e.what();
  }
}

namespace {

/// Plane Couette flow of two layers, periodic in x: n rows of fluid in 0 <= y < 1 (dx = 1/n, h = 1.2 dx,
/// 8 columns), mu_soft = 1 Pa s below y = 1/2 and mu_stiff above, between three rows of wall particles at
/// rest below y = 0 and three moving at (1, 0) m/s above y = 1 (each wall of its layer's viscosity). The
/// Stokes solve of the positions at t = 0 is the steady flow (no body force).
std::string layeredCouette(int n, double muStiff, const std::string& mean) {
  const double dx = 1.0 / n, w = 3 * dx, lx = 8 * dx;
  std::ostringstream s;
  s.precision(17);
  auto material = [&](const char* name, double mu) {
    s << "  - {name: " << name << ", rest_density: 1.0, viscosity: " << mu
      << ", eos: {type: tait, sound_speed: 1.0, gamma: 1.0}}\n";
  };
  s << "scene: layered_couette\ndimension: 2\nunits: {length: m, mass: kg, time: s}\n"
    << "domain: {min: [0.0, " << -w << "], max: [" << lx << ", " << 1 + w << "], periodic: [true, false]}\n"
    << "materials:\n";
  material("soft", 1.0);
  material("stiff", muStiff);
  material("wall_soft", 1.0);
  material("wall_stiff", muStiff);
  s << "initial_conditions:\n  lattices:\n"
    << "    - {material: soft, min: [0.0, 0.0], max: [" << lx << ", 1.0], spacing: " << dx << ", density: 1.0}\n"
    << "    - {material: wall_soft, boundary: true, min: [0.0, " << -w << "], max: [" << lx << ", 0.0], spacing: " << dx
    << ", density: 1.0}\n"
    << "    - {material: wall_stiff, boundary: true, min: [0.0, 1.0], max: [" << lx << ", " << 1 + w
    << "], spacing: " << dx << ", density: 1.0, velocity: [1.0, 0.0]}\n"
    << "  regions:\n    - {material: stiff, shape: box, min: [0.0, 0.5], max: [" << lx << ", 1.0]}\n"
    << "kernel: wendland_c2\nsmoothing_length: {mode: constant, value: " << 1.2 * dx << "}\n"
    << "physics:\n  gravity: {g: [0.0, 0.0]}\n"
    << "time: {integrator: stokes, stokes: {tolerance: 1.0e-10, viscosity_mean: " << mean
    << "}, end: 1.0, progress_every: 100000}\n";
  return s.str();
}

struct LayerFit {
  double slope, value;  ///< du/dy and u at y = 1/2 of a least-squares line
};

/// The least-squares line u = a + b y through the fluid particles with lo < y < hi, evaluated at y = 1/2.
LayerFit fitLayer(const GatheredParticles& g, const std::vector<int>& boundary, double lo, double hi) {
  double n = 0, sy = 0, su = 0, syy = 0, syu = 0;
  for (std::size_t i = 0; i < g.id.size(); ++i) {
    const double y = g.pos[i].y, u = g.vel[i].x;
    if (boundary[i] || y <= lo || y >= hi) continue;
    n += 1;
    sy += y;
    su += u;
    syy += y * y;
    syu += y * u;
  }
  const double b = (n * syu - sy * su) / (n * syy - sy * sy);
  const double a = (su - b * sy) / n;
  return {b, a + 0.5 * b};
}

}  // namespace

// Two layers of viscosity 1 and 10 Pa s sheared between walls: the exact steady flow is linear in each
// layer with the shear stress mu du/dy the same in both and the velocity continuous at the interface
// y = 1/2. Away from walls and interface (3 spacings) the SPH profile is linear (the Morris sum is exact
// for a linear field on the lattice), so the two lines fitted there must carry one stress (the pair sums
// conserve momentum whatever the pair mean) and, extrapolated to y = 1/2, meet: their gap is the
// interface's spurious resistance. It is measured here in units of the stiff layer's velocity change over
// one spacing (a jump the size of one row's increment of the slower side would be a gross error).
TEST(StokesSolve, LayeredCouetteHarmonicMeanKeepsTheInterfaceVelocityContinuous) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) return;
  const int n = 20;
  const double dx = 1.0 / n, muStiff = 10.0;
  double gap[2] = {0.0, 0.0};
  const char* means[2] = {"harmonic", "arithmetic"};
  for (int m = 0; m < 2; ++m) {
    ParamTree t = ParamTree::fromString(layeredCouette(n, muStiff, means[m]), "layered_couette.yaml");
    Simulation sim(MPI_COMM_SELF, t, kQuiet);
    const GatheredParticles g = sim.gather();
    std::vector<int> boundary(g.id.size());
    for (std::size_t i = 0; i < g.id.size(); ++i) boundary[i] = g.pos[i].y < 0.0 || g.pos[i].y > 1.0;
    const LayerFit soft = fitLayer(g, boundary, 3 * dx, 0.5 - 3 * dx);
    const LayerFit stiff = fitLayer(g, boundary, 0.5 + 3 * dx, 1.0 - 3 * dx);
    ASSERT_GT(soft.slope, 0.0);
    EXPECT_NEAR(1.0 * soft.slope / (muStiff * stiff.slope), 1.0, 1e-6) << means[m];
    gap[m] = (soft.value - stiff.value) / (stiff.slope * dx);
    std::printf("layered Couette, %s mean: soft slope %.6f, stiff slope %.6f, interface gap %.4f stiff increments\n",
                means[m], soft.slope, stiff.slope, gap[m]);
  }
  EXPECT_LT(std::fabs(gap[0]), 0.5);
  EXPECT_LT(std::fabs(gap[0]), std::fabs(gap[1]));
}

// The same coarse blob 100 x as viscous as its surroundings (5e5 in 5e3 Pa s, as cases/blob_stokes_contrast.yaml)
// against the FE solve of the piecewise viscosity (python3 -m sph.stokes_reference --blob-viscosity 100
// --refine 6 --grid 20: max 9.224725e-6 m/s at the 20 x 20 cell centres for mu = 1 Pa s outside; 0.4 % from
// the 5-refinement solve). Measured: 1.056 with the harmonic pair mean (L2 0.176; 0.972 and 0.079 at 40 x 40,
// README 'Variable viscosity'), so the bound is that error plus 1 % (6.6 %); the arithmetic mean stiffens the
// blob's rim and must land further from the reference.
TEST(StokesSolve, CoarseContrastBlobSpeedAgainstFiniteElements) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const double fe = 9.224725e-6 / 5.0e3;
  double ratio[2] = {0.0, 0.0};
  const char* means[2] = {"harmonic", "arithmetic"};
  for (int m = 0; m < 2; ++m) {
    const double vmax =
        largestSpeedAtStart("cases/blob_stokes_20.yaml", {"time.stokes.tolerance=1e-5", "materials.1.viscosity=5e5",
                                                          std::string("time.stokes.viscosity_mean=") + means[m]});
    if (rank != 0) continue;
    ratio[m] = vmax / fe;
    std::printf("contrast blob 20 x 20, %s mean: max speed / FE %.4f\n", means[m], ratio[m]);
  }
  if (rank != 0) return;
  EXPECT_NEAR(ratio[0], 1.0, 0.066);
  EXPECT_GT(std::fabs(ratio[1] - 1.0), std::fabs(ratio[0] - 1.0));
}
