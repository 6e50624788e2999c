// IdealGasEos: the ideal gas, p = (gamma - 1) rho e, c = sqrt(gamma p / rho) (seed Eq. S.1).
// Scene: `eos: {type: ideal_gas, gamma: 1.4}`, gamma > 1 the ratio of specific heats.
#include <algorithm>
#include <cmath>

#include "sph/eos/Eos.hpp"

namespace sph {
namespace {

class IdealGasEos final : public EquationOfStateModel {
 public:
  explicit IdealGasEos(double gamma) : gamma_(gamma) {}
  std::string name() const override { return "ideal_gas"; }
  double pressure(double rho, double u) const override { return (gamma_ - 1.0) * rho * u; }
  double soundSpeed(double rho, double u) const override { return soundSpeedOf(rho, pressure(rho, u)); }
  void compute(const double* rho, const double* u, double* p, double* c, std::size_t n) const override {
    for (std::size_t k = 0; k < n; ++k) {
      const double pk = pressure(rho[k], u[k]);
      p[k] = pk;
      c[k] = soundSpeedOf(rho[k], pk);
    }
  }
  bool usesInternalEnergy() const override { return true; }
  /// e = p / ((gamma - 1) rho), the inverse of seed Eq. S.1 in e.
  double internalEnergyOfPressure(double rho, double p) const override { return p / ((gamma_ - 1.0) * rho); }
  double gamma() const override { return gamma_; }

 private:
  double soundSpeedOf(double rho, double p) const { return std::sqrt(std::max(gamma_ * p / rho, 0.0)); }
  double gamma_;
};

}  // namespace

EquationOfStateModelPtr makeIdealGasEos(const ParamNode& eos, const EosContext&) {
  const double gamma = eos.get<double>("gamma", 1.4);
  if (!(gamma > 1.0)) eos.fail("gamma", "must exceed 1 for an ideal gas");
  return std::make_shared<IdealGasEos>(gamma);
}

}  // namespace sph
