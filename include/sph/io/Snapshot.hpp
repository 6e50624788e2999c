// Snapshot: parallel HDF5 particle snapshots in the GADGET/SWIFT layout (with an XDMF file for ParaView).
#pragma once
#include <mpi.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sph/core/Particles.hpp"
#include "sph/core/Units.hpp"
#include "sph/core/Vec3.hpp"

namespace sph {

/// Everything written to the /Header and /Units groups of a snapshot (README, 'Snapshot layout').
/// The file follows SWIFT's layout so that swiftsimio and yt read it: its Coordinates lie in
/// [0, BoxSize) (solver position = Coordinates + /Header/CoordinateOffset; the reader undoes the
/// shift exactly), boxMin/boxSize here are the scene's domain in the solver's frame (/Header/DomainMin,
/// DomainSize), and /Units holds the cgs factors of `units`.
struct SnapshotHeader {
  double time = 0;
  std::int64_t step = 0;
  int dimension = 1;
  Vec3 boxMin, boxSize;
  std::string scene, kernel;
  UnitSystem units;
  /// Written as double-array attributes on /Header (e.g. RiemannLeft = {1,0,1}); the names must
  /// differ from the standard header attributes.
  std::vector<std::pair<std::string, std::vector<double>>> extraAttributes;
  /// Written as one-element 64-bit integer attributes on /Header (e.g. RestartSnapshotIndex); read
  /// back here (integer attributes of a file), the names as for extraAttributes.
  std::vector<std::pair<std::string, std::int64_t>> integerAttributes;
};

/// Collective over comm. Writes the OWNED particles [0, nOwned) of each rank, each rank's block at
/// its offset (MPI_Exscan of counts), with collective MPI-IO transfers. The file is written to
/// path + ".tmp"; when it is closed rank 0 writes the XDMF file beside it (xdmfPathFor(path)),
/// then renames it to path (a snapshot is complete with its XDMF file, or absent). boundary may be
/// nullptr or empty over all ranks: then /PartType1 is omitted. Throws std::runtime_error (on every
/// rank) naming the file and the failing operation; no temporary file is left behind.
void writeSnapshot(MPI_Comm comm, const std::string& path, const SnapshotHeader& header, const Particles& fluid,
                   const Particles* boundary);

struct SnapshotContents {
  SnapshotHeader header;
  Particles fluid;
  Particles boundary;
  std::vector<std::string> datasets;  ///< the datasets of /PartType0 that the file held and were read
};

/// Every rank reads the whole file into particles of every core field (those without a dataset in
/// the file are zero; nOwned = size). The core datasets every run writes (ids, coordinates,
/// velocities, masses, smoothing lengths, materials, densities, pressures) must be there. Throws
/// std::runtime_error (on every rank) naming the file and what is missing or truncated.
SnapshotContents readSnapshot(MPI_Comm comm, const std::string& path);
/// The same into particles of `layout`; with `strict`, every field the layout needs for a restart
/// (FieldSpec::restart) must have its dataset.
SnapshotContents readSnapshot(MPI_Comm comm, const std::string& path, const std::shared_ptr<const StateLayout>& layout,
                              bool strict);

/// DIR/snapshot_0007.h5 (index zero-padded to 4 digits).
std::string snapshotFileName(const std::string& directory, int index);

}  // namespace sph
