// The `sph` command line, run as a separate process: exit status 0 / 2 / 3, messages on stderr,
// and the files a run writes into --output. Each command runs under `env -i` so that the Open MPI
// variables of the mpirun that launched this test (OMPI_COMM_WORLD_*, PMIX_*) do not leak into the
// child: the binary starts as a singleton, or under its own `mpirun -np 2`.
#include <gtest/gtest.h>
#include <mpi.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "process_support.hpp"
#include "sph/Simulation.hpp"
#include "sph/io/Params.hpp"
#include "sph/io/Snapshot.hpp"

namespace fs = std::filesystem;

namespace {

using namespace sphtest;

const std::string kSource = SPH_SOURCE_DIR;
const std::string kSod = kSource + "/cases/sod_cubic_spline.yaml";
const std::string kBad = kSource + "/tests/bad_scenes/";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

std::vector<std::string> snapshotsIn(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".h5") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

#define SHOW(r) "exit " << (r).status << "\n--- stdout:\n" << (r).out << "\n--- stderr:\n" << (r).err

// ------------------------------------------------------------------ arguments

TEST(Cli, HelpPrintsUsageAndExitsZero) {
  for (const char* flag : {"--help", "-h"}) {
    const Result r = runSph(flag);
    EXPECT_EQ(r.status, 0) << flag << ": " << SHOW(r);
    EXPECT_TRUE(contains(r.out, "usage:")) << flag << ": " << SHOW(r);
    EXPECT_TRUE(contains(r.out, "--set")) << flag << ": " << SHOW(r);
    EXPECT_TRUE(contains(r.out, "--output")) << flag << ": " << SHOW(r);
  }
}

TEST(Cli, VersionPrintsTheProjectVersion) {
  const Result r = runSph("--version");
  EXPECT_EQ(r.status, 0) << SHOW(r);
  EXPECT_TRUE(contains(r.out, std::string("sph ") + SPH_VERSION))
      << "expected version " << SPH_VERSION << ": " << SHOW(r);
  EXPECT_EQ(count(r.out, "\n"), 1u) << "one line: " << SHOW(r);
}

TEST(Cli, HelpUsageLineListsEveryOption) {
  const Result r = runSph("--help");
  ASSERT_EQ(r.status, 0) << SHOW(r);
  const std::string usage = r.out.substr(0, r.out.find("\n\n"));  // the usage lines, before the first blank line
  ASSERT_TRUE(contains(usage, "usage:")) << SHOW(r);
  for (const char* option : {"--output", "--set", "--restart", "--wall-time", "--quiet", "--version", "--help"}) {
    EXPECT_TRUE(contains(usage, option)) << option << " is missing from the usage line:\n" << usage;
    EXPECT_TRUE(contains(r.out.substr(usage.size()), std::string("  ") + option))
        << option << " is not described: " << SHOW(r);
  }
}

TEST(Cli, EmptyOutputDirectoryIsRefused) {
  TempDir out;
  const Result r = runSph(quote(kSod) + " --quiet --set time.end=0.01 --output ''");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "--output")) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "empty")) << SHOW(r);
  const Result restart = runSph(quote(kSod) + " --quiet --restart '' --output " + quote(out / "run"));
  EXPECT_EQ(restart.status, 2) << SHOW(restart);
  EXPECT_TRUE(contains(restart.err, "--restart")) << SHOW(restart);
}

TEST(Cli, UnknownSetKeyNamesTheArgumentAndTheNearestKey) {
  TempDir out;
  Result r = runSph(quote(kSod) + " --quiet --output " + quote(out / "run") + " --set time.frobnicate=1");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "--set time.frobnicate=1")) << SHOW(r);
  EXPECT_FALSE(contains(r.err, "line 1")) << "reported against the scene file, not the argument: " << SHOW(r);
  r = runSph(quote(kSod) + " --quiet --output " + quote(out / "run") + " --set time.courrant=0.25");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "--set time.courrant=0.25")) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "did you mean 'courant'?")) << SHOW(r);
  r = runSph(quote(kSod) + " --quiet --output " + quote(out / "run") + " --set kernel=cubic_splin");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "--set kernel=cubic_splin")) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "did you mean 'cubic_spline'?")) << SHOW(r);
  EXPECT_TRUE(snapshotsIn(out / "run").empty());
}

