// NeighbourList: cell-list construction (counting sort of particles into cells of a globally
// anchored grid, each cell ordered by global id) and the kernel-templated pair loop.
#include "sph/neighbours/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "sph/neighbours/PairView.hpp"

namespace sph {
namespace {

struct CellIndexing {
  long lo[3] = {0, 0, 0};
  long n[3] = {1, 1, 1};
  std::size_t cellCount() const { return static_cast<std::size_t>(n[0] * n[1] * n[2]); }
  std::size_t flat(const long c[3]) const {
    return static_cast<std::size_t>(((c[2] - lo[2]) * n[1] + (c[1] - lo[1])) * n[0] + (c[0] - lo[0]));
  }
};

inline long cellCoord(double x, double origin, double size) {
  return static_cast<long>(std::floor((x - origin) / size));
}

/// Empties `out` for the lists of `nOwned` particles (offsets and self-contributions sized).
inline void startLists(std::size_t nOwned, NeighbourList& out) {
  out.offset.assign(nOwned + 1, 0);
  out.selfW.resize(nOwned);
  out.index.clear();
  out.W.clear();
  out.G.clear();
}

/// Appends j to the list being built when r_ij < support h_ij + skin, with W_ij and G_ij: the one
/// pair test and kernel evaluation of both the cell search and the Verlet-list refresh.
template <class KD, class KG>
inline void addIfInReach(const Particles& p, const KernelEvaluator<KD>& kd, const KernelEvaluator<KG>& kg,
                         double support, double skin, const Vec3& xi, double hi, std::uint32_t j, NeighbourList& out) {
  const double r2 = norm2(xi - p.pos[j]);
  const double hij = pairSmoothingLength(hi, p.h[j]);
  const double reachR = support * hij + skin;
  if (r2 >= reachR * reachR) return;
  const double r = std::sqrt(r2);
  out.index.push_back(j);
  out.W.push_back(kd.W(r, hij));
  out.G.push_back(r > 0.0 ? kg.dWdr(r, hij) / r : 0.0);
}

template <class KD, class KG>
void pairLoop(const Particles& p, const CellGrid& grid, const std::vector<long>& cellOf, const CellIndexing& cells,
              const std::vector<std::size_t>& cellStart, const std::vector<std::uint32_t>& sorted, double skin,
              NeighbourList& out) {
  const int dim = grid.dimension;
  const KernelEvaluator<KD> kd(dim);
  const KernelEvaluator<KG> kg(dim);
  const double support = std::max(KD::support, KG::support);
  const std::size_t nOwned = p.nOwned;
  startLists(nOwned, out);
  const int reach[3] = {1, dim >= 2 ? 1 : 0, dim >= 3 ? 1 : 0};
  for (std::size_t i = 0; i < nOwned; ++i) {
    out.offset[i] = out.index.size();
    out.selfW[i] = kd.W(0.0, p.h[i]);
    const Vec3 xi = p.pos[i];
    const double hi = p.h[i];
    long ci[3] = {cellOf[3 * i], cellOf[3 * i + 1], cellOf[3 * i + 2]};
    for (int dz = -reach[2]; dz <= reach[2]; ++dz)
      for (int dy = -reach[1]; dy <= reach[1]; ++dy)
        for (int dx = -reach[0]; dx <= reach[0]; ++dx) {
          const long c[3] = {ci[0] + dx, ci[1] + dy, ci[2] + dz};
          bool inside = true;
          for (int a = 0; a < 3; ++a) inside = inside && c[a] >= cells.lo[a] && c[a] < cells.lo[a] + cells.n[a];
          if (!inside) continue;
          const std::size_t cell = cells.flat(c);
          for (std::size_t s = cellStart[cell]; s < cellStart[cell + 1]; ++s) {
            const std::uint32_t j = sorted[s];
            if (j == i) continue;
            addIfInReach(p, kd, kg, support, skin, xi, hi, j, out);
          }
        }
  }
  out.offset[nOwned] = out.index.size();
}

}  // namespace

void buildNeighbourList(const Particles& p, const KernelPair& kernels, const CellGrid& grid, NeighbourList& out,
                        double skin) {
  const std::size_t n = p.size();
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("too many particles on one rank for 32-bit neighbour indices");
  if (!(grid.cellSize > 0)) throw std::runtime_error("cell size must be positive");
  const double hMax = p.h.empty() ? 0.0 : *std::max_element(p.h.begin(), p.h.end());
  if (grid.cellSize < (kernels.support() * hMax + skin) * (1.0 - 1e-12))
    throw std::runtime_error("cell size " + std::to_string(grid.cellSize) + " is below the kernel support " +
                             std::to_string(kernels.support() * hMax));
  // Cell coordinates of every particle (owned and halo) on the global grid.
  std::vector<long> cellOf(3 * n, 0);
  CellIndexing cells;
  long hiCell[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < grid.dimension; ++a) {
      const long c = cellCoord(p.pos[i][a], grid.origin[a], grid.cellSize);
      cellOf[3 * i + static_cast<std::size_t>(a)] = c;
      if (i == 0 || c < cells.lo[a]) cells.lo[a] = c;
      if (i == 0 || c > hiCell[a]) hiCell[a] = c;
    }
  }
  double totalCells = 1.0;
  for (int a = 0; a < grid.dimension; ++a) {
    cells.n[a] = n ? hiCell[a] - cells.lo[a] + 1 : 1;
    totalCells *= static_cast<double>(cells.n[a]);
  }
  if (totalCells > 64.0 * static_cast<double>(n) + 1e6)
    throw std::runtime_error("particles spread over " + std::to_string(totalCells) + " cells for " + std::to_string(n) +
                             " particles: the smoothing length is far below the extent of the particles");
  // Counting sort into cells, then order each cell by global id.
  const std::size_t nc = cells.cellCount();
  std::vector<std::size_t> cellStart(nc + 1, 0);
  std::vector<std::size_t> flatOf(n);
  for (std::size_t i = 0; i < n; ++i) {
    flatOf[i] = cells.flat(&cellOf[3 * i]);
    ++cellStart[flatOf[i] + 1];
  }
  std::partial_sum(cellStart.begin(), cellStart.end(), cellStart.begin());
  std::vector<std::uint32_t> sorted(n);
  std::vector<std::size_t> fill(cellStart.begin(), cellStart.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted[fill[flatOf[i]]++] = static_cast<std::uint32_t>(i);
  for (std::size_t c = 0; c < nc; ++c)
    std::sort(sorted.begin() + static_cast<long>(cellStart[c]), sorted.begin() + static_cast<long>(cellStart[c + 1]),
              [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });

  std::visit(
      [&](auto kd, auto kg) {
        using KD = decltype(kd);
        using KG = decltype(kg);
        pairLoop<KD, KG>(p, grid, cellOf, cells, cellStart, sorted, skin, out);
      },
      kernels.density, kernels.gradient);
  if (skin > 0.0) {
    // Candidates of a Verlet list, ordered by global id: the pairs refreshNeighbourList keeps are
    // then in the same order whenever the list was built, so results do not depend on the rebuilds.
    for (std::size_t i = 0; i < p.nOwned; ++i)
      std::sort(out.index.begin() + static_cast<long>(out.offset[i]),
                out.index.begin() + static_cast<long>(out.offset[i + 1]),
                [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
    out.W.clear();  // refreshNeighbourList evaluates the kernels at each step's positions
    out.G.clear();
  }
}

void refreshNeighbourList(const Particles& p, const KernelPair& kernels, int dimension, const NeighbourList& candidates,
                          NeighbourList& out) {
  std::visit(
      [&](auto kdType, auto kgType) {
        using KD = decltype(kdType);
        using KG = decltype(kgType);
        const int dim = dimension;
        const KernelEvaluator<KD> kd(dim);
        const KernelEvaluator<KG> kg(dim);
        const double support = std::max(KD::support, KG::support);
        const std::size_t nOwned = p.nOwned;
        startLists(nOwned, out);
        for (std::size_t i = 0; i < nOwned; ++i) {
          out.offset[i] = out.index.size();
          out.selfW[i] = kd.W(0.0, p.h[i]);
          const Vec3 xi = p.pos[i];
          const double hi = p.h[i];
          for (std::size_t k = candidates.offset[i]; k < candidates.offset[i + 1]; ++k)
            addIfInReach(p, kd, kg, support, 0.0, xi, hi, candidates.index[k], out);
        }
        out.offset[nOwned] = out.index.size();
      },
      kernels.density, kernels.gradient);
}

void buildNeighbourListBruteForce(const Particles& p, const KernelPair& kernels, int dimension, NeighbourList& out) {
  const double support = kernels.support();
  const std::size_t nOwned = p.nOwned;
  startLists(nOwned, out);
  for (std::size_t i = 0; i < nOwned; ++i) {
    out.offset[i] = out.index.size();
    out.selfW[i] = kernelW(kernels.density, 0.0, p.h[i], dimension);
    std::vector<std::uint32_t> found;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const double r = norm(p.pos[i] - p.pos[j]);
      if (r < support * pairSmoothingLength(p.h[i], p.h[j])) found.push_back(static_cast<std::uint32_t>(j));
    }
    std::sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
    for (std::uint32_t j : found) {
      const double r = norm(p.pos[i] - p.pos[j]);
      const double hij = pairSmoothingLength(p.h[i], p.h[j]);
      out.index.push_back(j);
      out.W.push_back(kernelW(kernels.density, r, hij, dimension));
      out.G.push_back(r > 0 ? kernelDWdr(kernels.gradient, r, hij, dimension) / r : 0.0);
    }
  }
  out.offset[nOwned] = out.index.size();
}

}  // namespace sph
