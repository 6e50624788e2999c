// Tests of the cell-list neighbour search against a brute-force search over all pairs, in 1D, 2D
// and 3D, with variable smoothing lengths, halo particles and mixed kernels; lists without stored
// W_ij against the full lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "particle_message.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/physics/HydroTerms.hpp"

using namespace sph;

namespace {

Particles randomParticles(int dim, std::size_t owned, std::size_t halo, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), hdist(0.08, 0.16);
  Particles p;
  p.resize(owned + halo);
  p.nOwned = owned;
  std::vector<std::uint64_t> ids(owned + halo);
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = 1000 + 7 * k;
  std::shuffle(ids.begin(), ids.end(), rng);  // ids unrelated to storage order
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.id[i] = ids[i];
    for (int a = 0; a < dim; ++a) p.pos[i][a] = pos(rng);
    p.h[i] = hdist(rng);
    p.mass[i] = 1.0;
  }
  return p;
}

/// Neighbours of particle i as (id, W, G) sorted by id.
std::vector<std::tuple<std::uint64_t, double, double>> listOf(const Particles& p, const NeighbourList& nl,
                                                              std::size_t i) {
  std::vector<std::tuple<std::uint64_t, double, double>> out;
  for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) out.emplace_back(p.id[nl.index[k]], nl.W[k], nl.G[k]);
  std::sort(out.begin(), out.end());
  return out;
}

struct Case {
  int dim;
  const char* density;
  const char* gradient;
};

class NeighbourSearch : public ::testing::TestWithParam<Case> {};

TEST_P(NeighbourSearch, CellListMatchesBruteForce) {
  const Case c = GetParam();
  const KernelPair kernels{kernelFromName(c.density), kernelFromName(c.gradient)};
  const std::size_t owned = c.dim == 1 ? 300 : (c.dim == 2 ? 600 : 900);
  Particles p = randomParticles(c.dim, owned, owned / 3, 42u + static_cast<unsigned>(c.dim));
  CellGrid grid;
  grid.origin = Vec3{-1.3, -1.3, -1.3};
  grid.dimension = c.dim;
  grid.cellSize = kernels.support() * *std::max_element(p.h.begin(), p.h.end());
  NeighbourList cells, brute;
  buildNeighbourList(p, kernels, grid, cells);
  buildNeighbourListBruteForce(p, kernels, c.dim, brute);
  ASSERT_EQ(cells.offset.size(), owned + 1);
  EXPECT_EQ(cells.pairCount(), brute.pairCount());
  EXPECT_GT(brute.pairCount(), owned);  // the test is not vacuous: particles have neighbours
  for (std::size_t i = 0; i < owned; ++i) {
    const auto a = listOf(p, cells, i), b = listOf(p, brute, i);
    ASSERT_EQ(a.size(), b.size()) << sphtest::particle(p.id[i], p.pos[i]);
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(std::get<0>(a[k]), std::get<0>(b[k])) << sphtest::particle(p.id[i], p.pos[i]) << ", neighbour " << k;
      EXPECT_EQ(std::get<1>(a[k]), std::get<1>(b[k])) << sphtest::particle(p.id[i], p.pos[i]) << ", neighbour " << k;
      EXPECT_EQ(std::get<2>(a[k]), std::get<2>(b[k])) << sphtest::particle(p.id[i], p.pos[i]) << ", neighbour " << k;
    }
    EXPECT_EQ(cells.selfW[i], brute.selfW[i]) << sphtest::particle(p.id[i], p.pos[i]);
  }
}