TEST(Cli, MisspeltRequiredKeyNamesTheTypo) {
  TempDir out;
  std::ifstream in(kBad + "missing_lattice_spacing.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  const auto at = scene.find("density: 1.0");
  ASSERT_NE(at, std::string::npos) << scene;
  scene.insert(at, "spacng: 0.0075, ");
  { std::ofstream(out / "typo.yaml") << scene; }
  const Result r = runSph(quote(out / "typo.yaml") + " --quiet --output " + quote(out / "run"));
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "initial_conditions.lattices.0.spacing")) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "unknown key 'spacng'")) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "a typo?")) << SHOW(r);
}

TEST(Cli, ProgressLinesGiveThePercentDoneAndTheEta) {
  TempDir out;
  // progress_seconds 0: a line at every step (the default is one every 10 s of wall clock)
  const std::string args = quote(kSod) + " --set time.end=0.01 --set time.progress_seconds=0 --output ";
  for (const std::string& prefix : {std::string(), std::string("mpirun --oversubscribe -np 2")}) {
    const Result r = runSph(args + quote(out / (prefix.empty() ? "np1" : "np2")), prefix, 60);
    ASSERT_EQ(r.status, 0) << prefix << ": " << SHOW(r);
    std::vector<std::string> progress;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("step ", 0) == 0) progress.push_back(line);
    ASSERT_EQ(progress.size(), 4u) << prefix << ": one line per step of the 4: " << SHOW(r);
    for (const auto& line : progress) {
      EXPECT_TRUE(contains(line, "%")) << line;
      EXPECT_TRUE(contains(line, "ETA ")) << line;
      EXPECT_TRUE(contains(line, " s (")) << "the time in its unit: " << line;
    }
    EXPECT_TRUE(contains(progress.front(), "(25.0% of 0.01 s)")) << progress.front();
    EXPECT_TRUE(contains(progress.back(), "(100.0% of 0.01 s)")) << progress.back();
    EXPECT_TRUE(contains(progress.back(), "ETA 0 s")) << progress.back();
  }
  // By wall clock only (progress_every unset), a short run prints its last step alone.
  const Result plain = runSph(quote(kSod) + " --set time.end=0.01 --output " + quote(out / "default"));
  ASSERT_EQ(plain.status, 0) << SHOW(plain);
  EXPECT_EQ(count(plain.out, "\nstep "), 1u) << SHOW(plain);
}

TEST(Cli, NoSceneFileExitsTwo) {
  const Result r = runSph("");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "no scene file")) << SHOW(r);
}

TEST(Cli, MissingSceneFileExitsTwoNamingIt) {
  const Result r = runSph(quote("/nonexistent_dir/no_such_scene.yaml"));
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "no_such_scene.yaml")) << SHOW(r);
}

TEST(Cli, NonRegularSceneFilesAreRefusedAtOnce) {
  TempDir dir;
  const std::string fifo = (dir.path / "scene.fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::string path, expect;
  };
  for (const Case& c : {Case{"/dev/zero", "is a character device"}, Case{"/dev/urandom", "is a character device"},
                        Case{fifo, "is a FIFO"}, Case{kSource + "/cases", "is a directory"}}) {
    const Result r = runSph(quote(c.path) + " --quiet --output " + quote(dir / "run"), "", 30);
    EXPECT_EQ(r.status, 2) << c.path << ": " << SHOW(r);
    EXPECT_TRUE(contains(r.err, "sph: error: scene file '" + c.path + "' " + c.expect)) << SHOW(r);
    EXPECT_LT(r.seconds, 5.0) << c.path << ": refused after " << r.seconds << " s";
  }
}

TEST(Cli, UnknownOptionExitsTwo) {
  const Result r = runSph(quote(kSod) + " --frobnicate");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "--frobnicate")) << SHOW(r);
}

