// SimulationStepEnd: the end of a step in one collective. Each rank's share of the step limit,
// the failure flags, the census after a migration, the largest h, the time series' values and
// the run loop's stop vote go into one StepTotals reduction (src/parallel/StepReduction.cpp);
// the checks and the new step limit follow from its result, the same on every rank.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <type_traits>

#include "sph/Simulation.hpp"

namespace sph {

std::size_t Simulation::firstNonFinite(const char*& problem) const {
  // The failing particle of smallest id on this rank (so the diagnosis is the same on any rank count).
  const bool hasEnergy = fluid_.has(Field::InternalEnergy);
  std::size_t first = fluid_.nOwned;
  problem = nullptr;
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
    const bool finite = std::isfinite(fluid_.pos[i].x + fluid_.pos[i].y + fluid_.pos[i].z) &&
                        std::isfinite(fluid_.vel[i].x + fluid_.vel[i].y + fluid_.vel[i].z) &&
                        std::isfinite(fluid_.rho[i]) && (!hasEnergy || std::isfinite(fluid_.u[i])) &&
                        std::isfinite(fluid_.pressure[i]);
    if (finite && fluid_.rho[i] > 0 && !(hasEnergy && fluid_.u[i] < 0)) continue;
    if (first < fluid_.nOwned && fluid_.id[first] < fluid_.id[i]) continue;
    first = i;
    problem = !finite                ? "a non-finite position, velocity, density, energy or pressure"
              : !(fluid_.rho[i] > 0) ? "a non-positive density"
                                     : "a negative internal energy";
  }
  return first;
}

void Simulation::driftBounds(double& driftSpeed, double& acceleration) {
  // As KickDriftKick::beginStep drifts: x += dt (v + dt/2 a + every drift correction), fluid only.
  const StateLayout& layout = fluid_.layout();
  std::vector<const std::vector<Vec3>*> corrections;
  for (Field f : layout.driftCorrections)
    visitCoreField(fluid_, f, [&](auto& column) {
      if constexpr (std::is_same_v<std::decay_t<decltype(column)>, std::vector<Vec3>>) corrections.push_back(&column);
    });
  if (corrections.size() != layout.driftCorrections.size()) {  // not a vector field: no bound
    driftSpeed = acceleration = INFINITY;
    return;
  }
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
    if (fluid_.isBoundary[i]) continue;
    Vec3 drift = fluid_.vel[i];
    for (const auto* c : corrections) drift = drift + (*c)[i];
    for (int e : layout.extraDriftCorrections) {
      const double* c = &fluid_.extra[static_cast<std::size_t>(e)][3 * i];
      drift = drift + Vec3{c[0], c[1], c[2]};
    }
    driftSpeed = std::max(driftSpeed, norm(drift));
    acceleration = std::max(acceleration, norm(fluid_.accel[i]));
  }
  if (!std::isfinite(driftSpeed) || !std::isfinite(acceleration)) driftSpeed = acceleration = INFINITY;
}

