// Simulation: set-up of a run from its scene (terms, declared state, particles, decomposition)
// and one step: integrator halves, migration, neighbours, derivatives, step limits, checks.
#include "sph/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sph/physics/HydroTerms.hpp"
#include "sph/physics/SmoothingLength.hpp"
#include "sph/scenes/InitialConditions.hpp"
#include "sph/time/StabilityLimit.hpp"
#include "sph/time/StokesIntegrator.hpp"

namespace sph {

Simulation::Simulation(MPI_Comm comm, ParamTree& params, RunOptions options)
    : comm_(comm), options_(std::move(options)), exchange_(comm), steady_(comm, scene_) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  ParamNode root = params.root();
  scene_ = parseSceneConfig(root, params.source());
  stabilityCheck_ = readStabilityCheck(root);  // time.stability_check (src/time/StabilityLimit.cpp)
  if (!options_.outputDirectory.empty()) scene_.output.directory = options_.outputDirectory;
  gradientLength_ = kernelGradientLength(scene_.kernel.gradient, scene_.dimension);
  fluid_ = Particles(buildTerms(root));
  bool implicit = false;
  for (const auto& term : terms_) implicit = implicit || term->integratesImplicitly();
  if (implicit) integrator_ = KickDriftKick([this](double halfStep) { implicitHalfStep(halfStep); });

  buildParticles(root);
  const ParamNode initialConditions = root.child("initial_conditions");
  const bool derivativesFromFile = initialConditions.choice("derivatives", "compute", {"compute", "file"}) == "file";
  if (derivativesFromFile && initialConditionFile_.empty())
    initialConditions.fail("derivatives",
                           "is 'file', but the particles were not read from a file (initial_conditions.builder: file)");
  watchdog_ = RunWatchdog(comm_, parseWatchdogConfig(root), scene_, terms_);  // reads `watchdog`
  params.checkAllUsed();
  PeriodicBox box;
  box.lo = scene_.domainMin;
  box.hi = scene_.domainMax;
  for (int a = 0; a < 3; ++a) {
    box.periodic[a] = scene_.periodic[a];
    box.reflective[a] = scene_.reflective[a];
  }
  exchange_.setPeriodicBox(box);
  usedParametersYaml_ = params.usedAsYaml();

  census_ = exchange_.census(fluid_);
  nextOutputTime_ = scene_.output.everyTime;
  if (!options_.restartFrom.empty()) {
    restart(options_.restartFrom);  // the stored derivatives and step limit continue the run exactly
    return;
  }
  if (derivativesFromFile) {
    try {
      adoptDerivativesFrom(initialConditionFile_);  // the file's derivatives and step limit continue its run
    } catch (const std::runtime_error& e) {
      initialConditions.fail("derivatives", std::string("is 'file', but ") + e.what());
    }
  } else {
    computeDerivatives();
    limit_ = collectLimit();
    minLimit_ = limit_;
  }
  // A fixed step above the predicted stable step (the measured stable Courant number of the kernel
  // on its CFL votes, src/time/StabilityLimit.cpp) is refused before anything is written.
  if (stabilityCheck_ && scene_.time.mode == TimeConfig::Mode::Fixed) {
    // With the file's derivatives the terms have not voted here: scale the file's limit as a whole.
    TimeStepVote stable = limit_;
    if (derivativesFromFile) stable.dt *= stableCourantNumber(scene_.kernel);
    else stable = collectLimit(stableCourantNumber(scene_.kernel));
    checkFixedStepAtStart(scene_, stable, limit_, gradientLength_);
  }
  if (scene_.time.mode == TimeConfig::Mode::Adaptive && scene_.time.courant > cleanAdaptiveCourant(scene_.kernel) &&
      rank_ == 0 && !options_.quiet)
    std::fprintf(stderr,
                 "sph: warning: time.courant = %g is above %g, the largest Courant number measured clean for kernel "
                 "'%s' on the seed Sod tube (README, 'Time step')\n",
                 scene_.time.courant, cleanAdaptiveCourant(scene_.kernel), scene_.kernel.describe().c_str());
}

