// Units: the unit system of a scene (the length, mass and time units, each a known name with its
// factor to cgs) and the unit strings of every derived quantity, written beside each printed number
// and each HDF5 dataset. The snapshot's /Units group holds the cgs factors (SWIFT's convention).
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sph {

/// A known unit name and its factor to the cgs unit (cm, g or s).
struct UnitName {
  const char* name;
  double cgs;
};

/// The names a scene's `units` section accepts (README, 'units').
inline const std::vector<UnitName>& knownLengthUnits() {
  static const std::vector<UnitName> u = {{"m", 1e2},
                                          {"cm", 1.0},
                                          {"mm", 1e-1},
                                          {"um", 1e-4},
                                          {"nm", 1e-7},
                                          {"km", 1e5},
                                          {"R_earth", 6.3781e8},
                                          {"AU", 1.495978707e13},
                                          {"pc", 3.0856775814913673e18},
                                          {"kpc", 3.0856775814913673e21},
                                          {"Mpc", 3.0856775814913673e24}};
  return u;
}
inline const std::vector<UnitName>& knownMassUnits() {
  static const std::vector<UnitName> u = {
      {"kg", 1e3}, {"g", 1.0}, {"mg", 1e-3}, {"t", 1e6}, {"M_earth", 5.9722e27}, {"M_sun", 1.98841e33}};
  return u;
}
inline const std::vector<UnitName>& knownTimeUnits() {
  static const std::vector<UnitName> u = {{"s", 1.0},          {"ms", 1e-3},       {"us", 1e-6},   {"ns", 1e-9},
                                          {"min", 60.0},       {"h", 3600.0},      {"d", 86400.0}, {"yr", 3.15576e7},
                                          {"Myr", 3.15576e13}, {"Gyr", 3.15576e16}};
  return u;
}

/// "m, cm, mm, ..." (for messages and the README).
inline std::string unitNameList(const std::vector<UnitName>& units) {
  std::string out;
  for (const UnitName& u : units) out += (out.empty() ? "" : ", ") + std::string(u.name);
  return out;
}

/// The cgs factor of `name` among `units`; std::invalid_argument listing the known names otherwise.
inline double unitCgs(const std::vector<UnitName>& units, const std::string& name, const char* kind) {
  for (const UnitName& u : units)
    if (name == u.name) return u.cgs;
  throw std::invalid_argument("unknown " + std::string(kind) + " unit '" + name + "' (known: " + unitNameList(units) +
                              ")");
}

/// The powers of length, mass and time of a quantity.
struct Dimensions {
  int length = 0, mass = 0, time = 0;
};

struct UnitSystem {
  std::string length = "m";
  std::string mass = "kg";
  std::string time = "s";

  double lengthCgs() const { return unitCgs(knownLengthUnits(), length, "length"); }
  double massCgs() const { return unitCgs(knownMassUnits(), mass, "mass"); }
  double timeCgs() const { return unitCgs(knownTimeUnits(), time, "time"); }
  /// The factor from this system to cgs of a quantity of dimensions `d`.
  double cgsFactor(Dimensions d) const {
    return std::pow(lengthCgs(), d.length) * std::pow(massCgs(), d.mass) * std::pow(timeCgs(), d.time);
  }

  /// The simplified unit string of dimensions `d`: mass, length, time with positive powers, then
  /// "/" and those with negative powers ("kg/(m s^2)", "kg/s^2", "m^2/s^2"); "dimensionless" for none.
  std::string format(Dimensions d) const {
    const std::pair<const std::string*, int> parts[3] = {{&mass, d.mass}, {&length, d.length}, {&time, d.time}};
    auto power = [](const std::string& u, int n) { return n == 1 ? u : u + "^" + std::to_string(n); };
    std::string num, den;
    int denParts = 0;
    for (const auto& [unit, n] : parts) {
      if (n > 0) num += (num.empty() ? "" : " ") + power(*unit, n);
      if (n < 0) {
        den += (den.empty() ? "" : " ") + power(*unit, -n);
        ++denParts;
      }
    }
    if (num.empty() && den.empty()) return "dimensionless";
    if (den.empty()) return num;
    if (num.empty()) num = "1";
    return num + "/" + (denParts > 1 ? "(" + den + ")" : den);
  }

  static Dimensions densityDims(int dim) { return {-dim, 1, 0}; }
  /// Pressure in `dim` dimensions: force per length^(dim-1) (N in 1D, N/m in 2D, Pa in 3D).
  static Dimensions pressureDims(int dim) { return {2 - dim, 1, -2}; }

  std::string velocity() const { return format({1, 0, -1}); }
  std::string acceleration() const { return format({1, 0, -2}); }
  /// Density in `dim` dimensions: mass per length^dim (kg/m in 1D, kg/m^2 in 2D, kg/m^3 in 3D).
  std::string density(int dim) const { return format(densityDims(dim)); }
  /// Pressure in `dim` dimensions, in base units: kg m/s^2 (1D), kg/s^2 (2D), kg/(m s^2) (3D).
  std::string pressure(int dim) const { return format(pressureDims(dim)); }
  std::string specificEnergy() const { return format({2, 0, -2}); }
  /// Dynamic viscosity (pressure times time) in `dim` dimensions.
  std::string viscosity(int dim) const { return format({2 - dim, 1, -1}); }
};

}  // namespace sph
