// Tests of the exact Riemann solver (Toro 2009, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", ch. 4: star states of his tests 1-5) and of the volume-weighted L1 error function.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sph/analysis/ExactRiemann.hpp"

using sph::ExactRiemannSolver;
using sph::GasState;

namespace {

constexpr double kGamma = 1.4;

struct StarCase {
  const char* name;
  GasState left, right;
  double pStar, uStar, rhoStarL, rhoStarR;  // as published
  double tolP, tolU, tolRho;                // half a unit in the last published digit
};

// Toro (2009), Table 4.1 (data) and Table 4.3 (exact star solution), gamma = 1.4.
const StarCase kToro[] = {
    {"Toro1_Sod", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557, 5e-6, 5e-6, 5e-6},
    {"Toro2_123", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.00000, 0.02185, 0.02185, 5e-6, 5e-6, 5e-6},
    {"Toro3_blastL", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924, 5e-4, 5e-5, 5e-6},
    {"Toro4_blastR", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633, 5.99242, 0.57511, 5e-5, 5e-6, 5e-6},
};

void expectStar(const StarCase& c, const ExactRiemannSolver& s) {
  SCOPED_TRACE(c.name);
  EXPECT_NEAR(s.pStar(), c.pStar, c.tolP);
  EXPECT_NEAR(s.uStar(), c.uStar, c.tolU);
  EXPECT_NEAR(s.rhoStarLeft(), c.rhoStarL, c.tolRho);
  EXPECT_NEAR(s.rhoStarRight(), c.rhoStarR, c.tolRho);
}

// The project's Sod problem.
const GasState kSodL{1.0, 0.0, 1.0}, kSodR{0.25, 0.0, 0.1795};

using Cons = std::array<double, 3>;  // mass, momentum, total energy densities
Cons conserved(const GasState& w, double g) { return {w.rho, w.rho * w.u, w.p / (g - 1.0) + 0.5 * w.rho * w.u * w.u}; }
Cons flux(const GasState& w, double g) {
  const Cons q = conserved(w, g);
  return {w.rho * w.u, w.rho * w.u * w.u + w.p, w.u * (q[2] + w.p)};
}

// Integral of the conserved variables of the sampled solution over [a, b] at time t: composite
// 5-point Gauss-Legendre on each interval between waves, where the solution is smooth (constant
// or a rarefaction fan); no node falls on a discontinuity.
Cons integrate(const ExactRiemannSolver& s, double a, double b, double t) {
  const auto w = s.waves(t);
  const std::vector<double> cuts{a, w.leftHead, w.leftTail, w.contact, w.rightTail, w.rightHead, b};
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};
  Cons total{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const int nSub = 64;
    const double h = (cuts[k + 1] - cuts[k]) / nSub;
    for (int j = 0; j < nSub && h > 0.0; ++j) {
      const double mid = cuts[k] + (j + 0.5) * h;
      for (int q = 0; q < 5; ++q) {
        const auto r = s.sample(mid + 0.5 * h * xg[q], t);
        const Cons c = conserved({r.rho, r.u, r.p}, s.gamma());
        for (int m = 0; m < 3; ++m) total[m] += 0.5 * h * wg[q] * c[m];
      }
    }
  }
  return total;
}

}  // namespace

TEST(ExactRiemann, ToroTests1to4StarStates) {
  for (const auto& c : kToro) expectStar(c, ExactRiemannSolver(c.left, c.right, kGamma, 0.0));
}

// Toro's test 5 is the collision of the shocks of tests 3 and 4: its data are their right and left
// star states. Table 4.3 was computed from the unrounded star states (fed from Table 4.1's
// rounded data, 5.99924 | 19.5975 | 460.894 ..., p* = 1691.647 and u* = 8.68977, which differ from
// the table in the last digit), so feed it the unrounded states this solver gives for tests 3, 4.
TEST(ExactRiemann, ToroTest5FromTests3And4) {
  const ExactRiemannSolver t3(kToro[2].left, kToro[2].right, kGamma, 0.0);
  const ExactRiemannSolver t4(kToro[3].left, kToro[3].right, kGamma, 0.0);
  const GasState left{t3.rhoStarRight(), t3.uStar(), t3.pStar()};
  const GasState right{t4.rhoStarLeft(), t4.uStar(), t4.pStar()};
  const StarCase c{"Toro5", left, right, 1691.64, 8.68975, 14.2823, 31.0426, 5e-3, 5e-6, 5e-5};
  expectStar(c, ExactRiemannSolver(left, right, kGamma, 0.0));
}

