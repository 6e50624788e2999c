// MorrisEos: the linear (quasi-incompressible) equation of state p = c^2 rho with a constant
// artificial sound speed c (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214; seed Eq. S.5).
// Scene: `eos: {type: morris, sound_speed: c}`, c > 0.
#include <algorithm>

#include "sph/eos/Eos.hpp"

namespace sph {
namespace {

class MorrisEos final : public EquationOfStateModel {
 public:
  MorrisEos(double soundSpeed, double restDensity)
      : c_(soundSpeed), c2_(soundSpeed * soundSpeed), restDensity_(restDensity) {}
  std::string name() const override { return "morris"; }
  double pressure(double rho, double) const override { return c2_ * rho; }
  double soundSpeed(double, double) const override { return c_; }
  void compute(const double* rho, const double*, double* p, double* c, std::size_t n) const override {
    for (std::size_t k = 0; k < n; ++k) {
      p[k] = c2_ * rho[k];
      c[k] = c_;
    }
  }
  bool usesInternalEnergy() const override { return false; }
  /// rho = p / c^2, floored at 1e-6 max(rho0, 1) to stay positive.
  double densityOfPressure(double p) const override { return std::max(p / c2_, 1e-6 * std::max(restDensity_, 1.0)); }
  double referenceSoundSpeed() const override { return c_; }

 private:
  double c_, c2_, restDensity_;
};

}  // namespace

EquationOfStateModelPtr makeMorrisEos(const ParamNode& eos, const EosContext& context) {
  return std::make_shared<MorrisEos>(eos.positive("sound_speed"), context.restDensity);
}

}  // namespace sph
