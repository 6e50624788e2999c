// SnapshotWriteStage: how the snapshot writer (Snapshot.cpp) fails on every rank alike: the
// collective stage that frees the unfinished file's space before HDF5 closes it, the space set
// aside beside each snapshot, and the reason (errno, space left) added to a write error.
#pragma once
#include <fcntl.h>
#include <mpi.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "SnapshotHdf5.hpp"

namespace sph {
namespace snapshot_hdf5 {

/// What the C library says of a failed write where it knows (a full disk, a quota, an I/O error:
/// errno may be stale for anything else), and the space left on the file system of `file`.
inline std::string writeErrorReason(int err, const std::string& file) {
  std::string reason;
  if (err == ENOSPC || err == EDQUOT || err == EIO || err == EFBIG) reason = std::string(": ") + std::strerror(err);
  const std::size_t slash = file.find_last_of('/');
  struct statvfs fs {};
  if (statvfs(slash == std::string::npos ? "." : file.substr(0, slash + 1).c_str(), &fs) == 0) {
    char text[96];
    std::snprintf(text, sizeof text, " [its file system: %.1f KiB free of %.1f KiB%s]",
                  static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize) / 1024.0,
                  static_cast<double>(fs.f_blocks) * static_cast<double>(fs.f_frsize) / 1024.0,
                  fs.f_bavail == 0 ? ": full" : "");
    reason += text;
  }
  return reason;
}

/// The space set aside beside each snapshot while it is written (HDF5's metadata of a snapshot is
/// ~50 KiB, whatever the particle count): freed when a write fails, so the close can still flush.
constexpr off_t kReserveBytes = 256 * 1024;

/// DIR/snapshot_0007.h5.reserve.tmp for the temporary file DIR/snapshot_0007.h5.tmp.
inline std::string reservePathFor(const std::string& tmp) {
  const std::string suffix = ".tmp";
  const bool hasSuffix =
      tmp.size() >= suffix.size() && tmp.compare(tmp.size() - suffix.size(), suffix.size(), suffix) == 0;
  return (hasSuffix ? tmp.substr(0, tmp.size() - suffix.size()) : tmp) + ".reserve.tmp";
}

/// Rank 0 allocates kReserveBytes in the reserve file of `tmp`; "" or why it could not.
inline std::string reserveSpace(const std::string& tmp) {
  const std::string reserve = reservePathFor(tmp);
  const int fd = ::open(reserve.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
  if (fd < 0) return "cannot create '" + reserve + "': " + std::strerror(errno);
  int err = posix_fallocate(fd, 0, kReserveBytes);
  if (err == EOPNOTSUPP || err == EINVAL || err == ENOSYS) {  // no fallocate here: write zeros instead
    err = 0;
    const std::vector<char> zeros(static_cast<std::size_t>(kReserveBytes), 0);
    for (off_t done = 0; done < kReserveBytes && err == 0;) {
      const ssize_t n = ::pwrite(fd, zeros.data() + done, static_cast<std::size_t>(kReserveBytes - done), done);
      if (n > 0) done += n;
      else if (n < 0 && errno != EINTR) err = errno;
    }
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0) return "";
  ::unlink(reserve.c_str());
  return "cannot set aside " + std::to_string(kReserveBytes / 1024) + " KiB for writing it ('" + reserve +
         "'): " + std::strerror(err) + writeErrorReason(0, tmp);
}

/// The writer's stage: runs f on every rank and agrees whether it failed anywhere (as stage()).
/// On a failure, before any rank makes another HDF5 call, rank 0 truncates the unfinished file to
/// nothing and removes the reserve beside it: the blocks they held are freed, so the collective
/// close that follows can flush HDF5's metadata on every rank alike even on a full disk. (A close
/// that fails on one rank only leaves the others in a barrier inside HDF5 for ever, and a file
/// whose close failed stays in HDF5's tables half torn down: MPI_Finalize then crashes in it.)
template <class F> inline void writeStage(MPI_Comm comm, const std::string& file, F&& f) {
  std::string err;
  try {
    f();
  } catch (const std::exception& e) {
    const int code = errno;
    err = *e.what() ? e.what() : "unknown error";
    err += writeErrorReason(code, file);
  }
  int failed = err.empty() ? 0 : 1, anyFailed = 0;
  MPI_Allreduce(&failed, &anyFailed, 1, MPI_INT, MPI_MAX, comm);
  if (anyFailed) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    if (rank == 0) {
      (void)::truncate(file.c_str(), 0);  // the file may not exist (the create failed)
      ::unlink(reservePathFor(file).c_str());
    }
    MPI_Barrier(comm);
  }
  agree(comm, err);
}

}  // namespace snapshot_hdf5
}  // namespace sph
