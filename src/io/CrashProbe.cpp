// CrashProbe: a read tried first in a forked child process (include/sph/io/CrashProbe.hpp).
#include "sph/io/CrashProbe.hpp"

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace sph {

std::string probeForCrash(const std::function<void()>& read) {
  if (std::getenv("SPH_NO_CRASH_PROBE")) return "";  // the fuzz targets: a crash must stay visible
  const pid_t child = fork();
  if (child < 0) return "";  // no process to spare: read without the probe
  if (child == 0) {
    try {
      read();
    } catch (...) {
      // an error the caller's own read will report
    }
    _exit(0);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return "";
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    return "the read crashes (signal " + std::to_string(signal) + ", " + strsignal(signal) +
           ", in a probe process): the file is corrupt in a way the HDF5 library does not detect";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "the read ends its probe process with status " + std::to_string(WEXITSTATUS(status)) +
           " (a crash, as a sanitizer reports it): the file is corrupt";
  return "";
}

}  // namespace sph
