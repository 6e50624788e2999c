// test_kernels.cpp: unit tests of the SPH kernels (normalisation, lattice moments, derivatives, support,
// lookup by name, gradient length, kernel pairs) for every kernel in 1D, 2D and 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/kernels/Kernels.hpp"

using namespace sph;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct KernelCase {
  std::string kernel;
  int dim;
};

std::vector<KernelCase> allCases() {
  std::vector<KernelCase> cases;
  for (const std::string& name : kernelNames())
    for (int dim = 1; dim <= 3; ++dim) cases.push_back({name, dim});
  return cases;
}

std::string caseName(const ::testing::TestParamInfo<KernelCase>& info) {
  return info.param.kernel + "_" + std::to_string(info.param.dim) + "d";
}

class KernelTest : public ::testing::TestWithParam<KernelCase> {
 protected:
  AnyKernel kernel() const { return kernelFromName(GetParam().kernel); }
  int dim() const { return GetParam().dim; }
  double support() const { return kernelSupport(kernel()); }
};

// Moments of W over a regular lattice x_j = dx * (i, j, k) (unused axes zero) around x_0 = 0.
struct LatticeMoments {
  double sum = 0.0;             // sum_j V W
  double first[3] = {0, 0, 0};  // sum_j V x_a W
  double grad[3][3] = {};       // sum_j V x_a dW/dx_b,  dW/dx_b = dW/dr x_b / r
};

LatticeMoments latticeMoments(const AnyKernel& k, int dim, double dx, double h) {
  const int n = static_cast<int>(std::ceil(kernelSupport(k) * h / dx)) + 1;
  const int ny = dim >= 2 ? n : 0, nz = dim == 3 ? n : 0;
  const double volume = std::pow(dx, dim);
  LatticeMoments m;
  for (int i = -n; i <= n; ++i)
    for (int j = -ny; j <= ny; ++j)
      for (int l = -nz; l <= nz; ++l) {
        const double x[3] = {i * dx, j * dx, l * dx};
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        const double w = kernelW(k, r, h, dim);
        m.sum += volume * w;
        for (int a = 0; a < 3; ++a) m.first[a] += volume * x[a] * w;
        if (r == 0.0) continue;
        const double g = kernelDWdr(k, r, h, dim);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) m.grad[a][b] += volume * x[a] * x[b] / r * g;
      }
  return m;
}

// Lattice-sum tolerances at h/dx = 1.3 and 1.6. A lattice sum is a trapezoidal quadrature of W with only
// 2-3 points per h, so its error is a property of each kernel's smoothness (Euler-Maclaurin / Poisson
// summation), not round-off. Measured maxima over dim = 1..3 and both h/dx of (|sum-1|, |grad+1|), the
// mechanism, and the tolerance (the measured maximum rounded up to a round number, at most about 2x):
//  gaussian     (1e-4, 2.3e-3) -> (1e-3, 5e-3): smooth, so the aliasing error is tiny; the gradient moment
//               lacks the surface term of the e^-9 truncation step, sigma e^-9 kappa^d S_d / d = 4.2e-4,
//               1.1e-3, 2.5e-3 in 1D, 2D, 3D.
//  cubic_spline (3.5e-3, 2.3e-2) -> (1e-2, 4e-2): C2 but under-resolved; e.g. 1D, h = 1.3 dx has two
//               neighbours per side: 2 [0.769 f'(0.769) + 1.538 f'(1.538)] / 1.3 = -1.022 (by hand).
//  quartic      (3.8e-3, 5.7e-2) -> (1e-2, 1e-1): only C1 at q = 2 (f''(2) = -1/4), so dW/dr has a kink
//               at the support and the gradient moment converges only as (dx/h)^2 (8e-3 at h = 3 dx).
//  spiky        (0.147, 0.139) -> (0.25, 0.25): cusp at the origin (f'(0) = -12); in 1D the Euler-Maclaurin
//               endpoint term gives sum - 1 = 2 sigma (dx/h)^2 = 0.148 at h = 1.3 dx (see SpikyLattice).
//  wendland_c2  (1.05e-2, 2.6e-2) -> (2e-2, 4e-2): positive definite (What >= 0), so
//               sum - 1 = sum_{G != 0} What(G) >= 0: the aliases never cancel; worst in 2D/3D at h = 1.3 dx.
// LatticeErrorsShrinkWithResolution shows that all of these fall inside 1e-3 (sum) and 1e-2 (gradient) at
// h = 3 dx, which a wrong normalisation or derivative could not do.
struct LatticeTolerance {
  double sum, grad;
};
LatticeTolerance latticeTolerance(const std::string& name) {
  if (name == "gaussian") return {1e-3, 5e-3};
  if (name == "cubic_spline") return {1e-2, 4e-2};
  if (name == "quartic") return {1e-2, 1e-1};
  if (name == "spiky") return {0.25, 0.25};
  if (name == "wendland_c2") return {2e-2, 4e-2};
  throw std::invalid_argument("no lattice tolerance for " + name);
}

