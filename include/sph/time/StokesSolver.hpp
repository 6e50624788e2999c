// StokesSolver: the inertia-free momentum balance with incompressibility, 0 = -grad p + div(mu grad v)
// + f, div v = 0, discretised with SPH operators at the current particle positions and solved as one
// coupled saddle-point system by conjugate gradients on the pressure Schur complement (Uzawa-CG),
// distributed across ranks.
#pragma once
#include <vector>

#include "sph/physics/PhysicsTerm.hpp"
#include "sph/physics/ViscosityMean.hpp"

namespace sph {

struct StokesSettings {
  double tolerance = 1e-3;         ///< outer: relative preconditioned residual of the divergence constraint
  int maxIterations = 1000;        ///< outer (Schur-complement) CG iterations before the run stops with an error
  int maxInnerIterations = 20000;  ///< inner (viscous block) CG iterations per solve
  double innerTolerance = 1e-2;    ///< inner relative tolerance, in units of the outer one
  /// The no-slip walls are the faces of [wallMin, wallMax] (fluid inside).
  bool wallBox = false;
  /// The wall particles' velocity in the viscous block extrapolated by the distances to the wall box's faces
  /// (Morris et al. 1997, section 3.1); else prescribed.
  bool wallDistanceViscosity = false;
  /// Wall pressures extrapolated from the fluid (Shepard), with the divergence the exact transpose of that
  /// gradient; false: every wall particle with a fluid neighbour carries a pressure unknown and a div v = 0 row.
  bool extrapolateWallPressure = false;
  /// Wall velocities in the divergence constraint (and, transposed, the pressure gradient) extended from
  /// the fluid's across the faces of the wall box (tangential part reversed, normal part kept; needs
  /// wallBox); false: the prescribed wall velocities.
  bool mirroredWallVelocity = false;
  Vec3 wallMin{}, wallMax{};
  double stabilisation = 0.0;  ///< beta of the pressure stabilisation C (0: none)
  /// The kernel gradients of B and B^T corrected by L_i = (sum_j V_j (x_j - x_i) (x) grad_i W_ij)^-1 (Bonet
  /// & Lok 1999), so the divergence of every linear field is exact on disordered particles; B^T stays B's
  /// transpose: (B^T p)_i = sum_j V_i V_j (p_i L_i + p_j L_j) grad_i W_ij.
  bool gradientCorrection = false;
  /// the pair viscosity of unlike materials in K: mu_i + mu_j, or 2 x their harmonic mean (ViscosityMean.hpp)
  ViscosityMean viscosityMean = ViscosityMean::Arithmetic;
};

/// Buffers of the solve, sized once and kept between steps.
struct StokesWorkspace {
  std::vector<double> weight, stabilisationWeight;  ///< Morris pair weights w_ij (per neighbour entry)
  /// sum_j w_ij; V = m / rho; 1 where the operators see a pressure; the Schur diagonal; wall 1 / sum_f W_wf;
  /// the wall rows of the divergence (scratch)
  std::vector<double> kDiagonal, volume, hasPressure, schurDiagonal, shepard, wallRow;
  /// mirrored wall velocities: the signs S_w, the extended velocity and the wall gradients (3 per particle)
  std::vector<double> wallSign, extended, wallGradient;
  std::vector<double> gradientCorrection;               ///< L_i, 9 per particle (row-major), empty when off
  std::vector<double> force, velocity, pressure;        ///< F (3 per owned), v (3 per particle), p (per particle)
  std::vector<double> residual, z, direction, product;  ///< outer CG (pressure space)
  std::vector<double> gradient, correction;             ///< B^T d (3 per owned), K^-1 B^T d (3 per particle)
  std::vector<double> innerResidual, innerZ, innerDirection, innerProduct;  ///< inner CG (velocity space)
};

struct StokesStats {
  long solves = 0;
  long outerIterations = 0;  ///< summed over solves
  long innerIterations = 0;  ///< viscous-block CG iterations summed over solves
  int maxOuterIterations = 0;
  int lastOuterIterations = 0;
  long lastInnerIterations = 0;
  double seconds = 0.0;  ///< wall time in solves (this rank)
  double lastSeconds = 0.0;
  double worstResidual = 0.0;   ///< largest final relative outer residual of a solve
  double lastDivergence = 0.0;  ///< sqrt(sum_i (h_i div_i)^2 / sum_i |v_i|^2) after the last solve
};

/// Solve, at the current positions, for the velocities of the owned fluid particles and the pressure
/// of every particle that carries one, and write them to ctx.fluid (vel, pressure). The body force per
/// particle is m_i a_i, with a_i the acceleration the scene's force terms left in ctx.fluid.accel.
///
/// Unknowns: v_i of every fluid particle (boundary particles keep their velocity: Dirichlet values),
/// p_i of every fluid particle and of every boundary particle with a fluid neighbour (the wall's
/// pressure is an unknown, as in an incompressible SPH wall of fixed particles; its row of the
/// constraint imposes the discrete div v = 0 at the wall particle too). With V_i = m_i / rho_i:
///  - viscous block K (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214, eq. 8, multiplied by V_i):
///      (K v)_i = sum_j w_ij (v_i - v_j),  w_ij = -V_i V_j (mu_i + mu_j) (x_ij . grad_i W_ij) / (r_ij^2 + 0.01 h_ij^2),
///    (mu_i + mu_j replaced by 4 mu_i mu_j / (mu_i + mu_j) with settings.viscosityMean harmonic),
///    symmetric positive definite with the wall velocities on the right-hand side;
///  - pressure gradient B^T (the symmetric SPH pressure gradient, Monaghan 1992, ARA&A 30:543, eq. 3.3,
///    in its volume form, V_i times rho_i a_i = -sum_j V_j (p_i + p_j) grad_i W_ij):
///      (B^T p)_i = sum_j V_i V_j (p_i + p_j) grad_i W_ij;
///  - divergence B (the SPH divergence of the continuity equation, Monaghan 1992, eq. 2.9 divided by
///    rho, div_i = sum_j V_j (v_j - v_i) . grad_i W_ij), times -V_i:  (B v)_i = -V_i div_i.
/// B is exactly the transpose of B^T, so the system [K B^T; B 0] [v; p] = [F; g] is symmetric, and the
/// Schur complement S = B K^-1 B^T is symmetric positive semi-definite; its null space holds the
/// constant pressure (fixed by a zero mean over the pressure unknowns) and, on a regular lattice,
/// the checkerboard modes the symmetric gradient does not see (the right-hand side never excites them).
/// Outer: preconditioned CG on S p = B K^-1 F - g with the preconditioner diag(V_i / mu_i) (S is
/// spectrally close to the pressure mass matrix over mu) and the mean projected out (Uzawa-CG, e.g.
/// Elman, Silvester & Wathen 2014, Finite Elements and Fast Iterative Solvers, section 4.1). Inner:
/// Jacobi-preconditioned CG on K for each product, to 1e-3 of the outer tolerance; a last inner solve
/// makes v = K^-1 (F - B^T p) for the final p. Every product refreshes the halo of its argument through
/// ctx.refreshHalo; every dot product is an exact sum over the ranks (ExactSum, through
/// ctx.sumIntegersOverRanks), so 1 and N ranks take the same iterations and give the same bits. With
/// settings.gradientCorrection the kernel gradients of B are L_i grad_i W_ij (StokesSettings) and B^T is
/// their transpose. Throws CollectiveError if a solve does not converge.
void solveStokes(PhysicsContext& ctx, const StokesSettings& settings, StokesWorkspace& work, StokesStats& stats);

}  // namespace sph
