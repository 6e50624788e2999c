// Corrupt snapshots given to the reader of --restart: the inputs the fuzzer found
// (tests/bad_snapshots, tools/fuzz.sh, each with its expected message in expected.txt) and damage
// made here (a particle count or a dataset the file does not hold) must each be refused with an
// error naming the file, never crash or allocate what the corrupt header claims.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/io/Snapshot.hpp"

namespace fs = std::filesystem;
using namespace sph;

namespace {

/// The reader's message for `path` ("" when it accepted the file).
std::string readError(const std::string& path) {
  try {
    readSnapshot(MPI_COMM_WORLD, path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

/// A snapshot of 10 fluid particles in a fresh file of its own.
class DamagedSnapshot : public ::testing::Test {
 protected:
  void SetUp() override {
    path = (fs::temp_directory_path() / ("sph_bad_snapshot_" + std::to_string(getpid()) + ".h5")).string();
    Particles fluid;
    fluid.resize(10);
    for (std::size_t i = 0; i < fluid.size(); ++i) {
      fluid.id[i] = i;
      fluid.pos[i] = {0.1 * static_cast<double>(i), 0, 0};
      fluid.mass[i] = 1e-3;
      fluid.rho[i] = 1000;
      fluid.h[i] = 0.2;
    }
    fluid.nOwned = fluid.size();
    SnapshotHeader h;
    h.scene = "damaged";
    h.kernel = "cubic_spline";
    h.boxSize = {1, 0, 0};
    writeSnapshot(MPI_COMM_WORLD, path, h, fluid, nullptr);
    ASSERT_EQ(readError(path), "");
  }
  void TearDown() override {
    fs::remove(path);
    fs::remove(fs::path(path).replace_extension(".xmf"));
  }
  std::string path;
};

TEST_F(DamagedSnapshot, AParticleCountBeyondTheDatasetsIsRefusedBeforeAllocation) {
  // 2^40 particles would need tens of TiB: the count must be checked against the datasets first.
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  hid_t attr = H5Aopen_by_name(f, "/Header", "NumPart_Total", H5P_DEFAULT, H5P_DEFAULT);
  std::vector<std::uint64_t> num(7, 0);
  ASSERT_GE(H5Aread(attr, H5T_NATIVE_UINT64, num.data()), 0);
  H5Aclose(attr);
  num[0] = std::uint64_t{1} << 40;
  // Rewritten by deleting and re-creating it (HDF5 1.10 cannot write in place an attribute kept in
  // the dense, creation-ordered storage the writer uses).
  ASSERT_GE(H5Adelete_by_name(f, "/Header", "NumPart_Total", H5P_DEFAULT), 0);
  const hsize_t n = num.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  attr = H5Acreate_by_name(f, "/Header", "NumPart_Total", H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(attr, 0);
  ASSERT_GE(H5Awrite(attr, H5T_NATIVE_UINT64, num.data()), 0);
  H5Aclose(attr);
  H5Sclose(space);
  H5Fclose(f);
  const std::string err = readError(path);
  EXPECT_NE(err.find("snapshot '" + path + "'"), std::string::npos) << err;
  EXPECT_NE(err.find("wrong shape: /PartType0/"), std::string::npos) << err;
  EXPECT_NE(err.find("expected 1099511627776"), std::string::npos) << err;
}

TEST_F(DamagedSnapshot, ADatasetThatWasNeverWrittenIsRefused) {
  // A dataset of the right shape whose data the file does not hold (created, never written): HDF5
  // would return its fill value, zero masses, without a word.
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(f, "/PartType0/Masses", H5P_DEFAULT), 0);
  const hsize_t n = 10;
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);
  hid_t d = H5Dcreate2(f, "/PartType0/Masses", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(f);
  const std::string err = readError(path);
  EXPECT_NE(err.find("snapshot '" + path + "'"), std::string::npos) << err;
  EXPECT_NE(err.find("truncated dataset: /PartType0/Masses stores 0 bytes"), std::string::npos) << err;
}

TEST(BadSnapshotCorpus, EveryReproducerIsRefusedWithItsMessage) {
  // tests/bad_snapshots/expected.txt: "FILE: SUBSTRING" per reproducer; every .h5 there must be listed.
  const std::string dir = std::string(SPH_SOURCE_DIR) + "/tests/bad_snapshots";
  std::map<std::string, std::string> expected;
  std::ifstream list(dir + "/expected.txt");
  ASSERT_TRUE(list) << "cannot read " << dir << "/expected.txt";
  for (std::string line; std::getline(list, line);) {
    const auto colon = line.find(": ");
    if (line.empty() || line[0] == '#' || colon == std::string::npos) continue;
    expected[line.substr(0, colon)] = line.substr(colon + 2);
  }
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".h5") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    ASSERT_EQ(expected.count(name), 1u) << name << " has no line in " << dir << "/expected.txt";
    const std::string err = readError(entry.path().string());
    EXPECT_NE(err.find("snapshot '" + entry.path().string() + "'"), std::string::npos)
        << name << ": " << (err.empty() ? "accepted" : err);
    EXPECT_NE(err.find(expected[name]), std::string::npos)
        << name << ": expected '" << expected[name] << "', got " << err;
  }
  EXPECT_EQ(files, expected.size()) << "expected.txt lists files that " << dir << " does not hold";
}

TEST(BadSnapshotCorpus, AFileThatCrashesTheHdf5LibraryIsRefused) {
  // fuzz/hdf5_crashes: files that crash HDF5 1.10.8 itself (kept out of the fuzzer's seeds, which
  // would stop at them); the reader's probe in a child process must refuse each with a message.
  const std::string dir = std::string(SPH_SOURCE_DIR) + "/fuzz/hdf5_crashes";
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".h5") continue;
    ++files;
    const std::string err = readError(entry.path().string());
    // a signal in a plain build; under AddressSanitizer the child reports the SEGV and exits 1
    EXPECT_NE(err.find("probe process"), std::string::npos)
        << entry.path().filename() << ": " << (err.empty() ? "accepted" : err);
  }
  EXPECT_GE(files, 1u);
}

}  // namespace