void checkLattice(const std::string& name, int dim, double hOverDx, double tolSum, double tolGrad) {
  SCOPED_TRACE("h/dx = " + std::to_string(hOverDx));
  const double dx = 0.1;
  const LatticeMoments m = latticeMoments(kernelFromName(name), dim, dx, hOverDx * dx);
  EXPECT_NEAR(m.sum, 1.0, tolSum);
  if (name == "wendland_c2") {
    EXPECT_GT(m.sum, 1.0);  // positive definite kernel: see above
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(m.first[a], 0.0, 1e-12) << "axis " << a;  // pairwise cancellation
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) {
      if (a == b) EXPECT_NEAR(m.grad[a][b], -1.0, tolGrad) << "a = b = " << a;
      else EXPECT_NEAR(m.grad[a][b], 0.0, 1e-12) << "a = " << a << ", b = " << b;  // lattice symmetry
    }
}

}  // namespace

// Integral of W over R^dim = S_d int_0^{kappa h} W(r) r^(d-1) dr = 1, by composite Simpson. Nodes fall on
// the cubic spline's knot (q = 1); the last node is taken just inside the support, where the truncated
// Gaussian still has its limiting value e^-9 (W itself is 0 at q = kappa exactly).
TEST_P(KernelTest, IntegratesToOne) {
  const AnyKernel k = kernel();
  const int d = dim();
  const double surface = d == 1 ? 2.0 : (d == 2 ? 2.0 * kPi : 4.0 * kPi);
  for (double h : {0.7, 1.0, 2.3}) {
    const int n = 6000;  // even; q = 1 is node n / kappa for kappa = 2
    const double rMax = support() * h, dr = rMax / n;
    auto integrand = [&](int i) {
      const double r = i == n ? rMax * (1.0 - 1e-14) : i * dr;
      return surface * std::pow(r, d - 1) * kernelW(k, r, h, d);
    };
    double s = integrand(0) + integrand(n);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * integrand(i);
    EXPECT_NEAR(s * dr / 3.0, 1.0, 1e-10) << "h = " << h;
  }
}

TEST_P(KernelTest, LatticeSums) {
  const LatticeTolerance tol = latticeTolerance(GetParam().kernel);
  for (double hOverDx : {1.3, 1.6}) checkLattice(GetParam().kernel, dim(), hOverDx, tol.sum, tol.grad);
}

// At h = 3 dx (the support holds 6-9 lattice points per axis) every kernel's lattice errors are small:
// the tolerances above are resolution effects, not a wrong normalisation or derivative. The spiky kernel
// converges only as (dx/h)^2: its allowance is the 1D cusp term (dx/h)^2 / 4 = 0.0278 (SpikyLattice).
TEST_P(KernelTest, LatticeErrorsShrinkWithResolution) {
  const bool spiky = GetParam().kernel == "spiky";
  checkLattice(GetParam().kernel, dim(), 3.0, spiky ? 0.03 : 1e-3, spiky ? 0.03 : 1e-2);
}

// 1D spiky kernel: W is a cubic on [-2h, 0] and [0, 2h]. When 2h is a lattice node both pieces are
// sampled end to end, the Euler-Maclaurin series terminates, and only the cusp at the origin survives:
// sum_j dx W - 1 = dx^2 / 12 [W'(0-) - W'(0+)] = 2 sigma_1 (dx/h)^2 = (dx/h)^2 / 4, exactly.
TEST(SpikyLattice, ErrorIsTheCusp) {
  const AnyKernel k = SpikyKernel{};
  const double dx = 0.1;
  for (double hOverDx : {2.0, 2.5, 3.0, 4.0}) {
    const LatticeMoments m = latticeMoments(k, 1, dx, hOverDx * dx);
    EXPECT_NEAR(m.sum - 1.0, 0.25 / (hOverDx * hOverDx), 1e-12) << "h/dx = " << hOverDx;
  }
}

// dW/dr against a central difference of W at many q in (0, kappa), away from the cubic spline's knot at
// q = 1 (its f'' jumps there) and from the Gaussian's truncation step at q = kappa.
TEST_P(KernelTest, DerivativeMatchesFiniteDifference) {
  const AnyKernel k = kernel();
  const int d = dim();
  for (double h : {0.8, 1.9}) {
    const double eps = 1e-6 * h;
    for (double q = 0.01; q < support() - 0.01; q += 0.00713) {
      if (std::abs(q - 1.0) < 1e-3) continue;
      const double r = q * h;
      const double fd = (kernelW(k, r + eps, h, d) - kernelW(k, r - eps, h, d)) / (2.0 * eps);
      const double exact = kernelDWdr(k, r, h, d);
      EXPECT_NEAR(fd, exact, 1e-6 * std::abs(exact)) << "q = " << q << ", h = " << h;
    }
  }
}