Simulation::~Simulation() = default;

std::shared_ptr<const StateLayout> Simulation::buildTerms(ParamNode root) {
  // Physics terms: `physics` is a map from term name to its parameters.
  const ParamNode physics = root.child("physics");
  if (physics.keys().empty())
    root.fail("physics", "must be a map from physics term to its parameters, e.g. {summation_density: {}}");
  for (const auto& name : physics.keys()) {
    try {
      terms_.push_back(makePhysicsTerm(name, physics.section(name), scene_));
    } catch (const std::invalid_argument& e) {
      const auto known = physicsTermNames();
      const bool isKnown = std::find(known.begin(), known.end(), name) != known.end();
      physics.fail(name, e.what() + (isKnown ? std::string() : didYouMean(name, known)));
    }
  }
  if (scene_.smoothing.mode == SmoothingLengthConfig::Mode::Variable)
    terms_.push_back(std::make_unique<VariableSmoothingLength>(scene_.smoothing.eta));
  if (auto stokes = makeStokesFlow(root, scene_)) {  // time.integrator: stokes: the solve runs after the forces
    stokes_ = stokes.get();
    terms_.push_back(std::move(stokes));
  }
  // Stages run in order Density, EquationOfState, Force, Update; keep the scene's order within a stage.
  std::stable_sort(terms_.begin(), terms_.end(), [](const auto& a, const auto& b) { return a->stage() < b->stage(); });
  fuseHydroForceTerms(terms_);  // consecutive pressure, viscosity and energy terms: one neighbour walk
  StateDeclaration state;
  for (auto& term : terms_) {
    state.beginTerm(term->name());
    try {
      term->declareState(state, scene_);
    } catch (const std::invalid_argument& e) {
      if (physics.has(term->name())) physics.fail(term->name(), e.what());
      throw SceneError(e.what());
    }
  }
  if (scene_.riemann.enabled) state.uses(Field::InternalEnergy);  // the analysis compares e with the exact solution
  // The lists keep of W_ij what the terms read (a Verlet list's candidates keep no W: the refresh
  // evaluates it at each step's positions).
  auto reads = [&](PhysicsTerm::KernelValues what) {
    return std::any_of(terms_.begin(), terms_.end(),
                       [&](const auto& term) { return term->kernelValuesRead() == what; });
  };
  neighbours_.storesW = reads(PhysicsTerm::KernelValues::PerPair);
  neighbours_.sumsDensity = reads(PhysicsTerm::KernelValues::DensitySums);
  candidates_.storesW = false;
  return state.layout();
}

void Simulation::buildParticles(ParamNode root) {
  // Every rank builds the same initial particles; each keeps those its slab owns.
  const InitialParticles all = buildInitialConditions(root.child("initial_conditions"), scene_);
  initialConditionFile_ = all.sourceFile;
  decomposition_ = makeDecomposition(all.pos, std::vector<double>(all.size(), 1.0));
  const int d = scene_.dimension;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (decomposition_->owner(all.pos[k]) != rank_) continue;
    const std::size_t i = fluid_.size();
    fluid_.resize(i + 1);
    fluid_.id[i] = k;
    fluid_.pos[i] = all.pos[k];
    fluid_.vel[i] = fluid_.velPred[i] = all.vel[k];
    fluid_.mass[i] = all.mass[k];
    fluid_.rho[i] = all.rho[k];
    if (fluid_.has(Field::InternalEnergy)) fluid_.u[i] = all.u[k];
    if (fluid_.has(Field::PredictedInternalEnergy)) fluid_.uPred[i] = all.u[k];
    if (fluid_.has(Field::HalfStepDensity)) fluid_.rhoHalf[i] = all.rho[k];
    fluid_.material[i] = all.material[k];
    fluid_.isBoundary[i] = all.isBoundary[k];
    if (all.h[k] > 0)
      fluid_.h[i] = all.h[k];  // set by the builder (the smoothing lengths of an initial-condition file)
    else if (scene_.smoothing.mode == SmoothingLengthConfig::Mode::Constant || scene_.smoothing.value > 0)
      fluid_.h[i] = scene_.smoothing.value;
    else fluid_.h[i] = scene_.smoothing.eta * std::pow(all.mass[k] / all.rho[k], 1.0 / d);
  }
  fluid_.nOwned = fluid_.size();
}

