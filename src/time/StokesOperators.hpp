// StokesOperators: the SPH operators of the Stokes solve over one set of neighbour lists (viscous
// block, pressure gradient and its transpose the divergence, the wall extensions), with the pair
// weights of the solve; used by StokesSolver.cpp only (equations in include/sph/time/StokesSolver.hpp).
#pragma once
#include <cstddef>
#include <vector>

#include "sph/neighbours/PairView.hpp"
#include "sph/time/StokesSolver.hpp"

namespace sph {
namespace stokes_detail {

/// The SPH operators over one set of neighbour lists, with the pair weights of this solve.
struct StokesOperators {
  const Particles& p;
  const NeighbourList& nl;
  StokesWorkspace& work;
  std::size_t owned;

  bool isFluid(std::size_t j) const { return !p.isBoundary[j]; }
  bool extrapolated;  ///< wall pressures extrapolated from the fluid (else unknowns of their own)
  bool mirrored;      ///< wall velocities in the constraint extended from the fluid's (else prescribed)
  bool hasPressure(std::size_t j) const { return work.hasPressure[j] > 0.5; }
  /// A pressure unknown: a fluid particle, or (wall pressure as unknowns) a wall particle with a fluid neighbour.
  bool isUnknown(std::size_t j) const { return extrapolated ? isFluid(j) : hasPressure(j); }
  /// L_j x with the gradient correction (StokesSettings::gradientCorrection), x without it.
  Vec3 corrected(std::size_t j, const Vec3& x) const {
    if (work.gradientCorrection.empty()) return x;
    const double* L = &work.gradientCorrection[9 * j];
    return Vec3{L[0] * x[0] + L[1] * x[1] + L[2] * x[2], L[3] * x[0] + L[4] * x[1] + L[5] * x[2],
                L[6] * x[0] + L[7] * x[1] + L[8] * x[2]};
  }

  /// Before a gradient: the halo of q, and with extrapolated wall pressures q_w = sum_f W_wf q_f / sum_f W_wf
  /// on the owned wall particles (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057, eq. 27 without the
  /// body-force term: the reduced body force vanishes at the walls), then the halo again.
  void preparePressure(PhysicsContext& ctx, std::vector<double>& q) const {
    ctx.refreshHalo(q, 1);
    if (!extrapolated) return;
    for (std::size_t i = 0; i < owned; ++i) {
      if (isFluid(i) || !hasPressure(i)) continue;
      double sum = 0.0;
      for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
        if (isFluid(nl.index[k])) sum += nl.W[k] * q[nl.index[k]];
      q[i] = work.shepard[i] * sum;
    }
    ctx.refreshHalo(q, 1);
  }

  /// With mirrored wall velocities: ext = v on the fluid particles and, on the wall particles, the
  /// divergence-free extension of the fluid's velocity across the nearest wall face(s),
  /// ext_w = S_w (sum_f W_wf v_f / sum_f W_wf) (the Shepard mean at the wall particle, Adami, Hu & Adams
  /// 2012, J. Comput. Phys. 231:7057, eq. 22, with the sign S_w of each component: the reflection of a
  /// divergence-free field across a face keeps its normal component and reverses its tangential ones,
  /// so component a changes sign once per face the particle lies beyond other than a's own). v: 3 per
  /// particle, halo valid; ext gets its halo refreshed.
  void extendToWalls(PhysicsContext& ctx, const std::vector<double>& v, std::vector<double>& ext) const {
    const std::size_t all = p.size();
    for (std::size_t j = 0; j < all; ++j)
      for (std::size_t a = 0; a < 3; ++a) ext[3 * j + a] = isFluid(j) ? v[3 * j + a] : 0.0;
    for (std::size_t i = 0; i < owned; ++i) {
      if (isFluid(i) || work.shepard[i] == 0.0) continue;
      double sum[3] = {0.0, 0.0, 0.0};
      for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::size_t j = nl.index[k];
        if (!isFluid(j)) continue;
        for (std::size_t a = 0; a < 3; ++a) sum[a] += nl.W[k] * v[3 * j + a];
      }
      for (std::size_t a = 0; a < 3; ++a) ext[3 * i + a] = work.wallSign[3 * i + a] * work.shepard[i] * sum[a];
    }
    ctx.refreshHalo(ext, 3);
  }

  /// out_i = (K v)_i for the owned fluid particles, v over fluid particles only (wall entries ignored).
  void viscous(const std::vector<double>& v, std::vector<double>& out) const {
    for (std::size_t i = 0; i < owned; ++i) {
      double o[3] = {0.0, 0.0, 0.0};
      if (isFluid(i)) {
        for (int a = 0; a < 3; ++a) o[a] = work.kDiagonal[i] * v[3 * i + static_cast<std::size_t>(a)];
        for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
          const std::uint32_t j = nl.index[k];
          if (!isFluid(j)) continue;
          for (int a = 0; a < 3; ++a) o[a] -= work.weight[k] * v[3 * j + static_cast<std::size_t>(a)];
        }
      }
      for (int a = 0; a < 3; ++a) out[3 * i + static_cast<std::size_t>(a)] = o[a];
    }
  }

