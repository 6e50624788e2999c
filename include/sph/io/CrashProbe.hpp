// CrashProbe: runs a read in a forked child process first, so that a file corrupt enough to crash
// the library that reads it (the snapshot fuzzer found a segfault inside HDF5 1.10.8's H5Dopen2 for
// a dataset header marked as shared in a file without a shared-message table) is refused with a
// message instead of ending the run with a signal.
#pragma once

#include <functional>
#include <string>

namespace sph {

/// Runs `read` in a forked child (which ends with _exit, never touching MPI or the parent's
/// buffers). Returns "" when the child ended normally, whatever `read` found (errors are the
/// caller's to report by reading again), else why it did not: "the read crashes (signal 11, ...)".
/// Where fork is unavailable, or the environment sets SPH_NO_CRASH_PROBE (the fuzz targets, whose
/// job is to see such crashes), it returns "" without probing.
std::string probeForCrash(const std::function<void()>& read);

}  // namespace sph