std::unique_ptr<Decomposition> Simulation::makeDecomposition(const std::vector<Vec3>& positions,
                                                             const std::vector<double>& weights) const {
  const DecompositionConfig& cfg = scene_.decomposition;
  if (cfg.type == "metis") {
    CoarseGrid grid;
    grid.lo = scene_.domainMin;
    grid.hi = scene_.domainMax;
    grid.dimension = scene_.dimension;
    for (int a = 0; a < scene_.dimension; ++a) grid.cells[a] = cfg.cells;
    return std::make_unique<CellMapDecomposition>(metisPartition(grid, ranks_, positions, weights));
  }
  std::vector<double> along(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) along[k] = positions[k][cfg.axis];
  return std::make_unique<SlabDecomposition>(SlabDecomposition::balanced(cfg.axis, ranks_, along, weights));
}

void Simulation::rebalanceIfNeeded(bool beforeRebuild) {
  // Work per rank: particles plus neighbour pairs of the last force evaluation (LAMMPS `balance`-like).
  const std::size_t n = fluid_.nOwned;
  double work = 0.0;
  std::vector<double> weights(n);
  for (std::size_t i = 0; i < n; ++i) {
    weights[i] = 1.0 + static_cast<double>(neighbours_.offset[i + 1] - neighbours_.offset[i]);
    work += weights[i];
  }
  double sum = 0.0, largest = 0.0;
  if (workInTotals_ && !beforeRebuild) {  // came with the step's totals (the same lists)
    sum = stepTotals_.workSum;
    largest = stepTotals_.workMax;
  } else {
    MPI_Allreduce(&work, &sum, 1, MPI_DOUBLE, MPI_SUM, comm_);
    MPI_Allreduce(&work, &largest, 1, MPI_DOUBLE, MPI_MAX, comm_);
  }
  workInTotals_ = false;
  lastImbalance_ = sum > 0 ? largest * ranks_ / sum : 1.0;
  if (lastImbalance_ <= scene_.decomposition.imbalance) return;
  // Every rank gets every position and weight, and builds the same new decomposition.
  std::vector<double> mine(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    mine[4 * i] = fluid_.pos[i].x;
    mine[4 * i + 1] = fluid_.pos[i].y;
    mine[4 * i + 2] = fluid_.pos[i].z;
    mine[4 * i + 3] = weights[i];
  }
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(ranks_)), displs(static_cast<std::size_t>(ranks_), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  for (int r = 1; r < ranks_; ++r)
    displs[static_cast<std::size_t>(r)] =
        displs[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
  std::vector<double> all(static_cast<std::size_t>(displs.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, comm_);
  std::vector<Vec3> positions(all.size() / 4);
  std::vector<double> allWeights(all.size() / 4);
  for (std::size_t k = 0; k < positions.size(); ++k) {
    positions[k] = Vec3{all[4 * k], all[4 * k + 1], all[4 * k + 2]};
    allWeights[k] = all[4 * k + 3];
  }
  decomposition_ = makeDecomposition(positions, allWeights);
  exchange_.migrate(fluid_, *decomposition_);
  exchange_.checkCensus(fluid_, census_, "rebalancing", step_);
  neighboursValid_ = false;  // the particles moved between ranks: the next step rebuilds the lists
  // the implicit half step at the start of the next step works on the current neighbour lists
  if (integrator_.hasImplicitTerms() && !beforeRebuild) buildImplicitNeighbours();
  ++rebalances_;
  if (rank_ == 0 && !options_.quiet)
    std::printf("rebalanced at step %ld (work imbalance %.3f > %.3f): %s\n", step_, lastImbalance_,
                scene_.decomposition.imbalance, decomposition_->describe().c_str());
}

bool Simulation::neighboursStale() {
  // flag, D, growth, invalid lists
  double local[4] = {neighboursValid_ ? 0.0 : 1.0, 0.0, 0.0, neighboursValid_ ? 0.0 : 1.0}, global[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < fluid_.nOwned && neighboursValid_; ++i) {
    local[1] = std::max(local[1], norm(fluid_.pos[i] - positionsAtBuild_[i]));
    local[2] = std::max(local[2], fluid_.h[i] - hAtBuild_[i]);
    for (int a = 0; a < scene_.dimension; ++a)  // the mirror back into the box happens at migration
      if (scene_.reflective[a] && (fluid_.pos[i][a] < scene_.domainMin[a] || fluid_.pos[i][a] > scene_.domainMax[a]))
        local[0] = 1.0;
  }
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_MAX, comm_);
  // The largest displacement since the lists' build, which followed the last migration: a
  // migration within the neighbour ranks' width exchanges with them only.
  displacementSinceMigration_ = global[3] > 0.0 ? INFINITY : global[1];
  return global[0] > 0.0 || 2.0 * global[1] + scene_.kernel.support() * global[2] >= scene_.neighbours.skin;
}

void Simulation::buildNeighbours(bool rebuild) {
  const double skin = scene_.neighbours.skin;
  if (skin > 0.0 && !rebuild && neighboursValid_) {
    exchange_.updateHalo(fluid_, HaloFields::Kinematics);
    refreshNeighbourList(fluid_, scene_.kernel, scene_.dimension, candidates_, neighbours_);
    return;
  }
  // Halo of other ranks' particles within one kernel support of the largest h (plus the skin).
  // The largest h comes with the last step's totals (h has not changed since), else its own reduction.
  // The smallest h sets the refinement of the cells (NeighbourList.hpp, cellRefinement).
  double hMax = stepTotals_.hMax, hMin = -stepTotals_.hMinNegated;
  if (!hMaxKnown_) {
    double local[2] = {0.0, -std::numeric_limits<double>::infinity()}, global[2];
    for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
      local[0] = std::max(local[0], fluid_.h[i]);
      local[1] = std::max(local[1], -fluid_.h[i]);
    }
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, comm_);
    hMax = global[0];
    hMin = -global[1];
  }
  hMaxKnown_ = false;
  const double reach = scene_.kernel.support() * hMax + skin;
  for (int a = 0; a < scene_.dimension; ++a)
    if (scene_.periodic[a] && scene_.domainMax[a] - scene_.domainMin[a] < 2.0 * reach) {
      const std::string what = "the periodic axis " + std::to_string(a) +
                               " of the domain is shorter than two kernel supports (" + std::to_string(2.0 * reach) +
                               "): make the box longer or h smaller";
      // At step 0 the h is the scene's (smoothing_length, or eta and the spacing): bad input.
      if (step_ == 0) throw SceneError("key 'domain.periodic' in " + scene_.file + ": " + what);
      throw CollectiveError(what);
    }
  exchange_.buildHalo(fluid_, *decomposition_, reach);

  CellGrid grid;
  grid.origin = scene_.domainMin;
  grid.cellSize = reach;
  grid.dimension = scene_.dimension;
  grid.refinement = cellRefinement(hMin, hMax, scene_.dimension);
  // A search that fails on one rank (particles spread far beyond h) must not end that rank alone:
  // it leaves empty lists, the step goes on collectively, and the step's totals report it on every rank.
  try {
    if (skin <= 0.0) {
      buildNeighbourList(fluid_, scene_.kernel, grid, neighbours_);
      return;
    }
    buildNeighbourList(fluid_, scene_.kernel, grid, candidates_, skin);
    refreshNeighbourList(fluid_, scene_.kernel, scene_.dimension, candidates_, neighbours_);
  } catch (const std::runtime_error& e) {
    if (neighbourFailure_.empty()) neighbourFailure_ = e.what();
    for (NeighbourList* list : {&neighbours_, &candidates_}) {
      list->offset.assign(fluid_.nOwned + 1, 0);
      list->index.clear();
      list->W.clear();
      list->G.clear();
      list->selfW.assign(list->sumsDensity ? 0 : fluid_.nOwned, 0.0);
      list->densitySum.assign(list->sumsDensity ? fluid_.nOwned : 0, 0.0);
    }
    if (skin <= 0.0) return;
  }
  positionsAtBuild_.assign(fluid_.pos.begin(), fluid_.pos.begin() + static_cast<long>(fluid_.nOwned));
  hAtBuild_.assign(fluid_.h.begin(), fluid_.h.begin() + static_cast<long>(fluid_.nOwned));
  neighboursValid_ = true;
  ++neighbourBuilds_;
}

