// SimulationRestart: continuing a run from a snapshot (the newest complete one of a directory, or
// the initial-condition file with initial_conditions.derivatives: file), and the stop requests that
// signals and wall-clock limits make.
#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <numeric>
#include <sstream>
#include <type_traits>

#include "sph/Simulation.hpp"
#include "sph/io/Snapshot.hpp"

namespace sph {
namespace {

volatile std::sig_atomic_t gStopSignal = 0;

double extra(const SnapshotHeader& h, const std::string& name, const std::string& file) {
  for (const auto& [key, values] : h.extraAttributes)
    if (key == name && !values.empty()) return values.front();
  for (const auto& [key, value] : h.integerAttributes)  // RestartSnapshotIndex (a double in older files)
    if (key == name) return static_cast<double>(value);
  throw SceneError("snapshot '" + file + "' lacks the restart attribute /Header/" + name +
                   " (it was not written by this solver's run loop)");
}

}  // namespace

void requestStop(int signal) { gStopSignal = signal; }
bool stopRequested() { return gStopSignal != 0; }

std::string newestSnapshot(MPI_Comm comm, const std::string& directory) {
  std::vector<std::string> names;
  if (DIR* dir = opendir(directory.c_str())) {
    while (dirent* entry = readdir(dir)) {
      const std::string name = entry->d_name;
      if (name.rfind("snapshot_", 0) == 0 && name.size() > 3 && name.compare(name.size() - 3, 3, ".h5") == 0)
        names.push_back(name);  // complete files only: unfinished ones end in .h5.tmp
    }
    closedir(dir);
  } else {
    throw SceneError("--restart: cannot open directory '" + directory + "'");
  }
  std::sort(names.begin(), names.end());
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    const std::string path = directory + "/" + *it;
    try {
      readSnapshot(comm, path);
      return path;
    } catch (const std::runtime_error& e) {
      int rank = 0;
      MPI_Comm_rank(comm, &rank);
      if (rank == 0) std::fprintf(stderr, "warning: skipping unreadable snapshot: %s\n", e.what());
    }
  }
  throw SceneError("--restart: no complete snapshot_NNNN.h5 in '" + directory + "'");
}

void Simulation::restart(const std::string& requested) {
  std::string path = requested;
  if (DIR* dir = opendir(requested.c_str())) {
    closedir(dir);
    path = newestSnapshot(comm_, requested);
  }
  requireRegularFile(path, "--restart snapshot", UINTMAX_MAX);  // a FIFO would block the open
  SnapshotContents snap;
  try {
    snap = readSnapshot(comm_, path, fluid_.layoutPtr(), true);  // every field this scene needs to continue
  } catch (const std::runtime_error& e) {
    throw SceneError(std::string("--restart: ") + e.what());
  }
  const SnapshotHeader& h = snap.header;
  // The snapshot must hold exactly the particles the scene builds (same count, same ids).
  const std::shared_ptr<const StateLayout> layout = fluid_.layoutPtr();
  Particles all(layout);
  for (std::size_t i = 0; i < snap.fluid.size(); ++i) all.appendFrom(snap.fluid, i);
  for (std::size_t i = 0; i < snap.boundary.size(); ++i) {
    all.appendFrom(snap.boundary, i);
    all.isBoundary.back() = 1;
  }
  all.nOwned = all.size();
  // The materials index the scene's list: a snapshot of another scene (or a corrupt one) is refused.
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all.material[k] < 0 || static_cast<std::size_t>(all.material[k]) >= scene_.materials.size())
      throw SceneError("--restart: snapshot '" + path + "' gives particle id " + std::to_string(all.id[k]) +
                       " the material " + std::to_string(all.material[k]) + ", but scene " + scene_.file + " has " +
                       std::to_string(scene_.materials.size()) + " materials (0 to " +
                       std::to_string(scene_.materials.size() - 1) + ")");
  ParticleCensus fromFile;
  fromFile.count = all.size();
  for (auto id : all.id) {
    fromFile.idSum += id;
    fromFile.idSquareSum += id * id;
  }
  if (!(fromFile == census_) || h.dimension != scene_.dimension) {
    std::ostringstream msg;
    msg << "--restart: snapshot '" << path << "' holds " << fromFile.count << " particles in " << h.dimension
        << "D, but scene " << scene_.file << " builds " << census_.count << " in " << scene_.dimension
        << "D (or other ids): it is not a snapshot of this scene";
    throw SceneError(msg.str());
  }
  // Decompose the restart state afresh (any rank count) and keep the owned particles.
  decomposition_ = makeDecomposition(all.pos, std::vector<double>(all.size(), 1.0));
  fluid_ = Particles(layout);
  for (std::size_t k = 0; k < all.size(); ++k)
    if (decomposition_->owner(all.pos[k]) == rank_) fluid_.appendFrom(all, k);
  fluid_.nOwned = fluid_.size();
  // At a full step every predicted value equals its stored value: fill the one the file lacks.
  for (std::size_t i = 0; i < fluid_.nOwned; ++i) fluid_.velPred[i] = fluid_.vel[i];
  for (const EvolvedVariable& v : layout->evolved) {
    const bool storedInFile = fieldSpec(v.stored).restart;
    visitCoreField(fluid_, v.stored, [&](auto& stored) {
      visitCoreField(fluid_, v.predicted, [&](auto& predicted) {
        if constexpr (std::is_same_v<std::decay_t<decltype(stored)>, std::decay_t<decltype(predicted)>>) {
          if (storedInFile) predicted = stored;
          else stored = predicted;
        }
      });
    });
  }
  time_ = h.time;
  step_ = h.step;
  limit_.dt = extra(h, "RestartStabilityLimit", path);
  limit_.limit = "restart";
  minLimit_.dt = extra(h, "RestartSmallestLimit", path);
  minLimit_.limit = "before restart";
  nextOutputTime_ = extra(h, "RestartNextOutputTime", path);
  // A checkpoint written at an output time by an earlier version stored that time: skip past it.
  if (scene_.output.everyTime > 0)
    while (nextOutputTime_ <= time_ + 1e-12 * scene_.time.end) nextOutputTime_ += scene_.output.everyTime;
  // Continue the numbering right after the snapshot restarted from.
  snapshotIndex_ = static_cast<int>(std::lround(extra(h, "RestartSnapshotIndex", path))) + 1;
  // The wall time and segment count of the chain so far (absent in older snapshots: 0 s, 1 segment).
  wallBefore_ = 0.0;
  segmentsBefore_ = 1;
  for (const auto& [key, values] : h.extraAttributes) {
    if (key == "RestartWallTime" && !values.empty()) wallBefore_ = values.front();
    if (key == "RestartSegments" && !values.empty()) segmentsBefore_ = static_cast<int>(std::lround(values.front()));
  }
  restarted_ = true;
  if (integrator_.hasImplicitTerms())
    buildImplicitNeighbours();  // the first implicit half step needs the neighbour lists
  if (rank_ == 0)
    std::printf("restart from %s: t = %.9g %s, step %ld\n", path.c_str(), time_, scene_.units.time.c_str(), step_);
}

