// Shared helpers of the tests that run the `sph` binary as a separate process: quoting, temporary
// directories, and running a command in a clean environment with a timeout.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sphtest {

namespace fs = std::filesystem;

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

/// A fresh, empty temporary directory, removed with its contents at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    static int counter = 0;
    path = fs::temp_directory_path() / ("sph_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

struct Result {
  int status = -1;  ///< exit status (124: killed by the timeout)
  std::string out, err;
  double seconds = 0;
};

/// Run `prefix SPH_BINARY args` in a clean environment with a timeout; capture stdout and stderr.
inline Result runSph(const std::string& args, const std::string& prefix = "", int timeoutSeconds = 120) {
  TempDir capture;
  std::string env = "env -i";
  for (const char* name : {"PATH", "HOME", "LD_LIBRARY_PATH", "ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS"})
    if (const char* v = std::getenv(name)) env += std::string(" ") + name + "=" + quote(v);
  env += " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";
  const std::string cmd = env + " timeout " + std::to_string(timeoutSeconds) + " " + prefix + " " + quote(SPH_BINARY) +
                          " " + args + " >" + quote(capture / "out") + " 2>" + quote(capture / "err") + " </dev/null";
  Result r;
  const auto start = std::chrono::steady_clock::now();
  const int raw = std::system(cmd.c_str());
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(capture.path / "out");
  r.err = slurp(capture.path / "err");
  return r;
}

}  // namespace sphtest
