// ExactSum (include/sph/parallel/ExactSum.hpp) against independent truths: sums whose exact value is
// known (cancellation of huge terms, subnormals, signs), a reference summed with twice the precision
// (TwoSum, Knuth 1969 / Ogita, Rump & Oishi 2005), the same bits in every order, and the terms split
// over the ranks of MPI_COMM_WORLD giving the bits of one rank.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "sph/parallel/ExactSum.hpp"

using sph::ExactSum;

namespace {

double exactSumOf(const std::vector<double>& terms) {
  ExactSum s;
  for (double x : terms) s.add(x);
  return s.local();
}

/// Terms of wide magnitude and both signs (the spread of a CG's dot-product terms and more).
std::vector<double> wideTerms(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-60, 60);
  std::vector<double> terms(n);
  for (double& x : terms) x = std::ldexp(mantissa(rng), exponent(rng));
  return terms;
}

/// sum with a double-double accumulator (TwoSum): correct to about 2^-106 of the largest partial sum.
double doubleDoubleSum(const std::vector<double>& terms) {
  double hi = 0.0, lo = 0.0;
  for (double x : terms) {
    const double s = hi + x;
    const double bp = s - hi;
    const double err = (hi - (s - bp)) + (x - bp);
    hi = s;
    lo += err;
  }
  return hi + lo;
}

}  // namespace

TEST(ExactSum, KnownSums) {
  EXPECT_EQ(exactSumOf({}), 0.0);
  EXPECT_EQ(exactSumOf({1e300, 1.0, -1e300}), 1.0);    // plain summation gives 0
  EXPECT_EQ(exactSumOf({1.0, 1e-300, -1.0}), 1e-300);  // the tiny term survives
  // the doubles nearest 0.1, 0.2 and -0.3 sum to 2^-55 exactly (rational arithmetic); (0.1 + 0.2) - 0.3 in
  // double gives 2^-54
  EXPECT_EQ(exactSumOf({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(exactSumOf({tiny, tiny, tiny}), 3.0 * tiny);
  EXPECT_EQ(exactSumOf({-2.5, -0.5}), -3.0);
  EXPECT_EQ(exactSumOf({std::ldexp(1.0, 1000), std::ldexp(1.0, 1000)}), std::ldexp(1.0, 1001));
  EXPECT_TRUE(std::isnan(exactSumOf({1.0, std::numeric_limits<double>::infinity()})));
}

TEST(ExactSum, WithinAnUlpOfADoubleDoubleReference) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const std::vector<double> terms = wideTerms(5000, seed);
    const double reference = doubleDoubleSum(terms);
    const double exact = exactSumOf(terms);
    EXPECT_LE(std::fabs(exact - reference), 2.0 * std::fabs(reference) * std::numeric_limits<double>::epsilon())
        << "seed " << seed;
  }
}

TEST(ExactSum, SameBitsInEveryOrder) {
  std::vector<double> terms = wideTerms(20000, 7);
  const double first = exactSumOf(terms);
  std::mt19937_64 rng(11);
  double plainSpread = 0.0;
  double plainFirst = 0.0;
  for (double x : terms) plainFirst += x;
  for (int shuffle = 0; shuffle < 10; ++shuffle) {
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_EQ(exactSumOf(terms), first);
    double plain = 0.0;
    for (double x : terms) plain += x;
    plainSpread = std::max(plainSpread, std::fabs(plain - plainFirst));
  }
  EXPECT_GT(plainSpread, 0.0);  // the plain sum does depend on the order: the check can fail
}

TEST(ExactSum, RanksSplitGiveTheBitsOfOne) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::vector<double> terms = wideTerms(10001, 3);
  ExactSum mine;
  for (std::size_t i = static_cast<std::size_t>(rank); i < terms.size(); i += static_cast<std::size_t>(size))
    mine.add(terms[i]);
  const double split = mine.total([](std::vector<std::int64_t>& limbs) {
    MPI_Allreduce(MPI_IN_PLACE, limbs.data(), static_cast<int>(limbs.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  });
  EXPECT_EQ(split, exactSumOf(terms));
}