void Simulation::buildImplicitNeighbours() {
  buildNeighbours();
  exchange_.updateHalo(fluid_, HaloFields::Thermo);  // the halo's densities, as after computeDerivatives
}

void Simulation::computeDerivatives(bool rebuildNeighbours) {
  buildNeighbours(rebuildNeighbours);
  pairsTotal_ += neighbours_.pairCount();

  PhysicsContext ctx = physicsContext();
  bool thermoSent = false;
  const bool energyRate = fluid_.has(Field::InternalEnergyRate);
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
    fluid_.accel[i] = Vec3{};
    if (energyRate) fluid_.dudt[i] = 0.0;
  }
  for (auto& term : terms_) {
    if (term->stage() >= PhysicsTerm::Stage::Force && !thermoSent) {
      exchange_.updateHalo(fluid_, HaloFields::Thermo);
      thermoSent = true;
    }
    term->compute(ctx);
  }
  for (auto& term : terms_) term->afterForces(ctx);
}

PhysicsContext Simulation::physicsContext() {
  return PhysicsContext{
      fluid_,
      neighbours_,
      scene_,
      gradientLength_,
      [this](std::vector<double>& values, int components) { exchange_.updateHaloField(fluid_, values, components); },
      [this](double local) {
        double global = 0.0;
        MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm_);
        return global;
      },
      [this](std::vector<Vec3>& values) { exchange_.updateHaloVectorField(fluid_, values); },
      [this](std::vector<std::int64_t>& values) {
        MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T, MPI_SUM, comm_);
      }};
}

