// ExactSum: a sum of doubles that is exact until its final rounding, so the same terms give the same
// bits in any order and split over any number of ranks (a long accumulator, Kulisch & Miranker 1981;
// as the "reproducible" sums of Demmel & Nguyen 2015, IEEE Trans. Comput. 64:2060, by another route).
// Each term m 2^e (m a 53-bit integer) is added into 32-bit-aligned int64 limbs that cover the whole
// double range; limbs never overflow for fewer than 2^30 terms; ranks add their limbs with one
// integer Allreduce, and the exact total is rounded to a double once.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace sph {

class ExactSum {
 public:
  /// Limbs of 32 bits from 2^-1152 (below the smallest subnormal's m 2^(e - 53) split) to 2^1152.
  static constexpr int kLimbs = 72;
  static constexpr int kBias = 1152;  ///< bit 0 of limb 0 is 2^-kBias

  void add(double x);
  /// The exact sum of every term added here, rounded once (on one rank).
  double local() const;
  /// The exact sum over every rank's terms, rounded once: `sumIntegers` adds the ranks' limb arrays
  /// elementwise (MPI_Allreduce of MPI_INT64_T, MPI_SUM); unset: this rank's terms only.
  double total(const std::function<void(std::vector<std::int64_t>&)>& sumIntegers) const;
  /// A non-finite term makes the total NaN (the caller's checks then see it).
  bool finite() const { return finite_; }

 private:
  static double round(std::vector<std::int64_t> limbs);
  std::array<std::int64_t, kLimbs> limbs_{};
  bool finite_ = true;
};

}  // namespace sph
