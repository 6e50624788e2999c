// main: the `sph` command line: sph SCENE.yaml [--output DIR] [--set key=value ...] [--restart PATH]
// [--wall-time SECONDS] [--quiet], or sph --version / --help.
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sph/Simulation.hpp"
#include "sph/core/ErrorReport.hpp"

namespace {

#ifndef SPH_VERSION
#define SPH_VERSION "unknown"
#endif
#ifndef SPH_GIT_COMMIT
#define SPH_GIT_COMMIT ""
#endif

const char* kUsage =
    "usage: mpirun -np N sph SCENE.yaml [--output DIR] [--set key.path=value ...] [--restart PATH]\n"
    "                       [--wall-time SECONDS] [--quiet]\n"
    "       sph --version | --help\n"
    "\n"
    "Runs the SPH scene described by SCENE.yaml (see cases/ and README.md, 'Scene file reference').\n"
    "  --output DIR         write snapshots, used_parameters.yaml and errors.yaml to DIR\n"
    "                       (default: the scene's output.directory; an empty DIR is refused)\n"
    "  --set key.path=value override any scene key by its dotted path, e.g.\n"
    "                       --set time.dt=0.0025 --set kernel=spiky\n"
    "                       --set initial_conditions.lattices.0.spacing=0.0009375\n"
    "  --restart PATH       continue from a snapshot, or from the newest complete snapshot of a directory\n"
    "  --wall-time SECONDS  write a checkpoint and stop after this much wall time\n"
    "  --quiet              no progress lines (by default one every time.progress_seconds = 10 s of\n"
    "                       wall clock, with the % of the end time done and the ETA)\n"
    "  --version            the version of sph (and the git commit it was configured from)\n"
    "  --help, -h           this text\n"
    "On SIGTERM, SIGINT (Ctrl-C) or SIGUSR1 (what Slurm sends before the time limit) the run writes\n"
    "a checkpoint and stops; a second SIGINT or SIGTERM ends it at once. Under mpirun, send SIGUSR1\n"
    "to mpirun: it forwards SIGUSR1, while on SIGTERM or SIGINT (Ctrl-C) it kills the ranks a second\n"
    "later and exits 1 (README, 'Exit status and signals').\n"
    "Exit status: 0 on success, 2 for bad input (scene or command line), 3 when the run fails\n"
    "(blow-up, lost particles, I/O error), 75 when it stopped at a checkpoint (signal or --wall-time).\n";

std::string versionText() {
  std::string v = std::string("sph ") + SPH_VERSION;
  const std::string commit = SPH_GIT_COMMIT;
  if (!commit.empty()) v += " (git " + commit + ")";
  return v + "\n";
}

struct CommandLine {
  std::string scene;
  sph::RunOptions options;
  std::vector<std::string> overrides;
  bool help = false;
  bool version = false;
};

CommandLine parse(int argc, char** argv) {
  CommandLine cl;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= argc) throw sph::SceneError(std::string(flag) + " needs a value");
      return argv[++i];
    };
    auto nonEmpty = [&](const char* flag, const char* what) -> std::string {
      std::string v = value(flag);
      if (v.empty()) throw sph::SceneError(std::string(flag) + " needs " + what + ", got an empty argument");
      return v;
    };
    if (arg == "--help" || arg == "-h") cl.help = true;
    else if (arg == "--version") cl.version = true;
    else if (arg == "--output")
      sph::requireDirectoryPath(cl.options.outputDirectory = nonEmpty("--output", "a directory"), "--output");
    else if (arg == "--set") cl.overrides.push_back(value("--set"));
    else if (arg.rfind("--set=", 0) == 0) cl.overrides.push_back(arg.substr(6));
    else if (arg == "--quiet") cl.options.quiet = true;
    else if (arg == "--restart") cl.options.restartFrom = nonEmpty("--restart", "a snapshot or a directory");
    else if (arg == "--wall-time") {
      const std::string v = value("--wall-time");
      char* end = nullptr;
      cl.options.wallClockLimit = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(cl.options.wallClockLimit > 0))
        throw sph::SceneError("--wall-time needs a positive number of seconds, got '" + v + "'");
    } else if (!arg.empty() && arg[0] == '-') throw sph::SceneError("unknown option '" + arg + "' (see --help)");
    else if (cl.scene.empty()) cl.scene = arg;
    else throw sph::SceneError("more than one scene file given ('" + cl.scene + "' and '" + arg + "')");
  }
  if (!cl.help && !cl.version && cl.scene.empty()) throw sph::SceneError("no scene file given (see --help)");
  return cl;
}

/// SIGTERM, SIGINT, SIGUSR1: the first asks the run loop for a checkpoint and a stop (exit 75); a
/// second SIGINT or SIGTERM (Ctrl-C pressed again) ends the process at once with the default action.
extern "C" void onStopSignal(int signal) {
  if (sph::stopRequested() && signal != SIGUSR1) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  sph::requestStop(signal);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int status = 0;
  try {
    const CommandLine cl = parse(argc, argv);
    if (cl.help) {
      if (rank == 0) std::fputs(kUsage, stdout);
    } else if (cl.version) {
      if (rank == 0) std::fputs(versionText().c_str(), stdout);
    } else {
      sph::ParamTree params = sph::ParamTree::fromFile(cl.scene);
      for (const auto& o : cl.overrides) params.applyOverride(o);
      for (int signal : {SIGTERM, SIGINT, SIGUSR1}) std::signal(signal, onStopSignal);
      sph::Simulation sim(MPI_COMM_WORLD, params, cl.options);
      const sph::RunSummary summary = sim.run();
      if (summary.interrupted) status = 75;
    }
  } catch (const sph::SceneError& e) {
    sph::reportCollectiveError(MPI_COMM_WORLD, "error", e.what(), stderr);
    status = 2;
  } catch (const sph::CollectiveError& e) {
    sph::reportCollectiveError(MPI_COMM_WORLD, "run failed", e.what(), stderr);
    status = 3;
  } catch (const std::exception& e) {
    // Raised on this rank alone: the others may wait in a collective, so end them all.
    std::fprintf(stderr, "sph: run failed on rank %d: %s\n", rank, e.what());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  MPI_Finalize();
  return status;
}