TEST(ExactRiemann, ProjectSodStarStateAndWaves) {
  const ExactRiemannSolver s(kSodL, kSodR, kGamma, 0.0);
  EXPECT_NEAR(s.pStar(), 0.429346, 5e-7);
  EXPECT_NEAR(s.uStar(), 0.673103, 5e-7);
  EXPECT_NEAR(s.rhoStarLeft(), 0.546663, 5e-7);
  EXPECT_NEAR(s.rhoStarRight(), 0.457328, 5e-7);
  const auto w = s.waves(0.2);
  EXPECT_NEAR(w.rightHead, 0.29695, 5e-6);
  EXPECT_DOUBLE_EQ(w.rightHead, w.rightTail);  // a shock
  EXPECT_NEAR(w.contact, 0.13462, 5e-6);
  EXPECT_NEAR(w.leftHead, -0.23664, 5e-6);
  EXPECT_NEAR(w.leftTail, -0.07510, 5e-6);
  // Waves and solution move with x0.
  const ExactRiemannSolver shifted(kSodL, kSodR, kGamma, 0.5);
  const auto w2 = shifted.waves(0.2);
  EXPECT_NEAR(w2.leftHead - 0.5, w.leftHead, 1e-14);
  EXPECT_NEAR(w2.contact - 0.5, w.contact, 1e-14);
  EXPECT_NEAR(w2.rightHead - 0.5, w.rightHead, 1e-14);
  for (double x = -0.35; x < 0.35; x += 0.01) {
    const auto a = s.sample(x, 0.2), b = shifted.sample(x + 0.5, 0.2);
    EXPECT_NEAR(a.rho, b.rho, 1e-12) << "x = " << x;
    EXPECT_NEAR(a.u, b.u, 1e-12) << "x = " << x;
    EXPECT_NEAR(a.p, b.p, 1e-12) << "x = " << x;
  }
}

TEST(ExactRiemann, SampledRegionsAndFarStates) {
  const ExactRiemannSolver s(kSodL, kSodR, kGamma, 0.0);
  const double t = 0.2;
  const auto w = s.waves(t);
  const auto far = [&](double x, const GasState& g) {
    const auto r = s.sample(x, t);
    EXPECT_DOUBLE_EQ(r.rho, g.rho);
    EXPECT_DOUBLE_EQ(r.u, g.u);
    EXPECT_DOUBLE_EQ(r.p, g.p);
    EXPECT_DOUBLE_EQ(r.e, g.p / ((kGamma - 1.0) * g.rho));
  };
  far(-10.0, kSodL);
  far(w.leftHead - 1e-9, kSodL);
  far(10.0, kSodR);
  far(w.rightHead + 1e-9, kSodR);
  const auto starL = s.sample(0.5 * (w.leftTail + w.contact), t);
  const auto starR = s.sample(0.5 * (w.contact + w.rightTail), t);
  EXPECT_DOUBLE_EQ(starL.rho, s.rhoStarLeft());
  EXPECT_DOUBLE_EQ(starR.rho, s.rhoStarRight());
  EXPECT_DOUBLE_EQ(starL.p, s.pStar());
  EXPECT_DOUBLE_EQ(starR.u, s.uStar());
  // The fan joins its neighbours continuously.
  const auto headIn = s.sample(w.leftHead + 1e-12, t), tailIn = s.sample(w.leftTail - 1e-12, t);
  EXPECT_NEAR(headIn.rho, kSodL.rho, 1e-9);
  EXPECT_NEAR(headIn.u, kSodL.u, 1e-9);
  EXPECT_NEAR(tailIn.rho, s.rhoStarLeft(), 1e-9);
  EXPECT_NEAR(tailIn.u, s.uStar(), 1e-9);
  EXPECT_NEAR(tailIn.p, s.pStar(), 1e-9);
  // Rankine-Hugoniot at the right shock: mass flux through the shock is continuous.
  const double S = (w.rightHead - s.x0()) / t;
  EXPECT_NEAR(s.rhoStarRight() * (s.uStar() - S), kSodR.rho * (kSodR.u - S), 1e-12);
  EXPECT_THROW(s.sample(0.0, 0.0), std::invalid_argument);
}

