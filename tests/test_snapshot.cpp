// Tests of the HDF5 snapshot writer/reader: round trip over ranks, header, XDMF, error handling.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "particle_message.hpp"
#include "sph/io/Snapshot.hpp"
#include "sph/io/Xdmf.hpp"

#ifndef SPH_VERSION
#define SPH_VERSION "unknown"
#endif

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

/// A fresh directory under /tmp made by rank 0 and shared with every rank; removed afterwards.
class SnapshotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char buf[256] = {0};
    if (commRank() == 0) {
      std::string tmpl = (fs::temp_directory_path() / "sph_snapshot_XXXXXX").string();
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

/// Deterministic particle from its id and set (0 fluid, 1 boundary), so every rank knows every value.
void fillParticle(Particles& p, std::size_t i, std::uint64_t id, int set) {
  const double a = static_cast<double>(id) + 0.1 * set;
  p.id[i] = id;
  p.pos[i] = {std::sin(a), std::cos(a) / 3.0, a * 1e-3};
  p.vel[i] = {1.0 / (a + 1.0), -a, std::sqrt(a)};
  p.mass[i] = 1e-3 * (1.0 + a);
  p.rho[i] = 1000.0 + std::exp(-a);
  p.pressure[i] = 1e5 * std::cos(a);
  p.u[i] = 2.5 + a / 7.0;
  p.h[i] = 0.01 + 1e-5 * a;
  p.material[i] = static_cast<std::int32_t>(id % 3) + set * 10;
}

/// Owned particles with ids [firstId, firstId + n), plus `halo` junk halo copies that must not be written.
Particles makeSet(std::uint64_t firstId, std::size_t n, int set, std::size_t halo = 0) {
  Particles p;
  p.resize(n + halo);
  for (std::size_t i = 0; i < n + halo; ++i) fillParticle(p, i, i < n ? firstId + i : 999999 + i, set);
  p.nOwned = n;
  return p;
}

std::size_t fluidCount(int r) { return 150 + 37 * static_cast<std::size_t>(r); }
std::size_t boundaryCount(int r) { return 40 + 11 * static_cast<std::size_t>(r); }

/// Checks `got` holds, in rank order, each rank's block of `count(r)` particles with ids from first(r).
void expectSet(const Particles& got, int set, const std::function<std::size_t(int)>& count,
               const std::function<std::uint64_t(int)>& first) {
  std::size_t total = 0;
  for (int r = 0; r < commSize(); ++r) total += count(r);
  ASSERT_EQ(got.size(), total);
  EXPECT_EQ(got.nOwned, total);
  Particles want;
  want.resize(1);
  std::size_t k = 0;
  for (int r = 0; r < commSize(); ++r) {
    for (std::size_t i = 0; i < count(r); ++i, ++k) {
      fillParticle(want, 0, first(r) + i, set);
      ASSERT_EQ(got.id[k], want.id[0]) << "position " << k << ", expected "
                                       << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.pos[k], want.pos[0]) << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.vel[k], want.vel[0]) << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.mass[k], want.mass[0]) << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.rho[k], want.rho[0]) << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.pressure[k], want.pressure[0]) << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.u[k], want.u[0]) << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.h[k], want.h[0]) << sphtest::particle(want.id[0], want.pos[0]);
      EXPECT_EQ(got.material[k], want.material[0]) << sphtest::particle(want.id[0], want.pos[0]);
    }
  }
}

SnapshotHeader makeHeader() {
  SnapshotHeader h;
  h.time = 0.123456789012345;
  h.step = 4200000000LL;
  h.dimension = 2;
  h.boxMin = {-1.0, -0.5, 0.0};
  h.boxSize = {2.0, 1.0, 0.0};
  h.scene = "dam_break";
  h.kernel = "WendlandC2";
  h.units.length = "cm";
  h.units.mass = "g";
  h.units.time = "ms";
  h.extraAttributes = {{"RiemannLeft", {1, 0, 1}}, {"Gamma", {1.4}}, {"Empty", {}}};
  return h;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Reads a string attribute with the raw HDF5 API (as any other reader would).
std::string rawStringAttr(const std::string& file, const char* obj, const char* name) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string buf(H5Tget_size(t), '\0');
  H5Aread(a, t, &buf[0]);
  H5Tclose(t);
  H5Aclose(a);
  H5Fclose(f);
  return buf.substr(0, buf.find('\0'));
}

bool rawExists(const std::string& file, const char* link) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool e = H5Lexists(f, link, H5P_DEFAULT) > 0;
  H5Fclose(f);
  return e;
}

void expectThrowsNaming(const std::function<void()>& f, const std::string& path, const std::string& also = "") {
  try {
    f();
    ADD_FAILURE() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    if (!also.empty()) {
      EXPECT_NE(msg.find(also), std::string::npos) << msg;
    }
  }
}

}  // namespace

