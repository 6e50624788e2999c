// SnapshotReader: reads a snapshot written by Snapshot.cpp back into particles (every field, both
// particle types, the header and its extra attributes), with a clear error for a missing, truncated
// or malformed file.
#include <fstream>
#include <stdexcept>

#include "SnapshotHdf5.hpp"
#include "sph/io/CrashProbe.hpp"

namespace sph {
namespace {

using namespace snapshot_hdf5;

/// Bounds on what the header may hold (the writer's are a few values and short names): a larger
/// attribute is refused as corrupt before anything is allocated for it.
constexpr hssize_t kMaxHeaderValues = 1 << 16;
constexpr std::size_t kMaxStringBytes = 1 << 16;

/// Whether `obj` has the attribute; a lookup that fails (a corrupt object header) is an error, not
/// "absent", so that a damaged file is never read as one of another layout.
bool hasAttr(const Checker& c, hid_t obj, const std::string& where, const std::string& name) {
  const htri_t r = H5Aexists(obj, name.c_str());
  if (r < 0) c.fail("cannot look up attribute " + where + "/" + name + " (file corrupt?)");
  return r > 0;
}

/// Whether the link `name` below `loc` (named `path` in messages) exists; a failed lookup is an error.
bool hasLink(const Checker& c, hid_t loc, const std::string& name, const std::string& path) {
  const htri_t r = H5Lexists(loc, name.c_str(), H5P_DEFAULT);
  if (r < 0) c.fail("cannot look up " + path + " (file corrupt?)");
  return r > 0;
}

Handle openAttr(const Checker& c, hid_t obj, const std::string& where, const std::string& name) {
  if (!hasAttr(c, obj, where, name)) c.fail("missing attribute " + where + "/" + name);
  return c.make(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + where + "/" + name);
}

hssize_t attrPoints(const Checker& c, hid_t attr, const std::string& what) {
  Handle space = c.make(H5Aget_space(attr), H5Sclose, "get dataspace of attribute " + what);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) c.fail("get size of attribute " + what);
  return n;
}

void readNumAttr(const Checker& c, hid_t obj, const std::string& where, const std::string& name, hid_t mem, void* out,
                 hssize_t n) {
  Handle attr = openAttr(c, obj, where, name);
  const hssize_t have = attrPoints(c, attr.get(), where + "/" + name);
  if (have != n)
    c.fail("wrong shape: attribute " + where + "/" + name + " has " + std::to_string(have) + " values, expected " +
           std::to_string(n));
  c.ok(H5Aread(attr.get(), mem, out), "read attribute " + where + "/" + name);
}

std::string readStringAttr(const Checker& c, hid_t obj, const std::string& where, const std::string& name) {
  const std::string what = where + "/" + name;
  Handle attr = openAttr(c, obj, where, name);
  Handle type = c.make(H5Aget_type(attr.get()), H5Tclose, "get type of attribute " + what);
  if (H5Tget_class(type.get()) != H5T_STRING) c.fail("attribute " + what + " is not a string");
  if (attrPoints(c, attr.get(), what) != 1) c.fail("wrong shape: attribute " + what + " is not one string");
  Handle mem = c.make(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  if (H5Tis_variable_str(type.get()) > 0) {
    c.ok(H5Tset_size(mem.get(), H5T_VARIABLE), "set string size");
    char* s = nullptr;
    c.ok(H5Aread(attr.get(), mem.get(), &s), "read attribute " + what);
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0) c.fail("get size of attribute " + what);
  if (size > kMaxStringBytes)
    c.fail("attribute " + what + " is a string of " + std::to_string(size) + " bytes, beyond the " +
           std::to_string(kMaxStringBytes) + " a header string may have (corrupt file?)");
  c.ok(H5Tset_size(mem.get(), size), "set string size");
  std::string buf(size, '\0');
  c.ok(H5Aread(attr.get(), mem.get(), &buf[0]), "read attribute " + what);
  return buf.substr(0, buf.find('\0'));
}

herr_t collectName(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

// ---------------------------------------------------------------- reading

/// Refuses a dataset without filters (compression) that stores fewer bytes than `n` rows of
/// `components` values of `type` need: its count or shape is corrupt, or it was never wholly written.
void checkStored(const Checker& c, hid_t dataset, hid_t type, hsize_t n, hsize_t components, const std::string& what) {
  Handle dcpl = c.make(H5Dget_create_plist(dataset), H5Pclose, "get creation properties of " + what);
  const int filters = H5Pget_nfilters(dcpl.get());
  if (filters < 0) c.fail("get filters of " + what);
  if (filters > 0 || n == 0) return;  // compressed: its stored size says nothing about its count
  const std::size_t valueSize = H5Tget_size(type);
  if (valueSize == 0) c.fail("get type size of " + what);
  const hsize_t stored = H5Dget_storage_size(dataset);
  if (stored / valueSize / components < n)  // divisions: n x components x valueSize may overflow
    c.fail("truncated dataset: " + what + " stores " + std::to_string(stored) + " bytes, fewer than its " +
           std::to_string(n) + " x " + std::to_string(components) + " values of " + std::to_string(valueSize) +
           " bytes need (file truncated or corrupt?)");
}

/// Reads the datasets of the fields of `p`'s layout. A missing dataset is an error for the core
/// fields every run writes, and, with `strict`, for every field a restart needs; other missing
/// datasets leave their field zero. The names of the datasets read go to `found`. Every dataset's
/// shape, type and stored size is checked before `p` is sized, so that a corrupt count `n` is
/// refused instead of allocated.
void readGroup(const Checker& c, hid_t file, const char* groupName, std::uint64_t n, Particles& p, bool strict,
               std::vector<std::string>& found, const double offset[3]) {
  p.resize(0);
  p.nOwned = 0;
  if (!hasLink(c, file, groupName + 1, groupName)) {
    if (n == 0) return;
    c.fail(std::string("missing group ") + groupName + " (NumPart_Total says " + std::to_string(n) + ")");
  }
  Handle g = c.make(H5Gopen2(file, groupName, H5P_DEFAULT), H5Gclose, std::string("open group ") + groupName);
  const std::shared_ptr<const StateLayout> always = StateDeclaration().layout();  // the core fields of every run
  struct Present {
    std::size_t column;  ///< index into datasetColumns(p)
    Handle dataset;
  };
  std::vector<Present> present;
  const std::vector<DatasetColumn> columns = datasetColumns(p);
  for (std::size_t ci = 0; ci < columns.size(); ++ci) {
    const FieldSpec& f = *columns[ci].spec;
    const std::string what = std::string(groupName) + "/" + f.dataset;
    if (!hasLink(c, g.get(), f.dataset, what)) {
      bool required = strict && f.restart;
      for (int k = 0; k < kFieldCount; ++k)
        if (always->has(static_cast<Field>(k)) && fieldSpec(static_cast<Field>(k)).dataset == f.dataset)
          required = true;
      if (required) c.fail("missing dataset " + what + (strict ? " (this scene needs it to restart)" : ""));
      continue;
    }
    Handle d = c.make(H5Dopen2(g.get(), f.dataset.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + what);
    Handle space = c.make(H5Dget_space(d.get()), H5Sclose, "get dataspace of " + what);
    hsize_t dims[2] = {0, 0};
    const int nd = H5Sget_simple_extent_ndims(space.get());
    if (nd < 0) c.fail("get rank of " + what);
    if (nd > 2) c.fail("wrong shape: " + what + " has rank " + std::to_string(nd));
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    const hsize_t comps = static_cast<hsize_t>(f.components);
    if (nd != (comps == 1 ? 1 : 2) || dims[0] != n || (comps > 1 && dims[1] != comps))
      c.fail("wrong shape: " + what + " is " + std::to_string(dims[0]) +
             (nd == 2 ? " x " + std::to_string(dims[1]) : "") + ", expected " + std::to_string(n) +
             (comps > 1 ? " x " + std::to_string(comps) : ""));
    Handle type = c.make(H5Dget_type(d.get()), H5Tclose, "get type of " + what);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) c.fail("wrong type: " + what + " is not numeric");
    checkStored(c, d.get(), type.get(), n, comps, what);
    present.push_back({ci, std::move(d)});
  }
  try {
    p.resize(static_cast<std::size_t>(n));
  } catch (const std::bad_alloc&) {
    c.fail(std::string("cannot allocate memory for the ") + std::to_string(n) + " particles of " + groupName);
  }
  p.nOwned = p.size();
  const std::vector<DatasetColumn> sized = datasetColumns(p);
  for (const Present& entry : present) {
    const FieldSpec& f = *sized[entry.column].spec;
    if (n > 0)
      c.ok(H5Dread(entry.dataset.get(), memType(f.type), H5S_ALL, H5S_ALL, H5P_DEFAULT, sized[entry.column].data),
           "read dataset " + std::string(groupName) + "/" + f.dataset + " (file truncated or corrupt?)");
    found.push_back(f.dataset);
  }
  // Back to the solver's frame: the exact positions where the writer kept them, else the shift undone.
  if (n == 0) return;
  const std::string solver = std::string(groupName) + "/" + kSolverCoordinates;
  if (hasLink(c, g.get(), kSolverCoordinates, solver)) {
    Handle d = c.make(H5Dopen2(g.get(), kSolverCoordinates, H5P_DEFAULT), H5Dclose, "open dataset " + solver);
    Handle space = c.make(H5Dget_space(d.get()), H5Sclose, "get dataspace of " + solver);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space.get()) != 2 ||
        (H5Sget_simple_extent_dims(space.get(), dims, nullptr), dims[0] != n) || dims[1] != 3)
      c.fail("wrong shape: " + solver + ", expected " + std::to_string(n) + " x 3");
    c.ok(H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.pos.data()),
         "read dataset " + solver + " (file truncated or corrupt?)");
    return;
  }
  for (Vec3& x : p.pos)
    for (int a = 0; a < 3; ++a)
      if (offset[a] != 0.0) x[a] += offset[a];
}

