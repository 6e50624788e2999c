// SimulationOutput: the run loop's outputs: progress lines, snapshots, the used parameters, the
// gather of particles on rank 0, errors against the exact solution and the run summary.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "sph/Simulation.hpp"
#include "sph/io/Snapshot.hpp"

namespace sph {
namespace {

double peakResidentMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

void Simulation::writeTextFile(const std::string& name, const std::string& text) const {
  int ok = 1;
  std::string error;
  if (rank_ == 0) {
    const std::string path = scene_.output.directory + "/" + name;
    const std::string tmp = path + ".tmp";
    std::ofstream out(tmp);
    out << text;
    out.close();
    if (!out) { ok = 0; error = "cannot write " + tmp; }
    else std::filesystem::rename(tmp, path);
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm_);
  if (!ok) throw CollectiveError(rank_ == 0 ? error : "rank 0 could not write " + name);
}

void Simulation::writeSnapshotNow() {
  SnapshotHeader header;
  header.time = time_;
  header.step = step_;
  header.dimension = scene_.dimension;
  header.boxMin = scene_.domainMin;
  header.boxSize = scene_.domainMax - scene_.domainMin;
  header.scene = scene_.name;
  header.kernel = scene_.kernel.describe();
  header.units = scene_.units;
  // What a restart needs beyond the particles (README, 'Restart').
  header.extraAttributes.push_back({"RestartStabilityLimit", {limit_.dt}});
  header.extraAttributes.push_back({"RestartSmallestLimit", {minLimit_.dt}});
  header.extraAttributes.push_back({"RestartNextOutputTime", {nextOutputTime_}});
  header.extraAttributes.push_back({"RestartSnapshotIndex", {static_cast<double>(snapshotIndex_)}});
  if (scene_.riemann.enabled) {
    const auto& r = scene_.riemann;
    header.extraAttributes.push_back({"RiemannLeft", {r.rhoL, r.uL, r.pL}});
    header.extraAttributes.push_back({"RiemannRight", {r.rhoR, r.uR, r.pR}});
    header.extraAttributes.push_back({"RiemannX0", {r.x0}});
    header.extraAttributes.push_back({"Gamma", {r.gamma}});
    header.extraAttributes.push_back({"ErrorWindow", {r.windowMin, r.windowMax}});
  }
  const std::string path = snapshotFileName(scene_.output.directory, snapshotIndex_);
  // Fluid particles go to /PartType0, boundary particles to /PartType1.
  Particles fluidOnly, boundaryOnly;
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) (fluid_.isBoundary[i] ? boundaryOnly : fluidOnly).appendFrom(fluid_, i);
  fluidOnly.nOwned = fluidOnly.size();
  boundaryOnly.nOwned = boundaryOnly.size();
  try {
    writeSnapshot(comm_, path, header, fluidOnly, &boundaryOnly);
  } catch (const std::runtime_error& e) {
    throw CollectiveError(e.what());
  }
  ++snapshotIndex_;
}

void Simulation::printProgress(double wallStart, long firstStep) const {
  if (options_.quiet || rank_ != 0) return;
  const double wall = MPI_Wtime() - wallStart;
  const double rate =
      wall > 0 ? static_cast<double>(census_.count) * static_cast<double>(step_ - firstStep) / wall : 0.0;
  std::printf("step %6ld  t = %.6g %s  dt = %.4g %s (%s; limit %.4g %s from %s)  N = %llu  %.3g particle-steps/s\n",
              step_, time_, scene_.units.time.c_str(), dt_, scene_.units.time.c_str(),
              scene_.time.mode == TimeConfig::Mode::Fixed ? "fixed" : "adaptive", limit_.dt,
              scene_.units.time.c_str(), limit_.limit.c_str(),
              static_cast<unsigned long long>(census_.count), rate);
  std::fflush(stdout);
}

RunSummary Simulation::run() {
  const double wallStart = MPI_Wtime();
  if (options_.writeOutput) {
    int ok = 1;
    std::string error;
    if (rank_ == 0) {
      std::error_code ec;
      std::filesystem::create_directories(scene_.output.directory, ec);
      if (ec) { ok = 0; error = "cannot create output directory '" + scene_.output.directory + "': " + ec.message(); }
    }
    MPI_Bcast(&ok, 1, MPI_INT, 0, comm_);
    if (!ok) throw CollectiveError(rank_ == 0 ? error : "rank 0 could not create the output directory");
    writeTextFile("used_parameters.yaml", "# parameters used by this run (defaults filled in) of " + scene_.file +
                                              "\n" + usedParametersYaml_);
    if (scene_.output.initial && !restarted_) writeSnapshotNow();
    if (rank_ == 0) {
      const std::string path = scene_.output.directory + "/timeseries.csv";
      const bool fresh = !restarted_ || !std::filesystem::exists(path);
      timeseries_ = std::make_unique<std::ofstream>(path, fresh ? std::ios::trunc : std::ios::app);
      if (fresh)
        *timeseries_ << "# step, time [" << scene_.units.time << "], dt [" << scene_.units.time
                     << "], stability limit [" << scene_.units.time << "], limit set by, max fluid speed ["
                     << scene_.units.velocity() << "], kinetic energy [" << scene_.units.mass << " "
                     << scene_.units.specificEnergy() << "]\n";
    }
  }
  if (!options_.quiet && rank_ == 0) {
    std::printf("scene %s (%s): %llu particles, %dD, kernel %s, %d rank%s, %s\n", scene_.name.c_str(),
                scene_.file.c_str(), static_cast<unsigned long long>(census_.count), scene_.dimension,
                scene_.kernel.describe().c_str(), ranks_, ranks_ > 1 ? "s" : "", decomposition_->describe().c_str());
    std::printf("stability limit at the start (t = %.6g %s): %.4g %s (%s)\n", time_, scene_.units.time.c_str(),
                limit_.dt, scene_.units.time.c_str(), limit_.limit.c_str());
  }
  const double endTol = 1e-12 * scene_.time.end;
  const long firstStep = step_;  // throughput counts the steps of this invocation (a restart starts later)
  while (time_ < scene_.time.end - endTol && step_ < scene_.time.maxSteps) {
    try {
      step();
    } catch (const StabilityLimitError&) {
      // The state is still finite: keep it for inspection (and a restart with a smaller step).
      if (options_.writeOutput) writeSnapshotNow();
      throw;
    } catch (const CollectiveError& e) {
      // A blow-up: write the state before the failing step, then report.
      if (options_.writeOutput && lastGood_.size() > 0) {
        std::swap(fluid_, lastGood_);
        std::swap(time_, lastGoodTime_);
        std::swap(step_, lastGoodStep_);
        writeSnapshotNow();
        if (rank_ == 0)
          std::fprintf(stderr, "sph: the last good state (step %ld, t = %.9g %s) is in %s\n", step_, time_,
                       scene_.units.time.c_str(), snapshotFileName(scene_.output.directory, snapshotIndex_ - 1).c_str());
      }
      throw;
    }
    if (options_.writeOutput) recordTimeSeries();
    // A signal (SIGTERM, SIGUSR1 from Slurm) or the wall-clock budget: checkpoint and stop.
    int stopLocal = stopRequested() ? 1 : 0, stop = 0;
    if (options_.wallClockLimit > 0 && MPI_Wtime() - wallStart > options_.wallClockLimit) stopLocal = 2;
    MPI_Allreduce(&stopLocal, &stop, 1, MPI_INT, MPI_MAX, comm_);
    if (stop) {
      const bool finished = !(time_ < scene_.time.end - endTol && step_ < scene_.time.maxSteps);
      if (!finished) {
        if (options_.writeOutput) writeSnapshotNow();
        if (rank_ == 0)
          std::printf("stopped by %s at step %ld, t = %.9g %s: checkpoint %s written; continue with --restart %s\n",
                      stop == 2 ? "the wall-clock limit" : "a signal", step_, time_, scene_.units.time.c_str(),
                      snapshotFileName(scene_.output.directory, snapshotIndex_ - 1).c_str(),
                      scene_.output.directory.c_str());
        RunSummary summary;
        summary.steps = step_;
        summary.time = time_;
        summary.particles = census_.count;
        summary.interrupted = true;
        return summary;
      }
    }
    bool output = false;
    if (scene_.output.everyTime > 0 && time_ >= nextOutputTime_ - endTol) {
      output = true;
      while (nextOutputTime_ <= time_ + endTol) nextOutputTime_ += scene_.output.everyTime;
    }
    if (scene_.output.everySteps > 0 && step_ % scene_.output.everySteps == 0) output = true;
    bool steady = false;
    if (scene_.time.steadyTolerance > 0 && scene_.time.steadySampleEvery > 0 && step_ % scene_.time.steadySampleEvery == 0)
      sampleVelocityField();
    if (scene_.time.steadyTolerance > 0 && step_ % scene_.time.steadyEvery == 0) {
      steadyChange_ = velocityChange();
      steady = steadyChange_ < scene_.time.steadyTolerance;
      if (rank_ == 0 && !options_.quiet)
        std::printf("steady-state check at step %ld, t = %.6g %s: relative change of the %s over %ld steps %.3e (tolerance %.1e)\n",
                    step_, time_, scene_.units.time.c_str(),
                    scene_.time.steadySampleEvery > 0 ? "window-mean velocity field" : "velocity field",
                    scene_.time.steadyEvery, steadyChange_, scene_.time.steadyTolerance);
      if (steady) steadyReached_ = true;
    }
    const bool last = steady || !(time_ < scene_.time.end - endTol && step_ < scene_.time.maxSteps);
    if (options_.writeOutput && output && !last) writeSnapshotNow();
    if (step_ % scene_.time.progressEvery == 0 || last) printProgress(wallStart, firstStep);
    if (steady) break;
  }
  if (options_.writeOutput) writeSnapshotNow();  // the final state is always written

  RunSummary summary;
  summary.steps = step_;
  summary.stepsRun = step_ - firstStep;
  summary.time = time_;
  summary.particles = census_.count;
  summary.lastLimit = limit_.limit;
  summary.smallestLimit = minLimit_.dt;
  summary.smallestLimitName = minLimit_.limit;
  summary.steadyReached = steadyReached_;
  summary.steadyChange = steadyChange_;
  double wall = MPI_Wtime() - wallStart, wallMax = 0.0;
  MPI_Allreduce(&wall, &wallMax, 1, MPI_DOUBLE, MPI_MAX, comm_);
  summary.wallSeconds = wallMax;
  double exchange = exchange_.secondsInExchange();
  MPI_Allreduce(&exchange, &summary.exchangeSeconds, 1, MPI_DOUBLE, MPI_MAX, comm_);
  unsigned long long pairs = pairsTotal_, pairsAll = 0;
  MPI_Allreduce(&pairs, &pairsAll, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
  summary.pairs = pairsAll;
  double mem = peakResidentMiB();
  MPI_Allreduce(&mem, &summary.peakMemoryMiB, 1, MPI_DOUBLE, MPI_MAX, comm_);
  if (scene_.riemann.enabled) {
    int ok = 1;
    std::string problem;
    try {
      summary.errors = riemannErrors();
    } catch (const std::invalid_argument& e) {  // rank 0 only: e.g. no particle left in the window
      ok = 0;
      problem = e.what();
    }
    MPI_Bcast(&ok, 1, MPI_INT, 0, comm_);
    if (!ok) throw CollectiveError("cannot compute the L1 errors: " + (rank_ == 0 ? problem : std::string("see rank 0")));
    MPI_Bcast(&summary.errors, sizeof(L1Errors), MPI_BYTE, 0, comm_);
    summary.hasErrors = true;
  }
  if (rank_ == 0) {
    const double ps = static_cast<double>(summary.particles) * static_cast<double>(summary.stepsRun);
    std::printf("done: %ld steps to t = %.6g %s in %.3f s wall (%.3g particle-steps/s, %.3g pairs/s, "
                "%.1f%% in exchange, peak memory %.1f MiB per rank)\n",
                summary.steps, summary.time, scene_.units.time.c_str(), summary.wallSeconds,
                ps / summary.wallSeconds, static_cast<double>(summary.pairs) / summary.wallSeconds,
                100.0 * summary.exchangeSeconds / summary.wallSeconds, summary.peakMemoryMiB);
    if (scene_.time.steadyTolerance > 0)
      std::printf("%s at t = %.6g %s (step %ld): relative change of the velocity field %.3e, tolerance %.1e\n",
                  summary.steadyReached ? "steady state reached" : "steady state NOT reached by the end",
                  summary.time, scene_.units.time.c_str(), summary.steps, summary.steadyChange,
                  scene_.time.steadyTolerance);
    std::printf("smallest stability limit over the run: %.4g %s (%s)\n", summary.smallestLimit,
                scene_.units.time.c_str(), summary.smallestLimitName.c_str());
    for (const auto& term : terms_) {
      const std::string report = term->runReport();
      if (!report.empty()) std::printf("%s\n", report.c_str());
    }
    if (summary.hasErrors) {
      const auto& e = summary.errors;
      std::printf("L1 errors against the exact Riemann solution over %.4g < x < %.4g %s (%zu particles):\n"
                  "  density %.5g %s, velocity %.5g %s, pressure %.5g %s, internal energy %.5g %s\n",
                  scene_.riemann.windowMin, scene_.riemann.windowMax, scene_.units.length.c_str(), e.particles,
                  e.density, scene_.units.density(1).c_str(), e.velocity, scene_.units.velocity().c_str(),
                  e.pressure, scene_.units.pressure(1).c_str(), e.internalEnergy,
                  scene_.units.specificEnergy().c_str());
    }
    std::fflush(stdout);
  }
  if (options_.writeOutput) writeErrors(summary);
  return summary;
}

void Simulation::recordTimeSeries() {
  double local[2] = {0.0, 0.0};  // max speed, kinetic energy
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
    if (fluid_.isBoundary[i]) continue;
    const double v2 = norm2(fluid_.vel[i]);
    local[0] = std::max(local[0], v2);
    local[1] += 0.5 * fluid_.mass[i] * v2;
  }
  double maxV2 = 0.0, energy = 0.0;
  MPI_Reduce(&local[0], &maxV2, 1, MPI_DOUBLE, MPI_MAX, 0, comm_);
  MPI_Reduce(&local[1], &energy, 1, MPI_DOUBLE, MPI_SUM, 0, comm_);
  if (rank_ != 0 || !timeseries_) return;
  char line[256];
  std::snprintf(line, sizeof line, "%ld,%.12g,%.6g,%.6g,%s,%.9g,%.9g\n", step_, time_, dt_, limit_.dt,
                limit_.limit.c_str(), std::sqrt(maxV2), energy);
  *timeseries_ << line;
  if (step_ % scene_.time.progressEvery == 0) timeseries_->flush();
}

void Simulation::writeErrors(const RunSummary& s) const {
  std::ostringstream out;
  out.precision(10);
  out << "# run summary of " << scene_.file << "\n";
  out << "scene: " << scene_.name << "\nkernel: " << scene_.kernel.describe() << "\nranks: " << ranks_
      << "\nparticles: " << s.particles << "\nsteps: " << s.steps << "\ntime: " << s.time
      << "  # " << scene_.units.time << "\nwall_time_s: " << s.wallSeconds
      << "\nsteps_this_run: " << s.stepsRun
      << "\nparticle_steps_per_s: " << static_cast<double>(s.particles) * static_cast<double>(s.stepsRun) / s.wallSeconds
      << "\npairs_per_s: " << static_cast<double>(s.pairs) / s.wallSeconds
      << "\nsmallest_stability_limit: " << s.smallestLimit << "  # " << scene_.units.time << ", " << s.smallestLimitName
      << "\nsteady_state_reached: " << (s.steadyReached ? "true" : "false")
      << "\nsteady_state_change: " << s.steadyChange
      << "\nexchange_time_s: " << s.exchangeSeconds << "\npeak_memory_mib: " << s.peakMemoryMiB << "\n";
  if (s.hasErrors) {
    out << "window: [" << scene_.riemann.windowMin << ", " << scene_.riemann.windowMax << "]\n"
        << "window_particles: " << s.errors.particles << "\n"
        << "l1:  # volume-weighted: sum V_i |f_i - f_exact| / sum V_i, V_i = m_i / rho_i\n"
        << "  density: " << s.errors.density << "  # " << scene_.units.density(1) << "\n"
        << "  velocity: " << s.errors.velocity << "  # " << scene_.units.velocity() << "\n"
        << "  pressure: " << s.errors.pressure << "  # " << scene_.units.pressure(1) << "\n"
        << "  internal_energy: " << s.errors.internalEnergy << "  # " << scene_.units.specificEnergy() << "\n";
  }
  writeTextFile("errors.yaml", out.str());
}

std::vector<double> Simulation::cellVelocityField() const {
  const int n = scene_.time.steadyCells, d = scene_.dimension;
  const std::size_t cells = static_cast<std::size_t>(n) * (d >= 2 ? n : 1) * (d >= 3 ? n : 1);
  std::vector<double> local(4 * cells, 0.0), field(4 * cells, 0.0);  // sum m v (3), sum m
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
    if (fluid_.isBoundary[i]) continue;
    std::size_t cell = 0;
    for (int a = d - 1; a >= 0; --a) {
      const double f = (fluid_.pos[i][a] - scene_.domainMin[a]) / (scene_.domainMax[a] - scene_.domainMin[a]);
      const int c = std::min(std::max(static_cast<int>(std::floor(f * n)), 0), n - 1);
      cell = cell * static_cast<std::size_t>(n) + static_cast<std::size_t>(c);
    }
    for (int a = 0; a < 3; ++a) local[4 * cell + static_cast<std::size_t>(a)] += fluid_.mass[i] * fluid_.vel[i][a];
    local[4 * cell + 3] += fluid_.mass[i];
  }
  MPI_Allreduce(local.data(), field.data(), static_cast<int>(field.size()), MPI_DOUBLE, MPI_SUM, comm_);
  std::vector<double> mean(3 * cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c)
    if (field[4 * c + 3] > 0)
      for (int a = 0; a < 3; ++a) mean[3 * c + static_cast<std::size_t>(a)] = field[4 * c + static_cast<std::size_t>(a)] / field[4 * c + 3];
  return mean;
}

