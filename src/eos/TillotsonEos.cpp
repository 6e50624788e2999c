// TillotsonEos: the Tillotson equation of state of solids and their vapour for hypervelocity
// impacts (Tillotson 1962, General Atomic report GA-3216; in the form of Melosh 1989, "Impact
// Cratering", appendix II, and Benz & Asphaug 1999, Icarus 142:5). With eta = rho/rho_0,
// mu = eta - 1, nu = 1/eta - 1 and w = 1 + e/(E_0 eta^2):
//   compressed or cold (eta >= 1, or e <= E_iv):
//     p_c = (a + b/w) rho e + A mu + B mu^2
//   expanded and hot (eta < 1 and e >= E_cv):
//     p_e = a rho e + [b rho e / w + A mu exp(-beta nu)] exp(-alpha nu^2)
//   hybrid (eta < 1 and E_iv < e < E_cv), linear in e between the two:
//     p = ((e - E_iv) p_e + (E_cv - e) p_c) / (E_cv - E_iv)
// and then p = max(p, p_min). The sound speed is the isentropic c^2 = dp/drho|_s =
// (dp/drho)_e + (p/rho^2) (dp/de)_rho of the law before the floor p_min, from the analytic
// derivatives of each branch (in the hybrid region the exact derivatives of the interpolation:
// the branch derivatives interpolated with the same weights, plus (p_e - p_c)/(E_cv - E_iv) in
// (dp/de)_rho), floored at c_min = 0.01 sqrt(A/rho_0) so that it stays positive and finite in
// tension and at vanishing density. A negative e (a transient of the integration) is evaluated as 0.
//
// Scene (`materials.N.eos`), in the scene's units (pressures in the solver's pressure unit,
// mass/(length^(d-2) time^2) in d dimensions; specific energies length^2/time^2):
//   type: tillotson
//   rho_0  reference density (> 0): this key, else materials.N.rest_density, else the preset's;
//          when both this and rest_density are given they must agree
//   a, b   dimensionless (>= 0);  A, B  pressures (A > 0, B >= 0);
//   E_0    specific energy (> 0); E_iv, E_cv  specific energies of incipient and complete
//          vaporisation (0 <= E_iv < E_cv);  alpha, beta  dimensionless (>= 0)
//   p_min  the floor of the pressure (default 0: no tension, the usual choice for a fluid without
//          strength; a negative value admits tension down to it, -1e300 any)
//   material: basalt | ice   optional preset of rho_0, a, b, A, B, E_0, E_iv, E_cv, alpha, beta
//          from Benz & Asphaug 1999, Table II, in SI units (kg/m^3, Pa, J/kg): a scene using a
//          preset must use units {length: m, mass: kg, time: s}; any key given beside it
//          overrides the preset's value. Without a preset every parameter is required. Granite,
//          iron and water are left out: the values quoted for them (Melosh 1989 Table AII.3,
//          Benz et al. 1986/1987) differ between the codes that cite them; give their keys.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sph/eos/Eos.hpp"

