// Xdmf: writes the XDMF (XML) description of a particle snapshot's HDF5 datasets so ParaView/VisIt can open it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

/// One HDF5 dataset of a particle group, as XDMF must describe it.
struct XdmfField {
  std::string name;        ///< dataset name inside the group, e.g. "Densities"
  int components = 1;      ///< 1 (scalar, N) or 3 (vector, N x 3)
  std::string numberType;  ///< XDMF NumberType: "Float", "Int" or "UInt"
  int precision = 8;       ///< bytes per component
  std::string units;       ///< the dataset's Units string (e.g. "kg/m^2"), written as an Information element
};

/// One particle group (e.g. /PartType0) shown as a Polyvertex grid.
struct XdmfGrid {
  std::string name;     ///< grid name shown in ParaView, e.g. "Fluid"
  std::string h5Group;  ///< absolute HDF5 group path, e.g. "/PartType0"
  std::uint64_t count = 0;
  std::vector<XdmfField> fields;  ///< the field named "Coordinates" becomes the XYZ geometry
  /// The header's CoordinateOffset (solver position = Coordinates + offset), written as an
  /// Information element of the grid: ParaView's XDMF readers (5.11) evaluate no XDMF Function over
  /// a HyperSlab (tried: Xdmf2 fails to create its temporary dataset, Xdmf3 reads no points), so
  /// the geometry is Coordinates, in the file's frame, and sph/render_paraview.py translates by it.
  double coordinateOffset[3] = {0, 0, 0};
};

/// `path` with a trailing ".h5" (or ".hdf5") replaced by ".xmf"; otherwise ".xmf" is appended.
std::string xdmfPathFor(const std::string& h5Path);

/// Writes `xmfPath` (via a temporary file renamed into place) describing `grids`, whose datasets
/// live in `h5FileName` (referenced as written, normally the bare file name beside the .xmf).
/// Grids with count 0 are left out. Throws std::runtime_error naming the file on failure.
void writeXdmf(const std::string& xmfPath, const std::string& h5FileName, double time,
               const std::vector<XdmfGrid>& grids);

/// The run's index in a snapshot file name "snapshot_NNNN.h5" (any directory); -1 for other names.
int snapshotIndexOf(const std::string& h5Path);

/// The run-level file `directory`/snapshots.xmf (kRunXdmfName): one Temporal collection of every
/// `directory`/snapshot_NNNN.xmf with NNNN <= lastIndex, in index order (the spatial collection of
/// each copied in, so the per-snapshot files stay as they are; a restarted run, numbering on from its
/// snapshot, lists the directory's earlier snapshots before its own). Written via a temporary file
/// renamed into place. Returns the number of snapshots listed; throws std::runtime_error on failure.
int writeRunXdmf(const std::string& directory, int lastIndex);

inline constexpr const char* kRunXdmfName = "snapshots.xmf";

}  // namespace sph
