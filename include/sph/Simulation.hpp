// Simulation: one run of a scene on a communicator: set-up (scene, declared state, particles,
// decomposition, physics terms), the step (integrator, exchange, derivatives, step limits), the run
// loop with its snapshots, progress output and summary, and restarts. The integrator lives in
// src/time/, the analyses (steady state, errors against exact solutions) in src/analysis/.
#pragma once
#include <mpi.h>

#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sph/analysis/ExactRiemann.hpp"
#include "sph/analysis/SteadyState.hpp"
#include "sph/analysis/Watchdog.hpp"
#include "sph/core/GatheredParticles.hpp"
#include "sph/core/Particles.hpp"
#include "sph/io/Params.hpp"
#include "sph/io/SceneConfig.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/parallel/Exchange.hpp"
#include "sph/parallel/StepReduction.hpp"
#include "sph/physics/PhysicsTerm.hpp"
#include "sph/time/KickDriftKick.hpp"

namespace sph {

class StokesFlow;  // time.integrator: stokes (sph/time/StokesIntegrator.hpp)

/// A fixed time step above the stability limit met during the run (raised on every rank).
class StabilityLimitError : public CollectiveError {
 public:
  using CollectiveError::CollectiveError;
};

struct RunOptions {
  std::string outputDirectory;  ///< overrides output.directory when not empty
  bool writeOutput = true;      ///< snapshots, used parameters and error files
  bool quiet = false;           ///< no progress lines
  std::string restartFrom{};    ///< a snapshot file, or a directory (its newest complete snapshot)
  double wallClockLimit =
      0.0;  ///< seconds of wall time after which a checkpoint is written and the run stops (0: none)
};

/// Set by the signal handlers of the program (SIGTERM, SIGUSR1): the run checkpoints and stops.
void requestStop(int signal);
bool stopRequested();

/// The newest complete snapshot (snapshot_NNNN.h5, readable) in `directory`; SceneError if none.
std::string newestSnapshot(MPI_Comm comm, const std::string& directory);

struct RunSummary {
  long steps = 0;     ///< the step count reached (continues through restarts)
  long stepsRun = 0;  ///< steps taken by this invocation (the segment of a restart chain)
  double time = 0.0;
  double wallSeconds = 0.0;       ///< wall time of this invocation (goes with stepsRun)
  double wallSecondsTotal = 0.0;  ///< wall time summed over the segments of a restart chain (goes with steps)
  int segments = 1;               ///< invocations of the chain so far, this one included (1: no restart)
  double exchangeSeconds = 0.0;
  std::uint64_t particles = 0;
  std::uint64_t pairs = 0;     ///< neighbour pairs summed over steps and ranks
  double peakMemoryMiB = 0.0;  ///< largest resident set over the ranks
  std::string lastLimit;
  double smallestLimit = 0.0;  ///< smallest stability limit met over the run
  std::string smallestLimitName;
  bool interrupted = false;    ///< stopped by a signal or the wall-clock limit after writing a checkpoint
  bool steadyReached = false;  ///< stopped because the velocity field stopped changing
  double steadyChange = 0.0;   ///< relative change of the velocity field over the last window
  bool hasErrors = false;
  L1Errors errors{};
};

class Simulation {
 public:
  /// Build the run from a scene (reads every section, refuses unknown keys and unstable steps).
  Simulation(MPI_Comm comm, ParamTree& params, RunOptions options = {});
  ~Simulation();

  /// Run to the end time; returns the summary (identical on every rank).
  RunSummary run();
  /// Advance one step (exposed for tests).
  void step();

  const SceneConfig& scene() const { return scene_; }
  const Particles& fluid() const { return fluid_; }
  double time() const { return time_; }
  long stepCount() const { return step_; }
  double currentDt() const { return dt_; }
  const TimeStepVote& stabilityLimit() const { return limit_; }
  const TimeStepVote& smallestStabilityLimit() const { return minLimit_; }
  long rebalanceCount() const { return rebalances_; }
  const Decomposition& decomposition() const { return *decomposition_; }
  /// Every rank's owned fluid particles on rank 0, sorted by id (empty on other ranks).
  GatheredParticles gather() const;
  /// L1 errors against the exact Riemann solution (scene must have analysis.riemann); rank 0 valid.
  L1Errors riemannErrors() const;