void Simulation::adoptDerivativesFrom(const std::string& path) {
  const std::shared_ptr<const StateLayout> layout = fluid_.layoutPtr();
  const SnapshotContents snap = readSnapshot(comm_, path, layout, true);  // every field a restart needs
  Particles all(layout);
  for (std::size_t i = 0; i < snap.fluid.size(); ++i) all.appendFrom(snap.fluid, i);
  for (std::size_t i = 0; i < snap.boundary.size(); ++i) all.appendFrom(snap.boundary, i);
  // The file builder numbered the particles in the order of their ParticleIDs: particle k of this
  // run is the file's particle with the k-th smallest id.
  std::vector<std::size_t> byId(all.size());
  std::iota(byId.begin(), byId.end(), std::size_t{0});
  std::sort(byId.begin(), byId.end(), [&](std::size_t a, std::size_t b) { return all.id[a] < all.id[b]; });
  for (std::size_t k = 1; k < byId.size(); ++k)
    if (all.id[byId[k]] == all.id[byId[k - 1]])
      throw std::runtime_error("'" + path + "' holds ParticleIDs " + std::to_string(all.id[byId[k]]) +
                               " twice: the particles cannot be matched to the derivatives");
  if (all.size() != census_.count)
    throw std::runtime_error("'" + path + "' holds " + std::to_string(all.size()) + " particles, the scene " +
                             std::to_string(census_.count));
  // What the builder did not set: the derivatives and the other restart fields (pressure, rates,
  // drift corrections, the terms' own restart fields), row by row from the file's particle.
  auto setByBuilder = [](Field f) {
    return f == Field::Id || f == Field::Position || f == Field::Velocity || f == Field::Mass ||
           f == Field::SmoothingLength || f == Field::InternalEnergy || f == Field::Material || f == Field::Density;
  };
  const std::size_t n = fluid_.nOwned;
  for (int k = 0; k < kFieldCount; ++k) {
    const Field f = static_cast<Field>(k);
    if (!fluid_.has(f) || !fieldSpec(f).restart || setByBuilder(f)) continue;
    visitCoreField(fluid_, f, [&](auto& column) {
      visitCoreField(all, f, [&](const auto& from) {
        if constexpr (std::is_same_v<std::decay_t<decltype(from)>, std::decay_t<decltype(column)>>)
          for (std::size_t i = 0; i < n; ++i) column[i] = from[byId[static_cast<std::size_t>(fluid_.id[i])]];
      });
    });
  }
  for (std::size_t e = 0; e < layout->extras.size(); ++e) {
    if (!layout->extras[e].restart) continue;
    const std::size_t c = static_cast<std::size_t>(layout->extras[e].components);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t from = byId[static_cast<std::size_t>(fluid_.id[i])];
      for (std::size_t a = 0; a < c; ++a) fluid_.extra[e][i * c + a] = all.extra[e][from * c + a];
    }
  }
  limit_.dt = extra(snap.header, "RestartStabilityLimit", path);
  limit_.limit = "initial-condition file";
  minLimit_ = limit_;
  if (integrator_.hasImplicitTerms())
    buildImplicitNeighbours();  // the first implicit half step needs the neighbour lists
  if (rank_ == 0 && !options_.quiet)
    std::printf("derivatives and stability limit (%.6g %s) from %s (step %ld, t = %.9g %s of its run)\n", limit_.dt,
                scene_.units.time.c_str(), path.c_str(), snap.header.step, snap.header.time, scene_.units.time.c_str());
}

}  // namespace sph
