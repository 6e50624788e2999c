// StepReduction: the one collective that ends a step. Each rank's share of every global decision
// the step and the run loop take after it (the step limit and the name of what sets it, the
// failure flags, the particle census after a migration, the largest smoothing length for the next
// halo and the smallest for the cell grid, the time series' largest speed and kinetic energy, stop requests, rank 0's
// progress decision, the watchdog's alarm) packed in one struct and combined by one MPI_Allreduce with a user operation
// (MPI 4.0 standard, section 6.9.5, "User-Defined Reduction Operations").
#pragma once
#include <mpi.h>

#include <cstdint>
#include <limits>

namespace sph {

struct StepTotals {
  /// Flags combined by the maximum.
  enum Flag { NonFinite, NeighbourFailure, StopRequest, ProgressDue, WatchdogAlarm, kFlags };

  // The smallest step limit with its rank and name (as MPI_MINLOC: of equal limits the lower rank's).
  double dt = std::numeric_limits<double>::infinity();
  int rank = 0;
  char limit[64] = {0};
  // Maxima.
  int flags[kFlags] = {0, 0, 0, 0, 0};
  double hMax = 0.0;
  double hMinNegated = -std::numeric_limits<double>::infinity();  ///< -(smallest h), so that it too is a maximum
  double maxSpeed2 = 0.0;                                         ///< largest squared fluid speed (timeseries.csv)
  /// The next drift of a moved particle is dt (v + corrections) + dt^2/2 a: the largest |v +
  /// corrections| and |a| bound it before the next step's dt is chosen (KickDriftKick::beginStep).
  double maxDriftSpeed = 0.0, maxAcceleration = 0.0;
  double workMax = 0.0;  ///< a rebalancing check's largest work of a rank (1 + pairs per particle)
  // Sums: the kinetic energy in rank order (the operation is declared non-commutative, so the ranks'
  // partial sums are added in the order of the ranks, the same in every run on that rank count);
  // the census as unsigned 64-bit sums (modulo 2^64, as ParticleExchange::census).
  double kineticEnergy = 0.0;
  double workSum = 0.0;                 ///< and the total work (integers: the sum is exact in any order)
  std::uint64_t census[3] = {0, 0, 0};  ///< count, sum of ids, sum of squared ids
};

/// The totals of `local` over the ranks of `comm` (collective: one MPI_Allreduce).
StepTotals reduceStepTotals(const StepTotals& local, MPI_Comm comm);

}  // namespace sph
