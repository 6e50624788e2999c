// StokesIntegrator: the Stokes-flow term's step vote and report, and the time.integrator /
// time.stokes keys (declarations in StokesIntegrator.hpp).
#include "sph/time/StokesIntegrator.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace sph {

void StokesFlow::voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const {
  const Particles& p = ctx.fluid;
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    if (p.isBoundary[i]) continue;
    const double speed = norm(p.vel[i]);
    if (speed > 0.0) limit = std::min(limit, p.h[i] / speed);
  }
  vote.offer(courantScale_ * limit, "stokes flow speed");
}

std::string StokesFlow::runReport() const {
  if (stats_.solves == 0) return "";
  char line[400];
  const double n = static_cast<double>(stats_.solves);
  std::snprintf(line, sizeof line,
                "stokes: %ld solves, %.1f Schur-complement iterations a solve (max %d), %.0f viscous-block CG "
                "iterations a solve, %.3g s a solve (rank 0), worst relative residual %.2g, last sqrt(sum (h div "
                "v)^2 / sum |v|^2) = %.2g",
                stats_.solves, static_cast<double>(stats_.outerIterations) / n, stats_.maxOuterIterations,
                static_cast<double>(stats_.innerIterations) / n, stats_.seconds / n, stats_.worstResidual,
                stats_.lastDivergence);
  return line;
}

std::unique_ptr<StokesFlow> makeStokesFlow(const ParamNode& root, const SceneConfig& scene) {
  const ParamNode time = root.child("time");
  if (time.choice("integrator", "kick_drift_kick", {"kick_drift_kick", "stokes"}) != "stokes") return nullptr;
  const ParamNode physics = root.child("physics");
  for (const auto& name : physics.keys())
    if (name != "gravity" && name != "buoyancy")
      physics.fail(name,
                   "is not used with time.integrator: stokes (the Stokes solve supplies the pressure and the "
                   "viscous force, and the density stays at its initial value): only the body forces gravity "
                   "and buoyancy may be listed");
  if (scene.smoothing.mode != SmoothingLengthConfig::Mode::Constant)
    root.child("smoothing_length")
        .fail("mode", "must be constant with time.integrator: stokes (the Stokes operators need symmetric pairs)");
  const ParamNode stokes = time.section("stokes");
  StokesSettings settings;
  settings.tolerance = stokes.inRange("tolerance", settings.tolerance, 1e-14, 1e-2);
  settings.maxIterations = stokes.get<int>("max_iterations", settings.maxIterations);
  if (settings.maxIterations <= 0) stokes.fail("max_iterations", "must be positive");
  settings.maxInnerIterations = stokes.get<int>("max_inner_iterations", settings.maxInnerIterations);
  if (settings.maxInnerIterations <= 0) stokes.fail("max_inner_iterations", "must be positive");
  settings.innerTolerance = stokes.inRange("inner_tolerance", settings.innerTolerance, 1e-6, 1.0);
  settings.stabilisation = stokes.inRange("pressure_stabilisation", settings.stabilisation, 0.0, 10.0);
  if (stokes.has("wall_box")) {
    const ParamNode box = stokes.child("wall_box");
    const auto lo = box.vector("min", static_cast<std::size_t>(scene.dimension));
    const auto hi = box.vector("max", static_cast<std::size_t>(scene.dimension));
    settings.wallBox = true;
    for (int a = 0; a < scene.dimension; ++a) {
      const auto k = static_cast<std::size_t>(a);
      settings.wallMin[a] = lo[k];
      settings.wallMax[a] = hi[k];
      if (!(hi[k] > lo[k])) box.fail("max", "must exceed min on every axis");
    }
  }
  settings.extrapolateWallPressure =
      stokes.choice("wall_pressure", "unknown", {"unknown", "extrapolated"}) == "extrapolated";
  settings.mirroredWallVelocity =
      stokes.choice("wall_velocity", "prescribed", {"prescribed", "mirrored"}) == "mirrored";
  if (settings.mirroredWallVelocity && !settings.wallBox)
    stokes.fail("wall_velocity",
                "mirrored needs time.stokes.wall_box (the box whose faces the wall velocities are mirrored across)");
  // with mirrored wall velocities the box gives the faces to mirror across; the viscous block keeps the
  // wall particles' own velocities (the wall-distance extrapolation with it: L2 5.2 % against 5.1 %, README)
  settings.wallDistanceViscosity = settings.wallBox && !settings.mirroredWallVelocity;
  settings.gradientCorrection = stokes.get<bool>("gradient_correction", false);
  if (settings.gradientCorrection && (settings.extrapolateWallPressure || settings.mirroredWallVelocity))
    stokes.fail("gradient_correction", "is implemented with wall_pressure: unknown and wall_velocity: prescribed only");
  settings.viscosityMean =
      viscosityMeanNamed(stokes.choice("viscosity_mean", "arithmetic", {"arithmetic", "harmonic"}));
  const bool midpoint = stokes.choice("advection", "midpoint", {"midpoint", "euler"}) == "midpoint";
  // time.courant applies to h / |v|; its solver-wide default is 0.3, the Stokes default 0.25.
  const double courantScale = time.has("courant") ? 1.0 : 0.25 / scene.time.courant;
  const double shifting = stokes.inRange("shifting", 0.0, 0.0, 10.0);
  return std::make_unique<StokesFlow>(settings, midpoint, courantScale, shifting);
}

}  // namespace sph