 private:
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  RunOptions options_;
  SceneConfig scene_;
  std::string usedParametersYaml_;
  Particles fluid_;
  std::unique_ptr<Decomposition> decomposition_;
  ParticleExchange exchange_;
  NeighbourList neighbours_;
  std::vector<std::unique_ptr<PhysicsTerm>> terms_;
  KickDriftKick integrator_;
  StokesFlow* stokes_ = nullptr;  ///< time.integrator: stokes: the Stokes solve (a term in terms_), else null
  /// One Stokes-regime step: advect with the Stokes velocity, solve where the particles land (StokesAdvection.cpp).
  void advanceStokes();
  double gradientLength_ = 1.0;
  bool stabilityCheck_ = true;  ///< time.stability_check: the t = 0 check of a fixed step
  ParticleCensus census_;
  double time_ = 0.0, dt_ = 0.0;
  long step_ = 0;
  TimeStepVote limit_;
  TimeStepVote minLimit_;  ///< smallest stability limit met so far
  int snapshotIndex_ = 0;
  // Restart chains: the wall time and invocation count of the earlier segments (from the restart
  // snapshot's RestartWallTime, RestartSegments), and MPI_Wtime at the start of this one's run()
  // (-1 before run(); MPI_Wtime itself may start at 0).
  double wallBefore_ = 0.0;
  int segmentsBefore_ = 0;
  double segmentWallStart_ = -1.0;
  double nextOutputTime_ = 0.0;
  std::uint64_t pairsTotal_ = 0;
  bool steadyReached_ = false;
  bool restarted_ = false;
  double steadyChange_ = 1.0;
  SteadyStateDetector steady_;

