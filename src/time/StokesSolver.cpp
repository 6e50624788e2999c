// StokesSolver: the Schur-complement conjugate-gradient solve of the coupled Stokes system (equations
// in StokesSolver.hpp) on the operators of StokesOperators.hpp.
#include "sph/time/StokesSolver.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "StokesOperators.hpp"
#include "sph/neighbours/PairView.hpp"
#include "sph/parallel/ExactSum.hpp"

namespace sph {
namespace {

using stokes_detail::StokesOperators;

/// Distance of x inside the box [lo, hi] to its nearest face (0 outside).
double distanceInside(const Vec3& lo, const Vec3& hi, const Vec3& x, int dimension) {
  double d = std::numeric_limits<double>::infinity();
  for (int a = 0; a < dimension; ++a) d = std::min(d, std::min(x[a] - lo[a], hi[a] - x[a]));
  return std::max(d, 0.0);
}

/// Distance of x outside the box [lo, hi] to the box (0 inside).
double distanceOutside(const Vec3& lo, const Vec3& hi, const Vec3& x, int dimension) {
  double d2 = 0.0;
  for (int a = 0; a < dimension; ++a) {
    const double e = std::max({lo[a] - x[a], x[a] - hi[a], 0.0});
    d2 += e * e;
  }
  return std::sqrt(d2);
}

double sumOver(PhysicsContext& ctx, double local) { return ctx.sumOverRanks ? ctx.sumOverRanks(local) : local; }

/// The exact sum over the ranks of a sum of per-particle terms (ExactSum): the same bits for any number of
/// ranks, so the solves of 1 and N ranks take the same iterations (every dot product goes through here).
double exactOver(PhysicsContext& ctx, const ExactSum& sum) { return sum.total(ctx.sumIntegersOverRanks); }

/// Jacobi-preconditioned CG for K x = b over the owned fluid particles (x: 3 values per particle, its
/// owned entries the first guess; b: 3 per owned). Stops at ||r||_D^-1 <= tolerance ||b||_D^-1.
long solveViscous(PhysicsContext& ctx, const StokesOperators& op, const std::vector<double>& b, std::vector<double>& x,
                  double tolerance, int maxIterations) {
  StokesWorkspace& w = op.work;
  const std::size_t owned = op.owned;
  std::vector<double>&r = w.innerResidual, &z = w.innerZ, &d = w.innerDirection, &q = w.innerProduct;
  ctx.refreshHalo(x, 3);
  op.viscous(x, q);
  ExactSum bSum, rzSum;
  for (std::size_t i = 0; i < owned; ++i) {
    double rzi = 0.0, bi = 0.0;
    for (int a = 0; a < 3; ++a) {
      const std::size_t c = 3 * i + static_cast<std::size_t>(a);
      if (!op.isFluid(i)) {
        r[c] = z[c] = d[c] = 0.0;
        continue;
      }
      r[c] = b[c] - q[c];
      z[c] = r[c] / w.kDiagonal[i];
      d[c] = z[c];
      rzi += r[c] * z[c];
      bi += b[c] * b[c] / w.kDiagonal[i];
    }
    rzSum.add(rzi);
    bSum.add(bi);
  }
  const double bNorm = exactOver(ctx, bSum);
  double rz = exactOver(ctx, rzSum);
  if (!std::isfinite(bNorm) || !std::isfinite(rz))
    throw CollectiveError("the Stokes solve met a non-finite force or velocity (viscous block)");
  const double target = tolerance * tolerance * bNorm;
  int iteration = 0;
  while (rz > target && iteration < maxIterations) {
    ctx.refreshHalo(d, 3);
    op.viscous(d, q);
    ExactSum dqSum;
    for (std::size_t i = 0; i < owned; ++i)
      dqSum.add(d[3 * i] * q[3 * i] + d[3 * i + 1] * q[3 * i + 1] + d[3 * i + 2] * q[3 * i + 2]);
    const double alpha = rz / exactOver(ctx, dqSum);
    ExactSum rzNewSum;
    for (std::size_t i = 0; i < owned; ++i) {
      if (!op.isFluid(i)) continue;
      double rzi = 0.0;
      for (int a = 0; a < 3; ++a) {
        const std::size_t c = 3 * i + static_cast<std::size_t>(a);
        x[c] += alpha * d[c];
        r[c] -= alpha * q[c];
        z[c] = r[c] / w.kDiagonal[i];
        rzi += r[c] * z[c];
      }
      rzNewSum.add(rzi);
    }
    const double rzNew = exactOver(ctx, rzNewSum);
    const double beta = rzNew / rz;
    rz = rzNew;
    for (std::size_t c = 0; c < 3 * owned; ++c) d[c] = z[c] + beta * d[c];
    ++iteration;
  }
  if (rz > target) {
    std::ostringstream msg;
    msg << "the Stokes solve's viscous block did not converge: relative residual " << std::sqrt(rz / bNorm) << " after "
        << iteration << " conjugate-gradient iterations (time.stokes.max_inner_iterations = " << maxIterations << ")";
    throw CollectiveError(msg.str());
  }
  return iteration;
}

/// Subtract the mean over the owned pressure unknowns (all ranks) from q.
void removeMean(PhysicsContext& ctx, const StokesOperators& op, std::vector<double>& q, double count) {
  ExactSum sum;
  for (std::size_t i = 0; i < op.owned; ++i)
    if (op.isUnknown(i)) sum.add(q[i]);
  const double mean = exactOver(ctx, sum) / count;
  for (std::size_t i = 0; i < op.owned; ++i)
    if (op.isUnknown(i)) q[i] -= mean;
}

}  // namespace

void solveStokes(PhysicsContext& ctx, const StokesSettings& settings, StokesWorkspace& work, StokesStats& stats) {
  const double start = MPI_Wtime();
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  const auto& materials = ctx.scene.materials;
  const std::size_t owned = p.nOwned, all = p.size();
  StokesOperators op{p, nl, work, owned, settings.extrapolateWallPressure, settings.mirroredWallVelocity};
  auto viscosity = [&](std::size_t j) { return materials[static_cast<std::size_t>(p.material[j])].viscosity; };

  // Volumes, the particles with a pressure (fluid, or a wall particle with a fluid neighbour) and the
  // wall particles' Shepard factors 1 / sum_f W_wf, halo included. A fluid neighbour counts when its
  // kernel weight is above 1e-12 of the particle's strongest neighbour's: a lattice distance equal to
  // the support 2h falls inside it or not by round-off, and a wall row coupled to the fluid only by
  // such pairs (W ~ 1e-60) would be a pressure unknown with a round-off Schur diagonal, whose
  // preconditioned residual then hides every other row's (the solve stopped after one iteration).
  work.volume.assign(all, 0.0);
  work.hasPressure.assign(all, 0.0);
  work.shepard.assign(all, 0.0);
  work.wallRow.assign(all, 0.0);
  for (std::size_t j = 0; j < all; ++j) work.volume[j] = p.mass[j] / p.rho[j];
  double pressureCount = 0.0;
  for (std::size_t i = 0; i < owned; ++i) {
    bool carries = op.isFluid(i);
    if (!carries) {
      double strongest = 0.0, strongestFluid = 0.0;
      for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        strongest = std::max(strongest, nl.W[k]);
        if (op.isFluid(nl.index[k])) strongestFluid = std::max(strongestFluid, nl.W[k]);
      }
      carries = strongestFluid > 1e-12 * strongest;
    }
    work.hasPressure[i] = carries ? 1.0 : 0.0;
    if (op.isUnknown(i)) pressureCount += 1.0;
    if (op.isFluid(i) || !carries) continue;
    double weight = 0.0;
    for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
      if (op.isFluid(nl.index[k])) weight += nl.W[k];
    work.shepard[i] = weight > 0.0 ? 1.0 / weight : 0.0;
  }
  ctx.refreshHalo(work.hasPressure, 1);
  ctx.refreshHalo(work.shepard, 1);
  // The gradient correction L_i = M_i^-1, M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij = -sum_j V_j G_ij x_ij x_ij^T
  // over every neighbour (Bonet & Lok 1999, Comput. Methods Appl. Mech. Engrg. 180:97, eq. 40), on the
  // particles with a pressure (their rows of B), inverted in the scene's dimensions; halo included.
  work.gradientCorrection.clear();
  if (settings.gradientCorrection) {
    const int dimension = ctx.scene.dimension;
    work.gradientCorrection.assign(9 * all, 0.0);
    bool singular = false;
    for (std::size_t i = 0; i < owned; ++i) {
      double* L = &work.gradientCorrection[9 * i];
      for (int a = 0; a < 3; ++a) L[4 * a] = 1.0;
      if (!op.hasPressure(i)) continue;
      double M[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        const double c = -work.volume[pair.j] * pair.G;
        for (int a = 0; a < dimension; ++a)
          for (int b = 0; b < dimension; ++b) M[a][b] += c * pair.xij[a] * pair.xij[b];
      });
      if (dimension == 1) {
        L[0] = 1.0 / M[0][0];
      } else if (dimension == 2) {
        const double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
        L[0] = M[1][1] / det, L[1] = -M[0][1] / det, L[3] = -M[1][0] / det, L[4] = M[0][0] / det;
      } else {
        const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                           M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            // the inverse's (a, b) entry: the cofactor of (b, a) over the determinant
            const int r0 = (b + 1) % 3, r1 = (b + 2) % 3, c0 = (a + 1) % 3, c1 = (a + 2) % 3;
            L[3 * a + b] = (M[r0][c0] * M[r1][c1] - M[r0][c1] * M[r1][c0]) / det;
          }
      }
      for (int a = 0; a < 9; ++a) singular = singular || !std::isfinite(L[a]);
    }
    if (sumOver(ctx, singular ? 1.0 : 0.0) > 0.0)
      throw CollectiveError("the Stokes gradient correction met a particle whose neighbours do not span the space");
    ctx.refreshHalo(work.gradientCorrection, 9);
  }
  // The signs of the mirrored extension: component a of a wall particle's velocity reverses once for each
  // face of the wall box it lies beyond, other than the faces normal to a (extendToWalls).
  if (settings.mirroredWallVelocity) {
    work.wallSign.assign(3 * all, 1.0);
    work.extended.assign(3 * all, 0.0);
    work.wallGradient.assign(3 * all, 0.0);
    const int dimension = ctx.scene.dimension;
    for (std::size_t j = 0; j < owned; ++j) {
      if (op.isFluid(j)) continue;
      bool beyond[3] = {false, false, false};
      int count = 0;
      for (int a = 0; a < dimension; ++a) {
        beyond[a] = p.pos[j][a] < settings.wallMin[a] || p.pos[j][a] > settings.wallMax[a];
        count += beyond[a] ? 1 : 0;
      }
      for (int a = 0; a < 3; ++a)
        work.wallSign[3 * j + static_cast<std::size_t>(a)] = (count - (beyond[a] ? 1 : 0)) % 2 != 0 ? -1.0 : 1.0;
    }
    ctx.refreshHalo(work.wallSign, 3);
  }
  pressureCount = sumOver(ctx, pressureCount);

  // Morris pair weights (eq. 8), the Jacobi diagonal, and F = m a + sum_{wall j} w_ij v_j.
  work.weight.assign(nl.index.size(), 0.0);
  work.kDiagonal.assign(owned, 1.0);
  work.force.assign(3 * owned, 0.0);
  for (std::size_t i = 0; i < owned; ++i) {
    if (!op.isFluid(i)) continue;
    const double mui = viscosity(i);
    double diagonal = 0.0;
    Vec3 f = p.mass[i] * p.accel[i];
    const double di = settings.wallDistanceViscosity
                          ? distanceInside(settings.wallMin, settings.wallMax, p.pos[i], ctx.scene.dimension)
                          : 0.0;
    forEachNeighbour(p, nl, i, [&](const PairView& pair) {
      const double w = morrisWeight(
          -work.volume[i] * work.volume[pair.j] * pairViscositySum(mui, viscosity(pair.j), settings.viscosityMean),
          pair.G, pair.r2, pair.hij);
      work.weight[pair.k] = w;
      if (op.isFluid(pair.j)) {
        diagonal += w;
        return;
      }
      // wall pair: v_j - v_wall = -(d_j / d_i) (v_i - v_wall), so w (v_i - v_j) = w beta (v_i - v_wall)
      // (Morris, Fox & Zhu 1997, section 3.1, beta = min(1.5, 1 + d_j / d_i)); beta = 1 without a wall box
      double beta = 1.0;
      if (settings.wallDistanceViscosity && di > 0.0)
        beta = std::min(
            1.5, 1.0 + distanceOutside(settings.wallMin, settings.wallMax, p.pos[pair.j], ctx.scene.dimension) / di);
      diagonal += beta * w;
      f += (beta * w) * p.vel[pair.j];
    });
    work.kDiagonal[i] = diagonal > 0.0 ? diagonal : 1.0;
    for (int a = 0; a < 3; ++a) work.force[3 * i + static_cast<std::size_t>(a)] = f[a];
  }

  // Pressure stabilisation (Brezzi & Pitkaranta 1984): c_ij = beta h_ij^2 V_i V_j (1/mu_i + 1/mu_j) / 2 times
  // the Morris factor -(x_ij . grad_i W_ij) / (r_ij^2 + 0.01 h_ij^2), over pairs that both carry a pressure.
  work.stabilisationWeight.clear();
  if (settings.stabilisation > 0.0) {
    work.stabilisationWeight.assign(nl.index.size(), 0.0);
    for (std::size_t i = 0; i < owned; ++i) {
      if (!op.isUnknown(i)) continue;
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        if (!op.isUnknown(pair.j)) return;
        const double prefactor = -settings.stabilisation * pair.hij * pair.hij * work.volume[i] * work.volume[pair.j] *
                                 0.5 * (1.0 / viscosity(i) + 1.0 / viscosity(pair.j));
        work.stabilisationWeight[pair.k] = morrisWeight(prefactor, pair.G, pair.r2, pair.hij);
      });
    }
  }

  for (auto* v : {&work.velocity, &work.correction, &work.innerDirection}) v->assign(3 * all, 0.0);
  for (auto* v : {&work.gradient, &work.innerResidual, &work.innerZ, &work.innerProduct}) v->assign(3 * owned, 0.0);
  for (auto* v : {&work.pressure, &work.direction}) v->assign(all, 0.0);
  for (auto* v : {&work.residual, &work.z, &work.product}) v->assign(owned, 0.0);

  // g = -B v_wall (the Dirichlet part of the constraint), from every particle's velocity.
  std::vector<double>& v = work.velocity;
  for (std::size_t j = 0; j < all; ++j)
    for (int a = 0; a < 3; ++a) v[3 * j + static_cast<std::size_t>(a)] = p.vel[j][a];
  std::vector<double>& g = work.z;  // z is free until the outer iteration starts
  op.divergence(ctx, v, false, g);
  for (std::size_t i = 0; i < owned; ++i) g[i] = -g[i];
  // First guess of v: the particles' velocities (the last step's solution); then v0 = K^-1 F.
  for (std::size_t i = 0; i < owned; ++i)
    if (!op.isFluid(i))
      for (int a = 0; a < 3; ++a) v[3 * i + static_cast<std::size_t>(a)] = 0.0;
  const double innerTolerance = settings.innerTolerance * settings.tolerance;
  long inner = solveViscous(ctx, op, work.force, v, innerTolerance, settings.maxInnerIterations);

  // The preconditioner: the diagonal of B D^-1 B^T, D the diagonal of K (each velocity component
  // sees the same scalar weights), s_k = sum_i |b_ki|^2 / D_i over the fluid i of row k's stencil.
  work.schurDiagonal.assign(owned, 1.0);
  {
    std::vector<double>& dK = work.innerDirection;  // 3 per particle: D_i in the first entry
    std::fill(dK.begin(), dK.end(), 0.0);
    for (std::size_t i = 0; i < owned; ++i) dK[3 * i] = op.isFluid(i) ? work.kDiagonal[i] : 0.0;
    ctx.refreshHalo(dK, 3);
    for (std::size_t k = 0; k < owned; ++k) {
      if (!op.isUnknown(k)) continue;
      Vec3 self{};
      double s = 0.0;
      forEachNeighbour(p, nl, k, [&](const PairView& pair) {
        const Vec3 b = (work.volume[k] * work.volume[pair.j] * pair.G) * op.corrected(k, pair.xij);
        self += b;
        if (op.isFluid(pair.j)) s += norm2(b) / dK[3 * pair.j];
      });
      if (op.isFluid(k)) s += norm2(self) / work.kDiagonal[k];
      work.schurDiagonal[k] = s > 0.0 ? s : 1.0;
    }
  }
  // Outer CG on S p = B K^-1 F - g from p = 0: r = B v0 - g, z = P M^-1 r, M^-1 = mu_i / V_i.
  std::vector<double>&r = work.residual, &z = work.z, &d = work.direction, &Sd = work.product;
  ctx.refreshHalo(v, 3);
  op.divergence(ctx, v, true, r);
  for (std::size_t i = 0; i < owned; ++i) r[i] -= g[i];
  removeMean(ctx, op, r, pressureCount);
  // The round-off floor of the residual: the divergence rows summed without cancellation,
  // V_i sum_j V_j |G_ij| r_ij |v_i - v_j| over v0's fluid entries. A flow that is divergence-free from
  // the start (a shear flow) has a residual of round-off size, which no relative tolerance can reduce.
  ExactSum floorSum;
  for (std::size_t i = 0; i < owned; ++i) {
    if (!op.isUnknown(i)) continue;
    const Vec3 vi = op.isFluid(i) ? Vec3{v[3 * i], v[3 * i + 1], v[3 * i + 2]} : Vec3{};
    double a = 0.0;
    forEachNeighbour(p, nl, i, [&](const PairView& pair) {
      if (!op.isFluid(pair.j)) return;
      const Vec3 vj{v[3 * pair.j], v[3 * pair.j + 1], v[3 * pair.j + 2]};
      a += work.volume[pair.j] * std::fabs(pair.G) * std::sqrt(pair.r2) * norm(vi - vj);
    });
    a *= work.volume[i];
    floorSum.add(a * a / work.schurDiagonal[i]);
  }
  const double rzFloor = 1e-28 * exactOver(ctx, floorSum);  // (1e-14)^2: a few hundred roundings of double precision
  // Warm start from the pressure the particles carry (the last solve's): v0 -= K^-1 B^T p0, r -= (S + C) p0.
  double rzReference = 0.0;
  bool warm = false;
  for (std::size_t i = 0; i < owned; ++i) {
    work.pressure[i] = op.isUnknown(i) ? p.pressure[i] : 0.0;
    warm = warm || work.pressure[i] != 0.0;
  }
  warm = sumOver(ctx, warm ? 1.0 : 0.0) > 0.0;
  if (warm) {
    removeMean(ctx, op, work.pressure, pressureCount);
    for (std::size_t i = 0; i < owned; ++i) z[i] = op.isUnknown(i) ? r[i] / work.schurDiagonal[i] : 0.0;
    ExactSum referenceSum;
    for (std::size_t i = 0; i < owned; ++i) referenceSum.add(r[i] * z[i]);
    rzReference = exactOver(ctx, referenceSum);
    op.preparePressure(ctx, work.pressure);
    op.gradient(ctx, work.pressure, work.gradient);
    std::fill(work.correction.begin(), work.correction.end(), 0.0);
    inner += solveViscous(ctx, op, work.gradient, work.correction, innerTolerance, settings.maxInnerIterations);
    ctx.refreshHalo(work.correction, 3);
    op.divergence(ctx, work.correction, true, Sd);
    op.addStabilisation(work.pressure, Sd);
    for (std::size_t i = 0; i < owned; ++i) r[i] -= Sd[i];
    for (std::size_t c = 0; c < 3 * owned; ++c) v[c] -= work.correction[c];
    removeMean(ctx, op, r, pressureCount);
  }
  auto precondition = [&]() {
    for (std::size_t i = 0; i < owned; ++i) z[i] = op.isUnknown(i) ? r[i] / work.schurDiagonal[i] : 0.0;
    removeMean(ctx, op, z, pressureCount);
    ExactSum rzSum;
    for (std::size_t i = 0; i < owned; ++i) rzSum.add(r[i] * z[i]);
    return exactOver(ctx, rzSum);
  };
  double rz = precondition();
  const double rz0 = warm ? rzReference : rz;  // the tolerance is relative to the residual of p = 0
  for (std::size_t i = 0; i < owned; ++i) d[i] = z[i];
  if (!std::isfinite(rz)) throw CollectiveError("the Stokes solve met a non-finite divergence residual");
  const double target = std::max(settings.tolerance * settings.tolerance * rz0, rzFloor);
  int iteration = 0;
  while (rz > target && rz > 0.0 && iteration < settings.maxIterations) {
    op.preparePressure(ctx, d);
    op.gradient(ctx, d, work.gradient);
    std::fill(work.correction.begin(), work.correction.end(), 0.0);
    inner += solveViscous(ctx, op, work.gradient, work.correction, innerTolerance, settings.maxInnerIterations);
    ctx.refreshHalo(work.correction, 3);
    op.divergence(ctx, work.correction, true, Sd);
    op.addStabilisation(d, Sd);
    ExactSum dSdSum;
    for (std::size_t i = 0; i < owned; ++i) dSdSum.add(d[i] * Sd[i]);
    const double alpha = rz / exactOver(ctx, dSdSum);
    for (std::size_t i = 0; i < owned; ++i) {
      if (!op.isUnknown(i)) continue;
      work.pressure[i] += alpha * d[i];
      r[i] -= alpha * Sd[i];
    }
    for (std::size_t c = 0; c < 3 * owned; ++c) v[c] -= alpha * work.correction[c];
    removeMean(ctx, op, r, pressureCount);
    const double rzNew = precondition();
    if (std::getenv("SPH_STOKES_TRACE") && iteration % 20 == 0)
      std::fprintf(stderr, "outer %d: relative residual %.3e (inner so far %ld)\n", iteration, std::sqrt(rzNew / rz0),
                   inner);
    const double beta = rzNew / rz;
    rz = rzNew;
    for (std::size_t i = 0; i < owned; ++i) d[i] = op.isUnknown(i) ? z[i] + beta * d[i] : 0.0;
    ++iteration;
  }
  const double relative = rz0 > 0.0 ? std::sqrt(rz / rz0) : 0.0;
  if (rz > target) {
    std::ostringstream msg;
    msg << "the Stokes solve did not converge: relative residual " << relative << " after " << iteration
        << " Schur-complement iterations (time.stokes.tolerance = " << settings.tolerance
        << ", time.stokes.max_iterations = " << settings.maxIterations << ")";
    throw CollectiveError(msg.str());
  }
  // v = K^-1 (F - B^T p) for the final p (the updates above carry the inner solves' errors).
  op.preparePressure(ctx, work.pressure);
  op.gradient(ctx, work.pressure, work.gradient);
  for (std::size_t c = 0; c < 3 * owned; ++c) work.gradient[c] = work.force[c] - work.gradient[c];
  inner += solveViscous(ctx, op, work.gradient, v, innerTolerance, settings.maxInnerIterations);

  // Write back, and the dimensionless divergence sqrt(sum (h div v)^2 / sum |v|^2) as a check.
  ExactSum speedSum, divSum;
  for (std::size_t i = 0; i < owned; ++i) {
    p.pressure[i] = work.pressure[i];
    if (!op.isFluid(i)) continue;
    p.vel[i] = Vec3{v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    speedSum.add(norm2(p.vel[i]));
  }
  for (std::size_t j = 0; j < all; ++j)  // the full field (walls: their velocity) for the check
    if (!op.isFluid(j))
      for (int a = 0; a < 3; ++a) v[3 * j + static_cast<std::size_t>(a)] = p.vel[j][a];
  ctx.refreshHalo(v, 3);
  for (std::size_t i = 0; i < owned; ++i) {
    if (!op.isFluid(i)) continue;
    const Vec3 vi{v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    double div = 0.0;
    forEachNeighbour(p, nl, i, [&](const PairView& pair) {
      const Vec3 vj{v[3 * pair.j], v[3 * pair.j + 1], v[3 * pair.j + 2]};
      div += work.volume[pair.j] * pair.G * dot(vj - vi, pair.xij);
    });
    divSum.add(div * div * p.h[i] * p.h[i]);
  }
  const double speed2 = exactOver(ctx, speedSum), div2 = exactOver(ctx, divSum);
  stats.lastDivergence = speed2 > 0.0 ? std::sqrt(div2 / speed2) : 0.0;

  stats.lastSeconds = MPI_Wtime() - start;
  stats.seconds += stats.lastSeconds;
  ++stats.solves;
  stats.outerIterations += iteration;
  stats.innerIterations += inner;
  stats.lastOuterIterations = iteration;
  stats.lastInnerIterations = inner;
  stats.maxOuterIterations = std::max(stats.maxOuterIterations, iteration);
  stats.worstResidual = std::max(stats.worstResidual, relative);
}

}  // namespace sph