void Simulation::implicitHalfStep(double halfStep) {
  for (auto& term : terms_)
    if (term->integratesImplicitly()) {
      PhysicsContext ctx = physicsContext();
      term->implicitStep(ctx, halfStep);
    }
}

TimeStepVote Simulation::localVote(double cflScale) {
  PhysicsContext ctx = physicsContext();
  ctx.gradientLength *= cflScale;  // the CFL votes scale with the gradient length
  TimeStepVote local;
  for (const auto& term : terms_)  // in a Stokes run only the flow speed limits the step
    if (!stokes_ || term.get() == static_cast<const PhysicsTerm*>(stokes_)) term->voteTimeStep(ctx, local);
  return local;
}

TimeStepVote Simulation::collectLimit(double cflScale) {
  const TimeStepVote local = localVote(cflScale);
  struct {
    double dt;
    int rank;
  } mine{local.dt, rank_}, best{};
  MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm_);
  // The name of the limit travels from the rank that set it.
  char name[64] = {0};
  if (rank_ == best.rank) std::snprintf(name, sizeof name, "%s", local.limit.c_str());
  MPI_Bcast(name, sizeof name, MPI_CHAR, best.rank, comm_);
  TimeStepVote global;
  global.dt = best.dt;
  global.limit = name;
  return global;
}