TEST_P(KernelTest, CompactSupport) {
  const AnyKernel k = kernel();
  const int d = dim();
  const double kappa = support();
  for (double h : {0.5, 1.0, 2.0}) {  // powers of two: r = kappa h and r / h = kappa are exact
    for (double q : {kappa, std::nextafter(kappa, 10.0 * kappa), 1.01 * kappa, 1.5 * kappa, 10.0 * kappa}) {
      EXPECT_EQ(kernelW(k, q * h, h, d), 0.0) << "q = " << q << ", h = " << h;
      EXPECT_EQ(kernelDWdr(k, q * h, h, d), 0.0) << "q = " << q << ", h = " << h;
    }
  }
  std::visit(
      [&](auto kk) {
        using K = decltype(kk);
        EXPECT_EQ(K::f(kappa, d), 0.0);
        EXPECT_EQ(K::dfdq(kappa, d), 0.0);
        EXPECT_EQ(K::f(1e3, d), 0.0);
        EXPECT_EQ(K::dfdq(1e3, d), 0.0);
      },
      k);
}

// W >= 0, dW/dr <= 0 and W non-increasing on 0 < q < kappa. The published quartic (Liu, Liu & Lam 2003)
// cannot satisfy this: f = 5/32 (2-q)^2 (16/15 (1+q) - q^2) is negative on (q0, 2), q0 = (8 + 4 sqrt 19)/15,
// with minimum -19/12000 at q = 9/5 where f' changes sign. For it the property is checked on (0, q0) and
// the tail is checked to be exactly that small negative dip.
TEST_P(KernelTest, PositiveDecreasing) {
  const AnyKernel k = kernel();
  const int d = dim();
  const double h = 1.1, hd = std::pow(h, d);
  const bool quartic = GetParam().kernel == "quartic";
  const double q0 = quartic ? (8.0 + 4.0 * std::sqrt(19.0)) / 15.0 : support();
  const int n = 20000;
  double previous = kernelW(k, 0.0, h, d);
  EXPECT_GT(previous, 0.0);
  for (int i = 1; i < n; ++i) {
    const double q = support() * i / n, r = q * h;
    const double w = kernelW(k, r, h, d), g = kernelDWdr(k, r, h, d);
    if (q < q0) {
      EXPECT_GE(w, 0.0) << "q = " << q;
      EXPECT_LE(g, 0.0) << "q = " << q;
      EXPECT_LE(w, previous) << "q = " << q;
    } else {  // quartic tail only
      EXPECT_LT(w, 0.0) << "q = " << q;
      EXPECT_GE(w, -19.0 / 12000.0 * QuarticKernel::sigma(d) / hd * (1.0 + 1e-12)) << "q = " << q;
      if (q > 1.8) {
        EXPECT_GT(g, 0.0) << "q = " << q;
      }
    }
    previous = w;
  }
  if (quartic) {
    EXPECT_NEAR(kernelW(k, 1.8 * h, h, d) * hd / QuarticKernel::sigma(d), -19.0 / 12000.0, 1e-15);
    EXPECT_NEAR(kernelDWdr(k, 1.8 * h, h, d), 0.0, 1e-15);
  }
}

// The fast evaluator and the std::visit path must give bit-identical values, and both must equal the
// definition sigma / h^dim f(q) (evaluated here with pow, so to rounding).
TEST_P(KernelTest, EvaluatorMatchesSlowPath) {
  const AnyKernel k = kernel();
  const int d = dim();
  std::visit(
      [&](auto kk) {
        using K = decltype(kk);
        const KernelEvaluator<K> ev(d);
        EXPECT_EQ(ev.dim, d);
        EXPECT_EQ(ev.sigma, K::sigma(d));
        EXPECT_EQ(KernelEvaluator<K>::support, K::support);
        for (double h : {0.3, 1.0, 1.7})
          for (double q = 0.0; q < K::support + 0.5; q += 0.0371) {
            const double r = q * h;
            EXPECT_EQ(ev.W(r, h), kernelW(k, r, h, d)) << "q = " << q << ", h = " << h;
            EXPECT_EQ(ev.dWdr(r, h), kernelDWdr(k, r, h, d)) << "q = " << q << ", h = " << h;
            const double w = K::sigma(d) / std::pow(h, d) * K::f(r / h, d);
            const double g = K::sigma(d) / std::pow(h, d + 1) * K::dfdq(r / h, d);
            EXPECT_NEAR(ev.W(r, h), w, 1e-14 * std::abs(w)) << "q = " << q << ", h = " << h;
            EXPECT_NEAR(ev.dWdr(r, h), g, 1e-14 * std::abs(g)) << "q = " << q << ", h = " << h;
          }
      },
      k);
}

