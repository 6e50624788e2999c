// Eos: the equation of state of a material as a type. One model per file (src/eos/*Eos.cpp), each
// built by name from its scene section `materials.N.eos` through the table in src/eos/EosRegistry.cpp.
// Adding a model touches its own .cpp and one line of that table (plus its test).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "sph/io/Params.hpp"

namespace sph {

/// The equation of state of one material: pressure and sound speed of a particle from its density
/// and specific internal energy, and (barotropic models) the density of a pressure, the inverse used
/// by the wall-pressure extrapolation. A model holds every parameter it needs, including the rest
/// density of the material it was built for. The background pressure of the `equation_of_state`
/// term is not part of the model: the term adds it to barotropic pressures.
class EquationOfStateModel {
 public:
  virtual ~EquationOfStateModel() = default;

  /// The name the scene gives the model (`materials.N.eos.type`).
  virtual std::string name() const = 0;
  /// Pressure p(rho, e).
  virtual double pressure(double rho, double u) const = 0;
  /// Sound speed c(rho, e).
  virtual double soundSpeed(double rho, double u) const = 0;
  /// p[k] = p(rho[k], u[k]) and c[k] = c(rho[k], u[k]) for k < n over contiguous arrays: the same
  /// values as pressure() and soundSpeed(), with one virtual call per run of particles. `u` may be
  /// null when the particle state carries no e (no material uses it): barotropic models ignore it.
  virtual void compute(const double* rho, const double* u, double* p, double* c, std::size_t n) const;

  /// True when the pressure depends on the internal energy (the particle state must carry e, and
  /// the pressure of an initial lattice sets e); false for barotropic models p = p(rho).
  virtual bool usesInternalEnergy() const = 0;
  bool barotropic() const { return !usesInternalEnergy(); }
  /// Barotropic models: the density at which the pressure is `pressure` (Adami et al. 2012, eq. 28),
  /// kept positive. Models that use the internal energy throw std::logic_error.
  virtual double densityOfPressure(double pressure) const;
  /// Models that use the internal energy: e at density rho and pressure p (initial conditions).
  /// Barotropic models throw std::logic_error.
  virtual double internalEnergyOfPressure(double rho, double pressure) const;
  /// The material's constant reference sound speed c0 (delta-SPH diffusion); 0 when it has none.
  virtual double referenceSoundSpeed() const { return 0.0; }
  /// The exponent gamma of the model (ratio of specific heats, Tait exponent); 0 when it has none.
  /// The Riemann analysis defaults to the first material's gamma.
  virtual double gamma() const { return 0.0; }
};

using EquationOfStateModelPtr = std::shared_ptr<const EquationOfStateModel>;

/// What a model's factory may read besides its own section: the material's entry (for messages
/// about its other keys) and its rest density.
struct EosContext {
  const ParamNode& material;  ///< the `materials.N` node
  double restDensity;         ///< materials.N.rest_density (0 when not given)
};

/// Build the model named by `eos.type` from the section `eos` (`materials.N.eos`); unknown names
/// are refused with the list of known ones, and the factory checks its own keys.
EquationOfStateModelPtr makeEquationOfState(const ParamNode& eos, const EosContext& context);

/// The names of the registered models, in the order of the registry table.
std::vector<std::string> equationOfStateNames();

}  // namespace sph
