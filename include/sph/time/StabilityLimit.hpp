// StabilityLimit: the measured stable Courant number of each kernel with the kick-drift-kick
// leap-frog, and the check of a fixed step against the stable step predicted from it at t = 0.
#pragma once
#include <string>

#include "sph/io/Params.hpp"
#include "sph/io/SceneConfig.hpp"
#include "sph/physics/PhysicsTerm.hpp"

namespace sph {

/// The largest Courant number, on the kernel's acoustic and viscous CFL votes (the votes scaled by
/// the kernel gradient length) at t = 0, with which a fixed kick-drift-kick step completes the seed
/// Sod tube (cases/sod_*.yaml: 400 particles, h = 0.015 m, alpha = 1, beta = 2, t = 0.2 s), measured
/// by benchmarks/stable_steps.py (table in README, 'Time step') and rounded down; a mixed pair takes
/// the smaller of its two kernels'. It accounts for the leap-frog's own bound and for the growth of
/// the viscous signal speed when the shock forms, which the t = 0 votes cannot see.
double stableCourantNumber(const KernelPair& kernel);

/// The adaptive Courant numbers measured clean on the seed Sod for the kernel (the same script):
/// time.courant above it prints a warning at start-up.
double cleanAdaptiveCourant(const KernelPair& kernel);

/// `time.stability_check` (default true): false skips the t = 0 check of a fixed step (for
/// measuring stable steps); the run still stops a step that exceeds the Courant-1 limit later.
bool readStabilityCheck(const ParamNode& root);

/// Throws SceneError (key time.dt) when a fixed step exceeds the predicted stable step `stable`
/// (the votes with the CFL votes scaled by stableCourantNumber); `courantOne` is the plain limit.
void checkFixedStepAtStart(const SceneConfig& scene, const TimeStepVote& stable, const TimeStepVote& courantOne,
                           double gradientLength);

}  // namespace sph
