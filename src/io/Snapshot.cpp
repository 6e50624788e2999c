// Snapshot: writes GADGET/SWIFT-layout particle snapshots with collective parallel HDF5 (the reader
// is SnapshotReader.cpp), with their XDMF descriptions.
#include "sph/io/Snapshot.hpp"

#include <hdf5.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "SnapshotHdf5.hpp"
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
  Handle attr = c.make(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Aclose, "create attribute " + name);
  c.ok(H5Awrite(attr.get(), type.get(), value.c_str()), "write attribute " + name);
}

/// n == 0 with scalar: a scalar attribute; otherwise a 1-D array of n (n == 0: null dataspace).
void writeNumAttr(const Checker& c, hid_t obj, const std::string& name, hid_t mem, hid_t file,
                  const void* data, hsize_t n, bool scalar = false) {
  const hid_t sp = scalar ? H5Screate(H5S_SCALAR) : n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL);
  Handle space = c.make(sp, H5Sclose, "create dataspace for attribute " + name);
  Handle attr = c.make(H5Acreate2(obj, name.c_str(), file, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Aclose, "create attribute " + name);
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

void writeGroup(MPI_Comm comm, const Checker& c, hid_t file, hid_t dxpl, const char* groupName,
                const SnapshotHeader& header, const Particles& p) {
  const unsigned long long nLocal = p.nOwned;
  unsigned long long offset = 0, nTotal = 0;
  MPI_Exscan(&nLocal, &offset, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(&nLocal, &nTotal, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);

  Handle group;
  stage(comm, [&] {
    group = c.make(H5Gcreate2(file, groupName, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                   std::string("create group ") + groupName);
  });
  const std::vector<DatasetColumn> columns = datasetColumns(p);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const FieldSpec& f = *columns[i].spec;
    const std::string what = std::string(groupName) + "/" + f.dataset;
    const int comps = f.components;
    const int rank2 = comps == 1 ? 1 : 2;
    if (i == columns.size() / 2) faultInjectionPoint(c);
    Handle dset, fileSel, memSpace;
    stage(comm, [&] {
      const hsize_t dims[2] = {nTotal, static_cast<hsize_t>(comps)};
      Handle space = c.make(H5Screate_simple(rank2, dims, nullptr), H5Sclose, "create dataspace for " + what);
      dset = c.make(H5Dcreate2(group.get(), f.dataset.c_str(), fileType(f.type), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT), H5Dclose, "create dataset " + what);
      writeStringAttr(c, dset.get(), "Units", quantityUnits(header, f.quantity));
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
    stage(comm, [&] {
      const double dummy[3] = {0, 0, 0};
      const void* data = nLocal > 0 ? columns[i].data : dummy;
      c.ok(H5Dwrite(dset.get(), memType(f.type), memSpace.get(), fileSel.get(), dxpl, data),
           "write dataset " + what);
      c.ok(dset.close(), "close dataset " + what);
    });
  }
  stage(comm, [&] { c.ok(group.close(), std::string("close group ") + groupName); });
}

void writeHeader(const Checker& c, hid_t file, const SnapshotHeader& h, const unsigned long long counts[2]) {
  Handle gcpl = c.make(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "create group property list");
  c.ok(H5Pset_attr_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
       "track attribute creation order");
  Handle g = c.make(H5Gcreate2(file, "/Header", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose,
                    "create group /Header");
  const std::int32_t dim = h.dimension;
  const std::uint64_t num[2] = {counts[0], counts[1]};
  const double box[3] = {h.boxSize.x, h.boxSize.y, h.boxSize.z}, lo[3] = {h.boxMin.x, h.boxMin.y, h.boxMin.z};
  writeNumAttr(c, g.get(), "Time", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &h.time, 1, true);
  writeNumAttr(c, g.get(), "Step", H5T_NATIVE_INT64, H5T_STD_I64LE, &h.step, 1, true);
  writeNumAttr(c, g.get(), "Dimension", H5T_NATIVE_INT32, H5T_STD_I32LE, &dim, 1, true);
  writeNumAttr(c, g.get(), "NumPart_Total", H5T_NATIVE_UINT64, H5T_STD_U64LE, num, 2);
  writeNumAttr(c, g.get(), "BoxSize", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, box, 3);
  writeNumAttr(c, g.get(), "BoxMin", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, lo, 3);
  writeStringAttr(c, g.get(), "Scene", h.scene);
  writeStringAttr(c, g.get(), "CodeVersion", SPH_VERSION);
  writeStringAttr(c, g.get(), "Kernel", h.kernel);
  for (const auto& [name, values] : h.extraAttributes)
    writeNumAttr(c, g.get(), name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, values.data(), values.size());
  c.ok(g.close(), "close group /Header");
  Handle u = c.make(H5Gcreate2(file, "/Units", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                    "create group /Units");
  writeStringAttr(c, u.get(), "Length", h.units.length);
  writeStringAttr(c, u.get(), "Mass", h.units.mass);
  writeStringAttr(c, u.get(), "Time", h.units.time);
  c.ok(u.close(), "close group /Units");
}

void checkInput(const std::string& path, const SnapshotHeader& h, const Particles& p, const char* what) {
  const std::size_t n = p.nOwned;
  bool short_ = false;
  forEachColumn(p, [&](const FieldSpec& spec, const auto& column) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    const std::size_t per = std::is_same_v<T, Vec3> ? 1 : static_cast<std::size_t>(spec.components);
    if (!spec.dataset.empty() && column.size() < n * per) short_ = true;
  });
  if (short_)
    throw std::runtime_error("snapshot '" + path + "': " + what + " particle fields are shorter than nOwned");
  if (h.dimension < 1 || h.dimension > 3)
    throw std::runtime_error("snapshot '" + path + "': invalid dimension " + std::to_string(h.dimension));
  for (const auto& extra : h.extraAttributes) {
    bool bad = extra.first.empty();
    for (const char* reserved : kStandardAttrs) bad = bad || extra.first == reserved;
    if (bad)
      throw std::runtime_error("snapshot '" + path + "': extra attribute name '" + extra.first +
                               "' is empty or reserved");
  }
}

/// Writes the whole HDF5 file at `file` (collective); every handle is closed when it returns or throws.
void writeHdf5(MPI_Comm comm, const std::string& file, const SnapshotHeader& header, const Particles& fluid,
               const Particles* boundary, const unsigned long long counts[2]) {
  const Checker c{file};
  stage(comm, [&] {
    checkInput(file, header, fluid, "fluid");
    if (boundary) checkInput(file, header, *boundary, "boundary");
  });

  Handle fapl, dxpl, fileId;
  stage(comm, [&] {
    fapl = c.make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access property list");
    c.ok(H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL), "set MPI-IO file driver");
    c.ok(H5Pset_coll_metadata_write(fapl.get(), 1), "set collective metadata writes");
    dxpl = c.make(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "create transfer property list");
    c.ok(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), "set collective transfers");
    fileId = c.make(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, "create file");
  });
  stage(comm, [&] { writeHeader(c, fileId.get(), header, counts); });
  writeGroup(comm, c, fileId.get(), dxpl.get(), kGroupNames[0], header, fluid);
  if (boundary && counts[1] > 0)
    writeGroup(comm, c, fileId.get(), dxpl.get(), kGroupNames[1], header, *boundary);
  stage(comm, [&] { c.ok(fileId.close(), "close file"); });
}

XdmfGrid xdmfGrid(const char* name, const char* group, std::uint64_t count, const Particles& p) {
  XdmfGrid g{name, group, count, {}};
  for (const DatasetColumn& column : datasetColumns(p)) {
    const FieldSpec& f = *column.spec;
    const bool integer = f.type != ValueType::F64;
    g.fields.push_back({f.dataset, f.components, integer ? (f.type == ValueType::U64 ? "UInt" : "Int") : "Float",
                        f.type == ValueType::I32 ? 4 : (f.type == ValueType::U8 ? 1 : 8)});
  }
  return g;
}

}  // namespace

void writeSnapshot(MPI_Comm comm, const std::string& path, const SnapshotHeader& header,
                   const Particles& fluid, const Particles* boundary) {
  ErrorSilencer silence;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string tmp = path + ".tmp";
  unsigned long long local[2] = {fluid.nOwned, boundary ? boundary->nOwned : 0}, counts[2] = {0, 0};
  MPI_Allreduce(local, counts, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  try {
    writeHdf5(comm, tmp, header, fluid, boundary, counts);  // throws on all ranks alike, handles closed
  } catch (...) {
    if (rank == 0) std::remove(tmp.c_str());
    throw;
  }
  std::string err;
  if (rank == 0) {
    try {
      if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw std::runtime_error("snapshot '" + path + "': cannot rename '" + tmp + "' to it");
      }
      const std::size_t slash = path.find_last_of('/');
      const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
      writeXdmf(xdmfPathFor(path), base, header.time,
                {xdmfGrid("Fluid", kGroupNames[0], counts[0], fluid),
                 xdmfGrid("Boundary", kGroupNames[1], counts[1], boundary ? *boundary : fluid)});
    } catch (const std::exception& e) {
      err = e.what();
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
