// Decomposition unit tests (serial): weighted slab cuts and METIS partitions balance the work, and
// the cell map's halo search finds exactly the ranks whose cells lie within the halo width.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "sph/parallel/Decomposition.hpp"

using namespace sph;

namespace {

std::vector<Vec3> latticePoints(int dim, int n) {
  std::vector<Vec3> x;
  for (int k = 0; k < (dim == 3 ? n : 1); ++k)
    for (int j = 0; j < (dim >= 2 ? n : 1); ++j)
      for (int i = 0; i < n; ++i)
        x.push_back(Vec3{(i + 0.5) / n, dim >= 2 ? (j + 0.5) / n : 0.0, dim == 3 ? (k + 0.5) / n : 0.0});
  return x;
}

std::vector<double> workPerRank(const Decomposition& d, int ranks, const std::vector<Vec3>& x,
                                const std::vector<double>& w) {
  std::vector<double> work(static_cast<std::size_t>(ranks), 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) work[static_cast<std::size_t>(d.owner(x[k]))] += w[k];
  return work;
}

TEST(Slabs, WeightedCutsBalanceTheWork) {
  // Work rising linearly with x: equal particle counts would be unbalanced by 3:1 on 2 ranks.
  const auto x = latticePoints(1, 10000);
  std::vector<double> w(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) w[k] = 1.0 + 10.0 * x[k].x;
  for (int ranks : {2, 3, 4, 7}) {
    std::vector<double> along(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) along[k] = x[k].x;
    const auto d = SlabDecomposition::balanced(0, ranks, along, w);
    const auto work = workPerRank(d, ranks, x, w);
    const double mean = std::accumulate(work.begin(), work.end(), 0.0) / ranks;
    for (std::size_t r = 0; r < work.size(); ++r)
      EXPECT_NEAR(work[r] / mean, 1.0, 0.01) << "rank " << r << " of " << ranks;
  }
}

class Metis : public ::testing::TestWithParam<std::pair<int, int>> {};  // dimension, ranks

TEST_P(Metis, PartitionBalancesTheWork) {
  const auto [dim, ranks] = GetParam();
  const auto x = latticePoints(dim, dim == 2 ? 200 : 40);
  std::vector<double> w(x.size(), 25.0);  // large weights: their sum must not overflow METIS's integers
  CoarseGrid grid;
  grid.lo = Vec3{0, 0, 0};
  grid.hi = Vec3{1, 1, 1};
  grid.dimension = dim;
  for (int a = 0; a < dim; ++a) grid.cells[a] = 16;
  const CellMapDecomposition d = metisPartition(grid, ranks, x, w);
  const auto work = workPerRank(d, ranks, x, w);
  const double mean = std::accumulate(work.begin(), work.end(), 0.0) / ranks;
  // METIS balances to its default 3 % load imbalance on the cell graph (cells of ~150 particles).
  for (std::size_t r = 0; r < work.size(); ++r)
    EXPECT_NEAR(work[r] / mean, 1.0, 0.06) << dim << "D, rank " << r << " of " << ranks;
  // The same input gives the same map (every rank computes it independently).
  EXPECT_EQ(metisPartition(grid, ranks, x, w).owners(), d.owners());
}

INSTANTIATE_TEST_SUITE_P(DimensionsAndRanks, Metis,
                         ::testing::Values(std::make_pair(2, 2), std::make_pair(2, 3), std::make_pair(2, 4),
                                           std::make_pair(3, 2), std::make_pair(3, 4)));

TEST(CellMap, HaloRanksMatchABruteForceOverCells) {
  CoarseGrid grid;
  grid.lo = Vec3{0, 0, 0};
  grid.hi = Vec3{1, 1, 0};
  grid.dimension = 2;
  grid.cells[0] = grid.cells[1] = 8;
  std::vector<int> owners(64);
  std::mt19937 rng(3);
  for (auto& o : owners) o = static_cast<int>(rng() % 4);
  const CellMapDecomposition d(grid, owners, "test");
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::vector<int> found;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 x{u(rng), u(rng), 0};
    const double width = 0.05 + 0.2 * (trial % 3);
    d.haloRanks(x, width, 0, found);
    std::vector<int> expected;
    // Brute force: sample each cell's box finely (edge cells extend outwards).
    for (int c = 0; c < 64; ++c) {
      const int i = c % 8, j = c / 8;
      const double xlo = i == 0 ? -10 : i / 8.0, xhi = i == 7 ? 10 : (i + 1) / 8.0;
      const double ylo = j == 0 ? -10 : j / 8.0, yhi = j == 7 ? 10 : (j + 1) / 8.0;
      const double cx = std::clamp(x.x, xlo, xhi), cy = std::clamp(x.y, ylo, yhi);
      if (std::hypot(cx - x.x, cy - x.y) < width && owners[static_cast<std::size_t>(c)] != 0 &&
          std::find(expected.begin(), expected.end(), owners[static_cast<std::size_t>(c)]) == expected.end())
        expected.push_back(owners[static_cast<std::size_t>(c)]);
    }
    std::sort(found.begin(), found.end());
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(found, expected) << "at (" << x.x << ", " << x.y << "), width " << width;
  }
}

}  // namespace
