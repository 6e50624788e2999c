// TaitEos: the Tait equation of state of weakly compressible SPH, p = B ((rho/rho0)^gamma - 1),
// B = rho0 c^2 / gamma, with sound speed c(rho) = c (rho/rho0)^((gamma-1)/2) (Monaghan 1994,
// J. Comput. Phys. 110:399). Scene: `eos: {type: tait, sound_speed: c,
// gamma: 7}`, c > 0, gamma > 0, and the material needs a positive rest_density rho0.
#include <algorithm>
#include <cmath>

#include "sph/eos/Eos.hpp"

namespace sph {
namespace {

class TaitEos final : public EquationOfStateModel {
 public:
  TaitEos(double soundSpeed, double gamma, double restDensity)
      : c_(soundSpeed),
        gamma_(gamma),
        restDensity_(restDensity),
        b_(restDensity * soundSpeed * soundSpeed / gamma),
        bInverse_(restDensity * (soundSpeed * soundSpeed) / gamma),
        soundExponent_(0.5 * (gamma - 1.0)),
        inverseExponent_(1.0 / gamma) {}
  std::string name() const override { return "tait"; }
  double pressure(double rho, double) const override { return b_ * (power(rho / restDensity_, gamma_) - 1.0); }
  double soundSpeed(double rho, double) const override { return c_ * power(rho / restDensity_, soundExponent_); }
  void compute(const double* rho, const double*, double* p, double* c, std::size_t n) const override {
    if (gamma_ == 7.0) {  // the usual gamma: integer powers, a loop the compiler vectorises
      for (std::size_t k = 0; k < n; ++k) {
        const double ratio = rho[k] / restDensity_;
        p[k] = b_ * (power7(ratio) - 1.0);
        c[k] = c_ * power3(ratio);
      }
      return;
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double ratio = rho[k] / restDensity_;
      p[k] = b_ * (power(ratio, gamma_) - 1.0);
      c[k] = c_ * power(ratio, soundExponent_);
    }
  }
  bool usesInternalEnergy() const override { return false; }
  /// rho = rho0 (p/B + 1)^(1/gamma), with p/B + 1 floored at 1e-6 so that pressures below -B keep
  /// the density positive.
  double densityOfPressure(double p) const override {
    return restDensity_ * std::pow(std::max(p / bInverse_ + 1.0, 1e-6), inverseExponent_);
  }
  double referenceSoundSpeed() const override { return c_; }
  double gamma() const override { return gamma_; }

 private:
  double c_, gamma_, restDensity_;
  double b_;         ///< B = (rho0 c) c / gamma, as the pressure evaluates it
  double bInverse_;  ///< B = rho0 (c^2) / gamma, as the inverse evaluates it (may differ in the last bit)
  double soundExponent_, inverseExponent_;

  /// x^3 and x^7 by multiplications (within a few ulp of pow's, at a tenth of its cost).
  static double power3(double x) { return x * x * x; }
  static double power7(double x) {
    const double x2 = x * x;
    return x2 * x2 * x2 * x;
  }
  /// x^e, by the integer powers above where e is 3 or 7: the one rule of pressure, soundSpeed and compute.
  static double power(double x, double e) {
    if (e == 7.0) return power7(x);
    if (e == 3.0) return power3(x);
    return std::pow(x, e);
  }
};

}  // namespace

EquationOfStateModelPtr makeTaitEos(const ParamNode& eos, const EosContext& context) {
  const double soundSpeed = eos.positive("sound_speed");
  const double gamma = eos.positive("gamma", 7.0);
  if (!(context.restDensity > 0))
    context.material.fail("rest_density", "must be positive for the Tait equation of state");
  return std::make_shared<TaitEos>(soundSpeed, gamma, context.restDensity);
}

}  // namespace sph
