// RiemannErrors: the L1 errors of a gathered particle state against the exact solution of the
// scene's Riemann problem (analysis.riemann).
#pragma once
#include "sph/analysis/ExactRiemann.hpp"
#include "sph/core/GatheredParticles.hpp"
#include "sph/io/SceneConfig.hpp"

namespace sph {

/// Volume-weighted L1 errors over the analysis window at time `t` (sodL1Errors); throws
/// std::invalid_argument when no particle lies in the window.
L1Errors riemannL1Errors(const GatheredParticles& g, const RiemannAnalysisConfig& riemann, double t);

}  // namespace sph