TEST(Cli, OptionWithoutValueAndTwoScenesExitTwo) {
  Result r = runSph(quote(kSod) + " --output");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "--output")) << SHOW(r);
  r = runSph(quote(kSod) + " " + quote(kSod));
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "more than one scene")) << SHOW(r);
}

// ------------------------------------------------------------------ bad scenes

TEST(Cli, UnknownKeyExitsTwoNamingTheKey) {
  TempDir out;
  Result r = runSph(quote(kSod) + " --quiet --output " + quote(out / "run") + " --set time.dtt=0.001");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "time.dtt")) << SHOW(r);
  r = runSph(quote(kBad + "unknown_output_key.yaml") + " --quiet --output " + quote(out / "run"));
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "output.every_tme")) << SHOW(r);
  EXPECT_TRUE(snapshotsIn(out / "run").empty());
}

TEST(Cli, BadOverrideExitsTwo) {
  TempDir out;
  for (const char* set : {"initial_conditions.lattices.9.spacing=0.001", "dimension.x=1", "time.end=[0.1"}) {
    const Result r = runSph(quote(kSod) + " --quiet --output " + quote(out / "run") + " --set " + quote(set));
    EXPECT_EQ(r.status, 2) << "--set " << set << ": " << SHOW(r);
    EXPECT_TRUE(contains(r.err, "--set")) << "--set " << set << ": " << SHOW(r);
  }
}

TEST(Cli, UnstableFixedStepIsRefusedWithTheLimit) {
  // The stability limit at t = 0 of the seed scene, as the solver computes it.
  sph::ParamTree tree = sph::ParamTree::fromFile(kSod);
  sph::Simulation sim(MPI_COMM_WORLD, tree, sph::RunOptions{"", false, true});
  std::ostringstream limit;
  limit << sim.stabilityLimit().dt;
  ASSERT_LT(sim.stabilityLimit().dt, 0.05);

  TempDir out;
  const Result r = runSph(quote(kSod) + " --quiet --output " + quote(out / "run") + " --set time.dt=0.05");
  EXPECT_EQ(r.status, 2) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "stability limit")) << SHOW(r);
  EXPECT_TRUE(contains(r.err, "time.dt")) << SHOW(r);
  // The limit the solver computes is the Courant-1 limit; the fixed step is held to the measured
  // stable fraction of it, and the message gives both.
  EXPECT_TRUE(contains(r.err, "Courant-1 limit " + limit.str() + " s")) << "limit " << limit.str() << ": " << SHOW(r);
  EXPECT_TRUE(snapshotsIn(out / "run").empty()) << "a refused run wrote a snapshot into " << (out / "run");
}

TEST(Cli, BadSceneOnTwoRanksEndsPromptly) {
  TempDir out;
  const std::string mpirun = "mpirun --oversubscribe -np 2";
  struct Case {
    const char* file;
    const char* expect;
  };
  for (const Case c :
       {Case{"unknown_time_key.yaml", "time.dtt"}, Case{"seed_fixed_step_unstable.yaml", "stability limit"},
        Case{"duplicate_material_name.yaml", "defined twice"}, Case{"missing_lattice_spacing.yaml", "spacing"},
        Case{"yaml_alias_self_reference.yaml", "anchor '&m'"},
        Case{"smoothing_length_subnormal.yaml", "smoothing_length.value"},
        Case{"periodic_axis_shorter_than_two_supports.yaml", "domain.periodic"}}) {
    const Result r = runSph(quote(kBad + c.file) + " --quiet --output " + quote(out / "run"), mpirun, 60);
    EXPECT_NE(r.status, 0) << c.file << ": " << SHOW(r);
    EXPECT_NE(r.status, 124) << c.file << ": mpirun -np 2 hung (killed after 60 s)";
    EXPECT_LT(r.seconds, 60.0) << c.file;
    EXPECT_EQ(r.status, 2) << c.file << ": bad input must exit 2 on every rank: " << SHOW(r);
    EXPECT_TRUE(contains(r.err, c.expect)) << c.file << ": " << SHOW(r);
    EXPECT_EQ(count(r.err, "sph: error"), 1u) << c.file << ": the error is printed once (by rank 0): " << SHOW(r);
  }
}

