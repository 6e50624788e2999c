// Unit tests of the equations of state (src/eos/): each model against its formula written out here,
// the inverse of the barotropic models, the registry's names, and the refusal of unknown names and
// bad parameters with messages naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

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

TEST(EosRegistry, ListsTheThreeModels) {
  EXPECT_EQ(equationOfStateNames(), (std::vector<std::string>{"ideal_gas", "morris", "tait"}));
  for (const auto& name : equationOfStateNames()) {
    const auto eos = eosOf("{type: " + name + ", sound_speed: 2.0}", 1000.0);
    EXPECT_EQ(eos->name(), name);
  }
}

TEST(EosRegistry, RefusesAnUnknownTypeWithTheKnownNames) {
  const std::string msg = errorOf("{type: stiffened_gas, gamma: 4.4}", 1000.0);
  EXPECT_NE(msg.find("type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must be one of ideal_gas, morris, tait; got 'stiffened_gas'"), std::string::npos) << msg;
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
  for (const std::string yaml : {"{type: ideal_gas, gamma: 1.4}", "{type: morris, sound_speed: 3}",
                                 "{type: tait, sound_speed: 3, gamma: 7}"}) {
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
