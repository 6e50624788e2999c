// Kernels.cpp: the run-time (std::variant) side of the SPH kernels: lookup by name, slow-path evaluation,
// gradient length and mixed kernel pairs.
#include "sph/kernels/Kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace sph {

namespace {

// Every alternative of AnyKernel, default-constructed, in variant order.
template <std::size_t... I> std::vector<AnyKernel> allKernelsImpl(std::index_sequence<I...>) {
  return {AnyKernel(std::in_place_index<I>)...};
}
std::vector<AnyKernel> allKernels() {
  return allKernelsImpl(std::make_index_sequence<std::variant_size_v<AnyKernel>>{});
}

}  // namespace

AnyKernel kernelFromName(const std::string& name) {
  for (const AnyKernel& k : allKernels())
    if (kernelName(k) == name) return k;
  std::string valid;
  for (const std::string& n : kernelNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown kernel '" + name + "' (valid: " + valid + ")");
}

std::string kernelName(const AnyKernel& kernel) {
  return std::visit([](const auto& k) { return std::string(std::decay_t<decltype(k)>::name); }, kernel);
}

std::vector<std::string> kernelNames() {
  std::vector<std::string> names;
  for (const AnyKernel& k : allKernels()) names.push_back(kernelName(k));
  return names;
}

double kernelSupport(const AnyKernel& kernel) {
  return std::visit([](const auto& k) { return std::decay_t<decltype(k)>::support; }, kernel);
}

double kernelW(const AnyKernel& kernel, double r, double h, int dim) {
  return std::visit([&](const auto& k) { return KernelEvaluator<std::decay_t<decltype(k)>>(dim).W(r, h); }, kernel);
}

double kernelDWdr(const AnyKernel& kernel, double r, double h, int dim) {
  return std::visit([&](const auto& k) { return KernelEvaluator<std::decay_t<decltype(k)>>(dim).dWdr(r, h); }, kernel);
}

double kernelGradientLength(const AnyKernel& kernel, int dim) {
  return std::visit(
      [dim](const auto& k) {
        using K = std::decay_t<decltype(k)>;
        if (dim < 1 || dim > 3) detail::badKernelDim(dim);
        const auto slope = [dim](double q) { return std::abs(K::dfdq(q, dim)); };
        // Coarse scan of [0, support].
        constexpr int kPoints = 20001;
        const double dq = K::support / (kPoints - 1);
        int best = 0;
        double bestSlope = slope(0.0);
        for (int i = 1; i < kPoints; ++i) {
          const double s = slope(i * dq);
          if (s > bestSlope) {
            bestSlope = s;
            best = i;
          }
        }
        // Golden-section refinement on the bracket around the best scan point; |f'| is unimodal there
        // (or monotone, when the maximum sits at an end of [0, support]).
        double a = std::max(0.0, (best - 1) * dq), b = std::min(K::support, (best + 1) * dq);
        const double g = 0.5 * (std::sqrt(5.0) - 1.0);
        double c = b - g * (b - a), d = a + g * (b - a);
        double sc = slope(c), sd = slope(d);
        for (int it = 0; it < 100 && b - a > 1e-15; ++it) {
          if (sc > sd) {
            b = d;
            d = c;
            sd = sc;
            c = b - g * (b - a);
            sc = slope(c);
          } else {
            a = c;
            c = d;
            sc = sd;
            d = a + g * (b - a);
            sd = slope(d);
          }
        }
        const double maxSlope = std::max({bestSlope, sc, sd, slope(a), slope(b)});
        return K::f(0.0, dim) / maxSlope;
      },
      kernel);
}

double KernelPair::support() const { return std::max(kernelSupport(density), kernelSupport(gradient)); }

std::string KernelPair::describe() const {
  const std::string d = kernelName(density), g = kernelName(gradient);
  return d == g ? d : d + "/" + g;
}

}  // namespace sph
