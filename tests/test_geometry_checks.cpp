// Geometry checks of the initial particles (include/sph/scenes/GeometryChecks.hpp): the cell-hash
// overlap search against a search of every pair; scenes with the same lattice twice, overlapping
// lattices, a lattice partly or wholly outside the domain and a file with a duplicate particle are
// refused with the first offending pair or particle named; neighbours one spacing apart (touching
// lattices, the walls of the cavities, Morris wall lines at half the fluid's spacing) are accepted;
// the time of the check at 1e6 particles.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "sph/io/Params.hpp"
#include "sph/io/SceneConfig.hpp"
#include "sph/scenes/GeometryChecks.hpp"
#include "sph/scenes/InitialConditions.hpp"

using namespace sph;

namespace {

/// The first overlapping pair by the definition, over every pair: smallest j, then smallest i.
OverlapPair bruteForceFirstOverlap(const std::vector<Vec3>& pos, const std::vector<Vec3>& reach,
                                   const GeometryBox& box) {
  for (std::size_t j = 0; j < pos.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      bool all = true;
      for (int a = 0; a < box.dimension && all; ++a) {
        double dx = pos[i][a] - pos[j][a];
        if (box.periodic[a]) {
          const double period = box.hi[a] - box.lo[a];
          while (dx > period / 2) dx -= period;
          while (dx < -period / 2) dx += period;
        }
        all = std::abs(dx) < std::min(reach[i][a], reach[j][a]);
      }
      if (all) return {i, j, true};
    }
  return {};
}

/// A 1D/2D/3D scene of one ideal gas whose initial_conditions section is `ic` (YAML, indented).
std::string scene(int dim, const std::string& domain, const std::string& ic) {
  return "scene: geometry\n"
         "dimension: " +
         std::to_string(dim) +
         "\n"
         "units: {length: m, mass: kg, time: s}\n"
         "domain: " +
         domain +
         "\n"
         "materials:\n"
         "  - name: gas\n"
         "    eos: {type: ideal_gas, gamma: 1.4}\n"
         "initial_conditions:\n" +
         ic +
         "kernel: cubic_spline\n"
         "smoothing_length: {mode: constant, value: 0.1}\n"
         "physics: {summation_density: {}, equation_of_state: {}, pressure_gradient: {}}\n"
         "time: {mode: fixed, dt: 0.001, end: 0.002}\n";
}

/// The SceneError message of building the initial conditions of `text` ("" when accepted).
std::string refusal(const std::string& text, const std::string& name = "geometry.yaml") {
  ParamTree tree = ParamTree::fromString(text, name);
  const SceneConfig config = parseSceneConfig(tree.root(), name);
  try {
    buildInitialConditions(tree.root().child("initial_conditions"), config);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

/// The particles of the lattices of `text` before any check (buildLattices alone).
InitialParticles latticesOf(const std::string& text) {
  ParamTree tree = ParamTree::fromString(text, "geometry.yaml");
  const SceneConfig config = parseSceneConfig(tree.root(), "geometry.yaml");
  return buildLattices(tree.root().child("initial_conditions"), config);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<Vec3> reachOf(const InitialParticles& p) {
  std::vector<Vec3> reach(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) reach[k] = p.spacing[k] * p.sourceOf(k).overlapFraction;
  return reach;
}

}  // namespace

// ------------------------------------------------------------------ the search against every pair

TEST(OverlapSearch, FindsTheSamePairAsASearchOfEveryPair) {
  // Random points with reaches spread over a factor 20 (several levels of the hash), in 1D, 2D and
  // 3D, with and without periodic axes; few enough overlaps that the first pair is not trivial.
  std::mt19937_64 rng(12345);
  int withOverlap = 0, without = 0;
  for (int trial = 0; trial < 60; ++trial) {
    GeometryBox box;
    box.dimension = 1 + trial % 3;
    const bool periodic = (trial / 3) % 2 == 1;
    const std::size_t n = 50 + static_cast<std::size_t>(rng() % 600);
    for (int a = 0; a < box.dimension; ++a) {
      box.lo[a] = -1.0 + 0.1 * a;
      box.hi[a] = 1.0 + 0.2 * a;
      box.periodic[a] = periodic && a != 1;
    }
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // The reach scales so that about one point in ten has a partner within it.
    const double volume = std::pow(2.0, box.dimension);
    const double scale = trial % 4 == 1 ? 0.002 : 0.05 + 0.3 * unit(rng);
    const double typical = std::pow(volume / static_cast<double>(n), 1.0 / box.dimension) * scale;
    std::vector<Vec3> pos(n), reach(n);
    for (std::size_t k = 0; k < n; ++k) {
      for (int a = 0; a < box.dimension; ++a) {
        pos[k][a] = box.lo[a] + unit(rng) * (box.hi[a] - box.lo[a]);
        reach[k][a] = typical * std::pow(20.0, unit(rng) - 0.5);
      }
      if (trial % 5 == 0 && k % 7 == 3) pos[k] = pos[rng() % (k + 1)];  // exact duplicates
      if (k % 11 == 0) reach[k] = Vec3{};                               // reach 0: overlaps nothing
    }
    if (periodic && trial % 2 == 0) {  // a pair 1e-9 apart across the wrap
      pos[n - 1][0] = box.hi[0] - 1e-9;
      pos[n - 2] = pos[n - 1];
      pos[n - 2][0] = box.lo[0];
    }
    const OverlapPair expected = bruteForceFirstOverlap(pos, reach, box);
    const OverlapPair found = findFirstOverlap(pos, reach, box);
    ASSERT_EQ(found.found, expected.found) << "trial " << trial;
    if (expected.found) {
      EXPECT_EQ(found.first, expected.first) << "trial " << trial;
      EXPECT_EQ(found.second, expected.second) << "trial " << trial;
      ++withOverlap;
    } else {
      ++without;
    }
  }
  // Both outcomes were exercised.
  EXPECT_GT(withOverlap, 10);
  EXPECT_GT(without, 3);
}

TEST(OverlapSearch, PeriodicNeighboursAcrossTheWrapOverlap) {
  GeometryBox box;
  box.dimension = 2;
  box.lo = {0, 0, 0};
  box.hi = {1, 1, 0};
  const std::vector<Vec3> pos = {{0.001, 0.5, 0}, {0.999, 0.5, 0}};
  const std::vector<Vec3> reach = {{0.01, 0.01, 0}, {0.01, 0.01, 0}};
  EXPECT_FALSE(findFirstOverlap(pos, reach, box).found);  // 0.998 apart without the wrap
  box.periodic[0] = true;
  const OverlapPair p = findFirstOverlap(pos, reach, box);  // 0.002 apart through it
  ASSERT_TRUE(p.found);
  EXPECT_EQ(p.first, 0u);
  EXPECT_EQ(p.second, 1u);
}

TEST(OverlapSearch, PointsOutsideTheBox) {
  GeometryBox box;
  box.dimension = 2;
  box.lo = {0, 0, 0};
  box.hi = {1, 1, 0};
  EXPECT_EQ(findFirstOutside({{0, 0, 0}, {1, 1, 0}, {0.5, 0.5, 7}}, box), 3u);  // closed box; z unused in 2D
  EXPECT_EQ(findFirstOutside({{0.5, 0.5, 0}, {1.0 + 1e-12, 0.5, 0}}, box), 1u);
  EXPECT_EQ(findFirstOutside({{0.5, std::nan(""), 0}}, box), 0u);
  box.periodic[1] = true;
  EXPECT_EQ(findFirstOutside({{1, 0.5, 0}, {0.5, 1.0, 0}}, box), 1u);  // [min, max) on the periodic axis
}

// ------------------------------------------------------------------ scenes

const char* kDomain2d = "{min: [0.0, 0.0], max: [1.0, 1.0]}";

TEST(GeometryRefused, TheSameLatticeListedTwiceNamesParticleZeroAndItsCopy) {
  const std::string lattice =
      "    - {material: gas, min: [0.0, 0.0], max: [0.5, 1.0], spacing: 0.05, density: 1.0, pressure: 1.0}\n";
  const std::string m = refusal(scene(2, kDomain2d, "  lattices:\n" + lattice + lattice));
  // 10 x 20 = 200 points; the copy's first point (particle 200) lies on particle 0.
  EXPECT_TRUE(has(m, "key 'initial_conditions.lattices.1' in geometry.yaml")) << m;
  EXPECT_TRUE(has(m,
                  "particle 200 (point (0, 0) of the lattice) at (0.025, 0.025) m overlaps particle 0 (point "
                  "(0, 0) of the lattice) of initial_conditions.lattices.0 at (0.025, 0.025) m"))
      << m;
  EXPECT_TRUE(has(m, "closer than 0.75 x the smaller spacing")) << m;
}

TEST(GeometryRefused, LatticesOverlappingByHalfASpacingNameTheFirstPairOfEveryPairs) {
  // The second lattice is staggered by half a spacing on both axes against the first: no two points
  // coincide (0.035 m apart), yet the region [0.25, 0.5)^2 holds both lattices (twice the density).
  const std::string text = scene(2, kDomain2d,
                                 "  lattices:\n"
                                 "    - {material: gas, min: [0.0, 0.0], max: [0.5, 0.5], spacing: 0.05, density: 1.0, "
                                 "pressure: 1.0}\n"
                                 "    - {material: gas, min: [0.25, 0.25], max: [0.75, 0.75], spacing: 0.05, offset: "
                                 "0.0, density: 1.0, pressure: 1.0}\n");
  const InitialParticles p = latticesOf(text);
  GeometryBox box;
  box.dimension = 2;
  box.hi = {1, 1, 0};
  const OverlapPair truth = bruteForceFirstOverlap(p.pos, reachOf(p), box);
  ASSERT_TRUE(truth.found);
  EXPECT_EQ(truth.second, 100u);  // the second lattice's first point, (0.25, 0.25)
  const std::string m = refusal(text);
  EXPECT_TRUE(has(m, "key 'initial_conditions.lattices.1'")) << m;
  EXPECT_TRUE(has(m, "particle " + std::to_string(truth.second) + " (point (0, 0) of the lattice) at (0.25, 0.25) m"))
      << m;
  EXPECT_TRUE(has(m, "overlaps particle " + std::to_string(truth.first) + " (")) << m;
  EXPECT_TRUE(has(m, "they are (0.025, 0.025) m apart per axis")) << m;
}

TEST(GeometryRefused, ALatticePartlyOutsideTheDomainNamesItsFirstParticleOutside) {
  const std::string m = refusal(
      scene(2, kDomain2d,
            "  lattices:\n"
            "    - {material: gas, min: [0.0, 0.0], max: [1.0, 0.5], spacing: 0.1, density: 1.0, pressure: 1.0}\n"
            "    - {material: gas, min: [0.0, 0.5], max: [1.0, 1.2], spacing: 0.1, density: 1.0, pressure: 1.0}\n"));
  // The second lattice (ids from 50) has rows at y = 0.55 .. 1.15: the first outside is the first
  // point of the row at y = 1.05, point (0, 5).
  EXPECT_TRUE(has(m, "key 'initial_conditions.lattices.1'")) << m;
  EXPECT_TRUE(has(m,
                  "particle 100 (point (0, 5) of the lattice) at (0.05, 1.05) m lies outside the domain (0, 0) to "
                  "(1, 1) m along y; 20 of its 70 particles lie outside"))
      << m;
}

TEST(GeometryRefused, ALatticeWhollyOutsideTheDomain) {
  const std::string m =
      refusal(scene(1, "{min: [0.0], max: [1.0]}",
                    "  lattices:\n"
                    "    - {material: gas, min: [0.0], max: [1.0], spacing: 0.1, density: 1.0, pressure: 1.0}\n"
                    "    - {material: gas, min: [2.0], max: [3.0], spacing: 0.1, density: 1.0, pressure: 1.0}\n"));
  EXPECT_TRUE(has(m, "key 'initial_conditions.lattices.1'")) << m;
  EXPECT_TRUE(has(m, "particle 10 (point (0) of the lattice) at (2.05) m lies outside")) << m;
  EXPECT_TRUE(has(m, "10 of its 10 particles lie outside")) << m;
}

TEST(GeometryRefused, APointOnMaxOfAPeriodicAxis) {
  const std::string m = refusal(scene(1, "{min: [0.0], max: [1.0], periodic: [true]}",
                                      "  lattices:\n"
                                      "    - {material: gas, min: [0.0], max: [1.0], spacing: 0.1, offset: 0.0, "
                                      "include_max: true, density: 1.0, pressure: 1.0}\n"));
  EXPECT_TRUE(has(m,
                  "particle 10 (point (10) of the lattice) at (1) m lies outside the domain (0) to (1) m along x "
                  "(periodic)"))
      << m;
}

TEST(GeometryRefused, ABoundaryLineOnTheFluidAndALineOfCoincidentPoints) {
  const std::string fluid =
      "  lattices:\n"
      "    - {material: gas, min: [0.0, 0.0], max: [1.0, 1.0], spacing: 0.1, density: 1.0, pressure: 1.0}\n";
  // A wall line through the middle of the fluid, on its points (0.05, 0.55) ...
  std::string m = refusal(scene(2, kDomain2d,
                                fluid + "  boundaries:\n"
                                        "    - {material: gas, from: [0.05, 0.55], to: [0.95, 0.55], count: 10, mass: "
                                        "0.01}\n"));
  EXPECT_TRUE(has(m, "key 'initial_conditions.boundaries.0'")) << m;
  EXPECT_TRUE(has(m,
                  "particle 100 (point 0 of 10) at (0.05, 0.55) m overlaps particle 50 (point (0, 5) of the "
                  "lattice) of initial_conditions.lattices.0"))
      << m;
  // ... and a line of three points from a point to itself.
  m = refusal(scene(2, kDomain2d,
                    fluid + "  boundaries:\n"
                            "    - {material: gas, from: [0.0, 0.0], to: [0.0, 0.0], count: 3, mass: 0.01}\n"));
  EXPECT_TRUE(has(m, "key 'initial_conditions.boundaries.0.to'")) << m;
  EXPECT_TRUE(has(m, "the 3 particles of the line would lie on one point")) << m;
}

TEST(GeometryRefused, AFileWithADuplicateParticleNamesBothRows) {
  // The corpus scene: 20 particles at the cell centres of [-0.5, 0.5), row 20 a copy of row 5.
  const std::string path = std::string(SPH_SOURCE_DIR) + "/tests/bad_scenes/ic_file_duplicate_particle.yaml";
  ParamTree tree = ParamTree::fromFile(path);
  const SceneConfig config = parseSceneConfig(tree.root(), path);
  std::string m;
  try {
    buildInitialConditions(tree.root().child("initial_conditions"), config);
  } catch (const SceneError& e) {
    m = e.what();
  }
  EXPECT_TRUE(has(m, "key 'initial_conditions.file'")) << m;
  EXPECT_TRUE(has(m, "particle 20 (row 20 of /PartType0 of file '")) << m;
  EXPECT_TRUE(has(m, "overlaps particle 5 (row 5 of /PartType0 of file '")) << m;
  EXPECT_TRUE(has(m, "closer than 0.1 x the smaller spacing")) << m;
}

// ------------------------------------------------------------------ accepted

TEST(GeometryAccepted, NeighboursOneSpacingApartAndMorrisWallLines) {
  // Touching lattices of two spacings (offsets 0 and 1 leave 1 coarse spacing between them), wall
  // layers around a box as in cases/cavity_adami_*.yaml, and Morris lines on the edges at half the
  // fluid's spacing as in cases/cavity_morris.yaml.
  EXPECT_EQ(
      refusal(scene(1, "{min: [-0.6], max: [0.6]}",
                    "  lattices:\n"
                    "    - {material: gas, min: [-0.6], max: [0.0], spacing: 0.001875, offset: 0.0, density: 1.0, "
                    "pressure: 1.0}\n"
                    "    - {material: gas, min: [0.0], max: [0.6], spacing: 0.0075, offset: 1.0, include_max: "
                    "true, density: 0.25, pressure: 0.1795}\n")),
      "");
  EXPECT_EQ(refusal(scene(2, "{min: [-0.3, -0.3], max: [1.3, 1.3]}",
                          "  lattices:\n"
                          "    - {material: gas, min: [0.0, 0.0], max: [1.0, 1.0], spacing: 0.1, density: 1.0, "
                          "pressure: 1.0}\n"
                          "    - {material: gas, boundary: true, min: [-0.3, 1.0], max: [1.3, 1.3], spacing: 0.1, "
                          "density: 1.0, pressure: 1.0}\n"
                          "    - {material: gas, boundary: true, min: [-0.3, -0.3], max: [1.3, 0.0], spacing: 0.1, "
                          "density: 1.0, pressure: 1.0}\n"
                          "    - {material: gas, boundary: true, min: [-0.3, 0.0], max: [0.0, 1.0], spacing: 0.1, "
                          "density: 1.0, pressure: 1.0}\n"
                          "    - {material: gas, boundary: true, min: [1.0, 0.0], max: [1.3, 1.0], spacing: 0.1, "
                          "density: 1.0, pressure: 1.0}\n")),
            "");
  EXPECT_EQ(refusal(scene(2, kDomain2d,
                          "  lattices:\n"
                          "    - {material: gas, min: [0.0, 0.0], max: [1.0, 1.0], spacing: 0.1, density: 1.0, "
                          "pressure: 1.0}\n"
                          "  boundaries:\n"
                          "    - {material: gas, from: [0.0, 1.0], to: [1.0, 1.0], count: 21, mass: 0.01}\n"
                          "    - {material: gas, from: [0.0, 0.0], to: [1.0, 0.0], count: 21, mass: 0.01}\n"
                          "    - {material: gas, from: [0.0, 0.05], to: [0.0, 0.95], count: 19, mass: 0.01}\n"
                          "    - {material: gas, from: [1.0, 0.05], to: [1.0, 0.95], count: 19, mass: 0.01}\n")),
            "");
  // A region re-labels lattice particles: no particle is added, nothing overlaps.
  EXPECT_EQ(refusal(scene(2, kDomain2d,
                          "  lattices:\n"
                          "    - {material: gas, min: [0.0, 0.0], max: [1.0, 1.0], spacing: 0.1, density: 1.0, "
                          "pressure: 1.0}\n"
                          "  regions:\n"
                          "    - {material: gas, shape: circle, center: [0.5, 0.5], radius: 0.2, density: 2.0, mass: "
                          "0.02}\n")),
            "");
}

TEST(GeometryAccepted, AllowOverlapKeepsDuplicatesButNotParticlesOutside) {
  const std::string lattice =
      "    - {material: gas, min: [0.0, 0.0], max: [0.5, 1.0], spacing: 0.05, density: 1.0, pressure: 1.0}\n";
  EXPECT_EQ(refusal(scene(2, kDomain2d, "  allow_overlap: true\n  lattices:\n" + lattice + lattice)), "");
  const std::string m = refusal(scene(2, kDomain2d,
                                      "  allow_overlap: true\n  lattices:\n" + lattice +
                                          "    - {material: gas, min: [0.0, 0.9], max: [0.5, 1.1], spacing: 0.05, "
                                          "density: 1.0, pressure: 1.0}\n"));
  EXPECT_TRUE(has(m, "key 'initial_conditions.lattices.1'") && has(m, "lies outside the domain")) << m;
}

// ------------------------------------------------------------------ 1e6 particles

TEST(GeometryCheckTime, AMillionParticles) {
  // 100^3 particles on a lattice, none overlapping: the check's time (CPU time of this process,
  // which a loaded machine changes less than the wall clock), with a generous bound.
  const int n = 100;
  const double dx = 1.0 / n;
  GeometryBox box;
  box.dimension = 3;
  box.hi = {1, 1, 1};
  std::vector<Vec3> pos;
  pos.reserve(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) pos.push_back({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx});
  const std::vector<Vec3> reach(pos.size(), Vec3{0.75 * dx, 0.75 * dx, 0.75 * dx});
  const std::clock_t cpu = std::clock();
  const auto wall = std::chrono::steady_clock::now();
  EXPECT_FALSE(findFirstOverlap(pos, reach, box).found);
  const double cpuSeconds = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  const double wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  std::printf("overlap check of %zu particles in 3D: %.3f s CPU, %.3f s wall\n", pos.size(), cpuSeconds, wallSeconds);
  EXPECT_LT(cpuSeconds, 20.0);
}