TEST(Cli, RunFailureOnTwoRanksExitsThree) {
  // dt = 0.005 s (the t = 0 check switched off) exceeds the limit at the forming shock (see the
  // scene's comment): every rank stops with the same error.
  TempDir out;
  const Result r = runSph(
      quote(kSod) + " --quiet --output " + quote(out / "run") + " --set time.dt=0.005 --set time.stability_check=false",
      "mpirun --oversubscribe -np 2", 60);
  EXPECT_EQ(r.status, 3) << SHOW(r);
  EXPECT_LT(r.seconds, 60.0);
  EXPECT_TRUE(contains(r.err, "stability limit")) << SHOW(r);
}

// ------------------------------------------------------------------ a good run

TEST(Cli, ShortRunWritesSnapshotsParametersAndErrors) {
  TempDir out;
  const fs::path dir = out.path / "run";
  const Result r = runSph(quote(kSod) + " --quiet --output " + quote(dir.string()) + " --set time.end=0.01");
  ASSERT_EQ(r.status, 0) << SHOW(r);
  EXPECT_EQ(r.out.find("step "), std::string::npos) << "--quiet printed progress lines: " << SHOW(r);

  const auto snaps = snapshotsIn(dir);
  ASSERT_GE(snaps.size(), 2u) << "expected the initial and the final snapshot in " << dir;
  EXPECT_EQ(snaps.front(), "snapshot_0000.h5");
  const auto first = sph::readSnapshot(MPI_COMM_SELF, (dir / snaps.front()).string());
  const auto last = sph::readSnapshot(MPI_COMM_SELF, (dir / snaps.back()).string());
  EXPECT_DOUBLE_EQ(first.header.time, 0.0);
  EXPECT_NEAR(last.header.time, 0.01, 1e-12) << snaps.back() << " is not the final state";
  EXPECT_EQ(last.header.step, 4);
  EXPECT_EQ(last.fluid.size(), 400u);
  EXPECT_TRUE(fs::exists(dir / "snapshot_0001.h5"));  // every_time 0.05 > end: initial and final only
  EXPECT_FALSE(fs::exists(dir / "snapshot_0002.h5"));

  ASSERT_TRUE(fs::exists(dir / "used_parameters.yaml"));
  const YAML::Node used = YAML::LoadFile((dir / "used_parameters.yaml").string());
  EXPECT_DOUBLE_EQ(used["time"]["end"].as<double>(), 0.01);     // the override
  EXPECT_DOUBLE_EQ(used["time"]["dt"].as<double>(), 0.0025);    // from the file
  EXPECT_DOUBLE_EQ(used["time"]["courant"].as<double>(), 0.3);  // a default
  EXPECT_EQ(used["output"]["directory"].as<std::string>(), "output/sod_cubic_spline");

  ASSERT_TRUE(fs::exists(dir / "errors.yaml"));
  const YAML::Node errors = YAML::LoadFile((dir / "errors.yaml").string());
  EXPECT_EQ(errors["steps"].as<long>(), 4);
  const double l1 = errors["l1"]["density"].as<double>();
  EXPECT_TRUE(std::isfinite(l1) && l1 >= 0.0 && l1 < 0.1) << "l1 density " << l1;
}

TEST(Cli, ShortRunOnTwoRanksMatchesOneRank) {
  TempDir out;
  const std::string args = quote(kSod) + " --quiet --set time.end=0.01 --output ";
  const Result one = runSph(args + quote(out / "np1"));
  const Result two = runSph(args + quote(out / "np2"), "mpirun --oversubscribe -np 2", 60);
  ASSERT_EQ(one.status, 0) << SHOW(one);
  ASSERT_EQ(two.status, 0) << SHOW(two);
  const YAML::Node e1 = YAML::LoadFile(out / "np1/errors.yaml");
  const YAML::Node e2 = YAML::LoadFile(out / "np2/errors.yaml");
  EXPECT_EQ(e2["ranks"].as<int>(), 2);
  EXPECT_NEAR(e1["l1"]["density"].as<double>(), e2["l1"]["density"].as<double>(), 1e-9);
}

}  // namespace
