// NeighbourList: the cell list on a globally anchored grid and the per-particle neighbour lists
// (CSR) of the owned particles, with gradient factors (and, where a term reads them, kernel values)
// stored per pair so that every physics term loops over pairs without evaluating or dispatching
// kernels, and the summation density's sums taken in the same pass.
#pragma once
#include <cstdint>
#include <vector>

#include "sph/core/Particles.hpp"
#include "sph/kernels/Kernels.hpp"

namespace sph {

/// Neighbours j of each owned particle i, in a deterministic order (cells in a fixed stencil order,
/// particles of a cell by global id, the periodic and mirror images of one particle, which share its
/// id, by position then velocity), so sums do not depend on the rank count.
/// For the pair (i, j): h_ij = (h_i + h_j) / 2, W_ij = W_density(r_ij, h_ij) and
/// G_ij = (dW_gradient/dr)(r_ij, h_ij) / r_ij, so grad_i W_ij = G_ij (x_i - x_j). The particle itself
/// is not in its list; its self-contribution W(0, h_i) is in selfW (or, with sumsDensity, in the sums).
/// What the builds keep of W is set by the owner beforehand (a run decides it once, from what its
/// terms read, PhysicsTerm::kernelValuesRead): W_ij per pair when `storesW` (8 bytes a pair, a third
/// of the lists), and when `sumsDensity` the sums rho_i = m_i W(0, h_i) + sum_j m_j W_ij, added in
/// the list's order as the pairs are found (the summation density's loop, the same bits).
struct NeighbourList {
  bool storesW = true;               ///< whether the builds fill W (else it stays empty)
  bool sumsDensity = false;          ///< whether the builds fill densitySum
  std::vector<std::size_t> offset;   ///< size nOwned + 1; neighbours of i are [offset[i], offset[i+1])
  std::vector<std::uint32_t> index;  ///< local index j (owned or halo)
  std::vector<double> W;             ///< density-kernel value W_ij (empty unless storesW)
  std::vector<double> G;             ///< gradient factor G_ij
  std::vector<double> selfW;         ///< W_density(0, h_i), size nOwned (empty when sumsDensity)
  std::vector<double> densitySum;    ///< m_i selfW_i + sum_j m_j W_ij, size nOwned (empty unless sumsDensity)
  std::size_t pairCount() const { return index.size(); }
};

/// The cell grid: cells of side `cellSize` anchored at `origin` (the same on every rank), cut into
/// `refinement`^dimension finer cells when the smoothing lengths differ widely (cellRefinement): the
/// cell size must cover the largest pair's reach, support max(h) + skin, and where one particle's h
/// is several times the others' (a blast's hot, rarefied centre) cells of that size hold tens of
/// times the neighbours of a typical particle; on the finer cells each particle scans only the cells
/// that any particle in them can reach (the cell's largest h bounds it).
struct CellGrid {
  Vec3 origin;
  double cellSize = 0.0;
  int dimension = 1;
  int refinement = 1;  ///< 1: cells of cellSize, one cell each way; m > 1: cells of cellSize / m
};

/// The refinement of the cells for smoothing lengths between hMin and hMax (their global extremes, so
/// every rank takes the same grid and the same list order): 1 while hMax <= 2 hMin (the one-cell
/// stencil; uniform-h scenes keep it), else floor(hMax / hMin) up to 16, 8 and 4 in 1D, 2D and 3D.
int cellRefinement(double hMin, double hMax, int dimension);

/// Build the neighbour lists of the owned particles of `p` (owned + halo positions and h are read).
/// Neighbours are all j != i with r_ij < support * h_ij + skin. The grid cell size must be at least
/// support * max(h) + skin (before its refinement). Dispatches on the kernel pair once, then runs a kernel-specific
/// loop.
void buildNeighbourList(const Particles& p, const KernelPair& kernels, const CellGrid& grid, NeighbourList& out,
                        double skin = 0.0);

/// The pairs of `candidates` (a list built with a skin) that are neighbours at the current positions
/// and smoothing lengths (r_ij < support h_ij), in the candidates' order, with W_ij and G_ij evaluated
/// now: the per-step half of a Verlet list. Dispatches on the kernel pair once.
void refreshNeighbourList(const Particles& p, const KernelPair& kernels, int dimension, const NeighbourList& candidates,
                          NeighbourList& out);

/// Reference implementation by brute force over all pairs (for tests): same content, same order
/// within each particle after sorting by global id.
void buildNeighbourListBruteForce(const Particles& p, const KernelPair& kernels, int dimension, NeighbourList& out);

}  // namespace sph
