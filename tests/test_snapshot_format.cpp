// test_snapshot_format: the SWIFT-compatible layout of the snapshots (what swiftsimio and yt read),
// checked with the raw HDF5 API: the /Header arrays (NumPart_* of 7 types, MassTable, Redshift,
// Scale-factor, NumFilesPerSnapshot, Flag_*, BoxSize with unit-thick unused axes, Dimension 3 and
// SolverDimension), /Units with the cgs factors, the Policy/Cosmology/Parameters/HydroScheme/
// SubgridScheme/Code groups, SWIFT's per-dataset unit attributes from each field's quantity,
// Coordinates inside [0, BoxSize) while readSnapshot returns the solver's positions bit for bit, an
// integer RestartSnapshotIndex; a file in the older layout still read; the unit system (known names, cgs factors,
// simplified strings); and a scene with an unknown unit refused (exit 2, key and known names in the message).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "process_support.hpp"
#include "sph/core/Units.hpp"
#include "sph/io/Snapshot.hpp"

namespace fs = std::filesystem;
using namespace sph;

namespace {

int commRank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int commSize() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

std::vector<double> rawNumbers(const std::string& file, const char* obj, const char* name, bool* isInteger = nullptr) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::vector<double> out;
  if (f >= 0 && H5Aexists_by_name(f, obj, name, H5P_DEFAULT) > 0) {
    hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t s = H5Aget_space(a), t = H5Aget_type(a);
    if (isInteger) *isInteger = H5Tget_class(t) == H5T_INTEGER;
    out.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    if (!out.empty()) H5Aread(a, H5T_NATIVE_DOUBLE, out.data());
    if (H5Sget_simple_extent_type(s) == H5S_SCALAR) out.insert(out.begin(), NAN);  // marks a scalar
    H5Tclose(t);
    H5Sclose(s);
    H5Aclose(a);
  }
  if (f >= 0) H5Fclose(f);
  return out;
}

std::string rawString(const std::string& file, const char* obj, const char* name) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::string buf;
  if (H5Aexists_by_name(f, obj, name, H5P_DEFAULT) > 0) {
    hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    buf.assign(H5Tget_size(t), '\0');
    H5Aread(a, t, &buf[0]);
    H5Tclose(t);
    H5Aclose(a);
  }
  H5Fclose(f);
  return buf.substr(0, buf.find('\0'));
}

std::vector<double> rawDataset(const std::string& file, const char* path) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

bool rawExists(const std::string& file, const char* link) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool e = H5Lexists(f, link, H5P_DEFAULT) > 0;
  H5Fclose(f);
  return e;
}

std::vector<double> arrayOf(std::vector<double> v) { return v; }

}  // namespace

TEST(UnitSystem, SimplifiedStrings) {
  const UnitSystem si;
  EXPECT_EQ(si.velocity(), "m/s");
  EXPECT_EQ(si.acceleration(), "m/s^2");
  EXPECT_EQ(si.density(1), "kg/m");
  EXPECT_EQ(si.density(2), "kg/m^2");
  EXPECT_EQ(si.density(3), "kg/m^3");
  EXPECT_EQ(si.pressure(1), "kg m/s^2");
  EXPECT_EQ(si.pressure(2), "kg/s^2");
  EXPECT_EQ(si.pressure(3), "kg/(m s^2)");
  EXPECT_EQ(si.specificEnergy(), "m^2/s^2");
  EXPECT_EQ(si.viscosity(2), "kg/s");
  EXPECT_EQ(si.viscosity(3), "kg/(m s)");
  EXPECT_EQ(si.format({}), "dimensionless");
  EXPECT_EQ(si.format({0, 0, -1}), "1/s");
}

TEST(UnitSystem, CgsFactorsAndUnknownNames) {
  UnitSystem u;
  EXPECT_DOUBLE_EQ(u.lengthCgs(), 100.0);
  EXPECT_DOUBLE_EQ(u.massCgs(), 1000.0);
  EXPECT_DOUBLE_EQ(u.timeCgs(), 1.0);
  EXPECT_DOUBLE_EQ(u.cgsFactor(UnitSystem::pressureDims(3)), 10.0);  // 1 Pa = 10 g/(cm s^2)
  u = UnitSystem{"km", "M_sun", "yr"};
  EXPECT_DOUBLE_EQ(u.lengthCgs(), 1e5);
  EXPECT_DOUBLE_EQ(u.massCgs(), 1.98841e33);
  EXPECT_DOUBLE_EQ(u.timeCgs(), 3.15576e7);
  u.time = "banana";
  try {
    u.timeCgs();
    FAIL() << "an unknown unit name was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'banana'"), std::string::npos) << m;
    EXPECT_NE(m.find("s, ms, us"), std::string::npos) << m;
  }
}

