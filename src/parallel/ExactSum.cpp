// ExactSum: the long accumulator of ExactSum.hpp: adding a term into the limbs, and the one rounding
// of the exact total.
#include "sph/parallel/ExactSum.hpp"

#include <cmath>
#include <limits>

namespace sph {

void ExactSum::add(double x) {
  if (x == 0.0) return;
  if (!std::isfinite(x)) {
    finite_ = false;
    return;
  }
  int e = 0;
  const double fraction = std::frexp(x, &e);  // x = fraction 2^e, 0.5 <= |fraction| < 1
  // x = m 2^(e - 53) with m an integer of at most 53 bits (exact: the scaling by 2^53 is exact)
  const auto m = static_cast<std::int64_t>(std::ldexp(fraction, 53));
  const int low = e - 53 + kBias;  // the bit of limb space where m's bit 0 lands (>= 0 for every double)
  const bool negative = m < 0;
  std::uint64_t magnitude = static_cast<std::uint64_t>(negative ? -m : m);
  int limb = low / 32;
  const int shift = low % 32;
  // m << shift spans at most 53 + 31 = 84 bits: three limbs of 32 bits
  const unsigned __int128 wide = static_cast<unsigned __int128>(magnitude) << shift;
  for (int k = 0; k < 3 && limb + k < kLimbs; ++k) {
    const auto chunk = static_cast<std::int64_t>(static_cast<std::uint64_t>(wide >> (32 * k)) & 0xffffffffULL);
    limbs_[static_cast<std::size_t>(limb + k)] += negative ? -chunk : chunk;
  }
}

double ExactSum::round(std::vector<std::int64_t> limbs) {
  // Carry so that every limb but the top one lies in [0, 2^32); the top one keeps the sign. The
  // representation is then unique for the exact total, so its rounding is too.
  for (int k = 0; k + 1 < kLimbs; ++k) {
    const std::int64_t value = limbs[static_cast<std::size_t>(k)];
    const std::int64_t carry = value >= 0 ? value >> 32 : -((-value + 0xffffffffLL) >> 32);
    limbs[static_cast<std::size_t>(k)] = value - carry * (std::int64_t{1} << 32);
    limbs[static_cast<std::size_t>(k + 1)] += carry;
  }
  const bool negative = limbs[kLimbs - 1] < 0;
  if (negative) {  // the magnitude: negate the whole multi-limb integer (two's complement over limbs)
    std::int64_t borrow = 0;
    for (int k = 0; k < kLimbs; ++k) {
      std::int64_t value = -limbs[static_cast<std::size_t>(k)] - borrow;
      borrow = 0;
      if (k + 1 < kLimbs && value < 0) {
        value += std::int64_t{1} << 32;
        borrow = 1;
      }
      limbs[static_cast<std::size_t>(k)] = value;
    }
  }
  // The magnitude's top four limbs hold its leading 97+ bits; summed from the top in double the result
  // is within an ulp of the exact value, and a function of the limbs alone.
  int top = kLimbs - 1;
  while (top >= 0 && limbs[static_cast<std::size_t>(top)] == 0) --top;
  if (top < 0) return 0.0;
  double result = 0.0;
  for (int k = top; k >= 0 && k >= top - 3; --k)
    result += std::ldexp(static_cast<double>(limbs[static_cast<std::size_t>(k)]), 32 * k - kBias);
  return negative ? -result : result;
}

double ExactSum::local() const {
  if (!finite_) return std::numeric_limits<double>::quiet_NaN();
  return round(std::vector<std::int64_t>(limbs_.begin(), limbs_.end()));
}

double ExactSum::total(const std::function<void(std::vector<std::int64_t>&)>& sumIntegers) const {
  std::vector<std::int64_t> all(limbs_.begin(), limbs_.end());
  all.push_back(finite_ ? 0 : 1);
  if (sumIntegers) sumIntegers(all);
  if (all.back() != 0) return std::numeric_limits<double>::quiet_NaN();
  all.pop_back();
  return round(all);
}

}  // namespace sph