SnapshotContents readFile(const std::string& path, const std::shared_ptr<const StateLayout>& layout, bool strict) {
  const Checker c{path};
  if (!std::ifstream(path, std::ios::binary).good())
    throw std::runtime_error("snapshot '" + path + "': cannot open (file does not exist or is not readable)");
  if (H5Fis_hdf5(path.c_str()) <= 0) c.fail("not a valid HDF5 file");
  Handle file = c.make(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                       "cannot open as HDF5 (truncated or corrupt file)");
  SnapshotContents out;
  SnapshotHeader& h = out.header;
  if (!hasLink(c, file.get(), "Header", "/Header")) c.fail("missing group /Header");
  Handle g = c.make(H5Gopen2(file.get(), "/Header", H5P_DEFAULT), H5Gclose, "open group /Header");
  std::int32_t dim = 0;
  double box[3], lo[3], offset[3] = {0, 0, 0};
  readNumAttr(c, g.get(), "/Header", "Time", H5T_NATIVE_DOUBLE, &h.time, 1);
  readNumAttr(c, g.get(), "/Header", "Step", H5T_NATIVE_INT64, &h.step, 1);
  const bool solverDim = hasAttr(c, g.get(), "/Header", "SolverDimension");  // SWIFT layout: Dimension is 3
  readNumAttr(c, g.get(), "/Header", solverDim ? "SolverDimension" : "Dimension", H5T_NATIVE_INT32, &dim, 1);
  // NumPart_Total: 7 entries (SWIFT layout) or 2 (files written before it); fluid and boundary first.
  std::vector<std::uint64_t> num;
  {
    Handle attr = openAttr(c, g.get(), "/Header", "NumPart_Total");
    const hssize_t n = attrPoints(c, attr.get(), "/Header/NumPart_Total");
    if (n < 2 || n > kMaxHeaderValues)
      c.fail("wrong shape: attribute /Header/NumPart_Total has " + std::to_string(n) + " values, expected 7");
    num.resize(static_cast<std::size_t>(n));
    c.ok(H5Aread(attr.get(), H5T_NATIVE_UINT64, num.data()), "read attribute /Header/NumPart_Total");
  }
  // The scene's domain: DomainMin/DomainSize (SWIFT layout, whose BoxSize is the file's box), or
  // the BoxMin/BoxSize of older files (whose coordinates were not shifted).
  const bool swiftLayout = hasAttr(c, g.get(), "/Header", "DomainMin");
  readNumAttr(c, g.get(), "/Header", swiftLayout ? "DomainSize" : "BoxSize", H5T_NATIVE_DOUBLE, box, 3);
  readNumAttr(c, g.get(), "/Header", swiftLayout ? "DomainMin" : "BoxMin", H5T_NATIVE_DOUBLE, lo, 3);
  if (hasAttr(c, g.get(), "/Header", "CoordinateOffset"))
    readNumAttr(c, g.get(), "/Header", "CoordinateOffset", H5T_NATIVE_DOUBLE, offset, 3);
  h.dimension = dim;
  h.boxSize = {box[0], box[1], box[2]};
  h.boxMin = {lo[0], lo[1], lo[2]};
  h.scene = readStringAttr(c, g.get(), "/Header", "Scene");
  h.kernel = readStringAttr(c, g.get(), "/Header", "Kernel");
  if (hasAttr(c, g.get(), "/Header", "LengthUnit")) {
    h.units.length = readStringAttr(c, g.get(), "/Header", "LengthUnit");
    h.units.mass = readStringAttr(c, g.get(), "/Header", "MassUnit");
    h.units.time = readStringAttr(c, g.get(), "/Header", "TimeUnit");
  }

  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(g.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collectName, &names) < 0) {
    names.clear();
    idx = 0;
    c.ok(H5Aiterate2(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collectName, &names), "list /Header attributes");
  }
  for (const std::string& name : names) {
    bool standard = false;
    for (const char* s : kStandardAttrs) standard = standard || name == s;
    if (standard) continue;
    Handle attr = openAttr(c, g.get(), "/Header", name);
    Handle type = c.make(H5Aget_type(attr.get()), H5Tclose, "get type of attribute /Header/" + name);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) continue;  // only numeric extras are ours
    const hssize_t points = attrPoints(c, attr.get(), "/Header/" + name);
    if (points > kMaxHeaderValues)
      c.fail("attribute /Header/" + name + " has " + std::to_string(points) + " values, beyond the " +
             std::to_string(kMaxHeaderValues) + " a header attribute may have (corrupt file?)");
    if (cls == H5T_INTEGER && points == 1) {  // e.g. RestartSnapshotIndex
      std::int64_t value = 0;
      c.ok(H5Aread(attr.get(), H5T_NATIVE_INT64, &value), "read attribute /Header/" + name);
      h.integerAttributes.emplace_back(name, value);
      continue;
    }
    std::vector<double> values(static_cast<std::size_t>(points));
    if (!values.empty()) c.ok(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, values.data()), "read attribute /Header/" + name);
    h.extraAttributes.emplace_back(name, std::move(values));
  }
  c.ok(g.close(), "close group /Header");

  if (!hasLink(c, file.get(), "Units", "/Units")) c.fail("missing group /Units");
  if (!swiftLayout) {  // files before the SWIFT layout: the unit names as strings in /Units
    Handle u = c.make(H5Gopen2(file.get(), "/Units", H5P_DEFAULT), H5Gclose, "open group /Units");
    h.units.length = readStringAttr(c, u.get(), "/Units", "Length");
    h.units.mass = readStringAttr(c, u.get(), "/Units", "Mass");
    h.units.time = readStringAttr(c, u.get(), "/Units", "Time");
    c.ok(u.close(), "close group /Units");
  }

  out.fluid = Particles(layout);
  out.boundary = Particles(layout);
  readGroup(c, file.get(), kGroupNames[0], num[0], out.fluid, strict, out.datasets, offset);
  std::vector<std::string> boundaryDatasets;
  readGroup(c, file.get(), kGroupNames[1], num[1], out.boundary, strict, boundaryDatasets, offset);
  c.ok(file.close(), "close file");
  return out;
}

}  // namespace

SnapshotContents readSnapshot(MPI_Comm comm, const std::string& path) {
  return readSnapshot(comm, path, fullLayout(), false);
}

SnapshotContents readSnapshot(MPI_Comm comm, const std::string& path, const std::shared_ptr<const StateLayout>& layout,
                              bool strict) {
  ErrorSilencer silence;
  SnapshotContents out;
  std::string err;
  // A file that crashes the HDF5 library itself (found by the fuzzer) is read first in a child
  // process on one rank, and refused if the child dies.
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) {
    const std::string crash = probeForCrash([&] { readFile(path, layout, strict); });
    if (!crash.empty()) err = "snapshot '" + path + "': " + crash;
  }
  agree(comm, err);
  try {
    out = readFile(path, layout, strict);
  } catch (const std::exception& e) {
    err = e.what();
  }
  agree(comm, err);  // all ranks read the same file; throw everywhere if any rank failed
  return out;
}

}  // namespace sph