class SnapshotFormat : public ::testing::Test {
 protected:
  void SetUp() override {
    char buf[256] = {0};
    if (commRank() == 0) {
      std::string tmpl = (fs::temp_directory_path() / "sph_snapshot_format_XXXXXX").string();
      std::snprintf(buf, sizeof(buf), "%s", tmpl.c_str());
      if (!mkdtemp(buf)) buf[0] = '\0';
    }
    MPI_Bcast(buf, sizeof(buf), MPI_CHAR, 0, MPI_COMM_WORLD);
    dir = buf;
    ASSERT_FALSE(dir.empty());
  }
  void TearDown() override {
    MPI_Barrier(MPI_COMM_WORLD);
    if (commRank() == 0) fs::remove_all(dir);
  }
  std::string dir;
};

/// A 2D scene with a negative domain minimum and walls outside the domain: the file's Coordinates
/// must still lie in [0, BoxSize), and the reader must return the solver's positions exactly.
TEST_F(SnapshotFormat, SwiftHeaderUnitsAndShiftedCoordinates) {
  const int rank = commRank();
  const std::size_t nFluid = 20, nWall = 6;
  Particles fluid, wall;
  fluid.resize(nFluid);
  wall.resize(nWall);
  for (std::size_t i = 0; i < nFluid; ++i) {
    const double a = static_cast<double>(i + nFluid * static_cast<std::size_t>(rank));
    fluid.id[i] = static_cast<std::uint64_t>(a);
    fluid.pos[i] = {-0.3 + 0.0271 * a / commSize() + 1e-17, -0.1 + 0.0093 * std::fmod(a, 7.0), 0.0};
    fluid.rho[i] = 1.0 + 0.01 * a;
    fluid.pressure[i] = 2.0 + a;
    fluid.mass[i] = 1e-4;
    fluid.h[i] = 0.013;
  }
  for (std::size_t i = 0; i < nWall; ++i) {
    wall.id[i] = 1000 + i + nWall * static_cast<std::size_t>(rank);
    wall.pos[i] = {-0.3 + 0.1 * static_cast<double>(i), -0.13, 0.0};  // below the domain
    wall.rho[i] = 1.0;
    wall.mass[i] = 1e-4;
    wall.h[i] = 0.013;
  }
  fluid.nOwned = nFluid;
  wall.nOwned = nWall;
  SnapshotHeader h;
  h.time = 0.5;
  h.step = 12;
  h.dimension = 2;
  h.boxMin = {-0.3, -0.1, 0.0};
  h.boxSize = {0.6, 0.2, 0.0};
  h.scene = "format_2d";
  h.kernel = "wendland_c2";
  h.extraAttributes = {{"RestartStabilityLimit", {1e-3}}};
  h.integerAttributes = {{"RestartSnapshotIndex", 7}};
  const std::string path = dir + "/snapshot_0007.h5";
  writeSnapshot(MPI_COMM_WORLD, path, h, fluid, &wall);

  const double nf = static_cast<double>(nFluid * static_cast<std::size_t>(commSize()));
  const double nw = static_cast<double>(nWall * static_cast<std::size_t>(commSize()));
  if (rank == 0) {
    // Header: SWIFT's arrays.
    EXPECT_EQ(rawNumbers(path, "/Header", "NumPart_Total"), arrayOf({nf, nw, 0, 0, 0, 0, 0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "NumPart_ThisFile"), arrayOf({nf, nw, 0, 0, 0, 0, 0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "NumPart_Total_HighWord"), arrayOf({0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "MassTable"), arrayOf({0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "Time"), arrayOf({0.5}));
    EXPECT_EQ(rawNumbers(path, "/Header", "Redshift"), arrayOf({0.0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "Scale-factor"), arrayOf({1.0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "NumFilesPerSnapshot"), arrayOf({1.0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "Flag_Entropy_ICs"), arrayOf({0.0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "Dimension"), arrayOf({3.0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "SolverDimension"), arrayOf({2.0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "DomainMin"), arrayOf({-0.3, -0.1, 0.0}));
    EXPECT_EQ(rawNumbers(path, "/Header", "DomainSize"), arrayOf({0.6, 0.2, 0.0}));
    EXPECT_FALSE(rawNumbers(path, "/Header", "BoxMin").size()) << "BoxMin is not a SWIFT attribute";
    EXPECT_EQ(rawString(path, "/Header", "Code"), "SWIFT");
    EXPECT_EQ(rawString(path, "/Header", "LengthUnit"), "m");
    bool integer = false;
    EXPECT_EQ(rawNumbers(path, "/Header", "RestartSnapshotIndex", &integer), arrayOf({7.0}));
    EXPECT_TRUE(integer) << "RestartSnapshotIndex must be an integer attribute";
    const std::vector<double> box = rawNumbers(path, "/Header", "BoxSize"),
                              off = rawNumbers(path, "/Header", "CoordinateOffset");
    ASSERT_EQ(box.size(), 3u);
    ASSERT_EQ(off.size(), 3u);
    EXPECT_DOUBLE_EQ(box[0], 0.6);  // the fluid lies inside the domain along x
    EXPECT_DOUBLE_EQ(off[0], -0.3);
    EXPECT_GT(box[1], 0.2);  // the walls lie below the domain: the box is widened
    EXPECT_EQ(box[2], 1.0);  // the unused axis: one length unit, the particles in its middle
    EXPECT_EQ(off[2], -0.5);
    for (const char* group : {"/PartType0/Coordinates", "/PartType1/Coordinates"}) {
      const std::vector<double> x = rawDataset(path, group);
      for (std::size_t k = 0; k < x.size(); ++k) {
        EXPECT_GE(x[k], 0.0) << group << " value " << k;
        EXPECT_LT(x[k], box[k % 3]) << group << " value " << k;
      }
    }
    // Units: the cgs factors, and nothing else (swiftsimio reads every attribute as one).
    EXPECT_EQ(rawNumbers(path, "/Units", "Unit length in cgs (U_L)"), arrayOf({100.0}));
    EXPECT_EQ(rawNumbers(path, "/Units", "Unit mass in cgs (U_M)"), arrayOf({1000.0}));
    EXPECT_EQ(rawNumbers(path, "/Units", "Unit time in cgs (U_t)"), arrayOf({1.0}));
    EXPECT_EQ(rawNumbers(path, "/Units", "Unit current in cgs (U_I)"), arrayOf({1.0}));
    EXPECT_EQ(rawNumbers(path, "/Units", "Unit temperature in cgs (U_T)"), arrayOf({1.0}));
    EXPECT_TRUE(rawString(path, "/Units", "Length").empty());
    // The groups yt's SWIFT frontend opens.
    for (const char* g : {"/Policy", "/Cosmology", "/Parameters", "/HydroScheme", "/SubgridScheme", "/Code"})
      EXPECT_TRUE(rawExists(path, g)) << g;
    EXPECT_EQ(rawString(path, "/Parameters", "InitialConditions:periodic"), "0");
    // Per-dataset attributes: a 2D density is M L^-2, a 2D pressure M t^-2.
    const char* rho = "/PartType0/Densities";
    EXPECT_EQ(rawNumbers(path, rho, "U_L exponent"), arrayOf({-2.0}));
    EXPECT_EQ(rawNumbers(path, rho, "U_M exponent"), arrayOf({1.0}));
    EXPECT_EQ(rawNumbers(path, rho, "U_t exponent"), arrayOf({0.0}));
    EXPECT_EQ(rawNumbers(path, rho, "U_I exponent"), arrayOf({0.0}));
    EXPECT_EQ(rawNumbers(path, rho, "U_T exponent"), arrayOf({0.0}));
    EXPECT_EQ(rawNumbers(path, rho, "a-scale exponent"), arrayOf({0.0}));
    EXPECT_EQ(rawNumbers(path, rho, "h-scale exponent"), arrayOf({0.0}));
    EXPECT_DOUBLE_EQ(rawNumbers(path, rho, "Conversion factor to CGS (not including cosmology)").at(0), 0.1);
    EXPECT_DOUBLE_EQ(rawNumbers(path, rho, "Conversion factor to physical CGS (including cosmology)").at(0), 0.1);
    EXPECT_EQ(rawString(path, rho, "Expression for physical CGS units"), "[ g/cm^2 ]");
    EXPECT_EQ(rawString(path, rho, "Units"), "kg/m^2");
    EXPECT_FALSE(rawString(path, rho, "Description").empty());
    EXPECT_EQ(rawString(path, rho, "Lossy compression filter"), "None");
    EXPECT_EQ(rawString(path, "/PartType0/Pressures", "Units"), "kg/s^2");
    EXPECT_EQ(rawNumbers(path, "/PartType0/Pressures", "U_t exponent"), arrayOf({-2.0}));
    EXPECT_EQ(rawNumbers(path, "/PartType0/Velocities", "U_L exponent"), arrayOf({1.0}));
    EXPECT_EQ(rawString(path, "/PartType0/ParticleIDs", "Units"), "dimensionless");
  }
  // The reader returns the solver's frame, bit for bit, and the header as written.
  const SnapshotContents s = readSnapshot(MPI_COMM_WORLD, path);
  EXPECT_EQ(s.header.dimension, 2);
  EXPECT_EQ(s.header.boxMin, h.boxMin);
  EXPECT_EQ(s.header.boxSize, h.boxSize);
  EXPECT_EQ(s.header.units.length, "m");
  ASSERT_EQ(s.header.integerAttributes.size(), 1u);
  EXPECT_EQ(s.header.integerAttributes[0].first, "RestartSnapshotIndex");
  EXPECT_EQ(s.header.integerAttributes[0].second, 7);
  ASSERT_EQ(s.header.extraAttributes.size(), 1u);
  EXPECT_EQ(s.header.extraAttributes[0].first, "RestartStabilityLimit");
  ASSERT_EQ(s.fluid.size(), static_cast<std::size_t>(nf));
  ASSERT_EQ(s.boundary.size(), static_cast<std::size_t>(nw));
  const std::size_t mine = nFluid * static_cast<std::size_t>(rank);  // rank blocks in rank order
  for (std::size_t i = 0; i < nFluid; ++i) {
    EXPECT_EQ(s.fluid.id[mine + i], fluid.id[i]);
    EXPECT_EQ(s.fluid.pos[mine + i], fluid.pos[i]) << "particle " << fluid.id[i];
  }
  for (std::size_t i = 0; i < nWall; ++i)
    EXPECT_EQ(s.boundary.pos[nWall * static_cast<std::size_t>(rank) + i], wall.pos[i]);
}

namespace {
void writeAttr(hid_t obj, const char* name, hid_t type, const void* data, hsize_t n, bool scalar = false) {
  hid_t space = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, data);
  H5Aclose(a);
  H5Sclose(space);
}
void writeText(hid_t obj, const char* name, const std::string& value) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, value.size() + 1);
  writeAttr(obj, name, t, value.c_str(), 1, true);
  H5Tclose(t);
}
void writeData(hid_t g, const char* name, hid_t type, const void* data, hsize_t n, hsize_t comps) {
  const hsize_t dims[2] = {n, comps};
  hid_t space = H5Screate_simple(comps == 1 ? 1 : 2, dims, nullptr);
  hid_t d = H5Dcreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(d);
  H5Sclose(space);
}
}  // namespace

/// A file in the layout before the SWIFT one (scalar header values, NumPart_Total of 2, BoxMin,
/// unit names as strings in /Units, unshifted coordinates, RestartSnapshotIndex a double) still reads.
TEST_F(SnapshotFormat, OlderLayoutStillReads) {
  const std::string path = dir + "/old.h5";
  const std::size_t n = 3;
  if (commRank() == 0) {
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hid_t h = H5Gcreate2(f, "/Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double time = 0.25, box[3] = {2, 1, 0}, lo[3] = {-1, -0.5, 0}, index = 4;
    const std::int64_t step = 9;
    const std::int32_t dim = 2;
    const std::uint64_t num[2] = {n, 0};
    writeAttr(h, "Time", H5T_NATIVE_DOUBLE, &time, 1, true);
    writeAttr(h, "Step", H5T_NATIVE_INT64, &step, 1, true);
    writeAttr(h, "Dimension", H5T_NATIVE_INT32, &dim, 1, true);
    writeAttr(h, "NumPart_Total", H5T_NATIVE_UINT64, num, 2);
    writeAttr(h, "BoxSize", H5T_NATIVE_DOUBLE, box, 3);
    writeAttr(h, "BoxMin", H5T_NATIVE_DOUBLE, lo, 3);
    writeAttr(h, "RestartSnapshotIndex", H5T_NATIVE_DOUBLE, &index, 1);
    writeText(h, "Scene", "old");
    writeText(h, "Kernel", "cubic_spline");
    H5Gclose(h);
    hid_t u = H5Gcreate2(f, "/Units", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    writeText(u, "Length", "cm");
    writeText(u, "Mass", "g");
    writeText(u, "Time", "ms");
    H5Gclose(u);
    hid_t g = H5Gcreate2(f, "/PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::uint64_t ids[n] = {0, 1, 2};
    const double pos[3 * n] = {-0.9, -0.4, 0, 0.1, 0.2, 0, 0.7, 0.3, 0}, vel[3 * n] = {}, one[n] = {1, 1, 1};
    const std::int32_t mat[n] = {};
    writeData(g, "ParticleIDs", H5T_NATIVE_UINT64, ids, n, 1);
    writeData(g, "Coordinates", H5T_NATIVE_DOUBLE, pos, n, 3);
    writeData(g, "Velocities", H5T_NATIVE_DOUBLE, vel, n, 3);
    writeData(g, "Accelerations", H5T_NATIVE_DOUBLE, vel, n, 3);
    for (const char* name : {"Masses", "Densities", "Pressures", "SmoothingLengths"})
      writeData(g, name, H5T_NATIVE_DOUBLE, one, n, 1);
    writeData(g, "MaterialIDs", H5T_NATIVE_INT32, mat, n, 1);
    H5Gclose(g);
    H5Fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const SnapshotContents s = readSnapshot(MPI_COMM_WORLD, path);
  EXPECT_EQ(s.header.dimension, 2);
  EXPECT_EQ(s.header.step, 9);
  EXPECT_EQ(s.header.boxMin, (Vec3{-1, -0.5, 0}));
  EXPECT_EQ(s.header.boxSize, (Vec3{2, 1, 0}));
  EXPECT_EQ(s.header.units.length, "cm");
  EXPECT_EQ(s.header.units.time, "ms");
  ASSERT_EQ(s.fluid.size(), n);
  EXPECT_EQ(s.fluid.pos[0], (Vec3{-0.9, -0.4, 0}));  // no shift to undo
  EXPECT_EQ(s.fluid.pos[2], (Vec3{0.7, 0.3, 0}));
  ASSERT_EQ(s.header.extraAttributes.size(), 1u);
  EXPECT_EQ(s.header.extraAttributes[0].first, "RestartSnapshotIndex");
  EXPECT_EQ(s.header.extraAttributes[0].second, std::vector<double>{4.0});
}

/// Reserved names (the SWIFT header's) are refused as extra attributes.
TEST_F(SnapshotFormat, ReservedExtraNamesRefused) {
  Particles p;
  p.resize(1);
  p.nOwned = 1;
  SnapshotHeader h;
  h.dimension = 1;
  h.boxSize = {1, 0, 0};
  h.integerAttributes = {{"NumFilesPerSnapshot", 2}};
  EXPECT_THROW(writeSnapshot(MPI_COMM_WORLD, dir + "/bad.h5", h, p, nullptr), std::runtime_error);
  h.integerAttributes.clear();
  h.units.mass = "stone";
  try {
    writeSnapshot(MPI_COMM_WORLD, dir + "/bad.h5", h, p, nullptr);
    FAIL() << "an unknown unit was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'stone'"), std::string::npos) << e.what();
  }
}

/// A scene naming an unknown unit is refused before it runs: exit 2, the key and the known names.
TEST(SceneUnits, UnknownUnitRefused) {
  if (commRank() != 0) return;
  const std::string scene = std::string(SPH_SOURCE_DIR) + "/tests/scenes/blast_2d.yaml";
  sphtest::TempDir out;
  const sphtest::Result r = sphtest::runSph(sphtest::quote(scene) + " --quiet --output " + sphtest::quote(out / "o") +
                                            " --set units.time=banana");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  const std::string m = r.out + r.err;
  EXPECT_NE(m.find("units.time"), std::string::npos) << m;
  EXPECT_NE(m.find("banana"), std::string::npos) << m;
  EXPECT_NE(m.find("ms"), std::string::npos) << m;
  EXPECT_NE(m.find("Gyr"), std::string::npos) << m;
  const sphtest::Result ok =
      sphtest::runSph(sphtest::quote(scene) + " --quiet --output " + sphtest::quote(out / "k") +
                      " --set units.length=cm --set units.mass=g --set units.time=ms --set time.end=1e-4");
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  const std::string snap = out / "k/snapshot_0000.h5";
  EXPECT_EQ(rawNumbers(snap, "/Units", "Unit length in cgs (U_L)"), arrayOf({1.0}));
  EXPECT_EQ(rawNumbers(snap, "/Units", "Unit time in cgs (U_t)"), arrayOf({1e-3}));
  EXPECT_EQ(rawString(snap, "/PartType0/Pressures", "Units"), "g/ms^2");
}