  /// Build the terms of the scene's `physics` section, sorted by stage, plus the hooks the scene's
  /// settings imply (variable smoothing lengths), and collect their state declarations.
  std::shared_ptr<const StateLayout> buildTerms(ParamNode root);
  void buildParticles(ParamNode root);
  /// The scene's decomposition for these positions and work weights (the same on every rank).
  std::unique_ptr<Decomposition> makeDecomposition(const std::vector<Vec3>& positions,
                                                   const std::vector<double>& weights) const;
  /// Every rebalance_every steps: if the work imbalance passes the threshold, decompose afresh.
  /// `beforeRebuild`: called in a step between the drift and the rebuild of the neighbour lists
  /// (neighbours.skin > 0), which then follow at once.
  void rebalanceIfNeeded(bool beforeRebuild = false);
  bool rebalanceDue_ = false;  ///< neighbours.skin > 0: a rebalancing check waits for the next rebuild
  bool workInTotals_ = false;  ///< the last step's totals hold the work of a rebalancing check
  double lastImbalance_ = 1.0;
  long rebalances_ = 0;
  void restart(const std::string& path);
  /// initial_conditions.derivatives: file: the accelerations, rates and stability limit of the
  /// snapshot the particles were read from, so the run continues it as --restart would (from t = 0).
  void adoptDerivativesFrom(const std::string& path);
  std::string initialConditionFile_;  ///< builder: file: the file read, else empty
  double lastGoodTime_ = 0.0;
  long lastGoodStep_ = 0;
  Particles lastGood_;    ///< the owned particles before the step in progress (written if it blows up)
  RunWatchdog watchdog_;  ///< conservation, speed and domain checks at a cadence (src/analysis/Watchdog.cpp)
  /// The neighbour search failed on this rank (message): reported by every rank in the step's totals.
  std::string neighbourFailure_;
  /// Halo exchange and neighbour lists for the current positions (collective). With
  /// neighbours.skin > 0 and `rebuild` false: the halo's Kinematics fields refreshed and the kept
  /// candidate lists re-evaluated instead.
  void buildNeighbours(bool rebuild = true);
  /// Verlet lists (neighbours.skin > 0): the candidate pairs, and the owned particles' positions and
  /// smoothing lengths when they were built.
  NeighbourList candidates_;
  std::vector<Vec3> positionsAtBuild_;
  std::vector<double> hAtBuild_;
  std::vector<Vec3> stokesShift_;  ///< the Stokes advection's particle shifts (StokesAdvection.cpp), kept between steps
  bool neighboursValid_ = false;
  long neighbourBuilds_ = 0;
  /// neighbours.skin > 0: whether the candidate lists may miss a pair, 2 max|x - x_build| +
  /// support max(h - h_build) >= skin, or a particle crossed a reflective edge (one collective).
  bool neighboursStale();
  /// neighbours.skin > 0: the largest displacement of a particle since the last migration, from
  /// neighboursStale (the same on every rank); infinity where unknown.
  double displacementSinceMigration_ = std::numeric_limits<double>::infinity();
  /// buildNeighbours plus the halo's densities: the state the implicit half step at the start of a
  /// step expects, after a restart or a rebalancing (collective).
  void buildImplicitNeighbours();
  void computeDerivatives(bool rebuildNeighbours = true);
  /// The context the physics terms compute in (halo refresh and rank sums bound to this run).
  PhysicsContext physicsContext();
  /// Half a step of every term integrated implicitly (after each half kick; collective).
  void implicitHalfStep(double halfStep);
  /// Every term's vote, reduced over the ranks; cflScale multiplies the kernel gradient length the CFL votes use.
  TimeStepVote collectLimit(double cflScale = 1.0);
  /// This rank's vote (no collective).
  TimeStepVote localVote(double cflScale);
  double chooseDt();
  /// The end of a step: the one collective of StepTotals (src/parallel/StepReduction.cpp), then
  /// the census check when the step migrated, the finite check, the new step limit; the run loop
  /// reads the stop vote and the time series' values from stepTotals_.
  void finishStep(bool migrated);
  StepTotals stepTotals_;
  /// The largest smoothing length over the ranks at the end of the last step, for the next halo
  /// build (h changes only in the derivatives); used once, then reduced afresh.
  bool hMaxKnown_ = false;
  /// The largest |v + drift corrections| and |a| of the last step's totals bound the next drift (no
  /// implicit terms, not Stokes): dt (v + c) + dt^2/2 a; used once by the next step's migration.
  bool driftBoundKnown_ = false;
  void driftBounds(double& driftSpeed, double& acceleration);
  /// The owned particle of smallest id whose state is not finite or not physical (nOwned: none), and why.
  std::size_t firstNonFinite(const char*& problem) const;
  /// After the step's totals said a rank failed: name the failure on every rank and throw.
  [[noreturn]] void reportFailure(const StepTotals& global, std::size_t first, const char* problem) const;
  void writeSnapshotNow();
  void writeTextFile(const std::string& name, const std::string& text) const;
  /// A progress line on rank 0: step, time with the % of the end time done, step size and limit,
  /// throughput and the ETA (from the simulated-time rate of this invocation so far).
  void printProgress(double wallStart, long firstStep);
  double runStartTime_ = 0.0;      ///< simulated time at the start of this invocation (for the ETA)
  double lastProgressWall_ = 0.0;  ///< MPI_Wtime of the last progress line (rank 0)
  bool progressDue_ = false;       ///< time.progress_seconds passed: decided by rank 0, shared in the stop vote
  // The run loop (RunLoop.cpp), in the order a run calls them.
  void openOutputs();
  void printStart() const;
  /// step() with the failure handling: the last good state (or the state at a refused fixed step) is written.
  void stepOrWriteLastGoodState();
  /// The watchdog's check when due; on a failure the last state that passed is written, then it throws.
  void watchOrWriteLastGoodState(bool due);
  /// A signal or the wall-clock limit: checkpoint; true when the run must stop here. The vote came
  /// with the step's totals, with rank 0's decision whether a progress line is due (progressDue_)
  /// and the watchdog's alarm of any rank (RunWatchdog::localAlarm).
  bool checkpointIfStopRequested();
  /// Steady-state sampling and checks due at this step; true when the flow is steady.
  bool steadyStateReached();
  /// Whether a snapshot is due at this step (advances the next output time).
  bool snapshotDue();
  RunSummary finishRun(double wallStart, long firstStep);
  void printSummary(const RunSummary& summary) const;
  void writeErrors(const RunSummary& summary) const;
  /// Append this step's global diagnostics (max speed, kinetic energy, step limit) to timeseries.csv.
  void recordTimeSeries();
  std::unique_ptr<std::ofstream> timeseries_;  ///< rank 0 only
};

}  // namespace sph