// d/dt of the integral of U over a box that contains all waves equals F(U_L) - F(U_R); with
// u = 0 on both far sides (Sod) mass and energy are conserved and momentum grows as (pL - pR) t.
TEST(ExactRiemann, ConservationOfSampledSolution) {
  struct Case {
    GasState l, r;
    double g;
  };
  std::vector<Case> cases{{kSodL, kSodR, 1.4}, {kSodL, kSodR, 5.0 / 3.0}, {kSodL, kSodR, 1.3}};
  for (const auto& c : kToro) cases.push_back({c.left, c.right, 1.4});
  const double a = -2.0, b = 2.0, x0 = 0.1;
  for (const auto& c : cases) {
    const ExactRiemannSolver s(c.l, c.r, c.g, x0);
    const auto w1 = s.waves(1.0);  // t: the fastest wave has crossed 3/4 of its half-box
    const double t = std::min(0.75 * (x0 - a) / (x0 - w1.leftHead), 0.75 * (b - x0) / (w1.rightHead - x0));
    const auto w = s.waves(t);
    ASSERT_GT(w.leftHead, a) << "case " << (&c - cases.data());
    ASSERT_LT(w.rightHead, b) << "case " << (&c - cases.data());
    const Cons got = integrate(s, a, b, t);
    const Cons uL = conserved(c.l, c.g), uR = conserved(c.r, c.g);
    const Cons fL = flux(c.l, c.g), fR = flux(c.r, c.g);
    for (int m = 0; m < 3; ++m) {
      const double initial = (x0 - a) * uL[m] + (b - x0) * uR[m];
      const double expected = initial + t * (fL[m] - fR[m]);
      const double scale = (b - a) * std::max(std::abs(uL[m]), std::abs(uR[m])) + 1.0;
      EXPECT_NEAR(got[m], expected, 1e-12 * scale)
          << "case " << (&c - cases.data()) << ", component " << m << " gamma " << c.g;
    }
  }
  // Sod: the zero-flux statements directly.
  const double t = 0.2;
  const ExactRiemannSolver s(kSodL, kSodR, kGamma, x0);
  const Cons got = integrate(s, a, b, t);
  EXPECT_NEAR(got[0], (x0 - a) * kSodL.rho + (b - x0) * kSodR.rho, 1e-12);
  EXPECT_NEAR(got[1], (kSodL.p - kSodR.p) * t, 1e-12);
  EXPECT_NEAR(got[2], ((x0 - a) * kSodL.p + (b - x0) * kSodR.p) / (kGamma - 1.0), 1e-12);
}

TEST(ExactRiemann, InvalidInputThrows) {
  EXPECT_THROW(ExactRiemannSolver({0.0, 0.0, 1.0}, kSodR, kGamma, 0.0), std::invalid_argument);
  EXPECT_THROW(ExactRiemannSolver(kSodL, {-0.25, 0.0, 0.1}, kGamma, 0.0), std::invalid_argument);
  EXPECT_THROW(ExactRiemannSolver({1.0, 0.0, 0.0}, kSodR, kGamma, 0.0), std::invalid_argument);
  EXPECT_THROW(ExactRiemannSolver(kSodL, {0.25, 0.0, -1.0}, kGamma, 0.0), std::invalid_argument);
  EXPECT_THROW(ExactRiemannSolver(kSodL, kSodR, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ExactRiemannSolver({NAN, 0.0, 1.0}, kSodR, kGamma, 0.0), std::invalid_argument);
  // Vacuum generation: 2 (cL + cR) / (gamma - 1) = 7.48 <= uR - uL = 10.
  EXPECT_THROW(ExactRiemannSolver({1.0, -5.0, 0.4}, {1.0, 5.0, 0.4}, kGamma, 0.0), std::invalid_argument);
  // Strong but non-vacuum expansion still solves, with a tiny positive p*.
  const ExactRiemannSolver s({1.0, -3.5, 0.4}, {1.0, 3.5, 0.4}, kGamma, 0.0);
  EXPECT_GT(s.pStar(), 0.0);
  EXPECT_LT(s.pStar(), 1e-4);
}

namespace {
struct ParticleSet {
  std::vector<double> x, m, rho, u, p, e;
};
// Particles at uniform spacing dx on [-0.5, 0.5] carrying the exact solution at time t.
ParticleSet exactParticles(const ExactRiemannSolver& s, double t, int n) {
  ParticleSet ps;
  const double dx = 1.0 / n;
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 + (i + 0.5) * dx;
    const auto r = s.sample(x, t);
    ps.x.push_back(x), ps.rho.push_back(r.rho), ps.m.push_back(r.rho * dx);
    ps.u.push_back(r.u), ps.p.push_back(r.p), ps.e.push_back(r.e);
  }
  return ps;
}
}  // namespace

