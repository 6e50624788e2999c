// Unit tests of the equations of state (src/eos/): each model against its formula written out here,
// the inverse of the barotropic models, the registry's names, and the refusal of unknown names and
// bad parameters with messages naming the key. The Tillotson model also against finite differences
// of its own pressure (the isentropic sound speed), its continuity across the hybrid region, and a
// short 1D scene run with it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "sph/Simulation.hpp"
#include "sph/eos/Eos.hpp"

using namespace sph;

namespace {

/// The model that the section `yaml` (materials.N.eos) gives a material of rest density rho0.
EquationOfStateModelPtr eosOf(const std::string& yaml, double rho0) {
  ParamTree tree = ParamTree::fromString(yaml);
  const ParamNode root = tree.root();
  return makeEquationOfState(root, EosContext{root, rho0});
}

/// The SceneError message of building `yaml` ("" when none is raised).
std::string errorOf(const std::string& yaml, double rho0) {
  try {
    eosOf(yaml, rho0);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

const double kDensities[] = {0.125, 0.9, 1.0, 997.0, 1000.0, 1003.5, 1500.0};
const double kEnergies[] = {0.0, 1e-3, 2.5, 1e4};

}  // namespace

TEST(EosRegistry, ListsTheThreeModels) {  // the name of the checklist in docs/ARCHITECTURE.md; four since tillotson
  EXPECT_EQ(equationOfStateNames(), (std::vector<std::string>{"ideal_gas", "morris", "tait", "tillotson"}));
  for (const auto& name : equationOfStateNames()) {
    const std::string yaml =
        name == "tillotson" ? "{type: tillotson, material: basalt}" : "{type: " + name + ", sound_speed: 2.0}";
    const auto eos = eosOf(yaml, name == "tillotson" ? 0.0 : 1000.0);
    EXPECT_EQ(eos->name(), name);
  }
}

TEST(EosRegistry, RefusesAnUnknownTypeWithTheKnownNames) {
  const std::string msg = errorOf("{type: stiffened_gas, gamma: 4.4}", 1000.0);
  EXPECT_NE(msg.find("type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must be one of ideal_gas, morris, tait, tillotson; got 'stiffened_gas'"), std::string::npos)
      << msg;
}

TEST(EosRegistry, RefusesBadParameters) {
  EXPECT_NE(errorOf("{type: ideal_gas, gamma: 1.0}", 0.0).find("must exceed 1 for an ideal gas"), std::string::npos);
  EXPECT_NE(errorOf("{type: morris}", 1000.0).find("sound_speed"), std::string::npos);
  EXPECT_NE(errorOf("{type: tait, sound_speed: -1}", 1000.0).find("sound_speed"), std::string::npos);
  EXPECT_NE(errorOf("{type: tait, sound_speed: 10}", 0.0).find("must be positive for the Tait equation of state"),
            std::string::npos);
}

TEST(IdealGasEos, PressureAndSoundSpeedFollowTheIdealGasLaw) {
  const double gamma = 5.0 / 3.0;
  const auto eos = eosOf("{type: ideal_gas, gamma: 1.6666666666666667}", 0.0);
  EXPECT_TRUE(eos->usesInternalEnergy());
  EXPECT_FALSE(eos->barotropic());
  EXPECT_EQ(eos->referenceSoundSpeed(), 0.0);
  EXPECT_DOUBLE_EQ(eos->gamma(), gamma);
  for (double rho : kDensities)
    for (double e : kEnergies) {
      const double p = (gamma - 1.0) * rho * e;  // seed Eq. S.1
      EXPECT_NEAR(eos->pressure(rho, e), p, 1e-14 * p);
      EXPECT_NEAR(eos->soundSpeed(rho, e), std::sqrt(gamma * p / rho), 1e-14 * std::sqrt(gamma * p / rho));
      EXPECT_NEAR(eos->internalEnergyOfPressure(rho, p), e, 1e-14 * e);
    }
  EXPECT_THROW(eos->densityOfPressure(1.0), std::logic_error);
  EXPECT_DOUBLE_EQ(eosOf("{type: ideal_gas}", 0.0)->gamma(), 1.4);  // the default
}

TEST(MorrisEos, PressureIsLinearInDensityAndTheInverseRecoversIt) {
  const double c = 12.5;
  const auto eos = eosOf("{type: morris, sound_speed: 12.5}", 1000.0);
  EXPECT_FALSE(eos->usesInternalEnergy());
  EXPECT_EQ(eos->referenceSoundSpeed(), c);
  EXPECT_EQ(eos->gamma(), 0.0);
  for (double rho : kDensities) {
    EXPECT_NEAR(eos->pressure(rho, 3.0), c * c * rho, 1e-14 * c * c * rho);  // Morris et al. 1997
    EXPECT_EQ(eos->soundSpeed(rho, 3.0), c);
    EXPECT_NEAR(eos->densityOfPressure(eos->pressure(rho, 0.0)), rho, 1e-12 * rho);
  }
  EXPECT_NEAR(eos->densityOfPressure(-5.0), 1e-6 * 1000.0, 1e-20);  // kept positive
  EXPECT_THROW(eos->internalEnergyOfPressure(1.0, 1.0), std::logic_error);
}

TEST(TaitEos, PressureAndSoundSpeedFollowTheTaitLawAndTheInverseRecoversIt) {
  const double c = 20.0, rho0 = 1000.0;
  for (double gamma : {7.0, 1.0, 3.5}) {
    const auto eos = eosOf("{type: tait, sound_speed: 20, gamma: " + std::to_string(gamma) + "}", rho0);
    EXPECT_FALSE(eos->usesInternalEnergy());
    EXPECT_EQ(eos->referenceSoundSpeed(), c);
    EXPECT_EQ(eos->gamma(), gamma);
    const double b = rho0 * c * c / gamma;  // Monaghan 1994
    for (double rho : kDensities) {
      const double p = b * (std::pow(rho / rho0, gamma) - 1.0);
      EXPECT_NEAR(eos->pressure(rho, 0.0), p, 1e-12 * (std::fabs(p) + b));
      const double cs = c * std::pow(rho / rho0, 0.5 * (gamma - 1.0));  // c^2 = dp/drho
      EXPECT_NEAR(eos->soundSpeed(rho, 0.0), cs, 1e-14 * cs);
      if (rho > 1e-3 * rho0) {
        EXPECT_NEAR(eos->densityOfPressure(eos->pressure(rho, 0.0)), rho, 1e-12 * rho) << "rho = " << rho;
      }
    }
    EXPECT_GT(eos->densityOfPressure(-2.0 * b), 0.0);  // below -B: kept positive
  }
  EXPECT_EQ(eosOf("{type: tait, sound_speed: 20}", rho0)->gamma(), 7.0);  // the default
}

TEST(EosModels, TheArrayFormGivesTheValuesOfThePointForm) {
  for (const std::string yaml :
       {"{type: ideal_gas, gamma: 1.4}", "{type: morris, sound_speed: 3}", "{type: tait, sound_speed: 3, gamma: 7}",
        "{type: tillotson, a: 0.5, b: 1.5, A: 2.0e4, B: 1.0e4, E_0: 10, E_iv: 1, E_cv: 5, alpha: 5, beta: 5}"}) {
    const auto eos = eosOf(yaml, 1000.0);
    std::vector<double> rho, u;
    for (double r : kDensities)
      for (double e : kEnergies) {
        rho.push_back(r);
        u.push_back(e);
      }
    std::vector<double> p(rho.size()), c(rho.size());
    eos->compute(rho.data(), u.data(), p.data(), c.data(), rho.size());
    for (std::size_t k = 0; k < rho.size(); ++k) {
      EXPECT_EQ(p[k], eos->pressure(rho[k], u[k])) << yaml;  // bit for bit
      EXPECT_EQ(c[k], eos->soundSpeed(rho[k], u[k])) << yaml;
    }
  }
}

// ------------------------------------------------------------------ Tillotson

namespace {

/// Tillotson parameters as the test writes them out (SI), independent of the model's preset table.
struct Till {
  double rho0, a, b, A, B, E0, Eiv, Ecv, alpha, beta;
  /// The eos section giving every parameter explicitly, with the pressure floor `pMin`.
  std::string yaml(const std::string& pMin = "-1e300") const {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{type: tillotson, rho_0: %.17g, a: %.17g, b: %.17g, A: %.17g, B: %.17g, E_0: %.17g, E_iv: %.17g, "
                  "E_cv: %.17g, alpha: %.17g, beta: %.17g, p_min: %s}",
                  rho0, a, b, A, B, E0, Eiv, Ecv, alpha, beta, pMin.c_str());
    return buf;
  }
  /// Compressed or cold branch (Melosh 1989; Benz & Asphaug 1999 eq. 9).
  double compressed(double rho, double e) const {
    const double eta = rho / rho0, mu = eta - 1.0;
    return (a + b / (e / (E0 * eta * eta) + 1.0)) * rho * e + A * mu + B * mu * mu;
  }
  /// Expanded and hot branch (Benz & Asphaug 1999 eq. 10).
  double expanded(double rho, double e) const {
    const double eta = rho / rho0, mu = eta - 1.0, nu = rho0 / rho - 1.0;
    return a * rho * e +
           (b * rho * e / (e / (E0 * eta * eta) + 1.0) + A * mu * std::exp(-beta * nu)) * std::exp(-alpha * nu * nu);
  }
};

// Benz & Asphaug 1999, Icarus 142:5, Table II, in the table's cgs units converted here to SI
// (g/cm^3 x 1000, erg/cm^3 x 0.1, erg/g x 1e-4).
//                 rho_0    a    b    A              B              E_0
//                 E_iv            E_cv            alpha beta
const Till kBasalt{2.7e3,          0.5, 1.5, 2.67e11 * 0.1, 2.67e11 * 0.1, 4.87e12 * 1e-4, 4.72e10 * 1e-4,
                   1.82e11 * 1e-4, 5.0, 5.0};
const Till kIce{0.917e3,        0.3,  0.1, 9.47e10 * 0.1, 9.47e10 * 0.1, 1.0e11 * 1e-4, 7.73e9 * 1e-4,
                3.04e10 * 1e-4, 10.0, 5.0};
// A made-up material whose E_0 is of the order of its vaporisation energies, so that every term of
// the derivatives (w - 1 = e/(E_0 eta^2) not small, alpha and beta terms) weighs in.
const Till kStiff{1000.0, 0.4, 1.2, 5.0e9, 2.0e9, 2.0e6, 1.0e6, 4.0e6, 3.0, 2.0};

/// The (eta, e) states of the test, each strictly inside one branch of `m`.
struct BranchState {
  const char* branch;
  double eta, e;
};
std::vector<BranchState> branchStates(const Till& m) {
  const double mid = 0.5 * (m.Eiv + m.Ecv);
  return {{"compressed", 1.2, 0.5 * m.Eiv},
          {"compressed", 1.5, 3.0 * m.Ecv},
          {"compressed", 1.02, 0.3 * m.Ecv},
          {"cold expanded", 0.95, 0.5 * m.Eiv},
          {"cold expanded", 0.99, 0.9 * m.Eiv},
          {"expanded", 0.5, 2.0 * m.Ecv},
          {"expanded", 0.8, 1.5 * m.Ecv},
          {"expanded", 0.95, 4.0 * m.Ecv},
          {"hybrid", 0.7, mid},
          {"hybrid", 0.9, m.Eiv + 0.2 * (m.Ecv - m.Eiv)},
          {"hybrid", 0.97, m.Eiv + 0.9 * (m.Ecv - m.Eiv)}};
}

/// The model built from `yaml` and the checkAllUsed() message of its tree ("" when all keys were used),
/// or the SceneError message of building it.
std::string tillotsonError(const std::string& yaml, double rho0 = 0.0) {
  try {
    ParamTree tree = ParamTree::fromString(yaml);
    const ParamNode root = tree.root();
    makeEquationOfState(root, EosContext{root, rho0});
    tree.checkAllUsed();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TillotsonEos, IsANonBarotropicModelWithTheReferenceSoundSpeedOfA) {
  for (const Till& m : {kBasalt, kIce, kStiff}) {
    const auto eos = eosOf(m.yaml("0"), 0.0);
    EXPECT_EQ(eos->name(), "tillotson");
    EXPECT_TRUE(eos->usesInternalEnergy());
    EXPECT_FALSE(eos->barotropic());  // the wall-pressure extrapolation refuses it, as the ideal gas
    EXPECT_NEAR(eos->referenceSoundSpeed(), std::sqrt(m.A / m.rho0), 1e-14 * std::sqrt(m.A / m.rho0));
    EXPECT_EQ(eos->gamma(), 0.0);
    EXPECT_THROW(eos->densityOfPressure(1.0), std::logic_error);
  }
}

TEST(TillotsonEos, PressureVanishesAtTheReferenceDensityWithoutEnergy) {
  for (const Till& m : {kBasalt, kIce, kStiff}) {
    EXPECT_EQ(eosOf(m.yaml(), 0.0)->pressure(m.rho0, 0.0), 0.0);
    EXPECT_EQ(eosOf(m.yaml("0"), 0.0)->pressure(m.rho0, 0.0), 0.0);
  }
  EXPECT_EQ(eosOf("{type: tillotson, material: ice}", 0.0)->pressure(917.0, 0.0), 0.0);
}

TEST(TillotsonEos, EachBranchFollowsItsFormula) {
  for (const Till& m : {kBasalt, kIce, kStiff}) {
    const auto eos = eosOf(m.yaml(), 0.0);  // no floor: the law itself
    for (double eta : {1.0, 1.05, 1.3, 2.0, 4.0})
      for (double e : {0.0, 0.3 * m.Eiv, m.Eiv, m.Ecv, 10.0 * m.Ecv, 1e3 * m.Ecv}) {
        const double rho = eta * m.rho0, p = m.compressed(rho, e);
        EXPECT_NEAR(eos->pressure(rho, e), p, 1e-13 * (std::fabs(p) + m.A)) << "eta " << eta << ", e " << e;
      }
    for (double eta : {0.3, 0.8, 0.99})
      for (double e : {0.0, 0.5 * m.Eiv, m.Eiv}) {  // cold expanded: still the compressed formula
        const double rho = eta * m.rho0, p = m.compressed(rho, e);
        EXPECT_NEAR(eos->pressure(rho, e), p, 1e-13 * (std::fabs(p) + m.A)) << "eta " << eta << ", e " << e;
      }
    for (double eta : {0.01, 0.3, 0.8, 0.99})
      for (double e : {m.Ecv, 2.0 * m.Ecv, 100.0 * m.Ecv}) {
        const double rho = eta * m.rho0, p = m.expanded(rho, e);
        EXPECT_NEAR(eos->pressure(rho, e), p, 1e-13 * (std::fabs(p) + m.A)) << "eta " << eta << ", e " << e;
      }
    for (double eta : {0.3, 0.8, 0.99})
      for (double f : {0.1, 0.5, 0.75}) {
        const double rho = eta * m.rho0, e = m.Eiv + f * (m.Ecv - m.Eiv);
        const double p = ((e - m.Eiv) * m.expanded(rho, e) + (m.Ecv - e) * m.compressed(rho, e)) / (m.Ecv - m.Eiv);
        EXPECT_NEAR(eos->pressure(rho, e), p, 1e-13 * (std::fabs(p) + m.A)) << "eta " << eta << ", e " << e;
      }
  }
}

TEST(TillotsonEos, PressureIsContinuousAcrossTheHybridRegion) {
  for (const Till& m : {kBasalt, kIce, kStiff}) {
    const auto eos = eosOf(m.yaml(), 0.0);
    for (double eta : {0.5, 0.8, 0.95, 0.999}) {
      const double rho = eta * m.rho0;
      for (double edge : {m.Eiv, m.Ecv}) {
        const double below = eos->pressure(rho, std::nextafter(edge, 0.0));
        const double at = eos->pressure(rho, edge);
        const double above = eos->pressure(rho, std::nextafter(edge, 2.0 * edge));
        const double scale = std::max({std::fabs(below), std::fabs(at), std::fabs(above)});
        EXPECT_GT(scale, 1e-3 * m.A) << "eta " << eta;  // a state where relative errors mean something
        EXPECT_NEAR(below, above, 1e-12 * scale) << "eta " << eta << ", e " << edge;
        EXPECT_NEAR(at, above, 1e-12 * scale) << "eta " << eta << ", e " << edge;
      }
    }
    // and across eta = 1 above E_cv (p_e = p_c there) and inside the hybrid region
    for (double e : {0.5 * (m.Eiv + m.Ecv), 2.0 * m.Ecv}) {
      const double below = eos->pressure(std::nextafter(m.rho0, 0.0), e), above = eos->pressure(m.rho0, e);
      EXPECT_NEAR(below, above, 1e-12 * std::fabs(above)) << "e " << e;
    }
  }
}

TEST(TillotsonEos, SoundSpeedIsTheIsentropicDerivativeOfThePressure) {
  // c^2 = dp/drho at constant entropy, de = (p/rho^2) drho: a central difference along that line.
  std::map<std::string, int> compared;
  for (const Till& m : {kBasalt, kIce, kStiff}) {
    const auto eos = eosOf(m.yaml(), 0.0);
    const double floor2 = 1e-4 * m.A / m.rho0;
    for (const BranchState& s : branchStates(m)) {
      const double rho = s.eta * m.rho0, p = eos->pressure(rho, s.e);
      const double h = 1e-6 * rho, de = p / (rho * rho) * h;
      const double c2 = (eos->pressure(rho + h, s.e + de) - eos->pressure(rho - h, s.e - de)) / (2.0 * h);
      const double c = eos->soundSpeed(rho, s.e);
      if (c2 > 2.0 * floor2) {
        EXPECT_NEAR(c, std::sqrt(c2), 1e-6 * std::sqrt(c2)) << s.branch << " eta " << s.eta << ", e " << s.e;
        ++compared[s.branch];
      } else {  // the law's c^2 is below the floor (ice at eta 0.8, e = 1.5 E_cv: c^2 < 0): the floor
        ASSERT_LT(c2, 0.5 * floor2) << s.branch << " eta " << s.eta << ", e " << s.e;
        EXPECT_NEAR(c, std::sqrt(floor2), 1e-14 * std::sqrt(floor2)) << s.branch << " eta " << s.eta;
      }
    }
  }
  for (const char* branch : {"compressed", "cold expanded", "expanded", "hybrid"})
    EXPECT_GE(compared[branch], 6) << branch;  // every branch checked in several states
}

TEST(TillotsonEos, SoundSpeedStaysPositiveAndFiniteAndThePressureKeepsItsFloor) {
  const Till& m = kBasalt;
  const double cMin = 0.01 * std::sqrt(m.A / m.rho0);
  const auto noTension = eosOf(m.yaml("0"), 0.0);  // the default floor
  const auto tension = eosOf(m.yaml("-1.0e8"), 0.0);
  for (double eta : {1e-6, 1e-3, 0.1, 0.5, 0.9, 1.0, 3.0})
    for (double e : {-1.0, 0.0, 1.0, m.Eiv, m.Ecv, 1e3 * m.Ecv}) {
      const double rho = eta * m.rho0;
      for (const auto& eos : {noTension, tension}) {
        const double c = eos->soundSpeed(rho, e);
        EXPECT_TRUE(std::isfinite(c)) << "eta " << eta << ", e " << e;
        EXPECT_GE(c, cMin * (1.0 - 1e-15)) << "eta " << eta << ", e " << e;
      }
      const double raw = e <= m.Eiv || eta >= 1.0 ? m.compressed(rho, std::max(e, 0.0)) : noTension->pressure(rho, e);
      EXPECT_GE(noTension->pressure(rho, e), 0.0);
      EXPECT_GE(tension->pressure(rho, e), -1.0e8);
      if (e <= m.Eiv) {
        EXPECT_NEAR(noTension->pressure(rho, e), std::max(raw, 0.0), 1e-13 * (std::fabs(raw) + m.A));
        EXPECT_NEAR(tension->pressure(rho, e), std::max(raw, -1.0e8), 1e-13 * (std::fabs(raw) + m.A));
      }
    }
  EXPECT_EQ(noTension->soundSpeed(0.3 * m.rho0, 0.0), cMin);  // deep tension: c^2 < 0 before the floor
  EXPECT_EQ(noTension->pressure(0.5 * m.rho0, 0.0), 0.0);
  EXPECT_EQ(eosOf("{type: tillotson, material: basalt}", 0.0)->pressure(0.5 * m.rho0, 0.0), 0.0);  // default 0
}

TEST(TillotsonEos, InternalEnergyOfPressureInvertsThePressure) {
  for (const Till& m : {kBasalt, kIce, kStiff}) {
    const auto eos = eosOf(m.yaml("0"), 0.0);
    for (const BranchState& s : branchStates(m)) {
      const double rho = s.eta * m.rho0, p = eos->pressure(rho, s.e);
      if (!(p > 0.0)) continue;
      const double e = eos->internalEnergyOfPressure(rho, p);
      EXPECT_NEAR(eos->pressure(rho, e), p, 1e-12 * p) << s.branch << " eta " << s.eta;
      EXPECT_GE(e, 0.0);
    }
    EXPECT_EQ(eos->internalEnergyOfPressure(m.rho0, 0.0), 0.0);
    // Compressed material has a positive cold pressure: no e >= 0 gives less.
    EXPECT_THROW(eos->internalEnergyOfPressure(1.1 * m.rho0, 0.0), SceneError);
  }
}

TEST(TillotsonEos, PresetsAreBenzAndAsphaugTableII) {
  // The preset against the same parameters written out (from the table's cgs values): every
  // pressure and sound speed bit for bit.
  for (const auto& [name, m] : {std::pair<std::string, Till>{"basalt", kBasalt}, {"ice", kIce}}) {
    const auto preset = eosOf("{type: tillotson, material: " + name + "}", 0.0);
    const auto spelled = eosOf(m.yaml("0"), 0.0);
    for (double eta : {0.3, 0.9, 1.0, 1.4})
      for (double e : {0.0, 0.5 * m.Eiv, 0.5 * (m.Eiv + m.Ecv), 3.0 * m.Ecv}) {
        const double rho = eta * m.rho0;
        EXPECT_DOUBLE_EQ(preset->pressure(rho, e), spelled->pressure(rho, e)) << name << " eta " << eta << ", e " << e;
        EXPECT_DOUBLE_EQ(preset->soundSpeed(rho, e), spelled->soundSpeed(rho, e)) << name;
      }
    // rest_density equal to the preset's rho_0 is accepted; a key beside the preset overrides it.
    EXPECT_EQ(tillotsonError("{type: tillotson, material: " + name + "}", m.rho0), "");
    const auto softer = eosOf("{type: tillotson, material: " + name + ", A: 1.0e9}", 0.0);
    EXPECT_NEAR(softer->referenceSoundSpeed(), std::sqrt(1.0e9 / m.rho0), 1e-12 * std::sqrt(1.0e9 / m.rho0));
  }
  // Without rho_0 the material's rest_density is the reference density.
  const auto fromRest = eosOf(
      "{type: tillotson, a: 0.5, b: 1.5, A: 4.0e10, B: 1.0e10, E_0: 1.0e8, E_iv: 1.0e6, "
      "E_cv: 1.0e7, alpha: 5, beta: 5}",
      4000.0);
  EXPECT_NEAR(fromRest->referenceSoundSpeed(), std::sqrt(1.0e7), 1e-9);
  EXPECT_EQ(fromRest->pressure(4000.0, 0.0), 0.0);
}

TEST(TillotsonEos, RefusesBadParametersAndUnknownKeysNamingTheKey) {
  const std::string full =
      "type: tillotson, a: 0.5, b: 1.5, A: 2.67e10, B: 2.67e10, E_0: 4.87e8, E_iv: 4.72e6, "
      "E_cv: 1.82e7, alpha: 5, beta: 5";
  EXPECT_EQ(tillotsonError("{" + full + ", rho_0: 2700}"), "");
  EXPECT_EQ(tillotsonError("{" + full + "}", 2700.0), "");  // rho_0 from rest_density
  const auto refused = [&](const std::string& yaml, double rho0, const std::string& key, const std::string& what) {
    const std::string msg = tillotsonError(yaml, rho0);
    EXPECT_NE(msg.find(key), std::string::npos) << yaml << "\n" << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << yaml << "\n" << msg;
  };
  refused("{" + full + "}", 0.0, "rho_0", "is required");
  refused("{" + full + ", rho_0: -3}", 0.0, "rho_0", "must be positive");
  refused("{" + full + ", rho_0: 2000}", 2700.0, "rho_0", "rest_density is 2700");
  refused("{type: tillotson, material: basalt}", 1000.0, "rest_density", "preset 'basalt' has rho_0 = 2700");
  for (const char* key : {"a", "b", "B", "E_iv", "alpha", "beta"}) {
    std::string yaml = "{" + full + ", rho_0: 2700}";
    const std::string from = std::string(", ") + key + ": ";
    const std::size_t at = yaml.find(from) + from.size();
    yaml.insert(at, "-");  // a negative value
    refused(yaml, 0.0, std::string("'") + key + "'", "must be a finite number >= 0");
  }
  for (const char* key : {"A", "E_0", "E_cv"}) {
    std::string yaml = "{" + full + ", rho_0: 2700}";
    const std::string from = std::string(", ") + key + ": ";
    yaml.insert(yaml.find(from) + from.size(), "-");
    refused(yaml, 0.0, std::string("'") + key + "'", "must be a finite positive number");
  }
  refused("{type: tillotson, material: basalt, E_cv: 1.0e6}", 0.0, "E_cv", "must exceed E_iv");
  refused("{type: tillotson, material: granite}", 0.0, "material", "must be one of basalt, ice; got 'granite'");
  refused("{type: tillotson, rho_0: 2700, a: 0.5}", 0.0, "'b'", "missing");  // no preset: all required
  refused("{type: tillotson, material: basalt, p_min: .nan}", 0.0, "p_min", "must be a finite number");
  // An unknown key (a typo of E_0) is refused by name, the known ones are not listed as unknown.
  const std::string typo = tillotsonError("{type: tillotson, material: basalt, E0: 1.0e8}");
  EXPECT_NE(typo.find("E0"), std::string::npos) << typo;
  EXPECT_EQ(typo.find("alpha"), std::string::npos) << typo;
}

TEST(TillotsonEos, A1DSceneRunsWithIt) {
  // The Sod tube of cases/sod_gaussian.yaml with basalt: compressed rock (eta 1.1, 5 GPa) against
  // rock at rest density and 0.1 GPa; a few steps at a time step within the sound-speed limit.
  ParamTree tree = ParamTree::fromString(R"(
scene: tillotson_tube
dimension: 1
units: {length: m, mass: kg, time: s}
domain: {min: [-0.6], max: [0.6]}
materials:
  - name: basalt
    rest_density: 2700
    eos: {type: tillotson, material: basalt}
initial_conditions:
  builder: lattices
  lattices:
    - {material: basalt, min: [-0.6], max: [0.0], spacing: 0.005, offset: 0.5, density: 2970, pressure: 5.0e9}
    - {material: basalt, min: [0.0], max: [0.6], spacing: 0.005, offset: 0.5, density: 2700, pressure: 1.0e8}
kernel: gaussian
smoothing_length: {mode: constant, value: 0.015}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0, eta2_factor: 0.01}
  energy_equation: {}
time: {mode: fixed, dt: 5.0e-7, end: 5.0e-6}
output: {directory: output/tillotson_tube, every_time: 5.0e-6}
decomposition: {type: slab, axis: 0}
)",
                                         "tillotson_tube.yaml");
  RunOptions options;
  options.writeOutput = false;
  options.quiet = true;
  Simulation sim(MPI_COMM_WORLD, tree, options);
  const RunSummary summary = sim.run();
  EXPECT_GE(summary.steps, 10);
  EXPECT_FALSE(summary.hasErrors);
  const Particles& p = sim.fluid();
  ASSERT_GT(p.nOwned, 0u);
  ASSERT_EQ(p.u.size(), p.rho.size());  // the model made the state carry e
  double lowest = 1e300, highest = -1e300;
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    ASSERT_TRUE(std::isfinite(p.pressure[i]) && std::isfinite(p.soundSpeed[i]) && std::isfinite(p.u[i])) << i;
    EXPECT_GT(p.soundSpeed[i], 0.0) << i;
    lowest = std::min(lowest, p.pressure[i]);
    highest = std::max(highest, p.pressure[i]);
  }
  EXPECT_GE(lowest, 0.0);      // the default floor
  EXPECT_LT(highest, 2.0e10);  // a shock of a 5 GPa jump, not a blow-up
  EXPECT_GT(highest, 1.0e9);
}
