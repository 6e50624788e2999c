// Eos: the defaults of the equation-of-state interface (include/sph/eos/Eos.hpp).
#include "sph/eos/Eos.hpp"

#include <stdexcept>

namespace sph {

void EquationOfStateModel::compute(const double* rho, const double* u, double* p, double* c, std::size_t n) const {
  for (std::size_t k = 0; k < n; ++k) {  // u is null when no material of the run reads e
    const double energy = u ? u[k] : 0.0;
    p[k] = pressure(rho[k], energy);
    c[k] = soundSpeed(rho[k], energy);
  }
}

double EquationOfStateModel::densityOfPressure(double) const {
  throw std::logic_error("the " + name() +
                         " equation of state has no density of a pressure alone (it is not barotropic)");
}

double EquationOfStateModel::internalEnergyOfPressure(double, double) const {
  throw std::logic_error("the " + name() + " equation of state does not use the internal energy (it is barotropic)");
}

}  // namespace sph
