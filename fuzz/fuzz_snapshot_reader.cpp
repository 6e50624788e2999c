// fuzz_snapshot_reader: libFuzzer target for the snapshot reader that `sph --restart` uses: bytes
// -> a file -> readSnapshot (every field of the full layout; then strictly, as a restart reads).
// A refusal (std::runtime_error naming the file) is expected; a crash, a sanitizer report, a hang
// (-timeout), an out-of-memory or an HDF5 object left open is a finding. Run by tools/fuzz.sh.
#include <hdf5.h>
#include <mpi.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "sph/core/ParticleState.hpp"
#include "sph/io/Snapshot.hpp"

namespace {

std::string inputPath;  ///< the file each input is written to (a RAM disk when there is one)

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  MPI_Init(argc, argv);  // one rank; the reader agrees on its errors over MPI_COMM_WORLD
  // The reader's crash probe (a forked child, CrashProbe.hpp) would hide what the fuzzer is after:
  // read in this process, so that a crash is the fuzzer's to see.
  setenv("SPH_NO_CRASH_PROBE", "1", 1);
  std::atexit([] {
    std::remove(inputPath.c_str());
    MPI_Finalize();
  });
  const char* dir =
      access("/dev/shm", W_OK) == 0 ? "/dev/shm" : (std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  inputPath = std::string(dir) + "/sph_fuzz_snapshot_" + std::to_string(getpid()) + ".h5";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(inputPath.c_str(), "wb");
  if (!f) {
    std::perror(inputPath.c_str());
    std::abort();
  }
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  try {
    (void)sph::readSnapshot(MPI_COMM_WORLD, inputPath);
    (void)sph::readSnapshot(MPI_COMM_WORLD, inputPath, sph::StateDeclaration().layout(), true);
  } catch (const std::exception&) {
    // A refusal: what the fuzzer looks for is a crash, a hang or a sanitizer report instead.
  }
  // Every HDF5 object the reader opened must be closed again, refused file or not: open ones pile up
  // (a restart tries every snapshot of a directory) and keep the file locked.
  const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
  if (open != 0) {
    std::fprintf(stderr, "the reader left %zd HDF5 objects open\n", open);
    std::abort();
  }
  return 0;
}