void Simulation::finishStep(bool migrated) {
  StepTotals local;
  const char* problem = nullptr;
  const std::size_t first = firstNonFinite(problem);
  local.flags[StepTotals::NonFinite] = first < fluid_.nOwned ? 1 : 0;
  local.flags[StepTotals::NeighbourFailure] = neighbourFailure_.empty() ? 0 : 1;
  // The votes only read the state (a non-finite one too: it is then reported, the vote unused).
  const TimeStepVote vote = localVote(1.0);
  local.dt = vote.dt;
  local.rank = rank_;
  std::snprintf(local.limit, sizeof local.limit, "%s", vote.limit.c_str());
  if (migrated) {
    local.census[0] = fluid_.nOwned;
    for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
      local.census[1] += fluid_.id[i];
      local.census[2] += fluid_.id[i] * fluid_.id[i];  // wraps modulo 2^64, as ParticleExchange::census
    }
  }
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
    local.hMax = std::max(local.hMax, fluid_.h[i]);
    local.hMinNegated = std::max(local.hMinNegated, -fluid_.h[i]);
  }
  // A rebalancing check due at the end of this step (without a skin: with one it waits for a rebuild).
  workInTotals_ = scene_.decomposition.rebalanceEvery > 0 && ranks_ > 1 &&
                  step_ % scene_.decomposition.rebalanceEvery == 0 && !(scene_.neighbours.skin > 0.0);
  if (workInTotals_) {
    for (std::size_t i = 0; i < fluid_.nOwned; ++i)
      local.workSum += 1.0 + static_cast<double>(neighbours_.offset[i + 1] - neighbours_.offset[i]);
    local.workMax = local.workSum;
  }
  if (!stokes_ && !integrator_.hasImplicitTerms()) driftBounds(local.maxDriftSpeed, local.maxAcceleration);
  if (options_.writeOutput)  // timeseries.csv: largest fluid speed, kinetic energy
    for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
      if (fluid_.isBoundary[i]) continue;
      const double v2 = norm2(fluid_.vel[i]);
      local.maxSpeed2 = std::max(local.maxSpeed2, v2);
      local.kineticEnergy += 0.5 * fluid_.mass[i] * v2;
    }
  // The run loop's vote: a signal (SIGTERM, SIGUSR1 from Slurm) or the wall-clock budget (2), rank
  // 0's decision that a progress line is due (time.progress_seconds of wall clock since the last
  // one), and the watchdog's alarm (a particle of this rank too fast or outside the domain).
  const double now = MPI_Wtime();
  local.flags[StepTotals::StopRequest] = stopRequested() ? 1 : 0;
  if (options_.wallClockLimit > 0 && segmentWallStart_ >= 0 && now - segmentWallStart_ > options_.wallClockLimit)
    local.flags[StepTotals::StopRequest] = 2;
  if (rank_ == 0 && !options_.quiet && now - lastProgressWall_ >= scene_.time.progressSeconds)
    local.flags[StepTotals::ProgressDue] = 1;
  local.flags[StepTotals::WatchdogAlarm] = watchdog_.localAlarm(fluid_) ? 1 : 0;

  stepTotals_ = reduceStepTotals(local, comm_);
  const StepTotals& global = stepTotals_;
  hMaxKnown_ = true;
  driftBoundKnown_ = !stokes_ && !integrator_.hasImplicitTerms();
  if (migrated) {
    const ParticleCensus now{global.census[0], global.census[1], global.census[2]};
    if (!(now == census_))  // every rank sees it: name the per-rank counts (collective) and throw
      exchange_.checkCensus(fluid_, census_, "migration", step_);
  }
  if (global.flags[StepTotals::NonFinite] || global.flags[StepTotals::NeighbourFailure])
    reportFailure(global, first, problem);
  limit_.dt = global.dt;
  limit_.limit = std::string(global.limit, strnlen(global.limit, sizeof global.limit));
}

void Simulation::reportFailure(const StepTotals& global, std::size_t first, const char* problem) const {
  std::ostringstream msg;
  if (global.flags[StepTotals::NeighbourFailure]) {  // the first failing rank's message (the search's own words)
    const std::string what = firstAcrossRanks(comm_, !neighbourFailure_.empty(), static_cast<std::uint64_t>(rank_),
                                              "on rank " + std::to_string(rank_) + ": " + neighbourFailure_);
    msg << "the neighbour search failed in step " << step_ << " (t = " << time_ << " " << scene_.units.time
        << " at its end) " << what;
    throw CollectiveError(msg.str());
  }
  const bool have = first < fluid_.nOwned;
  const std::string where =
      firstAcrossRanks(comm_, have, have ? fluid_.id[first] : 0,
                       have ? std::string(problem) + " on " + describeParticle(fluid_, first, rank_, scene_) : "");
  msg << "the run blew up at step " << step_ << ", t = " << time_ << " " << scene_.units.time << ": " << where;
  throw CollectiveError(msg.str());
}

}  // namespace sph