TEST_P(NeighbourSearch, RefinedCellsMatchBruteForce) {
  // Smoothing lengths over a factor 10 (a blast's hot centre beside its cold surroundings): the grid is
  // refined (cells of 1/4 to 1/8 of the largest reach), and the lists still hold exactly the pairs,
  // W and G of the brute-force search, in the same order as on the particles stored the other way round.
  const Case c = GetParam();
  const KernelPair kernels{kernelFromName(c.density), kernelFromName(c.gradient)};
  const std::size_t owned = c.dim == 1 ? 300 : (c.dim == 2 ? 600 : 900);
  Particles p = randomParticles(c.dim, owned, owned / 3, 17u + static_cast<unsigned>(c.dim));
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> logH(std::log(0.02), std::log(0.2));
  for (std::size_t i = 0; i < p.size(); ++i) p.h[i] = std::exp(logH(rng));
  const auto [hMinIt, hMaxIt] = std::minmax_element(p.h.begin(), p.h.end());
  CellGrid grid;
  grid.origin = Vec3{-1.3, -1.3, -1.3};
  grid.dimension = c.dim;
  grid.cellSize = kernels.support() * *hMaxIt;
  grid.refinement = cellRefinement(*hMinIt, *hMaxIt, c.dim);
  EXPECT_GE(grid.refinement, 4);  // floor(hMax / hMin) ~ 9, capped at 4 in 3D: the refined loop runs
  NeighbourList cells, brute;
  buildNeighbourList(p, kernels, grid, cells);
  buildNeighbourListBruteForce(p, kernels, c.dim, brute);
  EXPECT_EQ(cells.pairCount(), brute.pairCount());
  EXPECT_GT(brute.pairCount(), owned);
  for (std::size_t i = 0; i < owned; ++i) {
    const auto a = listOf(p, cells, i), b = listOf(p, brute, i);
    ASSERT_EQ(a.size(), b.size()) << sphtest::particle(p.id[i], p.pos[i]);
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << sphtest::particle(p.id[i], p.pos[i]);
  }
  // Stored the other way round: each particle's neighbours come in the same sequence of ids.
  Particles r;
  r.resize(p.size());
  r.nOwned = owned;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t from = i < owned ? owned - 1 - i : p.size() - 1 - (i - owned);
    r.id[i] = p.id[from];
    r.pos[i] = p.pos[from];
    r.h[i] = p.h[from];
    r.mass[i] = 1.0;
  }
  NeighbourList reversed;
  buildNeighbourList(r, kernels, grid, reversed);
  for (std::size_t i = 0; i < owned; ++i) {
    const std::size_t j = owned - 1 - i;
    ASSERT_EQ(cells.offset[i + 1] - cells.offset[i], reversed.offset[j + 1] - reversed.offset[j]);
    for (std::size_t k = 0; k < cells.offset[i + 1] - cells.offset[i]; ++k)
      EXPECT_EQ(p.id[cells.index[cells.offset[i] + k]], r.id[reversed.index[reversed.offset[j] + k]])
          << sphtest::particle(p.id[i], p.pos[i]) << ", neighbour " << k;
  }
}

TEST(NeighbourSearch, RefinementOnlyForWidelyDifferentSmoothingLengths) {
  EXPECT_EQ(cellRefinement(1.0, 1.0, 2), 1);
  EXPECT_EQ(cellRefinement(1.0, 2.0, 2), 1);  // uniform-ish h keeps the one-cell stencil
  EXPECT_EQ(cellRefinement(1.0, 3.5, 2), 3);
  EXPECT_EQ(cellRefinement(1.0, 100.0, 1), 16);
  EXPECT_EQ(cellRefinement(1.0, 100.0, 2), 8);
  EXPECT_EQ(cellRefinement(1.0, 100.0, 3), 4);
}

INSTANTIATE_TEST_SUITE_P(AllDimensions, NeighbourSearch,
                         ::testing::Values(Case{1, "cubic_spline", "cubic_spline"}, Case{1, "gaussian", "gaussian"},
                                           Case{2, "cubic_spline", "quartic"}, Case{2, "wendland_c2", "wendland_c2"},
                                           Case{3, "cubic_spline", "spiky"}, Case{3, "gaussian", "cubic_spline"}));

