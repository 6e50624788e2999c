// StabilityLimit: the measured stable Courant numbers per kernel and the t = 0 check of a fixed
// step against the stable step they predict (StabilityLimit.hpp).
#include "sph/time/StabilityLimit.hpp"

#include <algorithm>
#include <sstream>

namespace sph {
namespace {

/// Measured by `python3 benchmarks/stable_steps.py` (README, 'Time step'): the largest completing
/// fixed step of the seed Sod divided by the Courant-1 limit at t = 0, times 0.95, rounded down to
/// 0.01. {kernel name, fixed-step Courant number, clean adaptive Courant number}.
struct MeasuredCourant {
  const char* kernel;
  double fixedStep;
  double adaptive;
};
constexpr MeasuredCourant kMeasured[] = {
    // largest completing step / Courant-1 limit: 0.646, 0.502, 0.478, 0.456, 0.526 (cubic_spline/quartic:
    // 0.477, so the smaller of the pair's two numbers, 0.45, holds for it)
    {"gaussian", 0.61, 0.8}, {"cubic_spline", 0.47, 0.6}, {"quartic", 0.45, 0.6},
    {"spiky", 0.43, 0.6},    {"wendland_c2", 0.49, 0.6},
};

const MeasuredCourant& measured(const AnyKernel& kernel) {
  const std::string name = kernelName(kernel);
  for (const auto& m : kMeasured)
    if (name == m.kernel) return m;
  static const MeasuredCourant unknown{"", 0.43, 0.6};  // a kernel not measured: the smallest numbers
  return unknown;
}

}  // namespace

double stableCourantNumber(const KernelPair& kernel) {
  return std::min(measured(kernel.density).fixedStep, measured(kernel.gradient).fixedStep);
}

double cleanAdaptiveCourant(const KernelPair& kernel) {
  return std::min(measured(kernel.density).adaptive, measured(kernel.gradient).adaptive);
}

bool readStabilityCheck(const ParamNode& root) {
  if (!root.has("time")) return true;
  return root.section("time").get<bool>("stability_check", true);
}

void checkFixedStepAtStart(const SceneConfig& scene, const TimeStepVote& stable, const TimeStepVote& courantOne,
                           double gradientLength) {
  if (scene.time.mode != TimeConfig::Mode::Fixed || !(scene.time.dt > stable.dt)) return;
  const std::string& unit = scene.units.time;
  std::ostringstream msg;
  msg << "key 'time.dt' in " << scene.file << ": the fixed step " << scene.time.dt << " " << unit
      << " exceeds the stability limit " << stable.dt << " " << unit << " set by " << stable.limit << " (kernel '"
      << scene.kernel.describe() << "', gradient length " << gradientLength << " h";
  if (stable.dt < courantOne.dt)
    msg << ": " << stableCourantNumber(scene.kernel)
        << ", its measured stable Courant number, times the Courant-1 limit " << courantOne.dt << " " << unit;
  msg << "); use time.dt <= " << stable.dt << " or time.mode: adaptive";
  throw SceneError(msg.str());
}

}  // namespace sph