double Simulation::chooseDt() {
  double dt = scene_.time.mode == TimeConfig::Mode::Fixed ? scene_.time.dt : scene_.time.courant * limit_.dt;
  if (scene_.time.mode == TimeConfig::Mode::Adaptive && scene_.time.dt > 0) dt = std::min(dt, scene_.time.dt);
  // Land exactly on output times and on the end time.
  double target = scene_.time.end;
  if (scene_.output.everyTime > 0 && nextOutputTime_ < target) target = nextOutputTime_;
  const double remaining = target - time_;
  if (remaining <= dt * (1.0 + 1e-9)) dt = remaining;
  else if (remaining < 2.0 * dt && scene_.time.mode == TimeConfig::Mode::Adaptive) dt = 0.5 * remaining;
  return dt;
}

void Simulation::step() {
  // Keep the state before the step: if the step fails, this is the last good state to write.
  if (scene_.output.lastGoodState) {
    lastGood_.assignOwnedForSnapshot(fluid_);  // what a snapshot of the owned particles needs
  }
  lastGoodTime_ = time_;
  lastGoodStep_ = step_;
  dt_ = chooseDt();
  if (!(dt_ >= scene_.time.dtMin) || !(dt_ > 0)) {
    std::ostringstream msg;
    msg << "time step collapsed at step " << step_ << ", t = " << time_ << " " << scene_.units.time << ": dt = " << dt_
        << " " << scene_.units.time << " is below time.dt_min = " << scene_.time.dtMin << " (limit set by "
        << limit_.limit << ")";
    throw CollectiveError(msg.str());
  }
  bool migrated = false;
  if (stokes_) advanceStokes();  // time.integrator: stokes (src/time/StokesAdvection.cpp)
  else {
    integrator_.beginStep(fluid_, dt_);
    // Particles change rank only when the neighbour lists are rebuilt (every step without a skin).
    // Without lists kept across steps the particles migrated in the last step and have not moved
    // since: its totals bound this drift (a little margin for the round-off of the positions).
    displacementSinceMigration_ = INFINITY;
    if (driftBoundKnown_)
      displacementSinceMigration_ =
          1.0001 * dt_ * (stepTotals_.maxDriftSpeed + 0.5 * dt_ * stepTotals_.maxAcceleration);
    driftBoundKnown_ = false;
    const bool rebuild = !(scene_.neighbours.skin > 0.0) || neighboursStale();
    if (rebuild) {
      if (rebalanceDue_) {  // with a skin, a rebalancing waits for the next rebuild (the same on any rank count)
        rebalanceDue_ = false;
        rebalanceIfNeeded(true);
      }
      // (a rebalancing above changed the decomposition: the migration goes to every rank)
      exchange_.migrate(fluid_, *decomposition_, displacementSinceMigration_);  // census: in the step's totals
      migrated = true;
    }
    computeDerivatives(rebuild);
    integrator_.endStep(fluid_, dt_);
  }
  time_ += dt_;
  if (std::fabs(time_ - scene_.time.end) <= 1e-12 * scene_.time.end) time_ = scene_.time.end;
  ++step_;
  finishStep(migrated);  // the step's one collective: census, finite check, step limit, stop vote
  if (limit_.dt < minLimit_.dt) minLimit_ = limit_;
  if (scene_.decomposition.rebalanceEvery > 0 && ranks_ > 1 && step_ % scene_.decomposition.rebalanceEvery == 0) {
    if (scene_.neighbours.skin > 0.0) rebalanceDue_ = true;
    else rebalanceIfNeeded();
  }
  // A fixed step that the flow has pushed above the stability limit would blow up a few steps
  // later: stop now, with the last good state, and say which limit and by how much.
  const bool more = time_ < scene_.time.end * (1.0 - 1e-12);
  if (scene_.time.mode == TimeConfig::Mode::Fixed && more && scene_.time.dt > limit_.dt) {
    std::ostringstream msg;
    msg << "the fixed step time.dt = " << scene_.time.dt << " " << scene_.units.time << " exceeds the stability limit "
        << limit_.dt << " " << scene_.units.time << " (" << limit_.limit << ") at step " << step_ << ", t = " << time_
        << " " << scene_.units.time << "; rerun with a smaller time.dt or with time.mode: adaptive";
    throw StabilityLimitError(msg.str());
  }
}

}  // namespace sph
