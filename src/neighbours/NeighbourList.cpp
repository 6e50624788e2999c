// NeighbourList: cell-list construction (counting sort of particles into cells of a globally
// anchored grid, each cell ordered by global id) and the kernel-templated pair loop.
#include "sph/neighbours/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "sph/neighbours/PairView.hpp"

namespace sph {
namespace {

/// The order of neighbours (and of the particles of a cell): by global id, and the images of one
/// particle (its periodic and mirror copies in the halo share its id) by position, then velocity.
/// An image's position and velocity are computed from its particle alike on every rank, so this order
/// does not depend on the order the halo arrived in, which changes with the rank count; without the
/// tie-break, mirror images of one particle in one cell were summed in arrival order (1 vs 2 ranks
/// differed in the last bits near reflective walls).
inline bool neighbourOrder(const Particles& p, std::uint32_t a, std::uint32_t b) {
  if (p.id[a] != p.id[b]) return p.id[a] < p.id[b];
  for (int d = 0; d < 3; ++d)
    if (p.pos[a][d] != p.pos[b][d]) return p.pos[a][d] < p.pos[b][d];
  for (int d = 0; d < 3; ++d)
    if (p.vel[a][d] != p.vel[b][d]) return p.vel[a][d] < p.vel[b][d];
  return false;
}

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

/// The cell of position x on the grid (coordinate 0 along the axes past the dimension). Computed where
/// it is needed rather than kept per particle (8 bytes a particle less while the lists are built).
inline void cellOf(const Vec3& x, const CellGrid& grid, long c[3]) {
  c[0] = c[1] = c[2] = 0;
  for (int a = 0; a < grid.dimension; ++a) c[a] = cellCoord(x[a], grid.origin[a], grid.cellSize);
}

/// Empties `out` for the lists of `nOwned` particles (offsets, and self-contributions or density sums, sized).
inline void startLists(std::size_t nOwned, NeighbourList& out) {
  out.offset.assign(nOwned + 1, 0);
  out.selfW.resize(out.sumsDensity ? 0 : nOwned);
  out.densitySum.resize(out.sumsDensity ? nOwned : 0);
  out.index.clear();
  out.W.clear();
  out.G.clear();
}

/// Calls f(storeW, sumDensity) with the list's two choices as std::bool_constant: the pair loops are
/// compiled for each, so the choice is made once per build, not per pair.
template <class F> inline void withListContents(const NeighbourList& out, F&& f) {
  if (out.storesW) {
    if (out.sumsDensity) f(std::true_type{}, std::true_type{});
    else f(std::true_type{}, std::false_type{});
  } else {
    if (out.sumsDensity) f(std::false_type{}, std::true_type{});
    else f(std::false_type{}, std::false_type{});
  }
}

/// The kernels of one pair loop: W_ij and G_ij of a pair from r_ij and h_ij, with the factors that
/// depend on h only kept from the previous pair while h_ij stays the same (constant smoothing
/// lengths: every pair), so a pair costs one division r/h and one by r. Bit for bit what
/// KernelEvaluator::W and dWdr / r give.
template <class KD, class KG> struct PairKernels {
  explicit PairKernels(int dim) : kd(dim), kg(dim) {}
  KernelEvaluator<KD> kd;
  KernelEvaluator<KG> kg;
  static constexpr double support = std::max(KD::support, KG::support);
  double h = -1.0, wNorm = 0.0, gNorm = 0.0;
  void evaluate(double r, double hij, double& W, double& G) {
    if (hij != h) {
      h = hij;
      wNorm = kd.wNorm(hij);
      gNorm = kg.gNorm(hij);
    }
    const double q = r / hij;
    W = wNorm * KD::f(q, kd.dim);
    G = r > 0.0 ? gNorm * KG::dfdq(q, kg.dim) / r : 0.0;
  }
};

/// Opens particle i's list (its offset) and returns its self-weight W(0, h_i), kept in selfW unless the
/// list sums the density (then the sum starts from it).
template <bool SumDensity, class KD, class KG>
inline double startList(const Particles& p, PairKernels<KD, KG>& kernels, std::size_t i, NeighbourList& out) {
  out.offset[i] = out.index.size();
  const double wSelf = kernels.kd.W(0.0, p.h[i]);
  if constexpr (!SumDensity) out.selfW[i] = wSelf;
  return wSelf;
}

/// Appends neighbour j (at r_ij^2 = r2) to the list being built, with G_ij, W_ij when StoreW, and
/// m_j W_ij added to the density sum `rho` when SumDensity (the summation density's term, in the
/// list's order).
template <bool StoreW, bool SumDensity, class KD, class KG>
inline void appendPair(const Particles& p, PairKernels<KD, KG>& kernels, double r2, double hij, std::uint32_t j,
                       NeighbourList& out, double& rho) {
  double W, G;
  kernels.evaluate(std::sqrt(r2), hij, W, G);
  out.index.push_back(j);
  if constexpr (StoreW) out.W.push_back(W);
  out.G.push_back(G);
  if constexpr (SumDensity) rho += p.mass[j] * W;
}

/// Appends j to the list being built when r_ij < support h_ij + skin: the one pair test of both the
/// cell search and the Verlet-list refresh.
template <bool StoreW, bool SumDensity, class KD, class KG>
inline void addIfInReach(const Particles& p, PairKernels<KD, KG>& kernels, double skin, const Vec3& xij, double hij,
                         std::uint32_t j, NeighbourList& out, double& rho) {
  const double r2 = norm2(xij);
  const double reachR = PairKernels<KD, KG>::support * hij + skin;
  if (r2 >= reachR * reachR) return;
  appendPair<StoreW, SumDensity>(p, kernels, r2, hij, j, out, rho);
}

/// Position and smoothing length of a particle, copied in cell order so that the candidates of a
/// row of cells are read contiguously.
struct CellOrdered {
  Vec3 x;
  double h;
};

/// A candidate neighbour of the particle being listed: r_ij^2, h_ij and j.
struct Candidate {
  double r2, hij;
  std::uint32_t j;
};

/// Writes the candidates [begin, end) of the cell order after the n kept ones in the scratch and
/// keeps (advances n past) those within support h_ij + skin of particle i (support: the kernels'), without a branch;
/// returns n.
inline std::size_t keepInReach(double support, const Vec3& xi, double hi, std::size_t i, std::size_t begin,
                               std::size_t end, const std::vector<CellOrdered>& packed,
                               const std::vector<std::uint32_t>& sorted, double skin, std::vector<Candidate>& scratch,
                               std::size_t n) {
  if (scratch.size() < n + (end - begin)) scratch.resize(2 * (n + (end - begin)));
  Candidate* out0 = scratch.data();
  for (std::size_t s = begin; s < end; ++s) {
    const std::uint32_t j = sorted[s];
    const double r2 = norm2(xi - packed[s].x);
    const double hij = pairSmoothingLength(hi, packed[s].h);
    const double reachR = support * hij + skin;
    out0[n] = {r2, hij, j};
    n += static_cast<std::size_t>(!(r2 >= reachR * reachR) & (j != i));
  }
  return n;
}

/// Particle i's list from its n kept candidates, in their order: the kernels and, with SumDensity,
/// the density sum from the self-contribution on.
template <bool StoreW, bool SumDensity, class KD, class KG>
inline void finishList(const Particles& p, PairKernels<KD, KG>& kernels, std::size_t i, double wSelf,
                       const std::vector<Candidate>& scratch, std::size_t n, NeighbourList& out) {
  double rho = SumDensity ? p.mass[i] * wSelf : 0.0;
  for (std::size_t k = 0; k < n; ++k)
    appendPair<StoreW, SumDensity>(p, kernels, scratch[k].r2, scratch[k].hij, scratch[k].j, out, rho);
  if constexpr (SumDensity) out.densitySum[i] = rho;
}

template <bool StoreW, bool SumDensity, class KD, class KG>
void pairLoop(const Particles& p, const CellGrid& grid, const CellIndexing& cells,
              const std::vector<std::size_t>& cellStart, const std::vector<std::uint32_t>& sorted, double skin,
              NeighbourList& out) {
  const int dim = grid.dimension;
  PairKernels<KD, KG> kernels(dim);
  const std::size_t nOwned = p.nOwned;
  startLists(nOwned, out);
  std::vector<CellOrdered> packed(sorted.size());
  std::vector<Candidate> scratch(64);
  for (std::size_t s = 0; s < sorted.size(); ++s) packed[s] = {p.pos[sorted[s]], p.h[sorted[s]]};
  const int reach[3] = {1, dim >= 2 ? 1 : 0, dim >= 3 ? 1 : 0};
  for (std::size_t i = 0; i < nOwned; ++i) {
    const double wSelf = startList<SumDensity>(p, kernels, i, out);
    const Vec3 xi = p.pos[i];
    const double hi = p.h[i];
    long ci[3];
    cellOf(xi, grid, ci);
    // the cells dx = -1, 0, 1 of one (dy, dz) row are consecutive in the flat order: one range.
    // Every candidate is written to the scratch and kept (n advanced) when in reach, without a
    // branch; the kernels are then evaluated for the kept ones, in the same order.
    const long x0 = std::max(ci[0] - 1, cells.lo[0]), x1 = std::min(ci[0] + 1, cells.lo[0] + cells.n[0] - 1);
    std::size_t n = 0;
    for (int dz = -reach[2]; dz <= reach[2]; ++dz)
      for (int dy = -reach[1]; dy <= reach[1]; ++dy) {
        const long c[3] = {x0, ci[1] + dy, ci[2] + dz};
        if (c[1] < cells.lo[1] || c[1] >= cells.lo[1] + cells.n[1] || c[2] < cells.lo[2] ||
            c[2] >= cells.lo[2] + cells.n[2])
          continue;
        const std::size_t first = cells.flat(c);
        const std::size_t begin = cellStart[first], end = cellStart[first + static_cast<std::size_t>(x1 - x0) + 1];
        n = keepInReach(PairKernels<KD, KG>::support, xi, hi, i, begin, end, packed, sorted, skin, scratch, n);
      }
    finishList<StoreW, SumDensity>(p, kernels, i, wSelf, scratch, n, out);
  }
  out.offset[nOwned] = out.index.size();
}

/// The pair loop on refined cells (CellGrid::refinement > 1): for particle i, the cells within its
/// largest possible reach support (h_i + hMax) / 2 + skin, skipping each (dy, dz) row and each cell
/// that lies farther from x_i than support (h_i + h_max of the row or cell) / 2 + skin, the reach of
/// the largest h in it; the cells are visited in the stencil's fixed order and each cell's
/// particles by global id, so the lists' order depends on the global grid only (the same on every
/// rank count). The pair test and the kernels are those of pairLoop.
template <bool StoreW, bool SumDensity, class KD, class KG>
void pairLoopRefined(const Particles& p, const CellGrid& grid, const CellIndexing& cells,
                     const std::vector<std::size_t>& cellStart, const std::vector<std::uint32_t>& sorted, double skin,
                     NeighbourList& out) {
  const int dim = grid.dimension;
  const double size = grid.cellSize;
  constexpr double support = PairKernels<KD, KG>::support;
  PairKernels<KD, KG> kernels(dim);
  const std::size_t nOwned = p.nOwned;
  startLists(nOwned, out);
  std::vector<CellOrdered> packed(sorted.size());
  std::vector<Candidate> scratch(64);
  for (std::size_t s = 0; s < sorted.size(); ++s) packed[s] = {p.pos[sorted[s]], p.h[sorted[s]]};
  // The largest h of each cell, of each (y, z) row of cells, and of all.
  const std::size_t nc = cells.cellCount(), rows = static_cast<std::size_t>(cells.n[1] * cells.n[2]);
  std::vector<double> cellH(nc, 0.0), rowH(rows, 0.0);
  for (std::size_t c = 0; c < nc; ++c) {
    for (std::size_t s = cellStart[c]; s < cellStart[c + 1]; ++s) cellH[c] = std::max(cellH[c], packed[s].h);
    rowH[c / static_cast<std::size_t>(cells.n[0])] = std::max(rowH[c / static_cast<std::size_t>(cells.n[0])], cellH[c]);
  }
  const double hMax = rows ? *std::max_element(rowH.begin(), rowH.end()) : 0.0;
  // Distance from coordinate x to the cell interval [origin + k size, origin + (k + 1) size), less a
  // margin of 1e-9 of a cell for the rounding of cellOf's floor: a cell is skipped only when it is
  // certainly out of reach.
  auto gap = [size](double x, double origin, long k) {
    const double centre = origin + (static_cast<double>(k) + 0.5) * size;
    return std::max(0.0, std::fabs(x - centre) - 0.5 * size - 1e-9 * size);
  };
  for (std::size_t i = 0; i < nOwned; ++i) {
    const double wSelf = startList<SumDensity>(p, kernels, i, out);
    const Vec3 xi = p.pos[i];
    const double hi = p.h[i];
    long ci[3];
    cellOf(xi, grid, ci);
    const double widest = support * 0.5 * (hi + hMax) + skin;
    long lo[3], hi3[3];
    for (int a = 0; a < 3; ++a) {
      const long r = a < dim ? static_cast<long>(std::ceil(widest / size)) : 0;
      lo[a] = std::max(ci[a] - r, cells.lo[a]);
      hi3[a] = std::min(ci[a] + r, cells.lo[a] + cells.n[a] - 1);
    }
    std::size_t n = 0;
    for (long z = lo[2]; z <= hi3[2]; ++z) {
      const double gz = dim >= 3 ? gap(xi[2], grid.origin[2], z) : 0.0;
      for (long y = lo[1]; y <= hi3[1]; ++y) {
        const double gy = dim >= 2 ? gap(xi[1], grid.origin[1], y) : 0.0;
        const double gyz2 = gy * gy + gz * gz;
        const std::size_t row = static_cast<std::size_t>((z - cells.lo[2]) * cells.n[1] + (y - cells.lo[1]));
        const double rowReach = support * 0.5 * (hi + rowH[row]) + skin;
        if (rowH[row] <= 0.0 || gyz2 >= rowReach * rowReach) continue;
        for (long x = lo[0]; x <= hi3[0]; ++x) {
          const long c[3] = {x, y, z};
          const std::size_t cell = cells.flat(c);
          const double gx = gap(xi[0], grid.origin[0], x);
          const double cellReach = support * 0.5 * (hi + cellH[cell]) + skin;
          if (cellH[cell] <= 0.0 || gx * gx + gyz2 >= cellReach * cellReach) continue;
          const std::size_t begin = cellStart[cell], end = cellStart[cell + 1];
          n = keepInReach(support, xi, hi, i, begin, end, packed, sorted, skin, scratch, n);
        }
      }
    }
    finishList<StoreW, SumDensity>(p, kernels, i, wSelf, scratch, n, out);
  }
  out.offset[nOwned] = out.index.size();
}

}  // namespace

int cellRefinement(double hMin, double hMax, int dimension) {
  if (!(hMin > 0.0) || !(hMax > 2.0 * hMin)) return 1;
  const int cap = dimension == 1 ? 16 : (dimension == 2 ? 8 : 4);
  return static_cast<int>(std::min<double>(cap, std::floor(hMax / hMin)));
}

void buildNeighbourList(const Particles& p, const KernelPair& kernels, const CellGrid& coarse, NeighbourList& out,
                        double skin) {
  const std::size_t n = p.size();
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("too many particles on one rank for 32-bit neighbour indices");
  if (!(coarse.cellSize > 0)) throw std::runtime_error("cell size must be positive");
  const double hMax = p.h.empty() ? 0.0 : *std::max_element(p.h.begin(), p.h.end());
  if (coarse.cellSize < (kernels.support() * hMax + skin) * (1.0 - 1e-12))
    throw std::runtime_error("cell size " + std::to_string(coarse.cellSize) + " is below the kernel support " +
                             std::to_string(kernels.support() * hMax));
  if (coarse.refinement < 1) throw std::runtime_error("cell refinement must be at least 1");
  CellGrid grid = coarse;
  grid.cellSize = coarse.cellSize / coarse.refinement;
  const double finerCells = std::pow(static_cast<double>(coarse.refinement), coarse.dimension);
  // The extent of the particles (owned and halo) on the global grid.
  CellIndexing cells;
  long hiCell[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < grid.dimension; ++a) {
      const long c = cellCoord(p.pos[i][a], grid.origin[a], grid.cellSize);
      if (i == 0 || c < cells.lo[a]) cells.lo[a] = c;
      if (i == 0 || c > hiCell[a]) hiCell[a] = c;
    }
  }
  double totalCells = 1.0;
  for (int a = 0; a < grid.dimension; ++a) {
    cells.n[a] = n ? hiCell[a] - cells.lo[a] + 1 : 1;
    totalCells *= static_cast<double>(cells.n[a]);
  }
  if (totalCells > finerCells * (64.0 * static_cast<double>(n) + 1e6))
    throw std::runtime_error("particles spread over " + std::to_string(totalCells) + " cells for " + std::to_string(n) +
                             " particles: the smoothing length is far below the extent of the particles");
  // Counting sort into cells, then order each cell by global id.
  const std::size_t nc = cells.cellCount();
  std::vector<std::size_t> cellStart(nc + 1, 0);
  long c[3];
  for (std::size_t i = 0; i < n; ++i) {
    cellOf(p.pos[i], grid, c);
    ++cellStart[cells.flat(c) + 1];
  }
  std::partial_sum(cellStart.begin(), cellStart.end(), cellStart.begin());
  std::vector<std::uint32_t> sorted(n);
  std::vector<std::size_t> fill(cellStart.begin(), cellStart.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    cellOf(p.pos[i], grid, c);
    sorted[fill[cells.flat(c)]++] = static_cast<std::uint32_t>(i);
  }
  for (std::size_t c = 0; c < nc; ++c)
    std::sort(sorted.begin() + static_cast<long>(cellStart[c]), sorted.begin() + static_cast<long>(cellStart[c + 1]),
              [&](std::uint32_t a, std::uint32_t b) { return neighbourOrder(p, a, b); });

