// ExactRiemann: exact ideal-gas Riemann solver of Toro (2009), "Riemann Solvers and Numerical
// Methods for Fluid Dynamics", ch. 4 (pressure function, Newton iteration for p*, sampling 4.5),
// and the volume-weighted L1 error of particle fields against it.
#include "sph/analysis/ExactRiemann.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sph {
namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

/// Toro's f_K(p) (one side of the pressure function) and its derivative df_K/dp.
struct SideFunction {
  double rho, p, c, gamma;
  void eval(double pp, double& f, double& df) const {
    if (pp > p) {  // shock branch
      const double a = 2.0 / ((gamma + 1.0) * rho);
      const double b = (gamma - 1.0) / (gamma + 1.0) * p;
      const double q = std::sqrt(a / (pp + b));
      f = (pp - p) * q;
      df = q * (1.0 - 0.5 * (pp - p) / (b + pp));
    } else {  // rarefaction branch
      const double r = pp / p;
      f = 2.0 * c / (gamma - 1.0) * (std::pow(r, 0.5 * (gamma - 1.0) / gamma) - 1.0);
      df = 1.0 / (rho * c) * std::pow(r, -0.5 * (gamma + 1.0) / gamma);
    }
  }
};

/// Toro's adaptive initial guess for p* (routine GUESSP): PVRS if the pressure ratio is small and
/// PVRS lies between the data pressures, else two-rarefaction or two-shock approximation.
double initialGuess(const GasState& L, const GasState& R, double cL, double cR, double g) {
  const double cup = 0.25 * (L.rho + R.rho) * (cL + cR);
  const double ppv = std::max(0.0, 0.5 * (L.p + R.p) + 0.5 * (L.u - R.u) * cup);
  const double pmin = std::min(L.p, R.p), pmax = std::max(L.p, R.p);
  if (pmax / pmin <= 2.0 && pmin <= ppv && ppv <= pmax) return ppv;
  if (ppv < pmin) {  // two-rarefaction
    const double z = 0.5 * (g - 1.0) / g;
    const double pq = std::pow(L.p / R.p, z);
    const double um = (pq * L.u / cL + R.u / cR + 2.0 / (g - 1.0) * (pq - 1.0)) / (pq / cL + 1.0 / cR);
    const double ptl = 1.0 + 0.5 * (g - 1.0) * (L.u - um) / cL;
    const double ptr = 1.0 + 0.5 * (g - 1.0) * (um - R.u) / cR;
    return 0.5 * (L.p * std::pow(ptl, 1.0 / z) + R.p * std::pow(ptr, 1.0 / z));
  }
  // two-shock
  const double g5 = 2.0 / (g + 1.0), g6 = (g - 1.0) / (g + 1.0);
  const double gel = std::sqrt(g5 / L.rho / (g6 * L.p + ppv));
  const double ger = std::sqrt(g5 / R.rho / (g6 * R.p + ppv));
  return (gel * L.p + ger * R.p - (R.u - L.u)) / (gel + ger);
}

}  // namespace

ExactRiemannSolver::ExactRiemannSolver(GasState left, GasState right, double gamma, double x0)
    : left_(left), right_(right), gamma_(gamma), x0_(x0) {
  if (!positiveFinite(left.rho) || !positiveFinite(left.p) || !positiveFinite(right.rho) || !positiveFinite(right.p))
    throw std::invalid_argument("ExactRiemannSolver: densities and pressures must be positive");
  if (!std::isfinite(left.u) || !std::isfinite(right.u) || !std::isfinite(x0))
    throw std::invalid_argument("ExactRiemannSolver: velocities and x0 must be finite");
  if (!std::isfinite(gamma) || gamma <= 1.0) throw std::invalid_argument("ExactRiemannSolver: gamma must be > 1");
  const double g = gamma;
  cL_ = std::sqrt(g * left.p / left.rho);
  cR_ = std::sqrt(g * right.p / right.rho);
  const double du = right.u - left.u;
  // Pressure positivity condition: otherwise the two rarefactions generate vacuum.
  if (2.0 * (cL_ + cR_) / (g - 1.0) <= du)
    throw std::invalid_argument(
        "ExactRiemannSolver: the initial data generate vacuum "
        "(pressure positivity condition violated)");

  const SideFunction fl{left.rho, left.p, cL_, g}, fr{right.rho, right.p, cR_, g};
  auto pressureFunction = [&](double pp, double& f, double& df) {
    double f1, d1, f2, d2;
    fl.eval(pp, f1, d1);
    fr.eval(pp, f2, d2);
    f = f1 + f2 + du;
    df = d1 + d2;
  };

  // f is monotone increasing with f(0+) < 0 (positivity condition): bracket the root and run
  // Newton-Raphson, falling back to bisection whenever a step leaves the bracket.
  double lo = 0.0, hi = std::max(left.p, right.p), f, df;
  for (pressureFunction(hi, f, df); f < 0.0; pressureFunction(hi, f, df)) {
    lo = hi;
    hi *= 2.0;
    if (!std::isfinite(hi)) throw std::runtime_error("ExactRiemannSolver: cannot bracket p*");
  }
  double pp = initialGuess(left, right, cL_, cR_, g);
  if (!(pp > lo && pp < hi)) pp = 0.5 * (lo + hi);
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    pressureFunction(pp, f, df);
    if (f == 0.0) break;
    (f < 0.0 ? lo : hi) = pp;
    double next = pp - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    converged = std::abs(next - pp) <= 1e-15 * pp || hi - lo <= 1e-15 * hi;
    pp = next;
  }
  pStar_ = pp;
  double f1, f2;
  fl.eval(pStar_, f1, df);
  fr.eval(pStar_, f2, df);
  uStar_ = 0.5 * (left.u + right.u) + 0.5 * (f2 - f1);

  const double gm = (g - 1.0) / (g + 1.0);
  auto rhoStar = [&](const GasState& s) {
    const double r = pStar_ / s.p;
    return r > 1.0 ? s.rho * (r + gm) / (gm * r + 1.0)  // shock (Rankine-Hugoniot)
                   : s.rho * std::pow(r, 1.0 / g);      // rarefaction (isentropic)
  };
  rhoStarL_ = rhoStar(left);
  rhoStarR_ = rhoStar(right);
}