  /// out_i = (B^T q)_i = sum_j V_i V_j (q_i + q_j) grad_i W_ij for the owned fluid particles. With
  /// mirrored wall velocities B is B_f + B_w E (E the extension of extendToWalls), so its transpose adds
  /// E^T B_w^T q: the same gradient taken at each wall particle w, times S_w / sum_f W_wf, spread onto
  /// the fluid particles f by W_wf.
  void gradient(PhysicsContext& ctx, const std::vector<double>& q, std::vector<double>& out) const {
    auto gradientAt = [&](std::size_t i) {
      Vec3 g{};
      if (!work.gradientCorrection.empty()) {
        // row i's own column counts every pair of its row; row j's only where j carries a pressure
        forEachNeighbour(p, nl, i, [&](const PairView& pair) {
          const double qj = hasPressure(pair.j) ? q[pair.j] : 0.0;
          g += (work.volume[i] * work.volume[pair.j] * pair.G) *
               (q[i] * corrected(i, pair.xij) + qj * corrected(pair.j, pair.xij));
        });
        return g;
      }
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        if (!hasPressure(pair.j)) return;
        g += (work.volume[i] * work.volume[pair.j] * (q[i] + q[pair.j]) * pair.G) * pair.xij;
      });
      return g;
    };
    for (std::size_t i = 0; i < owned; ++i) {
      const Vec3 g = isFluid(i) ? gradientAt(i) : Vec3{};
      for (int a = 0; a < 3; ++a) out[3 * i + static_cast<std::size_t>(a)] = g[a];
    }
    if (!mirrored) return;
    std::vector<double>& wall = work.wallGradient;
    std::fill(wall.begin(), wall.end(), 0.0);
    // column w of B: its own row (w carries a pressure: it has a fluid neighbour) counts every neighbour,
    // the neighbours' rows only where they carry a pressure
    for (std::size_t i = 0; i < owned; ++i) {
      if (isFluid(i) || work.shepard[i] == 0.0) continue;
      Vec3 g{};
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        const double qj = hasPressure(pair.j) ? q[pair.j] : 0.0;
        g += (work.volume[i] * work.volume[pair.j] * (q[i] + qj) * pair.G) * pair.xij;
      });
      for (std::size_t a = 0; a < 3; ++a) wall[3 * i + a] = work.wallSign[3 * i + a] * work.shepard[i] * g[a];
    }
    ctx.refreshHalo(wall, 3);
    for (std::size_t i = 0; i < owned; ++i) {
      if (!isFluid(i)) continue;
      for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::size_t j = nl.index[k];
        if (isFluid(j)) continue;
        for (std::size_t a = 0; a < 3; ++a) out[3 * i + a] += nl.W[k] * wall[3 * j + a];
      }
    }
  }

  /// out_i += (C q)_i = sum_j c_ij (q_i - q_j) over the pressure pairs, for the owned particles with a pressure.
  void addStabilisation(const std::vector<double>& q, std::vector<double>& out) const {
    if (work.stabilisationWeight.empty()) return;
    for (std::size_t i = 0; i < owned; ++i) {
      if (!hasPressure(i)) continue;
      double c = 0.0;
      for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
        c += work.stabilisationWeight[k] * (q[i] - q[nl.index[k]]);
      out[i] += c;
    }
  }

  /// out_i = (B v)_i = V_i sum_j V_j (v_i - v_j) . grad_i W_ij for the owned particles with a pressure;
  /// v over every particle (3 values each); `fluidOnly`: wall entries count as 0 (the unknowns' part),
  /// otherwise only the wall entries count (the Dirichlet part). With mirrored wall velocities the wall
  /// entries of the unknowns' part are the extension of the fluid's (extendToWalls), and the Dirichlet
  /// part keeps (1 - S_w) v_w of the prescribed ones (v_w = (1 - S_w) v_wall + S_w (Shepard mean), so a
  /// tangentially moving wall gets 2 v_wall - v~_f, Adami et al. 2012, eq. 23).
  void divergence(PhysicsContext& ctx, const std::vector<double>& v, bool fluidOnly, std::vector<double>& out) const {
    if (mirrored && fluidOnly) extendToWalls(ctx, v, work.extended);
    auto value = [&](std::size_t j) {
      if (mirrored && fluidOnly) return Vec3{work.extended[3 * j], work.extended[3 * j + 1], work.extended[3 * j + 2]};
      if (isFluid(j) != fluidOnly) return Vec3{};
      Vec3 vj{v[3 * j], v[3 * j + 1], v[3 * j + 2]};
      if (mirrored)
        for (std::size_t a = 0; a < 3; ++a) vj[static_cast<int>(a)] *= 1.0 - work.wallSign[3 * j + a];
      return vj;
    };
    for (std::size_t i = 0; i < owned; ++i) {
      double d = 0.0;
      if (hasPressure(i)) {
        const Vec3 vi = value(i);
        forEachNeighbour(p, nl, i, [&](const PairView& pair) {
          d += work.volume[pair.j] * pair.G * dot(vi - value(pair.j), corrected(i, pair.xij));
        });
        d *= work.volume[i];
      }
      out[i] = d;
    }
    if (!extrapolated) return;
    // the transpose of the extrapolation: each wall row, weighted by W_wk / sum_f W_wf, onto fluid row k
    std::vector<double>& wall = work.wallRow;
    for (std::size_t i = 0; i < owned; ++i) wall[i] = isFluid(i) ? 0.0 : out[i] * work.shepard[i];
    ctx.refreshHalo(wall, 1);
    for (std::size_t i = 0; i < owned; ++i) {
      if (!isFluid(i)) {
        out[i] = 0.0;
        continue;
      }
      double add = 0.0;
      for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
        if (!isFluid(nl.index[k])) add += nl.W[k] * wall[nl.index[k]];
      out[i] += add;
    }
  }
};

}  // namespace stokes_detail
}  // namespace sph