TEST_P(KernelTest, RejectsBadDimension) {
  EXPECT_THROW(kernelW(kernel(), 0.1, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(kernelDWdr(kernel(), 0.1, 1.0, 4), std::invalid_argument);
  EXPECT_THROW(kernelGradientLength(kernel(), 5), std::invalid_argument);
}

// f(0) / max |f'|, with the maximum found analytically.
TEST_P(KernelTest, GradientLengthMatchesAnalytic) {
  const std::string& name = GetParam().kernel;
  const int d = dim();
  double expected = 0.0;
  if (name == "gaussian") {
    expected = std::sqrt(std::exp(1.0) / 2.0);  // max |2q e^-q^2| at q = 1/sqrt(2)
  } else if (name == "cubic_spline") {
    expected = 1.0;  // f(0) = 2/3, max |f'| = 2/3 at q = 2/3
  } else if (name == "quartic") {
    // f'' = 0 at 15/8 q^2 - 19/4 q + 9/4 = 0, smaller root
    const double q = (19.0 / 4.0 - std::sqrt(361.0 / 16.0 - 4.0 * 15.0 / 8.0 * 9.0 / 4.0)) / (15.0 / 4.0);
    expected = (2.0 / 3.0) / std::abs(q * (-9.0 / 4.0 + 19.0 / 8.0 * q - 5.0 / 8.0 * q * q));
  } else if (name == "spiky") {
    expected = 8.0 / 12.0;  // max |f'| = 12 at q = 0
  } else if (name == "wendland_c2") {
    // 1D: |f'| = 3 q (1-q/2)^2, max 8/9 at q = 2/3; 2D/3D: 5 q (1-q/2)^3, max 135/128 at q = 1/2
    expected = d == 1 ? 9.0 / 8.0 : 128.0 / 135.0;
  }
  EXPECT_NEAR(kernelGradientLength(kernel(), d), expected, 1e-6 * expected);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest, ::testing::ValuesIn(allCases()), caseName);

TEST(KernelNames, RoundTrip) {
  const std::vector<std::string> expected = {"gaussian", "cubic_spline", "quartic", "spiky", "wendland_c2"};
  EXPECT_EQ(kernelNames(), expected);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const AnyKernel k = kernelFromName(expected[i]);
    EXPECT_EQ(k.index(), i) << expected[i];
    EXPECT_EQ(kernelName(k), expected[i]) << "index " << i;
  }
  EXPECT_EQ(kernelSupport(GaussianKernel{}), 3.0);
  for (const AnyKernel k : {AnyKernel(CubicSplineKernel{}), AnyKernel(QuarticKernel{}), AnyKernel(SpikyKernel{}),
                            AnyKernel(WendlandC2Kernel{})})
    EXPECT_EQ(kernelSupport(k), 2.0) << kernelName(k);
}

TEST(KernelNames, UnknownNameThrows) {
  EXPECT_THROW(kernelFromName("bogus"), std::invalid_argument);
  EXPECT_THROW(kernelFromName(""), std::invalid_argument);
  try {
    kernelFromName("bogus");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown kernel 'bogus' (valid: gaussian, cubic_spline, quartic, spiky, wendland_c2)");
  }
}

TEST(KernelGradientLength, CubicSplineIsOneAndSpikyIsSmaller) {
  for (int d = 1; d <= 3; ++d) {
    const double cubic = kernelGradientLength(CubicSplineKernel{}, d);
    EXPECT_NEAR(cubic, 1.0, 1e-6) << "dim " << d;
    EXPECT_LT(kernelGradientLength(SpikyKernel{}, d), cubic) << "dim " << d;
  }
}

TEST(KernelPairTest, SupportIsMaxOfBoth) {
  const KernelPair same{CubicSplineKernel{}, CubicSplineKernel{}};
  EXPECT_EQ(same.support(), 2.0);
  EXPECT_EQ(same.describe(), "cubic_spline");
  const KernelPair mixed{CubicSplineKernel{}, QuarticKernel{}};
  EXPECT_EQ(mixed.support(), 2.0);
  EXPECT_EQ(mixed.describe(), "cubic_spline/quartic");
  const KernelPair wideDensity{GaussianKernel{}, SpikyKernel{}};
  EXPECT_EQ(wideDensity.support(), 3.0);
  EXPECT_EQ(wideDensity.describe(), "gaussian/spiky");
  const KernelPair wideGradient{WendlandC2Kernel{}, GaussianKernel{}};
  EXPECT_EQ(wideGradient.support(), 3.0);
}