namespace sph {
namespace {

struct TillotsonParameters {
  double rho0, a, b, A, B, E0, Eiv, Ecv, alpha, beta;
};

/// Benz & Asphaug 1999, Icarus 142:5, Table II, converted from cgs (g/cm^3, erg/cm^3, erg/g) to
/// SI (kg/m^3, Pa, J/kg): 1 g/cm^3 = 1000 kg/m^3, 1 erg/cm^3 = 0.1 Pa, 1 erg/g = 1e-4 J/kg.
struct TillotsonPreset {
  const char* name;
  TillotsonParameters parameters;
};
const TillotsonPreset kPresets[] = {
    // basalt: rho_0 2.7 g/cm^3, A = B = 2.67e11 erg/cm^3, E_0 4.87e12, E_iv 4.72e10, E_cv 1.82e11 erg/g
    {"basalt", {2700.0, 0.5, 1.5, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 5.0, 5.0}},
    // ice: rho_0 0.917 g/cm^3, A = B = 9.47e10 erg/cm^3, E_0 1.0e11, E_iv 7.73e9, E_cv 3.04e10 erg/g
    {"ice", {917.0, 0.3, 0.1, 9.47e9, 9.47e9, 1.0e7, 7.73e5, 3.04e6, 10.0, 5.0}},
};

/// The fraction of sqrt(A/rho_0) below which the sound speed is not allowed to fall.
constexpr double kSoundSpeedFloorFraction = 1e-2;

std::string numberText(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

/// The pressure of the law before the floor and its partial derivatives at (rho, e).
struct TillotsonState {
  double p, dpdrho, dpde;
};

class TillotsonEos final : public EquationOfStateModel {
 public:
  TillotsonEos(const TillotsonParameters& q, double pMin)
      : q_(q),
        pMin_(pMin),
        c0_(std::sqrt(q.A / q.rho0)),
        cMin2_((kSoundSpeedFloorFraction * c0_) * (kSoundSpeedFloorFraction * c0_)) {}
  std::string name() const override { return "tillotson"; }
  double pressure(double rho, double u) const override { return pressureOf(state(rho, u)); }
  double soundSpeed(double rho, double u) const override { return soundSpeedOf(rho, state(rho, u)); }
  void compute(const double* rho, const double* u, double* p, double* c, std::size_t n) const override {
    for (std::size_t k = 0; k < n; ++k) {
      const TillotsonState s = state(rho[k], u[k]);
      p[k] = pressureOf(s);
      c[k] = soundSpeedOf(rho[k], s);
    }
  }
  bool usesInternalEnergy() const override { return true; }
  /// The e >= 0 at which the law before the floor gives `p` at density rho, by bracketing and
  /// bisection (the law need not be monotonic in e in the hybrid region: the root found is the one
  /// of the first bracket that changes sign). SceneError when no e >= 0 reaches p.
  double internalEnergyOfPressure(double rho, double p) const override {
    const auto residual = [&](double e) { return state(rho, e).p - p; };
    const double r0 = residual(0.0);
    if (r0 == 0.0) return 0.0;
    if (r0 > 0.0) fail(rho, p, "is below the cold pressure " + numberText(r0 + p) + " at that density");
    // Upwards in steps of (E_cv - E_iv)/8 (at least E_cv/64) up to E_cv, so that a root in the
    // hybrid region is not stepped over, then by doubling.
    const double step = std::max((q_.Ecv - q_.Eiv) / 8.0, q_.Ecv / 64.0);
    double lo = 0.0, hi = step;
    for (int n = 0; residual(hi) < 0.0; ++n) {
      lo = hi;
      hi = hi < q_.Ecv ? hi + step : 2.0 * hi;
      if (n > 2000 || !std::isfinite(hi)) fail(rho, p, "is not reached by any internal energy");
    }
    for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (residual(mid) < 0.0 ? lo : hi) = mid;
    }
    return hi;
  }
  double referenceSoundSpeed() const override { return c0_; }

 private:
  [[noreturn]] static void fail(double rho, double p, const std::string& what) {
    throw SceneError("tillotson equation of state: the pressure " + numberText(p) + " at density " + numberText(rho) +
                     " " + what);
  }

  /// p_c and its derivatives (compressed or cold branch).
  TillotsonState compressed(double rho, double e, double eta, double w) const {
    const double mu = eta - 1.0;
    const double thermal = q_.a + q_.b / w;
    const double p = thermal * rho * e + q_.A * mu + q_.B * mu * mu;
    // d(e/w)/de = 1/w - (w - 1)/w^2;  d(rho/w)/drho = 1/w + 2 (w - 1)/w^2 (w - 1 = e/(E_0 eta^2)).
    const double dpde = rho * (thermal - q_.b * (w - 1.0) / (w * w));
    const double dpdrho = thermal * e + 2.0 * q_.b * e * (w - 1.0) / (w * w) + (q_.A + 2.0 * q_.B * mu) / q_.rho0;
    return {p, dpdrho, dpde};
  }

  /// p_e and its derivatives (expanded and hot branch).
  TillotsonState expanded(double rho, double e, double eta, double w) const {
    const double mu = eta - 1.0;
    const double nu = 1.0 / eta - 1.0;
    const double expBeta = std::exp(-q_.beta * nu);
    const double expAlpha = std::exp(-q_.alpha * nu * nu);
    const double g = q_.b * rho * e / w + q_.A * mu * expBeta;
    const double p = q_.a * rho * e + g * expAlpha;
    const double dpde = q_.a * rho + expAlpha * q_.b * rho * (1.0 / w - (w - 1.0) / (w * w));
    // dnu/drho = -1/(rho eta).
    const double dgdrho = q_.b * e / w + 2.0 * q_.b * e * (w - 1.0) / (w * w) +
                          q_.A * expBeta * (1.0 / q_.rho0 + q_.beta * mu / (rho * eta));
    const double dpdrho = q_.a * e + expAlpha * (dgdrho + g * 2.0 * q_.alpha * nu / (rho * eta));
    return {p, dpdrho, dpde};
  }

  TillotsonState state(double rho, double u) const {
    const double e = std::max(u, 0.0);
    const double eta = rho / q_.rho0;
    const double w = 1.0 + e / (q_.E0 * eta * eta);
    if (eta >= 1.0 || e <= q_.Eiv) return compressed(rho, e, eta, w);
    if (e >= q_.Ecv) return expanded(rho, e, eta, w);
    const TillotsonState c = compressed(rho, e, eta, w);
    const TillotsonState x = expanded(rho, e, eta, w);
    const double span = q_.Ecv - q_.Eiv;
    const double toHot = e - q_.Eiv, toCold = q_.Ecv - e;
    return {(toHot * x.p + toCold * c.p) / span, (toHot * x.dpdrho + toCold * c.dpdrho) / span,
            (toHot * x.dpde + toCold * c.dpde + x.p - c.p) / span};
  }

  double pressureOf(const TillotsonState& s) const { return std::max(s.p, pMin_); }
  double soundSpeedOf(double rho, const TillotsonState& s) const {
    double c2 = s.dpdrho + s.p / (rho * rho) * s.dpde;
    if (!(c2 > cMin2_)) c2 = cMin2_;  // also catches NaN
    return std::sqrt(c2);
  }

  TillotsonParameters q_;
  double pMin_;
  double c0_;     ///< sqrt(A/rho_0)
  double cMin2_;  ///< (0.01 c0)^2
};

}  // namespace

EquationOfStateModelPtr makeTillotsonEos(const ParamNode& eos, const EosContext& context) {
  const TillotsonPreset* preset = nullptr;
  if (eos.has("material")) {
    std::vector<std::string> names;
    for (const auto& p : kPresets) names.emplace_back(p.name);
    const std::string name = eos.choice("material", names);
    for (const auto& p : kPresets)
      if (name == p.name) preset = &p;
  }
  // A parameter: required without a preset, the preset's value as default with one.
  const auto value = [&](const char* key, double presetValue) {
    return preset ? eos.get<double>(key, presetValue) : eos.get<double>(key);
  };
  const auto nonNegative = [&](const char* key, double presetValue) {
    const double v = value(key, presetValue);
    if (!(v >= 0.0) || !std::isfinite(v)) eos.fail(key, "must be a finite number >= 0, got " + numberText(v));
    return v;
  };
  const auto positive = [&](const char* key, double presetValue) {
    const double v = value(key, presetValue);
    if (!(v > 0.0) || !std::isfinite(v)) eos.fail(key, "must be a finite positive number, got " + numberText(v));
    return v;
  };

  TillotsonParameters q{};
  const TillotsonParameters none{};
  const TillotsonParameters& d = preset ? preset->parameters : none;
  const double rest = context.restDensity;
  const auto differs = [](double x, double y) {
    return std::fabs(x - y) > 1e-9 * std::max(std::fabs(x), std::fabs(y));
  };
  if (eos.has("rho_0")) {
    q.rho0 = eos.positive("rho_0");
    if (rest > 0 && differs(q.rho0, rest))
      eos.fail("rho_0", "is " + numberText(q.rho0) + " but materials.N.rest_density is " + numberText(rest) +
                            ": give one of them, or equal values");
  } else if (preset) {
    q.rho0 = d.rho0;
    if (rest > 0 && differs(q.rho0, rest))
      context.material.fail("rest_density", "is " + numberText(rest) + " but the tillotson preset '" +
                                                std::string(preset->name) + "' has rho_0 = " + numberText(d.rho0) +
                                                " kg/m^3; set eos.rho_0 to use another reference density");
  } else if (rest > 0) {
    q.rho0 = rest;
  } else {
    eos.fail("rho_0", "is required for the tillotson equation of state (or materials.N.rest_density)");
  }
  q.a = nonNegative("a", d.a);
  q.b = nonNegative("b", d.b);
  q.A = positive("A", d.A);
  q.B = nonNegative("B", d.B);
  q.E0 = positive("E_0", d.E0);
  q.Eiv = nonNegative("E_iv", d.Eiv);
  q.Ecv = positive("E_cv", d.Ecv);
  if (!(q.Ecv > q.Eiv)) eos.fail("E_cv", "must exceed E_iv (" + numberText(q.Eiv) + "), got " + numberText(q.Ecv));
  q.alpha = nonNegative("alpha", d.alpha);
  q.beta = nonNegative("beta", d.beta);
  const double pMin = eos.get<double>("p_min", 0.0);  // any finite number (get refuses NaN and inf)
  return std::make_shared<TillotsonEos>(q, pMin);
}

}  // namespace sph