TEST(NeighbourSearch, OrderWithinListIsIndependentOfStorageOrder) {
  // The same particles stored in two different orders give each particle the same neighbour
  // sequence (by id): this is what makes sums independent of the rank count.
  const KernelPair kernels{CubicSplineKernel{}, CubicSplineKernel{}};
  Particles a = randomParticles(2, 400, 0, 7u);
  Particles b;
  b.resize(a.size());
  b.nOwned = a.size();
  std::vector<std::size_t> perm(a.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = perm.size() - 1 - i;
  for (std::size_t i = 0; i < perm.size(); ++i) {
    b.id[i] = a.id[perm[i]];
    b.pos[i] = a.pos[perm[i]];
    b.h[i] = a.h[perm[i]];
    b.mass[i] = 1.0;
  }
  CellGrid grid{Vec3{-1.3, -1.3, 0}, 2.0 * 0.16, 2};
  NeighbourList na, nb;
  buildNeighbourList(a, kernels, grid, na);
  buildNeighbourList(b, kernels, grid, nb);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = perm.size() - 1 - i;  // b[j] is a[i]
    ASSERT_EQ(na.offset[i + 1] - na.offset[i], nb.offset[j + 1] - nb.offset[j]) << sphtest::particle(a.id[i], a.pos[i]);
    for (std::size_t k = 0; k < na.offset[i + 1] - na.offset[i]; ++k) {
      EXPECT_EQ(a.id[na.index[na.offset[i] + k]], b.id[nb.index[nb.offset[j] + k]])
          << sphtest::particle(a.id[i], a.pos[i]) << ", neighbour " << k;
      EXPECT_EQ(na.W[na.offset[i] + k], nb.W[nb.offset[j] + k])
          << sphtest::particle(a.id[i], a.pos[i]) << ", neighbour " << k;
    }
  }
}

TEST_P(NeighbourSearch, VerletListAfterSmallMovesMatchesAFreshSearch) {
  // Candidates built with a skin, then every particle moved by less than skin/2 and every h grown a
  // little (2 max|dx| + support max dh < skin): the refreshed list holds exactly the pairs, W and G
  // of a brute-force search at the new positions, in the order of the neighbours' ids.
  const Case c = GetParam();
  const KernelPair kernels{kernelFromName(c.density), kernelFromName(c.gradient)};
  const std::size_t owned = c.dim == 1 ? 300 : (c.dim == 2 ? 600 : 900);
  Particles p = randomParticles(c.dim, owned, owned / 3, 17u + static_cast<unsigned>(c.dim));
  const double skin = 0.05, hMax = *std::max_element(p.h.begin(), p.h.end());
  CellGrid grid{Vec3{-1.3, -1.3, -1.3}, kernels.support() * hMax + skin, c.dim};
  NeighbourList candidates, refreshed, brute;
  buildNeighbourList(p, kernels, grid, candidates, skin);
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  const double move = 0.2 * skin / std::sqrt(static_cast<double>(c.dim));  // |dx| <= 0.2 skin
  const double growth = 0.1 * skin / kernels.support();                    // support dh <= 0.1 skin
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < c.dim; ++a) p.pos[i][a] += move * step(rng);
    p.h[i] += growth * 0.5 * (1.0 + step(rng));
  }
  refreshNeighbourList(p, kernels, c.dim, candidates, refreshed);
  buildNeighbourListBruteForce(p, kernels, c.dim, brute);
  EXPECT_EQ(refreshed.pairCount(), brute.pairCount());
  EXPECT_GT(candidates.pairCount(), refreshed.pairCount());  // the skin holds pairs beyond the support
  for (std::size_t i = 0; i < owned; ++i) {
    const auto a = listOf(p, refreshed, i), b = listOf(p, brute, i);
    ASSERT_EQ(a.size(), b.size()) << sphtest::particle(p.id[i], p.pos[i]);
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(std::get<0>(a[k]), std::get<0>(b[k])) << sphtest::particle(p.id[i], p.pos[i]) << ", neighbour " << k;
      EXPECT_EQ(std::get<1>(a[k]), std::get<1>(b[k])) << sphtest::particle(p.id[i], p.pos[i]) << ", neighbour " << k;
      EXPECT_EQ(std::get<2>(a[k]), std::get<2>(b[k])) << sphtest::particle(p.id[i], p.pos[i]) << ", neighbour " << k;
    }
    for (std::size_t k = refreshed.offset[i] + 1; k < refreshed.offset[i + 1]; ++k)
      EXPECT_LT(p.id[refreshed.index[k - 1]], p.id[refreshed.index[k]]) << sphtest::particle(p.id[i], p.pos[i]);
    EXPECT_EQ(refreshed.selfW[i], brute.selfW[i]) << sphtest::particle(p.id[i], p.pos[i]);
  }
}