void Simulation::sampleVelocityField() {
  const std::vector<double> field = cellVelocityField();
  if (steadyWindowSum_.empty()) steadyWindowSum_.assign(field.size(), 0.0);
  for (std::size_t k = 0; k < field.size(); ++k) steadyWindowSum_[k] += field[k];
  ++steadyWindowSamples_;
}

double Simulation::velocityChange() {
  std::vector<double> mean;
  if (scene_.time.steadySampleEvery > 0) {  // the mean over the window just ended
    mean = steadyWindowSum_;
    for (double& value : mean) value /= static_cast<double>(std::max(steadyWindowSamples_, 1L));
    steadyWindowSum_.assign(mean.size(), 0.0);
    steadyWindowSamples_ = 0;
  } else {
    mean = cellVelocityField();
  }
  double change = 0.0, size = 0.0;
  const bool first = steadyReference_.empty();
  for (std::size_t k = 0; k < mean.size(); ++k) {
    const double previous = first ? 0.0 : steadyReference_[k];
    change += (mean[k] - previous) * (mean[k] - previous);
    size += mean[k] * mean[k];
  }
  steadyReference_ = mean;
  return size > 0 ? std::sqrt(change / size) : (change > 0 ? 1.0 : 0.0);
}

GatheredParticles Simulation::gather() const {
  constexpr int kValues = 14;
  std::vector<double> local;
  local.reserve(fluid_.nOwned * kValues);
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) {
    if (fluid_.isBoundary[i]) continue;
    const double values[kValues] = {static_cast<double>(fluid_.id[i]), fluid_.pos[i].x, fluid_.pos[i].y,
                                    fluid_.pos[i].z, fluid_.vel[i].x, fluid_.vel[i].y, fluid_.vel[i].z,
                                    fluid_.mass[i], fluid_.rho[i], fluid_.pressure[i], fluid_.u[i], fluid_.h[i],
                                    0.0, 0.0};
    local.insert(local.end(), values, values + kValues);
  }
  int count = static_cast<int>(local.size());
  std::vector<int> counts(static_cast<std::size_t>(ranks_)), displs(static_cast<std::size_t>(ranks_));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
  std::vector<double> all;
  if (rank_ == 0) {
    std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
    all.resize(static_cast<std::size_t>(displs.back() + counts.back()));
  }
  MPI_Gatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, comm_);
  GatheredParticles g;
  if (rank_ != 0) return g;
  const std::size_t n = all.size() / kValues;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[a * kValues] < all[b * kValues]; });
  for (std::size_t k : order) {
    const double* v = &all[k * kValues];
    g.id.push_back(static_cast<std::uint64_t>(v[0]));
    g.pos.push_back({v[1], v[2], v[3]});
    g.vel.push_back({v[4], v[5], v[6]});
    g.mass.push_back(v[7]); g.rho.push_back(v[8]); g.pressure.push_back(v[9]); g.u.push_back(v[10]);
    g.h.push_back(v[11]);
  }
  return g;
}

L1Errors Simulation::riemannErrors() const {
  const GatheredParticles g = gather();
  if (rank_ != 0) return L1Errors{};
  const auto& r = scene_.riemann;
  const ExactRiemannSolver exact(GasState{r.rhoL, r.uL, r.pL}, GasState{r.rhoR, r.uR, r.pR}, r.gamma, r.x0);
  std::vector<double> x(g.id.size()), v(g.id.size());
  for (std::size_t i = 0; i < g.id.size(); ++i) { x[i] = g.pos[i].x; v[i] = g.vel[i].x; }
  return sodL1Errors(x, g.mass, g.rho, v, g.pressure, g.u, exact, time_, r.windowMin, r.windowMax);
}

}  // namespace sph
