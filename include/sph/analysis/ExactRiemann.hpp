// ExactRiemann: the exact solution of the 1D Euler Riemann problem for an ideal gas (Toro 2009,
// "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., ch. 4), the reference for
// the shock-tube validation, and the volume-weighted L1 error of particle data against it.
#pragma once
#include <cstddef>
#include <vector>

namespace sph {

/// Primitive state of an ideal gas: density rho, velocity u, pressure p (scene units).
struct GasState {
  double rho, u, p;
};

/// The solution at one point (x, t): density, velocity, pressure and specific internal energy
/// e = p / ((gamma - 1) rho).
struct RiemannSample {
  double rho, u, p, e;
};

/// Exact solution of the Riemann problem with `left` for x < x0 and `right` for x > x0 at t = 0,
/// ideal-gas equation of state p = (gamma - 1) rho e. Follows Toro (2009) ch. 4: the star pressure
/// p* is the root of the pressure function f(p) = f_L(p) + f_R(p) + (u_R - u_L) (sec. 4.2),
/// found by Newton-Raphson iteration (sec. 4.3) from Toro's adaptive PVRS/TRRS/TSRS initial
/// guess (routine GUESSP, sec. 4.9; ch. 9); the solution is sampled as in sec. 4.5.
class ExactRiemannSolver {
 public:
  /// Throws std::invalid_argument if a density or pressure is not positive (or not finite), if
  /// gamma <= 1, or if the data generate vacuum, i.e. the pressure positivity condition
  /// 2 (c_L + c_R) / (gamma - 1) > u_R - u_L (Toro sec. 4.3.1) fails.
  ExactRiemannSolver(GasState left, GasState right, double gamma, double x0);

  double pStar() const { return pStar_; }
  double uStar() const { return uStar_; }
  double rhoStarLeft() const { return rhoStarL_; }   ///< density between left wave and contact
  double rhoStarRight() const { return rhoStarR_; }  ///< density between contact and right wave
  double gamma() const { return gamma_; }
  double x0() const { return x0_; }
  const GasState& left() const { return left_; }
  const GasState& right() const { return right_; }

  /// The solution at position x and time t > 0 (throws std::invalid_argument for t <= 0).
  RiemannSample sample(double x, double t) const;

  /// Wave positions at time t, ordered left to right. For a left rarefaction leftHead < leftTail
  /// are its head and tail; for a left shock leftHead == leftTail == shock position. Likewise for
  /// the right wave, rightTail <= rightHead.
  struct Waves {
    double leftHead, leftTail, contact, rightTail, rightHead;
  };
  Waves waves(double t) const;

 private:
  Waves speeds() const;  ///< the wave speeds (positions at t = 1 for x0 = 0)
  GasState left_, right_;
  double gamma_, x0_;
  double cL_, cR_;
  double pStar_ = 0.0, uStar_ = 0.0, rhoStarL_ = 0.0, rhoStarR_ = 0.0;
};

/// Volume-weighted L1 errors of particle fields against an exact solution.
struct L1Errors {
  double density, velocity, pressure, internalEnergy;
  std::size_t particles;  ///< number of particles in the window
};

/// Volume-weighted L1 norm over the particles with xmin < x < xmax:
///   sum_i V_i |f_i - f_exact(x_i, t)| / sum_i V_i,  V_i = m_i / rho_i,
/// a particle estimate of (1/L) * integral |f - f_exact| dx over the window. All vectors must have
/// the same length (std::invalid_argument otherwise); throws std::invalid_argument too if no
/// particle lies in the window or a particle in it has non-positive density or mass.
L1Errors sodL1Errors(const std::vector<double>& x, const std::vector<double>& mass, const std::vector<double>& rho,
                     const std::vector<double>& u, const std::vector<double>& p, const std::vector<double>& e,
                     const ExactRiemannSolver& exact, double t, double xmin, double xmax);

}  // namespace sph