TEST(SodL1Errors, ZeroForExactSolution) {
  const ExactRiemannSolver s(kSodL, kSodR, kGamma, 0.0);
  const auto ps = exactParticles(s, 0.2, 400);
  const auto err = sph::sodL1Errors(ps.x, ps.m, ps.rho, ps.u, ps.p, ps.e, s, 0.2, -0.4, 0.4);
  EXPECT_EQ(err.particles, 320u);
  EXPECT_EQ(err.density, 0.0);
  EXPECT_EQ(err.velocity, 0.0);
  EXPECT_EQ(err.pressure, 0.0);
  EXPECT_EQ(err.internalEnergy, 0.0);
}

TEST(SodL1Errors, KnownPerturbation) {
  const ExactRiemannSolver s(kSodL, kSodR, kGamma, 0.0);
  const double t = 0.2, dx = 1.0 / 400;
  auto ps = exactParticles(s, t, 400);
  double meanRho = 0.0, meanE = 0.0;
  int inWindow = 0;
  for (std::size_t i = 0; i < ps.x.size(); ++i) {
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;
    if (ps.x[i] > -0.4 && ps.x[i] < 0.4) meanRho += ps.rho[i], meanE += ps.e[i], ++inWindow;
    ps.rho[i] *= 1.0 + 0.01 * sign;
    ps.m[i] = ps.rho[i] * dx;            // so V_i = dx: the norm becomes a plain mean
    ps.u[i] += sign > 0 ? 0.02 : -0.04;  // mean |du| = 0.03
    ps.p[i] -= 0.005;
    ps.e[i] *= 1.0 - 0.1 * sign;
    if (!(ps.x[i] > -0.4 && ps.x[i] < 0.4)) ps.u[i] += 1e6;  // outside: ignored
  }
  meanRho /= inWindow, meanE /= inWindow;
  const auto err = sph::sodL1Errors(ps.x, ps.m, ps.rho, ps.u, ps.p, ps.e, s, t, -0.4, 0.4);
  EXPECT_EQ(err.particles, 320u);
  EXPECT_NEAR(err.density, 0.01 * meanRho, 1e-14);
  EXPECT_NEAR(err.velocity, 0.03, 1e-14);
  EXPECT_NEAR(err.pressure, 0.005, 1e-14);
  EXPECT_NEAR(err.internalEnergy, 0.1 * meanE, 1e-13);
}

TEST(SodL1Errors, VolumeWeightingAndOpenWindow) {
  const ExactRiemannSolver s(kSodL, kSodR, kGamma, 0.0);
  const double t = 0.2;
  const auto a = s.sample(-1.0, t), b = s.sample(1.0, t);
  // Particle 0 (V = 1) carries error 1 in every field, particle 1 (V = 3) none; particle 2 sits
  // exactly on xmax and is excluded.
  const std::vector<double> x{-1.0, 1.0, 2.0};
  const std::vector<double> rho{a.rho + 1.0, b.rho, 7.0};
  const std::vector<double> m{rho[0] * 1.0, rho[1] * 3.0, 1.0};
  const std::vector<double> u{a.u + 1.0, b.u, 9.0}, p{a.p - 1.0, b.p, 9.0}, e{a.e + 1.0, b.e, 9.0};
  const auto err = sph::sodL1Errors(x, m, rho, u, p, e, s, t, -2.0, 2.0);
  EXPECT_EQ(err.particles, 2u);
  EXPECT_DOUBLE_EQ(err.density, 0.25);
  EXPECT_DOUBLE_EQ(err.velocity, 0.25);
  EXPECT_DOUBLE_EQ(err.pressure, 0.25);
  EXPECT_DOUBLE_EQ(err.internalEnergy, 0.25);
}

TEST(SodL1Errors, InvalidInputThrows) {
  const ExactRiemannSolver s(kSodL, kSodR, kGamma, 0.0);
  const std::vector<double> one{1.0}, two{1.0, 1.0};
  EXPECT_THROW(sph::sodL1Errors(one, one, one, one, one, one, s, 0.2, 2.0, 3.0), std::invalid_argument);
  EXPECT_THROW(sph::sodL1Errors(two, one, two, two, two, two, s, 0.2, 0.0, 3.0), std::invalid_argument);
  EXPECT_THROW(sph::sodL1Errors({}, {}, {}, {}, {}, {}, s, 0.2, -1.0, 1.0), std::invalid_argument);
  const std::vector<double> zero{0.0};
  EXPECT_THROW(sph::sodL1Errors(zero, one, zero, one, one, one, s, 0.2, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(sph::sodL1Errors(zero, one, one, one, one, one, s, 0.0, -1.0, 1.0), std::invalid_argument);
}