ExactRiemannSolver::Waves ExactRiemannSolver::waves(double t) const {
  const Waves s = speeds();
  return {x0_ + s.leftHead * t, x0_ + s.leftTail * t, x0_ + s.contact * t, x0_ + s.rightTail * t,
          x0_ + s.rightHead * t};
}

ExactRiemannSolver::Waves ExactRiemannSolver::speeds() const {
  const double g = gamma_;
  Waves w{};
  w.contact = uStar_;
  if (pStar_ > left_.p) {
    const double s = left_.u - cL_ * std::sqrt((g + 1.0) / (2.0 * g) * pStar_ / left_.p + (g - 1.0) / (2.0 * g));
    w.leftHead = w.leftTail = s;
  } else {
    const double cStar = cL_ * std::pow(pStar_ / left_.p, 0.5 * (g - 1.0) / g);
    w.leftHead = left_.u - cL_;
    w.leftTail = uStar_ - cStar;
  }
  if (pStar_ > right_.p) {
    const double s = right_.u + cR_ * std::sqrt((g + 1.0) / (2.0 * g) * pStar_ / right_.p + (g - 1.0) / (2.0 * g));
    w.rightHead = w.rightTail = s;
  } else {
    const double cStar = cR_ * std::pow(pStar_ / right_.p, 0.5 * (g - 1.0) / g);
    w.rightHead = right_.u + cR_;
    w.rightTail = uStar_ + cStar;
  }
  return w;
}

RiemannSample ExactRiemannSolver::sample(double x, double t) const {
  if (!(t > 0.0)) throw std::invalid_argument("ExactRiemannSolver::sample: t must be > 0");
  const double g = gamma_;
  const double s = (x - x0_) / t;  // similarity variable x/t (Toro sec. 4.5)
  const Waves w = speeds();
  double rho, u, p;
  if (s <= uStar_) {  // left of the contact
    if (s < w.leftHead) {
      rho = left_.rho, u = left_.u, p = left_.p;
    } else if (s >= w.leftTail) {
      rho = rhoStarL_, u = uStar_, p = pStar_;
    } else {  // inside the left fan
      const double c = 2.0 / (g + 1.0) * (cL_ + 0.5 * (g - 1.0) * (left_.u - s));
      u = 2.0 / (g + 1.0) * (cL_ + 0.5 * (g - 1.0) * left_.u + s);
      rho = left_.rho * std::pow(c / cL_, 2.0 / (g - 1.0));
      p = left_.p * std::pow(c / cL_, 2.0 * g / (g - 1.0));
    }
  } else {  // right of the contact
    if (s > w.rightHead) {
      rho = right_.rho, u = right_.u, p = right_.p;
    } else if (s <= w.rightTail) {
      rho = rhoStarR_, u = uStar_, p = pStar_;
    } else {  // inside the right fan
      const double c = 2.0 / (g + 1.0) * (cR_ - 0.5 * (g - 1.0) * (right_.u - s));
      u = 2.0 / (g + 1.0) * (-cR_ + 0.5 * (g - 1.0) * right_.u + s);
      rho = right_.rho * std::pow(c / cR_, 2.0 / (g - 1.0));
      p = right_.p * std::pow(c / cR_, 2.0 * g / (g - 1.0));
    }
  }
  return {rho, u, p, p / ((g - 1.0) * rho)};
}

L1Errors sodL1Errors(const std::vector<double>& x, const std::vector<double>& mass, const std::vector<double>& rho,
                     const std::vector<double>& u, const std::vector<double>& p, const std::vector<double>& e,
                     const ExactRiemannSolver& exact, double t, double xmin, double xmax) {
  const std::size_t n = x.size();
  if (mass.size() != n || rho.size() != n || u.size() != n || p.size() != n || e.size() != n)
    throw std::invalid_argument("sodL1Errors: all particle arrays must have the same length");
  L1Errors err{0.0, 0.0, 0.0, 0.0, 0};
  double volume = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(x[i] > xmin && x[i] < xmax)) continue;
    if (!positiveFinite(rho[i]) || !positiveFinite(mass[i]))
      throw std::invalid_argument("sodL1Errors: particle " + std::to_string(i) +
                                  " in the window has non-positive density or mass");
    const double v = mass[i] / rho[i];
    const RiemannSample ref = exact.sample(x[i], t);
    err.density += v * std::abs(rho[i] - ref.rho);
    err.velocity += v * std::abs(u[i] - ref.u);
    err.pressure += v * std::abs(p[i] - ref.p);
    err.internalEnergy += v * std::abs(e[i] - ref.e);
    volume += v;
    ++err.particles;
  }
  if (err.particles == 0) throw std::invalid_argument("sodL1Errors: no particle in the window (xmin, xmax)");
  err.density /= volume;
  err.velocity /= volume;
  err.pressure /= volume;
  err.internalEnergy /= volume;
  return err;
}

}  // namespace sph