  std::visit(
      [&](auto kd, auto kg) {
        using KD = decltype(kd);
        using KG = decltype(kg);
        withListContents(out, [&](auto storeW, auto sumDensity) {
          constexpr bool StoreW = decltype(storeW)::value, SumDensity = decltype(sumDensity)::value;
          if (grid.refinement > 1)
            pairLoopRefined<StoreW, SumDensity, KD, KG>(p, grid, cells, cellStart, sorted, skin, out);
          else pairLoop<StoreW, SumDensity, KD, KG>(p, grid, cells, cellStart, sorted, skin, out);
        });
      },
      kernels.density, kernels.gradient);
  if (skin > 0.0) {
    // Candidates of a Verlet list, ordered by global id: the pairs refreshNeighbourList keeps are
    // then in the same order whenever the list was built, so results do not depend on the rebuilds.
    for (std::size_t i = 0; i < p.nOwned; ++i)
      std::sort(out.index.begin() + static_cast<long>(out.offset[i]),
                out.index.begin() + static_cast<long>(out.offset[i + 1]),
                [&](std::uint32_t a, std::uint32_t b) { return neighbourOrder(p, a, b); });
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
        PairKernels<KD, KG> pairKernels(dimension);
        const std::size_t nOwned = p.nOwned;
        startLists(nOwned, out);
        withListContents(out, [&](auto storeW, auto sumDensity) {
          constexpr bool StoreW = decltype(storeW)::value, SumDensity = decltype(sumDensity)::value;
          for (std::size_t i = 0; i < nOwned; ++i) {
            const double wSelf = startList<SumDensity>(p, pairKernels, i, out);
            const Vec3 xi = p.pos[i];
            const double hi = p.h[i];
            double rho = SumDensity ? p.mass[i] * wSelf : 0.0;
            for (std::size_t k = candidates.offset[i]; k < candidates.offset[i + 1]; ++k) {
              const std::uint32_t j = candidates.index[k];
              addIfInReach<StoreW, SumDensity>(p, pairKernels, 0.0, xi - p.pos[j], pairSmoothingLength(hi, p.h[j]), j,
                                               out, rho);
            }
            if constexpr (SumDensity) out.densitySum[i] = rho;
          }
        });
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
    const double wSelf = kernelW(kernels.density, 0.0, p.h[i], dimension);
    if (!out.sumsDensity) out.selfW[i] = wSelf;
    std::vector<std::uint32_t> found;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const double r = norm(p.pos[i] - p.pos[j]);
      if (r < support * pairSmoothingLength(p.h[i], p.h[j])) found.push_back(static_cast<std::uint32_t>(j));
    }
    std::sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) { return neighbourOrder(p, a, b); });
    double rho = p.mass[i] * wSelf;
    for (std::uint32_t j : found) {
      const double r = norm(p.pos[i] - p.pos[j]);
      const double hij = pairSmoothingLength(p.h[i], p.h[j]);
      const double W = kernelW(kernels.density, r, hij, dimension);
      out.index.push_back(j);
      if (out.storesW) out.W.push_back(W);
      out.G.push_back(r > 0 ? kernelDWdr(kernels.gradient, r, hij, dimension) / r : 0.0);
      rho += p.mass[j] * W;
    }
    if (out.sumsDensity) out.densitySum[i] = rho;
  }
  out.offset[nOwned] = out.index.size();
}

}  // namespace sph
