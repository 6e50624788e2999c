// Snapshot: writes GADGET/SWIFT-layout particle snapshots with collective parallel HDF5 (the reader
// is SnapshotReader.cpp), with their XDMF descriptions.
#include "sph/io/Snapshot.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "SnapshotHdf5.hpp"
#include "SnapshotWriteStage.hpp"
#include "sph/io/Xdmf.hpp"

#ifndef SPH_VERSION
#define SPH_VERSION "unknown"
#endif

namespace sph {
namespace {

using namespace snapshot_hdf5;

// ---------------------------------------------------------------- attributes

void writeStringAttr(const Checker& c, hid_t obj, const std::string& name, const std::string& value) {
  Handle type = c.make(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  c.ok(H5Tset_size(type.get(), value.size() + 1), "set string size");
  c.ok(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "set string padding");
  Handle space = c.make(H5Screate(H5S_SCALAR), H5Sclose, "create scalar dataspace");
  Handle attr = c.make(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                       "create attribute " + name);
  c.ok(H5Awrite(attr.get(), type.get(), value.c_str()), "write attribute " + name);
}

/// n == 0 with scalar: a scalar attribute; otherwise a 1-D array of n (n == 0: null dataspace).
void writeNumAttr(const Checker& c, hid_t obj, const std::string& name, hid_t mem, hid_t file, const void* data,
                  hsize_t n, bool scalar = false) {
  const hid_t sp = scalar ? H5Screate(H5S_SCALAR) : n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL);
  Handle space = c.make(sp, H5Sclose, "create dataspace for attribute " + name);
  Handle attr = c.make(H5Acreate2(obj, name.c_str(), file, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                       "create attribute " + name);
  if (scalar || n > 0) c.ok(H5Awrite(attr.get(), mem, data), "write attribute " + name);
}

// ---------------------------------------------------------------- writing

/// Fault injection for the kill-during-write test: when SPH_FAULT_KILL_DURING_WRITE names this
/// snapshot (e.g. "snapshot_0003.h5"), the process kills itself halfway through writing it.
void faultInjectionPoint(const Checker& c) {
  const char* target = std::getenv("SPH_FAULT_KILL_DURING_WRITE");
  if (!target || !*target) return;
  const std::string& file = c.file;
  const std::string suffix = std::string("/") + target + ".tmp";
  if (file == std::string(target) + ".tmp" ||
      (file.size() >= suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0))
    std::raise(SIGKILL);
}

/// Where the particles lie in the file: Coordinates = solver position - offset, inside [0, box).
/// Used axes: the scene's domain, widened (by the largest smoothing length) where particles (walls)
/// lie outside it; unused axes: one length unit with the particles in its middle (so that a 2D
/// density reads in yt as the density of a slab one length unit thick). `exact`: every position
/// comes back bit for bit as (x - offset) + offset; otherwise the file also holds SolverCoordinates.
struct FileFrame {
  double offset[3] = {0, 0, 0};
  double box[3] = {1, 1, 1};
  bool exact = true;
};

FileFrame fileFrame(MPI_Comm comm, const SnapshotHeader& h, const Particles& fluid, const Particles* boundary) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, hmax = 0.0;
  auto scan = [&](const Particles& p) {
    for (std::size_t i = 0; i < p.nOwned; ++i) {
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p.pos[i][a]);
        hi[a] = std::max(hi[a], p.pos[i][a]);
      }
      hmax = std::max(hmax, p.h[i]);
    }
  };
  scan(fluid);
  if (boundary) scan(*boundary);
  double globalLo[3], globalHi[3], globalH = 0.0;
  MPI_Allreduce(lo, globalLo, 3, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(hi, globalHi, 3, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&hmax, &globalH, 1, MPI_DOUBLE, MPI_MAX, comm);
  FileFrame f;
  for (int a = 0; a < 3; ++a) {
    if (a >= h.dimension) {
      f.offset[a] = -0.5;
      f.box[a] = 1.0;
      continue;
    }
    const double dmin = h.boxMin[a], dmax = h.boxMin[a] + h.boxSize[a];
    const bool empty = globalLo[a] > globalHi[a];
    if (empty || (globalLo[a] >= dmin && globalHi[a] < dmax)) {
      f.offset[a] = dmin;
      f.box[a] = h.boxSize[a];
    } else {
      const double l = std::min(dmin, globalLo[a]), u = std::max(dmax, globalHi[a]);
      const double pad = globalH > 0 ? globalH : 1e-6 * std::max(u - l, 1e-300);
      f.offset[a] = l - pad;
      f.box[a] = (u - l) + 2.0 * pad;
    }
  }
  int exact = 1;
  auto check = [&](const Particles& p) {
    for (std::size_t i = 0; i < p.nOwned && exact; ++i)
      for (int a = 0; a < 3; ++a) {
        const double x = p.pos[i][a], back = (x - f.offset[a]) + f.offset[a];
        if (std::memcmp(&x, &back, sizeof x) != 0) exact = 0;
      }
  };
  check(fluid);
  if (boundary) check(*boundary);
  int all = 1;
  MPI_Allreduce(&exact, &all, 1, MPI_INT, MPI_LAND, comm);
  f.exact = all != 0;
  return f;
}

/// SWIFT's per-dataset unit attributes (what swiftsimio reads) and the human-readable "Units".
void writeUnitAttrs(const Checker& c, hid_t dset, const SnapshotHeader& h, Quantity q, const std::string& description) {
  const Dimensions d = quantityDimensions(q, h.dimension);
  const double exps[5] = {static_cast<double>(d.length), static_cast<double>(d.mass), static_cast<double>(d.time), 0,
                          0};
  const char* names[5] = {"U_L exponent", "U_M exponent", "U_t exponent", "U_I exponent", "U_T exponent"};
  for (int k = 0; k < 5; ++k) writeNumAttr(c, dset, names[k], H5T_NATIVE_DOUBLE, H5T_IEEE_F32LE, &exps[k], 1);
  const double zero = 0.0, cgs = h.units.cgsFactor(d);
  writeNumAttr(c, dset, "a-scale exponent", H5T_NATIVE_DOUBLE, H5T_IEEE_F32LE, &zero, 1);
  writeNumAttr(c, dset, "h-scale exponent", H5T_NATIVE_DOUBLE, H5T_IEEE_F32LE, &zero, 1);
  writeNumAttr(c, dset, "Conversion factor to CGS (not including cosmology)", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &cgs,
               1);
  writeNumAttr(c, dset, "Conversion factor to physical CGS (including cosmology)", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE,
               &cgs, 1);
  const UnitSystem cgsUnits{"cm", "g", "s"};
  writeStringAttr(c, dset, "Expression for physical CGS units", "[ " + cgsUnits.format(d) + " ]");
  writeStringAttr(c, dset, "Description", description);
  writeStringAttr(c, dset, "Lossy compression filter", "None");
  const std::int32_t notPhysical = 0, convertible = 1;  // non-cosmological: a = 1, comoving = physical
  writeNumAttr(c, dset, "Value stored as physical", H5T_NATIVE_INT32, H5T_STD_I32LE, &notPhysical, 1);
  writeNumAttr(c, dset, "Property can be converted to comoving", H5T_NATIVE_INT32, H5T_STD_I32LE, &convertible, 1);
  writeStringAttr(c, dset, "Units", h.units.format(d));
}

void writeGroup(MPI_Comm comm, const Checker& c, hid_t file, hid_t dxpl, const char* groupName,
                const SnapshotHeader& header, const Particles& p, const FileFrame& frame) {
  const unsigned long long nLocal = p.nOwned;
  unsigned long long offset = 0, nTotal = 0;
  MPI_Exscan(&nLocal, &offset, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(&nLocal, &nTotal, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);

  Handle group;
  writeStage(comm, c.file, [&] {
    group = c.make(H5Gcreate2(file, groupName, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                   std::string("create group ") + groupName);
  });
  std::vector<DatasetColumn> columns = datasetColumns(p);
  // Coordinates in the file frame; the solver's positions beside them where the shift is inexact.
  std::vector<Vec3> shifted(p.pos.begin(), p.pos.begin() + static_cast<std::ptrdiff_t>(p.nOwned));
  for (Vec3& x : shifted)
    for (int a = 0; a < 3; ++a) x[a] -= frame.offset[a];
  const FieldSpec& positionSpec = fieldSpec(Field::Position);
  FieldSpec solverSpec = positionSpec;
  solverSpec.name = "positions in the solver's frame (Coordinates + /Header/CoordinateOffset, exactly), for restarts";
  solverSpec.dataset = kSolverCoordinates;
  for (DatasetColumn& column : columns)
    if (column.spec->dataset == positionSpec.dataset) column.data = shifted.data();
  if (!frame.exact) columns.push_back({&solverSpec, const_cast<Vec3*>(p.pos.data())});
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const FieldSpec& f = *columns[i].spec;
    const std::string what = std::string(groupName) + "/" + f.dataset;
    const int comps = f.components;
    const int rank2 = comps == 1 ? 1 : 2;
    if (i == columns.size() / 2) faultInjectionPoint(c);
    Handle dset, fileSel, memSpace;
    writeStage(comm, c.file, [&] {
      const hsize_t dims[2] = {nTotal, static_cast<hsize_t>(comps)};
      Handle space = c.make(H5Screate_simple(rank2, dims, nullptr), H5Sclose, "create dataspace for " + what);
      dset = c.make(H5Dcreate2(group.get(), f.dataset.c_str(), fileType(f.type), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT),
                    H5Dclose, "create dataset " + what);
      writeUnitAttrs(c, dset.get(), header, f.quantity, f.name);
      if (nTotal == 0) return;
      fileSel = c.make(H5Dget_space(dset.get()), H5Sclose, "get dataspace of " + what);
      const hsize_t memDims[2] = {nLocal > 0 ? nLocal : 1, static_cast<hsize_t>(comps)};
      memSpace = c.make(H5Screate_simple(rank2, memDims, nullptr), H5Sclose, "create memory space for " + what);
      if (nLocal > 0) {
        const hsize_t start[2] = {offset, 0}, count[2] = {nLocal, static_cast<hsize_t>(comps)};
        c.ok(H5Sselect_hyperslab(fileSel.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
             "select hyperslab of " + what);
      } else {
        c.ok(H5Sselect_none(fileSel.get()), "select none in " + what);
        c.ok(H5Sselect_none(memSpace.get()), "select none in memory for " + what);
      }
    });
    if (nTotal == 0) continue;
    writeStage(comm, c.file, [&] {
      const double dummy[3] = {0, 0, 0};
      const void* data = nLocal > 0 ? columns[i].data : dummy;
      c.ok(H5Dwrite(dset.get(), memType(f.type), memSpace.get(), fileSel.get(), dxpl, data), "write dataset " + what);
    });
    // Closed on every rank alike after the agreement (H5Dclose is collective).
    writeStage(comm, c.file, [&] { c.ok(dset.close(), "close dataset " + what); });
  }
  writeStage(comm, c.file, [&] { c.ok(group.close(), std::string("close group ") + groupName); });
}

void writeHeader(const Checker& c, hid_t file, const SnapshotHeader& h, const unsigned long long counts[2],
                 const FileFrame& frame) {
  Handle gcpl = c.make(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "create group property list");
  c.ok(H5Pset_attr_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
       "track attribute creation order");
  Handle g =
      c.make(H5Gcreate2(file, "/Header", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose, "create group /Header");
  const hid_t d64 = H5T_NATIVE_DOUBLE, f64 = H5T_IEEE_F64LE, i32 = H5T_NATIVE_INT32, fi32 = H5T_STD_I32LE;
  // SWIFT stores its header values as arrays (of one value where there is one).
  const std::int32_t dim = h.dimension, one = 1, zero = 0;
  std::uint64_t num[kParticleTypes] = {counts[0], counts[1]}, high[kParticleTypes] = {};
  const double massTable[kParticleTypes] = {}, redshift = 0.0, scaleFactor = 1.0;
  const double domainMin[3] = {h.boxMin.x, h.boxMin.y, h.boxMin.z};
  const double domainSize[3] = {h.boxSize.x, h.boxSize.y, h.boxSize.z};
  writeNumAttr(c, g.get(), "Time", d64, f64, &h.time, 1);
  writeNumAttr(c, g.get(), "Step", H5T_NATIVE_INT64, H5T_STD_I64LE, &h.step, 1);
  // Dimension: 3, the box the file's particles lie in (unused axes one length unit thick): yt 4.4's
  // SWIFT frontend indexes 3D data only. SolverDimension: the scene's (units follow it).
  const std::int32_t three = 3;
  writeNumAttr(c, g.get(), "Dimension", i32, fi32, &three, 1);
  writeNumAttr(c, g.get(), "SolverDimension", i32, fi32, &dim, 1);
  writeNumAttr(c, g.get(), "BoxSize", d64, f64, frame.box, 3);
  writeNumAttr(c, g.get(), "NumPart_ThisFile", H5T_NATIVE_UINT64, H5T_STD_U64LE, num, kParticleTypes);
  writeNumAttr(c, g.get(), "NumPart_Total", H5T_NATIVE_UINT64, H5T_STD_U64LE, num, kParticleTypes);
  writeNumAttr(c, g.get(), "NumPart_Total_HighWord", H5T_NATIVE_UINT64, H5T_STD_U64LE, high, kParticleTypes);
  writeNumAttr(c, g.get(), "MassTable", d64, f64, massTable, kParticleTypes);
  writeNumAttr(c, g.get(), "Redshift", d64, f64, &redshift, 1);
  writeNumAttr(c, g.get(), "Scale-factor", d64, f64, &scaleFactor, 1);
  writeNumAttr(c, g.get(), "NumFilesPerSnapshot", i32, fi32, &one, 1);
  for (const char* flag :
       {"Flag_Entropy_ICs", "Flag_Sfr", "Flag_Cooling", "Flag_Feedback", "Flag_StellarAge", "Flag_Metals"})
    writeNumAttr(c, g.get(), flag, i32, fi32, &zero, 1);
  writeNumAttr(c, g.get(), "Flag_DoublePrecision", i32, fi32, &one, 1);  // every dataset is 64-bit
  // yt's SWIFT frontend recognises a file by Code = SWIFT (the layout); CodeVersion names this solver.
  writeStringAttr(c, g.get(), "Code", "SWIFT");
  writeStringAttr(c, g.get(), "RunName", h.scene);
  writeStringAttr(c, g.get(), "OutputType", "FullVolume");
  // The solver's frame: position = Coordinates + CoordinateOffset; the scene's domain.
  writeNumAttr(c, g.get(), "CoordinateOffset", d64, f64, frame.offset, 3);
  writeNumAttr(c, g.get(), "DomainMin", d64, f64, domainMin, 3);
  writeNumAttr(c, g.get(), "DomainSize", d64, f64, domainSize, 3);
  writeStringAttr(c, g.get(), "Scene", h.scene);
  writeStringAttr(c, g.get(), "CodeVersion", SPH_VERSION);
  writeStringAttr(c, g.get(), "Kernel", h.kernel);
  writeStringAttr(c, g.get(), "LengthUnit", h.units.length);
  writeStringAttr(c, g.get(), "MassUnit", h.units.mass);
  writeStringAttr(c, g.get(), "TimeUnit", h.units.time);
  for (const auto& [name, values] : h.extraAttributes)
    writeNumAttr(c, g.get(), name, d64, f64, values.data(), values.size());
  for (const auto& [name, value] : h.integerAttributes)
    writeNumAttr(c, g.get(), name, H5T_NATIVE_INT64, H5T_STD_I64LE, &value, 1);
  c.ok(g.close(), "close group /Header");

  // SWIFT's unit groups: the cgs factors only (swiftsimio reads every attribute of /Units as one).
  const double cgs[5] = {h.units.lengthCgs(), h.units.massCgs(), h.units.timeCgs(), 1.0, 1.0};
  const char* cgsNames[5] = {"Unit length in cgs (U_L)", "Unit mass in cgs (U_M)", "Unit time in cgs (U_t)",
                             "Unit current in cgs (U_I)", "Unit temperature in cgs (U_T)"};
  for (const char* groupName : {"/Units", "/InternalCodeUnits"}) {
    Handle u = c.make(H5Gcreate2(file, groupName, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                      std::string("create group ") + groupName);
    for (int k = 0; k < 5; ++k) writeNumAttr(c, u.get(), cgsNames[k], d64, f64, &cgs[k], 1);
    c.ok(u.close(), std::string("close group ") + groupName);
  }
  // The other groups swiftsimio and yt open: a non-cosmological, non-periodic run.
  auto group = [&](const char* name) {
    return c.make(H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  std::string("create group ") + name);
  };
  {
    Handle p = group("/Policy");
    writeNumAttr(c, p.get(), "cosmological integration", i32, fi32, &zero, 1, true);  // yt: int(value)
    writeNumAttr(c, p.get(), "hydrodynamics", i32, fi32, &one, 1, true);
  }
  {
    Handle p = group("/Cosmology");
    writeNumAttr(c, p.get(), "Cosmological run", i32, fi32, &zero, 1);
  }
  {
    Handle p = group("/Parameters");
    writeStringAttr(c, p.get(), "InitialConditions:periodic", "0");
  }
  {
    Handle p = group("/HydroScheme");
    writeStringAttr(c, p.get(), "Scheme", "SPH (this solver's scene: " + h.scene + ")");
    writeStringAttr(c, p.get(), "Kernel function", h.kernel);
    writeNumAttr(c, p.get(), "Dimension", i32, fi32, &dim, 1);
  }
  { Handle p = group("/SubgridScheme"); }
  {
    Handle p = group("/Code");
    writeStringAttr(c, p.get(), "Code", "SWIFT");
    writeStringAttr(c, p.get(), "Solver", std::string("sph ") + SPH_VERSION);
  }
}

void checkInput(const std::string& path, const SnapshotHeader& h, const Particles& p, const char* what) {
  const std::size_t n = p.nOwned;
  bool short_ = false;
  forEachColumn(p, [&](const FieldSpec& spec, const auto& column) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    const std::size_t per = std::is_same_v<T, Vec3> ? 1 : static_cast<std::size_t>(spec.components);
    if (!spec.dataset.empty() && column.size() < n * per) short_ = true;
  });
  if (short_) throw std::runtime_error("snapshot '" + path + "': " + what + " particle fields are shorter than nOwned");
  if (h.dimension < 1 || h.dimension > 3)
    throw std::runtime_error("snapshot '" + path + "': invalid dimension " + std::to_string(h.dimension));
  try {
    h.units.cgsFactor({1, 1, 1});
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("snapshot '" + path + "': " + e.what());
  }
  std::vector<std::string> names;
  for (const auto& extra : h.extraAttributes) names.push_back(extra.first);
  for (const auto& extra : h.integerAttributes) names.push_back(extra.first);
  for (const std::string& name : names) {
    bool bad = name.empty();
    for (const char* reserved : kStandardAttrs) bad = bad || name == reserved;
    if (bad)
      throw std::runtime_error("snapshot '" + path + "': extra attribute name '" + name + "' is empty or reserved");
  }
}

/// Writes the whole HDF5 file at `file` (collective); every handle is closed when it returns or throws.
FileFrame writeHdf5(MPI_Comm comm, const std::string& file, const SnapshotHeader& header, const Particles& fluid,
                    const Particles* boundary, const unsigned long long counts[2]) {
  const Checker c{file};
  writeStage(comm, file, [&] {
    checkInput(file, header, fluid, "fluid");
    if (boundary) checkInput(file, header, *boundary, "boundary");
  });

  Handle fapl, dxpl, fileId;
  writeStage(comm, file, [&] {
    fapl = c.make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access property list");
    c.ok(H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL), "set MPI-IO file driver");
    c.ok(H5Pset_coll_metadata_write(fapl.get(), 1), "set collective metadata writes");
    dxpl = c.make(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "create transfer property list");
    c.ok(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), "set collective transfers");
    fileId = c.make(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, "create file");
  });
  const FileFrame frame = fileFrame(comm, header, fluid, boundary);
  writeStage(comm, file, [&] { writeHeader(c, fileId.get(), header, counts, frame); });
  writeGroup(comm, c, fileId.get(), dxpl.get(), kGroupNames[0], header, fluid, frame);
  if (boundary && counts[1] > 0)
    writeGroup(comm, c, fileId.get(), dxpl.get(), kGroupNames[1], header, *boundary, frame);
  writeStage(comm, file, [&] { c.ok(fileId.close(), "close file"); });
  return frame;
}

/// The XDMF grid of a group: Coordinates (the file's frame) with the CoordinateOffset back to the
/// solver's, each attribute with its Units string.
XdmfGrid xdmfGrid(const char* name, const char* group, std::uint64_t count, const Particles& p, const SnapshotHeader& h,
                  const FileFrame& frame) {
  XdmfGrid g{name, group, count, {}};
  for (const DatasetColumn& column : datasetColumns(p)) {
    const FieldSpec& f = *column.spec;
    const bool integer = f.type != ValueType::F64;
    g.fields.push_back({f.dataset, f.components, integer ? (f.type == ValueType::U64 ? "UInt" : "Int") : "Float",
                        f.type == ValueType::I32 ? 4 : (f.type == ValueType::U8 ? 1 : 8),
                        h.units.format(quantityDimensions(f.quantity, h.dimension))});
  }
  for (int a = 0; a < 3; ++a) g.coordinateOffset[a] = frame.offset[a];
  return g;
}

}  // namespace

void writeSnapshot(MPI_Comm comm, const std::string& path, const SnapshotHeader& header, const Particles& fluid,
                   const Particles* boundary) {
  ErrorSilencer silence;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string tmp = path + ".tmp";
  unsigned long long local[2] = {fluid.nOwned, boundary ? boundary->nOwned : 0}, counts[2] = {0, 0};
  MPI_Allreduce(local, counts, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  // Space for HDF5's metadata, set aside first: a disk already full fails here, before any file.
  std::string reserveError = rank == 0 ? reserveSpace(tmp) : std::string();
  if (!reserveError.empty()) reserveError = "snapshot '" + tmp + "': " + reserveError;
  agree(comm, reserveError);
  FileFrame frame;
  try {
    frame = writeHdf5(comm, tmp, header, fluid, boundary, counts);  // throws on all ranks alike, handles closed
  } catch (...) {
    if (rank == 0) {
      std::remove(tmp.c_str());
      ::unlink(reservePathFor(tmp).c_str());
    }
    throw;
  }
  // Rank 0: the snapshot's XDMF file first, then the rename, so that a snapshot is there with its
  // XDMF file or not at all (a full disk may strike at either); then the run's collection.
  std::string err;
  if (rank == 0) {
    const std::string xmf = xdmfPathFor(path);
    bool renamed = false;
    try {
      ::unlink(reservePathFor(tmp).c_str());
      const std::size_t slash = path.find_last_of('/');
      const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
      writeXdmf(xmf, base, header.time,
                {xdmfGrid("Fluid", kGroupNames[0], counts[0], fluid, header, frame),
                 xdmfGrid("Boundary", kGroupNames[1], counts[1], boundary ? *boundary : fluid, header, frame)});
      if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(xmf.c_str());
        throw std::runtime_error("snapshot '" + path + "': cannot rename '" + tmp + "' to it: " + why);
      }
      renamed = true;
      // The run's temporal collection (snapshots.xmf), for snapshot_NNNN.h5 files only.
      const int index = snapshotIndexOf(path);
      if (index >= 0) writeRunXdmf(slash == std::string::npos ? "." : path.substr(0, slash), index);
    } catch (const std::exception& e) {
      err = e.what();
      if (!renamed) std::remove(tmp.c_str());
    }
  }
  agree(comm, err);
}

std::string snapshotFileName(const std::string& directory, int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "snapshot_%04d.h5", index);
  if (directory.empty()) return name;
  return directory.back() == '/' ? directory + name : directory + "/" + name;
}

}  // namespace sph