TEST_P(NeighbourSearch, ListsWithoutStoredWGiveTheSameDensityBitForBit) {
  // A run whose terms read no W_ij keeps none (NeighbourList::storesW false) and takes the
  // summation density's sums in the build (sumsDensity): the pairs and G_ij are those of the full
  // lists, and rho_i the summation density's sum m_i W_ii + sum_j m_j W_ij over the full lists' W,
  // in list order, to the last bit; for the cell search, the Verlet refresh and the brute force.
  const Case c = GetParam();
  const KernelPair kernels{kernelFromName(c.density), kernelFromName(c.gradient)};
  const std::size_t owned = c.dim == 1 ? 300 : (c.dim == 2 ? 600 : 900);
  Particles p = randomParticles(c.dim, owned, owned / 3, 23u + static_cast<unsigned>(c.dim));
  std::mt19937 rng(9u);
  std::uniform_real_distribution<double> mass(0.5, 2.0);
  for (std::size_t i = 0; i < p.size(); ++i) p.mass[i] = mass(rng);
  const double skin = 0.05, hMax = *std::max_element(p.h.begin(), p.h.end());
  const CellGrid grid{Vec3{-1.3, -1.3, -1.3}, kernels.support() * hMax + skin, c.dim};
  NeighbourList candidates;
  buildNeighbourList(p, kernels, grid, candidates, skin);
  for (const char* search : {"cell list", "Verlet refresh", "brute force"}) {
    NeighbourList full, lean;
    lean.storesW = false;
    lean.sumsDensity = true;
    for (NeighbourList* nl : {&full, &lean}) {
      if (search[0] == 'c') buildNeighbourList(p, kernels, grid, *nl);
      else if (search[0] == 'V') refreshNeighbourList(p, kernels, c.dim, candidates, *nl);
      else buildNeighbourListBruteForce(p, kernels, c.dim, *nl);
    }
    SCOPED_TRACE(search);
    EXPECT_TRUE(lean.W.empty());
    EXPECT_TRUE(lean.selfW.empty());
    ASSERT_EQ(lean.densitySum.size(), owned);
    EXPECT_EQ(lean.offset, full.offset);
    EXPECT_EQ(lean.index, full.index);
    EXPECT_EQ(lean.G, full.G);
    EXPECT_GT(full.pairCount(), owned);  // not vacuous: particles have neighbours
    for (std::size_t i = 0; i < owned; ++i) {
      double rho = p.mass[i] * full.selfW[i];
      for (std::size_t k = full.offset[i]; k < full.offset[i + 1]; ++k) rho += p.mass[full.index[k]] * full.W[k];
      EXPECT_EQ(lean.densitySum[i], rho) << sphtest::particle(p.id[i], p.pos[i]);
    }
    // the summation density term reads either list to the same bits
    SceneConfig scene;
    scene.dimension = c.dim;
    scene.kernel = kernels;
    Particles a = p, b = p;
    PhysicsContext fromW{a, full, scene}, fromSums{b, lean, scene};
    SummationDensity density;
    density.compute(fromW);
    density.compute(fromSums);
    for (std::size_t i = 0; i < owned; ++i) EXPECT_EQ(a.rho[i], b.rho[i]) << sphtest::particle(p.id[i], p.pos[i]);
  }
}

TEST(NeighbourSearch, RefusesCellsSmallerThanTheSupport) {
  Particles p = randomParticles(1, 10, 0, 3u);
  CellGrid grid{Vec3{-2, 0, 0}, 0.1, 1};
  NeighbourList nl;
  EXPECT_THROW(buildNeighbourList(p, KernelPair{CubicSplineKernel{}, CubicSplineKernel{}}, grid, nl),
               std::runtime_error);
}

}  // namespace