TEST_F(SnapshotTest, RoundTripFluidAndBoundaryOverRanks) {
  const int r = commRank();
  auto fluidFirst = [](int q) {
    std::uint64_t s = 0;
    for (int i = 0; i < q; ++i) s += fluidCount(i);
    return s;
  };
  auto boundFirst = [](int q) {
    std::uint64_t s = 100000;
    for (int i = 0; i < q; ++i) s += boundaryCount(i);
    return s;
  };
  const Particles fluid = makeSet(fluidFirst(r), fluidCount(r), 0, 5);
  const Particles boundary = makeSet(boundFirst(r), boundaryCount(r), 1, 3);
  const SnapshotHeader h = makeHeader();
  const std::string path = snapshotFileName(dir, 3);
  writeSnapshot(MPI_COMM_WORLD, path, h, fluid, &boundary);

  const SnapshotContents s = readSnapshot(MPI_COMM_WORLD, path);
  expectSet(s.fluid, 0, fluidCount, fluidFirst);
  expectSet(s.boundary, 1, boundaryCount, boundFirst);

  EXPECT_EQ(s.header.time, h.time);
  EXPECT_EQ(s.header.step, h.step);
  EXPECT_EQ(s.header.dimension, h.dimension);
  EXPECT_EQ(s.header.boxMin, h.boxMin);
  EXPECT_EQ(s.header.boxSize, h.boxSize);
  EXPECT_EQ(s.header.scene, h.scene);
  EXPECT_EQ(s.header.kernel, h.kernel);
  EXPECT_EQ(s.header.units.length, "cm");
  EXPECT_EQ(s.header.units.mass, "g");
  EXPECT_EQ(s.header.units.time, "ms");
  EXPECT_EQ(s.header.extraAttributes, h.extraAttributes);

  EXPECT_EQ(rawStringAttr(path, "/Header", "CodeVersion"), SPH_VERSION);
  EXPECT_EQ(rawStringAttr(path, "/PartType0/Densities", "Units"), "g/cm^2");
  EXPECT_EQ(rawStringAttr(path, "/PartType1/Velocities", "Units"), "cm/ms");
  EXPECT_EQ(rawStringAttr(path, "/PartType0/ParticleIDs", "Units"), "dimensionless");

  // XDMF beside the file, referencing it and its datasets; no temporary files left.
  const std::string xmf = dir + "/snapshot_0003.xmf";
  ASSERT_TRUE(fs::exists(xmf));
  const std::string x = readText(xmf);
  EXPECT_EQ(x.rfind("<?xml", 0), 0u);
  EXPECT_NE(x.find("<Xdmf"), std::string::npos);
  EXPECT_NE(x.find("</Xdmf>"), std::string::npos);
  EXPECT_NE(x.find("Polyvertex"), std::string::npos);
  EXPECT_NE(x.find("GeometryType=\"XYZ\""), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.123456789012345"), std::string::npos);
  EXPECT_NE(x.find("snapshot_0003.h5:/PartType0/Coordinates"), std::string::npos);
  EXPECT_NE(x.find("snapshot_0003.h5:/PartType0/Densities"), std::string::npos);
  EXPECT_NE(x.find("snapshot_0003.h5:/PartType1/Velocities"), std::string::npos);
  EXPECT_NE(x.find("AttributeType=\"Vector\""), std::string::npos);
  std::size_t nf = 0;
  for (int q = 0; q < commSize(); ++q) nf += fluidCount(q);
  EXPECT_NE(x.find("NumberOfElements=\"" + std::to_string(nf) + "\""), std::string::npos);
  EXPECT_EQ(std::count(x.begin(), x.end(), '<'), std::count(x.begin(), x.end(), '>'));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();

  // Overwriting an existing snapshot works.
  writeSnapshot(MPI_COMM_WORLD, path, h, fluid, &boundary);
  EXPECT_EQ(readSnapshot(MPI_COMM_WORLD, path).fluid.size(), nf);
}

TEST_F(SnapshotTest, RankWithZeroParticlesAndNoBoundary) {
  // Rank 0 owns no fluid particles (on one rank the fluid group is empty); boundary is absent.
  const int r = commRank();
  auto count = [](int q) { return q == 0 ? std::size_t{0} : std::size_t{20} * q; };
  auto first = [](int q) { return static_cast<std::uint64_t>(1000 * q); };
  const Particles fluid = makeSet(first(r), count(r), 0, 2);
  SnapshotHeader h = makeHeader();
  h.extraAttributes.clear();
  const std::string path = snapshotFileName(dir, 0);
  writeSnapshot(MPI_COMM_WORLD, path, h, fluid, nullptr);
  const SnapshotContents s = readSnapshot(MPI_COMM_WORLD, path);
  expectSet(s.fluid, 0, count, first);
  EXPECT_EQ(s.boundary.size(), 0u);
  EXPECT_TRUE(s.header.extraAttributes.empty());
  EXPECT_TRUE(rawExists(path, "/PartType0"));
  EXPECT_FALSE(rawExists(path, "/PartType1"));

  // A boundary set that is empty on every rank is omitted too.
  const Particles empty;
  writeSnapshot(MPI_COMM_WORLD, path, h, fluid, &empty);
  EXPECT_FALSE(rawExists(path, "/PartType1"));
  EXPECT_EQ(readSnapshot(MPI_COMM_WORLD, path).boundary.size(), 0u);
  EXPECT_TRUE(fs::exists(dir + "/snapshot_0000.xmf"));
}

TEST_F(SnapshotTest, BadFilesThrowNamingTheFile) {
  const std::string missing = dir + "/no_such_snapshot.h5";
  expectThrowsNaming([&] { readSnapshot(MPI_COMM_WORLD, missing); }, missing);

  const std::string text = dir + "/not_hdf5.h5";
  if (commRank() == 0) std::ofstream(text) << "this is not an HDF5 file, just some text\n";
  MPI_Barrier(MPI_COMM_WORLD);
  expectThrowsNaming([&] { readSnapshot(MPI_COMM_WORLD, text); }, text, "not a valid HDF5 file");

  const std::string good = snapshotFileName(dir, 1), cut = dir + "/truncated.h5";
  const Particles fluid = makeSet(300 * static_cast<std::uint64_t>(commRank()), 300, 0);
  const Particles boundary = makeSet(100000 + 50 * static_cast<std::uint64_t>(commRank()), 50, 1);
  writeSnapshot(MPI_COMM_WORLD, good, makeHeader(), fluid, &boundary);
  if (commRank() == 0) {
    fs::copy_file(good, cut);
    fs::resize_file(cut, fs::file_size(good) / 2);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  expectThrowsNaming([&] { readSnapshot(MPI_COMM_WORLD, cut); }, cut);
  EXPECT_NO_THROW(readSnapshot(MPI_COMM_WORLD, good));
}

TEST_F(SnapshotTest, MissingDatasetAndWrongShapeAreReported) {
  const std::string path = snapshotFileName(dir, 2);
  const Particles fluid = makeSet(10 * static_cast<std::uint64_t>(commRank()), 10, 0);
  writeSnapshot(MPI_COMM_WORLD, path, makeHeader(), fluid, nullptr);
  if (commRank() == 0) {  // damage the file serially: drop Masses, make Densities the wrong length
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/PartType0/Masses", H5P_DEFAULT);
    H5Fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  expectThrowsNaming([&] { readSnapshot(MPI_COMM_WORLD, path); }, path, "/PartType0/Masses");
  if (commRank() == 0) {
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hsize_t n = 3;
    const double v[3] = {1, 2, 3};
    hid_t sp = H5Screate_simple(1, &n, nullptr);
    hid_t d = H5Dcreate2(f, "/PartType0/Masses", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(d);
    H5Sclose(sp);
    H5Fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  expectThrowsNaming([&] { readSnapshot(MPI_COMM_WORLD, path); }, path, "wrong shape");
}

TEST_F(SnapshotTest, WriteFailureThrowsOnEveryRank) {
  const std::string path = dir + "/missing_dir/snapshot_0000.h5";
  const Particles fluid = makeSet(10 * static_cast<std::uint64_t>(commRank()), 10, 0);
  expectThrowsNaming([&] { writeSnapshot(MPI_COMM_WORLD, path, makeHeader(), fluid, nullptr); }, path);
  SnapshotHeader bad = makeHeader();
  bad.extraAttributes.push_back({"Time", {1.0}});  // reserved name
  const std::string p2 = snapshotFileName(dir, 9);
  expectThrowsNaming([&] { writeSnapshot(MPI_COMM_WORLD, p2, bad, fluid, nullptr); }, p2, "reserved");
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_FALSE(fs::exists(p2));
  EXPECT_FALSE(fs::exists(p2 + ".tmp"));
}

TEST(SnapshotNames, FileNames) {
  EXPECT_EQ(snapshotFileName("out", 7), "out/snapshot_0007.h5");
  EXPECT_EQ(snapshotFileName("out/", 12), "out/snapshot_0012.h5");
  EXPECT_EQ(snapshotFileName("", 0), "snapshot_0000.h5");
  EXPECT_EQ(snapshotFileName("d", 12345), "d/snapshot_12345.h5");
  EXPECT_EQ(xdmfPathFor("d/snapshot_0007.h5"), "d/snapshot_0007.xmf");
}
